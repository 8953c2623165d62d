//! Untouchable edges (Section VII, "untouchable object faces"): with an edge avoided, no
//! guaranteed move may lie a finger flat on it — checked for pushes against the oracle's
//! actual trajectory, and for every combined diagram through its final grasps and phi ranges.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Label, Location};
use suregrasp_core::feature::Feature;
use suregrasp_core::grasp::{
    offset_grasp_with, push_grasp_with, seek_avoidance_diagram_with, squeeze_grasp_with,
    Ingredients,
};
use suregrasp_core::numeric::norm360;
use suregrasp_oracle::{simulate_push, PushResult};

mod common;
use common::{random_part, triangle};

/// Does the closed stretch of orientations swept from `a` by `turn` degrees hold `f`?
fn sweeps(a: f64, turn: f64, f: f64) -> bool {
    let (lo, hi) = if turn >= 0.0 {
        (a, a + turn)
    } else {
        (a + turn, a)
    };
    let g = lo + norm360(f - lo);
    g <= hi + 1e-6
}

proptest! {
    #![proptest_config(Config {
        cases: 48,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn guaranteed_pushes_never_lie_flat_on_an_avoided_edge(part in random_part(3..10, 0.0..0.8), k in 0usize..10, seed in any::<u64>()) {
        let k = k % part.len();
        let a = Ingredients::new(&part).avoiding(&part, &[k]);
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        for _ in 0..150 {
            let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
            let Location::Inside(i) = a.push.locate(delta, phi) else { continue };
            if a.push.regions[i].region.margin(delta, phi) < 0.5 {
                continue;
            }
            prop_assert_ne!(a.push.regions[i].label, Label::Edge { edge: k });
            if let PushResult::Settled { rotation_deg, edge, .. } =
                simulate_push(part.vertices(), part.cof(), part.mu(), phi, delta)
            {
                prop_assert_eq!(Label::Edge { edge }, a.push.regions[i].label);
                prop_assert!(!sweeps(phi, rotation_deg, part.xi(k)),
                    "push from {} turning {} passes e{} at {}", phi, rotation_deg, k + 1, part.xi(k));
            }
        }
    }

    #[test]
    fn no_combined_region_grasps_an_avoided_edge(part in random_part(3..10, 0.0..0.8), k in 0usize..10) {
        let k = k % part.len();
        let a = Ingredients::new(&part).avoiding(&part, &[k]);
        for d in [
            seek_avoidance_diagram_with(&part, &a),
            offset_grasp_with(&part, &a),
            squeeze_grasp_with(&part, &a),
            push_grasp_with(&part, &a),
        ] {
            for r in &d.regions {
                if let Label::Grasp { plane1, plane2 } = r.label {
                    prop_assert!(plane1 != Feature::Edge(k) && plane2 != Feature::Edge(k),
                        "{:?} grasps avoided e{}", d.kind, k + 1);
                }
            }
        }
        // Avoiding nothing changes nothing.
        let none = Ingredients::new(&part).avoiding(&part, &[]);
        prop_assert_eq!(squeeze_grasp_with(&part, &none), squeeze_grasp_with(&part, &Ingredients::new(&part)));
    }
}

/// The example triangle with its long edge e1 untouchable (glue on it): the squeeze grasps,
/// which all hold e1, disappear, and no push may end on e1.
#[test]
fn triangle_with_e1_untouchable_has_no_squeeze_grasp() {
    let t = triangle();
    let a = Ingredients::new(&t).avoiding(&t, &[0]);
    assert!(squeeze_grasp_with(&t, &a).regions.is_empty());
    assert!(a
        .push
        .regions
        .iter()
        .all(|r| r.label != Label::Edge { edge: 0 }));
    assert!(!a.push.regions.is_empty());
}
