//! Running a squeeze: two parallel fingers closing on the part, after the analysis's motions
//! (Section IV-V): `squeeze` (both at once), `offset` (finger 1 first, for a delay), `offset2`
//! (finger 2 first) and `push-grasp` (finger 1 pushes until the part settles); then reading
//! off what each finger touches.
//!
//! (Over 600 lines: the two-finger harness, its clamp-and-hold ending and the outcome reading
//! form one state machine over the simulation steps.)
//!
//! **Frames.** As for a push ([`crate::push`]): finger 1 is plane #1, its face direction
//! `d = +x`, the part above it (normal `+y`), moving in the direction `(cos delta, sin delta)`.
//! Finger 2 is plane #2: face direction `-x`, the part below it (normal `-y`), moving in
//! `(cos delta, -sin delta)`, which is `delta2 = 180 - delta` in its own frame (the same motion
//! along the planes, the opposite across them), as in the analysis and the oracle.
//!
//! **The motions.**
//!
//! * `squeeze`: both fingers start [`Settings::gap_size`] from the part and move at once, so
//!   they touch together (the seek/avoidance diagram's motion).
//! * `offset` / `offset2`: the first finger (1, resp. 2) pushes alone; once it has travelled
//!   `delay` millimetres along its normal after first contact, the other finger enters
//!   [`Settings::second_gap`] from the part and closes. The oracle's delay is an amount of
//!   turning (`Delay::Rotation`) or "until settled"; here it is push length, which covers the
//!   same range (no delay to a settled push) and is what a gripper controls. The diagrams
//!   promise the same grasp for every delay.
//! * `push-grasp`: finger 1 pushes until the part has settled (an edge flat and still over
//!   [`Settings::settle_window`], as a push decides it), then finger 2 enters and closes. A
//!   push that never settles within [`Settings::max_travel`] ends the move: rolling.
//!
//! Once both fingers touch, the gripper stops moving across and only closes: each finger moves
//! along its normal at [`Settings::finger_speed`]. That is the analysis's squeeze (the squeeze
//! flow does not depend on delta); keeping the tangential motion would drag the held part over
//! the table and add a friction couple the planar model does not have.
//!
//! **The end.** Kinematic fingers cannot be stopped by the part: pressing on a part that can no
//! longer turn, they sink into it. So the part is **clamped** once both fingers touch and
//! together they have sunk [`Settings::clamp_depth`] into it (the distance between the faces is
//! that much less than the part's width at its current orientation). While the part still turns
//! freely the solver keeps both contacts at the surface (penetration of a few hundredths of a
//! millimetre), so the depth separates "turning" from "held" sharply. The depth stands for the
//! squeezing force, which the analysis takes to dominate the table's friction: the clamp is
//! deep (3 mm on the 10 cm part) so that a part just outside a (V-V) avoidance region, which
//! slips only slowly there, does slip out. The fingers then open to a light hold
//! ([`Settings::relax_depth`]), so the deep penetration does not hold a grasp askew, stop, and
//! the part is left [`Settings::hold_s`] to come to rest before the outcome is read:
//!
//! * [`End::Stable`]: clamped with an edge flat on at least one finger (a grasp, Figure 37);
//! * [`End::Wedged`]: clamped on two vertices (a (V-V) wedge, Figure 41);
//! * [`End::Rolling`]: never clamped and still turning (a push-grasp whose push rolls);
//! * [`End::Unsettled`]: anything else (the fingers closed [`Settings::squeeze_limit`]
//!   without clamping the part).
//!
//! What touches a finger is read from the part's orientation: the vertices within
//! [`Settings::touch_tol`] of the one nearest the face (an edge when two neighbours).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! use suregrasp_sim::{simulate, End, Friction, Motion, Move, Settings, Touch};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! // Squeezed 8 degrees off e1, the paper's triangle turns down onto e1 against V3 (Figure 2).
//! let mv = Move { motion: Motion::Squeeze, phi: 8.0, delta: 90.0, delay: None };
//! let r = simulate(&tri, &mv, Friction { finger_mu: 0.25, table_mu: 0.3 }, &Settings::default()).unwrap();
//! assert_eq!(r.end, End::Stable);
//! assert_eq!(r.fingers, vec![Touch::Edge { edge: 0 }, Touch::Vertex { vertex: 2 }]);
//! ```

use crate::push::{sim_part, Settling};
use crate::world::{Body, FingerSpec, PartState, Pose2, Scene, SimPart};
use crate::{
    End, Friction, Motion, Move, MoveResult, Settings, SimError, Snapshot, SqueezeTrajectory,
    Touch, Trajectory,
};
use suregrasp_core::numeric::{cw_angle, norm180, norm360};
use suregrasp_core::part::Part;

/// Simulate a two-finger move (`motion` is not [`Motion::Push`]) at `(phi, delta)`; `delay`
/// (millimetres of the first finger's normal travel after contact) only for `offset` and
/// `offset2`, 0 when absent.
pub fn simulate_squeeze(
    part: &Part,
    motion: Motion,
    phi: f64,
    delta: f64,
    delay: Option<f64>,
    friction: Friction,
    settings: &Settings,
) -> Result<MoveResult, SimError> {
    let (sp, scale) = sim_part(part, settings);
    let mv = Move {
        motion,
        phi,
        delta,
        delay,
    };
    squeeze_body(part, &sp, scale, Body::Prism, &mv, friction, settings).map(|(r, _)| r)
}

/// [`simulate_squeeze`] on a given body: `sp` is `part` in the body frame, metres (`scale`
/// metres per part unit), `body` its rigid body. Also returns the part's state at the end.
pub(crate) fn squeeze_body(
    part: &Part,
    sp: &SimPart,
    scale: f64,
    body: Body<'_>,
    mv: &Move,
    friction: Friction,
    settings: &Settings,
) -> Result<(MoveResult, PartState), SimError> {
    let Move {
        motion,
        phi,
        delta,
        delay,
    } = *mv;
    if !(phi.is_finite() && delta.is_finite() && delta > 0.0 && delta < 180.0) {
        return Err(SimError::BadMove(format!(
            "a squeeze needs a finite phi and 0 < delta < 180, got phi {phi}, delta {delta}"
        )));
    }
    friction.check()?;
    let size = settings.size_m;
    let max_delay_mm = settings.max_travel * size * 1000.0;
    let (first, delay_m) = match motion {
        Motion::Push => {
            return Err(SimError::BadMove(
                "a push has one finger: use push::simulate_push".into(),
            ))
        }
        Motion::Squeeze | Motion::PushGrasp if delay.is_some() => {
            return Err(SimError::BadMove(format!(
                "--delay applies only to offset and offset2 ({} {})",
                motion.name(),
                if motion == Motion::Squeeze {
                    "closes both fingers at once"
                } else {
                    "pushes until the part settles"
                }
            )))
        }
        Motion::Squeeze => (None, 0.0),
        Motion::PushGrasp => (Some(0), f64::INFINITY),
        Motion::Offset | Motion::Offset2 => {
            let d = delay.unwrap_or(0.0);
            if !(d.is_finite() && (0.0..=max_delay_mm).contains(&d)) {
                return Err(SimError::BadMove(format!(
                    "--delay: the first finger's push after contact, 0 to {max_delay_mm} mm, got {d}"
                )));
            }
            (Some(usize::from(motion == Motion::Offset2)), d / 1000.0)
        }
    };
    let e1 = [
        sp.vertices[1][0] - sp.vertices[0][0],
        sp.vertices[1][1] - sp.vertices[0][1],
    ];
    let yaw = (phi - e1[1].atan2(e1[0]).to_degrees()).to_radians();
    let at0 = Pose2 {
        x: 0.0,
        y: 0.0,
        yaw,
    };
    let ys: Vec<[f64; 2]> = sp.vertices.iter().map(|&p| at0.apply(p)).collect();
    let lowest = ys
        .iter()
        .copied()
        .fold([0.0, f64::INFINITY], |b, p| if p[1] < b[1] { p } else { b });
    let gap = settings.gap_size * size;
    let pose = Pose2 {
        x: -lowest[0],
        y: gap - lowest[1],
        yaw,
    };
    let top = ys.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max) + pose.y;
    let (s, c) = delta.to_radians().sin_cos();
    let v = settings.finger_speed;
    // Long enough for the whole push along the finger (as a push's), plus the squeeze.
    let push_len = (settings.max_travel * size + gap) / s;
    let half_length = 2.0 * size + (push_len * c).abs();
    let specs = [
        FingerSpec {
            dir: [1.0, 0.0],
            face_point: [0.0, 0.0],
            half_length,
            velocity: [v * c, v * s],
        },
        FingerSpec {
            dir: [-1.0, 0.0],
            face_point: [0.0, top + gap],
            half_length,
            velocity: [v * c, -v * s],
        },
    ];
    let present: Vec<usize> = match first {
        None => vec![0, 1],
        Some(f) => vec![f],
    };
    let initial: Vec<FingerSpec> = present.iter().map(|&i| specs[i]).collect();
    let mut scene = Scene::with_body(
        sp,
        body,
        pose,
        &initial,
        friction.finger_mu,
        friction.table_mu,
        settings,
    );
    let mut run = Run {
        part,
        sp,
        settings,
        scale,
        index: [None, None],
        steps: 0,
        yaw: pose.yaw,
        last_raw_yaw: f64::NAN,
        contact: [None, None],
        start_face: [None, None],
        first,
        second_at: None,
        both_at: None,
        settling: Settling::default(),
        history: Vec::new(),
        max_tilt: 0.0,
        max_lift: 0.0,
        max_penetration: 0.0,
        max_gap_first: f64::NEG_INFINITY,
        clamped: None,
        snapshots: Vec::new(),
        start_pose: pose,
    };
    for (k, &i) in present.iter().enumerate() {
        run.index[i] = Some(k);
    }
    let settle_steps = (settings.settle_s / settings.dt).ceil() as usize;
    for _ in 0..settle_steps {
        scene.step();
        run.steps += 1;
    }
    run.observe(&scene);
    run.start_pose = scene.part_state().pose;
    run.snapshot(&scene);
    for &i in &present {
        run.start_face[i] = Some(run.face(&scene, i));
    }
    scene.start_fingers();
    // Generous: the push (normal travel up to max_travel at speed v sin delta), then the squeeze.
    let max_steps = settle_steps
        + ((push_len + gap) / v / settings.dt).ceil() as usize * 2
        + ((settings.squeeze_limit + 2.0 * settings.gap_size) * size
            / settings.squeeze_speed
            / settings.dt)
            .ceil() as usize
            * 2;
    let w = settings.squeeze_speed;
    let squeeze_v = [[0.0, w], [0.0, -w]];
    let touch = settings.touch_tol * size;
    let still = settings.still_deg.to_radians();
    let hold_steps = (settings.hold_s / settings.dt).ceil() as usize;
    let mut squeezing = false;
    // (step, unwrapped yaw) when the fingers were stopped on a part that seemed clamped.
    let mut holding: Option<(usize, f64)> = None;
    // Opening from the deep clamp to the light hold (done once).
    let mut relaxing = false;
    let mut relaxed = false;
    let mut clamp_seen = 0.0_f64;
    let mut outcome_push_only = false;
    while run.steps < max_steps {
        scene.step();
        run.steps += 1;
        let obs = run.observe(&scene);
        // The second finger enters once the first has pushed long enough.
        if let Some(f) = first {
            if run.second_at.is_none() {
                let Some(c0) = run.contact[f] else { continue };
                let pushed = obs.travel[f].unwrap_or(0.0) - c0;
                let enter = match motion {
                    Motion::PushGrasp => run.settling.settled.is_some(),
                    _ => pushed >= delay_m,
                };
                if !enter {
                    let turned = (run.yaw - run.yaw_at_contact()).abs();
                    if pushed >= settings.max_travel * size || turned >= std::f64::consts::TAU {
                        // The push never settled: push-grasp has no squeeze to make.
                        outcome_push_only = true;
                        break;
                    }
                    continue;
                }
                let o = 1 - f;
                let st = scene.part_state();
                let n = specs[o].normal();
                // The part's extreme point towards the other finger, and its middle along x.
                let world: Vec<[f64; 2]> = sp.vertices.iter().map(|&p| st.pose.apply(p)).collect();
                let reach = world
                    .iter()
                    .map(|p| p[1] * n[1])
                    .fold(f64::INFINITY, f64::min);
                let mid_x = world.iter().map(|p| p[0]).sum::<f64>() / world.len() as f64;
                let face_y = (reach - settings.second_gap * size) * n[1];
                let spec = FingerSpec {
                    face_point: [mid_x, face_y],
                    half_length: 2.0 * size,
                    velocity: squeeze_v[o],
                    ..specs[o]
                };
                let k = scene.add_finger(spec);
                scene.set_finger_velocity(k, squeeze_v[o]);
                run.index[o] = Some(k);
                run.start_face[o] = Some(run.face(&scene, o));
                run.second_at = Some(pushed);
                run.snapshot(&scene);
                continue;
            }
        }
        if !squeezing && run.contact[0].is_some() && run.contact[1].is_some() {
            // Both touch: the gripper only closes from now on.
            squeezing = true;
            run.both_at = Some((run.steps, run.yaw, obs.face_gap));
            run.set_velocities(&mut scene, squeeze_v);
            run.snapshot(&scene);
        }
        if squeezing {
            let depth = -(obs.min_gap[0] + obs.min_gap[1]);
            if let Some((step0, yaw0)) = holding {
                // Held with the fingers stopped: clamped if it stays touching both and still;
                // a part that turns on (it lagged behind the fingers) is closed on again.
                let touching = obs.min_gap[0] <= touch && obs.min_gap[1] <= touch;
                let turned = (run.yaw - yaw0).abs();
                if !touching || turned > still {
                    holding = None;
                    run.set_velocities(&mut scene, squeeze_v);
                } else if run.steps - step0 >= hold_steps {
                    run.clamped = Some(depth.max(clamp_seen));
                    break;
                }
            } else if relaxing {
                // Backed off to a light hold: a grasp held short of flat by the deep clamp
                // (the fingers' penetration leaves it room to sit askew) can turn flat now; a
                // wedge stays a wedge.
                if depth <= settings.relax_depth * size {
                    relaxing = false;
                    holding = Some((run.steps, run.yaw));
                    run.set_velocities(&mut scene, [[0.0, 0.0]; 2]);
                }
            } else if depth >= settings.clamp_depth * size {
                clamp_seen = depth;
                if relaxed {
                    // It turned on after the light hold once: hold it at the clamp this time
                    // (bounds the close-open cycles).
                    holding = Some((run.steps, run.yaw));
                    run.set_velocities(&mut scene, [[0.0, 0.0]; 2]);
                } else {
                    relaxing = true;
                    relaxed = true;
                    run.set_velocities(&mut scene, [[0.0, -w], [0.0, w]]);
                }
            }
            let closed = run.both_at.map(|b| b.2).unwrap_or(0.0) - obs.face_gap;
            if closed >= settings.squeeze_limit * size {
                break;
            }
        }
        let last_t = run.snapshots.last().map_or(0.0, |x| x.time_s);
        if run.steps % 24 == 0
            || run.steps as f64 * settings.dt - last_t >= settings.snapshot_every_s
        {
            run.snapshot(&scene);
        }
    }
    let end = scene.part_state();
    Ok((run.finish(&scene, outcome_push_only), end))
}

/// What one step showed.
struct Obs {
    /// Per plane: normal travel of the finger since the fingers started (absent if not there).
    travel: [Option<f64>; 2],
    /// Per plane: distance of the part's nearest vertex from the face (negative: sunk in;
    /// +infinity for an absent finger).
    min_gap: [f64; 2],
    /// Distance between the two faces (+infinity unless both are there).
    face_gap: f64,
}

/// Bookkeeping of one squeeze.
struct Run<'a> {
    part: &'a Part,
    sp: &'a SimPart,
    settings: &'a Settings,
    scale: f64,
    /// Per plane, the finger's index in the scene once it is there.
    index: [Option<usize>; 2],
    steps: usize,
    /// Unwrapped yaw, radians.
    yaw: f64,
    last_raw_yaw: f64,
    /// Per plane: (normal travel at first contact, unwrapped yaw then).
    contact: [Option<f64>; 2],
    start_face: [Option<[f64; 2]>; 2],
    first: Option<usize>,
    /// The first finger's normal travel after contact when the second entered.
    second_at: Option<f64>,
    /// (step, unwrapped yaw, face gap) when both fingers first touched.
    both_at: Option<(usize, f64, f64)>,
    /// Flat on this edge of the first finger since this normal travel, with the yaw range.
    settling: Settling,
    /// (step, unwrapped yaw), one entry per step after the fingers started.
    history: Vec<(usize, f64)>,
    max_tilt: f64,
    max_lift: f64,
    max_penetration: f64,
    /// Largest gap of the first finger after its contact, before the second finger entered.
    max_gap_first: f64,
    /// Depth reached when the part was clamped.
    clamped: Option<f64>,
    snapshots: Vec<Snapshot>,
    start_pose: Pose2,
}

impl Run<'_> {
    fn set_velocities(&self, scene: &mut Scene, v: [[f64; 2]; 2]) {
        for (i, vi) in v.iter().enumerate() {
            if let Some(k) = self.index[i] {
                scene.set_finger_velocity(k, *vi);
            }
        }
    }

    fn face(&self, scene: &Scene, plane: usize) -> [f64; 2] {
        scene.finger_face_point(self.index[plane].expect("finger present"))
    }

    /// Distances (metres) of every vertex from plane `plane`'s face, along its normal.
    fn gaps(&self, pose: &Pose2, plane: usize, face: [f64; 2]) -> Vec<f64> {
        let sign = if plane == 0 { 1.0 } else { -1.0 };
        self.sp
            .vertices
            .iter()
            .map(|&p| sign * (pose.apply(p)[1] - face[1]))
            .collect()
    }

    fn yaw_at_contact(&self) -> f64 {
        self.history.first().map(|h| h.1).unwrap_or(self.yaw)
    }

    fn observe(&mut self, scene: &Scene) -> Obs {
        let st = scene.part_state();
        if !self.last_raw_yaw.is_nan() {
            self.yaw += norm180((st.pose.yaw - self.last_raw_yaw).to_degrees()).to_radians();
        } else {
            self.yaw = st.pose.yaw;
        }
        self.last_raw_yaw = st.pose.yaw;
        self.max_tilt = self.max_tilt.max(st.tilt);
        self.max_lift = self.max_lift.max(st.z.abs());
        let size = self.settings.size_m;
        let touch = self.settings.touch_tol * size;
        let mut obs = Obs {
            travel: [None, None],
            min_gap: [f64::INFINITY; 2],
            face_gap: f64::INFINITY,
        };
        let mut faces = [None, None];
        for (plane, slot) in faces.iter_mut().enumerate() {
            if self.index[plane].is_none() {
                continue;
            }
            let face = self.face(scene, plane);
            *slot = Some(face);
            let sign = if plane == 0 { 1.0 } else { -1.0 };
            let travel = self.start_face[plane].map(|s0| sign * (face[1] - s0[1]));
            obs.travel[plane] = travel;
            let gaps = self.gaps(&st.pose, plane, face);
            let m = gaps.iter().copied().fold(f64::INFINITY, f64::min);
            obs.min_gap[plane] = m;
            if self.contact[plane].is_none() && m <= touch {
                if let Some(t) = travel {
                    self.contact[plane] = Some(t);
                }
            }
            if self.contact[plane].is_some() {
                self.max_penetration = self.max_penetration.max(-m);
            }
            // The first finger's push: settling as a push decides it.
            if Some(plane) == self.first && self.second_at.is_none() {
                if let (Some(c0), Some(t)) = (self.contact[plane], travel) {
                    self.max_gap_first = self.max_gap_first.max(m);
                    self.settling
                        .observe(&gaps, t - c0, self.yaw, self.settings);
                }
            }
        }
        if let (Some(a), Some(b)) = (faces[0], faces[1]) {
            obs.face_gap = b[1] - a[1];
        }
        if self.contact.iter().any(|c| c.is_some()) {
            self.history.push((self.steps, self.yaw));
        }
        obs
    }

    fn snapshot(&mut self, scene: &Scene) {
        let pose = scene.part_state().pose;
        let faces = [0, 1].map(|p| self.index[p].map(|k| scene.finger_face_point(k)));
        let normal_travel = self
            .first
            .or(Some(0))
            .and_then(|f| {
                let c0 = self.contact[f]?;
                let s0 = self.start_face[f]?;
                let sign = if f == 0 { 1.0 } else { -1.0 };
                Some(sign * (faces[f]?[1] - s0[1]) - c0)
            })
            .unwrap_or(0.0);
        self.snapshots.push(Snapshot {
            time_s: self.steps as f64 * self.settings.dt,
            normal_travel,
            part: pose,
            finger_faces: faces.to_vec(),
        });
    }

    /// What touches plane `plane` at `pose`: the vertex nearest the face if it touches, or the
    /// edge through it when that edge lies within [`Settings::flat_tol_deg`] of the face (an
    /// angle, not a distance: the fingers sink in unevenly under the clamping force).
    fn touch_of(&self, pose: &Pose2, plane: usize, face: [f64; 2]) -> Touch {
        let gaps = self.gaps(pose, plane, face);
        let touch = self.settings.touch_tol * self.settings.size_m;
        let n = gaps.len();
        let k = (0..n).fold(0, |b, k| if gaps[k] < gaps[b] { k } else { b });
        if gaps[k] > touch {
            return Touch::None;
        }
        // The angle of edge (a, b) to the face: its rise over its length.
        let tilt = |a: usize, b: usize| {
            let (p, q) = (self.sp.vertices[a], self.sp.vertices[b]);
            let len = (q[0] - p[0]).hypot(q[1] - p[1]);
            ((gaps[b] - gaps[a]).abs() / len).asin().to_degrees()
        };
        let tol = self.settings.flat_tol_deg;
        let (prev, next) = ((k + n - 1) % n, (k + 1) % n);
        let (tp, tn) = (tilt(prev, k), tilt(k, next));
        match (tp <= tol, tn <= tol) {
            (false, false) => Touch::Vertex { vertex: k },
            (true, false) => Touch::Edge { edge: prev },
            (false, true) => Touch::Edge { edge: k },
            // Both within the tolerance: only possible for a tolerance near an exterior angle.
            (true, true) => Touch::Several {
                vertices: vec![prev, k, next],
            },
        }
    }

    fn finish(mut self, scene: &Scene, push_only: bool) -> MoveResult {
        self.snapshot(scene);
        let st = scene.part_state();
        let fingers: Vec<Touch> = (0..2)
            .map(|p| match self.index[p] {
                Some(k) => self.touch_of(&st.pose, p, scene.finger_face_point(k)),
                None => Touch::None,
            })
            .collect();
        let e1w = [
            st.pose.apply(self.sp.vertices[1])[0] - st.pose.apply(self.sp.vertices[0])[0],
            st.pose.apply(self.sp.vertices[1])[1] - st.pose.apply(self.sp.vertices[0])[1],
        ];
        let final_phi = cw_angle(e1w, [1.0, 0.0]);
        // Turning over the last settle window (as long in time as the window is in travel).
        let window_steps = (self.settings.settle_window * self.settings.size_m
            / self.settings.finger_speed
            / self.settings.dt)
            .ceil() as usize;
        let end_step = self.history.last().map(|h| h.0).unwrap_or(0);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(k, y) in self.history.iter().rev() {
            lo = lo.min(y);
            hi = hi.max(y);
            if end_step - k >= window_steps {
                break;
            }
        }
        let turn_last_window = if lo.is_finite() { hi - lo } else { 0.0 };
        let edge = |t: &Touch| matches!(t, Touch::Edge { .. });
        let vertex = |t: &Touch| matches!(t, Touch::Vertex { .. });
        let end = if self.clamped.is_some() && !push_only {
            if (edge(&fingers[0]) && (edge(&fingers[1]) || vertex(&fingers[1])))
                || (edge(&fingers[1]) && vertex(&fingers[0]))
            {
                End::Stable
            } else if vertex(&fingers[0]) && vertex(&fingers[1]) {
                End::Wedged
            } else {
                End::Unsettled
            }
        } else if turn_last_window > self.settings.still_deg.to_radians() {
            End::Rolling
        } else {
            End::Unsettled
        };
        let edge_error_deg = match (&fingers[0], &fingers[1]) {
            (Touch::Edge { edge }, _) => Some(norm180(final_phi - self.part.xi(*edge)).abs()),
            (_, Touch::Edge { edge }) => {
                Some(norm180(final_phi + 180.0 - self.part.xi(*edge)).abs())
            }
            _ => None,
        };
        let lead = self.first.unwrap_or(0);
        let contact = self.contact[lead];
        let sign = if lead == 0 { 1.0 } else { -1.0 };
        let lead_face = self.index[lead].map(|k| scene.finger_face_point(k));
        let travel = match (lead_face, self.start_face[lead]) {
            (Some(f), Some(s0)) => sign * (f[1] - s0[1]),
            _ => 0.0,
        };
        let slide = match (lead_face, self.start_face[lead]) {
            (Some(f), Some(s0)) => sign * ((st.pose.x - self.start_pose.x) - (f[0] - s0[0])),
            _ => 0.0,
        };
        let yaw0 = self.yaw_at_contact();
        let face_gap_end = match (self.index[0], self.index[1]) {
            (Some(a), Some(b)) => scene.finger_face_point(b)[1] - scene.finger_face_point(a)[1],
            _ => f64::NAN,
        };
        let squeeze = SqueezeTrajectory {
            first_finger: self.first.map(|f| f + 1),
            second_entered_after_m: self.second_at,
            both_touching_after_s: self.both_at.map(|b| b.0 as f64 * self.settings.dt),
            rotation_before_squeeze_deg: self.both_at.map(|b| (b.1 - yaw0).to_degrees()),
            squeeze_rotation_deg: self.both_at.map(|b| (self.yaw - b.1).to_degrees()),
            squeeze_closing_m: self.both_at.map(|b| b.2 - face_gap_end),
            clamp_depth_m: self.clamped,
        };
        MoveResult {
            end,
            final_phi: norm360(final_phi),
            fingers,
            edge_error_deg,
            trajectory: Trajectory {
                steps: self.steps,
                sim_time_s: self.steps as f64 * self.settings.dt,
                first_contact_travel_m: contact,
                normal_travel_m: contact.map(|c| travel - c).unwrap_or(0.0),
                settled_after_m: self.settling.settled.map(|(_, s0)| s0),
                rotation_deg: (self.yaw - yaw0).to_degrees(),
                turn_last_window_deg: turn_last_window.to_degrees(),
                slide_along_finger_m: slide,
                max_tilt_deg: self.max_tilt.to_degrees(),
                max_lift_m: self.max_lift,
                max_penetration_m: self.max_penetration,
                lost_contact: self.max_gap_first
                    > 4.0 * self.settings.touch_tol * self.settings.size_m,
                scale_m_per_unit: self.scale,
                squeeze: Some(squeeze),
            },
            snapshots: self.snapshots,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diameter_is_the_scale_reference() {
        // The scale of the simulation part is size / diameter, as for a push.
        let (p, _) = Part::new(
            "sq",
            &[[0.0, 0.0], [3.0, 0.0], [3.0, 4.0], [0.0, 4.0]],
            None,
            0.2,
        )
        .unwrap();
        let (sp, scale) = sim_part(&p, &Settings::default());
        assert!((crate::push::diameter(&sp.vertices) - 0.10).abs() < 1e-12);
        assert!((scale - 0.02).abs() < 1e-12);
    }
}
