//! The Rust side of the Python overhead measurement (`bench/plan_overhead.py`): the time of one
//! `Analysis::plan()` for the requests that script times from Python, as the best of several
//! rounds of repeated calls.
//!
//! `cargo run --release -p suregrasp-py --example plan_time --features timing-example`

use std::time::Instant;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::Uncertainty;

/// Brost's Figure 3 setting.
const FIGURE3: Uncertainty = Uncertainty {
    mu_min: 0.15,
    mu_max: 0.35,
    phi: 5.0,
    ori: 50.0,
    delta: 5.0,
};

/// An n-gon on an ellipse (the script's `ellipse_gon`).
fn ellipse_gon(n: usize) -> Part {
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            [20.0 * a.cos(), 11.0 * a.sin()]
        })
        .collect();
    Part::new(&format!("ellipse{n}"), &pts, Some([0.7, -0.4]), 0.3)
        .expect("a valid part")
        .0
}

fn main() {
    let triangle = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .expect("a valid part")
    .0;
    let requests = [
        (
            "triangle avoiding e1",
            triangle.clone(),
            Spec {
                avoid: vec![0],
                ..Spec::nominal(&triangle)
            },
        ),
        (
            "triangle nominal",
            triangle.clone(),
            Spec::nominal(&triangle),
        ),
        ("triangle figure3", triangle.clone(), Spec::under(FIGURE3)),
        ("ellipse10 figure3", ellipse_gon(10), Spec::under(FIGURE3)),
        ("ellipse100 figure3", ellipse_gon(100), Spec::under(FIGURE3)),
    ];
    for (name, part, spec) in requests {
        let a = Analysis::new(&part, &spec).expect("a valid spec");
        // About 0.2 s per round, 7 rounds; the best round's mean.
        let t = Instant::now();
        std::hint::black_box(a.plan());
        let once = t.elapsed().as_secs_f64();
        let n = ((0.2 / once) as usize).clamp(1, 100_000);
        let best = (0..7)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..n {
                    std::hint::black_box(a.plan());
                }
                t.elapsed().as_secs_f64() / n as f64
            })
            .fold(f64::INFINITY, f64::min);
        println!(
            "{name}: {:.3} us per plan ({n} calls per round)",
            best * 1e6
        );
    }
}
