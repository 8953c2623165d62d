//! The walks of a push under a friction interval: from a start band down (or up), edge after
//! edge, until an edge is stable, for each part of the friction interval (see the parent
//! module's docs); per delta strip, and kept up to date as delta sweeps ([`Flows`]).

use super::{bound, Alphas, Sink, SubBand, Target};
use crate::grasp::Ingredients;
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use crate::part::Part;
use crate::push::{bands_under, Band};

/// A band's flow property at a delta, as friction angles: those for which it holds for some
/// COF of the region (`maybe`) and for every COF (`sure`, within `maybe`). With a known COF
/// the two are equal.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(super) struct Sets {
    maybe: Option<Alphas>,
    sure: Option<Alphas>,
}

impl Sets {
    fn up(b: &Band, probe: f64) -> Sets {
        Sets {
            maybe: b.up_alphas(probe),
            sure: b.sure_up_alphas(probe),
        }
    }
    fn down(b: &Band, probe: f64) -> Sets {
        Sets {
            maybe: b.down_alphas(probe),
            sure: b.sure_down_alphas(probe),
        }
    }
}

/// Per delta strip: each band's alpha sets, and jump tables to the next band where a walk
/// has something to decide.
pub(super) struct Strip {
    up: Vec<Sets>,
    dn: Vec<Sets>,
    /// For each edge position, the nearest position at or below it where a downward walk
    /// stops to decide, with the unwrapping shift and the number of edges passed.
    jump_dn: Vec<Option<(usize, f64, usize)>>,
    jump_up: Vec<Option<(usize, f64, usize)>>,
}

pub(super) struct Walker<'a> {
    pub(super) bands: Vec<Band>,
    pub(super) n: usize,
    pub(super) a_lo: f64,
    pub(super) a_hi: f64,
    /// `xi` of each edge position (the bottom of its band), `[0, 360)`.
    pub(super) xi_pos: Vec<f64>,
    pub(super) forbidden_edge: Vec<bool>,
    /// Untouchable orientations strictly inside each band, sorted.
    pub(super) forbidden_inside: Vec<Vec<f64>>,
    pub(super) analysis: &'a Ingredients,
}

impl<'a> Walker<'a> {
    pub(super) fn new(part: &Part, a: &'a Ingredients) -> Walker<'a> {
        let (a_lo, a_hi) = (a.friction.lo, a.friction.hi);
        let bands = bands_under(part, a.friction, &a.cof);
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

    pub(super) fn point_mode(&self) -> bool {
        self.a_lo == self.a_hi
    }

    pub(super) fn nonempty(&self, (x, y): Alphas) -> bool {
        if self.point_mode() {
            y >= x
        } else {
            y > x
        }
    }

    /// The alpha sets of every band at `probe`.
    fn alpha_sets(&self, probe: f64) -> (Vec<Sets>, Vec<Sets>) {
        (
            self.bands.iter().map(|b| Sets::up(b, probe)).collect(),
            self.bands.iter().map(|b| Sets::down(b, probe)).collect(),
        )
    }

    /// The jump tables for explicit walks over the alpha sets `up`, `dn`.
    fn strip_from(&self, up: &[Sets], dn: &[Sets]) -> Strip {
        let n = self.n;
        let (up, dn) = (up.to_vec(), dn.to_vec());
        let below = |p: usize| (p + n - 1) % n;
        let stop_dn = |p: usize| {
            self.forbidden_edge[p]
                || up[below(p)].maybe.is_some()
                || !self.forbidden_inside[below(p)].is_empty()
        };
        let stop_up = |p: usize| {
            self.forbidden_edge[p] || dn[p].maybe.is_some() || !self.forbidden_inside[p].is_empty()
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

    /// `c` against a band's sets: the friction angles for which the walk may stop here (for
    /// some COF), and those for which it may go on (not for every COF). With a known COF the
    /// two are disjoint; with a region they overlap, and a walk's pieces with them: a friction
    /// angle's outcomes are every piece holding it.
    fn catch(&self, c: Alphas, sets: Sets) -> (Option<Alphas>, Option<Alphas>) {
        let Some(maybe) = sets.maybe else {
            return (None, Some(c));
        };
        let (caught, rest) = self.split(c, maybe);
        match sets.sure {
            _ if sets.sure == sets.maybe => (caught, rest),
            Some(sure) => (caught, self.split(c, sure).1),
            None => (caught, Some(c)),
        }
    }

    /// Where a push from band `v` turning down ends, for each part of the friction interval.
    pub(super) fn walk_down(&self, s: &Strip, v: usize, out: &mut Vec<(Alphas, Sink)>) {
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
            if s.up[w].maybe.is_some() {
                let (caught, rest) = self.catch(cur, s.up[w]);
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
    pub(super) fn walk_up(&self, s: &Strip, v: usize, out: &mut Vec<(Alphas, Sink)>) {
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
            if s.dn[p].maybe.is_some() {
                let (caught, rest) = self.catch(cur, s.dn[p]);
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
    pub(super) fn sub_bands(&self, offset: bool) -> Vec<SubBand> {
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

/// Where a walk from each edge position ends, kept up to date as delta sweeps: `fd[p]` is the
/// downward walk from a start in band `p` (whose first edge is `p`), in that band's frame;
/// `fu[p]` the upward walk arriving at edge `p` from below, in the frame where edge `p` is at
/// `xi_pos[p]`. Each is the previous position's walk on the friction angles not caught here
/// (for one alpha the walk stops at the first edge stable for it), so a change of one band's
/// alpha sets changes the walks only from its edge to the next edge that catches every alpha.
pub(super) struct Flows {
    up: Vec<Sets>,
    dn: Vec<Sets>,
    fd: Vec<Walk>,
    fu: Vec<Walk>,
    /// Positions whose walk does not depend on the next one (every alpha decided there).
    fd_brk: Vec<bool>,
    fu_brk: Vec<bool>,
}

/// A walk's pieces: almost always one or two, so stored inline (a heap vector per walk was
/// a third of an uncertain plan's time in the allocator).
type Walk = smallvec::SmallVec<[(Alphas, Sink); 2]>;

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
            return (smallvec::smallvec![(self.full(), Sink::Fail)], true);
        }
        let w = (p + n - 1) % n;
        let (caught, rest) = self.catch(self.full(), f.up[w]);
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
            return (smallvec::smallvec![(self.full(), Sink::Fail)], true);
        }
        let (caught, rest) = self.catch(self.full(), f.dn[p]);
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

    pub(super) fn flows(&self, probe: f64) -> Flows {
        let (up, dn) = self.alpha_sets(probe);
        let n = self.n;
        let mut f = Flows {
            up,
            dn,
            fd: vec![Walk::new(); n],
            fu: vec![Walk::new(); n],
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
                f.fd[0] = seed.into_iter().collect();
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
    pub(super) fn update(&self, f: &mut Flows, bands: &[usize], probe: f64) -> Vec<usize> {
        let n = self.n;
        for &b in bands {
            f.up[b] = Sets::up(&self.bands[b], probe);
            f.dn[b] = Sets::down(&self.bands[b], probe);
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
    pub(super) fn evaluate(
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
