//! PNG output: an SVG string rasterised in-process by `resvg` (parsing by `usvg`, drawing by
//! `tiny-skia`), with text in the embedded font ([`crate::fonts`]) and nothing read from the
//! system: no font files, no images, no network. The same SVG gives the same pixels on any
//! machine with the same crate versions.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &push_stability(&tri));
//! let png = suregrasp_render::svg_to_png(&svg, 1.0).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! // std::fs::write("triangle.png", png).unwrap();
//! ```

use std::sync::{Arc, OnceLock};

use resvg::tiny_skia;
use resvg::usvg::{self, fontdb};

use crate::fonts;

/// The most pixels a PNG may have (width x height): 2^26, 64 megapixels, about 256 MB of
/// pixel memory while drawing.
pub const MAX_PIXELS: u64 = 1 << 26;

/// Why an SVG could not be turned into a PNG.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum RenderError {
    /// The scale is not a finite number above 0.
    #[error("the scale must be a finite number above 0, got {0}")]
    Scale(f32),
    /// The SVG could not be read.
    #[error("cannot read the SVG: {0}")]
    Svg(String),
    /// The picture at this scale is empty or has more than [`MAX_PIXELS`] pixels.
    #[error("a {width} x {height} px picture is not drawn (at most {MAX_PIXELS} pixels, at least 1 x 1)")]
    Size {
        /// Width in pixels at the requested scale (rounded up).
        width: u64,
        /// Height in pixels at the requested scale (rounded up).
        height: u64,
    },
    /// Encoding the pixels failed.
    #[error("cannot encode the PNG: {0}")]
    Encode(String),
}

/// The font database handed to usvg: the embedded DejaVu Sans, regular and bold, also standing
/// for the generic families (so `sans-serif`, `Arial` and unknown names fall back to it).
fn font_db() -> Arc<fontdb::Database> {
    static DB: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = fontdb::Database::new();
        db.load_font_data(fonts::REGULAR.to_vec());
        db.load_font_data(fonts::BOLD.to_vec());
        db.set_sans_serif_family(fonts::FAMILY);
        db.set_serif_family(fonts::FAMILY);
        db.set_monospace_family(fonts::FAMILY);
        db.set_cursive_family(fonts::FAMILY);
        db.set_fantasy_family(fonts::FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// The usvg options every picture is read with.
pub(crate) fn options() -> usvg::Options<'static> {
    usvg::Options {
        font_family: fonts::FAMILY.to_string(),
        fontdb: font_db(),
        ..usvg::Options::default()
    }
}

/// The SVG document `svg` as PNG bytes, `scale` device pixels per SVG pixel (1.0: the SVG's
/// own `width` x `height`, rounded up; 2.0 for a sharp picture on a high-density screen). A
/// white background is not added: the pictures of this crate paint their own.
///
/// Errors: a scale that is not finite and above 0, an SVG usvg cannot read, a picture of more
/// than [`MAX_PIXELS`] pixels at that scale, or a failed encoding. Never panics.
pub fn svg_to_png(svg: &str, scale: f32) -> Result<Vec<u8>, RenderError> {
    let pixmap = rasterise(svg, scale)?;
    pixmap
        .encode_png()
        .map_err(|e| RenderError::Encode(e.to_string()))
}

/// The pixels of `svg` at `scale` (see [`svg_to_png`]).
pub(crate) fn rasterise(svg: &str, scale: f32) -> Result<tiny_skia::Pixmap, RenderError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(RenderError::Scale(scale));
    }
    let tree =
        usvg::Tree::from_str(svg, &options()).map_err(|e| RenderError::Svg(e.to_string()))?;
    let size = tree.size();
    let px = |v: f32| f64::from(v * scale).ceil();
    let (w, h) = (px(size.width()), px(size.height()));
    let too_big = !(w >= 1.0 && h >= 1.0) || w * h > MAX_PIXELS as f64;
    let size_error = || RenderError::Size {
        width: w.max(0.0) as u64,
        height: h.max(0.0) as u64,
    };
    if too_big {
        return Err(size_error());
    }
    let mut pixmap = tiny_skia::Pixmap::new(w as u32, h as u32).ok_or_else(size_error)?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    Ok(pixmap)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20"><rect width="40" height="20" fill="white"/><text x="2" y="15" font-size="14" font-family="Nonexistent, sans-serif">Hi</text></svg>"#;

    #[test]
    fn size_follows_the_scale_and_text_is_drawn() {
        let p = rasterise(SMALL, 1.0).unwrap();
        assert_eq!((p.width(), p.height()), (40, 20));
        let p2 = rasterise(SMALL, 2.5).unwrap();
        assert_eq!((p2.width(), p2.height()), (100, 50));
        // The text is drawn (dark pixels), in a font found without the system.
        let dark = p.pixels().iter().filter(|c| c.red() < 100).count();
        assert!(dark > 10, "{dark}");
        let png = svg_to_png(SMALL, 1.0).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        for s in [0.0, -1.0, f32::NAN, f32::INFINITY] {
            assert!(
                matches!(svg_to_png(SMALL, s), Err(RenderError::Scale(_))),
                "{s}"
            );
        }
        assert!(matches!(
            svg_to_png("not svg", 1.0),
            Err(RenderError::Svg(_))
        ));
        assert!(matches!(
            svg_to_png(SMALL, 1e6),
            Err(RenderError::Size { .. })
        ));
        let e = svg_to_png(SMALL, 1e6).unwrap_err().to_string();
        assert!(e.contains("40000000 x 20000000"), "{e}");
    }
}
