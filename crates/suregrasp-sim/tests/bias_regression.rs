//! The case that exposed rapier's friction bias (see "Modelling choices" in the crate docs):
//! triangle (0,0), (0.10,0), (0.03,0.06) m, COF (0.06, 0.015), finger mu 0.25, table mu 0.3,
//! contact at the vertex (0,0), finger normal at 20 degrees and push direction 20 degrees in the
//! table frame. R_p passes 6 degrees left of the COF and the friction cone straddles it, so
//! Mason's rule says clockwise (an independent quasi-static solver: -0.68 degrees after 10 mm).
//! With the part's natural inertia rapier turns it counter-clockwise (+2.4 degrees); with the
//! yaw inertia inflated 10x alone it is undecided (within 0.1 degrees); with the harness's
//! settings (yaw x100, tilt x10) it turns clockwise (-0.54 degrees).

use suregrasp_sim::world::{FingerSpec, Pose2, Scene, SimPart};
use suregrasp_sim::Settings;

/// Yaw (degrees, counter-clockwise positive) after 10 mm of finger travel past first contact.
fn yaw_after_10mm(settings: &Settings) -> f64 {
    let part = SimPart {
        vertices: vec![[0.0, 0.0], [0.10, 0.0], [0.03, 0.06]],
        cof: [0.06, 0.015],
    };
    let normal = 20f64.to_radians();
    let push = 20f64.to_radians();
    let n = [normal.cos(), normal.sin()];
    let gap = 0.001;
    let finger = FingerSpec {
        // d = n turned clockwise by 90 degrees, so that the part lies to its left.
        dir: [n[1], -n[0]],
        face_point: [-gap * n[0], -gap * n[1]],
        half_length: 0.10,
        velocity: [
            settings.finger_speed * push.cos(),
            settings.finger_speed * push.sin(),
        ],
    };
    let mut scene = Scene::new(
        &part,
        Pose2 {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
        &[finger],
        0.25,
        0.3,
        settings,
    );
    for _ in 0..60 {
        scene.step();
    }
    let start = scene.finger_face_point(0);
    let travel = |scene: &Scene| {
        let f = scene.finger_face_point(0);
        (f[0] - start[0]) * push.cos() + (f[1] - start[1]) * push.sin()
    };
    scene.start_fingers();
    // First contact after `gap` of travel along the normal (the push is along the normal).
    let mut steps = 0;
    while travel(&scene) < gap + 0.010 {
        scene.step();
        steps += 1;
        assert!(steps < 10_000, "the finger never got there");
    }
    scene.part_state().pose.yaw.to_degrees()
}

#[test]
fn harness_settings_turn_clockwise_as_masons_rule_says() {
    let yaw = yaw_after_10mm(&Settings::default());
    eprintln!("harness settings: {yaw:+.3} degrees after 10 mm");
    assert!(yaw < -0.2, "expected a clockwise turn, got {yaw} degrees");
}

#[test]
fn natural_inertia_shows_the_bias() {
    let settings = Settings {
        yaw_inertia_factor: 1.0,
        tilt_inertia_factor: 1.0,
        ..Settings::default()
    };
    let yaw = yaw_after_10mm(&settings);
    eprintln!("natural inertia: {yaw:+.3} degrees after 10 mm");
    assert!(
        yaw > 0.2,
        "expected rapier's biased counter-clockwise turn, got {yaw} degrees"
    );
}

#[test]
fn yaw_inertia_x10_alone_leaves_the_case_undecided() {
    // Why the harness inflates more than the 10x of its starting notes.
    let settings = Settings {
        yaw_inertia_factor: 10.0,
        tilt_inertia_factor: 1.0,
        ..Settings::default()
    };
    let yaw = yaw_after_10mm(&settings);
    eprintln!("yaw x10 alone: {yaw:+.3} degrees after 10 mm");
    assert!(yaw.abs() < 0.2, "got {yaw} degrees");
}
