//! Colours of regions, edges and grasps: Paul Tol's colour-blind-safe "light" scheme
//! ([`BASE`]), each colour in four shades (fill, pale fill, stroke, text), and past the eighth
//! index the same colours again with a pattern (hatching, dots, cross-hatching), so that many
//! labels stay distinguishable. A grasp's colour is indexed by its seek line among the part's,
//! so one grasp has one colour in every diagram of the part.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{grasp::push_grasp, part::Part};
//! let pts: Vec<[f64; 2]> = (0..10)
//!     .map(|k| { let a = (36.0 * k as f64 + 5.0).to_radians(); [a.cos(), a.sin()] })
//!     .collect();
//! let (p, _) = Part::new("decagon", &pts, None, 0.4).unwrap();
//! // Ten edges: the ninth and tenth colours are hatched.
//! let svg = suregrasp_render::diagram_svg(&p, &suregrasp_core::push::push_stability(&p));
//! assert!(svg.contains("id=\"sg-fill-8\"") && svg.contains("fill=\"url(#sg-fill-9)\""));
//! ```

use suregrasp_core::diagram::{Boundary, BoundaryKind, Label};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;
use suregrasp_core::squeeze::seek_avoidance;

use crate::style::NEUTRAL_TEXT;

/// The shades of one edge's (or one grasp's) colour: a fill for its region, a medium stroke
/// for the edge in the part drawing and a dark shade for text (legible on white and on the
/// fill); `light` is an even paler fill, for shading that must not dominate (the squeeze
/// basins of Figure 42, the sketch cells). `fill` and `light` are SVG paints: a colour, or for
/// indices past the [`BASE`] colours a pattern of `<defs>` ([`patterns`]) in that colour;
/// `solid` is the fill's colour alone (for hairlines and small swatches).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeColour {
    pub fill: String,
    pub light: String,
    pub stroke: String,
    pub text: String,
    pub solid: String,
}

/// Paul Tol's "light" qualitative scheme (without its pale grey, kept for "rolls" and unknown
/// grasps): made for filled areas carrying text, and distinct for colour-blind readers. The
/// order puts contrasting colours next to each other (neighbouring edges and grasps get
/// neighbouring indices).
pub const BASE: [&str; 8] = [
    "#77aadd", // light blue
    "#ee8866", // orange
    "#44bb99", // mint
    "#ffaabb", // pink
    "#aaaa00", // olive
    "#99ddff", // light cyan
    "#eedd88", // light yellow
    "#bbcc33", // pear
];

/// After the base colours run out, each further round of them gets a pattern: diagonal
/// hatching, then dots, then cross-hatching; after that the rounds repeat.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    Solid,
    Hatch,
    Dots,
    Cross,
}

impl Pattern {
    /// The pattern of colour index `k`.
    pub fn of(k: usize) -> Pattern {
        match (k / BASE.len()) % 4 {
            0 => Pattern::Solid,
            1 => Pattern::Hatch,
            2 => Pattern::Dots,
            _ => Pattern::Cross,
        }
    }
}

/// The colour of edge `k` (0-based); grasps use the same sequence, indexed by their seek line.
pub fn edge_colour(k: usize) -> EdgeColour {
    let base = rgb(BASE[k % BASE.len()]);
    let (h, s, _) = to_hsl(base);
    let fill = hex(mix(base, 0.35));
    let light = hex(mix(base, 0.72));
    let (fill_paint, light_paint) = match Pattern::of(k) {
        Pattern::Solid => (fill.clone(), light.clone()),
        _ => (format!("url(#sg-fill-{k})"), format!("url(#sg-light-{k})")),
    };
    EdgeColour {
        fill: fill_paint,
        light: light_paint,
        stroke: hsl(h, s.max(0.55), 0.42),
        text: hsl(h, s.max(0.6), 0.25),
        solid: fill,
    }
}

/// The `<pattern>`s of the colour indices below `count` that need one (ids `sg-fill-K` and
/// `sg-light-K`): the fill colour with marks in the stroke shade, on a 7 px tile.
pub fn patterns(count: usize) -> Vec<svg::node::element::Pattern> {
    use svg::node::element::{Circle, Path, Pattern as P, Rectangle};
    let mut out = Vec::new();
    for k in 0..count.min(MAX_PATTERNED) {
        let pattern = Pattern::of(k);
        if pattern == Pattern::Solid {
            continue;
        }
        let c = edge_colour(k);
        for (id, background, opacity) in [
            (format!("sg-fill-{k}"), c.solid.clone(), 0.75),
            (
                format!("sg-light-{k}"),
                hex(mix(rgb(BASE[k % BASE.len()]), 0.72)),
                0.4,
            ),
        ] {
            let tile = 7.0;
            let mut p = P::new()
                .set("id", id)
                .set("patternUnits", "userSpaceOnUse")
                .set("width", tile)
                .set("height", tile)
                .add(
                    Rectangle::new()
                        .set("width", tile)
                        .set("height", tile)
                        .set("fill", background),
                );
            let mark = |d: &str| {
                Path::new()
                    .set("d", d.to_string())
                    .set("stroke", c.stroke.clone())
                    .set("stroke-opacity", opacity)
                    .set("stroke-width", 1.1)
                    .set("fill", "none")
            };
            p = match pattern {
                Pattern::Hatch => p.add(mark("M0 7L7 0M-1 1L1 -1M6 8L8 6")),
                Pattern::Cross => {
                    p.add(mark("M0 7L7 0M-1 1L1 -1M6 8L8 6M0 0L7 7M-1 6L1 8M6 -1L8 1"))
                }
                _ => p.add(
                    Circle::new()
                        .set("cx", 3.5)
                        .set("cy", 3.5)
                        .set("r", 1.3)
                        .set("fill", c.stroke.clone())
                        .set("fill-opacity", opacity),
                ),
            };
            out.push(p);
        }
    }
    out
}

/// Colour indices from this one on are solid again (a part this large has no labels, and its
/// regions are too small for a pattern to show).
pub const MAX_PATTERNED: usize = 4 * BASE.len();

/// `[r, g, b]` in `[0, 1]` of `#rrggbb`.
fn rgb(hex: &str) -> [f64; 3] {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap_or(0x888888);
    [
        f64::from((v >> 16) & 0xff) / 255.0,
        f64::from((v >> 8) & 0xff) / 255.0,
        f64::from(v & 0xff) / 255.0,
    ]
}

/// `c` mixed with white, `t` of white.
fn mix(c: [f64; 3], t: f64) -> [f64; 3] {
    c.map(|v| v + (1.0 - v) * t)
}

fn hex(c: [f64; 3]) -> String {
    let b = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", b(c[0]), b(c[1]), b(c[2]))
}

/// Hue (degrees), saturation and lightness of an RGB colour.
fn to_hsl(c: [f64; 3]) -> (f64, f64, f64) {
    let (max, min) = (c[0].max(c[1]).max(c[2]), c[0].min(c[1]).min(c[2]));
    let l = 0.5 * (max + min);
    let d = max - min;
    if d <= 0.0 {
        return (0.0, 0.0, l);
    }
    let s = d / (1.0 - (2.0 * l - 1.0).abs()).max(1e-12);
    let h = if max == c[0] {
        ((c[1] - c[2]) / d).rem_euclid(6.0)
    } else if max == c[1] {
        (c[2] - c[0]) / d + 2.0
    } else {
        (c[0] - c[1]) / d + 4.0
    };
    (60.0 * h, s.min(1.0), l)
}

/// `#rrggbb` of an HSL colour (hue in degrees, saturation and lightness in `[0, 1]`).
fn hsl(h: f64, s: f64, l: f64) -> String {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h.rem_euclid(360.0) / 60.0;
    let x = c * (1.0 - (hp.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let byte = |v: f64| ((v + m).clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b))
}

/// The colour of a grasp that is not among the part's seek lines (not expected; grey).
pub fn unknown_grasp_colour() -> EdgeColour {
    EdgeColour {
        fill: "#dddddd".to_string(),
        light: "#eeeeee".to_string(),
        stroke: "#888888".to_string(),
        text: NEUTRAL_TEXT.to_string(),
        solid: "#dddddd".to_string(),
    }
}

/// The colours of one drawing: per edge (push-stability regions, the part drawing) and per
/// grasp, indexed by the grasp's seek line among the part's seek lines in ascending phi, so
/// the colour of a grasp depends only on the part, never on the diagram.
pub(crate) struct Palette {
    /// Edge `k`'s colour.
    pub edges: Vec<EdgeColour>,
    /// The part's seek lines: `(plane1, plane2, phi)`, ascending phi (empty for push
    /// diagrams, which need none).
    seeks: Vec<(Feature, Feature, f64)>,
}

impl Palette {
    pub fn new(part: &Part, squeezing: bool) -> Palette {
        let seeks = if squeezing {
            seek_avoidance(part)
                .seeks
                .iter()
                .map(|s| (s.pair.plane1, s.pair.plane2, s.phi))
                .collect()
        } else {
            Vec::new()
        };
        Palette {
            edges: (0..part.len()).map(edge_colour).collect(),
            seeks,
        }
    }

    /// How many colour indices the drawing may use (edges or grasps): the patterns to define.
    pub fn count(&self) -> usize {
        self.edges.len().max(self.seeks.len())
    }

    /// The index of a grasp label among the part's seek lines.
    pub fn grasp_index(&self, label: Label) -> Option<usize> {
        let Label::Grasp { plane1, plane2 } = label else {
            return None;
        };
        self.seeks
            .iter()
            .position(|&(a, b, _)| a == plane1 && b == plane2)
    }

    /// The colour of a grasp label (grey for one that is not a seek line of the part).
    pub fn grasp(&self, label: Label) -> EdgeColour {
        self.grasp_index(label)
            .map_or_else(unknown_grasp_colour, edge_colour)
    }

    /// The part's seek lines as drawn boundaries.
    pub fn seek_lines(&self) -> Vec<Boundary> {
        self.seeks
            .iter()
            .flat_map(|&(_, _, phi)| {
                Boundary::wrapped(BoundaryKind::Seek, [0.0, phi], [180.0, phi])
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hsl_primaries() {
        assert_eq!(hsl(0.0, 1.0, 0.5), "#ff0000");
        assert_eq!(hsl(120.0, 1.0, 0.5), "#00ff00");
        assert_eq!(hsl(240.0, 1.0, 0.5), "#0000ff");
    }

    #[test]
    fn colour_maths() {
        assert_eq!(hex(rgb("#77aadd")), "#77aadd");
        assert_eq!(hex(mix(rgb("#000000"), 0.5)), "#808080");
        let (h, s, l) = to_hsl(rgb("#ff0000"));
        assert_eq!((h, s, l), (0.0, 1.0, 0.5));
        assert_eq!(to_hsl(rgb("#0000ff")).0, 240.0);
    }

    #[test]
    fn patterns_after_the_base_colours() {
        assert_eq!(Pattern::of(7), Pattern::Solid);
        assert_eq!(Pattern::of(8), Pattern::Hatch);
        assert_eq!(Pattern::of(16), Pattern::Dots);
        assert_eq!(Pattern::of(24), Pattern::Cross);
        assert_eq!(Pattern::of(32), Pattern::Solid);
        assert!(edge_colour(3).fill.starts_with('#'));
        assert_eq!(edge_colour(9).fill, "url(#sg-fill-9)");
        assert_eq!(edge_colour(9).light, "url(#sg-light-9)");
        assert_eq!(edge_colour(9).solid, edge_colour(1).solid);
        // Two patterns (fill, light) per patterned index below the count.
        assert_eq!(patterns(8).len(), 0);
        assert_eq!(patterns(10).len(), 4);
        assert_eq!(patterns(1000).len(), 2 * (MAX_PATTERNED - BASE.len()));
    }

    #[test]
    fn edge_colours_are_distinct() {
        let c: Vec<_> = (0..MAX_PATTERNED).map(|k| edge_colour(k).fill).collect();
        for i in 0..c.len() {
            assert_ne!(c[i], c[(i + 1) % c.len()]);
        }
    }
}
