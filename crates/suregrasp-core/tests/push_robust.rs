//! The push-stability diagram under a friction interval (Section VI, Figure 63) against the
//! definition-level simulator run at many friction values in the interval, ends included: a
//! move in a robust region must end on its edge for every one of them.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Label, Location};
use suregrasp_core::numeric::{friction_angle, FrictionAngles};
use suregrasp_core::part::Part;
use suregrasp_core::push::{push_stability, push_stability_robust};
use suregrasp_oracle::{simulate_push, PushResult};

fn part_strategy() -> impl Strategy<Value = (Part, f64, f64)> {
    (
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..12),
        0.0f64..1.2,
        0.0f64..0.6,
    )
        .prop_filter_map("degenerate", |(pts, mu_lo, width)| {
            let pts: Vec<[f64; 2]> = pts.into_iter().map(|(x, y)| [2.0 * x, y]).collect();
            let (p, _) = Part::new("random", &pts, None, mu_lo).ok()?;
            (p.area() > 0.1).then_some((p, mu_lo, mu_lo + width))
        })
}

fn oracle(part: &Part, mu: f64, phi: f64, delta: f64) -> Option<Label> {
    match simulate_push(part.vertices(), part.cof(), mu, phi, delta) {
        PushResult::Settled { edge, .. } => Some(Label::Edge { edge }),
        PushResult::Rolls { .. } => Some(Label::Rolls),
        PushResult::Ambiguous => None,
    }
}

proptest! {
    #![proptest_config(Config {
        cases: 48,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn robust_regions_hold_for_every_friction_in_the_interval((part, mu_lo, mu_hi) in part_strategy(), seed in any::<u64>()) {
        let (a_lo, a_hi) = (friction_angle(mu_lo), friction_angle(mu_hi));
        let d = push_stability_robust(&part, FrictionAngles { lo: a_lo, hi: a_hi });
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let mus: Vec<f64> = [mu_lo, mu_hi]
            .into_iter()
            .chain((0..3).map(|_| rng.random_range(mu_lo..=mu_hi)))
            .collect();
        let mut checked = 0;
        for _ in 0..120 {
            let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
            let Location::Inside(i) = d.locate(delta, phi) else { continue };
            if d.regions[i].region.margin(delta, phi) < 0.5 {
                continue;
            }
            let want = d.regions[i].label;
            for &mu in &mus {
                let got = oracle(&part, mu, phi, delta);
                prop_assert_eq!(got, Some(want), "mu {} in [{}, {}], delta {}, phi {}", mu, mu_lo, mu_hi, delta, phi);
            }
            checked += 1;
        }
        prop_assert!(checked > 0 || d.regions.is_empty());
    }

    #[test]
    fn robust_regions_shrink_as_the_interval_grows((part, mu_lo, mu_hi) in part_strategy(), seed in any::<u64>()) {
        let (a_lo, a_hi) = (friction_angle(mu_lo), friction_angle(mu_hi));
        let wide = push_stability_robust(&part, FrictionAngles { lo: a_lo, hi: a_hi });
        let mid = friction_angle(0.5 * (mu_lo + mu_hi));
        let narrow = push_stability_robust(&part, FrictionAngles { lo: mid.min(a_hi), hi: mid.max(a_lo) });
        let nominal_lo = push_stability(&part.with_mu(mu_lo).unwrap());
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        for _ in 0..300 {
            let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
            if let Location::Inside(i) = wide.locate(delta, phi) {
                // Guaranteed for the wide interval: guaranteed, with the same outcome, for any
                // narrower one and for each friction value alone.
                for other in [&narrow, &nominal_lo] {
                    match other.locate(delta, phi) {
                        Location::Inside(j) => prop_assert_eq!(other.regions[j].label, wide.regions[i].label),
                        loc => prop_assert!(false, "{:?} at ({}, {}) guaranteed wide but not narrow", loc, delta, phi),
                    }
                }
            }
        }
    }
}

#[test]
fn a_point_interval_is_the_nominal_diagram() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let a = tri.alpha();
    assert_eq!(
        push_stability_robust(&tri, FrictionAngles::fixed(a)),
        push_stability(&tri)
    );
}

/// The paper's Figure 3 friction interval (0.15, 0.35) on the example triangle: e2's region
/// survives, smaller, and its partial-convergence cut moves left (e2 must be stable for the
/// lowest friction's reach too).
#[test]
fn triangle_friction_interval_of_figure_3_keeps_every_edge() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let nominal = push_stability(&tri);
    let robust = push_stability_robust(&tri, FrictionAngles::of_mu(0.15, 0.35));
    for k in 0..3 {
        let l = Label::Edge { edge: k };
        let (r, n) = (robust.area_of(l), nominal.area_of(l));
        assert!(r > 0.0 && r < n, "e{}: robust {r} nominal {n}", k + 1);
    }
    let total: f64 = robust.regions.iter().map(|r| r.region.area()).sum();
    assert!(total < 180.0 * 360.0 - 1.0);
}

/// Regression (found by the continuity test): where one edge is the only stable one, its
/// region covers the whole circle, its own divergent line inside it; under a friction interval
/// that line becomes a strip whose pushes turn either way, and both ways end on that edge, so
/// the strip belongs to the region (it was left out, leaving a hairline boundary that cut the
/// margins of moves around it).
#[test]
fn lone_stable_edge_keeps_its_divergent_strip() {
    let (p, _) = Part::new(
        "lone",
        &[
            [0.8588459808767076, 0.906085931695328],
            [-0.9850351659196535, 0.3133136950347808],
            [-1.7380485068592175, 0.0],
            [-1.1847961320280547, -0.8702840214569494],
            [-0.2261369994216485, -0.9348873232140719],
            [0.0844337125879701, -0.6077378279467909],
        ],
        Some([-0.5715959195277935, 0.016626590236521663]),
        0.6578832880084543,
    )
    .unwrap();
    let (lo, hi) = (p.mu(), p.mu() + 0.05);
    let d = push_stability_robust(&p, FrictionAngles::of_mu(lo, hi));
    let e1 = d
        .regions
        .iter()
        .find(|r| r.label == Label::Edge { edge: 0 })
        .unwrap();
    // Below delta 56 the whole circle settles on e1, the strip around phi 42.6 included.
    for phi in [42.0, 42.6, 43.0, 200.0] {
        assert!(e1.region.contains(30.0, phi), "phi {phi}");
        for k in 0..5 {
            let mu = lo + (hi - lo) * k as f64 / 4.0;
            assert_eq!(
                oracle(&p, mu, phi, 30.0),
                Some(Label::Edge { edge: 0 }),
                "phi {phi} mu {mu}"
            );
        }
    }
    assert!((e1.region.margin(15.0, 30.0) - 15.0).abs() < 1e-9);
}
