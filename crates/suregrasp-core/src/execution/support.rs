//! The part's support function over orientation intervals, and the lever integral of a push
//! (the note, sections 1 and 2), exactly: both are piecewise sinusoids between the
//! orientations where the extreme vertex changes, found by binary search over the outward
//! edge normals, so an interval costs O(k + log n) for the k vertices extreme somewhere in it.
//!
//! Angles in degrees. `theta` is a finger's plane orientation (the paper's `phi` of that
//! finger: clockwise from `e1` to the plane); in the finger's frame (`t` along the plane, `n`
//! the inward normal) the part's `e1` has heading `theta`. A direction at angle `gamma` in the
//! finger frame is the direction `omega = gamma + h1 - theta` in the part's own frame, `h1`
//! being `e1`'s heading there.

use crate::numeric::{heading, norm180, norm360};
use crate::part::Part;

/// Directions in the finger frame: `+t`, `+n` (towards the part, i.e. towards plane #2 for
/// plane #1), `-t`, `-n`.
pub(crate) const PLUS_T: f64 = 0.0;
pub(crate) const PLUS_N: f64 = 90.0;
pub(crate) const MINUS_T: f64 = 180.0;
pub(crate) const MINUS_N: f64 = 270.0;

/// The part's vertices around its COF, in polar form, and its outward edge normals.
pub(crate) struct Support {
    r: Vec<f64>,
    beta: Vec<f64>,
    /// Outward normal angle of edge k, minus `nu0`, ascending in `[0, 360)`.
    nu: Vec<f64>,
    nu0: f64,
    /// Heading of `e1` in the part's frame.
    h1: f64,
    /// Edge lengths.
    len: Vec<f64>,
    /// The support radius `a`: the largest distance from the COF to a vertex.
    pub(crate) a: f64,
}

/// One piece of an orientation interval on which vertex `v` is the extreme one.
#[derive(Copy, Clone, Debug)]
pub(crate) struct Piece {
    pub(crate) t0: f64,
    pub(crate) t1: f64,
    pub(crate) v: usize,
}

/// What a push from one orientation to another costs at most (the note, section 1, case A).
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) struct Lever {
    /// `integral of lambda dtheta`: the normal advance of the finger, so the travel along the
    /// motion direction is this over `sin(delta)`.
    pub(crate) advance: f64,
    /// `integral of (|p| + a^2 / d_min) dtheta` plus one edge length per vertex switch: the
    /// drift along the finger that the turning adds (the note, section 2 (c)).
    pub(crate) drift: f64,
}

impl Support {
    pub(crate) fn new(part: &Part) -> Support {
        let c = part.cof();
        let n = part.len();
        let (mut r, mut beta) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for v in part.vertices() {
            let p = [v[0] - c[0], v[1] - c[1]];
            r.push(p[0].hypot(p[1]));
            beta.push(heading(p));
        }
        let normal = |k: usize| {
            let (a, b) = (part.vertex(k), part.vertex(k + 1));
            heading([b[0] - a[0], b[1] - a[1]]) - 90.0
        };
        let nu0 = normal(0);
        let nu = (0..n).map(|k| norm360(normal(k) - nu0)).collect();
        let e1 = [
            part.vertex(1)[0] - part.vertex(0)[0],
            part.vertex(1)[1] - part.vertex(0)[1],
        ];
        let a = r.iter().copied().fold(0.0, f64::max);
        Support {
            r,
            beta,
            nu,
            nu0,
            h1: heading(e1),
            len: (0..n).map(|k| part.edge_length(k)).collect(),
            a,
        }
    }

    fn n(&self) -> usize {
        self.r.len()
    }

    /// The vertex extreme in part-frame direction `omega`, and where (as an `omega` above the
    /// given one, unwrapped) its normal cone ends.
    fn extreme_in(&self, omega: f64) -> (usize, f64) {
        let o = norm360(omega - self.nu0);
        let p = self.nu.partition_point(|&x| x <= o);
        let (v, end) = if p == self.n() {
            (0, 360.0)
        } else {
            (p, self.nu[p])
        };
        (v, omega + (end - o))
    }

    /// The vertex extreme in finger-frame direction `gamma` at plane orientation `theta`.
    pub(crate) fn extreme(&self, theta: f64, gamma: f64) -> usize {
        self.extreme_in(gamma + self.h1 - theta).0
    }

    /// The projection of vertex `v` on the finger-frame direction `gamma` at orientation
    /// `theta`, from the COF.
    fn proj(&self, v: usize, theta: f64, gamma: f64) -> f64 {
        self.r[v]
            * (self.beta[v] - (gamma + self.h1 - theta))
                .to_radians()
                .cos()
    }

    /// The support (how far the part reaches from its COF) along `gamma` at `theta`.
    pub(crate) fn at(&self, theta: f64, gamma: f64) -> f64 {
        self.proj(self.extreme(theta, gamma), theta, gamma)
    }

    /// The vertex `v` relative to the COF in the finger frame at `theta`.
    #[cfg(test)]
    pub(crate) fn point(&self, v: usize, theta: f64) -> [f64; 2] {
        [self.proj(v, theta, PLUS_T), self.proj(v, theta, PLUS_N)]
    }

    /// The pieces of `[t0, t1]` (plane orientations, `t0 <= t1`) on which one vertex is
    /// extreme along `gamma`, ascending.
    pub(crate) fn pieces(&self, t0: f64, t1: f64, gamma: f64) -> Vec<Piece> {
        // omega runs down as theta runs up: walk omega up from its low end, theta down.
        let (w0, w1) = (gamma + self.h1 - t1, gamma + self.h1 - t0);
        let mut out = Vec::new();
        let mut w = w0;
        // (A full turn visits each vertex once; the bound keeps rounding from looping.)
        for _ in 0..=2 * self.n() + 2 {
            let (v, end) = self.extreme_in(w);
            let e = end.min(w1);
            out.push(Piece {
                t0: gamma + self.h1 - e,
                t1: gamma + self.h1 - w,
                v,
            });
            if end >= w1 {
                break;
            }
            w = end;
        }
        out.reverse();
        out
    }

    /// The largest support along `gamma` over orientations `[t0, t1]` (exact: the largest of
    /// the extreme vertices' sinusoids on their pieces).
    pub(crate) fn max_over(&self, t0: f64, t1: f64, gamma: f64) -> f64 {
        self.pieces(t0, t1, gamma)
            .iter()
            .map(|p| sinusoid_max(self.r[p.v], self.beta[p.v], self.h1 + gamma, p.t0, p.t1))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The smallest support along `gamma` over `[t0, t1]` (exact).
    pub(crate) fn min_over(&self, t0: f64, t1: f64, gamma: f64) -> f64 {
        self.pieces(t0, t1, gamma)
            .iter()
            .map(|p| -sinusoid_max(-self.r[p.v], self.beta[p.v], self.h1 + gamma, p.t0, p.t1))
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest `support(gamma) - k support(gamma + 180)` over `[t0, t1]` (exact: on each
    /// piece of both extremes, one sinusoid).
    pub(crate) fn max_difference(&self, t0: f64, t1: f64, gamma: f64, k: f64) -> f64 {
        let a = self.pieces(t0, t1, gamma);
        let b = self.pieces(t0, t1, gamma + 180.0);
        let mut cuts: Vec<f64> = a.iter().chain(&b).flat_map(|p| [p.t0, p.t1]).collect();
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut best = f64::NEG_INFINITY;
        for w in cuts.windows(2) {
            if w[1] <= w[0] {
                continue;
            }
            let mid = 0.5 * (w[0] + w[1]);
            let (i, j) = (self.extreme(mid, gamma), self.extreme(mid, gamma + 180.0));
            // r_i cos(beta_i - x) + k r_j cos(beta_j - x), x = h1 + gamma - theta: one
            // sinusoid R cos(B - x).
            let (ri, bi) = (self.r[i], self.beta[i].to_radians());
            let (rj, bj) = (self.r[j], self.beta[j].to_radians());
            let cx = ri * bi.cos() + k * rj * bj.cos();
            let sx = ri * bi.sin() + k * rj * bj.sin();
            let big_r = cx.hypot(sx);
            let big_b = sx.atan2(cx).to_degrees();
            best = best.max(sinusoid_max(big_r, big_b, self.h1 + gamma, w[0], w[1]));
        }
        if best == f64::NEG_INFINITY {
            // A single orientation (no orientation uncertainty): no piece has a width.
            best = self.at(t0, gamma) - k * self.at(t0, gamma + 180.0);
        }
        best
    }

    /// The width across the finger at `theta`.
    pub(crate) fn width(&self, theta: f64) -> f64 {
        self.at(theta, PLUS_N) + self.at(theta, MINUS_N)
    }

    /// The lever integral of a push turning the part from `from` to `to` (plane orientations of
    /// the pushing finger, unwrapped, the push's own direction of turning), the finger's friction
    /// angle at most `alpha` (degrees). The contact vertex is the extreme one along `-n`; with
    /// `psi = theta - theta_c` the angle at it between the finger's normal and the line to the
    /// COF, the note's bound on the lever is `|p| sin|psi| + a^2 / (|p| sin(|psi| - alpha))`
    /// (case A: the friction cone misses the COF). `Err(theta)` at the first orientation where
    /// the cone holds the COF (case B, `|psi| <= alpha`): no bound is known there.
    pub(crate) fn lever(&self, from: f64, to: f64, alpha: f64) -> Result<Lever, f64> {
        let (lo, hi) = (from.min(to), from.max(to));
        let mut pieces = self.pieces(lo, hi, MINUS_N);
        if to < from {
            pieces.reverse();
        }
        let mut total = Lever {
            advance: 0.0,
            drift: 0.0,
        };
        let a2 = self.a * self.a;
        for (k, pc) in pieces.iter().enumerate() {
            if pc.t1 - pc.t0 <= 0.0 {
                continue;
            }
            let v = pc.v;
            let p = self.r[v];
            // theta_c: the orientation at which the normal points at the COF; the contact is
            // extreme along -n, so |psi| < 90 on its piece.
            let theta_c = self.h1 - self.beta[v] - 90.0;
            let psi0 = norm180(pc.t0 - theta_c);
            let psi1 = psi0 + (pc.t1 - pc.t0);
            if psi0 <= alpha && psi1 >= -alpha {
                // The cone holds the COF on this piece (|psi| <= alpha on
                // [t0 - alpha - psi0, t0 + alpha - psi0]): the first such orientation along the
                // push.
                return Err(if to < from {
                    pc.t1.min(pc.t0 + alpha - psi0)
                } else {
                    pc.t0.max(pc.t0 - alpha - psi0)
                });
            }
            let (a, b) = {
                let (x, y) = (psi0.abs(), psi1.abs());
                (x.min(y), x.max(y))
            };
            let rad = |d: f64| d.to_radians();
            let log = ((rad(b - alpha) / 2.0).tan() / (rad(a - alpha) / 2.0).tan()).ln();
            total.advance += p * (rad(a).cos() - rad(b).cos()) + a2 / p * log;
            total.drift += p * rad(b - a) + a2 / p * log;
            // Passing an edge-flat orientation inside the push moves the contact to the next
            // vertex: the contact's offset along the finger changes by that edge's length.
            if k + 1 < pieces.len() {
                let next = pieces[k + 1].v;
                let n = self.n();
                let edge = if (v + 1) % n == next { v } else { next };
                total.drift += self.len[edge];
            }
        }
        Ok(total)
    }
}

/// The largest `r cos(beta - (base - theta))` for `theta` in `[t0, t1]` (degrees; `r` may be
/// negative, which gives minus the smallest).
fn sinusoid_max(r: f64, beta: f64, base: f64, t0: f64, t1: f64) -> f64 {
    let f = |t: f64| r * (beta - (base - t)).to_radians().cos();
    let mut best = f(t0).max(f(t1));
    // The peak of |r| cos(...) is where the argument is 0 (r > 0) or 180 (r < 0).
    let peak = base - beta + if r >= 0.0 { 0.0 } else { 180.0 };
    let p = t0 + norm360(peak - t0);
    if p <= t1 {
        best = best.max(r.abs());
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;

    /// Brute force: the support along gamma at theta from every vertex.
    fn brute(part: &Part, theta: f64, gamma: f64) -> f64 {
        let s = Support::new(part);
        (0..part.len())
            .map(|v| s.proj(v, theta, gamma))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    #[test]
    fn support_and_interval_extremes_match_brute_force() {
        let p = triangle();
        let s = Support::new(&p);
        for &(t0, t1) in &[(0.0, 10.0), (-50.0, 40.0), (170.0, 355.0), (300.0, 420.0)] {
            for gamma in [PLUS_T, PLUS_N, MINUS_T, MINUS_N, 33.0] {
                let (mut mx, mut mn, mut md) = (f64::MIN, f64::MAX, f64::MIN);
                for i in 0..=2000 {
                    let t = t0 + (t1 - t0) * i as f64 / 2000.0;
                    let v = brute(&p, t, gamma);
                    assert!((s.at(t, gamma) - v).abs() < 1e-9, "{t} {gamma}");
                    mx = mx.max(v);
                    mn = mn.min(v);
                    md = md.max(v - 1.7 * brute(&p, t, gamma + 180.0));
                }
                assert!(s.max_over(t0, t1, gamma) >= mx - 1e-9);
                assert!(s.max_over(t0, t1, gamma) <= mx + 1e-4);
                // The smallest support sits at a kink (where the extreme vertex changes), so
                // sampling misses it to first order: by at most the support's slope, at most
                // `a` per radian, times half a step.
                let lip = s.a * (0.5 * (t1 - t0) / 2000.0).to_radians();
                assert!(s.min_over(t0, t1, gamma) <= mn + 1e-9);
                assert!(s.min_over(t0, t1, gamma) >= mn - lip - 1e-9);
                // And it is attained, tightly: the brute-force support at the kinks (where a
                // smallest value at a kink is) or the sampled one (a smooth smallest value is
                // missed only to second order).
                let at_kinks = s
                    .pieces(t0, t1, gamma)
                    .iter()
                    .flat_map(|pc| [pc.t0, pc.t1])
                    .map(|t| brute(&p, t, gamma))
                    .fold(mn, f64::min);
                assert!(
                    (s.min_over(t0, t1, gamma) - at_kinks).abs() < 1e-6,
                    "{t0} {t1} {gamma}"
                );
                let d = s.max_difference(t0, t1, gamma, 1.7);
                assert!((md - 1e-9..=md + 1e-4).contains(&d), "{d} {md}");
            }
        }
    }

    #[test]
    fn a_single_orientation_is_an_interval_too() {
        // Without orientation uncertainty the intervals are points: every extreme is the
        // support there (the offset-grasp's offset once came out -inf here).
        let p = triangle();
        let s = Support::new(&p);
        for t in [0.0, -6.67, 100.0, 353.3] {
            for gamma in [PLUS_T, PLUS_N, MINUS_T, MINUS_N] {
                let v = brute(&p, t, gamma);
                assert!((s.max_over(t, t, gamma) - v).abs() < 1e-9);
                assert!((s.min_over(t, t, gamma) - v).abs() < 1e-9);
                let d = v - 1.3 * brute(&p, t, gamma + 180.0);
                assert!((s.max_difference(t, t, gamma, 1.3) - d).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn the_contact_of_a_push_is_the_lowest_vertex_and_its_lever_closed_form_integrates() {
        let p = triangle();
        let s = Support::new(&p);
        // Triangle, phi 20 -> 0 (settles on e1): numeric integral of the note's lever bound.
        let alpha = 14.036243467926479;
        let lev = s.lever(20.0, 0.0, alpha).unwrap();
        let (mut adv, mut drift) = (0.0, 0.0);
        let steps = 200_000;
        for i in 0..steps {
            let t = 20.0 - 20.0 * (i as f64 + 0.5) / steps as f64;
            let v = s.extreme(t, MINUS_N);
            let q = s.point(v, t);
            let pl = q[0].hypot(q[1]);
            // psi: the angle between +n and the vertex-to-COF direction (-q).
            let psi = (-q[0]).atan2(-q[1]).to_degrees().abs();
            let d_min = pl * (psi - alpha).to_radians().sin();
            let dt = (20.0 / steps as f64).to_radians();
            adv += (q[0].abs() + s.a * s.a / d_min) * dt;
            drift += (pl + s.a * s.a / d_min) * dt;
        }
        assert!(
            (lev.advance - adv).abs() < 1e-6 * adv,
            "{} {adv}",
            lev.advance
        );
        assert!((lev.drift - drift).abs() < 1e-6 * drift);
        // A start inside the cone around phi_c has no bound.
        assert!(s.lever(200.0, 199.654, 80.0).is_err());
    }
}
