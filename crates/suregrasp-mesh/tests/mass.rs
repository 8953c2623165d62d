//! Mass properties against closed forms: a box, a regular tetrahedron, a hollow box; a given
//! centre of mass; invariance of the volume under rigid motion.

use suregrasp_mesh::{mass_properties, shapes, Mesh};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn box_volume_centre_and_inertia() {
    let (a, b, c) = (0.02, 0.03, 0.05);
    let (v, t) = shapes::cuboid([a, b, c]);
    let mp = mass_properties(&Mesh::new(v, t).unwrap());
    let vol = a * b * c;
    assert!(rel(mp.volume, vol) < 1e-12);
    for (x, y) in mp.centre_of_mass.iter().zip([a / 2.0, b / 2.0, c / 2.0]) {
        assert!((x - y).abs() < 1e-15);
    }
    let diag = [b * b + c * c, a * a + c * c, a * a + b * b].map(|s| vol * s / 12.0);
    for k in 0..3 {
        assert!(rel(mp.inertia[k][k], diag[k]) < 1e-10, "{:?}", mp.inertia);
        for j in 0..3 {
            if j != k {
                assert!(mp.inertia[k][j].abs() < 1e-12 * diag[0]);
            }
        }
    }
}

#[test]
fn regular_tetrahedron() {
    let e = 0.04;
    let (v, t) = shapes::tetrahedron(e);
    let mp = mass_properties(&Mesh::new(v.clone(), t).unwrap());
    let vol = e.powi(3) / (6.0 * 2f64.sqrt());
    assert!(rel(mp.volume, vol) < 1e-12);
    // The centroid of the four corners, a quarter of the height up.
    let h = e * (2.0f64 / 3.0).sqrt();
    assert!(mp.centre_of_mass[0].abs() < 1e-15 && mp.centre_of_mass[1].abs() < 1e-15);
    assert!((mp.centre_of_mass[2] - h / 4.0).abs() < 1e-15);
    // Isotropic: I = m e^2 / 20 about every axis through the centre (unit density).
    let i = vol * e * e / 20.0;
    for k in 0..3 {
        assert!(rel(mp.inertia[k][k], i) < 1e-10, "{:?} vs {i}", mp.inertia);
        for j in 0..3 {
            if j != k {
                assert!(mp.inertia[k][j].abs() < 1e-10 * i);
            }
        }
    }
}

#[test]
fn hollow_box_is_the_outer_box_minus_the_inner() {
    // A closed shell: a 4 x 4 x 4 cm box with a 2 x 2 x 2 cm cavity (the inner surface wound
    // inwards), the cavity off-centre so the centre of mass moves.
    let (ov, ot) = shapes::cuboid([0.04, 0.04, 0.04]);
    let (iv, it) = shapes::cuboid([0.02, 0.02, 0.02]);
    let off = [0.005, 0.01, 0.015];
    let n = ov.len() as u32;
    let mut v = ov;
    v.extend(
        iv.iter()
            .map(|p| [p[0] + off[0], p[1] + off[1], p[2] + off[2]]),
    );
    let mut t = ot;
    t.extend(it.iter().map(|f| [f[0] + n, f[2] + n, f[1] + n]));
    let m = Mesh::new(v, t).unwrap();
    assert!(m.warnings().is_empty());
    let mp = mass_properties(&m);
    let (vo, vi) = (0.04f64.powi(3), 0.02f64.powi(3));
    assert!(rel(mp.volume, vo - vi) < 1e-12);
    let ci = [off[0] + 0.01, off[1] + 0.01, off[2] + 0.01];
    for (k, cik) in ci.iter().enumerate() {
        let c = (vo * 0.02 - vi * cik) / (vo - vi);
        assert!(
            (mp.centre_of_mass[k] - c).abs() < 1e-15,
            "{:?}",
            mp.centre_of_mass
        );
    }
    // Ixx about the shell's centre of mass by parallel axes.
    let c = mp.centre_of_mass;
    let d2 = |p: [f64; 3]| (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2);
    let ixx = vo * (2.0 * 0.04f64.powi(2)) / 12.0 + vo * d2([0.02; 3])
        - (vi * (2.0 * 0.02f64.powi(2)) / 12.0 + vi * d2(ci));
    assert!(rel(mp.inertia[0][0], ixx) < 1e-10);
    let ixy = -(vo * (0.02 - c[0]) * (0.02 - c[1]) - vi * (ci[0] - c[0]) * (ci[1] - c[1]));
    assert!(
        (mp.inertia[0][1] - ixy).abs() < 1e-10 * ixx,
        "{} vs {ixy}",
        mp.inertia[0][1]
    );
}

#[test]
fn a_given_centre_of_mass_replaces_the_uniform_one() {
    let (v, t) = shapes::cuboid([0.02, 0.02, 0.02]);
    let mp = mass_properties(&Mesh::new(v, t).unwrap()).with_centre_of_mass([0.005, 0.01, 0.01]);
    assert_eq!(mp.centre_of_mass, [0.005, 0.01, 0.01]);
    assert!(rel(mp.volume, 8e-6) < 1e-12);
}
