//! 3-D parts from meshes in rapier: drop statistics (which stable pose a part dropped in a
//! random orientation ends in) and pushes at a height (does a push tip the part over?).
//!
//! The part is its convex hull (`suregrasp_mesh::hull`, the merged faces fanned into a
//! `convex_mesh` collider, so rapier runs no hull of its own), with the mesh's mass properties
//! given explicitly: mass `density * volume`, centre of mass and the inertia tensor from the
//! volume integrals. The tensor is diagonalised by parry's `with_inertia_matrix` after scaling it
//! to order one: glamx 0.3.1's eigen solver uses an absolute threshold and returns a wrong
//! frame for tensors as small as a few-centimetre part's (see `suregrasp_mesh::mass`). The world
//! uses the settings of [`crate::world`] (Coulomb friction, `Min` combine rule, 1/240 s steps),
//! natural inertia (no inflation: these checks are about gravity and friction, not the planar
//! friction bias the push harness corrects).
//!
//! **Drops** ([`drop_statistics`]): each drop draws a uniformly random orientation (Shoemake's
//! quaternion), puts the lowest point [`DropSettings::height_m`] above the table at rest and lets
//! go; when the part has been still for [`DropSettings::still_s`] the face pointing down is read
//! and matched to the nearest stable pose's normal (within 3 degrees; otherwise the drop counts
//! as unsettled). Dropping from just above the table with no restitution is the situation the
//! quasi-static estimator describes; higher drops add kinetic energy.
//!
//! **Pushes** ([`push_at_height`]): the part rests in a pose; a frictionless kinematic finger (a
//! vertical plate 2 mm tall centred at height `h`, wider than the part) pushes along +x at
//! 1.5 cm/s for a given travel after contact; the largest tilt of the part is recorded.
//! Frictionless, because the tipping condition of `suregrasp_mesh::tipping` leaves the finger's
//! friction out (it resists tipping).
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{analyse, mass_properties, shapes, Mesh};
//! use suregrasp_sim::mesh3d::{drop_statistics, DropSettings};
//! let (v, t) = shapes::cuboid([0.02, 0.02, 0.02]);
//! let cube = Mesh::new(v, t).unwrap();
//! let mp = mass_properties(&cube);
//! let a = analyse(&cube, mp.centre_of_mass).unwrap();
//! let s = DropSettings { drops: 6, ..DropSettings::default() };
//! let stats = drop_statistics(&cube, &mp, &a, &s);
//! assert_eq!(stats.counts.iter().sum::<usize>() + stats.unsettled, 6);
//! ```

use rand::{Rng, SeedableRng};
use rapier3d_f64::prelude::*;
use suregrasp_mesh::hull::Hull;
use suregrasp_mesh::{Analysis, MassProperties as MeshMass, Mesh, Pose};

/// Settings of the drops.
#[derive(Clone, Debug, PartialEq)]
pub struct DropSettings {
    /// Number of drops.
    pub drops: usize,
    /// Seed of the orientations.
    pub seed: u64,
    /// Height of the lowest point above the table at release, metres (0.001).
    pub height_m: f64,
    /// Table friction (0.5).
    pub table_mu: f64,
    /// Restitution of the table and the part (0).
    pub restitution: f64,
    /// Density, kg/m^3 (2700, aluminium).
    pub density: f64,
    /// The part is still when its speed stays below 1 mm/s and its turning below 0.02 rad/s
    /// for this long, seconds (0.2).
    pub still_s: f64,
    /// Give up after this much simulated time, seconds (4).
    pub max_s: f64,
}

impl Default for DropSettings {
    fn default() -> DropSettings {
        DropSettings {
            drops: 200,
            seed: 1,
            height_m: 0.001,
            table_mu: 0.5,
            restitution: 0.0,
            density: 2700.0,
            still_s: 0.2,
            max_s: 4.0,
        }
    }
}

/// How the drops ended.
#[derive(Clone, Debug, PartialEq)]
pub struct DropStats {
    /// Drops ending in each stable pose (indices of [`Analysis::poses`]).
    pub counts: Vec<usize>,
    /// Drops not still in time, or resting on no stable pose's face.
    pub unsettled: usize,
}

impl DropStats {
    /// The frequency of each pose among all drops.
    pub fn frequencies(&self) -> Vec<f64> {
        let n = (self.counts.iter().sum::<usize>() + self.unsettled).max(1) as f64;
        self.counts.iter().map(|&c| c as f64 / n).collect()
    }
}

fn world(table_mu: f64, restitution: f64) -> PhysicsWorld {
    let mut w = PhysicsWorld {
        gravity: Vector::new(0.0, 0.0, -9.81),
        ..PhysicsWorld::default()
    };
    let ip = &mut w.integration_parameters;
    ip.dt = 1.0 / 240.0;
    ip.num_solver_iterations = 8;
    ip.length_unit = 0.01;
    ip.friction_model = FrictionModel::Coulomb;
    ip.contact_recycling = false;
    w.insert(
        RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.05)),
        ColliderBuilder::cuboid(5.0, 5.0, 0.05)
            .friction(table_mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(restitution)
            .restitution_combine_rule(CoefficientCombineRule::Min),
    );
    w
}

/// The rapier mass properties of the part (see the module docs for the scaling).
pub fn rapier_mass(mp: &MeshMass, density: f64) -> MassProperties {
    let c = mp.centre_of_mass;
    let com = Vector::new(c[0], c[1], c[2]);
    let i = mp.inertia;
    let m = Matrix::from_cols_array(&[
        i[0][0], i[1][0], i[2][0], i[0][1], i[1][1], i[2][1], i[0][2], i[1][2], i[2][2],
    ]);
    let scale = 1.0 / (i[0][0] + i[1][1] + i[2][2]).max(f64::MIN_POSITIVE);
    let unit = MassProperties::with_inertia_matrix(com, 1.0, m * scale);
    MassProperties::with_principal_inertia_frame(
        com,
        density * mp.volume,
        unit.principal_inertia() * (density / scale),
        unit.principal_inertia_local_frame,
    )
}

/// The hull's vertices mapped by `f` (a rigid motion) and its merged faces fanned into
/// triangles, counter-clockwise seen from outside.
pub(crate) fn hull_mesh(
    hull: &Hull,
    f: impl Fn([f64; 3]) -> [f64; 3],
) -> (Vec<Vector>, Vec<[u32; 3]>) {
    let pts: Vec<Vector> = hull
        .vertices
        .iter()
        .map(|&p| {
            let q = f(p);
            Vector::new(q[0], q[1], q[2])
        })
        .collect();
    let mut tris = Vec::new();
    for face in &hull.faces {
        let poly = &face.polygon;
        for k in 1..poly.len().saturating_sub(1) {
            tris.push([poly[0], poly[k], poly[k + 1]].map(|i| i as u32));
        }
    }
    (pts, tris)
}

/// The hull as a rapier shape: a `convex_mesh`, or, when rapier refuses the hull as one
/// (nearly collinear corners, as on the nut's subdivided flats), rapier's own hull of the same
/// points.
pub(crate) fn hull_shape(pts: Vec<Vector>, tris: &[[u32; 3]]) -> Option<SharedShape> {
    let fallback = pts.clone();
    SharedShape::convex_mesh(pts, tris).or_else(|| SharedShape::convex_hull(&fallback))
}

/// The hull as a `convex_mesh` collider (body frame = mesh frame).
fn hull_collider(a: &Analysis, restitution: f64) -> Option<ColliderBuilder> {
    let (pts, tris) = hull_mesh(&a.hull, |p| p);
    let builder = ColliderBuilder::new(hull_shape(pts, &tris)?);
    Some(
        builder
            .density(0.0)
            .friction(10.0)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(restitution)
            .restitution_combine_rule(CoefficientCombineRule::Min),
    )
}

/// A uniformly random rotation (Shoemake 1992).
fn random_rotation(rng: &mut impl Rng) -> Rotation {
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    Rotation::from_xyzw(
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
        b * (tau * u3).cos(),
    )
    .normalize()
}

/// Drop the part `drops` times; see the module docs.
pub fn drop_statistics(mesh: &Mesh, mp: &MeshMass, a: &Analysis, s: &DropSettings) -> DropStats {
    let _ = mesh;
    let mut rng = rand::rngs::StdRng::seed_from_u64(s.seed);
    let mut stats = DropStats {
        counts: vec![0; a.poses.len()],
        unsettled: 0,
    };
    let mass = rapier_mass(mp, s.density);
    let cos3 = 3f64.to_radians().cos();
    for _ in 0..s.drops {
        let q = random_rotation(&mut rng);
        match drop_once(a, &mass, q, s) {
            Some(down) => {
                let best = a
                    .poses
                    .iter()
                    .enumerate()
                    .map(|(k, p)| (k, dot(p.normal, down)))
                    .max_by(|x, y| x.1.total_cmp(&y.1));
                match best {
                    Some((k, d)) if d >= cos3 => stats.counts[k] += 1,
                    _ => stats.unsettled += 1,
                }
            }
            None => stats.unsettled += 1,
        }
    }
    stats
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// One drop from orientation `q`: the body-frame direction pointing down at rest, if it came to
/// rest in time.
fn drop_once(
    a: &Analysis,
    mass: &MassProperties,
    q: Rotation,
    s: &DropSettings,
) -> Option<[f64; 3]> {
    let mut w = world(s.table_mu, s.restitution);
    let low = a
        .hull
        .vertices
        .iter()
        .map(|p| (q * Vector::new(p[0], p[1], p[2])).z)
        .fold(f64::INFINITY, f64::min);
    let body = RigidBodyBuilder::dynamic()
        .pose(Pose3::from_parts(
            Vector::new(0.0, 0.0, s.height_m - low),
            q,
        ))
        .can_sleep(false)
        .additional_mass_properties(*mass);
    let (h, _) = w.insert(body, hull_collider(a, s.restitution)?);
    let dt = w.integration_parameters.dt;
    let mut still = 0.0;
    let mut t = 0.0;
    while t < s.max_s {
        w.step();
        t += dt;
        let b = &w.bodies[h];
        if b.linvel().length() < 1e-3 && b.angvel().length() < 0.02 {
            still += dt;
            if still >= s.still_s {
                let d = b.rotation().inverse() * Vector::new(0.0, 0.0, -1.0);
                return Some([d.x, d.y, d.z]);
            }
        } else {
            still = 0.0;
        }
    }
    None
}

/// What a push at a height did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PushTilt {
    /// Largest tilt of the part from its pose, degrees.
    pub max_tilt_deg: f64,
    /// Finger travel after first contact, metres.
    pub travel_m: f64,
}

/// Push the part resting in `pose` along +x (table frame) with a frictionless finger centred
/// at height `h`, for `travel` metres after contact, on a table of friction `table_mu`; see the
/// module docs.
pub fn push_at_height(
    a: &Analysis,
    mp: &MeshMass,
    pose: &Pose,
    h: f64,
    table_mu: f64,
    travel: f64,
) -> Option<PushTilt> {
    let mut w = world(table_mu, 0.0);
    let [x, y, z, qw] = pose.quaternion();
    let q = Rotation::from_xyzw(x, y, z, qw).normalize();
    let t = pose.translation;
    let body = RigidBodyBuilder::dynamic()
        .pose(Pose3::from_parts(Vector::new(t[0], t[1], t[2]), q))
        .can_sleep(false)
        .additional_mass_properties(rapier_mass(mp, 2700.0));
    let (part, _) = w.insert(body, hull_collider(a, 0.0)?);
    let placed: Vec<[f64; 3]> = a.hull.vertices.iter().map(|&p| pose.apply(p)).collect();
    let back = placed.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let width = placed.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let (half_t, half_h) = (0.001, 0.001);
    let gap = 0.002;
    let finger = RigidBodyBuilder::kinematic_velocity_based().translation(Vector::new(
        back - gap - half_t,
        0.0,
        h,
    ));
    let (fh, _) = w.insert(
        finger,
        ColliderBuilder::cuboid(half_t, 2.0 * width + 0.01, half_h)
            .friction(0.0)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0),
    );
    let dt = w.integration_parameters.dt;
    // Settle on the table first.
    for _ in 0..60 {
        w.step();
    }
    let speed = 0.015;
    w.bodies[fh].set_linvel(Vector::new(speed, 0.0, 0.0), true);
    let start = *w.bodies[part].rotation();
    let mut max_tilt: f64 = 0.0;
    let total = (gap + travel) / speed;
    let mut time = 0.0;
    while time < total {
        w.step();
        time += dt;
        let r = *w.bodies[part].rotation() * start.inverse();
        let up = r * Vector::Z;
        max_tilt = max_tilt.max(up.z.clamp(-1.0, 1.0).acos().to_degrees());
        if max_tilt > 45.0 {
            break;
        }
    }
    Some(PushTilt {
        max_tilt_deg: max_tilt,
        travel_m: (speed * time - gap).max(0.0),
    })
}
