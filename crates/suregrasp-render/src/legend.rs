//! The legends: what the line styles and fills mean (push-stability, squeezing diagrams),
//! and the rows naming untouchable edges.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! assert!(svg.contains("convergent: the edge lands flat and stays"));
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::grasp::squeeze_grasp(&tri));
//! assert!(svg.contains("seek line: a stable grasp, squeezing stops"));
//! ```

use svg::node::element::{Group, Path, Rectangle};

use suregrasp_core::diagram::{Diagram, DiagramKind, Label};
use suregrasp_core::part::Part;

use crate::draw::{segment_d, text};
use crate::names::edge_with_input;
use crate::palette::edge_colour;
use crate::style::{self, num, EDGE_LINE_DOTS, SEEK_DASH};

/// The legend rows naming the untouchable edges `avoid` (not empty), from `[x, top]`; returns
/// them and their bottom.
pub(crate) fn untouchable_legend(part: &Part, avoid: &[usize], x: f64, top: f64) -> (Group, f64) {
    let x = x + 10.0;
    let mut g = Group::new().set("class", "untouchable-legend");
    let mut d = String::new();
    segment_d(&mut d, [x + 3.0, top], [x + 31.0, top]);
    let sample = |width: f64, stroke: &str| {
        Path::new()
            .set("d", d.clone())
            .set("fill", "none")
            .set("stroke", stroke.to_string())
            .set("stroke-width", width)
    };
    g = g
        .add(sample(9.0, style::UNTOUCHABLE_BAND).set("stroke-linecap", "round"))
        .add(sample(3.4, style::UNTOUCHABLE).set("stroke-dasharray", "6 3.5"));
    // Two edges a line, so the row fits the panel.
    let names: Vec<String> = avoid.iter().map(|&k| edge_with_input(part, k)).collect();
    let mut y = top;
    for (i, chunk) in names.chunks(2).enumerate() {
        let head = if i == 0 { "untouchable: " } else { "" };
        let tail = if (i + 1) * 2 < names.len() { "," } else { "" };
        g = g.add(
            text(
                x + 44.0,
                y + 0.35 * 11.0,
                &format!("{head}{}{tail}", chunk.join(", ")),
                11.0,
                "start",
            )
            .set("fill", style::UNTOUCHABLE_TEXT),
        );
        y += 15.0;
    }
    let note = "no move may lie a finger flat on it (Section VII).";
    let note = if avoid.len() == 1 {
        note.to_string()
    } else {
        note.replace(" it ", " them ")
    };
    g = g.add(text(x, y + 4.0, &note, 10.5, "start").set("fill", "#444444"));
    (g, y + 4.0)
}

/// Line styles, explained; returns the legend and its bottom.
pub(crate) fn push_legend(has_rolls: bool, x: f64, top: f64) -> (Group, f64) {
    let mut y = top;
    let mut g = Group::new().set("class", "legend");
    let sample = |d: String| {
        Path::new()
            .set("class", "legend-sample")
            .set("d", d)
            .set("fill", "none")
            .set("stroke", "black")
    };
    let row = 22.0;
    let mut items: Vec<(Path, &str)> = Vec::new();
    let mut d = String::new();
    segment_d(&mut d, [x, y - 1.3], [x + 34.0, y - 1.3]);
    segment_d(&mut d, [x, y + 1.3], [x + 34.0, y + 1.3]);
    items.push((
        sample(d).set("stroke-width", 1.3),
        "convergent: the edge lands flat and stays",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + row], [x + 34.0, y + row]);
    items.push((
        sample(d).set("stroke-width", 2.2),
        "divergent: the part turns away on both sides",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + 2.0 * row], [x + 34.0, y + 2.0 * row]);
    items.push((
        sample(d)
            .set("stroke-width", 1.8)
            .set("stroke-dasharray", "7 4"),
        "partial: the edge's stability ends (δ fixed)",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + 3.0 * row], [x + 34.0, y + 3.0 * row]);
    items.push((
        sample(d).set("stroke", "#6b6b6b").set("stroke-width", 0.7),
        "edge-flat line φ = ξk, labelled ek",
    ));
    for (k, (p, caption)) in items.into_iter().enumerate() {
        let yy = y + k as f64 * row;
        g = g
            .add(p)
            .add(text(x + 44.0, yy + 0.35 * 11.0, caption, 11.0, "start"));
    }
    y += 4.0 * row;
    if has_rolls {
        g = g
            .add(
                Rectangle::new()
                    .set("x", num(x))
                    .set("y", num(y - 7.0))
                    .set("width", 34)
                    .set("height", 14)
                    .set("fill", "url(#sg-rolls-hatch)"),
            )
            .add(text(
                x + 44.0,
                y + 0.35 * 11.0,
                "rolls: no edge is stable, the part rolls forever",
                11.0,
                "start",
            ));
        y += row;
    }
    let notes = [
        "A region's label is the edge that ends flat on the plane.",
        "φ: plane angle, clockwise from e1; δ: push direction,",
        "counter-clockwise from the plane. V: vertex contact bands.",
    ];
    for (k, note) in notes.iter().enumerate() {
        g = g.add(text(x, y + 6.0 + k as f64 * 15.0, note, 10.5, "start").set("fill", "#444444"));
    }
    (g, y + 6.0 + (notes.len() - 1) as f64 * 15.0)
}

/// One sentence (or two) on what the diagram shows, wrapped for the legend.
fn description(kind: DiagramKind) -> &'static [&'static str] {
    match kind {
        DiagramKind::SeekAvoidance => &[
            "Seek/avoidance (Figure 42): both planes touch at once,",
            "then squeeze; phi alone decides (delta plays no part).",
        ],
        DiagramKind::OffsetGrasp => &[
            "Offset-grasp (Figure 44): plane #1 touches first, pushes",
            "for any time, then plane #2 closes and they squeeze.",
        ],
        DiagramKind::OffsetGraspPlane2 => &[
            "Offset-grasp, plane #2 first (Figure 45), drawn in",
            "plane #1's coordinates.",
        ],
        DiagramKind::SqueezeGrasp => &[
            "Squeeze-grasp (Figure 46): the move is guaranteed",
            "whichever plane touches first.",
        ],
        DiagramKind::PushGrasp => &[
            "Push-grasp (Figure 58): plane #1 pushes until the part",
            "settles, then plane #2 closes and they squeeze.",
        ],
        DiagramKind::PushStability => &[],
    }
}

/// The squeezing diagrams' legend, from `y` down; returns it and its bottom.
pub(crate) fn squeezing_legend(diagram: &Diagram, x: f64, y: f64) -> (Group, f64) {
    let x = x + 10.0;
    let row = 21.0;
    let mut g = Group::new().set("class", "legend");
    let seek_avoidance = diagram.kind == DiagramKind::SeekAvoidance;
    let has_wedged = diagram
        .regions
        .iter()
        .any(|r| matches!(r.label, Label::Wedged { .. }));
    let mut yy = y;
    let caption =
        |g: Group, yy: f64, s: &str| g.add(text(x + 44.0, yy + 0.35 * 11.0, s, 11.0, "start"));
    let line = |d: String| {
        Path::new()
            .set("class", "legend-sample")
            .set("d", d)
            .set("fill", "none")
            .set("stroke", "black")
    };

    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    g = g.add(
        line(d)
            .set("stroke-width", 2.6)
            .set("stroke-dasharray", SEEK_DASH),
    );
    g = caption(g, yy, "seek line: a stable grasp, squeezing stops");
    yy += row;
    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    if seek_avoidance {
        g = g.add(line(d).set("stroke", "#333333").set("stroke-width", 1.0));
        g = caption(g, yy, "end of an avoidance region");
    } else {
        g = g.add(line(d).set("stroke-width", 1.0));
        g = caption(g, yy, "region outline");
    }
    yy += row;
    let swatch = |fill: &str, yy: f64| {
        Rectangle::new()
            .set("class", "legend-swatch")
            .set("x", num(x))
            .set("y", num(yy - 7.0))
            .set("width", 34)
            .set("height", 14)
            .set("fill", fill.to_string())
            .set("stroke", "#888888")
            .set("stroke-width", 0.6)
    };
    if seek_avoidance {
        g = g.add(swatch(&edge_colour(0).light, yy));
        g = caption(g, yy, "basin: squeezing ends on its seek line");
        yy += row;
        if has_wedged {
            g = g.add(swatch("url(#sg-avoid-hatch)", yy));
            g = caption(g, yy, "avoidance region: wedged on two vertices");
            yy += row;
        }
    } else {
        g = g.add(swatch(&edge_colour(0).fill, yy));
        g = caption(g, yy, "(f1,f2): the move ends in this grasp");
        yy += row;
        g = g.add(swatch("white", yy));
        g = caption(g, yy, "white: no guaranteed move");
        yy += row;
    }
    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    g = g.add(
        line(d)
            .set("stroke", "#6b6b6b")
            .set("stroke-width", 0.7)
            .set("stroke-dasharray", EDGE_LINE_DOTS),
    );
    g = caption(g, yy, "edge-flat line φ₁ = ξk, labelled ek");
    yy += row - 4.0;

    let mut notes: Vec<&str> = description(diagram.kind).to_vec();
    notes.extend([
        "(f1,f2): f1 on plane #1, f2 on plane #2 at the end.",
        "φ₁, δ₁: plane #1 (as in pushing); φ₂ = φ₁ + 180 and",
        "δ₂ = 180 − δ₁: the same move seen by plane #2.",
    ]);
    for note in notes {
        yy += 15.0;
        g = g.add(text(x, yy, note, 10.5, "start").set("fill", "#444444"));
    }
    (g, yy)
}
