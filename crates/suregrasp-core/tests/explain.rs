//! Answers that explain ([`suregrasp_core::explain`]) against the oracles: the outcomes a
//! reason lists are the ones the step-by-step simulation produces there, on each boundary
//! kind, inside indeterminate bands under a friction interval, across the uncertainty
//! rectangle and for the squeezing motions taken apart; and the nearest guaranteed move is
//! guaranteed, no closer one exists (a fine grid against the regions' trapezoids), and its
//! distance is the exact one.

mod common;

use common::{agrees, executions, random_part, triangle, FIGURE3};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::{BoundaryKind, DiagramKind, Label, Location, Move};
use suregrasp_core::explain::{explain, nearest, Possible, WhyKind, NEAREST_SLACK_DEG};
use suregrasp_core::motion::Motion;
use suregrasp_core::part::Part;
use suregrasp_core::region::Region;
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_oracle::{simulate_push, PushResult};

/// The oracle's push outcome as a label (`None` on a tie).
fn pushed(part: &Part, mu: f64, delta: f64, phi: f64) -> Option<Label> {
    match simulate_push(
        part.vertices(),
        part.cof(),
        mu,
        phi.rem_euclid(360.0),
        delta,
    ) {
        PushResult::Settled { edge, .. } => Some(Label::Edge { edge }),
        PushResult::Rolls { .. } => Some(Label::Rolls),
        PushResult::Ambiguous => None,
    }
}

fn labels(v: &[Possible]) -> Vec<Label> {
    let mut l: Vec<Label> = v.iter().map(|p| p.label).collect();
    l.dedup();
    l
}

fn parts(seed: u64, count: usize) -> Vec<Part> {
    let mut runner = proptest::test_runner::TestRunner::new_with_rng(
        proptest::test_runner::Config::default(),
        proptest::test_runner::TestRng::from_seed(
            proptest::test_runner::RngAlgorithm::ChaCha,
            &[seed as u8; 32],
        ),
    );
    let strat = random_part(3..8, 0.1..1.0);
    let mut out = vec![triangle()];
    while out.len() < count {
        out.push(strat.new_tree(&mut runner).unwrap().current());
    }
    out
}

/// Points on the drawn boundaries of `kind` in the push-stability diagram: on a divergent or
/// partial boundary the reason lists exactly the outcomes the oracle reaches just beside it.
fn push_boundary_matches_oracle(kind: BoundaryKind, offsets: [[f64; 2]; 2]) {
    let mut rng = StdRng::seed_from_u64(16);
    let mut checked = 0;
    for part in parts(3, 12) {
        let a = Analysis::new(&part, &Spec::nominal(&part)).unwrap();
        let d = a.diagram(DiagramKind::PushStability);
        for b in d.boundaries.iter().filter(|b| b.kind == kind) {
            let s = 0.2 + 0.6 * rng.random::<f64>();
            let mv = Move {
                delta: b.from[0] + s * (b.to[0] - b.from[0]),
                phi: b.from[1] + s * (b.to[1] - b.from[1]),
            };
            if mv.delta < 1.0 || mv.delta > 179.0 {
                continue;
            }
            let Some(why) = explain(&a, Motion::Push, mv) else {
                continue; // a line between two regions of one label is inside it
            };
            assert_eq!(why.kind, WhyKind::OnBoundary, "{why:?}");
            assert_eq!(why.boundary, Some(kind), "{why:?} at {mv:?}");
            let listed = labels(&why.outcomes);
            assert!(!listed.is_empty());
            // Beside the line (a small step each way), the oracle ends in a listed outcome, and
            // every listed outcome is reached on some side.
            let mut reached = Vec::new();
            for o in offsets {
                let (dd, dp) = (mv.delta + o[0], mv.phi + o[1]);
                if let Location::Inside(_) = d.locate(dd, dp) {
                    if let Some(l) = pushed(&part, part.mu(), dd, dp) {
                        assert!(listed.contains(&l), "{l:?} not in {listed:?} at {mv:?}");
                        reached.push(l);
                    }
                }
            }
            for l in &listed {
                assert!(reached.contains(l) || reached.len() < 2, "{l:?} unreached");
            }
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} boundary points");
}

#[test]
fn on_a_divergent_boundary_the_outcomes_are_both_sides() {
    // The divergent line T_V has slope 0 or 1: a step in phi crosses it.
    push_boundary_matches_oracle(BoundaryKind::Divergent, [[0.0, 1e-3], [0.0, -1e-3]]);
}

#[test]
fn on_a_partial_boundary_the_outcomes_are_both_sides() {
    // The dashed verticals: a step in delta crosses them.
    push_boundary_matches_oracle(BoundaryKind::Partial, [[1e-3, 0.0], [-1e-3, 0.0]]);
}

#[test]
fn inside_an_indeterminate_band_friction_decides_as_the_oracle_does() {
    let mut rng = StdRng::seed_from_u64(5);
    let mut checked = 0;
    for part in parts(9, 8) {
        let u = Uncertainty {
            mu_min: 0.1,
            mu_max: 0.9,
            ..Uncertainty::exact(0.1)
        };
        let a = Analysis::new(&part, &Spec::under(u)).unwrap();
        let d = a.diagram(DiagramKind::PushStability);
        for _ in 0..300 {
            let mv = Move {
                delta: 1.0 + 178.0 * rng.random::<f64>(),
                phi: 360.0 * rng.random::<f64>(),
            };
            if d.locate(mv.delta, mv.phi) != Location::Boundary {
                continue;
            }
            let why = explain(&a, Motion::Push, mv).unwrap();
            if why.kind != WhyKind::Friction {
                continue;
            }
            // Every listed outcome is the oracle's at the friction it was first seen at, and
            // the oracle at the ends and middle of the interval ends in a listed one.
            let listed = labels(&why.outcomes);
            assert!(listed.len() >= 2, "{why:?}");
            for p in &why.outcomes {
                let [lo, hi] = p.mu.unwrap();
                let got: Vec<Label> = [lo, 0.5 * (lo + hi), hi]
                    .iter()
                    .filter_map(|&mu| pushed(&part, mu, mv.delta, mv.phi))
                    .collect();
                assert!(got.contains(&p.label), "{p:?}: oracle {got:?} at {mv:?}");
            }
            for mu in [0.1, 0.3, 0.5, 0.7, 0.9] {
                if let Some(l) = pushed(&part, mu, mv.delta, mv.phi) {
                    assert!(listed.contains(&l), "{l:?} at mu {mu} not in {listed:?}");
                }
            }
            assert!(why.sentence.contains("depending on friction"));
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} moves in indeterminate bands");
}

#[test]
fn the_rectangle_reason_lists_exactly_the_regions_it_meets() {
    let tri = triangle();
    let u = Uncertainty {
        mu_min: 0.25,
        mu_max: 0.25,
        ..FIGURE3
    };
    let a = Analysis::new(&tri, &Spec::under(u)).unwrap();
    let a0 = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
    let mut rng = StdRng::seed_from_u64(7);
    let mut checked = 0;
    for motion in [Motion::Push, Motion::Squeeze, Motion::PushGrasp] {
        let d0 = a0.diagram(motion.diagram_kind());
        for _ in 0..200 {
            let mv = Move {
                delta: 1.0 + 178.0 * rng.random::<f64>(),
                phi: 360.0 * rng.random::<f64>(),
            };
            let Some(why) = explain(&a, motion, mv) else {
                continue;
            };
            let Location::Inside(i) = d0.locate(mv.delta, mv.phi) else {
                continue;
            };
            if matches!(d0.regions[i].label, Label::Wedged { .. }) {
                continue;
            }
            if mv.delta <= u.delta || mv.delta >= 180.0 - u.delta {
                assert_eq!(why.kind, WhyKind::DeltaRange);
                assert!(why.sentence.contains("leaves (0, 180)"));
                continue;
            }
            assert_eq!(why.kind, WhyKind::Rectangle, "{why:?}");
            let up = u.phi_total();
            let rect = Region::band(
                mv.delta - u.delta,
                mv.delta + u.delta,
                mv.phi - up,
                mv.phi + up,
            );
            // Each listed region meets the rectangle: its best point there, simulated, ends in
            // the listed outcome; a region not listed does not meet it.
            for r in &d0.regions {
                let x = r.region.intersect(&rect);
                let listed = why
                    .outcomes
                    .iter()
                    .any(|p| p.label == r.label && p.final_phi == r.final_phi);
                assert_eq!(listed, !x.is_empty(), "{:?} {why:?}", r.label);
                if let (Motion::Push, Some(b)) = (motion, x.best_move(mv.phi)) {
                    if b.margin > 1e-6 {
                        assert_eq!(pushed(&tri, tri.mu(), b.delta, b.phi), Some(r.label));
                    }
                }
                if let (Motion::Squeeze, Some(b)) = (motion, x.best_move(mv.phi)) {
                    if b.margin > 1e-6 {
                        for (_, _, got) in executions(
                            DiagramKind::SqueezeGrasp,
                            &tri,
                            tri.cof(),
                            tri.mu(),
                            b.delta,
                            b.phi,
                            &mut rng,
                        ) {
                            assert!(agrees(r.label, r.final_phi, got), "{got:?}");
                        }
                    }
                }
            }
            assert!(why.outcomes.len() >= 2 || why.uncovered, "{why:?}");
            checked += 1;
        }
    }
    assert!(checked >= 30, "{checked}");
}

#[test]
fn squeezing_motions_taken_apart_match_every_oracle_execution() {
    // Outside every region of a squeezing diagram (no boundary through the move), the reason
    // takes the motion apart (which plane first, where the push turns the part, rolling) and
    // every way the oracle executes the motion ends in a listed outcome.
    let mut rng = StdRng::seed_from_u64(11);
    let mut kinds = std::collections::BTreeSet::new();
    let mut complete = 0;
    for part in parts(21, 12) {
        let a = Analysis::new(&part, &Spec::nominal(&part)).unwrap();
        for motion in [
            Motion::Squeeze,
            Motion::Offset,
            Motion::Offset2,
            Motion::PushGrasp,
        ] {
            let d = a.diagram(motion.diagram_kind());
            for _ in 0..60 {
                let mv = Move {
                    delta: 2.0 + 176.0 * rng.random::<f64>(),
                    phi: 360.0 * rng.random::<f64>(),
                };
                let Some(why) = explain(&a, motion, mv) else {
                    continue;
                };
                if d.regions
                    .iter()
                    .any(|r| r.region.distance(mv.delta, mv.phi) < 1e-3)
                {
                    continue;
                }
                kinds.insert(format!("{:?}", why.kind));
                match why.kind {
                    WhyKind::Rolls => {
                        let pm = if motion == Motion::Offset2 {
                            (180.0 - mv.delta, mv.phi + 180.0)
                        } else {
                            (mv.delta, mv.phi)
                        };
                        assert_eq!(
                            pushed(&part, part.mu(), pm.0, pm.1),
                            Some(Label::Rolls),
                            "{why:?}"
                        );
                    }
                    WhyKind::FirstTouch | WhyKind::Trajectory if !why.uncovered => {
                        complete += 1;
                        for (first, _, got) in executions(
                            motion.diagram_kind(),
                            &part,
                            part.cof(),
                            part.mu(),
                            mv.delta,
                            mv.phi,
                            &mut rng,
                        ) {
                            if matches!(
                                got,
                                suregrasp_oracle::squeeze::SqueezeResult::Grasp { .. }
                                    | suregrasp_oracle::squeeze::SqueezeResult::Wedged { .. }
                            ) {
                                assert!(
                                    why.outcomes
                                        .iter()
                                        .any(|p| agrees(p.label, p.final_phi, got)),
                                    "{motion:?} {mv:?} plane {first:?}: {got:?} not in {why:?}"
                                );
                            }
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    assert!(complete >= 10, "{complete} complete lists checked");
    assert!(kinds.contains("FirstTouch"), "{kinds:?}");
    assert!(kinds.contains("Trajectory"), "{kinds:?}");
}

#[test]
fn squeeze_under_a_friction_interval_lists_what_the_oracle_does() {
    let tri = triangle();
    let u = Uncertainty {
        phi: 0.0,
        ori: 0.0,
        delta: 0.0,
        ..FIGURE3
    };
    let a = Analysis::new(&tri, &Spec::under(u)).unwrap();
    let mv = Move {
        delta: 90.0,
        phi: 100.0,
    };
    let why = explain(&a, Motion::Squeeze, mv).unwrap();
    assert_eq!(why.kind, WhyKind::Friction);
    let mut rng = StdRng::seed_from_u64(2);
    let mut seen = vec![false; why.outcomes.len()];
    for k in 0..=8 {
        let mu = u.mu_min + (u.mu_max - u.mu_min) * k as f64 / 8.0;
        for (_, _, got) in executions(
            DiagramKind::SqueezeGrasp,
            &tri,
            tri.cof(),
            mu,
            mv.delta,
            mv.phi,
            &mut rng,
        ) {
            let i = why
                .outcomes
                .iter()
                .position(|p| agrees(p.label, p.final_phi, got));
            let i = i.unwrap_or_else(|| panic!("{got:?} at mu {mu} not in {why:?}"));
            seen[i] = true;
        }
    }
    assert!(seen.iter().all(|&s| s), "{seen:?} {why:?}");
}

#[test]
fn guaranteed_moves_have_no_reason_and_invalid_ones_say_so() {
    let tri = triangle();
    let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
    let q = a.query(
        Motion::Push,
        Move {
            delta: 45.0,
            phi: 230.0,
        },
    );
    assert!(q.guaranteed && q.why.is_none() && q.nearest_guaranteed.is_empty());
    let q = a.query(
        Motion::Push,
        Move {
            delta: 190.0,
            phi: 230.0,
        },
    );
    assert_eq!(q.why.unwrap().kind, WhyKind::InvalidDelta);
}

#[test]
fn a_push_phase_that_never_settles_is_named_and_the_oracle_rolls() {
    // Many short edges: at deltas far from 90 no edge is stable (Figure 24), so a push-grasp
    // or offset there never gets to squeeze from a settled edge.
    let mut rng = StdRng::seed_from_u64(3);
    let mut checked = 0;
    let polygons = [(8, 1.0, 1.0), (10, 0.6, 0.8), (12, 0.7, 0.5), (7, 1.0, 0.9)];
    for (n, ratio, mu) in polygons {
        let gaps: Vec<f64> = (0..n).map(|k| 1.0 + 0.1 * (k % 3) as f64).collect();
        let pts = common::ellipse(&gaps, ratio, 10.0, 0.0, [0.0, 0.0]);
        let part = Part::new("rolls", &pts, None, mu).unwrap().0;
        let a = Analysis::new(&part, &Spec::nominal(&part)).unwrap();
        let push = a.diagram(DiagramKind::PushStability);
        for (i, r) in push.regions.iter().enumerate() {
            if r.label != Label::Rolls {
                continue;
            }
            for _ in 0..5 {
                let Some((delta, phi)) = common::point_in_region(&push, i, &mut rng) else {
                    continue;
                };
                if push.margin(delta, phi) < 1e-3 {
                    continue;
                }
                let mv = Move { delta, phi };
                for motion in [Motion::PushGrasp, Motion::Offset] {
                    let why = explain(&a, motion, mv).expect("a rolling push grasps nothing");
                    assert_eq!(why.kind, WhyKind::Rolls, "{motion:?} {mv:?} {why:?}");
                    assert!(why.sentence.contains("the part rolls"));
                }
                assert_eq!(pushed(&part, part.mu(), delta, phi), Some(Label::Rolls));
                checked += 1;
            }
        }
    }
    assert!(checked >= 10, "{checked}");
}

/// Is `(delta, phi)` in the closed region, from its trapezoids alone (the definition)?
fn in_closed(r: &Region, delta: f64, phi: f64) -> bool {
    r.trapezoids().iter().any(|t| {
        t.d0 <= delta
            && delta <= t.d1
            && [phi - 360.0, phi, phi + 360.0]
                .iter()
                .any(|&p| t.lo(delta) <= p && p <= t.hi(delta))
    })
}

fn linf(a: Move, b: Move) -> f64 {
    let dp = (a.phi - b.phi).rem_euclid(360.0);
    (a.delta - b.delta).abs().max(dp.min(360.0 - dp))
}

fn check_nearest(a: &Analysis, motion: Motion, mv: Move) -> usize {
    let d = a.diagram(motion.diagram_kind());
    let mut n_checked = 0;
    for n in nearest(a, motion, mv) {
        assert!(
            a.query(motion, n.mv).guaranteed,
            "{n:?} is not guaranteed (asked {mv:?})"
        );
        let r = d
            .regions
            .iter()
            .find(|r| r.label == n.label && r.final_phi == n.final_phi)
            .unwrap();
        assert!(
            matches!(d.locate(n.mv.delta, n.mv.phi), Location::Inside(i) if d.regions[i].label == n.label)
        );
        let got = linf(mv, n.mv);
        assert!(
            got <= n.distance_deg + NEAREST_SLACK_DEG + 1e-9,
            "{got} > {}",
            n.distance_deg
        );
        // No point of the closed region is closer: a fine grid over the square of that radius.
        let rad = n.distance_deg - 1e-6;
        if rad > 0.0 {
            let steps = 120;
            for i in 0..=steps {
                for j in 0..=steps {
                    let dd = mv.delta - rad + 2.0 * rad * i as f64 / steps as f64;
                    let pp = mv.phi - rad + 2.0 * rad * j as f64 / steps as f64;
                    assert!(
                        !in_closed(&r.region, dd, pp.rem_euclid(360.0)),
                        "({dd}, {pp}) of {:?} is closer than {}",
                        n.label,
                        n.distance_deg
                    );
                }
            }
        }
        // And densely (0.01 degree) around where the region comes closest: the point of the
        // ball's boundary nearest the move found.
        if rad > 0.0 {
            let dp = common::angle_diff(n.mv.phi, mv.phi);
            let (cd, cp) = (
                mv.delta + (n.mv.delta - mv.delta).clamp(-rad, rad),
                mv.phi + dp.clamp(-rad, rad),
            );
            for i in -100..=100 {
                for j in -100..=100 {
                    let (dd, pp) = (cd + 0.01 * i as f64, cp + 0.01 * j as f64);
                    if (dd - mv.delta).abs() < rad && common::angle_diff(pp, mv.phi).abs() < rad {
                        assert!(!in_closed(&r.region, dd, pp.rem_euclid(360.0)));
                    }
                }
            }
        }
        n_checked += 1;
    }
    n_checked
}

#[test]
fn the_nearest_guaranteed_move_is_guaranteed_and_nothing_is_closer() {
    let mut rng = StdRng::seed_from_u64(1);
    let tri = triangle();
    let specs = [
        Spec::nominal(&tri),
        Spec::under(FIGURE3),
        Spec::under(Uncertainty {
            phi: 3.0,
            ..Uncertainty::exact(0.25)
        }),
    ];
    let mut checked = 0;
    for spec in &specs {
        let a = Analysis::new(&tri, spec).unwrap();
        for motion in Motion::ALL {
            for _ in 0..6 {
                let mv = Move {
                    delta: 1.0 + 178.0 * rng.random::<f64>(),
                    phi: 360.0 * rng.random::<f64>(),
                };
                if !a.query(motion, mv).guaranteed {
                    checked += check_nearest(&a, motion, mv);
                }
            }
        }
    }
    // Moves that are no push at all (delta outside (0, 180)) get their nearest moves too.
    let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
    for (delta, phi) in [(190.0, 100.0), (-5.0, 300.0), (180.0, 10.0)] {
        assert!(check_nearest(&a, Motion::Push, Move { delta, phi }) >= 3);
    }
    assert!(checked >= 30, "{checked}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn nearest_on_random_parts(part in random_part(3..7, 0.1..1.0), d in 1.0f64..179.0, p in 0.0f64..360.0) {
        let a = Analysis::new(&part, &Spec::nominal(&part)).unwrap();
        for motion in [Motion::Push, Motion::Squeeze] {
            let mv = Move { delta: d, phi: p };
            if !a.query(motion, mv).guaranteed {
                check_nearest(&a, motion, mv);
            }
        }
    }
}
