//! The convex hull of a part, its coplanar triangles merged into polygonal faces.
//!
//! The hull itself is parry3d's quickhull (`parry3d_f64::transformation::try_convex_hull`).
//! parry returns triangles; a flat face of the part (a box side, the base of a prism) comes
//! back as several coplanar triangles, and a resting pose is a whole flat face, so they are
//! merged here (parry has no such step): a flood fill over shared edges from a seed triangle,
//! taking a neighbour when its far vertex lies within [`COPLANAR_REL`] of the diagonal from the
//! **seed's** plane (comparing with the seed, not with the last triangle taken, keeps a finely
//! tessellated curved surface from merging into one face by small steps). Each face keeps its
//! boundary as segments, each with the face on its other side, which is what rolling needs.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{hull::convex_hull, shapes, Mesh};
//! let (v, t) = shapes::cuboid([0.01, 0.02, 0.03]);
//! let hull = convex_hull(&Mesh::new(v, t).unwrap()).unwrap();
//! assert_eq!(hull.faces.len(), 6); // 12 triangles, merged in pairs
//! assert!(hull.faces.iter().all(|f| f.polygon.len() == 4));
//! ```

use crate::error::MeshError;
use crate::mesh::{cross, dot, norm, sub, Mesh};
use parry3d_f64::math::Vector;
use std::collections::HashMap;

/// Tolerance of coplanarity, relative to the part's diagonal (1e-7: f32 coordinates of an STL
/// file are good to about 6e-8 of their magnitude, so a flat face stored in f32 and rotated
/// still merges; a tessellated curve of 10^5 facets bends far more than this between facets).
pub const COPLANAR_REL: f64 = 1e-7;

/// One flat face of the hull.
#[derive(Clone, Debug, PartialEq)]
pub struct HullFace {
    /// Outward unit normal.
    pub normal: [f64; 3],
    /// Plane offset: `normal . x = offset` on the face.
    pub offset: f64,
    /// The corners, indices into [`Hull::vertices`], counter-clockwise seen from outside,
    /// collinear points dropped.
    pub polygon: Vec<usize>,
    /// The boundary as hull-triangle edges `(from, to, neighbour face)`, in order,
    /// counter-clockwise seen from outside (several segments may lie on one polygon side).
    pub boundary: Vec<(usize, usize, usize)>,
    /// The hull triangles making up the face.
    pub triangles: Vec<[u32; 3]>,
}

/// The convex hull with merged faces.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    /// Hull vertices, metres.
    pub vertices: Vec<[f64; 3]>,
    /// Flat faces.
    pub faces: Vec<HullFace>,
}

/// parry3d's quickhull of some points: vertices and counter-clockwise triangles.
pub(crate) fn hull_triangles(
    points: &[[f64; 3]],
) -> Result<(Vec<[f64; 3]>, Vec<[u32; 3]>), MeshError> {
    let pts: Vec<Vector> = points
        .iter()
        .map(|p| Vector::new(p[0], p[1], p[2]))
        .collect();
    // parry panics on some degenerate inputs in debug builds' asserts; its `try_` entry point
    // returns errors for the ones it knows, so only those are mapped.
    let (v, t) = parry3d_f64::transformation::try_convex_hull(&pts)
        .map_err(|e| MeshError::Hull(e.to_string()))?;
    Ok((v.iter().map(|p| [p.x, p.y, p.z]).collect(), t))
}

/// The convex hull of a validated mesh, with coplanar triangles merged.
pub fn convex_hull(mesh: &Mesh) -> Result<Hull, MeshError> {
    let (vertices, tris) = hull_triangles(mesh.vertices())?;
    let diag = mesh.diagonal();
    let tol = COPLANAR_REL * diag;
    let nt = tris.len();
    // Directed edge -> triangle.
    let mut edge_of: HashMap<(u32, u32), usize> = HashMap::with_capacity(3 * nt);
    for (i, t) in tris.iter().enumerate() {
        for k in 0..3 {
            edge_of.insert((t[k], t[(k + 1) % 3]), i);
        }
    }
    let tri_normal = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        cross(sub(b, a), sub(c, a))
    };
    let mut group = vec![usize::MAX; nt];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for seed in 0..nt {
        if group[seed] != usize::MAX {
            continue;
        }
        let g = groups.len();
        let n = tri_normal(&tris[seed]);
        let nn = norm(n);
        let n = [n[0] / nn, n[1] / nn, n[2] / nn];
        let o = dot(n, vertices[tris[seed][0] as usize]);
        let mut members = vec![seed];
        group[seed] = g;
        let mut k = 0;
        while k < members.len() {
            let t = tris[members[k]];
            k += 1;
            for e in 0..3 {
                let Some(&u) = edge_of.get(&(t[(e + 1) % 3], t[e])) else {
                    continue;
                };
                if group[u] != usize::MAX {
                    continue;
                }
                let tu = tris[u];
                let flat = tu
                    .iter()
                    .all(|&i| (dot(n, vertices[i as usize]) - o).abs() <= tol);
                if flat && dot(tri_normal(&tu), n) > 0.0 {
                    group[u] = g;
                    members.push(u);
                }
            }
        }
        groups.push(members);
    }
    let mut faces = Vec::with_capacity(groups.len());
    for (g, members) in groups.iter().enumerate() {
        let mut ns = [0.0; 3];
        for &m in members {
            let n = tri_normal(&tris[m]);
            ns = [ns[0] + n[0], ns[1] + n[1], ns[2] + n[2]];
        }
        let l = norm(ns);
        let normal = [ns[0] / l, ns[1] / l, ns[2] / l];
        // Boundary: edges whose twin belongs to another face.
        let mut next: HashMap<usize, (usize, usize)> = HashMap::new();
        for &m in members {
            let t = tris[m];
            for e in 0..3 {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                let other = edge_of.get(&(b, a)).map(|&u| group[u]).unwrap_or(g);
                if other != g {
                    next.insert(a as usize, (b as usize, other));
                }
            }
        }
        let Some(&start) = next.keys().min() else {
            return Err(MeshError::Hull(format!("hull face {g} has no boundary")));
        };
        let mut boundary = Vec::with_capacity(next.len());
        let mut a = start;
        while let Some(&(b, other)) = next.get(&a) {
            boundary.push((a, b, other));
            a = b;
            if a == start || boundary.len() > next.len() {
                break;
            }
        }
        if a != start || boundary.len() != next.len() {
            return Err(MeshError::Hull(format!(
                "hull face {g}'s boundary is not one loop"
            )));
        }
        let offset = boundary
            .iter()
            .map(|&(a, _, _)| dot(normal, vertices[a]))
            .sum::<f64>()
            / boundary.len() as f64;
        let polygon = drop_collinear(&vertices, &boundary, tol);
        faces.push(HullFace {
            normal,
            offset,
            polygon,
            boundary,
            triangles: members.iter().map(|&m| tris[m]).collect(),
        });
    }
    Ok(Hull { vertices, faces })
}

/// The loop's corners: vertices where the boundary turns by more than `tol` (distance of the
/// vertex from the line through its neighbours on the loop).
fn drop_collinear(v: &[[f64; 3]], boundary: &[(usize, usize, usize)], tol: f64) -> Vec<usize> {
    let mut pts: Vec<usize> = boundary.iter().map(|b| b.0).collect();
    loop {
        let n = pts.len();
        if n <= 3 {
            return pts;
        }
        let mut removed = false;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let (p, q, r) = (v[pts[(i + n - 1) % n]], v[pts[i]], v[pts[(i + 1) % n]]);
            let pr = sub(r, p);
            let dist = norm(cross(pr, sub(q, p))) / norm(pr);
            // Remove at most every other vertex per pass, so a run of collinear points is
            // judged against real corners.
            if dist <= tol && !removed {
                removed = true;
                continue;
            }
            out.push(pts[i]);
        }
        if !removed {
            return pts;
        }
        pts = out;
    }
}
