//! The boundary of a canonical trapezoid list: directed segments with the region on their
//! left, on the cylinder (the seam `phi = 0 = 360` is a boundary only where the region lies on
//! one side of it) or in the plane strip `phi in [0, 360]` (for drawing); and the planar
//! boundary chained into rings.
//!
//! In canonical form no two pieces of one vertical line touch, so every bottom and top is
//! boundary (except on the seam), and a vertical side is boundary where the cross-section
//! just left of it differs from the one just right of it.

use super::Trapezoid;
use crate::numeric::ANGLE_TOL_DEG;

/// A boundary segment, directed so that the region lies on its left.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(super) struct DirSeg {
    pub from: [f64; 2],
    pub to: [f64; 2],
}

/// The boundary of the canonical trapezoids `t`: on the cylinder when `cylinder`, else in the
/// strip `phi in [0, 360]`.
pub(super) fn boundary(t: &[Trapezoid], cylinder: bool) -> Vec<DirSeg> {
    let mut segs = Vec::with_capacity(3 * t.len());
    // Trapezoids by right side, to find the ones ending where another starts.
    let mut by_end: Vec<usize> = (0..t.len()).collect();
    by_end.sort_by(|&i, &j| t[i].d1.total_cmp(&t[j].d1));
    let ending_at = |d: f64, into: &mut Vec<(f64, f64)>| {
        let a = by_end.partition_point(|&i| t[i].d1 < d - ANGLE_TOL_DEG);
        let b = by_end.partition_point(|&i| t[i].d1 <= d + ANGLE_TOL_DEG);
        into.clear();
        into.extend(by_end[a..b].iter().map(|&i| (t[i].lo1, t[i].hi1)));
    };
    let starting_at = |d: f64, into: &mut Vec<(f64, f64)>| {
        let a = t.partition_point(|p| p.d0 < d - ANGLE_TOL_DEG);
        let b = t.partition_point(|p| p.d0 <= d + ANGLE_TOL_DEG);
        into.clear();
        into.extend(t[a..b].iter().map(|p| (p.lo0, p.hi0)));
    };
    let (mut seam_bottom, mut seam_top) = (Vec::new(), Vec::new());
    let (mut cover, mut sides) = (Vec::new(), Vec::new());
    for tr in t {
        if cylinder && tr.bottom_on_seam() {
            seam_bottom.push((tr.d0, tr.d1));
        } else {
            segs.push(DirSeg {
                from: [tr.d0, tr.lo0],
                to: [tr.d1, tr.lo1],
            });
        }
        if cylinder && tr.top_on_seam() {
            seam_top.push((tr.d0, tr.d1));
        } else {
            segs.push(DirSeg {
                from: [tr.d1, tr.hi1],
                to: [tr.d0, tr.hi0],
            });
        }
        // Left side: the part not covered by a trapezoid ending here (region to its right,
        // so directed down); right side likewise (directed up).
        ending_at(tr.d0, &mut cover);
        interval_difference_into((tr.lo0, tr.hi0), &mut cover, &mut sides);
        for &(a, b) in &sides {
            segs.push(DirSeg {
                from: [tr.d0, b],
                to: [tr.d0, a],
            });
        }
        starting_at(tr.d1, &mut cover);
        interval_difference_into((tr.lo1, tr.hi1), &mut cover, &mut sides);
        for &(a, b) in &sides {
            segs.push(DirSeg {
                from: [tr.d1, a],
                to: [tr.d1, b],
            });
        }
    }
    if cylinder {
        // The seam is boundary where the region lies on one side of it only.
        let (bot, top) = (union_of(seam_bottom), union_of(seam_top));
        for (a, b) in difference_of(&bot, &top) {
            segs.push(DirSeg {
                from: [a, 0.0],
                to: [b, 0.0],
            });
        }
        for (a, b) in difference_of(&top, &bot) {
            segs.push(DirSeg {
                from: [b, 360.0],
                to: [a, 360.0],
            });
        }
    }
    segs.retain(|s| (s.from[0] - s.to[0]).abs() + (s.from[1] - s.to[1]).abs() > ANGLE_TOL_DEG);
    segs
}

/// The planar boundary chained into rings (region on the left: outer rings counter-clockwise,
/// holes clockwise), points in the middle of straight runs dropped. Deterministic order: by
/// each ring's lowest-leftmost point.
pub(super) fn rings(t: &[Trapezoid]) -> Vec<Vec<[f64; 2]>> {
    let segs = boundary(t, false);
    let key = |p: [f64; 2]| ((p[0] / SNAP).round() as i64, (p[1] / SNAP).round() as i64);
    let mut from: std::collections::HashMap<(i64, i64), Vec<usize>> = Default::default();
    for (i, s) in segs.iter().enumerate() {
        from.entry(key(s.from)).or_default().push(i);
    }
    let near = |p: [f64; 2], used: &[bool]| -> Vec<usize> {
        let (kx, ky) = key(p);
        let mut v = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(list) = from.get(&(kx + dx, ky + dy)) {
                    for &i in list {
                        let q = segs[i].from;
                        if !used[i] && (q[0] - p[0]).abs() <= SNAP && (q[1] - p[1]).abs() <= SNAP {
                            v.push(i);
                        }
                    }
                }
            }
        }
        v
    };
    let mut used = vec![false; segs.len()];
    let mut out = Vec::new();
    for start in 0..segs.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let mut ring = vec![segs[start].from];
        let mut cur = start;
        loop {
            let here = segs[cur].to;
            let start_pt = segs[start].from;
            let closes =
                (here[0] - start_pt[0]).abs() <= SNAP && (here[1] - start_pt[1]).abs() <= SNAP;
            let nexts = near(here, &used);
            // At a vertex where two pieces touch, turn as far left as possible, so that each
            // ring bounds one piece.
            let din = sub(segs[cur].to, segs[cur].from);
            let next = nexts.into_iter().max_by(|&a, &b| {
                turn(din, sub(segs[a].to, segs[a].from))
                    .total_cmp(&turn(din, sub(segs[b].to, segs[b].from)))
            });
            match next {
                Some(nx) if !closes || turn_is_better_than_closing(&segs, cur, nx, start) => {
                    used[nx] = true;
                    ring.push(segs[nx].from);
                    cur = nx;
                }
                _ => break,
            }
        }
        let ring = simplify(ring);
        if ring.len() >= 3 {
            out.push(ring);
        }
    }
    out.sort_by(|a, b| {
        let lowest = |r: &Vec<[f64; 2]>| {
            r.iter()
                .copied()
                .min_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])))
                .unwrap_or([0.0, 0.0])
        };
        let (p, q) = (lowest(a), lowest(b));
        p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]))
    });
    out
}

/// Endpoints closer than this (degrees) are one point when chaining rings.
const SNAP: f64 = 1e-7;

/// When the ring can close at the start point but another segment also leaves from there,
/// close unless that segment turns further left than the ring's first segment would.
fn turn_is_better_than_closing(segs: &[DirSeg], cur: usize, nx: usize, start: usize) -> bool {
    let din = sub(segs[cur].to, segs[cur].from);
    turn(din, sub(segs[nx].to, segs[nx].from)) > turn(din, sub(segs[start].to, segs[start].from))
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// The signed turn angle from direction `a` to direction `b` (positive: left).
fn turn(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1])
}

/// Drop points in the middle of straight runs.
fn simplify(pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let n = pts.len();
    if n <= 3 {
        return pts;
    }
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
        let (u, v) = (sub(b, a), sub(c, b));
        let cross = u[0] * v[1] - u[1] * v[0];
        let scale = (u[0].abs() + u[1].abs()) * (v[0].abs() + v[1].abs());
        if cross.abs() > 1e-12 * scale.max(1e-300) || u[0] * v[0] + u[1] * v[1] < 0.0 {
            out.push(b);
        }
    }
    out
}

/// The signed area of a ring (positive when counter-clockwise).
pub(super) fn signed_area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    (0..n)
        .map(|i| r[i][0] * r[(i + 1) % n][1] - r[(i + 1) % n][0] * r[i][1])
        .sum::<f64>()
        / 2.0
}

/// `(a, b)` minus the union of `cover`, as intervals.
pub(super) fn interval_difference(iv: (f64, f64), cover: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let (mut cov, mut out) = (cover.to_vec(), Vec::new());
    interval_difference_into(iv, &mut cov, &mut out);
    out
}

/// [`interval_difference`] into `out` (cleared first); `cover` is sorted in place.
fn interval_difference_into(iv: (f64, f64), cover: &mut [(f64, f64)], out: &mut Vec<(f64, f64)>) {
    cover.sort_by(|x, y| x.0.total_cmp(&y.0));
    out.clear();
    let mut cur = iv.0;
    for &(a, b) in cover.iter() {
        if a > cur {
            out.push((cur, a.min(iv.1)));
        }
        cur = cur.max(b);
        if cur >= iv.1 {
            break;
        }
    }
    if cur < iv.1 {
        out.push((cur, iv.1));
    }
    out.retain(|(a, b)| b - a > ANGLE_TOL_DEG);
}

/// Sorted, merged union of intervals.
fn union_of(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (a, b) in v {
        match out.last_mut() {
            Some(l) if a <= l.1 + ANGLE_TOL_DEG => l.1 = l.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// `a` minus `b`, both sorted merged unions.
fn difference_of(a: &[(f64, f64)], b: &[(f64, f64)]) -> Vec<(f64, f64)> {
    a.iter()
        .flat_map(|&iv| interval_difference(iv, b))
        .collect()
}
