//! The validated triangle mesh: closed, consistently oriented outwards, finite, of sensible
//! size, with volume.
//!
//! **Internal unit: metres.** Every coordinate, length, area and volume in this crate is in
//! metres (m, m^2, m^3), whatever the file's unit ([`Unit`]); the planar analysis is unit-free
//! and the physics check works in metres, so nothing converts twice.
//!
//! # Validation, in this order (each failure a [`MeshError`])
//!
//! 1. **Empty**: no triangles.
//! 2. **Too many faces**: more than [`Limits::max_triangles`] (2,000,000 by default; a binary
//!    STL is rejected from its header's count before anything is read, text formats from a
//!    line count before parsing).
//! 3. **Bad index / NaN**: a face naming a missing vertex, or a non-finite coordinate.
//! 4. **Welding**: vertices with bit-identical coordinates become one (STL stores every
//!    triangle's corners separately). Faces with a repeated vertex are dropped (a warning).
//! 5. **Absurd size**: the bounding-box diagonal outside [`Limits::min_diagonal`] (0.1 mm) ..
//!    [`Limits::max_diagonal`] (10 m): almost always the wrong [`Unit`].
//! 6. **Closed and oriented**: every edge must be traversed as often in one direction as in the
//!    other (for a manifold, exactly once each way). An edge of one face (or an odd number) is a
//!    hole: [`MeshError::NotClosed`], unless [`OpenMesh::UseHull`] asks for the convex hull
//!    instead (a warning; the default rejects, because the hull changes the centre of mass and
//!    the outlines of a non-convex part). An edge traversed twice the same way is a flipped face:
//!    [`MeshError::InconsistentOrientation`]. Edges shared by four faces (two solids touching
//!    along an edge) are accepted when balanced: the volume integrals only need a closed,
//!    oriented surface.
//! 7. **Inverted**: a consistently oriented surface with negative signed volume has all its
//!    normals pointing in; every face is flipped (warning [`MeshWarning::Flipped`]): unambiguous,
//!    so not worth an error.
//! 8. **Zero volume**: `|V| <= 1e-9 d^3` for the bounding-box diagonal `d`.
//!
//! Not checked: self-intersections (a self-intersecting closed surface still has well-defined
//! volume integrals, counting overlaps twice), and the normals stored in an STL file (the
//! winding decides, as the format specifies; many writers store zero normals).
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{shapes, Mesh};
//! let (v, t) = shapes::cuboid([0.02, 0.03, 0.04]);
//! let mesh = Mesh::new(v, t).unwrap();
//! assert_eq!(mesh.triangles().len(), 12);
//! assert!(mesh.warnings().is_empty());
//! ```

use crate::error::{MeshError, MeshWarning};
use std::collections::HashMap;

/// The unit of a mesh file's coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    /// Millimetres (most CAD exports).
    Mm,
    /// Metres.
    M,
    /// Inches.
    Inch,
}

impl Unit {
    /// Metres per unit.
    pub fn metres(self) -> f64 {
        match self {
            Unit::Mm => 1e-3,
            Unit::M => 1.0,
            Unit::Inch => 0.0254,
        }
    }

    /// Parse `mm`, `m` or `inch` (also `in`), as on a command line.
    pub fn parse(s: &str) -> Option<Unit> {
        match s.trim().to_ascii_lowercase().as_str() {
            "mm" => Some(Unit::Mm),
            "m" => Some(Unit::M),
            "inch" | "in" => Some(Unit::Inch),
            _ => None,
        }
    }
}

/// Size limits of accepted meshes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Most triangles accepted (2,000,000: poses and outlines of a 100,000-triangle mesh take
    /// tens of milliseconds, so this is about a second's work and some 100 MB).
    pub max_triangles: usize,
    /// Smallest bounding-box diagonal, metres (1e-4: 0.1 mm).
    pub min_diagonal: f64,
    /// Largest bounding-box diagonal, metres (10).
    pub max_diagonal: f64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_triangles: 2_000_000,
            min_diagonal: 1e-4,
            max_diagonal: 10.0,
        }
    }
}

/// What to do with a mesh that is not closed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OpenMesh {
    /// Reject it ([`MeshError::NotClosed`]). The default.
    #[default]
    Reject,
    /// Use its convex hull (warning [`MeshWarning::UsedHull`]).
    UseHull,
}

/// How to read and validate a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Options {
    /// Size limits.
    pub limits: Limits,
    /// Open meshes.
    pub open: OpenMesh,
}

/// A closed, outward-oriented triangle mesh, in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
    /// Source line of each triangle (text formats), for messages.
    lines: Option<Vec<usize>>,
    warnings: Vec<MeshWarning>,
}

/// Relative volume below which a mesh has none (of the bounding-box diagonal cubed).
const ZERO_VOLUME_REL: f64 = 1e-9;

impl Mesh {
    /// Validate a mesh given in metres with the default [`Options`].
    pub fn new(vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<Mesh, MeshError> {
        Mesh::build(vertices, triangles, None, &Options::default())
    }

    /// Validate a mesh given in metres.
    pub fn with_options(
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[u32; 3]>,
        options: &Options,
    ) -> Result<Mesh, MeshError> {
        Mesh::build(vertices, triangles, None, options)
    }

    /// The vertices, metres (welded, only those some triangle uses).
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// The triangles, counter-clockwise seen from outside.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// What was accepted but changed.
    pub fn warnings(&self) -> &[MeshWarning] {
        &self.warnings
    }

    /// The axis-aligned bounding box `(min, max)`, metres.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        bounds(&self.vertices)
    }

    /// The bounding-box diagonal, metres.
    pub fn diagonal(&self) -> f64 {
        let (lo, hi) = self.bounds();
        norm(sub(hi, lo))
    }

    /// The mesh with every vertex mapped by `f` (a rigid motion or a scaling; a reflection
    /// would turn it inside out and be flipped back, with a warning).
    pub fn transformed(&self, f: impl Fn([f64; 3]) -> [f64; 3]) -> Result<Mesh, MeshError> {
        let v = self.vertices.iter().map(|&p| f(p)).collect();
        Mesh::build(v, self.triangles.clone(), None, &Options::default())
    }

    /// Validate (see the module docs). `lines` gives each triangle's source line.
    pub(crate) fn build(
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[u32; 3]>,
        lines: Option<Vec<usize>>,
        options: &Options,
    ) -> Result<Mesh, MeshError> {
        let line = |f: usize| lines.as_ref().and_then(|l| l.get(f).copied());
        if triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        if triangles.len() > options.limits.max_triangles {
            return Err(MeshError::TooManyFaces {
                count: triangles.len(),
                limit: options.limits.max_triangles,
            });
        }
        for (face, t) in triangles.iter().enumerate() {
            for &i in t {
                let Some(p) = vertices.get(i as usize) else {
                    return Err(MeshError::BadIndex {
                        face,
                        vertex: i as usize,
                        vertices: vertices.len(),
                    });
                };
                if !p.iter().all(|c| c.is_finite()) {
                    return Err(MeshError::NonFinite {
                        face,
                        line: line(face),
                    });
                }
            }
        }
        // Weld bit-identical coordinates (+0.0 and -0.0 are one point) and keep only the
        // vertices in use, numbered in order of first use.
        let key = |p: [f64; 3]| p.map(|c| (c + 0.0).to_bits());
        let mut index: HashMap<[u64; 3], u32> = HashMap::with_capacity(triangles.len());
        let mut welded: Vec<[f64; 3]> = Vec::with_capacity(triangles.len() / 2 + 3);
        let mut tris = Vec::with_capacity(triangles.len());
        let mut kept_lines = lines.as_ref().map(|_| Vec::with_capacity(triangles.len()));
        let mut degenerate = 0;
        for (face, t) in triangles.iter().enumerate() {
            let w = t.map(|i| {
                let p = vertices[i as usize];
                *index.entry(key(p)).or_insert_with(|| {
                    welded.push(p);
                    (welded.len() - 1) as u32
                })
            });
            if w[0] == w[1] || w[1] == w[2] || w[2] == w[0] {
                degenerate += 1;
                continue;
            }
            tris.push(w);
            if let (Some(k), Some(l)) = (kept_lines.as_mut(), line(face)) {
                k.push(l);
            }
        }
        let mut warnings = Vec::new();
        if degenerate > 0 {
            warnings.push(MeshWarning::DegenerateDropped { count: degenerate });
        }
        if tris.is_empty() {
            return Err(MeshError::Empty);
        }
        // Only vertices of kept triangles (a dropped degenerate face may have added some).
        let (welded, tris) = compact(welded, tris);
        let (lo, hi) = bounds(&welded);
        let diagonal = norm(sub(hi, lo));
        let lim = &options.limits;
        if !(diagonal >= lim.min_diagonal && diagonal <= lim.max_diagonal) {
            return Err(MeshError::AbsurdSize {
                diagonal,
                min: lim.min_diagonal,
                max: lim.max_diagonal,
            });
        }
        let kl = |f: usize| kept_lines.as_ref().and_then(|l| l.get(f).copied());
        match edge_balance(&tris) {
            EdgeCheck::Ok => {}
            EdgeCheck::Open { edges, face } => {
                if options.open == OpenMesh::UseHull {
                    let mut hull = Mesh::hull_of(&welded)?;
                    warnings.push(MeshWarning::UsedHull {
                        boundary_edges: edges,
                    });
                    hull.warnings = warnings;
                    return Ok(hull);
                }
                return Err(MeshError::NotClosed {
                    boundary_edges: edges,
                    face,
                    line: kl(face),
                });
            }
            EdgeCheck::Inconsistent { edges, face } => {
                return Err(MeshError::InconsistentOrientation {
                    edges,
                    face,
                    line: kl(face),
                })
            }
        }
        let mut mesh = Mesh {
            vertices: welded,
            triangles: tris,
            lines: kept_lines,
            warnings,
        };
        let volume = crate::mass::signed_volume(&mesh);
        if volume.abs() <= ZERO_VOLUME_REL * diagonal.powi(3) {
            return Err(MeshError::ZeroVolume { volume, diagonal });
        }
        if volume < 0.0 {
            for t in &mut mesh.triangles {
                t.swap(1, 2);
            }
            mesh.warnings.push(MeshWarning::Flipped);
        }
        Ok(mesh)
    }

    /// The convex hull of some points as a mesh (parry3d's quickhull).
    fn hull_of(points: &[[f64; 3]]) -> Result<Mesh, MeshError> {
        let h = crate::hull::convex_hull_of(points)?;
        let v = h.vertices;
        let t = h.faces.into_iter().flat_map(|f| f.triangles).collect();
        Mesh::build(v, t, None, &Options::default())
    }
}

/// Drop unused vertices, renumbering in order of first use.
fn compact(vertices: Vec<[f64; 3]>, tris: Vec<[u32; 3]>) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut map = vec![u32::MAX; vertices.len()];
    let mut out = Vec::with_capacity(vertices.len());
    let tris = tris
        .into_iter()
        .map(|t| {
            t.map(|i| {
                let m = &mut map[i as usize];
                if *m == u32::MAX {
                    *m = out.len() as u32;
                    out.push(vertices[i as usize]);
                }
                *m
            })
        })
        .collect();
    (out, tris)
}

enum EdgeCheck {
    Ok,
    Open { edges: usize, face: usize },
    Inconsistent { edges: usize, face: usize },
}

/// Count, for every undirected edge, its traversals in each direction.
fn edge_balance(tris: &[[u32; 3]]) -> EdgeCheck {
    // key (min, max) -> (forward count, backward count, the first and the last face using it)
    type Uses = (u32, u32, usize, usize);
    let mut edges: HashMap<(u32, u32), Uses> = HashMap::with_capacity(tris.len() * 2);
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = edges.entry((a.min(b), a.max(b))).or_insert((0, 0, f, f));
            e.3 = f;
            if a < b {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
    }
    let (mut open, mut open_face) = (0, usize::MAX);
    // A flipped face has all three of its edges unbalanced, its neighbours one each: name the
    // face with the most.
    let mut bad = 0;
    let mut bad_faces: HashMap<usize, usize> = HashMap::new();
    for &(fw, bw, f, g) in edges.values() {
        if fw == bw {
            continue;
        }
        if (fw + bw) % 2 == 1 {
            open += 1;
            open_face = open_face.min(f);
        } else {
            bad += 1;
            *bad_faces.entry(f).or_default() += 1;
            if g != f {
                *bad_faces.entry(g).or_default() += 1;
            }
        }
    }
    if open > 0 {
        EdgeCheck::Open {
            edges: open,
            face: open_face,
        }
    } else if bad > 0 {
        let face = bad_faces
            .iter()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map_or(0, |(&f, _)| f);
        EdgeCheck::Inconsistent { edges: bad, face }
    } else {
        EdgeCheck::Ok
    }
}

pub(crate) fn bounds(v: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in v {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_to_metres() {
        assert_eq!(Unit::Mm.metres(), 0.001);
        assert_eq!(Unit::Inch.metres(), 0.0254);
        assert_eq!(Unit::parse(" INCH "), Some(Unit::Inch));
        assert_eq!(Unit::parse("ft"), None);
    }

    #[test]
    fn welding_joins_split_corners_and_drops_unused_vertices() {
        // A tetrahedron given STL-style: every face with its own three vertices, plus a stray.
        let p = [
            [0.0, 0.0, 0.0],
            [0.1, 0.0, 0.0],
            [0.0, 0.1, 0.0],
            [0.0, 0.0, 0.1],
        ];
        let faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let mut v = vec![[9.0, 9.0, 9.0]];
        let mut t = Vec::new();
        for f in faces {
            let b = v.len() as u32;
            v.extend(f.map(|i| p[i]));
            t.push([b, b + 1, b + 2]);
        }
        let m = Mesh::new(v, t).unwrap();
        assert_eq!(m.vertices().len(), 4);
        assert!(m.warnings().is_empty());
    }
}
