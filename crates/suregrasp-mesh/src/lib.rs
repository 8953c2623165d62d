//! # suregrasp-mesh
//!
//! 3-D parts for suregrasp. Brost's analysis is planar: it holds for a real part once the part
//! rests on the table in one of its stable poses, and then needs the outline the fingers meet
//! and the centre of friction (COF). This crate takes a triangle mesh and gives, per pose, exactly
//! that, as plain values (`Vec<[f64; 2]>` and `[f64; 2]`) that
//! `suregrasp_core::part::Part::new(name, &outline, Some(cof), mu)` takes:
//!
//! | module | what |
//! |---|---|
//! | [`read`] | STL (binary, ASCII) and OBJ from bytes or a path, in mm, m or inch ([`Unit`]) |
//! | [`mesh`] | the validated [`Mesh`] (closed, oriented, finite, sized; limits in [`Limits`]) |
//! | [`mass`] | volume, centre of mass, inertia ([`mass_properties`], uniform density) |
//! | [`hull`] | the convex hull, coplanar facets merged into faces |
//! | [`poses`] | [`stable_poses`]: rotation, footprint, margin, probability estimate |
//! | [`outline`] | [`planar_outline`]: the band's outline and the COF, per pose |
//! | [`tipping`] | when a push at height `h` tips the part, and whether a range of pushes is safe |
//! | [`plan`] | per pose, the planar part's guaranteed plan (the core's analysis) and each candidate's tipping check |
//! | [`shapes`] | solids built in code: test solids and the shipped example meshes |
//! | [`geom2`] | the planar helpers (2-D hull, distances) |
//! | [`error`] | [`MeshError`], [`MeshWarning`] |
//!
//! **Unit: metres** throughout (the file's unit is converted on reading). The crate is pure:
//! it prints nothing and writes no files; it reads only the bytes or the one path it is given.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses, Mesh, Unit};
//! // The shipped wedge, as its file's bytes (millimetres).
//! let bytes = shapes::example_file("wedge.stl").unwrap();
//! let wedge = Mesh::from_stl(&bytes[..], Unit::Mm).unwrap();
//! let com = mass_properties(&wedge).centre_of_mass;
//! let poses = stable_poses(&wedge, com).unwrap();
//! let total: f64 = poses.iter().map(|p| p.probability).sum();
//! assert!((total - 1.0).abs() < 1e-9);
//! let likeliest = &poses[0];
//! let planar = planar_outline(&wedge, likeliest, likeliest.default_band()).unwrap();
//! assert!(planar.outline.len() >= 3);
//! assert_eq!(planar.cof, [0.0, 0.0]); // the centre of mass is above the origin
//! ```

pub mod error;
pub mod geom2;
pub mod hull;
pub mod mass;
pub mod mesh;
pub mod outline;
pub mod plan;
pub mod poses;
pub mod read;
pub mod shapes;
pub mod tipping;

pub use error::{MeshError, MeshWarning};
pub use mass::{mass_properties, MassProperties};
pub use mesh::{Limits, Mesh, OpenMesh, Options, Unit};
pub use outline::{planar_outline, PlanarOutline};
pub use poses::{analyse, stable_poses, Analysis, Pose};
