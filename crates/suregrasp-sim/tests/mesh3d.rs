//! 3-D checks of suregrasp-mesh in rapier: the tipping condition against pushes at several
//! heights, and drop statistics against the quasi-static estimate.

use suregrasp_mesh::tipping::{reach, tips};
use suregrasp_mesh::{analyse, mass_properties, shapes, Mesh};
use suregrasp_sim::mesh3d::{drop_statistics, push_at_height, DropSettings};

#[test]
fn tipping_condition_against_pushes_at_several_heights() {
    // A 4 x 4 x 8 cm block standing on its end; pushed along +x the reach is 2 cm, so on a
    // table of friction 0.5 the condition says it tips above 4 cm.
    let (v, t) = shapes::cuboid([0.04, 0.04, 0.08]);
    let m = Mesh::new(v, t).unwrap();
    let mp = mass_properties(&m);
    let a = analyse(&m, mp.centre_of_mass).unwrap();
    let stand = a.poses.iter().find(|p| p.normal[2].abs() > 0.99).unwrap();
    assert!((reach(&stand.footprint, [0.0, 0.0], 0.0) - 0.02).abs() < 1e-12);
    let mu = 0.5;
    for (h, expect_tip) in [(0.015, false), (0.025, false), (0.055, true), (0.07, true)] {
        assert_eq!(tips(&stand.footprint, [0.0, 0.0], h, mu, 0.0), expect_tip);
        let r = push_at_height(&a, &mp, stand, h, mu, 0.03).unwrap();
        if expect_tip {
            assert!(r.max_tilt_deg > 20.0, "h = {h}: tilt {}", r.max_tilt_deg);
        } else {
            assert!(r.max_tilt_deg < 2.0, "h = {h}: tilt {}", r.max_tilt_deg);
        }
    }
}

#[test]
fn box_drops_agree_with_the_estimate() {
    // 1 x 2 x 4 cm box: estimated 0.53 / 0.31 / 0.16 for the three pairs of faces.
    let (v, t) = shapes::cuboid([0.01, 0.02, 0.04]);
    let m = Mesh::new(v, t).unwrap();
    let mp = mass_properties(&m);
    let a = analyse(&m, mp.centre_of_mass).unwrap();
    let s = DropSettings {
        drops: 240,
        seed: 7,
        ..DropSettings::default()
    };
    let stats = drop_statistics(&m, &mp, &a, &s);
    let f = stats.frequencies();
    assert!(stats.unsettled <= 5, "{stats:?}");
    // Pairs (poses are sorted most probable first, in pairs).
    for pair in 0..3 {
        let est = a.poses[2 * pair].probability + a.poses[2 * pair + 1].probability;
        let got = f[2 * pair] + f[2 * pair + 1];
        assert!(
            (est - got).abs() < 0.12,
            "pair {pair}: estimated {est:.3}, dropped {got:.3} ({stats:?})"
        );
    }
}
