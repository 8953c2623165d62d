//! Solids built in code: the test solids (box, regular tetrahedron, prisms) and the example
//! parts shipped under `parts/meshes/` (an L bracket, a hex nut, a wedge, a T part), and their
//! serialisations as STL and OBJ bytes (returned, never written: the crate writes no files;
//! `examples/write_meshes.rs` writes them, and a test checks the shipped files are exactly
//! these bytes).
//!
//! Every solid is returned as `(vertices, triangles)` in metres, triangles counter-clockwise
//! seen from outside, ready for [`Mesh::new`](crate::Mesh::new). The shipped files are in
//! millimetres (read them with [`Unit::Mm`](crate::Unit::Mm)).
//!
//! Binary STL goes through `stl_io::write_stl`; ASCII STL and OBJ are written here because
//! stl_io writes only binary and tobj only reads (both formats are a few lines of text).
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{shapes, Mesh, Unit};
//! let (v, t) = shapes::hex_nut();
//! let bytes = shapes::binary_stl(&v, &t, Unit::Mm);
//! let back = Mesh::from_stl(&bytes[..], Unit::Mm).unwrap();
//! assert_eq!(back.triangles().len(), t.len());
//! ```

use crate::mesh::Unit;
use std::fmt::Write as _;

/// A solid: vertices (metres) and counter-clockwise triangles.
pub type Solid = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// The box `[0, a] x [0, b] x [0, c]`.
pub fn cuboid([a, b, c]: [f64; 3]) -> Solid {
    let v = (0..8)
        .map(|i| {
            [
                if i & 1 == 1 { a } else { 0.0 },
                if i & 2 == 2 { b } else { 0.0 },
                if i & 4 == 4 { c } else { 0.0 },
            ]
        })
        .collect();
    let quads = [
        [0, 2, 3, 1], // z = 0, normal -z
        [4, 5, 7, 6], // z = c
        [0, 1, 5, 4], // y = 0
        [2, 6, 7, 3], // y = b
        [0, 4, 6, 2], // x = 0
        [1, 3, 7, 5], // x = a
    ];
    let t = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    (v, t)
}

/// A regular tetrahedron of edge `e`, base on `z = 0`.
pub fn tetrahedron(e: f64) -> Solid {
    let h = e * (2.0f64 / 3.0).sqrt();
    let r = e / 3f64.sqrt();
    let v = vec![
        [r, 0.0, 0.0],
        [-r / 2.0, e / 2.0, 0.0],
        [-r / 2.0, -e / 2.0, 0.0],
        [0.0, 0.0, h],
    ];
    let t = vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]];
    (v, t)
}

/// The prism of a convex counter-clockwise polygon extruded from `z = 0` to `z = h` (caps fanned
/// from the area centroid).
pub fn prism(profile: &[[f64; 2]], h: f64) -> Solid {
    let c = crate::geom2::centroid(profile);
    prism_about(profile, c, h)
}

/// The prism of a polygon that is star-shaped about `centre` (every boundary point visible
/// from it, as for an L or a T seen from its inner corner region), caps fanned from `centre`.
pub fn prism_about(profile: &[[f64; 2]], centre: [f64; 2], h: f64) -> Solid {
    let n = profile.len() as u32;
    let mut v: Vec<[f64; 3]> = Vec::with_capacity(2 * profile.len() + 2);
    for p in profile {
        v.push([p[0], p[1], 0.0]);
    }
    for p in profile {
        v.push([p[0], p[1], h]);
    }
    v.push([centre[0], centre[1], 0.0]);
    v.push([centre[0], centre[1], h]);
    let (cb, ct) = (2 * n, 2 * n + 1);
    let mut t = Vec::with_capacity(4 * profile.len());
    for i in 0..n {
        let j = (i + 1) % n;
        t.push([cb, j, i]); // bottom, seen from below counter-clockwise
        t.push([ct, n + i, n + j]);
        t.push([i, j, n + j]);
        t.push([i, n + j, n + i]);
    }
    (v, t)
}

/// A prism with a hole: the ring between `outer` and `inner` (both counter-clockwise, the same
/// number of points, `inner[i]` facing `outer[i]`), extruded to `h`.
pub fn ring_prism(outer: &[[f64; 2]], inner: &[[f64; 2]], h: f64) -> Solid {
    let n = outer.len() as u32;
    let mut v: Vec<[f64; 3]> = Vec::with_capacity(4 * outer.len());
    for z in [0.0, h] {
        v.extend(outer.iter().map(|p| [p[0], p[1], z]));
        v.extend(inner.iter().map(|p| [p[0], p[1], z]));
    }
    // Indices: outer bottom i, inner bottom n + i, outer top 2n + i, inner top 3n + i.
    let mut t = Vec::with_capacity(8 * outer.len());
    for i in 0..n {
        let j = (i + 1) % n;
        let (ob, ib, ot, it) = (0, n, 2 * n, 3 * n);
        t.push([ob + i, ib + i, ob + j]); // bottom ring
        t.push([ob + j, ib + i, ib + j]);
        t.push([ot + i, ot + j, it + i]); // top ring
        t.push([ot + j, it + j, it + i]);
        t.push([ob + i, ob + j, ot + j]); // outer wall, facing out
        t.push([ob + i, ot + j, ot + i]);
        t.push([ib + i, it + j, ib + j]); // inner wall, facing the hole
        t.push([ib + i, it + i, it + j]);
    }
    (v, t)
}

/// The L bracket: legs 40 mm and 30 mm long, 6 mm thick, 20 mm wide.
pub fn l_bracket() -> Solid {
    let mm = 1e-3;
    let p = [
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 6.0],
        [6.0, 6.0],
        [6.0, 30.0],
        [0.0, 30.0],
    ]
    .map(|q| [q[0] * mm, q[1] * mm]);
    prism_about(&p, [3.0 * mm, 3.0 * mm], 20.0 * mm)
}

/// The T part: a 40 x 8 mm bar on a 8 x 30 mm stem, 10 mm thick.
pub fn t_part() -> Solid {
    let mm = 1e-3;
    let p = [
        [16.0, 0.0],
        [24.0, 0.0],
        [24.0, 30.0],
        [40.0, 30.0],
        [40.0, 38.0],
        [0.0, 38.0],
        [0.0, 30.0],
        [16.0, 30.0],
    ]
    .map(|q| [q[0] * mm, q[1] * mm]);
    prism_about(&p, [20.0 * mm, 34.0 * mm], 10.0 * mm)
}

/// A door wedge: the right triangle 60 mm long, 20 mm high, 25 mm wide.
pub fn wedge() -> Solid {
    let mm = 1e-3;
    prism(&[[0.0, 0.0], [60.0 * mm, 0.0], [0.0, 20.0 * mm]], 25.0 * mm)
}

/// An M10-like hex nut: 17 mm across flats, 10 mm hole, 8 mm thick (the hole as a 48-gon).
pub fn hex_nut() -> Solid {
    hex_nut_with(8)
}

/// The hex nut with `per_side` hole segments facing each of the six flats (the hole a
/// `6 per_side`-gon), for benchmarks on large meshes.
pub fn hex_nut_with(per_side: usize) -> Solid {
    let mm = 1e-3;
    let k = per_side.max(1);
    let n = 6 * k;
    let r_out = 8.5 * mm / (std::f64::consts::PI / 6.0).cos(); // circumradius
    let corner = |c: usize| {
        let a = (c as f64) * std::f64::consts::PI / 3.0;
        [r_out * a.cos(), r_out * a.sin()]
    };
    let mut outer = Vec::with_capacity(n);
    for c in 0..6 {
        let (a, b) = (corner(c), corner((c + 1) % 6));
        for s in 0..k {
            let f = s as f64 / k as f64;
            outer.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]);
        }
    }
    let inner: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            [5.0 * mm * a.cos(), 5.0 * mm * a.sin()]
        })
        .collect();
    ring_prism(&outer, &inner, 8.0 * mm)
}

/// The example parts: `(file name, solid)`, in the order of `parts/meshes/README.md`.
pub fn examples() -> Vec<(&'static str, Solid)> {
    vec![
        ("bracket.stl", l_bracket()),
        ("hex-nut.stl", hex_nut()),
        ("wedge.stl", wedge()),
        ("t-part.obj", t_part()),
    ]
}

/// The bytes of an example file as shipped: binary STL for `bracket` and `hex-nut`, ASCII STL
/// for `wedge`, OBJ for `t-part`, all in millimetres. `None` for another name.
pub fn example_file(name: &str) -> Option<Vec<u8>> {
    let (n, (v, t)) = examples().into_iter().find(|e| e.0 == name)?;
    Some(match n {
        "wedge.stl" => ascii_stl("wedge", &v, &t, Unit::Mm).into_bytes(),
        "t-part.obj" => obj("t-part", &v, &t, Unit::Mm).into_bytes(),
        _ => binary_stl(&v, &t, Unit::Mm),
    })
}

/// Coordinates in the file's unit, as f32 (the STL precision).
fn scaled(v: &[[f64; 3]], unit: Unit) -> Vec<[f32; 3]> {
    let k = 1.0 / unit.metres();
    // Round in f64 to 1e-9 of a unit first, so 40 mm stays 40, not 39.99999999999999.
    v.iter()
        .map(|p| p.map(|c| (((c * k) * 1e9).round() / 1e9) as f32))
        .collect()
}

fn normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> [f32; 3] {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if l > 0.0 {
        n.map(|x| x / l + 0.0)
    } else {
        [0.0; 3]
    }
}

/// Binary STL (through `stl_io`), coordinates in `unit`.
pub fn binary_stl(v: &[[f64; 3]], t: &[[u32; 3]], unit: Unit) -> Vec<u8> {
    let s = scaled(v, unit);
    let tris: Vec<stl_io::Triangle> = t
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|i| s[i as usize]);
            stl_io::Triangle {
                normal: stl_io::Normal::new(normal(a, b, c)),
                vertices: [a, b, c].map(stl_io::Vertex::new),
            }
        })
        .collect();
    let mut out = Vec::with_capacity(84 + 50 * tris.len());
    // Writing to a Vec cannot fail.
    let _ = stl_io::write_stl(&mut out, tris.iter());
    out
}

/// ASCII STL, coordinates in `unit`.
pub fn ascii_stl(name: &str, v: &[[f64; 3]], t: &[[u32; 3]], unit: Unit) -> String {
    let s = scaled(v, unit);
    let mut out = format!("solid {name}\n");
    for f in t {
        let [a, b, c] = f.map(|i| s[i as usize]);
        let n = normal(a, b, c);
        let _ = writeln!(out, "  facet normal {} {} {}", n[0], n[1], n[2]);
        out.push_str("    outer loop\n");
        for p in [a, b, c] {
            let _ = writeln!(out, "      vertex {} {} {}", p[0], p[1], p[2]);
        }
        out.push_str("    endloop\n  endfacet\n");
    }
    let _ = writeln!(out, "endsolid {name}");
    out
}

/// Wavefront OBJ (positions and triangles only), coordinates in `unit`.
pub fn obj(name: &str, v: &[[f64; 3]], t: &[[u32; 3]], unit: Unit) -> String {
    let s = scaled(v, unit);
    let mut out = format!("# {name}, generated by suregrasp-mesh (unit: {unit:?})\no {name}\n");
    for p in &s {
        let _ = writeln!(out, "v {} {} {}", p[0], p[1], p[2]);
    }
    for f in t {
        let _ = writeln!(out, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    out
}
