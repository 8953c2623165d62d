//! `suregrasp validate`: sample moves across every diagram (push-stability and the five
//! squeezing diagrams), simulate each one as its diagram promises (a push; both fingers at once;
//! a finger first after a drawn delay; push until settled then squeeze) and compare with the
//! prediction; print one set of tables per diagram (Markdown), and optionally the whole report
//! as JSON.

use crate::commands::same_file;
use crate::output::{write_file, Out};
use crate::request::{bad, check_cof_radius, check_mu, load_part_and_cof};
use crate::simulate::check_coefficient;
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use std::collections::BTreeSet;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::Part;
use suregrasp_core::report::{PartReport, SCHEMA};
use suregrasp_sim::validate::{
    diagrams, diagrams_under, draw_cofs, run_trials, sample_moves, DiagramValidation, Stratum,
    DELAY_MM, DELTA_MIN, NEAR_DEG, TABLE_MU_RANGE,
};
use suregrasp_sim::Settings;

#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// The part file (JSON).
    pub part: PathBuf,
    /// Moves per diagram (six diagrams).
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub samples: usize,
    /// Seed of the move sampler: the same seed gives the same moves and the same report.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Finger-part friction coefficient, replacing the file's "mu".
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub mu: Option<f64>,
    /// Use this table friction for every move (default: drawn per move, uniform in 0.2-0.8).
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub table_mu: Option<f64>,
    /// Simulation threads (default: the number of cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// The COF is known only to within R of the file's COF: the diagrams validated are the
    /// ones guaranteed for that disk, and each move is simulated with a COF drawn in it (a
    /// third on its boundary). Replaces a region the file's "cof" gives.
    #[arg(long = "cof-radius", value_name = "R", allow_hyphen_values = true)]
    pub cof_radius: Option<f64>,
    /// Write the whole report (every move) as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

/// Wall-clock numbers of a run (not part of the reproducible report).
#[derive(Clone, Debug, Serialize)]
pub struct Timing {
    /// The diagram (entries of `per_diagram` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diagram: Option<&'static str>,
    /// Threads used.
    pub jobs: usize,
    /// Moves simulated.
    pub moves: usize,
    /// Whole run, seconds.
    pub wall_s: f64,
    /// Per move: mean, median, largest, milliseconds (of one thread).
    pub per_move_mean_ms: f64,
    /// Median per move.
    pub per_move_median_ms: f64,
    /// Largest per move.
    pub per_move_max_ms: f64,
    /// Simulation steps per second of one thread.
    pub steps_per_s: f64,
    /// The same numbers per diagram (whole run only; absent in a diagram's own entry).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub per_diagram: Vec<Timing>,
}

#[derive(Serialize)]
struct ValidationJson<'a> {
    schema: &'static str,
    kind: &'static str,
    part: PartReport,
    samples: usize,
    seed: u64,
    table_mu: Option<f64>,
    settings: &'a Settings,
    diagrams: &'a [DiagramValidation],
    /// The COF region the diagrams are guaranteed for (each trial's `cof` drawn in it).
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<&'a CofRegion>,
    /// Diagrams not validated (none since the squeeze simulation; kept for readers of the
    /// earlier reports).
    not_validated: Vec<&'static str>,
    timing: Timing,
}

/// The seed of diagram `k`'s sampler: the push-stability diagram (k = 0) keeps the given one,
/// so its moves are those of the reports made before the squeezing diagrams were validated.
fn diagram_seed(seed: u64, k: usize) -> u64 {
    seed.wrapping_add((k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// `suregrasp validate PART [--samples N] [--seed S] [--mu X] [--table-mu X] [--jobs N] [--json FILE]`.
pub fn validate(a: &ValidateArgs, out: &mut Out) -> Result<ExitCode> {
    let mu = check_mu(a.mu)?;
    let table_mu = check_coefficient("--table-mu", a.table_mu)?;
    if a.samples == 0 {
        return Err(bad("--samples: must be at least 1".into()));
    }
    if a.jobs == Some(0) {
        return Err(bad("--jobs: must be at least 1".into()));
    }
    if let Some(p) = &a.json {
        if same_file(p, &a.part) {
            return Err(bad(format!(
                "--json {}: that is the part file; refusing to overwrite it",
                p.display()
            )));
        }
    }
    check_cof_radius(a.cof_radius)?;
    let (part, file_region) = load_part_and_cof(&a.part, mu)?;
    let region = match a.cof_radius {
        None => file_region,
        Some(radius) => {
            let disk = CofRegion::Disk {
                center: part.cof(),
                radius,
            };
            disk.validate(&part).map_err(|e| {
                bad(format!(
                    "--cof-radius {radius}: {}: {}",
                    a.part.display(),
                    e.message
                ))
            })?;
            disk
        }
    };
    let jobs = a.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let settings = Settings::default();
    let all = if region.is_point() {
        diagrams(&part)
    } else {
        diagrams_under(&part, &region)
    };
    let samples: Vec<_> = all
        .iter()
        .enumerate()
        .map(|(k, d)| {
            let mut s = sample_moves(d, a.samples, diagram_seed(a.seed, k), table_mu);
            draw_cofs(&mut s, &part, &region, diagram_seed(a.seed, k));
            s
        })
        .collect();
    let total: usize = samples.iter().map(|s| s.len()).sum();

    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} moves (eta {eta})",
        )
        .expect("a valid template"),
    );
    let t_all = Instant::now();
    let mut validation = Vec::new();
    let mut timings = Vec::new();
    let mut all_times = Vec::new();
    let mut all_steps = 0;
    for (d, s) in all.iter().zip(&samples) {
        bar.set_prefix(format!("{} {}", part.name(), d.kind.name()));
        let t0 = Instant::now();
        let results = run_trials(&part, s, &settings, jobs, &|| bar.inc(1))
            .map_err(crate::simulate::sim_error)?;
        let wall = t0.elapsed();
        let steps: usize = results.iter().map(|(t, _)| t.steps).sum();
        let times: Vec<Duration> = results.iter().map(|(_, d)| *d).collect();
        all_steps += steps;
        all_times.extend(times.iter().copied());
        timings.push(Timing {
            diagram: Some(d.kind.name()),
            ..timing(jobs, &times, wall, steps)
        });
        let trials = results.into_iter().map(|(t, _)| t).collect();
        validation.push(DiagramValidation::new(d.kind.name(), trials));
    }
    let mut timing = timing(jobs, &all_times, t_all.elapsed(), all_steps);
    bar.finish_and_clear();

    if !region.is_point() {
        out.line(&format!(
            "{}: the diagrams guaranteed for every COF in the region ({region}); each move simulated with a COF drawn in it.",
            part.name()
        ))?;
        out.line("")?;
    }
    for (v, t) in validation.iter().zip(&timings) {
        for line in tables(&part, a, v, t) {
            out.line(&line)?;
        }
        out.line("")?;
    }
    out.line(&format!(
        "Total: {} moves in {:.1} s wall on {} thread(s); per move {:.0} ms mean, {:.0} ms max.",
        timing.moves, timing.wall_s, timing.jobs, timing.per_move_mean_ms, timing.per_move_max_ms
    ))?;
    timing.per_diagram = timings;
    if let Some(p) = &a.json {
        let doc = ValidationJson {
            schema: SCHEMA,
            kind: "validation",
            part: PartReport::new(&part),
            samples: a.samples,
            seed: a.seed,
            table_mu,
            settings: &settings,
            diagrams: &validation,
            cof_region: (!region.is_point()).then_some(&region),
            not_validated: Vec::new(),
            timing,
        };
        let mut json = serde_json::to_string_pretty(&doc).context("cannot serialize the report")?;
        json.push('\n');
        write_file(p, json)?;
        out.line(&format!("wrote {}", p.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn timing(jobs: usize, times: &[Duration], wall: Duration, steps: usize) -> Timing {
    let mut ms: Vec<f64> = times.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let n = ms.len().max(1) as f64;
    let total_s: f64 = ms.iter().sum::<f64>() / 1e3;
    Timing {
        diagram: None,
        jobs,
        moves: ms.len(),
        wall_s: wall.as_secs_f64(),
        per_move_mean_ms: ms.iter().sum::<f64>() / n,
        per_move_median_ms: ms.get(ms.len() / 2).copied().unwrap_or(0.0),
        per_move_max_ms: ms.last().copied().unwrap_or(0.0),
        steps_per_s: if total_s > 0.0 {
            steps as f64 / total_s
        } else {
            0.0
        },
        per_diagram: Vec::new(),
    }
}

fn pct(a: usize, b: usize) -> String {
    if b == 0 {
        "-".into()
    } else {
        format!("{:.1}%", 100.0 * a as f64 / b as f64)
    }
}

/// The Markdown tables of one diagram's validation.
fn tables(part: &Part, a: &ValidateArgs, v: &DiagramValidation, t: &Timing) -> Vec<String> {
    let mut l = Vec::new();
    let count = |s: Stratum| v.trials.iter().filter(|t| t.sample.stratum == s).count();
    let outside = count(Stratum::Outside);
    l.push(format!(
        "## {}: {} ({} moves: {} deep, {} near, {} on boundaries{}; seed {})",
        part.name(),
        v.diagram,
        v.moves,
        count(Stratum::Deep),
        count(Stratum::Near),
        count(Stratum::Boundary),
        if outside > 0 {
            format!(", {outside} outside")
        } else {
            String::new()
        },
        a.seed
    ));
    l.push(String::new());
    l.push(format!(
        "Agreement inside regions: {}/{} ({}); more than {NEAR_DEG} degrees inside: {}/{} ({}).",
        v.inside_agree,
        v.inside,
        pct(v.inside_agree, v.inside),
        v.deep_agree,
        v.deep,
        pct(v.deep_agree, v.deep)
    ));
    l.push(String::new());
    // Predicted (rows) vs simulated (columns).
    let mut preds: Vec<&str> = Vec::new();
    let mut sims: Vec<&str> = Vec::new();
    for c in &v.confusion {
        if !preds.contains(&c.predicted.as_str()) {
            preds.push(&c.predicted);
        }
        if !sims.contains(&c.simulated.as_str()) {
            sims.push(&c.simulated);
        }
    }
    let sim_order: BTreeSet<(u8, usize, &str)> = sims.iter().map(|s| order(s)).collect();
    let sims: Vec<&str> = sim_order.into_iter().map(|k| k.2).collect();
    l.push(format!("| predicted \\ simulated | {} |", sims.join(" | ")));
    l.push(format!("|---|{}", "---:|".repeat(sims.len())));
    for p in &preds {
        let cells: Vec<String> = sims
            .iter()
            .map(|s| {
                v.confusion
                    .iter()
                    .find(|c| c.predicted == *p && c.simulated == *s)
                    .map(|c| c.moves.to_string())
                    .unwrap_or_else(|| "·".into())
            })
            .collect();
        let name = if *p == "none" {
            "none (boundary or outside)"
        } else {
            p
        };
        l.push(format!("| {name} | {} |", cells.join(" | ")));
    }
    l.push(String::new());
    l.push("| margin (degrees) | moves | agree | agreement |".into());
    l.push("|---|---:|---:|---:|".into());
    for m in &v.by_margin {
        let range = match m.to_deg {
            Some(h) => format!("{} to {h}", m.from_deg),
            None => format!("{} and more", m.from_deg),
        };
        l.push(format!(
            "| {range} | {} | {} | {} |",
            m.moves,
            m.agree,
            pct(m.agree, m.moves)
        ));
    }
    l.push(String::new());
    if v.disagreements.is_empty() {
        l.push("Disagreements: none.".into());
    } else {
        l.push(format!(
            "Disagreements ({}, largest margin first):",
            v.disagreements.len()
        ));
        l.push(String::new());
        l.push("| margin | phi | delta | motion | delay (mm) | table mu | predicted | simulated | turned (deg) | push (mm) |".into());
        l.push("|---:|---:|---:|---|---:|---:|---|---|---:|---:|".into());
        for d in &v.disagreements {
            l.push(format!(
                "| {:.2} | {:.2} | {:.2} | {} | {} | {:.2} | {} | {} | {:.1} | {:.0} |",
                d.sample.margin_deg,
                suregrasp_core::numeric::printed_angle(d.sample.phi, 2),
                d.sample.delta,
                d.sample.motion.name(),
                d.sample
                    .delay_mm
                    .map(|x| format!("{x:.1}"))
                    .unwrap_or_else(|| "-".into()),
                d.sample.table_mu,
                d.sample.predicted,
                d.simulated,
                d.rotation_deg,
                d.normal_travel_m * 1000.0
            ));
        }
    }
    l.push(String::new());
    l.push(format!(
        "Table mu: {}. Delta sampled in [{DELTA_MIN}, {}].{}",
        match a.table_mu {
            Some(x) => format!("{x} for every move"),
            None => format!(
                "drawn per move, uniform in [{}, {}]",
                TABLE_MU_RANGE[0], TABLE_MU_RANGE[1]
            ),
        },
        180.0 - DELTA_MIN,
        match v.diagram {
            "push-stability" => String::new(),
            "seek-avoidance" => " Both fingers close at once.".into(),
            "push-grasp" => " Finger 1 pushes until settled, then finger 2 closes.".into(),
            other => format!(
                " {}; delay 0 (1/4), uniform in [0, {}) mm (1/2) or [{}, {}) mm (1/4).",
                match other {
                    "offset-grasp" => "Finger 1 first",
                    "offset-grasp-plane2" => "Finger 2 first",
                    _ => "Either finger first (2/5 each) or both at once (1/5)",
                },
                DELAY_MM[0],
                DELAY_MM[0],
                DELAY_MM[1]
            ),
        }
    ));
    l.push(format!(
        "Timing: {} moves in {:.1} s wall on {} thread(s); per move {:.0} ms mean, {:.0} ms median, {:.0} ms max; {:.0} steps/s per thread.",
        t.moves, t.wall_s, t.jobs, t.per_move_mean_ms, t.per_move_median_ms, t.per_move_max_ms, t.steps_per_s
    ));
    l
}

fn order(name: &str) -> (u8, usize, &str) {
    if let Some(k) = name.strip_prefix('e').and_then(|k| k.parse::<usize>().ok()) {
        (0, k, name)
    } else if name.starts_with('(') {
        (0, usize::MAX, name)
    } else if name == "rolling" {
        (1, 0, name)
    } else {
        (2, 0, name)
    }
}
