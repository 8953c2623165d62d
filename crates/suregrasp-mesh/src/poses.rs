//! Stable resting poses and their probabilities from a random drop.
//!
//! A rigid part on a flat table rests on a face of its convex hull (the table only touches the
//! hull). Resting on hull face `f`, gravity acts through the centre of mass `c`; the table's
//! reactions, all inside the face, can balance it only if the vertical through `c` meets the
//! face. So `f` is a **stable pose** when the projection `p` of `c` onto `f`'s plane lies
//! **strictly** inside the face polygon; the **stability margin** is the distance from `p` to
//! the polygon's boundary (how far the centre of mass can move, or the part be tilted times its
//! height, before it tips). A projection on the boundary (margin within [`STABLE_REL`] of the
//! diagonal) is neutral and counted as unstable.
//!
//! # The probability estimator (quasi-static)
//!
//! Drop the part in a uniformly random orientation and let it settle without bouncing or
//! sliding energy to spare. The first hull face the table meets is the face hit by the ray from
//! `c` straight down (in the part's frame, a uniformly random direction), so face `f` is met
//! first with probability `Omega_f / 4 pi`, `Omega_f` being the solid angle `f` subtends from `c`
//! (a sum over the face's triangles, Van Oosterom and Strackee's formula; all faces together
//! give `4 pi` because `c` is inside the hull). A stable face keeps its share. An unstable face
//! passes its share on to where the part **rolls**:
//!
//! * Resting on unstable `f`, `p` lies outside the polygon. The part turns about the edge whose
//!   line `p` lies farthest beyond (largest signed distance outside; ties: the edge nearest to
//!   `p`). When the point of the polygon nearest to `p` is inside an edge, this is that edge
//!   (for a convex polygon the largest edge-line distance is the distance to the polygon then);
//!   when it is a corner, it is the corner's edge that `c` overhangs more.
//! * Turning about an edge of a convex hull, the next face to meet the table is the hull face on
//!   the other side of that edge, so the part lands on that neighbour, and continues from there
//!   if it is unstable too.
//! * Each roll lowers the centre of mass (`c` overhangs the pivot, so turning about it lowers
//!   `c` until the neighbour lands), so no face is visited twice and every chain ends on a
//!   stable face.
//!
//! A pose's [`Pose::probability`] is the sum of the shares of the faces whose chains end on it.
//! This is the standard first estimate (e.g. Wiegley, Goldberg, Peshkin and Brokowski 1996; Moll
//! and Erdmann 2002). It ignores dynamics: a real drop carries kinetic energy past shallow
//! poses (so large, low faces gain in practice), bounces, and a part that starts on a corner can
//! fall either way; `suregrasp-sim`'s drop statistics measure the difference.
//!
//! # The pose's frame (the table frame)
//!
//! [`Pose::apply`] maps a point of the mesh to the table: `R p + t`, `R` the smallest rotation
//! taking the face's outward normal to straight down, `t` putting the face on the table
//! (`z = 0`) and the centre of mass above the origin. The footprint, outlines and the centre of
//! friction are in this frame (metres, counter-clockwise seen from above). The rotation about
//! the vertical is arbitrary (the smallest rotation's), as for a part on a table.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{mass_properties, shapes, stable_poses, Mesh};
//! let (v, t) = shapes::cuboid([0.01, 0.01, 0.01]);
//! let cube = Mesh::new(v, t).unwrap();
//! let poses = stable_poses(&cube, mass_properties(&cube).centre_of_mass).unwrap();
//! assert_eq!(poses.len(), 6);
//! assert!(poses.iter().all(|p| (p.probability - 1.0 / 6.0).abs() < 1e-12));
//! assert!(poses.iter().all(|p| (p.margin - 0.005).abs() < 1e-12));
//! ```

use crate::error::MeshError;
use crate::geom2::{self, edge_distance, segment_distance};
use crate::hull::{convex_hull, Hull};
use crate::mesh::{cross, dot, norm, sub, Mesh};

/// A face is stable when the centre of mass's projection lies more than this (relative to the
/// diagonal) inside it (1e-7, [`COPLANAR_REL`](crate::hull::COPLANAR_REL)'s scale).
pub const STABLE_REL: f64 = 1e-7;

/// One way the part can rest on the table.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Pose {
    /// Index of the hull face it rests on ([`Analysis::hull`]).
    pub face: usize,
    /// That face's outward normal in the mesh frame (it points down in this pose).
    pub normal: [f64; 3],
    /// The rotation from the mesh frame to the table frame (row-major).
    pub rotation: [[f64; 3]; 3],
    /// The translation after the rotation: the face at `z = 0`, the centre of mass above the
    /// origin.
    pub translation: [f64; 3],
    /// The face on the table: the footprint polygon, table frame, counter-clockwise from above.
    pub footprint: Vec<[f64; 2]>,
    /// Height of the centre of mass above the table, metres.
    pub com_height: f64,
    /// Height of the part's highest point, metres.
    pub top: f64,
    /// Distance from the centre of mass's projection (the origin) to the footprint's boundary.
    pub margin: f64,
    /// The face's own share of the drops: its solid angle from the centre of mass over `4 pi`.
    pub own_share: f64,
    /// The estimated probability of resting in this pose: its own share plus the shares of
    /// the unstable faces that roll onto it.
    pub probability: f64,
}

impl Pose {
    /// Map a mesh point to the table frame.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        [0, 1, 2].map(|i| dot(r[i], p) + self.translation[i])
    }

    /// The default finger band: from the table (`z = 0`; for a solid, the same outline as
    /// "just above the table") to the part's top.
    pub fn default_band(&self) -> (f64, f64) {
        (0.0, self.top)
    }

    /// The rotation as a unit quaternion `[x, y, z, w]` (for rapier and renderers).
    pub fn quaternion(&self) -> [f64; 4] {
        quaternion(&self.rotation)
    }
}

/// Where each hull face's drops end.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The hull with merged faces.
    pub hull: Hull,
    /// The stable poses, most probable first (ties: lower face index).
    pub poses: Vec<Pose>,
    /// For each hull face: its solid-angle share and the index in `poses` where it ends.
    pub fate: Vec<(f64, usize)>,
}

/// The stable poses of a part with centre of mass `com` (metres, mesh frame), most probable
/// first. See the module docs for the rules and the estimator.
pub fn stable_poses(mesh: &Mesh, com: [f64; 3]) -> Result<Vec<Pose>, MeshError> {
    Ok(analyse(mesh, com)?.poses)
}

/// The hull, the stable poses and every face's fate.
pub fn analyse(mesh: &Mesh, com: [f64; 3]) -> Result<Analysis, MeshError> {
    let diag = mesh.diagonal();
    if !com.iter().all(|c| c.is_finite()) {
        return Err(com_outside(com));
    }
    let hull = convex_hull(mesh)?;
    let tol = STABLE_REL * diag;
    if hull
        .faces
        .iter()
        .any(|f| dot(f.normal, com) > f.offset - tol)
    {
        return Err(com_outside(com));
    }
    let top_of = |r: &[[f64; 3]; 3]| {
        hull.vertices
            .iter()
            .map(|&v| dot(r[2], v))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    struct FaceInfo {
        share: f64,
        margin: f64,
        next: usize,
    }
    let mut info = Vec::with_capacity(hull.faces.len());
    let mut placed = Vec::with_capacity(hull.faces.len());
    for f in &hull.faces {
        let share = f
            .triangles
            .iter()
            .map(|t| solid_angle(t.map(|i| sub(hull.vertices[i as usize], com))))
            .sum::<f64>()
            / (4.0 * std::f64::consts::PI);
        let r = rotation_to_down(f.normal);
        let rc = [0, 1, 2].map(|i| dot(r[i], com));
        let t = [-rc[0], -rc[1], f.offset];
        let to2 = |i: usize| {
            let v = hull.vertices[i];
            [dot(r[0], v) + t[0], dot(r[1], v) + t[1]]
        };
        // Counter-clockwise seen from outside is clockwise seen from above: reverse.
        let footprint: Vec<[f64; 2]> = f.polygon.iter().rev().map(|&i| to2(i)).collect();
        let margin = geom2::inside_margin(&footprint, [0.0, 0.0]);
        let mut next = usize::MAX;
        if margin <= tol {
            // Segments seen from above run from `to` to `from`.
            let segs: Vec<([f64; 2], [f64; 2], usize)> = f
                .boundary
                .iter()
                .map(|&(a, b, g)| (to2(b), to2(a), g))
                .collect();
            let d: Vec<f64> = segs
                .iter()
                .map(|s| edge_distance(s.0, s.1, [0.0, 0.0]))
                .collect();
            let best = d.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            next = segs
                .iter()
                .zip(&d)
                .filter(|(_, &di)| di >= best - tol)
                .map(|(s, _)| (segment_distance(s.0, s.1, [0.0, 0.0]), s.2))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|x| x.1)
                .unwrap_or(usize::MAX);
        }
        info.push(FaceInfo {
            share,
            margin,
            next,
        });
        placed.push((r, t, footprint));
    }
    // Follow each face's rolls to a stable face (memoised; a chain longer than the number of
    // faces would be a cycle, which the lowering argument excludes).
    let n = hull.faces.len();
    let mut end = vec![usize::MAX; n];
    for f0 in 0..n {
        let mut path = Vec::new();
        let mut f = f0;
        while end[f] == usize::MAX && info[f].margin <= tol {
            path.push(f);
            f = info[f].next;
            if f >= n || path.len() > n {
                return Err(MeshError::Hull(format!(
                    "rolling from hull face {f0} does not end on a stable face"
                )));
            }
        }
        let e = if end[f] != usize::MAX { end[f] } else { f };
        end[f] = e;
        for p in path {
            end[p] = e;
        }
    }
    let mut prob = vec![0.0; n];
    for f in 0..n {
        prob[end[f]] += info[f].share;
    }
    let mut order: Vec<usize> = (0..n).filter(|&f| info[f].margin > tol).collect();
    order.sort_by(|&a, &b| prob[b].total_cmp(&prob[a]).then(a.cmp(&b)));
    let mut index = vec![usize::MAX; n];
    let mut poses = Vec::with_capacity(order.len());
    for (k, &f) in order.iter().enumerate() {
        index[f] = k;
        let (r, t, footprint) = placed[f].clone();
        poses.push(Pose {
            face: f,
            normal: hull.faces[f].normal,
            rotation: r,
            translation: t,
            footprint,
            com_height: f_height(&hull, f, com),
            top: top_of(&r) + t[2],
            margin: info[f].margin,
            own_share: info[f].share,
            probability: prob[f],
        });
    }
    let fate = (0..n).map(|f| (info[f].share, index[end[f]])).collect();
    Ok(Analysis { hull, poses, fate })
}

fn f_height(hull: &Hull, f: usize, com: [f64; 3]) -> f64 {
    hull.faces[f].offset - dot(hull.faces[f].normal, com)
}

fn com_outside(c: [f64; 3]) -> MeshError {
    MeshError::ComOutside {
        x: c[0],
        y: c[1],
        z: c[2],
    }
}

/// Solid angle of the triangle `(a, b, c)` seen from the origin (Van Oosterom and Strackee
/// 1983), positive when it is counter-clockwise seen from the origin's outside.
pub(crate) fn solid_angle([a, b, c]: [[f64; 3]; 3]) -> f64 {
    let (la, lb, lc) = (norm(a), norm(b), norm(c));
    let num = dot(a, cross(b, c));
    let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    2.0 * num.atan2(den)
}

/// The smallest rotation taking the unit vector `n` to `(0, 0, -1)` (Rodrigues' formula).
pub(crate) fn rotation_to_down(n: [f64; 3]) -> [[f64; 3]; 3] {
    let down = [0.0, 0.0, -1.0];
    let v = cross(n, down);
    let c = dot(n, down);
    let s2 = dot(v, v);
    if s2 < 1e-24 {
        return if c > 0.0 {
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        } else {
            [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
        };
    }
    let k = (1.0 - c) / s2;
    let vx = [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let vv: f64 = (0..3).map(|m| vx[i][m] * vx[m][j]).sum();
            r[i][j] = f64::from(u8::from(i == j)) + vx[i][j] + k * vv;
        }
    }
    r
}

/// A rotation matrix as a unit quaternion `[x, y, z, w]` (Shepperd's method).
pub(crate) fn quaternion(m: &[[f64; 3]; 3]) -> [f64; 4] {
    let tr = m[0][0] + m[1][1] + m[2][2];
    let q = if tr > 0.0 {
        let s = (tr + 1.0).sqrt() * 2.0;
        [
            (m[2][1] - m[1][2]) / s,
            (m[0][2] - m[2][0]) / s,
            (m[1][0] - m[0][1]) / s,
            0.25 * s,
        ]
    } else if m[0][0] > m[1][1] && m[0][0] > m[2][2] {
        let s = (1.0 + m[0][0] - m[1][1] - m[2][2]).sqrt() * 2.0;
        [
            0.25 * s,
            (m[0][1] + m[1][0]) / s,
            (m[0][2] + m[2][0]) / s,
            (m[2][1] - m[1][2]) / s,
        ]
    } else if m[1][1] > m[2][2] {
        let s = (1.0 + m[1][1] - m[0][0] - m[2][2]).sqrt() * 2.0;
        [
            (m[0][1] + m[1][0]) / s,
            0.25 * s,
            (m[1][2] + m[2][1]) / s,
            (m[0][2] - m[2][0]) / s,
        ]
    } else {
        let s = (1.0 + m[2][2] - m[0][0] - m[1][1]).sqrt() * 2.0;
        [
            (m[0][2] + m[2][0]) / s,
            (m[1][2] + m[2][1]) / s,
            0.25 * s,
            (m[1][0] - m[0][1]) / s,
        ]
    };
    let l = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    q.map(|x| x / l)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_to_down_takes_the_normal_down_and_is_a_rotation() {
        for n in [
            [0.0, 0.0, -1.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            [0.6, 0.0, 0.8],
            [0.48, -0.6, 0.64],
        ] {
            let r = rotation_to_down(n);
            let d = [0, 1, 2].map(|i| dot(r[i], n));
            assert!(norm(sub(d, [0.0, 0.0, -1.0])) < 1e-12, "{n:?} -> {d:?}");
            let det = dot(r[0], cross(r[1], r[2]));
            assert!((det - 1.0).abs() < 1e-12);
            // The quaternion rotates the same way.
            let [x, y, z, w] = quaternion(&r);
            let qv = [x, y, z];
            let t = cross(qv, n).map(|c| 2.0 * c);
            let rn = [0, 1, 2].map(|i| n[i] + w * t[i] + cross(qv, t)[i]);
            assert!(norm(sub(rn, d)) < 1e-12);
        }
    }

    #[test]
    fn an_octant_subtends_an_eighth_of_the_sphere() {
        let om = solid_angle([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        assert!((om - std::f64::consts::PI / 2.0).abs() < 1e-12);
    }
}
