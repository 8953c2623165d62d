//! Single pushes: conventions, stability of a flat edge, rolling, independence from the table's
//! friction and from the part's units, determinism.

use suregrasp_core::part::Part;
use suregrasp_sim::{simulate, End, Friction, Motion, Move, MoveResult, Settings, SimError, Touch};

fn square(side: f64) -> Part {
    let s = side;
    Part::new(
        "square",
        &[[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]],
        None,
        0.25,
    )
    .unwrap()
    .0
}

fn triangle(scale: f64) -> Part {
    let p = |x: f64, y: f64| [x * scale, y * scale];
    Part::new(
        "triangle",
        &[p(0.0, 0.0), p(10.0, 0.0), p(3.0, 2.5)],
        Some(p(2.6, 1.0)),
        0.25,
    )
    .unwrap()
    .0
}

fn octagon() -> Part {
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|i| {
            let a = (247.5 + 45.0 * i as f64).to_radians();
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    Part::new("octagon", &pts, Some([0.0, 0.0]), 1.0).unwrap().0
}

fn push(part: &Part, phi: f64, delta: f64, table_mu: f64) -> MoveResult {
    simulate(
        part,
        &Move {
            motion: Motion::Push,
            phi,
            delta,
            delay: None,
        },
        Friction {
            finger_mu: part.mu(),
            table_mu,
        },
        &Settings::default(),
    )
    .unwrap()
}

#[test]
fn a_square_pushed_flat_stays_flat() {
    // Along the normal, inside the friction cone (atan 0.25 = 14 degrees) and outside it: the
    // edge stays flush; outside the cone the square slides along the finger.
    for delta in [90.0, 80.0, 100.0, 60.0, 130.0] {
        let r = push(&square(10.0), 0.0, delta, 0.3);
        assert_eq!(r.end, End::Stable, "delta {delta}: {r:?}");
        assert_eq!(r.fingers, vec![Touch::Edge { edge: 0 }], "delta {delta}");
        assert!(
            r.trajectory.rotation_deg.abs() < 0.1,
            "delta {delta}: {r:?}"
        );
        assert!(r.edge_error_deg.unwrap() < 0.1);
        assert!(!r.trajectory.lost_contact);
        assert!(r.trajectory.max_tilt_deg < 0.5);
        if delta == 60.0 || delta == 130.0 {
            // Outside the cone: slides along the finger by a visible amount.
            assert!(r.trajectory.slide_along_finger_m.abs() > 0.003, "{r:?}");
        }
    }
}

#[test]
fn phi_is_measured_clockwise_from_e1_and_a_clockwise_turn_lowers_it() {
    // phi = 10 above e1's flat line at delta = 90: the square turns clockwise onto e1.
    let r = push(&square(10.0), 10.0, 90.0, 0.3);
    assert_eq!(r.stable_edge(), Some(0));
    assert!(r.trajectory.rotation_deg < -9.0 && r.trajectory.rotation_deg > -11.0);
    // phi = 80 is just below e4's line (xi = 90): it turns counter-clockwise onto e4.
    let r = push(&square(10.0), 80.0, 90.0, 0.3);
    assert_eq!(r.stable_edge(), Some(3));
    assert!((r.final_phi - 90.0).abs() < 0.2, "{}", r.final_phi);
    assert!(r.trajectory.rotation_deg > 9.0);
}

#[test]
fn the_triangle_settles_where_the_diagram_says() {
    // Three moves deep inside the regions of e2, e3 and e1 (Brost's Figure 23).
    for (phi, delta, edge) in [(230.0, 45.0, 1), (100.0, 90.0, 2), (300.0, 120.0, 0)] {
        let r = push(&triangle(1.0), phi, delta, 0.3);
        assert_eq!(
            r.stable_edge(),
            Some(edge),
            "phi {phi} delta {delta}: {r:?}"
        );
        assert!(r.edge_error_deg.unwrap() < 0.2);
    }
}

#[test]
fn the_table_friction_does_not_change_the_outcome() {
    for table_mu in [0.1, 0.5, 1.0] {
        let r = push(&triangle(1.0), 230.0, 45.0, table_mu);
        assert_eq!(r.stable_edge(), Some(1), "table mu {table_mu}");
    }
}

#[test]
fn the_part_files_units_do_not_matter() {
    let a = push(&triangle(1.0), 100.0, 90.0, 0.3);
    let b = push(&triangle(1000.0), 100.0, 90.0, 0.3);
    // The scaled coordinates differ in the last bits, so the runs differ slightly.
    assert_eq!(a.stable_edge(), Some(2));
    assert_eq!(a.stable_edge(), b.stable_edge());
    assert!(
        (a.final_phi - b.final_phi).abs() < 0.05,
        "{} {}",
        a.final_phi,
        b.final_phi
    );
    let (ra, rb) = (a.trajectory.rotation_deg, b.trajectory.rotation_deg);
    assert!((ra - rb).abs() < 0.05, "{ra} {rb}");
    let (sa, sb) = (a.trajectory.steps as f64, b.trajectory.steps as f64);
    assert!((sa - sb).abs() < 0.05 * sa, "{sa} {sb}");
}

#[test]
fn the_octagon_with_mu_1_rolls_far_from_delta_90() {
    // No edge is push-stable unless 67.5 < delta < 112.5: at delta 30 the part keeps turning.
    let r = push(&octagon(), 10.0, 30.0, 0.3);
    assert_eq!(r.end, End::Rolling, "{r:?}");
    assert!(r.trajectory.rotation_deg.abs() >= 360.0);
    // And it settles at delta 90.
    let r = push(&octagon(), 10.0, 90.0, 0.3);
    assert_eq!(r.stable_edge(), Some(0));
}

#[test]
fn the_same_move_gives_the_same_result() {
    let a = push(&triangle(1.0), 300.0, 120.0, 0.4);
    let b = push(&triangle(1.0), 300.0, 120.0, 0.4);
    assert_eq!(a, b);
}

#[test]
fn squeezes_are_not_available_yet_and_bad_pushes_are_refused() {
    let mv = |motion, delta, delay| Move {
        motion,
        phi: 0.0,
        delta,
        delay,
    };
    let f = Friction {
        finger_mu: 0.25,
        table_mu: 0.3,
    };
    let s = Settings::default();
    let p = square(1.0);
    // A delay only where a finger pushes alone for it; a delay within the push length.
    for m in [Motion::Squeeze, Motion::PushGrasp] {
        let e = simulate(&p, &mv(m, 90.0, Some(5.0)), f, &s).unwrap_err();
        assert!(
            e.to_string()
                .contains("--delay applies only to offset and offset2"),
            "{e}"
        );
    }
    for d in [-1.0, f64::NAN, 1e6] {
        let e = simulate(&p, &mv(Motion::Offset, 90.0, Some(d)), f, &s).unwrap_err();
        assert!(e.to_string().starts_with("--delay: "), "{e}");
    }
    for m in [
        Motion::Squeeze,
        Motion::Offset,
        Motion::Offset2,
        Motion::PushGrasp,
    ] {
        for delta in [0.0, 180.0, f64::NAN] {
            assert!(matches!(
                simulate(&p, &mv(m, delta, None), f, &s),
                Err(SimError::BadMove(_))
            ));
        }
    }
    for delta in [0.0, 180.0, -10.0, f64::NAN] {
        assert!(matches!(
            simulate(&p, &mv(Motion::Push, delta, None), f, &s),
            Err(SimError::BadMove(_))
        ));
    }
    assert!(matches!(
        simulate(&p, &mv(Motion::Push, 90.0, Some(1.0)), f, &s),
        Err(SimError::BadMove(_))
    ));
}

/// Denser snapshots (the viewer's animation) are the same run: every number of the result is
/// unchanged, the first and last snapshots too (a squeeze's usual ones all), and no two dense
/// ones are further apart than asked; for a push and a squeeze.
#[test]
fn denser_snapshots_do_not_change_the_run() {
    let tri = triangle(1.0);
    for motion in [Motion::Push, Motion::Squeeze] {
        let mv = Move {
            motion,
            phi: if motion == Motion::Push { 230.0 } else { 10.0 },
            delta: if motion == Motion::Push { 45.0 } else { 90.0 },
            delay: None,
        };
        let friction = Friction {
            finger_mu: tri.mu(),
            table_mu: 0.3,
        };
        let plain = simulate(&tri, &mv, friction, &Settings::default()).unwrap();
        let every = 1.0 / 30.0;
        let dense = Settings {
            snapshot_every_s: every,
            ..Settings::default()
        };
        let dense = simulate(&tri, &mv, friction, &dense).unwrap();
        assert_eq!(
            (
                plain.end,
                plain.final_phi,
                &plain.fingers,
                &plain.trajectory
            ),
            (
                dense.end,
                dense.final_phi,
                &dense.fingers,
                &dense.trajectory
            ),
            "{motion:?}"
        );
        assert!(
            dense.snapshots.len() > 2 * plain.snapshots.len(),
            "{motion:?}"
        );
        // (A push's usual spacing counts from the last snapshot, so only its first and last
        // are the same; a squeeze's every 24 steps are all kept.)
        assert_eq!(plain.snapshots.first(), dense.snapshots.first());
        assert_eq!(plain.snapshots.last(), dense.snapshots.last());
        if motion == Motion::Squeeze {
            for s in &plain.snapshots {
                assert!(dense.snapshots.contains(s), "{motion:?}: {s:?}");
            }
        }
        // (A push snapshots the rest pose and the first contact, then regularly.)
        let from = if motion == Motion::Push { 1 } else { 0 };
        for w in dense.snapshots[from..].windows(2) {
            // (To one step of the engine.)
            let step = Settings::default().dt;
            assert!(
                w[1].time_s - w[0].time_s <= every + step + 1e-9,
                "{motion:?}: {w:?}"
            );
        }
    }
}
