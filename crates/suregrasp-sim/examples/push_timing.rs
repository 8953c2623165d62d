//! Wall time of a 10 cm push (10 cm of normal finger travel after first contact, no early
//! stop) for three parts, and per time step.
//!
//! `cargo run --release -p suregrasp-sim --example push_timing`
use suregrasp_core::part::Part;
use suregrasp_sim::{simulate, Friction, Motion, Move, Settings};

fn main() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let (sq, _) = Part::new(
        "square",
        &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
        None,
        0.25,
    )
    .unwrap();
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|i| {
            let a = (247.5 + 45.0 * i as f64).to_radians();
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    let (oct, _) = Part::new("octagon", &pts, Some([0.0, 0.0]), 1.0).unwrap();
    // The part's diameter is 10 cm: 10 cm of travel is max_travel = 1, and a settle window
    // longer than the push disables the early stop.
    let settings = Settings {
        max_travel: 1.0,
        settle_window: 10.0,
        ..Settings::default()
    };
    for p in [&tri, &sq, &oct] {
        let n = 10;
        let t = std::time::Instant::now();
        let mut steps = 0;
        for _ in 0..n {
            let mv = Move {
                motion: Motion::Push,
                phi: 0.0,
                delta: 90.0,
                delay: None,
            };
            let f = Friction {
                finger_mu: p.mu(),
                table_mu: 0.3,
            };
            steps = simulate(p, &mv, f, &settings).unwrap().trajectory.steps;
        }
        let per = t.elapsed() / n;
        println!(
            "{:>8}: 10 cm push, {steps} steps: {:.1} ms per push, {:.1} us per step",
            p.name(),
            per.as_secs_f64() * 1e3,
            per.as_secs_f64() * 1e6 / steps as f64
        );
    }
}
