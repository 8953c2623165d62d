//! The JSON shapes of executable plans (schema `suregrasp/1`, the plan document's
//! `"execution"` member; documented in the command line's USAGE, "JSON output"): labels with
//! the paper's 1-based names and the user's input indices, as every report.

use super::{ExecutablePlan, GripperMotion, PushBound, Ranked, Rejection, Waypoint};
use crate::part::Part;
use crate::report::{FeatureRef, LabelReport};
use crate::setup::Setup;
use serde::Serialize;

/// A push bound in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct PushReport {
    /// 1 or 2.
    pub finger: u8,
    /// The edge the push settles on.
    pub edge: FeatureRef,
    /// The worst start: that finger's plane orientation, degrees.
    pub from_phi: f64,
    /// The edge-flat orientation it turns to.
    pub to_phi: f64,
    /// Worst-case travel from contact until settled (units); `null` when no bound is known.
    pub until_settled: Option<f64>,
    /// Where the sticking case begins, when it does.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sticking_at_phi: Option<f64>,
}

/// A rejection in JSON: its kind, its numbers and the sentence.
#[derive(Clone, Debug, Serialize)]
pub struct RejectionReport {
    /// The reason and its numbers.
    #[serde(flatten)]
    pub rejection: Rejection,
    /// In words.
    pub why: String,
}

/// The final state in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct FinalReport {
    /// The grasp.
    pub label: LabelReport,
    /// Plane #1's orientation relative to `e1`, degrees.
    pub final_phi: f64,
    /// The part's `e1` heading in the table frame, degrees.
    pub part_heading_deg: f64,
    /// The opening at the grip.
    pub opening: f64,
    /// The COF's distance from finger #1's face.
    pub across: f64,
    /// The COF's position along the fingers relative to the gripper's centre, `[lo, hi]`.
    pub along: [f64; 2],
}

/// A motion in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct MotionReport {
    /// Finger #1's face heading in the table frame, degrees.
    pub heading_deg: f64,
    /// Finger #1's motion direction in the table frame, degrees.
    pub direction_deg: f64,
    /// Opening at the start.
    pub start_opening: f64,
    /// The centre line's offset across, from the nominal COF (positive: towards finger #2).
    pub centre_offset: f64,
    /// The fingers' middle along `t`, from the nominal COF.
    pub finger_offset: f64,
    /// The finger length needed; `null` when unbounded.
    pub finger_length_needed: Option<f64>,
    /// The gripper's travel along the motion direction (push-grasp: before closing).
    pub travel: Option<f64>,
    /// The worst-case push length (the ranking's criterion); `null` when unbounded.
    pub push_length: Option<f64>,
    /// The worst-case pushes.
    pub pushes: Vec<PushReport>,
    /// The waypoints.
    pub waypoints: Vec<Waypoint>,
    /// The final state.
    #[serde(rename = "final")]
    pub final_state: FinalReport,
    /// Swept areas, one convex polygon per segment.
    pub swept: Vec<Vec<[f64; 2]>>,
    /// Every place the part may be at the start (convex outline).
    pub part_set: Vec<[f64; 2]>,
}

impl MotionReport {
    /// Describe motion `m` of `part`.
    pub fn new(part: &Part, m: &GripperMotion) -> MotionReport {
        let push = |p: &PushBound| PushReport {
            finger: p.finger,
            edge: FeatureRef::edge_of(part, p.edge),
            from_phi: p.from_phi,
            to_phi: p.to_phi,
            until_settled: p.until_settled,
            sticking_at_phi: p.sticking_at_phi,
        };
        let f = &m.final_state;
        MotionReport {
            heading_deg: m.heading_deg,
            direction_deg: m.direction_deg,
            start_opening: m.start_opening,
            centre_offset: m.centre_offset,
            finger_offset: m.finger_offset,
            finger_length_needed: m.finger_length_needed,
            travel: m.travel,
            push_length: m.push_length,
            pushes: m.pushes.iter().map(push).collect(),
            waypoints: m.waypoints.clone(),
            final_state: FinalReport {
                label: LabelReport::new(part, f.label),
                final_phi: f.final_phi,
                part_heading_deg: f.part_heading_deg,
                opening: f.opening,
                across: f.across,
                along: f.along,
            },
            swept: m.swept.clone(),
            part_set: m.part_set.clone(),
        }
    }
}

/// One candidate of the executable ranking in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct ExecCandidateReport {
    /// 1-based rank in the executable ranking.
    pub rank: usize,
    /// Its rank in the plan (`overall_rank` of the plan's ranking).
    pub plan_rank: usize,
    /// The grasp type.
    pub grasp_type: &'static str,
    /// The final grasp.
    pub label: LabelReport,
    /// The move.
    pub phi: f64,
    /// The move.
    pub delta: f64,
    /// Its margin, degrees.
    pub margin_deg: f64,
    /// `true` when nothing rejects it.
    pub executable: bool,
    /// Why not, when not.
    pub rejections: Vec<RejectionReport>,
    /// Its motion.
    pub motion: MotionReport,
}

/// The `"execution"` member of a plan document.
#[derive(Clone, Debug, Serialize)]
pub struct ExecutionReport {
    /// The setup, as read (units: metres per unit in `body.unit_m`).
    pub setup: Setup,
    /// Every candidate, executable first.
    pub ranking: Vec<ExecCandidateReport>,
    /// The first executable candidate and why; `null` when none is.
    pub recommended: Option<ExecRecommendation>,
}

/// The recommended executable candidate.
#[derive(Clone, Debug, Serialize)]
pub struct ExecRecommendation {
    /// The candidate.
    #[serde(flatten)]
    pub candidate: ExecCandidateReport,
    /// Why it ranks first.
    pub why: String,
}

impl ExecutionReport {
    /// Describe executable plan `ep` of `part` for `setup`.
    pub fn new(part: &Part, ep: &ExecutablePlan, setup: &Setup) -> ExecutionReport {
        let one = |r: &Ranked| ExecCandidateReport {
            rank: r.rank,
            plan_rank: r.candidate.overall_rank,
            grasp_type: r.kind,
            label: LabelReport::new(part, r.candidate.label),
            phi: r.candidate.mv.phi,
            delta: r.candidate.mv.delta,
            margin_deg: r.candidate.margin_deg,
            executable: r.motion.executable(),
            rejections: r
                .motion
                .rejections
                .iter()
                .map(|x| RejectionReport {
                    rejection: x.clone(),
                    why: x.to_string(),
                })
                .collect(),
            motion: MotionReport::new(part, &r.motion),
        };
        ExecutionReport {
            setup: setup.clone(),
            ranking: ep.ranked.iter().map(one).collect(),
            recommended: ep.recommended().map(|r| ExecRecommendation {
                candidate: one(r),
                why: ep.why.clone().unwrap_or_default(),
            }),
        }
    }
}
