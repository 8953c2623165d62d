//! Guaranteed regions under uncertainty against brute force: for a move in a guaranteed region,
//! simulate (with the definition-level oracle) every start on a grid over its uncertainty
//! rectangle, for friction values across the interval including both ends; all must reach the
//! region's label. Plus: zero uncertainty is the nominal diagram, more uncertainty never adds
//! guaranteed moves, and the paper's Figure 3 setting leaves guaranteed squeeze moves.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{DiagramKind, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::{guaranteed, Uncertainty};
use suregrasp_oracle::{simulate_push, PushResult};

mod common;
use common::{random_part, random_uncertainty, triangle, FIGURE3};

fn oracle(part: &Part, mu: f64, phi: f64, delta: f64) -> Option<Label> {
    match simulate_push(part.vertices(), part.cof(), mu, phi, delta) {
        PushResult::Settled { edge, .. } => Some(Label::Edge { edge }),
        PushResult::Rolls { .. } => Some(Label::Rolls),
        PushResult::Ambiguous => None,
    }
}

proptest! {
    #![proptest_config(Config {
        cases: 24,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn guaranteed_pushes_hold_over_the_whole_rectangle_and_friction_interval(
        part in random_part(3..10, 0.3..0.3001), u in random_uncertainty(0.4, 8.0, 20.0, 8.0), seed in any::<u64>()
    ) {
        let d = guaranteed(&part, DiagramKind::PushStability, &u);
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let mus = [u.mu_min, u.mu_max, 0.5 * (u.mu_min + u.mu_max)];
        let mut checked = 0;
        for _ in 0..200 {
            if checked >= 6 {
                break;
            }
            let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
            let Location::Inside(i) = d.locate(delta, phi) else { continue };
            if d.regions[i].region.margin(delta, phi) < 0.5 {
                continue;
            }
            let want = d.regions[i].label;
            // A 5 x 5 grid over the rectangle, corners included.
            for a in 0..5 {
                for b in 0..5 {
                    let dd = delta + u.delta * (a as f64 / 2.0 - 1.0);
                    let pp = phi + u.phi_total() * (b as f64 / 2.0 - 1.0);
                    for &mu in &mus {
                        prop_assert_eq!(oracle(&part, mu, pp, dd), Some(want),
                            "move ({}, {}) start ({}, {}) mu {} under {:?}", delta, phi, dd, pp, mu, u);
                    }
                }
            }
            checked += 1;
        }
    }

    /// More friction uncertainty never adds guaranteed moves to any diagram, and neither does
    /// a larger rectangle.
    #[test]
    fn more_uncertainty_never_adds_guaranteed_moves(
        part in random_part(3..10, 0.3..0.3001), u in random_uncertainty(0.4, 8.0, 20.0, 8.0), seed in any::<u64>()
    ) {
        let friction_only = Uncertainty { phi: 0.0, ori: 0.0, delta: 0.0, ..u };
        let more_friction = Uncertainty { mu_max: u.mu_max + 0.1, ..friction_only };
        let more = Uncertainty {
            mu_max: u.mu_max + 0.1,
            phi: u.phi + 2.0,
            delta: u.delta + 1.0,
            ..u
        };
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        // Every diagram, friction interval alone and with a larger rectangle. (The
        // squeeze-grasp case once failed here twice over: `Region::contains` skipped a long
        // trapezoid behind short ones, and erosion lost rectangles straddling a split of a
        // region's cross-section.)
        let mut cases = Vec::new();
        for kind in [
            DiagramKind::PushStability,
            DiagramKind::SeekAvoidance,
            DiagramKind::OffsetGrasp,
            DiagramKind::OffsetGraspPlane2,
            DiagramKind::SqueezeGrasp,
            DiagramKind::PushGrasp,
        ] {
            cases.push((kind, friction_only, more_friction));
            cases.push((kind, u, more));
        }
        for (kind, a, b) in cases {
            let (small, big) = (guaranteed(&part, kind, &a), guaranteed(&part, kind, &b));
            for _ in 0..60 {
                let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
                if let Location::Inside(j) = big.locate(delta, phi) {
                    // Compared away from the outlines, where rounding of constructed lines
                    // cannot decide.
                    if big.regions[j].region.margin(delta, phi) < 0.01 {
                        continue;
                    }
                    match small.locate(delta, phi) {
                        Location::Inside(i) => prop_assert_eq!(small.regions[i].label, big.regions[j].label),
                        loc => prop_assert!(false, "{:?}: ({}, {}) guaranteed under more uncertainty only ({:?})", kind, delta, phi, loc),
                    }
                }
            }
        }
    }
}

/// Regression named after the paper's Figure 3: orientation +-50, manipulator +-5, mu in
/// (0.15, 0.35) leaves guaranteed squeeze moves for the triangle, both grasps of e1 with V3.
#[test]
fn figure_3_setting_leaves_guaranteed_squeeze_moves() {
    let d = guaranteed(&triangle(), DiagramKind::SqueezeGrasp, &FIGURE3);
    assert_eq!(
        d.regions.len(),
        2,
        "{:?}",
        d.regions.iter().map(|r| r.label).collect::<Vec<_>>()
    );
    for r in &d.regions {
        let b = r.region.best_move(r.final_phi.unwrap_or(0.0)).unwrap();
        assert!(b.margin > 1.0, "{:?}: best move {b:?}", r.label);
    }
}

#[test]
fn zero_uncertainty_is_the_nominal_push_diagram() {
    let t = triangle();
    let u = Uncertainty::exact(0.25);
    assert_eq!(
        guaranteed(&t, DiagramKind::PushStability, &u),
        suregrasp_core::push::push_stability(&t)
    );
}
