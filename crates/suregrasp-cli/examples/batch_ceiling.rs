//! The core's share of a batch, for profiling `batch`: writes the benchmark's random convex
//! 10-gons as JSONL (argument 2, if given) and plans them in-process on one thread with no
//! reading and no JSON, so that `time` of this against `time suregrasp batch FILE --jobs 1`
//! (CPU seconds, robust to a loaded machine) gives the command line's own overhead.
//!
//! Run: `cargo run --release -p suregrasp-cli --example batch_ceiling -- 1000 parts.jsonl`.
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::part::Part;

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

fn main() {
    let mut args = std::env::args().skip(1);
    let count: u64 = args.next().map_or(1000, |s| s.parse().expect("a count"));
    let parts: Vec<Vec<[f64; 2]>> = (0..count).map(|s| random_convex(10, s)).collect();
    if let Some(path) = args.next() {
        let text: String = parts
            .iter()
            .map(|v| format!("{}\n", serde_json::json!({"vertices": v, "mu": 0.3})))
            .collect();
        std::fs::write(path, text).expect("write the parts");
        return;
    }
    let t = std::time::Instant::now();
    let mut guaranteed = 0;
    for v in &parts {
        let p = Part::new("random", v, None, 0.3).expect("valid part").0;
        let a = Analysis::new(&p, &Spec::nominal(&p)).expect("valid spec");
        guaranteed += usize::from(a.plan().recommended.is_some());
    }
    let s = t.elapsed().as_secs_f64();
    println!(
        "{count} plans in {s:.3} s wall ({:.0} us each), {guaranteed} with a guaranteed grasp",
        s / count as f64 * 1e6
    );
}
