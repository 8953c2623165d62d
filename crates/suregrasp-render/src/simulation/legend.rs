//! The legend of a simulation picture: the numbered poses with their times, the fingers, the
//! arrows and paths.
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
//! assert!(svg.contains("t = 1.00 s") && svg.contains("finger 1 (its face; plane #1)"));
//! ```

use svg::node::element::{Group, Path, Rectangle};

use super::data::Simulation;
use super::marks::{pose_colour, FINGER_COLOURS, PATH_COLOUR};
use super::view::LEGEND_SIZE;
use crate::draw::{segment_d, text};
use crate::style::num;

/// The legend from `[x, top]`: the numbered poses with their times, then the fingers, the
/// motion arrow, the COF path.
pub(super) fn legend(sim: &Simulation, picks: &[usize], fingers: usize, x: f64, top: f64) -> Group {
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
