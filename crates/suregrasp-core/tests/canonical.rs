//! Canonical regions (issue: "a region is stored with a boundary it does not have"): in every
//! diagram of random parts, nominal and under uncertainty, no region has zero-width or
//! zero-height pieces or internal seams, every outline segment separates the region from its
//! outside (a point just inside and one just outside it), and the output polygons are one per
//! connected piece of the strip `phi in [0, 360]`, their areas adding up to the region's.
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use suregrasp_core::diagram::Diagram;
use suregrasp_core::numeric::ANGLE_TOL_DEG;
use suregrasp_core::part::Part;
use suregrasp_core::plan::plan;
use suregrasp_core::region::Region;
use suregrasp_core::uncertainty::Uncertainty;

mod common;
use common::{plan_under, random_part};

fn signed_area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    (0..n)
        .map(|i| r[i][0] * r[(i + 1) % n][1] - r[(i + 1) % n][0] * r[i][1])
        .sum::<f64>()
        / 2.0
}

/// Pieces of the plane strip (the seam cuts, as the polygons do).
fn planar_pieces(r: &Region) -> usize {
    let t = r.trapezoids();
    let n = t.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            i = p[i];
        }
        i
    }
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (&t[i], &t[j]);
            let touching =
                (a.d1 - b.d0).abs() <= 1e-9 && a.lo1.max(b.lo0) < a.hi1.min(b.hi0) - 1e-9;
            if touching {
                let (x, y) = (find(&mut parent, i), find(&mut parent, j));
                parent[x] = y;
            }
        }
    }
    (0..n).filter(|&i| find(&mut parent, i) == i).count()
}

fn check_region(d: &Diagram, r: &Region) -> Result<(), TestCaseError> {
    let kind = d.kind;
    for t in r.trapezoids() {
        prop_assert!(
            t.d1 - t.d0 > ANGLE_TOL_DEG,
            "{:?}: zero-width piece {:?}",
            kind,
            t
        );
        prop_assert!(
            (t.hi0 - t.lo0).max(t.hi1 - t.lo1) > ANGLE_TOL_DEG,
            "{:?}: zero-height piece {:?}",
            kind,
            t
        );
        prop_assert!(
            t.lo0 >= 0.0 && t.hi0 <= 360.0 && t.lo1 >= 0.0 && t.hi1 <= 360.0,
            "{:?}: {:?}",
            kind,
            t
        );
    }
    // No internal seam: no trapezoid continues another straight on.
    let ts = r.trapezoids();
    for a in ts {
        for b in ts {
            let cont = (a.d1 - b.d0).abs() <= 1e-9
                && (a.lo1 - b.lo0).abs() <= 1e-9
                && (a.hi1 - b.hi0).abs() <= 1e-9;
            if cont {
                let slope = |x0: f64, y0: f64, x1: f64, y1: f64| (y1 - y0) / (x1 - x0);
                let straight_lo =
                    (slope(a.d0, a.lo0, a.d1, a.lo1) - slope(b.d0, b.lo0, b.d1, b.lo1)).abs()
                        < 1e-9;
                let straight_hi =
                    (slope(a.d0, a.hi0, a.d1, a.hi1) - slope(b.d0, b.hi0, b.d1, b.hi1)).abs()
                        < 1e-9;
                prop_assert!(
                    !(straight_lo && straight_hi),
                    "{:?}: seam between {:?} and {:?}",
                    kind,
                    a,
                    b
                );
            }
        }
    }
    // Every outline segment is boundary: just inside one side, just outside the other.
    for (p, q) in r.outline() {
        let len = (p[0] - q[0]).hypot(p[1] - q[1]);
        if len < 1e-4 {
            continue;
        }
        let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
        let nrm = [-(q[1] - p[1]) / len, (q[0] - p[0]) / len];
        let eps = 1e-6;
        let a = r.contains(m[0] + eps * nrm[0], m[1] + eps * nrm[1]);
        let b = r.contains(m[0] - eps * nrm[0], m[1] - eps * nrm[1]);
        // Either side may be outside delta's range: those are outside too.
        prop_assert!(
            a != b,
            "{:?}: outline segment {:?}-{:?} has the region on {} sides",
            kind,
            p,
            q,
            if a { "both" } else { "no" }
        );
    }
    let polys = r.polygons();
    prop_assert_eq!(
        polys.len(),
        planar_pieces(r),
        "{:?}: polygons vs pieces",
        kind
    );
    let total: f64 = r.rings().iter().map(|p| signed_area(p)).sum();
    prop_assert!(
        (total - r.area()).abs() < 1e-6 * r.area().max(1.0),
        "{:?}: ring area {} vs {}",
        kind,
        total,
        r.area()
    );
    Ok(())
}

proptest! {
    #![proptest_config(Config {
        cases: 32,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn every_region_is_canonical(part in random_part(3..9, 0.0..1.0), w in 0.0f64..0.3, b in 0.0f64..6.0) {
        let u = Uncertainty { mu_max: part.mu() + w, phi: b, ori: b, delta: b, ..Uncertainty::exact(part.mu()) };
        for p in [plan(&part), plan_under(&part, &u)] {
            for d in &p.diagrams {
                for lr in &d.regions {
                    check_region(d, &lr.region)?;
                }
            }
        }
    }
}

/// Regression (issue: the whole-circle seam): a region covering every orientation at some
/// deltas has no boundary at `phi = 0` there, so a move on the seam has its full margin. The
/// regular octagon with mu = 1 rolls for every phi at delta < 67.5 (and > 112.5).
#[test]
fn whole_circle_regions_have_no_seam() {
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = (22.5 + 45.0 * k as f64).to_radians();
            [a.cos(), a.sin()]
        })
        .collect();
    let (oct, _) = Part::new("octagon", &pts, None, 1.0).unwrap();
    let p = plan(&oct);
    let push = &p.diagrams[0];
    let rolls = push
        .regions
        .iter()
        .find(|r| r.label == suregrasp_core::diagram::Label::Rolls)
        .expect("the octagon rolls");
    for phi in [0.0, 1e-12, 359.999999, 180.0, 17.0] {
        assert!(
            (rolls.region.margin(30.0, phi) - 30.0).abs() < 1e-9,
            "phi {phi}"
        );
        assert!(
            (rolls.region.margin(150.0, phi) - 30.0).abs() < 1e-9,
            "phi {phi}"
        );
    }
    assert!(
        rolls.region.outline().iter().all(|(a, b)| a[0] == b[0]),
        "only vertical sides: {:?}",
        rolls.region.outline()
    );
    assert_eq!(rolls.region.components().len(), 2);
}
