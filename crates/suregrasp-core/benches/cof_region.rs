//! What a COF region costs (issue 12): every guaranteed diagram of random convex n-gons under a
//! friction interval alone, and under the same interval with the COF known only to a disk.
//! The COF disk widens each push band's switch angle to an interval, the same machinery as the
//! friction interval, so the two should stay within a small constant factor of each other.
//!
//! Run: `cargo bench -p suregrasp-core --bench cof_region`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::Uncertainty;

/// A random convex polygon: `n` random angles on a 3 x 2 ellipse, COF at the area centroid.
fn random_convex(n: usize, seed: u64) -> Part {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut angles: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    let pts: Vec<[f64; 2]> = angles
        .iter()
        .map(|a| [3.0 * a.cos(), 2.0 * a.sin()])
        .collect();
    Part::new("random", &pts, None, 0.3).expect("valid part").0
}

/// The largest of 0.1, 0.05, 0.02 (about 2 %, 1 %, 0.4 % of the part's size) whose disk fits.
fn disk(part: &Part) -> CofRegion {
    [0.1, 0.05, 0.02]
        .into_iter()
        .map(|radius| CofRegion::Disk {
            center: part.cof(),
            radius,
        })
        .find(|r| r.validate(part).is_ok())
        .expect("a small disk fits")
}

fn cof_region(c: &mut Criterion) {
    let u = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        ..Uncertainty::exact(0.25)
    };
    for (name, with_disk) in [
        ("diagrams_mu_interval", false),
        ("diagrams_mu_interval_cof_disk", true),
    ] {
        let mut g = c.benchmark_group(name);
        g.sample_size(10);
        for n in [3usize, 10, 100, 1000] {
            let part = random_convex(n, 7);
            let mut spec = Spec::under(u);
            if with_disk {
                spec.cof = disk(&part);
            }
            g.throughput(Throughput::Elements(n as u64));
            g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
                b.iter(|| {
                    Analysis::new(std::hint::black_box(p), &spec)
                        .unwrap()
                        .diagrams()
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, cof_region);
criterion_main!(benches);
