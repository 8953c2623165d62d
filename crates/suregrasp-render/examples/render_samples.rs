//! Render sample diagrams to SVG files: `cargo run -p suregrasp-render --example render_samples -- DIR`.
//!
//! Writes `triangle.svg` (the paper's Figure 23 part), `octagon.svg` (regular octagon, mu = 1)
//! and `random200.svg` (a 200-vertex random convex polygon) into DIR (default: the current
//! directory) and prints how long each took.
use std::time::Instant;
use suregrasp_core::{part::Part, push::push_stability};

fn main() {
    let dir = std::env::args().nth(1).unwrap_or_else(|| ".".to_string());
    let tri = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap()
    .0;
    let octagon: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = (22.5 + 45.0 * k as f64).to_radians();
            [a.cos(), a.sin()]
        })
        .collect();
    let oct = Part::new("octagon", &octagon, None, 1.0).unwrap().0;
    let rand = Part::new("random200", &random_convex(200, 7), None, 0.3)
        .unwrap()
        .0;
    for (name, part) in [("triangle", tri), ("octagon", oct), ("random200", rand)] {
        let t = Instant::now();
        let d = push_stability(&part);
        let svg = suregrasp_render::diagram_svg(&part, &d);
        let path = format!("{dir}/{name}.svg");
        std::fs::write(&path, &svg).unwrap();
        println!(
            "{path}: {} vertices, {} regions, {} bytes, {:?}",
            part.len(),
            d.regions.len(),
            svg.len(),
            t.elapsed()
        );
    }
}

/// `n` points on a wobbly ellipse at random angles (a small LCG, no dependencies): convex after
/// the hull, with edges of very different lengths.
fn random_convex(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut s = seed;
    let mut next = move || {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut angles: Vec<f64> = (0..n).map(|_| next() * std::f64::consts::TAU).collect();
    angles.sort_by(f64::total_cmp);
    angles
        .iter()
        .map(|&a| [3.0 * a.cos(), 2.0 * a.sin()])
        .collect()
}
