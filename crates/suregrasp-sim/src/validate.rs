//! Validation: sample moves across a diagram, simulate each, compare the simulated outcome with
//! the diagram's prediction.
//!
//! (Over 600 lines: sampling, execution and tabulation of one validation run are kept together
//! because every stratum's sampler and its tally share the diagram-specific rules below.)
//!
//! **Sampling** (per diagram, deterministic from the seed). Moves are drawn in three strata:
//!
//! * `deep` (60%): uniform over the move rectangle, kept when strictly inside a region with a
//!   margin of more than [`NEAR_DEG`] degrees;
//! * `near` (30%): a uniform point on a region boundary (a divergent line or a dashed partial
//!   boundary, chosen in proportion to length) moved by up to [`NEAR_DEG`] degrees in each of
//!   delta and phi, kept when inside a region with a margin of at most [`NEAR_DEG`];
//! * `boundary` (10%): a uniform point on a region boundary itself: in no region, so there is
//!   no prediction, and the simulated outcomes are only tallied.
//!
//! For the push-stability diagram the boundaries are its divergent lines and dashed partial
//! boundaries; for the squeezing diagrams (seek/avoidance, offset-grasp, offset-grasp-plane2,
//! squeeze-grasp, push-grasp) they are the regions' outlines. The squeezing diagrams but
//! seek/avoidance leave moves with no guarantee, so for them a fourth stratum, `outside` (10%,
//! taken from `deep`), draws uniform moves in no region (no prediction; tallied only).
//!
//! **Executions.** Each sample is one simulated execution of what its diagram promises:
//! a push for push-stability; both fingers at once (`squeeze`) for seek/avoidance; finger 1
//! first (`offset`) for offset-grasp and finger 2 first (`offset2`) for offset-grasp-plane2,
//! each with a delay drawn per move ([`draw_delay`]); for squeeze-grasp either finger first
//! with a drawn delay, or both at once; `push-grasp` for push-grasp.
//!
//! `delta` is kept in `[DELTA_MIN, 180 - DELTA_MIN]` (a push's length in finger travel grows as
//! `1 / sin delta`). The table's friction coefficient is drawn per move, uniform in
//! [`TABLE_MU_RANGE`] (the analysis says it does not matter), unless fixed.
//!
//! **Comparison.** A move predicted to end on edge `e_k` agrees when the simulation ends stable
//! with `e_k` flat on the finger; a move predicted to roll agrees when the part is still turning
//! at the end of the push. A move predicted to end in grasp `(f1, f2)` agrees when the squeeze
//! ends clamped ([`End::Stable`]) with `f1` on finger 1 and `f2` on finger 2; a move predicted
//! to wedge on `(V_i, V_j)` agrees when the simulation ends [`End::Wedged`] on those vertices.

use crate::{simulate, End, Friction, Motion, Move, MoveResult, Settings, SimError, Touch};
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label, Location};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;

/// Margin (degrees) that separates `near` from `deep` moves.
pub const NEAR_DEG: f64 = 3.0;
/// Smallest delta sampled (and 180 minus it the largest), degrees.
pub const DELTA_MIN: f64 = 5.0;
/// Range of the table's friction coefficient drawn per move.
pub const TABLE_MU_RANGE: [f64; 2] = [0.2, 0.8];
/// Margin bins of the agreement table, degrees (lower edges; the last bin is open).
pub const MARGIN_BINS: [f64; 8] = [0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0];
/// Delays drawn for offset squeezes: 0 with probability 1/4, uniform in `[0, DELAY_MM[0])`
/// with 1/2, uniform in `[DELAY_MM[0], DELAY_MM[1])` (long enough for most pushes to settle)
/// with 1/4; millimetres of the first finger's normal travel after contact.
pub const DELAY_MM: [f64; 2] = [20.0, 60.0];

/// Every diagram of `part`, in the order validated: push-stability, seek/avoidance,
/// offset-grasp, offset-grasp-plane2, squeeze-grasp, push-grasp.
pub fn diagrams(part: &Part) -> Vec<Diagram> {
    use suregrasp_core::analysis::{Analysis, Spec};
    Analysis::new(part, &Spec::nominal(part))
        .expect("the nominal spec is valid")
        .diagrams()
}

/// A delay for an offset squeeze ([`DELAY_MM`]).
pub fn draw_delay(rng: &mut Rng) -> f64 {
    let u = rng.unit();
    if u < 0.25 {
        0.0
    } else if u < 0.75 {
        rng.range(0.0, DELAY_MM[0])
    } else {
        rng.range(DELAY_MM[0], DELAY_MM[1])
    }
}

/// The execution of one move of a `kind` diagram: the motion and its delay (millimetres).
fn draw_execution(kind: DiagramKind, rng: &mut Rng) -> (Motion, Option<f64>) {
    match kind {
        DiagramKind::PushStability => (Motion::Push, None),
        DiagramKind::SeekAvoidance => (Motion::Squeeze, None),
        DiagramKind::OffsetGrasp => (Motion::Offset, Some(draw_delay(rng))),
        DiagramKind::OffsetGraspPlane2 => (Motion::Offset2, Some(draw_delay(rng))),
        DiagramKind::SqueezeGrasp => {
            let u = rng.unit();
            if u < 0.2 {
                (Motion::Squeeze, None)
            } else if u < 0.6 {
                (Motion::Offset, Some(draw_delay(rng)))
            } else {
                (Motion::Offset2, Some(draw_delay(rng)))
            }
        }
        DiagramKind::PushGrasp => (Motion::PushGrasp, None),
    }
}

/// SplitMix64: a tiny, stable pseudo-random generator (the sequence for a seed never changes).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[a, b)`.
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
}

/// How a move was drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stratum {
    /// Inside a region, margin above [`NEAR_DEG`].
    Deep,
    /// Inside a region, margin at most [`NEAR_DEG`].
    Near,
    /// On a boundary: in no region.
    Boundary,
    /// Away from every region (squeezing diagrams with moves left uncovered): no guarantee.
    Outside,
}

impl Stratum {
    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Stratum::Deep => "deep",
            Stratum::Near => "near",
            Stratum::Boundary => "boundary",
            Stratum::Outside => "outside",
        }
    }
}

/// One sampled move and the diagram's prediction for it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// How it was drawn.
    pub stratum: Stratum,
    /// Plane orientation, degrees.
    pub phi: f64,
    /// Motion direction, degrees.
    pub delta: f64,
    /// Table friction used for this move.
    pub table_mu: f64,
    /// The motion simulated.
    pub motion: Motion,
    /// `offset`, `offset2`: the first finger's push before the second closes, millimetres.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delay_mm: Option<f64>,
    /// The predicted outcome: `e1`.. (1-based), `rolls`, a grasp `(e1,V3)`, a wedge
    /// `wedged (V1,V2)`, or `none` (no guarantee).
    pub predicted: String,
    /// The prediction's label, when inside a region.
    #[serde(skip)]
    pub label: Option<Label>,
    /// Max-norm distance to the nearest boundary of the move's region, degrees (0 outside).
    pub margin_deg: f64,
    /// The COF this move is simulated with, when the COF is only known to a region
    /// ([`draw_cofs`]); absent: the part's own.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cof: Option<[f64; 2]>,
}

/// Give every sample a COF drawn in `region` (deterministic from `seed`): a third on the
/// region's boundary (where the bounds are reached), the rest uniform inside.
pub fn draw_cofs(samples: &mut [Sample], part: &Part, region: &CofRegion, seed: u64) {
    if region.is_point() {
        return;
    }
    let mut rng = Rng::new(seed ^ 0xC0F0_C0F0_C0F0_C0F0);
    let boundary = region.sample_boundary(part.cof(), 48);
    for s in samples {
        s.cof = Some(if rng.unit() < 1.0 / 3.0 {
            // (Index 0 is the centre.)
            boundary[1 + (rng.next_u64() as usize) % (boundary.len() - 1)]
        } else {
            region.point_at(part.cof(), rng.unit(), rng.unit())
        });
    }
}

/// Every diagram of `part` guaranteed for every COF in `region` (at the part's friction), in
/// the order of [`diagrams`].
pub fn diagrams_under(part: &Part, region: &CofRegion) -> Vec<Diagram> {
    let a = suregrasp_core::analysis::Analysis::new(
        part,
        &suregrasp_core::analysis::Spec {
            cof: region.clone(),
            ..suregrasp_core::analysis::Spec::nominal(part)
        },
    )
    .expect("a validated COF region");
    a.diagrams()
}

/// Draw `n` moves of `diagram` from `seed` (fixed table friction if `table_mu` is given).
pub fn sample_moves(diagram: &Diagram, n: usize, seed: u64, table_mu: Option<f64>) -> Vec<Sample> {
    let mut rng = Rng::new(seed);
    let kind = diagram.kind;
    let is_push = kind == DiagramKind::PushStability;
    let covered: f64 = diagram.regions.iter().map(|r| r.region.area()).sum();
    let n_boundary = n / 10;
    let n_near = (3 * n) / 10;
    // Only squeezing diagrams with uncovered moves get outside samples (push-stability covers
    // every move off its boundaries, and its sample sequence stays as it always was).
    let n_outside = if !is_push && covered < 0.999 * 180.0 * 360.0 {
        n / 10
    } else {
        0
    };
    let n_deep = n - n_near - n_boundary - n_outside;
    // Push-stability: its divergent and partial lines (the convergent ones lie inside regions);
    // squeezing diagrams: every region outline.
    let bounds: Vec<Boundary> = if is_push {
        diagram
            .boundaries
            .iter()
            .filter(|b| matches!(b.kind, BoundaryKind::Divergent | BoundaryKind::Partial))
            .copied()
            .collect()
    } else {
        diagram
            .regions
            .iter()
            .flat_map(|r| r.region.outline())
            .flat_map(|(a, b)| Boundary::wrapped(BoundaryKind::Outline, a, b))
            .collect()
    };
    let segments: Vec<([f64; 2], [f64; 2], f64)> = bounds
        .iter()
        .filter_map(|b| clip_delta(b.from, b.to))
        .map(|(a, b)| (a, b, (a[0] - b[0]).hypot(a[1] - b[1])))
        .filter(|s| s.2 > 0.0)
        .collect();
    let total: f64 = segments.iter().map(|s| s.2).sum();
    let on_boundary = |rng: &mut Rng| -> Option<[f64; 2]> {
        if segments.is_empty() {
            return None;
        }
        let mut x = rng.range(0.0, total);
        for s in &segments {
            if x <= s.2 {
                let t = rng.unit();
                return Some([
                    s.0[0] + t * (s.1[0] - s.0[0]),
                    s.0[1] + t * (s.1[1] - s.0[1]),
                ]);
            }
            x -= s.2;
        }
        let s = segments.last().expect("non-empty");
        Some(s.1)
    };
    let mut out = Vec::with_capacity(n);
    let mut push = |rng: &mut Rng, stratum: Stratum, delta: f64, phi: f64| {
        let phi = suregrasp_core::numeric::norm360(phi);
        let table_mu = table_mu.unwrap_or_else(|| rng.range(TABLE_MU_RANGE[0], TABLE_MU_RANGE[1]));
        let (label, margin) = match diagram.locate(delta, phi) {
            Location::Inside(i) => (Some(diagram.regions[i].label), diagram.margin(delta, phi)),
            _ => (None, 0.0),
        };
        let (motion, delay_mm) = draw_execution(kind, rng);
        out.push(Sample {
            stratum,
            phi,
            delta,
            table_mu,
            motion,
            delay_mm,
            predicted: label_name(label),
            label,
            margin_deg: margin,
            cof: None,
        });
    };
    let cap = 10_000 * n.max(1);
    let mut tries = 0;
    let mut made = 0;
    while made < n_deep && tries < cap {
        tries += 1;
        let delta = rng.range(DELTA_MIN, 180.0 - DELTA_MIN);
        let phi = rng.range(0.0, 360.0);
        if let Location::Inside(_) = diagram.locate(delta, phi) {
            if diagram.margin(delta, phi) > NEAR_DEG {
                push(&mut rng, Stratum::Deep, delta, phi);
                made += 1;
            }
        }
    }
    made = 0;
    while made < n_near && tries < 2 * cap {
        tries += 1;
        let Some(p) = on_boundary(&mut rng) else {
            break;
        };
        let delta = p[0] + rng.range(-NEAR_DEG, NEAR_DEG);
        let phi = p[1] + rng.range(-NEAR_DEG, NEAR_DEG);
        if !(DELTA_MIN..=180.0 - DELTA_MIN).contains(&delta) {
            continue;
        }
        if let Location::Inside(_) = diagram.locate(delta, phi) {
            if diagram.margin(delta, phi) <= NEAR_DEG {
                push(&mut rng, Stratum::Near, delta, phi);
                made += 1;
            }
        }
    }
    made = 0;
    while made < n_boundary && tries < 3 * cap {
        tries += 1;
        let Some(p) = on_boundary(&mut rng) else {
            break;
        };
        push(&mut rng, Stratum::Boundary, p[0], p[1]);
        made += 1;
    }
    made = 0;
    while made < n_outside && tries < 4 * cap {
        tries += 1;
        let delta = rng.range(DELTA_MIN, 180.0 - DELTA_MIN);
        let phi = rng.range(0.0, 360.0);
        if diagram.locate(delta, phi) == Location::Boundary {
            push(&mut rng, Stratum::Outside, delta, phi);
            made += 1;
        }
    }
    out
}

/// The part of a boundary segment with `DELTA_MIN <= delta <= 180 - DELTA_MIN`.
fn clip_delta(a: [f64; 2], b: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    let (lo, hi) = (DELTA_MIN, 180.0 - DELTA_MIN);
    if (a[0] - b[0]).abs() < 1e-12 {
        return (lo..=hi).contains(&a[0]).then_some((a, b));
    }
    let at = |d: f64| {
        let t = (d - a[0]) / (b[0] - a[0]);
        [d, a[1] + t * (b[1] - a[1])]
    };
    let (d0, d1) = (a[0].min(b[0]).max(lo), a[0].max(b[0]).min(hi));
    (d1 > d0).then(|| (at(d0), at(d1)))
}

/// A feature's paper name, `e1` or `V3`.
fn feature_name(f: Feature) -> String {
    match f {
        Feature::Edge(k) => format!("e{}", Part::edge_label(k)),
        Feature::Vertex(i) => format!("V{}", i + 1),
    }
}

/// What a finger touches, as a name: `e1`, `V3`, `-` (nothing) or `several`.
fn touch_name(t: Option<&Touch>) -> String {
    match t {
        Some(Touch::Edge { edge }) => format!("e{}", edge + 1),
        Some(Touch::Vertex { vertex }) => format!("V{}", vertex + 1),
        Some(Touch::Several { .. }) => "several".into(),
        Some(Touch::None) | None => "-".into(),
    }
}

/// `e1`.. for an edge label, `rolls`, `(e1,V3)` for a grasp, `wedged (V1,V2)`, or `none`.
pub fn label_name(label: Option<Label>) -> String {
    match label {
        Some(Label::Edge { edge }) => format!("e{}", Part::edge_label(edge)),
        Some(Label::Rolls) => "rolls".into(),
        Some(Label::Grasp { plane1, plane2 }) => {
            format!("({},{})", feature_name(plane1), feature_name(plane2))
        }
        Some(Label::Wedged { plane1, plane2 }) => {
            format!("wedged ({},{})", feature_name(plane1), feature_name(plane2))
        }
        None => "none".into(),
    }
}

/// The simulated outcome in the vocabulary of the predictions: `e1`.. (stable on that edge),
/// `rolling`, or the end state with what touches (`unsettled V2`, `stable V1`...); for two
/// fingers `(e1,V3)` (a grasp), `wedged (V1,V2)`, `rolling`, or the end state with what
/// touches each finger (`unsettled (V1,-)`).
pub fn outcome_name(r: &MoveResult) -> String {
    if r.fingers.len() == 2 {
        let pair = format!(
            "({},{})",
            touch_name(r.fingers.first()),
            touch_name(r.fingers.get(1))
        );
        return match r.end {
            End::Stable => pair,
            End::Rolling => "rolling".into(),
            end => format!("{} {pair}", end.name()),
        };
    }
    match (r.end, r.fingers.first()) {
        (End::Stable, Some(Touch::Edge { edge })) => format!("e{}", Part::edge_label(*edge)),
        (End::Rolling, _) => "rolling".into(),
        (end, touch) => {
            let t = match touch {
                Some(Touch::Edge { edge }) => format!("e{}", edge + 1),
                Some(Touch::Vertex { vertex }) => format!("V{}", vertex + 1),
                Some(Touch::Several { .. }) => "several".into(),
                Some(Touch::None) | None => "nothing".into(),
            };
            format!("{} {t}", end.name())
        }
    }
}

/// The simulation's [`Touch`] as the analysis's [`Feature`], when it is one.
pub fn touch_feature(t: &Touch) -> Option<Feature> {
    match t {
        Touch::Edge { edge } => Some(Feature::Edge(*edge)),
        Touch::Vertex { vertex } => Some(Feature::Vertex(*vertex)),
        Touch::None | Touch::Several { .. } => None,
    }
}

/// Does the simulated result agree with the prediction? `None` when there is no prediction.
pub fn agrees(label: Option<Label>, r: &MoveResult) -> Option<bool> {
    let pair = || {
        Some((
            touch_feature(r.fingers.first()?)?,
            touch_feature(r.fingers.get(1)?)?,
        ))
    };
    match label? {
        Label::Edge { edge } => Some(r.stable_edge() == Some(edge)),
        Label::Rolls => Some(r.end == End::Rolling),
        Label::Grasp { plane1, plane2 } => {
            Some(r.end == End::Stable && pair() == Some((plane1, plane2)))
        }
        Label::Wedged { plane1, plane2 } => {
            Some(r.end == End::Wedged && pair() == Some((plane1, plane2)))
        }
    }
}

/// A simulated sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Trial {
    /// The move and its prediction.
    #[serde(flatten)]
    pub sample: Sample,
    /// The simulated outcome ([`outcome_name`]).
    pub simulated: String,
    /// Agreement (absent on a boundary).
    pub agree: Option<bool>,
    /// Final phi, degrees.
    pub final_phi: f64,
    /// Part rotation after first contact, degrees.
    pub rotation_deg: f64,
    /// Normal travel after first contact, metres.
    pub normal_travel_m: f64,
    /// Time steps.
    pub steps: usize,
}

/// One simulated sample and its wall time, or why it could not be simulated.
type TrialResult = Result<(Trial, Duration), SimError>;

/// Simulate every sample of `part` (each its own motion), on `jobs` threads; `progress` is called after
/// each move. Returns the trials in sample order and each move's wall time.
pub fn run_trials(
    part: &Part,
    samples: &[Sample],
    settings: &Settings,
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<(Trial, Duration)>, SimError> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<TrialResult>>> = Mutex::new(vec![None; samples.len()]);
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= samples.len() {
                    break;
                }
                let s = &samples[i];
                let t0 = Instant::now();
                let moved;
                let part = match s.cof {
                    None => part,
                    Some(c) => {
                        moved = part.with_cof(c).expect("a COF drawn inside the part");
                        &moved
                    }
                };
                let r = simulate(
                    part,
                    &Move {
                        motion: s.motion,
                        phi: s.phi,
                        delta: s.delta,
                        delay: s.delay_mm,
                    },
                    Friction {
                        finger_mu: part.mu(),
                        table_mu: s.table_mu,
                    },
                    settings,
                )
                .map(|r| {
                    (
                        Trial {
                            sample: s.clone(),
                            simulated: outcome_name(&r),
                            agree: agrees(s.label, &r),
                            final_phi: r.final_phi,
                            rotation_deg: r.trajectory.rotation_deg,
                            normal_travel_m: r.trajectory.normal_travel_m,
                            steps: r.trajectory.steps,
                        },
                        t0.elapsed(),
                    )
                });
                results.lock().expect("no panics while locked")[i] = Some(r);
                progress();
            });
        }
    });
    results
        .into_inner()
        .expect("no panics while locked")
        .into_iter()
        .map(|r| r.expect("every sample was run"))
        .collect()
}

/// One row of the agreement-by-margin table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MarginRow {
    /// Bin's lower edge, degrees.
    pub from_deg: f64,
    /// Upper edge (absent for the last, open bin).
    pub to_deg: Option<f64>,
    /// Moves in the bin.
    pub moves: usize,
    /// Of them, agreeing.
    pub agree: usize,
}

/// Count of moves by predicted and simulated outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConfusionRow {
    /// Predicted outcome.
    pub predicted: String,
    /// Simulated outcome.
    pub simulated: String,
    /// Moves.
    pub moves: usize,
}

/// The validation of one diagram.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DiagramValidation {
    /// Diagram kind, e.g. `push-stability`.
    pub diagram: &'static str,
    /// Moves simulated.
    pub moves: usize,
    /// Moves inside regions.
    pub inside: usize,
    /// Of them, agreeing.
    pub inside_agree: usize,
    /// Moves inside regions with margin above [`NEAR_DEG`].
    pub deep: usize,
    /// Of them, agreeing.
    pub deep_agree: usize,
    /// Predicted vs simulated.
    pub confusion: Vec<ConfusionRow>,
    /// Agreement by margin (inside regions).
    pub by_margin: Vec<MarginRow>,
    /// Every disagreement, largest margin first.
    pub disagreements: Vec<Trial>,
    /// Every move.
    pub trials: Vec<Trial>,
}

impl DiagramValidation {
    /// Summarise the trials of one diagram.
    pub fn new(diagram: &'static str, trials: Vec<Trial>) -> DiagramValidation {
        let inside: Vec<&Trial> = trials.iter().filter(|t| t.agree.is_some()).collect();
        let ok = |t: &&&Trial| t.agree == Some(true);
        let deep: Vec<&Trial> = inside
            .iter()
            .copied()
            .filter(|t| t.sample.margin_deg > NEAR_DEG)
            .collect();
        let mut confusion: Vec<ConfusionRow> = Vec::new();
        for t in &trials {
            match confusion
                .iter_mut()
                .find(|c| c.predicted == t.sample.predicted && c.simulated == t.simulated)
            {
                Some(c) => c.moves += 1,
                None => confusion.push(ConfusionRow {
                    predicted: t.sample.predicted.clone(),
                    simulated: t.simulated.clone(),
                    moves: 1,
                }),
            }
        }
        confusion.sort_by(|a, b| {
            order_key(&a.predicted)
                .cmp(&order_key(&b.predicted))
                .then(a.predicted.cmp(&b.predicted))
                .then(order_key(&a.simulated).cmp(&order_key(&b.simulated)))
                .then(a.simulated.cmp(&b.simulated))
        });
        let by_margin = MARGIN_BINS
            .iter()
            .enumerate()
            .map(|(i, &lo)| {
                let hi = MARGIN_BINS.get(i + 1).copied();
                let in_bin: Vec<&&Trial> = inside
                    .iter()
                    .filter(|t| {
                        t.sample.margin_deg >= lo && hi.is_none_or(|h| t.sample.margin_deg < h)
                    })
                    .collect();
                MarginRow {
                    from_deg: lo,
                    to_deg: hi,
                    moves: in_bin.len(),
                    agree: in_bin.iter().filter(|t| t.agree == Some(true)).count(),
                }
            })
            .collect();
        let mut disagreements: Vec<Trial> = trials
            .iter()
            .filter(|t| t.agree == Some(false))
            .cloned()
            .collect();
        disagreements.sort_by(|a, b| b.sample.margin_deg.total_cmp(&a.sample.margin_deg));
        DiagramValidation {
            diagram,
            moves: trials.len(),
            inside: inside.len(),
            inside_agree: inside.iter().filter(ok).count(),
            deep: deep.len(),
            deep_agree: deep.iter().filter(ok).count(),
            confusion,
            by_margin,
            disagreements,
            trials,
        }
    }
}

/// Sort key for outcome names: edges by number, then grasps, then `rolls`/`rolling`, then the
/// rest (ties broken by name).
fn order_key(name: &str) -> (u8, usize) {
    if let Some(k) = name.strip_prefix('e').and_then(|k| k.parse::<usize>().ok()) {
        (0, k)
    } else if name.starts_with('(') {
        (0, usize::MAX)
    } else if name == "rolls" || name == "rolling" {
        (1, 0)
    } else if name == "none" {
        (3, 0)
    } else {
        (2, 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use suregrasp_core::push::push_stability;

    fn triangle() -> Part {
        Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap()
        .0
    }

    #[test]
    fn rng_is_stable() {
        let mut r = Rng::new(1);
        let a: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        let mut r = Rng::new(1);
        let b: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(a, b);
        // SplitMix64's published first output for seed 1.
        assert_eq!(a[0], 0x910A_2DEC_8902_5CC1);
    }

    #[test]
    fn samples_fall_in_their_strata() {
        let p = triangle();
        let d = push_stability(&p);
        let s = sample_moves(&d, 100, 3, None);
        assert_eq!(s.len(), 100);
        for m in &s {
            assert!(m.delta >= DELTA_MIN - 1e-9 && m.delta <= 180.0 - DELTA_MIN + 1e-9);
            assert!((TABLE_MU_RANGE[0]..TABLE_MU_RANGE[1]).contains(&m.table_mu));
            match m.stratum {
                Stratum::Deep => assert!(m.margin_deg > NEAR_DEG && m.label.is_some()),
                Stratum::Near => assert!(m.margin_deg <= NEAR_DEG && m.label.is_some()),
                Stratum::Boundary | Stratum::Outside => {
                    assert!(m.label.is_none() && m.predicted == "none")
                }
            }
            assert_eq!((m.motion, m.delay_mm), (Motion::Push, None));
        }
        assert_eq!(s.iter().filter(|m| m.stratum == Stratum::Deep).count(), 60);
        assert_eq!(s.iter().filter(|m| m.stratum == Stratum::Near).count(), 30);
        assert_eq!(s, sample_moves(&d, 100, 3, None));
        assert_ne!(s, sample_moves(&d, 100, 4, None));
    }

    #[test]
    fn squeeze_samples_carry_their_executions() {
        let p = triangle();
        let all = diagrams(&p);
        let kinds: Vec<&str> = all.iter().map(|d| d.kind.name()).collect();
        assert_eq!(
            kinds,
            [
                "push-stability",
                "seek-avoidance",
                "offset-grasp",
                "offset-grasp-plane2",
                "squeeze-grasp",
                "push-grasp"
            ]
        );
        for d in &all[1..] {
            let s = sample_moves(d, 50, 7, Some(0.4));
            assert_eq!(s.len(), 50, "{}", d.kind.name());
            let outside = s.iter().filter(|m| m.stratum == Stratum::Outside).count();
            // Seek/avoidance covers every move, and the triangle's push-grasp all but its
            // thin rolling bands (under 0.1% of the rectangle); the others leave some uncovered.
            let covers = matches!(d.kind, DiagramKind::SeekAvoidance | DiagramKind::PushGrasp);
            assert_eq!(outside, if covers { 0 } else { 5 }, "{}", d.kind.name());
            for m in &s {
                assert_eq!(m.table_mu, 0.4);
                match m.stratum {
                    Stratum::Deep => assert!(m.margin_deg > NEAR_DEG),
                    Stratum::Near => assert!(m.margin_deg <= NEAR_DEG && m.label.is_some()),
                    _ => assert!(m.label.is_none()),
                }
                let ok = match d.kind {
                    DiagramKind::SeekAvoidance => m.motion == Motion::Squeeze,
                    DiagramKind::OffsetGrasp => m.motion == Motion::Offset,
                    DiagramKind::OffsetGraspPlane2 => m.motion == Motion::Offset2,
                    DiagramKind::PushGrasp => m.motion == Motion::PushGrasp,
                    _ => m.motion != Motion::Push && m.motion != Motion::PushGrasp,
                };
                assert!(ok, "{}: {:?}", d.kind.name(), m.motion);
                let offset = matches!(m.motion, Motion::Offset | Motion::Offset2);
                assert_eq!(m.delay_mm.is_some(), offset);
                if let Some(x) = m.delay_mm {
                    assert!((0.0..DELAY_MM[1]).contains(&x));
                }
            }
        }
        // The triangle's squeeze-grasp labels are its two grasps.
        let names: std::collections::BTreeSet<String> = all[4]
            .regions
            .iter()
            .map(|r| label_name(Some(r.label)))
            .collect();
        assert_eq!(
            names.into_iter().collect::<Vec<_>>(),
            ["(V3,e1)", "(e1,V3)"]
        );
    }
}
