//! # suregrasp-sim
//!
//! Physics validation for suregrasp: runs a grasping move in rapier3d (an independent rigid-body
//! engine, not a re-implementation of the analysis) and reads off what happened, so that the
//! analysis's predicted outcomes can be checked against simulated ones.
//!
//! The part is a prism lying on a table (gravity along -z) with its centre of mass above the
//! COF, so the table's support pressure has its centre at the COF; fingers are long, thin
//! kinematic boxes that never touch the table and move slowly at constant velocity. The
//! analysis says the table's friction coefficient does not matter, so it is a free parameter
//! here ([`Friction::table_mu`]).
//!
//! Every motion of the analysis runs: one-finger pushes ([`Motion::Push`], module [`push`])
//! and the two-finger squeezes ([`Motion::Squeeze`], [`Motion::Offset`], [`Motion::Offset2`],
//! [`Motion::PushGrasp`], module [`squeeze`]).
//!
//! | module | what |
//! |---|---|
//! | [`world`] | the rapier world: table, part, fingers, settings applied |
//! | [`push`] | one push: placement, push length, settling, outcome |
//! | [`squeeze`] | two fingers: which finger first, delay, clamping, what each finger touches |
//! | [`validate`] | sampling moves across a diagram and comparing predicted with simulated outcomes |
//! | [`mesh3d`] | 3-D parts from meshes: drops from random orientations, pushes at a height |
//! | [`moves3d`] | a 3-D part's planned moves on its real body in a pose: grasp and tilt |
//!
//! This crate prints nothing and reads no files.
//!
//! # Modelling choices of the test harness
//!
//! Neither changes what the analysis predicts (a quasi-static outcome depends neither on the
//! part's inertia nor, in the planar model, on the height of the push); both make rapier's
//! result closer to that model. They are choices of the harness, not properties of real parts.
//!
//! * **Inflated inertia: yaw x100, tilt x10** ([`Settings::yaw_inertia_factor`],
//!   [`Settings::tilt_inertia_factor`]). rapier solves friction per contact point (a 2x2 block
//!   solve, then a cap on the magnitude), so at a sliding support the friction force points
//!   along `-K v`, K being the contact's effective-mass matrix, rather than along `-v`. K is
//!   `1/m` plus angular terms: `r^2 / I_yaw` for a support point at distance `r` from the centre
//!   of mass, and `z^2 / I_tilt` because the supports lie `z` (half the height) below it. At
//!   natural inertia both terms reach about 40% of `1/m` (for the regression triangle), which
//!   distorts the table's friction law enough to flip the rotation sense of some pushes (the
//!   regression case in `tests/bias_regression.rs`). The notes this harness started from
//!   inflated the yaw inertia about 10x; here that left the regression case undecided (+0.06
//!   degrees after 10 mm where Mason's rule says clockwise) and a validation disagreement 6.6
//!   degrees inside a region, and the tilt term mattered as much as the yaw term. With yaw
//!   x100 and tilt x10 both terms are about 4% of `1/m`. (Much more, yaw x1000, makes the
//!   part sluggish: it lags the quasi-static motion and many settling moves end still
//!   turning.)
//! * **The finger pushes low: 1 to 5 mm above the table on a 20 mm prism**
//!   ([`Settings::finger_band`]). The finger's push at height `z_f` and the table's friction
//!   at `z = 0` form a couple that shifts the centre of the support pressure, and so the
//!   effective COF, by up to `mu_table * z_f` along the push: a real effect of a finite-height
//!   part that the planar analysis leaves out. With the finger's force centred about 3 mm up,
//!   the shift stays under about 2.4 mm on a 10 cm part; pushing at mid-height (10 mm) it
//!   would reach 8 mm for a table mu of 0.8. (On 200 triangle moves, the mid-height finger
//!   gave two disagreements 2.4 and 2.6 degrees inside regions that the low finger does not.)
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! use suregrasp_sim::{simulate, End, Friction, Motion, Move, Settings, Touch};
//! let (square, _) = Part::new("square", &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None, 0.25).unwrap();
//! // Pushed straight with the finger 10 degrees off e1, the square turns flat onto e1.
//! let mv = Move { motion: Motion::Push, phi: 10.0, delta: 90.0, delay: None };
//! let r = simulate(&square, &mv, Friction { finger_mu: 0.25, table_mu: 0.3 }, &Settings::default()).unwrap();
//! assert_eq!(r.end, End::Stable);
//! assert_eq!(r.fingers[0], Touch::Edge { edge: 0 });
//! ```

pub mod execute;
pub mod mesh3d;
pub mod moves3d;
pub mod push;
pub mod squeeze;
pub mod validate;
pub mod world;

use serde::Serialize;
use suregrasp_core::part::Part;
use world::Pose2;

/// Settings of the simulation. [`Settings::default`] holds the values found to make rapier
/// 0.36 quasi-static; lengths relative to the part are in part diameters (the largest distance
/// between two vertices), so results do not depend on the part file's units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Settings {
    /// The part is scaled so that its diameter is this long, metres (0.10).
    pub size_m: f64,
    /// Prism height, metres (0.02).
    pub height_m: f64,
    /// Part mass, kg (0.06).
    pub mass_kg: f64,
    /// Factor on the part's yaw inertia (100): see "Modelling choices" in the crate docs.
    pub yaw_inertia_factor: f64,
    /// Factor on the part's tilt inertias, about the horizontal axes (10): see "Modelling
    /// choices".
    pub tilt_inertia_factor: f64,
    /// Finger speed, m/s (0.015: at most 1.5 cm/s keeps rapier quasi-static).
    pub finger_speed: f64,
    /// Finger thickness, metres (0.002).
    pub finger_thickness_m: f64,
    /// The finger spans this band of the part's height, as fractions (0.05 to 0.25, i.e. 1 to
    /// 5 mm: low, see "Modelling choices", and never touching the table).
    pub finger_band: [f64; 2],
    /// Half-side of the table slab, metres (50).
    pub table_half_extent_m: f64,
    /// Time step, seconds (1/240).
    pub dt: f64,
    /// Solver iterations per step (8).
    pub solver_iterations: usize,
    /// rapier's `length_unit` (0.01 for a part of about 10 cm).
    pub length_unit: f64,
    /// The part collider's friction (10). With the `Min` combine rule everywhere, contacts get
    /// the finger's or the table's coefficient exactly.
    pub part_friction: f64,
    /// Time the part rests on the table before the finger moves, seconds (0.25).
    pub settle_s: f64,
    /// Initial gap between finger and part, in part diameters (0.01).
    pub gap_size: f64,
    /// Push length: normal finger travel after first contact, in part diameters.
    pub max_travel: f64,
    /// An edge flat on the finger and turning less than `still_deg` over this much normal
    /// travel (part diameters) has settled; the same window decides "still turning" at the end.
    pub settle_window: f64,
    /// Rotation (degrees) below which the part counts as not turning over a window.
    pub still_deg: f64,
    /// A vertex closer than this to the finger's face (part diameters) touches it.
    pub touch_tol: f64,
    /// Offset squeezes: the second finger enters this far from the part (part diameters,
    /// 0.002), so it touches almost at once.
    pub second_gap: f64,
    /// Two fingers sunk this far into the part together (part diameters, 0.03: 3 mm on the
    /// 10 cm part) clamp it: see [`squeeze`]. The depth stands for the squeezing force (the
    /// fingers are kinematic), and the analysis assumes that force dominates the table's
    /// friction: at 0.003 a square squeezed up to 3 degrees outside its (V-V) avoidance region
    /// read as wedged (it slips only slowly there, against the table), more so on a grippy
    /// table; at 0.03 the simulated wedge boundary sits within 0.5 degrees of `phi_s +- alpha`
    /// for table mu 0.2 to 0.8 (`examples/clamp_probe.rs`).
    pub clamp_depth: f64,
    /// After the clamp the fingers open until they are sunk only this far (part diameters,
    /// 0.003) and the part is held there: see [`squeeze`].
    pub relax_depth: f64,
    /// Time a part that seems clamped is held with the fingers stopped, to see that it stays
    /// touching both and still, before the outcome is read, seconds (0.1).
    pub hold_s: f64,
    /// Closing speed of each finger once both touch, m/s (0.005: slow enough that the part,
    /// with its inflated yaw inertia, turns with the fingers instead of lagging into them).
    pub squeeze_speed: f64,
    /// An edge within this angle of a finger's face (degrees, 1) lies flat on it at the end
    /// of a squeeze. Near flat the squeeze's turning torque vanishes while the table's
    /// friction torque does not, so a held part can stop a few tenths of a degree short of
    /// flat (a real gripper's too); at 0.5 six grasps of the square and rectangle, 5 to 30
    /// degrees inside their regions, ended 0.6-0.75 degrees short and read as wedges.
    pub flat_tol_deg: f64,
    /// Closing of the fingers after both touch beyond which a squeeze gives up unclamped
    /// (part diameters, 1).
    pub squeeze_limit: f64,
    /// At most this much simulated time (seconds, to one step) between two snapshots after
    /// first contact, besides their usual spacing (pushes: every 1/40 of `max_travel`;
    /// squeezes: every 24 steps): infinite by default; the viewer's animation asks for 1/30 s.
    /// Snapshots only read the world, so the run is the same (and the field is left out of the
    /// settings' JSON).
    #[serde(skip)]
    pub snapshot_every_s: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            size_m: 0.10,
            height_m: 0.02,
            mass_kg: 0.06,
            yaw_inertia_factor: 100.0,
            tilt_inertia_factor: 10.0,
            finger_speed: 0.015,
            finger_thickness_m: 0.002,
            finger_band: [0.05, 0.25],
            table_half_extent_m: 50.0,
            dt: 1.0 / 240.0,
            solver_iterations: 8,
            length_unit: 0.01,
            part_friction: 10.0,
            settle_s: 0.25,
            gap_size: 0.01,
            max_travel: 4.0,
            settle_window: 0.1,
            still_deg: 0.05,
            touch_tol: 0.002,
            second_gap: 0.002,
            clamp_depth: 0.03,
            relax_depth: 0.003,
            hold_s: 0.1,
            squeeze_speed: 0.005,
            flat_tol_deg: 1.0,
            squeeze_limit: 1.0,
            snapshot_every_s: f64::INFINITY,
        }
    }
}

/// Friction coefficients of a simulated move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Friction {
    /// Finger-part coefficient (the analysis's mu).
    pub finger_mu: f64,
    /// Table-part coefficient (the analysis says it does not matter).
    pub table_mu: f64,
}

impl Friction {
    fn check(&self) -> Result<(), SimError> {
        for (name, v) in [("finger", self.finger_mu), ("table", self.table_mu)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(SimError::BadMove(format!(
                    "the {name} friction coefficient must be a finite number >= 0, got {v}"
                )));
            }
        }
        Ok(())
    }
}

/// The moves of the analysis (the core's: one finger pushing, squeezing, offset squeezes
/// with either finger first, push-grasp).
pub use suregrasp_core::motion::Motion;

/// One move to simulate: the paper's `(phi, delta)` and, for two-finger motions, the delay
/// between the fingers' contacts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Move {
    /// Which motion.
    pub motion: Motion,
    /// Finger-plane orientation, degrees clockwise from e1.
    pub phi: f64,
    /// Motion direction, degrees counter-clockwise from the plane, `0 < delta < 180`.
    pub delta: f64,
    /// `offset` and `offset2`: how far (millimetres of normal travel after its first contact)
    /// the first finger pushes alone before the second finger closes; 0 when absent. Refused
    /// for the other motions.
    pub delay: Option<f64>,
}

/// Why a move could not be simulated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The move's parameters are invalid.
    #[error("{0}")]
    BadMove(String),
}

/// How a move ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// Settled: an edge flat against the finger and not turning; for a squeeze, clamped with an
    /// edge flat on at least one finger (a grasp).
    Stable,
    /// Still turning when the push ended.
    Rolling,
    /// Neither settled nor turning (e.g. balanced on a vertex).
    Unsettled,
    /// Two fingers, each on a vertex, clamping the part (a (V-V) wedge; squeezes only).
    Wedged,
}

impl End {
    /// The name used in JSON and tables.
    pub fn name(self) -> &'static str {
        match self {
            End::Stable => "stable",
            End::Rolling => "rolling",
            End::Unsettled => "unsettled",
            End::Wedged => "wedged",
        }
    }
}

/// What touches a finger at the end (0-based indices in the paper's numbering).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Touch {
    /// Edge `edge` lies flat on the finger (both its vertices touch).
    Edge {
        /// 0-based edge index.
        edge: usize,
    },
    /// Only this vertex touches.
    Vertex {
        /// 0-based vertex index.
        vertex: usize,
    },
    /// Nothing touches.
    None,
    /// More than one edge's worth of vertices touch (should not happen for a convex part).
    Several {
        /// 0-based vertex indices.
        vertices: Vec<usize>,
    },
}

/// Numbers describing how a move went.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Trajectory {
    /// Time steps taken, including the initial rest.
    pub steps: usize,
    /// Simulated time, seconds.
    pub sim_time_s: f64,
    /// Normal finger travel before first contact, metres (absent if the finger never touched).
    pub first_contact_travel_m: Option<f64>,
    /// Normal finger travel from first contact to the end, metres.
    pub normal_travel_m: f64,
    /// Normal travel (after first contact) at which the settled edge became flat for good.
    pub settled_after_m: Option<f64>,
    /// Part rotation from first contact to the end, degrees, counter-clockwise positive (equal
    /// to the change of phi).
    pub rotation_deg: f64,
    /// Rotation over the last settling window, degrees (absolute range).
    pub turn_last_window_deg: f64,
    /// Part displacement along the finger relative to the finger, metres.
    pub slide_along_finger_m: f64,
    /// Largest tilt of the part from upright, degrees.
    pub max_tilt_deg: f64,
    /// Largest height change of the part, metres.
    pub max_lift_m: f64,
    /// Largest finger-part penetration seen after first contact, metres.
    pub max_penetration_m: f64,
    /// The part left the finger after first contact.
    pub lost_contact: bool,
    /// Metres per part-file unit.
    pub scale_m_per_unit: f64,
    /// Two-finger motions: the squeeze phase (absent for a push).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub squeeze: Option<SqueezeTrajectory>,
}

/// Numbers about a two-finger move. For these moves the [`Trajectory`]'s push numbers
/// (first contact, normal travel, settling, slide, lost contact) are the first finger's
/// (finger 1 for `squeeze`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SqueezeTrajectory {
    /// The finger that touched first (1 or 2; absent for `squeeze`, where both start at once).
    pub first_finger: Option<usize>,
    /// The first finger's normal travel after contact when the second finger entered, metres.
    pub second_entered_after_m: Option<f64>,
    /// Simulated time at which both fingers touched, seconds.
    pub both_touching_after_s: Option<f64>,
    /// Part rotation from first contact until both fingers touched, degrees.
    pub rotation_before_squeeze_deg: Option<f64>,
    /// Part rotation while both fingers touched, degrees.
    pub squeeze_rotation_deg: Option<f64>,
    /// How much the faces closed while both touched, metres.
    pub squeeze_closing_m: Option<f64>,
    /// The depth the fingers had sunk into the part when it counted as clamped, metres
    /// (absent: never clamped).
    pub clamp_depth_m: Option<f64>,
}

/// The poses at one moment, for drawings.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Snapshot {
    /// Simulated time, seconds.
    pub time_s: f64,
    /// Normal finger travel after first contact, metres.
    pub normal_travel: f64,
    /// The part's pose (table frame).
    pub part: Pose2,
    /// Middle of each finger's contact face (table frame, metres): finger 1 (plane #1), then,
    /// for two-finger motions, finger 2; `None` while that finger has not entered yet.
    pub finger_faces: Vec<Option<[f64; 2]>>,
}

/// The result of a simulated move.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MoveResult {
    /// How it ended.
    pub end: End,
    /// Orientation phi of the part relative to finger 1 at the end, degrees in `[0, 360)`.
    pub final_phi: f64,
    /// What touches each finger at the end.
    pub fingers: Vec<Touch>,
    /// For an edge flat on finger 1: `|final_phi - xi|`, degrees.
    pub edge_error_deg: Option<f64>,
    /// Numbers about the run.
    pub trajectory: Trajectory,
    /// Poses over the run (first at rest, then at first contact, then regularly, and the end).
    #[serde(skip)]
    pub snapshots: Vec<Snapshot>,
}

impl MoveResult {
    /// The edge flat on finger 1 in a stable end, if any.
    pub fn stable_edge(&self) -> Option<usize> {
        match (self.end, self.fingers.first()) {
            (End::Stable, Some(Touch::Edge { edge })) => Some(*edge),
            _ => None,
        }
    }
}

/// Simulate one move of `part`; the finger-part coefficient is `friction.finger_mu` (usually
/// `part.mu()`).
pub fn simulate(
    part: &Part,
    mv: &Move,
    friction: Friction,
    settings: &Settings,
) -> Result<MoveResult, SimError> {
    match mv.motion {
        Motion::Push => {
            if mv.delay.is_some() {
                return Err(SimError::BadMove(
                    "--delay applies only to two-finger motions".into(),
                ));
            }
            push::simulate_push(part, mv.phi, mv.delta, friction, settings)
        }
        other => {
            squeeze::simulate_squeeze(part, other, mv.phi, mv.delta, mv.delay, friction, settings)
        }
    }
}
