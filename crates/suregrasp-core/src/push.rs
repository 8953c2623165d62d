//! Pushing with one plane: the exact push-stability diagram (Section III, Figures 10-24).
//!
//! **Rotation in a vertex band.** While the plane touches vertex `V` (first-contact band
//! `(xi_V, xi_{V-1})`, Figure 10), Mason's three rays vote about the COF (Figure 5). With
//! `phi_c` the plane orientation whose normal points at the COF (Figure 11) and `beta_c` the
//! clockwise angle of the ray from `V` to the COF (Figure 15), `phi_c = beta_c + 90` and the
//! decision lines are `phi = phi_c + alpha` (R_l, Figure 13), `phi = phi_c - alpha` (R_r,
//! Figure 14) and `phi = delta + beta_c` (R_p, Figure 16). The tally (Figure 17) is a majority
//! of three, which is the median, so the part turns clockwise (down) exactly when
//!
//! ```text
//! phi < T_V(delta) = clamp(delta + phi_c - 90, phi_c - alpha, phi_c + alpha)
//! ```
//!
//! and counter-clockwise (up) above it: each band holds at most one (divergent) rotation
//! boundary, horizontal then 45 degrees then horizontal, with bends at `delta = 90 -+ alpha`
//! for every vertex. (`phi_c` is taken in the branch within 90 degrees of the band, where the
//! votes' comparisons are linear: `|phi - phi_c| < 90` for every phi in the band.)
//!
//! **Stability and regions.** Edge `e_k` is stable at `delta` iff the flow just above `xi_k` is
//! down and just below is up (Figure 18's convergent boundary). Since `T_V` is nondecreasing in
//! delta, band `V` has a downward part iff `delta > d_down(V)` and an upward part iff
//! `delta < d_up(V)`, so each edge is stable on one delta interval; its ends are the paper's
//! dashed vertical boundaries (Figures 19-23). The edge-stability region of `e_k` at a delta
//! runs from the first band below `xi_k` with a downward part to the first band above with an
//! upward part, each boundary being `clamp(T_V, band)`. When no edge is stable at a delta, every
//! band turns the same way and the part rolls forever there (Figure 24).
//!
//! **Algorithm.** A sweep over delta through the `<= 2n` events `d_down`, `d_up`, holding the
//! bands with upward / downward parts and the stable edges in ordered sets: each event touches
//! O(1) regions, found by neighbour queries, so the diagram costs O(n log n) for an n-gon and
//! has O(n) trapezoids in total.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::part::Part;
//! use suregrasp_core::push::push_stability;
//! use suregrasp_core::diagram::{Label, Location};
//! let (square, _) = Part::new("square", &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None, 0.25).unwrap();
//! let d = push_stability(&square);
//! assert_eq!(d.regions.len(), 4);
//! // Pushed straight (delta = 90) with the plane 10 degrees off e1, the square settles on e1.
//! match d.locate(90.0, 10.0) {
//!     Location::Inside(r) => assert_eq!(d.regions[r].label, Label::Edge { edge: 0 }),
//!     other => panic!("{other:?}"),
//! }
//! ```

use crate::cof::CofRegion;
use crate::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label, LabelledRegion};
use crate::numeric::{norm360, FrictionAngles, ANGLE_TOL_DEG};
use crate::part::Part;
use crate::region::{Region, Trapezoid};
use std::collections::BTreeSet;

mod band;

use band::Switch;
pub use band::{bands, bands_robust, bands_under, Band};

/// One side of a region over a piece of delta: `c` of `band`, plus `shift` (0 or +-360).
#[derive(Copy, Clone, Debug, PartialEq)]
struct Side {
    band: usize,
    shift: f64,
}

#[derive(Clone, Debug)]
struct Piece {
    d0: f64,
    d1: f64,
    lower: Side,
    upper: Side,
}

/// Which bands have which flow property at the current delta.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Prop {
    SureDown,
    MaybeDown,
    SureUp,
    MaybeUp,
    /// The band's alpha sets change form here (`delta + phi_c - 90` passes `lo` or `hi`)
    /// without a set changing: stability for *some* friction value is re-evaluated.
    Form,
}

struct Sweep<'a> {
    bands: &'a [Band],
    sure_down: BTreeSet<usize>,
    maybe_down: BTreeSet<usize>,
    sure_up: BTreeSet<usize>,
    maybe_up: BTreeSet<usize>,
    /// Edge positions (edge position `b` is the bottom edge of band `b`) stable for every
    /// friction value.
    stable: BTreeSet<usize>,
    /// Edge positions stable for some friction value (equal to `stable` for one value).
    maybe_stable: BTreeSet<usize>,
}

impl Sweep<'_> {
    fn n(&self) -> usize {
        self.bands.len()
    }
    fn set(&mut self, p: Prop) -> &mut BTreeSet<usize> {
        match p {
            Prop::SureDown => &mut self.sure_down,
            Prop::MaybeDown => &mut self.maybe_down,
            Prop::SureUp => &mut self.sure_up,
            Prop::MaybeUp | Prop::Form => &mut self.maybe_up,
        }
    }
    fn below(&self, e: usize) -> usize {
        (e + self.n() - 1) % self.n()
    }
    fn is_stable(&self, e: usize) -> bool {
        self.sure_down.contains(&e) && self.sure_up.contains(&self.below(e))
    }
    /// Stable for some friction value of the interval at `probe` (a delta inside the current
    /// strip): one value must make band `e` turn down above the edge and the band below turn
    /// up below it at once.
    fn is_maybe_stable(&self, e: usize, probe: f64) -> bool {
        if !(self.maybe_down.contains(&e) && self.maybe_up.contains(&self.below(e))) {
            return false;
        }
        match (
            self.bands[e].down_alphas(probe),
            self.bands[self.below(e)].up_alphas(probe),
        ) {
            (Some((a, b)), Some((c, d))) => a.max(c) <= b.min(d),
            _ => false,
        }
    }
    /// Top of the region of a stable edge at position `e`: the first band at or above it that
    /// may turn up (its `c_min`).
    fn upper(&self, e: usize) -> Side {
        match self.maybe_up.range(e..).next() {
            Some(&band) => Side { band, shift: 0.0 },
            None => Side {
                band: *self
                    .maybe_up
                    .iter()
                    .next()
                    .expect("a stable edge has an up band"),
                shift: 360.0,
            },
        }
    }
    /// Bottom: the first band below that may turn down (its `c_max`).
    fn lower(&self, e: usize) -> Side {
        match self.maybe_down.range(..e).next_back() {
            Some(&band) => Side { band, shift: 0.0 },
            None => Side {
                band: *self
                    .maybe_down
                    .iter()
                    .next_back()
                    .expect("a stable edge has a down band"),
                shift: -360.0,
            },
        }
    }
    fn stable_at_or_below(&self, b: usize) -> Option<usize> {
        self.stable
            .range(..=b)
            .next_back()
            .or_else(|| self.stable.iter().next_back())
            .copied()
    }
    fn stable_above(&self, b: usize) -> Option<usize> {
        self.stable
            .range(b + 1..)
            .next()
            .or_else(|| self.stable.iter().next())
            .copied()
    }
}

/// The push-stability diagram of `part` (Figure 23), exact.
///
/// Regions are labelled [`Label::Edge`] (the edge that ends flat against the plane) or
/// [`Label::Rolls`] (no edge is stable at that delta: Figure 24).
pub fn push_stability(part: &Part) -> Diagram {
    push_stability_robust(part, FrictionAngles::fixed(part.alpha()))
}

/// The push-stability diagram guaranteed for every friction angle in `[alpha_lo, alpha_hi]`
/// (degrees), exact (Section VI, "indeterminate stability", Figure 63).
///
/// A region of `e_k` holds the moves that end on `e_k` whatever the friction: `e_k` must be
/// stable for every value, the flow above it surely down and below it surely up. Where the
/// rotation sense depends on the friction value the move is in no region. The rolling region
/// holds the deltas where no edge is stable for any value. With `alpha_lo == alpha_hi` this is
/// [`push_stability`].
pub fn push_stability_robust(part: &Part, alpha: FrictionAngles) -> Diagram {
    push_stability_regions(part, alpha).0
}

/// One edge's push-stability region with phi unwrapped around the edge-flat line: `xi` (in
/// `[0, 360)`) lies inside it at every delta where the edge is stable, and each start's
/// trajectory runs straight to `xi` in this branch. The combined diagrams clip trajectories to
/// squeeze basins in this branch (on the cylinder the region alone would not say which way
/// round a start turns).
#[derive(Clone, Debug, PartialEq)]
pub struct PushRegion {
    /// 0-based edge index.
    pub edge: usize,
    /// `xi` of the edge, degrees in `[0, 360)`.
    pub xi: f64,
    /// The region's trapezoids, phi unwrapped around `xi` (not canonical).
    pub traps: Vec<Trapezoid>,
}

/// The push-stability diagram guaranteed for every friction angle in `alpha` and every COF in
/// `cof` ([`crate::cof`]): exact, since each region's conditions are on one band each.
pub fn push_stability_under(part: &Part, alpha: FrictionAngles, cof: &CofRegion) -> Diagram {
    push_stability_regions_under(part, alpha, cof).0
}

/// [`push_stability_robust`] and each edge's region unwrapped around its edge-flat line.
pub fn push_stability_regions(part: &Part, alpha: FrictionAngles) -> (Diagram, Vec<PushRegion>) {
    push_stability_regions_under(part, alpha, &CofRegion::Point)
}

/// [`push_stability_under`] and each edge's region unwrapped around its edge-flat line.
pub fn push_stability_regions_under(
    part: &Part,
    alpha: FrictionAngles,
    cof: &CofRegion,
) -> (Diagram, Vec<PushRegion>) {
    let (alpha_lo, alpha_hi) = (alpha.lo, alpha.hi);
    let bands = bands_under(part, alpha, cof);
    // One friction value and a known COF: every band's boundary is one line.
    let single = alpha_lo == alpha_hi && bands.iter().all(Band::cof_known);
    let n = bands.len();
    let mut sweep = Sweep {
        bands: &bands,
        sure_down: BTreeSet::new(),
        maybe_down: BTreeSet::new(),
        sure_up: BTreeSet::new(),
        maybe_up: BTreeSet::new(),
        stable: BTreeSet::new(),
        maybe_stable: BTreeSet::new(),
    };
    // State just after delta = 0: every switch lies in [90 - alpha, 90 + alpha] inside (0, 180).
    let mut events: Vec<(f64, usize, Prop)> = Vec::new();
    for (b, band) in bands.iter().enumerate() {
        for (p, sw, down) in [
            (Prop::SureDown, band.sure_down, true),
            (Prop::MaybeDown, band.maybe_down, true),
            (Prop::SureUp, band.sure_up, false),
            (Prop::MaybeUp, band.maybe_up, false),
        ] {
            let holds = if down {
                sw.holds_above(0.0)
            } else {
                sw.holds_below(0.0)
            };
            if holds {
                sweep.set(p).insert(b);
            }
            if let Switch::At(d) = sw {
                events.push((d, b, p));
            }
        }
        if !single {
            for d in band.form_deltas() {
                if d > 0.0 && d < 180.0 {
                    events.push((d, b, Prop::Form));
                }
            }
        }
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)));
    // A delta inside the strip that follows an event batch ending at index `j`.
    let probe_after = |d: f64, j: usize| 0.5 * (d + events.get(j).map_or(180.0, |e| e.0));
    let first_probe = probe_after(0.0, 0);
    for e in 0..n {
        if sweep.is_stable(e) {
            sweep.stable.insert(e);
        }
        if sweep.is_maybe_stable(e, first_probe) {
            sweep.maybe_stable.insert(e);
        }
    }

    // Open regions by edge position: their pieces so far.
    let mut open: std::collections::HashMap<usize, Vec<Piece>> = Default::default();
    let mut done: Vec<(usize, Vec<Piece>)> = Vec::new();
    for &e in &sweep.stable {
        open.insert(
            e,
            vec![Piece {
                d0: 0.0,
                d1: f64::NAN,
                lower: sweep.lower(e),
                upper: sweep.upper(e),
            }],
        );
    }
    let mut rolling: Vec<(f64, f64)> = Vec::new();
    let mut roll_start = if sweep.maybe_stable.is_empty() {
        Some(0.0)
    } else {
        None
    };

    let mut i = 0;
    while i < events.len() {
        // Batch the events at (numerically) the same delta: ties are ordinary (Section III's
        // triangle has T lines meeting edge lines exactly at shared deltas).
        let d = events[i].0;
        let mut j = i;
        while j < events.len() && events[j].0 - d <= ANGLE_TOL_DEG {
            j += 1;
        }
        let batch = &events[i..j];
        i = j;
        let mut touched: BTreeSet<usize> = BTreeSet::new();
        let near = |s: &Sweep, b: usize, t: &mut BTreeSet<usize>| {
            t.insert(b);
            t.insert((b + 1) % n);
            t.extend(s.stable_at_or_below(b));
            t.extend(s.stable_above(b));
        };
        for &(_, b, _) in batch {
            near(&sweep, b, &mut touched);
        }
        for &(_, b, p) in batch {
            // Down properties switch on as delta grows, up properties off (T is nondecreasing).
            match p {
                Prop::SureDown | Prop::MaybeDown => sweep.set(p).insert(b),
                Prop::SureUp | Prop::MaybeUp => sweep.set(p).remove(&b),
                Prop::Form => false,
            };
        }
        let probe = probe_after(d, j);
        for &(_, b, _) in batch {
            for e in [b, (b + 1) % n] {
                if sweep.is_stable(e) {
                    sweep.stable.insert(e);
                } else {
                    sweep.stable.remove(&e);
                }
                if sweep.is_maybe_stable(e, probe) {
                    sweep.maybe_stable.insert(e);
                } else {
                    sweep.maybe_stable.remove(&e);
                }
            }
        }
        for &(_, b, _) in batch {
            near(&sweep, b, &mut touched);
        }
        for e in touched {
            let now = sweep.stable.contains(&e);
            match (open.get_mut(&e), now) {
                (Some(pieces), true) => {
                    let (lower, upper) = (sweep.lower(e), sweep.upper(e));
                    let last = pieces.last_mut().expect("open regions have a piece");
                    if last.lower != lower || last.upper != upper {
                        last.d1 = d;
                        pieces.push(Piece {
                            d0: d,
                            d1: f64::NAN,
                            lower,
                            upper,
                        });
                    }
                }
                (Some(_), false) => {
                    let mut pieces = open.remove(&e).expect("checked");
                    pieces.last_mut().expect("non-empty").d1 = d;
                    done.push((e, pieces));
                }
                (None, true) => {
                    open.insert(
                        e,
                        vec![Piece {
                            d0: d,
                            d1: f64::NAN,
                            lower: sweep.lower(e),
                            upper: sweep.upper(e),
                        }],
                    );
                }
                (None, false) => {}
            }
        }
        match (roll_start, sweep.maybe_stable.is_empty()) {
            (None, true) => roll_start = Some(d),
            (Some(s), false) => {
                rolling.push((s, d));
                roll_start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = roll_start {
        rolling.push((s, 180.0));
    }
    for (e, mut pieces) in open {
        pieces.last_mut().expect("non-empty").d1 = 180.0;
        done.push((e, pieces));
    }
    // Stable output order: by edge index.
    let edge_of = |e: usize| (n - e) % n;
    done.sort_by_key(|(e, _)| edge_of(*e));

    let mut regions = Vec::new();
    let mut unwrapped = Vec::new();
    let mut by_edge: std::collections::BTreeMap<usize, Vec<Trapezoid>> = Default::default();
    let mut boundaries = Vec::new();
    for (e, pieces) in &done {
        let edge = edge_of(*e);
        let xi = if *e == 0 { 0.0 } else { bands[*e].lo };
        let mut traps = Vec::new();
        for p in pieces {
            if p.d1 - p.d0 <= ANGLE_TOL_DEG {
                continue;
            }
            let (lb, ub) = (&bands[p.lower.band], &bands[p.upper.band]);
            let mut cuts: Vec<f64> = vec![p.d0, p.d1];
            cuts.extend(
                lb.bends()
                    .chain(ub.bends())
                    .filter(|&x| x > p.d0 && x < p.d1),
            );
            cuts.sort_by(f64::total_cmp);
            cuts.dedup_by(|a, b| (*a - *b).abs() <= ANGLE_TOL_DEG);
            // The region's bottom and top on the same band a turn apart: the edge is the only
            // one reached, from both sides of that band's divergent line (or strip), so every
            // start reaches it whatever the friction: the whole circle. (With a friction
            // interval the strip between the two is not left out: both ways lead here.)
            let whole =
                p.lower.band == p.upper.band && (p.upper.shift - p.lower.shift - 360.0).abs() < 1.0;
            for w in cuts.windows(2) {
                let (lo0, lo1) = (
                    lb.c_max(w[0]) + p.lower.shift,
                    lb.c_max(w[1]) + p.lower.shift,
                );
                let t = Trapezoid {
                    d0: w[0],
                    d1: w[1],
                    lo0,
                    lo1,
                    hi0: if whole {
                        lo0 + 360.0
                    } else {
                        ub.c_min(w[0]) + p.upper.shift
                    },
                    hi1: if whole {
                        lo1 + 360.0
                    } else {
                        ub.c_min(w[1]) + p.upper.shift
                    },
                };
                // A divergent line is the top of one region and the bottom of the next; with a
                // friction interval (or a COF region) the two differ and both are drawn.
                boundaries.push(Boundary::wrapped(
                    BoundaryKind::Divergent,
                    [t.d0, t.hi0],
                    [t.d1, t.hi1],
                ));
                if !single {
                    boundaries.push(Boundary::wrapped(
                        BoundaryKind::Divergent,
                        [t.d0, t.lo0],
                        [t.d1, t.lo1],
                    ));
                }
                traps.push(t);
            }
        }
        if traps.is_empty() {
            continue;
        }
        let (first, last) = (traps[0], traps[traps.len() - 1]);
        boundaries.push(Boundary::wrapped(
            BoundaryKind::Convergent,
            [first.d0, xi],
            [last.d1, xi],
        ));
        if first.d0 > 0.0 {
            boundaries.push(Boundary::wrapped(
                BoundaryKind::Partial,
                [first.d0, first.lo0],
                [first.d0, first.hi0],
            ));
        }
        if last.d1 < 180.0 {
            boundaries.push(Boundary::wrapped(
                BoundaryKind::Partial,
                [last.d1, last.lo1],
                [last.d1, last.hi1],
            ));
        }
        by_edge.entry(edge).or_default().extend(traps);
    }
    for (edge, traps) in by_edge {
        let xi = norm360(part.xi(edge));
        regions.push(LabelledRegion {
            label: Label::Edge { edge },
            final_phi: Some(xi),
            region: Region::new(traps.clone()),
        });
        unwrapped.push(PushRegion { edge, xi, traps });
    }
    let boundaries = boundaries.into_iter().flatten().collect();
    rolling.retain(|(a, b)| b - a > ANGLE_TOL_DEG);
    if !rolling.is_empty() {
        regions.push(LabelledRegion {
            label: Label::Rolls,
            final_phi: None,
            region: Region::full_strips(&rolling),
        });
    }
    (
        Diagram {
            kind: DiagramKind::PushStability,
            alpha: alpha_lo,
            regions,
            boundaries,
        },
        unwrapped,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(pts: &[[f64; 2]], cof: Option<[f64; 2]>, mu: f64) -> Part {
        Part::new("t", pts, cof, mu).unwrap().0
    }

    #[test]
    fn bands_tile_the_circle() {
        let p = part(
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        );
        let b = bands(&p);
        assert_eq!(b[0].lo, 0.0);
        assert_eq!(b[2].hi, 360.0);
        for w in b.windows(2) {
            assert_eq!(w[0].hi, w[1].lo);
        }
        for band in &b {
            assert!((band.phi_c - 0.5 * (band.lo + band.hi)).abs() < 180.0);
        }
    }

    #[test]
    fn areas_partition_the_pushing_space() {
        let p = part(
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        );
        let d = push_stability(&p);
        let total: f64 = d.regions.iter().map(|r| r.region.area()).sum();
        assert!((total - 180.0 * 360.0).abs() < 1e-6, "{total}");
    }
}
