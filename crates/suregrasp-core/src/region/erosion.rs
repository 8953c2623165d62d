//! Exact erosion of any region of the cylinder by the uncertainty rectangle
//! `[-ud, ud] x [-up, up]` (Section VI's shrinking, done on the boundary lines).
//!
//! The rectangle is the Minkowski sum of a vertical segment and a horizontal one, so eroding
//! by it is eroding by one and then by the other. Eroding by the vertical segment shrinks every
//! vertical cross-section (a union of arcs of the phi circle) arc by arc: on each elementary
//! strip the pieces are the arcs, except that a piece touching `phi = 360` and one touching
//! `phi = 0` are one arc across the seam, and a whole circle stays whole. Eroding by the
//! horizontal segment is the same operation with the axes swapped: the region is re-cut into
//! horizontal-sided trapezoids from its outline on the cylinder (a sweep over phi; no
//! horizontal line crosses the seam, so it needs no special case), each delta interval
//! shrinks, and the result is cut back from its outline in the strip `phi in [0, 360]`.
//! Nothing here assumes one interval per delta, so regions whose cross-sections split and
//! merge (squeeze-grasp regions) are eroded exactly, including rectangles that straddle a
//! split.

use super::boolean::{normalize, Active};
use super::outline::boundary;
use super::{wrap, Segment, Trapezoid};
use crate::numeric::ANGLE_TOL_DEG;

/// The canonical trapezoids of `t` (canonical) eroded by `[-ud, ud] x [-up, up]`.
pub(super) fn erode(t: &[Trapezoid], ud: f64, up: f64) -> Vec<Trapezoid> {
    let mut e = if up > 0.0 {
        erode_phi(t, up)
    } else {
        t.to_vec()
    };
    if ud > 0.0 && !e.is_empty() {
        e = erode_delta(&e, ud);
    }
    e
}

fn erode_phi(t: &[Trapezoid], up: f64) -> Vec<Trapezoid> {
    let mut xs: Vec<f64> = t.iter().flat_map(|p| [p.d0, p.d1]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|p, q| (*p - *q).abs() <= ANGLE_TOL_DEG);
    let mut active = Active::new(t);
    let mut out = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        if x1 - x0 <= ANGLE_TOL_DEG {
            continue;
        }
        let mut s = active.slices(x0, x1);
        if s.is_empty() {
            continue;
        }
        s.sort_by(|a, b| (a.lo0 + a.lo1).total_cmp(&(b.lo0 + b.lo1)));
        if s.len() == 1 && s[0].bottom_on_seam() && s[0].top_on_seam() {
            // The whole circle at these deltas: any phi window fits.
            out.push(s[0]);
            continue;
        }
        let (first, last) = (0, s.len() - 1);
        if first != last && s[first].bottom_on_seam() && s[last].top_on_seam() {
            // One arc across the seam: from the top piece's bottom up to the bottom piece's top
            // a turn later.
            let (b, top) = (s[first], s[last]);
            s[last] = Trapezoid {
                hi0: b.hi0 + 360.0,
                hi1: b.hi1 + 360.0,
                ..top
            };
            s.remove(first);
        }
        out.extend(s.iter().filter_map(|p| shrink(p, up)));
    }
    normalize(&wrap(out))
}

fn erode_delta(t: &[Trapezoid], ud: f64) -> Vec<Trapezoid> {
    let across = decompose(&transpose(&undirected(boundary(t, true))));
    let shrunk: Vec<Trapezoid> = across.iter().filter_map(|p| shrink(p, ud)).collect();
    if shrunk.is_empty() {
        return Vec::new();
    }
    // Back: the outline of the shrunk horizontal strips in the plane strip (its sides at
    // phi = 0 and 360 are needed to cut the result back into vertical strips).
    let back = boundary(&normalize(&shrunk), false);
    normalize(&wrap(decompose(&transpose(&undirected(back)))))
}

fn undirected(v: Vec<super::outline::DirSeg>) -> Vec<Segment> {
    v.into_iter().map(|s| (s.from, s.to)).collect()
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
pub(super) fn decompose(segs: &[Segment]) -> Vec<Trapezoid> {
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
    use super::super::Region;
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
            t(0.0, 10.0, 100.0, 105.0, 120.0, 120.0),
            t(10.0, 30.0, 105.0, 105.0, 120.0, 140.0),
            t(10.0, 30.0, 70.0, 70.0, 90.0, 100.0),
        ]);
        let back = Region::new(decompose(&r.outline()));
        assert!((back.area() - r.area()).abs() < 1e-9);
        for (d, p) in [(5.0, 110.0), (20.0, 125.0), (20.0, 80.0), (29.0, 99.0)] {
            assert!(back.contains(d, p), "({d}, {p})");
        }
    }

    /// A rectangle straddling the split of a cross-section into two intervals fits in the
    /// union but in neither branch: eroding branch by branch would lose it.
    #[test]
    fn erosion_keeps_rectangles_straddling_a_split() {
        // delta < 50: one interval [100, 200]; delta > 50: [100, 140] and [160, 200].
        let r = Region::new(vec![
            t(0.0, 50.0, 100.0, 100.0, 200.0, 200.0),
            t(50.0, 100.0, 100.0, 100.0, 140.0, 140.0),
            t(50.0, 100.0, 160.0, 160.0, 200.0, 200.0),
        ]);
        let e = r.erode(5.0, 5.0);
        assert!(!e.contains(47.0, 150.0));
        assert!(e.contains(44.0, 150.0));
        assert!(e.contains(60.0, 120.0));
        assert!(e.contains(48.0, 120.0));
        assert!(e.contains(50.0, 120.0));
        let want = 40.0 * 90.0 + 2.0 * 50.0 * 30.0;
        assert!((e.area() - want).abs() < 1e-6, "{} vs {want}", e.area());
    }

    /// An arc across the seam erodes as one arc; a whole circle does not erode in phi.
    #[test]
    fn erosion_across_the_seam_and_of_a_whole_circle() {
        let band = Region::band(0.0, 100.0, 340.0, 380.0);
        let e = band.erode(0.0, 10.0);
        assert!((e.area() - 100.0 * 20.0).abs() < 1e-6, "{}", e.area());
        assert!(e.contains(50.0, 355.0) && e.contains(50.0, 5.0));
        assert!(!e.contains(50.0, 345.0) && !e.contains(50.0, 15.0));
        let full = Region::full_strips(&[(10.0, 60.0)]);
        let f = full.erode(5.0, 100.0);
        assert!((f.area() - 40.0 * 360.0).abs() < 1e-6, "{}", f.area());
        assert!(f.contains(30.0, 0.0) && f.contains(30.0, 180.0));
    }
}
