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
//! **Untouchable edges** ([`Spec::avoid`]): every diagram is built from
//! [`crate::grasp::Ingredients::avoiding`], so no move lies a finger flat on an avoided edge
//! while pushing, squeezing or in the final grasp; under uncertainty the robust analysis is cut
//! the same way before erosion.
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
//! Under bounded uncertainty ([`Analysis`] with a [`Spec`]) the diagrams are the guaranteed
//! ones and a candidate's margin is the uncertainty the move absorbs *beyond* the given one:
//!
//! ```
//! use suregrasp_core::{part::Part, analysis::{Analysis, Spec}, uncertainty::Uncertainty};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! // The paper's Figure 3 setting.
//! let u = Uncertainty { mu_min: 0.15, mu_max: 0.35, phi: 5.0, ori: 50.0, delta: 5.0 };
//! let p = Analysis::new(&tri, &Spec::under(u)).unwrap().plan();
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
//! use suregrasp_core::{part::Part, analysis::{Analysis, Spec}};
//! use suregrasp_core::{feature::Feature, diagram::Label};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let avoiding = |k: usize| Analysis::new(&tri, &Spec { avoid: vec![k], ..Spec::nominal(&tri) });
//! let p = avoiding(1).unwrap().plan();
//! let best = p.recommended.as_ref().unwrap();
//! let Label::Grasp { plane1, plane2 } = best.candidate.label else { panic!() };
//! assert!(plane1 != Feature::Edge(1) && plane2 != Feature::Edge(1));
//! assert_eq!(best.candidate.overall_rank, 1);
//! assert!(avoiding(0).unwrap().plan().recommended.is_none());
//! assert!(avoiding(3).is_err()); // no e4
//! ```

use crate::analysis::{Analysis, Spec};
use crate::decision::{compare, decide, quality_under, Decider, Quality, MARGIN_STEP_DEG};
use crate::diagram::{Diagram, DiagramKind, Label, Move};
use crate::grasp::Ingredients;
use crate::numeric::{norm180, norm360};
use crate::part::Part;
use crate::uncertainty::Uncertainty;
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
    /// The chosen move (phi in `[0, 360)`).
    pub mv: Move,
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

/// An untouchable edge ([`Spec::avoid`]) that the part does not have.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the part has no edge e{} (its edges are e1 to e{edges})", edge + 1)]
pub struct NoSuchEdge {
    /// The 0-based edge asked for.
    pub edge: usize,
    /// How many edges the part has.
    pub edges: usize,
}

/// The grasp regions of `d` as candidates (unranked), with the quality of each grasp.
fn candidates(part: &Part, d: &Diagram, a: &Ingredients, alpha_lo: f64) -> Vec<Candidate> {
    d.regions
        .iter()
        .filter(|r| matches!(r.label, Label::Grasp { .. }))
        .filter_map(|r| {
            // Every grasp region is labelled from one seek line of this analysis (its pair,
            // at its final phi); a region without one would have no grasp to rate, and is
            // left out rather than ranked on a made-up quality.
            let final_phi = r.final_phi?;
            let best = r.region.best_move(final_phi)?;
            let seek = a.squeeze.seeks.iter().find(|s| {
                Label::Grasp {
                    plane1: s.pair.plane1,
                    plane2: s.pair.plane2,
                } == r.label
                    && norm180(s.phi - final_phi).abs() <= 1e-6
            })?;
            Some(Candidate {
                label: r.label,
                final_phi,
                area_deg2: r.region.area(),
                mv: Move {
                    delta: best.delta,
                    phi: norm360(best.phi),
                },
                margin_deg: best.margin,
                quality: quality_under(part, seek, alpha_lo, &a.cof),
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
            best.label, best.margin_deg
        );
    };
    let other = format!("{nkind} {}", n.label);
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

/// The plan of an analysis: every diagram, the candidates of each grasp type, the ranking.
pub(crate) fn plan_of(a: &Analysis) -> Plan {
    let part = a.part();
    let diagrams = a.diagrams();
    let alpha_lo = a.spec().uncertainty.angles().lo;
    let mut grasp_types: Vec<GraspTypePlan> = diagrams
        .iter()
        .filter(|d| GRASP_TYPES.contains(&d.kind))
        .map(|d| GraspTypePlan {
            kind: d.kind.name(),
            candidates: candidates(part, d, a.ingredients(), alpha_lo),
        })
        .collect();
    grasp_types.sort_by_key(|g| {
        GRASP_TYPES
            .iter()
            .position(|k| k.name() == g.kind)
            .unwrap_or(usize::MAX)
    });
    let recommended = rank(&mut grasp_types);
    Plan {
        diagrams,
        grasp_types,
        avoided: a.avoided().to_vec(),
        recommended,
    }
}

/// The grasp types a plan ranks, in the order a complete tie keeps: squeeze first (it needs no
/// control of which finger touches first), then offset (plane #1, plane #2), push-grasp.
pub const GRASP_TYPES: [DiagramKind; 4] = [
    DiagramKind::SqueezeGrasp,
    DiagramKind::OffsetGrasp,
    DiagramKind::OffsetGraspPlane2,
    DiagramKind::PushGrasp,
];

/// The plan of `part` at its friction coefficient, without uncertainty (a one-line
/// convenience for [`Analysis::plan`]).
pub fn plan(part: &Part) -> Plan {
    Analysis::new(part, &Spec::nominal(part))
        .expect("the nominal spec is valid")
        .plan()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;
    use crate::uncertainty::guaranteed;

    fn under(p: &Part, u: Uncertainty) -> Plan {
        Analysis::new(p, &Spec::under(u)).unwrap().plan()
    }

    #[test]
    fn exact_uncertainty_plans_like_the_nominal_plan() {
        let p = triangle();
        let nominal = plan(&p);
        let robust = under(&p, Uncertainty::exact(p.mu()));
        assert_eq!(nominal.diagrams, robust.diagrams);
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
        let pl = under(&p, u);
        let kinds: Vec<&str> = pl.diagrams.iter().map(|d| d.kind.name()).collect();
        assert_eq!(
            kinds,
            DiagramKind::ALL
                .iter()
                .map(|k| k.name())
                .collect::<Vec<_>>()
        );
        for d in &pl.diagrams {
            let alone = guaranteed(&p.with_mu(0.15).unwrap(), d.kind, &u);
            assert_eq!(d, &alone, "{:?}", d.kind);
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
            assert!((r.region.margin(c.mv.delta, c.mv.phi) - c.margin_deg).abs() < 1e-9);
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
