//! Outcome sets under a friction interval, and the push-grasp and offset-grasp regions built
//! on them (Section VI; the paper's reading of `U_mu`: the coefficient is unknown, anywhere in
//! the interval, but fixed during a motion).
//!
//! **The rule.** A move is guaranteed for a grasp iff, for every friction angle `alpha` of the
//! interval, the motion ends in that grasp. For one `alpha` a push from `phi` in vertex band
//! `V` turns down when `phi < T_V(alpha)` and up when above (Section III), passes every edge
//! that is not stable for that `alpha`, and stops on the first that is; on the divergent line
//! `phi = T_V(alpha)` itself it may go either way, so there both ways must succeed (the nominal
//! analysis treats a start on the divergent line alike: the line is no boundary between two
//! regions with the same label). Across the interval the start's outcome is therefore a *set*:
//! a start inside an indeterminate strip (where the turning sense depends on `alpha`) is
//! guaranteed iff every side it can leave to leads to the grasp, for the `alpha` that sends it
//! there. As the interval shrinks the strip shrinks to the divergent line and the regions
//! converge to the nominal ones. (Friction that varies *during* a motion, which could hold a
//! start inside the strip, is not modelled.)
//!
//! **Exactly, per band.** At a fixed delta each band's "turns down just above its bottom" and
//! "turns up just below its top" hold on half-lines of alpha (`Band::down_alphas`,
//! `Band::up_alphas`), so the walk down from band `V` (edge after edge, until one is stable)
//! ends, for each sub-interval of alpha, on one edge or fails (an untouchable orientation, or a
//! full turn: rolling). Call `A_down` the alphas whose downward outcome is not the grasp, and
//! `A_up` likewise. A start `phi` of band `V` is guaranteed iff `phi > T_V(alpha)` for every
//! `alpha` in `A_down` and `phi < T_V(alpha)` for every `alpha` in `A_up`; `T_V` is monotone
//! in alpha (nondecreasing for `delta > 90`, nonincreasing below), so the bounds are `T_V` at
//! an end of `A_down` and of `A_up`: each band's part of the region is one interval bounded by
//! `T_V` lines of constant alpha, exactly. The half-lines change only where `delta + phi_c - 90`
//! passes a band's end, so the delta axis is cut there and at 90.
//!
//! **Which grasp.** Push-grasp (Figure 58): the part squeezed from the edge `e` it settled on
//! reaches the grasp iff `xi_e` lies in the grasp's basin for that `alpha`; basins shrink as
//! alpha grows ([`BasinFamily`]), so that holds below a threshold. Offset-grasp (Figure 44b):
//! plane #2 may arrive anywhere on the trajectory, which must stay in the basin for that
//! `alpha`: the start in the basin at the highest friction, the edge reached below the
//! threshold of its unwrapped position. Untouchable orientations
//! ([`crate::grasp::Ingredients::forbidden`]) fail any walk that reaches them.
//!
//! Cost: O(n) per strip of delta, O(n) strips: O(n^2) for an n-gon (the nominal diagrams,
//! with one friction value, use the O(n log n) sweep of [`crate::push`] and the unions of its
//! regions instead).

use crate::grasp::Ingredients;
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use crate::part::Part;
use crate::region::{Region, Trapezoid};
use crate::squeeze::BasinFamily;
use std::collections::HashMap;
use walks::{Flows, Walker};

mod walks;

/// A sub-band's open pieces: grasp (basin index), where it began, the friction angles of its
/// bottom and top `T` lines.
type OpenPieces = Vec<(usize, f64, Option<f64>, Option<f64>)>;

/// A closed interval of friction angles, degrees.
type Alphas = (f64, f64);

/// Where a walk from a start ends, for some friction angles.
#[derive(Copy, Clone, Debug, PartialEq)]
enum Sink {
    /// Stable on the edge at this position, its `xi` unwrapped by `shift` from the start
    /// band's frame.
    Edge { pos: usize, shift: f64 },
    /// Touches an untouchable orientation, or rolls forever.
    Fail,
}

/// A part of a band that starts share one walk from: between untouchable orientations, and
/// for offset-grasp inside one basin at the highest friction.
#[derive(Copy, Clone, Debug)]
struct SubBand {
    band: usize,
    /// Bounds in the band's frame.
    lo: f64,
    hi: f64,
    /// The seek line whose basin holds it (offset-grasp), and the shift from the band's frame
    /// to the basin's.
    seek: Option<(usize, f64)>,
    /// Its bottom (top) is an untouchable orientation: every downward (upward) walk fails.
    down_blocked: bool,
    up_blocked: bool,
}

/// A labelled outcome over a part of the friction interval (`None`: not a grasp).
type Piece = (Alphas, Option<usize>);

/// What the grasp of a walk's end is, per part of the friction interval.
trait Target {
    fn label(&self, w: &Walker, sub: &SubBand, sink: Sink, iv: Alphas, out: &mut Vec<Piece>);
}

/// Split `iv` at the threshold `thr`: the grasp below it, nothing above.
fn below_threshold(w: &Walker, iv: Alphas, thr: Option<f64>, g: usize, out: &mut Vec<Piece>) {
    let Some(t) = thr else {
        out.push((iv, None));
        return;
    };
    let yes = (iv.0, iv.1.min(t));
    let no = (iv.0.max(t), iv.1);
    if w.point_mode() {
        // (`reach` is `Some` exactly when the orientation is in the basin at that friction.)
        out.push((iv, Some(g)));
        return;
    }
    if w.nonempty(yes) {
        out.push((yes, Some(g)));
    }
    if w.nonempty(no) {
        out.push((no, None));
    }
}

/// Push-grasp: the grasp squeezing from the settled edge reaches (its seek line's index),
/// below the edge's threshold.
struct PushGraspTarget {
    /// Per edge position: the seek line squeezing from it reaches at the lowest friction, and
    /// the friction angle up to which it does.
    by_pos: Vec<Option<(usize, Option<f64>)>>,
}

impl Target for PushGraspTarget {
    fn label(&self, w: &Walker, _: &SubBand, sink: Sink, iv: Alphas, out: &mut Vec<Piece>) {
        match sink {
            Sink::Edge { pos, .. } => match self.by_pos[pos] {
                Some((g, thr)) => below_threshold(w, iv, thr, g, out),
                None => out.push((iv, None)),
            },
            Sink::Fail => out.push((iv, None)),
        }
    }
}

/// `reach` per (basin, edge position, unwrapped turn), hashed with a fixed-seed fast hasher
/// (the keys are small integers; no untrusted input).
type ReachCache = HashMap<(usize, usize, i64), Option<f64>, foldhash::fast::FixedState>;

/// Offset-grasp: the trajectory must stay in the start's basin, so the edge reached must lie
/// in it (unwrapped in the basin's frame) for that friction.
struct OffsetTarget<'a> {
    family: &'a BasinFamily,
    /// `reach` per (basin, edge position, unwrapped position): it does not depend on delta.
    cache: std::cell::RefCell<ReachCache>,
}

impl Target for OffsetTarget<'_> {
    fn label(&self, w: &Walker, sub: &SubBand, sink: Sink, iv: Alphas, out: &mut Vec<Piece>) {
        let (Sink::Edge { pos, shift }, Some((g, k))) = (sink, sub.seek) else {
            out.push((iv, None));
            return;
        };
        let sa = &w.analysis.squeeze;
        let seek_phi = sa.seeks[sa.basins[g].seek].phi;
        let x = w.xi_pos[pos] + shift + k;
        let key = (g, pos, ((shift + k) / 360.0).round() as i64);
        let thr = *self
            .cache
            .borrow_mut()
            .entry(key)
            .or_insert_with(|| self.family.reach(seek_phi, x));
        below_threshold(w, iv, thr, g, out);
    }
}

/// The regions, per seek line, of moves whose every outcome is that seek line's grasp.
fn regions(part: &Part, a: &Ingredients, offset: bool) -> Vec<(usize, Region)> {
    let w = Walker::new(part, a);
    let family = BasinFamily::new(part, a.friction);
    let sa = &a.squeeze;
    // Push-grasp labels: the basin at the lowest friction holding each edge, and how far up
    // the interval it keeps it.
    let pg = PushGraspTarget {
        by_pos: w
            .xi_pos
            .iter()
            .map(|&xi| {
                let g = a.squeeze_lo.basin_of(xi)?;
                let basin = &a.squeeze_lo.basins[g];
                let seek_phi = a.squeeze_lo.seeks[basin.seek].phi;
                let x = basin.lo + norm360(xi - basin.lo);
                if a.crosses_forbidden(x, seek_phi) {
                    return None;
                }
                // The same seek line's basin in the robust analysis (its seeks are the same).
                let r = sa.basins.iter().position(|b| {
                    crate::numeric::norm180(sa.seeks[b.seek].phi - seek_phi).abs() <= ANGLE_TOL_DEG
                })?;
                Some((r, family.reach(seek_phi, x)))
            })
            .collect(),
    };
    let off = OffsetTarget {
        family: &family,
        cache: Default::default(),
    };
    let target: &dyn Target = if offset { &off } else { &pg };
    let subs = w.sub_bands(offset);
    let mut by_band: Vec<Vec<usize>> = vec![Vec::new(); w.n];
    for (i, sub) in subs.iter().enumerate() {
        by_band[sub.band].push(i);
    }
    // Events: where a band's alpha sets change form, and 90 (None).
    let mut events: Vec<(f64, Option<usize>)> = vec![(90.0, None)];
    for (i, b) in w.bands.iter().enumerate() {
        for d in b.form_deltas() {
            if d > ANGLE_TOL_DEG && d < 180.0 - ANGLE_TOL_DEG {
                events.push((d, Some(i)));
            }
        }
    }
    events.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut batches: Vec<(f64, Vec<usize>, bool)> = Vec::new();
    for (d, b) in events {
        match batches.last_mut() {
            Some(last) if d - last.0 <= ANGLE_TOL_DEG => match b {
                Some(b) => last.1.push(b),
                None => last.2 = true,
            },
            _ => batches.push((d, b.into_iter().collect(), b.is_none())),
        }
    }
    let probe_after = |k: usize, d: f64| 0.5 * (d + batches.get(k).map_or(180.0, |x| x.0));
    let mut probe = probe_after(0, 0.0);
    let mut flows = w.flows(probe);
    let mut open: Vec<OpenPieces> = vec![Vec::new(); subs.len()];
    let mut traps: HashMap<usize, Vec<Trapezoid>> = HashMap::new();
    let mut now = Vec::new();
    let mut refresh = |si: usize,
                       d: f64,
                       flows: &Flows,
                       probe: f64,
                       open: &mut Vec<OpenPieces>,
                       traps: &mut HashMap<usize, Vec<Trapezoid>>| {
        w.evaluate(flows, &subs[si], target, probe > 90.0, &mut now);
        let mut keep = Vec::with_capacity(open[si].len());
        for &(g, start, lo_a, up_a) in &open[si] {
            if now.contains(&(g, lo_a, up_a)) {
                keep.push((g, start, lo_a, up_a));
            } else {
                emit(
                    &w,
                    &subs[si],
                    start,
                    d,
                    lo_a,
                    up_a,
                    traps.entry(g).or_default(),
                );
            }
        }
        for &(g, lo_a, up_a) in &now {
            if !keep.iter().any(|k| (k.0, k.2, k.3) == (g, lo_a, up_a)) {
                keep.push((g, d, lo_a, up_a));
            }
        }
        open[si] = keep;
    };
    for si in 0..subs.len() {
        refresh(si, 0.0, &flows, probe, &mut open, &mut traps);
    }
    for (k, (d, bands, at_90)) in batches.iter().enumerate() {
        let (d, at_90) = (*d, *at_90);
        probe = probe_after(k + 1, d);
        let changed = if bands.is_empty() {
            Vec::new()
        } else {
            w.update(&mut flows, bands, probe)
        };
        if at_90 {
            for si in 0..subs.len() {
                refresh(si, d, &flows, probe, &mut open, &mut traps);
            }
        } else {
            for band in changed {
                for &si in &by_band[band] {
                    refresh(si, d, &flows, probe, &mut open, &mut traps);
                }
            }
        }
    }
    for (si, list) in open.iter().enumerate() {
        for &(g, start, lo_a, up_a) in list {
            emit(
                &w,
                &subs[si],
                start,
                180.0,
                lo_a,
                up_a,
                traps.entry(g).or_default(),
            );
        }
    }
    let mut out: Vec<(usize, Region)> = traps
        .into_iter()
        .map(|(g, t)| (sa.basins[g].seek, Region::new(t)))
        .filter(|(_, r)| !r.is_empty())
        .collect();
    out.sort_by_key(|(s, _)| *s);
    out
}

/// The friction angle whose `T` bounds the starts of grasp `g`: among the pieces not leading to
/// `g`, the end of their alphas where `T` is largest (`lower`: for the down side, a lower bound
/// of phi) or smallest (the up side); `None` when every piece leads to `g`.
fn bound(pieces: &[Piece], g: usize, above_90: bool, lower: bool) -> Option<f64> {
    let bad = pieces.iter().filter(|p| p.1 != Some(g));
    let (lo, hi) = bad.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.0 .0), b.max(p.0 .1))
    });
    if lo > hi {
        return None;
    }
    // T is nondecreasing in alpha above delta 90, nonincreasing below: the down side needs the
    // largest T (max alpha above 90), the up side the smallest.
    Some(if above_90 == lower { hi } else { lo })
}

/// The trapezoids of sub-band `sub` between `d0` and `d1` bounded below by `T(alpha = lo_a)`
/// and above by `T(alpha = up_a)` (or the sub-band's ends).
fn emit(
    w: &Walker,
    sub: &SubBand,
    d0: f64,
    d1: f64,
    lo_a: Option<f64>,
    up_a: Option<f64>,
    out: &mut Vec<Trapezoid>,
) {
    if d1 - d0 <= ANGLE_TOL_DEG {
        return;
    }
    let band = &w.bands[sub.band];
    let mut cuts = vec![d0, d1];
    for a in [lo_a, up_a].into_iter().flatten() {
        for b in [90.0 - a, 90.0 + a] {
            if b > d0 && b < d1 {
                cuts.push(b);
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    // Above every downward failure's T for every COF (its highest), below every upward one's
    // (its lowest).
    let lower = |d: f64| lo_a.map_or(sub.lo, |a| band.t_at(d, a, true));
    let upper = |d: f64| up_a.map_or(sub.hi, |a| band.t_at(d, a, false));
    for c in cuts.windows(2) {
        let (u0, u1) = (c[0], c[1]);
        if u1 - u0 <= ANGLE_TOL_DEG {
            continue;
        }
        let (l0, l1, h0, h1) = (lower(u0), lower(u1), upper(u0), upper(u1));
        // Keep the part where the top is above the bottom (they may cross once).
        let (g0, g1) = (h0 - l0, h1 - l1);
        let (mut s0, mut s1) = (u0, u1);
        if g0 < 0.0 && g1 < 0.0 {
            continue;
        }
        if g0 < 0.0 || g1 < 0.0 {
            let x = u0 + g0 / (g0 - g1) * (u1 - u0);
            if g0 < 0.0 {
                s0 = x;
            } else {
                s1 = x;
            }
        }
        if s1 - s0 <= ANGLE_TOL_DEG {
            continue;
        }
        let t = Trapezoid {
            d0: s0,
            d1: s1,
            lo0: lower(s0),
            lo1: lower(s1),
            hi0: upper(s0).max(lower(s0)),
            hi1: upper(s1).max(lower(s1)),
        };
        out.extend(t.clip_phi(sub.lo, sub.hi));
    }
}

/// Push-grasp regions per seek line of `a.squeeze`, under `a`'s friction interval.
pub(crate) fn push_grasp(part: &Part, a: &Ingredients) -> Vec<(usize, Region)> {
    regions(part, a, false)
}

/// Offset-grasp (plane #1 first) regions per seek line of `a.squeeze`.
pub(crate) fn offset_grasp(part: &Part, a: &Ingredients) -> Vec<(usize, Region)> {
    regions(part, a, true)
}

#[cfg(test)]
mod tests;
