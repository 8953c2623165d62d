//! Exact regions of the (delta, phi) plane, as lists of vertical-sided trapezoids.
//!
//! Every boundary in the paper's diagrams is a line of slope 0 or 1 or a vertical line
//! (Section III; Figures 23, 44-46), so a region is exactly a union of trapezoids whose left and
//! right sides are vertical and whose bottom and top are straight segments. We store a region as
//! such a list, cut only where its own boundary bends (a region of the push-stability diagram
//! has O(its boundary size) trapezoids, so a whole diagram has O(n)).
//!
//! Why this representation: intersecting two diagrams (the squeeze-grasp diagram) is a merge of
//! sorted delta breakpoints followed by per-strip interval intersection; eroding by an
//! uncertainty rectangle is shrinking intervals, in phi on these strips and in delta on the
//! region re-cut into horizontal strips (`region/erosion.rs`). All are exact up to
//! floating-point rounding of the lines' intersection points; nothing is sampled or rasterised.
//!
//! phi values inside a region are *unwrapped*: a region around `phi = 0` may have `phi < 0` or
//! `phi > 360`, so that its outline has no artificial cut at the seam. [`Region::polygons`]
//! wraps it into `[0, 360]` for output.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::region::{Region, Trapezoid};
//! let r = Region::new(vec![Trapezoid { d0: 0.0, d1: 10.0, lo0: 0.0, lo1: 10.0, hi0: 20.0, hi1: 20.0 }]);
//! assert_eq!(r.area(), 150.0);
//! assert!(r.contains(5.0, 10.0));
//! assert!(!r.contains(5.0, 2.0));
//! assert!((r.margin(2.0, 10.0) - 2.0).abs() < 1e-12); // 2 degrees from the left side
//! ```

use crate::numeric::ANGLE_TOL_DEG;
use serde::Serialize;

mod erosion;

/// A trapezoid `{d0 <= delta <= d1, lo(delta) <= phi <= hi(delta)}` with `lo`, `hi` linear.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Trapezoid {
    /// Left side (delta, degrees).
    pub d0: f64,
    /// Right side.
    pub d1: f64,
    /// Bottom at `d0`.
    pub lo0: f64,
    /// Bottom at `d1`.
    pub lo1: f64,
    /// Top at `d0`.
    pub hi0: f64,
    /// Top at `d1`.
    pub hi1: f64,
}

impl Trapezoid {
    /// Area in square degrees.
    pub fn area(&self) -> f64 {
        0.5 * (self.d1 - self.d0) * ((self.hi0 - self.lo0) + (self.hi1 - self.lo1))
    }
    fn at(a: f64, b: f64, d0: f64, d1: f64, d: f64) -> f64 {
        if d1 == d0 {
            a
        } else {
            a + (b - a) * (d - d0) / (d1 - d0)
        }
    }
    /// Bottom at `delta`.
    pub fn lo(&self, d: f64) -> f64 {
        Self::at(self.lo0, self.lo1, self.d0, self.d1, d)
    }
    /// Top at `delta`.
    pub fn hi(&self, d: f64) -> f64 {
        Self::at(self.hi0, self.hi1, self.d0, self.d1, d)
    }
    /// The part of this trapezoid with `a <= phi <= b`, as trapezoids.
    pub fn clip_phi(&self, a: f64, b: f64) -> Vec<Trapezoid> {
        // Cut at every delta where lo or hi crosses a or b; between cuts each clipped side is
        // linear.
        let mut cuts = vec![self.d0, self.d1];
        for (v0, v1) in [(self.lo0, self.lo1), (self.hi0, self.hi1)] {
            for c in [a, b] {
                if (v0 - c) * (v1 - c) < 0.0 {
                    cuts.push(self.d0 + (c - v0) / (v1 - v0) * (self.d1 - self.d0));
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        let mut out = Vec::new();
        for w in cuts.windows(2) {
            let (x0, x1) = (w[0], w[1]);
            if x1 - x0 <= ANGLE_TOL_DEG {
                continue;
            }
            let lo0 = self.lo(x0).max(a);
            let lo1 = self.lo(x1).max(a);
            let hi0 = self.hi(x0).min(b);
            let hi1 = self.hi(x1).min(b);
            let nonempty = hi0 - lo0 > ANGLE_TOL_DEG || hi1 - lo1 > ANGLE_TOL_DEG;
            if nonempty && hi0 >= lo0 - ANGLE_TOL_DEG && hi1 >= lo1 - ANGLE_TOL_DEG {
                out.push(Trapezoid {
                    d0: x0,
                    d1: x1,
                    lo0,
                    lo1,
                    hi0: hi0.max(lo0),
                    hi1: hi1.max(lo1),
                });
            }
        }
        out
    }
    fn shifted(&self, s: f64) -> Trapezoid {
        Trapezoid {
            lo0: self.lo0 + s,
            lo1: self.lo1 + s,
            hi0: self.hi0 + s,
            hi1: self.hi1 + s,
            ..*self
        }
    }
}

/// A segment of a region's outline, `(delta, phi)` end points.
pub type Segment = ([f64; 2], [f64; 2]);

/// A region: trapezoids sorted by delta, with disjoint interiors.
///
/// A *periodic* region covers whole vertical lines (all of phi): only its vertical sides are
/// boundaries (the part rolls for every phi at those deltas).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Region {
    traps: Vec<Trapezoid>,
    periodic: bool,
}

impl Region {
    /// A region from trapezoids (sorted here by their left side).
    pub fn new(mut traps: Vec<Trapezoid>) -> Region {
        traps.sort_by(|a, b| a.d0.total_cmp(&b.d0));
        Region {
            traps,
            periodic: false,
        }
    }
    /// A region made of whole vertical strips `[d0, d1] x [0, 360)`.
    pub fn periodic_strips(strips: &[(f64, f64)]) -> Region {
        let traps = strips
            .iter()
            .map(|&(d0, d1)| Trapezoid {
                d0,
                d1,
                lo0: 0.0,
                lo1: 0.0,
                hi0: 360.0,
                hi1: 360.0,
            })
            .collect();
        Region {
            traps,
            periodic: true,
        }
    }
    /// The trapezoids, sorted by delta.
    pub fn trapezoids(&self) -> &[Trapezoid] {
        &self.traps
    }
    /// `true` for a region of whole vertical strips.
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }
    /// `true` when the region is empty.
    pub fn is_empty(&self) -> bool {
        self.traps.is_empty()
    }
    /// Area in square degrees.
    pub fn area(&self) -> f64 {
        self.traps.iter().map(Trapezoid::area).sum()
    }

    fn trap_at(&self, delta: f64, phi: f64) -> Option<&Trapezoid> {
        // Trapezoids are sorted by d0 only: their d1 are not monotone (a long trapezoid may
        // precede short ones), so every trapezoid starting at or before delta is a candidate.
        // (A binary search on d1 here once skipped the long one: see the regression test
        // `trap_at_finds_a_long_trapezoid_behind_short_ones`.)
        let end = self.traps.partition_point(|t| t.d0 <= delta);
        self.traps[..end]
            .iter()
            .filter(|t| t.d1 >= delta)
            .find(|t| {
                let candidates = [phi, phi - 360.0, phi + 360.0, phi - 720.0, phi + 720.0];
                candidates
                    .iter()
                    .any(|&p| t.lo(delta) <= p && p <= t.hi(delta))
            })
    }

    /// `true` when `(delta, phi)` lies in the region, at least [`ANGLE_TOL_DEG`] from its
    /// outline (phi taken mod 360).
    pub fn contains(&self, delta: f64, phi: f64) -> bool {
        self.trap_at(delta, phi).is_some() && self.margin(delta, phi) > ANGLE_TOL_DEG
    }

    /// The outline: every segment that separates the region from its outside (unwrapped phi).
    pub fn outline(&self) -> Vec<Segment> {
        let mut segs = Vec::new();
        let t = &self.traps;
        // Trapezoids by right side, to find the ones ending where another starts.
        let mut by_end: Vec<usize> = (0..t.len()).collect();
        by_end.sort_by(|&i, &j| t[i].d1.total_cmp(&t[j].d1));
        let ending_at = |d: f64| {
            let a = by_end.partition_point(|&i| t[i].d1 < d - ANGLE_TOL_DEG);
            let b = by_end.partition_point(|&i| t[i].d1 <= d + ANGLE_TOL_DEG);
            by_end[a..b]
                .iter()
                .map(|&i| (t[i].lo1, t[i].hi1))
                .collect::<Vec<_>>()
        };
        let starting_at = |d: f64| {
            let a = t.partition_point(|p| p.d0 < d - ANGLE_TOL_DEG);
            let b = t.partition_point(|p| p.d0 <= d + ANGLE_TOL_DEG);
            t[a..b].iter().map(|p| (p.lo0, p.hi0)).collect::<Vec<_>>()
        };
        for tr in t {
            if !self.periodic {
                segs.push(([tr.d0, tr.lo0], [tr.d1, tr.lo1]));
                segs.push(([tr.d0, tr.hi0], [tr.d1, tr.hi1]));
            }
            // Left side: the part not covered by a trapezoid ending here; right likewise.
            for (a, b) in interval_difference((tr.lo0, tr.hi0), &ending_at(tr.d0)) {
                segs.push(([tr.d0, a], [tr.d0, b]));
            }
            for (a, b) in interval_difference((tr.lo1, tr.hi1), &starting_at(tr.d1)) {
                segs.push(([tr.d1, a], [tr.d1, b]));
            }
        }
        segs.retain(|(a, b)| (a[0] - b[0]).abs() + (a[1] - b[1]).abs() > ANGLE_TOL_DEG);
        segs
    }

    /// Max-norm distance (degrees) from `(delta, phi)` to the region's outline: the half-side
    /// of the largest axis-aligned square centred there that stays inside, when the point is
    /// inside. `phi` is compared in every branch (mod 360).
    pub fn margin(&self, delta: f64, phi: f64) -> f64 {
        margin_to(&self.outline(), delta, phi)
    }

    /// The region wrapped into `phi` in `[0, 360]`, as simple polygons (counter-clockwise,
    /// `[delta, phi]` points, not closed).
    pub fn polygons(&self) -> Vec<Vec<[f64; 2]>> {
        let mut out = Vec::new();
        for m in [-720.0, -360.0, 0.0, 360.0, 720.0] {
            let mut pieces: Vec<Trapezoid> = self
                .traps
                .iter()
                .flat_map(|t| t.clip_phi(m, m + 360.0))
                .map(|t| t.shifted(-m))
                .collect();
            pieces.sort_by(|a, b| a.d0.total_cmp(&b.d0));
            let mut run: Vec<Trapezoid> = Vec::new();
            for p in pieces {
                if let Some(last) = run.last() {
                    let touching = (last.d1 - p.d0).abs() <= ANGLE_TOL_DEG
                        && last.lo1.max(p.lo0) < last.hi1.min(p.hi0);
                    if !touching {
                        out.push(outline_of_run(&run));
                        run.clear();
                    }
                }
                run.push(p);
            }
            if !run.is_empty() {
                out.push(outline_of_run(&run));
            }
        }
        out
    }
}

/// Region algebra used to combine diagrams (Section IV "How Can We Include Pushing
/// Information?"): all exact, by merging delta breakpoints and working strip by strip.
impl Region {
    /// The region shifted by `s` degrees in phi.
    pub fn shifted(&self, s: f64) -> Region {
        Region {
            traps: self.traps.iter().map(|t| t.shifted(s)).collect(),
            periodic: self.periodic,
        }
    }

    /// The part with `a <= phi <= b` (unwrapped).
    pub fn clip_phi(&self, a: f64, b: f64) -> Region {
        Region::new(self.traps.iter().flat_map(|t| t.clip_phi(a, b)).collect())
    }

    /// Plane #2's view of the same moves in plane #1's coordinates (Figure 45): phi shifted by
    /// 180 and delta reflected about 90.
    pub fn plane2_to_plane1(&self) -> Region {
        Region::new(
            self.traps
                .iter()
                .map(|t| Trapezoid {
                    d0: 180.0 - t.d1,
                    d1: 180.0 - t.d0,
                    lo0: t.lo1 + 180.0,
                    lo1: t.lo0 + 180.0,
                    hi0: t.hi1 + 180.0,
                    hi1: t.hi0 + 180.0,
                })
                .collect(),
        )
    }

    /// The smallest and largest phi of the region (unwrapped), or `None` if empty.
    pub fn phi_range(&self) -> Option<(f64, f64)> {
        let lo = self
            .traps
            .iter()
            .map(|t| t.lo0.min(t.lo1))
            .reduce(f64::min)?;
        let hi = self
            .traps
            .iter()
            .map(|t| t.hi0.max(t.hi1))
            .reduce(f64::max)?;
        Some((lo, hi))
    }

    /// Intersection with `other`; both must use the same phi branch.
    pub fn intersect(&self, other: &Region) -> Region {
        let mut out = Vec::new();
        for (x0, x1, a, b) in strips(&self.traps, &other.traps) {
            for ta in &a {
                for tb in &b {
                    intersect_slices(ta, tb, x0, x1, &mut out);
                }
            }
        }
        Region::new(coalesce(out))
    }

    /// Union of regions with disjoint interiors (e.g. neighbouring regions merged because
    /// they share a label, Figure 58): pieces that touch along a common line are joined.
    pub fn union_disjoint(parts: &[&Region]) -> Region {
        let all: Vec<Trapezoid> = parts.iter().flat_map(|r| r.traps.iter().copied()).collect();
        let mut out = Vec::new();
        for (_, _, mut slices, _) in strips(&all, &[]) {
            slices.sort_by(|p, q| (p.lo0 + p.lo1).total_cmp(&(q.lo0 + q.lo1)));
            let mut cur: Option<Trapezoid> = None;
            for s in slices {
                cur = match cur {
                    Some(c)
                        if (s.lo0 - c.hi0).abs() <= ANGLE_TOL_DEG
                            && (s.lo1 - c.hi1).abs() <= ANGLE_TOL_DEG =>
                    {
                        Some(Trapezoid {
                            hi0: s.hi0,
                            hi1: s.hi1,
                            ..c
                        })
                    }
                    Some(c) => {
                        out.push(c);
                        Some(s)
                    }
                    None => Some(s),
                };
            }
            out.extend(cur);
        }
        Region::new(coalesce(out))
    }
}

impl Region {
    /// The move with the largest margin, and that margin: the centre of the largest
    /// axis-aligned square (max-norm ball) inside the region.
    ///
    /// Each trapezoid's own largest square is found exactly (a 3-variable linear program,
    /// solved by enumerating its vertices); the best of those centres is then moved by a
    /// deterministic pattern search on the exact region margin, which lets the square grow
    /// across trapezoid cuts. The returned margin is exact for the returned point; the point is
    /// a local optimum, which is the global one unless the region has several separate wide
    /// parts of nearly equal size.
    pub fn best_move(&self) -> Option<([f64; 2], f64)> {
        let mut best: Option<([f64; 2], f64)> = None;
        // The outline once for all margin evaluations (each is then O(outline)); candidates
        // ranked by their own trapezoid's square, a lower bound of their margin, so only a few
        // margins are computed before the search (keeps the cost near-linear in the region).
        let segs = self.outline();
        let mut own: Vec<([f64; 2], f64)> = self.traps.iter().filter_map(largest_square).collect();
        own.sort_by(|a, b| b.1.total_cmp(&a.1));
        let mut cands: Vec<([f64; 2], f64)> = own
            .into_iter()
            .take(8)
            .map(|(c, _)| (c, margin_to(&segs, c[0], c[1])))
            .collect();
        cands.sort_by(|a, b| b.1.total_cmp(&a.1));
        for (c, m) in cands.into_iter().take(4) {
            let (c, m) = self.improve(&segs, c, m);
            let c = self.toward_natural(&segs, c, m);
            if best.is_none_or(|b| m > b.1) {
                best = Some((c, m));
            }
        }
        best
    }

    /// Among centres with the same margin, prefer the one nearest the "natural" push
    /// `delta = 90` (Figure 8): slide toward it while the margin does not drop.
    fn toward_natural(&self, segs: &[Segment], c: [f64; 2], m: f64) -> [f64; 2] {
        let ok = |d: f64| self.trap_at(d, c[1]).is_some() && margin_to(segs, d, c[1]) >= m - 1e-9;
        if ok(90.0) {
            return [90.0, c[1]];
        }
        // Bisect for the point nearest 90 on the way there that keeps the margin.
        let (mut good, mut bad) = (c[0], 90.0);
        for _ in 0..50 {
            let mid = 0.5 * (good + bad);
            if ok(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        [good, c[1]]
    }

    fn improve(&self, segs: &[Segment], mut c: [f64; 2], mut m: f64) -> ([f64; 2], f64) {
        let mut step = (m * 0.5).max(1e-3);
        let dirs = [
            [1.0, 0.0],
            [-1.0, 0.0],
            [0.0, 1.0],
            [0.0, -1.0],
            [1.0, 1.0],
            [-1.0, -1.0],
            [1.0, -1.0],
            [-1.0, 1.0],
        ];
        for _ in 0..200 {
            let mut moved = false;
            // This round's probes stay within 9 steps (max-norm) of c (eight moves at most, then
            // a probe), so a probe's margin is at most m + 9 step and only segments within
            // m + 18 step of c can give it: the rest are skipped, exactly (a segment is at
            // least as far as its bounding box).
            let reach = m + 18.0 * step;
            let near: Vec<Segment> = segs
                .iter()
                .copied()
                .filter(|&(a, b)| {
                    let dx = (a[0].min(b[0]) - c[0]).max(c[0] - a[0].max(b[0]));
                    dx <= reach
                        && [-720.0, -360.0, 0.0, 360.0, 720.0].iter().any(|k| {
                            let y = c[1] + k;
                            (a[1].min(b[1]) - y).max(y - a[1].max(b[1])) <= reach
                        })
                })
                .collect();
            for d in dirs {
                let p = [c[0] + step * d[0], c[1] + step * d[1]];
                if self.trap_at(p[0], p[1]).is_none() {
                    continue;
                }
                let mp = margin_to(&near, p[0], p[1]);
                if mp > m + 1e-12 {
                    c = p;
                    m = mp;
                    moved = true;
                }
            }
            if !moved {
                step *= 0.5;
                if step < 1e-7 {
                    break;
                }
            }
        }
        (c, m)
    }
}

/// Max-norm distance from `(delta, phi)` to the outline `segs`, every phi branch compared.
fn margin_to(segs: &[Segment], delta: f64, phi: f64) -> f64 {
    let mut best = f64::INFINITY;
    for (a, b) in segs {
        for m in [-720.0, -360.0, 0.0, 360.0, 720.0] {
            best = best.min(linf_to_segment([delta, phi + m], *a, *b));
        }
    }
    best
}

/// The largest axis-aligned square inside one trapezoid: maximise `r` subject to the square
/// `[x - r, x + r] x [y - r, y + r]` lying inside (6 linear constraints in `(x, y, r)`).
fn largest_square(t: &Trapezoid) -> Option<([f64; 2], f64)> {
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

impl Region {
    /// The moves whose whole uncertainty rectangle `[delta - ud, delta + ud] x [phi - up, phi +
    /// up]` lies inside the region (Section VI's shrinking, done exactly): a Minkowski erosion.
    ///
    /// The rectangle is the sum of a vertical and a horizontal segment, so the erosion is
    /// done in phi (every cross-section of constant delta, a union of intervals, shrinks
    /// interval by interval) and then in delta (the region re-cut into horizontal-sided
    /// trapezoids from its outline, each delta interval shrunk, and cut back): see
    /// `region/erosion.rs`. Regions whose cross-sections split and merge (squeeze-grasp
    /// regions) are eroded as a whole, so rectangles straddling a split count. Cost:
    /// O(T log T + T k) for T trapezoids and at most k boundary crossings of a line.
    pub fn erode(&self, ud: f64, up: f64) -> Region {
        if self.periodic {
            // Whole vertical strips: only delta shrinks.
            let strips: Vec<(f64, f64)> = self
                .traps
                .iter()
                .map(|t| (t.d0 + ud, t.d1 - ud))
                .filter(|(a, b)| b - a > ANGLE_TOL_DEG)
                .collect();
            return Region::periodic_strips(&strips);
        }
        Region::new(erosion::erode_any(self, ud, up))
    }
}

type Strip = (f64, f64, Vec<Trapezoid>, Vec<Trapezoid>);

/// Cut two trapezoid sets at all their delta breakpoints; for each elementary strip, the
/// slices of each set that cover it.
fn strips(a: &[Trapezoid], b: &[Trapezoid]) -> Vec<Strip> {
    let mut xs: Vec<f64> = a
        .iter()
        .chain(b.iter())
        .flat_map(|t| [t.d0, t.d1])
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|p, q| (*p - *q).abs() <= ANGLE_TOL_DEG);
    let mut sa = Active::new(a);
    let mut sb = Active::new(b);
    let mut out = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        if x1 - x0 <= ANGLE_TOL_DEG {
            continue;
        }
        let (pa, pb) = (sa.slices(x0, x1), sb.slices(x0, x1));
        if !pa.is_empty() || !pb.is_empty() {
            out.push((x0, x1, pa, pb));
        }
    }
    out
}

/// A sweep over delta keeping the trapezoids that span the current strip (cost per strip: the
/// number of active trapezoids).
struct Active<'a> {
    set: &'a [Trapezoid],
    by_start: Vec<usize>,
    next: usize,
    active: Vec<usize>,
}

impl<'a> Active<'a> {
    fn new(set: &'a [Trapezoid]) -> Self {
        let mut by_start: Vec<usize> = (0..set.len()).collect();
        by_start.sort_by(|&i, &j| set[i].d0.total_cmp(&set[j].d0));
        Active {
            set,
            by_start,
            next: 0,
            active: Vec::new(),
        }
    }
    fn slices(&mut self, x0: f64, x1: f64) -> Vec<Trapezoid> {
        while self.next < self.by_start.len()
            && self.set[self.by_start[self.next]].d0 <= x0 + ANGLE_TOL_DEG
        {
            self.active.push(self.by_start[self.next]);
            self.next += 1;
        }
        let set = self.set;
        self.active.retain(|&i| set[i].d1 >= x1 - ANGLE_TOL_DEG);
        self.active
            .iter()
            .map(|&i| {
                let t = &set[i];
                Trapezoid {
                    d0: x0,
                    d1: x1,
                    lo0: t.lo(x0),
                    lo1: t.lo(x1),
                    hi0: t.hi(x0),
                    hi1: t.hi(x1),
                }
            })
            .collect()
    }
}

/// Intersection of two trapezoids over the same strip `[x0, x1]`, cut where their sides cross.
fn intersect_slices(a: &Trapezoid, b: &Trapezoid, x0: f64, x1: f64, out: &mut Vec<Trapezoid>) {
    let mut cuts = vec![x0, x1];
    let lines = [
        (a.lo0, a.lo1),
        (b.lo0, b.lo1),
        (a.hi0, a.hi1),
        (b.hi0, b.hi1),
    ];
    for i in 0..4 {
        for j in i + 1..4 {
            let (p, q) = (lines[i], lines[j]);
            let (f0, f1) = (p.0 - q.0, p.1 - q.1);
            if f0 * f1 < 0.0 {
                cuts.push(x0 + f0 / (f0 - f1) * (x1 - x0));
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    let at = |l: (f64, f64), x: f64| l.0 + (l.1 - l.0) * (x - x0) / (x1 - x0);
    for w in cuts.windows(2) {
        let (u0, u1) = (w[0], w[1]);
        if u1 - u0 <= ANGLE_TOL_DEG {
            continue;
        }
        let lo0 = at(lines[0], u0).max(at(lines[1], u0));
        let lo1 = at(lines[0], u1).max(at(lines[1], u1));
        let hi0 = at(lines[2], u0).min(at(lines[3], u0));
        let hi1 = at(lines[2], u1).min(at(lines[3], u1));
        if hi0 >= lo0 - ANGLE_TOL_DEG
            && hi1 >= lo1 - ANGLE_TOL_DEG
            && (hi0 - lo0 > ANGLE_TOL_DEG || hi1 - lo1 > ANGLE_TOL_DEG)
        {
            out.push(Trapezoid {
                d0: u0,
                d1: u1,
                lo0,
                lo1,
                hi0: hi0.max(lo0),
                hi1: hi1.max(lo1),
            });
        }
    }
}

/// Join consecutive trapezoids that continue each other along straight sides.
fn coalesce(mut v: Vec<Trapezoid>) -> Vec<Trapezoid> {
    v.sort_by(|p, q| p.d0.total_cmp(&q.d0).then(p.lo0.total_cmp(&q.lo0)));
    let mut out: Vec<Trapezoid> = Vec::with_capacity(v.len());
    let mut open: Vec<usize> = Vec::new(); // indices in out ending at the current delta
    for t in v {
        let cont = open.iter().copied().find(|&i| {
            let c = &out[i];
            (c.d1 - t.d0).abs() <= ANGLE_TOL_DEG
                && (c.lo1 - t.lo0).abs() <= ANGLE_TOL_DEG
                && (c.hi1 - t.hi0).abs() <= ANGLE_TOL_DEG
                && collinear(c.d0, c.lo0, c.d1, c.lo1, t.d1, t.lo1)
                && collinear(c.d0, c.hi0, c.d1, c.hi1, t.d1, t.hi1)
        });
        match cont {
            Some(i) => {
                out[i].d1 = t.d1;
                out[i].lo1 = t.lo1;
                out[i].hi1 = t.hi1;
            }
            None => {
                out.push(t);
                open.push(out.len() - 1);
            }
        }
        open.retain(|&i| out[i].d1 >= t.d0 - ANGLE_TOL_DEG);
    }
    out
}

fn collinear(x0: f64, y0: f64, x1: f64, y1: f64, x2: f64, y2: f64) -> bool {
    ((x1 - x0) * (y2 - y1) - (y1 - y0) * (x2 - x1)).abs() <= ANGLE_TOL_DEG * (x2 - x0).max(1.0)
}

/// The counter-clockwise outline of delta-contiguous, overlapping trapezoids.
fn outline_of_run(run: &[Trapezoid]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = Vec::new();
    let mut push = |p: [f64; 2]| {
        if pts.last().is_none_or(|q: &[f64; 2]| {
            (q[0] - p[0]).abs() > ANGLE_TOL_DEG || (q[1] - p[1]).abs() > ANGLE_TOL_DEG
        }) {
            pts.push(p);
        }
    };
    for t in run {
        push([t.d0, t.lo0]);
        push([t.d1, t.lo1]);
    }
    for t in run.iter().rev() {
        push([t.d1, t.hi1]);
        push([t.d0, t.hi0]);
    }
    if pts.len() > 1 {
        let (f, l) = (pts[0], pts[pts.len() - 1]);
        if (f[0] - l[0]).abs() <= ANGLE_TOL_DEG && (f[1] - l[1]).abs() <= ANGLE_TOL_DEG {
            pts.pop();
        }
    }
    // Drop points in the middle of straight runs (trapezoid cuts that do not bend the outline).
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    let n = pts.len();
    for i in 0..n {
        let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
        let cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
        if n <= 3 || cross.abs() > ANGLE_TOL_DEG * ANGLE_TOL_DEG {
            out.push(b);
        }
    }
    out
}

/// `(a, b)` minus the union of `cover`, as intervals.
fn interval_difference(iv: (f64, f64), cover: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut cov: Vec<(f64, f64)> = cover.to_vec();
    cov.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out = Vec::new();
    let mut cur = iv.0;
    for (a, b) in cov {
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
    out
}

/// Max-norm distance from point `p` to segment `a b`, exactly: the distance along the segment
/// is convex and piecewise linear, so its minimum is at an end or at a kink (one coordinate
/// difference zero, or the two equal in size).
pub fn linf_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (a[0] - p[0], a[1] - p[1]);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let f = |t: f64| (ex + t * dx).abs().max((ey + t * dy).abs());
    let mut best = f(0.0).min(f(1.0));
    let mut try_t = |num: f64, den: f64| {
        if den != 0.0 {
            let t = num / den;
            if (0.0..=1.0).contains(&t) {
                best = best.min(f(t));
            }
        }
    };
    try_t(-ex, dx);
    try_t(-ey, dy);
    try_t(-(ex - ey), dx - dy);
    try_t(-(ex + ey), dx + dy);
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression (found by the monotonicity proptest of `tests/uncertainty.rs` on a squeeze-grasp
    /// region): trapezoids sorted by d0 have non-monotone d1, and a binary search on d1 skipped
    /// the long trapezoid holding the move, so `contains` said no.
    #[test]
    fn trap_at_finds_a_long_trapezoid_behind_short_ones() {
        let t = |d0: f64, d1: f64, lo: f64, hi: f64| Trapezoid {
            d0,
            d1,
            lo0: lo,
            lo1: lo,
            hi0: hi,
            hi1: hi,
        };
        let r = Region::new(vec![
            t(0.0, 100.0, 0.0, 50.0),
            t(100.0, 110.0, -50.0, -10.0),
            t(100.0, 180.0, -10.0, 50.0),
            t(110.0, 120.0, -50.0, -20.0),
            t(120.0, 180.0, -45.0, -20.0),
        ]);
        for delta in [101.0, 115.0, 128.0, 170.0] {
            assert!(r.contains(delta, 20.0), "delta {delta}");
            assert!(
                r.contains(delta, 20.0 + 360.0),
                "delta {delta}, other branch"
            );
        }
        assert!(r.contains(130.0, -30.0));
        assert!(!r.contains(130.0, -15.0));
        assert!(!r.contains(130.0, 60.0));
    }

    #[test]
    fn best_move_of_a_rectangle_is_its_centre() {
        let r = Region::new(vec![Trapezoid {
            d0: 0.0,
            d1: 40.0,
            lo0: 10.0,
            lo1: 10.0,
            hi0: 30.0,
            hi1: 30.0,
        }]);
        let (c, m) = r.best_move().unwrap();
        assert!((m - 10.0).abs() < 1e-9);
        assert!((c[1] - 20.0).abs() < 1e-9 && c[0] >= 10.0 - 1e-9 && c[0] <= 30.0 + 1e-9);
    }

    #[test]
    fn best_move_grows_across_trapezoid_cuts() {
        // One 20x20 square cut into two 10-wide trapezoids: each alone fits a 10-square.
        let mk = |d0: f64, d1: f64| Trapezoid {
            d0,
            d1,
            lo0: 0.0,
            lo1: 0.0,
            hi0: 20.0,
            hi1: 20.0,
        };
        let r = Region::new(vec![mk(0.0, 10.0), mk(10.0, 20.0)]);
        let (_, m) = r.best_move().unwrap();
        assert!((m - 10.0).abs() < 1e-6, "{m}");
    }

    #[test]
    fn erosion_of_a_parallelogram_is_exact() {
        // Between phi = delta and phi = delta + 40 over delta in [0, 100].
        let r = Region::new(vec![Trapezoid {
            d0: 0.0,
            d1: 100.0,
            lo0: 0.0,
            lo1: 100.0,
            hi0: 40.0,
            hi1: 140.0,
        }]);
        let e = r.erode(5.0, 3.0);
        // Window max of the bottom is at delta + 5, window min of the top at delta - 5:
        // delta + 5 + 3 <= phi <= delta - 5 + 40 - 3, over [5, 95]: height 24.
        assert!((e.area() - 90.0 * 24.0).abs() < 1e-6, "{}", e.area());
        assert!(e.contains(50.0, 70.0));
        assert!(!e.contains(50.0, 57.5));
        assert!(!e.contains(4.0, 20.0));
        // Every point of the erosion has margin at least the rectangle (max-norm >= 3 when
        // ud >= up).
        for (d, p) in [(10.0, 25.0), (50.0, 60.0), (90.0, 100.0)] {
            if e.contains(d, p) {
                assert!(r.margin(d, p) >= 3.0 - 1e-9);
            }
        }
    }

    #[test]
    fn erosion_by_zero_is_identity_and_monotone() {
        let r = Region::new(vec![
            Trapezoid {
                d0: 0.0,
                d1: 50.0,
                lo0: 0.0,
                lo1: 0.0,
                hi0: 30.0,
                hi1: 80.0,
            },
            Trapezoid {
                d0: 50.0,
                d1: 180.0,
                lo0: 0.0,
                lo1: 20.0,
                hi0: 80.0,
                hi1: 80.0,
            },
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
            Trapezoid {
                d0: 0.0,
                d1: 1.0,
                lo0: 0.0,
                lo1: 0.0,
                hi0: 1.0,
                hi1: 1.0,
            },
            Trapezoid {
                d0: 1.0,
                d1: 2.0,
                lo0: 0.0,
                lo1: 0.0,
                hi0: 3.0,
                hi1: 3.0,
            },
        ]);
        let verticals: Vec<_> = r
            .outline()
            .into_iter()
            .filter(|(a, b)| a[0] == b[0])
            .collect();
        // left side, the jump from 1 to 3 at delta 1, right side
        assert_eq!(verticals.len(), 3);
        assert!(verticals.contains(&([1.0, 1.0], [1.0, 3.0])));
        assert_eq!(r.polygons().len(), 1);
        assert_eq!(r.polygons()[0].len(), 6);
    }

    #[test]
    fn polygons_wrap_across_the_seam() {
        let r = Region::new(vec![Trapezoid {
            d0: 0.0,
            d1: 10.0,
            lo0: -10.0,
            lo1: -10.0,
            hi0: 10.0,
            hi1: 10.0,
        }]);
        let polys = r.polygons();
        assert_eq!(polys.len(), 2);
        let area: f64 = polys.iter().map(|p| shoelace(p)).sum();
        assert!((area - r.area()).abs() < 1e-9);
        assert!(r.contains(5.0, 355.0));
        assert!((r.margin(5.0, 355.0) - 5.0).abs() < 1e-12);
    }

    fn shoelace(p: &[[f64; 2]]) -> f64 {
        let n = p.len();
        (0..n)
            .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
            .sum::<f64>()
            / 2.0
    }
}
