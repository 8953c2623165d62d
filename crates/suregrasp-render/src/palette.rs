//! Colours of regions, edges and grasps.
//!
//! # Example
//!
//! ```ignore
//! // (crate-private)
//! let p = Palette::new(part, true);
//! ```

use suregrasp_core::contact_pairs::Feature;
use suregrasp_core::diagram::{Boundary, BoundaryKind, Label};
use suregrasp_core::part::Part;
use suregrasp_core::squeeze::seek_avoidance;

use crate::style::NEUTRAL_TEXT;

/// The shades of one edge's (or one grasp's) colour: a light fill for its region, a medium
/// stroke for the edge in the part drawing and a dark shade for text (legible on white and on
/// the fill); `light` is an even paler fill, for shading that must not dominate (the squeeze
/// basins of Figure 42).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeColour {
    pub fill: String,
    pub light: String,
    pub stroke: String,
    pub text: String,
}

/// Hand-picked, well separated hues for the first edges; later edges step by the golden angle
/// so that any two consecutive edges still differ strongly.
const HUES: [f64; 8] = [212.0, 28.0, 128.0, 282.0, 354.0, 178.0, 48.0, 318.0];

/// The colour of edge `k` (0-based); grasps use the same sequence, indexed by their seek line.
pub fn edge_colour(k: usize) -> EdgeColour {
    let h = if k < HUES.len() {
        HUES[k]
    } else {
        (HUES[HUES.len() - 1] + (k - HUES.len() + 1) as f64 * 137.507_764).rem_euclid(360.0)
    };
    EdgeColour {
        fill: hsl(h, 0.78, 0.86),
        light: hsl(h, 0.7, 0.94),
        stroke: hsl(h, 0.62, 0.48),
        text: hsl(h, 0.75, 0.27),
    }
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
    fn edge_colours_are_distinct() {
        let c: Vec<_> = (0..40).map(|k| edge_colour(k).fill).collect();
        for i in 0..c.len() {
            assert_ne!(c[i], c[(i + 1) % c.len()]);
        }
    }
}
