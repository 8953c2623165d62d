//! The convex hull of a part, its coplanar triangles merged into polygonal faces.
//!
//! The hull itself is parry3d's quickhull (`parry3d_f64::transformation::try_convex_hull`), on
//! slightly perturbed points (see [`JITTER_REL`] for why).
//! parry returns triangles; a flat face of the part (a box side, the base of a prism) comes
//! back as several coplanar triangles, and a resting pose is a whole flat face, so they are
//! merged here (parry has no such step): a flood fill over shared edges from a seed triangle,
//! taking a neighbour when its far vertex lies within [`COPLANAR_REL`] of the diagonal from the
//! **seed's** plane (comparing with the seed, not with the last triangle taken, keeps a finely
//! tessellated curved surface from merging into one face by small steps). A face's polygon is
//! the 2-D hull of its points (robust where the triangles' own boundary would pinch), and each
//! polygon edge knows the face across it (found geometrically: the face whose plane holds the
//! edge and turns least, which is where a part rolling over that edge lands).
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
    /// The corners, indices into [`Hull::vertices`], counter-clockwise seen from outside
    /// (the 2-D hull of the face's points: exactly collinear points dropped).
    pub polygon: Vec<usize>,
    /// The polygon's edges `(from, to, neighbour face)`, in order: across each edge, the face
    /// whose plane holds the edge and turns least from this one.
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

/// Relative size of the perturbation given to the points before parry's quickhull (1e-10 of
/// the diagonal, then 1e-9 and 1e-8 on the retries); see [`hull_triangles`].
pub const JITTER_REL: f64 = 1e-10;

/// Attempts at a valid hull, each with a new perturbation ten times larger.
const ATTEMPTS: u32 = 3;

/// A deterministic pseudo-random offset in `[-1, 1]^3` for point `i` (splitmix64).
fn jitter(i: usize, attempt: u32) -> [f64; 3] {
    let mut x = (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ 0xD1B5_4A32_D192_ED03
        ^ u64::from(attempt).wrapping_mul(0xA24B_AED4_963E_E407);
    [0; 3].map(|_| {
        x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = x;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    })
}

/// parry3d's quickhull of some points: vertices (the original coordinates) and
/// counter-clockwise triangles.
///
/// parry's quickhull, like most, breaks down on many coplanar or collinear points (exactly what
/// CAD parts are made of: a hex nut's flats subdivided along their edges came back as a
/// non-convex surface with the centre of mass outside it). So the points are moved first by a
/// deterministic pseudo-random [`JITTER_REL`] of the diagonal, far above parry's `100 EPSILON`
/// visibility threshold and far below [`COPLANAR_REL`]: quickhull then sees points in general
/// position, the hull is built on the original coordinates of the points it picks, and the
/// merge below takes the sub-tolerance creases out again. Even so quickhull sometimes folds a
/// flat face over itself (overlapping coplanar triangles), so the merged hull is checked
/// ([`convex_hull`]: convex at every edge, no two faces facing the same way, solid angles
/// summing to the sphere) and rebuilt with a larger perturbation when it fails; a panic inside
/// parry is caught and reported.
pub(crate) fn hull_triangles(
    points: &[[f64; 3]],
    attempt: u32,
) -> Result<crate::shapes::Solid, MeshError> {
    let (lo, hi) = crate::mesh::bounds(points);
    let j = JITTER_REL * 10f64.powi(attempt as i32) * norm(sub(hi, lo));
    let moved: Vec<Vector> = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let d = jitter(i, attempt);
            Vector::new(p[0] + j * d[0], p[1] + j * d[1], p[2] + j * d[2])
        })
        .collect();
    let key = |p: &Vector| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
    let back: HashMap<[u64; 3], usize> =
        moved.iter().enumerate().map(|(i, p)| (key(p), i)).collect();
    let hull = std::panic::catch_unwind(|| parry3d_f64::transformation::try_convex_hull(&moved))
        .map_err(|_| MeshError::Hull("parry3d's quickhull panicked".into()))?
        .map_err(|e| MeshError::Hull(e.to_string()))?;
    let (v, t) = hull;
    let mut out = Vec::with_capacity(v.len());
    for p in &v {
        let Some(&i) = back.get(&key(p)) else {
            return Err(MeshError::Hull(
                "parry3d's quickhull returned a point it was not given".into(),
            ));
        };
        out.push(points[i]);
    }
    Ok((out, t))
}

/// The convex hull of a validated mesh, with coplanar triangles merged.
pub fn convex_hull(mesh: &Mesh) -> Result<Hull, MeshError> {
    convex_hull_of(mesh.vertices())
}

/// The convex hull of some points (at least four, not coplanar).
pub(crate) fn convex_hull_of(points: &[[f64; 3]]) -> Result<Hull, MeshError> {
    let (lo, hi) = crate::mesh::bounds(points);
    let tol = COPLANAR_REL * norm(sub(hi, lo));
    let mut last = MeshError::Hull("no attempt".into());
    for attempt in 0..ATTEMPTS {
        match hull_triangles(points, attempt).and_then(|(v, t)| merge(v, t, tol)) {
            Ok(h) => match check(&h) {
                Ok(()) => return Ok(h),
                Err(e) => last = e,
            },
            Err(e) => last = e,
        }
    }
    Err(last)
}

/// Merge parry's triangles into flat faces.
fn merge(vertices: Vec<[f64; 3]>, tris: Vec<[u32; 3]>, tol: f64) -> Result<Hull, MeshError> {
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
    // Slivers: triangles of (nearly) collinear points, along an edge of the hull (quickhull
    // makes them from the collinear points the jitter separated) or in a finely divided curve.
    // Their normal means nothing: they never seed a face, join one when flat on its seed's
    // plane, and otherwise join a neighbour's face afterwards.
    let sliver: Vec<bool> = tris
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            let longest = norm(sub(b, a)).max(norm(sub(c, b))).max(norm(sub(a, c)));
            norm(cross(sub(b, a), sub(c, a))) <= tol * longest
        })
        .collect();
    let mut group = vec![usize::MAX; nt];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for seed in 0..nt {
        if group[seed] != usize::MAX || sliver[seed] {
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
                // A flat sliver is taken (and passed through: a finely divided circle's cap is
                // made of slivers), whatever its meaningless normal says.
                if flat && (sliver[u] || dot(tri_normal(&tu), n) > 0.0) {
                    group[u] = g;
                    members.push(u);
                }
            }
        }
        groups.push(members);
    }
    // Slivers join the face of a neighbour, in rounds (a sliver next to slivers only waits).
    loop {
        let mut changed = false;
        let mut left = false;
        for i in 0..nt {
            if group[i] != usize::MAX {
                continue;
            }
            let t = tris[i];
            let g = (0..3)
                .filter_map(|e| edge_of.get(&(t[(e + 1) % 3], t[e])))
                .map(|&u| group[u])
                .find(|&g| g != usize::MAX);
            match g {
                Some(g) => {
                    group[i] = g;
                    groups[g].push(i);
                    changed = true;
                }
                None => left = true,
            }
        }
        if !left {
            break;
        }
        if !changed {
            return Err(MeshError::Hull("the hull is made of slivers only".into()));
        }
    }
    // Convex at every edge of parry's triangles: the neighbour's far vertex lies below the
    // plane of this triangle's face (a closed surface that is locally convex is convex).
    let mut planes = Vec::with_capacity(groups.len());
    for members in &groups {
        let mut ns = [0.0; 3];
        for &m in members {
            let n = tri_normal(&tris[m]);
            ns = [ns[0] + n[0], ns[1] + n[1], ns[2] + n[2]];
        }
        let l = norm(ns);
        let normal = [ns[0] / l, ns[1] / l, ns[2] / l];
        let mut count = 0.0;
        let mut sum = 0.0;
        for &m in members {
            for &i in &tris[m] {
                sum += dot(normal, vertices[i as usize]);
                count += 1.0;
            }
        }
        planes.push((normal, sum / count));
    }
    for (i, t) in tris.iter().enumerate() {
        let (n, o) = planes[group[i]];
        for e in 0..3 {
            if let Some(&u) = edge_of.get(&(t[(e + 1) % 3], t[e])) {
                if tris[u]
                    .iter()
                    .any(|&k| dot(n, vertices[k as usize]) > o + 10.0 * tol)
                {
                    return Err(MeshError::Hull(format!(
                        "the hull is not convex between its faces {} and {}",
                        group[i], group[u]
                    )));
                }
            }
        }
    }
    // Which faces each vertex belongs to.
    let mut faces_of: Vec<Vec<usize>> = vec![Vec::new(); vertices.len()];
    for (g, members) in groups.iter().enumerate() {
        for &m in members {
            for &i in &tris[m] {
                let f = &mut faces_of[i as usize];
                if f.last() != Some(&g) && !f.contains(&g) {
                    f.push(g);
                }
            }
        }
    }
    let mut faces = Vec::with_capacity(groups.len());
    for (g, members) in groups.iter().enumerate() {
        let (normal, offset) = planes[g];
        // The polygon: the 2-D hull of the face's points in a frame (u, v) with u x v = normal,
        // so counter-clockwise there is counter-clockwise seen from outside.
        let (u, v) = frame(normal);
        let mut ids: Vec<usize> = members
            .iter()
            .flat_map(|&m| tris[m].map(|i| i as usize))
            .collect();
        ids.sort_unstable();
        ids.dedup();
        let pts: Vec<[f64; 2]> = ids
            .iter()
            .map(|&i| [dot(u, vertices[i]), dot(v, vertices[i])])
            .collect();
        let polygon: Vec<usize> = crate::geom2::convex_hull_indices(&pts)
            .into_iter()
            .map(|k| ids[k])
            .collect();
        if polygon.len() < 3 {
            return Err(MeshError::Hull(format!("hull face {g} has no area")));
        }
        // Across each polygon edge, the face turned least from this one among the faces whose
        // plane holds the edge (rotating about the edge, that face meets the table first).
        let mut boundary = Vec::with_capacity(polygon.len());
        let holds = |h: usize, a: usize, b: usize| {
            let (nh, oh) = planes[h];
            h != g
                && (dot(nh, vertices[a]) - oh).abs() <= 10.0 * tol
                && (dot(nh, vertices[b]) - oh).abs() <= 10.0 * tol
        };
        let least_turned = |it: &mut dyn Iterator<Item = usize>| {
            it.max_by(|&x, &y| dot(planes[x].0, normal).total_cmp(&dot(planes[y].0, normal)))
        };
        // The faces next to this one across parry's triangle edges, when the corners' own faces
        // do not hold the edge (slivers can take a face's points along an edge).
        let mut adjacent: Option<Vec<usize>> = None;
        for k in 0..polygon.len() {
            let (a, b) = (polygon[k], polygon[(k + 1) % polygon.len()]);
            let mut near = faces_of[a]
                .iter()
                .chain(&faces_of[b])
                .copied()
                .filter(|&h| holds(h, a, b));
            let mut best = least_turned(&mut near);
            if best.is_none() {
                let adj = adjacent.get_or_insert_with(|| {
                    let mut v: Vec<usize> = Vec::new();
                    for &m in members {
                        let t = tris[m];
                        for e in 0..3 {
                            if let Some(&u) = edge_of.get(&(t[(e + 1) % 3], t[e])) {
                                if group[u] != g {
                                    v.push(group[u]);
                                }
                            }
                        }
                    }
                    v.sort_unstable();
                    v.dedup();
                    v
                });
                best = least_turned(&mut adj.iter().copied().filter(|&h| holds(h, a, b)));
            }
            let Some(h) = best else {
                return Err(MeshError::Hull(format!(
                    "hull face {g} has no neighbour across its edge {a}-{b}"
                )));
            };
            boundary.push((a, b, h));
        }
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

/// An orthonormal pair `(u, v)` with `u x v = n`.
fn frame(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = cross(a, n);
    let l = norm(u);
    let u = [u[0] / l, u[1] / l, u[2] / l];
    (u, cross(n, u))
}

/// A valid convex hull (convexity at every edge is checked in [`merge`]): no two faces facing
/// the same way (a face split by a fold), and solid angles from an interior point summing to
/// `4 pi` (nothing covered twice).
fn check(hull: &Hull) -> Result<(), MeshError> {
    let (faces, vertices) = (&hull.faces, &hull.vertices);
    let mut normals: Vec<([f64; 3], usize)> = faces
        .iter()
        .enumerate()
        .map(|(i, f)| (f.normal, i))
        .collect();
    normals.sort_by(|a, b| a.0[0].total_cmp(&b.0[0]));
    for (i, a) in normals.iter().enumerate() {
        for b in &normals[i + 1..] {
            if b.0[0] - a.0[0] > 1e-9 {
                break;
            }
            if dot(a.0, b.0) > 1.0 - 1e-12 {
                return Err(MeshError::Hull(format!(
                    "the hull's faces {} and {} face the same way",
                    a.1, b.1
                )));
            }
        }
    }
    let n = vertices.len() as f64;
    let inner = vertices.iter().fold([0.0; 3], |s, v| {
        [s[0] + v[0] / n, s[1] + v[1] / n, s[2] + v[2] / n]
    });
    let total: f64 = faces
        .iter()
        .flat_map(|f| &f.triangles)
        .map(|t| crate::poses::solid_angle(t.map(|i| sub(vertices[i as usize], inner))))
        .sum();
    if (total / (4.0 * std::f64::consts::PI) - 1.0).abs() > 1e-9 {
        return Err(MeshError::Hull(format!(
            "the hull covers {:.6} of the sphere around an inner point",
            total / (4.0 * std::f64::consts::PI)
        )));
    }
    Ok(())
}
