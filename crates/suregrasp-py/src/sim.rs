//! `simulate` and `validate` in the physics engine (the `sim` feature): the CLI's commands of
//! the same names, their JSON documents returned as text (the Python package parses them).
//! The checks, the seeds of the samplers and the document shapes are those of the CLI's
//! `simulate.rs` and `validate.rs` (copied, since the CLI is a binary); the Python tests
//! compare both documents with the CLI's output.

use crate::inputs::{check_angle, check_coefficient, check_phi, detached, input_error};
use crate::{json_error, motion_named, NativePart};
use pyo3::prelude::*;
use serde::Serialize;
use std::time::{Duration, Instant};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{Location, Move};
use suregrasp_core::motion::Motion;
use suregrasp_core::part::Part;
use suregrasp_core::report::{FeatureRef, PartReport, QueryReport, SCHEMA};
use suregrasp_sim::validate::{
    agrees, diagrams, diagrams_under, draw_cofs, outcome_name, run_trials, sample_moves,
    DiagramValidation,
};
use suregrasp_sim::{End, Friction, Settings, SimError, Touch, Trajectory};

/// Table friction when none is given (the CLI's `DEFAULT_TABLE_MU`).
const DEFAULT_TABLE_MU: f64 = 0.3;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    Ok(())
}

/// A simulation's refusal: every one is about the move asked for.
fn sim_error(e: SimError) -> PyErr {
    input_error("move", e.to_string())
}

/// The part at `mu` when given, else the part's own (lowest) coefficient.
fn part_at(p: &NativePart, mu: Option<f64>) -> PyResult<Part> {
    match check_coefficient("mu", mu)? {
        Some(m) => p
            .part
            .with_mu(m)
            .map_err(|e| input_error("mu", e.to_string())),
        None => Ok((*p.part).clone()),
    }
}

fn touch_ref(part: &Part, t: &Touch) -> Option<FeatureRef> {
    match t {
        Touch::Edge { edge } => Some(FeatureRef::edge_of(part, *edge)),
        Touch::Vertex { vertex } => Some(FeatureRef::Vertex {
            vertex: vertex + 1,
            input: part.input_index(*vertex),
        }),
        Touch::None | Touch::Several { .. } => None,
    }
}

#[derive(Serialize)]
struct SimOutcome {
    final_phi: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    plane1: Option<FeatureRef>,
    #[serde(skip_serializing_if = "Option::is_none")]
    plane2: Option<FeatureRef>,
    #[serde(skip_serializing_if = "Option::is_none")]
    edge_error_deg: Option<f64>,
}

#[derive(Serialize)]
struct SimReport<'a> {
    motion: &'static str,
    phi: f64,
    delta: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    delay_mm: Option<f64>,
    mu: f64,
    table_mu: f64,
    state: &'static str,
    simulated: String,
    rolls: bool,
    outcome: SimOutcome,
    prediction: QueryReport,
    agrees: Option<bool>,
    trajectory: &'a Trajectory,
    wall_ms: f64,
}

/// One move in the physics engine: the CLI's `simulate` answer (JSON).
#[pyfunction]
#[pyo3(signature = (part, motion, phi, delta, delay=None, mu=None, table_mu=None))]
#[allow(clippy::too_many_arguments)]
fn simulate(
    py: Python<'_>,
    part: &NativePart,
    motion: &str,
    phi: f64,
    delta: f64,
    delay: Option<f64>,
    mu: Option<f64>,
    table_mu: Option<f64>,
) -> PyResult<String> {
    let motion = motion_named(motion)?;
    let asked_phi = phi;
    let phi = check_phi("phi", phi)?;
    let delta = check_angle("delta", delta)?;
    let part = part_at(part, mu)?;
    let table_mu = check_coefficient("table_mu", table_mu)?.unwrap_or(DEFAULT_TABLE_MU);
    let push = motion == Motion::Push;
    if push && delay.is_some() {
        return Err(input_error(
            "delay",
            "applies only to two-finger motions (offset, offset2)",
        ));
    }
    if !(delta > 0.0 && delta < 180.0) {
        return Err(input_error(
            "delta",
            format!(
                "{} into the part, so 0 < delta < 180; got {delta}",
                if push {
                    "a push moves"
                } else {
                    "the fingers move"
                }
            ),
        ));
    }
    let text = detached(py, || -> PyResult<String> {
        let settings = Settings::default();
        let t0 = Instant::now();
        let r = suregrasp_sim::simulate(
            &part,
            &suregrasp_sim::Move {
                motion,
                phi,
                delta,
                delay,
            },
            Friction {
                finger_mu: part.mu(),
                table_mu,
            },
            &settings,
        )
        .map_err(sim_error)?;
        let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
        let analysis = Analysis::new(&part, &Spec::nominal(&part))
            .map_err(|e| crate::InternalError::new_err(e.to_string()))?;
        let diagram = analysis.diagram(motion.diagram_kind());
        let mut prediction = analysis.query(motion, Move { delta, phi });
        prediction.phi = asked_phi;
        let label = match diagram.locate(delta, phi) {
            Location::Inside(i) => Some(diagram.regions[i].label),
            _ => None,
        };
        let report = SimReport {
            motion: motion.name(),
            phi: asked_phi,
            delta,
            delay_mm: match motion {
                Motion::Offset | Motion::Offset2 => Some(delay.unwrap_or(0.0)),
                _ => None,
            },
            mu: part.mu(),
            table_mu,
            state: r.end.name(),
            simulated: outcome_name(&r),
            rolls: r.end == End::Rolling,
            outcome: SimOutcome {
                final_phi: r.final_phi,
                plane1: r.fingers.first().and_then(|t| touch_ref(&part, t)),
                plane2: r.fingers.get(1).and_then(|t| touch_ref(&part, t)),
                edge_error_deg: r.edge_error_deg,
            },
            prediction,
            agrees: agrees(label, &r),
            trajectory: &r.trajectory,
            wall_ms,
        };
        serde_json::to_string(&report).map_err(json_error)
    })??;
    Ok(text)
}

/// Wall-clock numbers of a run (the CLI's `Timing`).
#[derive(Clone, Debug, Serialize)]
struct Timing {
    #[serde(skip_serializing_if = "Option::is_none")]
    diagram: Option<&'static str>,
    jobs: usize,
    moves: usize,
    wall_s: f64,
    per_move_mean_ms: f64,
    per_move_median_ms: f64,
    per_move_max_ms: f64,
    steps_per_s: f64,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    per_diagram: Vec<Timing>,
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
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<&'a CofRegion>,
    not_validated: Vec<&'static str>,
    timing: Timing,
}

/// The seed of diagram `k`'s sampler (the CLI's `diagram_seed`).
fn diagram_seed(seed: u64, k: usize) -> u64 {
    seed.wrapping_add((k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Sampled moves of every diagram against the physics engine: the CLI's `validate --json`
/// document (JSON). With a COF region (as `NativePart::analyse` takes it) the diagrams are
/// those guaranteed for every COF in it and each move is simulated with a COF drawn in it
/// (the CLI's `validate --cof-radius`).
#[pyfunction]
#[pyo3(signature = (part, samples=100, seed=1, mu=None, table_mu=None, jobs=None, cof_radius=None, cof_center=None, cof_polygon=None))]
#[allow(clippy::too_many_arguments)]
fn validate(
    py: Python<'_>,
    part: &NativePart,
    samples: usize,
    seed: u64,
    mu: Option<f64>,
    table_mu: Option<f64>,
    jobs: Option<usize>,
    cof_radius: Option<f64>,
    cof_center: Option<[f64; 2]>,
    cof_polygon: Option<Vec<[f64; 2]>>,
) -> PyResult<String> {
    let part = part_at(part, mu)?;
    let region = crate::inputs::cof_region(&part, cof_radius, cof_center, cof_polygon)?;
    let table_mu = check_coefficient("table_mu", table_mu)?;
    if samples == 0 {
        return Err(input_error("samples", "must be at least 1"));
    }
    if jobs == Some(0) {
        return Err(input_error("jobs", "must be at least 1"));
    }
    let jobs = jobs.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    detached(py, || -> PyResult<String> {
        let settings = Settings::default();
        let all = if region.is_point() {
            diagrams(&part)
        } else {
            diagrams_under(&part, &region)
        };
        let drawn: Vec<_> = all
            .iter()
            .enumerate()
            .map(|(k, d)| {
                let mut s = sample_moves(d, samples, diagram_seed(seed, k), table_mu);
                draw_cofs(&mut s, &part, &region, diagram_seed(seed, k));
                s
            })
            .collect();
        let t_all = Instant::now();
        let mut validation = Vec::new();
        let mut timings = Vec::new();
        let mut all_times = Vec::new();
        let mut all_steps = 0;
        for (d, s) in all.iter().zip(&drawn) {
            let t0 = Instant::now();
            let results = run_trials(&part, s, &settings, jobs, &|| ()).map_err(sim_error)?;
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
        timing.per_diagram = timings;
        let doc = ValidationJson {
            schema: SCHEMA,
            kind: "validation",
            part: PartReport::new(&part),
            samples,
            seed,
            table_mu,
            settings: &settings,
            diagrams: &validation,
            cof_region: (!region.is_point()).then_some(&region),
            not_validated: Vec::new(),
            timing,
        };
        let mut json = serde_json::to_string_pretty(&doc).map_err(json_error)?;
        json.push('\n');
        Ok(json)
    })?
}
