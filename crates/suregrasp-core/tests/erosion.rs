//! `Region::erode` against its definition: a move is in the eroded region iff its whole
//! rectangle `[delta +- ud] x [phi +- up]` lies in the region. Checked on the regions of real
//! diagrams of random parts, at random points of the cylinder, by sampling the rectangle on a
//! grid (rectangles that cross the seam `phi = 0` included).
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::grasp::{push_grasp, squeeze_grasp};
use suregrasp_core::push::push_stability;
use suregrasp_core::region::Region;

mod common;
use common::random_part;

/// Is every point of a `k x k` grid over the rectangle in `r`? (`Region::contains` excludes
/// points within ANGLE_TOL_DEG of the outline, so the grid is pulled in by a hair.)
fn rectangle_inside(r: &Region, d: f64, p: f64, ud: f64, up: f64, k: usize) -> bool {
    let (ud, up) = (ud - 1e-7, up - 1e-7);
    (0..k).all(|i| {
        (0..k).all(|j| {
            let s = 2.0 * i as f64 / (k - 1) as f64 - 1.0;
            let t = 2.0 * j as f64 / (k - 1) as f64 - 1.0;
            r.contains(d + s * ud, p + t * up)
        })
    })
}

fn check(r: &Region, ud: f64, up: f64, rng: &mut StdRng) -> Result<usize, TestCaseError> {
    let e = r.erode(ud, up);
    prop_assert!(e.area() <= r.area() + 1e-6);
    if r.is_empty() {
        return Ok(0);
    }
    let mut checked = 0;
    for _ in 0..60 {
        let (d, p) = (rng.random_range(0.0..180.0), rng.random_range(0.0..360.0));
        let dist = e.margin(d, p);
        if e.contains(d, p) {
            if dist > 1e-6 {
                prop_assert!(
                    rectangle_inside(r, d, p, ud, up, 9),
                    "({}, {}) eroded by ({}, {}): kept, but its rectangle leaves the region",
                    d,
                    p,
                    ud,
                    up
                );
                checked += 1;
            }
        } else if dist > 0.05 {
            // Well outside the erosion: the rectangle, grown by a little, must leave the
            // region somewhere on a fine grid.
            prop_assert!(
                !rectangle_inside(r, d, p, ud + 0.02, up + 0.02, 41),
                "({}, {}) eroded by ({}, {}): dropped, but its rectangle fits",
                d,
                p,
                ud,
                up
            );
            checked += 1;
        }
    }
    Ok(checked)
}

proptest! {
    #![proptest_config(Config {
        cases: 48,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn erosion_keeps_exactly_the_moves_whose_rectangle_fits(
        part in random_part(3..9, 0.0..1.0), ud in 0.0f64..12.0, up in 0.0f64..25.0, seed in any::<u64>()
    ) {
        let mut rng = StdRng::seed_from_u64(seed);
        // Push-stability (including whole-circle rolling strips), squeeze-grasp (split and
        // merged cross-sections) and push-grasp regions (which often cross the seam).
        for d in [push_stability(&part), squeeze_grasp(&part), push_grasp(&part)] {
            for lr in &d.regions {
                check(&lr.region, ud, up, &mut rng)?;
            }
        }
    }
}
