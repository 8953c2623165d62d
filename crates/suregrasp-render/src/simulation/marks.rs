//! The marks of a simulation picture: the paths of the COF and of each finger face, the poses
//! (outline, fingers, COF) fading from pale to dark, the arrows of the fingers' motion, the
//! pose numbers, and the arrowhead markers they use.
//!
//! # Example
//!
//! ```
//! use suregrasp_render::simulation::{simulation_svg, SimSnapshot, Simulation};
//! let snap = |t: f64, y: f64| SimSnapshot {
//!     time_s: t,
//!     outline: vec![[0.0, y], [30.0, y], [0.0, y + 20.0]],
//!     cof: [10.0, y + 7.0],
//!     fingers: vec![Some([[-10.0, y], [40.0, y]])],
//! };
//! let sim = Simulation {
//!     title: "push".to_string(),
//!     snapshots: vec![snap(0.0, 0.0), snap(1.0, 15.0), snap(2.0, 30.0)],
//!     motion: vec![[0.0, 1.0]],
//! };
//! let svg = simulation_svg(&sim);
//! assert!(svg.contains("class=\"cof-path\"") && svg.contains("class=\"motion\" data-finger=\"1\""));
//! assert!(svg.contains("<marker") && svg.contains("class=\"pose-number\""));
//! ```

use svg::node::element::{
    Circle, ClipPath, Definitions, Group, Line, Marker, Path, Polygon, Rectangle, Text, Title,
};

use super::data::{finite, Simulation};
use super::view::View;
use crate::draw::{boxed_text, polygon_d, polyline_d, unit};
use crate::fonts::{ASCENT_EM, DESCENT_EM};
use crate::layout::Placer;
use crate::style::{num, text_width};

/// Finger 1's and finger 2's colour.
pub(super) const FINGER_COLOURS: [&str; 2] = ["#b8322e", "#2a7f3f"];
/// The colour of the COF's path.
pub(super) const PATH_COLOUR: &str = "#6a3d9a";
const POSE_LIGHT: [f64; 3] = [0.70, 0.76, 0.86];
const POSE_DARK: [f64; 3] = [0.10, 0.26, 0.55];
const NUMBER_SIZE: f64 = 10.5;

/// The colour of pose `i` of `count` (palest first).
pub(super) fn pose_colour(i: usize, count: usize) -> String {
    let t = if count <= 1 {
        1.0
    } else {
        i as f64 / (count - 1) as f64
    };
    let c: Vec<u8> = (0..3)
        .map(|k| ((POSE_LIGHT[k] + (POSE_DARK[k] - POSE_LIGHT[k]) * t) * 255.0).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// How many fingers `sim` draws (at most two).
pub(super) fn finger_count(sim: &Simulation) -> usize {
    sim.snapshots
        .iter()
        .map(|s| s.fingers.len())
        .max()
        .unwrap_or(0)
        .min(FINGER_COLOURS.len())
}

/// The paths through every snapshot: the COF's (with an arrowhead at its end) and each finger
/// face's middle (dashed), classes `cof-path` and `finger-path`.
pub(super) fn paths(sim: &Simulation, view: &View) -> Group {
    let to = |p: [f64; 2]| view.to(p);
    let fingers = finger_count(sim);
    let mut plot = Group::new();
    let cofs: Vec<[f64; 2]> = sim
        .snapshots
        .iter()
        .map(|s| s.cof)
        .filter(finite)
        .map(to)
        .collect();
    if cofs.len() >= 2 {
        let mut d = String::new();
        polyline_d(&mut d, &cofs);
        plot = plot.add(
            Path::new()
                .set("class", "cof-path")
                .set("d", d)
                .set("fill", "none")
                .set("stroke", PATH_COLOUR)
                .set("stroke-width", 1.2)
                .set("marker-end", "url(#sg-arrow)"),
        );
    }
    for (k, &colour) in FINGER_COLOURS.iter().enumerate().take(fingers) {
        let mids: Vec<[f64; 2]> = sim
            .snapshots
            .iter()
            .filter_map(|s| s.fingers.get(k).copied().flatten())
            .map(|[a, b]| [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])])
            .filter(finite)
            .map(to)
            .collect();
        if mids.len() >= 2 && distance(mids[0], mids[mids.len() - 1]) > 2.0 {
            let mut d = String::new();
            polyline_d(&mut d, &mids);
            plot = plot.add(
                Path::new()
                    .set("class", "finger-path")
                    .set("data-finger", k + 1)
                    .set("d", d)
                    .set("fill", "none")
                    .set("stroke", colour)
                    .set("stroke-width", 1.0)
                    .set("stroke-dasharray", "4 3")
                    .set("marker-end", format!("url(#sg-arrow-{})", k + 1)),
            );
        }
    }

    plot
}

/// The poses `picks` (indices of snapshots), oldest first and palest, the last bold: each a
/// group (class `pose`, `data-pose` 1-based, `data-time`) of its outline, fingers and COF.
/// Also returns where each pose's COF is drawn, with its number.
pub(super) fn poses(
    sim: &Simulation,
    picks: &[usize],
    view: &View,
) -> (Group, Vec<([f64; 2], usize)>) {
    let to = |p: [f64; 2]| view.to(p);
    let mut plot = Group::new();
    let mut number_spots: Vec<([f64; 2], usize)> = Vec::new();
    for (i, &si) in picks.iter().enumerate() {
        let snap = &sim.snapshots[si];
        let last = i + 1 == picks.len();
        let colour = pose_colour(i, picks.len());
        let t = if picks.len() <= 1 {
            1.0
        } else {
            i as f64 / (picks.len() - 1) as f64
        };
        let mut g = Group::new()
            .set("class", "pose")
            .set("data-pose", i + 1)
            .set("data-time", format!("{}", snap.time_s))
            .add(Title::new(format!(
                "pose {} at t = {:.2} s",
                i + 1,
                snap.time_s
            )));
        let pts: Vec<[f64; 2]> = snap
            .outline
            .iter()
            .filter(|p| finite(p))
            .map(|&p| to(p))
            .collect();
        if pts.len() >= 2 {
            let mut d = String::new();
            polygon_d(&mut d, &pts);
            g = g.add(
                Path::new()
                    .set("class", "pose-outline")
                    .set("d", d)
                    .set("fill", colour.clone())
                    .set("fill-opacity", num(0.05 + 0.12 * t))
                    .set("stroke", colour.clone())
                    .set("stroke-width", if last { 2.4 } else { 1.1 })
                    .set("stroke-linejoin", "round"),
            );
        }
        for (k, face) in snap.fingers.iter().enumerate().take(FINGER_COLOURS.len()) {
            let Some([a, b]) = face else { continue };
            if !(finite(a) && finite(b)) {
                continue;
            }
            // A bar on the finger's side of its face (right of a -> b, table frame).
            let (sa, sb) = (to(*a), to(*b));
            let d = unit([sb[0] - sa[0], sb[1] - sa[1]]);
            // On screen (y down) the right side of direction d is (-d.y, d.x).
            let n = [-d[1], d[0]];
            let thick = 5.0;
            let quad = [
                sa,
                sb,
                [sb[0] + n[0] * thick, sb[1] + n[1] * thick],
                [sa[0] + n[0] * thick, sa[1] + n[1] * thick],
            ];
            let points: Vec<String> = quad
                .iter()
                .map(|p| format!("{},{}", num(p[0]), num(p[1])))
                .collect();
            g = g.add(
                Polygon::new()
                    .set("class", "finger")
                    .set("data-finger", k + 1)
                    .set("points", points.join(" "))
                    .set("fill", FINGER_COLOURS[k])
                    .set(
                        "fill-opacity",
                        num(if last { 0.9 } else { 0.12 + 0.45 * t }),
                    ),
            );
        }
        if finite(&snap.cof) {
            let c = to(snap.cof);
            g = g.add(
                Circle::new()
                    .set("cx", num(c[0]))
                    .set("cy", num(c[1]))
                    .set("r", if last { 3.0 } else { 2.0 })
                    .set("fill", colour),
            );
            number_spots.push((c, i + 1));
        }
        plot = plot.add(g);
    }

    (plot, number_spots)
}

/// The fingers' directions of motion: an arrow (class `motion`, `data-finger`) from a point of
/// each finger's first face, the way it moves.
pub(super) fn motion_arrows(sim: &Simulation, view: &View) -> Group {
    let to = |p: [f64; 2]| view.to(p);
    let (pw, ph) = (view.pw, view.ph);
    let mut plot = Group::new();
    for (k, dir) in sim.motion.iter().enumerate().take(FINGER_COLOURS.len()) {
        let len = dir[0].hypot(dir[1]);
        if !(len.is_finite() && len > 0.0) {
            continue;
        }
        let Some([a, b]) = sim
            .snapshots
            .iter()
            .find_map(|s| s.fingers.get(k).copied().flatten())
        else {
            continue;
        };
        // From a point of the face a fifth of the way along it, the way the finger moves
        // (screen y is flipped).
        let at = to([a[0] + 0.2 * (b[0] - a[0]), a[1] + 0.2 * (b[1] - a[1])]);
        let u = [dir[0] / len, -dir[1] / len];
        let arrow = 0.14 * pw.min(ph);
        let start = at;
        let end = [at[0] + u[0] * arrow, at[1] + u[1] * arrow];
        plot = plot.add(
            Line::new()
                .set("class", "motion")
                .set("data-finger", k + 1)
                .set("x1", num(start[0]))
                .set("y1", num(start[1]))
                .set("x2", num(end[0]))
                .set("y2", num(end[1]))
                .set("stroke", FINGER_COLOURS[k])
                .set("stroke-width", 2.2)
                .set("marker-end", format!("url(#sg-arrow-{})", k + 1)),
        );
    }
    plot
}

/// Pose numbers beside their COFs, placed clear of one another (a number with no room is left
/// out; the legend still lists it): class `pose-number`, `data-pose`.
pub(super) fn numbers(spots: &[([f64; 2], usize)], count: usize, view: &View) -> Group {
    let (px0, py0, pw, ph) = (view.px0, view.py0, view.pw, view.ph);
    let mut placer = Placer::new(
        [px0 + 2.0, py0 + 2.0, px0 + pw - 2.0, py0 + ph - 2.0],
        Vec::new(),
        Vec::new(),
    );
    for &(c, _) in spots {
        placer.block([c[0] - 3.0, c[1] - 3.0, c[0] + 3.0, c[1] + 3.0]);
    }
    let mut numbers = Group::new().set("class", "pose-numbers");
    for &(c, k) in spots {
        let label = k.to_string();
        let (w, h) = (
            text_width(&label, NUMBER_SIZE),
            (ASCENT_EM + DESCENT_EM) * NUMBER_SIZE,
        );
        if let Some(at) = placer.place_on_part(c, unit([1.0, -1.0]), 2.5, w, h) {
            numbers = numbers.add(
                halo(boxed_text(at, &label, NUMBER_SIZE))
                    .set("class", "pose-number")
                    .set("data-pose", k)
                    .set("font-weight", "bold")
                    .set("fill", pose_colour(k - 1, count)),
            );
        }
    }
    numbers
}

/// The arrowhead markers (`sg-arrow` dark; `sg-arrow-1`, `sg-arrow-2` in the fingers'
/// colours) and the plot's clip (`sg-sim-clip`, the rectangle `[x, y, w, h]`).
pub(super) fn definitions(plot: [f64; 4]) -> Definitions {
    let head = |id: &str, fill: &str| {
        Marker::new()
            .set("id", id.to_string())
            .set("viewBox", "0 0 10 10")
            .set("refX", 8)
            .set("refY", 5)
            .set("markerWidth", 4.5)
            .set("markerHeight", 4.5)
            .set("markerUnits", "strokeWidth")
            .set("orient", "auto")
            .add(
                Path::new()
                    .set("d", "M0 0L10 5L0 10Z")
                    .set("fill", fill.to_string()),
            )
    };
    Definitions::new()
        .add(
            ClipPath::new().set("id", "sg-sim-clip").add(
                Rectangle::new()
                    .set("x", num(plot[0]))
                    .set("y", num(plot[1]))
                    .set("width", num(plot[2]))
                    .set("height", num(plot[3])),
            ),
        )
        .add(head("sg-arrow", "#333333"))
        .add(head("sg-arrow-1", FINGER_COLOURS[0]))
        .add(head("sg-arrow-2", FINGER_COLOURS[1]))
}

fn halo(t: Text) -> Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}
