//! The guaranteed analysis converges to the nominal one as the uncertainty shrinks (issue:
//! "a friction interval of zero width is not the fixed friction"): under `[mu, mu + 1e-9]` and
//! under bounds of 1e-9 degrees every diagram has the nominal regions (up to 1e-6 degrees), the
//! same margins at random moves and the same plan; and a move's margin never drops by more than
//! the friction interval's own effect.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Diagram, Location, Move};
use suregrasp_core::motion::Motion;
use suregrasp_core::numeric::friction_angle;
use suregrasp_core::part::Part;
use suregrasp_core::plan::{plan, Plan};
use suregrasp_core::report::query;
use suregrasp_core::uncertainty::Uncertainty;

mod common;
use common::{plan_under, random_part, triangle};

/// Every region of `a` has a region of the same label in `b` that differs from it by a thin
/// sliver only, and margins at random moves agree.
fn same_diagram(a: &Diagram, b: &Diagram, tol: f64, seed: u64) -> Result<(), TestCaseError> {
    for ra in &a.regions {
        let rb = b.regions.iter().find(|r| r.label == ra.label);
        let Some(rb) = rb else {
            prop_assert!(
                ra.region.area() < 1e-4,
                "{:?} {:?}: area {} gone",
                a.kind,
                ra.label,
                ra.region.area()
            );
            continue;
        };
        let perimeter: f64 = ra
            .region
            .outline()
            .iter()
            .map(|(p, q)| (p[0] - q[0]).abs().max((p[1] - q[1]).abs()))
            .sum();
        let diff =
            ra.region.difference(&rb.region).area() + rb.region.difference(&ra.region).area();
        prop_assert!(
            diff <= 2.0 * tol * perimeter + 1e-9,
            "{:?} {:?}: symmetric difference {} (perimeter {})",
            a.kind,
            ra.label,
            diff,
            perimeter
        );
    }
    for rb in &b.regions {
        prop_assert!(
            a.regions.iter().any(|r| r.label == rb.label) || rb.region.area() < 1e-4,
            "{:?} {:?}: new region",
            b.kind,
            rb.label
        );
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    for _ in 0..200 {
        let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
        let (ma, mb) = (a.margin(delta, phi), b.margin(delta, phi));
        // (On a boundary either may say 0: compare only moves clearly inside.)
        if ma > 10.0 * tol || mb > 10.0 * tol {
            prop_assert!(
                (ma - mb).abs() <= 2.0 * tol,
                "{:?} at ({}, {}): margin {} vs {}",
                a.kind,
                delta,
                phi,
                ma,
                mb
            );
        }
    }
    Ok(())
}

fn same_plan(a: &Plan, b: &Plan, tol: f64) -> Result<(), TestCaseError> {
    let (ra, rb) = (a.ranked(), b.ranked());
    prop_assert_eq!(ra.len(), rb.len(), "candidate counts");
    for ((ka, ca), (kb, cb)) in ra.iter().zip(&rb) {
        prop_assert_eq!(ka, kb);
        prop_assert_eq!(ca.label, cb.label);
        prop_assert!(
            (ca.margin_deg - cb.margin_deg).abs() <= 2.0 * tol,
            "{} {:?}: margin {} vs {}",
            ka,
            ca.label,
            ca.margin_deg,
            cb.margin_deg
        );
    }
    let name = |p: &Plan| p.recommended.as_ref().map(|r| (r.kind, r.candidate.label));
    prop_assert_eq!(name(a), name(b));
    Ok(())
}

proptest! {
    #![proptest_config(Config {
        cases: 40,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn a_tiny_friction_interval_is_the_fixed_friction(part in random_part(3..9, 0.0..1.0), seed in any::<u64>()) {
        let nominal = plan(&part);
        let u = Uncertainty { mu_max: part.mu() + 1e-9, ..Uncertainty::exact(part.mu()) };
        let tiny = plan_under(&part, &u);
        // 1e-9 in mu is at most 6e-8 degrees of friction angle.
        for (a, b) in nominal.diagrams.iter().zip(&tiny.diagrams) {
            same_diagram(a, b, 1e-6, seed)?;
        }
        same_plan(&nominal, &tiny, 1e-6)?;
    }

    #[test]
    fn tiny_orientation_and_direction_bounds_are_no_bounds(part in random_part(3..9, 0.0..1.0), seed in any::<u64>()) {
        let nominal = plan(&part);
        let u = Uncertainty { phi: 1e-9, ori: 1e-9, delta: 1e-9, ..Uncertainty::exact(part.mu()) };
        let tiny = plan_under(&part, &u);
        for (a, b) in nominal.diagrams.iter().zip(&tiny.diagrams) {
            same_diagram(a, b, 1e-6, seed)?;
        }
        same_plan(&nominal, &tiny, 1e-6)?;
    }

    /// Widening the friction interval from nothing costs a move at most the interval's own
    /// effect: its margin over `[lo, hi]` is at least the smaller of its nominal margins at the
    /// two ends less twice the interval's width in friction angle (between ends, boundaries move
    /// with alpha at unit speed or not at all). Cases where the plans at the two ends differ in
    /// their candidates (a threshold inside the interval) are skipped.
    #[test]
    fn margins_shrink_at_most_with_the_interval(part in random_part(3..9, 0.0..1.0), w in 1e-6f64..1e-2) {
        let lo = part.mu();
        let hi = lo + w;
        let (p_lo, p_hi) = (plan(&part), plan(&part.with_mu(hi).unwrap()));
        let labels = |p: &Plan| p.ranked().iter().map(|(k, c)| (*k, c.label)).collect::<Vec<_>>();
        prop_assume!(labels(&p_lo) == labels(&p_hi));
        let dalpha = friction_angle(hi) - friction_angle(lo);
        let u = Uncertainty { mu_min: lo, mu_max: hi, ..Uncertainty::exact(lo) };
        let widened = plan_under(&part, &u);
        for (kind, c) in p_lo.ranked() {
            let at = |p: &Plan| p.diagrams.iter().find(|d| d.kind.name() == kind).unwrap().margin(c.mv.delta, c.mv.phi);
            // The move must reach the same grasp at the far end too (else a threshold lies
            // between, and nothing is claimed).
            let d_hi = p_hi.diagrams.iter().find(|d| d.kind.name() == kind).unwrap();
            match d_hi.locate(c.mv.delta, c.mv.phi) {
                Location::Inside(i) if d_hi.regions[i].label == c.label => {}
                _ => continue,
            }
            let ends = c.margin_deg.min(at(&p_hi));
            let m = at(&widened);
            prop_assert!(m >= ends - 2.0 * dalpha - 1e-9,
                "{} {:?} at ({}, {}): margin {} at the ends, {} over [{}, {}] (alpha +{})",
                kind, c.label, c.mv.delta, c.mv.phi, ends, m, lo, hi, dalpha);
        }
    }
}

/// The example: the triangle with `mu in [0.25, 0.2500001]` plans like mu 0.25 (the
/// push-grasp (V3,e1) with margin 90), and the push-grasp move at phi 180.89517, delta 60
/// (on the divergent line between pushes ending on e2 and e3, which both lead to that grasp)
/// stays guaranteed with margin 60.
#[test]
fn triangle_with_a_zero_width_friction_interval_plans_like_fixed_friction() {
    let t = triangle();
    let u = Uncertainty {
        mu_max: 0.2500001,
        ..Uncertainty::exact(0.25)
    };
    let (nominal, tiny) = (plan(&t), plan_under(&t, &u));
    let (rn, rt) = (
        nominal.recommended.as_ref().unwrap(),
        tiny.recommended.as_ref().unwrap(),
    );
    assert_eq!((rn.kind, rn.candidate.label), (rt.kind, rt.candidate.label));
    assert!((rn.candidate.margin_deg - rt.candidate.margin_deg).abs() < 1e-4);
    assert!(
        rt.candidate.margin_deg > 89.99,
        "{}",
        rt.candidate.margin_deg
    );
    let d = tiny
        .diagrams
        .iter()
        .find(|d| d.kind.name() == "push-grasp")
        .unwrap();
    let q = query(
        &t,
        d,
        Motion::PushGrasp,
        Move {
            delta: 60.0,
            phi: 180.89517,
        },
    );
    assert!(q.guaranteed, "{q:?}");
    assert!((q.margin_deg - 60.0).abs() < 1e-3, "{q:?}");
    assert!(matches!(d.locate(60.0, 180.89517), Location::Inside(_)));
}

/// A regular hexagon, frictionless: a friction interval `[0, 1e-7]` keeps every margin.
#[test]
fn frictionless_hexagon_under_a_tiny_interval_keeps_its_margins() {
    let pts: Vec<[f64; 2]> = (0..6)
        .map(|k| {
            let a = (60.0 * k as f64 + 7.0).to_radians();
            [a.cos(), 0.8 * a.sin()]
        })
        .collect();
    let (hex, _) = Part::new("hexagon", &pts, None, 0.0).unwrap();
    let nominal = plan(&hex);
    let u = Uncertainty {
        mu_max: 1e-7,
        ..Uncertainty::exact(0.0)
    };
    let tiny = plan_under(&hex, &u);
    let (a, b) = (nominal.ranked(), tiny.ranked());
    assert_eq!(a.len(), b.len());
    for ((_, x), (_, y)) in a.iter().zip(&b) {
        assert_eq!(x.label, y.label);
        assert!((x.margin_deg - y.margin_deg).abs() < 1e-4, "{x:?} vs {y:?}");
    }
}
