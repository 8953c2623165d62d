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

mod data;
mod legend;
mod marks;
mod view;

use svg::node::element::{Rectangle, Title};
use svg::Document;

pub use data::{SimSnapshot, Simulation, MAX_POSES};

use crate::draw::text;
use crate::style::{num, FONT_FAMILY, NEUTRAL_TEXT};
use data::picks;
use legend::legend;
use marks::{definitions, finger_count, motion_arrows, numbers, paths, poses};
use view::{View, BOTTOM, TOP};

const TITLE_SIZE: f64 = 14.0;
/// The gap between the plot and the legend, and the legend's width.
const LEGEND_GAP: f64 = 28.0;
const LEGEND_W: f64 = 250.0;

/// The SVG of `sim`. Never panics: a simulation with no snapshot (or no finite point) draws
/// its title, empty axes and a note.
pub fn simulation_svg(sim: &Simulation) -> String {
    let view = View::new(sim);
    let (px0, py0, pw, ph) = (view.px0, view.py0, view.pw, view.ph);
    let legend_x = px0 + pw + LEGEND_GAP;
    let picks = picks(sim.snapshots.len());
    // Whole pixels, so a PNG at scale 1 has no half-covered edge.
    let width = (legend_x + LEGEND_W).ceil();
    let legend_rows = picks.len() + 6;
    let height = (py0 + ph + BOTTOM)
        .max(TOP + 40.0 + legend_rows as f64 * 18.0 + 20.0)
        .ceil();
    let (pose_marks, spots) = poses(sim, &picks, &view);
    let plot = svg::node::element::Group::new()
        .set("clip-path", "url(#sg-sim-clip)")
        .add(paths(sim, &view))
        .add(pose_marks)
        .add(motion_arrows(sim, &view));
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
        )
        .add(view.axes())
        .add(plot)
        .add(numbers(&spots, picks.len(), &view))
        .add(view.scale_bar());
    if view.empty {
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
    doc.add(legend(sim, &picks, finger_count(sim), legend_x, TOP + 8.0))
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_simulation_draws_a_note() {
        let svg = simulation_svg(&Simulation::default());
        assert!(svg.contains("no snapshots to draw"));
        assert!(svg.contains("class=\"axis-x\""));
    }
}
