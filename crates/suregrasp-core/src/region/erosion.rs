//! Exact erosion of any region by the uncertainty rectangle `[-ud, ud] x [-up, up]` (Section
//! VI's shrinking, done on the boundary lines).
//!
//! The rectangle is the Minkowski sum of a vertical segment and a horizontal one, so eroding
//! by it is eroding by one and then by the other. Eroding by the vertical segment shrinks every
//! vertical cross-section (a union of phi intervals) interval by interval, which the
//! vertical-sided trapezoids give directly. Eroding by the horizontal segment is the same
//! operation with the axes swapped: the region is re-cut into horizontal-sided trapezoids from
//! its outline (a sweep over phi), each delta interval shrinks, and the result is cut back.
//! Nothing here assumes one interval per delta, so regions whose cross-sections split and
//! merge (squeeze-grasp regions) are eroded exactly, including rectangles that straddle a
//! split.

use super::{coalesce, Region, Segment, Trapezoid};
use crate::numeric::ANGLE_TOL_DEG;

/// The trapezoids of `r` eroded by `[-ud, ud] x [-up, up]`.
pub(super) fn erode_any(r: &Region, ud: f64, up: f64) -> Vec<Trapezoid> {
    // Touching intervals of one cross-section must be one interval before shrinking.
    let merged = Region::union_disjoint(&[r]);
    let mut e: Vec<Trapezoid> = merged
        .traps
        .iter()
        .filter_map(|t| {
            // A cross-section that is the whole circle (every phi settles the same way at
            // these deltas) stays whole: any phi window fits in it.
            if is_full(t) {
                Some(*t)
            } else {
                shrink(t, up)
            }
        })
        .collect();
    if ud > 0.0 && !e.is_empty() {
        let wraps = e.iter().any(is_full);
        let lowest = e
            .iter()
            .map(|t| t.lo0.min(t.lo1))
            .fold(f64::INFINITY, f64::min);
        if wraps {
            // A whole-circle cross-section is stored as one 360-degree branch, while its
            // neighbours keep theirs: a line of constant phi must meet every branch. Erode three
            // turns side by side (they touch along the whole-circle strips and merge there),
            // then keep one turn.
            let turns: Vec<Region> = [-360.0, 0.0, 360.0]
                .iter()
                .map(|&k| Region::new(e.clone()).shifted(k))
                .collect();
            let refs: Vec<&Region> = turns.iter().collect();
            e = Region::union_disjoint(&refs).traps;
        }
        let across = decompose(&transpose(&Region::new(e).outline()));
        let shrunk: Vec<Trapezoid> = across.iter().filter_map(|t| shrink(t, ud)).collect();
        e = decompose(&transpose(&Region::new(shrunk).outline()));
        if wraps {
            e = e
                .iter()
                .flat_map(|t| t.clip_phi(lowest, lowest + 360.0))
                .collect();
        }
    }
    coalesce(e)
}

/// `true` for a trapezoid whose cross-sections are the whole circle.
fn is_full(t: &Trapezoid) -> bool {
    t.hi0 - t.lo0 >= 360.0 - ANGLE_TOL_DEG && t.hi1 - t.lo1 >= 360.0 - ANGLE_TOL_DEG
}

/// The part of `t` whose cross-section is longer than `2 s`, shrunk by `s` at both ends. The
/// cross-section's length is linear along the trapezoid, so that part is one trapezoid.
fn shrink(t: &Trapezoid, s: f64) -> Option<Trapezoid> {
    let (w0, w1) = (t.hi0 - t.lo0 - 2.0 * s, t.hi1 - t.lo1 - 2.0 * s);
    if w0.max(w1) <= ANGLE_TOL_DEG || t.d1 - t.d0 <= ANGLE_TOL_DEG {
        return None;
    }
    let (mut d0, mut d1) = (t.d0, t.d1);
    if w0 < 0.0 || w1 < 0.0 {
        let x = t.d0 + w0 / (w0 - w1) * (t.d1 - t.d0);
        if w0 < 0.0 {
            d0 = x;
        } else {
            d1 = x;
        }
        if d1 - d0 <= ANGLE_TOL_DEG {
            return None;
        }
    }
    let (lo0, lo1, hi0, hi1) = (t.lo(d0) + s, t.lo(d1) + s, t.hi(d0) - s, t.hi(d1) - s);
    Some(Trapezoid {
        d0,
        d1,
        lo0,
        lo1,
        hi0: hi0.max(lo0),
        hi1: hi1.max(lo1),
    })
}

fn transpose(segs: &[Segment]) -> Vec<Segment> {
    segs.iter()
        .map(|&(a, b)| ([a[1], a[0]], [b[1], b[0]]))
        .collect()
}

/// Vertical-sided trapezoids of the region bounded by `segs` (an outline: segments that do
/// not cross, each with the region on exactly one side). A sweep over the first coordinate:
/// in each elementary strip the segments spanning it, ordered bottom to top, alternately enter
/// and leave the region.
fn decompose(segs: &[Segment]) -> Vec<Trapezoid> {
    let mut s: Vec<Segment> = segs
        .iter()
        .filter(|(a, b)| (a[0] - b[0]).abs() > ANGLE_TOL_DEG)
        .map(|&(a, b)| if a[0] <= b[0] { (a, b) } else { (b, a) })
        .collect();
    s.sort_by(|p, q| p.0[0].total_cmp(&q.0[0]));
    let mut xs: Vec<f64> = s.iter().flat_map(|(a, b)| [a[0], b[0]]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|p, q| (*p - *q).abs() <= ANGLE_TOL_DEG);
    let at = |(a, b): &Segment, x: f64| {
        if x <= a[0] {
            a[1]
        } else if x >= b[0] {
            b[1]
        } else {
            a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
        }
    };
    let mut out = Vec::new();
    let (mut next, mut active): (usize, Vec<usize>) = (0, Vec::new());
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        while next < s.len() && s[next].0[0] <= x0 + ANGLE_TOL_DEG {
            active.push(next);
            next += 1;
        }
        active.retain(|&i| s[i].1[0] >= x1 - ANGLE_TOL_DEG);
        if x1 - x0 <= ANGLE_TOL_DEG {
            continue;
        }
        let xm = 0.5 * (x0 + x1);
        let mut ys: Vec<(f64, f64, f64)> = active
            .iter()
            .map(|&i| (at(&s[i], xm), at(&s[i], x0), at(&s[i], x1)))
            .collect();
        ys.sort_by(|p, q| p.0.total_cmp(&q.0));
        debug_assert!(
            ys.len() % 2 == 0,
            "an outline crosses a strip an even number of times"
        );
        for pair in ys.chunks_exact(2) {
            let (lo, hi) = (pair[0], pair[1]);
            if hi.1 - lo.1 > ANGLE_TOL_DEG || hi.2 - lo.2 > ANGLE_TOL_DEG {
                out.push(Trapezoid {
                    d0: x0,
                    d1: x1,
                    lo0: lo.1,
                    lo1: lo.2,
                    hi0: hi.1.max(lo.1),
                    hi1: hi.2.max(lo.2),
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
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

    #[test]
    fn decompose_of_an_outline_gives_the_region_back() {
        let r = Region::new(vec![
            t(0.0, 10.0, 0.0, 5.0, 20.0, 20.0),
            t(10.0, 30.0, 5.0, 5.0, 20.0, 40.0),
            t(10.0, 30.0, -30.0, -30.0, -10.0, 0.0),
        ]);
        let back = Region::new(decompose(&r.outline()));
        assert!((back.area() - r.area()).abs() < 1e-9);
        let across = decompose(&transpose(&r.outline()));
        let again = Region::new(decompose(&transpose(&Region::new(across).outline())));
        assert!((again.area() - r.area()).abs() < 1e-9);
        for (d, p) in [(5.0, 10.0), (20.0, 25.0), (20.0, -20.0), (29.0, -1.0)] {
            assert!(again.contains(d, p), "({d}, {p})");
        }
        for (d, p) in [(5.0, 2.0), (20.0, 0.0), (20.0, 31.0), (31.0, 10.0)] {
            assert!(!again.contains(d, p), "({d}, {p})");
        }
    }

    /// A rectangle straddling the split of a cross-section into two intervals fits in the
    /// union but in neither branch: eroding branch by branch would lose it.
    #[test]
    fn erosion_keeps_rectangles_straddling_a_split() {
        // delta < 50: one interval [0, 100]; delta > 50: [0, 40] and [60, 100].
        let r = Region::new(vec![
            t(0.0, 50.0, 0.0, 0.0, 100.0, 100.0),
            t(50.0, 100.0, 0.0, 0.0, 40.0, 40.0),
            t(50.0, 100.0, 60.0, 60.0, 100.0, 100.0),
        ]);
        let e = Region::new(erode_any(&r, 5.0, 5.0));
        // Centre (47, 50): window delta [42, 52] crosses 50, phi [45, 55] is in the gap beyond 50.
        assert!(!e.contains(47.0, 50.0));
        assert!(e.contains(44.0, 50.0));
        assert!(e.contains(60.0, 20.0));
        assert!(e.contains(48.0, 20.0));
        // Straddling the split inside one branch: (50, 20) with window phi [15, 25] is fine.
        assert!(e.contains(50.0, 20.0));
        // Exact area: [5, 45] x [5, 95] plus the two branches [5, 95] x [5, 35] and
        // [5, 95] x [65, 95] beyond delta 45.
        let want = 40.0 * 90.0 + 2.0 * 50.0 * 30.0;
        assert!((e.area() - want).abs() < 1e-6, "{} vs {want}", e.area());
    }
}
