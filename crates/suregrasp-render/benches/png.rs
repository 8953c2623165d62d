//! Drawing pictures: the SVG of a diagram, and that SVG as PNG (`--png`).
//!
//! * `svg_*`: `diagram_svg` of the triangle's squeeze-grasp diagram and of a 12-gon's (labels,
//!   callouts and patterns), the diagram computed beforehand.
//! * `png_*`: `svg_to_png` of the same SVGs at scale 1 (parse, lay out text, rasterise,
//!   encode), about 850 x 650 pixels.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use suregrasp_core::grasp::squeeze_grasp;
use suregrasp_core::part::Part;
use suregrasp_render::{diagram_svg, svg_to_png};

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("pictures");
    g.sample_size(20);
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let pts: Vec<[f64; 2]> = (0..12)
        .map(|k| {
            let a = (30.0 * f64::from(k) + 1.0).to_radians();
            [2.0 * a.cos(), a.sin()]
        })
        .collect();
    let (gon, _) = Part::new("12-gon", &pts, None, 0.3).unwrap();
    for (name, part) in [("triangle", &tri), ("12gon", &gon)] {
        let d = squeeze_grasp(part);
        let svg = diagram_svg(part, &d);
        g.bench_function(format!("svg_{name}"), |b| {
            b.iter(|| diagram_svg(black_box(part), black_box(&d)))
        });
        g.bench_function(format!("png_{name}"), |b| {
            b.iter(|| svg_to_png(black_box(&svg), 1.0).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
