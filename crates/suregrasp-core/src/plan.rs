//! Choosing a move: every diagram of a part, and for each grasp type and each reachable final
//! grasp, the move with the largest margin (Section VII, "Making the Final Decision").
//!
//! The margin of a move is the max-norm distance in `(delta, phi)` to the nearest boundary of
//! its region: the error in orientation and direction the move tolerates. The best move of a
//! region is the centre of the largest square that fits in it
//! ([`crate::region::Region::best_move`]).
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

use crate::diagram::DiagramKind;
use crate::diagram::{Diagram, Label};
use crate::grasp::{
    offset_grasp_plane2_with, offset_grasp_with, push_grasp_with, seek_avoidance_diagram,
    squeeze_grasp_with, Analysis,
};
use crate::numeric::norm360;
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
}

/// The candidates of one grasp type (`squeeze-grasp`, `offset-grasp`, ...), best first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GraspTypePlan {
    /// Diagram kind name.
    pub kind: &'static str,
    /// One per reachable final grasp, by decreasing margin; empty when the type has no
    /// guaranteed move.
    pub candidates: Vec<Candidate>,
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
}

fn candidates(d: &Diagram) -> Vec<Candidate> {
    let mut v: Vec<Candidate> = d
        .regions
        .iter()
        .filter(|r| matches!(r.label, Label::Grasp { .. }))
        .filter_map(|r| {
            let (c, m) = r.region.best_move()?;
            Some(Candidate {
                label: r.label,
                final_phi: r.final_phi,
                area_deg2: r.region.area(),
                phi: norm360(c[1]),
                delta: c[0],
                margin_deg: m,
            })
        })
        .collect();
    v.sort_by(|a, b| b.margin_deg.total_cmp(&a.margin_deg));
    v
}

fn grasp_types(ds: [&Diagram; 4]) -> Vec<GraspTypePlan> {
    ds.iter()
        .map(|d| GraspTypePlan {
            kind: d.kind.name(),
            candidates: candidates(d),
        })
        .collect()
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
    let a = analysis(part, u);
    let g = |kind| guaranteed_with(part, kind, u, &a);
    let push = g(DiagramKind::PushStability);
    let seek = g(DiagramKind::SeekAvoidance);
    let offset = g(DiagramKind::OffsetGrasp);
    let offset2 = g(DiagramKind::OffsetGraspPlane2);
    let squeeze = g(DiagramKind::SqueezeGrasp);
    let push_grasp = g(DiagramKind::PushGrasp);
    let grasp_types = grasp_types([&squeeze, &offset, &offset2, &push_grasp]);
    Plan {
        diagrams: vec![push, seek, offset, offset2, squeeze, push_grasp],
        grasp_types,
    }
}

/// Compute every diagram of `part` and the best move of each grasp.
pub fn plan(part: &Part) -> Plan {
    let a = Analysis::new(part);
    let squeeze = squeeze_grasp_with(part, &a);
    let offset = offset_grasp_with(part, &a);
    let offset2 = offset_grasp_plane2_with(part, &a);
    let push_grasp = push_grasp_with(part, &a);
    let grasp_types = grasp_types([&squeeze, &offset, &offset2, &push_grasp]);
    let diagrams = vec![
        a.push.clone(),
        seek_avoidance_diagram(part),
        offset,
        offset2,
        squeeze,
        push_grasp,
    ];
    Plan {
        diagrams,
        grasp_types,
    }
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
