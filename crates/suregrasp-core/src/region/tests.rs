use super::*;

fn t(d0: f64, d1: f64, lo0: f64, lo1: f64, hi0: f64, hi1: f64) -> Trapezoid {
    Trapezoid {
        d0,
        d1,
        lo0,
        lo1,
        hi0,
        hi1,
    }
}

/// Regression (found by the monotonicity proptest of `tests/uncertainty.rs` on a squeeze-grasp
/// region): trapezoids sorted by d0 have non-monotone d1, and a binary search on d1 skipped
/// the long trapezoid holding the move, so `contains` said no.
#[test]
fn trap_at_finds_a_long_trapezoid_behind_short_ones() {
    let flat = |d0: f64, d1: f64, lo: f64, hi: f64| t(d0, d1, lo, lo, hi, hi);
    let r = Region::new(vec![
        flat(0.0, 100.0, 100.0, 150.0),
        flat(100.0, 110.0, 50.0, 90.0),
        flat(100.0, 180.0, 90.0, 150.0),
        flat(110.0, 120.0, 50.0, 80.0),
        flat(120.0, 180.0, 55.0, 80.0),
    ]);
    for delta in [101.0, 115.0, 128.0, 170.0] {
        assert!(r.contains(delta, 120.0), "delta {delta}");
        assert!(
            r.contains(delta, 120.0 + 360.0),
            "delta {delta}, other turn"
        );
    }
    assert!(r.contains(130.0, 70.0));
    assert!(!r.contains(130.0, 85.0));
    assert!(!r.contains(130.0, 160.0));
}

#[test]
fn best_move_of_a_rectangle_is_its_centre() {
    let r = Region::new(vec![t(0.0, 40.0, 10.0, 10.0, 30.0, 30.0)]);
    let b = r.best_move(0.0).unwrap();
    assert!((b.margin - 10.0).abs() < 1e-9);
    // A plateau (delta from 10 to 30): its middle.
    assert!(
        (b.phi - 20.0).abs() < 1e-6 && (b.delta - 20.0).abs() < 1e-6,
        "{b:?}"
    );
}

#[test]
fn best_move_grows_across_trapezoid_cuts() {
    // A 20x20 square with a notch at the top right cut into two trapezoids; the largest square
    // straddles the cut at delta 10.
    let r = Region::new(vec![
        t(0.0, 10.0, 100.0, 100.0, 120.0, 120.0),
        t(10.0, 20.0, 100.0, 100.0, 120.0, 119.0),
    ]);
    let b = r.best_move(0.0).unwrap();
    let (c, m) = ([b.delta, b.phi], b.margin);
    assert!(m > 9.4, "{m}");
    assert!((r.margin(c[0], c[1]) - m).abs() < 1e-12);
}

#[test]
fn best_move_across_the_seam_and_of_a_whole_circle() {
    let band = Region::band(20.0, 160.0, 340.0, 380.0);
    let b = band.best_move(0.0).unwrap();
    assert!((b.margin - 20.0).abs() < 1e-9, "{b:?}");
    assert!(b.phi.abs() < 1e-6 || (b.phi - 360.0).abs() < 1e-6, "{b:?}");
    assert!((b.delta - 90.0).abs() < 1e-6);
    let full = Region::full_strips(&[(30.0, 130.0)]);
    let f = full.best_move(123.0).unwrap();
    assert!((f.margin - 50.0).abs() < 1e-9 && (f.delta - 80.0).abs() < 1e-9);
    assert!(
        (f.phi - 123.0).abs() < 1e-12,
        "the hint decides phi on a whole circle"
    );
}

#[test]
fn erosion_of_a_parallelogram_is_exact() {
    // Between phi = delta and phi = delta + 40 over delta in [0, 100].
    let r = Region::new(vec![t(0.0, 100.0, 0.0, 100.0, 40.0, 140.0)]);
    let e = r.erode(5.0, 3.0);
    // Window max of the bottom is at delta + 5, window min of the top at delta - 5:
    // delta + 5 + 3 <= phi <= delta - 5 + 40 - 3, over [5, 95]: height 24.
    assert!((e.area() - 90.0 * 24.0).abs() < 1e-6, "{}", e.area());
    assert!(e.contains(50.0, 70.0));
    assert!(!e.contains(50.0, 57.5));
    assert!(!e.contains(4.0, 20.0));
    for (d, p) in [(10.0, 25.0), (50.0, 60.0), (90.0, 100.0)] {
        if e.contains(d, p) {
            assert!(r.margin(d, p) >= 3.0 - 1e-9);
        }
    }
}

#[test]
fn erosion_by_zero_is_identity_and_monotone() {
    let r = Region::new(vec![
        t(0.0, 50.0, 0.0, 0.0, 30.0, 80.0),
        t(50.0, 180.0, 0.0, 20.0, 80.0, 80.0),
    ]);
    assert!((r.erode(0.0, 0.0).area() - r.area()).abs() < 1e-6);
    let (a1, a2) = (r.erode(2.0, 2.0).area(), r.erode(4.0, 3.0).area());
    assert!(a1 < r.area() && a2 < a1);
}

#[test]
fn linf_distance_cases() {
    assert_eq!(linf_to_segment([0.0, 0.0], [1.0, -5.0], [1.0, 5.0]), 1.0);
    assert_eq!(linf_to_segment([0.0, 0.0], [2.0, 2.0], [3.0, 3.0]), 2.0);
    // Diagonal segment: nearest max-norm point where |dx| = |dy|.
    let d = linf_to_segment([0.0, 0.0], [-1.0, 3.0], [3.0, -1.0]);
    assert!((d - 1.0).abs() < 1e-12);
}

#[test]
fn outline_skips_shared_sides_and_keeps_jumps() {
    let r = Region::new(vec![
        t(0.0, 1.0, 10.0, 10.0, 11.0, 11.0),
        t(1.0, 2.0, 10.0, 10.0, 13.0, 13.0),
    ]);
    let verticals: Vec<_> = r
        .outline()
        .into_iter()
        .filter(|(a, b)| a[0] == b[0])
        .collect();
    // left side, the jump from 11 to 13 at delta 1, right side
    assert_eq!(verticals.len(), 3);
    assert!(verticals
        .iter()
        .any(|(a, b)| a[1].min(b[1]) == 11.0 && a[1].max(b[1]) == 13.0));
    assert_eq!(r.polygons().len(), 1);
    assert_eq!(r.polygons()[0].len(), 6);
}

#[test]
fn polygons_wrap_across_the_seam() {
    let r = Region::new(vec![t(0.0, 10.0, -10.0, -10.0, 10.0, 10.0)]);
    let polys = r.polygons();
    assert_eq!(polys.len(), 2);
    let area: f64 = polys.iter().map(|p| outline::signed_area(p)).sum();
    assert!((area - r.area()).abs() < 1e-9);
    assert!(r.contains(5.0, 355.0));
    assert!((r.margin(5.0, 355.0) - 5.0).abs() < 1e-12);
    // No boundary on the seam: the margin at phi = 0 is the distance to the sides.
    assert!((r.margin(5.0, 0.0) - 5.0).abs() < 1e-12);
    assert_eq!(r.components().len(), 1);
}

/// Canonical form: pieces given overlapping, touching or cut anywhere come out the same.
#[test]
fn equal_sets_have_equal_canonical_forms() {
    let whole = Region::new(vec![t(0.0, 20.0, 10.0, 30.0, 50.0, 50.0)]);
    let cut = Region::new(vec![
        t(0.0, 7.0, 10.0, 17.0, 50.0, 50.0),
        t(7.0, 20.0, 17.0, 30.0, 40.0, 40.0),
        t(7.0, 20.0, 40.0, 40.0, 50.0, 50.0),
        t(3.0, 15.0, 26.0, 26.0, 45.0, 45.0), // overlapping
    ]);
    assert_eq!(whole.trapezoids().len(), 1);
    assert_eq!(cut.trapezoids().len(), 1);
    let (a, b) = (whole.trapezoids()[0], cut.trapezoids()[0]);
    for (x, y) in [
        (a.d0, b.d0),
        (a.d1, b.d1),
        (a.lo0, b.lo0),
        (a.lo1, b.lo1),
        (a.hi0, b.hi0),
        (a.hi1, b.hi1),
    ] {
        assert!((x - y).abs() < 1e-9, "{a:?} {b:?}");
    }
    // The same band in two turns of phi is one band.
    let turned = Region::band(0.0, 10.0, 370.0, 380.0);
    assert_eq!(turned, Region::band(0.0, 10.0, 10.0, 20.0));
}

#[test]
fn set_operations() {
    let a = Region::band(0.0, 100.0, 0.0, 100.0);
    let b = Region::new(vec![t(50.0, 150.0, 50.0, 150.0, 150.0, 250.0)]);
    let i = a.intersect(&b);
    let d = a.difference(&b);
    let u = Region::union(&[&a, &b]);
    assert!((i.area() + d.area() - a.area()).abs() < 1e-6);
    assert!((u.area() - (a.area() + b.area() - i.area())).abs() < 1e-6);
    assert!(i.contains(60.0, 80.0) && !i.contains(60.0, 40.0));
    assert!(d.contains(60.0, 40.0) && !d.contains(60.0, 80.0));
    // Touching regions merge in a union and meet in nothing.
    let above = Region::band(0.0, 100.0, 100.0, 200.0);
    assert_eq!(
        Region::union(&[&a, &above]),
        Region::band(0.0, 100.0, 0.0, 200.0)
    );
    assert!(a.intersect(&above).is_empty());
}

#[test]
fn holes_come_as_clockwise_rings() {
    let outer = Region::band(10.0, 100.0, 50.0, 150.0);
    let hole = Region::band(40.0, 60.0, 80.0, 100.0);
    let r = outer.difference(&hole);
    assert_eq!(r.polygons().len(), 1);
    assert_eq!(r.holes().len(), 1);
    assert!(outline::signed_area(&r.holes()[0]) < 0.0);
    let total: f64 = r.rings().iter().map(|p| outline::signed_area(p)).sum();
    assert!((total - r.area()).abs() < 1e-6);
    // The margin near the hole sees the hole.
    assert!((r.margin(50.0, 75.0) - 5.0).abs() < 1e-9);
}
