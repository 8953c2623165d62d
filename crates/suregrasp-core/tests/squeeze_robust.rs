//! The squeezing diagrams under uncertainty against brute force with the two-plane simulator
//! (`suregrasp_oracle::squeeze`): for a move in a guaranteed region, every start on a grid
//! over its uncertainty rectangle, for friction values across the interval including both
//! ends, run through every execution the diagram promises (which plane first, delays from none
//! to until settled), must end in the region's label. A failure here means a guaranteed region
//! holds a move some execution under the given uncertainty does not honour.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{DiagramKind, Location};
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::{guaranteed, Uncertainty};

mod common;
use common::{agrees, executions, random_part, random_uncertainty};

/// Moves closer than this (max-norm, degrees) to their guaranteed region's outline are not
/// checked: the grid's corners then lie on the nominal outline, where rounding decides.
const MARGIN_DEG: f64 = 0.5;

proptest! {
    #![proptest_config(Config {
        cases: 40,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn guaranteed_squeezes_hold_over_the_whole_rectangle_and_friction_interval(
        part in random_part(3..8, 0.3..0.3001), u in random_uncertainty(0.3, 6.0, 15.0, 6.0), seed in any::<u64>()
    ) {
        let mut rng = StdRng::seed_from_u64(seed);
        let mus = [u.mu_min, u.mu_max, 0.5 * (u.mu_min + u.mu_max)];
        for kind in [
            DiagramKind::SeekAvoidance,
            DiagramKind::OffsetGrasp,
            DiagramKind::OffsetGraspPlane2,
            DiagramKind::SqueezeGrasp,
            DiagramKind::PushGrasp,
        ] {
            let d = guaranteed(&part, kind, &u);
            let mut checked = 0;
            for _ in 0..100 {
                if checked >= 2 {
                    break;
                }
                let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
                let Location::Inside(i) = d.locate(delta, phi) else { continue };
                if d.regions[i].region.margin(delta, phi) < MARGIN_DEG {
                    continue;
                }
                let (want, final_phi) = (d.regions[i].label, d.regions[i].final_phi);
                // A 3 x 3 grid over the rectangle, corners included.
                for a in 0..3 {
                    for b in 0..3 {
                        let dd = delta + u.delta * (a as f64 - 1.0);
                        let pp = phi + u.phi_total() * (b as f64 - 1.0);
                        for &mu in &mus {
                            for (first, delay, got) in executions(kind, &part, part.cof(), mu, dd, pp, &mut rng) {
                                prop_assert!(agrees(want, final_phi, got),
                                    "{:?}: move ({}, {}) labelled {:?}: start ({}, {}) mu {} {:?} first, {:?}: {:?}; {:?}",
                                    kind, delta, phi, want, dd, pp, mu, first, delay, got, u);
                            }
                        }
                    }
                }
                checked += 1;
            }
        }
    }
}

/// Friction threshold (coefficient) above which a point contact pair wedges, if any: the
/// pair wedges iff `lambda, rho < 90 + alpha`.
fn wedge_threshold(part: &Part, p: &suregrasp_core::contact_pairs::ContactPair) -> Option<f64> {
    let (l, r) = suregrasp_core::squeeze::wedging_angles(part, p, p.phi_min);
    let a = l.max(r) - 90.0;
    (a > 1.0 && a < 60.0).then(|| a.to_radians().tan())
}

proptest! {
    #![proptest_config(Config {
        cases: 40,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    /// A friction interval straddling a contact pair's wedging threshold: the pair (and the
    /// (V-V) avoidance regions beside it) wedges for part of the interval only, so moves near
    /// it are guaranteed neither to pass it nor to wedge there. The interval is chosen around
    /// one pair's threshold, moves are taken near that pair, and the friction values include
    /// both sides of the threshold. (This is the case that labelled possible wedging as
    /// wedged: `Avoidance::sure`.)
    #[test]
    fn friction_interval_straddling_a_wedging_threshold(
        part in random_part(3..8, 0.3..0.3001), pick in any::<prop::sample::Index>(), seed in any::<u64>()
    ) {
        let sa = suregrasp_core::squeeze::seek_avoidance(&part);
        let traps: Vec<(f64, f64)> = sa
            .pairs
            .iter()
            .filter(|p| p.is_point())
            .filter_map(|p| Some((p.phi_min, wedge_threshold(&part, p)?)))
            .collect();
        prop_assume!(!traps.is_empty());
        let (trap_phi, mu_c) = traps[pick.index(traps.len())];
        let u = Uncertainty { mu_min: 0.8 * mu_c, mu_max: 1.2 * mu_c, phi: 0.0, ori: 0.0, delta: 0.0 };
        let mus = [u.mu_min, u.mu_max, 1.01 * mu_c, 0.99 * mu_c];
        let mut rng = StdRng::seed_from_u64(seed);
        for kind in [DiagramKind::SeekAvoidance, DiagramKind::SqueezeGrasp, DiagramKind::PushGrasp] {
            let d = guaranteed(&part, kind, &u);
            for _ in 0..40 {
                let (delta, phi) = (rng.random_range(1.0..179.0), trap_phi + rng.random_range(-30.0..30.0));
                let Location::Inside(i) = d.locate(delta, phi) else { continue };
                if d.regions[i].region.margin(delta, phi) < 0.05 {
                    continue;
                }
                let (want, final_phi) = (d.regions[i].label, d.regions[i].final_phi);
                for &mu in &mus {
                    for (first, delay, got) in executions(kind, &part, part.cof(), mu, delta, phi, &mut rng) {
                        prop_assert!(agrees(want, final_phi, got),
                            "{:?}: move ({}, {}) labelled {:?}: mu {} {:?} first, {:?}: {:?}; trap at {} (mu {})",
                            kind, delta, phi, want, mu, first, delay, got, trap_phi, mu_c);
                    }
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(Config {
        cases: 40,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    /// Moves whose push outcome depends on the friction (inside an indeterminate strip: in no
    /// region of the robust push-stability diagram) but that the combined diagrams guarantee
    /// because every outcome leads to the grasp: checked at nine friction values across the
    /// interval, every execution the diagram promises.
    #[test]
    fn indeterminate_pushes_that_lead_to_one_grasp(
        part in random_part(3..8, 0.0..0.8), w in 0.01f64..0.4, seed in any::<u64>()
    ) {
        let u = Uncertainty { mu_max: part.mu() + w, ..Uncertainty::exact(part.mu()) };
        let push = guaranteed(&part, DiagramKind::PushStability, &u);
        let mus: Vec<f64> = (0..9).map(|k| u.mu_min + w * k as f64 / 8.0).collect();
        let mut rng = StdRng::seed_from_u64(seed);
        for kind in [DiagramKind::PushGrasp, DiagramKind::OffsetGrasp, DiagramKind::SqueezeGrasp] {
            let d = guaranteed(&part, kind, &u);
            let mut checked = 0;
            for _ in 0..400 {
                if checked >= 4 {
                    break;
                }
                let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
                let Location::Inside(i) = d.locate(delta, phi) else { continue };
                if push.regions.iter().any(|r| r.region.contains(delta, phi)) {
                    continue; // the push outcome is certain here: not the case under test
                }
                if d.regions[i].region.margin(delta, phi) < 0.01 {
                    continue;
                }
                let (want, final_phi) = (d.regions[i].label, d.regions[i].final_phi);
                for &mu in &mus {
                    for (first, delay, got) in executions(kind, &part, part.cof(), mu, delta, phi, &mut rng) {
                        prop_assert!(agrees(want, final_phi, got),
                            "{:?}: indeterminate push ({}, {}) labelled {:?}: mu {} {:?} first, {:?}: {:?}",
                            kind, delta, phi, want, mu, first, delay, got);
                    }
                }
                checked += 1;
            }
        }
    }
}

/// Regression (found by the golden comparison of the exact outcome sets): a seek line exactly
/// at the start of a (V-V) avoidance region (the avoidance region's end `phi_s - alpha` reaches
/// the seek line inside the friction interval) is still in its own basin, so the pushes that
/// settle on its edge keep their push-grasp.
#[test]
fn seek_line_at_the_start_of_an_avoidance_region_keeps_its_push_grasp() {
    let (p, _) = Part::new(
        "random324",
        &[
            [-0.4343787404158519, -0.775664060901565],
            [1.5367195879771023, -0.8583032719601373],
            [1.491210512865492, 0.011746012581979048],
            [0.5963510480506944, 0.41852410667391826],
            [-0.9315027891087642, 0.9378123801624585],
            [-1.6361589385316266, -0.36871549934416503],
        ],
        Some([-0.8976615263780894, 0.17118242277677442]),
        0.15,
    )
    .unwrap();
    let u = Uncertainty {
        mu_max: 0.35,
        ..Uncertainty::exact(0.15)
    };
    let d = guaranteed(&p, DiagramKind::PushGrasp, &u);
    let e6 = suregrasp_core::feature::Feature::Edge(5);
    let r = d
        .regions
        .iter()
        .find(|r| matches!(r.label, suregrasp_core::diagram::Label::Grasp { plane1, .. } if plane1 == e6))
        .expect("the (e6,V5) push-grasp survives");
    assert!(r.region.area() > 20000.0, "{}", r.region.area());
    let mut rng = StdRng::seed_from_u64(3);
    for (delta, phi) in [(40.0, 10.0), (120.0, 355.0), (90.0, 20.0)] {
        assert!(
            d.locate(delta, phi) != Location::Boundary,
            "({delta}, {phi})"
        );
        for mu in [0.15, 0.2, 0.25, 0.3, 0.35] {
            for (_, _, got) in executions(
                DiagramKind::PushGrasp,
                &p,
                p.cof(),
                mu,
                delta,
                phi,
                &mut rng,
            ) {
                assert!(
                    agrees(r.label, r.final_phi, got),
                    "({delta}, {phi}) mu {mu}: {got:?}"
                );
            }
        }
    }
}
