//! Why a mesh was rejected, and what was accepted but changed.
//!
//! Every [`MeshError`] names the problem and, where it has one, the place: the 0-based face
//! (triangle) index, and for text formats (ASCII STL, OBJ) the 1-based line of the source where
//! that face starts. The `Display` text is the message meant for users.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{Mesh, MeshError, Unit};
//! let text = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex nan 1 0\n  endloop\n endfacet\nendsolid t\n";
//! let err = Mesh::from_stl(text.as_bytes(), Unit::Mm).unwrap_err();
//! assert!(matches!(err, MeshError::Stl { face: 0, line: Some(2), .. }), "{err}");
//! ```

use serde::Serialize;

/// ` (line N)` when the line is known.
fn at_line(line: &Option<usize>) -> String {
    match line {
        Some(l) => format!(" (line {l})"),
        None => String::new(),
    }
}

/// Why a mesh could not be read or used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Io {
        /// The path as given.
        path: String,
        /// The operating system's message.
        reason: String,
    },
    /// The path's extension is neither `.stl` nor `.obj`.
    #[error("{path}: unknown mesh format (expected a .stl or .obj file)")]
    UnknownFormat {
        /// The path as given.
        path: String,
    },
    /// The STL reader rejected the data at this face.
    #[error("STL: face {face}{}: {reason}", at_line(line))]
    Stl {
        /// 0-based index of the facet being read.
        face: usize,
        /// Line where that facet starts (ASCII STL only).
        line: Option<usize>,
        /// What is wrong.
        reason: String,
    },
    /// The OBJ reader rejected the data.
    #[error("OBJ{}: {reason}", at_line(line))]
    Obj {
        /// Line at which the reader stopped (for a face index out of bounds, the end of the
        /// object that holds it).
        line: Option<usize>,
        /// What is wrong.
        reason: String,
    },
    /// No triangles at all.
    #[error("the mesh is empty (no triangles)")]
    Empty,
    /// More triangles than [`Limits::max_triangles`](crate::Limits::max_triangles).
    #[error("the mesh has {count} triangles, more than the limit of {limit}")]
    TooManyFaces {
        /// Triangles in the input (as declared by a binary STL's header, or counted).
        count: usize,
        /// The limit in force.
        limit: usize,
    },
    /// A face refers to a vertex that does not exist (meshes built in code).
    #[error("face {face} refers to vertex {vertex}, but there are only {vertices} vertices")]
    BadIndex {
        /// 0-based face index.
        face: usize,
        /// The vertex index it holds.
        vertex: usize,
        /// Number of vertices.
        vertices: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("face {face}{} has a non-finite coordinate", at_line(line))]
    NonFinite {
        /// 0-based face index.
        face: usize,
        /// Source line of the face.
        line: Option<usize>,
    },
    /// Some edges belong to one face only (or to an odd number of faces): the surface has holes,
    /// so it bounds no volume.
    #[error("the mesh is not closed: {boundary_edges} edges are not shared by two faces (first at face {face}{})", at_line(line))]
    NotClosed {
        /// Number of such edges.
        boundary_edges: usize,
        /// A face with such an edge.
        face: usize,
        /// Its source line.
        line: Option<usize>,
    },
    /// Two faces traverse a shared edge in the same direction: their normals disagree (one of
    /// them is flipped), so the volume integrals are meaningless.
    #[error("the faces are inconsistently oriented: {edges} edges are traversed the same way by both of their faces (first at face {face}{}); the normals of some faces are flipped", at_line(line))]
    InconsistentOrientation {
        /// Number of such edges.
        edges: usize,
        /// A face with such an edge.
        face: usize,
        /// Its source line.
        line: Option<usize>,
    },
    /// The enclosed volume is zero (a flat or degenerate surface).
    #[error("the mesh encloses no volume ({volume:e} m^3 for a bounding box of diagonal {diagonal:e} m)")]
    ZeroVolume {
        /// Signed volume found, cubic metres.
        volume: f64,
        /// Bounding-box diagonal, metres.
        diagonal: f64,
    },
    /// The part's size (bounding-box diagonal, after the unit) is outside the accepted range:
    /// most often a wrong unit.
    #[error(
        "the part's size ({diagonal:e} m across) is outside {min:e}..{max:e} m: is the unit right?"
    )]
    AbsurdSize {
        /// Bounding-box diagonal, metres.
        diagonal: f64,
        /// Smallest accepted diagonal.
        min: f64,
        /// Largest accepted diagonal.
        max: f64,
    },
    /// A given centre of mass is not strictly inside the part's convex hull (the part could not
    /// rest on anything).
    #[error("the centre of mass ({x}, {y}, {z}) is not strictly inside the part's convex hull")]
    ComOutside {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
        /// z, metres.
        z: f64,
    },
    /// The convex hull could not be computed (parry3d's message).
    #[error("the convex hull failed: {0}")]
    Hull(String),
    /// A height band for the planar outline is empty, reversed or holds no material.
    #[error("the finger band {lo}..{hi} m {reason}")]
    BadBand {
        /// Lower height, metres.
        lo: f64,
        /// Upper height, metres.
        hi: f64,
        /// What is wrong.
        reason: String,
    },
}

/// Something about the input that was accepted but changed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MeshWarning {
    /// Every face was wound clockwise seen from outside (normals pointing in); all were flipped.
    Flipped,
    /// Faces with a repeated vertex (after welding equal coordinates) were dropped.
    DegenerateDropped {
        /// How many.
        count: usize,
    },
    /// The mesh was not closed and [`OpenMesh::UseHull`](crate::OpenMesh::UseHull) was asked
    /// for: its convex hull is used instead (volume, centre of mass and outlines are the hull's).
    UsedHull {
        /// Edges not shared by two faces.
        boundary_edges: usize,
    },
}

impl std::fmt::Display for MeshWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshWarning::Flipped => write!(
                f,
                "every face's normal pointed inwards; all faces were flipped"
            ),
            MeshWarning::DegenerateDropped { count } => write!(
                f,
                "{count} degenerate faces (a vertex repeated) were dropped"
            ),
            MeshWarning::UsedHull { boundary_edges } => write!(
                f,
                "the mesh is not closed ({boundary_edges} open edges): using its convex hull"
            ),
        }
    }
}
