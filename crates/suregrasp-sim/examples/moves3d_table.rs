//! Runs every candidate of every pose's plan of the shipped meshes on the 3-D body and prints
//! the README's table (the recommended move, predicted against simulated grasp, tilt; how many
//! accepted and tip-rejected candidates tipped), then every candidate that disagreed:
//! `cargo run --release -p suregrasp-sim --example moves3d_table [-- OPTIONS]`.
//!
//! Two settings: the fingers over each pose's whole height with the table friction at the
//! tipping check's default bound 0.5 (the plans `plan MESH --mu 0.3` makes); and the fingers
//! raised, from 90% of the lowest pose's height up, with the table friction 1.0 (the plans
//! `--finger-band` and `--table-mu 1` make). The simulated table friction is the bound, the
//! worst case for tipping.
//!
//! Options (for the sensitivity numbers in `moves3d`'s docs): `--yaw F` and `--tilt F` (the
//! harness's inertia factors), `--fixed-speed` (the planar harness's speeds, not scaled to
//! the part), `--jobs N` (threads, default 2), `--list` (every candidate's line).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_mesh::plan::{plan_poses, PosePlan, PoseRequest};
use suregrasp_mesh::{analyse, mass_properties, Mesh, Unit};
use suregrasp_sim::moves3d::{check_candidate, CandidateCheck, PosedPart, Settings3d};
use suregrasp_sim::Friction;

const MESHES: [&str; 4] = ["bracket.stl", "hex-nut.stl", "wedge.stl", "t-part.obj"];
const MU: f64 = 0.3;

struct Scenario {
    name: &'static str,
    table_mu: f64,
    /// Lower end of the band as a fraction of the lowest pose's height (`None`: the default
    /// band, the table to each pose's top).
    raised: Option<f64>,
}

const SCENARIOS: [Scenario; 2] = [
    Scenario {
        name: "fingers over the whole height, table mu 0.5",
        table_mu: 0.5,
        raised: None,
    },
    Scenario {
        name: "fingers from 90% of the lowest pose's height up, table mu 1.0",
        table_mu: 1.0,
        raised: Some(0.9),
    },
];

/// One pose's plan and every candidate's run.
struct PoseRuns {
    plan: PosePlan,
    /// Why the pose's planar part could not be put on the 3-D body, if it could not.
    refused: Option<String>,
    runs: Vec<CandidateCheck>,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse::<f64>().ok())
    };
    let mut s = Settings3d::default();
    if let Some(y) = value("--yaw") {
        s.harness.yaw_inertia_factor = y;
    }
    if let Some(t) = value("--tilt") {
        s.harness.tilt_inertia_factor = t;
    }
    s.scale_speeds = !args.iter().any(|a| a == "--fixed-speed");
    let jobs = value("--jobs").map_or(2, |j| j.max(1.0) as usize);
    let list = args.iter().any(|a| a == "--list");
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../parts/meshes/");
    let t0 = Instant::now();
    let mut results: Vec<(&str, Vec<Vec<PoseRuns>>)> = Vec::new();
    for name in MESHES {
        let mesh = Mesh::read(format!("{root}{name}"), Unit::Mm).expect("a shipped mesh");
        let per: Vec<Vec<PoseRuns>> = SCENARIOS
            .iter()
            .map(|sc| run_mesh(name, &mesh, sc, &s, jobs))
            .collect();
        results.push((name, per));
    }
    let elapsed = t0.elapsed().as_secs_f64();

    println!(
        "| mesh | pose (p, height) | recommended move | predicted grasp | in 3-D | max tilt (deg) | \
         accepted: tipped, grasp as predicted | tip-rejected: tipped | raised band: accepted \
         tipped | raised band: tip-rejected tipped |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut refused = Vec::new();
    let mut not_run = Vec::new();
    for (name, per) in &results {
        let (full, raised) = (&per[0], &per[1]);
        for (k, pr) in full.iter().enumerate() {
            let p = &pr.plan;
            let head = format!(
                "| {} | {} ({:.3}, {:.0} mm) |",
                name.split('.').next().unwrap_or(name),
                p.index,
                p.pose.probability,
                p.pose.top * 1e3
            );
            let rec = p
                .result
                .as_ref()
                .ok()
                .and_then(|r| r.recommended)
                .and_then(|i| pr.runs.get(i));
            let rec_cells = match rec {
                Some(c) => format!(
                    " {} phi {:.2} delta {:.2} | {} at {:.1} | {} at {:.1} | {:.1} |",
                    c.grasp_type,
                    c.mv.phi,
                    c.mv.delta,
                    c.label,
                    c.final_phi,
                    c.simulated,
                    c.run.result.final_phi,
                    c.run.max_tilt_deg
                ),
                None => " none: every candidate tip-rejected | | | |".into(),
            };
            let acc: Vec<&CandidateCheck> = pr.runs.iter().filter(|c| c.tip_safe).collect();
            let rej: Vec<&CandidateCheck> = pr.runs.iter().filter(|c| !c.tip_safe).collect();
            let tipped = |v: &[&CandidateCheck]| v.iter().filter(|c| c.run.tipped).count();
            let acc_cell = if let Some(e) = &pr.refused {
                not_run.push(format!("{name} pose {}, whole height: {e}", k + 1));
                "not run: the hull is not the part in the band".to_string()
            } else if acc.is_empty() {
                "-".to_string()
            } else {
                format!(
                    "{} of {}, {} of {}",
                    tipped(&acc),
                    acc.len(),
                    acc.iter().filter(|c| c.grasp_agrees).count(),
                    acc.len()
                )
            };
            let rej_cell = if rej.is_empty() {
                "-".to_string()
            } else {
                format!("{} of {}", tipped(&rej), rej.len())
            };
            let (ra, rr) = match raised.get(k) {
                Some(PoseRuns {
                    plan: PosePlan { result: Err(e), .. },
                    ..
                }) => {
                    refused.push(format!("{name} pose {}: {e}", k + 1));
                    ("no planar part".into(), String::new())
                }
                Some(PoseRuns {
                    refused: Some(e), ..
                }) => {
                    not_run.push(format!("{name} pose {}, raised band: {e}", k + 1));
                    (
                        "not run: the hull is not the part in the band".into(),
                        String::new(),
                    )
                }
                Some(rp) => {
                    let a: Vec<&CandidateCheck> = rp.runs.iter().filter(|c| c.tip_safe).collect();
                    let r: Vec<&CandidateCheck> = rp.runs.iter().filter(|c| !c.tip_safe).collect();
                    let cell = |v: &[&CandidateCheck]| {
                        if v.is_empty() {
                            "-".to_string()
                        } else {
                            format!("{} of {}", tipped(v), v.len())
                        }
                    };
                    (cell(&a), cell(&r))
                }
                None => ("no such pose".into(), String::new()),
            };
            println!("{head}{rec_cells} {acc_cell} | {rej_cell} | {ra} | {rr} |");
        }
    }
    println!("\nposes with no planar part in the raised band:");
    for r in &refused {
        println!("  {r}");
    }
    println!("\nposes not run on the 3-D body:");
    for r in &not_run {
        println!("  {r}");
    }
    for (sc, label) in SCENARIOS.iter().zip([0, 1]) {
        let all: Vec<&CandidateCheck> = results
            .iter()
            .flat_map(|(_, per)| per[label].iter().flat_map(|p| p.runs.iter()))
            .collect();
        let (acc, rej): (Vec<&CandidateCheck>, Vec<&CandidateCheck>) =
            all.iter().partition(|c| c.tip_safe);
        let first_push = |c: &&&CandidateCheck| c.grasp_type != "squeeze-grasp";
        println!(
            "\n{}: {} candidates; accepted {} (tipped {}, grasp as predicted {}); tip-rejected {} \
             (tipped {}; of the {} that push with one finger first, {} tipped)",
            sc.name,
            all.len(),
            acc.len(),
            acc.iter().filter(|c| c.run.tipped).count(),
            acc.iter().filter(|c| c.grasp_agrees).count(),
            rej.len(),
            rej.iter().filter(|c| c.run.tipped).count(),
            rej.iter().filter(first_push).count(),
            rej.iter()
                .filter(first_push)
                .filter(|c| c.run.tipped)
                .count(),
        );
        let max_acc_tilt = acc.iter().map(|c| c.run.max_tilt_deg).fold(0.0, f64::max);
        println!("  largest tilt of an accepted candidate: {max_acc_tilt:.1} degrees");
    }
    for (sc, label) in SCENARIOS.iter().zip([0, 1]) {
        println!("\n{}: candidates not as predicted, or tipped:", sc.name);
        for (name, per) in &results {
            for pr in &per[label] {
                for (i, c) in pr.runs.iter().enumerate() {
                    if list || !c.grasp_agrees || c.run.tipped {
                        println!(
                            "  {name} pose {} #{} {} {} phi {:.2} delta {:.2}{}: {} -> {} (phi \
                             {:.1}), tilt {:.1}, tip check {}",
                            pr.plan.index,
                            i + 1,
                            c.grasp_type,
                            c.label,
                            c.mv.phi,
                            c.mv.delta,
                            c.mv.delay
                                .map(|d| format!(" delay {d:.1} mm"))
                                .unwrap_or_default(),
                            c.final_phi,
                            c.simulated,
                            c.run.result.final_phi,
                            c.run.max_tilt_deg,
                            if c.tip_safe { "accepts" } else { "rejects" },
                        );
                    }
                }
            }
        }
    }
    println!(
        "\n{:.1} s on {jobs} threads (inertia yaw x{}, tilt x{}, speeds {})",
        elapsed,
        s.harness.yaw_inertia_factor,
        s.harness.tilt_inertia_factor,
        if s.scale_speeds { "scaled" } else { "fixed" }
    );
}

/// Every pose's plan of `mesh` under `sc`, every candidate run on its body.
fn run_mesh(name: &str, mesh: &Mesh, sc: &Scenario, s: &Settings3d, jobs: usize) -> Vec<PoseRuns> {
    let mp = mass_properties(mesh);
    let a = analyse(mesh, mp.centre_of_mass).expect("a shipped mesh has poses");
    let band = sc.raised.map(|f| {
        let lo = a.poses.iter().map(|p| p.top).fold(f64::INFINITY, f64::min);
        let hi = a.poses.iter().map(|p| p.top).fold(0.0, f64::max);
        (f * lo, hi)
    });
    let req = PoseRequest {
        band,
        uncertainty: Uncertainty::exact(MU),
        table_mu_max: sc.table_mu,
        avoid: vec![],
        cof_radius_mm: 0.0,
    };
    let plans = plan_poses(name, mesh, mp.centre_of_mass, &req).expect("plans");
    let posed: Vec<Result<PosedPart, String>> = plans
        .iter()
        .map(|p| PosedPart::from_plan(&a.hull, &mp, p, s).map_err(|e| e.to_string()))
        .collect();
    let jobs_list: Vec<(usize, usize)> = plans
        .iter()
        .enumerate()
        .flat_map(|(k, p)| {
            let n = p.result.as_ref().map_or(0, |r| r.plan.ranked().len());
            (0..n).map(move |i| (k, i))
        })
        .collect();
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<CandidateCheck>>> = Mutex::new(vec![None; jobs_list.len()]);
    let friction = Friction {
        finger_mu: MU,
        table_mu: sc.table_mu,
    };
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| loop {
                let j = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(k, i)) = jobs_list.get(j) else {
                    break;
                };
                let (Ok(pp), Ok(r)) = (&posed[k], &plans[k].result) else {
                    continue;
                };
                let c = check_candidate(pp, r, i, friction).expect("a plan's move runs");
                out.lock().expect("no panics while held")[j] = Some(c);
            });
        }
    });
    let mut runs: Vec<Vec<CandidateCheck>> = plans.iter().map(|_| Vec::new()).collect();
    for ((k, _), c) in jobs_list
        .iter()
        .zip(out.into_inner().expect("threads done"))
    {
        runs[*k].extend(c);
    }
    plans
        .into_iter()
        .zip(posed)
        .zip(runs)
        .map(|((plan, posed), runs)| PoseRuns {
            refused: posed.err().filter(|_| plan.result.is_ok()),
            plan,
            runs,
        })
        .collect()
}
