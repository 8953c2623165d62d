//! The part drawing beside the diagram: the outline in the user's coordinates, scaled to fit,
//! its edges `e_k` in their regions' colours, its vertices `V_i` with the user's input index,
//! the centre of friction as a circled cross (with the region it may lie in, when only that
//! is known), and untouchable edges marked.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! assert_eq!(svg.matches("class=\"part-vertex-label\"").count(), 3);
//! assert_eq!(svg.matches("class=\"part-edge-label\"").count(), 3);
//! assert!(svg.contains("input #2") && svg.contains("class=\"cof\""));
//! ```

use std::collections::HashSet;

use svg::node::element::{Circle, Group, Line, Path, Rectangle, Title};

use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::Part;

use crate::draw::{boxed_text, polygon_d, segment_d, text, text_box, unit};
use crate::fonts::{ASCENT_EM, DESCENT_EM};
use crate::layout::{inside, Placer};
use crate::names::edge_with_input;
use crate::outline::Outline;
use crate::palette::EdgeColour;
use crate::simplify;
use crate::style::{self, bold_width, num, text_width, LABEL_SIZE, NEUTRAL_TEXT, SMALL_SIZE};

/// The part in the box `[x, y, w, h]`, its untouchable edges (`avoid`) marked. `outline` is
/// the part's outline ([`Outline`]: the user's, when given, with the hull dashed where they
/// differ).
///
/// Labels are placed greedily ([`Placer`]): edges first (`e_k`, outward along the normal), then
/// vertices (`V_i` over `input #i`, outward along the bisector), the COF, and the input
/// indices of the outline's vertices inside the hull; each takes the first free spot near
/// its feature, clear of the other labels and of every drawn line. If a vertex or edge label
/// finds no spot, the drawing is redone larger or smaller (three more tries) and the attempt
/// missing the fewest is kept; what still finds no spot is left out rather than drawn over
/// another. A COF region (`cof_region`, not a point) is drawn under the COF's mark, and the
/// labels keep off its outline.
#[allow(clippy::too_many_arguments)]
pub(crate) fn part_panel(
    part: &Part,
    outline: &Outline,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    avoid: &[usize],
    cof_region: Option<&CofRegion>,
    panel: [f64; 4],
) -> Group {
    let pads: &[f64] = if labelled {
        &[58.0, 72.0, 46.0, 90.0]
    } else {
        &[30.0, 44.0]
    };
    let mut best: Option<(Group, usize)> = None;
    for &pad in pads {
        let (g, missing) = drawing(
            part, outline, colours, stable, labelled, avoid, cof_region, panel, pad,
        );
        if missing == 0 {
            return g;
        }
        if best.as_ref().is_none_or(|(_, m)| missing < *m) {
            best = Some((g, missing));
        }
    }
    best.map_or_else(Group::new, |(g, _)| g)
}

/// Vertex labels: the name's size and the input index's, and the space between the lines.
const INPUT_SIZE: f64 = SMALL_SIZE;
const LINE_GAP: f64 = 2.0;

/// One attempt at the part drawing with `pad` px around the outline; also says how many vertex
/// and edge labels found no spot.
#[allow(clippy::too_many_arguments)]
fn drawing(
    part: &Part,
    outline: &Outline,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    avoid: &[usize],
    cof_region: Option<&CofRegion>,
    panel: [f64; 4],
    pad: f64,
) -> (Group, usize) {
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
    let vertices = outline.input.as_ref().map_or(n, Vec::len);
    let header = format!("part (input coordinates), {vertices} vertices");
    let (hx, hy) = (panel_x + 10.0, panel_y + 18.0);
    g = g.add(text(hx, hy, &header, LABEL_SIZE, "start"));
    let region = cof_region.and_then(RegionShape::new);
    let mut notes = Vec::new();
    if outline.input.is_some() {
        notes.push("dashed: hull edges over a notch (fingers touch the hull)");
    }
    if region.is_some() {
        notes.push("purple: where the COF may be (guaranteed for all of it)");
    }
    let note_h = NOTE_LINE * notes.len() as f64;

    // Fit the outline into the panel, leaving room for labels; y up.
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    let region_points = region.as_ref().map(RegionShape::extent).unwrap_or_default();
    for p in outline
        .hull
        .iter()
        .chain(outline.input.iter().flatten())
        .chain(&region_points)
    {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let (ax, ay, aw, ah) = (
        panel_x + pad,
        panel_y + 26.0 + pad,
        (panel_w - 2.0 * pad).max(10.0),
        (panel_h - 26.0 - note_h - 2.0 * pad).max(10.0),
    );
    let s = (aw / (x1 - x0).max(1e-300)).min(ah / (y1 - y0).max(1e-300));
    let (cx, cy) = (ax + aw / 2.0, ay + ah / 2.0);
    let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let map = |p: [f64; 2]| [cx + (p[0] - mx) * s, cy - (p[1] - my) * s];
    let screen = outline.map(map);
    let vs = &screen.hull;

    let huge = n > simplify::HUGE;
    let mut fill = String::new();
    if huge {
        polygon_d(
            &mut fill,
            &simplify::polygon(screen.filled(), simplify::TOL_PX),
        );
    } else {
        polygon_d(&mut fill, screen.filled());
    }
    g = g.add(
        Path::new()
            .set("d", fill.clone())
            .set("fill", "#eeeeee")
            .set("fill-rule", "evenodd")
            .set("stroke", "none"),
    );
    if let Some(input) = &screen.input {
        // The user's outline, the notch included.
        let mut d = String::new();
        polygon_d(&mut d, input);
        g = g.add(
            Path::new()
                .set("class", "input-outline")
                .set("d", d)
                .set("fill", "none")
                .set("stroke", "#222222")
                .set("stroke-width", 1.4)
                .set("stroke-linejoin", "round"),
        );
    }
    if huge {
        // One outline instead of one coloured line per (sub-pixel) edge.
        g = g.add(
            Path::new()
                .set("class", "part-outline")
                .set("d", fill)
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
        let bridge = screen.hull_only[k];
        let (stroke, width) = match (stable.contains(&k), bridge) {
            (true, _) => (colours[k].stroke.as_str(), 3.2),
            (false, false) => ("#222222", 1.6),
            (false, true) => ("#777777", 1.4),
        };
        let mut line = Line::new()
            .set(
                "class",
                if bridge {
                    "part-edge hull-only"
                } else {
                    "part-edge"
                },
            )
            .set("data-edge", format!("e{}", k + 1))
            .set("x1", num(a[0]))
            .set("y1", num(a[1]))
            .set("x2", num(b[0]))
            .set("y2", num(b[1]))
            .set("stroke", stroke)
            .set("stroke-width", width)
            .set("stroke-linecap", "round");
        if bridge {
            line = line
                .set("stroke-dasharray", "6 4")
                .set("stroke-linecap", "butt");
        }
        g = g.add(line);
    }
    for &k in avoid {
        g = g.add(untouchable_mark(part, k, vs[k], vs[(k + 1) % n], 1.0));
    }
    // The COF region over the part and under the COF's mark; its outline as segments the
    // labels keep off.
    let mut segments = screen.segments();
    if let Some(region) = &region {
        let (mark, ring) = region.drawn(map, s);
        g = g.add(mark);
        segments.extend((0..ring.len()).map(|i| (ring[i], ring[(i + 1) % ring.len()])));
    }

    // Labels: the placer keeps them inside the panel, off the drawn lines, off the part and
    // off each other.
    let inner = [
        panel_x + 4.0,
        panel_y + 24.0,
        panel_x + panel_w - 4.0,
        panel_y + panel_h - 4.0 - note_h,
    ];
    let mut placer = Placer::new(inner, segments, vec![screen.filled().to_vec()]);
    placer.block(text_box(hx, hy, &header, LABEL_SIZE, "start", false));
    let c = map(part.cof());
    let r = 5.0;
    placer.block([
        c[0] - r - 1.0,
        c[1] - r - 1.0,
        c[0] + r + 1.0,
        c[1] + r + 1.0,
    ]);
    let dot = |v: [f64; 2]| [v[0] - 3.0, v[1] - 3.0, v[0] + 3.0, v[1] + 3.0];
    for &v in vs.iter().filter(|_| !huge) {
        placer.block(dot(v));
    }
    let mut missing = 0;
    let mut dots = Group::new();
    let mut labels = Group::new();
    for k in (0..n).filter(|&k| labelled || k == 0) {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        // Without per-vertex labels, e1's label also says where the numbering starts.
        let name = if labelled {
            format!("e{}", k + 1)
        } else {
            format!("e1 from V1 (input #{})", part.input_index(0))
        };
        let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        let (w, h) = (
            bold_width(&name, LABEL_SIZE),
            (ASCENT_EM + DESCENT_EM) * LABEL_SIZE,
        );
        let gap = if labelled { 4.0 } else { 12.0 };
        let Some(c) = placer.place(mid, normal(k), gap, w, h) else {
            missing += 1;
            continue;
        };
        if !labelled {
            // A leader from the (short) edge to the side of the label box facing it.
            let (dx, dy) = (mid[0] - c[0], mid[1] - c[1]);
            let t = 1.0 / (dx.abs() / (w / 2.0 + 2.0)).max(dy.abs() / (h / 2.0 + 2.0));
            let mut d = String::new();
            segment_d(&mut d, mid, [c[0] + t * dx, c[1] + t * dy]);
            labels = labels.add(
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
        labels = labels.add(
            boxed_text(c, &name, LABEL_SIZE)
                .set("class", "part-edge-label")
                .set("font-weight", "bold")
                .set("fill", colour),
        );
    }

    for k in (0..n).filter(|&k| labelled || k == 0) {
        let v = vs[k];
        dots = dots.add(
            Circle::new()
                .set("cx", num(v[0]))
                .set("cy", num(v[1]))
                .set("r", 2.4)
                .set("fill", "black"),
        );
        if !labelled {
            continue;
        }
        // Vertex V_{k+1} joins e_k (before) and e_{k+1} (after).
        let u = unit({
            let (p, q) = (normal((k + n - 1) % n), normal(k));
            [p[0] + q[0], p[1] + q[1]]
        });
        let (name, input) = (
            format!("V{}", k + 1),
            format!("input #{}", part.input_index(k)),
        );
        let w = text_width(&name, LABEL_SIZE).max(text_width(&input, INPUT_SIZE));
        let h = (ASCENT_EM + DESCENT_EM) * (LABEL_SIZE + INPUT_SIZE) + LINE_GAP;
        let Some(c) = placer.place(v, u, 3.0, w, h) else {
            missing += 1;
            continue;
        };
        let top = c[1] - h / 2.0;
        let second =
            top + (ASCENT_EM + DESCENT_EM) * LABEL_SIZE + LINE_GAP + ASCENT_EM * INPUT_SIZE;
        labels = labels.add(
            Group::new()
                .set("class", "part-vertex-label")
                .add(text(
                    c[0],
                    top + ASCENT_EM * LABEL_SIZE,
                    &name,
                    LABEL_SIZE,
                    "middle",
                ))
                .add(text(c[0], second, &input, INPUT_SIZE, "middle").set("fill", "#666666")),
        );
    }
    // The COF: a circled cross, named up and to the right if there is room.
    let mut cross = String::new();
    segment_d(&mut cross, [c[0] - r, c[1]], [c[0] + r, c[1]]);
    segment_d(&mut cross, [c[0], c[1] - r], [c[0], c[1] + r]);
    let mut cof = Group::new()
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
        );
    let (w, h) = (
        text_width("COF", SMALL_SIZE),
        (ASCENT_EM + DESCENT_EM) * SMALL_SIZE,
    );
    if let Some(at) = placer.place_on_part(c, unit([1.0, -0.8]), r + 1.0, w, h) {
        cof = cof.add(boxed_text(at, "COF", SMALL_SIZE).set("class", "cof-label"));
    }

    // The outline's vertices inside the hull, by input index (small, grey; left out where
    // there is no room).
    if labelled {
        if let Some(input) = &screen.input {
            let m = input.len();
            for &i in &screen.inner {
                let (p, q) = (input[(i + m - 1) % m], input[(i + 1) % m]);
                let v = input[i];
                // Away from the part's material: against the mean of the two edge directions.
                let u = unit([2.0 * v[0] - p[0] - q[0], 2.0 * v[1] - p[1] - q[1]]);
                let u = if inside(screen.filled(), [v[0] + 4.0 * u[0], v[1] + 4.0 * u[1]]) {
                    [-u[0], -u[1]]
                } else {
                    u
                };
                dots = dots.add(
                    Circle::new()
                        .set("cx", num(v[0]))
                        .set("cy", num(v[1]))
                        .set("r", 1.8)
                        .set("fill", "#555555"),
                );
                let name = format!("#{i}");
                let (w, h) = (
                    text_width(&name, INPUT_SIZE),
                    (ASCENT_EM + DESCENT_EM) * INPUT_SIZE,
                );
                if let Some(at) = placer.place(v, u, 3.0, w, h) {
                    labels = labels.add(
                        boxed_text(at, &name, INPUT_SIZE)
                            .set("class", "part-inner-label")
                            .set("fill", "#666666"),
                    );
                }
            }
        }
    }
    for (i, note) in notes.iter().enumerate() {
        let up = NOTE_LINE * (notes.len() - 1 - i) as f64;
        let class = if note.starts_with("dashed") {
            "outline-note"
        } else {
            "cof-region-note"
        };
        g = g.add(
            text(
                panel_x + 10.0,
                panel_y + panel_h - 8.0 - up,
                note,
                SMALL_SIZE,
                "start",
            )
            .set("class", class)
            .set("fill", "#555555"),
        );
    }
    (g.add(dots).add(labels).add(cof), missing)
}

/// The height of one note line under the part, px.
const NOTE_LINE: f64 = 14.0;

/// The colour of a COF region: Paul Tol's purple (bright scheme), apart from the light
/// palette's edge colours and from the untouchable edges' warning colour.
const COF_REGION: &str = "#aa3377";

/// A COF region that is more than a point, in the part's coordinates.
enum RegionShape {
    Disk { center: [f64; 2], radius: f64 },
    Polygon(Vec<[f64; 2]>),
}

impl RegionShape {
    /// The region of `r`, or `None` for a point (or a disk of radius 0: the COF alone).
    fn new(r: &CofRegion) -> Option<RegionShape> {
        match r {
            CofRegion::Point => None,
            // (A radius of 0, or NaN, is no region; validation refuses NaN before this.)
            CofRegion::Disk { radius, .. }
                if radius.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) =>
            {
                None
            }
            CofRegion::Disk { center, radius } => Some(RegionShape::Disk {
                center: *center,
                radius: *radius,
            }),
            CofRegion::Polygon { vertices } => Some(RegionShape::Polygon(vertices.clone())),
        }
    }

    /// Points whose box holds the region (for fitting the drawing).
    fn extent(&self) -> Vec<[f64; 2]> {
        match self {
            RegionShape::Disk {
                center: c,
                radius: r,
            } => {
                vec![[c[0] - r, c[1] - r], [c[0] + r, c[1] + r]]
            }
            RegionShape::Polygon(v) => v.clone(),
        }
    }

    /// The region drawn on screen (`map`: part to screen, `scale` px per part unit) and its
    /// outline as a ring of screen points (a disk as a 48-gon).
    fn drawn(&self, map: impl Fn([f64; 2]) -> [f64; 2], scale: f64) -> (Group, Vec<[f64; 2]>) {
        let g = Group::new().set("class", "cof-region");
        match self {
            RegionShape::Disk { center, radius } => {
                let (c, r) = (map(*center), radius * scale);
                let ring = (0..48)
                    .map(|i| {
                        let (sn, cs) = (f64::from(i) * std::f64::consts::TAU / 48.0).sin_cos();
                        [c[0] + r * cs, c[1] + r * sn]
                    })
                    .collect();
                let mark = Circle::new()
                    .set("cx", num(c[0]))
                    .set("cy", num(c[1]))
                    .set("r", num(r));
                (g.set("data-kind", "disk").add(region_style(mark)), ring)
            }
            RegionShape::Polygon(v) => {
                let ring: Vec<[f64; 2]> = v.iter().map(|&p| map(p)).collect();
                let mut d = String::new();
                polygon_d(&mut d, &ring);
                let mark = Path::new().set("d", d);
                (g.set("data-kind", "polygon").add(region_style(mark)), ring)
            }
        }
    }
}

/// A COF region's fill and outline.
fn region_style<T: svg::Node>(mut e: T) -> T {
    e.assign("fill", COF_REGION);
    e.assign("fill-opacity", 0.18);
    e.assign("stroke", COF_REGION);
    e.assign("stroke-width", 1.3);
    e.assign("stroke-linejoin", "round");
    e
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
