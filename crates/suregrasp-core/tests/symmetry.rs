//! Symmetry of parts ([`suregrasp_core::symmetry`]): the regular parts turn onto themselves
//! and their plans group, an asymmetric part does not, an off-centre COF or an untouchable
//! edge breaks it, and the grouping does not depend on how the part is placed or numbered.
//! Angles as printed are in [0, 360).

mod common;

use proptest::prelude::*;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::DiagramKind;
use suregrasp_core::numeric::printed_angle;
use suregrasp_core::part::Part;
use suregrasp_core::symmetry::Symmetry;

/// A regular n-gon of circumradius `r`, turned by `turn` degrees, centred at `at`, starting at
/// vertex `start`.
fn regular(n: usize, r: f64, turn: f64, at: [f64; 2], start: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let k = (i + start) % n;
            let t = (turn + 360.0 * k as f64 / n as f64).to_radians();
            [at[0] + r * t.cos(), at[1] + r * t.sin()]
        })
        .collect()
}

fn part(pts: &[[f64; 2]], cof: Option<[f64; 2]>, mu: f64) -> Part {
    Part::new("p", pts, cof, mu).unwrap().0
}

/// Group sizes of the plan, per grasp type, sorted.
fn group_sizes(p: &Part, spec: &Spec) -> Vec<(&'static str, usize)> {
    let a = Analysis::new(p, spec).unwrap();
    let plan = a.plan();
    let mut v: Vec<(&'static str, usize)> = a
        .symmetry()
        .groups(&plan)
        .iter()
        .map(|g| (g.grasp_type, g.members.len()))
        .collect();
    v.sort();
    v
}

#[test]
fn the_shipped_regular_parts_turn_onto_themselves() {
    let square = part(
        &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        None,
        0.25,
    );
    let octagon = part(
        &regular(8, 10.0, 22.5, [0.0, 0.0], 0),
        Some([0.0, 0.0]),
        1.0,
    );
    let hex = part(&regular(6, 5.0, 0.0, [0.0, 0.0], 0), None, 0.3);
    let tri = common::triangle();
    for (p, order) in [(&square, 4), (&octagon, 8), (&hex, 6), (&tri, 1)] {
        let s = Symmetry::of(p, &Spec::nominal(p));
        assert_eq!(s.order(), order);
        // Each rotation's turn is a multiple of 360 / order.
        for r in &s.rotations {
            let k = r.angle_deg / (360.0 / order as f64);
            assert!((k - k.round()).abs() < 1e-9, "{r:?}");
        }
    }
    // Every group of a regular n-gon's plan has n members (a grasp and its n - 1 turns), and
    // members share margin, firmness and balance.
    for (p, n) in [(&square, 4), (&octagon, 8), (&hex, 6)] {
        let a = Analysis::new(p, &Spec::nominal(p)).unwrap();
        let plan = a.plan();
        let ranked = plan.ranked();
        let groups = a.symmetry().groups(&plan);
        assert!(!groups.is_empty());
        for g in &groups {
            assert_eq!(g.members.len(), n, "{g:?}");
            let first = ranked[g.members[0] - 1].1;
            for &m in &g.members {
                let c = ranked[m - 1].1;
                assert!((c.margin_deg - first.margin_deg).abs() < 1e-6);
                assert!((c.quality.firmness_deg - first.quality.firmness_deg).abs() < 1e-6);
                assert!((c.quality.balance - first.quality.balance).abs() < 1e-6);
            }
        }
    }
    // The triangle: every candidate is its own row.
    let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
    let plan = a.plan();
    assert_eq!(a.symmetry().groups(&plan).len(), plan.ranked().len());
}

#[test]
fn an_off_centre_cof_or_an_untouchable_edge_breaks_symmetry() {
    let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let off = part(&pts, Some([0.5, 0.4]), 0.25);
    assert_eq!(Symmetry::of(&off, &Spec::nominal(&off)).order(), 1);
    let sq = part(&pts, None, 0.25);
    let one = Spec {
        avoid: vec![0],
        ..Spec::nominal(&sq)
    };
    assert_eq!(Symmetry::of(&sq, &one).order(), 1);
    let opposite = Spec {
        avoid: vec![0, 2],
        ..Spec::nominal(&sq)
    };
    let s = Symmetry::of(&sq, &opposite);
    assert_eq!(s.order(), 2);
    assert!((s.rotations[0].angle_deg - 180.0).abs() < 1e-9);
    // A rectangle: only the half turn.
    let rect = part(
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
        None,
        0.25,
    );
    assert_eq!(Symmetry::of(&rect, &Spec::nominal(&rect)).order(), 2);
    // Nearly regular, beyond the tolerance: no symmetry.
    let mut bent = regular(6, 5.0, 0.0, [0.0, 0.0], 0);
    bent[2][0] += 1e-6;
    let bent = part(&bent, Some([0.0, 0.0]), 0.3);
    assert_eq!(Symmetry::of(&bent, &Spec::nominal(&bent)).order(), 1);
}

#[test]
fn angles_print_in_zero_to_360() {
    assert_eq!(format!("{:.2}", printed_angle(359.9999, 2)), "0.00");
    assert_eq!(format!("{:.2}", printed_angle(359.994, 2)), "359.99");
    assert_eq!(format!("{:.2}", printed_angle(359.995, 2)), "0.00");
    assert_eq!(format!("{:.3}", printed_angle(-1e-12, 3)), "0.000");
    assert_eq!(format!("{:.2}", printed_angle(720.5, 2)), "0.50");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn grouping_does_not_depend_on_placement_or_numbering(
        n in 3usize..9,
        turn in 0.0f64..360.0,
        start in 0usize..8,
        log_scale in -1.0f64..2.0,
        at in (-50.0f64..50.0, -50.0f64..50.0),
        mu in 0.1f64..1.0,
    ) {
        let base = part(&regular(n, 1.0, 0.0, [0.0, 0.0], 0), None, mu);
        let r = 10f64.powf(log_scale);
        let moved = part(&regular(n, r, turn, [at.0, at.1], start % n), None, mu);
        let sb = Symmetry::of(&base, &Spec::nominal(&base));
        let sm = Symmetry::of(&moved, &Spec::nominal(&moved));
        prop_assert_eq!(sb.order(), n);
        prop_assert_eq!(sm.order(), n);
        prop_assert_eq!(group_sizes(&base, &Spec::nominal(&base)), group_sizes(&moved, &Spec::nominal(&moved)));
    }

    #[test]
    fn asymmetric_triangles_do_not_group(
        x in 0.5f64..9.5, y in 0.5f64..5.0, mu in 0.1f64..1.0,
    ) {
        // Scalene unless (x, y) makes two sides equal; those are skipped.
        let pts = [[0.0, 0.0], [10.0, 0.0], [x, y]];
        let a2 = x * x + y * y;
        let b2 = (10.0 - x) * (10.0 - x) + y * y;
        prop_assume!((a2 - b2).abs() > 1e-3 && (a2 - 100.0).abs() > 1e-3 && (b2 - 100.0).abs() > 1e-3);
        let p = part(&pts, None, mu);
        prop_assert_eq!(Symmetry::of(&p, &Spec::nominal(&p)).order(), 1);
        let a = Analysis::new(&p, &Spec::nominal(&p)).unwrap();
        let plan = a.plan();
        prop_assert_eq!(a.symmetry().groups(&plan).len(), plan.ranked().len());
    }

    #[test]
    fn printed_angles_never_read_360(x in -1e4f64..1e4, d in 0i32..4) {
        let s = format!("{:.*}", d as usize, printed_angle(x, d));
        let v: f64 = s.parse().unwrap();
        prop_assert!((0.0..360.0).contains(&v), "{} -> {}", x, s);
    }
}

#[test]
fn symmetric_grasps_have_turned_regions() {
    // The definition behind grouping: a member's region is the best member's region turned
    // by the rotation's phi shift (equal areas, same best margin).
    let hex = part(&regular(6, 5.0, 0.0, [0.0, 0.0], 0), None, 0.3);
    let a = Analysis::new(&hex, &Spec::nominal(&hex)).unwrap();
    let d = a.diagram(DiagramKind::SqueezeGrasp);
    let s = a.symmetry();
    for r in &d.regions {
        for rot in &s.rotations {
            let image = s.map_label(rot, r.label);
            let other = d
                .regions
                .iter()
                .find(|q| {
                    q.label == image
                        && suregrasp_core::numeric::norm180(
                            q.final_phi.unwrap() - r.final_phi.unwrap() - rot.phi_shift_deg,
                        )
                        .abs()
                            < 1e-6
                })
                .unwrap_or_else(|| panic!("no image of {:?} under {rot:?}", r.label));
            let turned = r.region.shifted(rot.phi_shift_deg);
            let diff =
                turned.difference(&other.region).area() + other.region.difference(&turned).area();
            assert!(diff < 1e-6 * r.region.area().max(1.0), "{diff}");
        }
    }
}
