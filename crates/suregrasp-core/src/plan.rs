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

use crate::diagram::{Diagram, Label};
use crate::grasp::{
    offset_grasp_plane2_with, offset_grasp_with, push_grasp_with, seek_avoidance_diagram,
    squeeze_grasp_with, Analysis,
};
use crate::numeric::norm360;
use crate::part::Part;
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

/// Compute every diagram of `part` and the best move of each grasp.
pub fn plan(part: &Part) -> Plan {
    let a = Analysis::new(part);
    let squeeze = squeeze_grasp_with(part, &a);
    let offset = offset_grasp_with(part, &a);
    let offset2 = offset_grasp_plane2_with(part, &a);
    let push_grasp = push_grasp_with(part, &a);
    let grasp_types = [&squeeze, &offset, &offset2, &push_grasp]
        .iter()
        .map(|d| GraspTypePlan {
            kind: d.kind.name(),
            candidates: candidates(d),
        })
        .collect();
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
