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
//! ([`crate::grasp::Analysis::forbidden`]) fail any walk that reaches them.
//!
//! Cost: O(n) per strip of delta, O(n) strips: O(n^2) for an n-gon (the nominal diagrams,
//! with one friction value, use the O(n log n) sweep of [`crate::push`] and the unions of its
//! regions instead).

use crate::grasp::Analysis;
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use crate::part::Part;
use crate::push::{bands_robust, Band};
use crate::region::{Region, Trapezoid};
use crate::squeeze::BasinFamily;
use std::collections::HashMap;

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

/// Per delta strip: each band's alpha sets, and jump tables to the next band where a walk
/// has something to decide.
struct Strip {
    up: Vec<Option<Alphas>>,
    dn: Vec<Option<Alphas>>,
    /// For each edge position, the nearest position at or below it where a downward walk
    /// stops to decide, with the unwrapping shift and the number of edges passed.
    jump_dn: Vec<Option<(usize, f64, usize)>>,
    jump_up: Vec<Option<(usize, f64, usize)>>,
}

struct Walker<'a> {
    bands: Vec<Band>,
    n: usize,
    a_lo: f64,
    a_hi: f64,
    /// `xi` of each edge position (the bottom of its band), `[0, 360)`.
    xi_pos: Vec<f64>,
    forbidden_edge: Vec<bool>,
    /// Untouchable orientations strictly inside each band, sorted.
    forbidden_inside: Vec<Vec<f64>>,
    analysis: &'a Analysis,
}

impl<'a> Walker<'a> {
    fn new(part: &Part, a: &'a Analysis) -> Walker<'a> {
        let (a_lo, a_hi) = (a.alpha_lo, a.alpha_hi);
        let bands = bands_robust(part, a_lo, a_hi);
        let n = bands.len();
        let xi_pos: Vec<f64> = bands.iter().map(|b| b.lo).collect();
        let mut forbidden_edge = vec![false; n];
        let mut forbidden_inside = vec![Vec::new(); n];
        for &f in &a.forbidden {
            let f = norm360(f);
            if let Some(p) = (0..n).find(|&p| {
                let d = (f - xi_pos[p]).abs();
                d <= ANGLE_TOL_DEG || (360.0 - d).abs() <= ANGLE_TOL_DEG
            }) {
                forbidden_edge[p] = true;
            } else if let Some(b) = bands.iter().position(|b| b.lo < f && f < b.hi) {
                forbidden_inside[b].push(f);
            }
        }
        for v in &mut forbidden_inside {
            v.sort_by(f64::total_cmp);
        }
        Walker {
            bands,
            n,
            a_lo,
            a_hi,
            xi_pos,
            forbidden_edge,
            forbidden_inside,
            analysis: a,
        }
    }

    fn point_mode(&self) -> bool {
        self.a_lo == self.a_hi
    }

    fn nonempty(&self, (x, y): Alphas) -> bool {
        if self.point_mode() {
            y >= x
        } else {
            y > x
        }
    }

    /// The alpha sets of every band at `probe`.
    fn alpha_sets(&self, probe: f64) -> (Vec<Option<Alphas>>, Vec<Option<Alphas>>) {
        (
            self.bands.iter().map(|b| b.up_alphas(probe)).collect(),
            self.bands.iter().map(|b| b.down_alphas(probe)).collect(),
        )
    }

    /// The jump tables for explicit walks over the alpha sets `up`, `dn`.
    fn strip_from(&self, up: &[Option<Alphas>], dn: &[Option<Alphas>]) -> Strip {
        let n = self.n;
        let (up, dn) = (up.to_vec(), dn.to_vec());
        let below = |p: usize| (p + n - 1) % n;
        let stop_dn = |p: usize| {
            self.forbidden_edge[p]
                || up[below(p)].is_some()
                || !self.forbidden_inside[below(p)].is_empty()
        };
        let stop_up = |p: usize| {
            self.forbidden_edge[p] || dn[p].is_some() || !self.forbidden_inside[p].is_empty()
        };
        let mut jump_dn = vec![None; n];
        if let Some(s0) = (0..n).find(|&p| stop_dn(p)) {
            jump_dn[s0] = Some((s0, 0.0, 0));
            for k in 1..n {
                let p = (s0 + k) % n;
                jump_dn[p] = if stop_dn(p) {
                    Some((p, 0.0, 0))
                } else {
                    jump_dn[below(p)]
                        .map(|(q, sh, st)| (q, sh + if p == 0 { -360.0 } else { 0.0 }, st + 1))
                };
            }
        }
        let mut jump_up = vec![None; n];
        if let Some(s0) = (0..n).find(|&p| stop_up(p)) {
            jump_up[s0] = Some((s0, 0.0, 0));
            for k in 1..n {
                let p = (s0 + n - k) % n;
                jump_up[p] = if stop_up(p) {
                    Some((p, 0.0, 0))
                } else {
                    jump_up[(p + 1) % n]
                        .map(|(q, sh, st)| (q, sh + if p == n - 1 { 360.0 } else { 0.0 }, st + 1))
                };
            }
        }
        Strip {
            up,
            dn,
            jump_dn,
            jump_up,
        }
    }

    /// `c` split by the half-line `u` (an alpha set of the interval that reaches one of its
    /// ends): the part in `u`, and the rest.
    fn split(&self, c: Alphas, u: Alphas) -> (Option<Alphas>, Option<Alphas>) {
        let caught = (c.0.max(u.0), c.1.min(u.1));
        let caught = self.nonempty(caught).then_some(caught);
        if u.0 <= c.0 && u.1 >= c.1 {
            return (caught, None);
        }
        let rest = if u.1 >= self.a_hi {
            (c.0, c.1.min(u.0))
        } else {
            (c.0.max(u.1), c.1)
        };
        (caught, self.nonempty(rest).then_some(rest))
    }

    /// Where a push from band `v` turning down ends, for each part of the friction interval.
    fn walk_down(&self, s: &Strip, v: usize, out: &mut Vec<(Alphas, Sink)>) {
        let n = self.n;
        let mut cur = (self.a_lo, self.a_hi);
        let (mut p, mut shift, mut steps) = (v, 0.0, 0usize);
        loop {
            let Some((q, sh, st)) = s.jump_dn[p] else {
                out.push((cur, Sink::Fail)); // no edge stable anywhere: rolls
                return;
            };
            p = q;
            shift += sh;
            steps += st;
            if steps >= n || self.forbidden_edge[p] {
                out.push((cur, Sink::Fail));
                return;
            }
            let w = (p + n - 1) % n;
            if let Some(u) = s.up[w] {
                let (caught, rest) = self.split(cur, u);
                if let Some(k) = caught {
                    out.push((k, Sink::Edge { pos: p, shift }));
                }
                match rest {
                    Some(r) => cur = r,
                    None => return,
                }
            }
            if !self.forbidden_inside[w].is_empty() {
                out.push((cur, Sink::Fail));
                return;
            }
            if p == 0 {
                shift -= 360.0;
            }
            p = w;
            steps += 1;
        }
    }

    /// Where a push from band `v` turning up ends.
    fn walk_up(&self, s: &Strip, v: usize, out: &mut Vec<(Alphas, Sink)>) {
        let n = self.n;
        let mut cur = (self.a_lo, self.a_hi);
        let mut p = (v + 1) % n;
        let mut shift = if v + 1 == n { 360.0 } else { 0.0 };
        let mut steps = 0usize;
        loop {
            let Some((q, sh, st)) = s.jump_up[p] else {
                out.push((cur, Sink::Fail));
                return;
            };
            p = q;
            shift += sh;
            steps += st;
            if steps >= n || self.forbidden_edge[p] {
                out.push((cur, Sink::Fail));
                return;
            }
            if let Some(d) = s.dn[p] {
                let (caught, rest) = self.split(cur, d);
                if let Some(k) = caught {
                    out.push((k, Sink::Edge { pos: p, shift }));
                }
                match rest {
                    Some(r) => cur = r,
                    None => return,
                }
            }
            if !self.forbidden_inside[p].is_empty() {
                out.push((cur, Sink::Fail));
                return;
            }
            if p == n - 1 {
                shift += 360.0;
            }
            p = (p + 1) % n;
            steps += 1;
        }
    }

    /// The sub-bands of every band: split at untouchable orientations; for offset-grasp also
    /// cut to each basin at the highest friction (in the basin's frame), within the stretch
    /// around its seek line that is free of untouchable orientations.
    fn sub_bands(&self, offset: bool) -> Vec<SubBand> {
        let mut out = Vec::new();
        let sa = &self.analysis.squeeze;
        for (v, b) in self.bands.iter().enumerate() {
            let mut cuts = vec![b.lo];
            cuts.extend(self.forbidden_inside[v].iter().copied());
            cuts.push(b.hi);
            for w in cuts.windows(2) {
                let (lo, hi) = (w[0], w[1]);
                let down_blocked = lo > b.lo;
                let up_blocked = hi < b.hi;
                if !offset {
                    out.push(SubBand {
                        band: v,
                        lo,
                        hi,
                        seek: None,
                        down_blocked,
                        up_blocked,
                    });
                    continue;
                }
                for (g, basin) in sa.basins.iter().enumerate() {
                    let seek_phi = sa.seeks[basin.seek].phi;
                    let Some((flo, fhi)) =
                        crate::grasp::free_interval(&self.analysis.forbidden, seek_phi)
                    else {
                        continue;
                    };
                    let (blo, bhi) = (basin.lo.max(flo), basin.hi.min(fhi));
                    for k in [-360.0, 0.0, 360.0] {
                        let (slo, shi) = ((lo + k).max(blo), (hi + k).min(bhi));
                        if shi - slo > ANGLE_TOL_DEG {
                            out.push(SubBand {
                                band: v,
                                lo: slo - k,
                                hi: shi - k,
                                seek: Some((g, k)),
                                // (A downward trajectory from anywhere in it passes `lo`.)
                                down_blocked,
                                up_blocked,
                            });
                        }
                    }
                }
            }
        }
        out
    }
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

/// Offset-grasp: the trajectory must stay in the start's basin, so the edge reached must lie
/// in it (unwrapped in the basin's frame) for that friction.
struct OffsetTarget<'a> {
    family: &'a BasinFamily,
    /// `reach` per (basin, edge position, unwrapped position): it does not depend on delta.
    cache: std::cell::RefCell<HashMap<(usize, usize, i64), Option<f64>>>,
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

/// Where a walk from each edge position ends, kept up to date as delta sweeps: `fd[p]` is the
/// downward walk from a start in band `p` (whose first edge is `p`), in that band's frame;
/// `fu[p]` the upward walk arriving at edge `p` from below, in the frame where edge `p` is at
/// `xi_pos[p]`. Each is the previous position's walk on the friction angles not caught here
/// (for one alpha the walk stops at the first edge stable for it), so a change of one band's
/// alpha sets changes the walks only from its edge to the next edge that catches every alpha.
struct Flows {
    up: Vec<Option<Alphas>>,
    dn: Vec<Option<Alphas>>,
    fd: Vec<Walk>,
    fu: Vec<Walk>,
    /// Positions whose walk does not depend on the next one (every alpha decided there).
    fd_brk: Vec<bool>,
    fu_brk: Vec<bool>,
}

type Walk = Vec<(Alphas, Sink)>;

/// A sub-band's open pieces: grasp (basin index), where it began, the friction angles of its
/// bottom and top `T` lines.
type OpenPieces = Vec<(usize, f64, Option<f64>, Option<f64>)>;

impl Walker<'_> {
    fn full(&self) -> Alphas {
        (self.a_lo, self.a_hi)
    }

    /// `prev`'s pieces clipped to `rest`, their edges shifted by `shift`.
    fn inherit(&self, prev: &[(Alphas, Sink)], rest: Alphas, shift: f64, out: &mut Walk) {
        for &(iv, sink) in prev {
            let c = (iv.0.max(rest.0), iv.1.min(rest.1));
            if self.nonempty(c) {
                out.push((c, shifted(sink, shift)));
            }
        }
    }

    /// The downward walk from edge position `p` given the one from `p - 1`, and whether it is
    /// independent of it.
    fn fd_rule(&self, f: &Flows, p: usize) -> (Walk, bool) {
        let n = self.n;
        if self.forbidden_edge[p] {
            return (vec![(self.full(), Sink::Fail)], true);
        }
        let w = (p + n - 1) % n;
        let (caught, rest) = match f.up[w] {
            Some(u) => self.split(self.full(), u),
            None => (None, Some(self.full())),
        };
        let mut out: Walk = caught
            .map(|c| (c, Sink::Edge { pos: p, shift: 0.0 }))
            .into_iter()
            .collect();
        let Some(rest) = rest else { return (out, true) };
        if !self.forbidden_inside[w].is_empty() {
            out.push((rest, Sink::Fail));
            return (out, true);
        }
        let shift = if p == 0 { -360.0 } else { 0.0 };
        self.inherit(&f.fd[w], rest, shift, &mut out);
        (out, false)
    }

    /// The upward walk arriving at edge position `p`, given the one arriving at `p + 1`.
    fn fu_rule(&self, f: &Flows, p: usize) -> (Walk, bool) {
        let n = self.n;
        if self.forbidden_edge[p] {
            return (vec![(self.full(), Sink::Fail)], true);
        }
        let (caught, rest) = match f.dn[p] {
            Some(d) => self.split(self.full(), d),
            None => (None, Some(self.full())),
        };
        let mut out: Walk = caught
            .map(|c| (c, Sink::Edge { pos: p, shift: 0.0 }))
            .into_iter()
            .collect();
        let Some(rest) = rest else { return (out, true) };
        if !self.forbidden_inside[p].is_empty() {
            out.push((rest, Sink::Fail));
            return (out, true);
        }
        let shift = if p == n - 1 { 360.0 } else { 0.0 };
        self.inherit(&f.fu[(p + 1) % n], rest, shift, &mut out);
        (out, false)
    }

    fn flows(&self, probe: f64) -> Flows {
        let (up, dn) = self.alpha_sets(probe);
        let n = self.n;
        let mut f = Flows {
            up,
            dn,
            fd: vec![Vec::new(); n],
            fu: vec![Vec::new(); n],
            fd_brk: vec![false; n],
            fu_brk: vec![false; n],
        };
        self.recompute_fd(&mut f);
        self.recompute_fu(&mut f);
        f
    }

    fn recompute_fd(&self, f: &mut Flows) {
        let n = self.n;
        for p in 0..n {
            f.fd_brk[p] = self.fd_rule(f, p).1;
        }
        let start = match f.fd_brk.iter().position(|&b| b) {
            Some(s) => s,
            None => {
                // No edge catches every alpha: seed one walk explicitly (it knows rolling).
                let strip = self.strip_from(&f.up, &f.dn);
                let mut seed = Vec::new();
                self.walk_down(&strip, 0, &mut seed);
                f.fd[0] = seed;
                0
            }
        };
        if f.fd_brk[start] {
            f.fd[start] = self.fd_rule(f, start).0;
        }
        for k in 1..n {
            let p = (start + k) % n;
            f.fd[p] = self.fd_rule(f, p).0;
        }
    }

    fn recompute_fu(&self, f: &mut Flows) {
        let n = self.n;
        for p in 0..n {
            f.fu_brk[p] = self.fu_rule(f, p).1;
        }
        let start = match f.fu_brk.iter().position(|&b| b) {
            Some(s) => s,
            None => {
                let strip = self.strip_from(&f.up, &f.dn);
                let mut seed = Vec::new();
                self.walk_up(&strip, n - 1, &mut seed);
                // (walk_up from band n - 1 reports edges in that band's frame, a turn up.)
                f.fu[0] = seed
                    .into_iter()
                    .map(|(iv, s)| (iv, shifted(s, -360.0)))
                    .collect();
                0
            }
        };
        if f.fu_brk[start] {
            f.fu[start] = self.fu_rule(f, start).0;
        }
        for k in 1..n {
            let p = (start + n - k) % n;
            f.fu[p] = self.fu_rule(f, p).0;
        }
    }

    /// Update the flows at `probe` after the alpha sets of `bands` changed form; the bands
    /// whose walks changed.
    fn update(&self, f: &mut Flows, bands: &[usize], probe: f64) -> Vec<usize> {
        let n = self.n;
        for &b in bands {
            f.up[b] = self.bands[b].up_alphas(probe);
            f.dn[b] = self.bands[b].down_alphas(probe);
        }
        let all = || (0..n).collect::<Vec<_>>();
        if bands.len() != 1 {
            self.recompute_fd(f);
            self.recompute_fu(f);
            return all();
        }
        let b = bands[0];
        let mut changed = Vec::new();
        // Downward walks: up[b] is read at position b + 1, and by every walk through it.
        let q = (b + 1) % n;
        let others = f.fd_brk.iter().filter(|&&x| x).count() - usize::from(f.fd_brk[q]);
        let (mut cur, brk) = self.fd_rule(f, q);
        if others == 0 {
            // Every walk may go round through q: recompute them all.
            self.recompute_fd(f);
            changed = all();
        } else {
            f.fd_brk[q] = brk;
            let mut p = q;
            for _ in 0..n {
                if cur == f.fd[p] {
                    break;
                }
                f.fd[p] = cur;
                changed.push(p);
                p = (p + 1) % n;
                cur = self.fd_rule(f, p).0;
            }
        }
        // Upward walks: dn[b] is read at position b.
        let q = b;
        let others = f.fu_brk.iter().filter(|&&x| x).count() - usize::from(f.fu_brk[q]);
        let (mut cur, brk) = self.fu_rule(f, q);
        if others == 0 {
            self.recompute_fu(f);
            changed.extend((0..n).map(|p| (p + n - 1) % n));
        } else {
            f.fu_brk[q] = brk;
            let mut p = q;
            for _ in 0..n {
                if cur == f.fu[p] {
                    break;
                }
                f.fu[p] = cur;
                changed.push((p + n - 1) % n); // band p - 1 arrives at edge p
                p = (p + n - 1) % n;
                cur = self.fu_rule(f, p).0;
            }
        }
        changed.sort_unstable();
        changed.dedup();
        changed
    }

    /// The grasps a sub-band's starts are guaranteed to reach and the friction angles whose
    /// `T` bounds them (below, above), for the flows `f` on the side `above_90` of delta 90.
    fn evaluate(
        &self,
        f: &Flows,
        sub: &SubBand,
        target: &dyn Target,
        above_90: bool,
        out: &mut Vec<(usize, Option<f64>, Option<f64>)>,
    ) {
        let n = self.n;
        let fail = [(self.full(), Sink::Fail)];
        let down: &[(Alphas, Sink)] = if sub.down_blocked {
            &fail
        } else {
            &f.fd[sub.band]
        };
        let up_shift = if sub.band + 1 == n { 360.0 } else { 0.0 };
        let up: &[(Alphas, Sink)] = if sub.up_blocked {
            &fail
        } else {
            &f.fu[(sub.band + 1) % n]
        };
        let (mut dl, mut ul) = (Vec::new(), Vec::new());
        for &(iv, sink) in down {
            target.label(self, sub, sink, iv, &mut dl);
        }
        for &(iv, sink) in up {
            let sink = if sub.up_blocked {
                sink
            } else {
                shifted(sink, up_shift)
            };
            target.label(self, sub, sink, iv, &mut ul);
        }
        let mut labels: Vec<usize> = dl.iter().chain(ul.iter()).filter_map(|p| p.1).collect();
        labels.sort_unstable();
        labels.dedup();
        out.clear();
        for g in labels {
            out.push((
                g,
                bound(&dl, g, above_90, true),
                bound(&ul, g, above_90, false),
            ));
        }
    }
}

fn shifted(sink: Sink, by: f64) -> Sink {
    match sink {
        Sink::Edge { pos, shift } => Sink::Edge {
            pos,
            shift: shift + by,
        },
        Sink::Fail => Sink::Fail,
    }
}

/// The regions, per seek line, of moves whose every outcome is that seek line's grasp.
fn regions(part: &Part, a: &Analysis, offset: bool) -> Vec<(usize, Region)> {
    let w = Walker::new(part, a);
    let family = BasinFamily::new(part, a.alpha_lo, a.alpha_hi);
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
        for d in [b.lo - b.phi_c + 90.0, b.hi - b.phi_c + 90.0] {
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
    let lower = |d: f64| lo_a.map_or(sub.lo, |a| band.t_at(d, a));
    let upper = |d: f64| up_a.map_or(sub.hi, |a| band.t_at(d, a));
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
pub(crate) fn push_grasp(part: &Part, a: &Analysis) -> Vec<(usize, Region)> {
    regions(part, a, false)
}

/// Offset-grasp (plane #1 first) regions per seek line of `a.squeeze`.
pub(crate) fn offset_grasp(part: &Part, a: &Analysis) -> Vec<(usize, Region)> {
    regions(part, a, true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::{offset_grasp_with, push_grasp_with};
    use rand::{Rng, SeedableRng};

    fn random_parts(count: usize, seed: u64) -> Vec<Part> {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let mut out = Vec::new();
        while out.len() < count {
            let n = rng.random_range(3..10);
            let pts: Vec<[f64; 2]> = (0..n)
                .map(|_| [rng.random_range(-2.0..2.0), rng.random_range(-1.0..1.0)])
                .collect();
            let mu = rng.random_range(0.0..1.0);
            if let Ok((p, _)) = Part::new("r", &pts, None, mu) {
                if p.area() > 0.1 {
                    out.push(p);
                }
            }
        }
        out
    }

    /// The per-band construction with one friction value is the nominal one (unions of push
    /// regions, clipped to basins): two independent constructions of the same sets.
    #[test]
    fn one_friction_value_gives_the_nominal_regions() {
        for (i, part) in random_parts(60, 7).iter().enumerate() {
            let a = Analysis::new(part);
            for offset in [false, true] {
                let nominal = if offset {
                    offset_grasp_with(part, &a)
                } else {
                    push_grasp_with(part, &a)
                };
                let banded = regions(part, &a, offset);
                let mut seen = 0;
                for (s, r) in &banded {
                    let seek = &a.squeeze.seeks[*s];
                    let label = crate::diagram::Label::Grasp {
                        plane1: seek.pair.plane1,
                        plane2: seek.pair.plane2,
                    };
                    let want = nominal
                        .regions
                        .iter()
                        .find(|x| {
                            x.label == label && (x.final_phi - norm360(seek.phi)).abs() < 1e-9
                        })
                        .map(|x| &x.region);
                    let Some(want) = want else {
                        panic!("part {i} offset {offset}: {label:?} only in the banded regions (area {})", r.area());
                    };
                    seen += 1;
                    let diff = r.difference(want).area() + want.difference(r).area();
                    assert!(
                        diff < 1e-6,
                        "part {i} offset {offset} {label:?}: symmetric difference {diff}"
                    );
                }
                assert_eq!(seen, nominal.regions.len(), "part {i} offset {offset}");
            }
        }
    }
}
