//! Mass properties of a closed mesh of uniform density: volume, centre of mass and the inertia
//! tensor about the centre of mass, from the volume integrals (the divergence theorem over
//! the triangles: each triangle and a reference point span a signed tetrahedron).
//!
//! The integrals are parry3d's (`trimesh_signed_volume_and_center_of_mass` and
//! `tetrahedron_unit_inertia_tensor_wrt_point`, from the same parry3d-f64 0.31.1 that
//! rapier3d-f64 0.36.1 uses), not re-derived here. The tensor is summed here, as parry's
//! `MassProperties::from_trimesh` does, rather than taken from it: `from_trimesh` diagonalises
//! it (`with_inertia_matrix`, glamx 0.3.1's symmetric eigen solver), and that solver compares a
//! squared cross product of the tensor's columns with an absolute `1e-20`, so for tensors below
//! about `1e-5` (every part of a few centimetres at unit density: a 2 x 4 x 6 cm box has
//! `I ~ 1e-8 m^5`) it returns the identity frame with sorted eigenvalues: the box's `Ixx` and
//! `Izz` come back swapped. (Anyone handing rapier such a tensor should scale it first; see
//! `suregrasp-sim`'s drop module.) The inertia is returned per unit density (m^5); multiply by
//! the density (kg/m^3) for kg m^2.
//!
//! A centre of mass can also be given ([`MassProperties::with_centre_of_mass`]) for parts that
//! are not uniform; it must lie strictly inside the convex hull, which
//! [`stable_poses`](crate::stable_poses) checks.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{mass_properties, shapes, Mesh};
//! let (v, t) = shapes::cuboid([0.02, 0.04, 0.06]);
//! let mp = mass_properties(&Mesh::new(v, t).unwrap());
//! assert!((mp.volume - 0.02 * 0.04 * 0.06).abs() < 1e-15);
//! // Box inertia about its centre, per unit density: V (b^2 + c^2) / 12.
//! let ixx = mp.volume * (0.04f64.powi(2) + 0.06f64.powi(2)) / 12.0;
//! assert!((mp.inertia[0][0] - ixx).abs() < 1e-12 * ixx);
//! ```

use crate::mesh::Mesh;
use parry3d_f64::mass_properties::details::{
    tetrahedron_unit_inertia_tensor_wrt_point, trimesh_signed_volume_and_center_of_mass,
};
use parry3d_f64::math::{Matrix, Vector};
use parry3d_f64::shape::Tetrahedron;

/// Volume, centre of mass and inertia of a part.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct MassProperties {
    /// Volume, m^3.
    pub volume: f64,
    /// Centre of mass, metres, in the mesh's frame.
    pub centre_of_mass: [f64; 3],
    /// Inertia tensor about the centre of mass per unit density, m^5 (row-major, symmetric).
    pub inertia: [[f64; 3]; 3],
}

impl MassProperties {
    /// The same volume and inertia tensor with a given centre of mass (a non-uniform part). The
    /// tensor is then only indicative (still the uniform solid's, about its own centre).
    pub fn with_centre_of_mass(self, com: [f64; 3]) -> MassProperties {
        MassProperties {
            centre_of_mass: com,
            ..self
        }
    }
}

fn vectors(mesh: &Mesh) -> Vec<Vector> {
    mesh.vertices()
        .iter()
        .map(|p| Vector::new(p[0], p[1], p[2]))
        .collect()
}

/// The signed volume (positive when the faces are wound counter-clockwise seen from outside).
pub(crate) fn signed_volume(mesh: &Mesh) -> f64 {
    trimesh_signed_volume_and_center_of_mass(&vectors(mesh), mesh.triangles()).0
}

/// The mass properties of a validated (closed, outward) mesh of uniform density.
pub fn mass_properties(mesh: &Mesh) -> MassProperties {
    let v = vectors(mesh);
    let (volume, c) = trimesh_signed_volume_and_center_of_mass(&v, mesh.triangles());
    // As parry's `from_trimesh`, without its diagonalisation (see the module docs).
    let mut m = Matrix::ZERO;
    for t in mesh.triangles() {
        let [p, q, r] = t.map(|i| v[i as usize]);
        let vol = Tetrahedron::new(c, p, q, r).signed_volume();
        m += tetrahedron_unit_inertia_tensor_wrt_point(c, c, p, q, r) * vol;
    }
    let inertia = [0, 1, 2].map(|r| [0, 1, 2].map(|k| m.col(k)[r]));
    MassProperties {
        volume,
        centre_of_mass: [c.x, c.y, c.z],
        inertia,
    }
}
