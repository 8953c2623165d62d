//! A gripper motion in the table frame (issue 11): the part at its nominal pose and the outline
//! of every place it may be at the start, the obstacles, the fingers at the start and at the
//! grip (and faintly at the waypoints between), the area they sweep, and the worst-case pushing
//! distance as an arrow from the start along the motion direction. x right, y up, in the part
//! file's units; a scale bar of one power of ten. Drawn from the computed geometry itself (the
//! motion's waypoints, swept polygons and start set); nothing is sampled here.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{analysis::{Analysis, Spec}, part::Part, diagram::DiagramKind};
//! use suregrasp_core::setup::{Body, Closing, Gripper, Placement, Setup, XyUncertainty};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
//! let setup = Setup {
//!     gripper: Gripper { max_opening: 20.0, finger_length: 40.0, finger_thickness: 1.0,
//!                        closing: Closing::Both { speed_ratio: 1.0 }, positioning_error: 0.2 },
//!     placement: Placement { x: 0.0, y: 0.0, theta: 0.0, xy: XyUncertainty::Disk { radius: 0.5 } },
//!     obstacles: vec![],
//!     body: Body { unit_m: 0.01, height: 2.0, mass_kg: 0.05 },
//! };
//! let ep = a.executable_plan(&setup).unwrap();
//! let best = &ep.ranked[0];
//! let svg = suregrasp_render::motion::motion_svg(&tri, &setup, &best.motion, "triangle");
//! assert!(svg.starts_with("<svg") && svg.contains("class=\"swept\""));
//! ```

use crate::style::FONT_FAMILY;
use suregrasp_core::execution::GripperMotion;
use suregrasp_core::part::Part;
use suregrasp_core::setup::Setup;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The four corners of a finger at a waypoint (table frame): `finger` 1 below the centre line
/// (its face towards +n), 2 above.
fn finger_box(
    centre: [f64; 2],
    heading: f64,
    opening: f64,
    length: f64,
    thickness: f64,
    finger: u8,
) -> [[f64; 2]; 4] {
    let (s, c) = heading.to_radians().sin_cos();
    let (t, n) = ([c, s], [-s, c]);
    let (a, b) = if finger == 1 {
        (-0.5 * opening - thickness, -0.5 * opening)
    } else {
        (0.5 * opening, 0.5 * opening + thickness)
    };
    let at = |u: f64, v: f64| {
        [
            centre[0] + u * t[0] + v * n[0],
            centre[1] + u * t[1] + v * n[1],
        ]
    };
    let h = 0.5 * length;
    [at(-h, a), at(h, a), at(h, b), at(-h, b)]
}

/// The SVG drawing of motion `m` of `part` placed by `setup`, titled `title`.
pub fn motion_svg(part: &Part, setup: &Setup, m: &GripperMotion, title: &str) -> String {
    let pl = &setup.placement;
    let g = &setup.gripper;
    let outline: Vec<[f64; 2]> = part.vertices().iter().map(|&v| pl.to_table(v)).collect();
    let cof = pl.to_table(part.cof());
    let fingers: Vec<(usize, u8, [[f64; 2]; 4])> = m
        .waypoints
        .iter()
        .enumerate()
        .flat_map(|(i, w)| {
            [1u8, 2].map(|f| {
                (
                    i,
                    f,
                    finger_box(
                        w.centre,
                        w.heading_deg,
                        w.opening,
                        g.finger_length,
                        g.finger_thickness,
                        f,
                    ),
                )
            })
        })
        .collect();
    // The bounds of everything drawn.
    let mut pts: Vec<[f64; 2]> = outline.clone();
    pts.extend(m.part_set.iter().copied());
    pts.extend(m.swept.iter().flatten().copied());
    pts.extend(fingers.iter().flat_map(|f| f.2));
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in &pts {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    // Obstacles are drawn where they are near: the view grows towards them by at most a
    // margin around the motion (fixed before growing, so far obstacles cannot compound it).
    let pad = 0.15 * (x1 - x0).max(y1 - y0).max(1e-9);
    let reach = [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
    for o in &setup.obstacles {
        for p in &o.vertices {
            x0 = x0.min(p[0].clamp(reach[0], reach[2]));
            y0 = y0.min(p[1].clamp(reach[1], reach[3]));
            x1 = x1.max(p[0].clamp(reach[0], reach[2]));
            y1 = y1.max(p[1].clamp(reach[1], reach[3]));
        }
    }
    let pad = 0.06 * (x1 - x0).max(y1 - y0).max(1e-9);
    let (x0, y0, x1, y1) = (x0 - pad, y0 - pad, x1 + pad, y1 + pad);
    let (w, h) = (x1 - x0, y1 - y0);
    let px = 760.0;
    let k = px / w; // pixels per unit
    let plot_h = h * k;
    let text_lines = 5 + m.rejections.len();
    let head = 30.0;
    let foot = 18.0 * text_lines as f64 + 16.0;
    let total_h = head + plot_h + foot;
    let xy = |p: [f64; 2]| [(p[0] - x0) * k, head + (y1 - p[1]) * k];
    let pts_attr = |v: &[[f64; 2]]| {
        v.iter()
            .map(|&p| {
                let q = xy(p);
                format!("{:.2},{:.2}", q[0], q[1])
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{px:.0}\" height=\"{total_h:.0}\" viewBox=\"0 0 {px:.0} {total_h:.0}\" font-family=\"{FONT_FAMILY}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    s.push_str(&format!(
        "<text x=\"8\" y=\"20\" font-size=\"14\">{}</text>\n",
        esc(title)
    ));
    // Obstacles, clipped to the drawing.
    s.push_str(&format!(
        "<clipPath id=\"plot\"><rect x=\"0\" y=\"{head}\" width=\"{px:.0}\" height=\"{plot_h:.2}\"/></clipPath>\n<g clip-path=\"url(#plot)\">\n"
    ));
    let mut unseen = Vec::new();
    for o in &setup.obstacles {
        let (ox0, oy0, ox1, oy1) = o.vertices.iter().fold(
            (f64::MAX, f64::MAX, f64::MIN, f64::MIN),
            |(a, b, c, d), p| (a.min(p[0]), b.min(p[1]), c.max(p[0]), d.max(p[1])),
        );
        if ox1 < x0 || ox0 > x1 || oy1 < y0 || oy0 > y1 {
            // Outside the view: named in the legend instead.
            unseen.push(o.name.as_str());
            continue;
        }
        s.push_str(&format!(
            "<polygon class=\"obstacle\" points=\"{}\" fill=\"#9e9e9e\" fill-opacity=\"0.55\" stroke=\"#424242\" stroke-width=\"1\"/>\n",
            pts_attr(&o.vertices)
        ));
        // The label at the middle of the obstacle's visible part (its vertices clamped into
        // the view, inset a little), so a long wall's name is not clipped away.
        let inset = 0.04 * w.min(h);
        let c = o.vertices.iter().fold([0.0, 0.0], |a, p| {
            [
                a[0] + p[0].clamp(x0 + inset, x1 - inset),
                a[1] + p[1].clamp(y0 + inset, y1 - inset),
            ]
        });
        let nv = o.vertices.len() as f64;
        let q = xy([c[0] / nv, c[1] / nv]);
        s.push_str(&format!(
            "<text x=\"{:.2}\" y=\"{:.2}\" font-size=\"11\" text-anchor=\"middle\" fill=\"#212121\">{}</text>\n",
            q[0],
            q[1],
            esc(&o.name)
        ));
    }
    s.push_str("</g>\n");
    for area in &m.swept {
        s.push_str(&format!(
            "<polygon class=\"swept\" points=\"{}\" fill=\"#f4a261\" fill-opacity=\"0.18\" stroke=\"#e76f51\" stroke-width=\"0.8\" stroke-dasharray=\"4 3\"/>\n",
            pts_attr(area)
        ));
    }
    s.push_str(&format!(
        "<polygon class=\"part-set\" points=\"{}\" fill=\"none\" stroke=\"#1f4e9c\" stroke-width=\"1\" stroke-dasharray=\"2 2\"/>\n",
        pts_attr(&m.part_set)
    ));
    s.push_str(&format!(
        "<polygon class=\"part\" points=\"{}\" fill=\"#1f4e9c\" fill-opacity=\"0.25\" stroke=\"#1f4e9c\" stroke-width=\"1.5\"/>\n",
        pts_attr(&outline)
    ));
    // The part in its grasp at the grip: turned so e1 has the final heading, its COF `across`
    // from finger #1's face and in the middle of where it may be along the fingers.
    if let Some(grip) = m.waypoints.last() {
        let f = &m.final_state;
        let (sh, ch) = grip.heading_deg.to_radians().sin_cos();
        let along = 0.5 * (f.along[0] + f.along[1]);
        let across = f.across - 0.5 * grip.opening;
        let c_end = [
            grip.centre[0] + along * ch - across * sh,
            grip.centre[1] + along * sh + across * ch,
        ];
        let (v0, v1) = (part.vertex(0), part.vertex(1));
        let turn =
            (f.part_heading_deg - (v1[1] - v0[1]).atan2(v1[0] - v0[0]).to_degrees()).to_radians();
        let (st, ct) = turn.sin_cos();
        let pc = part.cof();
        let end: Vec<[f64; 2]> = part
            .vertices()
            .iter()
            .map(|v| {
                let r = [v[0] - pc[0], v[1] - pc[1]];
                [
                    c_end[0] + ct * r[0] - st * r[1],
                    c_end[1] + st * r[0] + ct * r[1],
                ]
            })
            .collect();
        s.push_str(&format!(
            "<polygon class=\"part-final\" points=\"{}\" fill=\"none\" stroke=\"#1f4e9c\" stroke-width=\"1.2\" stroke-dasharray=\"6 3\"/>\n",
            pts_attr(&end)
        ));
    }
    let c = xy(cof);
    s.push_str(&format!(
        "<circle class=\"cof\" cx=\"{:.2}\" cy=\"{:.2}\" r=\"3\" fill=\"none\" stroke=\"#1f4e9c\"/><path d=\"M{:.2},{:.2}h6M{:.2},{:.2}v6\" stroke=\"#1f4e9c\"/>\n",
        c[0], c[1], c[0] - 3.0, c[1], c[0], c[1] - 3.0
    ));
    let last = m.waypoints.len().saturating_sub(1);
    for (i, f, corners) in &fingers {
        let colour = if *f == 1 { "#b33" } else { "#2a7f3f" };
        let (op, cls) = if *i == 0 {
            (0.85, "finger-start")
        } else if *i == last {
            (0.85, "finger-end")
        } else {
            (0.3, "finger-via")
        };
        let dash = if *i == 0 {
            ""
        } else {
            " stroke-dasharray=\"5 2\""
        };
        s.push_str(&format!(
            "<polygon class=\"{cls}\" points=\"{}\" fill=\"{colour}\" fill-opacity=\"{op}\" stroke=\"{colour}\" stroke-width=\"1\"{dash}/>\n",
            pts_attr(corners)
        ));
    }
    // The worst-case pushing distance: from finger #1's face at the start (finger #2's for
    // offset-grasp-plane2) along its motion direction.
    if let (Some(first), Some(len)) = (m.waypoints.first(), m.push_length) {
        let plane2 = m.pushes.iter().all(|p| p.finger == 2) && !m.pushes.is_empty();
        let (sh, ch) = m.heading_deg.to_radians().sin_cos();
        let side = if plane2 { 0.5 } else { -0.5 } * first.opening;
        let start = [first.centre[0] - sh * side, first.centre[1] + ch * side];
        let dir = if plane2 {
            // Finger #2's motion mirrors finger #1's about n.
            let d = (m.direction_deg - m.heading_deg).to_radians();
            let (sd, cd) = d.sin_cos();
            [ch * cd + sh * sd, sh * cd - ch * sd]
        } else {
            let (s1, c1) = m.direction_deg.to_radians().sin_cos();
            [c1, s1]
        };
        let a = xy(start);
        let b = xy([start[0] + len * dir[0], start[1] + len * dir[1]]);
        s.push_str(&format!(
            "<g class=\"push\"><line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"#6a1b9a\" stroke-width=\"2.5\"/><circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"3.5\" fill=\"#6a1b9a\"/><text x=\"{:.2}\" y=\"{:.2}\" font-size=\"11\" fill=\"#6a1b9a\">worst-case push {len:.2}</text></g>\n",
            a[0], a[1], b[0], b[1], b[0], b[1], b[0] + 6.0, b[1] + 14.0
        ));
    }
    // A scale bar of one power of ten.
    let bar = 10f64.powf((0.2 * w).log10().floor());
    let by = head + plot_h - 10.0;
    s.push_str(&format!(
        "<path d=\"M12,{by:.2}h{:.2}\" stroke=\"black\" stroke-width=\"2\"/><text x=\"12\" y=\"{:.2}\" font-size=\"10\">{bar} units</text>\n",
        bar * k,
        by - 4.0
    ));
    // The legend and the verdict.
    let mut y = head + plot_h + 18.0;
    let lines = [
        format!(
            "{}: start opening {:.2}, finger length needed {}, worst-case push {}, travel {}",
            m.grasp_type,
            m.start_opening,
            m.finger_length_needed
                .map_or("unbounded".into(), |x| format!("{x:.2} (have {})", g.finger_length)),
            m.push_length.map_or("unbounded".into(), |x| format!("{x:.2}")),
            m.travel.map_or("unbounded".into(), |x| format!("{x:.2}"))
        ),
        "blue: the part at its nominal pose (filled), every place it may be at the start (dotted), grasped at the grip (dashed);".to_string(),
        "red: finger #1, green: finger #2, at the start (solid) and the grip (dashed); orange: the swept area; purple: the worst-case push".to_string(),
        if setup.obstacles.is_empty() {
            "grey: obstacles (none in the setup)".to_string()
        } else if unseen.is_empty() {
            "grey: obstacles".to_string()
        } else {
            format!(
                "grey: obstacles; out of the view (farther than 15 % of the motion's size): {}",
                unseen.join(", ")
            )
        },
        if m.executable() {
            "executable".to_string()
        } else {
            "not executable:".to_string()
        },
    ];
    for line in lines.iter().chain(
        m.rejections
            .iter()
            .map(|r| format!("  {r}"))
            .collect::<Vec<_>>()
            .iter(),
    ) {
        s.push_str(&format!(
            "<text x=\"8\" y=\"{y:.1}\" font-size=\"11\">{}</text>\n",
            esc(line)
        ));
        y += 18.0;
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use suregrasp_core::analysis::{Analysis, Spec};
    use suregrasp_core::setup::{Body, Closing, Gripper, Obstacle, Placement, XyUncertainty};

    #[test]
    fn the_drawing_has_every_layer_and_names_obstacles_it_cannot_show() {
        let (tri, _) = Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap();
        let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
        let near = Obstacle {
            name: "near".into(),
            vertices: vec![[20.0, -5.0], [25.0, -5.0], [25.0, 5.0], [20.0, 5.0]],
        };
        let far = Obstacle {
            name: "far".into(),
            vertices: vec![[500.0, 500.0], [510.0, 500.0], [505.0, 510.0]],
        };
        let setup = Setup {
            gripper: Gripper {
                max_opening: 20.0,
                finger_length: 30.0,
                finger_thickness: 1.0,
                closing: Closing::Both { speed_ratio: 1.0 },
                positioning_error: 0.2,
            },
            placement: Placement {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
                xy: XyUncertainty::Disk { radius: 0.5 },
            },
            obstacles: vec![near, far],
            body: Body {
                unit_m: 0.01,
                height: 2.0,
                mass_kg: 0.05,
            },
        };
        let ep = a.executable_plan(&setup).unwrap();
        let m = &ep.ranked[0].motion;
        let svg = motion_svg(&tri, &setup, m, "t");
        for class in [
            "swept",
            "part-set",
            "part-final",
            "finger-start",
            "finger-end",
            "obstacle",
        ] {
            assert!(svg.contains(&format!("class=\"{class}\"")), "{class}");
        }
        // One obstacle drawn (the near one), the far one named as out of the view; the view
        // did not grow to it.
        assert_eq!(svg.matches("class=\"obstacle\"").count(), 1);
        assert!(svg.contains("out of the view (farther than 15 % of the motion's size): far"));
        // (Grown to it, the view would be some 500 units wide and its scale bar 100 units.)
        assert!(svg.contains(">10 units</text>"), "{svg}");
    }
}
