//! Exact regions of the `(delta, phi)` cylinder, as canonical lists of vertical-sided
//! trapezoids.
//!
//! Every boundary in the paper's diagrams is a line of slope 0 or 1 or a vertical line
//! (Section III; Figures 23, 44-46), and so is every boundary of their intersections, unions and
//! erosions by an axis-aligned rectangle (Section VI): a region is exactly a union of
//! trapezoids whose left and right sides are vertical and whose bottom and top are straight.
//!
//! **The cylinder.** `phi` is an orientation: `phi = 0` and `phi = 360` are the same line. A
//! [`Region`] is a subset of `[0, 180] x (R mod 360)` and is stored with every phi in
//! `[0, 360]`; a piece that crosses `phi = 0` is stored as a piece touching 0 and a piece
//! touching 360, and the seam between them is *not* a boundary: [`Region::outline`],
//! [`Region::margin`], [`Region::erode`] and [`Region::best_move`] see only the region's real
//! boundary (a region covering the whole circle at some deltas has only its vertical sides
//! there). Only the output polygons ([`Region::polygons`]) are cut at the seam, because they
//! are drawn in `phi in [0, 360]`.
//!
//! **Canonical form** (every constructor establishes it, so equal sets compare equal up to
//! rounding): trapezoids have positive width and height; within any vertical line the pieces
//! are separated (pieces that touch or overlap are merged into one); a trapezoid is cut only
//! where its own top or bottom bends or where its cross-section meets or leaves another piece's
//! (so no internal seams); no zero-width or zero-height slivers (anything thinner than
//! [`ANGLE_TOL_DEG`] everywhere is dropped). Order: by left side, then bottom.
//!
//! Why this representation: the set operations are a merge of sorted delta breakpoints
//! followed by per-strip interval arithmetic (`region/boolean.rs`); eroding by an uncertainty
//! rectangle is shrinking intervals, in phi on these strips and in delta on the region re-cut
//! into horizontal strips (`region/erosion.rs`); the best move is found exactly by erosion
//! (`region/best.rs`). All are exact up to floating-point rounding of the lines' intersection
//! points; nothing is sampled or rasterised.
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
//! // A band across the seam: stored as two pieces, one region, no boundary at phi = 0.
//! let band = Region::band(20.0, 160.0, 350.0, 370.0);
//! assert_eq!(band.trapezoids().len(), 2);
//! assert!((band.margin(90.0, 0.0) - 10.0).abs() < 1e-9);
//! assert_eq!(band.components().len(), 1);
//! ```

use crate::numeric::ANGLE_TOL_DEG;
use serde::Serialize;

mod best;
mod boolean;
mod erosion;
mod outline;

pub use best::BestMove;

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
    /// The part of this trapezoid with `a <= phi <= b` (no wrapping), as trapezoids.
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
    /// `true` when the bottom is the line `phi = 0` (a candidate for the seam).
    fn bottom_on_seam(&self) -> bool {
        self.lo0 <= ANGLE_TOL_DEG && self.lo1 <= ANGLE_TOL_DEG
    }
    /// `true` when the top is the line `phi = 360`.
    fn top_on_seam(&self) -> bool {
        self.hi0 >= 360.0 - ANGLE_TOL_DEG && self.hi1 >= 360.0 - ANGLE_TOL_DEG
    }
}

/// A segment of a region's outline, `(delta, phi)` end points.
pub type Segment = ([f64; 2], [f64; 2]);

/// A region of the `(delta, phi)` cylinder in canonical form (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Region {
    traps: Vec<Trapezoid>,
}

impl Region {
    /// The region covered by `traps`: any trapezoids, overlapping or not, with phi in any
    /// branch (wrapped onto the cylinder here), brought to canonical form.
    pub fn new(traps: Vec<Trapezoid>) -> Region {
        Region {
            traps: boolean::normalize(&wrap(traps)),
        }
    }

    /// The empty region.
    pub fn empty() -> Region {
        Region { traps: Vec::new() }
    }

    /// The band `[d0, d1] x [lo, hi]` (phi unwrapped: `hi - lo` up to 360, wrapped here).
    pub fn band(d0: f64, d1: f64, lo: f64, hi: f64) -> Region {
        Region::new(vec![Trapezoid {
            d0,
            d1,
            lo0: lo,
            lo1: lo,
            hi0: hi,
            hi1: hi,
        }])
    }

    /// Whole vertical strips `[d0, d1] x [0, 360)`: every orientation at these deltas.
    pub fn full_strips(strips: &[(f64, f64)]) -> Region {
        Region::new(
            strips
                .iter()
                .map(|&(d0, d1)| Trapezoid {
                    d0,
                    d1,
                    lo0: 0.0,
                    lo1: 0.0,
                    hi0: 360.0,
                    hi1: 360.0,
                })
                .collect(),
        )
    }

    /// The trapezoids, canonical, phi in `[0, 360]`.
    pub fn trapezoids(&self) -> &[Trapezoid] {
        &self.traps
    }
    /// `true` when the region is empty.
    pub fn is_empty(&self) -> bool {
        self.traps.is_empty()
    }
    /// Area in square degrees.
    pub fn area(&self) -> f64 {
        self.traps.iter().map(Trapezoid::area).sum()
    }

    /// The smallest and largest delta of the region, or `None` if empty.
    pub fn delta_range(&self) -> Option<(f64, f64)> {
        let lo = self.traps.first()?.d0;
        let hi = self.traps.iter().map(|t| t.d1).fold(f64::MIN, f64::max);
        Some((lo, hi))
    }

    fn trap_at(&self, delta: f64, phi: f64) -> Option<&Trapezoid> {
        // Trapezoids are sorted by d0 only: their d1 are not monotone (a long trapezoid may
        // precede short ones), so every trapezoid starting at or before delta is a candidate.
        // (A binary search on d1 here once skipped the long one: see the regression test
        // `trap_at_finds_a_long_trapezoid_behind_short_ones`.)
        let phi = crate::numeric::norm360(phi);
        let end = self.traps.partition_point(|t| t.d0 <= delta);
        self.traps[..end]
            .iter()
            .filter(|t| t.d1 >= delta)
            .find(|t| {
                [phi, phi + 360.0, phi - 360.0]
                    .iter()
                    .any(|&p| t.lo(delta) <= p && p <= t.hi(delta))
            })
    }

    /// `true` when `(delta, phi)` lies in the region, at least [`ANGLE_TOL_DEG`] from its
    /// outline (phi taken mod 360).
    pub fn contains(&self, delta: f64, phi: f64) -> bool {
        self.trap_at(delta, phi).is_some() && self.margin(delta, phi) > ANGLE_TOL_DEG
    }

    /// The outline on the cylinder: every segment that separates the region from its outside
    /// (phi in `[0, 360]`; the seam is not part of it where the region continues across).
    pub fn outline(&self) -> Vec<Segment> {
        outline::boundary(&self.traps, true)
            .into_iter()
            .map(|s| (s.from, s.to))
            .collect()
    }

    /// Max-norm distance (degrees) from `(delta, phi)` to the region's outline: the half-side
    /// of the largest axis-aligned square centred there that stays inside, when the point is
    /// inside. `phi` is compared around the cylinder (mod 360).
    pub fn margin(&self, delta: f64, phi: f64) -> f64 {
        margin_to(&self.outline(), delta, phi)
    }

    /// Max-norm distance (degrees) from `(delta, phi)` to the closed region, on the cylinder
    /// (phi mod 360): 0 inside or on the outline, else the distance to the outline. Exact up
    /// to rounding: the distance to each outline segment is found at its kinks
    /// ([`linf_to_segment`]).
    pub fn distance(&self, delta: f64, phi: f64) -> f64 {
        if self.is_empty() {
            return f64::INFINITY;
        }
        if self.trap_at(delta, phi).is_some() {
            return 0.0;
        }
        margin_to(&self.outline(), delta, phi)
    }

    /// The region as simple polygons in `phi in [0, 360]` (cut at the seam), one per
    /// connected piece of that strip: counter-clockwise outer rings, `[delta, phi]` points,
    /// not closed. Holes, if any, are [`Region::holes`].
    pub fn polygons(&self) -> Vec<Vec<[f64; 2]>> {
        outline::rings(&self.traps)
            .into_iter()
            .filter(|r| outline::signed_area(r) > 0.0)
            .collect()
    }

    /// The holes of [`Region::polygons`], as clockwise rings (empty for most regions).
    pub fn holes(&self) -> Vec<Vec<[f64; 2]>> {
        outline::rings(&self.traps)
            .into_iter()
            .filter(|r| outline::signed_area(r) < 0.0)
            .collect()
    }

    /// Every ring of the planar outline: outer rings counter-clockwise, holes clockwise (for
    /// drawing with the even-odd rule).
    pub fn rings(&self) -> Vec<Vec<[f64; 2]>> {
        outline::rings(&self.traps)
    }

    /// The connected pieces of the region on the cylinder (pieces touching across the seam
    /// are one), in the order of their leftmost trapezoid.
    pub fn components(&self) -> Vec<Region> {
        let t = &self.traps;
        let n = t.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        let tol = ANGLE_TOL_DEG;
        let overlap = |a0: f64, a1: f64, b0: f64, b1: f64| a0.max(b0) < a1.min(b1) - tol;
        for i in 0..n {
            for j in i + 1..n {
                // Sorted by d0: once j starts after i ends, no later j touches i.
                if t[j].d0 > t[i].d1 + tol {
                    break;
                }
                let (a, b) = (&t[i], &t[j]);
                let side = |l: &Trapezoid, r: &Trapezoid| {
                    (l.d1 - r.d0).abs() <= tol && overlap(l.lo1, l.hi1, r.lo0, r.hi0)
                };
                let seam = overlap(a.d0, a.d1, b.d0, b.d1)
                    && ((a.top_on_seam() && b.bottom_on_seam())
                        || (a.bottom_on_seam() && b.top_on_seam()));
                if side(a, b) || side(b, a) || seam {
                    let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
        let mut groups: std::collections::BTreeMap<usize, Vec<Trapezoid>> = Default::default();
        for (i, tr) in t.iter().enumerate() {
            let r = find(&mut parent, i);
            groups.entry(r).or_default().push(*tr);
        }
        groups.into_values().map(|traps| Region { traps }).collect()
    }
}

/// Region algebra used to combine diagrams (Section IV "How Can We Include Pushing
/// Information?"): all exact, by merging delta breakpoints and working strip by strip.
impl Region {
    /// The region turned by `s` degrees in phi (around the cylinder).
    pub fn shifted(&self, s: f64) -> Region {
        Region::new(self.traps.iter().map(|t| t.shifted(s)).collect())
    }

    /// The part with phi on the arc from `a` up to `b` (`a <= b <= a + 360`, any branch).
    pub fn clip_phi(&self, a: f64, b: f64) -> Region {
        if b - a >= 360.0 - ANGLE_TOL_DEG {
            return self.clone();
        }
        self.intersect(&Region::band(0.0, 180.0, a, b))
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

    /// Intersection with `other`.
    pub fn intersect(&self, other: &Region) -> Region {
        Region {
            traps: boolean::combine(&self.traps, &other.traps, boolean::Op::Intersect),
        }
    }

    /// The moves of `self` that are not in `other`.
    pub fn difference(&self, other: &Region) -> Region {
        Region {
            traps: boolean::combine(&self.traps, &other.traps, boolean::Op::Difference),
        }
    }

    /// Union of any regions (pieces that touch along a common line are joined).
    pub fn union(parts: &[&Region]) -> Region {
        let all: Vec<Trapezoid> = parts.iter().flat_map(|r| r.traps.iter().copied()).collect();
        Region {
            traps: boolean::normalize(&all),
        }
    }

    /// The moves whose whole uncertainty rectangle `[delta - ud, delta + ud] x [phi - up, phi +
    /// up]` lies inside the region (Section VI's shrinking, done exactly): a Minkowski erosion
    /// on the cylinder.
    ///
    /// The rectangle is the sum of a vertical and a horizontal segment, so the erosion is
    /// done in phi (every cross-section of constant delta, a union of arcs, shrinks arc by arc)
    /// and then in delta (the region re-cut into horizontal-sided trapezoids from its outline,
    /// each delta interval shrunk, and cut back): see `region/erosion.rs`. Regions whose
    /// cross-sections split and merge are eroded as a whole, so rectangles straddling a split
    /// count; arcs crossing the seam are one arc. Cost: O(T log T + T k) for T trapezoids and
    /// at most k boundary crossings of a line.
    pub fn erode(&self, ud: f64, up: f64) -> Region {
        if ud <= 0.0 && up <= 0.0 {
            return self.clone();
        }
        Region {
            traps: erosion::erode(&self.traps, ud.max(0.0), up.max(0.0)),
        }
    }

    /// The move with the largest margin, exactly ([`BestMove`]; `region/best.rs`): the centre of
    /// the largest axis-aligned square (max-norm ball) inside the region, and among equally
    /// good centres (a plateau) the middle of the set of optimal centres, so the choice does
    /// not depend on rounding. Where that set wraps the whole circle of phi, `phi_hint` (a
    /// plane orientation, e.g. the final grasp's) decides phi. `None` for an empty region.
    pub fn best_move(&self, phi_hint: f64) -> Option<BestMove> {
        best::best_move(self, phi_hint)
    }
}

/// Max-norm distance from `(delta, phi)` to the outline `segs` (phi in `[0, 360]`), the
/// point's phi compared in the branches around it.
pub(crate) fn margin_to(segs: &[Segment], delta: f64, phi: f64) -> f64 {
    let phi = crate::numeric::norm360(phi);
    let mut best = f64::INFINITY;
    for (a, b) in segs {
        for m in [-360.0, 0.0, 360.0] {
            best = best.min(linf_to_segment([delta, phi + m], *a, *b));
        }
    }
    best
}

/// Each trapezoid cut into the windows `[360 k, 360 (k + 1)]` of phi and moved to `[0, 360]`.
fn wrap(traps: Vec<Trapezoid>) -> Vec<Trapezoid> {
    let mut out = Vec::with_capacity(traps.len());
    for t in traps {
        let lo = t.lo0.min(t.lo1);
        let hi = t.hi0.max(t.hi1);
        if !(lo.is_finite() && hi.is_finite()) || t.d1 - t.d0 <= ANGLE_TOL_DEG {
            continue;
        }
        if lo >= -ANGLE_TOL_DEG && hi <= 360.0 + ANGLE_TOL_DEG {
            out.push(clamp360(t));
            continue;
        }
        let (k0, k1) = ((lo / 360.0).floor() as i64, (hi / 360.0).floor() as i64);
        for k in k0..=k1 {
            let base = 360.0 * k as f64;
            for c in t.clip_phi(base, base + 360.0) {
                out.push(clamp360(c.shifted(-base)));
            }
        }
    }
    out
}

fn clamp360(t: Trapezoid) -> Trapezoid {
    let c = |v: f64| v.clamp(0.0, 360.0);
    Trapezoid {
        lo0: c(t.lo0),
        lo1: c(t.lo1),
        hi0: c(t.hi0),
        hi1: c(t.hi1),
        ..t
    }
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
mod tests;
