//! SVG primitives shared by every drawing: text elements, path data for polygons, polylines
//! and segments, and small vector helpers. Coordinates are written rounded to 1/100 px
//! ([`num`](crate::style::num)).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! // Every text is placed by x, y, size and anchor; coordinates have at most two decimals.
//! assert!(svg.contains("text-anchor=\"middle\"") && svg.contains("font-size=\"12\""));
//! assert!(!svg.contains(".000"));
//! ```

use std::fmt::Write as _;

use svg::node::element::Text;

use crate::fonts::{ASCENT_EM, DESCENT_EM};
use crate::layout::Box2;
use crate::style::{bold_width, num, text_width};

pub(crate) fn text(x: f64, y: f64, content: &str, size: f64, anchor: &str) -> Text {
    Text::new(content)
        .set("x", num(x))
        .set("y", num(y))
        .set("font-size", num(size))
        .set("text-anchor", anchor)
}

/// Text centred (both ways) on `c`.
pub(crate) fn centred_text(c: [f64; 2], content: &str, size: f64) -> Text {
    // The optical centre of lower-case and digit glyphs sits about 0.35 em above the baseline.
    text(c[0], c[1] + 0.35 * size, content, size, "middle")
}

/// A text whose glyph box ([`text_box`]) is centred on `c` (for labels placed as boxes).
pub(crate) fn boxed_text(c: [f64; 2], content: &str, size: f64) -> Text {
    text(
        c[0],
        c[1] + 0.5 * (ASCENT_EM - DESCENT_EM) * size,
        content,
        size,
        "middle",
    )
}

/// The box a text's glyphs take: its advance width in the embedded font, from
/// [`ASCENT_EM`] above the baseline `y` to [`DESCENT_EM`] below, placed by its anchor
/// (`start`, `middle` or `end`).
pub(crate) fn text_box(x: f64, y: f64, content: &str, size: f64, anchor: &str, bold: bool) -> Box2 {
    let w = if bold {
        bold_width(content, size)
    } else {
        text_width(content, size)
    };
    let x0 = match anchor {
        "middle" => x - w / 2.0,
        "end" => x - w,
        _ => x,
    };
    [x0, y - ASCENT_EM * size, x0 + w, y + DESCENT_EM * size]
}

pub(crate) fn polygon_d(d: &mut String, pts: &[[f64; 2]]) {
    for (i, p) in pts.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { "M" } else { "L" },
            num(p[0]),
            num(p[1])
        );
    }
    d.push('Z');
}

/// An open polyline.
pub(crate) fn polyline_d(d: &mut String, pts: &[[f64; 2]]) {
    for (i, p) in pts.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { "M" } else { "L" },
            num(p[0]),
            num(p[1])
        );
    }
}

pub(crate) fn segment_d(d: &mut String, a: [f64; 2], b: [f64; 2]) {
    let _ = write!(
        d,
        "M{} {}L{} {}",
        num(a[0]),
        num(a[1]),
        num(b[0]),
        num(b[1])
    );
}

pub(crate) fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = v[0].hypot(v[1]);
    if l > 0.0 {
        [v[0] / l, v[1] / l]
    } else {
        [0.0, -1.0]
    }
}
