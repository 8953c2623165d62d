//! Guaranteed diagrams under uncertainty (Brost's Figures 3 and 59-61): the nominal regions
//! faint, the regions that stay guaranteed under the uncertainty solid on top of them, and the
//! chosen move with its uncertainty rectangle.
//!
//! The drawing is the plain diagram drawing of the guaranteed diagram (same axes, colours,
//! labels, part panel, sketches and legend) with three additions: the nominal diagram's regions
//! and boundaries beneath it at low opacity (class `nominal`), the chosen move (class `chosen`:
//! a dot and the rectangle `delta +- ud`, `phi +- uphi`, repeated across the phi seam and clipped
//! to the plot), and legend rows explaining both (class `uncertainty-legend`).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{diagram::DiagramKind, part::Part, push::push_stability};
//! use suregrasp_core::uncertainty::{guaranteed, Uncertainty};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let u = Uncertainty { phi: 3.0, ..Uncertainty::exact(0.25) };
//! let g = guaranteed(&tri, DiagramKind::PushStability, &u);
//! let svg = suregrasp_render::guaranteed_svg(&tri, &push_stability(&tri), &g, Some(([90.0, 0.0], [0.0, 3.0])));
//! assert!(svg.contains("class=\"nominal\"") && svg.contains("class=\"uncertainty-rectangle\""));
//! ```

use svg::node::element::{Circle, Group, Path, Rectangle, Title};

use suregrasp_core::diagram::Diagram;
use suregrasp_core::part::Part;

use crate::draw::{polygon_d, text};
use crate::figure::{compose, DrawOptions, Overlay};
use crate::frame::screen;
use crate::names::part_name;
use crate::palette::{edge_colour, Palette};
use crate::regions::{boundaries, drawn_boundaries, regions};
use crate::simplify;
use crate::style::num;

/// Opacity of the nominal diagram under the guaranteed one.
const NOMINAL_OPACITY: f64 = 0.38;
/// Colour of the chosen move and its rectangle.
const CHOSEN: &str = "#b3122e";
/// Legend text size, and the longest caption line (characters) before it wraps.
const LEGEND_SIZE: f64 = 11.0;
const CAPTION_CHARS: usize = 50;

/// Draw `guaranteed` (the diagram of the moves guaranteed under some uncertainty) over
/// `nominal` (the same kind of diagram without uncertainty): nominal regions faint, guaranteed
/// regions solid, and the `chosen` move `([delta, phi], [ud, uphi])` marked with its
/// uncertainty rectangle `[delta - ud, delta + ud] x [phi - uphi, phi + uphi]` (degrees).
///
/// # Example
///
/// ```
/// use suregrasp_core::{diagram::DiagramKind, grasp::squeeze_grasp, part::Part};
/// use suregrasp_core::uncertainty::{guaranteed, Uncertainty};
/// let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
///     .unwrap();
/// let u = Uncertainty { mu_min: 0.15, mu_max: 0.35, phi: 5.0, ori: 50.0, delta: 5.0 };
/// let g = guaranteed(&tri, DiagramKind::SqueezeGrasp, &u);
/// let svg = suregrasp_render::guaranteed_svg(&tri, &squeeze_grasp(&tri), &g, Some(([90.0, 0.0], [5.0, 55.0])));
/// assert!(svg.contains("class=\"nominal\"") && svg.contains("class=\"chosen\""));
/// ```
pub fn guaranteed_svg(
    part: &Part,
    nominal: &Diagram,
    guaranteed: &Diagram,
    chosen: Option<([f64; 2], [f64; 2])>,
) -> String {
    guaranteed_svg_with_caption(part, nominal, guaranteed, chosen, "")
}

/// [`guaranteed_svg`] with a caption (such as the uncertainty assumed) in the legend, wrapped
/// to the panel's width; an empty caption adds nothing.
pub fn guaranteed_svg_with_caption(
    part: &Part,
    nominal: &Diagram,
    guaranteed: &Diagram,
    chosen: Option<([f64; 2], [f64; 2])>,
    caption: &str,
) -> String {
    guaranteed_svg_with(
        part,
        nominal,
        guaranteed,
        chosen,
        caption,
        DrawOptions::default(),
    )
}

/// [`guaranteed_svg_with_caption`] with the marks of `options` (the untouchable edges, as in
/// [`diagram_svg_with`](crate::diagram_svg_with)).
///
/// # Example
///
/// ```
/// use suregrasp_core::{grasp::push_grasp, part::Part};
/// use suregrasp_render::{guaranteed_svg_with, Options};
/// let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
///     .unwrap();
/// let d = push_grasp(&tri);
/// let svg = guaranteed_svg_with(&tri, &d, &d, None, "", &Options { avoid: &[0, 2] });
/// assert!(svg.contains("untouchable: e1 (input "));
/// ```
pub fn guaranteed_svg_with<'a>(
    part: &Part,
    nominal: &Diagram,
    guaranteed: &Diagram,
    chosen: Option<([f64; 2], [f64; 2])>,
    caption: &str,
    options: impl Into<DrawOptions<'a>>,
) -> String {
    let squeezing = guaranteed.kind != suregrasp_core::diagram::DiagramKind::PushStability;
    let palette = Palette::new(part, squeezing);
    let under = Group::new()
        .set("class", "nominal")
        .set("opacity", num(NOMINAL_OPACITY))
        .add(regions(part, nominal, &palette))
        .add(boundaries(
            &drawn_boundaries(nominal, &palette),
            part.len() > simplify::HUGE,
        ));
    let over = chosen.map(|(c, half)| chosen_marker(c, half));
    let keep_off = chosen.map_or_else(Vec::new, |(c, half)| chosen_segments(c, half));
    let caption = caption.to_string();
    let has_chosen = chosen;
    let legend = move |x: f64, top: f64| uncertainty_legend(x, top, has_chosen, &caption);
    let overlay = Overlay {
        title: format!(
            "{} — {} — guaranteed under uncertainty",
            part_name(part),
            guaranteed.kind.name()
        ),
        under,
        over,
        keep_off,
        legend: Box::new(legend),
    };
    compose(part, guaranteed, Some(&overlay), &options.into())
}

/// The chosen move's rectangle on screen: one copy per turn it shows in (a rectangle across
/// the phi seam shows on both sides).
fn chosen_rectangles(c: [f64; 2], half: [f64; 2]) -> Vec<Vec<[f64; 2]>> {
    let [delta, phi] = c;
    let [ud, up] = half;
    let phi = phi.rem_euclid(360.0);
    let mut out = Vec::new();
    for shift in [-360.0, 0.0, 360.0] {
        let (lo, hi) = (phi + shift - up, phi + shift + up);
        if hi < 0.0 || lo > 360.0 {
            continue;
        }
        let corners = [
            [delta - ud, lo],
            [delta + ud, lo],
            [delta + ud, hi],
            [delta - ud, hi],
        ];
        out.push(corners.iter().map(|&p| screen(p)).collect());
    }
    out
}

/// The marker's outline as segments for the label layout: the rectangles' sides and a small
/// square around the dot.
fn chosen_segments(c: [f64; 2], half: [f64; 2]) -> Vec<([f64; 2], [f64; 2])> {
    let at = screen([c[0], c[1].rem_euclid(360.0)]);
    let r = 5.0;
    let dot = vec![
        [at[0] - r, at[1] - r],
        [at[0] + r, at[1] - r],
        [at[0] + r, at[1] + r],
        [at[0] - r, at[1] + r],
    ];
    let mut segs = Vec::new();
    for ring in chosen_rectangles(c, half).into_iter().chain([dot]) {
        for i in 0..ring.len() {
            segs.push((ring[i], ring[(i + 1) % ring.len()]));
        }
    }
    segs
}

/// The chosen move: its rectangle (with copies one turn up and down, so a rectangle across
/// the phi seam shows on both sides) and a dot at the move.
fn chosen_marker(c: [f64; 2], half: [f64; 2]) -> Group {
    let [delta, phi] = c;
    let [ud, up] = half;
    let phi = phi.rem_euclid(360.0);
    let mut d = String::new();
    for pts in chosen_rectangles(c, half) {
        polygon_d(&mut d, &pts);
    }
    let at = screen([delta, phi]);
    Group::new()
        .set("class", "chosen")
        .add(Title::new(format!(
            "chosen move δ = {delta:.2}°, φ = {phi:.2}°; its uncertainty: ±{ud}° in δ, ±{up}° in φ"
        )))
        .add(
            Path::new()
                .set("class", "uncertainty-rectangle")
                .set("d", d)
                .set("fill", CHOSEN)
                .set("fill-opacity", 0.1)
                .set("stroke", CHOSEN)
                .set("stroke-width", 1.8)
                .set("stroke-linejoin", "miter")
                .set("clip-path", "url(#sg-plot-clip)"),
        )
        .add(
            Circle::new()
                .set("class", "chosen-move")
                .set("cx", num(at[0]))
                .set("cy", num(at[1]))
                .set("r", 3.6)
                .set("fill", CHOSEN)
                .set("stroke", "white")
                .set("stroke-width", 1.2),
        )
}

/// The rows explaining the faint and solid regions and the rectangle, then the caption.
fn uncertainty_legend(
    x: f64,
    top: f64,
    chosen: Option<([f64; 2], [f64; 2])>,
    caption: &str,
) -> (Group, f64) {
    let x = x + 10.0;
    let row = 21.0;
    let mut g = Group::new().set("class", "uncertainty-legend");
    let mut y = top;
    let swatch = |y: f64| {
        Rectangle::new()
            .set("class", "legend-swatch")
            .set("x", num(x))
            .set("y", num(y - 7.0))
            .set("width", 34)
            .set("height", 14)
            .set("fill", edge_colour(0).fill)
            .set("stroke", "#888888")
            .set("stroke-width", 0.6)
    };
    let caption_at = |g: Group, y: f64, s: &str| {
        g.add(text(
            x + 44.0,
            y + 0.35 * LEGEND_SIZE,
            s,
            LEGEND_SIZE,
            "start",
        ))
    };
    g = g.add(swatch(y).set("fill-opacity", num(NOMINAL_OPACITY)));
    g = caption_at(g, y, "faint: the region without uncertainty");
    y += row;
    g = g.add(swatch(y));
    g = caption_at(g, y, "solid: guaranteed under the uncertainty");
    y += row;
    if let Some(([delta, phi], [ud, up])) = chosen {
        g = g.add(
            Rectangle::new()
                .set("x", num(x + 9.0))
                .set("y", num(y - 8.0))
                .set("width", 16)
                .set("height", 16)
                .set("fill", CHOSEN)
                .set("fill-opacity", 0.1)
                .set("stroke", CHOSEN)
                .set("stroke-width", 1.8),
        );
        g = g.add(
            Circle::new()
                .set("cx", num(x + 17.0))
                .set("cy", num(y))
                .set("r", 3.0)
                .set("fill", CHOSEN),
        );
        g = caption_at(
            g,
            y,
            &format!(
                "chosen move δ = {delta:.1}°, φ = {:.1}°,",
                phi.rem_euclid(360.0)
            ),
        );
        y += 15.0;
        g = caption_at(
            g,
            y,
            &format!("with its rectangle ±{ud}° in δ, ±{up}° in φ"),
        );
        y += row;
    }
    for line in wrap(caption, CAPTION_CHARS) {
        g = g.add(text(x, y, &line, 10.5, "start").set("fill", "#444444"));
        y += 15.0;
    }
    (g, y - 15.0)
}

/// Greedy word wrap at `width` characters.
fn wrap(s: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in s.split_whitespace() {
        if !cur.is_empty() && cur.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut cur));
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use suregrasp_core::diagram::DiagramKind;
    use suregrasp_core::grasp::squeeze_grasp;
    use suregrasp_core::push::push_stability;
    use suregrasp_core::uncertainty::{guaranteed, Uncertainty};

    fn triangle() -> Part {
        Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap()
        .0
    }

    const FIGURE3: Uncertainty = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };

    fn count(doc: &str, needle: &str) -> usize {
        doc.matches(needle).count()
    }

    #[test]
    fn nominal_faint_guaranteed_solid_and_the_chosen_rectangle() {
        let tri = triangle();
        let nominal = squeeze_grasp(&tri);
        let g = guaranteed(&tri, DiagramKind::SqueezeGrasp, &FIGURE3);
        let doc = guaranteed_svg_with_caption(
            &tri,
            &nominal,
            &g,
            Some(([90.0, 350.0], [5.0, 55.0])),
            "under mu 0.15 to 0.35",
        );
        assert!(doc.starts_with("<svg"));
        assert!(doc.contains("triangle — squeeze-grasp — guaranteed under uncertainty"));
        assert!(doc.contains("under mu 0.15 to 0.35"));
        // Every region drawn twice: faint (nominal) and solid (guaranteed).
        let regions = count(&doc, "class=\"region\"");
        assert_eq!(regions, nominal.regions.len() + g.regions.len());
        let nominal_at = doc.find("class=\"nominal\"").unwrap();
        let regions_at = doc.find("class=\"regions\"").unwrap();
        assert!(nominal_at < regions_at, "the nominal diagram lies beneath");
        assert!(doc.contains(&format!("opacity=\"{}\"", num(NOMINAL_OPACITY))));
        // The rectangle crosses phi = 360, so it is drawn at the top and again at the bottom:
        // two closed sub-paths. Its corners: delta 85 and 95, phi 295 to 405 and -65 to 45.
        assert_eq!(count(&doc, "class=\"chosen\""), 1);
        let rect = doc
            .split("class=\"uncertainty-rectangle\"")
            .nth(1)
            .unwrap()
            .split("/>")
            .next()
            .unwrap();
        assert_eq!(rect.matches('Z').count(), 2, "{rect}");
        let [x85, x95] = [screen([85.0, 0.0])[0], screen([95.0, 0.0])[0]];
        let [y295, y45] = [screen([0.0, 295.0])[1], screen([0.0, 45.0])[1]];
        for v in [x85, x95, y295, y45] {
            assert!(rect.contains(&num(v)), "{} not in {rect}", num(v));
        }
        assert!(doc.contains("with its rectangle ±5° in δ, ±55° in φ"));
    }

    #[test]
    fn without_a_chosen_move_or_caption_and_for_pushing() {
        let tri = triangle();
        let u = Uncertainty {
            phi: 3.0,
            ..Uncertainty::exact(0.25)
        };
        let nominal = push_stability(&tri);
        let g = guaranteed(&tri, DiagramKind::PushStability, &u);
        let doc = guaranteed_svg(&tri, &nominal, &g, None);
        assert!(!doc.contains("class=\"chosen\""));
        assert!(!doc.contains("uncertainty-rectangle"));
        assert!(doc.contains("class=\"uncertainty-legend\""));
        assert!(doc.contains("faint: the region without uncertainty"));
        assert_eq!(
            count(&doc, "class=\"region\""),
            nominal.regions.len() + g.regions.len()
        );
        // The plain drawing is unchanged by the refactoring that this one shares.
        let plain = crate::diagram_svg(&tri, &nominal);
        assert!(!plain.contains("nominal") && !plain.contains("uncertainty"));
    }

    #[test]
    fn wrap_breaks_at_words() {
        assert_eq!(wrap("a bb ccc dddd", 6), ["a bb", "ccc", "dddd"]);
        assert!(wrap("", 10).is_empty());
    }
}
