//! The geometry of a diagram figure: where the plot, its margins and the side panel lie, and
//! the map from diagram coordinates `(delta, phi)` (degrees) to SVG pixels.
//!
//! Both axes have the same scale ([`SCALE`] px per degree), so the paper's 45-degree
//! boundaries look like 45 degrees; `phi` grows upwards, so `phi = 360` is the top of the
//! plot ([`Y0`]) and `delta = 0` its left side ([`X0`]).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! // The plot: 180 degrees of delta across 288 px, 360 of phi up 576 px (1.6 px a degree).
//! assert!(svg.contains(r##"class="frame" fill="none" height="576" stroke="#222" stroke-width="0.8" width="288" x="104" y="72""##));
//! ```

/// Pixels per degree, on both axes.
pub(crate) const SCALE: f64 = 1.6;
/// Left edge of the diagram's plot area.
pub(crate) const X0: f64 = 104.0;
/// Top of the plot area (phi = 360); room above for the title and, on squeezing diagrams, the
/// delta2 axis.
pub(crate) const Y0: f64 = 72.0;
pub(crate) const PLOT_W: f64 = 180.0 * SCALE;
pub(crate) const PLOT_H: f64 = 360.0 * SCALE;
/// The part panel, right of the diagram.
pub(crate) const PANEL_X: f64 = X0 + PLOT_W + 64.0;
pub(crate) const PANEL_Y: f64 = Y0;
pub(crate) const PANEL_W: f64 = 340.0;
pub(crate) const PANEL_H: f64 = 330.0;
/// The figure's width without a callout column.
#[cfg(test)]
pub(crate) const WIDTH: f64 = PANEL_X + PANEL_W + 16.0;
pub(crate) const HEIGHT: f64 = Y0 + PLOT_H + 58.0;
/// Squeezing diagrams: the extra room right of the frame for the phi2 numbers (the `e_k`
/// labels move out past them), the panel moved right by as much, and the part box's height
/// (the final-configuration sketches go below it).
pub(crate) const SQ_AXIS_ROOM: f64 = 44.0;
pub(crate) const SQ_PANEL_X: f64 = PANEL_X + SQ_AXIS_ROOM;
pub(crate) const SQ_PART_H: f64 = 240.0;

pub(crate) fn x_of(delta: f64) -> f64 {
    X0 + delta * SCALE
}

pub(crate) fn y_of(phi: f64) -> f64 {
    Y0 + PLOT_H - phi * SCALE
}

pub(crate) fn screen(p: [f64; 2]) -> [f64; 2] {
    [x_of(p[0]), y_of(p[1])]
}

/// Where the `(delta, phi)` plot lies in every diagram drawing (all kinds, plain or
/// guaranteed), in the SVG's user units (its `viewBox`): what a viewer needs to turn a pointer
/// position into a move and a move into a mark. `delta` grows to the right from `left`, `phi`
/// grows upwards from the plot's bottom `top + 360 * px_per_deg`, both `px_per_deg` per degree
/// (the plot is clipped to that rectangle, `sg-plot-clip`).
///
/// # Example
///
/// ```
/// let f = suregrasp_render::plot_frame();
/// let [x, y] = f.to_svg(45.0, 230.0);
/// let [delta, phi] = f.to_move(x, y);
/// assert!((delta - 45.0).abs() < 1e-12 && (phi - 230.0).abs() < 1e-12);
/// assert!(f.to_svg(0.0, 360.0) == [f.left, f.top]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotFrame {
    /// The SVG x of `delta = 0`.
    pub left: f64,
    /// The SVG y of `phi = 360` (the top of the plot).
    pub top: f64,
    /// SVG units per degree, on both axes.
    pub px_per_deg: f64,
}

impl PlotFrame {
    /// The SVG point of the move `(delta, phi)` (phi in `[0, 360]`).
    pub fn to_svg(&self, delta: f64, phi: f64) -> [f64; 2] {
        [
            self.left + delta * self.px_per_deg,
            self.top + (360.0 - phi) * self.px_per_deg,
        ]
    }
    /// The move `[delta, phi]` at the SVG point `(x, y)` (not reduced to the plot).
    pub fn to_move(&self, x: f64, y: f64) -> [f64; 2] {
        [
            (x - self.left) / self.px_per_deg,
            360.0 - (y - self.top) / self.px_per_deg,
        ]
    }
}

/// The plot frame of the drawings this crate makes ([`PlotFrame`]).
pub fn plot_frame() -> PlotFrame {
    PlotFrame {
        left: X0,
        top: Y0,
        px_per_deg: SCALE,
    }
}
