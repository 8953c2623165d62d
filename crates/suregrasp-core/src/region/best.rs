//! The exact best move of a region: the centre of the largest axis-aligned square (max-norm
//! ball) inside it, and a canonical choice among equally good centres.
//!
//! **The optimum, by erosion.** Let `E_s` be the region eroded by the square of half-side `s`
//! ([`Region::erode`], exact). A point's margin is `s` plus its margin in `E_s`
//! (`E_{s+t} = (E_s)_t`), so the largest margin `m*` is the largest `s` with `E_s` non-empty.
//! It is bracketed and narrowed without any local search: the largest square inside a single
//! trapezoid of `E_s` (a three-variable linear program, solved by enumerating its vertices)
//! gives a feasible margin `s + own(E_s)`, and the extent of `E_s`'s pieces an upper bound;
//! between them the interval is bisected on emptiness of `E_s` until it is narrower than
//! [`BEST_TOL_DEG`]. (The first lower bound is usually the optimum: a region's widest trapezoid
//! holds the optimum unless the square must straddle a cut; so each new lower bound is tested
//! first by one erosion just above it.)
//!
//! **The canonical centre.** The optimal centres form a set (a point, or a plateau: a segment
//! or a larger piece when the region has parallel sides). The set is taken as
//! `E_{m* - PLATEAU_TOL_DEG}`, a thin region around it; the chosen move is the middle of its
//! first connected piece (the one starting at the lowest delta): delta the middle of the
//! piece's delta extent, phi the middle of its longest arc there, or `phi_hint` where that arc
//! is the whole circle. This depends only on the region as a set, so on the part only up to
//! rounding: the move is reproducible under rigid motions and scaling of the input.

use super::{margin_to, Region, Trapezoid};
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use serde::Serialize;

/// The margin of the best move is found to within this (degrees).
pub const BEST_TOL_DEG: f64 = 1e-9;
/// Centres whose margin is within this (degrees) of the best form the plateau whose middle is
/// chosen.
pub const PLATEAU_TOL_DEG: f64 = 1e-7;

/// The best move of a region.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct BestMove {
    /// Motion direction, degrees.
    pub delta: f64,
    /// Plane orientation, degrees in `[0, 360)`.
    pub phi: f64,
    /// Its margin (exact for this move), degrees.
    pub margin: f64,
}

pub(super) fn best_move(r: &Region, phi_hint: f64) -> Option<BestMove> {
    if r.is_empty() {
        return None;
    }
    let (mut lo, mut hi) = (own(r), upper(r));
    let mut rounds = 0;
    // The lower bound is usually the optimum already (the largest square in one trapezoid), so
    // each new lower bound is first tested just above itself: one empty erosion there closes
    // the bracket, where bisecting from a loose upper bound would take some 30 erosions.
    // (Alternating with bisection: a lower bound creeping up by halves would otherwise be
    // probed round after round.)
    let (mut tested, mut probed_last) = (f64::NAN, false);
    while hi - lo > BEST_TOL_DEG && rounds < 200 {
        rounds += 1;
        let mid = if lo != tested && !probed_last {
            tested = lo;
            probed_last = true;
            lo + 0.5 * BEST_TOL_DEG
        } else {
            probed_last = false;
            0.5 * (lo + hi)
        };
        let e = r.erode(mid, mid);
        if e.is_empty() {
            hi = mid;
        } else {
            lo = lo.max(mid + own(&e));
            hi = hi.min(mid + upper(&e));
        }
    }
    let plateau = r.erode(lo - PLATEAU_TOL_DEG, lo - PLATEAU_TOL_DEG);
    let piece = if plateau.is_empty() {
        r.clone()
    } else {
        plateau.components().into_iter().next()?
    };
    let [delta, phi] = middle(&piece, phi_hint);
    let segs = r.outline();
    Some(BestMove {
        delta,
        phi,
        margin: margin_to(&segs, delta, phi),
    })
}

/// The best margin of a square inside one trapezoid of `r`, or inside a pair of trapezoids
/// continuing each other across the seam (0 for an empty region).
fn own(r: &Region) -> f64 {
    r.traps
        .iter()
        .copied()
        .chain(across_seam(&r.traps))
        .filter_map(|t| largest_square(&t))
        .map(|(_, m)| m)
        .fold(0.0, f64::max)
}

/// For each trapezoid whose top is `phi = 360` and each whose bottom is `phi = 0` over a
/// common delta range, the one trapezoid they make across the seam (unwrapped: bottom below
/// 0): a piece crossing the seam is stored cut there, and a square crossing it fits in
/// neither half.
fn across_seam(traps: &[Trapezoid]) -> Vec<Trapezoid> {
    let tops: Vec<&Trapezoid> = traps
        .iter()
        .filter(|t| t.top_on_seam() && !t.bottom_on_seam())
        .collect();
    let mut out = Vec::new();
    for b in traps
        .iter()
        .filter(|t| t.bottom_on_seam() && !t.top_on_seam())
    {
        for a in &tops {
            let (d0, d1) = (a.d0.max(b.d0), a.d1.min(b.d1));
            if d1 - d0 > ANGLE_TOL_DEG {
                out.push(Trapezoid {
                    d0,
                    d1,
                    lo0: a.lo(d0) - 360.0,
                    lo1: a.lo(d1) - 360.0,
                    hi0: b.hi(d0),
                    hi1: b.hi(d1),
                });
            }
        }
    }
    out
}

/// An upper bound of the best margin in `r`: no square is wider than the delta extent of the
/// piece holding it, nor taller than its phi extent unless that wraps the circle. A piece that
/// is one trapezoid (not a whole circle), or two continuing each other across the seam over
/// the same deltas, bounds exactly: a square in `r` lies in one piece (the pieces are disjoint
/// and a square is connected), and the largest square in a trapezoid is its linear program's
/// optimum. This closes the bracket as soon as the erosion has shrunk every piece to one
/// trapezoid, instead of bisecting the extent bound down to the tolerance.
fn upper(r: &Region) -> f64 {
    r.components()
        .iter()
        .map(|c| {
            if let Some(t) = as_one_trapezoid(&c.traps) {
                return largest_square(&t).map_or(0.0, |(_, m)| m);
            }
            let (d0, d1) = c.delta_range().unwrap_or((0.0, 0.0));
            let lo = c
                .traps
                .iter()
                .map(|t| t.lo0.min(t.lo1))
                .fold(f64::MAX, f64::min);
            let hi = c
                .traps
                .iter()
                .map(|t| t.hi0.max(t.hi1))
                .fold(f64::MIN, f64::max);
            let wraps = c
                .traps
                .iter()
                .any(|t| t.bottom_on_seam() || t.top_on_seam());
            let phi_bound = if wraps { f64::INFINITY } else { hi - lo };
            0.5 * (d1 - d0).min(phi_bound)
        })
        .fold(0.0, f64::max)
}

/// The piece `c` (connected) as one trapezoid of the cylinder, unwrapped, when it is one: a
/// single trapezoid that is not a whole circle, or two across the seam over the same deltas.
fn as_one_trapezoid(c: &[Trapezoid]) -> Option<Trapezoid> {
    match c {
        [t] if !(t.bottom_on_seam() && t.top_on_seam()) => Some(*t),
        [a, b] => {
            let same = (a.d0 - b.d0).abs() <= ANGLE_TOL_DEG && (a.d1 - b.d1).abs() <= ANGLE_TOL_DEG;
            let glued = across_seam(c);
            (same && glued.len() == 1).then(|| glued[0])
        }
        _ => None,
    }
}

/// The middle of a (thin) piece: delta the middle of its extent, phi the middle of its
/// longest arc there (or `phi_hint` where it is the whole circle).
fn middle(piece: &Region, phi_hint: f64) -> [f64; 2] {
    let (d0, d1) = piece.delta_range().unwrap_or((0.0, 0.0));
    let mut d = 0.5 * (d0 + d1);
    let mut arcs = cross_section(&piece.traps, d);
    if arcs.is_empty() {
        // A piece whose middle delta misses it (bent): the nearest delta it covers.
        let t = piece
            .traps
            .iter()
            .min_by(|a, b| dist(a, d).total_cmp(&dist(b, d)))
            .expect("a non-empty piece");
        d = d.clamp(t.d0, t.d1);
        arcs = cross_section(&piece.traps, d);
    }
    let Some(&(a, b)) = arcs.iter().max_by(|p, q| {
        (p.1 - p.0)
            .total_cmp(&(q.1 - q.0))
            .then(q.0.total_cmp(&p.0))
    }) else {
        return [d, norm360(phi_hint)];
    };
    if b - a >= 360.0 - ANGLE_TOL_DEG {
        return [d, norm360(phi_hint)];
    }
    [d, norm360(0.5 * (a + b))]
}

fn dist(t: &Trapezoid, d: f64) -> f64 {
    (t.d0 - d).max(d - t.d1).max(0.0)
}

/// The arcs of the cross-section of `traps` at `d` (unwrapped so that an arc across the seam
/// is one arc), sorted.
fn cross_section(traps: &[Trapezoid], d: f64) -> Vec<(f64, f64)> {
    let mut iv: Vec<(f64, f64)> = traps
        .iter()
        .filter(|t| t.d0 <= d && d <= t.d1)
        .map(|t| (t.lo(d), t.hi(d)))
        .collect();
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for (a, b) in iv {
        match merged.last_mut() {
            Some(l) if a <= l.1 + ANGLE_TOL_DEG => l.1 = l.1.max(b),
            _ => merged.push((a, b)),
        }
    }
    if merged.len() >= 2 {
        let (first, last) = (merged[0], merged[merged.len() - 1]);
        if first.0 <= ANGLE_TOL_DEG && last.1 >= 360.0 - ANGLE_TOL_DEG {
            merged.pop();
            merged[0] = (last.0, first.1 + 360.0);
        }
    }
    merged
}

/// The largest axis-aligned square inside one trapezoid: maximise `r` subject to the square
/// `[x - r, x + r] x [y - r, y + r]` lying inside (6 linear constraints in `(x, y, r)`).
pub(super) fn largest_square(t: &Trapezoid) -> Option<([f64; 2], f64)> {
    if t.d1 - t.d0 <= ANGLE_TOL_DEG {
        return None;
    }
    let sl = (t.lo1 - t.lo0) / (t.d1 - t.d0);
    let sh = (t.hi1 - t.hi0) / (t.d1 - t.d0);
    // Each constraint a.(x, y, r) <= b.
    let lo_c = t.lo0 - sl * t.d0; // lo(u) = sl u + lo_c
    let hi_c = t.hi0 - sh * t.d0;
    let cons: [([f64; 3], f64); 6] = [
        ([-1.0, 0.0, 1.0], -t.d0),     // x - r >= d0
        ([1.0, 0.0, 1.0], t.d1),       // x + r <= d1
        ([sl, -1.0, 1.0 - sl], -lo_c), // lo(x - r) <= y - r
        ([sl, -1.0, 1.0 + sl], -lo_c), // lo(x + r) <= y - r
        ([-sh, 1.0, 1.0 + sh], hi_c),  // y + r <= hi(x - r)
        ([-sh, 1.0, 1.0 - sh], hi_c),  // y + r <= hi(x + r)
    ];
    let mut best: Option<([f64; 2], f64)> = None;
    for i in 0..6 {
        for j in i + 1..6 {
            for k in j + 1..6 {
                let Some(v) = solve3([cons[i], cons[j], cons[k]]) else {
                    continue;
                };
                let feasible = cons
                    .iter()
                    .all(|(a, b)| a[0] * v[0] + a[1] * v[1] + a[2] * v[2] <= b + 1e-9);
                if feasible && v[2] >= 0.0 && best.is_none_or(|b| v[2] > b.1) {
                    best = Some(([v[0], v[1]], v[2]));
                }
            }
        }
    }
    best
}

/// Solve the 3x3 system `a . v = b` (Cramer's rule), `None` when singular.
fn solve3(rows: [([f64; 3], f64); 3]) -> Option<[f64; 3]> {
    let m = |r: usize, c: usize| rows[r].0[c];
    let det3 = |c0: [f64; 3], c1: [f64; 3], c2: [f64; 3]| {
        c0[0] * (c1[1] * c2[2] - c1[2] * c2[1]) - c1[0] * (c0[1] * c2[2] - c0[2] * c2[1])
            + c2[0] * (c0[1] * c1[2] - c0[2] * c1[1])
    };
    let col = |c: usize| [m(0, c), m(1, c), m(2, c)];
    let bcol = [rows[0].1, rows[1].1, rows[2].1];
    let d = det3(col(0), col(1), col(2));
    if d.abs() < 1e-12 {
        return None;
    }
    Some([
        det3(bcol, col(1), col(2)) / d,
        det3(col(0), bcol, col(2)) / d,
        det3(col(0), col(1), bcol) / d,
    ])
}
