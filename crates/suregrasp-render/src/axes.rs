//! The axes: the frame, `phi` (left) and `delta` (bottom) with ticks and numbers every 30
//! degrees, and on squeezing diagrams plane #2's axes (Figure 29): `phi2 = phi1 + 180` on the
//! right and `delta2 = 180 - delta1` along the top.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let push = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! let squeeze = suregrasp_render::diagram_svg(&tri, &suregrasp_core::grasp::squeeze_grasp(&tri));
//! assert!(push.contains("φ (deg)") && !push.contains("class=\"axis-right\""));
//! assert!(squeeze.contains("φ₁ (deg)") && squeeze.contains("class=\"axis-right\""));
//! ```

use svg::node::element::{Group, Path, Rectangle};

use crate::draw::{segment_d, text};
use crate::frame::{x_of, y_of, PLOT_H, PLOT_W, SQ_AXIS_ROOM, X0};
use crate::style::{num, AXIS_TITLE_SIZE, TICK_SIZE};

/// The frame, phi (left) and delta (bottom) with ticks every 30 degrees; on squeezing diagrams
/// they are plane #1's, `φ₁` and `δ₁`.
pub(crate) fn axes(squeezing: bool) -> Group {
    let (xl, xr, yt, yb) = (x_of(0.0), x_of(180.0), y_of(360.0), y_of(0.0));
    let mut g = Group::new().set("class", "axes").add(
        Rectangle::new()
            .set("class", "frame")
            .set("x", num(xl))
            .set("y", num(yt))
            .set("width", num(PLOT_W))
            .set("height", num(PLOT_H))
            .set("fill", "none")
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    let mut ticks = String::new();
    for k in 0..=6 {
        let delta = 30.0 * k as f64;
        segment_d(&mut ticks, [x_of(delta), yb], [x_of(delta), yb + 5.0]);
        g = g.add(text(
            x_of(delta),
            yb + 7.0 + TICK_SIZE,
            &format!("{}", 30 * k),
            TICK_SIZE,
            "middle",
        ));
    }
    for k in 0..=12 {
        let phi = 30.0 * k as f64;
        segment_d(&mut ticks, [xl - 5.0, y_of(phi)], [xl, y_of(phi)]);
        g = g.add(text(
            xl - 7.0,
            y_of(phi) + 0.35 * TICK_SIZE,
            &format!("{}", 30 * k),
            TICK_SIZE,
            "end",
        ));
    }
    g = g.add(
        Path::new()
            .set("d", ticks)
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    g = g.add(text(
        0.5 * (xl + xr),
        yb + 12.0 + TICK_SIZE + AXIS_TITLE_SIZE,
        if squeezing { "δ₁ (deg)" } else { "δ (deg)" },
        AXIS_TITLE_SIZE,
        "middle",
    ));
    let (tx, ty) = (X0 - 84.0, 0.5 * (yt + yb));
    g.add(
        text(
            tx,
            ty,
            if squeezing { "φ₁ (deg)" } else { "φ (deg)" },
            AXIS_TITLE_SIZE,
            "middle",
        )
        .set("transform", format!("rotate(-90 {} {})", num(tx), num(ty))),
    )
}

/// A number with a white halo, legible over the dotted edge extensions.
fn haloed(t: svg::node::element::Text) -> svg::node::element::Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
}

/// Plane #2's axes (Figure 29): `phi2 = phi1 + 180` on the right, `delta2 = 180 - delta1` along
/// the top, ticks every 30 degrees (at the same places as plane #1's).
pub(crate) fn plane2_axes() -> Group {
    let (xl, xr, yt, yb) = (x_of(0.0), x_of(180.0), y_of(360.0), y_of(0.0));
    let mut right = Group::new().set("class", "axis-right");
    let mut ticks = String::new();
    for k in 0..=12 {
        let phi1 = 30 * k;
        let phi2 = (phi1 + 180) % 360;
        segment_d(
            &mut ticks,
            [xr, y_of(phi1 as f64)],
            [xr + 5.0, y_of(phi1 as f64)],
        );
        let label = if phi2 == 0 {
            "0/360".to_string()
        } else {
            phi2.to_string()
        };
        right = right.add(haloed(text(
            xr + 7.0,
            y_of(phi1 as f64) + 0.35 * TICK_SIZE,
            &label,
            TICK_SIZE,
            "start",
        )));
    }
    right = right.add(
        Path::new()
            .set("d", ticks)
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    // Past the e_k labels (which sit past the numbers).
    let (tx, ty) = (xr + SQ_AXIS_ROOM + 48.0, 0.5 * (yt + yb));
    right = right.add(
        text(tx, ty, "φ₂ (deg)", AXIS_TITLE_SIZE, "middle")
            .set("class", "axis-title")
            .set("transform", format!("rotate(-90 {} {})", num(tx), num(ty))),
    );

    let mut top = Group::new().set("class", "axis-top");
    let mut ticks = String::new();
    for k in 0..=6 {
        let delta1 = 30 * k;
        segment_d(
            &mut ticks,
            [x_of(delta1 as f64), yt - 5.0],
            [x_of(delta1 as f64), yt],
        );
        top = top.add(text(
            x_of(delta1 as f64),
            yt - 8.5,
            &(180 - delta1).to_string(),
            TICK_SIZE,
            "middle",
        ));
    }
    top = top
        .add(
            Path::new()
                .set("d", ticks)
                .set("stroke", "#222")
                .set("stroke-width", 0.8),
        )
        .add(
            text(
                0.5 * (xl + xr),
                yt - 12.0 - TICK_SIZE,
                "δ₂ (deg)",
                AXIS_TITLE_SIZE,
                "middle",
            )
            .set("class", "axis-title"),
        );
    Group::new().add(right).add(top)
}
