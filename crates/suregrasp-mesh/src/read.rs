//! Reading meshes: STL (binary and ASCII, through `stl_io`) and Wavefront OBJ (through `tobj`),
//! from a reader or a path, in a given [`Unit`]; the result is validated ([`crate::mesh`]).
//!
//! What is done here beyond calling the crates, and why:
//!
//! * **Binary or ASCII.** stl_io takes any file starting with `solid ` for ASCII, but many CAD
//!   programs write binary files whose 80-byte header starts with `solid`. A file whose length
//!   is exactly `84 + 50 n` for the `n` in its header is read as binary (its header is blanked
//!   in a copy so stl_io agrees); an ASCII file whose first line is a bare `solid` (no name),
//!   which stl_io refuses, has that line read as `solid _`.
//! * **Limits before parsing.** A binary STL's face count comes from its header, so an absurd
//!   one is rejected before anything is read; for ASCII STL and OBJ the `facet` / `f` lines are
//!   counted first (a fast scan), so a text file with millions of faces is not parsed.
//! * **Where.** stl_io and tobj report what is wrong but not where. Errors name the facet being
//!   read (stl_io yields one triangle at a time) and, for ASCII STL, the line where that facet
//!   starts (the scan above); tobj stops at the offending line, so the reader's position gives
//!   the line. Validation errors found later (an open edge, a flipped face) carry the line of the
//!   face's `facet` or `f` statement too.
//! * **OBJ polygons** are read untriangulated and fanned here (tobj's own triangulation is a
//!   fan too, but then a triangle's `f` line would be lost). Non-convex polygon faces are fanned
//!   wrongly by both; OBJ materials, normals and texture coordinates are ignored, `mtllib` is not
//!   followed (nothing but the given bytes is read).
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{Mesh, Unit};
//! let obj = "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
//! let m = Mesh::from_obj(obj.as_bytes(), Unit::Mm).unwrap();
//! assert_eq!(m.vertices().len(), 4);
//! assert_eq!(m.bounds().1, [0.01, 0.01, 0.01]);
//! // Every problem names its place: here the face on line 5 of an open mesh.
//! let open = "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
//! let err = Mesh::from_obj(open.as_bytes(), Unit::Mm).unwrap_err();
//! assert!(err.to_string().contains("not closed"), "{err}");
//! ```

use crate::error::MeshError;
use crate::mesh::{Mesh, Options, Unit};
use std::io::{Cursor, Read};
use std::path::Path;

impl Mesh {
    /// Read an STL file (binary or ASCII) whose coordinates are in `unit`.
    pub fn from_stl<R: Read>(reader: R, unit: Unit) -> Result<Mesh, MeshError> {
        Mesh::from_stl_with(reader, unit, &Options::default())
    }

    /// [`Mesh::from_stl`] with explicit limits and open-mesh policy.
    pub fn from_stl_with<R: Read>(
        mut reader: R,
        unit: Unit,
        options: &Options,
    ) -> Result<Mesh, MeshError> {
        let mut bytes = Vec::new();
        reader.read_to_end(&mut bytes).map_err(|e| MeshError::Io {
            path: "<reader>".into(),
            reason: e.to_string(),
        })?;
        parse_stl(&bytes, unit, options)
    }

    /// Read a Wavefront OBJ file whose coordinates are in `unit`.
    pub fn from_obj<R: Read>(reader: R, unit: Unit) -> Result<Mesh, MeshError> {
        Mesh::from_obj_with(reader, unit, &Options::default())
    }

    /// [`Mesh::from_obj`] with explicit limits and open-mesh policy.
    pub fn from_obj_with<R: Read>(
        mut reader: R,
        unit: Unit,
        options: &Options,
    ) -> Result<Mesh, MeshError> {
        let mut bytes = Vec::new();
        reader.read_to_end(&mut bytes).map_err(|e| MeshError::Io {
            path: "<reader>".into(),
            reason: e.to_string(),
        })?;
        parse_obj(&bytes, unit, options)
    }

    /// Read a `.stl` or `.obj` file (by its extension, any case).
    pub fn read(path: impl AsRef<Path>, unit: Unit) -> Result<Mesh, MeshError> {
        Mesh::read_with(path, unit, &Options::default())
    }

    /// [`Mesh::read`] with explicit limits and open-mesh policy.
    pub fn read_with(
        path: impl AsRef<Path>,
        unit: Unit,
        options: &Options,
    ) -> Result<Mesh, MeshError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        let parse = match ext.as_deref() {
            Some("stl") => parse_stl,
            Some("obj") => parse_obj,
            _ => return Err(MeshError::UnknownFormat { path: shown }),
        };
        let bytes = std::fs::read(path).map_err(|e| MeshError::Io {
            path: shown,
            reason: e.to_string(),
        })?;
        parse(&bytes, unit, options)
    }
}

/// 1-based line numbers of the lines whose first token is `keyword`.
fn keyword_lines(bytes: &[u8], keyword: &[u8]) -> Vec<usize> {
    bytes
        .split(|&b| b == b'\n')
        .enumerate()
        .filter(|(_, l)| {
            let l = l.trim_ascii_start();
            l.starts_with(keyword) && l.get(keyword.len()).is_none_or(|c| c.is_ascii_whitespace())
        })
        .map(|(i, _)| i + 1)
        .collect()
}

fn parse_stl(bytes: &[u8], unit: Unit, options: &Options) -> Result<Mesh, MeshError> {
    if bytes.is_empty() {
        return Err(MeshError::Empty);
    }
    let header_count = (bytes.len() >= 84)
        .then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize);
    let exact_binary = header_count.is_some_and(|n| 84 + 50 * n as u128 == bytes.len() as u128);
    let first_line_end = bytes
        .iter()
        .position(|&b| b == b'\n')
        .unwrap_or(bytes.len());
    let first = bytes[..first_line_end].trim_ascii();
    let ascii = first.starts_with(b"solid") && (first.len() == 5 || first[5].is_ascii_whitespace());
    let k = unit.metres();
    let mut vertices = Vec::new();
    let mut lines = None;
    let faces = if exact_binary || (!ascii && header_count.is_some()) {
        let n = header_count.unwrap_or(0);
        if n > options.limits.max_triangles {
            return Err(MeshError::TooManyFaces {
                count: n,
                limit: options.limits.max_triangles,
            });
        }
        let mut data = bytes.to_vec();
        data[..5].copy_from_slice(b"     ");
        read_triangles(Cursor::new(data), None, &mut vertices, k)?
    } else if ascii {
        let facet_lines = keyword_lines(bytes, b"facet");
        if facet_lines.len() > options.limits.max_triangles {
            return Err(MeshError::TooManyFaces {
                count: facet_lines.len(),
                limit: options.limits.max_triangles,
            });
        }
        let mut data = Vec::with_capacity(bytes.len() + 8);
        data.extend_from_slice(b"solid _");
        data.extend_from_slice(&bytes[first_line_end..]);
        let n = read_triangles(Cursor::new(data), Some(&facet_lines), &mut vertices, k)?;
        lines = Some(facet_lines);
        n
    } else {
        return Err(MeshError::Stl {
            face: 0,
            line: None,
            reason: "neither ASCII STL (first line `solid ...`) nor binary STL (84-byte header)"
                .into(),
        });
    };
    let triangles = (0..faces as u32)
        .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
        .collect();
    Mesh::build(vertices, triangles, lines, options)
}

/// Read stl_io's triangles into `vertices` (three per face, scaled by `k`); the face count.
fn read_triangles(
    mut data: Cursor<Vec<u8>>,
    facet_lines: Option<&[usize]>,
    vertices: &mut Vec<[f64; 3]>,
    k: f64,
) -> Result<usize, MeshError> {
    let line = |face: usize| {
        facet_lines.map(|l| {
            l.get(face)
                .copied()
                .unwrap_or_else(|| l.last().map_or(1, |&x| x + 7))
        })
    };
    let reader = stl_io::create_stl_reader(&mut data).map_err(|e| MeshError::Stl {
        face: 0,
        line: line(0),
        reason: e.to_string(),
    })?;
    let mut n = 0;
    for (face, t) in reader.enumerate() {
        let t = t.map_err(|e| MeshError::Stl {
            face,
            line: line(face),
            reason: if e.kind() == std::io::ErrorKind::UnexpectedEof {
                format!("the file ends inside this face ({e})")
            } else {
                e.to_string()
            },
        })?;
        for v in t.vertices {
            let p = v.0.map(|c| f64::from(c) * k);
            if !p.iter().all(|c| c.is_finite()) {
                return Err(MeshError::NonFinite {
                    face,
                    line: line(face),
                });
            }
            vertices.push(p);
        }
        n += 1;
    }
    Ok(n)
}

fn parse_obj(bytes: &[u8], unit: Unit, options: &Options) -> Result<Mesh, MeshError> {
    if let Err(e) = std::str::from_utf8(bytes) {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        return Err(MeshError::Obj {
            line: Some(line),
            reason: "not UTF-8 text".into(),
        });
    }
    let f_lines = keyword_lines(bytes, b"f");
    if f_lines.is_empty() {
        return Err(MeshError::Empty);
    }
    if f_lines.len() > options.limits.max_triangles {
        return Err(MeshError::TooManyFaces {
            count: f_lines.len(),
            limit: options.limits.max_triangles,
        });
    }
    let mut cur = Cursor::new(bytes);
    let load = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let models = match tobj::load_obj_buf(&mut cur, &load, |_| Err(tobj::LoadError::OpenFileFailed))
    {
        Ok((models, _materials)) => models,
        Err(e) => {
            // tobj consumed the offending line (through its newline).
            let pos = (cur.position() as usize).min(bytes.len());
            let newlines = bytes[..pos].iter().filter(|&&b| b == b'\n').count();
            let line = if pos > 0 && bytes[pos - 1] == b'\n' {
                newlines
            } else {
                newlines + 1
            };
            return Err(MeshError::Obj {
                line: Some(line.max(1)),
                reason: e.to_string(),
            });
        }
    };
    let k = unit.metres();
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut tri_face: Vec<usize> = Vec::new();
    let mut face = 0;
    for m in &models {
        let mesh = &m.mesh;
        let base = vertices.len() as u32;
        vertices.extend(
            mesh.positions
                .chunks_exact(3)
                .map(|p| [p[0] * k, p[1] * k, p[2] * k]),
        );
        let mut at = 0;
        let arities: Vec<usize> = if mesh.face_arities.is_empty() {
            vec![3; mesh.indices.len() / 3]
        } else {
            mesh.face_arities.iter().map(|&a| a as usize).collect()
        };
        for a in arities {
            let idx = &mesh.indices[at..(at + a).min(mesh.indices.len())];
            at += a;
            for j in 1..idx.len().saturating_sub(1) {
                triangles.push([idx[0] + base, idx[j] + base, idx[j + 1] + base]);
                tri_face.push(face);
            }
            face += 1;
        }
    }
    // Lines per triangle, when tobj's faces line up with the file's `f` statements.
    let lines = (face == f_lines.len()).then(|| tri_face.iter().map(|&f| f_lines[f]).collect());
    Mesh::build(vertices, triangles, lines, options)
}
