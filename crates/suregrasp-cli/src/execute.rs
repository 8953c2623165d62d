//! `suregrasp execute PLAN.json`: run a planned motion (a plan document written by `plan
//! --setup ... --json`) in the physics simulation at the part's real size, with its errors
//! drawn inside the plan's bounds, and report the success rate, the distance pushed against
//! the bound, and any touch of a finger's end or an obstacle.

use crate::output::{write_file, Out};
use crate::request::bad;
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use serde_json::Value;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use suregrasp_core::part::Part;
use suregrasp_core::setup::{Placement, XyUncertainty};
use suregrasp_sim::execute::{
    run_many, Bounds, Draw, ExecResult, ExecSettings, Execution, PushToCheck, Waypoint,
};

#[derive(Args, Debug)]
pub struct ExecuteArgs {
    /// A plan document with motions (`plan PART --setup SETUP --json PLAN.json`).
    pub plan: PathBuf,
    /// Executions to run.
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub samples: usize,
    /// Seed of the draws: the same seed gives the same draws and the same report.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// The candidate to run, by its rank in the plan's executable ranking (default: the
    /// recommended one, rank 1).
    #[arg(long, value_name = "K", default_value_t = 1)]
    pub rank: usize,
    /// Scale every drawn error by X (1: inside the plan's bounds; above 1, beyond them, to see
    /// failures appear).
    #[arg(long, value_name = "X", default_value_t = 1.0)]
    pub error_scale: f64,
    /// Simulation threads (default: the number of cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Write the report (every execution) as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

/// A plan document's field, or a message naming it.
fn at<'v>(v: &'v Value, path: &str, label: &str) -> Result<&'v Value> {
    let mut cur = v;
    for key in path.split('.') {
        cur = match (key.parse::<usize>(), cur) {
            (Ok(i), Value::Array(a)) => a.get(i),
            (_, Value::Object(m)) => m.get(key),
            _ => None,
        }
        .ok_or_else(|| {
            bad(format!(
                "{label}: field \"{path}\" is missing: expected a plan document written by `suregrasp plan PART --setup SETUP --json FILE`"
            ))
        })?;
    }
    Ok(cur)
}

fn num(v: &Value, path: &str, label: &str) -> Result<f64> {
    at(v, path, label)?
        .as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            bad(format!(
                "{label}: field \"{path}\": expected a finite number"
            ))
        })
}

fn point(v: &Value, path: &str, label: &str) -> Result<[f64; 2]> {
    Ok([
        num(v, &format!("{path}.0"), label)?,
        num(v, &format!("{path}.1"), label)?,
    ])
}

fn points(v: &Value, path: &str, label: &str) -> Result<Vec<[f64; 2]>> {
    let n = at(v, path, label)?
        .as_array()
        .ok_or_else(|| {
            bad(format!(
                "{label}: field \"{path}\": expected a list of points"
            ))
        })?
        .len();
    (0..n)
        .map(|i| point(v, &format!("{path}.{i}"), label))
        .collect()
}

/// What `execute` runs: the motion, the bounds its draws stay in, and what it was ranked.
struct Planned {
    exec: Execution,
    bounds: Bounds,
    grasp_type: String,
    label: String,
    label_json: Value,
    executable: bool,
    /// The plan's residual: where the COF may end along the fingers.
    along: [f64; 2],
}

/// A grasp label of the plan document (`{"plane1": {"edge": 1, ...}, "plane2": {"vertex":
/// 3, ...}}`) as the text outputs write it: `(e1,V3)`.
fn label_words(v: &Value) -> String {
    let side = |k: &str| {
        let s = v.get(k);
        match (
            s.and_then(|x| x.get("edge")).and_then(Value::as_u64),
            s.and_then(|x| x.get("vertex")).and_then(Value::as_u64),
        ) {
            (Some(e), _) => format!("e{e}"),
            (_, Some(n)) => format!("V{n}"),
            _ => "?".into(),
        }
    };
    format!("({},{})", side("plane1"), side("plane2"))
}

fn read_plan(path: &Path, rank: usize) -> Result<Planned> {
    let label = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("{label}: cannot read the plan: {e}")))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| {
        bad(format!(
            "{label}: not a plan document (line {}, column {}: {e})",
            e.line(),
            e.column()
        ))
    })?;
    if at(&v, "kind", &label)?.as_str() != Some("plan") {
        return Err(bad(format!("{label}: field \"kind\": not a plan document")));
    }
    let vertices = points(&v, "part.vertices", &label)?;
    let cof = point(&v, "part.cof", &label)?;
    let mu = num(&v, "part.mu", &label)?;
    let name = at(&v, "part.name", &label)?.as_str().unwrap_or("part");
    let (part, _) = Part::new(name, &vertices, Some(cof), mu)
        .map_err(|e| bad(format!("{label}: field \"part\": {e}")))?;
    let (mu_min, mu_max, u_phi, u_ori, u_delta) = match v.get("uncertainty") {
        Some(_) => (
            num(&v, "uncertainty.mu_min", &label)?,
            num(&v, "uncertainty.mu_max", &label)?,
            num(&v, "uncertainty.phi", &label)?,
            num(&v, "uncertainty.ori", &label)?,
            num(&v, "uncertainty.delta", &label)?,
        ),
        None => (mu, mu, 0.0, 0.0, 0.0),
    };
    let s = "execution.setup";
    let xy = if at(&v, &format!("{s}.placement.xy"), &label)?
        .get("disk")
        .is_some()
    {
        XyUncertainty::Disk {
            radius: num(&v, &format!("{s}.placement.xy.disk.radius"), &label)?,
        }
    } else {
        XyUncertainty::Box {
            half: point(&v, &format!("{s}.placement.xy.box.half"), &label)?,
            angle: num(&v, &format!("{s}.placement.xy.box.angle"), &label)?,
        }
    };
    let placement = Placement {
        x: num(&v, &format!("{s}.placement.x"), &label)?,
        y: num(&v, &format!("{s}.placement.y"), &label)?,
        theta: num(&v, &format!("{s}.placement.theta"), &label)?,
        xy,
    };
    let n_obst = at(&v, &format!("{s}.obstacles"), &label)?
        .as_array()
        .map_or(0, Vec::len);
    let obstacles = (0..n_obst)
        .map(|k| points(&v, &format!("{s}.obstacles.{k}.vertices"), &label))
        .collect::<Result<Vec<_>>>()?;
    let ranking = at(&v, "execution.ranking", &label)?
        .as_array()
        .map_or(0, Vec::len);
    if rank == 0 || rank > ranking {
        return Err(bad(format!(
            "--rank {rank}: {label} has {ranking} candidates in its executable ranking (1 to {ranking})"
        )));
    }
    let c = format!("execution.ranking.{}", rank - 1);
    let n_way = at(&v, &format!("{c}.motion.waypoints"), &label)?
        .as_array()
        .map_or(0, Vec::len);
    if n_way < 2 {
        return Err(bad(format!(
            "{label}: candidate {rank} has no motion to run (no bound makes its waypoints: see its rejections)"
        )));
    }
    let waypoints = (0..n_way)
        .map(|k| {
            let w = format!("{c}.motion.waypoints.{k}");
            Ok(Waypoint {
                centre: point(&v, &format!("{w}.centre"), &label)?,
                heading_deg: num(&v, &format!("{w}.heading_deg"), &label)?,
                opening: num(&v, &format!("{w}.opening"), &label)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let grasp_type = at(&v, &format!("{c}.grasp_type"), &label)?
        .as_str()
        .unwrap_or("")
        .to_string();
    // The push to check: the first finger's, when only one can be first.
    let pushes = at(&v, &format!("{c}.motion.pushes"), &label)?
        .as_array()
        .cloned()
        .unwrap_or_default();
    let push = match pushes.as_slice() {
        [p] => match (
            p.get("finger").and_then(Value::as_u64),
            p.get("to_phi").and_then(Value::as_f64),
            p.get("until_settled").and_then(Value::as_f64),
        ) {
            (Some(f), Some(xi), Some(bound)) => Some(PushToCheck {
                finger: f as u8,
                xi,
                bound,
            }),
            _ => None,
        },
        _ => None,
    };
    let exec = Execution {
        part,
        unit_m: num(&v, &format!("{s}.body.unit_m"), &label)?,
        height: num(&v, &format!("{s}.body.height"), &label)?,
        mass_kg: num(&v, &format!("{s}.body.mass_kg"), &label)?,
        finger_length: num(&v, &format!("{s}.gripper.finger_length"), &label)?,
        finger_thickness: num(&v, &format!("{s}.gripper.finger_thickness"), &label)?,
        waypoints,
        final_phi: num(&v, &format!("{c}.motion.final.final_phi"), &label)?,
        push,
        obstacles,
    };
    let bounds = Bounds {
        placement,
        ori: u_ori,
        gripper_phi: u_phi,
        delta: u_delta,
        mu: [mu_min, mu_max],
        positioning_error: num(&v, &format!("{s}.gripper.positioning_error"), &label)?,
    };
    Ok(Planned {
        exec,
        bounds,
        label: label_words(at(&v, &format!("{c}.label"), &label)?),
        label_json: at(&v, &format!("{c}.label"), &label)?.clone(),
        along: point(&v, &format!("{c}.motion.final.along"), &label)?,
        executable: at(&v, &format!("{c}.executable"), &label)?
            .as_bool()
            .unwrap_or(false),
        grasp_type,
    })
}

#[derive(Serialize)]
struct Sample {
    draw: Draw,
    #[serde(flatten)]
    result: ExecResult,
}

#[derive(Serialize)]
struct Summary {
    samples: usize,
    succeeded: usize,
    success_rate: f64,
    push_bound: Option<f64>,
    largest_push_ratio: Option<f64>,
    largest_push_ratio_adversarial_feet: Option<f64>,
    unsettled_pushes: usize,
    finger_end_touches: usize,
    obstacle_touches: usize,
    /// Executions whose COF ended outside the plan's residual along the fingers (beyond a
    /// touch tolerance of 0.02 units for the grip's penetration).
    outside_residual: usize,
    wall_s: f64,
}

#[derive(Serialize)]
struct Report {
    schema: &'static str,
    kind: &'static str,
    grasp_type: String,
    label: Value,
    error_scale: f64,
    seed: u64,
    settings: ExecSettings,
    summary: Summary,
    executions: Vec<Sample>,
}

/// `suregrasp execute PLAN.json [--samples N] [--seed S] [--rank K] [--error-scale X] [--jobs N] [--json FILE]`.
pub fn execute(a: &ExecuteArgs, out: &mut Out) -> Result<ExitCode> {
    if a.jobs == Some(0) {
        return Err(bad("--jobs: must be at least 1".into()));
    }
    if !(a.error_scale.is_finite() && a.error_scale >= 0.0) {
        return Err(bad(format!(
            "--error-scale: expected a finite number >= 0, got {}",
            a.error_scale
        )));
    }
    if a.samples == 0 {
        return Err(bad("--samples: must be at least 1".into()));
    }
    let p = read_plan(&a.plan, a.rank)?;
    if !p.executable {
        eprintln!(
            "warning: {}: candidate {} is not executable (see its rejections); running it anyway",
            a.plan.display(),
            a.rank
        );
    }
    let jobs = a.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let bar = if std::io::stderr().is_terminal() {
        let b = ProgressBar::with_draw_target(Some(a.samples as u64), ProgressDrawTarget::stderr());
        b.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} executions, {elapsed} ({eta} left)")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b
    } else {
        ProgressBar::hidden()
    };
    let settings = ExecSettings::default();
    let t0 = Instant::now();
    let runs = run_many(
        &p.exec,
        &p.bounds,
        a.samples,
        a.seed,
        a.error_scale,
        jobs,
        &settings,
        &|| bar.inc(1),
    );
    bar.finish_and_clear();
    let wall_s = t0.elapsed().as_secs_f64();
    let mut samples = Vec::new();
    for (i, (draw, r)) in runs.into_iter().enumerate() {
        let result = r.map_err(|e| bad(format!("execution {i}: {e}")))?;
        samples.push((i % 3 == 2, Sample { draw, result }));
    }
    let ratio = |adv: Option<bool>| {
        samples
            .iter()
            .filter(|(x, _)| adv.is_none_or(|a| a == *x))
            .filter_map(|(_, s)| s.result.push_ratio)
            .fold(None, |m: Option<f64>, r| Some(m.map_or(r, |m| m.max(r))))
    };
    let succeeded = samples.iter().filter(|(_, s)| s.result.success).count();
    let summary = Summary {
        samples: a.samples,
        succeeded,
        success_rate: succeeded as f64 / a.samples as f64,
        push_bound: p.exec.push.map(|x| x.bound),
        largest_push_ratio: ratio(None),
        largest_push_ratio_adversarial_feet: ratio(Some(true)),
        unsettled_pushes: samples
            .iter()
            .filter(|(_, s)| s.result.unsettled_push)
            .count(),
        finger_end_touches: samples.iter().filter(|(_, s)| s.result.end_touch).count(),
        obstacle_touches: samples
            .iter()
            .filter(|(_, s)| s.result.obstacle.is_some())
            .count(),
        outside_residual: samples
            .iter()
            .filter(|(_, s)| !(p.along[0] - 0.02..=p.along[1] + 0.02).contains(&s.result.cof_along))
            .count(),
        wall_s,
    };
    let f = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.3}"));
    out.line(&format!(
        "{} {} of {}: {}/{} succeeded ({:.1} %), largest push / bound {} (adversarial feet {}), bound {}, unsettled pushes {}, finger-end touches {}, obstacle touches {}, outside the residual along the fingers {}, {:.1} s on {jobs} threads",
        p.grasp_type,
        p.label,
        p.exec.part.name(),
        succeeded,
        a.samples,
        100.0 * summary.success_rate,
        f(summary.largest_push_ratio),
        f(summary.largest_push_ratio_adversarial_feet),
        f(summary.push_bound),
        summary.unsettled_pushes,
        summary.finger_end_touches,
        summary.obstacle_touches,
        summary.outside_residual,
        wall_s
    ))?;
    if let Some(path) = &a.json {
        let report = Report {
            schema: suregrasp_core::report::SCHEMA,
            kind: "execution",
            grasp_type: p.grasp_type.clone(),
            label: p.label_json.clone(),
            error_scale: a.error_scale,
            seed: a.seed,
            settings,
            summary,
            executions: samples.into_iter().map(|(_, s)| s).collect(),
        };
        let text = serde_json::to_string_pretty(&report).context("cannot serialize the report")?;
        write_file(path, text + "\n")?;
    }
    Ok(ExitCode::SUCCESS)
}
