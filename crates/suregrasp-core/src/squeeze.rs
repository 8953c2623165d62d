//! Squeezing with two parallel planes: wedging, seek lines, avoidance regions and squeeze
//! basins (Section IV, Figures 34-43).
//!
//! **Wedging.** For a contact pair at plane orientation `phi`, project the two contacts on the
//! planes' direction: plane #1's feature covers `[a0, a1]` (a point for a vertex), plane #2's
//! `[b0, b1]`, and `w` is the distance between the planes. The pair wedges iff some line joining
//! a point of one contact to a point of the other lies inside both friction cones, i.e. within
//! `alpha` of the common normal: iff `a0 - b1 < w tan(alpha)` and `b0 - a1 < w tan(alpha)`.
//! Written as angles, `lambda = 90 + atan((a0 - b1) / w)` and `rho = 90 + atan((b0 - a1) / w)`
//! must both be below `90 + alpha`. For an (E-V) pair these are exactly the paper's interior
//! angles at the two ends of the edge (Figure 34); for (E-E) the same friction-cone mechanics
//! give the same test with the vertex replaced by the opposite edge's extent (Figure 36): the
//! part cannot turn either way without one contact leaving its cone, because every turn must
//! lift an edge end that a joining line inside the cones holds down. For a (V-V) pair the test
//! is `|phi - phi_s| < alpha`, `phi_s` being the orientation normal to the pair's line (Figure
//! 39), which gives the avoidance region `A = (phi_min, phi_max) ∩ (phi_s - alpha, phi_s +
//! alpha)` (Figure 40).
//!
//! **Flow.** Outside wedging, squeezing only closes the planes, so the part turns the way that
//! narrows it: a (V-V) pair's width `w(phi) = |V_i V_j| cos(phi - phi_s)` falls away from
//! `phi_s`, so the part turns down below `phi_s - alpha` and up above `phi_s + alpha`. The
//! flow needs no COF (Figure 43). A wedging (E-V)/(E-E) pair is a **seek line**; the interval
//! that flows into it is its **basin**. Basins end at avoidance regions or at divergence points
//! (with `alpha = 0` avoidance regions shrink to the width maxima, which still separate
//! basins, and the seek lines are the width minima).
//!
//! Tie rule (ordinary inputs hit it: the triangle of the examples has
//! `atan(1/2) + atan(1/4) = atan(6/7)`): an avoidance region is open, so a seek line exactly on
//! its end is still a seek line, and its basin ends there.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, squeeze::seek_avoidance, feature::Feature};
//! let (rect, _) = Part::new("rect", &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None, 0.0).unwrap();
//! let sa = seek_avoidance(&rect);
//! // Frictionless 2:1 rectangle: every edge flat against the opposite edge is a width
//! // minimum, so a seek line; squeezing near e1's orientation ends on e1.
//! assert_eq!(sa.seeks.len(), 4);
//! let b = sa.basin_of(10.0).unwrap();
//! assert_eq!(sa.seeks[sa.basins[b].seek].pair.plane1, Feature::Edge(0));
//! ```

use crate::contact_pairs::{contact_pairs, ContactPair};
use crate::feature::Feature;
use crate::numeric::{cw_angle, norm180, norm360, rotate_cw, FrictionAngles, ANGLE_TOL_DEG};
use crate::part::Part;
use serde::Serialize;

/// A wedging (E-V), (V-E) or (E-E) pair: a stable grasp (Figure 37).
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Seek {
    /// The pair.
    pub pair: ContactPair,
    /// Plane #1 orientation of the grasp (an edge-flat line), degrees.
    pub phi: f64,
    /// Wedging angle at one end (degrees); wedges iff below `90 + alpha`.
    pub lambda: f64,
    /// Wedging angle at the other end.
    pub rho: f64,
}

/// A (V-V) avoidance region: squeezing here wedges with no edge flat (Figure 41).
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Avoidance {
    /// The (V-V) pair.
    pub pair: ContactPair,
    /// Lower end (open), degrees.
    pub lo: f64,
    /// Upper end (open).
    pub hi: f64,
    /// Orientation normal to the pair's line.
    pub phi_s: f64,
    /// The part of `(lo, hi)` where the pair wedges for *every* friction angle of the
    /// interval (the lowest one's extent, `phi_s +- alpha_lo`), open; `None` if nowhere. Equal
    /// to `(lo, hi)` at a single friction value. Between the two the part may wedge or turn
    /// on: no outcome is guaranteed there (Section VI).
    pub sure: Option<(f64, f64)>,
}

/// The open phi interval that squeezing carries to one seek line.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Basin {
    /// Index into [`SeekAvoidance::seeks`].
    pub seek: usize,
    /// Lower end (unwrapped: `lo < seeks[seek].phi`).
    pub lo: f64,
    /// Upper end (unwrapped: `hi > seeks[seek].phi`).
    pub hi: f64,
}

impl Basin {
    /// `true` when `phi` (any branch) is in the open interval, or is the seek line itself.
    pub fn contains(&self, phi: f64, seek_phi: f64) -> bool {
        // The branch of phi in [lo, lo + 360).
        let p = self.lo + norm360(phi - self.lo);
        (p > self.lo + ANGLE_TOL_DEG && p < self.hi - ANGLE_TOL_DEG)
            || norm180(p - seek_phi).abs() <= ANGLE_TOL_DEG
    }
    /// The interval shifted by a multiple of 360 into the branch where `phi` lies in
    /// `[lo, lo + 360)`: when `phi` is in the basin, `lo < phi < hi` after the shift.
    pub fn around(&self, phi: f64) -> (f64, f64) {
        let shift = phi - (self.lo + norm360(phi - self.lo));
        (self.lo + shift, self.hi + shift)
    }
}

/// The seek/avoidance analysis of a part (Figure 42).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeekAvoidance {
    /// All contact pairs, ascending phi.
    pub pairs: Vec<ContactPair>,
    /// Seek lines, ascending phi.
    pub seeks: Vec<Seek>,
    /// Avoidance regions, ascending phi.
    pub avoidances: Vec<Avoidance>,
    /// One basin per seek line, same order.
    pub basins: Vec<Basin>,
}

/// Wedging angles `(lambda, rho)` of `pair` at plane orientation `phi` (Figures 34, 36).
pub fn wedging_angles(part: &Part, pair: &ContactPair, phi: f64) -> (f64, f64) {
    let e1 = [
        part.vertex(1)[0] - part.vertex(0)[0],
        part.vertex(1)[1] - part.vertex(0)[1],
    ];
    let d = rotate_cw(e1, phi);
    let nrm = [-d[1], d[0]];
    let span = |f: Feature| -> (f64, f64, f64) {
        let pts: Vec<[f64; 2]> = match f {
            Feature::Vertex(i) => vec![part.vertex(i)],
            Feature::Edge(k) => vec![part.vertex(k), part.vertex(k + 1)],
        };
        let u: Vec<f64> = pts.iter().map(|p| p[0] * d[0] + p[1] * d[1]).collect();
        let v = pts[0][0] * nrm[0] + pts[0][1] * nrm[1];
        (
            u.iter().copied().fold(f64::INFINITY, f64::min),
            u.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            v,
        )
    };
    let (a0, a1, v1) = span(pair.plane1);
    let (b0, b1, v2) = span(pair.plane2);
    let w = v2 - v1;
    (
        90.0 + ((a0 - b1) / w).atan().to_degrees(),
        90.0 + ((b0 - a1) / w).atan().to_degrees(),
    )
}

/// How the part turns under squeezing on a stretch of phi.
#[derive(Copy, Clone, Debug, PartialEq)]
enum Flow {
    Down,
    Up,
    Stuck,
}

#[derive(Copy, Clone, Debug)]
enum Item {
    Point {
        phi: f64,
        seek: Option<usize>,
    },
    /// An edge pair that wedges for some friction values in the interval but not all: the
    /// part may stop there, so it bounds basins (Section VI). In general position the (V-V)
    /// avoidance span beside it already reaches it at the highest friction (the pair's
    /// wedging angle is that V-V pair's angle to its normal); the trap decides the tie.
    Trap {
        phi: f64,
    },
    Span {
        lo: f64,
        hi: f64,
        flow: Flow,
    },
}

/// Compute seek lines, avoidance regions and basins of `part` at its friction coefficient.
pub fn seek_avoidance(part: &Part) -> SeekAvoidance {
    seek_avoidance_robust(part, FrictionAngles::fixed(part.alpha()))
}

/// Seek lines, avoidance regions and basins valid for every friction angle of `alpha`
/// (degrees, `[alpha_lo, alpha_hi]`): a seek line must wedge for all of them
/// (`lambda, rho < 90 + alpha_lo`), avoidance regions take their widest extent (`alpha_hi`), and
/// an edge pair that wedges for some values only is a trap that bounds basins.
pub fn seek_avoidance_robust(part: &Part, alpha: FrictionAngles) -> SeekAvoidance {
    let (alpha_lo, alpha_hi) = (alpha.lo, alpha.hi);
    let alpha = alpha_hi;
    let pairs = contact_pairs(part);
    let e1 = [
        part.vertex(1)[0] - part.vertex(0)[0],
        part.vertex(1)[1] - part.vertex(0)[1],
    ];
    let mut seeks = Vec::new();
    let mut avoidances = Vec::new();
    let mut items = Vec::new();
    for p in &pairs {
        if p.is_point() {
            let (lambda, rho) = wedging_angles(part, p, p.phi_min);
            let wedges = lambda < 90.0 + alpha_lo && rho < 90.0 + alpha_lo;
            let may_wedge = lambda < 90.0 + alpha_hi && rho < 90.0 + alpha_hi;
            if may_wedge && !wedges {
                items.push(Item::Trap { phi: p.phi_min });
                continue;
            }
            let seek = wedges.then(|| {
                seeks.push(Seek {
                    pair: *p,
                    phi: p.phi_min,
                    lambda,
                    rho,
                });
                seeks.len() - 1
            });
            items.push(Item::Point {
                phi: p.phi_min,
                seek,
            });
        } else {
            let (Feature::Vertex(i), Feature::Vertex(j)) = (p.plane1, p.plane2) else {
                unreachable!("interval pairs are (V-V)")
            };
            let dir = [
                part.vertex(j)[0] - part.vertex(i)[0],
                part.vertex(j)[1] - part.vertex(i)[1],
            ];
            // The plane's normal has clockwise angle phi - 90 (Figure 39).
            let mid = 0.5 * (p.phi_min + p.phi_max);
            let phi_s = mid + norm180(cw_angle(e1, dir) + 90.0 - mid);
            let (lo, hi) = (p.phi_min.max(phi_s - alpha), p.phi_max.min(phi_s + alpha));
            let down_hi = p.phi_max.min(phi_s - alpha);
            let up_lo = p.phi_min.max(phi_s + alpha);
            if down_hi > p.phi_min {
                items.push(Item::Span {
                    lo: p.phi_min,
                    hi: down_hi,
                    flow: Flow::Down,
                });
            }
            if hi > lo {
                let (slo, shi) = (
                    p.phi_min.max(phi_s - alpha_lo),
                    p.phi_max.min(phi_s + alpha_lo),
                );
                avoidances.push(Avoidance {
                    pair: *p,
                    lo,
                    hi,
                    phi_s,
                    sure: (shi > slo).then_some((slo, shi)),
                });
                items.push(Item::Span {
                    lo,
                    hi,
                    flow: Flow::Stuck,
                });
            }
            if p.phi_max > up_lo {
                items.push(Item::Span {
                    lo: up_lo,
                    hi: p.phi_max,
                    flow: Flow::Up,
                });
            }
        }
    }
    let basins = basins(&items, &seeks);
    SeekAvoidance {
        pairs,
        seeks,
        avoidances,
        basins,
    }
}

/// Expand each seek line over the stretches that flow into it.
fn basins(items: &[Item], seeks: &[Seek]) -> Vec<Basin> {
    let m = items.len();
    let mut out = Vec::with_capacity(seeks.len());
    for (idx, item) in items.iter().enumerate() {
        let Item::Point { phi, seek: Some(s) } = *item else {
            continue;
        };
        // Upward: stretches that flow down into the seek line.
        let mut hi = phi;
        let mut wrap = 0.0;
        for step in 1..m {
            let k = (idx + step) % m;
            if k == 0 {
                wrap += 360.0;
            }
            match items[k] {
                Item::Span {
                    hi: h,
                    flow: Flow::Down,
                    ..
                } => hi = h + wrap,
                Item::Span { lo, .. } => {
                    hi = lo + wrap;
                    break;
                }
                Item::Point { phi: p, seek: None } => hi = p + wrap,
                Item::Point { phi: p, .. } | Item::Trap { phi: p } => {
                    hi = p + wrap;
                    break;
                }
            }
        }
        let mut lo = phi;
        let mut wrap = 0.0;
        for step in 1..m {
            let k = (idx + m - step) % m;
            if k == m - 1 {
                wrap -= 360.0;
            }
            match items[k] {
                Item::Span {
                    lo: l,
                    flow: Flow::Up,
                    ..
                } => lo = l + wrap,
                Item::Span { hi: h, .. } => {
                    lo = h + wrap;
                    break;
                }
                Item::Point { phi: p, seek: None } => lo = p + wrap,
                Item::Point { phi: p, .. } | Item::Trap { phi: p } => {
                    lo = p + wrap;
                    break;
                }
            }
        }
        debug_assert_eq!(seeks[s].phi, phi);
        out.push(Basin { seek: s, lo, hi });
    }
    out
}

mod family;

pub use family::BasinFamily;

impl SeekAvoidance {
    /// The basin holding plane #1 orientation `phi` (degrees, any branch), if any.
    ///
    /// Basins are disjoint and sorted by their seek lines, so only the basins of the seek
    /// lines just below and just above `phi` (cyclically) can hold it: O(log n).
    pub fn basin_of(&self, phi: f64) -> Option<usize> {
        let n = self.basins.len();
        if n == 0 {
            return None;
        }
        let phi = norm360(phi);
        let seek_phi = |b: &Basin| self.seeks[b.seek].phi;
        let k = self.basins.partition_point(|b| seek_phi(b) <= phi);
        [k + n - 1, k]
            .into_iter()
            .map(|i| i % n)
            .find(|&i| self.basins[i].contains(phi, seek_phi(&self.basins[i])))
    }
    /// The seek line squeezing from `phi` reaches, if certain.
    pub fn squeeze(&self, phi: f64) -> Option<&Seek> {
        self.basin_of(phi).map(|b| &self.seeks[self.basins[b].seek])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fixtures::triangle;

    #[test]
    fn triangle_seeks_include_e1_against_v3_both_ways() {
        let sa = seek_avoidance(&triangle());
        let names: Vec<(Feature, Feature)> = sa
            .seeks
            .iter()
            .map(|s| (s.pair.plane1, s.pair.plane2))
            .collect();
        assert!(names.contains(&(Feature::Edge(0), Feature::Vertex(2))));
        assert!(names.contains(&(Feature::Vertex(2), Feature::Edge(0))));
        // e1 with V3 is a deep wedge: the foot of V3 lies well inside e1.
        let s = sa
            .seeks
            .iter()
            .find(|s| s.pair.plane1 == Feature::Edge(0))
            .unwrap();
        assert!(s.lambda < 90.0 && s.rho < 90.0);
    }

    /// `reach` against the definition: for friction angles across the interval, an
    /// orientation is in a seek line's basin at that friction (the single-friction analysis)
    /// exactly when the angle is below its threshold.
    #[test]
    fn reach_is_the_single_friction_basin() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let mut checked = 0;
        for _ in 0..60 {
            let pts: Vec<[f64; 2]> = (0..rng.random_range(3..9))
                .map(|_| [rng.random_range(-2.0..2.0), rng.random_range(-1.0..1.0)])
                .collect();
            let Ok((part, _)) = Part::new("r", &pts, None, 0.2) else {
                continue;
            };
            let (lo, hi) = (rng.random_range(0.0..25.0), rng.random_range(25.0..45.0));
            let fam = BasinFamily::new(&part, FrictionAngles { lo, hi });
            let base = seek_avoidance_robust(&part, FrictionAngles::fixed(lo));
            for _ in 0..10 {
                let a = rng.random_range(lo..hi);
                let at = seek_avoidance_robust(&part, FrictionAngles::fixed(a));
                for s in &base.seeks {
                    for _ in 0..20 {
                        let x = s.phi + rng.random_range(-179.0..179.0);
                        let inside = at
                            .basins
                            .iter()
                            .find(|b| (at.seeks[b.seek].phi - s.phi).abs() < 1e-9)
                            .is_some_and(|b| {
                                let (l, h) = b.around(x);
                                let xx = l + norm360(x - l);
                                xx > l + 1e-7 && xx < h - 1e-7
                            });
                        let claimed = fam.reach(s.phi, x).is_some_and(|t| t > a);
                        // (Near a basin end the two may differ by rounding: skip a hair.)
                        let near_end = at
                            .basins
                            .iter()
                            .any(|b| [b.lo, b.hi].iter().any(|&e| norm180(e - x).abs() < 1e-6));
                        if !near_end {
                            assert_eq!(
                                inside, claimed,
                                "seek {} x {x} alpha {a} in [{lo}, {hi}]",
                                s.phi
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    #[test]
    fn basins_and_avoidances_do_not_overlap() {
        let sa = seek_avoidance(&triangle());
        for a in &sa.avoidances {
            let mid = 0.5 * (a.lo + a.hi);
            assert_eq!(sa.basin_of(mid), None);
        }
        for b in &sa.basins {
            assert!(b.lo < sa.seeks[b.seek].phi && sa.seeks[b.seek].phi < b.hi);
        }
    }
}
