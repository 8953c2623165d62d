//! Where the world (millimetres of the table frame, y up) lands on the page, and what is
//! drawn from that alone: the axes (grid, frame, ticks, numbers, titles) and the scale bar.
//! Both axes have one scale (px per mm), chosen so the whole move fits.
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
//! assert!(svg.contains("x (mm, table frame)") && svg.contains("class=\"scale-bar\" data-mm="));
//! ```

use svg::node::element::{Group, Path, Rectangle};

use super::data::{finite, Simulation};
use crate::draw::{segment_d, text};
use crate::style::{num, text_width};

/// Plot size limits, px.
const PLOT_MAX_W: f64 = 620.0;
const PLOT_MAX_H: f64 = 520.0;
const PLOT_MIN: f64 = 220.0;
/// The plot's top left corner: room for the y numbers and title, and the picture's title.
pub(super) const LEFT: f64 = 78.0;
pub(super) const TOP: f64 = 52.0;
/// Below the plot: the x numbers and title.
pub(super) const BOTTOM: f64 = 58.0;
const TICK_SIZE: f64 = 10.5;
const AXIS_TITLE_SIZE: f64 = 12.0;
/// Size of the legend's and the scale bar's texts.
pub(super) const LEGEND_SIZE: f64 = 11.0;

/// The map from the world to the page: the plot `[px0, py0, pw, ph]` shows the world centred
/// on `centre` at `s` px per mm.
pub(super) struct View {
    pub px0: f64,
    pub py0: f64,
    pub pw: f64,
    pub ph: f64,
    pub s: f64,
    centre: [f64; 2],
    /// The world's extent with its margin, mm.
    span: [f64; 2],
    /// Nothing finite to draw.
    pub empty: bool,
}

impl View {
    /// The view of everything `sim` draws (outlines and finger faces), with a margin of 8% (at
    /// least 2 mm), as large as fits [`PLOT_MAX_W`] x [`PLOT_MAX_H`] with equal scales.
    pub fn new(sim: &Simulation) -> View {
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
        let m = (0.08 * (x1 - x0).max(y1 - y0)).max(2.0);
        let (x0, y0, x1, y1) = (x0 - m, y0 - m, x1 + m, y1 + m);
        let (wx, wy) = (x1 - x0, y1 - y0);
        let s = (PLOT_MAX_W / wx).min(PLOT_MAX_H / wy);
        View {
            px0: LEFT,
            py0: TOP,
            pw: (wx * s).max(PLOT_MIN),
            ph: (wy * s).max(PLOT_MIN),
            s,
            centre: [0.5 * (x0 + x1), 0.5 * (y0 + y1)],
            span: [wx, wy],
            empty,
        }
    }

    /// A world point on the page.
    pub fn to(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.px0 + self.pw / 2.0 + (p[0] - self.centre[0]) * self.s,
            self.py0 + self.ph / 2.0 - (p[1] - self.centre[1]) * self.s,
        ]
    }

    /// The world's x and y shown, mm: `[x0, x1, y0, y1]`.
    fn shown(&self) -> [f64; 4] {
        let from_x = |x: f64| self.centre[0] + (x - self.px0 - self.pw / 2.0) / self.s;
        let from_y = |y: f64| self.centre[1] - (y - self.py0 - self.ph / 2.0) / self.s;
        [
            from_x(self.px0),
            from_x(self.px0 + self.pw),
            from_y(self.py0 + self.ph),
            from_y(self.py0),
        ]
    }

    /// The grid, frame, ticks and numbers every "nice" step of millimetres, and the axis
    /// titles (classes `axes`, `axis-x`, `axis-y`, `tick-label`, `grid`, `frame`).
    pub fn axes(&self) -> Group {
        let (px0, py0, pw, ph) = (self.px0, self.py0, self.pw, self.ph);
        let [wx0, wx1, wy0, wy1] = self.shown();
        let to = |p: [f64; 2]| self.to(p);
        let step = nice_step(self.span[0].max(self.span[1]), 6.0);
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
        Group::new()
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
            .add(axis_y)
    }

    /// The scale bar, bottom left inside the plot on a white ground (class `scale-bar`, with
    /// `data-mm`, its length).
    pub fn scale_bar(&self) -> Group {
        let (px0, py0, ph, s) = (self.px0, self.py0, self.ph, self.s);
        let bar_mm = nice_step(self.span[0], 5.0);
        let bar_px = bar_mm * s;
        let (bx, by) = (px0 + 12.0, py0 + ph - 14.0);
        let label = format!("{} mm", tick_text(bar_mm, bar_mm));
        let mut bar = String::new();
        segment_d(&mut bar, [bx, by], [bx + bar_px, by]);
        segment_d(&mut bar, [bx, by - 4.0], [bx, by + 4.0]);
        segment_d(&mut bar, [bx + bar_px, by - 4.0], [bx + bar_px, by + 4.0]);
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
            .add(text(bx, by - 7.0, &label, LEGEND_SIZE, "start"))
    }
}

/// A "nice" step (1, 2 or 5 times a power of ten) near `span / parts`.
pub(super) fn nice_step(span: f64, parts: f64) -> f64 {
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
pub(super) fn tick_text(v: f64, step: f64) -> String {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_and_numbers() {
        assert_eq!(nice_step(100.0, 5.0), 20.0);
        assert_eq!(nice_step(7.0, 6.0), 1.0);
        assert_eq!(nice_step(1.3, 6.0), 0.2);
        assert_eq!(tick_text(-0.0, 1.0), "0");
        assert_eq!(tick_text(2.5, 0.5), "2.5");
        assert_eq!(tick_text(-0.04, 0.2), "0.0");
    }
}
