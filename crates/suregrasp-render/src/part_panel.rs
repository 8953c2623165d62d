//! The part drawing beside the diagram: the outline in the user's coordinates, scaled to fit,
//! its edges `e_k` in their regions' colours, its vertices `V_i` with the user's input index,
//! the centre of friction as a circled cross, and untouchable edges marked.
//!
//! # Example
//!
//! ```ignore
//! // (crate-private)
//! let g = part_panel(part, &palette.edges, &stable, labelled, &avoid, [x, y, w, h]);
//! ```

use std::collections::HashSet;

use svg::node::element::{Circle, Group, Line, Path, Rectangle, Title};

use suregrasp_core::part::Part;

use crate::draw::{centred_text, polygon_d, pushed_out, segment_d, text, unit};
use crate::names::edge_with_input;
use crate::palette::EdgeColour;
use crate::simplify;
use crate::style::{self, num, text_width, LABEL_SIZE, NEUTRAL_TEXT, SMALL_SIZE};

/// The part in the box `[x, y, w, h]`, its untouchable edges (`avoid`) marked.
pub(crate) fn part_panel(
    part: &Part,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    avoid: &[usize],
    panel: [f64; 4],
) -> Group {
    let n = part.len();
    let [panel_x, panel_y, panel_w, panel_h] = panel;
    let mut g = Group::new().set("class", "part").add(
        Rectangle::new()
            .set("x", num(panel_x))
            .set("y", num(panel_y))
            .set("width", num(panel_w))
            .set("height", num(panel_h))
            .set("rx", 6)
            .set("fill", "#fbfbfb")
            .set("stroke", "#bbbbbb")
            .set("stroke-width", 0.8),
    );
    g = g.add(text(
        panel_x + 10.0,
        panel_y + 18.0,
        &format!("part (input coordinates), {n} vertices"),
        LABEL_SIZE,
        "start",
    ));

    // Fit the outline into the panel, leaving room for labels; y up.
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in part.vertices() {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let pad = if labelled { 58.0 } else { 30.0 };
    let (ax, ay, aw, ah) = (
        panel_x + pad,
        panel_y + 26.0 + pad,
        panel_w - 2.0 * pad,
        panel_h - 26.0 - 2.0 * pad,
    );
    let s = (aw / (x1 - x0).max(1e-300)).min(ah / (y1 - y0).max(1e-300));
    let (cx, cy) = (ax + aw / 2.0, ay + ah / 2.0);
    let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let map = |p: [f64; 2]| [cx + (p[0] - mx) * s, cy - (p[1] - my) * s];
    let vs: Vec<[f64; 2]> = part.vertices().iter().map(|&p| map(p)).collect();

    let huge = n > simplify::HUGE;
    let mut outline = String::new();
    if huge {
        polygon_d(&mut outline, &simplify::polygon(&vs, simplify::TOL_PX));
    } else {
        polygon_d(&mut outline, &vs);
    }
    g = g.add(
        Path::new()
            .set("d", outline.clone())
            .set("fill", "#eeeeee")
            .set("stroke", "none"),
    );
    if huge {
        // One outline instead of one coloured line per (sub-pixel) edge.
        g = g.add(
            Path::new()
                .set("class", "part-outline")
                .set("d", outline)
                .set("fill", "none")
                .set("stroke", "#222222")
                .set("stroke-width", 1.6)
                .set("stroke-linejoin", "round"),
        );
    }
    // Outward normal of edge k on screen: the part is counter-clockwise in y-up coordinates, so
    // clockwise on screen (y down), where the outward side of direction (dx, dy) is (-dy, dx).
    let normal = |k: usize| {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        unit([a[1] - b[1], b[0] - a[0]])
    };
    for k in (0..n).filter(|_| !huge) {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        let (stroke, width) = if stable.contains(&k) {
            (colours[k].stroke.as_str(), 3.2)
        } else {
            ("#222222", 1.6)
        };
        g = g.add(
            Line::new()
                .set("class", "part-edge")
                .set("data-edge", format!("e{}", k + 1))
                .set("x1", num(a[0]))
                .set("y1", num(a[1]))
                .set("x2", num(b[0]))
                .set("y2", num(b[1]))
                .set("stroke", stroke)
                .set("stroke-width", width)
                .set("stroke-linecap", "round"),
        );
    }
    for &k in avoid {
        g = g.add(untouchable_mark(part, k, vs[k], vs[(k + 1) % n], 1.0));
    }
    for k in (0..n).filter(|&k| labelled || k == 0) {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        // Without per-vertex labels, e1's label also says where the numbering starts.
        let name = if labelled {
            format!("e{}", k + 1)
        } else {
            format!("e1 from V1 (input #{})", part.input_index(0))
        };
        let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        let (w, h) = (text_width(&name, LABEL_SIZE), LABEL_SIZE);
        let gap = if labelled { 5.0 } else { 12.0 };
        let c = pushed_out(mid, normal(k), gap, w, h);
        if !labelled {
            // A leader from the (short) edge to the side of the label box facing it.
            let (dx, dy) = (mid[0] - c[0], mid[1] - c[1]);
            let t = 1.0 / (dx.abs() / (w / 2.0 + 2.0)).max(dy.abs() / (h / 2.0 + 2.0));
            let mut d = String::new();
            segment_d(&mut d, mid, [c[0] + t * dx, c[1] + t * dy]);
            g = g.add(
                Path::new()
                    .set("d", d)
                    .set("stroke", "#555555")
                    .set("stroke-width", 0.8),
            );
        }
        let colour = if avoid.contains(&k) {
            style::UNTOUCHABLE_TEXT
        } else if stable.contains(&k) {
            colours[k].text.as_str()
        } else {
            NEUTRAL_TEXT
        };
        g = g.add(
            centred_text(c, &name, LABEL_SIZE)
                .set("class", "part-edge-label")
                .set("font-weight", "bold")
                .set("fill", colour),
        );
    }
    let mut dots = Group::new();
    if !labelled {
        let v = vs[0];
        dots = dots.add(
            Circle::new()
                .set("cx", num(v[0]))
                .set("cy", num(v[1]))
                .set("r", 2.4)
                .set("fill", "black"),
        );
    }
    for k in (0..n).filter(|_| labelled) {
        let v = vs[k];
        dots = dots.add(
            Circle::new()
                .set("cx", num(v[0]))
                .set("cy", num(v[1]))
                .set("r", 2.4)
                .set("fill", "black"),
        );
        // Vertex V_{k+1} joins e_k (before) and e_{k+1} (after).
        let u = unit({
            let (p, q) = (normal((k + n - 1) % n), normal(k));
            [p[0] + q[0], p[1] + q[1]]
        });
        let (name, input) = (
            format!("V{}", k + 1),
            format!("input #{}", part.input_index(k)),
        );
        let w = text_width(&name, LABEL_SIZE).max(text_width(&input, SMALL_SIZE));
        let h = LABEL_SIZE + SMALL_SIZE + 2.0;
        let c = pushed_out(v, u, 4.0, w, h);
        let top = c[1] - h / 2.0;
        g = g.add(
            Group::new()
                .set("class", "part-vertex-label")
                .add(text(
                    c[0],
                    top + LABEL_SIZE * 0.85,
                    &name,
                    LABEL_SIZE,
                    "middle",
                ))
                .add(
                    text(c[0], top + h - 1.0, &input, SMALL_SIZE, "middle").set("fill", "#666666"),
                ),
        );
    }
    g = g.add(dots);

    // The COF: a circled cross.
    let c = map(part.cof());
    let r = 5.0;
    let mut cross = String::new();
    segment_d(&mut cross, [c[0] - r, c[1]], [c[0] + r, c[1]]);
    segment_d(&mut cross, [c[0], c[1] - r], [c[0], c[1] + r]);
    g.add(
        Group::new()
            .set("class", "cof")
            .add(
                Circle::new()
                    .set("cx", num(c[0]))
                    .set("cy", num(c[1]))
                    .set("r", r)
                    .set("fill", "white")
                    .set("stroke", "black")
                    .set("stroke-width", 1.2),
            )
            .add(
                Path::new()
                    .set("d", cross)
                    .set("stroke", "black")
                    .set("stroke-width", 1.2),
            )
            .add(text(c[0] + 8.0, c[1] - 6.0, "COF", SMALL_SIZE, "start")),
    )
}

/// The mark of untouchable edge `k` drawn from `a` to `b` (screen), `scale` times the part
/// drawing's size: a wide pale band in the warning colour under a thick dashed line.
pub(crate) fn untouchable_mark(
    part: &Part,
    k: usize,
    a: [f64; 2],
    b: [f64; 2],
    scale: f64,
) -> Group {
    let line = || {
        Line::new()
            .set("x1", num(a[0]))
            .set("y1", num(a[1]))
            .set("x2", num(b[0]))
            .set("y2", num(b[1]))
    };
    Group::new()
        .set("class", "untouchable-edge")
        .set("data-edge", format!("e{}", Part::edge_label(k)))
        .add(Title::new(format!(
            "untouchable: {} (no finger may lie flat on it)",
            edge_with_input(part, k)
        )))
        .add(
            line()
                .set("stroke", style::UNTOUCHABLE_BAND)
                .set("stroke-width", num(9.0 * scale))
                .set("stroke-linecap", "round"),
        )
        .add(
            line()
                .set("stroke", style::UNTOUCHABLE)
                .set("stroke-width", num(3.4 * scale))
                .set(
                    "stroke-dasharray",
                    format!("{} {}", num(6.0 * scale), num(3.5 * scale)),
                )
                .set("stroke-linecap", "butt"),
        )
}
