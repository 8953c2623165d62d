//! Running a planned gripper motion open-loop, at the part's real size (issue 11): the part a
//! prism of the setup's height and mass standing on a few small feet (point supports at given
//! places under it, so the support distribution is the test's to choose), two finite kinematic
//! fingers of the setup's length and thickness following the waypoints, and at the end the
//! grip; then what happened: the grasp reached or not, how far the first finger pushed until
//! the part settled (against the plan's bound), any touch of a finger's end or of an obstacle.
//!
//! Unlike [`crate::squeeze`] nothing here senses: the fingers follow the waypoints whatever the
//! part does, as a robot running the plan would, and only the grip at the end closes on
//! contact (a force-controlled grip, modelled as in [`crate::squeeze`]: closed until sunk a set
//! depth, opened to a light hold, held still, then read).
//!
//! **Feet.** The part's collider is a prism raised [`ExecSettings::foot_height`] above the table
//! on balls at the feet's places; the centre of mass is above the COF. With three feet whose
//! triangle holds the COF the support is statically determinate: each foot carries its
//! barycentric weight of the COF. The table's friction acts at the feet only.
//!
//! **Touches.** Every step, in the plane: a finger's end touches when the part's outline comes
//! within [`ExecSettings::touch_tol`] of either short side of the finger's rectangle; an
//! obstacle is touched when the part's outline or a finger's rectangle meets it.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! use suregrasp_sim::execute::{run, Draw, ExecSettings, Execution, Waypoint};
//! let (sq, _) = Part::new("square", &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]], None, 0.25).unwrap();
//! // Squeeze straight across from 12 units open to the square's width of 10 (units: cm).
//! let e = Execution {
//!     part: sq, unit_m: 0.01, height: 2.0, mass_kg: 0.1, finger_length: 20.0, finger_thickness: 1.0,
//!     waypoints: vec![
//!         Waypoint { centre: [5.0, 5.0], heading_deg: 0.0, opening: 12.0 },
//!         Waypoint { centre: [5.0, 5.0], heading_deg: 0.0, opening: 10.0 },
//!     ],
//!     final_phi: 0.0, push: None, obstacles: vec![],
//! };
//! let d = Draw::nominal(&e, vec![[2.0, 2.0], [8.0, 2.0], [5.0, 8.0]]);
//! let r = run(&e, &d, &ExecSettings::default()).unwrap();
//! assert!(r.success && !r.end_touch && r.obstacle.is_none());
//! ```

use crate::SimError;
use rapier3d_f64::prelude::*;
use serde::Serialize;
use suregrasp_core::numeric::{cw_angle, norm180};
use suregrasp_core::part::Part;
use suregrasp_core::setup::polygons_meet;

/// A waypoint of the motion (the plan's), in the part file's units, table frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Waypoint {
    /// The gripper's centre: the midpoint between the finger faces, at the fingers' middle.
    pub centre: [f64; 2],
    /// Finger #1's face heading, degrees.
    pub heading_deg: f64,
    /// The distance between the faces.
    pub opening: f64,
}

/// The first finger's push the plan bounds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PushToCheck {
    /// The pushing finger, 1 or 2.
    pub finger: u8,
    /// The edge-flat orientation it settles at (that finger's plane orientation, degrees).
    pub xi: f64,
    /// The plan's bound on its travel from contact until settled, units.
    pub bound: f64,
}

/// A planned motion, as the plan document states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Execution {
    /// The part (paper numbering), in its file's units.
    pub part: Part,
    /// Metres per unit.
    pub unit_m: f64,
    /// Prism height, units.
    pub height: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Finger length along the face, units.
    pub finger_length: f64,
    /// Finger thickness, units.
    pub finger_thickness: f64,
    /// The waypoints, start first, the grip last.
    pub waypoints: Vec<Waypoint>,
    /// The grasp's plane #1 orientation relative to `e1` (degrees).
    pub final_phi: f64,
    /// The push to measure against its bound, if the plan has one.
    pub push: Option<PushToCheck>,
    /// Obstacles, table frame, units.
    pub obstacles: Vec<Vec<[f64; 2]>>,
}

/// One execution's draws: where the part really is, how the gripper is off, the friction, the
/// feet.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Draw {
    /// Where the part file's origin really is (table frame, units).
    pub part_xy: [f64; 2],
    /// Its real orientation (degrees).
    pub part_theta: f64,
    /// How far the gripper is off where it was sent (units), the whole motion.
    pub gripper_offset: [f64; 2],
    /// How far it is turned (degrees, about the part's nominal COF).
    pub gripper_turn: f64,
    /// The motion direction's error of each finger's path (degrees).
    pub direction_error: [f64; 2],
    /// Finger-part friction.
    pub finger_mu: f64,
    /// Table-part friction.
    pub table_mu: f64,
    /// The feet, part frame, units (three, their triangle holding the COF).
    pub feet: Vec<[f64; 2]>,
}

impl Draw {
    /// No error: the part where the plan's first waypoint expects it (`part_xy`, `part_theta`
    /// then are to be set by the caller; here the part file's origin at the table's), mu 0.25.
    pub fn nominal(_e: &Execution, feet: Vec<[f64; 2]>) -> Draw {
        Draw {
            part_xy: [0.0, 0.0],
            part_theta: 0.0,
            gripper_offset: [0.0, 0.0],
            gripper_turn: 0.0,
            direction_error: [0.0, 0.0],
            finger_mu: 0.25,
            table_mu: 0.3,
            feet,
        }
    }
}

/// The harness's settings (values found to keep rapier 0.36 quasi-static, as [`crate::Settings`],
/// with a lighter yaw inertia and a slower finger: see [`ExecSettings::yaw_inertia_factor`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExecSettings {
    /// Time step, s.
    pub dt: f64,
    /// Solver iterations.
    pub solver_iterations: usize,
    /// The fastest finger's speed along the waypoints, m/s.
    pub speed: f64,
    /// Closing speed of each finger in the grip, m/s.
    pub grip_speed: f64,
    /// Yaw and tilt inertia factors (see the crate docs). Yaw x30 here, not the
    /// [`crate::Settings`]' x100: at the parts' real size and x100 the part lagged the
    /// quasi-static motion, its turn behind the finger, and slid instead (a rectangle's push
    /// read 1.35 times the bound where the exact quasi-static push on the same feet,
    /// `suregrasp_oracle::feet`, took 0.45); x30 with the finger at 1 cm/s agreed with x100 at
    /// 0.5 cm/s to 0.01 of the bound on every shipped part, at a third of the time. (The lag
    /// grows with inertia times speed squared.)
    pub yaw_inertia_factor: f64,
    /// ...
    pub tilt_inertia_factor: f64,
    /// The prism's bottom above the table (the feet's height), m.
    pub foot_height: f64,
    /// The fingers span this band of the prism's height (fractions, low: see the crate docs).
    pub finger_band: [f64; 2],
    /// The grip: closed until the faces have sunk this far into the part together (m), then
    /// opened to [`ExecSettings::relax_depth`] and held [`ExecSettings::hold_s`].
    pub clamp_depth: f64,
    /// ...
    pub relax_depth: f64,
    /// ...
    pub hold_s: f64,
    /// An edge within this angle of the expected grasp reads as reached (degrees).
    pub flat_tol_deg: f64,
    /// Touch tolerance, m.
    pub touch_tol: f64,
    /// Rest before the fingers move, s.
    pub settle_s: f64,
    /// The part's orientation within this of a push's edge-flat line has settled (degrees, the
    /// reference note's 0.5).
    pub settled_deg: f64,
}

impl Default for ExecSettings {
    fn default() -> ExecSettings {
        ExecSettings {
            dt: 1.0 / 240.0,
            solver_iterations: 8,
            speed: 0.01,
            grip_speed: 0.005,
            yaw_inertia_factor: 30.0,
            tilt_inertia_factor: 10.0,
            foot_height: 0.001,
            finger_band: [0.05, 0.25],
            clamp_depth: 0.003,
            relax_depth: 0.0003,
            hold_s: 0.1,
            flat_tol_deg: 1.0,
            touch_tol: 0.0002,
            settle_s: 0.25,
            settled_deg: 0.5,
        }
    }
}

/// What happened.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExecResult {
    /// The promised grasp was reached and held (both fingers touch, the orientation within
    /// [`ExecSettings::flat_tol_deg`] of the grasp's).
    pub success: bool,
    /// Plane #1's orientation relative to `e1` at the end, degrees.
    pub final_phi: f64,
    /// `|final_phi - expected|`, degrees.
    pub phi_error_deg: f64,
    /// Both fingers touch the part at the end.
    pub held: bool,
    /// The first finger's travel (units) from contact until the part settled, when it did
    /// during the push (`None`: no push bound to check, or it never touched).
    pub pushed: Option<f64>,
    /// `pushed` over the plan's bound.
    pub push_ratio: Option<f64>,
    /// The push had not settled when it ended (push-grasp: a violated bound).
    pub unsettled_push: bool,
    /// A finger's end touched the part.
    pub end_touch: bool,
    /// The first obstacle touched, by index.
    pub obstacle: Option<usize>,
    /// Where the COF ended along the fingers (units, along finger #1's face), relative to the
    /// last waypoint's centre as planned (the plan's residual `final.along` bounds it).
    pub cof_along: f64,
    /// Simulation steps.
    pub steps: usize,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dist_point_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ab, ap) = (sub(b, a), sub(p, a));
    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if l2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + t * ab[0], a[1] + t * ab[1]];
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// Distance between a convex polygon and a segment (0 when they meet).
fn dist_polygon_segment(poly: &[[f64; 2]], a: [f64; 2], b: [f64; 2]) -> f64 {
    let inside = |p: [f64; 2]| {
        (0..poly.len()).all(|i| {
            let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
            (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0]) >= 0.0
        })
    };
    if inside(a) || inside(b) {
        return 0.0;
    }
    let mut d = f64::INFINITY;
    for i in 0..poly.len() {
        let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
        d = d
            .min(dist_point_segment(u, a, b))
            .min(dist_point_segment(a, u, v))
            .min(dist_point_segment(b, u, v));
        // Crossing segments.
        let o = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
            (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
        };
        if o(u, v, a) * o(u, v, b) < 0.0 && o(a, b, u) * o(a, b, v) < 0.0 {
            return 0.0;
        }
    }
    d
}

/// Run execution `e` with draws `d`.
///
/// # Errors
///
/// [`SimError::BadMove`] for a motion without waypoints, feet that do not hold the COF, or
/// non-finite numbers.
pub fn run(e: &Execution, d: &Draw, s: &ExecSettings) -> Result<ExecResult, SimError> {
    if e.waypoints.len() < 2 {
        return Err(SimError::BadMove(
            "a motion needs at least two waypoints".into(),
        ));
    }
    if d.feet.len() != 3 {
        return Err(SimError::BadMove(
            "the harness stands a part on three feet".into(),
        ));
    }
    let u = e.unit_m;
    let part = &e.part;
    // The part's body frame is its file frame, in metres.
    let verts: Vec<[f64; 2]> = part
        .vertices()
        .iter()
        .map(|p| [p[0] * u, p[1] * u])
        .collect();
    let cof = [part.cof()[0] * u, part.cof()[1] * u];
    let h = e.height * u;
    let fh = s.foot_height;
    let mut world = PhysicsWorld {
        gravity: Vector::new(0.0, 0.0, -9.81),
        ..PhysicsWorld::default()
    };
    let ip = &mut world.integration_parameters;
    ip.dt = s.dt;
    ip.num_solver_iterations = s.solver_iterations;
    ip.length_unit = 0.01;
    ip.friction_model = FrictionModel::Coulomb;
    ip.contact_recycling = false;
    world.insert(
        RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.05)),
        ColliderBuilder::cuboid(50.0, 50.0, 0.05)
            .friction(d.table_mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0),
    );
    // Mass properties: the centre of mass above the COF, a plate's natural inertia inflated
    // (crate docs, "Modelling choices").
    let (mut area, mut jxx, mut jyy) = (0.0, 0.0, 0.0);
    for i in 0..verts.len() {
        let (p, q) = (sub(verts[i], cof), sub(verts[(i + 1) % verts.len()], cof));
        let c = p[0] * q[1] - q[0] * p[1];
        area += c / 2.0;
        jxx += c * (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) / 12.0;
        jyy += c * (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) / 12.0;
    }
    let m = e.mass_kg;
    let mp = MassProperties::new(
        Vector::new(cof[0], cof[1], fh + 0.5 * h),
        m,
        Vector::new(
            m * (jxx / area + h * h / 12.0) * s.tilt_inertia_factor,
            m * (jyy / area + h * h / 12.0) * s.tilt_inertia_factor,
            m * (jxx + jyy) / area * s.yaw_inertia_factor,
        ),
    );
    let prism: Vec<Vector> = verts
        .iter()
        .flat_map(|p| [Vector::new(p[0], p[1], fh), Vector::new(p[0], p[1], fh + h)])
        .collect();
    let body = RigidBodyBuilder::dynamic()
        .translation(Vector::new(d.part_xy[0] * u, d.part_xy[1] * u, 0.0))
        .rotation(Vector::new(0.0, 0.0, d.part_theta.to_radians()))
        .can_sleep(false)
        .additional_mass_properties(mp);
    let collider = ColliderBuilder::convex_hull(&prism)
        .ok_or_else(|| SimError::BadMove("the part makes no prism".into()))?
        .density(0.0)
        .friction(10.0)
        .friction_combine_rule(CoefficientCombineRule::Min)
        .restitution(0.0);
    let (ph, _) = world.insert(body, collider);
    let r_foot = 0.5 * fh;
    for f in &d.feet {
        world.insert_collider(
            ColliderBuilder::ball(r_foot)
                .translation(Vector::new(f[0] * u, f[1] * u, r_foot))
                .density(0.0)
                .friction(10.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
            Some(ph),
        );
    }

    // The fingers' face middles at every waypoint (table frame, metres), with the gripper's
    // error: turned about the part's nominal COF, offset, and each finger's path turned by its
    // direction error.
    let first = &e.waypoints[0];
    let (st, ct) = d.gripper_turn.to_radians().sin_cos();
    // (About the start centre, metres: the turn of a rigid error about any point is the same
    // turn plus an offset, which the offset draw covers.)
    let pivot = [e.waypoints[0].centre[0] * u, e.waypoints[0].centre[1] * u];
    let err = |p: [f64; 2]| {
        let q = sub(p, pivot);
        [
            pivot[0] + ct * q[0] - st * q[1] + d.gripper_offset[0] * u,
            pivot[1] + st * q[0] + ct * q[1] + d.gripper_offset[1] * u,
        ]
    };
    let heading = first.heading_deg + d.gripper_turn;
    let (sh, ch) = heading.to_radians().sin_cos();
    let (tv, nv) = ([ch, sh], [-sh, ch]);
    // Each finger's face middle at every waypoint (finger #1 half the opening below the
    // centre, finger #2 above), with the gripper's error.
    let paths: [Vec<[f64; 2]>; 2] = [-0.5, 0.5].map(|sign| {
        e.waypoints
            .iter()
            .map(|w| {
                let (swh, cwh) = w.heading_deg.to_radians().sin_cos();
                err([
                    (w.centre[0] - swh * sign * w.opening) * u,
                    (w.centre[1] + cwh * sign * w.opening) * u,
                ])
            })
            .collect()
    });
    // The direction error turns each segment's displacement.
    let erred: [Vec<[f64; 2]>; 2] = [0, 1].map(|fi| {
        let (se, ce) = d.direction_error[fi].to_radians().sin_cos();
        let nominal = &paths[fi];
        let mut out = vec![nominal[0]];
        for k in 1..nominal.len() {
            let dv = sub(nominal[k], nominal[k - 1]);
            let dv = [ce * dv[0] - se * dv[1], se * dv[0] + ce * dv[1]];
            let prev = out[k - 1];
            out.push([prev[0] + dv[0], prev[1] + dv[1]]);
        }
        out
    });
    let th = e.finger_thickness * u;
    let half_l = 0.5 * e.finger_length * u;
    let [z0, z1] = [fh + s.finger_band[0] * h, fh + s.finger_band[1] * h];
    let body_at = |fi: usize, face: [f64; 2]| {
        // Finger 1's body is behind its face (along -n), finger 2's along +n.
        let back = if fi == 0 { -0.5 * th } else { 0.5 * th };
        Vector::new(
            face[0] + back * nv[0],
            face[1] + back * nv[1],
            0.5 * (z0 + z1),
        )
    };
    let mut fingers = Vec::new();
    for (fi, path) in erred.iter().enumerate() {
        let b = RigidBodyBuilder::kinematic_position_based()
            .translation(body_at(fi, path[0]))
            .rotation(Vector::new(0.0, 0.0, heading.to_radians()));
        let c = ColliderBuilder::cuboid(half_l, 0.5 * th, 0.5 * (z1 - z0))
            .friction(d.finger_mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0);
        fingers.push(world.insert(b, c).0);
    }
    let obstacles: Vec<Vec<[f64; 2]>> = e
        .obstacles
        .iter()
        .map(|o| o.iter().map(|p| [p[0] * u, p[1] * u]).collect())
        .collect();

    // The state read every step.
    let part_pose = |w: &PhysicsWorld| {
        let b = &w.bodies[ph];
        let q = *b.rotation();
        let x = q * Vector::X;
        let t = b.translation();
        (t.x, t.y, x.y.atan2(x.x))
    };
    let outline = |pose: (f64, f64, f64)| -> Vec<[f64; 2]> {
        let (sy, cy) = pose.2.sin_cos();
        verts
            .iter()
            .map(|p| {
                [
                    pose.0 + cy * p[0] - sy * p[1],
                    pose.1 + sy * p[0] + cy * p[1],
                ]
            })
            .collect()
    };
    // The gap of the part's nearest vertex from finger fi's face (negative: sunk in).
    let gap = |pts: &[[f64; 2]], fi: usize, face: [f64; 2]| {
        let sign = if fi == 0 { 1.0 } else { -1.0 };
        pts.iter()
            .map(|p| sign * ((p[0] - face[0]) * nv[0] + (p[1] - face[1]) * nv[1]))
            .fold(f64::INFINITY, f64::min)
    };
    let rect = |face: [f64; 2], fi: usize| -> [[f64; 2]; 4] {
        let back = if fi == 0 { -th } else { th };
        let at = |a: f64, b: f64| {
            [
                face[0] + a * tv[0] + b * nv[0],
                face[1] + a * tv[1] + b * nv[1],
            ]
        };
        [
            at(-half_l, 0.0),
            at(half_l, 0.0),
            at(half_l, back),
            at(-half_l, back),
        ]
    };
    let phi_of = |pose: (f64, f64, f64), plane: u8| {
        let pts = outline(pose);
        let e1 = sub(pts[1], pts[0]);
        let dir = if plane == 1 { tv } else { [-tv[0], -tv[1]] };
        cw_angle(e1, dir)
    };

    let mut res = ExecResult {
        success: false,
        final_phi: 0.0,
        phi_error_deg: 180.0,
        held: false,
        pushed: None,
        push_ratio: None,
        unsettled_push: false,
        end_touch: false,
        obstacle: None,
        cof_along: 0.0,
        steps: 0,
    };
    let settle = (s.settle_s / s.dt).ceil() as usize;
    for _ in 0..settle {
        world.step();
        res.steps += 1;
    }
    let mut faces = [erred[0][0], erred[1][0]];
    let check = |w: &PhysicsWorld, faces: &[[f64; 2]; 2], res: &mut ExecResult| {
        let pts = outline(part_pose(w));
        for (fi, face) in faces.iter().enumerate() {
            let r = rect(*face, fi);
            // The short sides: r[1]-r[2] and r[3]-r[0].
            if dist_polygon_segment(&pts, r[1], r[2]) <= s.touch_tol
                || dist_polygon_segment(&pts, r[3], r[0]) <= s.touch_tol
            {
                res.end_touch = true;
            }
            if res.obstacle.is_none() {
                res.obstacle = obstacles.iter().position(|o| polygons_meet(o, &r));
            }
        }
        if res.obstacle.is_none() {
            res.obstacle = obstacles.iter().position(|o| polygons_meet(o, &pts));
        }
    };
    // The push to measure: its finger's travel from first contact, and the last time the part
    // came within settled_deg of the edge-flat line and stayed.
    let pf = e.push.map(|p| usize::from(p.finger == 2));
    let mut contact: Option<[f64; 2]> = None;
    let mut settled_at: Option<f64> = None;
    let mut push_over = false;
    let segments = e.waypoints.len() - 1;
    // The push phase: the first segment for push-grasp (three waypoints), until the other
    // finger touches otherwise.
    let push_grasp = e.waypoints.len() == 3;
    for k in 0..segments {
        let (a, b) = (
            [erred[0][k], erred[1][k]],
            [erred[0][k + 1], erred[1][k + 1]],
        );
        let len = (0..2)
            .map(|i| (b[i][0] - a[i][0]).hypot(b[i][1] - a[i][1]))
            .fold(0.0, f64::max);
        let n = ((len / s.speed) / s.dt).ceil().max(1.0) as usize;
        for i in 1..=n {
            let f = i as f64 / n as f64;
            for fi in 0..2 {
                faces[fi] = [
                    a[fi][0] + f * (b[fi][0] - a[fi][0]),
                    a[fi][1] + f * (b[fi][1] - a[fi][1]),
                ];
                world.bodies[fingers[fi]].set_next_kinematic_translation(body_at(fi, faces[fi]));
            }
            world.step();
            res.steps += 1;
            check(&world, &faces, &mut res);
            if let (Some(fi), Some(p), false) = (pf, e.push, push_over) {
                let pose = part_pose(&world);
                let pts = outline(pose);
                let g = gap(&pts, fi, faces[fi]);
                let other = gap(&pts, 1 - fi, faces[1 - fi]);
                if contact.is_none() && g <= s.touch_tol {
                    contact = Some(faces[fi]);
                }
                if let Some(c0) = contact {
                    let travel = (faces[fi][0] - c0[0]).hypot(faces[fi][1] - c0[1]) / u;
                    let off = norm180(phi_of(pose, p.finger) - p.xi).abs();
                    if off <= s.settled_deg {
                        settled_at.get_or_insert(travel);
                    } else {
                        settled_at = None;
                    }
                    let ended = if push_grasp {
                        k > 0
                    } else {
                        other <= s.touch_tol
                    };
                    if ended {
                        push_over = true;
                        res.pushed = Some(settled_at.unwrap_or(travel));
                        res.unsettled_push = settled_at.is_none() && push_grasp;
                    }
                }
            }
        }
    }
    let ratio = |x: f64, bound: f64| {
        if bound > 0.0 {
            x / bound
        } else if x <= s.touch_tol / u {
            // A start already flat: nothing to push, nothing pushed.
            0.0
        } else {
            f64::INFINITY
        }
    };
    if let (Some(p), Some(x)) = (e.push, res.pushed) {
        res.push_ratio = Some(ratio(x, p.bound));
    }
    if let (Some(_), None, Some(p), Some(c0)) = (pf, res.pushed, e.push, contact) {
        // The push never ended before the grip (a squeeze whose second finger came last).
        let fi = usize::from(p.finger == 2);
        let travel = (faces[fi][0] - c0[0]).hypot(faces[fi][1] - c0[1]) / u;
        res.pushed = Some(settled_at.unwrap_or(travel));
        res.push_ratio = Some(ratio(res.pushed.unwrap_or(0.0), p.bound));
    }

    // The grip: close along the normals until sunk clamp_depth together, open to the light
    // hold, hold still, read.
    let v = s.grip_speed * s.dt;
    let mut phase = 0; // 0 closing, 1 opening, 2 holding
    let mut held_for = 0usize;
    let hold = (s.hold_s / s.dt).ceil() as usize;
    let limit = res.steps + (0.05 / v).ceil() as usize + hold + 10;
    while res.steps < limit {
        let pts = outline(part_pose(&world));
        let depth = -(gap(&pts, 0, faces[0]) + gap(&pts, 1, faces[1]));
        let step = match phase {
            0 if depth >= s.clamp_depth => {
                phase = 1;
                0.0
            }
            0 => v,
            1 if depth <= s.relax_depth => {
                phase = 2;
                0.0
            }
            1 => -v,
            _ => 0.0,
        };
        if phase == 2 {
            held_for += 1;
            if held_for >= hold {
                break;
            }
        }
        for (fi, face) in faces.iter_mut().enumerate() {
            let sign = if fi == 0 { 1.0 } else { -1.0 };
            *face = [face[0] + sign * step * nv[0], face[1] + sign * step * nv[1]];
            world.bodies[fingers[fi]].set_next_kinematic_translation(body_at(fi, *face));
        }
        world.step();
        res.steps += 1;
        check(&world, &faces, &mut res);
    }
    let pose = part_pose(&world);
    let pts = outline(pose);
    res.final_phi = suregrasp_core::numeric::norm360(phi_of(pose, 1));
    res.phi_error_deg = norm180(res.final_phi - e.final_phi).abs();
    let tol = s.touch_tol + s.relax_depth;
    res.held = gap(&pts, 0, faces[0]) <= tol && gap(&pts, 1, faces[1]) <= tol;
    res.success = res.held && res.phi_error_deg <= s.flat_tol_deg && phase == 2;
    let (sy, cy) = pose.2.sin_cos();
    let cof_now = [
        pose.0 + cy * cof[0] - sy * cof[1],
        pose.1 + sy * cof[0] + cy * cof[1],
    ];
    let last = e.waypoints[e.waypoints.len() - 1];
    let (sl, cl) = last.heading_deg.to_radians().sin_cos();
    res.cof_along =
        ((cof_now[0] - last.centre[0] * u) * cl + (cof_now[1] - last.centre[1] * u) * sl) / u;
    Ok(res)
}

impl Execution {
    /// The execution of motion `m` that the core planned for `part` (the analysis's part, in
    /// the paper's numbering) in `setup`: its waypoints, its grasp, and the push to check
    /// against its bound when one finger alone pushes first (push-grasp, offset-grasp).
    pub fn planned(
        part: &Part,
        setup: &suregrasp_core::setup::Setup,
        m: &suregrasp_core::execution::GripperMotion,
    ) -> Execution {
        let push = match m.pushes.as_slice() {
            [p] => p.until_settled.map(|bound| PushToCheck {
                finger: p.finger,
                xi: p.to_phi,
                bound,
            }),
            _ => None,
        };
        Execution {
            part: part.clone(),
            unit_m: setup.body.unit_m,
            height: setup.body.height,
            mass_kg: setup.body.mass_kg,
            finger_length: setup.gripper.finger_length,
            finger_thickness: setup.gripper.finger_thickness,
            waypoints: m
                .waypoints
                .iter()
                .map(|w| Waypoint {
                    centre: w.centre,
                    heading_deg: w.heading_deg,
                    opening: w.opening,
                })
                .collect(),
            final_phi: m.final_state.final_phi,
            push,
            obstacles: setup.obstacles.iter().map(|o| o.vertices.clone()).collect(),
        }
    }
}

impl Bounds {
    /// The bounds a plan promises to hold under: `setup`'s placement and positioning error,
    /// the uncertainty `u` it was planned under.
    pub fn planned(
        setup: &suregrasp_core::setup::Setup,
        u: &suregrasp_core::uncertainty::Uncertainty,
    ) -> Bounds {
        Bounds {
            placement: setup.placement.clone(),
            ori: u.ori,
            gripper_phi: u.phi,
            delta: u.delta,
            mu: [u.mu_min, u.mu_max],
            positioning_error: setup.gripper.positioning_error,
        }
    }
}

/// The bounds an execution's draws stay within (the plan's: its uncertainty and the setup).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Bounds {
    /// The part's nominal pose and the set its COF may be in.
    pub placement: suregrasp_core::setup::Placement,
    /// Part orientation error, +- degrees (about the COF).
    pub ori: f64,
    /// Gripper orientation error, +- degrees.
    pub gripper_phi: f64,
    /// Motion direction error, +- degrees.
    pub delta: f64,
    /// The finger-part friction interval.
    pub mu: [f64; 2],
    /// The positioning error `m` (a disk), units.
    pub positioning_error: f64,
}

/// How far from `c` the convex polygon `poly` (counter-clockwise) reaches along unit `u`.
fn reach(poly: &[[f64; 2]], c: [f64; 2], u: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let nrm = [b[1] - a[1], a[0] - b[0]]; // outward for counter-clockwise
        let den = nrm[0] * u[0] + nrm[1] * u[1];
        if den > 0.0 {
            let num = nrm[0] * (a[0] - c[0]) + nrm[1] * (a[1] - c[1]);
            best = best.min(num / den);
        }
    }
    best
}

/// Three feet under `part` (part frame): random places whose triangle holds the COF with
/// every foot carrying at least 5 % of the weight, or, `adversarial`, the note's worst support
/// for a push: two feet far apart along the unit `normal` (the finger's, in the part frame)
/// through the COF, 90 % of the way to the outline each side, carrying 45 % each, and a third
/// foot along the finger carrying the rest.
pub fn feet<R: rand::Rng>(
    part: &Part,
    normal: [f64; 2],
    adversarial: bool,
    rng: &mut R,
) -> Vec<[f64; 2]> {
    let v = part.vertices();
    let c = part.cof();
    if adversarial {
        let t = [normal[1], -normal[0]];
        let up = 0.9 * reach(v, c, normal);
        let down = 0.9 * reach(v, c, [-normal[0], -normal[1]]);
        let s = up.min(down);
        let q = 0.9 * reach(v, c, t);
        // Weights 0.45, 0.45, 0.1 at A, B (shifted -delta along t) and C (+q): 0.9 delta =
        // 0.1 q.
        let dl = q / 9.0;
        let at = |a: f64, b: f64| {
            [
                c[0] + a * normal[0] + b * t[0],
                c[1] + a * normal[1] + b * t[1],
            ]
        };
        return vec![at(s, -dl), at(-s, -dl), at(0.0, q)];
    }
    let (lo, hi) = v.iter().fold(([f64::MAX; 2], [f64::MIN; 2]), |(l, h), p| {
        (
            [l[0].min(p[0]), l[1].min(p[1])],
            [h[0].max(p[0]), h[1].max(p[1])],
        )
    });
    let inside = |p: [f64; 2]| {
        (0..v.len()).all(|i| {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) > 0.0
        })
    };
    let mut point = || loop {
        let p = [
            rng.random_range(lo[0]..hi[0]),
            rng.random_range(lo[1]..hi[1]),
        ];
        if inside(p) {
            return p;
        }
    };
    for _ in 0..10_000 {
        let (a, b, d) = (point(), point(), point());
        // Barycentric weights of the COF.
        let area = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
        if area.abs() < 1e-12 {
            continue;
        }
        let w = |p: [f64; 2], q: [f64; 2]| {
            ((q[0] - p[0]) * (c[1] - p[1]) - (q[1] - p[1]) * (c[0] - p[0])) / area
        };
        let (wa, wb, wd) = (w(b, d), w(d, a), w(a, b));
        if wa >= 0.05 && wb >= 0.05 && wd >= 0.05 {
            return vec![a, b, d];
        }
    }
    // (Practically unreachable: fall back to the adversarial layout.)
    feet(part, normal, true, rng)
}

/// One draw inside `b` with every error scaled by `scale` (1: inside the bounds; above 1:
/// beyond them), the feet adversarial or random.
pub fn draw<R: rand::Rng>(
    e: &Execution,
    b: &Bounds,
    scale: f64,
    adversarial: bool,
    rng: &mut R,
) -> Draw {
    use suregrasp_core::setup::XyUncertainty;
    fn sym<R: rand::Rng>(rng: &mut R, x: f64) -> f64 {
        if x > 0.0 {
            rng.random_range(-x..=x)
        } else {
            0.0
        }
    }
    let ori = sym(rng, b.ori * scale);
    let turn = sym(rng, b.gripper_phi * scale);
    let dir = [sym(rng, b.delta * scale), sym(rng, b.delta * scale)];
    let pl = &b.placement;
    // A point of the COF's set: uniform in the disk or box (scaled).
    let d = match pl.xy {
        XyUncertainty::Disk { radius } => {
            let r = radius * scale * rng.random_range(0.0f64..=1.0).sqrt();
            let a = rng.random_range(0.0..std::f64::consts::TAU);
            [r * a.cos(), r * a.sin()]
        }
        XyUncertainty::Box { half, angle } => {
            let (x, y) = (sym(rng, half[0] * scale), sym(rng, half[1] * scale));
            let (s, c) = angle.to_radians().sin_cos();
            [c * x - s * y, s * x + c * y]
        }
    };
    let off = {
        let r = b.positioning_error * scale * rng.random_range(0.0f64..=1.0).sqrt();
        let a = rng.random_range(0.0..std::f64::consts::TAU);
        [r * a.cos(), r * a.sin()]
    };
    let mid = 0.5 * (b.mu[0] + b.mu[1]);
    let half = 0.5 * (b.mu[1] - b.mu[0]) * scale;
    let finger_mu = (mid + sym(rng, half)).max(0.0);
    let table_mu = rng.random_range(0.2..=0.6);
    // The part's real pose: its COF displaced, the part turned about it.
    let cof_nom = pl.to_table(e.part.cof());
    let theta = pl.theta + ori;
    let (s, c) = theta.to_radians().sin_cos();
    let pc = e.part.cof();
    let cof = [cof_nom[0] + d[0], cof_nom[1] + d[1]];
    let origin = [
        cof[0] - (c * pc[0] - s * pc[1]),
        cof[1] - (s * pc[0] + c * pc[1]),
    ];
    // Finger #1's normal in the part frame, for the adversarial feet.
    let hn = (e.waypoints[0].heading_deg + 90.0 - theta).to_radians();
    let normal = [hn.cos(), hn.sin()];
    Draw {
        part_xy: origin,
        part_theta: theta,
        gripper_offset: off,
        gripper_turn: turn,
        direction_error: dir,
        finger_mu,
        table_mu,
        feet: feet(&e.part, normal, adversarial, rng),
    }
}

/// `n` executions of `e`, drawn inside `b` (errors times `scale`) from `seed`, every third
/// with the adversarial feet, on `jobs` threads; `done` is called after each. The draws depend
/// on the seed only, not on the threads.
// (The motion, its bounds, and how to sample and run them: no grouping makes these clearer.)
#[allow(clippy::too_many_arguments)]
pub fn run_many(
    e: &Execution,
    b: &Bounds,
    n: usize,
    seed: u64,
    scale: f64,
    jobs: usize,
    s: &ExecSettings,
    done: &(dyn Fn() + Sync),
) -> Vec<(Draw, Result<ExecResult, SimError>)> {
    use rand::SeedableRng;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let draws: Vec<Draw> = (0..n)
        .map(|i| draw(e, b, scale, i % 3 == 2, &mut rng))
        .collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<Result<ExecResult, SimError>>>> =
        (0..n).map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|sc| {
        for _ in 0..jobs.max(1) {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= n {
                    break;
                }
                let r = run(e, &draws[i], s);
                *slots[i].lock().unwrap_or_else(|p| p.into_inner()) = Some(r);
                done();
            });
        }
    });
    draws
        .into_iter()
        .zip(slots)
        .map(|(d, m)| {
            let r = m
                .into_inner()
                .unwrap_or_else(|p| p.into_inner())
                .unwrap_or_else(|| Err(SimError::BadMove("not run".into())));
            (d, r)
        })
        .collect()
}
