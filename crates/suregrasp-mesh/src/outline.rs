//! Per pose, the planar part the existing analysis takes: the outline the fingers meet and the
//! centre of friction.
//!
//! **Outline.** Fingers whose faces span the heights `lo..hi` above the table touch the part
//! only where it has material in that band; being flat and wide (Brost's infinite fingers),
//! they meet the convex hull of the band's material projected onto the table. That hull is the
//! hull of (a) the mesh vertices with `lo <= z <= hi` and (b) the points where mesh edges cross
//! `z = lo` or `z = hi`: the solid's slice is bounded by the surface inside the slab and by the
//! two cutting planes, and each cap lies within the hull of its boundary, which is made of
//! surface points. The real mesh is sliced, not its hull, so a band over a T part's stem gives
//! the stem, not the bar. Cost: one pass over the mesh's edges per pose.
//!
//! **Centre of friction.** The table pushes up on the footprint only; at rest, moment balance
//! about horizontal axes puts the centre of that pressure straight below the centre of mass,
//! whatever the pressure's distribution. With one table friction coefficient over the whole
//! footprint, the centre of friction (Brost's COF: where the friction forces' resultant acts
//! for a translating part) is the centre of pressure. So the COF is the projection of the
//! centre of mass: the origin of the pose's frame. This is exact at rest and an assumption
//! while pushed, in two ways: (1) a uniform pressure over the footprint would put the COF at the
//! footprint's centroid instead, so the rule above assumes the pressure is whatever balances
//! the weight (a rigid part on a rigid table; a compliant base or a warped face can carry it
//! elsewhere); (2) a push at height `h` and the table's friction form a couple that moves the
//! centre of pressure by up to `mu_table h` along the push (see [`crate::tipping`]), which the
//! planar analysis leaves out; push low.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses, Mesh};
//! // A prism on its base: the outline is the cross-section.
//! let tri = [[0.0, 0.0], [0.10, 0.0], [0.03, 0.06]];
//! let (v, t) = shapes::prism(&tri, 0.02);
//! let mesh = Mesh::new(v, t).unwrap();
//! let poses = stable_poses(&mesh, mass_properties(&mesh).centre_of_mass).unwrap();
//! let base = poses.iter().find(|p| p.normal[2] < -0.99).unwrap();
//! let planar = planar_outline(&mesh, base, base.default_band()).unwrap();
//! assert_eq!(planar.outline.len(), 3);
//! assert!((suregrasp_mesh::geom2::area(&planar.outline) - 0.003).abs() < 1e-12);
//! assert_eq!(planar.cof, [0.0, 0.0]);
//! ```

use crate::error::MeshError;
use crate::geom2;
use crate::mesh::Mesh;
use crate::poses::Pose;

/// The planar part of one pose, in the pose's table frame (metres).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PlanarOutline {
    /// The outline the fingers meet, counter-clockwise, convex.
    pub outline: Vec<[f64; 2]>,
    /// The centre of friction: the centre of mass's projection (the origin of the frame).
    pub cof: [f64; 2],
    /// The band used, metres above the table.
    pub band: (f64, f64),
}

/// The outline fingers spanning heights `band = (lo, hi)` above the table meet in `pose`, and the
/// centre of friction; see the module docs.
pub fn planar_outline(
    mesh: &Mesh,
    pose: &Pose,
    band: (f64, f64),
) -> Result<PlanarOutline, MeshError> {
    let (lo, hi) = band;
    let bad = |reason: &str| MeshError::BadBand {
        lo,
        hi,
        reason: reason.to_string(),
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(bad("is not finite"));
    }
    if !(lo >= 0.0 && hi > lo) {
        return Err(bad("must satisfy 0 <= lo < hi"));
    }
    if lo >= pose.top {
        return Err(bad(&format!(
            "lies above the part (its top is {:.6} m)",
            pose.top
        )));
    }
    let placed: Vec<[f64; 3]> = mesh.vertices().iter().map(|&p| pose.apply(p)).collect();
    let mut pts: Vec<[f64; 2]> = placed
        .iter()
        .filter(|p| p[2] >= lo && p[2] <= hi)
        .map(|p| [p[0], p[1]])
        .collect();
    for t in mesh.triangles() {
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            // Each edge of a closed mesh appears once in each direction: take it once.
            if i > j {
                continue;
            }
            let (a, b) = (placed[i as usize], placed[j as usize]);
            for h in [lo, hi] {
                if (a[2] - h) * (b[2] - h) < 0.0 {
                    let s = (h - a[2]) / (b[2] - a[2]);
                    pts.push([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
                }
            }
        }
    }
    let outline = geom2::convex_hull(&pts);
    if outline.len() < 3 {
        return Err(bad("holds no material with area"));
    }
    Ok(PlanarOutline {
        outline,
        cof: [0.0, 0.0],
        band,
    })
}
