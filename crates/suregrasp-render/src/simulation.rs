//! The picture of one simulated move (`suregrasp simulate --svg`): the part's outline at up
//! to [`MAX_POSES`] moments, oldest palest, each numbered, with the fingers' faces at the same
//! moments, the path of the centre of friction and of each finger, the fingers' directions of
//! motion as arrows, axes in millimetres of the table frame, a scale bar and a legend giving
//! each numbered pose's time.
//!
//! It takes plain data ([`Simulation`]: outlines, COF and finger faces in millimetres, times
//! in seconds), so the render crate does not depend on the physics crate; the CLI converts
//! the simulator's result into it.
//!
//! Classes for styling and tests: `axes`, `axis-x`, `axis-y` (numbers `tick-label`),
//! `grid`, `scale-bar`, `pose` (with `data-pose`, 1-based, and `data-time`), `pose-outline`,
//! `pose-number`, `finger` (with `data-finger`), `cof-path`, `finger-path`, `motion` (arrows;
//! every arrow's `marker-end` is one of the `<marker>`s `sg-arrow`, `sg-arrow-1`,
//! `sg-arrow-2`), `time-stamp`, `legend`.
//!
//! # Example
//!
//! ```
//! use suregrasp_render::simulation::{simulation_svg, SimSnapshot, Simulation};
//! let square = |x: f64, y: f64| vec![[x, y], [x + 20.0, y], [x + 20.0, y + 20.0], [x, y + 20.0]];
//! let face = |y: f64| Some([[-30.0, y], [50.0, y]]);
//! let sim = Simulation {
//!     title: "square: push, phi 0, delta 90: stable on e1".to_string(),
//!     snapshots: (0..5)
//!         .map(|i| SimSnapshot {
//!             time_s: i as f64,
//!             outline: square(0.0, 10.0 * i as f64),
//!             cof: [10.0, 10.0 + 10.0 * i as f64],
//!             fingers: vec![face(10.0 * i as f64 - 0.5)],
//!         })
//!         .collect(),
//!     motion: vec![[0.0, 1.0]],
//! };
//! let svg = simulation_svg(&sim);
//! assert_eq!(svg.matches("class=\"pose\"").count(), 5);
//! assert!(svg.contains("class=\"scale-bar\"") && svg.contains("marker-end=\"url(#sg-arrow-1)\""));
//! ```

use svg::node::element::{
    Circle, ClipPath, Definitions, Group, Line, Marker, Path, Polygon, Rectangle, Text, Title,
};
use svg::Document;

use crate::draw::{boxed_text, polygon_d, polyline_d, segment_d, text, unit};
use crate::fonts::{ASCENT_EM, DESCENT_EM};
use crate::layout::Placer;
use crate::style::{num, text_width, FONT_FAMILY, NEUTRAL_TEXT};

/// One moment of a simulated move, in the table frame (millimetres, y up).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimSnapshot {
    /// Simulated time, seconds.
    pub time_s: f64,
    /// The part's outline at that moment.
    pub outline: Vec<[f64; 2]>,
    /// The part's centre of friction at that moment.
    pub cof: [f64; 2],
    /// Each finger's contact face as a segment (finger 1, then finger 2), running so that the
    /// part lies on its left (the finger's body on its right); `None` while that finger is not
    /// there yet.
    pub fingers: Vec<Option<[[f64; 2]; 2]>>,
}

/// A simulated move to draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Simulation {
    /// The picture's title (the part, the move, the outcome).
    pub title: String,
    /// The moments, in time order (all of them: the picture draws up to [`MAX_POSES`] and
    /// traces the paths through every one).
    pub snapshots: Vec<SimSnapshot>,
    /// The direction each finger moves in when it starts (unit vectors or any length; a zero
    /// vector draws no arrow).
    pub motion: Vec<[f64; 2]>,
}

/// The most poses drawn, spread evenly over time, always the first and the last.
pub const MAX_POSES: usize = 8;

/// Plot size limits, px.
const PLOT_MAX_W: f64 = 620.0;
const PLOT_MAX_H: f64 = 520.0;
const PLOT_MIN: f64 = 220.0;
/// Margins: left (y numbers and title), top (title), bottom (x numbers and title), the gap
/// before the legend and the legend's width.
const LEFT: f64 = 78.0;
const TOP: f64 = 52.0;
const BOTTOM: f64 = 58.0;
const LEGEND_GAP: f64 = 28.0;
const LEGEND_W: f64 = 250.0;
const TITLE_SIZE: f64 = 14.0;
const TICK_SIZE: f64 = 10.5;
const AXIS_TITLE_SIZE: f64 = 12.0;
const LEGEND_SIZE: f64 = 11.0;
const NUMBER_SIZE: f64 = 10.5;

const FINGER_COLOURS: [&str; 2] = ["#b8322e", "#2a7f3f"];
const POSE_LIGHT: [f64; 3] = [0.70, 0.76, 0.86];
const POSE_DARK: [f64; 3] = [0.10, 0.26, 0.55];
const PATH_COLOUR: &str = "#6a3d9a";

/// The poses drawn: indices into `n` snapshots, at most [`MAX_POSES`], evenly spread by
/// index, the first and the last always among them.
fn picks(n: usize) -> Vec<usize> {
    if n <= MAX_POSES {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..MAX_POSES)
        .map(|i| i * (n - 1) / (MAX_POSES - 1))
        .collect();
    v.dedup();
    v
}

/// The colour of pose `i` of `count` (palest first).
fn pose_colour(i: usize, count: usize) -> String {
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

/// A "nice" step (1, 2 or 5 times a power of ten) near `span / parts`.
fn nice_step(span: f64, parts: f64) -> f64 {
    let raw = (span / parts).max(1e-9);
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    k * p
}

/// A number for an axis: no trailing zeros, no `-0`.
fn tick_text(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil() as usize
    };
    let s = format!("{:.*}", decimals, v + 0.0);
    if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
        s[1..].to_string()
    } else {
        s
    }
}

/// The SVG of `sim`. Never panics: a simulation with no snapshot (or no finite point) draws
/// its title, empty axes and a note.
pub fn simulation_svg(sim: &Simulation) -> String {
    let finite = |p: &[f64; 2]| p[0].is_finite() && p[1].is_finite();
    // The world's extent over every drawn thing.
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for s in &sim.snapshots {
        let faces = s.fingers.iter().flatten().flat_map(|f| f.iter());
        for p in s.outline.iter().chain(faces).filter(|p| finite(p)) {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
    }
    let empty = x0 > x1;
    if empty {
        (x0, y0, x1, y1) = (0.0, 0.0, 100.0, 100.0);
    }
    // A margin of 8% (at least 2 mm) around it.
    let m = (0.08 * (x1 - x0).max(y1 - y0)).max(2.0);
    let (x0, y0, x1, y1) = (x0 - m, y0 - m, x1 + m, y1 + m);
    let (wx, wy) = (x1 - x0, y1 - y0);
    let s = (PLOT_MAX_W / wx).min(PLOT_MAX_H / wy);
    let (pw, ph) = ((wx * s).max(PLOT_MIN), (wy * s).max(PLOT_MIN));
    // Centre the world in the (possibly larger) plot.
    let (cxw, cyw) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (px0, py0) = (LEFT, TOP);
    let to = |p: [f64; 2]| {
        [
            px0 + pw / 2.0 + (p[0] - cxw) * s,
            py0 + ph / 2.0 - (p[1] - cyw) * s,
        ]
    };
    let from_x = |x: f64| cxw + (x - px0 - pw / 2.0) / s;
    let from_y = |y: f64| cyw - (y - py0 - ph / 2.0) / s;
    let (wx0, wx1) = (from_x(px0), from_x(px0 + pw));
    let (wy0, wy1) = (from_y(py0 + ph), from_y(py0));

    let legend_x = px0 + pw + LEGEND_GAP;
    let width = legend_x + LEGEND_W;
    let picks = picks(sim.snapshots.len());
    let legend_rows = picks.len() + 6;
    let height = (py0 + ph + BOTTOM).max(TOP + 40.0 + legend_rows as f64 * 18.0 + 20.0);

    let mut doc = Document::new()
        .set("width", num(width))
        .set("height", num(height))
        .set("viewBox", format!("0 0 {} {}", num(width), num(height)))
        .set("font-family", FONT_FAMILY)
        .add(Title::new(sim.title.clone()))
        .add(definitions([px0, py0, pw, ph]))
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
        .add(
            text(px0 - 60.0, 26.0, &sim.title, TITLE_SIZE, "start")
                .set("class", "title")
                .set("font-weight", "bold"),
        );

    // Axes: grid, frame, ticks and numbers in mm, titles.
    let step = nice_step(wx.max(wy), 6.0);
    let mut grid = String::new();
    let mut ticks = String::new();
    let mut axis_x = Group::new().set("class", "axis-x");
    let mut axis_y = Group::new().set("class", "axis-y");
    let first = |lo: f64| (lo / step).ceil() as i64;
    let (kx0, kx1) = (first(wx0), (wx1 / step).floor() as i64);
    for k in kx0..=kx1.min(kx0 + 200) {
        let v = k as f64 * step;
        let x = to([v, 0.0])[0];
        segment_d(&mut grid, [x, py0], [x, py0 + ph]);
        segment_d(&mut ticks, [x, py0 + ph], [x, py0 + ph + 5.0]);
        axis_x = axis_x.add(
            text(
                x,
                py0 + ph + 7.0 + TICK_SIZE,
                &tick_text(v, step),
                TICK_SIZE,
                "middle",
            )
            .set("class", "tick-label"),
        );
    }
    let (ky0, ky1) = (first(wy0), (wy1 / step).floor() as i64);
    for k in ky0..=ky1.min(ky0 + 200) {
        let v = k as f64 * step;
        let y = to([0.0, v])[1];
        segment_d(&mut grid, [px0, y], [px0 + pw, y]);
        segment_d(&mut ticks, [px0 - 5.0, y], [px0, y]);
        axis_y = axis_y.add(
            text(
                px0 - 7.0,
                y + 0.35 * TICK_SIZE,
                &tick_text(v, step),
                TICK_SIZE,
                "end",
            )
            .set("class", "tick-label"),
        );
    }
    axis_x = axis_x.add(
        text(
            px0 + pw / 2.0,
            py0 + ph + 12.0 + TICK_SIZE + AXIS_TITLE_SIZE,
            "x (mm, table frame)",
            AXIS_TITLE_SIZE,
            "middle",
        )
        .set("class", "axis-title"),
    );
    let (tx, ty) = (px0 - 58.0, py0 + ph / 2.0);
    axis_y = axis_y.add(
        text(tx, ty, "y (mm)", AXIS_TITLE_SIZE, "middle")
            .set("class", "axis-title")
            .set("transform", format!("rotate(-90 {} {})", num(tx), num(ty))),
    );
    let axes = Group::new()
        .set("class", "axes")
        .add(
            Path::new()
                .set("class", "grid")
                .set("d", grid)
                .set("stroke", "#e4e4e4")
                .set("stroke-width", 0.7),
        )
        .add(
            Rectangle::new()
                .set("class", "frame")
                .set("x", num(px0))
                .set("y", num(py0))
                .set("width", num(pw))
                .set("height", num(ph))
                .set("fill", "none")
                .set("stroke", "#222222")
                .set("stroke-width", 0.8),
        )
        .add(
            Path::new()
                .set("d", ticks)
                .set("stroke", "#222222")
                .set("stroke-width", 0.8),
        )
        .add(axis_x)
        .add(axis_y);
    doc = doc.add(axes);

    let mut plot = Group::new().set("clip-path", "url(#sg-sim-clip)");
    // The paths through every snapshot: the COF, and each finger face's middle.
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
    let fingers = sim
        .snapshots
        .iter()
        .map(|s| s.fingers.len())
        .max()
        .unwrap_or(0)
        .min(FINGER_COLOURS.len());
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

    // The poses, oldest first (palest), the last bold.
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

    // The fingers' directions of motion: an arrow from each finger's first face, pointing
    // the way it moves.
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
    doc = doc.add(plot);

    // Pose numbers beside their COFs, placed clear of one another (a number with no room is
    // left out; the legend still lists it).
    let mut placer = Placer::new(
        [px0 + 2.0, py0 + 2.0, px0 + pw - 2.0, py0 + ph - 2.0],
        Vec::new(),
        Vec::new(),
    );
    for &(c, _) in &number_spots {
        placer.block([c[0] - 3.0, c[1] - 3.0, c[0] + 3.0, c[1] + 3.0]);
    }
    let mut numbers = Group::new().set("class", "pose-numbers");
    for &(c, k) in &number_spots {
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
                    .set("fill", pose_colour(k - 1, picks.len())),
            );
        }
    }
    doc = doc.add(numbers);

    // The scale bar, bottom left inside the plot, on a white ground.
    let bar_mm = nice_step(wx, 5.0);
    let bar_px = bar_mm * s;
    let (bx, by) = (px0 + 12.0, py0 + ph - 14.0);
    let label = format!("{} mm", tick_text(bar_mm, bar_mm));
    let mut bar = String::new();
    segment_d(&mut bar, [bx, by], [bx + bar_px, by]);
    segment_d(&mut bar, [bx, by - 4.0], [bx, by + 4.0]);
    segment_d(&mut bar, [bx + bar_px, by - 4.0], [bx + bar_px, by + 4.0]);
    doc = doc.add(
        Group::new()
            .set("class", "scale-bar")
            .set("data-mm", format!("{bar_mm}"))
            .add(
                Rectangle::new()
                    .set("x", num(bx - 5.0))
                    .set("y", num(by - 21.0))
                    .set(
                        "width",
                        num(bar_px.max(text_width(&label, LEGEND_SIZE)) + 10.0),
                    )
                    .set("height", 28)
                    .set("fill", "white")
                    .set("fill-opacity", 0.85),
            )
            .add(
                Path::new()
                    .set("d", bar)
                    .set("stroke", "#111111")
                    .set("stroke-width", 1.6),
            )
            .add(text(bx, by - 7.0, &label, LEGEND_SIZE, "start")),
    );
    if empty {
        doc = doc.add(
            text(
                px0 + pw / 2.0,
                py0 + ph / 2.0,
                "no snapshots to draw",
                13.0,
                "middle",
            )
            .set("class", "empty-note")
            .set("fill", NEUTRAL_TEXT),
        );
    }

    doc = doc.add(legend(sim, &picks, fingers, legend_x, TOP + 8.0));
    doc.to_string()
}

/// The legend from `[x, top]`: the numbered poses with their times, then the fingers, the
/// motion arrow, the COF path.
fn legend(sim: &Simulation, picks: &[usize], fingers: usize, x: f64, top: f64) -> Group {
    let mut g = Group::new().set("class", "legend");
    let row = 18.0;
    let mut y = top;
    g = g.add(text(x, y, "poses (palest first)", LEGEND_SIZE, "start").set("font-weight", "bold"));
    y += row;
    for (i, &si) in picks.iter().enumerate() {
        let snap = &sim.snapshots[si];
        let colour = pose_colour(i, picks.len());
        g = g
            .add(
                Rectangle::new()
                    .set("x", num(x))
                    .set("y", num(y - 9.0))
                    .set("width", 22)
                    .set("height", 11)
                    .set("fill", colour.clone())
                    .set("fill-opacity", 0.35)
                    .set("stroke", colour.clone())
                    .set("stroke-width", 1.2),
            )
            .add(
                text(x + 30.0, y, &format!("{}", i + 1), LEGEND_SIZE, "start")
                    .set("font-weight", "bold")
                    .set("fill", colour),
            )
            .add(
                text(
                    x + 46.0,
                    y,
                    &format!("t = {:.2} s", snap.time_s),
                    LEGEND_SIZE,
                    "start",
                )
                .set("class", "time-stamp"),
            );
        y += row;
    }
    y += 4.0;
    for (k, colour) in FINGER_COLOURS.iter().enumerate().take(fingers) {
        g = g
            .add(
                Rectangle::new()
                    .set("x", num(x))
                    .set("y", num(y - 7.0))
                    .set("width", 22)
                    .set("height", 5)
                    .set("fill", *colour),
            )
            .add(text(
                x + 30.0,
                y,
                &format!("finger {} (its face; plane #{})", k + 1, k + 1),
                LEGEND_SIZE,
                "start",
            ));
        y += row;
    }
    let mut d = String::new();
    segment_d(&mut d, [x, y - 4.0], [x + 22.0, y - 4.0]);
    g = g
        .add(
            Path::new()
                .set("d", d)
                .set("stroke", FINGER_COLOURS[0])
                .set("stroke-width", 2.2)
                .set("marker-end", "url(#sg-arrow-1)"),
        )
        .add(text(
            x + 30.0,
            y,
            "direction a finger moves",
            LEGEND_SIZE,
            "start",
        ));
    y += row;
    let mut d = String::new();
    segment_d(&mut d, [x, y - 4.0], [x + 22.0, y - 4.0]);
    g = g
        .add(
            Path::new()
                .set("d", d)
                .set("stroke", PATH_COLOUR)
                .set("stroke-width", 1.2)
                .set("marker-end", "url(#sg-arrow)"),
        )
        .add(text(
            x + 30.0,
            y,
            "path of the centre of friction",
            LEGEND_SIZE,
            "start",
        ));
    y += row;
    let mut d = String::new();
    segment_d(&mut d, [x, y - 4.0], [x + 22.0, y - 4.0]);
    g.add(
        Path::new()
            .set("d", d)
            .set("stroke", FINGER_COLOURS[0])
            .set("stroke-width", 1.0)
            .set("stroke-dasharray", "4 3"),
    )
    .add(text(
        x + 30.0,
        y,
        "path of a finger face's middle",
        LEGEND_SIZE,
        "start",
    ))
}

/// The arrowhead markers (`sg-arrow` dark; `sg-arrow-1`, `sg-arrow-2` in the fingers'
/// colours) and the plot's clip (`sg-sim-clip`, the rectangle `[x, y, w, h]`).
fn definitions(plot: [f64; 4]) -> Definitions {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_keep_the_ends() {
        assert_eq!(picks(3), vec![0, 1, 2]);
        let p = picks(100);
        assert_eq!(p.len(), MAX_POSES);
        assert_eq!((p[0], p[MAX_POSES - 1]), (0, 99));
        assert!(picks(0).is_empty());
    }

    #[test]
    fn nice_steps_and_numbers() {
        assert_eq!(nice_step(100.0, 5.0), 20.0);
        assert_eq!(nice_step(7.0, 6.0), 1.0);
        assert_eq!(nice_step(1.3, 6.0), 0.2);
        assert_eq!(tick_text(-0.0, 1.0), "0");
        assert_eq!(tick_text(2.5, 0.5), "2.5");
        assert_eq!(tick_text(-0.04, 0.2), "0.0");
    }

    #[test]
    fn an_empty_simulation_draws_a_note() {
        let svg = simulation_svg(&Simulation::default());
        assert!(svg.contains("no snapshots to draw"));
        assert!(svg.contains("class=\"axis-x\""));
    }
}
