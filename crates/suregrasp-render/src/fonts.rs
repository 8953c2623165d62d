//! The font every picture is laid out with and rasterised in: DejaVu Sans 2.37, regular and
//! bold, embedded in the crate (`fonts/`, Bitstream Vera licence with DejaVu's changes in the
//! public domain: free to embed and redistribute, see `fonts/LICENSE`).
//!
//! The SVGs name it first in their font stack (`DejaVu Sans, Arial, sans-serif`); the PNG
//! rasteriser ([`crate::png`]) is given these bytes and nothing from the system, so text
//! renders the same on a fresh machine. The layout measures text with the same font's glyph
//! advances ([`text_width`]), so what it reserves is what is drawn (Arial, where a browser
//! falls back to it, is narrower).
//!
//! # Example
//!
//! ```
//! use suregrasp_render::fonts::{text_width, Weight};
//! let w = text_width("e1", 12.0, Weight::Normal);
//! assert!(w > 10.0 && w < 16.0, "{w}");
//! assert!(text_width("e1", 12.0, Weight::Bold) > w);
//! ```

use std::sync::OnceLock;

use ttf_parser::Face;

/// DejaVu Sans (Book), version 2.37.
pub const REGULAR: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
/// DejaVu Sans Bold, version 2.37.
pub const BOLD: &[u8] = include_bytes!("../fonts/DejaVuSans-Bold.ttf");
/// The family name the SVGs ask for first.
pub const FAMILY: &str = "DejaVu Sans";

/// Where a line of text reaches above its baseline, in em: the tallest glyphs drawn in labels
/// (capitals, digits, parentheses, φ) stay below it. Checked against the rasteriser's glyph
/// outlines in the tests.
pub const ASCENT_EM: f64 = 0.78;
/// Where it reaches below the baseline, in em (parentheses, p, φ).
pub const DESCENT_EM: f64 = 0.24;

/// The weight of a text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weight {
    /// Regular.
    Normal,
    /// Bold.
    Bold,
}

fn faces() -> &'static [Option<Face<'static>>; 2] {
    static FACES: OnceLock<[Option<Face<'static>>; 2]> = OnceLock::new();
    FACES.get_or_init(|| [Face::parse(REGULAR, 0).ok(), Face::parse(BOLD, 0).ok()])
}

/// Advance width of `text` at `size` px in the embedded font (the sum of the glyph advances;
/// kerning, which only narrows these texts, is ignored). A character the font lacks counts one
/// em; so does every character if the font could not be read (it always can).
pub fn text_width(text: &str, size: f64, weight: Weight) -> f64 {
    let face = &faces()[match weight {
        Weight::Normal => 0,
        Weight::Bold => 1,
    }];
    let Some(f) = face else {
        return text.chars().count() as f64 * size;
    };
    let per_em = f64::from(f.units_per_em().max(1));
    let em: f64 = text
        .chars()
        .map(|c| {
            f.glyph_index(c)
                .and_then(|g| f.glyph_hor_advance(g))
                .map_or(1.0, |a| f64::from(a) / per_em)
        })
        .sum();
    em * size
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_fonts_are_read() {
        assert!(faces().iter().all(Option::is_some));
        // DejaVu Sans: digits are 1303/2048 em wide, a space 651/2048.
        let w = text_width("0123456789", 2048.0, Weight::Normal);
        assert!((w - 13030.0).abs() < 1e-6, "{w}");
        assert!((text_width(" ", 2048.0, Weight::Normal) - 651.0).abs() < 1e-6);
        // Greek and subscripts are in the font (not counted as missing, one em).
        assert!(text_width("φ₁", 10.0, Weight::Normal) < 15.0);
        assert_eq!(text_width("", 10.0, Weight::Bold), 0.0);
    }
}
