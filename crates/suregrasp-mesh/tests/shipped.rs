//! The example meshes shipped under `parts/meshes/` are exactly what the generator writes, read
//! back to the same solid, and have the poses their shapes imply.

use suregrasp_mesh::{mass_properties, shapes, stable_poses, Mesh, Unit};

const SHIPPED: [(&str, &[u8]); 4] = [
    (
        "bracket.stl",
        include_bytes!("../../../parts/meshes/bracket.stl"),
    ),
    (
        "hex-nut.stl",
        include_bytes!("../../../parts/meshes/hex-nut.stl"),
    ),
    (
        "wedge.stl",
        include_bytes!("../../../parts/meshes/wedge.stl"),
    ),
    (
        "t-part.obj",
        include_bytes!("../../../parts/meshes/t-part.obj"),
    ),
];

fn read(name: &str, bytes: &[u8]) -> Mesh {
    if name.ends_with(".obj") {
        Mesh::from_obj(bytes, Unit::Mm).unwrap()
    } else {
        Mesh::from_stl(bytes, Unit::Mm).unwrap()
    }
}

#[test]
fn shipped_files_equal_the_generator() {
    assert_eq!(shapes::examples().len(), SHIPPED.len());
    for (name, bytes) in SHIPPED {
        let generated = shapes::example_file(name).unwrap();
        assert!(
            generated == bytes,
            "parts/meshes/{name} differs from the generator: run `cargo run -p suregrasp-mesh --example write_meshes`"
        );
    }
    // Binary for the bracket and the nut, ASCII for the wedge, OBJ for the T.
    assert!(!SHIPPED[0].1.starts_with(b"solid"));
    assert!(SHIPPED[2].1.starts_with(b"solid wedge\n"));
    assert!(SHIPPED[3].1.starts_with(b"# t-part"));
}

#[test]
fn shipped_files_read_back_to_the_generated_solids() {
    for ((name, bytes), (_, (v, t))) in SHIPPED.iter().zip(shapes::examples()) {
        let m = read(name, bytes);
        assert!(m.warnings().is_empty(), "{name}: {:?}", m.warnings());
        let exact = Mesh::new(v, t).unwrap();
        let (a, b) = (mass_properties(&m), mass_properties(&exact));
        // f32 coordinates in millimetres: volumes agree to about 1e-7.
        assert!((a.volume - b.volume).abs() < 1e-6 * b.volume, "{name}");
        for k in 0..3 {
            assert!(
                (a.centre_of_mass[k] - b.centre_of_mass[k]).abs() < 1e-8,
                "{name}"
            );
        }
    }
}

#[test]
fn shipped_parts_have_the_poses_their_shapes_imply() {
    let counts: Vec<(&str, usize)> = SHIPPED
        .iter()
        .map(|(name, bytes)| {
            let m = read(name, bytes);
            let p = stable_poses(&m, mass_properties(&m).centre_of_mass).unwrap();
            let total: f64 = p.iter().map(|q| q.probability).sum();
            assert!((total - 1.0).abs() < 1e-9, "{name}");
            (*name, p.len())
        })
        .collect();
    // The nut: two flat faces and six flats. The wedge: all five faces. The bracket: its two
    // L faces, the outer faces of both legs, the leg ends and the face across the leg tips that
    // stand it up (the hull's face bridging the tips).
    assert_eq!(counts[1], ("hex-nut.stl", 8));
    assert_eq!(counts[2], ("wedge.stl", 5));
    assert!(counts[0].1 >= 4 && counts[3].1 >= 4, "{counts:?}");
}
