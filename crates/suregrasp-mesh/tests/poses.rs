//! Stable poses of solids whose answers are known in closed form, the estimator against an
//! independent Monte-Carlo count of which face the downward ray leaves through, the roll-to
//! rule, and invariance under rigid motions.

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use std::f64::consts::PI;
use suregrasp_mesh::{analyse, geom2, mass_properties, shapes, stable_poses, Analysis, Mesh, Pose};

fn mesh(s: shapes::Solid) -> Mesh {
    Mesh::new(s.0, s.1).unwrap()
}

fn poses(m: &Mesh) -> Vec<Pose> {
    stable_poses(m, mass_properties(m).centre_of_mass).unwrap()
}

/// Solid angle of a `2p x 2q` rectangle seen from distance `d` on its axis.
fn rect_solid_angle(p: f64, q: f64, d: f64) -> f64 {
    4.0 * (p * q / (d * (d * d + p * p + q * q).sqrt())).atan()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn cube_has_six_equal_poses() {
    let m = mesh(shapes::cuboid([0.03, 0.03, 0.03]));
    let p = poses(&m);
    assert_eq!(p.len(), 6);
    for pose in &p {
        assert!(
            close(pose.probability, 1.0 / 6.0, 1e-12),
            "{}",
            pose.probability
        );
        assert!(close(pose.own_share, 1.0 / 6.0, 1e-12));
        assert!(close(pose.margin, 0.015, 1e-12));
        assert!(close(pose.com_height, 0.015, 1e-12));
        assert!(close(pose.top, 0.03, 1e-12));
        assert_eq!(pose.footprint.len(), 4);
        assert!(close(geom2::area(&pose.footprint), 9e-4, 1e-15));
    }
}

#[test]
fn box_has_three_pairs_and_larger_faces_are_likelier() {
    let (a, b, c) = (0.01, 0.02, 0.04);
    let m = mesh(shapes::cuboid([a, b, c]));
    let p = poses(&m);
    assert_eq!(p.len(), 6);
    // Resting on the b x c face (normal along x): the centre is a/2 above it.
    let expect = |normal_axis: usize| {
        let h = [a, b, c];
        let d = h[normal_axis] / 2.0;
        let (p1, q1) = match normal_axis {
            0 => (b / 2.0, c / 2.0),
            1 => (a / 2.0, c / 2.0),
            _ => (a / 2.0, b / 2.0),
        };
        rect_solid_angle(p1, q1, d) / (4.0 * PI)
    };
    for pose in &p {
        let axis = (0..3).find(|&k| pose.normal[k].abs() > 0.999).unwrap();
        assert!(close(pose.probability, expect(axis), 1e-12));
        let half = [a, b, c].map(|x| x / 2.0);
        let mut others: Vec<f64> = (0..3).filter(|&k| k != axis).map(|k| half[k]).collect();
        others.sort_by(f64::total_cmp);
        assert!(close(pose.margin, others[0], 1e-12));
    }
    // Sorted most probable first: pairs, largest face (b x c) first.
    let axes: Vec<usize> = p
        .iter()
        .map(|q| (0..3).find(|&k| q.normal[k].abs() > 0.999).unwrap())
        .collect();
    assert_eq!(axes, vec![0, 0, 1, 1, 2, 2]);
    assert!(p[0].probability > p[2].probability && p[2].probability > p[4].probability);
    let total: f64 = p.iter().map(|q| q.probability).sum();
    assert!(close(total, 1.0, 1e-12));
}

#[test]
fn regular_tetrahedron_has_four_equal_poses() {
    let e = 0.05;
    let m = mesh(shapes::tetrahedron(e));
    let p = poses(&m);
    assert_eq!(p.len(), 4);
    let height = e * (2.0f64 / 3.0).sqrt();
    for pose in &p {
        assert!(close(pose.probability, 0.25, 1e-12));
        // The centre projects onto the face's centre: margin = the inradius e / (2 sqrt 3).
        assert!(close(pose.margin, e / (2.0 * 3f64.sqrt()), 1e-12));
        assert!(close(pose.com_height, height / 4.0, 1e-12));
        assert!(close(pose.top, height, 1e-12));
        assert_eq!(pose.footprint.len(), 3);
    }
}

#[test]
fn tall_thin_prism_rarely_stands_on_its_ends() {
    // A 1 x 1 cm square bar, 10 cm tall.
    let m = mesh(shapes::prism(
        &[[0.0, 0.0], [0.01, 0.0], [0.01, 0.01], [0.0, 0.01]],
        0.1,
    ));
    let p = poses(&m);
    assert_eq!(p.len(), 6);
    let end = rect_solid_angle(0.005, 0.005, 0.05) / (4.0 * PI);
    let side = rect_solid_angle(0.005, 0.05, 0.005) / (4.0 * PI);
    assert!(close(4.0 * side + 2.0 * end, 1.0, 1e-12));
    let (sides, ends): (Vec<&Pose>, Vec<&Pose>) = p.iter().partition(|q| q.normal[2].abs() < 0.5);
    assert_eq!((sides.len(), ends.len()), (4, 2));
    for q in sides {
        assert!(close(q.probability, side, 1e-12) && close(q.margin, 0.005, 1e-12));
    }
    for q in ends {
        assert!(close(q.probability, end, 1e-12) && q.probability < 0.004);
        assert!(close(q.com_height, 0.05, 1e-12) && close(q.margin, 0.005, 1e-12));
    }
}

#[test]
fn the_shipped_wedge_rests_on_all_five_faces_with_closed_form_margins() {
    // Right-triangle profile 60 x 20 mm, 25 mm wide: every face is stable.
    let m = mesh(shapes::wedge());
    let p = poses(&m);
    assert_eq!(p.len(), 5);
    let (l, h, w) = (0.06f64, 0.02f64, 0.025f64);
    let hyp = (l * l + h * h).sqrt();
    let mut margins: Vec<f64> = p.iter().map(|q| q.margin).collect();
    margins.sort_by(f64::total_cmp);
    // On a triangle face: the centroid's distance to the hypotenuse (a third of the altitude),
    // twice; on the short leg: h / 3; on the hypotenuse: limited by the half-width or by the
    // centroid's foot point's distance to the hypotenuse's ends; on the long leg: w / 2.
    let tri = l * h / hyp / 3.0;
    let foot = {
        // Foot of the centroid (l/3, h/3) on the hypotenuse from (l, 0) to (0, h).
        let (ux, uy) = (-l / hyp, h / hyp);
        let s = (l / 3.0 - l) * ux + (h / 3.0) * uy;
        s.min(hyp - s)
    };
    let mut expect = vec![tri, tri, h / 3.0, foot.min(w / 2.0), (l / 3.0).min(w / 2.0)];
    expect.sort_by(f64::total_cmp);
    for (a, b) in margins.iter().zip(&expect) {
        assert!(close(*a, *b, 1e-9), "{margins:?} vs {expect:?}");
    }
}

#[test]
fn an_overhanging_wedge_rolls_off_its_base_onto_the_neighbour() {
    // Triangle (0,0), (L,0), (3L,H): the centroid's x is 4L/3 > L, so the base is unstable and
    // the part turns about the corner (L, 0) onto the face from (L, 0) to (3L, H).
    let (l, h) = (0.02, 0.015);
    let m = mesh(shapes::prism(&[[0.0, 0.0], [l, 0.0], [3.0 * l, h]], 0.03));
    let com = mass_properties(&m).centre_of_mass;
    let a: Analysis = analyse(&m, com).unwrap();
    assert_eq!(a.hull.faces.len(), 5);
    assert_eq!(a.poses.len(), 4);
    let base = a
        .hull
        .faces
        .iter()
        .position(|f| f.normal[1] < -0.999)
        .unwrap();
    let (ex, ey) = (2.0 * l, h);
    let len = (ex * ex + ey * ey).sqrt();
    let target = a
        .hull
        .faces
        .iter()
        .position(|f| close(f.normal[0], ey / len, 1e-9) && close(f.normal[1], -ex / len, 1e-9))
        .unwrap();
    assert!(a.poses.iter().all(|p| p.face != base));
    let tp = a.poses.iter().position(|p| p.face == target).unwrap();
    assert_eq!(a.fate[base].1, tp);
    let pose = &a.poses[tp];
    assert!(close(
        pose.probability,
        pose.own_share + a.fate[base].0,
        1e-12
    ));
    let total: f64 = a.poses.iter().map(|p| p.probability).sum();
    assert!(close(total, 1.0, 1e-12));
}

/// The face a ray from `c` along `d` leaves the hull through (an independent count of the
/// solid-angle shares).
fn exit_face(a: &Analysis, c: [f64; 3], d: [f64; 3]) -> usize {
    let mut best = (f64::INFINITY, usize::MAX);
    for (i, f) in a.hull.faces.iter().enumerate() {
        let nd = f.normal[0] * d[0] + f.normal[1] * d[1] + f.normal[2] * d[2];
        if nd > 0.0 {
            let nc = f.normal[0] * c[0] + f.normal[1] * c[1] + f.normal[2] * c[2];
            let t = (f.offset - nc) / nd;
            if t < best.0 {
                best = (t, i);
            }
        }
    }
    best.1
}

#[test]
fn solid_angle_shares_match_a_monte_carlo_count() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    for solid in [
        shapes::cuboid([0.01, 0.02, 0.04]),
        shapes::wedge(),
        shapes::l_bracket(),
    ] {
        let m = mesh(solid);
        let c = mass_properties(&m).centre_of_mass;
        let a = analyse(&m, c).unwrap();
        let n = 40_000;
        let mut count = vec![0usize; a.hull.faces.len()];
        for _ in 0..n {
            // A uniform direction: a normalised Gaussian vector.
            let d: [f64; 3] = loop {
                let g = [0; 3].map(|_| rng.random::<f64>() * 2.0 - 1.0);
                let r2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
                if r2 > 1e-6 && r2 <= 1.0 {
                    break g.map(|x| x / r2.sqrt());
                }
            };
            count[exit_face(&a, c, d)] += 1;
        }
        for (f, &k) in count.iter().enumerate() {
            let share = a.fate[f].0;
            let sigma = (share * (1.0 - share) / n as f64).sqrt();
            let freq = k as f64 / n as f64;
            assert!(
                (freq - share).abs() <= 4.0 * sigma + 1e-4,
                "face {f}: counted {freq}, solid angle {share}"
            );
        }
    }
}

fn rotation(q: [f64; 4]) -> [[f64; 3]; 3] {
    let l = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [x, y, z, w] = q.map(|v| v / l);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// What does not depend on the part's placement: probability, margin, heights, area.
fn signature(p: &[Pose]) -> Vec<[f64; 5]> {
    p.iter()
        .map(|q| {
            [
                q.probability,
                q.margin,
                q.com_height,
                q.top,
                geom2::area(&q.footprint),
            ]
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn rigid_motions_do_not_change_the_poses(
        q in prop::array::uniform4(-1.0f64..1.0),
        t in prop::array::uniform3(-0.5f64..0.5),
        which in 0usize..4,
    ) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 0.05);
        let solid = match which {
            0 => shapes::cuboid([0.01, 0.02, 0.04]),
            1 => shapes::l_bracket(),
            2 => shapes::t_part(),
            _ => shapes::hex_nut(),
        };
        let m = mesh(solid);
        let r = rotation(q);
        let moved = m
            .transformed(|p| {
                [0, 1, 2].map(|i| r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + t[i])
            })
            .unwrap();
        let (a, b) = (signature(&poses(&m)), signature(&poses(&moved)));
        prop_assert_eq!(a.len(), b.len());
        let d = m.diagonal();
        for (x, y) in a.iter().zip(&b) {
            prop_assert!((x[0] - y[0]).abs() < 1e-9, "probability {x:?} {y:?}");
            for k in 1..4 {
                prop_assert!((x[k] - y[k]).abs() < 1e-9 * d, "{x:?} {y:?}");
            }
            prop_assert!((x[4] - y[4]).abs() < 1e-9 * d * d);
        }
    }
}
