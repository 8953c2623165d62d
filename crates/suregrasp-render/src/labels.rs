//! Labels in and around the plot: each region's name, and the margin labels (`e_k` at the
//! right end of each edge-flat line, the vertex bands `V_i` on a bracket at the left).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{grasp::seek_avoidance_diagram, part::Part};
//! let pts = [[0.0, 0.0], [12.0, 0.0], [14.0, 6.0], [6.0, 11.0], [-2.0, 5.0]];
//! let (pentagon, _) = Part::new("pentagon", &pts, Some([5.5, 4.0]), 0.3).unwrap();
//! let svg = suregrasp_render::diagram_svg(&pentagon, &seek_avoidance_diagram(&pentagon));
//! // Wide basins are named inside; the hairline ones in the callout column, by a leader.
//! assert!(svg.contains("class=\"region-label\" data-anchor="));
//! assert!(svg.contains("class=\"region-label callout\" data-anchor="));
//! assert!(svg.contains("class=\"leader\" data-anchor="));
//! ```

use std::collections::HashSet;

use svg::node::element::{Circle, Group, Path, Rectangle};

use suregrasp_core::diagram::{Boundary, Diagram, DiagramKind, Label};
use suregrasp_core::part::Part;
use suregrasp_core::push::bands;

use crate::draw::{centred_text, polyline_d, segment_d, text};
use crate::frame::{screen, x_of, y_of, PLOT_H, PLOT_W, SCALE, SQ_AXIS_ROOM, X0, Y0};
use crate::layout;
use crate::names::{label_name, visible};
use crate::palette::{EdgeColour, Palette};
use crate::style::{
    bold_width, num, text_width, EDGE_LINE_DOTS, LABEL_SIZE, MAX_LABELLED_FEATURES, NEUTRAL_TEXT,
    REGION_LABEL_SIZE, SMALL_REGION_LABEL_SIZE, SMALL_SIZE, WEDGED_LABEL_SIZE,
};

/// Region labels at this size or more are bold; the sizes tried inside a region, largest first.
const SIZES_PUSH: [f64; 2] = [REGION_LABEL_SIZE, SMALL_REGION_LABEL_SIZE];
const SIZES_SQUEEZE: [f64; 3] = [REGION_LABEL_SIZE, SMALL_REGION_LABEL_SIZE, 10.5];
const SIZES_WEDGED: [f64; 2] = [WEDGED_LABEL_SIZE, 10.5];
/// Size of a label in the callout column.
pub(crate) const CALLOUT_SIZE: f64 = 11.0;
/// Vertical distance between callouts.
const CALLOUT_GAP: f64 = CALLOUT_SIZE + 3.5;
/// The swatch before a callout's text, and the space after it.
const SWATCH: f64 = 10.0;
const SWATCH_GAP: f64 = 4.0;
/// A polygon other than a region's largest gets a label of its own when its area is at least
/// this share of the largest (or when its label fits inside it).
const SECOND_LABEL_SHARE: f64 = 0.25;
/// ... and at least this many square pixels.
const SECOND_LABEL_MIN_PX2: f64 = 60.0;

/// A label drawn inside its region.
struct Inside {
    name: String,
    /// Centre, screen.
    at: [f64; 2],
    size: f64,
    bold: bool,
    colour: String,
}

/// A label in the callout column right of the plot, joined by a leader line to an anchor
/// inside its region.
pub(crate) struct Callout {
    name: String,
    /// Where the leader ends, screen and diagram coordinates.
    anchor: [f64; 2],
    anchor_diagram: [f64; 2],
    colour: String,
    swatch: String,
    /// The text's centre line, once placed.
    y: f64,
}

/// Where every region's labels go: inside when they fit, else in the callout column.
pub(crate) struct RegionLabels {
    inside: Vec<Inside>,
    callouts: Vec<Callout>,
    /// Regions whose polygons are too many to call out (a note says how many).
    unplaced: usize,
}

/// Plan the labels of `diagram`'s regions. Every polygon of a region with area gets a label
/// inside it when one fits (clear of every drawn line if possible, else clear of the
/// boundaries, else crossing lines over a white halo), at the largest size that fits; the
/// region's largest polygon, and others of at least [`SECOND_LABEL_SHARE`] of its area, get a
/// callout when none fits. Parts with more than `MAX_LABELLED_FEATURES` edges get no callouts.
/// `keep_off` (screen segments of marks drawn over the plot) counts as boundaries.
pub(crate) fn plan_region_labels(
    part: &Part,
    diagram: &Diagram,
    drawn: &[Boundary],
    keep_off: &[([f64; 2], [f64; 2])],
    palette: &Palette,
    squeezing: bool,
) -> RegionLabels {
    // (The marks over the plot count as boundaries: a label drawn over them is hidden.)
    let boundary_segs: Vec<([f64; 2], [f64; 2])> = drawn
        .iter()
        .map(|b| (screen(b.from), screen(b.to)))
        .chain(keep_off.iter().copied())
        .collect();
    let mut all_segs = boundary_segs.clone();
    for k in 0..part.len() {
        let y = y_of(part.xi(k));
        all_segs.push(([x_of(0.0), y], [x_of(180.0), y]));
    }
    let callouts_allowed = part.len() <= MAX_LABELLED_FEATURES;
    let mut inside = Vec::new();
    let mut callouts = Vec::new();
    for r in diagram.regions.iter().filter(|r| visible(r)) {
        let label = r.label;
        let name = label_name(label);
        let wedged = matches!(label, Label::Wedged { .. });
        let sizes: &[f64] = match (wedged, squeezing) {
            (true, _) => &SIZES_WEDGED,
            (false, true) => &SIZES_SQUEEZE,
            (false, false) => &SIZES_PUSH,
        };
        // (Squeezing diagrams' heavy seek lines need a little more room.)
        let pad = if squeezing { 6.0 } else { 4.0 };
        let box_of = |size: f64| {
            let w = if wedged {
                text_width(&name, size)
            } else {
                bold_width(&name, size)
            };
            (w + 8.0, size + pad)
        };
        let (colour, swatch) = region_paint(palette, diagram, label);
        let polys: Vec<Vec<[f64; 2]>> = r
            .region
            .polygons()
            .iter()
            .map(|p| p.iter().map(|&q| screen(q)).collect())
            .collect();
        let areas: Vec<f64> = polys.iter().map(|p| layout::area(p).abs()).collect();
        let largest = areas.iter().copied().fold(0.0, f64::max);
        for (pts, &area) in polys.iter().zip(&areas) {
            // A label larger than the polygon's box cannot fit: those searches are skipped
            // (this keeps many-sided parts, with thousands of slivers, fast).
            let (bw, bh) = extent(pts);
            let fits_box = |size: f64| {
                let (w, h) = box_of(size);
                w <= bw && h <= bh
            };
            // The lines near the polygon, found once for all the searches below.
            let near = |segs: &[([f64; 2], [f64; 2])]| -> Vec<([f64; 2], [f64; 2])> {
                let b = bbox(pts);
                segs.iter()
                    .filter(|(a, c)| {
                        a[0].max(c[0]) >= b[0]
                            && a[0].min(c[0]) <= b[2]
                            && a[1].max(c[1]) >= b[1]
                            && a[1].min(c[1]) <= b[3]
                    })
                    .copied()
                    .collect()
            };
            let (near_all, near_boundaries) = (near(&all_segs), near(&boundary_segs));
            let clear = sizes.iter().filter(|&&s| fits_box(s)).flat_map(|&size| {
                [near_all.as_slice(), near_boundaries.as_slice()]
                    .into_iter()
                    .map(move |obstacles| (size, obstacles))
            });
            let crossing = sizes
                .iter()
                .filter(|&&s| fits_box(s))
                .map(|&size| (size, &[][..]));
            let spot = clear.chain(crossing).find_map(|(size, obstacles)| {
                let (w, h) = box_of(size);
                layout::label_spot(pts, obstacles, w, h)
                    .filter(|&(_, fit)| fit >= 1.0)
                    .map(|(c, _)| (c, size))
            });
            if let Some((at, size)) = spot {
                inside.push(Inside {
                    name: name.clone(),
                    at,
                    size,
                    bold: !wedged,
                    colour: colour.clone(),
                });
                continue;
            }
            let wanted = area >= largest
                || (area >= SECOND_LABEL_SHARE * largest && area >= SECOND_LABEL_MIN_PX2);
            if !(wanted && callouts_allowed) {
                continue;
            }
            // The anchor: the point deepest inside the polygon, clear of the drawn lines if
            // there is room for a dot.
            let anchor = layout::anchor_spot(pts, &near_all, 6.0, 6.0)
                .filter(|&(_, fit)| fit >= 1.0)
                .or_else(|| layout::anchor_spot(pts, &[], 1.0, 1.0));
            let Some((anchor, _)) = anchor else { continue };
            callouts.push(Callout {
                name: name.clone(),
                anchor,
                anchor_diagram: diagram_point(anchor),
                colour: colour.clone(),
                swatch: swatch.clone(),
                y: anchor[1],
            });
        }
    }
    // Stack the callouts at their anchors' heights, spread apart; if they cannot all fit
    // beside the plot, the ones for the smallest polygons are left out (and counted).
    let mut unplaced = 0;
    let (top, bottom) = (y_of(360.0) - 10.0, y_of(0.0) + 10.0);
    while !callouts.is_empty() {
        let ys: Vec<f64> = callouts.iter().map(|c| c.anchor[1]).collect();
        if let Some(placed) = layout::spread(&ys, CALLOUT_GAP, top, bottom) {
            for (c, y) in callouts.iter_mut().zip(placed) {
                c.y = y;
            }
            break;
        }
        callouts.pop();
        unplaced += 1;
    }
    RegionLabels {
        inside,
        callouts,
        unplaced,
    }
}

/// A polygon's bounding box `[x0, y0, x1, y1]`.
fn bbox(pts: &[[f64; 2]]) -> [f64; 4] {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in pts {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    [x0, y0, x1, y1]
}

/// Width and height of a polygon's bounding box.
fn extent(pts: &[[f64; 2]]) -> (f64, f64) {
    let b = bbox(pts);
    ((b[2] - b[0]).max(0.0), (b[3] - b[1]).max(0.0))
}

/// `(delta, phi)` of a screen point of the plot.
fn diagram_point(p: [f64; 2]) -> [f64; 2] {
    [(p[0] - X0) / SCALE, (Y0 + PLOT_H - p[1]) / SCALE]
}

/// The text colour and the fill of a region's label and swatch.
fn region_paint(palette: &Palette, diagram: &Diagram, label: Label) -> (String, String) {
    match label {
        Label::Edge { edge } => {
            let c = &palette.edges[edge];
            (c.text.clone(), c.fill.clone())
        }
        Label::Grasp { .. } => {
            let c = palette.grasp(label);
            let fill = if diagram.kind == DiagramKind::SeekAvoidance {
                c.light
            } else {
                c.fill
            };
            (c.text, fill)
        }
        Label::Rolls => (NEUTRAL_TEXT.to_string(), "url(#sg-rolls-hatch)".to_string()),
        Label::Wedged { .. } => (NEUTRAL_TEXT.to_string(), "url(#sg-avoid-hatch)".to_string()),
    }
}

impl RegionLabels {
    /// Whether any label goes to the callout column.
    pub(crate) fn has_callouts(&self) -> bool {
        !self.callouts.is_empty() || self.unplaced > 0
    }

    /// The width the callout column needs (0 without callouts).
    pub(crate) fn column_width(&self) -> f64 {
        let text = self
            .callouts
            .iter()
            .map(|c| bold_width(&c.name, CALLOUT_SIZE))
            .fold(0.0, f64::max);
        let note = if self.unplaced > 0 {
            text_width(&self.unplaced_note(), SMALL_SIZE)
        } else {
            0.0
        };
        if self.has_callouts() {
            (SWATCH + SWATCH_GAP + text).max(note) + 12.0
        } else {
            0.0
        }
    }

    fn unplaced_note(&self) -> String {
        format!("{} more not labelled", self.unplaced)
    }

    /// The labels inside the regions (class `region-label`, each with `data-label` and
    /// `data-anchor`, its centre in diagram coordinates).
    pub(crate) fn inside(&self) -> Group {
        let mut g = Group::new().set("class", "region-labels");
        for l in &self.inside {
            let [delta, phi] = diagram_point(l.at);
            g = g.add(
                haloed(centred_text(l.at, &l.name, l.size))
                    .set("class", "region-label")
                    .set("data-label", l.name.clone())
                    .set("data-anchor", format!("{delta} {phi}"))
                    .set("font-weight", if l.bold { "bold" } else { "normal" })
                    .set("fill", l.colour.clone()),
            );
        }
        g
    }

    /// The leader lines with their anchor dots (drawn beneath the axes and margin labels,
    /// whose white halos keep them legible where a leader passes).
    pub(crate) fn leaders(&self, column_x: f64) -> Group {
        let mut g = Group::new().set("class", "region-leaders");
        let xr = x_of(180.0);
        for c in &self.callouts {
            let [delta, phi] = c.anchor_diagram;
            let mut d = String::new();
            // From the label: across the margin at its height, then straight to the anchor.
            polyline_d(&mut d, &[[column_x - 3.0, c.y], [xr + 6.0, c.y], c.anchor]);
            g = g.add(
                Group::new()
                    .set("class", "leader")
                    .set("data-label", c.name.clone())
                    .set("data-anchor", format!("{delta} {phi}"))
                    .add(
                        Path::new()
                            .set("class", "leader-line")
                            .set("d", d)
                            .set("fill", "none")
                            .set("stroke", c.colour.clone())
                            .set("stroke-width", 0.9)
                            .set("stroke-linejoin", "round"),
                    )
                    .add(
                        Circle::new()
                            .set("class", "leader-anchor")
                            .set("cx", num(c.anchor[0]))
                            .set("cy", num(c.anchor[1]))
                            .set("r", 2.3)
                            .set("fill", c.colour.clone())
                            .set("stroke", "white")
                            .set("stroke-width", 0.9),
                    ),
            );
        }
        g
    }

    /// The callout column at `column_x`: a swatch of the region's fill and its name per
    /// callout (class `region-label callout`, with `data-label` and `data-anchor`, the leader's
    /// end in diagram coordinates), and a note on any left out.
    pub(crate) fn column(&self, column_x: f64) -> Group {
        let mut g = Group::new().set("class", "callouts");
        for c in &self.callouts {
            let [delta, phi] = c.anchor_diagram;
            g = g
                .add(
                    Rectangle::new()
                        .set("class", "callout-swatch")
                        .set("x", num(column_x))
                        .set("y", num(c.y - SWATCH / 2.0))
                        .set("width", SWATCH)
                        .set("height", SWATCH)
                        .set("fill", c.swatch.clone())
                        .set("stroke", c.colour.clone())
                        .set("stroke-width", 0.7),
                )
                .add(
                    text(
                        column_x + SWATCH + SWATCH_GAP,
                        c.y + 0.35 * CALLOUT_SIZE,
                        &c.name,
                        CALLOUT_SIZE,
                        "start",
                    )
                    .set("class", "region-label callout")
                    .set("data-label", c.name.clone())
                    .set("data-anchor", format!("{delta} {phi}"))
                    .set("font-weight", "bold")
                    .set("fill", c.colour.clone()),
                );
        }
        if self.unplaced > 0 {
            g = g.add(
                text(
                    column_x,
                    y_of(0.0) + 26.0,
                    &self.unplaced_note(),
                    SMALL_SIZE,
                    "start",
                )
                .set("class", "callout-note")
                .set("fill", "#555555"),
            );
        }
        g
    }
}

/// A text with a white halo, legible over lines and fills.
pub(crate) fn haloed(t: svg::node::element::Text) -> svg::node::element::Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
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
