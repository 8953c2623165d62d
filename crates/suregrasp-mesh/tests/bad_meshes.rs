//! Bad meshes are rejected with a message naming the problem and the place; nothing panics.

use std::time::Instant;
use suregrasp_mesh::{
    mass_properties, planar_outline, shapes, stable_poses, Limits, Mesh, MeshError, MeshWarning,
    OpenMesh, Options, Unit,
};

fn cube() -> shapes::Solid {
    shapes::cuboid([0.01, 0.01, 0.01])
}

#[test]
fn empty_inputs() {
    assert_eq!(Mesh::new(vec![], vec![]), Err(MeshError::Empty));
    assert_eq!(Mesh::from_stl(&b""[..], Unit::Mm), Err(MeshError::Empty));
    assert_eq!(
        Mesh::from_stl(&b"solid x\nendsolid x\n"[..], Unit::Mm),
        Err(MeshError::Empty)
    );
    // A binary STL of zero triangles.
    let bytes = shapes::binary_stl(&[], &[], Unit::Mm);
    assert_eq!(bytes.len(), 84);
    assert_eq!(Mesh::from_stl(&bytes[..], Unit::Mm), Err(MeshError::Empty));
    assert_eq!(
        Mesh::from_obj(&b"v 0 0 0\nv 1 0 0\n"[..], Unit::Mm),
        Err(MeshError::Empty)
    );
}

#[test]
fn open_meshes_are_rejected_or_replaced_by_their_hull() {
    let (v, mut t) = cube();
    t.remove(5);
    let err = Mesh::new(v.clone(), t.clone()).unwrap_err();
    assert!(
        matches!(
            err,
            MeshError::NotClosed {
                boundary_edges: 3,
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("not closed"));
    // The same as OBJ: the message names the line of a face at the hole.
    let obj = shapes::obj("open", &v, &t, Unit::Mm);
    let err = Mesh::from_obj(obj.as_bytes(), Unit::Mm).unwrap_err();
    let MeshError::NotClosed { face, line, .. } = err else {
        panic!("{err}")
    };
    // Line 3 + 8 vertex lines, then the faces in order.
    assert_eq!(line, Some(face + 11));
    assert!(err.to_string().contains(&format!("line {}", face + 11)));
    // Asked to, the hull is used instead, with a warning.
    let opts = Options {
        open: OpenMesh::UseHull,
        ..Options::default()
    };
    let m = Mesh::with_options(v, t, &opts).unwrap();
    assert!(matches!(
        m.warnings(),
        [MeshWarning::UsedHull { boundary_edges: 3 }]
    ));
    assert!((mass_properties(&m).volume - 1e-6).abs() < 1e-18);
}

#[test]
fn inverted_normals_are_flipped_with_a_warning() {
    let (v, t) = cube();
    let inverted: Vec<[u32; 3]> = t.iter().map(|f| [f[0], f[2], f[1]]).collect();
    let m = Mesh::new(v.clone(), inverted).unwrap();
    assert_eq!(m.warnings(), &[MeshWarning::Flipped]);
    let good = Mesh::new(v, t).unwrap();
    assert_eq!(mass_properties(&m), mass_properties(&good));
}

#[test]
fn one_flipped_face_is_an_inconsistent_orientation() {
    let (v, mut t) = cube();
    t[7].swap(1, 2);
    let err = Mesh::new(v.clone(), t.clone()).unwrap_err();
    assert!(
        matches!(
            err,
            MeshError::InconsistentOrientation {
                edges: 3,
                face: 7,
                ..
            }
        ),
        "{err}"
    );
    // In ASCII STL the message gives the facet's line (7 lines per facet after `solid`).
    let text = shapes::ascii_stl("flip", &v, &t, Unit::Mm);
    let err = Mesh::from_stl(text.as_bytes(), Unit::Mm).unwrap_err();
    assert_eq!(
        err,
        MeshError::InconsistentOrientation {
            edges: 3,
            face: 7,
            line: Some(2 + 7 * 7)
        }
    );
}

#[test]
fn non_finite_coordinates_name_the_face() {
    let (mut v, t) = cube();
    v[6][1] = f64::NAN;
    let err = Mesh::new(v.clone(), t.clone()).unwrap_err();
    let first = t.iter().position(|f| f.contains(&6)).unwrap();
    assert_eq!(
        err,
        MeshError::NonFinite {
            face: first,
            line: None
        }
    );
    // Binary STL: stl_io reads the NaN, the face is named.
    let bytes = shapes::binary_stl(&v, &t, Unit::Mm);
    assert_eq!(
        Mesh::from_stl(&bytes[..], Unit::Mm),
        Err(MeshError::NonFinite {
            face: first,
            line: None
        })
    );
    // ASCII STL: stl_io refuses it; the facet and its line are named.
    let text = shapes::ascii_stl("nan", &v, &t, Unit::Mm);
    let err = Mesh::from_stl(text.as_bytes(), Unit::Mm).unwrap_err();
    assert!(
        matches!(&err, MeshError::Stl { face, line: Some(l), .. } if *face == first && *l == 2 + 7 * first),
        "{err}"
    );
    // OBJ: tobj reads "NaN"; the face and its line are named.
    let obj = shapes::obj("nan", &v, &t, Unit::Mm);
    let err = Mesh::from_obj(obj.as_bytes(), Unit::Mm).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonFinite {
            face: first,
            line: Some(11 + first)
        }
    );
}

#[test]
fn zero_volume_is_rejected() {
    // Two triangles back to back: closed and oriented, but flat.
    let v = vec![[0.0, 0.0, 0.0], [0.01, 0.0, 0.0], [0.0, 0.01, 0.0]];
    let err = Mesh::new(v, vec![[0, 1, 2], [0, 2, 1]]).unwrap_err();
    assert!(matches!(err, MeshError::ZeroVolume { .. }), "{err}");
    assert!(err.to_string().contains("no volume"));
}

#[test]
fn absurd_sizes_suggest_the_unit() {
    let (v, t) = cube(); // 1 cm
    let text = shapes::ascii_stl("c", &v, &t, Unit::M); // coordinates 0.01
                                                        // Read as mm it is 10 micrometres across.
    let err = Mesh::from_stl(text.as_bytes(), Unit::Mm).unwrap_err();
    assert!(matches!(err, MeshError::AbsurdSize { .. }), "{err}");
    assert!(err.to_string().contains("unit"));
    let text = shapes::ascii_stl("c", &v, &t, Unit::Mm); // coordinates 10
    assert!(Mesh::from_stl(text.as_bytes(), Unit::Mm).is_ok());
    // Read as metres it is 17 m across.
    let err = Mesh::from_stl(text.as_bytes(), Unit::M).unwrap_err();
    assert!(matches!(err, MeshError::AbsurdSize { .. }), "{err}");
}

#[test]
fn huge_face_counts_are_refused_quickly() {
    // A binary STL header claiming 50 million triangles: refused from the header alone.
    let mut bytes = vec![0u8; 84 + 50 * 4];
    bytes[80..84].copy_from_slice(&50_000_000u32.to_le_bytes());
    let start = Instant::now();
    let err = Mesh::from_stl(&bytes[..], Unit::Mm).unwrap_err();
    assert_eq!(
        err,
        MeshError::TooManyFaces {
            count: 50_000_000,
            limit: Limits::default().max_triangles
        }
    );
    // Text formats are counted before parsing: 300,000 facets against a limit of 100,000.
    let (v, t) = shapes::hex_nut_with(6250);
    assert_eq!(t.len(), 300_000);
    let text = shapes::ascii_stl("big", &v, &t, Unit::Mm);
    let obj = shapes::obj("big", &v, &t, Unit::Mm);
    let small = Options {
        limits: Limits {
            max_triangles: 100_000,
            ..Limits::default()
        },
        ..Options::default()
    };
    let timed = Instant::now();
    for err in [
        Mesh::from_stl_with(text.as_bytes(), Unit::Mm, &small).unwrap_err(),
        Mesh::from_obj_with(obj.as_bytes(), Unit::Mm, &small).unwrap_err(),
        Mesh::with_options(v.clone(), t.clone(), &small).unwrap_err(),
    ] {
        assert_eq!(
            err,
            MeshError::TooManyFaces {
                count: 300_000,
                limit: 100_000
            }
        );
    }
    assert!(timed.elapsed().as_secs_f64() < 2.0, "{:?}", timed.elapsed());
    assert!(start.elapsed().as_secs_f64() < 10.0);
}

#[test]
fn broken_files_name_the_place() {
    let (v, t) = cube();
    // Truncated binary STL: the face being read is named.
    let bytes = shapes::binary_stl(&v, &t, Unit::Mm);
    let err = Mesh::from_stl(&bytes[..84 + 50 * 4 + 20], Unit::Mm).unwrap_err();
    assert!(
        matches!(&err, MeshError::Stl { face: 4, line: None, reason } if reason.contains("ends inside")),
        "{err}"
    );
    // A malformed ASCII line.
    let text = shapes::ascii_stl("c", &v, &t, Unit::Mm);
    let bad = text.replacen("outer loop", "outer lop", 3);
    let err = Mesh::from_stl(bad.as_bytes(), Unit::Mm).unwrap_err();
    assert!(
        matches!(
            err,
            MeshError::Stl {
                face: 0,
                line: Some(2),
                ..
            }
        ),
        "{err}"
    );
    // Neither format.
    assert!(matches!(
        Mesh::from_stl(&b"hello"[..], Unit::Mm),
        Err(MeshError::Stl { .. })
    ));
    // OBJ: the offending line.
    let obj = "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 x\nf 1 3 2\n";
    let err = Mesh::from_obj(obj.as_bytes(), Unit::Mm).unwrap_err();
    assert!(matches!(err, MeshError::Obj { line: Some(4), .. }), "{err}");
    let obj = "v 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 3 9\n";
    let err = Mesh::from_obj(obj.as_bytes(), Unit::Mm).unwrap_err();
    assert!(matches!(err, MeshError::Obj { line: Some(4), .. }), "{err}");
    // A face with a missing vertex, built in code.
    assert_eq!(
        Mesh::new(vec![[0.0; 3]], vec![[0, 0, 3]]),
        Err(MeshError::BadIndex {
            face: 0,
            vertex: 3,
            vertices: 1
        })
    );
    // A path with an unknown extension, and a missing file.
    assert!(matches!(
        Mesh::read("part.step", Unit::Mm),
        Err(MeshError::UnknownFormat { .. })
    ));
    assert!(matches!(
        Mesh::read("/nonexistent/part.STL", Unit::Mm),
        Err(MeshError::Io { .. })
    ));
}

#[test]
fn binary_files_whose_header_starts_with_solid_are_binary() {
    let (v, t) = cube();
    let mut bytes = shapes::binary_stl(&v, &t, Unit::Mm);
    bytes[..12].copy_from_slice(b"solid cube  ");
    let m = Mesh::from_stl(&bytes[..], Unit::Mm).unwrap();
    assert_eq!(m.triangles().len(), 12);
    // And an ASCII file whose first line is a bare `solid`.
    let text = shapes::ascii_stl("c", &v, &t, Unit::Mm).replacen("solid c\n", "solid\n", 1);
    assert_eq!(
        Mesh::from_stl(text.as_bytes(), Unit::Mm)
            .unwrap()
            .triangles()
            .len(),
        12
    );
}

#[test]
fn a_centre_of_mass_outside_and_bad_bands_are_errors() {
    let (v, t) = cube();
    let m = Mesh::new(v, t).unwrap();
    for c in [
        [0.02, 0.005, 0.005],
        [0.01, 0.005, 0.005],
        [f64::NAN, 0.0, 0.0],
    ] {
        assert!(matches!(
            stable_poses(&m, c),
            Err(MeshError::ComOutside { .. })
        ));
    }
    let p = &stable_poses(&m, mass_properties(&m).centre_of_mass).unwrap()[0];
    for band in [(0.02, 0.03), (0.005, 0.004), (-1.0, 0.01), (0.0, f64::NAN)] {
        assert!(matches!(
            planar_outline(&m, p, band),
            Err(MeshError::BadBand { .. })
        ));
    }
}
