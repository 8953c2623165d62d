//! Cost of the analysis for random convex n-gons: the push-stability diagram alone, the five
//! squeezing diagrams from precomputed ingredients (`all_diagrams`), all six diagrams of one
//! request from the part (`six_diagrams`: ingredients included), and the whole plan, nominal
//! and under the paper's Figure 3 uncertainty; and the Figure 3 plan of parts that keep
//! guaranteed grasps under it (`plan_uncertain_grasping`: the paper's triangle, rounded
//! rectangles), so that the best-move search is measured too; a query that explains.
//!
//! Run: `cargo bench -p suregrasp-core --bench diagrams` (the README's table:
//! `-- --warm-up-time 1 --measurement-time 3`; the plot: `cargo run --release -p
//! suregrasp-core --example bench_plot`).
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::grasp::{
    offset_grasp_plane2_with, offset_grasp_with, push_grasp_with, seek_avoidance_diagram,
    squeeze_grasp_with, Ingredients,
};
use suregrasp_core::part::Part;
use suregrasp_core::plan::plan;
use suregrasp_core::push::push_stability;
use suregrasp_core::uncertainty::Uncertainty;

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

/// A rounded rectangle `4 x 2` with `n` vertices on its four corner arcs (radius 0.5), or the
/// paper's triangle for `n = 3`: long flat sides, so squeeze grasps survive the Figure 3
/// uncertainty at every size (asserted where they are benchmarked).
fn grasping_part(n: usize) -> Part {
    if n == 3 {
        return Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .expect("valid part")
        .0;
    }
    let (hx, hy, r) = (2.0, 1.0, 0.5);
    let per = n.div_ceil(4);
    let corners = [
        (hx - r, hy - r),
        (-(hx - r), hy - r),
        (-(hx - r), -(hy - r)),
        (hx - r, -(hy - r)),
    ];
    let mut pts = Vec::new();
    for (k, (cx, cy)) in corners.into_iter().enumerate() {
        for j in 0..per {
            if pts.len() < n {
                let a = (k as f64 + (j as f64 + 0.5) / per as f64) * std::f64::consts::FRAC_PI_2;
                pts.push([cx + r * a.cos(), cy + r * a.sin()]);
            }
        }
    }
    let part = Part::new("rounded", &pts, None, 0.3).expect("valid part").0;
    assert_eq!(part.len(), n, "every vertex is on the hull");
    part
}

/// The paper's Figure 3 setting.
const FIGURE3: Uncertainty = Uncertainty {
    mu_min: 0.15,
    mu_max: 0.35,
    phi: 5.0,
    ori: 50.0,
    delta: 5.0,
};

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

/// All six diagrams of one request, from the part (ingredients included), nominal.
fn six(c: &mut Criterion) {
    let mut g = c.benchmark_group("six_diagrams");
    for n in SIZES {
        let part = random_convex(n, 7);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| {
                Analysis::new(std::hint::black_box(p), &Spec::nominal(p))
                    .unwrap()
                    .diagrams()
            })
        });
    }
    g.finish();
}

/// The whole plan (every diagram, best move per grasp), nominal and under the paper's Figure 3
/// uncertainty (robust flows, erosion of every region, best moves of the guaranteed regions).
fn plans(c: &mut Criterion) {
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
                        Analysis::new(std::hint::black_box(p), &Spec::under(FIGURE3))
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
    // Parts with guaranteed grasps under Figure 3 (the random n-gons above mostly have none
    // from 10 vertices on, so their plans skip the best-move search).
    let mut g = c.benchmark_group("plan_uncertain_grasping");
    g.sample_size(10);
    for n in [3, 10, 100, 1000] {
        let part = grasping_part(n);
        let a = Analysis::new(&part, &Spec::under(FIGURE3)).unwrap();
        assert!(
            a.plan().recommended.is_some(),
            "the {n}-vertex benchmark part keeps a guaranteed grasp"
        );
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| {
                Analysis::new(std::hint::black_box(p), &Spec::under(FIGURE3))
                    .unwrap()
                    .plan()
            })
        });
    }
    g.finish();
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

/// A query of a move that is not guaranteed: the guaranteed diagram, the reason and the
/// nearest guaranteed move of each grasp (nominal, and under a friction interval, where the
/// reason samples and bisects the interval).
fn explain(c: &mut Criterion) {
    use suregrasp_core::diagram::Move;
    use suregrasp_core::motion::Motion;
    let interval = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.6,
        ..Uncertainty::exact(0.15)
    };
    for (name, u) in [
        ("explain_nominal", None),
        ("explain_friction", Some(interval)),
    ] {
        let mut g = c.benchmark_group(name);
        g.sample_size(10);
        for n in [3usize, 10, 30] {
            let part = random_convex(n, 7);
            let spec = u.map_or_else(|| Spec::nominal(&part), Spec::under);
            let a = Analysis::new(&part, &spec).unwrap();
            // A squeeze at the first move of a fixed list that is not guaranteed.
            let mv = (0..360)
                .map(|k| Move {
                    delta: 70.0,
                    phi: k as f64 + 0.5,
                })
                .find(|&m| !a.query(Motion::Squeeze, m).guaranteed)
                .unwrap();
            g.bench_with_input(BenchmarkId::from_parameter(n), &a, |b, a| {
                b.iter(|| a.query(Motion::Squeeze, std::hint::black_box(mv)))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, push, all, six, plans, explain, motions);
criterion_main!(benches);
