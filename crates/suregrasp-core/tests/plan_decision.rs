//! The final decision (Section VII) in `plan`: untouchable edges in every diagram the plan
//! draws its candidates from (checked against the two-finger oracle at the chosen moves), and
//! the ranking by margin, firmness and balance (`decision::compare`).
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use std::cmp::Ordering;
use suregrasp_core::decision::{compare, decide, Decider};
use suregrasp_core::diagram::{Label, Location};
use suregrasp_core::feature::Feature as CoreFeature;
use suregrasp_core::numeric::norm360;
use suregrasp_core::part::Part;
use suregrasp_core::plan::{plan, Plan};
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_oracle::squeeze::{simulate_squeeze, Delay, Plane, SqueezeResult};
use suregrasp_oracle::{simulate_push, PushResult};

mod common;
use common::{feature, plan_under, plan_with, random_part, triangle, FIGURE3};

/// Does the closed stretch of orientations swept from `a` by `turn` degrees hold `f`?
fn sweeps(a: f64, turn: f64, f: f64) -> bool {
    let (lo, hi) = if turn >= 0.0 {
        (a, a + turn)
    } else {
        (a + turn, a)
    };
    lo + norm360(f - lo) <= hi + 1e-6
}

/// The executions a grasp type promises (first plane, delay), as in `squeeze_oracle.rs`.
fn executions(kind: &str) -> Vec<(Plane, Delay)> {
    let both = |p| [(p, Delay::Rotation(0.0)), (p, Delay::UntilSettled)];
    match kind {
        "squeeze-grasp" => [both(Plane::One), both(Plane::Two)].concat(),
        "offset-grasp" => both(Plane::One).to_vec(),
        "offset-grasp-plane2" => both(Plane::Two).to_vec(),
        _ => vec![(Plane::One, Delay::UntilSettled)],
    }
}

/// Every candidate of `p` against the oracle: it does not hold an avoided edge, its first push
/// does not pass one, and every execution its grasp type promises ends in its grasp.
fn check_against_oracle(part: &Part, p: &Plan, avoid: &[usize]) -> Result<(), TestCaseError> {
    for (kind, c) in p.ranked() {
        let Label::Grasp { plane1, plane2 } = c.label else {
            return Err(TestCaseError::fail(format!(
                "{kind}: not a grasp: {:?}",
                c.label
            )));
        };
        for &k in avoid {
            prop_assert!(
                plane1 != CoreFeature::Edge(k) && plane2 != CoreFeature::Edge(k),
                "{} {:?} holds avoided e{}",
                kind,
                c.label,
                k + 1
            );
        }
        if c.margin_deg < 0.5 {
            continue; // too close to a boundary for the oracle's rounding
        }
        // The first finger's push (plane #1 at (phi, delta), plane #2 at (phi + 180,
        // 180 - delta) in its own frame) must not lay it on an avoided edge.
        let firsts: &[Plane] = match kind {
            "squeeze-grasp" => &[Plane::One, Plane::Two],
            "offset-grasp-plane2" => &[Plane::Two],
            _ => &[Plane::One],
        };
        for &first in firsts {
            let (phi, delta) = match first {
                Plane::One => (c.mv.phi, c.mv.delta),
                Plane::Two => (c.mv.phi + 180.0, 180.0 - c.mv.delta),
            };
            if let PushResult::Settled { rotation_deg, .. } =
                simulate_push(part.vertices(), part.cof(), part.mu(), phi, delta)
            {
                for &k in avoid {
                    prop_assert!(
                        !sweeps(phi, rotation_deg, part.xi(k)),
                        "{} move ({}, {}): the first push from {} turning {} passes e{} at {}",
                        kind,
                        c.mv.delta,
                        c.mv.phi,
                        phi,
                        rotation_deg,
                        k + 1,
                        part.xi(k)
                    );
                }
            }
        }
        for (first, delay) in executions(kind) {
            match simulate_squeeze(
                part.vertices(),
                part.cof(),
                part.mu(),
                c.mv.phi,
                c.mv.delta,
                first,
                delay,
            ) {
                SqueezeResult::Grasp {
                    plane1: g1,
                    plane2: g2,
                    final_phi,
                } => {
                    prop_assert_eq!(
                        (g1, g2),
                        (feature(plane1), feature(plane2)),
                        "{} move ({}, {}) {:?} {:?}",
                        kind,
                        c.mv.delta,
                        c.mv.phi,
                        first,
                        delay
                    );
                    prop_assert!((norm360(final_phi - c.final_phi + 180.0) - 180.0).abs() < 1e-6);
                }
                // A tie in the oracle's own rules decides nothing either way.
                SqueezeResult::Ambiguous => {}
                other => {
                    return Err(TestCaseError::fail(format!(
                        "{kind} move ({}, {}) {first:?} {delay:?}: {other:?}, expected {:?}",
                        c.mv.delta, c.mv.phi, c.label
                    )))
                }
            }
        }
    }
    Ok(())
}

/// Ranks within each type and across types follow `compare`, and the recommendation is the
/// first across types.
fn check_ranking(p: &Plan) -> Result<(), TestCaseError> {
    for g in &p.grasp_types {
        for (i, c) in g.candidates.iter().enumerate() {
            prop_assert_eq!(c.rank, i + 1);
        }
        for w in g.candidates.windows(2) {
            prop_assert_ne!(
                compare(
                    (w[0].margin_deg, w[0].quality),
                    (w[1].margin_deg, w[1].quality)
                ),
                Ordering::Greater
            );
        }
    }
    let ranked = p.ranked();
    for (i, (_, c)) in ranked.iter().enumerate() {
        prop_assert_eq!(c.overall_rank, i + 1);
    }
    for w in ranked.windows(2) {
        let (a, b) = (w[0].1, w[1].1);
        prop_assert_ne!(
            compare((a.margin_deg, a.quality), (b.margin_deg, b.quality)),
            Ordering::Greater
        );
    }
    match (&p.recommended, ranked.first()) {
        (None, None) => {}
        (Some(r), Some((kind, c))) => {
            prop_assert_eq!(r.kind, *kind);
            prop_assert_eq!(&r.candidate, *c);
            prop_assert!(!r.why.is_empty());
        }
        (r, f) => {
            return Err(TestCaseError::fail(format!(
                "recommended {r:?} but first ranked {f:?}"
            )))
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(Config {
        cases: 32,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn candidates_never_touch_an_avoided_edge(part in random_part(3..9, 0.05..0.8), k in 0usize..9) {
        let k = k % part.len();
        let p = plan_with(&part, &Uncertainty::exact(part.mu()), &[k]).unwrap();
        prop_assert_eq!(&p.avoided, &vec![k]);
        check_against_oracle(&part, &p, &[k])?;
        check_ranking(&p)?;
        // Avoiding an edge only removes moves: every candidate's move is also guaranteed,
        // with the same grasp and at least the margin, in the plain plan's diagram.
        let plain = plan(&part);
        for (kind, c) in p.ranked() {
            let d = plain.diagrams.iter().find(|d| d.kind.name() == kind).unwrap();
            let Location::Inside(i) = d.locate(c.mv.delta, c.mv.phi) else {
                return Err(TestCaseError::fail(format!("{kind}: ({}, {}) not inside", c.mv.delta, c.mv.phi)));
            };
            prop_assert_eq!(d.regions[i].label, c.label);
            prop_assert!(d.margin(c.mv.delta, c.mv.phi) >= c.margin_deg - 1e-6,
                "{} {:?} at ({}, {}): margin {} avoiding e{}, {} without",
                kind, c.label, c.mv.delta, c.mv.phi, c.margin_deg, k + 1, d.margin(c.mv.delta, c.mv.phi));
        }
    }

    #[test]
    fn plain_plans_are_ranked_and_agree_with_the_oracle(part in random_part(3..9, 0.05..0.8)) {
        let p = plan(&part);
        check_ranking(&p)?;
        check_against_oracle(&part, &p, &[])?;
    }

    #[test]
    fn avoiding_no_edge_is_the_plain_plan(part in random_part(3..9, 0.05..0.8)) {
        let a = plan_with(&part, &Uncertainty::exact(part.mu()), &[]).unwrap();
        let b = plan(&part);
        // (Compared as text: wedged regions have a NaN final phi, which is never `==`.)
        prop_assert_eq!(format!("{:?}", a.diagrams), format!("{:?}", b.diagrams));
        prop_assert_eq!(&a.grasp_types, &b.grasp_types);
        prop_assert_eq!(&a.recommended, &b.recommended);
    }

    #[test]
    fn avoiding_every_edge_leaves_nothing(part in random_part(3..9, 0.05..0.8)) {
        let all: Vec<usize> = (0..part.len()).collect();
        let p = plan_with(&part, &Uncertainty::exact(part.mu()), &all).unwrap();
        prop_assert!(p.grasp_types.iter().all(|g| g.candidates.is_empty()));
        prop_assert!(p.recommended.is_none());
        // Every push ends with some edge flat on the finger, so none is left either.
        prop_assert!(p.diagrams[0].regions.is_empty());
    }
}

#[test]
fn repeats_and_order_of_avoided_edges_do_not_matter() {
    let t = triangle();
    let u = Uncertainty::exact(t.mu());
    let a = plan_with(&t, &u, &[2, 0, 2]).unwrap();
    let b = plan_with(&t, &u, &[0, 2]).unwrap();
    assert_eq!(a.avoided, vec![0, 2]);
    assert_eq!(a.grasp_types, b.grasp_types);
    let e = plan_with(&t, &u, &[1, 3]).unwrap_err();
    assert_eq!((e.edge, e.edges), (3, 3));
    assert_eq!(
        e.to_string(),
        "the part has no edge e4 (its edges are e1 to e3)"
    );
}

#[test]
fn avoided_edges_compose_with_uncertainty() {
    let t = triangle();
    // Figure 3's friction and direction errors, a smaller part orientation error.
    let u = Uncertainty {
        ori: 10.0,
        ..FIGURE3
    };
    for avoid in [1, 2] {
        let p = plan_with(&t, &u, &[avoid]).unwrap();
        let plain = plan_under(&t, &u);
        // The squeeze grasps on e1 survive both.
        let sq = &p.grasp_types[0];
        assert_eq!(sq.kind, "squeeze-grasp");
        assert_eq!(sq.candidates.len(), 2, "avoiding e{}", avoid + 1);
        check_ranking(&p).unwrap();
        for (kind, c) in p.ranked() {
            let Label::Grasp { plane1, plane2 } = c.label else {
                panic!()
            };
            assert!(plane1 != CoreFeature::Edge(avoid) && plane2 != CoreFeature::Edge(avoid));
            // Inside the guaranteed (eroded) diagram without the avoided edge, as deep or
            // deeper: avoiding only cuts the robust analysis before erosion.
            let d = plain
                .diagrams
                .iter()
                .find(|d| d.kind.name() == kind)
                .unwrap();
            let Location::Inside(i) = d.locate(c.mv.delta, c.mv.phi) else {
                panic!("{kind}: ({}, {}) not guaranteed", c.mv.delta, c.mv.phi)
            };
            assert_eq!(d.regions[i].label, c.label);
            assert!(d.margin(c.mv.delta, c.mv.phi) >= c.margin_deg - 1e-6);
        }
    }
    // Under Figure 3's full uncertainty, avoiding e2 leaves only push-grasps; avoiding e1
    // leaves nothing (every grasp of the triangle holds e1).
    let p = plan_with(&t, &FIGURE3, &[1]).unwrap();
    assert!(p.grasp_types[..3].iter().all(|g| g.candidates.is_empty()));
    assert_eq!(p.grasp_types[3].candidates.len(), 2);
    assert!(plan_with(&t, &FIGURE3, &[0]).unwrap().recommended.is_none());
    // Avoiding nothing under uncertainty is `plan_with_uncertainty`.
    let none = plan_with(&t, &FIGURE3, &[]).unwrap();
    assert_eq!(none.grasp_types, plan_under(&t, &FIGURE3).grasp_types);
}

#[test]
fn the_triangle_is_ranked_and_explained() {
    let t = triangle();
    let p = plan(&t);
    check_ranking(&p).unwrap();
    let r = p.recommended.as_ref().unwrap();
    assert_eq!(r.candidate.overall_rank, 1);
    // The two squeeze grasps are mirror images: same margin, firmness and balance, so the
    // explanation of their order within the type is a complete tie.
    let sq = &p.grasp_types[0].candidates;
    assert_eq!(sq.len(), 2);
    assert_eq!(
        decide(
            (sq[0].margin_deg, sq[0].quality),
            (sq[1].margin_deg, sq[1].quality)
        ),
        (Ordering::Equal, Decider::Tie)
    );
    // The push-grasp onto e1 wins on margin alone (90 degrees: all of delta).
    assert_eq!(r.kind, "push-grasp");
    assert!(r.why.starts_with("largest margin: 90.00 deg"), "{}", r.why);
}
