//! Two-finger squeezes: the paper's triangle (Figure 46), a square clamped flat, wedging,
//! which finger goes first, determinism, and validation of the squeezing diagrams on a fixed
//! seed.
//!
//! Set `SUREGRASP_VALIDATION_SAMPLES=N` for larger validation samples.

use suregrasp_core::part::Part;
use suregrasp_sim::validate::{
    diagrams, run_trials, sample_moves, DiagramValidation, Trial, NEAR_DEG,
};
use suregrasp_sim::{simulate, End, Friction, Motion, Move, MoveResult, Settings, Touch};

/// The shipped triangle (parts/triangle.json: Figure 46's).
fn triangle() -> Part {
    Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap()
    .0
}

fn square() -> Part {
    Part::new(
        "square",
        &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
        Some([5.0, 5.0]),
        0.25,
    )
    .unwrap()
    .0
}

fn run(part: &Part, motion: Motion, phi: f64, delta: f64, delay: Option<f64>) -> MoveResult {
    simulate(
        part,
        &Move {
            motion,
            phi,
            delta,
            delay,
        },
        Friction {
            finger_mu: part.mu(),
            table_mu: 0.4,
        },
        &Settings::default(),
    )
    .unwrap()
}

const E: fn(usize) -> Touch = |edge| Touch::Edge { edge };
const V: fn(usize) -> Touch = |vertex| Touch::Vertex { vertex };

#[test]
fn a_square_squeezed_lands_flat_on_two_opposite_edges() {
    let sq = square();
    // Off e1 by less than the 45 degrees of the diagonal's avoidance region minus alpha
    // (14.04): squeezing turns it flat, e1 on finger 1 and e3 on finger 2.
    for (phi, delta) in [(10.0, 90.0), (-20.0, 60.0), (25.0, 120.0)] {
        let r = run(&sq, Motion::Squeeze, phi, delta, None);
        assert_eq!(r.end, End::Stable, "phi {phi}: {r:?}");
        assert_eq!(r.fingers, vec![E(0), E(2)], "phi {phi}");
        assert!(r.edge_error_deg.unwrap() < 0.5, "{:?}", r.edge_error_deg);
        let sq_t = r.trajectory.squeeze.as_ref().unwrap();
        // It turned while both fingers touched, by about the start's offset.
        let turned = sq_t.squeeze_rotation_deg.unwrap();
        assert!((turned + phi).abs() < 1.0, "phi {phi}: turned {turned}");
        assert!(sq_t.clamp_depth_m.is_some());
    }
    // Near e2 (phi = 270): e2 on finger 1 and e4 on finger 2.
    let r = run(&sq, Motion::Squeeze, 262.0, 90.0, None);
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![E(1), E(3)]));
}

#[test]
fn a_square_squeezed_across_its_diagonal_wedges_on_the_corners() {
    // phi = 45: the diagonal from V1 to V3 is normal to the fingers, inside the (V-V)
    // avoidance region (45 +- 14.04): it wedges without turning.
    let r = run(&square(), Motion::Squeeze, 40.0, 90.0, None);
    assert_eq!(r.end, End::Wedged, "{r:?}");
    assert_eq!(r.fingers, vec![V(0), V(2)]);
    assert!(r.trajectory.rotation_deg.abs() < 0.5);
}

#[test]
fn the_triangle_grasps_e1_against_v3_from_either_side() {
    let tri = triangle();
    // Plane #1 near e1: (e1, V3); near phi = 180 plane #2 lies on e1: (V3, e1).
    let r = run(&tri, Motion::Squeeze, 8.0, 90.0, None);
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![E(0), V(2)]));
    assert!(r.final_phi < 0.5 || r.final_phi > 359.5, "{}", r.final_phi);
    let r = run(&tri, Motion::Squeeze, 200.0, 90.0, None);
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![V(2), E(0)]));
    assert!((r.final_phi - 180.0).abs() < 0.5, "{}", r.final_phi);
}

#[test]
fn offset_squeezes_push_with_the_named_finger_first() {
    let tri = triangle();
    // Finger 1 first at phi 8, delta 90: the push turns the part down towards e1 before
    // finger 2 arrives, then the squeeze finishes the turn.
    let r = run(&tri, Motion::Offset, 8.0, 90.0, Some(10.0));
    let s = r.trajectory.squeeze.clone().unwrap();
    assert_eq!(s.first_finger, Some(1));
    let entered = s.second_entered_after_m.unwrap();
    assert!((entered - 0.010).abs() < 0.001, "{entered}");
    assert!(s.rotation_before_squeeze_deg.unwrap() < -2.0, "{s:?}");
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![E(0), V(2)]));
    // Finger 2 first.
    let r = run(&tri, Motion::Offset2, 190.0, 30.0, Some(10.0));
    assert_eq!(r.trajectory.squeeze.as_ref().unwrap().first_finger, Some(2));
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![V(2), E(0)]));
    // Push-grasp: finger 1 pushes until e1 has settled flat, then finger 2 closes on V3.
    let r = run(&tri, Motion::PushGrasp, 8.0, 90.0, None);
    assert!(r.trajectory.settled_after_m.is_some());
    assert_eq!((r.end, r.fingers.clone()), (End::Stable, vec![E(0), V(2)]));
}

#[test]
fn a_push_grasp_whose_push_rolls_never_squeezes() {
    // The octagon with mu 1 rolls forever pushed at delta 30 (the push tests' case).
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|i| {
            let a = (247.5 + 45.0 * i as f64).to_radians();
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    let oct = Part::new("octagon", &pts, Some([0.0, 0.0]), 1.0).unwrap().0;
    let r = run(&oct, Motion::PushGrasp, 10.0, 30.0, None);
    assert_eq!(r.end, End::Rolling, "{r:?}");
    let s = r.trajectory.squeeze.unwrap();
    assert_eq!(s.second_entered_after_m, None);
    assert_eq!(r.fingers[1], Touch::None);
}

#[test]
fn squeezes_are_deterministic() {
    let tri = triangle();
    let a = run(&tri, Motion::Offset2, 100.0, 70.0, Some(3.0));
    let b = run(&tri, Motion::Offset2, 100.0, 70.0, Some(3.0));
    assert_eq!(a, b);
    assert_eq!(a.snapshots, b.snapshots);
}

fn samples(default: usize) -> usize {
    std::env::var("SUREGRASP_VALIDATION_SAMPLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// The triangle's squeeze-grasp diagram has exactly the grasps (e1,V3) and (V3,e1) (Figure 46),
/// and on a fixed seed every squeezing diagram's moves more than NEAR_DEG inside their regions
/// agree with the simulation.
#[test]
fn the_triangle_agrees_more_than_3_degrees_inside_every_squeezing_diagram() {
    let tri = triangle();
    let all = diagrams(&tri);
    let sg = &all[4];
    assert_eq!(sg.kind.name(), "squeeze-grasp");
    let labels: std::collections::BTreeSet<String> = sg
        .regions
        .iter()
        .map(|r| suregrasp_sim::validate::label_name(Some(r.label)))
        .collect();
    assert_eq!(
        labels.into_iter().collect::<Vec<_>>(),
        ["(V3,e1)", "(e1,V3)"]
    );
    let n = samples(10);
    let mut deep = 0;
    for (k, d) in all.iter().enumerate().skip(1) {
        let s = sample_moves(d, n, 20261214 + k as u64, None);
        let trials: Vec<Trial> = run_trials(&tri, &s, &Settings::default(), 2, &|| {})
            .unwrap()
            .into_iter()
            .map(|(t, _)| t)
            .collect();
        let v = DiagramValidation::new(d.kind.name(), trials);
        let bad: Vec<&Trial> = v
            .disagreements
            .iter()
            .filter(|t| t.sample.margin_deg > NEAR_DEG)
            .collect();
        assert!(bad.is_empty(), "{}: {bad:#?}", d.kind.name());
        assert!(v.deep > 0, "{}", d.kind.name());
        assert_eq!(v.deep, v.deep_agree);
        deep += v.deep;
    }
    assert!(deep >= 20, "{deep}");
}
