//! Planned moves on the real 3-D body of the shipped meshes: the tipping check against rapier.
//!
//! For every pose of every shipped mesh (mu 0.3): with the fingers over the pose's whole
//! height and the table at the check's bound (0.5), no candidate the check accepts tips, every
//! pose's recommended move gives its predicted grasp, and an accepted candidate that misses its
//! grasp is one whose guarantee does not survive a small friction uncertainty (and that the
//! planar harness misses too). With the fingers raised (from 90% of the lowest pose's height
//! up) and a grippy table (1.0), rejected candidates tip and accepted ones still do not.
//! `examples/moves3d_table.rs` runs every candidate and prints the README's table.

use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::{Label, Move as DiagramMove};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_mesh::hull::Hull;
use suregrasp_mesh::plan::{plan_poses, PosePlan, PoseRequest};
use suregrasp_mesh::{analyse, mass_properties, shapes, MassProperties, Mesh, Unit};
use suregrasp_sim::moves3d::{check_candidate, motion_for, CandidateCheck, PosedPart, Settings3d};
use suregrasp_sim::{simulate, validate, Friction, Motion, Move, Settings};

const MU: f64 = 0.3;

fn shipped(name: &str) -> Mesh {
    let bytes: &[u8] = match name {
        "bracket.stl" => include_bytes!("../../../parts/meshes/bracket.stl"),
        "hex-nut.stl" => include_bytes!("../../../parts/meshes/hex-nut.stl"),
        "wedge.stl" => include_bytes!("../../../parts/meshes/wedge.stl"),
        "t-part.obj" => include_bytes!("../../../parts/meshes/t-part.obj"),
        _ => panic!("no shipped mesh {name}"),
    };
    if name.ends_with(".obj") {
        Mesh::from_obj(bytes, Unit::Mm).unwrap()
    } else {
        Mesh::from_stl(bytes, Unit::Mm).unwrap()
    }
}

struct Planned {
    hull: Hull,
    mp: MassProperties,
    plans: Vec<PosePlan>,
}

/// Every pose's plan; `raised`: the fingers from 90% of the lowest pose's height up.
fn planned(name: &str, table_mu_max: f64, raised: bool) -> Planned {
    let mesh = shipped(name);
    let mp = mass_properties(&mesh);
    let a = analyse(&mesh, mp.centre_of_mass).unwrap();
    let band = raised.then(|| {
        let lo = a.poses.iter().map(|p| p.top).fold(f64::INFINITY, f64::min);
        let hi = a.poses.iter().map(|p| p.top).fold(0.0, f64::max);
        (0.9 * lo, hi)
    });
    let req = PoseRequest {
        band,
        uncertainty: Uncertainty::exact(MU),
        table_mu_max,
        avoid: vec![],
        cof_radius_mm: 0.0,
    };
    let plans = plan_poses(name, &mesh, mp.centre_of_mass, &req).unwrap();
    Planned {
        hull: a.hull,
        mp,
        plans,
    }
}

/// Run candidates `pick(candidate index, accepted)` of every pose that has a planar part.
fn run(
    p: &Planned,
    table_mu: f64,
    pick: impl Fn(&PosePlan, usize) -> bool,
) -> Vec<(usize, usize, CandidateCheck)> {
    let s = Settings3d::default();
    let friction = Friction {
        finger_mu: MU,
        table_mu,
    };
    let mut out = Vec::new();
    for plan in &p.plans {
        let Ok(r) = &plan.result else { continue };
        // (Refused where the hull is not the part in the band: see the last test.)
        let Ok(posed) = PosedPart::from_plan(&p.hull, &p.mp, plan, &s) else {
            continue;
        };
        for i in 0..r.tipping.len() {
            if pick(plan, i) {
                let c = check_candidate(&posed, r, i, friction).unwrap();
                out.push((plan.index, i + 1, c));
            }
        }
    }
    out
}

fn line(pose: usize, rank: usize, c: &CandidateCheck) -> String {
    format!(
        "pose {pose} #{rank} {} {} phi {:.2} delta {:.2}: {} (tilt {:.1})",
        c.grasp_type, c.label, c.mv.phi, c.mv.delta, c.simulated, c.run.max_tilt_deg
    )
}

/// Whether the candidate's move keeps its outcome when the friction is only known to within
/// `+- dm` (the analysis under the interval).
fn survives_friction(plan: &PosePlan, rank: usize, dm: f64) -> bool {
    let r = plan.result.as_ref().unwrap();
    let part = r.analysis.part();
    let (kind, c) = r.plan.ranked()[rank - 1];
    let motion = motion_for(kind).unwrap();
    let mv = DiagramMove {
        delta: c.mv.delta,
        phi: c.mv.phi,
    };
    let u = Uncertainty {
        mu_min: MU - dm,
        mu_max: MU + dm,
        ..Uncertainty::exact(MU)
    };
    let robust = Analysis::new(&part.with_mu(MU - dm).unwrap(), &Spec::under(u)).unwrap();
    let q = robust.query(motion, mv);
    let nominal = r.analysis.query(motion, mv);
    q.guaranteed
        && serde_json::to_value(&q.outcome).unwrap()
            == serde_json::to_value(&nominal.outcome).unwrap()
}

/// The same move on the planar harness's prism of the pose's outline (its 10 cm scale: an
/// offset's delay scaled with the part).
fn planar_run(plan: &PosePlan, c: &CandidateCheck, table_mu: f64) -> suregrasp_sim::MoveResult {
    let part = plan.result.as_ref().unwrap().analysis.part();
    let v = part.vertices();
    let d_mm = v
        .iter()
        .flat_map(|a| v.iter().map(move |b| (a[0] - b[0]).hypot(a[1] - b[1])))
        .fold(0.0, f64::max);
    let s = Settings::default();
    let mv = Move {
        delay: c.mv.delay.map(|d| d * s.size_m * 1e3 / d_mm),
        ..c.mv
    };
    let friction = Friction {
        finger_mu: MU,
        table_mu,
    };
    simulate(part, &mv, friction, &s).unwrap()
}

/// Fingers over the whole height, the table at the bound: no accepted candidate tips, the
/// recommendation is reached, and a miss is a move whose guarantee is fragile in friction.
fn accepted_candidates_hold(name: &str) {
    let p = planned(name, 0.5, false);
    let runs = run(&p, 0.5, |plan, i| {
        plan.result.as_ref().unwrap().tipping[i].safe
    });
    assert!(!runs.is_empty(), "{name}: no accepted candidate");
    for (pose, rank, c) in &runs {
        assert!(!c.run.tipped, "{name} {}", line(*pose, *rank, c));
        let plan = &p.plans[pose - 1];
        let recommended = plan.result.as_ref().unwrap().recommended == Some(rank - 1);
        if recommended {
            assert!(
                c.grasp_agrees,
                "{name} recommended: {}",
                line(*pose, *rank, c)
            );
        } else if !c.grasp_agrees {
            // The investigated misses (the wedge's two (e2,e4) push-grasps): large (delta, phi)
            // margins, but the edge the push settles on is stable only for mu within a few
            // hundredths of 0.3, and the planar harness's prism misses them too: the plan's
            // fragility, not the 3-D body's.
            assert!(
                !survives_friction(plan, *rank, 0.02),
                "{name} {} missed its grasp though its guarantee survives mu +- 0.02",
                line(*pose, *rank, c)
            );
            let planar = planar_run(plan, c, 0.5);
            assert_ne!(
                validate::agrees(Some(c.label), &planar),
                Some(true),
                "{name} {}: only the 3-D body missed",
                line(*pose, *rank, c)
            );
        }
    }
}

#[test]
fn bracket_accepted_candidates_hold() {
    accepted_candidates_hold("bracket.stl");
}

#[test]
fn hex_nut_accepted_candidates_hold() {
    accepted_candidates_hold("hex-nut.stl");
}

#[test]
fn wedge_accepted_candidates_hold() {
    accepted_candidates_hold("wedge.stl");
}

#[test]
fn t_part_accepted_candidates_hold() {
    accepted_candidates_hold("t-part.obj");
}

/// Fingers raised, a grippy table: the best-ranked candidate of each grasp type in each pose,
/// accepted or rejected; rejected ones tip (at least one per mesh), accepted ones never.
fn raised_rejections_tip(name: &str) {
    let p = planned(name, 1.0, true);
    let runs = run(&p, 1.0, |plan, i| {
        let r = plan.result.as_ref().unwrap();
        let ranked = r.plan.ranked();
        let safe = r.tipping[i].safe;
        // First of its grasp type and verdict.
        (0..i).all(|j| ranked[j].0 != ranked[i].0 || r.tipping[j].safe != safe)
    });
    let (mut rejected, mut tipped) = (0, 0);
    for (pose, rank, c) in &runs {
        if c.tip_safe {
            assert!(!c.run.tipped, "{name} accepted: {}", line(*pose, *rank, c));
        } else {
            rejected += 1;
            tipped += usize::from(c.run.tipped);
        }
    }
    assert!(
        tipped >= 1,
        "{name}: none of {rejected} rejected candidates tipped: {:#?}",
        runs.iter()
            .map(|(p, r, c)| line(*p, *r, c))
            .collect::<Vec<_>>()
    );
    eprintln!("{name}: {tipped} of {rejected} rejected candidates tipped");
}

#[test]
fn bracket_raised_rejections_tip() {
    raised_rejections_tip("bracket.stl");
}

#[test]
fn hex_nut_raised_rejections_tip() {
    raised_rejections_tip("hex-nut.stl");
}

#[test]
fn wedge_raised_rejections_tip() {
    raised_rejections_tip("wedge.stl");
}

#[test]
fn t_part_raised_rejections_tip() {
    raised_rejections_tip("t-part.obj");
}

#[test]
fn the_t_part_on_its_stem_tips_under_a_push_on_its_bar() {
    // Standing on the stem's end, the bar 30 to 38 mm up: even with the fingers over the whole
    // height they meet only the bar's ends, and pushing them tips the part (the check rejects
    // every candidate of the pose); a squeeze of both fingers at once does not.
    let p = planned("t-part.obj", 0.5, false);
    let stem = p
        .plans
        .iter()
        .find(|pl| pl.pose.com_height > 0.02)
        .expect("the pose on the stem's end");
    let runs = run(&p, 0.5, |pl, _| pl.index == stem.index);
    assert!(runs.iter().all(|(_, _, c)| !c.tip_safe));
    let pushed = |c: &CandidateCheck| c.mv.motion == Motion::PushGrasp;
    // e2 and e4 are the bar's ends.
    let on_bar = |c: &CandidateCheck| {
        matches!(
            c.label,
            Label::Grasp {
                plane1: Feature::Edge(1 | 3),
                ..
            }
        )
    };
    let bar_pushes: Vec<_> = runs
        .iter()
        .filter(|(_, _, c)| pushed(c) && on_bar(c))
        .collect();
    assert!(!bar_pushes.is_empty());
    for (pose, rank, c) in &bar_pushes {
        assert!(c.run.tipped, "{}", line(*pose, *rank, c));
    }
    for (pose, rank, c) in runs
        .iter()
        .filter(|(_, _, c)| c.mv.motion == Motion::Squeeze)
    {
        assert!(!c.run.tipped, "{}", line(*pose, *rank, c));
    }
}

#[test]
fn a_prism_on_its_base_grasps_as_the_planar_harness() {
    // The planar harness's triangle as a real 40 mm prism, 5 mm thick, lying on its base: the
    // 3-D body and the planar prism reach the same grasps as the plan for its squeezes.
    let section = [[0.0, 0.0], [0.04, 0.0], [0.012, 0.01]];
    let (v, t) = shapes::prism(&section, 0.005);
    let mesh = Mesh::new(v, t).unwrap();
    let mp = mass_properties(&mesh);
    let a = analyse(&mesh, mp.centre_of_mass).unwrap();
    let req = PoseRequest {
        band: None,
        uncertainty: Uncertainty::exact(0.25),
        table_mu_max: 0.5,
        avoid: vec![],
        cof_radius_mm: 0.0,
    };
    let plans = plan_poses("triangle", &mesh, mp.centre_of_mass, &req).unwrap();
    let base = plans.iter().find(|p| p.pose.normal[2] < -0.99).unwrap();
    let r = base.result.as_ref().unwrap();
    let part: &Part = r.analysis.part();
    let posed = PosedPart::from_plan(&a.hull, &mp, base, &Settings3d::default()).unwrap();
    let friction = Friction {
        finger_mu: 0.25,
        table_mu: 0.4,
    };
    let squeezes: Vec<_> = r
        .plan
        .ranked()
        .into_iter()
        .filter(|(k, _)| *k == "squeeze-grasp")
        .collect();
    assert!(squeezes.len() >= 2);
    for (_, c) in squeezes {
        let mv = Move {
            motion: Motion::Squeeze,
            phi: c.mv.phi,
            delta: c.mv.delta,
            delay: None,
        };
        let in3d = posed.simulate(&mv, friction).unwrap();
        let planar = simulate(part, &mv, friction, &Settings::default()).unwrap();
        assert_eq!(
            validate::agrees(Some(c.label), &planar),
            Some(true),
            "{}",
            c.label
        );
        assert_eq!(in3d.result.fingers, planar.fingers, "{}", c.label);
        assert!(
            !in3d.tipped && in3d.max_tilt_deg < 2.0,
            "{}",
            in3d.max_tilt_deg
        );
    }
}

/// Every candidate of every shipped mesh in both settings (622 moves, about a minute on 2
/// cores; `examples/moves3d_table.rs` prints them): accepted candidates never tip and almost
/// all reach their grasp; with the fingers raised most one-finger-first rejections tip.
/// Measured (README, "3-D parts"): whole height 0 of 136 accepted tipped, 134 as predicted;
/// raised 0 of 80 tipped, 75 as predicted, 122 of 146 one-finger-first rejections tipped.
#[test]
#[ignore = "a sweep of every candidate: cargo test --release -p suregrasp-sim --test moves3d -- --ignored"]
fn every_candidate_of_every_shipped_mesh() {
    for (table_mu, raised) in [(0.5, false), (1.0, true)] {
        let (mut accepted, mut agreed, mut pushed, mut pushed_tipped) = (0, 0, 0, 0);
        for name in ["bracket.stl", "hex-nut.stl", "wedge.stl", "t-part.obj"] {
            let p = planned(name, table_mu, raised);
            for (pose, rank, c) in run(&p, table_mu, |_, _| true) {
                if c.tip_safe {
                    assert!(!c.run.tipped, "{name} accepted: {}", line(pose, rank, &c));
                    accepted += 1;
                    agreed += usize::from(c.grasp_agrees);
                } else if c.mv.motion != Motion::Squeeze {
                    pushed += 1;
                    pushed_tipped += usize::from(c.run.tipped);
                }
            }
        }
        eprintln!(
            "table mu {table_mu}, raised {raised}: {agreed} of {accepted} accepted as predicted; \
             {pushed_tipped} of {pushed} one-finger-first rejections tipped"
        );
        assert!(agreed * 10 >= accepted * 9, "{agreed} of {accepted}");
        if raised {
            assert!(pushed_tipped * 2 > pushed, "{pushed_tipped} of {pushed}");
        }
    }
}

#[test]
fn a_hull_whose_slice_in_the_band_is_not_the_part_is_refused() {
    // The 3-D body is the mesh's hull, and the fingers meet its slice in the band; the plan is
    // for the part's slice. Over the whole height they are the same (both project to the
    // part's hull), and in the raised band too except on the T part standing up (poses 3-5:
    // above 9 mm the real part is the stem, or the stem and part of the bar, but the hull's
    // faces from the bar's ends to the stem's top reach 2-15 mm further out).
    let mut refused = Vec::new();
    for name in ["bracket.stl", "hex-nut.stl", "wedge.stl", "t-part.obj"] {
        for (table_mu, raised) in [(0.5, false), (1.0, true)] {
            let p = planned(name, table_mu, raised);
            for plan in p.plans.iter().filter(|pl| pl.result.is_ok()) {
                if let Err(e) = PosedPart::from_plan(&p.hull, &p.mp, plan, &Settings3d::default()) {
                    assert!(e.to_string().contains("hull's slice"), "{e}");
                    refused.push((name, raised, plan.index));
                }
            }
        }
    }
    assert_eq!(
        refused,
        [
            ("t-part.obj", true, 3),
            ("t-part.obj", true, 4),
            ("t-part.obj", true, 5)
        ]
    );
}
