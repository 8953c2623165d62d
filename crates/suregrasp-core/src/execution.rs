//! From a guaranteed move to a gripper motion in the robot's frame (issue 11): for a plan's
//! candidate and a [`Setup`], the gripper's orientation, its start pose (clear of every place
//! the part may be), the centre offset that decides which finger touches first, the travel
//! and the worst-case pushing distance, the closing, the final state with what is still
//! uncertain, and whether the motion is executable (opening, finger length, obstacles). The
//! rules are the reference note's ("From a move (delta, phi) to a motion a robot can run",
//! *the note*), cited by section; Brost leaves them out (Section II: "start position and
//! pushing distance ... will be addressed in a later paper").
//!
//! **Frames.** The gripper frame of a candidate has its origin at the part's nominal COF, `t`
//! along finger #1's face (plane #1's direction) and `n` its inward normal, towards finger #2.
//! The part's `e1` has heading `phi` there (the paper's convention); in the table frame `t`
//! has heading `theta + h1 - phi` ([`GripperMotion::heading_deg`]), `h1` being `e1`'s heading in
//! the part file. Every output is in the table frame.
//!
//! **What is uncertain.** The part's orientation relative to the gripper is within `phi +-
//! (U_phi + U_ori)` (the set `Theta`), its COF within the setup's disk or box, the fingers
//! within `m` of where they are sent, the motion direction within `delta +- U_delta`, the
//! friction within its interval. Orientation errors turn the part about its COF.
//!
//! **The motions** (waypoints: the gripper's centre, the midpoint between the finger faces at
//! the fingers' middle, and its opening; between two waypoints both change linearly):
//!
//! * squeeze, offset-grasp, offset-grasp-plane2: from the start, both fingers close, each
//!   moving along its own motion direction of the diagram (finger #1 along `delta`, finger #2
//!   along `180 - delta` in its own frame), so the gripper centre moves along `t` by `cot delta`
//!   per unit of each finger's closing and its line across stays; they close to the final
//!   grasp's width, where the gripper grips. Which finger touches first is decided by where the
//!   part is between the fingers at the start (the note, section 2 (b), with the motion
//!   direction's error: plane #1 first iff its gap over the sum of both gaps is below its
//!   share of the closing speed).
//! * push-grasp: the open gripper translates along the motion direction far enough for the
//!   worst-case push to have settled (the note, section 2 (d), the second form), then finger #1
//!   stays and finger #2 closes.
//!
//! **Pushing distance** (the note, section 1): for the worst start in the uncertainty set, the
//! finger travel until the part has settled is at most `integral of lambda dtheta /
//! sin(delta)` with the lever `lambda <= |t.p| + a^2 / d_min` (case A); it holds for every
//! support distribution within the part's outline (`a` is the largest distance from the COF to
//! a vertex). Where the friction cone at the contact holds the COF on the way (case B) no bound
//! is known: the motion is not executable with a guaranteed distance
//! ([`Rejection::NoDistanceBound`]).
//!
//! **Finger length and the residual** (the note, section 2 (c)): the part's COF moves along the
//! finger, relative to it, by the approach and push kinematics (between 0 and the fingers'
//! tangential travel, with the sign of `-cos delta`) plus the rotation terms (the push's
//! `integral (|p| + a^2/d_min) dtheta`, an edge length per vertex switch, and `a` times the
//! squeeze's turn for the part's points about the COF). The fingers must cover the part's
//! extent along `t` over every orientation it passes through plus all of this. After the grasp
//! the part's orientation and its position across the fingers are known; along them, the
//! residual interval is [`FinalState::along`].
//!
//! **Obstacles.** The part is between the finger faces and within the fingers' length at
//! every moment, so the area swept by the gripper's outer box (finger back to finger back,
//! finger length long), grown by the positioning error and by the orientation and direction
//! errors' reach, holds every place of the fingers and of the part; a motion is executable only
//! if that area misses every obstacle (Section VII, "avoiding nearby obstacles").
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{analysis::{Analysis, Spec}, part::Part, uncertainty::Uncertainty};
//! use suregrasp_core::setup::{Body, Closing, Gripper, Placement, Setup, XyUncertainty};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let u = Uncertainty { mu_min: 0.25, mu_max: 0.25, phi: 2.0, ori: 5.0, delta: 2.0 };
//! let a = Analysis::new(&tri, &Spec::under(u)).unwrap();
//! let setup = Setup {
//!     gripper: Gripper { max_opening: 20.0, finger_length: 40.0, finger_thickness: 1.0,
//!                        closing: Closing::Both { speed_ratio: 1.0 }, positioning_error: 0.2 },
//!     placement: Placement { x: 50.0, y: 20.0, theta: 0.0, xy: XyUncertainty::Disk { radius: 0.5 } },
//!     obstacles: vec![],
//!     body: Body { unit_m: 0.01, height: 2.0, mass_kg: 0.05 },
//! };
//! let ep = a.executable_plan(&setup).unwrap();
//! let best = ep.recommended().unwrap();
//! assert!(best.motion.executable());
//! assert!(best.motion.start_opening <= 20.0);
//! assert_eq!(best.motion.waypoints.first().unwrap().name, "start");
//! ```

mod rank;
pub mod report;
pub(crate) mod support;

use crate::analysis::Analysis;
use crate::diagram::{DiagramKind, Label};
use crate::numeric::norm360;
use crate::plan::Candidate;
use crate::setup::{polygon, Setup, SetupError};
use geo::Intersects;
use serde::Serialize;
use support::{Support, MINUS_N, MINUS_T, PLUS_N, PLUS_T};

pub use rank::{ExecutablePlan, Ranked};

/// One point of a motion: where the gripper is and how wide it is open.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Waypoint {
    /// `start`, `pushed` (push-grasp: the worst-case push has settled) or `grip` (closed to the
    /// final grasp's width: grip here).
    pub name: &'static str,
    /// The gripper's centre (the midpoint between the finger faces, at the fingers' middle),
    /// table frame.
    pub centre: [f64; 2],
    /// The heading of finger #1's face (its `t` axis), degrees counter-clockwise from the
    /// table's x; finger #2 is on the left of it (along `n`).
    pub heading_deg: f64,
    /// The distance between the finger faces.
    pub opening: f64,
    /// The gripper body's closing point (where its fingers would meet), table frame: the
    /// centre moved along `n` by `(k - 1/2)` times the opening, `k` being finger #1's share of
    /// the closing ([`crate::setup::Closing::share1`]). A controller commanding the wrist
    /// follows this point.
    pub wrist: [f64; 2],
}

/// The worst-case push of one finger (the note, section 1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PushBound {
    /// The pushing finger, 1 or 2.
    pub finger: u8,
    /// The edge it settles on (0-based).
    pub edge: usize,
    /// The worst start (that finger's plane orientation, degrees, unwrapped as `to_phi`).
    pub from_phi: f64,
    /// The edge-flat orientation the push ends at.
    pub to_phi: f64,
    /// The finger's worst-case travel along its motion direction from first contact until the
    /// part has settled (`None`: no bound is known, case B).
    pub until_settled: Option<f64>,
    /// Where case B begins on the way (that finger's plane orientation), if it does.
    pub sticking_at_phi: Option<f64>,
    /// The rotation terms of the drift along the finger (`None` with case B).
    pub drift: Option<f64>,
}

/// The grasp at the end of the motion and what is still uncertain.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FinalState {
    /// The grasp.
    pub label: Label,
    /// Plane #1's orientation relative to `e1` (the candidate's final phi).
    pub final_phi: f64,
    /// The part's `e1` heading in the table frame at the end, degrees.
    pub part_heading_deg: f64,
    /// The opening at the grip: the part's width across the fingers in the grasp.
    pub opening: f64,
    /// How far the COF is from finger #1's face (exactly known).
    pub across: f64,
    /// Where the COF may be along the fingers, relative to the gripper's centre at the end
    /// (`[lo, hi]` along `t`): the residual uncertainty.
    pub along: [f64; 2],
}

/// Why a motion is not executable.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Rejection {
    /// The start opening exceeds the gripper's.
    Opening {
        /// The opening the motion needs.
        needed: f64,
        /// The gripper's largest.
        max: f64,
    },
    /// The fingers are shorter than the motion needs (their ends could touch the part).
    FingerLength {
        /// The length the motion needs.
        needed: f64,
        /// The fingers' length.
        length: f64,
    },
    /// A push passes an orientation where the friction cone holds the COF (the note, section 1
    /// case B): no bound on its distance (or on the drift it causes) is known.
    NoDistanceBound {
        /// The pushing finger.
        finger: u8,
        /// Its plane orientation there.
        phi: f64,
    },
    /// The swept area meets an obstacle.
    Obstacle {
        /// The obstacle's name.
        name: String,
        /// The first segment that meets it (between waypoints `segment` and `segment + 1`).
        segment: usize,
    },
}

impl std::fmt::Display for Rejection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Rejection::Opening { needed, max } => write!(
                f,
                "the start opening {needed:.3} exceeds the gripper's largest, {max}"
            ),
            Rejection::FingerLength { needed, length } => write!(
                f,
                "the fingers must be at least {needed:.3} long for their ends never to touch the part; they are {length}"
            ),
            Rejection::NoDistanceBound { finger, phi } => write!(
                f,
                "finger #{finger}'s push passes phi {phi:.2}, where the friction cone holds the COF (sticking, reference note section 1 case B): no bound on the pushing distance is known"
            ),
            Rejection::Obstacle { name, segment } => write!(
                f,
                "the swept area of the gripper (which holds every place of the part) meets obstacle {name:?} (segment {segment})"
            ),
        }
    }
}

/// The motion of one candidate.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GripperMotion {
    /// The grasp type (diagram kind name).
    pub grasp_type: &'static str,
    /// Finger #1's face heading, degrees counter-clockwise from the table's x.
    pub heading_deg: f64,
    /// Finger #1's motion direction (the move's `delta` from its face), degrees
    /// counter-clockwise from the table's x; finger #2 moves along its mirror image about `n`.
    pub direction_deg: f64,
    /// The waypoints, from the start to the grip (empty when no bound makes them).
    pub waypoints: Vec<Waypoint>,
    /// The opening at the start.
    pub start_opening: f64,
    /// Where the gripper's centre line is across the fingers at the start, relative to the
    /// part's nominal COF (along `n`): positive puts the part nearer finger #1 (offset-grasp,
    /// plane #1 first), negative nearer finger #2.
    pub centre_offset: f64,
    /// Where the fingers' middle is along `t`, relative to the nominal COF, at the start.
    pub finger_offset: f64,
    /// The finger length the motion needs (`None`: unbounded).
    pub finger_length_needed: Option<f64>,
    /// The worst-case pushes (push-grasp: finger #1's; offset: the first finger's; squeeze:
    /// both, either may be first).
    pub pushes: Vec<PushBound>,
    /// The worst-case push length, the ranking's criterion (the paper's "optimal pushing
    /// distance"): push-grasp, the push until settled; offset and squeeze, the first finger's
    /// push before the other touches (at most the closing); `None` when unbounded.
    pub push_length: Option<f64>,
    /// The gripper's travel along the motion direction before it closes (push-grasp), or
    /// while closing (the others).
    pub travel: Option<f64>,
    /// The final state.
    pub final_state: FinalState,
    /// The swept areas, one convex polygon per segment of the motion (table frame).
    pub swept: Vec<Vec<[f64; 2]>>,
    /// The outline of every place the part may be at the start (a convex polygon holding the
    /// part at every pose of its uncertainty set).
    pub part_set: Vec<[f64; 2]>,
    /// Why it is not executable; empty when it is.
    pub rejections: Vec<Rejection>,
}

impl GripperMotion {
    /// `true` when nothing rejects it.
    pub fn executable(&self) -> bool {
        self.rejections.is_empty()
    }
}

/// Why a setup cannot be used for an analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ExecutionError(pub SetupError);

impl Analysis {
    /// The plan with every candidate's motion for `setup`, executable candidates first
    /// ([`ExecutablePlan`]). The plan itself is [`Analysis::plan`]'s, unchanged.
    ///
    /// # Errors
    ///
    /// The setup's first invalid value ([`Setup::validate`]).
    pub fn executable_plan(&self, setup: &Setup) -> Result<ExecutablePlan, ExecutionError> {
        setup.validate().map_err(ExecutionError)?;
        Ok(rank::executable_plan(self, setup))
    }

    /// The motion of candidate `c` of grasp type `kind` (a kind of [`crate::plan::GRASP_TYPES`])
    /// for `setup` (assumed valid).
    pub fn motion(&self, setup: &Setup, kind: DiagramKind, c: &Candidate) -> GripperMotion {
        let s = Support::new(self.part());
        let set = start_set(self.part(), &s, setup, self.spec().uncertainty.phi_total());
        motion_of(self, &s, setup, &set, kind, c)
    }
}

/// The reference note's bound (section 1, case A) on a finger's travel along its motion
/// direction `delta` from first contact until a push that starts at plane orientation `from`
/// has turned the part to `to` (the edge-flat line it settles at, unwrapped in the push's
/// branch), the finger's friction angle at most `alpha` (degrees): `integral of (|t.p| + a^2 /
/// d_min) dtheta / sin(delta)`, for every support distribution within the part's outline.
/// `None` when the push passes an orientation where the friction cone holds the COF (case B:
/// no bound known).
pub fn push_travel_bound(
    part: &crate::part::Part,
    from: f64,
    to: f64,
    delta: f64,
    alpha: f64,
) -> Option<f64> {
    Support::new(part)
        .lever(from, to, alpha)
        .ok()
        .map(|l| l.advance / delta.to_radians().sin())
}

/// The push of one finger from its move: the push region holding it, and the lever
/// integral from the worst start. `plane` is 1 or 2; `(delta, phi)` in that finger's frame.
fn push_bound(
    a: &Analysis,
    s: &Support,
    plane: u8,
    delta: f64,
    phi: f64,
    spread: f64,
    alpha: f64,
) -> Option<(PushBound, [f64; 2])> {
    // The start's push region, unwrapped around its edge-flat line: the branch of phi in which
    // every start of the uncertainty rectangle runs straight to xi.
    let (region, phi_u) = a.ingredients().push_regions.iter().find_map(|r| {
        [-360.0, 0.0, 360.0].iter().find_map(|&j| {
            let p = phi + j;
            r.traps
                .iter()
                .any(|t| t.d0 <= delta && delta <= t.d1 && t.lo(delta) <= p && p <= t.hi(delta))
                .then_some((r, p))
        })
    })?;
    let xi = region.xi + 360.0 * ((phi_u - region.xi) / 360.0).round();
    let mut worst: Option<(f64, f64, f64)> = None; // (advance, drift, from)
    let mut sticking = None;
    for from in [phi_u - spread, phi_u + spread] {
        match s.lever(from, xi, alpha) {
            Ok(l) => {
                if worst.is_none_or(|w| l.advance > w.0) {
                    worst = Some((l.advance, worst.map_or(l.drift, |w| w.1.max(l.drift)), from));
                } else if let Some(w) = worst.as_mut() {
                    w.1 = w.1.max(l.drift);
                }
            }
            Err(at) => {
                sticking = sticking.or(Some(at));
            }
        }
    }
    let from = if phi_u - spread - xi > 0.0 || xi - (phi_u + spread) > 0.0 {
        // Both ends on one side: the farther one.
        if (phi_u - spread - xi).abs() > (phi_u + spread - xi).abs() {
            phi_u - spread
        } else {
            phi_u + spread
        }
    } else {
        worst.map_or(phi_u, |w| w.2)
    };
    let bound = PushBound {
        finger: plane,
        edge: region.edge,
        from_phi: from,
        to_phi: xi,
        until_settled: None,
        sticking_at_phi: sticking,
        drift: None,
    };
    let advance = match (sticking, worst) {
        (None, Some((adv, drift, _))) => Some((adv, drift)),
        _ => None,
    };
    let range = [(phi_u - spread).min(xi), (phi_u + spread).max(xi)];
    Some((
        PushBound {
            until_settled: advance.map(|x| x.0),
            drift: advance.map(|x| x.1),
            ..bound
        },
        range,
    ))
}

/// The branch of `x` nearest to `near`.
fn near(x: f64, near: f64) -> f64 {
    x + 360.0 * ((near - x) / 360.0).round()
}

fn motion_of(
    a: &Analysis,
    s: &Support,
    setup: &Setup,
    part_set: &[[f64; 2]],
    kind: DiagramKind,
    c: &Candidate,
) -> GripperMotion {
    let part = a.part();
    let u = &a.spec().uncertainty;
    let g = &setup.gripper;
    let m = g.positioning_error;
    let spread = u.phi_total();
    let alpha = u.angles().hi;
    let (phi, delta) = (c.mv.phi, c.mv.delta);
    // The motion direction's range and the sines and cotangents that bound its effects
    // (sin is concave on (0, 180): its least value is at an end).
    let (d_lo, d_hi) = (delta - u.delta, delta + u.delta);
    let sin_min = d_lo.to_radians().sin().min(d_hi.to_radians().sin());
    let sin_max = if d_lo <= 90.0 && 90.0 <= d_hi {
        1.0
    } else {
        d_lo.to_radians().sin().max(d_hi.to_radians().sin())
    };
    let cot = |d: f64| 1.0 / d.to_radians().tan();
    let cos = |d: f64| d.to_radians().cos();

    // The table frame: the COF's nominal place and the gripper's axes.
    let pl = &setup.placement;
    let cof = pl.to_table(part.cof());
    let h1 = {
        let (v0, v1) = (part.vertex(0), part.vertex(1));
        crate::numeric::heading([v1[0] - v0[0], v1[1] - v0[1]])
    };
    let heading = norm360(pl.theta + h1 - phi);
    let (sh, ch) = heading.to_radians().sin_cos();
    let (tv, nv) = ([ch, sh], [-sh, ch]);
    let to_table = |q: [f64; 2]| {
        [
            cof[0] + q[0] * tv[0] + q[1] * nv[0],
            cof[1] + q[0] * tv[1] + q[1] * nv[1],
        ]
    };
    let (rho_n, rho_t) = (pl.xy.half_width(nv), pl.xy.half_width(tv));

    // The pushes: which finger may push first, and from where to where (Section V: the offset
    // diagrams' first finger; squeeze-grasp, either).
    let planes: &[u8] = match kind {
        DiagramKind::OffsetGrasp | DiagramKind::PushGrasp => &[1],
        DiagramKind::OffsetGraspPlane2 => &[2],
        _ => &[1, 2],
    };
    let mut pushes = Vec::new();
    let mut ranges = vec![[phi - spread, phi + spread]];
    for &p in planes {
        let (d, f) = if p == 1 {
            (delta, phi)
        } else {
            (180.0 - delta, phi + 180.0)
        };
        if let Some((b, r)) = push_bound(a, s, p, d, f, spread, alpha) {
            let shift = if p == 1 { 0.0 } else { -180.0 };
            let lo = near(r[0] + shift, phi - spread);
            ranges.push([lo, lo + (r[1] - r[0])]);
            pushes.push(b);
        }
    }
    // Every orientation the part passes through (Theta*): the starts, the pushes, the turn to
    // the grasp (monotone within the basin).
    // The grasp's orientation in the branch where squeezing starts: after the first finger's
    // push (its edge-flat line) or from the start.
    let squeeze_from = pushes.first().map_or(phi, |p| {
        if p.finger == 1 {
            p.to_phi
        } else {
            p.to_phi - 180.0
        }
    });
    let final_u = near(c.final_phi, near(squeeze_from, phi));
    let lo_all = ranges.iter().map(|r| r[0]).fold(final_u, f64::min);
    let hi_all = ranges.iter().map(|r| r[1]).fold(final_u, f64::max);
    let (t0, t1) = (phi - spread, phi + spread);

    // (a) The start opening: clear of every pose of the set (the note, section 2 (a)).
    let mut y1 = -(rho_n + s.max_over(t0, t1, MINUS_N) + m);
    let mut y2 = rho_n + s.max_over(t0, t1, PLUS_N) + m;
    let ratio = sin_max / sin_min;
    let slack = 1e-9 * part.scale();
    match kind {
        // (b) Plane #1 touches first iff its gap g1 and plane #2's g2 keep g1 sin_max <
        // g2 sin_min for every pose (the fingers' normal speeds differ by at most that).
        DiagramKind::OffsetGrasp => {
            let need = (rho_n + m) * (1.0 + ratio) + s.max_difference(t0, t1, PLUS_N, ratio)
                - ratio * y1
                + slack;
            y2 = y2.max(need);
        }
        DiagramKind::OffsetGraspPlane2 => {
            let need = (rho_n + m) * (1.0 + ratio)
                + s.max_difference(t0, t1, MINUS_N, ratio)
                + ratio * y2
                + slack;
            y1 = y1.min(-need);
        }
        // (d) During the push plane #2 must not touch: the opening exceeds every width the
        // part passes through.
        DiagramKind::PushGrasp => {
            let w_max = s.max_over(lo_all, hi_all, PLUS_N) + s.max_over(lo_all, hi_all, MINUS_N);
            y2 = y2.max(y1 + w_max + m);
        }
        _ => {}
    }
    let w0 = y2 - y1;
    let w_final = s.width(final_u);
    let mut rejections = Vec::new();
    if w0 > g.max_opening {
        rejections.push(Rejection::Opening {
            needed: w0,
            max: g.max_opening,
        });
    }
    for p in &pushes {
        if let Some(phi) = p.sticking_at_phi {
            rejections.push(Rejection::NoDistanceBound {
                finger: p.finger,
                phi,
            });
        }
    }
    let bounded = pushes.iter().all(|p| p.until_settled.is_some());
    let pushes: Vec<PushBound> = pushes
        .into_iter()
        .map(|p| PushBound {
            until_settled: p.until_settled.map(|adv| adv / sin_min),
            ..p
        })
        .collect();

    // The travel and the kinematic drift of the COF along the finger, relative to it (between
    // 0 and the fingers' tangential travel, with the sign of -cos delta).
    let closing_n = 0.5 * (w0 - w_final);
    let (travel, kin, push_length) = if kind == DiagramKind::PushGrasp {
        let settle = pushes.first().and_then(|p| p.until_settled);
        match settle {
            Some(sp) => {
                // (d) The largest gap before contact, then the worst push.
                let g1 = (rho_n + m) - s.min_over(t0, t1, MINUS_N) - y1;
                let travel = g1 / sin_min + sp;
                let kin = [
                    travel * (-cos(d_lo)).min(0.0),
                    travel * (-cos(d_hi)).max(0.0),
                ];
                (Some(travel), kin, Some(sp))
            }
            None => (None, [0.0, 0.0], None),
        }
    } else {
        let travel = closing_n / sin_min;
        let kin = [
            closing_n * (-cot(d_lo)).min(0.0),
            closing_n * (-cot(d_hi)).max(0.0),
        ];
        // The first finger pushes at most until the other touches: at most the closing.
        let first = pushes
            .iter()
            .map(|p| p.until_settled.map_or(travel, |x| x.min(travel)))
            .fold(0.0, f64::max);
        (Some(travel), kin, bounded.then_some(first))
    };

    // (c) Finger length: the part's extent along t over Theta*, the COF's position error, the
    // drifts.
    let push_drift = pushes
        .iter()
        .map(|p| p.drift.unwrap_or(f64::INFINITY))
        .fold(0.0, f64::max);
    let turn = (lo_all - final_u)
        .abs()
        .max((hi_all - final_u).abs())
        .to_radians();
    let rot = push_drift + s.a * turn;
    let lo = -s.max_over(lo_all, hi_all, MINUS_T) - rho_t - m + kin[0] - rot;
    let hi = s.max_over(lo_all, hi_all, PLUS_T) + rho_t + m + kin[1] + rot;
    let needed = (bounded && travel.is_some()).then_some(hi - lo);
    let t_c = if needed.is_some() {
        0.5 * (lo + hi)
    } else {
        0.0
    };
    if let Some(n) = needed {
        if n > g.finger_length {
            rejections.push(Rejection::FingerLength {
                needed: n,
                length: g.finger_length,
            });
        }
    }

    // The waypoints, in the gripper frame (t, n of the centre; opening).
    let k = g.closing.share1();
    let mut way: Vec<(&'static str, [f64; 2], f64)> = Vec::new();
    let y_mid = 0.5 * (y1 + y2);
    if let (Some(tr), true) = (travel, needed.is_some()) {
        way.push(("start", [t_c, y_mid], w0));
        if kind == DiagramKind::PushGrasp {
            let (sd, cd) = delta.to_radians().sin_cos();
            let p = [t_c + tr * cd, y_mid + tr * sd];
            way.push(("pushed", p, w0));
            // Finger #1 stays; finger #2 closes to the grasp's width.
            let f1 = p[1] - 0.5 * w0;
            way.push(("grip", [p[0], f1 + 0.5 * w_final], w_final));
        } else {
            way.push(("grip", [t_c + closing_n * cot(delta), y_mid], w_final));
        }
    }
    let waypoints: Vec<Waypoint> = way
        .iter()
        .map(|&(name, q, w)| {
            let c = to_table(q);
            let off = (k - 0.5) * w;
            Waypoint {
                name,
                centre: c,
                heading_deg: heading,
                opening: w,
                wrist: [c[0] + off * nv[0], c[1] + off * nv[1]],
            }
        })
        .collect();

    // The swept areas: the gripper's outer box at consecutive waypoints, grown by the errors'
    // reach there, and their convex hull.
    let th = g.finger_thickness;
    let half_l = 0.5 * g.finger_length;
    let mut path = 0.0;
    let mut boxes: Vec<Vec<[f64; 2]>> = Vec::new();
    for (i, &(_, q, w)) in way.iter().enumerate() {
        if i > 0 {
            let p = way[i - 1].1;
            path += (q[0] - p[0]).hypot(q[1] - p[1]);
        }
        let corners = [
            [q[0] - half_l, q[1] - 0.5 * w - th],
            [q[0] + half_l, q[1] - 0.5 * w - th],
            [q[0] + half_l, q[1] + 0.5 * w + th],
            [q[0] - half_l, q[1] + 0.5 * w + th],
        ];
        let reach = corners.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max);
        let e = m
            + reach * 2.0 * (0.5 * u.phi.to_radians()).sin()
            + path * 2.0 * (0.5 * u.delta.to_radians()).sin();
        boxes.push(vec![
            to_table([corners[0][0] - e, corners[0][1] - e]),
            to_table([corners[1][0] + e, corners[1][1] - e]),
            to_table([corners[2][0] + e, corners[2][1] + e]),
            to_table([corners[3][0] - e, corners[3][1] + e]),
        ]);
    }
    let swept: Vec<Vec<[f64; 2]>> = if boxes.len() == 1 {
        boxes.clone()
    } else {
        boxes
            .windows(2)
            .map(|w| hull(w[0].iter().chain(&w[1]).copied()))
            .collect()
    };
    for (i, area) in swept.iter().enumerate() {
        let poly = polygon(area);
        for o in &setup.obstacles {
            let seen = rejections
                .iter()
                .any(|r| matches!(r, Rejection::Obstacle { name, .. } if *name == o.name));
            if !seen && poly.intersects(&polygon(&o.vertices)) {
                rejections.push(Rejection::Obstacle {
                    name: o.name.clone(),
                    segment: i,
                });
            }
        }
    }

    let part_set = part_set.to_vec();

    // Where the COF is along the fingers at the end, relative to their middle: its start
    // error, the kinematic drift and the push's rotation terms (the squeeze turns the part
    // about the COF), less where the middle was put.
    let cof_drift = pushes
        .iter()
        .map(|p| p.drift.unwrap_or(0.0))
        .fold(0.0, f64::max);
    let final_state = FinalState {
        label: c.label,
        final_phi: c.final_phi,
        part_heading_deg: norm360(heading + c.final_phi),
        opening: w_final,
        across: s.at(final_u, MINUS_N),
        along: [
            -rho_t - m + kin[0] - cof_drift - t_c,
            rho_t + m + kin[1] + cof_drift - t_c,
        ],
    };
    GripperMotion {
        grasp_type: kind.name(),
        heading_deg: heading,
        direction_deg: norm360(heading + delta),
        waypoints,
        start_opening: w0,
        centre_offset: y_mid,
        finger_offset: t_c,
        finger_length_needed: needed,
        pushes,
        push_length,
        travel,
        final_state,
        swept,
        part_set,
        rejections,
    }
}

/// The convex hull of points, counter-clockwise, without the closing point (the part's own
/// monotone chain with the exact orientation predicate: `geo`'s hull repeated a vertex when
/// the swept boxes of a push straight across had collinear sides, giving a self-touching
/// ring).
fn hull(points: impl Iterator<Item = [f64; 2]>) -> Vec<[f64; 2]> {
    let pts: Vec<[f64; 2]> = points.collect();
    let idx: Vec<usize> = (0..pts.len()).collect();
    crate::part::convex_hull(&pts, &idx)
        .into_iter()
        .map(|i| pts[i])
        .collect()
}

/// Every place the part may be at the start, in the table frame (the same for every
/// candidate: the part turned about its COF by up to `spread` either way from its nominal
/// pose, its COF anywhere in the position set): the hull of the part at 1-degree steps, plus
/// the position set grown by what a step can miss (a square of that half-size), as a
/// Minkowski sum of convex polygons (linear in their sizes).
fn start_set(part: &crate::part::Part, s: &Support, setup: &Setup, spread: f64) -> Vec<[f64; 2]> {
    let pl = &setup.placement;
    let cof = pl.to_table(part.cof());
    let pc = part.cof();
    let steps = (2.0 * spread).ceil().max(1.0) as usize;
    let miss = s.a * (spread / steps as f64).to_radians();
    let turned = hull((0..=steps).flat_map(|i| {
        let (sn, cs) = (pl.theta - spread + 2.0 * spread * i as f64 / steps as f64)
            .to_radians()
            .sin_cos();
        part.vertices().iter().map(move |v| {
            let r = [v[0] - pc[0], v[1] - pc[1]];
            [
                cof[0] + cs * r[0] - sn * r[1],
                cof[1] + sn * r[0] + cs * r[1],
            ]
        })
    }));
    let grown = hull(pl.xy.outline([0.0, 0.0]).into_iter().flat_map(|d| {
        [[-miss, -miss], [miss, -miss], [miss, miss], [-miss, miss]]
            .map(|e| [d[0] + e[0], d[1] + e[1]])
    }));
    minkowski(&turned, &grown)
}

/// The Minkowski sum of two convex counter-clockwise polygons (no repeated vertices): their
/// edges merged by direction from both lowest vertices, O(n + m).
fn minkowski(a: &[[f64; 2]], b: &[[f64; 2]]) -> Vec<[f64; 2]> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let lowest = |p: &[[f64; 2]]| {
        (0..p.len())
            .min_by(|&i, &j| {
                p[i][1]
                    .total_cmp(&p[j][1])
                    .then(p[i][0].total_cmp(&p[j][0]))
            })
            .unwrap_or(0)
    };
    let (ia, ib) = (lowest(a), lowest(b));
    let (n, m) = (a.len(), b.len());
    let at = |p: &[[f64; 2]], s: usize, k: usize| p[(s + k) % p.len()];
    let edge = |p: &[[f64; 2]], s: usize, k: usize| {
        let (u, v) = (at(p, s, k), at(p, s, k + 1));
        [v[0] - u[0], v[1] - u[1]]
    };
    let (mut i, mut j) = (0, 0);
    let mut out = Vec::with_capacity(n + m);
    while i < n || j < m {
        let (pa, pb) = (at(a, ia, i), at(b, ib, j));
        out.push([pa[0] + pb[0], pa[1] + pb[1]]);
        let cross = if i < n && j < m {
            let (ea, eb) = (edge(a, ia, i), edge(b, ib, j));
            ea[0] * eb[1] - ea[1] * eb[0]
        } else {
            0.0
        };
        if j == m || (i < n && cross > 0.0) {
            i += 1;
        } else if i == n || cross < 0.0 {
            j += 1;
        } else {
            i += 1;
            j += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests;
