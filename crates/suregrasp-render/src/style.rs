//! Colours, fonts and number formatting shared by the drawing code.

/// The generic font stack used for every text element.
pub const FONT_FAMILY: &str = "DejaVu Sans, Arial, sans-serif";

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

/// The shades of one edge's (or one grasp's) colour: a light fill for its region, a medium
/// stroke for the edge in the part drawing and a dark shade for text (legible on white and on
/// the fill); `light` is an even paler fill, for shading that must not dominate (the squeeze
/// basins of Figure 42).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeColour {
    pub fill: String,
    pub light: String,
    pub stroke: String,
    pub text: String,
}

/// Hand-picked, well separated hues for the first edges; later edges step by the golden angle
/// so that any two consecutive edges still differ strongly.
const HUES: [f64; 8] = [212.0, 28.0, 128.0, 282.0, 354.0, 178.0, 48.0, 318.0];

/// The colour of edge `k` (0-based); grasps use the same sequence, indexed by their seek line.
pub fn edge_colour(k: usize) -> EdgeColour {
    let h = if k < HUES.len() {
        HUES[k]
    } else {
        (HUES[HUES.len() - 1] + (k - HUES.len() + 1) as f64 * 137.507_764).rem_euclid(360.0)
    };
    EdgeColour {
        fill: hsl(h, 0.78, 0.86),
        light: hsl(h, 0.7, 0.94),
        stroke: hsl(h, 0.62, 0.48),
        text: hsl(h, 0.75, 0.27),
    }
}

/// `#rrggbb` of an HSL colour (hue in degrees, saturation and lightness in `[0, 1]`).
fn hsl(h: f64, s: f64, l: f64) -> String {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h.rem_euclid(360.0) / 60.0;
    let x = c * (1.0 - (hp.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let byte = |v: f64| ((v + m).clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b))
}

/// The colour of a grasp that is not among the part's seek lines (not expected; grey).
pub fn unknown_grasp_colour() -> EdgeColour {
    EdgeColour {
        fill: "#dddddd".to_string(),
        light: "#eeeeee".to_string(),
        stroke: "#888888".to_string(),
        text: NEUTRAL_TEXT.to_string(),
    }
}

/// A coordinate for the SVG text: rounded to 1/100 px, without trailing zeros or `-0`.
pub fn num(x: f64) -> String {
    let r = (x * 100.0).round() / 100.0 + 0.0;
    format!("{r}")
}

/// Approximate advance width of `text` at `size` px in DejaVu Sans (about 0.62 em per glyph on
/// average for the short labels drawn here); used only to reserve room for labels.
pub fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * 0.62 * size
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hsl_primaries_and_number_format() {
        assert_eq!(hsl(0.0, 1.0, 0.5), "#ff0000");
        assert_eq!(hsl(120.0, 1.0, 0.5), "#00ff00");
        assert_eq!(hsl(240.0, 1.0, 0.5), "#0000ff");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.3456), "12.35");
        assert_eq!(num(100.0), "100");
    }

    #[test]
    fn edge_colours_are_distinct() {
        let c: Vec<_> = (0..40).map(|k| edge_colour(k).fill).collect();
        for i in 0..c.len() {
            assert_ne!(c[i], c[(i + 1) % c.len()]);
        }
    }
}
