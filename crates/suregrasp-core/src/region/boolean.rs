//! Set operations on trapezoid lists, and the canonical form (see the module docs of
//! `region`).
//!
//! Both operands are cut at all their delta breakpoints (a sweep keeps the trapezoids spanning
//! the current elementary strip); inside a strip every side is a straight line, so the strip is
//! cut again where two sides cross, and in each piece the order of all sides is fixed: the
//! operation is then interval arithmetic on the sides' order at the piece's middle, and every
//! resulting interval is bounded by two of the operands' own lines. Pieces that continue each
//! other along straight sides are joined at the end (`coalesce`), so a trapezoid is cut only
//! where its outline bends or another piece begins beside it. Intervals closer than
//! [`ANGLE_TOL_DEG`] are one; pieces thinner than that everywhere are dropped.

use super::Trapezoid;
use crate::numeric::ANGLE_TOL_DEG;

/// Which set operation.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(super) enum Op {
    Union,
    Intersect,
    Difference,
}

/// The canonical form of the union of `t` (phi already in `[0, 360]`).
pub(super) fn normalize(t: &[Trapezoid]) -> Vec<Trapezoid> {
    combine(t, &[], Op::Union)
}

/// `a op b`, canonical.
pub(super) fn combine(a: &[Trapezoid], b: &[Trapezoid], op: Op) -> Vec<Trapezoid> {
    let mut xs: Vec<f64> = a.iter().chain(b).flat_map(|t| [t.d0, t.d1]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|p, q| (*p - *q).abs() <= ANGLE_TOL_DEG);
    let mut sa = Active::new(a);
    let mut sb = Active::new(b);
    let mut out = Vec::new();
    // Buffers reused from strip to strip (a region operation runs per strip and per piece;
    // allocating there was a third of a plan's time).
    let mut scratch = Scratch::default();
    let (mut pa, mut pb) = (Vec::new(), Vec::new());
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        if x1 - x0 <= ANGLE_TOL_DEG {
            continue;
        }
        sa.slices_into(x0, x1, &mut pa);
        sb.slices_into(x0, x1, &mut pb);
        let skip = match op {
            Op::Union => pa.is_empty() && pb.is_empty(),
            Op::Intersect => pa.is_empty() || pb.is_empty(),
            Op::Difference => pa.is_empty(),
        };
        if !skip {
            strip_op(x0, x1, &pa, &pb, op, &mut out, &mut scratch);
        }
    }
    coalesce(out)
}

/// A side over the current piece: its values at the piece's two ends.
#[derive(Copy, Clone, Debug)]
struct Side {
    v0: f64,
    v1: f64,
}

impl Side {
    fn mid(self) -> f64 {
        0.5 * (self.v0 + self.v1)
    }
}

/// An interval of one cross-section over the current piece.
#[derive(Copy, Clone, Debug)]
struct Iv {
    lo: Side,
    hi: Side,
}

impl Iv {
    fn thick(&self) -> bool {
        self.hi.v0 - self.lo.v0 > ANGLE_TOL_DEG
            || self.hi.v1 - self.lo.v1 > ANGLE_TOL_DEG
            || self.hi.mid() - self.lo.mid() > ANGLE_TOL_DEG
    }
}

/// The working buffers of [`strip_op`].
#[derive(Default)]
struct Scratch {
    /// Slices of both operands by the bottom of their phi extent: (bottom, top, index).
    order: Vec<(f64, f64, usize)>,
    /// The slices whose extent reaches the current bottom: (top, index).
    active: Vec<(f64, usize)>,
    cuts: Vec<f64>,
    ia: Vec<Iv>,
    ib: Vec<Iv>,
    res: Vec<Iv>,
}

/// The operation on the slices `pa`, `pb` of one elementary strip `[x0, x1]`.
fn strip_op(
    x0: f64,
    x1: f64,
    pa: &[Trapezoid],
    pb: &[Trapezoid],
    op: Op,
    out: &mut Vec<Trapezoid>,
    sc: &mut Scratch,
) {
    // Sides can only cross between slices whose phi extents over the strip overlap (slices
    // stacked one above the other, the common case, have none): find those pairs by a sweep
    // over the extents, then their sides' crossings.
    let slice = |i: usize| {
        if i < pa.len() {
            &pa[i]
        } else {
            &pb[i - pa.len()]
        }
    };
    sc.order.clear();
    sc.order.extend(
        pa.iter()
            .chain(pb)
            .enumerate()
            .map(|(i, t)| (t.lo0.min(t.lo1), t.hi0.max(t.hi1), i)),
    );
    sc.order.sort_by(|p, q| p.0.total_cmp(&q.0));
    sc.cuts.clear();
    sc.cuts.extend([x0, x1]);
    sc.active.clear();
    for &(lo, hi, i) in &sc.order {
        sc.active.retain(|&(top, _)| top >= lo);
        for &(_, j) in &sc.active {
            let (a, b) = (slice(i), slice(j));
            for p in [(a.lo0, a.lo1), (a.hi0, a.hi1)] {
                for q in [(b.lo0, b.lo1), (b.hi0, b.hi1)] {
                    let (f0, f1) = (p.0 - q.0, p.1 - q.1);
                    if f0 * f1 < 0.0 {
                        sc.cuts.push(x0 + f0 / (f0 - f1) * (x1 - x0));
                    }
                }
            }
        }
        sc.active.push((hi, i));
    }
    sc.cuts.sort_by(f64::total_cmp);
    let at = |l: (f64, f64), u: f64| l.0 + (l.1 - l.0) * (u - x0) / (x1 - x0);
    for w in 0..sc.cuts.len().saturating_sub(1) {
        let (u0, u1) = (sc.cuts[w], sc.cuts[w + 1]);
        if u1 - u0 <= ANGLE_TOL_DEG {
            continue;
        }
        let side = |l: (f64, f64)| Side {
            v0: at(l, u0),
            v1: at(l, u1),
        };
        let ivs = |p: &[Trapezoid], into: &mut Vec<Iv>| {
            into.clear();
            into.extend(p.iter().map(|t| Iv {
                lo: side((t.lo0, t.lo1)),
                hi: side((t.hi0, t.hi1)),
            }));
            merge_in_place(into);
        };
        ivs(pa, &mut sc.ia);
        ivs(pb, &mut sc.ib);
        sc.res.clear();
        match op {
            Op::Union => {
                sc.res.extend_from_slice(&sc.ia);
                sc.res.extend_from_slice(&sc.ib);
                merge_in_place(&mut sc.res);
            }
            Op::Intersect => intersect(&sc.ia, &sc.ib, &mut sc.res),
            Op::Difference => difference(&sc.ia, &sc.ib, &mut sc.res),
        }
        // (Interpolation may overshoot the circle by a rounding error: clamp.)
        let c = |v: f64| v.clamp(0.0, 360.0);
        for iv in &sc.res {
            if !iv.thick() {
                continue;
            }
            let (lo0, lo1) = (c(iv.lo.v0), c(iv.lo.v1));
            out.push(Trapezoid {
                d0: u0,
                d1: u1,
                lo0,
                lo1,
                hi0: c(iv.hi.v0).max(lo0),
                hi1: c(iv.hi.v1).max(lo1),
            });
        }
    }
}

/// Sorted, with overlapping and touching intervals merged (no sides cross in the piece, so the
/// order at the middle holds throughout), in place.
fn merge_in_place(v: &mut Vec<Iv>) {
    v.retain(Iv::thick);
    v.sort_by(|p, q| p.lo.mid().total_cmp(&q.lo.mid()));
    let mut n = 0;
    for k in 0..v.len() {
        let iv = v[k];
        if n > 0 && iv.lo.mid() <= v[n - 1].hi.mid() + ANGLE_TOL_DEG {
            if iv.hi.mid() > v[n - 1].hi.mid() {
                v[n - 1].hi = iv.hi;
            }
        } else {
            v[n] = iv;
            n += 1;
        }
    }
    v.truncate(n);
}

fn intersect(a: &[Iv], b: &[Iv], out: &mut Vec<Iv>) {
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let lo = if a[i].lo.mid() >= b[j].lo.mid() {
            a[i].lo
        } else {
            b[j].lo
        };
        let hi = if a[i].hi.mid() <= b[j].hi.mid() {
            a[i].hi
        } else {
            b[j].hi
        };
        if hi.mid() > lo.mid() {
            out.push(Iv { lo, hi });
        }
        if a[i].hi.mid() <= b[j].hi.mid() {
            i += 1;
        } else {
            j += 1;
        }
    }
}

fn difference(a: &[Iv], b: &[Iv], out: &mut Vec<Iv>) {
    for x in a {
        let mut lo = x.lo;
        for y in b {
            if y.hi.mid() <= lo.mid() || y.lo.mid() >= x.hi.mid() {
                continue;
            }
            if y.lo.mid() > lo.mid() {
                out.push(Iv { lo, hi: y.lo });
            }
            if y.hi.mid() > lo.mid() {
                lo = y.hi;
            }
        }
        if x.hi.mid() > lo.mid() {
            out.push(Iv { lo, hi: x.hi });
        }
    }
}

/// A sweep over delta keeping the trapezoids that span the current strip (cost per strip: the
/// number of active trapezoids).
pub(super) struct Active<'a> {
    set: &'a [Trapezoid],
    by_start: Vec<usize>,
    next: usize,
    active: Vec<usize>,
}

impl<'a> Active<'a> {
    pub(super) fn new(set: &'a [Trapezoid]) -> Self {
        let mut by_start: Vec<usize> = (0..set.len()).collect();
        by_start.sort_by(|&i, &j| set[i].d0.total_cmp(&set[j].d0));
        Active {
            set,
            by_start,
            next: 0,
            active: Vec::new(),
        }
    }
    /// The trapezoids spanning `[x0, x1]` (called with increasing strips), restricted to it.
    pub(super) fn slices(&mut self, x0: f64, x1: f64) -> Vec<Trapezoid> {
        let mut v = Vec::new();
        self.slices_into(x0, x1, &mut v);
        v
    }
    /// [`Active::slices`] into `out` (cleared first).
    pub(super) fn slices_into(&mut self, x0: f64, x1: f64, out: &mut Vec<Trapezoid>) {
        while self.next < self.by_start.len()
            && self.set[self.by_start[self.next]].d0 <= x0 + ANGLE_TOL_DEG
        {
            self.active.push(self.by_start[self.next]);
            self.next += 1;
        }
        let set = self.set;
        self.active.retain(|&i| set[i].d1 >= x1 - ANGLE_TOL_DEG);
        out.clear();
        out.extend(self.active.iter().map(|&i| {
            let t = &set[i];
            Trapezoid {
                d0: x0,
                d1: x1,
                lo0: t.lo(x0),
                lo1: t.lo(x1),
                hi0: t.hi(x0),
                hi1: t.hi(x1),
            }
        }));
    }
}

/// Join consecutive trapezoids that continue each other along straight sides; sorted by left
/// side, then bottom.
pub(super) fn coalesce(mut v: Vec<Trapezoid>) -> Vec<Trapezoid> {
    v.sort_by(|p, q| p.d0.total_cmp(&q.d0).then(p.lo0.total_cmp(&q.lo0)));
    let mut out: Vec<Trapezoid> = Vec::with_capacity(v.len());
    // The trapezoids of `out` not yet ended before the current delta (the groups come by
    // increasing left side, so one that ended earlier is never continued): each continuation
    // is found among the few ending at the current delta.
    let mut open: Vec<usize> = Vec::new();
    let mut cands: Vec<usize> = Vec::new();
    let mut used: Vec<bool> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let d0 = v[i].d0;
        let mut j = i;
        while j < v.len() && v[j].d0 - d0 <= ANGLE_TOL_DEG {
            j += 1;
        }
        // Candidates ending here, by bottom.
        open.retain(|&c| out[c].d1 >= d0 - ANGLE_TOL_DEG);
        cands.clear();
        cands.extend(
            open.iter()
                .copied()
                .filter(|&c| (out[c].d1 - d0).abs() <= ANGLE_TOL_DEG),
        );
        cands.sort_by(|&a, &b| out[a].lo1.total_cmp(&out[b].lo1).then(a.cmp(&b)));
        used.clear();
        used.resize(cands.len(), false);
        for t in &v[i..j] {
            let from = cands.partition_point(|&c| out[c].lo1 < t.lo0 - ANGLE_TOL_DEG);
            let mut cont = None;
            for (m, &c) in cands.iter().enumerate().skip(from) {
                let o = &out[c];
                if o.lo1 > t.lo0 + ANGLE_TOL_DEG {
                    break;
                }
                if !used[m]
                    && (o.hi1 - t.hi0).abs() <= ANGLE_TOL_DEG
                    && collinear(o.d0, o.lo0, o.d1, o.lo1, t.d1, t.lo1)
                    && collinear(o.d0, o.hi0, o.d1, o.hi1, t.d1, t.hi1)
                {
                    cont = Some((m, c));
                    break;
                }
            }
            match cont {
                Some((m, c)) => {
                    used[m] = true;
                    out[c].d1 = t.d1;
                    out[c].lo1 = t.lo1;
                    out[c].hi1 = t.hi1;
                }
                None => {
                    out.push(*t);
                    open.push(out.len() - 1);
                }
            }
        }
        i = j;
    }
    out.sort_by(|p, q| p.d0.total_cmp(&q.d0).then(p.lo0.total_cmp(&q.lo0)));
    out
}

/// `true` when `(x2, y2)` continues the line through `(x0, y0)`, `(x1, y1)` (to within the
/// angle tolerance, measured as a phi offset at `x2`).
fn collinear(x0: f64, y0: f64, x1: f64, y1: f64, x2: f64, y2: f64) -> bool {
    if x1 - x0 <= 0.0 {
        return false;
    }
    let predicted = y1 + (y1 - y0) / (x1 - x0) * (x2 - x1);
    (predicted - y2).abs() <= ANGLE_TOL_DEG
}
