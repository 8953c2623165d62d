//! PNG output: every shipped diagram rasterises in-process to the expected pixel size and is
//! not blank, its text is drawn (in the embedded font, found without the system), and the
//! layout's text-extent estimate holds against the rasteriser's pixels.

mod common;

use common::*;
use resvg::tiny_skia::Pixmap;
use suregrasp_render::fonts::{text_width, Weight, ASCENT_EM, DESCENT_EM};
use suregrasp_render::{diagram_svg, svg_to_png, RenderError};

fn decode(png: &[u8]) -> Pixmap {
    Pixmap::decode_png(png).expect("a PNG")
}

/// Pixels that are not (nearly) white and opaque.
fn inked(p: &Pixmap) -> usize {
    p.pixels()
        .iter()
        .filter(|c| c.alpha() > 0 && (c.red() < 235 || c.green() < 235 || c.blue() < 235))
        .count()
}

#[test]
fn every_shipped_diagram_renders_at_its_size_and_is_not_blank() {
    for p in shipped_parts() {
        for d in all_diagrams(&p) {
            let what = format!("{} {}", p.name(), d.kind.name());
            let doc = diagram_svg(&p, &d);
            let els = elements(&doc);
            let (w, h) = (els[0].num("width"), els[0].num("height"));
            for scale in [1.0f32, 2.0] {
                let png = svg_to_png(&doc, scale).unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
                let img = decode(&png);
                let want = |v: f64| (v * f64::from(scale)).ceil() as u32;
                assert_eq!((img.width(), img.height()), (want(w), want(h)), "{what}");
                // A white page with a drawing on it: some ink, far from all of it.
                let share = inked(&img) as f64 / (img.width() * img.height()) as f64;
                assert!(share > 0.03 && share < 0.8, "{what}: {share}");
                // Opaque everywhere (the pictures paint their own white background).
                assert!(img.pixels().iter().all(|c| c.alpha() == 255), "{what}");
            }
        }
    }
}

#[test]
fn text_is_drawn_without_the_systems_fonts() {
    let tri = &shipped_parts()[0];
    let doc = diagram_svg(tri, &suregrasp_core::push::push_stability(tri));
    // The same picture without its texts: the texts account for many pixels.
    let mut bare = String::new();
    let mut rest = doc.as_str();
    while let Some(i) = rest.find("<text") {
        bare.push_str(&rest[..i]);
        let j = rest[i..]
            .find("</text>")
            .map(|j| i + j + "</text>".len())
            .unwrap();
        rest = &rest[j..];
    }
    bare.push_str(rest);
    assert!(bare.len() < doc.len());
    let (a, b) = (
        decode(&svg_to_png(&doc, 1.0).unwrap()),
        decode(&svg_to_png(&bare, 1.0).unwrap()),
    );
    let differ = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(x, y)| x != y)
        .count();
    assert!(differ > 5000, "{differ} pixels of text");
}

#[test]
fn bad_requests_are_errors() {
    let tri = &shipped_parts()[0];
    let doc = diagram_svg(tri, &suregrasp_core::push::push_stability(tri));
    assert!(matches!(svg_to_png(&doc, 0.0), Err(RenderError::Scale(_))));
    assert!(matches!(
        svg_to_png(&doc, 1000.0),
        Err(RenderError::Size { .. })
    ));
    assert!(matches!(svg_to_png("<svg", 1.0), Err(RenderError::Svg(_))));
}

/// The ink box of a picture (pixels with any coverage), in its own pixels.
fn ink_box(p: &Pixmap) -> Option<[f64; 4]> {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for y in 0..p.height() {
        for x in 0..p.width() {
            if p.pixel(x, y).is_some_and(|c| c.alpha() > 40) {
                x0 = x0.min(x);
                y0 = y0.min(y);
                x1 = x1.max(x + 1);
                y1 = y1.max(y + 1);
            }
        }
    }
    (x0 <= x1).then_some([x0 as f64, y0 as f64, x1 as f64, y1 as f64])
}

#[test]
fn the_text_extent_estimate_holds_against_the_rasteriser() {
    // Every distinct text of three diagrams, at the size and weight it is drawn with, alone on
    // a transparent page, rasterised at 4x: its ink lies inside the estimated box (advance
    // width, ascent, descent) and fills most of its width.
    let parts = shipped_parts();
    let mut texts: Vec<(String, f64, bool)> = Vec::new();
    for (p, k) in [(&parts[0], 4), (&parts[4], 1), (&parts[3], 0)] {
        let d = &all_diagrams(p)[k];
        for e in elements(&diagram_svg(p, d)) {
            if e.tag != "text" || e.text.trim().is_empty() {
                continue;
            }
            let bold = e.attrs.get("font-weight").is_some_and(|w| w == "bold");
            let t = (e.text.clone(), e.num("font-size"), bold);
            if !texts.contains(&t) {
                texts.push(t);
            }
        }
    }
    assert!(texts.len() > 80, "{}", texts.len());
    let scale = 4.0;
    let mut worst_slack: f64 = 0.0;
    for (content, size, bold) in &texts {
        let w = text_width(
            content,
            *size,
            if *bold { Weight::Bold } else { Weight::Normal },
        );
        let (x, y) = (10.0, 10.0 + size);
        let page = [w + 20.0, size * 2.0 + 20.0];
        let esc = content.replace('&', "&amp;").replace('<', "&lt;");
        let doc = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" font-family="DejaVu Sans, Arial, sans-serif"><text x="{x}" y="{y}" font-size="{size}"{}>{esc}</text></svg>"#,
            page[0],
            page[1],
            if *bold { r#" font-weight="bold""# } else { "" }
        );
        let img = decode(&svg_to_png(&doc, scale as f32).unwrap());
        let ink = ink_box(&img).unwrap_or_else(|| panic!("{content:?} drew nothing"));
        let ink = ink.map(|v| v / scale);
        let est = [x, y - ASCENT_EM * size, x + w, y + DESCENT_EM * size];
        let tol = 0.6; // anti-aliasing, at 4x, in SVG px
        assert!(
            ink[0] >= est[0] - tol
                && ink[2] <= est[2] + tol
                && ink[1] >= est[1] - tol
                && ink[3] <= est[3] + tol,
            "{content:?} at {size}: ink {ink:?} outside the estimate {est:?}"
        );
        // Not much wider than the ink: side bearings, and a space, at most.
        let slack = (est[2] - est[0]) - (ink[2] - ink[0]);
        assert!(
            slack <= 0.35 * size + 1.0,
            "{content:?}: {slack} px to spare"
        );
        worst_slack = worst_slack.max(slack / size);
    }
    assert!(worst_slack > 0.0);
}
