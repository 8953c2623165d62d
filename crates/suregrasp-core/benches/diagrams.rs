//! Cost of the analysis for random convex n-gons: the push-stability diagram alone, and the
//! full set of diagrams (push-stability, seek/avoidance, both offset-grasp, squeeze-grasp,
//! push-grasp), and the whole plan, nominal and under uncertainty.
//!
//! Run: `cargo bench -p suregrasp-core --bench diagrams`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::grasp::{
    offset_grasp_plane2_with, offset_grasp_with, push_grasp_with, seek_avoidance_diagram,
    squeeze_grasp_with, Ingredients,
};
use suregrasp_core::plan::plan;
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_core::{part::Part, push::push_stability};

const SIZES: [usize; 5] = [3, 10, 100, 1000, 10000];

/// A random convex polygon: `n` random angles on an ellipse, COF at the area centroid.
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

fn push(c: &mut Criterion) {
    let mut g = c.benchmark_group("push_stability");
    for n in SIZES {
        let part = random_convex(n, 7);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| push_stability(std::hint::black_box(p)))
        });
    }
    g.finish();
}

fn all(c: &mut Criterion) {
    let mut g = c.benchmark_group("all_diagrams");
    for n in SIZES {
        let part = random_convex(n, 7);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| {
                let a = Ingredients::new(p);
                (
                    seek_avoidance_diagram(p),
                    offset_grasp_with(p, &a),
                    offset_grasp_plane2_with(p, &a),
                    squeeze_grasp_with(p, &a),
                    push_grasp_with(p, &a),
                )
            })
        });
    }
    g.finish();
}

/// The whole plan (every diagram, best move per grasp), nominal and under the paper's Figure 3
/// uncertainty (robust flows, erosion of every region, best moves of the guaranteed regions).
fn plans(c: &mut Criterion) {
    let u = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };
    for (name, uncertain) in [("plan_nominal", false), ("plan_uncertain", true)] {
        let mut g = c.benchmark_group(name);
        g.sample_size(10);
        // Under a friction interval the combined diagrams cost O(n^2) (README, Performance):
        // 10,000 vertices take tens of seconds a plan, so that size is left out there.
        let sizes: &[usize] = if uncertain { &SIZES[..4] } else { &SIZES };
        for &n in sizes {
            let part = random_convex(n, 7);
            g.throughput(Throughput::Elements(n as u64));
            g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
                b.iter(|| {
                    if uncertain {
                        Analysis::new(std::hint::black_box(p), &Spec::under(u))
                            .unwrap()
                            .plan()
                    } else {
                        plan(std::hint::black_box(p))
                    }
                })
            });
        }
        g.finish();
    }
}

/// The plan with every candidate's motion for a setup (issue 11: start opening, offsets,
/// worst-case pushes, finger length, swept areas against two obstacles, the start set), against
/// the nominal plan above: the motions must not change its order of cost.
fn motions(c: &mut Criterion) {
    use suregrasp_core::setup::{
        Body, Closing, Gripper, Obstacle, Placement, Setup, XyUncertainty,
    };
    let setup = Setup {
        gripper: Gripper {
            max_opening: 30.0,
            finger_length: 40.0,
            finger_thickness: 1.0,
            closing: Closing::Both { speed_ratio: 1.0 },
            positioning_error: 0.1,
        },
        placement: Placement {
            x: 40.0,
            y: 30.0,
            theta: 20.0,
            xy: XyUncertainty::Disk { radius: 0.5 },
        },
        obstacles: vec![
            Obstacle {
                name: "wall".into(),
                vertices: vec![[0.0, 70.0], [100.0, 70.0], [100.0, 75.0], [0.0, 75.0]],
            },
            Obstacle {
                name: "box".into(),
                vertices: vec![[80.0, 0.0], [95.0, 0.0], [95.0, 20.0], [80.0, 20.0]],
            },
        ],
        body: Body {
            unit_m: 0.01,
            height: 2.0,
            mass_kg: 0.1,
        },
    };
    let mut g = c.benchmark_group("plan_with_motions");
    g.sample_size(10);
    for n in SIZES {
        let part = random_convex(n, 7);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| {
                Analysis::new(std::hint::black_box(p), &Spec::nominal(p))
                    .unwrap()
                    .executable_plan(&setup)
                    .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, push, all, plans, motions);
criterion_main!(benches);
