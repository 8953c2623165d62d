//! Fonts, sizes, fixed colours, dash patterns and number formatting shared by the drawing
//! code (the per-edge and per-grasp colours are in `palette`).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! assert!(svg.contains("font-family=\"DejaVu Sans, Arial, sans-serif\""));
//! ```

use crate::fonts::{self, Weight};

/// The generic font stack used for every text element.
pub const FONT_FAMILY: &str = "DejaVu Sans, Arial, sans-serif";

/// Parts with more edges than this get no per-feature labels.
pub(crate) const MAX_LABELLED_FEATURES: usize = 24;

/// Dash pattern of the edge-flat lines on squeezing diagrams (and their leaders).
pub(crate) const EDGE_LINE_DOTS: &str = "1.5 2.5";
/// Dash pattern of seek lines: heavy dashes (Figure 42).
pub(crate) const SEEK_DASH: &str = "10 5";

pub(crate) const TITLE_SIZE: f64 = 16.0;
pub(crate) const AXIS_TITLE_SIZE: f64 = 13.0;
pub(crate) const TICK_SIZE: f64 = 11.0;
pub(crate) const LABEL_SIZE: f64 = 12.0;
pub(crate) const REGION_LABEL_SIZE: f64 = 15.0;
pub(crate) const SMALL_REGION_LABEL_SIZE: f64 = 12.0;
pub(crate) const WEDGED_LABEL_SIZE: f64 = 12.0;
pub(crate) const SMALL_SIZE: f64 = 9.5;

/// Fill of the hatched "rolls forever" region's background and its hatch lines.
pub const ROLLS_BACKGROUND: &str = "#e6e6e6";
pub const ROLLS_HATCH: &str = "#8c8c8c";
/// Text colour of the "rolls" label and of unstable features.
pub const NEUTRAL_TEXT: &str = "#333333";
/// Background and hatch lines of an avoidance region (squeezing wedges, Figure 41/42).
pub const AVOID_BACKGROUND: &str = "#ffffff";
pub const AVOID_HATCH: &str = "#555555";
/// Untouchable edges (Section VII): the dashed line, the pale band beneath it and the legend
/// text (a warning red-orange, unlike any edge colour's shades).
pub const UNTOUCHABLE: &str = "#d9480f";
pub const UNTOUCHABLE_BAND: &str = "#ffd8a8";
pub const UNTOUCHABLE_TEXT: &str = "#a33206";
/// The fingers (squeezing planes) in the final-configuration sketches.
pub const FINGER: &str = "#4a4a4a";

/// A coordinate for the SVG text: rounded to 1/100 px, without trailing zeros or `-0`.
pub fn num(x: f64) -> String {
    let r = (x * 100.0).round() / 100.0 + 0.0;
    format!("{r}")
}

/// Advance width of `text` at `size` px, regular weight, in the embedded font (what the
/// layout reserves; see [`crate::fonts`]).
pub fn text_width(text: &str, size: f64) -> f64 {
    fonts::text_width(text, size, Weight::Normal)
}

/// [`text_width`] for bold text.
pub fn bold_width(text: &str, size: f64) -> f64 {
    fonts::text_width(text, size, Weight::Bold)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_format() {
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.3456), "12.35");
        assert_eq!(num(100.0), "100");
    }
}
