//! Prints estimated against dropped pose frequencies for the shipped meshes and a box:
//! `cargo run --release -p suregrasp-sim --example drop_table [DROPS]`.

use suregrasp_mesh::{analyse, mass_properties, shapes, Mesh};
use suregrasp_sim::mesh3d::{drop_statistics, DropSettings};

fn main() {
    let drops = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(300);
    let mut parts = vec![(
        "box 1x2x4 cm".to_string(),
        shapes::cuboid([0.01, 0.02, 0.04]),
    )];
    parts.extend(
        shapes::examples()
            .into_iter()
            .map(|(n, s)| (n.to_string(), s)),
    );
    for (name, (v, t)) in parts {
        let m = Mesh::new(v, t).unwrap();
        let mp = mass_properties(&m);
        let a = analyse(&m, mp.centre_of_mass).unwrap();
        for height in [0.001, 0.05] {
            let s = DropSettings {
                drops,
                seed: 1,
                height_m: height,
                ..DropSettings::default()
            };
            let t0 = std::time::Instant::now();
            let st = drop_statistics(&m, &mp, &a, &s);
            let f = st.frequencies();
            let row: Vec<String> = a
                .poses
                .iter()
                .zip(&f)
                .map(|(p, g)| format!("{:.3}/{:.3}", p.probability, g))
                .collect();
            println!(
                "| {name} | {} mm | {drops} | {} | {} | {:.1} s |",
                height * 1000.0,
                row.join(" "),
                st.unsettled,
                t0.elapsed().as_secs_f64()
            );
        }
    }
}
