//! The simulation picture (`suregrasp simulate --svg`): axes in millimetres, a scale bar of
//! the right length, arrowheads that exist, numbered poses with their times, no text over
//! another, and a PNG.

mod common;

use common::*;
use suregrasp_render::simulation::{simulation_svg, SimSnapshot, Simulation, MAX_POSES};
use suregrasp_render::svg_to_png;

/// A push: a 40 x 20 mm box pushed up 60 mm by finger 1, turning 30 degrees, with finger 2
/// entering above it at the end (a squeeze).
fn push(n: usize) -> Simulation {
    let snapshots = (0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            let (s, c) = (30f64 * t).to_radians().sin_cos();
            let (x, y) = (5.0 * t, 60.0 * t);
            let corners = [[-20.0, 0.0], [20.0, 0.0], [20.0, 20.0], [-20.0, 20.0]];
            let outline: Vec<[f64; 2]> = corners
                .iter()
                .map(|p| [x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]])
                .collect();
            let low = outline.iter().map(|p| p[1]).fold(f64::MAX, f64::min);
            let high = outline.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
            let mut fingers = vec![Some([[-40.0, low], [40.0, low]])];
            if i + 2 >= n {
                fingers.push(Some([[40.0, high], [-40.0, high]]));
            }
            SimSnapshot {
                time_s: 4.0 * t,
                cof: [x, y + 10.0],
                outline,
                fingers,
            }
        })
        .collect();
    Simulation {
        title: "box: squeeze, phi 0.00, delta 80.00: (e1,e3)".to_string(),
        snapshots,
        motion: vec![[0.17, 0.98], [0.17, -0.98]],
    }
}

#[test]
fn the_picture_has_axes_a_scale_bar_and_arrowheads() {
    let sim = push(30);
    let doc = simulation_svg(&sim);
    let els = elements(&doc);
    // Axes: numbers in mm along x and y, evenly spaced, increasing right and up.
    let ticks = |class: &str| -> Vec<(f64, f64)> {
        let axis = els.iter().position(|e| e.has_class(class)).unwrap();
        els.iter()
            .filter(|e| e.parents.contains(&axis) && e.has_class("tick-label"))
            .map(|e| {
                let at = if class == "axis-x" {
                    e.num("x")
                } else {
                    e.num("y")
                };
                (e.text.parse::<f64>().unwrap(), at)
            })
            .collect()
    };
    let (xs, ys) = (ticks("axis-x"), ticks("axis-y"));
    assert!(xs.len() >= 3 && ys.len() >= 3, "{xs:?} {ys:?}");
    let px_per_mm = (xs[1].1 - xs[0].1) / (xs[1].0 - xs[0].0);
    assert!(px_per_mm > 0.0);
    for w in xs.windows(2) {
        assert!(((w[1].1 - w[0].1) / (w[1].0 - w[0].0) - px_per_mm).abs() < 0.02);
    }
    for w in ys.windows(2) {
        // The same scale up the page (screen y falls as table y grows).
        assert!(((w[0].1 - w[1].1) / (w[1].0 - w[0].0) - px_per_mm).abs() < 0.02);
    }
    // The range covers the motion: 0 to 60 mm up.
    assert!(ys.first().unwrap().0 <= 0.0 && ys.last().unwrap().0 >= 60.0);
    assert!(els.iter().any(|e| e.text == "x (mm, table frame)"));
    assert!(els.iter().any(|e| e.text == "y (mm)"));

    // The scale bar: as long as it says, at the axes' scale.
    let bar = els.iter().position(|e| e.has_class("scale-bar")).unwrap();
    let mm: f64 = els[bar].num("data-mm");
    let label = els
        .iter()
        .find(|e| e.parents.contains(&bar) && e.tag == "text")
        .unwrap();
    assert_eq!(label.text, format!("{mm} mm"));
    let path = els
        .iter()
        .find(|e| e.parents.contains(&bar) && e.tag == "path")
        .unwrap();
    let pts = path_points(&path.attrs["d"]);
    let len = (pts[1][0] - pts[0][0]).abs();
    assert!((len - mm * px_per_mm).abs() < 0.05, "{len} px for {mm} mm");

    // Arrowheads: every marker-end names a defined marker with a head; both fingers' motions
    // and the COF's path carry one.
    let markers: Vec<&str> = els
        .iter()
        .filter(|e| e.tag == "marker")
        .map(|e| e.attrs["id"].as_str())
        .collect();
    let mut ends = 0;
    for e in els.iter().filter(|e| e.attrs.contains_key("marker-end")) {
        let id = e.attrs["marker-end"]
            .trim_start_matches("url(#")
            .trim_end_matches(')');
        assert!(markers.contains(&id), "{id} undefined");
        ends += 1;
    }
    assert!(ends >= 3);
    for k in ["1", "2"] {
        assert!(els.iter().any(|e| e.has_class("motion")
            && e.attrs["data-finger"] == k
            && e.attrs.contains_key("marker-end")));
    }
    assert!(els
        .iter()
        .any(|e| e.has_class("cof-path") && e.attrs.contains_key("marker-end")));
}

#[test]
fn poses_are_numbered_fading_and_timed() {
    let sim = push(30);
    let els = elements(&simulation_svg(&sim));
    let poses: Vec<&El> = els.iter().filter(|e| e.has_class("pose")).collect();
    assert_eq!(poses.len(), MAX_POSES);
    // Numbered 1.. in time order, first at rest and last at the end.
    let times: Vec<f64> = poses.iter().map(|p| p.num("data-time")).collect();
    assert_eq!(times[0], 0.0);
    assert_eq!(*times.last().unwrap(), 4.0);
    assert!(times.windows(2).all(|w| w[0] < w[1]));
    for (k, p) in poses.iter().enumerate() {
        assert_eq!(p.attrs["data-pose"], (k + 1).to_string());
    }
    // The legend gives each pose's time.
    let stamps: Vec<&str> = els
        .iter()
        .filter(|e| e.has_class("time-stamp"))
        .map(|e| e.text.as_str())
        .collect();
    assert_eq!(stamps.len(), MAX_POSES);
    assert_eq!(stamps[0], "t = 0.00 s");
    assert_eq!(stamps[MAX_POSES - 1], "t = 4.00 s");
    // Fading: each outline darker than the one before (sum of its RGB), the last bold.
    let outlines: Vec<&El> = els.iter().filter(|e| e.has_class("pose-outline")).collect();
    let lightness: Vec<u32> = outlines
        .iter()
        .map(|o| {
            let h = o.attrs["stroke"].trim_start_matches('#');
            (0..3)
                .map(|i| u32::from_str_radix(&h[2 * i..2 * i + 2], 16).unwrap())
                .sum()
        })
        .collect();
    assert!(lightness.windows(2).all(|w| w[0] > w[1]), "{lightness:?}");
    let widths: Vec<f64> = outlines.iter().map(|o| o.num("stroke-width")).collect();
    assert!(widths[MAX_POSES - 1] > widths[0]);
    // Numbers beside the poses, most of them placed (and never over another text).
    let numbers = els.iter().filter(|e| e.has_class("pose-number")).count();
    assert!(numbers >= MAX_POSES / 2, "{numbers}");
    let doc = simulation_svg(&sim);
    let bad = overlapping_texts(&doc);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    // Finger 2 appears only where it was there.
    let f2 = els
        .iter()
        .filter(|e| e.has_class("finger") && e.attrs["data-finger"] == "2")
        .count();
    assert_eq!(f2, 1, "only in the last pose drawn");
}

#[test]
fn a_short_run_draws_every_snapshot_and_renders() {
    let sim = push(3);
    let doc = simulation_svg(&sim);
    let els = elements(&doc);
    assert_eq!(els.iter().filter(|e| e.has_class("pose")).count(), 3);
    let png = resvg::tiny_skia::Pixmap::decode_png(&svg_to_png(&doc, 1.0).unwrap()).unwrap();
    assert_eq!(
        (png.width() as f64, png.height() as f64),
        (els[0].num("width"), els[0].num("height"))
    );
    // Non-finite input draws no NaN coordinates.
    let mut bad = push(3);
    bad.snapshots[1].outline[0] = [f64::NAN, 0.0];
    bad.snapshots[1].cof = [f64::INFINITY, 0.0];
    let doc = simulation_svg(&bad);
    assert!(!doc.contains("NaN") && !doc.contains("inf"));
    assert!(svg_to_png(&doc, 1.0).is_ok());
}
