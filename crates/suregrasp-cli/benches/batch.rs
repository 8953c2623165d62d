//! Throughput of `suregrasp batch` on random convex 10-gons (the core benchmark's parts:
//! random angles on a 3 x 2 ellipse, mu 0.3, COF at the centroid), nominal, against the
//! ceiling the core sets: the same plans in-process on as many threads, with no reading,
//! no JSON and no file.
//!
//! Run: `cargo bench -p suregrasp-cli --bench batch`. Criterion's `thrpt` is plans/s.
//! Groups: `batch_cli/jobs2` (the binary, `batch PARTS.jsonl --jobs 2 --no-timings`, the
//! process start and the results file included), `batch_core/threads2` (in-process
//! `Analysis::new` + `plan` over a 2-thread rayon pool).
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use std::process::Command;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::part::Part;

const PARTS: usize = 1000;
const N: usize = 10;

/// The vertices of a random convex n-gon (the core benchmark's `random_convex`).
fn random_convex(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut angles: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    angles
        .iter()
        .map(|a| [3.0 * a.cos(), 2.0 * a.sin()])
        .collect()
}

fn batch(c: &mut Criterion) {
    let parts: Vec<Vec<[f64; 2]>> = (0..PARTS as u64).map(|s| random_convex(N, s)).collect();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let input = dir.path().join("parts.jsonl");
    let text: String = parts
        .iter()
        .map(|v| format!("{}\n", serde_json::json!({"vertices": v, "mu": 0.3})))
        .collect();
    std::fs::write(&input, text).expect("write the parts");
    let out = dir.path().join("results.jsonl");

    let mut g = c.benchmark_group("batch_cli");
    g.sample_size(10);
    g.throughput(Throughput::Elements(PARTS as u64));
    g.bench_function("jobs2", |b| {
        b.iter(|| {
            let status = Command::new(env!("CARGO_BIN_EXE_suregrasp"))
                .args(["batch", input.to_str().unwrap(), "--out"])
                .arg(&out)
                .args(["--jobs", "2", "--no-timings", "--force"])
                .stderr(std::process::Stdio::null())
                .status()
                .expect("run suregrasp");
            assert!(status.success());
        })
    });
    g.finish();

    let parts: Vec<Part> = parts
        .iter()
        .map(|v| Part::new("random", v, None, 0.3).expect("valid part").0)
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("threads");
    let mut g = c.benchmark_group("batch_core");
    g.sample_size(10);
    g.throughput(Throughput::Elements(PARTS as u64));
    g.bench_function("threads2", |b| {
        b.iter(|| {
            pool.install(|| {
                parts
                    .par_iter()
                    .map(|p| {
                        let a = Analysis::new(p, &Spec::nominal(p)).expect("valid spec");
                        a.plan().recommended.is_some()
                    })
                    .filter(|&g| g)
                    .count()
            })
        })
    });
    g.finish();
}

criterion_group!(benches, batch);
criterion_main!(benches);
