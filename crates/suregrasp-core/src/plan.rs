//! Choosing a move: every diagram of a part, and for each grasp type and each reachable final
//! grasp, the move with the largest margin; then the ranking of those candidates and the
//! recommended one (Section VII, "Making the Final Decision").
//!
//! The margin of a move is the max-norm distance in `(delta, phi)` to the nearest boundary of
//! its region: the error in orientation and direction the move tolerates. The best move of a
//! region is the centre of the largest square that fits in it
//! ([`crate::region::Region::best_move`]).
//!
//! **Ranking.** Candidates are ordered by [`crate::decision::compare`]: margin first, then the
//! grasp's firmness, then its balance ([`crate::decision::quality`]). Two margins tie when they
//! fall in the same [`crate::decision::MARGIN_STEP_DEG`] (0.5 degree) step, `floor(m / 0.5)`
//! of the margin as printed (to 0.01 degree, so margins that print alike always tie):
//! a difference that small is below what a gripper's calibration resolves, so the firmer grasp
//! is preferred. (A rule such as "within 0.5 degrees of each other" would not be transitive and
//! could not order a list consistently; steps are.) Firmness and balance are compared at the
//! precision the summary prints (0.01 degree, 0.001), so rounding noise between mirror-image
//! grasps decides nothing. Within one step, equal firmness and equal balance, the larger
//! margin (to 0.01 degree) ranks first; a complete tie keeps the grasp-type order
//! (squeeze, offset plane #1, offset plane #2, push-grasp: the squeeze needs no control of
//! which finger touches first). Each grasp type's candidates are in this order, each carries
//! its rank within its type and across all types, and [`Plan::recommended`] is the first
//! across all types, with the reason in words.
//!
//! **Untouchable edges** ([`plan_with`]): every diagram is built from
//! [`crate::grasp::Analysis::avoiding`], so no move lies a finger flat on an avoided edge while
//! pushing, squeezing or in the final grasp; under uncertainty the robust analysis is cut the
//! same way before erosion.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, plan::plan};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let p = plan(&tri);
//! let squeeze = p.grasp_types.iter().find(|g| g.kind == "squeeze-grasp").unwrap();
//! assert_eq!(squeeze.candidates.len(), 2);
//! assert!(squeeze.candidates.iter().all(|c| c.margin_deg > 10.0));
//! ```
//!
//! Under bounded uncertainty ([`plan_with_uncertainty`]) the diagrams are the guaranteed ones
//! ([`crate::uncertainty::guaranteed_with`], one robust analysis for all of them) and a
//! candidate's margin is the uncertainty the move absorbs *beyond* the given one:
//!
//! ```
//! use suregrasp_core::{part::Part, plan::plan_with_uncertainty, uncertainty::Uncertainty};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! // The paper's Figure 3 setting.
//! let u = Uncertainty { mu_min: 0.15, mu_max: 0.35, phi: 5.0, ori: 50.0, delta: 5.0 };
//! let p = plan_with_uncertainty(&tri, &u);
//! let squeeze = p.grasp_types.iter().find(|g| g.kind == "squeeze-grasp").unwrap();
//! let best = &squeeze.candidates[0];
//! let [d, phi] = best.tolerated(&u);
//! assert_eq!(d, 5.0 + best.margin_deg);
//! assert_eq!(phi, 55.0 + best.margin_deg);
//! ```
//!
//! With edge `e2` untouchable (0-based edge 1) no candidate grasps it or passes it; with `e1`
//! untouchable the triangle has no guaranteed grasp at all (every grasp holds e1):
//!
//! ```
//! use suregrasp_core::{part::Part, plan::plan_with, uncertainty::Uncertainty};
//! use suregrasp_core::{contact_pairs::Feature, diagram::Label};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let exact = Uncertainty::exact(tri.mu());
//! let p = plan_with(&tri, &exact, &[1]).unwrap();
//! let best = p.recommended.as_ref().unwrap();
//! let Label::Grasp { plane1, plane2 } = best.candidate.label else { panic!() };
//! assert!(plane1 != Feature::Edge(1) && plane2 != Feature::Edge(1));
//! assert_eq!(best.candidate.overall_rank, 1);
//! assert!(plan_with(&tri, &exact, &[0]).unwrap().recommended.is_none());
//! assert!(plan_with(&tri, &exact, &[3]).is_err()); // no e4
//! ```

use crate::decision::{compare, decide, quality, Decider, Quality, MARGIN_STEP_DEG};
use crate::diagram::DiagramKind;
use crate::diagram::{Diagram, Label};
use crate::grasp::Analysis;
use crate::numeric::{norm180, norm360};
use crate::part::Part;
use crate::uncertainty::{analysis, guaranteed_with, Uncertainty};
use serde::Serialize;

/// The best move for one final grasp of one grasp type.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// The final grasp.
    pub label: Label,
    /// Plane #1 orientation at the end, degrees.
    pub final_phi: f64,
    /// Area of the region of moves reaching it, square degrees.
    pub area_deg2: f64,
    /// The chosen move: plane orientation phi (degrees, `[0, 360)`).
    pub phi: f64,
    /// The chosen move: motion direction delta (degrees).
    pub delta: f64,
    /// Max-norm margin of the chosen move, degrees.
    pub margin_deg: f64,
    /// Firmness and balance of the final grasp ([`crate::decision::quality`], for the lowest
    /// friction of the plan).
    pub quality: Quality,
    /// 1-based rank within its grasp type.
    pub rank: usize,
    /// 1-based rank among the candidates of every grasp type ([`Plan::ranked`]).
    pub overall_rank: usize,
}

impl Candidate {
    /// The uncertainty the chosen move tolerates when it was chosen in the diagram guaranteed
    /// under `u`: `[U_delta + margin, U_phi + U_ori + margin]`, the half-sizes of the largest
    /// rectangle of that shape around the move that stays in the region (the margin is
    /// measured in the eroded region, so it is what the move absorbs beyond `u`). The friction
    /// interval of `u` is tolerated as given.
    pub fn tolerated(&self, u: &Uncertainty) -> [f64; 2] {
        [u.delta + self.margin_deg, u.phi_total() + self.margin_deg]
    }

    /// The ranking key of [`crate::decision::compare`].
    fn key(&self) -> (f64, Quality) {
        (self.margin_deg, self.quality)
    }
}

/// The candidates of one grasp type (`squeeze-grasp`, `offset-grasp`, ...), best first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspTypePlan {
    /// Diagram kind name.
    pub kind: &'static str,
    /// One per reachable final grasp, in ranking order (margin, then firmness, then balance:
    /// see the module docs); empty when the type has no guaranteed move.
    pub candidates: Vec<Candidate>,
}

/// The candidate ranked first across all grasp types, and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Recommendation {
    /// Its grasp type (diagram kind name).
    pub kind: &'static str,
    /// The candidate (a copy of the one in [`Plan::grasp_types`]).
    pub candidate: Candidate,
    /// Why it ranks first, in words, against the runner-up (paper labels, 1-based).
    pub why: String,
}

/// A part's plan: the diagrams and the best moves.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Every diagram: push-stability, seek-avoidance, offset-grasp, offset-grasp-plane2,
    /// squeeze-grasp, push-grasp.
    pub diagrams: Vec<Diagram>,
    /// Best moves per grasp type, in the order squeeze, offset (plane #1), offset (plane #2),
    /// push-grasp.
    pub grasp_types: Vec<GraspTypePlan>,
    /// The untouchable edges the plan avoids (0-based, ascending, no repeats).
    pub avoided: Vec<usize>,
    /// The first candidate across all grasp types; `None` when there is none.
    pub recommended: Option<Recommendation>,
}

impl Plan {
    /// Every candidate of every grasp type with its grasp type, best first (by
    /// [`Candidate::overall_rank`]).
    pub fn ranked(&self) -> Vec<(&'static str, &Candidate)> {
        let mut v: Vec<(&'static str, &Candidate)> = self
            .grasp_types
            .iter()
            .flat_map(|g| g.candidates.iter().map(move |c| (g.kind, c)))
            .collect();
        v.sort_by_key(|(_, c)| c.overall_rank);
        v
    }
}

/// An edge given to [`plan_with`] that the part does not have.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the part has no edge e{} (its edges are e1 to e{edges})", edge + 1)]
pub struct NoSuchEdge {
    /// The 0-based edge asked for.
    pub edge: usize,
    /// How many edges the part has.
    pub edges: usize,
}

/// A grasp in the paper's 1-based labels, e.g. `(e1,V3)`.
fn label_name(label: Label) -> String {
    let f = |x: crate::contact_pairs::Feature| match x {
        crate::contact_pairs::Feature::Edge(k) => format!("e{}", k + 1),
        crate::contact_pairs::Feature::Vertex(i) => format!("V{}", i + 1),
    };
    match label {
        Label::Grasp { plane1, plane2 } | Label::Wedged { plane1, plane2 } => {
            format!("({},{})", f(plane1), f(plane2))
        }
        Label::Edge { edge } => format!("e{}", edge + 1),
        Label::Rolls => "rolls".into(),
    }
}

/// The grasp regions of `d` as candidates (unranked), with the quality of each grasp.
fn candidates(part: &Part, d: &Diagram, a: &Analysis, alpha_lo: f64) -> Vec<Candidate> {
    d.regions
        .iter()
        .filter(|r| matches!(r.label, Label::Grasp { .. }))
        .filter_map(|r| {
            let best = r.region.best_move(r.final_phi)?;
            // Every grasp region is labelled from one seek line of this analysis (its pair,
            // at its final phi); a region without one would have no grasp to rate, and is
            // left out rather than ranked on a made-up quality.
            let seek = a.squeeze.seeks.iter().find(|s| {
                Label::Grasp {
                    plane1: s.pair.plane1,
                    plane2: s.pair.plane2,
                } == r.label
                    && norm180(s.phi - r.final_phi).abs() <= 1e-6
            })?;
            Some(Candidate {
                label: r.label,
                final_phi: r.final_phi,
                area_deg2: r.region.area(),
                phi: norm360(best.phi),
                delta: best.delta,
                margin_deg: best.margin,
                quality: quality(part, seek, alpha_lo),
                rank: 0,
                overall_rank: 0,
            })
        })
        .collect()
}

/// Rank every grasp type's candidates and all of them together, and say why the first is.
fn rank(grasp_types: &mut [GraspTypePlan]) -> Option<Recommendation> {
    for g in grasp_types.iter_mut() {
        // Stable: equal candidates keep the diagram's region order.
        g.candidates.sort_by(|a, b| compare(a.key(), b.key()));
        for (i, c) in g.candidates.iter_mut().enumerate() {
            c.rank = i + 1;
        }
    }
    let mut all: Vec<(usize, usize)> = grasp_types
        .iter()
        .enumerate()
        .flat_map(|(t, g)| (0..g.candidates.len()).map(move |i| (t, i)))
        .collect();
    // Stable again: a complete tie keeps the grasp-type order.
    all.sort_by(|&(t, i), &(s, j)| {
        compare(
            grasp_types[t].candidates[i].key(),
            grasp_types[s].candidates[j].key(),
        )
    });
    for (r, &(t, i)) in all.iter().enumerate() {
        grasp_types[t].candidates[i].overall_rank = r + 1;
    }
    let &(t, i) = all.first()?;
    let best = &grasp_types[t].candidates[i];
    let next = all
        .get(1)
        .map(|&(s, j)| (grasp_types[s].kind, &grasp_types[s].candidates[j]));
    Some(Recommendation {
        kind: grasp_types[t].kind,
        candidate: best.clone(),
        why: why(grasp_types[t].kind, best, next),
    })
}

/// Why `best` (of grasp type `kind`) ranks first, against the runner-up `next`: the criterion
/// of [`crate::decision::decide`] that separates them, in words.
fn why(kind: &str, best: &Candidate, next: Option<(&str, &Candidate)>) -> String {
    let Some((nkind, n)) = next else {
        return format!(
            "the only guaranteed grasp: {kind} {}, margin {:.2} deg",
            label_name(best.label),
            best.margin_deg
        );
    };
    let other = format!("{nkind} {}", label_name(n.label));
    let (q, nq) = (best.quality, n.quality);
    let tie = format!(
        "margin {:.2} deg, in the same {MARGIN_STEP_DEG} deg step as the next, {other} ({:.2} deg), so",
        best.margin_deg, n.margin_deg
    );
    match decide(best.key(), n.key()).1 {
        Decider::Margin => format!(
            "largest margin: {:.2} deg, against {:.2} deg for the next, {other}",
            best.margin_deg, n.margin_deg
        ),
        Decider::Firmness => format!(
            "{tie} firmness decides: {:.2} deg of wedging slack against {:.2}",
            q.firmness_deg, nq.firmness_deg
        ),
        Decider::Balance => format!(
            "{tie} with equal firmness ({:.2} deg) balance decides: {:.3} against {:.3}",
            q.firmness_deg, q.balance, nq.balance
        ),
        Decider::FineMargin => format!(
            "{tie} with equal firmness ({:.2} deg) and balance ({:.3}) the larger margin decides",
            q.firmness_deg, q.balance
        ),
        Decider::Tie => format!(
            "margin {:.2} deg, firmness {:.2} deg and balance {:.3}: tied with the next, {other}; listed first by grasp-type order (squeeze, offset, offset plane #2, push-grasp), then region order",
            best.margin_deg, q.firmness_deg, q.balance
        ),
    }
}

/// Every diagram from the analysis `a` (eroded by `u`) and the ranked candidates.
fn build(part: &Part, u: &Uncertainty, a: &Analysis, avoided: Vec<usize>) -> Plan {
    let g = |kind| guaranteed_with(part, kind, u, a);
    let push = g(DiagramKind::PushStability);
    let seek = g(DiagramKind::SeekAvoidance);
    let offset = g(DiagramKind::OffsetGrasp);
    let offset2 = g(DiagramKind::OffsetGraspPlane2);
    let squeeze = g(DiagramKind::SqueezeGrasp);
    let push_grasp = g(DiagramKind::PushGrasp);
    let alpha_lo = u.alphas().0;
    let mut grasp_types: Vec<GraspTypePlan> = [&squeeze, &offset, &offset2, &push_grasp]
        .iter()
        .map(|d| GraspTypePlan {
            kind: d.kind.name(),
            candidates: candidates(part, d, a, alpha_lo),
        })
        .collect();
    let recommended = rank(&mut grasp_types);
    Plan {
        diagrams: vec![push, seek, offset, offset2, squeeze, push_grasp],
        grasp_types,
        avoided,
        recommended,
    }
}

/// Plan `part` under the uncertainty `u` with the edges `avoid` (0-based, any order, repeats
/// allowed) untouchable: no move of any diagram lies a finger flat on one of them while
/// pushing, squeezing or in the final grasp ([`crate::grasp::Analysis::avoiding`], applied to
/// the robust analysis before erosion). With `avoid` empty this is [`plan_with_uncertainty`]
/// (and, with `u == Uncertainty::exact(part.mu())`, [`plan`]). `u` should be valid
/// ([`Uncertainty::validate`]).
///
/// # Errors
///
/// [`NoSuchEdge`] for an edge index the part does not have.
pub fn plan_with(part: &Part, u: &Uncertainty, avoid: &[usize]) -> Result<Plan, NoSuchEdge> {
    if let Some(&edge) = avoid.iter().find(|&&k| k >= part.len()) {
        return Err(NoSuchEdge {
            edge,
            edges: part.len(),
        });
    }
    let mut avoided = avoid.to_vec();
    avoided.sort_unstable();
    avoided.dedup();
    // The nominal analysis when there is no uncertainty: the same diagrams as the robust one
    // for a point interval (tested), computed the plain way.
    let a = if *u == Uncertainty::exact(part.mu()) {
        Analysis::new(part)
    } else {
        analysis(part, u)
    };
    let a = a.avoiding(part, &avoided);
    Ok(build(part, u, &a, avoided))
}

/// Every diagram of `part` guaranteed under `u` (the friction interval by one robust analysis
/// shared by all of them, the pose and direction errors by erosion:
/// [`crate::uncertainty::guaranteed_with`]) and the best move of each grasp in its guaranteed
/// region. A candidate's `margin_deg` is then the extra uncertainty the move absorbs beyond
/// `u` ([`Candidate::tolerated`]); its `area_deg2` is the guaranteed region's.
///
/// `u` should be valid ([`Uncertainty::validate`]); with `u == Uncertainty::exact(part.mu())`
/// the result equals [`plan`]'s.
pub fn plan_with_uncertainty(part: &Part, u: &Uncertainty) -> Plan {
    build(part, u, &analysis(part, u), Vec::new())
}

/// Compute every diagram of `part` and the best move of each grasp.
pub fn plan(part: &Part) -> Plan {
    build(
        part,
        &Uncertainty::exact(part.mu()),
        &Analysis::new(part),
        Vec::new(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;
    use crate::uncertainty::guaranteed;

    #[test]
    fn exact_uncertainty_plans_like_the_nominal_plan() {
        let p = triangle();
        let nominal = plan(&p);
        let robust = plan_with_uncertainty(&p, &Uncertainty::exact(p.mu()));
        // (Compared as text: wedged regions have a NaN final phi, which is never `==`.)
        assert_eq!(
            format!("{:?}", nominal.diagrams),
            format!("{:?}", robust.diagrams)
        );
        assert_eq!(nominal.grasp_types, robust.grasp_types);
    }

    #[test]
    fn uncertain_plan_uses_the_guaranteed_diagrams() {
        let p = triangle();
        let u = Uncertainty {
            mu_min: 0.15,
            mu_max: 0.35,
            phi: 5.0,
            ori: 50.0,
            delta: 5.0,
        };
        let pl = plan_with_uncertainty(&p, &u);
        let kinds: Vec<&str> = pl.diagrams.iter().map(|d| d.kind.name()).collect();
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
        for d in &pl.diagrams {
            let alone = guaranteed(&p, d.kind, &u);
            assert_eq!(format!("{d:?}"), format!("{alone:?}"), "{:?}", d.kind);
        }
        // Both squeeze grasps of the triangle survive (Figure 3), each best move inside its
        // guaranteed region with its rectangle grown by the margin inside the robust region.
        let sq = &pl.grasp_types[0];
        assert_eq!(sq.kind, "squeeze-grasp");
        assert_eq!(sq.candidates.len(), 2);
        let d = &pl.diagrams[4];
        for c in &sq.candidates {
            assert!(c.margin_deg > 0.0);
            let r = d.regions.iter().find(|r| r.label == c.label).unwrap();
            assert!((r.region.margin(c.delta, c.phi) - c.margin_deg).abs() < 1e-9);
            assert_eq!(c.tolerated(&u), [5.0 + c.margin_deg, 55.0 + c.margin_deg]);
        }
        // Uncertainty never adds guaranteed area.
        let nominal = plan(&p);
        for (g, n) in pl.grasp_types.iter().zip(&nominal.grasp_types) {
            for c in &g.candidates {
                let m = n.candidates.iter().find(|x| x.label == c.label).unwrap();
                assert!(c.area_deg2 <= m.area_deg2 + 1e-6);
            }
        }
    }
}
