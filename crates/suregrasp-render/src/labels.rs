//! Labels in and around the plot: each region's name, and the margin labels (`e_k` at the
//! right end of each edge-flat line, the vertex bands `V_i` on a bracket at the left).
//!
//! # Example
//!
//! ```ignore
//! // (crate-private)
//! let g = region_labels(part, diagram, &drawn, &palette, squeezing);
//! ```

use std::collections::HashSet;

use svg::node::element::{Group, Path, Rectangle};

use suregrasp_core::diagram::{Boundary, Diagram, Label, LabelledRegion};
use suregrasp_core::part::Part;
use suregrasp_core::push::bands;

use crate::draw::{centred_text, segment_d, text};
use crate::frame::{screen, x_of, y_of, PLOT_H, PLOT_W, SQ_AXIS_ROOM, X0, Y0};
use crate::layout;
use crate::names::label_name;
use crate::palette::{EdgeColour, Palette};
use crate::style::{
    num, text_width, EDGE_LINE_DOTS, LABEL_SIZE, NEUTRAL_TEXT, REGION_LABEL_SIZE,
    SMALL_REGION_LABEL_SIZE, WEDGED_LABEL_SIZE,
};

/// Each region's label, inside its largest polygon: clear of every drawn line if possible, else
/// clear of the boundaries, else just inside the polygon; left out when it does not fit.
pub(crate) fn region_labels(
    part: &Part,
    diagram: &Diagram,
    drawn: &[Boundary],
    palette: &Palette,
    squeezing: bool,
) -> Group {
    let mut g = Group::new().set("class", "region-labels");
    let boundary_segs: Vec<([f64; 2], [f64; 2])> = drawn
        .iter()
        .map(|b| (screen(b.from), screen(b.to)))
        .collect();
    let mut all_segs = boundary_segs.clone();
    for k in 0..part.len() {
        let y = y_of(part.xi(k));
        all_segs.push(([x_of(0.0), y], [x_of(180.0), y]));
    }
    for LabelledRegion { label, region, .. } in &diagram.regions {
        let name = label_name(*label);
        let polys = region.polygons();
        let Some(largest) = polys
            .iter()
            .max_by(|a, b| layout::area(a).abs().total_cmp(&layout::area(b).abs()))
        else {
            continue;
        };
        let pts: Vec<[f64; 2]> = largest.iter().map(|&p| screen(p)).collect();
        // Avoidance regions are named quietly (the hatch says it all); squeezing diagrams
        // try a smaller size before letting a label cross a line (their seek lines often run
        // through the middle of a narrow region).
        let wedged = matches!(label, Label::Wedged { .. });
        let sizes: &[f64] = match (wedged, squeezing) {
            (true, _) => &[WEDGED_LABEL_SIZE],
            (false, true) => &[REGION_LABEL_SIZE, SMALL_REGION_LABEL_SIZE],
            (false, false) => &[REGION_LABEL_SIZE],
        };
        // (Squeezing diagrams' heavy seek lines need a little more room.)
        let pad = if squeezing { 6.0 } else { 4.0 };
        let box_of = |size: f64| (text_width(&name, size) + 8.0, size + pad);
        let clear = sizes.iter().flat_map(|&size| {
            [all_segs.as_slice(), boundary_segs.as_slice()]
                .into_iter()
                .map(move |obstacles| (size, obstacles))
        });
        let crossing = sizes.iter().map(|&size| (size, &[][..]));
        let spot = clear.chain(crossing).find_map(|(size, obstacles)| {
            let (w, h) = box_of(size);
            layout::label_spot(&pts, obstacles, w, h)
                .filter(|&(_, fit)| fit >= 1.0)
                .map(|(c, _)| (c, size))
        });
        // No room: an unreadable label is worse than none.
        let Some((c, size)) = spot else {
            continue;
        };
        let colour = match label {
            Label::Edge { edge } => palette.edges[*edge].text.clone(),
            Label::Grasp { .. } => palette.grasp(*label).text,
            Label::Rolls | Label::Wedged { .. } => NEUTRAL_TEXT.to_string(),
        };
        g = g.add(
            centred_text(c, &name, size)
                .set("class", "region-label")
                .set("font-weight", if wedged { "normal" } else { "bold" })
                .set("fill", colour)
                .set("stroke", "white")
                .set("stroke-width", 3)
                .set("stroke-linejoin", "round")
                .set("paint-order", "stroke"),
        );
    }
    g
}

/// `e_k` at the right end of each edge-flat line and the vertex bands `V_i` on a bracket in the
/// left margin, spread apart where they would touch. On squeezing diagrams the `e_k` labels
/// sit past the phi2 numbers, each line continued to its label by a dotted extension (the
/// numbers, drawn later with a white halo, stay legible over it).
pub(crate) fn margin_labels(
    part: &Part,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    squeezing: bool,
) -> Group {
    let mut g = Group::new().set("class", "margin-labels");
    if !labelled {
        return g;
    }
    let n = part.len();
    let gap = LABEL_SIZE + 1.0;
    let (top, bottom) = (y_of(360.0) - 6.0, y_of(0.0) + 6.0);
    let mut leaders = String::new();

    // Right margin: e_k at phi = xi_k (e1 at 0 and at 360).
    let mut wanted: Vec<(f64, usize)> = (0..n).map(|k| (y_of(part.xi(k)), k)).collect();
    wanted.push((y_of(360.0), 0));
    let ys: Vec<f64> = wanted.iter().map(|w| w.0).collect();
    if let Some(placed) = layout::spread(&ys, gap, top, bottom) {
        let mut xr = x_of(180.0);
        if squeezing {
            let mut ext = String::new();
            for &(want, _) in &wanted {
                segment_d(&mut ext, [xr, want], [xr + SQ_AXIS_ROOM, want]);
            }
            g = g.add(
                Path::new()
                    .set("class", "edge-extension")
                    .set("d", ext)
                    .set("fill", "none")
                    .set("stroke", "#8a8a8a")
                    .set("stroke-width", 0.7)
                    .set("stroke-dasharray", EDGE_LINE_DOTS),
            );
            xr += SQ_AXIS_ROOM;
        }
        for (&(want, k), &y) in wanted.iter().zip(&placed) {
            let colour = if stable.contains(&k) {
                colours[k].text.as_str()
            } else {
                NEUTRAL_TEXT
            };
            segment_d(&mut leaders, [xr, want], [xr + 4.0, want]);
            segment_d(&mut leaders, [xr + 4.0, want], [xr + 8.0, y]);
            g = g.add(
                text(
                    xr + 10.0,
                    y + 0.35 * LABEL_SIZE,
                    &format!("e{}", k + 1),
                    LABEL_SIZE,
                    "start",
                )
                .set("class", "edge-label")
                .set("fill", colour),
            );
        }
    }

    // Left margin: the bands, on a bracket with ticks at the band ends.
    let bs = bands(part);
    let xb = X0 - 36.0;
    let mut bracket = String::new();
    segment_d(&mut bracket, [xb, y_of(0.0)], [xb, y_of(360.0)]);
    for b in &bs {
        segment_d(&mut bracket, [xb, y_of(b.lo)], [xb + 5.0, y_of(b.lo)]);
    }
    segment_d(&mut bracket, [xb, y_of(360.0)], [xb + 5.0, y_of(360.0)]);
    g = g.add(
        Path::new()
            .set("class", "band-bracket")
            .set("d", bracket)
            .set("fill", "none")
            .set("stroke", "#444")
            .set("stroke-width", 0.9),
    );
    let ys: Vec<f64> = bs.iter().map(|b| y_of(0.5 * (b.lo + b.hi))).collect();
    if let Some(placed) = layout::spread(&ys, gap, top, bottom) {
        for (b, (&want, &y)) in bs.iter().zip(ys.iter().zip(&placed)) {
            if (want - y).abs() > 0.5 {
                segment_d(&mut leaders, [xb, want], [xb - 4.0, y]);
            }
            g = g.add(
                text(
                    xb - 5.0,
                    y + 0.35 * LABEL_SIZE,
                    &format!("V{}", b.vertex + 1),
                    LABEL_SIZE,
                    "end",
                )
                .set("class", "band-label"),
            );
        }
    }
    g.add(
        Path::new()
            .set("d", leaders)
            .set("fill", "none")
            .set("stroke", "#555")
            .set("stroke-width", 0.7),
    )
}

/// "no guaranteed move" in an empty diagram (the paper's white space, all of it), in the
/// roomiest gap between the drawn lines (`drawn`, diagram coordinates).
pub(crate) fn empty_note(drawn: &[Boundary]) -> Group {
    let msg = "no guaranteed move";
    let size = 15.0;
    let (w, h) = (text_width(msg, size) + 20.0, size + 14.0);
    let frame = [
        [X0, Y0],
        [X0 + PLOT_W, Y0],
        [X0 + PLOT_W, Y0 + PLOT_H],
        [X0, Y0 + PLOT_H],
    ];
    let lines: Vec<([f64; 2], [f64; 2])> = drawn
        .iter()
        .map(|b| (screen(b.from), screen(b.to)))
        .collect();
    let c = layout::label_spot(&frame, &lines, w + 6.0, h + 6.0)
        .filter(|&(_, fit)| fit >= 1.0)
        .map_or([X0 + PLOT_W / 2.0, Y0 + PLOT_H / 2.0], |(c, _)| c);
    Group::new()
        .set("class", "empty-note")
        .add(
            Rectangle::new()
                .set("x", num(c[0] - w / 2.0))
                .set("y", num(c[1] - h / 2.0))
                .set("width", num(w))
                .set("height", num(h))
                .set("rx", 4)
                .set("fill", "white")
                .set("stroke", "#888888")
                .set("stroke-width", 0.8),
        )
        .add(
            centred_text(c, msg, size)
                .set("font-weight", "bold")
                .set("fill", NEUTRAL_TEXT),
        )
}
