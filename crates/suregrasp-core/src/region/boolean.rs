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
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        if x1 - x0 <= ANGLE_TOL_DEG {
            continue;
        }
        let (pa, pb) = (sa.slices(x0, x1), sb.slices(x0, x1));
        let skip = match op {
            Op::Union => pa.is_empty() && pb.is_empty(),
            Op::Intersect => pa.is_empty() || pb.is_empty(),
            Op::Difference => pa.is_empty(),
        };
        if !skip {
            strip_op(x0, x1, &pa, &pb, op, &mut out);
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

/// The operation on the slices `pa`, `pb` of one elementary strip `[x0, x1]`.
fn strip_op(
    x0: f64,
    x1: f64,
    pa: &[Trapezoid],
    pb: &[Trapezoid],
    op: Op,
    out: &mut Vec<Trapezoid>,
) {
    // Sides can only cross between slices whose phi extents over the strip overlap (slices
    // stacked one above the other, the common case, have none): find those pairs by a sweep
    // over the extents, then their sides' crossings.
    let slices: Vec<&Trapezoid> = pa.iter().chain(pb).collect();
    let mut order: Vec<usize> = (0..slices.len()).collect();
    let ext = |t: &Trapezoid| (t.lo0.min(t.lo1), t.hi0.max(t.hi1));
    order.sort_by(|&i, &j| ext(slices[i]).0.total_cmp(&ext(slices[j]).0));
    let mut cuts = vec![x0, x1];
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let (lo, _) = ext(slices[i]);
        active.retain(|&j| ext(slices[j]).1 >= lo);
        for &j in &active {
            let (a, b) = (slices[i], slices[j]);
            for p in [(a.lo0, a.lo1), (a.hi0, a.hi1)] {
                for q in [(b.lo0, b.lo1), (b.hi0, b.hi1)] {
                    let (f0, f1) = (p.0 - q.0, p.1 - q.1);
                    if f0 * f1 < 0.0 {
                        cuts.push(x0 + f0 / (f0 - f1) * (x1 - x0));
                    }
                }
            }
        }
        active.push(i);
    }
    cuts.sort_by(f64::total_cmp);
    let at = |l: (f64, f64), u: f64| l.0 + (l.1 - l.0) * (u - x0) / (x1 - x0);
    for w in cuts.windows(2) {
        let (u0, u1) = (w[0], w[1]);
        if u1 - u0 <= ANGLE_TOL_DEG {
            continue;
        }
        let side = |l: (f64, f64)| Side {
            v0: at(l, u0),
            v1: at(l, u1),
        };
        let ivs = |p: &[Trapezoid]| {
            merged(
                p.iter()
                    .map(|t| Iv {
                        lo: side((t.lo0, t.lo1)),
                        hi: side((t.hi0, t.hi1)),
                    })
                    .collect(),
            )
        };
        let (ia, ib) = (ivs(pa), ivs(pb));
        let res = match op {
            Op::Union => merged(ia.into_iter().chain(ib).collect()),
            Op::Intersect => intersect(&ia, &ib),
            Op::Difference => difference(&ia, &ib),
        };
        // (Interpolation may overshoot the circle by a rounding error: clamp.)
        let c = |v: f64| v.clamp(0.0, 360.0);
        for iv in res {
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
/// order at the middle holds throughout).
fn merged(mut v: Vec<Iv>) -> Vec<Iv> {
    v.retain(Iv::thick);
    v.sort_by(|p, q| p.lo.mid().total_cmp(&q.lo.mid()));
    let mut out: Vec<Iv> = Vec::with_capacity(v.len());
    for iv in v {
        match out.last_mut() {
            Some(cur) if iv.lo.mid() <= cur.hi.mid() + ANGLE_TOL_DEG => {
                if iv.hi.mid() > cur.hi.mid() {
                    cur.hi = iv.hi;
                }
            }
            _ => out.push(iv),
        }
    }
    out
}

fn intersect(a: &[Iv], b: &[Iv]) -> Vec<Iv> {
    let mut out = Vec::new();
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
    out
}

fn difference(a: &[Iv], b: &[Iv]) -> Vec<Iv> {
    let mut out = Vec::new();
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
    out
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

/// Join consecutive trapezoids that continue each other along straight sides; sorted by left
/// side, then bottom.
pub(super) fn coalesce(mut v: Vec<Trapezoid>) -> Vec<Trapezoid> {
    v.sort_by(|p, q| p.d0.total_cmp(&q.d0).then(p.lo0.total_cmp(&q.lo0)));
    let mut out: Vec<Trapezoid> = Vec::with_capacity(v.len());
    // Trapezoids of `out` by where they end (quantised; neighbours looked up too), so that each
    // continuation is found among the few ending at the same delta with the same bottom.
    let key = |d: f64| (d / COALESCE_KEY).round() as i64;
    let mut by_end: std::collections::HashMap<i64, Vec<usize>> = Default::default();
    let mut i = 0;
    while i < v.len() {
        let d0 = v[i].d0;
        let mut j = i;
        while j < v.len() && v[j].d0 - d0 <= ANGLE_TOL_DEG {
            j += 1;
        }
        // Candidates ending here, by bottom.
        let k = key(d0);
        let mut cands: Vec<usize> = (k - 1..=k + 1)
            .filter_map(|k| by_end.get(&k))
            .flatten()
            .copied()
            .filter(|&c| (out[c].d1 - d0).abs() <= ANGLE_TOL_DEG)
            .collect();
        cands.sort_by(|&a, &b| out[a].lo1.total_cmp(&out[b].lo1).then(a.cmp(&b)));
        cands.dedup();
        let mut used = vec![false; cands.len()];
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
            let idx = match cont {
                Some((m, c)) => {
                    used[m] = true;
                    out[c].d1 = t.d1;
                    out[c].lo1 = t.lo1;
                    out[c].hi1 = t.hi1;
                    c
                }
                None => {
                    out.push(*t);
                    out.len() - 1
                }
            };
            by_end.entry(key(out[idx].d1)).or_default().push(idx);
        }
        i = j;
    }
    out.sort_by(|p, q| p.d0.total_cmp(&q.d0).then(p.lo0.total_cmp(&q.lo0)));
    out
}

/// The quantum (degrees) of the end-delta index in [`coalesce`]: well above the tolerance, so
/// equal ends fall in one key or its neighbour.
const COALESCE_KEY: f64 = 1e-6;

/// `true` when `(x2, y2)` continues the line through `(x0, y0)`, `(x1, y1)` (to within the
/// angle tolerance, measured as a phi offset at `x2`).
fn collinear(x0: f64, y0: f64, x1: f64, y1: f64, x2: f64, y2: f64) -> bool {
    if x1 - x0 <= 0.0 {
        return false;
    }
    let predicted = y1 + (y1 - y0) / (x1 - x0) * (x2 - x1);
    (predicted - y2).abs() <= ANGLE_TOL_DEG
}
