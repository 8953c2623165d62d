//! The final configurations of a squeezing diagram's grasps (Figures 42, 44-46, 58): one
//! sketch per grasp, the part between the two fingers (thick bars; plane #1 below, its
//! direction `e1` turned clockwise by the grasp's `phi1`, the part on its left; plane #2
//! above), the two contact features in the grasp's colour, labelled like the regions.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::grasp::squeeze_grasp(&tri));
//! assert_eq!(svg.matches("class=\"grasp-sketch\"").count(), 2);
//! assert!(svg.contains("class=\"grasp-sketch\" data-label=\"(e1,V3)\""));
//! ```

use svg::node::element::{Circle, Group, Line, Path, Rectangle, Title};

use suregrasp_core::diagram::{Diagram, Label};
use suregrasp_core::feature::Feature;
use suregrasp_core::numeric::rotate_cw;
use suregrasp_core::part::Part;

use crate::draw::{polygon_d, text};
use crate::names::{feature_name, final_phi, label_name, visible};
use crate::outline::Outline;
use crate::palette::{EdgeColour, Palette};
use crate::part_panel::untouchable_mark;
use crate::simplify;
use crate::style::{self, num, text_width, LABEL_SIZE};

/// More grasps than this get no sketches (they would be too small to read).
const MAX_SKETCHES: usize = 24;
/// Thickness of a finger in the sketches.
pub(crate) const FINGER_W: f64 = 5.0;
/// Size of the contact features' names in the sketches.
const CONTACT_LABEL_SIZE: f64 = 9.5;

/// One grasp to sketch.
struct Grasp {
    label: Label,
    plane1: Feature,
    plane2: Feature,
    phi: f64,
    colour: EdgeColour,
}

/// The distinct grasps of `diagram` that have a region with area, in the order of the part's
/// seek lines.
fn grasps(diagram: &Diagram, palette: &Palette) -> Vec<Grasp> {
    let mut out: Vec<(usize, Grasp)> = Vec::new();
    for r in diagram.regions.iter().filter(|r| visible(r)) {
        let Label::Grasp { plane1, plane2 } = r.label else {
            continue;
        };
        let Some(phi) = final_phi(r) else { continue };
        if out.iter().any(|(_, g)| g.label == r.label) {
            continue;
        }
        let order = palette.grasp_index(r.label).unwrap_or(usize::MAX);
        out.push((
            order,
            Grasp {
                label: r.label,
                plane1,
                plane2,
                phi,
                colour: palette.grasp(r.label),
            },
        ));
    }
    out.sort_by_key(|(k, _)| *k);
    out.into_iter().map(|(_, g)| g).collect()
}

/// The final configurations of the diagram's grasps, in a grid below the part drawing: `at`
/// is `[x, top, width]`. Returns the group and the bottom of what it drew.
pub(crate) fn sketches(
    part: &Part,
    outline: &Outline,
    diagram: &Diagram,
    palette: &Palette,
    avoid: &[usize],
    at: [f64; 3],
) -> (Group, f64) {
    let [x, top, w] = at;
    let gs = grasps(diagram, palette);
    let mut g = Group::new().set("class", "final-configurations");
    if gs.is_empty() {
        return (g, top);
    }
    g = g.add(
        text(
            x + 2.0,
            top + 12.0,
            "final configurations (plane #1 below, #2 above)",
            LABEL_SIZE,
            "start",
        )
        .set("class", "sketches-title"),
    );
    let top = top + 20.0;
    if gs.len() > MAX_SKETCHES {
        let note = format!("{} grasps: too many to sketch", gs.len());
        g = g.add(text(x + 2.0, top + 12.0, &note, 10.5, "start").set("fill", "#444444"));
        return (g, top + 16.0);
    }
    let cols = match gs.len() {
        0..=4 => 2,
        5..=9 => 3,
        _ => 4,
    };
    let gap = 8.0;
    let cw = (w - gap * (cols - 1) as f64) / cols as f64;
    let ch = (cw * 0.78).clamp(86.0, 130.0);
    let mut bottom = top;
    for (i, gr) in gs.iter().enumerate() {
        let (r, c) = (i / cols, i % cols);
        let cell = [
            x + c as f64 * (cw + gap),
            top + r as f64 * (ch + gap),
            cw,
            ch,
        ];
        bottom = bottom.max(cell[1] + ch);
        g = g.add(sketch(part, outline, gr, avoid, cell));
    }
    (g, bottom)
}

/// One final configuration in the cell `[x, y, w, h]`: the part in the grasp's orientation
/// between the two fingers, with its contact features highlighted and its untouchable edges
/// (`avoid`) marked.
fn sketch(part: &Part, outline: &Outline, gr: &Grasp, avoid: &[usize], cell: [f64; 4]) -> Group {
    let [x, y, w, h] = cell;
    let name = label_name(gr.label);
    let mut g = Group::new()
        .set("class", "grasp-sketch")
        .set("data-label", name.clone())
        .add(Title::new(format!(
            "{name}: {} on plane #1, {} on plane #2, φ₁ = {:.2}°",
            feature_name(gr.plane1),
            feature_name(gr.plane2),
            gr.phi
        )))
        .add(
            Rectangle::new()
                .set("class", "sketch-cell")
                .set("x", num(x))
                .set("y", num(y))
                .set("width", num(w))
                .set("height", num(h))
                .set("rx", 5)
                .set("fill", gr.colour.light.clone())
                .set("stroke", gr.colour.stroke.clone())
                .set("stroke-width", 1.0),
        )
        .add(
            text(x + 6.0, y + 14.0, &name, 11.5, "start")
                .set("class", "sketch-label")
                .set("font-weight", "bold")
                .set("fill", gr.colour.text.clone()),
        )
        .add(
            text(
                x + w / 2.0,
                y + h - 5.0,
                &format!("φ₁ = {}°", num(gr.phi)),
                9.0,
                "middle",
            )
            .set("fill", "#555555"),
        );

    // The grasp's frame: the planes' direction d (e1 turned clockwise by phi) and the normal n
    // into the part (the part lies to the plane's left); (u, v) = (p.d, p.n).
    let e1 = [
        part.vertex(1)[0] - part.vertex(0)[0],
        part.vertex(1)[1] - part.vertex(0)[1],
    ];
    let d = rotate_cw(e1, gr.phi);
    let nrm = [-d[1], d[0]];
    let frame = |p: [f64; 2]| [p[0] * d[0] + p[1] * d[1], p[0] * nrm[0] + p[1] * nrm[1]];
    let uv: Vec<[f64; 2]> = part.vertices().iter().map(|&p| frame(p)).collect();
    let (mut u0, mut u1, mut v0, mut v1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in &uv {
        u0 = u0.min(p[0]);
        u1 = u1.max(p[0]);
        v0 = v0.min(p[1]);
        v1 = v1.max(p[1]);
    }
    // Room: the label row above, phi below; the contact features' names left of the fingers,
    // "#1" / "#2" right of them. The fingers run across the whole sketch (they are planes);
    // the part fits in the middle 80%.
    let names = [feature_name(gr.plane1), feature_name(gr.plane2)];
    let name_w = names
        .iter()
        .map(|t| text_width(t, CONTACT_LABEL_SIZE))
        .fold(0.0, f64::max);
    let (fx0, fx1) = (x + 8.0 + name_w + 3.0, x + w - 6.0 - 14.0);
    let (ay0, ay1) = (y + 22.0 + FINGER_W, y + h - 17.0 - FINGER_W);
    let s = (0.8 * (fx1 - fx0) / (u1 - u0).max(1e-300)).min((ay1 - ay0) / (v1 - v0).max(1e-300));
    let (cx, cy) = (0.5 * (fx0 + fx1), 0.5 * (ay0 + ay1));
    let (um, vm) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
    let map = |p: [f64; 2]| [cx + (p[0] - um) * s, cy - (p[1] - vm) * s];
    let pts: Vec<[f64; 2]> = uv.iter().map(|&p| map(p)).collect();
    let (y_plane1, y_plane2) = (map([um, v0])[1], map([um, v1])[1]);

    // The fingers: plane #1 below the part, plane #2 above, touching it; each tagged with its
    // number on the right and the feature it touches on the left.
    for (plane, y_top) in [(1, y_plane1), (2, y_plane2 - FINGER_W)] {
        let mid = y_top + FINGER_W / 2.0 + 0.35 * CONTACT_LABEL_SIZE;
        g = g
            .add(
                Rectangle::new()
                    .set("class", "finger")
                    .set("data-plane", plane)
                    .set("x", num(fx0))
                    .set("y", num(y_top))
                    .set("width", num(fx1 - fx0))
                    .set("height", num(FINGER_W))
                    .set("fill", style::FINGER),
            )
            .add(text(fx1 + 2.5, mid, &format!("#{plane}"), 8.5, "start").set("fill", "#555555"))
            .add(
                text(fx0 - 3.0, mid, &names[plane - 1], CONTACT_LABEL_SIZE, "end")
                    .set("class", "contact-label")
                    .set("font-weight", "bold")
                    .set("fill", gr.colour.text.clone()),
            );
    }
    let mut hull = String::new();
    if pts.len() > simplify::HUGE {
        polygon_d(&mut hull, &simplify::polygon(&pts, simplify::TOL_PX));
    } else {
        polygon_d(&mut hull, &pts);
    }
    let part_path = Path::new()
        .set("class", "sketch-part")
        .set("d", hull)
        .set("stroke-linejoin", "round");
    if let Some(input) = &outline.input {
        // The real outline filled, the hull (where the fingers touch) dashed over the notch.
        let mut d = String::new();
        let input: Vec<[f64; 2]> = input.iter().map(|&p| map(frame(p))).collect();
        polygon_d(&mut d, &input);
        g = g
            .add(
                Path::new()
                    .set("class", "sketch-outline")
                    .set("d", d)
                    .set("fill", "#e9e9e9")
                    .set("stroke", "#222222")
                    .set("stroke-width", 1.1)
                    .set("stroke-linejoin", "round"),
            )
            .add(
                part_path
                    .set("fill", "none")
                    .set("stroke", "#777777")
                    .set("stroke-width", 0.9)
                    .set("stroke-dasharray", "4 3"),
            );
    } else {
        g = g.add(
            part_path
                .set("fill", "#e9e9e9")
                .set("stroke", "#222222")
                .set("stroke-width", 1.1),
        );
    }
    let n = pts.len();
    for &k in avoid {
        g = g.add(untouchable_mark(part, k, pts[k], pts[(k + 1) % n], 0.6));
    }
    // The contacts, and their names outside the fingers.
    for (plane, f) in [(1, gr.plane1), (2, gr.plane2)] {
        match f {
            Feature::Edge(k) => {
                let (a, b) = (pts[k % n], pts[(k + 1) % n]);
                g = g.add(
                    Line::new()
                        .set("class", "contact")
                        .set("data-feature", feature_name(f))
                        .set("data-plane", plane)
                        .set("x1", num(a[0]))
                        .set("y1", num(a[1]))
                        .set("x2", num(b[0]))
                        .set("y2", num(b[1]))
                        .set("stroke", gr.colour.stroke.clone())
                        .set("stroke-width", 3.4)
                        .set("stroke-linecap", "round"),
                );
            }
            Feature::Vertex(i) => {
                let p = pts[i % n];
                g = g.add(
                    Circle::new()
                        .set("class", "contact")
                        .set("data-feature", feature_name(f))
                        .set("data-plane", plane)
                        .set("cx", num(p[0]))
                        .set("cy", num(p[1]))
                        .set("r", 3.2)
                        .set("fill", gr.colour.stroke.clone())
                        .set("stroke", "#222222")
                        .set("stroke-width", 0.8),
                );
            }
        }
    }
    g
}
