//! The rapier3d world: a table, the part as a prism lying on it, and kinematic fingers.
//!
//! Everything here is in the **table frame**, metres and radians, z up, the table's top at
//! `z = 0`. The part's body frame is its own polygon frame (scaled to metres): the body
//! origin is the polygon's origin at table height, so a body pose `(x, y, yaw)` maps a polygon
//! point `p` to `R(yaw) p + (x, y)`.
//!
//! The settings are the ones found to make rapier 0.36 behave quasi-statically (see
//! [`crate::Settings`]): Coulomb friction per contact point, the `Min` combine rule on every
//! collider with a high part friction (so finger-part contacts get exactly the finger's
//! coefficient and table-part contacts the table's), density-free colliders with the mass
//! properties given explicitly (centre of mass above the COF), and the part's yaw inertia
//! inflated.
//!
//! The part's rigid body is the planar harness's prism ([`Body::Prism`]) or a 3-D body, the
//! convex hull of a mesh resting in one of its stable poses ([`Body::Hull`], [`HullBody`]); the
//! motions and their reading ([`crate::squeeze`]) see only the outline ([`SimPart`]), which for
//! a 3-D body is the pose's planar outline, so they run unchanged on either.

use crate::Settings;
use rapier3d_f64::prelude::*;

/// A finger: a long, thin box whose contact face is a vertical plane, moving at constant
/// velocity. It spans the scene's height band (a prism's `Settings::finger_band`, a 3-D
/// body's [`HullBody::finger_z`]). A band from the table up is allowed: rapier computes no
/// contacts between a kinematic and a fixed body, so the finger never touches the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FingerSpec {
    /// Direction `d` of the finger's contact face (unit vector, table frame). The part lies to
    /// the left of `d`: the face's normal towards the part is `d` turned counter-clockwise by
    /// 90 degrees.
    pub dir: [f64; 2],
    /// A point on the contact face (table frame, metres) at the finger's middle.
    pub face_point: [f64; 2],
    /// Half the finger's length along `d`, metres.
    pub half_length: f64,
    /// Velocity (table frame, m/s) once the finger starts moving.
    pub velocity: [f64; 2],
}

impl FingerSpec {
    /// The face's normal towards the part.
    pub fn normal(&self) -> [f64; 2] {
        [-self.dir[1], self.dir[0]]
    }
}

/// The part in the simulation: its outline in its body frame (metres, counter-clockwise) and
/// the COF, where the centre of mass is put.
#[derive(Clone, Debug, PartialEq)]
pub struct SimPart {
    /// Vertices, body frame, metres, counter-clockwise.
    pub vertices: Vec<[f64; 2]>,
    /// Centre of friction = projection of the centre of mass, body frame, metres.
    pub cof: [f64; 2],
}

/// A planar pose: translation and counter-clockwise yaw (radians).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Pose2 {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Counter-clockwise yaw, radians.
    pub yaw: f64,
}

impl Pose2 {
    /// Map a body-frame point to the table frame.
    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.yaw.sin_cos();
        [c * p[0] - s * p[1] + self.x, s * p[0] + c * p[1] + self.y]
    }
}

/// The state of the part read back from the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartState {
    /// Planar pose (the body's x axis projected on the table gives the yaw).
    pub pose: Pose2,
    /// Tilt of the body's z axis from vertical, radians.
    pub tilt: f64,
    /// Height of the body origin above the table, metres.
    pub z: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
}

/// Mass properties of the prism: mass, centre of mass above the COF at half height, principal
/// inertia about it.
pub fn mass_properties(part: &SimPart, settings: &Settings) -> MassProperties {
    let (area, jxx, jyy) = second_moments(&part.vertices, part.cof);
    let m = settings.mass_kg;
    let h = settings.height_m;
    // Natural inertia: a uniform plate's second moments taken about the COF (where the centre
    // of mass is put), plus the prism's height for the tilt axes. The product of inertia is
    // left out (principal axes along the body axes): a quasi-static outcome does not depend on
    // the inertia, the harness only needs a plausible one, which the factors then inflate.
    let ixx = m * (jxx / area + h * h / 12.0) * settings.tilt_inertia_factor;
    let iyy = m * (jyy / area + h * h / 12.0) * settings.tilt_inertia_factor;
    let izz = m * (jxx + jyy) / area * settings.yaw_inertia_factor;
    MassProperties::new(
        Vector::new(part.cof[0], part.cof[1], 0.5 * h),
        m,
        Vector::new(ixx, iyy, izz),
    )
}

/// `(area, integral of y^2, integral of x^2)` of a counter-clockwise polygon, coordinates taken
/// relative to `o`.
fn second_moments(pts: &[[f64; 2]], o: [f64; 2]) -> (f64, f64, f64) {
    let n = pts.len();
    let (mut a, mut ix, mut iy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (x0, y0) = (pts[i][0] - o[0], pts[i][1] - o[1]);
        let (x1, y1) = (pts[(i + 1) % n][0] - o[0], pts[(i + 1) % n][1] - o[1]);
        let c = x0 * y1 - x1 * y0;
        a += c;
        ix += c * (y0 * y0 + y0 * y1 + y1 * y1);
        iy += c * (x0 * x0 + x0 * x1 + x1 * x1);
    }
    (a / 2.0, ix / 12.0, iy / 12.0)
}

/// The part's rigid body in a [`Scene`].
#[derive(Clone, Copy, Debug)]
pub enum Body<'a> {
    /// The planar harness's: the outline extruded to [`Settings::height_m`], its mass
    /// properties from [`mass_properties`], fingers over [`Settings::finger_band`] of its height.
    Prism,
    /// A 3-D body given whole.
    Hull(&'a HullBody),
}

/// A 3-D part resting in a pose: its shape, mass properties and the fingers' heights, all in
/// the body frame, which is the pose's table frame (metres, z up, the resting face on `z = 0`),
/// so that at the start the body's frame is the [`SimPart`]'s polygon frame.
#[derive(Clone, Debug)]
pub struct HullBody {
    /// The convex shape (rapier's).
    pub shape: SharedShape,
    /// Mass, centre of mass and inertia (body frame).
    pub mass: MassProperties,
    /// Bottom and top of the fingers' height band above the table, metres.
    pub finger_z: [f64; 2],
}

/// The world with its handles.
pub struct Scene {
    world: PhysicsWorld,
    part: RigidBodyHandle,
    fingers: Vec<(RigidBodyHandle, FingerSpec)>,
    half_thickness: f64,
    finger_mu: f64,
    /// Bottom and top of the fingers' height band, metres.
    finger_z: [f64; 2],
    started: bool,
}

impl Scene {
    /// Build the world: the part (the prism of its outline) at `pose` resting on the table, the
    /// fingers at rest.
    pub fn new(
        part: &SimPart,
        pose: Pose2,
        fingers: &[FingerSpec],
        finger_mu: f64,
        table_mu: f64,
        settings: &Settings,
    ) -> Scene {
        Scene::with_body(
            part,
            Body::Prism,
            pose,
            fingers,
            finger_mu,
            table_mu,
            settings,
        )
    }

    /// Build the world with the part's rigid body `body` (its outline `part` in the body frame),
    /// at `pose` resting on the table, the fingers at rest.
    pub fn with_body(
        part: &SimPart,
        body: Body<'_>,
        pose: Pose2,
        fingers: &[FingerSpec],
        finger_mu: f64,
        table_mu: f64,
        settings: &Settings,
    ) -> Scene {
        let mut world = PhysicsWorld {
            gravity: Vector::new(0.0, 0.0, -9.81),
            ..PhysicsWorld::default()
        };
        let ip = &mut world.integration_parameters;
        ip.dt = settings.dt;
        ip.num_solver_iterations = settings.solver_iterations;
        ip.length_unit = settings.length_unit;
        ip.friction_model = FrictionModel::Coulomb;
        ip.contact_recycling = false;

        // The table: a fixed slab with its top at z = 0, large enough for any push.
        let half = settings.table_half_extent_m;
        world.insert(
            RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.05)),
            ColliderBuilder::cuboid(half, half, 0.05)
                .friction(table_mu)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
        );

        let (collider, mass, finger_z) = match body {
            Body::Prism => {
                // The part: a prism of the polygon, height h, bottom on the table.
                let h = settings.height_m;
                let pts: Vec<Vector> = part
                    .vertices
                    .iter()
                    .flat_map(|p| [Vector::new(p[0], p[1], 0.0), Vector::new(p[0], p[1], h)])
                    .collect();
                let collider = ColliderBuilder::convex_hull(&pts)
                    .expect("a convex polygon with area makes a prism");
                (
                    collider,
                    mass_properties(part, settings),
                    [settings.finger_band[0] * h, settings.finger_band[1] * h],
                )
            }
            Body::Hull(b) => (ColliderBuilder::new(b.shape.clone()), b.mass, b.finger_z),
        };
        let collider = collider
            .density(0.0)
            .friction(settings.part_friction)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0);
        let body = RigidBodyBuilder::dynamic()
            .translation(Vector::new(pose.x, pose.y, 0.0))
            .rotation(Vector::new(0.0, 0.0, pose.yaw))
            .can_sleep(false)
            .additional_mass_properties(mass);
        let (part_handle, _) = world.insert(body, collider);

        let mut scene = Scene {
            world,
            part: part_handle,
            fingers: Vec::new(),
            half_thickness: 0.5 * settings.finger_thickness_m,
            finger_mu,
            finger_z,
            started: false,
        };
        for f in fingers {
            scene.add_finger(*f);
        }
        scene
    }

    /// Add a finger, at rest, while the simulation runs (the second finger of an offset
    /// squeeze enters this way, so it cannot disturb the first finger's push). Returns its
    /// index. The finger is a kinematic box: body frame x along `d`, y along the normal, the
    /// contact face at local y = +thickness / 2.
    pub fn add_finger(&mut self, f: FingerSpec) -> usize {
        let t = 2.0 * self.half_thickness;
        let [z0, z1] = self.finger_z;
        let n = f.normal();
        let centre = [
            f.face_point[0] - 0.5 * t * n[0],
            f.face_point[1] - 0.5 * t * n[1],
        ];
        let yaw = f.dir[1].atan2(f.dir[0]);
        let body = RigidBodyBuilder::kinematic_velocity_based()
            .translation(Vector::new(centre[0], centre[1], 0.5 * (z0 + z1)))
            .rotation(Vector::new(0.0, 0.0, yaw));
        let collider = ColliderBuilder::cuboid(f.half_length, 0.5 * t, 0.5 * (z1 - z0))
            .friction(self.finger_mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0);
        let (hnd, _) = self.world.insert(body, collider);
        self.fingers.push((hnd, f));
        self.fingers.len() - 1
    }

    /// Set finger `i` moving at velocity `v` (table frame, m/s; `[0, 0]` stops it).
    pub fn set_finger_velocity(&mut self, i: usize, v: [f64; 2]) {
        let h = self.fingers[i].0;
        self.world.bodies[h].set_linvel(Vector::new(v[0], v[1], 0.0), true);
    }

    /// Number of fingers in the world.
    pub fn finger_count(&self) -> usize {
        self.fingers.len()
    }

    /// Set the fingers present moving at their specs' velocities (idempotent).
    pub fn start_fingers(&mut self) {
        if self.started {
            return;
        }
        self.started = true;
        for i in 0..self.fingers.len() {
            self.set_finger_velocity(i, self.fingers[i].1.velocity);
        }
    }

    /// Advance one time step.
    pub fn step(&mut self) {
        self.world.step();
    }

    /// The part's state.
    pub fn part_state(&self) -> PartState {
        let b = &self.world.bodies[self.part];
        let q = *b.rotation();
        let x = q * Vector::X;
        let z = q * Vector::Z;
        let t = b.translation();
        PartState {
            pose: Pose2 {
                x: t.x,
                y: t.y,
                yaw: x.y.atan2(x.x),
            },
            tilt: z.z.clamp(-1.0, 1.0).acos(),
            z: t.z,
            yaw_rate: b.angvel().z,
        }
    }

    /// Where finger `i`'s contact face has its middle now (table frame, metres).
    pub fn finger_face_point(&self, i: usize) -> [f64; 2] {
        let (h, f) = &self.fingers[i];
        let t = self.world.bodies[*h].translation();
        let n = f.normal();
        [
            t.x + self.half_thickness * n[0],
            t.y + self.half_thickness * n[1],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_moments_of_a_unit_square_about_its_centre() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let (a, ix, iy) = second_moments(&sq, [0.5, 0.5]);
        assert!((a - 1.0).abs() < 1e-15);
        assert!((ix - 1.0 / 12.0).abs() < 1e-15 && (iy - 1.0 / 12.0).abs() < 1e-15);
        // Parallel axes: about a corner.
        let (_, ix, _) = second_moments(&sq, [0.0, 0.0]);
        assert!((ix - 1.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn the_centre_of_mass_is_above_the_cof_not_the_centroid() {
        let part = SimPart {
            vertices: vec![[0.0, 0.0], [0.10, 0.0], [0.03, 0.06]],
            cof: [0.06, 0.015],
        };
        let s = Settings::default();
        let pose = Pose2 {
            x: 0.2,
            y: -0.1,
            yaw: 0.5,
        };
        let mut scene = Scene::new(&part, pose, &[], 0.25, 0.3, &s);
        // rapier applies the mass properties in the first step.
        scene.step();
        let b = &scene.world.bodies[scene.part];
        let com = b.mass_properties().local_mprops.local_com;
        assert!(
            (com - Vector::new(0.06, 0.015, 0.01)).length() < 1e-12,
            "{com:?}"
        );
        assert!((b.mass() - s.mass_kg).abs() < 1e-12);
        let st = scene.part_state();
        assert!((st.pose.yaw - 0.5).abs() < 1e-6 && (st.pose.x - 0.2).abs() < 1e-6);
    }
}
