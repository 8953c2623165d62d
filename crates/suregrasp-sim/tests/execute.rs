//! Planned motions run open-loop in rapier at the parts' real size (issue 11): for every shipped
//! part and a few random ones, the recommended motion under an uncertainty (orientation,
//! direction, friction interval, the shipped setups' x-y disk and positioning error), with
//! errors drawn inside the bounds, must always reach the promised grasp with no finger-end or
//! obstacle touch and a push within its bound; with errors beyond the bounds failures appear
//! (so the first check could fail).

use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::part::Part;
use suregrasp_core::setup::{Body, Closing, Gripper, Obstacle, Placement, Setup, XyUncertainty};
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_sim::execute::{run_many, Bounds, ExecResult, ExecSettings, Execution};

fn part(name: &str, v: &[[f64; 2]], c: [f64; 2], mu: f64) -> Part {
    Part::new(name, v, Some(c), mu).unwrap().0
}

/// The shipped parts (parts/*.json).
fn shipped() -> Vec<Part> {
    let o: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = (-112.5 + 45.0 * k as f64).to_radians();
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    vec![
        part(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            [2.6, 1.0],
            0.25,
        ),
        part(
            "square",
            &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            [5.0, 5.0],
            0.25,
        ),
        part(
            "rectangle",
            &[[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
            [10.0, 5.0],
            0.25,
        ),
        part(
            "pentagon",
            &[
                [0.0, 0.0],
                [12.0, 0.0],
                [14.0, 6.0],
                [6.0, 11.0],
                [-2.0, 5.0],
            ],
            [5.5, 4.0],
            0.3,
        ),
        part("octagon", &o, [0.0, 0.0], 1.0),
    ]
}

/// A random convex part, about 12 units long, its COF a random convex combination of its
/// vertices.
fn random_convex(seed: u64) -> Part {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut a: Vec<f64> = (0..5)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    a.sort_by(f64::total_cmp);
    let pts: Vec<[f64; 2]> = a.iter().map(|t| [6.0 * t.cos(), 3.5 * t.sin()]).collect();
    let w: Vec<f64> = (0..pts.len()).map(|_| rng.random_range(0.3..1.0)).collect();
    let sw: f64 = w.iter().sum();
    let c = pts.iter().zip(&w).fold([0.0, 0.0], |c, (p, w)| {
        [c[0] + p[0] * w / sw, c[1] + p[1] * w / sw]
    });
    part(&format!("random{seed}"), &pts, c, 0.3)
}

/// The shipped setups (parts/setups/*.json: all the same).
fn setup() -> Setup {
    Setup {
        gripper: Gripper {
            max_opening: 30.0,
            finger_length: 40.0,
            finger_thickness: 1.0,
            closing: Closing::Both { speed_ratio: 1.0 },
            positioning_error: 0.1,
        },
        placement: Placement {
            x: 40.0,
            y: 30.0,
            theta: 20.0,
            xy: XyUncertainty::Disk { radius: 0.5 },
        },
        obstacles: vec![
            Obstacle {
                name: "wall".into(),
                vertices: vec![[0.0, 70.0], [100.0, 70.0], [100.0, 75.0], [0.0, 75.0]],
            },
            Obstacle {
                name: "box".into(),
                vertices: vec![[80.0, 0.0], [95.0, 0.0], [95.0, 20.0], [80.0, 20.0]],
            },
        ],
        body: Body {
            unit_m: 0.01,
            height: 2.0,
            mass_kg: 0.1,
        },
    }
}

fn uncertainty(p: &Part) -> Uncertainty {
    Uncertainty {
        mu_min: p.mu() - 0.05,
        mu_max: p.mu() + 0.05,
        phi: 1.0,
        ori: 2.0,
        delta: 2.0,
    }
}

/// The recommended motion of `p` under its uncertainty, with its margin, its kind and its
/// residual along the fingers.
fn planned(p: &Part) -> Option<(Execution, Bounds, f64, &'static str, [f64; 2])> {
    let u = uncertainty(p);
    let a = Analysis::new(p, &Spec::under(u)).unwrap();
    let s = setup();
    let ep = a.executable_plan(&s).unwrap();
    let best = ep.recommended()?;
    Some((
        Execution::planned(a.part(), &s, &best.motion),
        Bounds::planned(&s, &u),
        best.candidate.margin_deg,
        best.kind,
        best.motion.final_state.along,
    ))
}

fn failed(r: &ExecResult) -> bool {
    !r.success
        || r.end_touch
        || r.obstacle.is_some()
        || r.unsettled_push
        || r.push_ratio.is_some_and(|x| x > 1.0)
}

#[test]
fn planned_motions_succeed_with_errors_inside_their_bounds() {
    let mut parts = shipped();
    parts.extend((0..2).map(|k| random_convex(40 + k)));
    let (mut checked, mut worst) = (0, 0.0_f64);
    for p in &parts {
        let Some((e, b, margin, kind, along)) = planned(p) else {
            // The octagon (mu 1, friction angle 45 deg): every push from a start off its
            // edge-flat line has the friction cone holding the COF (case B), so no bound.
            println!("{}: no executable motion", p.name());
            continue;
        };
        if margin < 3.0 {
            println!("{}: margin {margin:.2} < 3 deg, not checked", p.name());
            continue;
        }
        let runs = run_many(&e, &b, 12, 7, 1.0, 2, &ExecSettings::default(), &|| {});
        for (i, (d, r)) in runs.iter().enumerate() {
            let r = r.as_ref().unwrap();
            assert!(
                !failed(r),
                "{} {kind} run {i}: {r:?} with {d:?} (bound {:?})",
                p.name(),
                e.push
            );
            worst = worst.max(r.push_ratio.unwrap_or(0.0));
            // The COF ends where the plan's residual says, along the fingers (with the grip's
            // penetration and hold, a touch tolerance).
            assert!(
                (along[0] - 0.02..=along[1] + 0.02).contains(&r.cof_along),
                "{} {kind} run {i}: the COF ended {} along the fingers, outside {along:?}",
                p.name(),
                r.cof_along
            );
        }
        let ends: Vec<f64> = runs
            .iter()
            .map(|(_, r)| r.as_ref().unwrap().cof_along)
            .collect();
        println!(
            "{} {kind}: 12/12, largest push / bound {:.3}, COF along the fingers {:.3} to {:.3} within {:.3} to {:.3}",
            p.name(),
            runs.iter()
                .filter_map(|(_, r)| r.as_ref().unwrap().push_ratio)
                .fold(0.0, f64::max),
            ends.iter().copied().fold(f64::INFINITY, f64::min),
            ends.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            along[0],
            along[1]
        );
        checked += 1;
    }
    assert!(checked >= 5, "{checked}");
    // A push was measured somewhere (the check of the bound is not vacuous).
    assert!(worst > 0.1, "{worst}");
}

#[test]
fn errors_beyond_the_bounds_make_failures_appear() {
    // Four times every error: the part turned up to 8 degrees off, the gripper 4, the
    // direction 8, the COF 2 units off, the friction outside its interval.
    let mut failures = 0;
    for p in &shipped()[1..3] {
        let (e, b, _, _, _) = planned(p).unwrap();
        let runs = run_many(&e, &b, 12, 3, 4.0, 2, &ExecSettings::default(), &|| {});
        failures += runs
            .iter()
            .filter(|(_, r)| failed(r.as_ref().unwrap()))
            .count();
    }
    assert!(failures > 0);
}
