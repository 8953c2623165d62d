//! `suregrasp simulate`: run one move in the physics simulation (suregrasp-sim) and print what
//! happened, in the shape of a `query` answer, with the trajectory summary. The prediction is
//! the `query` answer for the same motion (`squeeze` is located in the squeeze-grasp diagram,
//! `offset` in offset-grasp, `offset2` in offset-grasp-plane2, `push-grasp` in push-grasp).

use crate::commands::{distinct_outputs, same_file};
use crate::output::{png_of, resolve, write_set, Dest, Out, OutFile};
use crate::request::{bad, check_angle, check_mu, check_phi, load_part_and_cof};
use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::{Diagram, Location, Move};
use suregrasp_core::motion::Motion;
use suregrasp_core::part::Part;
use suregrasp_core::report::{FeatureRef, QueryReport};
use suregrasp_render::simulation::{simulation_svg, SimSnapshot, Simulation};
use suregrasp_sim::validate::{agrees, outcome_name};
use suregrasp_sim::{End, Friction, MoveResult, Settings, SimError, Touch, Trajectory};

/// Table friction used when `--table-mu` is not given.
pub const DEFAULT_TABLE_MU: f64 = 0.3;

#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// The part file (JSON).
    pub part: PathBuf,
    /// The motion: `push` (one finger), `squeeze` (both at once), `offset` (finger 1 first),
    /// `offset2` (finger 2 first), `push-grasp` (finger 1 pushes until settled, then squeeze).
    #[arg(long, value_parser = crate::motion_values())]
    pub motion: Motion,
    /// Plane orientation, degrees clockwise from e1 (any value; taken mod 360).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub phi: f64,
    /// Motion direction, degrees counter-clockwise from the plane, 0 < delta < 180.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub delta: f64,
    /// Finger-part friction coefficient, replacing the file's "mu".
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub mu: Option<f64>,
    /// Table-part friction coefficient (default 0.3; the analysis says it does not matter).
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub table_mu: Option<f64>,
    /// `offset`, `offset2`: how far the first finger pushes (mm of normal travel after first
    /// contact) before the second closes; default 0.
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    pub delay: Option<f64>,
    /// Write snapshots of the part and finger(s) over the motion as SVG to FILE.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write the same picture as PNG to FILE (drawn in-process at the SVG's size).
    #[arg(long, value_name = "FILE")]
    pub png: Option<PathBuf>,
    /// Simulate with the COF at (X, Y) (inside the part) instead of the file's: one point of
    /// a COF region, say. The prediction is the nominal analysis with the COF there.
    #[arg(long, num_args = 2, value_names = ["X", "Y"], allow_hyphen_values = true)]
    pub cof: Option<Vec<f64>>,
}

/// Validate a friction coefficient given on the command line.
pub fn check_coefficient(flag: &str, v: Option<f64>) -> Result<Option<f64>> {
    match v {
        Some(m) if !(m.is_finite() && m >= 0.0) => Err(bad(format!(
            "{flag}: the friction coefficient must be a finite number >= 0, got {m}"
        ))),
        other => Ok(other),
    }
}

/// A simulation error as a CLI error: every one is about the user's input.
pub fn sim_error(e: SimError) -> anyhow::Error {
    bad(e.to_string())
}

/// The feature a finger touches, with the paper's label and input indices.
pub fn touch_ref(part: &Part, t: &Touch) -> Option<FeatureRef> {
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
    /// Two-finger motions: what touches finger 2.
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

/// `suregrasp simulate PART --motion M --phi DEG --delta DEG [--mu X] [--table-mu X] [--delay MM] [--svg FILE]`.
pub fn simulate(a: &SimulateArgs, out: &mut Out) -> Result<ExitCode> {
    let phi = check_phi("--phi", a.phi)?;
    let delta = check_angle("--delta", a.delta)?;
    let mu = check_mu(a.mu)?;
    let table_mu = check_coefficient("--table-mu", a.table_mu)?.unwrap_or(DEFAULT_TABLE_MU);
    let motion = a.motion;
    let push = motion == Motion::Push;
    if push && a.delay.is_some() {
        return Err(bad(
            "--delay applies only to two-finger motions (offset, offset2)".into(),
        ));
    }
    if !(delta > 0.0 && delta < 180.0) {
        return Err(bad(format!(
            "--delta: {} into the part, so 0 < delta < 180; got {delta}",
            if push {
                "a push moves"
            } else {
                "the fingers move"
            }
        )));
    }
    let outputs = [("--svg", &a.svg), ("--png", &a.png)];
    distinct_outputs(&outputs)?;
    for (flag, p) in outputs {
        if let Some(p) = p {
            if same_file(p, &a.part) {
                return Err(bad(format!(
                    "{flag} {}: that is the part file; refusing to overwrite it",
                    p.display()
                )));
            }
            // A refused destination fails before the simulation; write_set checks again.
            resolve(p, Dest::Named)?;
        }
    }
    let (file_part, region) = load_part_and_cof(&a.part, mu)?;
    let part = match a.cof.as_deref() {
        Some(&[x, y]) => file_part
            .with_cof([x, y])
            .map_err(|e| bad(format!("--cof {x} {y}: {}: {e}", a.part.display())))?,
        _ => {
            if !region.is_point() {
                eprintln!(
                    "warning: {}: the file's COF is a region ({region}); simulating with its centre ({}, {}): give --cof X Y for another point of it",
                    a.part.display(),
                    file_part.cof()[0],
                    file_part.cof()[1]
                );
            }
            file_part
        }
    };
    let settings = Settings::default();
    let t0 = Instant::now();
    let r = suregrasp_sim::simulate(
        &part,
        &suregrasp_sim::Move {
            motion,
            phi,
            delta,
            delay: a.delay,
        },
        Friction {
            finger_mu: part.mu(),
            table_mu,
        },
        &settings,
    )
    .map_err(sim_error)?;
    let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    // The prediction: the query answer for the same move (the nominal analysis).
    let analysis =
        Analysis::new(&part, &Spec::nominal(&part)).map_err(|e| anyhow::anyhow!("{e}"))?;
    let diagram: Diagram = analysis.diagram(motion.diagram_kind());
    let mut prediction = analysis.query(motion, Move { delta, phi });
    // Both repeat the question as given (phi was reduced modulo 360 only for computing).
    prediction.phi = a.phi;
    let label = match diagram.locate(delta, phi) {
        Location::Inside(i) => Some(diagram.regions[i].label),
        _ => None,
    };
    let report = SimReport {
        motion: motion.name(),
        phi: a.phi,
        delta,
        delay_mm: match motion {
            Motion::Offset | Motion::Offset2 => Some(a.delay.unwrap_or(0.0)),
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
    let line = serde_json::to_string(&report).context("cannot serialize the result")?;
    if a.svg.is_some() || a.png.is_some() {
        let svg = snapshots_svg(&part, &r, motion, phi, delta);
        let png = a.png.as_ref().map(|p| png_of(&svg, p)).transpose()?;
        let mut files = Vec::new();
        if let Some(p) = &a.svg {
            files.push(OutFile::named(p, svg));
        }
        if let (Some(p), Some(png)) = (&a.png, png) {
            files.push(OutFile::named(p, png));
        }
        write_set(files)?;
    }
    out.line(&line)?;
    Ok(ExitCode::SUCCESS)
}

/// The picture of the move: [`simulation_picture`] drawn by `suregrasp_render::simulation`.
pub fn snapshots_svg(part: &Part, r: &MoveResult, motion: Motion, phi: f64, delta: f64) -> String {
    simulation_svg(&simulation_picture(part, r, motion, phi, delta))
}

/// The simulator's result as the render crate's plain data: every snapshot's outline and COF
/// in the table frame (millimetres, y up), each finger's face as a segment running so the part
/// lies on its left, and each finger's starting direction of motion.
///
/// The fingers' geometry is the simulator's convention (`suregrasp-sim`'s `push` and `squeeze`):
/// faces along the table's x axis, finger 1 (plane #1) below the part moving along
/// `(cos delta, sin delta)`, finger 2 (plane #2) above it moving along `(cos delta, -sin delta)`.
/// The fingers are long boxes; each face is drawn over the part's extent along x at that moment
/// and 8 mm either side.
pub fn simulation_picture(
    part: &Part,
    r: &MoveResult,
    motion: Motion,
    phi: f64,
    delta: f64,
) -> Simulation {
    let scale = r.trajectory.scale_m_per_unit * 1000.0; // mm per part unit
    let local: Vec<[f64; 2]> = part
        .vertices()
        .iter()
        .map(|p| [p[0] * scale, p[1] * scale])
        .collect();
    let cof = [part.cof()[0] * scale, part.cof()[1] * scale];
    let snapshots = r
        .snapshots
        .iter()
        .map(|s| {
            let pose = suregrasp_sim::world::Pose2 {
                x: s.part.x * 1000.0,
                y: s.part.y * 1000.0,
                yaw: s.part.yaw,
            };
            let outline: Vec<[f64; 2]> = local.iter().map(|&p| pose.apply(p)).collect();
            let (lo, hi) = outline
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p[0]), b.max(p[0])));
            let fingers = s
                .finger_faces
                .iter()
                .enumerate()
                .map(|(k, face)| {
                    face.map(|f| {
                        let y = f[1] * 1000.0;
                        let (a, b) = ([lo - 8.0, y], [hi + 8.0, y]);
                        // Finger 1's part lies above (left of +x), finger 2's below.
                        if k == 0 {
                            [a, b]
                        } else {
                            [b, a]
                        }
                    })
                })
                .collect();
            SimSnapshot {
                time_s: s.time_s,
                cof: pose.apply(cof),
                outline,
                fingers,
            }
        })
        .collect();
    let (sd, cd) = delta.to_radians().sin_cos();
    let title = if r.fingers.len() == 2 {
        format!(
            "{}: {}, phi {:.2}, delta {:.2}: {}",
            part.name(),
            motion.name(),
            phi,
            delta,
            outcome_name(r)
        )
    } else {
        format!(
            "{}: push, phi {:.2}, delta {:.2}: {} {}",
            part.name(),
            phi,
            delta,
            r.end.name(),
            match r.fingers.first() {
                Some(Touch::Edge { edge }) => format!("on e{}", edge + 1),
                Some(Touch::Vertex { vertex }) => format!("on V{}", vertex + 1),
                _ => String::new(),
            }
        )
    };
    Simulation {
        title,
        snapshots,
        motion: vec![[cd, sd], [cd, -sd]],
    }
}
