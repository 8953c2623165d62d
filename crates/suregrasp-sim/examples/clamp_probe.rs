//! The clamp depth against the (V-V) wedge boundary of the square (mu 0.25: wedged for
//! `|phi - 45| < atan(0.25)`): squeezes from just inside and just outside the boundary, on
//! tables of low to high friction, for two clamp depths. The analysis says the table's friction
//! does not matter; the simulation agrees once the clamp (the squeezing force) is deep enough.
//!
//! Run: `cargo run --release -p suregrasp-sim --example clamp_probe`.
use suregrasp_core::part::Part;
use suregrasp_sim::{simulate, Friction, Motion, Move, Settings};
fn main() {
    let (sq, _) = Part::new(
        "square",
        &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
        Some([5.0, 5.0]),
        0.25,
    )
    .unwrap();
    let alpha = 0.25f64.atan().to_degrees();
    let configs: Vec<(&str, Settings)> = vec![
        (
            "depth 0.003",
            Settings {
                clamp_depth: 0.003,
                ..Settings::default()
            },
        ),
        (
            "depth 0.01",
            Settings {
                clamp_depth: 0.01,
                ..Settings::default()
            },
        ),
        (
            "depth 0.03",
            Settings {
                clamp_depth: 0.03,
                ..Settings::default()
            },
        ),
    ];
    for table_mu in [0.2, 0.5, 0.8] {
        for (name, s) in &configs {
            // x < 0: inside the wedge region; x > 0: outside it, by x degrees.
            let mut row = format!("table {table_mu} {name:>11}:");
            for x in [-3.0, -1.0, -0.5, 0.5, 1.0, 2.0, 3.0] {
                let phi = 45.0 - alpha - x;
                let mv = Move {
                    motion: Motion::Squeeze,
                    phi,
                    delta: 90.0,
                    delay: None,
                };
                let r = simulate(
                    &sq,
                    &mv,
                    Friction {
                        finger_mu: 0.25,
                        table_mu,
                    },
                    s,
                )
                .unwrap();
                row += &format!("  {x}: {:?} {:.1}", r.end, r.final_phi);
            }
            println!("{row}");
        }
    }
}
