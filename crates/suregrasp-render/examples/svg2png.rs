//! Rasterise an SVG file with the crate's own renderer (and font):
//! `cargo run --release -p suregrasp-render --example svg2png -- IN.svg OUT.png [SCALE [X Y W H]]`;
//! with `X Y W H` only that part of the picture (SVG pixels) is drawn.
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let (Some(input), Some(output)) = (a.first(), a.get(1)) else {
        return Err("usage: svg2png IN.svg OUT.png [SCALE [X Y W H]]".into());
    };
    let scale: f32 = a.get(2).map_or(Ok(1.0), |s| s.parse())?;
    let mut svg = std::fs::read_to_string(input)?;
    if a.len() >= 7 {
        let v: Vec<f64> = a[3..7]
            .iter()
            .map(|s| s.parse())
            .collect::<Result<_, _>>()?;
        // Replace the root's size and view box (the crate writes width, height, viewBox first).
        let end = svg.find('>').ok_or("no root element")?;
        let root = &svg[..end];
        let rest = &svg[end..];
        let mut out = String::new();
        for attr in root.split(' ') {
            if attr.starts_with("width=")
                || attr.starts_with("height=")
                || attr.starts_with("viewBox=")
            {
                continue;
            }
            if attr.starts_with('0') || attr.chars().next().is_some_and(|c| c.is_ascii_digit()) {
                continue; // the rest of an old viewBox value
            }
            out.push_str(attr);
            out.push(' ');
        }
        out.push_str(&format!(
            "width=\"{}\" height=\"{}\" viewBox=\"{} {} {} {}\"",
            v[2], v[3], v[0], v[1], v[2], v[3]
        ));
        svg = out + rest;
    }
    std::fs::write(output, suregrasp_render::svg_to_png(&svg, scale)?)?;
    Ok(())
}
