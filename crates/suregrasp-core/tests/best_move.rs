//! The exact best move against brute force, and reproducibility.
//!
//! The brute force measures a centre's margin by the definition, independently of the region's
//! outline: the max-norm distance from the centre to the *outside* (the complement of the
//! region on the cylinder, as trapezoids, and the lines `delta = 0`, `delta = 180`), each
//! distance to a convex piece computed exactly. On a grid of centres (then a finer grid around
//! the best), the exact optimum is never below the grid's best, and the margin reported for the
//! chosen move is the definition's there.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use suregrasp_core::diagram::DiagramKind;
use suregrasp_core::diagram::Label;
use suregrasp_core::grasp::{push_grasp, squeeze_grasp};
use suregrasp_core::part::Part;
use suregrasp_core::plan::plan;
use suregrasp_core::region::{linf_to_segment, Region, Trapezoid};
use suregrasp_core::uncertainty::{guaranteed, Uncertainty};

mod common;
use common::{plan_under, random_part};

/// Max-norm distance from `p` to the convex trapezoid `t` (0 inside).
fn linf_to_trapezoid(p: [f64; 2], t: &Trapezoid) -> f64 {
    let inside = p[0] >= t.d0 && p[0] <= t.d1 && p[1] >= t.lo(p[0]) && p[1] <= t.hi(p[0]);
    if inside {
        return 0.0;
    }
    let c = [[t.d0, t.lo0], [t.d1, t.lo1], [t.d1, t.hi1], [t.d0, t.hi0]];
    (0..4)
        .map(|i| linf_to_segment(p, c[i], c[(i + 1) % 4]))
        .fold(f64::INFINITY, f64::min)
}

/// The definition of the margin: distance to the outside.
fn margin_by_definition(outside: &Region, p: [f64; 2]) -> f64 {
    let mut best = p[0].min(180.0 - p[0]);
    for t in outside.trapezoids() {
        for k in [-360.0, 0.0, 360.0] {
            best = best.min(linf_to_trapezoid([p[0], p[1] + k], t));
        }
    }
    best
}

fn check(r: &Region) -> Result<(), TestCaseError> {
    let Some(best) = r.best_move(0.0) else {
        return Ok(());
    };
    let outside = Region::full_strips(&[(0.0, 180.0)]).difference(r);
    let at = margin_by_definition(&outside, [best.delta, best.phi]);
    prop_assert!(
        (at - best.margin).abs() < 1e-6,
        "reported margin {} at ({}, {}), definition {}",
        best.margin,
        best.delta,
        best.phi,
        at
    );
    // A grid of centres, then a finer one around its best.
    let mut grid_best = (0.0, [0.0, 0.0]);
    for i in 0..=90 {
        for j in 0..180 {
            let p = [2.0 * i as f64, 2.0 * j as f64 + 1.0];
            if r.contains(p[0], p[1]) {
                let m = margin_by_definition(&outside, p);
                if m > grid_best.0 {
                    grid_best = (m, p);
                }
            }
        }
    }
    let c = grid_best.1;
    for i in -20..=20 {
        for j in -20..=20 {
            let p = [c[0] + 0.1 * i as f64, c[1] + 0.1 * j as f64];
            if p[0] > 0.0 && p[0] < 180.0 && r.contains(p[0], p[1]) {
                let m = margin_by_definition(&outside, p);
                if m > grid_best.0 {
                    grid_best = (m, p);
                }
            }
        }
    }
    prop_assert!(
        best.margin >= grid_best.0 - 1e-6,
        "exact best {} at ({}, {}) below the grid's {} at {:?}",
        best.margin,
        best.delta,
        best.phi,
        grid_best.0,
        grid_best.1
    );
    Ok(())
}

proptest! {
    #![proptest_config(Config {
        cases: 24,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn best_moves_of_real_regions_beat_a_grid(part in random_part(3..8, 0.0..1.0)) {
        for d in [squeeze_grasp(&part), push_grasp(&part)] {
            for r in &d.regions {
                check(&r.region)?;
            }
        }
        let u = Uncertainty { mu_max: part.mu() + 0.2, phi: 3.0, ori: 5.0, delta: 4.0, ..Uncertainty::exact(part.mu()) };
        for kind in [DiagramKind::SqueezeGrasp, DiagramKind::PushGrasp, DiagramKind::OffsetGrasp] {
            for r in &guaranteed(&part, kind, &u).regions {
                check(&r.region)?;
            }
        }
    }
}

/// A rigid motion, a scaling, a new start vertex or the other winding of the input.
fn transformed(part: &Part, k: usize, t: [f64; 2], turn: f64, scale: f64, reverse: bool) -> Part {
    let (s, c) = turn.to_radians().sin_cos();
    let f = |p: [f64; 2]| {
        [
            t[0] + scale * (c * p[0] - s * p[1]),
            t[1] + scale * (s * p[0] + c * p[1]),
        ]
    };
    let v = part.vertices();
    let n = v.len();
    let mut pts: Vec<[f64; 2]> = (0..n).map(|i| f(v[(i + k) % n])).collect();
    if reverse {
        pts.reverse();
    }
    Part::new("moved", &pts, Some(f(part.cof())), part.mu())
        .unwrap()
        .0
}

proptest! {
    #![proptest_config(Config {
        cases: 40,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    /// The chosen moves (to 1e-6 degrees), their margins and the recommendation do not depend
    /// on where the part is, how it is turned or scaled, where its outline starts or its
    /// winding (issue: "the move is not reproducible").
    #[test]
    fn chosen_moves_are_invariant(
        part in random_part(3..9, 0.0..1.0),
        k in 0usize..9, tx in -1e3f64..1e3, ty in -1e3f64..1e3, turn in -180.0f64..180.0,
        log_scale in -3.0f64..3.0, reverse in any::<bool>(), uncertain in any::<bool>()
    ) {
        let moved = transformed(&part, k % part.len(), [tx, ty], turn, 10f64.powf(log_scale), reverse);
        // Same paper numbering (no ties for e1 in random parts): the plans are comparable.
        prop_assume!((0..part.len()).all(|e| (part.xi(e) - moved.xi(e)).abs() < 1e-6));
        let (a, b) = if uncertain {
            let u = Uncertainty { mu_max: part.mu() + 0.1, phi: 2.0, ori: 3.0, delta: 2.0, ..Uncertainty::exact(part.mu()) };
            (plan_under(&part, &u), plan_under(&moved, &u))
        } else {
            (plan(&part), plan(&moved))
        };
        let (ra, rb) = (a.ranked(), b.ranked());
        prop_assert_eq!(ra.len(), rb.len());
        for ((ka, x), (kb, y)) in ra.iter().zip(&rb) {
            prop_assert_eq!(ka, kb);
            prop_assert_eq!(x.label, y.label);
            let dphi = ((x.mv.phi - y.mv.phi + 180.0).rem_euclid(360.0) - 180.0).abs();
            prop_assert!(dphi < 1e-6 && (x.mv.delta - y.mv.delta).abs() < 1e-6 && (x.margin_deg - y.margin_deg).abs() < 1e-6,
                "{} {:?}: ({}, {}) margin {} vs ({}, {}) margin {}", ka, x.label, x.mv.delta, x.mv.phi, x.margin_deg, y.mv.delta, y.mv.phi, y.margin_deg);
        }
        let name = |p: &suregrasp_core::plan::Plan| p.recommended.as_ref().map(|r| (r.kind, r.candidate.label, r.why.clone()));
        prop_assert_eq!(name(&a), name(&b));
    }
}

/// Regression (issue: "the best move is not the best"): for this right triangle the local
/// search stopped at margin 25.95 in the push-grasp (e2,V1) region, where a move with margin
/// 34.83 exists (phi 216.6635, delta 34.8324).
#[test]
fn right_triangle_push_grasp_best_move_is_the_best() {
    let (rt, _) = Part::new(
        "rt",
        &[[0.0, 0.0], [4.8, 0.0], [0.0, 4.8]],
        Some([1.9, 0.8]),
        0.784,
    )
    .unwrap();
    let p = plan(&rt);
    let pg = p
        .grasp_types
        .iter()
        .find(|g| g.kind == "push-grasp")
        .unwrap();
    let c = pg
        .candidates
        .iter()
        .find(|c| {
            matches!(c.label, Label::Grasp { plane1, plane2 }
            if plane1 == suregrasp_core::feature::Feature::Edge(1)
                && plane2 == suregrasp_core::feature::Feature::Vertex(0))
        })
        .expect("the (e2,V1) push-grasp");
    assert!(c.margin_deg >= 34.83, "{c:?}");
}
