//! Poses and per-pose planar outlines of ~100,000-triangle meshes.
//!
//! * `nut_100k`: the hex nut with a 12,504-gon hole (100,032 triangles): few hull faces, many
//!   coplanar and collinear points (the flats are subdivided to match the hole).
//! * `bar_100k`: a round bar (a 25,000-gon prism, 100,000 triangles): 25,002 hull faces, each
//!   side strip a stable pose (a real cylinder rolls; its facets each hold it), so the outlines
//!   are timed for the 8 likeliest poses only.
//!
//! Reading (parsing a binary STL of the nut) is timed separately.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses, Mesh, Unit};

fn bar(n: usize) -> shapes::Solid {
    let profile: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            [0.01 * a.cos(), 0.01 * a.sin()]
        })
        .collect();
    shapes::prism(&profile, 0.05)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("mesh_100k");
    g.sample_size(10);
    let (v, t) = shapes::hex_nut_with(2084);
    let nut = Mesh::new(v.clone(), t.clone()).unwrap();
    let stl = shapes::binary_stl(&v, &t, Unit::Mm);
    let (bv, bt) = bar(25_000);
    let round = Mesh::new(bv, bt).unwrap();
    eprintln!(
        "nut: {} triangles, bar: {} triangles",
        nut.triangles().len(),
        round.triangles().len()
    );
    g.bench_function("nut_read_binary_stl", |b| {
        b.iter(|| Mesh::from_stl(black_box(&stl[..]), Unit::Mm).unwrap())
    });
    g.bench_function("nut_poses", |b| {
        b.iter(|| stable_poses(&nut, mass_properties(&nut).centre_of_mass).unwrap())
    });
    g.bench_function("nut_poses_and_all_outlines", |b| {
        b.iter(|| {
            let p = stable_poses(&nut, mass_properties(&nut).centre_of_mass).unwrap();
            p.iter()
                .map(|q| {
                    planar_outline(&nut, q, q.default_band())
                        .unwrap()
                        .outline
                        .len()
                })
                .sum::<usize>()
        })
    });
    g.bench_function("bar_poses", |b| {
        b.iter(|| stable_poses(&round, mass_properties(&round).centre_of_mass).unwrap())
    });
    g.bench_function("bar_poses_and_8_outlines", |b| {
        b.iter(|| {
            let p = stable_poses(&round, mass_properties(&round).centre_of_mass).unwrap();
            p.iter()
                .take(8)
                .map(|q| {
                    planar_outline(&round, q, q.default_band())
                        .unwrap()
                        .outline
                        .len()
                })
                .sum::<usize>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
