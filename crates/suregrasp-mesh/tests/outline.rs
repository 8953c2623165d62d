//! Per-pose planar outlines: a prism on its base gives its cross-section (and, through
//! `Part::new`, the same planar part and push-stability diagram as the polygon itself); bands
//! slice the real mesh, not its hull.

use suregrasp_core::diagram::Label;
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
use suregrasp_mesh::{geom2, mass_properties, planar_outline, shapes, stable_poses, Mesh, Pose};

fn mesh(s: shapes::Solid) -> Mesh {
    Mesh::new(s.0, s.1).unwrap()
}

fn poses(m: &Mesh) -> Vec<Pose> {
    stable_poses(m, mass_properties(m).centre_of_mass).unwrap()
}

/// The pose resting on the face whose outward normal is closest to `n` (mesh frame).
fn pose_on(p: &[Pose], n: [f64; 3]) -> &Pose {
    p.iter()
        .max_by(|a, b| {
            let d = |q: &Pose| q.normal[0] * n[0] + q.normal[1] * n[1] + q.normal[2] * n[2];
            d(a).total_cmp(&d(b))
        })
        .unwrap()
}

#[test]
fn a_prism_on_its_base_has_its_cross_section_as_outline_and_the_same_planar_part() {
    // Brost's triangle (scaled to metres) and an irregular pentagon.
    for profile in [
        vec![[0.0, 0.0], [0.10, 0.0], [0.03, 0.025]],
        vec![
            [0.0, 0.0],
            [0.012, 0.0],
            [0.014, 0.006],
            [0.006, 0.011],
            [-0.002, 0.005],
        ],
    ] {
        let m = mesh(shapes::prism(&profile, 0.02));
        let com = mass_properties(&m).centre_of_mass;
        let p = poses(&m);
        let base = pose_on(&p, [0.0, 0.0, -1.0]);
        let planar = planar_outline(&m, base, base.default_band()).unwrap();
        assert_eq!(planar.outline.len(), profile.len());
        // On its base the rotation is the identity and the centre of mass goes to the origin:
        // the outline is the profile moved by -com.
        for q in &profile {
            let moved = [q[0] - com[0], q[1] - com[1]];
            assert!(
                planar
                    .outline
                    .iter()
                    .any(|o| (o[0] - moved[0]).abs() < 1e-12 && (o[1] - moved[1]).abs() < 1e-12),
                "{moved:?} not in {:?}",
                planar.outline
            );
        }
        // The same planar part: same edges (lengths, edge-angles, input order aside), COF at the
        // same place relative to the vertices, and the same push-stability diagram.
        let (from_mesh, _) = Part::new("mesh", &planar.outline, Some(planar.cof), 0.25).unwrap();
        let (from_poly, _) = Part::new("poly", &profile, Some([com[0], com[1]]), 0.25).unwrap();
        assert_eq!(from_mesh.len(), from_poly.len());
        for k in 0..from_poly.len() {
            assert!((from_mesh.edge_length(k) - from_poly.edge_length(k)).abs() < 1e-12);
            assert!((from_mesh.xi(k) - from_poly.xi(k)).abs() < 1e-9);
        }
        let (a, b) = (push_stability(&from_mesh), push_stability(&from_poly));
        for k in 0..from_poly.len() {
            let (x, y) = (
                a.area_of(Label::Edge { edge: k }),
                b.area_of(Label::Edge { edge: k }),
            );
            assert!((x - y).abs() < 1e-6 * (1.0 + y), "edge {k}: {x} vs {y}");
        }
        assert!((a.area_of(Label::Rolls) - b.area_of(Label::Rolls)).abs() < 1e-6);
    }
}

#[test]
fn bands_slice_the_part_not_its_hull() {
    // The T part standing on the end of its stem: low fingers meet the stem (8 x 10 mm), high
    // fingers the bar (40 x 10 mm); the full band gives the hull of both.
    let m = mesh(shapes::t_part());
    let p = poses(&m);
    let stem_end = pose_on(&p, [0.0, -1.0, 0.0]);
    assert!((stem_end.top - 0.038).abs() < 1e-12);
    let area = |band| geom2::area(&planar_outline(&m, stem_end, band).unwrap().outline);
    assert!((area((0.0, 0.02)) - 0.008 * 0.010).abs() < 1e-12);
    assert!((area((0.032, 0.038)) - 0.040 * 0.010).abs() < 1e-12);
    // Straddling the shoulder at 30 mm the bar's bottom counts: still 40 x 10.
    assert!((area((0.025, 0.031)) - 0.040 * 0.010).abs() < 1e-12);
    assert!((area(stem_end.default_band()) - 0.040 * 0.010).abs() < 1e-12);
    // The low band's outline is the stem's section, equal to the footprint (the stem's end),
    // though the part's hull is four times as wide there.
    let low = planar_outline(&m, stem_end, (0.0, 0.02)).unwrap();
    assert!((geom2::area(&low.outline) - geom2::area(&stem_end.footprint)).abs() < 1e-12);
}

#[test]
fn the_centre_of_friction_is_inside_every_full_band_outline() {
    for (_, s) in shapes::examples() {
        let m = mesh(s);
        for pose in poses(&m) {
            let planar = planar_outline(&m, &pose, pose.default_band()).unwrap();
            assert_eq!(planar.cof, [0.0, 0.0]);
            // At least the footprint's margin inside (the outline contains the footprint).
            let inside = geom2::inside_margin(&planar.outline, planar.cof);
            assert!(inside >= pose.margin - 1e-12, "{inside} < {}", pose.margin);
            assert!(
                Part::new("pose", &planar.outline, Some(planar.cof), 0.3).is_ok(),
                "the planar part of a stable pose is valid"
            );
        }
    }
}
