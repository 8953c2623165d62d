//! A fixed workload for profilers (callgrind, perf): plan or diagrams of a random convex
//! n-gon, repeated.
//!
//! Run: `cargo run --release -p suregrasp-core --example profile_plan -- MODE N ITERS [ASPECT]
//! [SEED]`
//! with MODE `nominal`, `uncertain` (the paper's Figure 3 setting) or `diagrams` (all six
//! nominal diagrams); the part is the benchmarks' random n-gon on an ellipse of half-axes
//! `2 ASPECT x 2` (default 1.5: the benchmarks' 3 x 2), seed `SEED` (default 7), or with
//! `ROUNDED=1` the rounded rectangle `2 ASPECT x 2` of `plan_uncertain_grasping` (ASPECT 2;
//! the paper's triangle for N = 3).
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::Uncertainty;

fn random_convex(n: usize, seed: u64, aspect: f64) -> Part {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut angles: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    let pts: Vec<[f64; 2]> = angles
        .iter()
        .map(|a| [aspect * 2.0 * a.cos(), 2.0 * a.sin()])
        .collect();
    Part::new("random", &pts, None, 0.3).expect("valid part").0
}

/// A rounded rectangle `2 aspect x 2` with `n` vertices on its four corner arcs (radius 0.5):
/// long flat sides, so squeeze grasps survive the Figure 3 uncertainty at every `n`.
fn rounded(n: usize, aspect: f64) -> Part {
    let (hx, hy, r) = (aspect, 1.0, 0.5);
    let per = n.div_ceil(4).max(1);
    let mut pts = Vec::new();
    for (k, (cx, cy)) in [
        (hx - r, hy - r),
        (-(hx - r), hy - r),
        (-(hx - r), -(hy - r)),
        (hx - r, -(hy - r)),
    ]
    .into_iter()
    .enumerate()
    {
        for j in 0..per {
            if pts.len() == n {
                break;
            }
            let a = (k as f64 + (j as f64 + 0.5) / per as f64) * std::f64::consts::FRAC_PI_2;
            pts.push([cx + r * a.cos(), cy + r * a.sin()]);
        }
    }
    Part::new("rounded", &pts, None, 0.3).expect("valid part").0
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("nominal", String::as_str);
    let n: usize = args.get(2).map_or(10, |s| s.parse().expect("N"));
    let iters: usize = args.get(3).map_or(100, |s| s.parse().expect("ITERS"));
    let aspect: f64 = args.get(4).map_or(1.5, |s| s.parse().expect("ASPECT"));
    let seed: u64 = args.get(5).map_or(7, |s| s.parse().expect("SEED"));
    let part = if std::env::var_os("ROUNDED").is_some() && n == 3 {
        // (As in the benchmarks: the paper's triangle stands for the 3-vertex grasping part.)
        Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap()
        .0
    } else if std::env::var_os("ROUNDED").is_some() {
        rounded(n, aspect)
    } else {
        random_convex(n, seed, aspect)
    };
    let fig3 = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };
    let t = std::time::Instant::now();
    let mut cands = 0;
    for _ in 0..iters {
        match mode {
            "nominal" => {
                let p = Analysis::new(&part, &Spec::nominal(&part)).unwrap().plan();
                cands = p.ranked().len();
            }
            "uncertain" => {
                let p = Analysis::new(&part, &Spec::under(fig3)).unwrap().plan();
                cands = p.ranked().len();
            }
            "diagrams" => {
                let d = Analysis::new(&part, &Spec::nominal(&part))
                    .unwrap()
                    .diagrams();
                cands = d.len();
            }
            _ => panic!("MODE: nominal, uncertain or diagrams"),
        }
    }
    eprintln!(
        "{mode} n={n} ({} vertices after hull): {:.1} us per run, {cands} candidates/diagrams",
        part.len(),
        t.elapsed().as_secs_f64() * 1e6 / iters as f64
    );
}
