//! Running a push: one finger moving at constant velocity into the part, until the part has
//! settled flat against it or the push length is used up; then reading off the outcome from
//! the final pose.
//!
//! **Frames.** The finger's face direction is `d = +x` of the table frame, so its normal
//! towards the part is `n = +y` and the push direction is `(cos delta, sin delta)`. The part is
//! turned so that the clockwise angle from its edge `e1` to `d` is `phi` (the paper's
//! convention), and placed `Settings::gap_size` above the finger's face. A clockwise turn of the
//! part lowers phi.
//!
//! **Push length.** The part's rotation per unit of *normal* finger travel is what a
//! quasi-static push fixes (the tangential part of the finger's motion only slides the part
//! along the face), so lengths are measured as normal travel after first contact, in part
//! diameters: the push ends after `Settings::max_travel` diameters, or earlier once an edge has
//! been flat against the finger, turning by less than `Settings::still_deg`, for
//! `Settings::settle_window` diameters. A part that is still turning by more than
//! `Settings::still_deg` over the last window when the push ends is **rolling**; so is a part
//! that has turned a full circle (no edge can be stable at that delta: the part would have
//! stopped there), at which point the push stops early.

use crate::world::{FingerSpec, Pose2, Scene, SimPart};
use crate::{End, Friction, MoveResult, Settings, SimError, Snapshot, Touch, Trajectory};
use suregrasp_core::numeric::{cw_angle, norm180, norm360};
use suregrasp_core::part::Part;

/// The part scaled to the simulation: vertices in the paper's order (metres, body frame, the
/// polygon's own coordinates times `scale`).
pub(crate) fn sim_part(part: &Part, settings: &Settings) -> (SimPart, f64) {
    let d = diameter(part.vertices());
    let scale = settings.size_m / d;
    let s = |p: [f64; 2]| [p[0] * scale, p[1] * scale];
    (
        SimPart {
            vertices: part.vertices().iter().map(|&p| s(p)).collect(),
            cof: s(part.cof()),
        },
        scale,
    )
}

/// The push's settling rule: an edge flat on the pushing finger (both its vertices within
/// [`Settings::touch_tol`] of the face) that turns less than [`Settings::still_deg`] over
/// [`Settings::settle_window`] of normal travel. Shared by pushes and by the first finger of
/// the two-finger motions ([`crate::squeeze`]).
#[derive(Default)]
pub(crate) struct Settling {
    /// The edge flat now: `(edge, travel when it became flat, min yaw, max yaw since)`.
    flat: Option<(usize, f64, f64, f64)>,
    /// The first settled edge and the travel at which it became flat for good.
    pub(crate) settled: Option<(usize, f64)>,
}

impl Settling {
    /// One step: `gaps` of the vertices from the face, normal travel `s` since contact, part
    /// yaw. `true` when the part settles at this step (the first time).
    pub(crate) fn observe(&mut self, gaps: &[f64], s: f64, yaw: f64, settings: &Settings) -> bool {
        let touch = settings.touch_tol * settings.size_m;
        let n = gaps.len();
        let flat_edge = (0..n).find(|&k| gaps[k] <= touch && gaps[(k + 1) % n] <= touch);
        let window = settings.settle_window * settings.size_m;
        let still = settings.still_deg.to_radians();
        match (flat_edge, self.flat) {
            (Some(k), Some((e, s0, lo, hi))) if k == e => {
                let (lo, hi) = (lo.min(yaw), hi.max(yaw));
                if hi - lo > still {
                    // Flat but turning through: restart the window here.
                    self.flat = Some((k, s, yaw, yaw));
                } else {
                    self.flat = Some((k, s0, lo, hi));
                    if s - s0 >= window && self.settled.is_none() {
                        self.settled = Some((k, s0));
                        return true;
                    }
                }
            }
            (Some(k), _) => self.flat = Some((k, s, yaw, yaw)),
            (None, _) => self.flat = None,
        }
        false
    }
}

/// Largest distance between two vertices.
pub fn diameter(pts: &[[f64; 2]]) -> f64 {
    let mut best: f64 = 0.0;
    for (i, a) in pts.iter().enumerate() {
        for b in &pts[i + 1..] {
            best = best.max((a[0] - b[0]).hypot(a[1] - b[1]));
        }
    }
    best
}

/// Simulate pushing `part` with one finger at `(phi, delta)` (degrees, paper conventions).
pub fn simulate_push(
    part: &Part,
    phi: f64,
    delta: f64,
    friction: Friction,
    settings: &Settings,
) -> Result<MoveResult, SimError> {
    if !(phi.is_finite() && delta.is_finite() && delta > 0.0 && delta < 180.0) {
        return Err(SimError::BadMove(format!(
            "a push needs a finite phi and 0 < delta < 180, got phi {phi}, delta {delta}"
        )));
    }
    friction.check()?;
    let (sp, _) = sim_part(part, settings);
    let e1 = sub(sp.vertices[1], sp.vertices[0]);
    // phi = cw angle from e1 (turned by yaw) to d = +x, i.e. heading(e1) + yaw.
    let yaw = (phi - e1[1].atan2(e1[0]).to_degrees()).to_radians();
    let size = settings.size_m;
    let at0 = Pose2 {
        x: 0.0,
        y: 0.0,
        yaw,
    };
    let lowest = sp
        .vertices
        .iter()
        .map(|&p| at0.apply(p))
        .fold([0.0, f64::INFINITY], |b, p| if p[1] < b[1] { p } else { b });
    let pose = Pose2 {
        x: -lowest[0],
        y: settings.gap_size * size - lowest[1],
        yaw,
    };
    let (s, c) = delta.to_radians().sin_cos();
    let normal_len = settings.max_travel * size + settings.gap_size * size;
    let finger_len = normal_len / s;
    let finger = FingerSpec {
        dir: [1.0, 0.0],
        face_point: [0.0, 0.0],
        half_length: 2.0 * size + (finger_len * c).abs(),
        velocity: [settings.finger_speed * c, settings.finger_speed * s],
    };
    let mut scene = Scene::new(
        &sp,
        pose,
        &[finger],
        friction.finger_mu,
        friction.table_mu,
        settings,
    );
    let mut run = Run::new(part, &sp, settings);
    let settle_steps = (settings.settle_s / settings.dt).ceil() as usize;
    for _ in 0..settle_steps {
        scene.step();
        run.steps += 1;
    }
    let start_face = scene.finger_face_point(0);
    run.observe(&scene, start_face, true);
    scene.start_fingers();
    let max_steps =
        settle_steps + (finger_len / settings.finger_speed / settings.dt).ceil() as usize * 2;
    while run.steps < max_steps {
        scene.step();
        run.steps += 1;
        if run.observe(&scene, start_face, false) {
            break;
        }
    }
    Ok(run.finish(&scene, start_face))
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// Bookkeeping of one push.
struct Run<'a> {
    part: &'a Part,
    sp: &'a SimPart,
    settings: &'a Settings,
    steps: usize,
    /// Unwrapped yaw, radians.
    yaw: f64,
    last_raw_yaw: f64,
    yaw_at_contact: Option<f64>,
    contact_travel: Option<f64>,
    travel: f64,
    /// (normal travel, unwrapped yaw) after first contact, one entry per step.
    history: Vec<(f64, f64)>,
    /// Flat on this edge since this normal travel, with the yaw range seen.
    settling: Settling,
    max_tilt: f64,
    max_lift: f64,
    min_gap_after_contact: f64,
    max_gap_after_contact: f64,
    snapshots: Vec<Snapshot>,
    start_pose: Option<Pose2>,
}

impl<'a> Run<'a> {
    fn new(part: &'a Part, sp: &'a SimPart, settings: &'a Settings) -> Run<'a> {
        Run {
            part,
            sp,
            settings,
            steps: 0,
            yaw: 0.0,
            last_raw_yaw: f64::NAN,
            yaw_at_contact: None,
            contact_travel: None,
            travel: 0.0,
            history: Vec::new(),
            settling: Settling::default(),
            max_tilt: 0.0,
            max_lift: 0.0,
            min_gap_after_contact: f64::INFINITY,
            max_gap_after_contact: f64::NEG_INFINITY,
            snapshots: Vec::new(),
            start_pose: None,
        }
    }

    /// Distances (metres) of every vertex above the finger face (y = face_y).
    fn gaps(&self, pose: &Pose2, face_y: f64) -> Vec<f64> {
        self.sp
            .vertices
            .iter()
            .map(|&p| pose.apply(p)[1] - face_y)
            .collect()
    }

    /// Record the current state; `true` once the part has settled or the push is over.
    fn observe(&mut self, scene: &Scene, start_face: [f64; 2], first: bool) -> bool {
        let st = scene.part_state();
        if self.last_raw_yaw.is_nan() {
            self.yaw = st.pose.yaw;
        } else {
            self.yaw += norm180((st.pose.yaw - self.last_raw_yaw).to_degrees()).to_radians();
        }
        self.last_raw_yaw = st.pose.yaw;
        self.max_tilt = self.max_tilt.max(st.tilt);
        self.max_lift = self.max_lift.max(st.z.abs());
        let face = scene.finger_face_point(0);
        self.travel = face[1] - start_face[1];
        let size = self.settings.size_m;
        let touch = self.settings.touch_tol * size;
        let gaps = self.gaps(&st.pose, face[1]);
        let min_gap = gaps.iter().copied().fold(f64::INFINITY, f64::min);
        if first {
            self.start_pose = Some(st.pose);
            self.snapshot(scene, st.pose);
            return false;
        }
        if self.contact_travel.is_none() {
            if min_gap <= touch {
                self.contact_travel = Some(self.travel);
                self.yaw_at_contact = Some(self.yaw);
                self.snapshot(scene, st.pose);
            } else {
                return false;
            }
        }
        let c0 = self.contact_travel.expect("set above");
        let s = self.travel - c0;
        self.min_gap_after_contact = self.min_gap_after_contact.min(min_gap);
        self.max_gap_after_contact = self.max_gap_after_contact.max(min_gap);
        self.history.push((s, self.yaw));
        let every = (self.settings.max_travel * size / 40.0).max(1e-9);
        let (last_snap, last_t) = self
            .snapshots
            .last()
            .map(|x| (x.normal_travel, x.time_s))
            .unwrap_or((0.0, 0.0));
        let now = self.steps as f64 * self.settings.dt;
        if s - last_snap >= every || now - last_t >= self.settings.snapshot_every_s {
            self.snapshot(scene, st.pose);
        }
        if self
            .settling
            .observe(gaps.as_slice(), s, self.yaw, self.settings)
        {
            return true;
        }
        // A full turn proves that no edge is stable at this delta (the flow in phi would stop
        // at a stable edge): the part rolls, no need to push further.
        let turned = (self.yaw - self.yaw_at_contact.unwrap_or(self.yaw)).abs();
        s >= self.settings.max_travel * size || turned >= std::f64::consts::TAU
    }

    fn snapshot(&mut self, scene: &Scene, pose: Pose2) {
        let s = match self.contact_travel {
            Some(c) => self.travel - c,
            None => 0.0,
        };
        self.snapshots.push(Snapshot {
            time_s: self.steps as f64 * self.settings.dt,
            normal_travel: s,
            part: pose,
            finger_faces: vec![Some(scene.finger_face_point(0))],
        });
    }

    fn finish(mut self, scene: &Scene, start_face: [f64; 2]) -> MoveResult {
        let st = scene.part_state();
        self.snapshot(scene, st.pose);
        let size = self.settings.size_m;
        let face = scene.finger_face_point(0);
        let gaps = self.gaps(&st.pose, face[1]);
        let touch = self.settings.touch_tol * size;
        let n = gaps.len();
        let touching: Vec<usize> = (0..n).filter(|&k| gaps[k] <= touch).collect();
        let feature = match touching.as_slice() {
            [] => Touch::None,
            [k] => Touch::Vertex { vertex: *k },
            [a, b] if (a + 1) % n == *b => Touch::Edge { edge: *a },
            [a, b] if (b + 1) % n == *a => Touch::Edge { edge: *b },
            _ => Touch::Several {
                vertices: touching.clone(),
            },
        };
        let e1w = sub(
            st.pose.apply(self.sp.vertices[1]),
            st.pose.apply(self.sp.vertices[0]),
        );
        let final_phi = cw_angle(e1w, [1.0, 0.0]);
        let window = self.settings.settle_window * size;
        let still = self.settings.still_deg.to_radians();
        let end_s = self.history.last().map(|h| h.0).unwrap_or(0.0);
        let turn_last_window = {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for &(s, y) in self.history.iter().rev() {
                lo = lo.min(y);
                hi = hi.max(y);
                if end_s - s >= window {
                    break;
                }
            }
            if lo.is_finite() {
                hi - lo
            } else {
                0.0
            }
        };
        let end = if self.settling.settled.is_some() {
            End::Stable
        } else if turn_last_window > still {
            End::Rolling
        } else {
            End::Unsettled
        };
        let edge_error_deg = match feature {
            Touch::Edge { edge } => Some(norm180(final_phi - self.part.xi(edge)).abs()),
            _ => None,
        };
        let start = self.start_pose.expect("observed before the push");
        let d_slide = {
            // Part displacement along d relative to the finger's, after first contact.
            let finger_dx = face[0] - start_face[0];
            (st.pose.x - start.x) - finger_dx
        };
        let contact = self.contact_travel;
        MoveResult {
            end,
            final_phi: norm360(final_phi),
            fingers: vec![feature],
            edge_error_deg,
            trajectory: Trajectory {
                steps: self.steps,
                sim_time_s: self.steps as f64 * self.settings.dt,
                first_contact_travel_m: contact,
                normal_travel_m: contact.map(|c| self.travel - c).unwrap_or(0.0),
                settled_after_m: self.settling.settled.map(|(_, s0)| s0),
                rotation_deg: (self.yaw - self.yaw_at_contact.unwrap_or(self.yaw)).to_degrees(),
                turn_last_window_deg: turn_last_window.to_degrees(),
                slide_along_finger_m: d_slide,
                max_tilt_deg: self.max_tilt.to_degrees(),
                max_lift_m: self.max_lift,
                max_penetration_m: (-self.min_gap_after_contact).max(0.0),
                lost_contact: self.max_gap_after_contact > 4.0 * touch,
                scale_m_per_unit: self.settings.size_m / diameter(self.part.vertices()),
                squeeze: None,
            },
            snapshots: self.snapshots,
        }
    }
}
