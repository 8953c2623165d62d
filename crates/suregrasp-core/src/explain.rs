//! Answers that explain: why a move is not guaranteed (which outcomes are possible there and
//! what decides between them), and for each reachable grasp the nearest guaranteed move.
//!
//! **Why** ([`explain`]). The guaranteed diagram (Section VI) is the nominal one cut down twice:
//! to the moves whose outcome is the same for every friction value of the interval (and every
//! COF of the region), then eroded by the uncertainty rectangle. The reason is read off in
//! that order, from the first step the move fails:
//!
//! 1. `delta` outside `(0, 180)`: not a push ([`WhyKind::InvalidDelta`]); a certain (V-V) wedge
//!    is no grasp ([`WhyKind::Wedges`], Figure 41).
//! 2. The rectangle `delta +- U_delta, phi +- U_phi`: where the move is guaranteed without the
//!    pose and direction bounds, either `delta +- U_delta` leaves `(0, 180)`
//!    ([`WhyKind::DeltaRange`]) or the rectangle reaches moves outside the move's region
//!    ([`WhyKind::Rectangle`]): the outcomes are the labels of every region it meets, exactly
//!    (region intersections), and `uncovered` says whether it also meets moves with no
//!    guaranteed outcome.
//! 3. At the exact pose, per friction value: the move lies on a drawn boundary of the nominal
//!    diagram ([`WhyKind::OnBoundary`], with the boundary's kind: divergent, partial, seek,
//!    avoidance, outline; Figures 18, 23, 42) and the outcomes are the regions touching it; or
//!    in no region at all, and the motion is taken apart: a squeeze ends as plane #1 first or
//!    as plane #2 first decides ([`WhyKind::FirstTouch`], Figure 46); a push phase that never
//!    settles ([`WhyKind::Rolls`], Figure 24); a push whose trajectory crosses several squeeze
//!    basins, so where the second plane arrives decides ([`WhyKind::Trajectory`], Figure 44).
//! 4. Under a friction interval, the outcomes at the exact pose are collected over the
//!    interval; when they differ, friction decides ([`WhyKind::Friction`], Figure 63), with the
//!    friction coefficients each outcome was seen at. Under a COF region a move whose
//!    outcome is the same at the part's own COF depends on where the COF lies
//!    ([`WhyKind::Cof`]).
//!
//! Steps 2 and 3 are exact (region geometry and the diagram's own boundaries). Step 4 samples
//! the interval at [`FRICTION_SAMPLES`] evenly spaced friction angles (both ends included) and
//! bisects between any two samples whose outcomes differ, down to [`FRICTION_BISECT_DEG`]:
//! every outcome lying between two differing samples is found (the bracket always holds its
//! band of friction), and the `mu` range each outcome is reported with is the lowest and
//! highest coefficient it was met at. An outcome that appears and disappears again between
//! two samples that agree (a band narrower than one step, 1/32 of the interval) may be
//! missing from the list; the guarantee itself (the diagram) is exact.
//!
//! **Nearest guaranteed move** ([`nearest`]). For each region of a grasp (or an edge, for a
//! push) of the guaranteed diagram: its exact max-norm distance from the move on the cylinder
//! ([`Region::distance`]: the metric the margins use), and a move of the region within
//! [`NEAREST_SLACK_DEG`] beyond that distance, the best move of the region cut to that square
//! (so it lies strictly inside and is guaranteed).
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::analysis::{Analysis, Spec};
//! use suregrasp_core::diagram::Move;
//! use suregrasp_core::explain::WhyKind;
//! use suregrasp_core::motion::Motion;
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
//! // A push on the divergent line between the regions of e1 and e2 (Figure 23).
//! let mv = Move { delta: 30.0, phi: 263.65980825409014 };
//! assert!(!a.query(Motion::Push, mv).guaranteed);
//! let why = suregrasp_core::explain::explain(&a, Motion::Push, mv).unwrap();
//! assert_eq!(why.kind, WhyKind::OnBoundary);
//! assert_eq!(why.outcomes.len(), 2); // e1 on one side, e2 on the other
//! assert!(why.sentence.contains("divergent"));
//! // The nearest guaranteed move of each edge region, and it is guaranteed.
//! for n in suregrasp_core::explain::nearest(&a, Motion::Push, mv) {
//!     assert!(a.query(Motion::Push, n.mv).guaranteed);
//! }
//! ```

use crate::analysis::{Analysis, Spec};
use crate::cof::CofRegion;
use crate::diagram::{BoundaryKind, Diagram, DiagramKind, Label, Location, Move};
use crate::motion::Motion;
use crate::numeric::{friction_angle, norm360};
use crate::region::{linf_to_segment, Region};
use crate::report::describe_label;
use crate::uncertainty::Uncertainty;
use serde::Serialize;

/// Friction angles sampled across an interval to collect the outcomes there (step 4).
pub const FRICTION_SAMPLES: usize = 33;
/// Between two sampled friction angles with different outcomes the interval is bisected down
/// to this width (degrees of friction angle).
pub const FRICTION_BISECT_DEG: f64 = 1e-4;
/// The nearest guaranteed move lies within this (degrees) beyond the exact distance.
pub const NEAREST_SLACK_DEG: f64 = 1e-3;
/// The most outcomes a sentence names.
const SENTENCE_NAMES: usize = 6;
/// A region or boundary this close (degrees, max-norm) to the move touches it.
const TOUCH_DEG: f64 = 1e-6;

/// What keeps a move from being guaranteed (see the module docs for the order).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WhyKind {
    /// `delta` outside `(0, 180)`.
    InvalidDelta,
    /// The move certainly wedges on two vertices: no grasp.
    Wedges,
    /// `delta +- U_delta` leaves `(0, 180)`.
    DeltaRange,
    /// The uncertainty rectangle reaches outside the move's region.
    Rectangle,
    /// On a boundary of the diagram ([`Why::boundary`] says which kind).
    OnBoundary,
    /// Either plane may touch first, and which one does decides.
    FirstTouch,
    /// The push phase never settles.
    Rolls,
    /// The push turns the part through several squeeze basins: when the second plane arrives
    /// decides.
    Trajectory,
    /// The friction coefficient decides.
    Friction,
    /// Where the COF lies in its region decides.
    Cof,
    /// No outcome is known here (none of the above applies).
    NoRegion,
}

/// One possible outcome of a move that is not guaranteed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Possible {
    /// The outcome.
    pub label: Label,
    /// Its final phi, degrees (none when rolling or wedging).
    pub final_phi: Option<f64>,
    /// Friction coefficients it was seen at (lowest, highest), under a friction interval.
    pub mu: Option<[f64; 2]>,
    /// The plane that touches first to reach it (1 or 2), for [`WhyKind::FirstTouch`].
    pub first: Option<u8>,
}

/// Why a move is not guaranteed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Why {
    /// The reason.
    pub kind: WhyKind,
    /// For [`WhyKind::OnBoundary`]: the boundary's kind.
    pub boundary: Option<BoundaryKind>,
    /// The outcomes possible there (may be empty: rolling, an invalid delta).
    pub outcomes: Vec<Possible>,
    /// The list may be incomplete: for [`WhyKind::Rectangle`] the rectangle also meets moves
    /// with no guaranteed outcome; for [`WhyKind::Trajectory`] and [`WhyKind::FirstTouch`] the
    /// push passes orientations from which squeezing has no certain outcome (outside every
    /// basin and sure avoidance region).
    pub uncovered: bool,
    /// The reason in a sentence (paper names with input indices).
    pub sentence: String,
}

/// The nearest guaranteed move reaching one grasp.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Nearest {
    /// The grasp (an edge for a push).
    pub label: Label,
    /// Its final phi, degrees.
    pub final_phi: Option<f64>,
    /// A guaranteed move (phi in `[0, 360)`), at most [`NEAREST_SLACK_DEG`] beyond `distance_deg`.
    pub mv: Move,
    /// The exact max-norm distance (degrees, phi on the cylinder) from the asked move to the
    /// region.
    pub distance_deg: f64,
}

/// What the move does at one friction value and the exact pose.
struct Local {
    kind: WhyKind,
    /// Some squeeze starts on the push's way have no certain outcome.
    uncovered: bool,
    boundary: Option<BoundaryKind>,
    /// `None` when inside a region (the outcome is certain there).
    outcomes: Vec<Possible>,
    certain: bool,
}

fn possible(label: Label, final_phi: Option<f64>) -> Possible {
    Possible {
        label,
        final_phi,
        mu: None,
        first: None,
    }
}

fn push_unique(v: &mut Vec<Possible>, p: Possible) {
    if !v
        .iter()
        .any(|q| q.label == p.label && same_phi(q.final_phi, p.final_phi) && q.first == p.first)
    {
        v.push(p);
    }
}

fn same_phi(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(x), Some(y)) => crate::numeric::norm180(x - y).abs() <= 1e-6,
        (None, None) => true,
        _ => false,
    }
}

/// The analysis at one friction coefficient, the part's own COF, the same untouchable edges.
fn at_mu(a: &Analysis, mu: f64) -> Analysis {
    Analysis::new(
        a.part(),
        &Spec {
            uncertainty: Uncertainty::exact(mu),
            avoid: a.avoided().to_vec(),
            cof: CofRegion::Point,
        },
    )
    .expect("the spec was valid")
}

/// The same spec without the pose and direction bounds.
fn unbounded(a: &Analysis) -> Analysis {
    let u = a.spec().uncertainty;
    Analysis::new(
        a.part(),
        &Spec {
            uncertainty: Uncertainty {
                phi: 0.0,
                ori: 0.0,
                delta: 0.0,
                ..u
            },
            ..a.spec().clone()
        },
    )
    .expect("the spec was valid")
}

/// Regions of `d` touching the move, and the kinds of the boundaries through it.
fn touching(d: &Diagram, mv: Move) -> (Vec<Possible>, Option<BoundaryKind>) {
    let mut out = Vec::new();
    for r in &d.regions {
        if r.region.distance(mv.delta, mv.phi) <= TOUCH_DEG {
            push_unique(&mut out, possible(r.label, r.final_phi));
        }
    }
    let phi = norm360(mv.phi);
    let on = |k: BoundaryKind| {
        d.boundaries.iter().any(|b| {
            b.kind == k
                && [-360.0, 0.0, 360.0]
                    .iter()
                    .any(|m| linf_to_segment([mv.delta, phi + m], b.from, b.to) <= TOUCH_DEG)
        })
    };
    let kind = [
        BoundaryKind::Divergent,
        BoundaryKind::Partial,
        BoundaryKind::Seek,
        BoundaryKind::Avoidance,
        BoundaryKind::Convergent,
        BoundaryKind::Outline,
    ]
    .into_iter()
    .find(|&k| on(k));
    (out, kind)
}

/// The move in one single-friction analysis, at the exact pose.
fn local(a: &Analysis, motion: Motion, mv: Move) -> Local {
    let d = a.diagram(motion.diagram_kind());
    if let Location::Inside(i) = d.locate(mv.delta, mv.phi) {
        let r = &d.regions[i];
        let kind = if matches!(r.label, Label::Wedged { .. }) {
            WhyKind::Wedges
        } else {
            WhyKind::NoRegion
        };
        return Local {
            kind,
            uncovered: false,
            boundary: None,
            outcomes: vec![possible(r.label, r.final_phi)],
            certain: kind != WhyKind::Wedges,
        };
    }
    let (sides, boundary) = touching(&d, mv);
    if !sides.is_empty() {
        return Local {
            kind: WhyKind::OnBoundary,
            uncovered: false,
            boundary: boundary.or(Some(BoundaryKind::Outline)),
            outcomes: sides,
            certain: false,
        };
    }
    // In no region: take the motion apart.
    let none = |kind| Local {
        kind,
        uncovered: false,
        boundary: None,
        outcomes: Vec::new(),
        certain: false,
    };
    match motion {
        Motion::Push => none(WhyKind::NoRegion),
        Motion::Squeeze => {
            let mut outcomes = Vec::new();
            let mut uncovered = false;
            for (first, m) in [(1u8, Motion::Offset), (2u8, Motion::Offset2)] {
                let l = local(a, m, mv);
                uncovered |= l.uncovered;
                for mut p in l.outcomes {
                    p.first = Some(first);
                    push_unique(&mut outcomes, p);
                }
            }
            Local {
                kind: WhyKind::FirstTouch,
                uncovered,
                boundary: None,
                outcomes,
                certain: false,
            }
        }
        Motion::Offset | Motion::Offset2 | Motion::PushGrasp => {
            // The pushing plane's own move: plane #2 at phi + 180, delta reflected (Figure 45).
            let (pm, back) = if motion == Motion::Offset2 {
                (
                    Move {
                        delta: 180.0 - mv.delta,
                        phi: mv.phi + 180.0,
                    },
                    180.0,
                )
            } else {
                (mv, 0.0)
            };
            let push = a.diagram(DiagramKind::PushStability);
            let sa = a.diagram(DiagramKind::SeekAvoidance);
            let Location::Inside(i) = push.locate(pm.delta, pm.phi) else {
                return none(WhyKind::NoRegion);
            };
            let r = &push.regions[i];
            let Label::Edge { edge } = r.label else {
                return none(WhyKind::Rolls);
            };
            // Squeezing from the orientations the push passes (offset) or ends at (push-grasp),
            // in plane #1's phi.
            let xi = a.part().xi(edge);
            let (from, to) = if motion == Motion::PushGrasp {
                (xi, xi)
            } else {
                trajectory(a, edge, pm).unwrap_or((pm.phi, xi))
            };
            let (lo, hi) = if from <= to { (from, to) } else { (to, from) };
            let (lo, hi) = (lo - back, hi - back);
            let mut outcomes = Vec::new();
            let mut met = Vec::new();
            let arc = if hi - lo <= TOUCH_DEG {
                Region::band(89.0, 91.0, lo - TOUCH_DEG, hi + TOUCH_DEG)
            } else {
                Region::band(89.0, 91.0, lo, hi)
            };
            for s in &sa.regions {
                // The arc's ends count even where a basin meets it in a point only: the part
                // settled flat on a seek line is in that grasp.
                let at_end = [lo, hi]
                    .iter()
                    .any(|&e| s.region.distance(90.0, e) <= TOUCH_DEG);
                let x = s.region.intersect(&arc);
                if at_end || !x.is_empty() {
                    push_unique(&mut outcomes, possible(s.label, s.final_phi));
                }
                met.push(x);
            }
            let refs: Vec<&Region> = met.iter().collect();
            let mut uncovered = !arc.difference(&Region::union(&refs)).is_empty();
            // A seek line at an end (the settled orientation) is a grasp even where its
            // basin has no width (it borders an avoidance region, Figure 42).
            for sk in &a.ingredients().squeeze.seeks {
                if [lo, hi]
                    .iter()
                    .any(|&e| crate::numeric::norm180(e - sk.phi).abs() <= TOUCH_DEG)
                {
                    let label = Label::Grasp {
                        plane1: sk.pair.plane1,
                        plane2: sk.pair.plane2,
                    };
                    push_unique(&mut outcomes, possible(label, Some(norm360(sk.phi))));
                }
            }
            if hi - lo <= TOUCH_DEG && !outcomes.is_empty() {
                uncovered = false; // a point arc touching a basin or a seek line is decided
            }
            Local {
                kind: if motion == Motion::PushGrasp {
                    WhyKind::NoRegion
                } else {
                    WhyKind::Trajectory
                },
                uncovered,
                boundary: None,
                outcomes,
                certain: false,
            }
        }
    }
}

/// The push trajectory from `pm` to the edge-flat line of `edge`, in its own branch of phi
/// (the push region unwrapped around the edge turns the part straight to `xi`).
fn trajectory(a: &Analysis, edge: usize, pm: Move) -> Option<(f64, f64)> {
    let r = a
        .ingredients()
        .push_regions
        .iter()
        .find(|r| r.edge == edge)?;
    let phi = norm360(pm.phi);
    for t in &r.traps {
        if t.d0 <= pm.delta && pm.delta <= t.d1 {
            for k in -2..=2 {
                let p = phi + 360.0 * k as f64;
                if t.lo(pm.delta) <= p && p <= t.hi(pm.delta) {
                    return Some((p, r.xi));
                }
            }
        }
    }
    None
}

/// Why `mv` of `motion` is not guaranteed under `a`'s spec; `None` when it is.
pub fn explain(a: &Analysis, motion: Motion, mv: Move) -> Option<Why> {
    let u = a.spec().uncertainty;
    let mk = |kind, boundary, outcomes: Vec<Possible>, uncovered| {
        let mut w = Why {
            kind,
            boundary,
            outcomes,
            uncovered,
            sentence: String::new(),
        };
        w.sentence = sentence(a, &w, mv);
        w
    };
    if !(mv.delta > 0.0 && mv.delta < 180.0 && mv.phi.is_finite()) {
        return Some(mk(WhyKind::InvalidDelta, None, Vec::new(), false));
    }
    let g = a.diagram(motion.diagram_kind());
    if let Location::Inside(i) = g.locate(mv.delta, mv.phi) {
        let r = &g.regions[i];
        if !matches!(r.label, Label::Wedged { .. }) {
            return None;
        }
        return Some(mk(
            WhyKind::Wedges,
            None,
            vec![possible(r.label, r.final_phi)],
            false,
        ));
    }
    let bounded = u.phi_total() > 0.0 || u.delta > 0.0;
    let d0 = if bounded { unbounded(a) } else { a.clone() };
    let g0 = d0.diagram(motion.diagram_kind());
    if bounded {
        if let Location::Inside(i) = g0.locate(mv.delta, mv.phi) {
            let here = possible(g0.regions[i].label, g0.regions[i].final_phi);
            if mv.delta - u.delta <= 0.0 || mv.delta + u.delta >= 180.0 {
                return Some(mk(WhyKind::DeltaRange, None, vec![here], false));
            }
            let (ud, up) = (u.delta, u.phi_total());
            let rect = Region::band(mv.delta - ud, mv.delta + ud, mv.phi - up, mv.phi + up);
            // A zero-width rectangle (no delta bound) is a segment: widen it by a hair so the
            // region intersections see it; the labels met are the same.
            let rect = if ud <= 0.0 || up <= 0.0 {
                Region::band(
                    mv.delta - ud - TOUCH_DEG,
                    mv.delta + ud + TOUCH_DEG,
                    mv.phi - up - TOUCH_DEG,
                    mv.phi + up + TOUCH_DEG,
                )
            } else {
                rect
            };
            let mut met = vec![here];
            let mut covered = Vec::new();
            for r in &g0.regions {
                let x = r.region.intersect(&rect);
                if !x.is_empty() {
                    push_unique(&mut met, possible(r.label, r.final_phi));
                    covered.push(x);
                }
            }
            let refs: Vec<&Region> = covered.iter().collect();
            let uncovered = !rect.difference(&Region::union(&refs)).is_empty();
            return Some(mk(WhyKind::Rectangle, None, met, uncovered));
        }
    }
    // At the exact pose.
    if u.mu_min == u.mu_max {
        let one = at_mu(a, u.mu_min);
        let l = local(&one, motion, mv);
        if l.certain && !a.spec().cof.is_point() {
            return Some(mk(WhyKind::Cof, None, l.outcomes, false));
        }
        return Some(mk(l.kind, l.boundary, l.outcomes, l.uncovered));
    }
    let (alo, ahi) = (friction_angle(u.mu_min), friction_angle(u.mu_max));
    let mu_of = |alpha: f64| {
        if alpha == alo {
            u.mu_min
        } else if alpha == ahi {
            u.mu_max
        } else {
            alpha.to_radians().tan()
        }
    };
    let at = |alpha: f64| local(&at_mu(a, mu_of(alpha)), motion, mv);
    // The outcomes at one friction value, compared between values.
    let key = |l: &Local| {
        let mut v: Vec<String> = l
            .outcomes
            .iter()
            .map(|p| {
                format!(
                    "{:?} {:?} {:?}",
                    p.label,
                    p.final_phi.map(|f| (f * 1e6).round()),
                    p.first
                )
            })
            .collect();
        v.sort();
        (v, l.certain)
    };
    let mut samples: Vec<(f64, Local)> = (0..FRICTION_SAMPLES)
        .map(|s| {
            let alpha = if s == FRICTION_SAMPLES - 1 {
                ahi
            } else {
                alo + (ahi - alo) * s as f64 / (FRICTION_SAMPLES - 1) as f64
            };
            (alpha, at(alpha))
        })
        .collect();
    // Between two samples that differ, bisect down to FRICTION_BISECT_DEG: every outcome
    // whose friction band lies between them (wider than that) is met on the way, since the
    // bracket always holds the band.
    let mut stack: Vec<(usize, usize)> = (1..samples.len()).map(|i| (i - 1, i)).collect();
    while let Some((i, j)) = stack.pop() {
        let (x, y) = (samples[i].0, samples[j].0);
        if key(&samples[i].1) == key(&samples[j].1) || y - x <= FRICTION_BISECT_DEG {
            continue;
        }
        let m = 0.5 * (x + y);
        samples.push((m, at(m)));
        let k = samples.len() - 1;
        stack.push((i, k));
        stack.push((k, j));
    }
    samples.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut seen: Vec<Possible> = Vec::new();
    for (alpha, l) in &samples {
        let mu = mu_of(*alpha);
        // Over the interval, an outcome is listed once (whichever plane touches first).
        for p in l.outcomes.iter().map(|p| Possible {
            first: None,
            ..p.clone()
        }) {
            match seen.iter_mut().find(|q| {
                q.label == p.label && same_phi(q.final_phi, p.final_phi) && q.first == p.first
            }) {
                Some(q) => {
                    let m = q.mu.get_or_insert([mu, mu]);
                    m[0] = m[0].min(mu);
                    m[1] = m[1].max(mu);
                }
                None => seen.push(Possible {
                    mu: Some([mu, mu]),
                    ..p
                }),
            }
        }
    }
    let locals: Vec<Local> = samples.into_iter().map(|(_, l)| l).collect();
    let first = key(&locals[0]);
    let same = locals.iter().all(|l| key(l) == first);
    if !same {
        let uncovered = locals.iter().any(|l| l.uncovered);
        return Some(mk(WhyKind::Friction, None, seen, uncovered));
    }
    let mid = &locals[locals.len() / 2];
    if mid.certain {
        // The same certain outcome at every friction value sampled: the COF region decides,
        // or friction does between the samples.
        let kind = if a.spec().cof.is_point() {
            WhyKind::Friction
        } else {
            WhyKind::Cof
        };
        return Some(mk(kind, None, seen, false));
    }
    let uncovered = locals.iter().any(|l| l.uncovered);
    Some(mk(mid.kind, mid.boundary, seen, uncovered))
}

/// For each grasp region of the motion's guaranteed diagram (each edge region for a push), the
/// nearest guaranteed move and its exact distance; empty for an invalid `delta`.
pub fn nearest(a: &Analysis, motion: Motion, mv: Move) -> Vec<Nearest> {
    if !(mv.delta.is_finite() && mv.phi.is_finite()) {
        return Vec::new();
    }
    let g = a.diagram(motion.diagram_kind());
    let phi = norm360(mv.phi);
    // (An invalid delta too: the distance is to the region, wherever the move is.)
    let delta = mv.delta;
    g.regions
        .iter()
        .filter(|r| matches!(r.label, Label::Grasp { .. } | Label::Edge { .. }))
        .filter_map(|r| {
            let dist = r.region.distance(delta, phi);
            let s = dist + NEAREST_SLACK_DEG;
            // Beyond 180 in phi the square is the whole circle.
            let sp = s.min(180.0);
            let square = Region::band(delta - s, delta + s, phi - sp, phi + sp);
            let best = r.region.intersect(&square).best_move(phi)?;
            Some(Nearest {
                label: r.label,
                final_phi: r.final_phi,
                mv: Move {
                    delta: best.delta,
                    phi: norm360(best.phi),
                },
                distance_deg: dist,
            })
        })
        .collect()
}

/// The reason in words.
fn sentence(a: &Analysis, w: &Why, mv: Move) -> String {
    let part = a.part();
    let u = a.spec().uncertainty;
    let name = |p: &Possible| match p.label {
        Label::Edge { .. } => format!("{} flat", describe_label(part, p.label)),
        Label::Rolls => "rolling".to_string(),
        Label::Grasp { .. } => format!("the grasp {}", describe_label(part, p.label)),
        Label::Wedged { .. } => format!("a wedge on {}", describe_label(part, p.label)),
    };
    // A sentence names at most SENTENCE_NAMES outcomes (the JSON lists every one).
    let join = |v: &[String], word: &str| match v.len() {
        0 => "nothing certain".to_string(),
        1 => v[0].clone(),
        n if n > SENTENCE_NAMES => format!(
            "{} {word} {} more",
            v[..SENTENCE_NAMES].join(", "),
            n - SENTENCE_NAMES
        ),
        _ => format!("{} {word} {}", v[..v.len() - 1].join(", "), v[v.len() - 1]),
    };
    let list = |v: &[String]| join(v, "or");
    let names: Vec<String> = w.outcomes.iter().map(name).collect();
    match w.kind {
        WhyKind::InvalidDelta => format!(
            "delta {} is not a push direction: it must lie strictly between 0 and 180 degrees",
            mv.delta
        ),
        WhyKind::Wedges => format!(
            "squeezing here certainly ends in {}, with no edge flat: not a stable grasp",
            list(&names)
        ),
        WhyKind::DeltaRange => format!(
            "the move reaches {} without uncertainty, but delta +- {} ({:.2} to {:.2}) leaves (0, 180)",
            list(&names[..1]),
            u.delta,
            mv.delta - u.delta,
            mv.delta + u.delta
        ),
        WhyKind::Rectangle => {
            let what = if u.delta > 0.0 && u.phi_total() > 0.0 {
                format!("the uncertainty rectangle delta +- {}, phi +- {}", u.delta, u.phi_total())
            } else if u.delta > 0.0 {
                format!("delta +- {}", u.delta)
            } else {
                format!("phi +- {}", u.phi_total())
            };
            let tail = if w.uncovered {
                " and moves with no guaranteed outcome"
            } else {
                ""
            };
            if names.len() > 1 {
                format!(
                    "the move reaches {} without uncertainty, but {what} crosses the boundary between the regions of {}{tail}",
                    names[0],
                    join(&names, "and")
                )
            } else {
                format!(
                    "the move reaches {} without uncertainty, but {what} leaves its region into moves with no guaranteed outcome",
                    names[0]
                )
            }
        }
        WhyKind::OnBoundary => {
            let b = match w.boundary {
                Some(BoundaryKind::Divergent) => "the divergent boundary (the part may turn either way)",
                Some(BoundaryKind::Partial) => "the partial-convergence boundary (an edge is stable on one side only)",
                Some(BoundaryKind::Seek) => "a seek line",
                Some(BoundaryKind::Avoidance) => "the edge of an avoidance region",
                Some(BoundaryKind::Convergent) => "an edge-flat line",
                _ => "a region's outline",
            };
            let of = if names.len() == 1 {
                format!(" of {}", names[0])
            } else {
                String::new()
            };
            format!("on {b}{of}: ends with {} depending on the side", list(&names))
        }
        WhyKind::FirstTouch => {
            let by = |f: u8| {
                let v: Vec<String> = w
                    .outcomes
                    .iter()
                    .filter(|p| p.first == Some(f))
                    .map(name)
                    .collect();
                list(&v)
            };
            format!(
                "which plane touches first decides: plane #1 first ends in {}, plane #2 first in {}{}",
                by(1),
                by(2),
                if w.uncovered { " (or in no certain outcome where the push passes orientations outside every basin)" } else { "" }
            )
        }
        WhyKind::Rolls => "the part rolls: no edge is stable for the push at this delta, so the push never settles".to_string(),
        WhyKind::Trajectory => format!(
            "the push turns the part through the squeeze basins of {}{}: when the second plane arrives decides",
            list(&names),
            if w.uncovered { " and orientations with no certain squeeze outcome" } else { "" }
        ),
        WhyKind::Friction => {
            let v: Vec<String> = w
                .outcomes
                .iter()
                .map(|p| match p.mu {
                    Some([lo, hi]) if lo == hi => format!("{} (mu {lo:.3})", name(p)),
                    Some([lo, hi]) => format!("{} (mu {lo:.3} to {hi:.3})", name(p)),
                    None => name(p),
                })
                .collect();
            format!("ends with {} depending on friction", list(&v))
        }
        WhyKind::Cof => format!(
            "ends with {} with the COF at its nominal place, but not for every COF of the region",
            list(&names)
        ),
        WhyKind::NoRegion => {
            if names.is_empty() {
                "no outcome of this move is certain".to_string()
            } else {
                format!("no outcome is certain; possible: {}", list(&names))
            }
        }
    }
}
