//! `suregrasp simulate`: run one move in the physics simulation (suregrasp-sim) and print what
//! happened, in the shape of a `query` answer, with the trajectory summary. The prediction is
//! the `query` answer for the same motion (`squeeze` is located in the squeeze-grasp diagram,
//! `offset` in offset-grasp, `offset2` in offset-grasp-plane2, `push-grasp` in push-grasp).

use crate::commands::same_file;
use crate::output::{write_file, Out};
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
    if let Some(p) = &a.svg {
        if same_file(p, &a.part) {
            return Err(bad(format!(
                "--svg {}: that is the part file; refusing to overwrite it",
                p.display()
            )));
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
    if let Some(p) = &a.svg {
        write_file(p, snapshots_svg(&part, &r, motion, phi, delta))?;
    }
    out.line(&line)?;
    Ok(ExitCode::SUCCESS)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Snapshots of the part (outlines, COF) and the fingers' faces over the move, in the table
/// frame (millimetres, y up), the last one bold: finger 1 under the part, finger 2 (two-finger
/// motions, once it is there) over it.
pub fn snapshots_svg(part: &Part, r: &MoveResult, motion: Motion, phi: f64, delta: f64) -> String {
    let scale = r.trajectory.scale_m_per_unit * 1000.0; // mm per part unit
    let local: Vec<[f64; 2]> = part
        .vertices()
        .iter()
        .map(|p| [p[0] * scale, p[1] * scale])
        .collect();
    let cof = [part.cof()[0] * scale, part.cof()[1] * scale];
    // At most 8 snapshots, evenly spread, always the first (at rest) and the last.
    let all = &r.snapshots;
    let k = all.len().min(8);
    let picks: Vec<usize> = if k <= 1 {
        (0..all.len()).collect()
    } else {
        let mut v: Vec<usize> = (0..k).map(|i| i * (all.len() - 1) / (k - 1)).collect();
        v.dedup();
        v
    };
    let mm = |p: [f64; 2]| [p[0] * 1000.0, p[1] * 1000.0];
    // (outline, COF, finger face points) per snapshot, millimetres.
    type Frame = (Vec<[f64; 2]>, [f64; 2], [Option<[f64; 2]>; 2]);
    let poses: Vec<Frame> = picks
        .iter()
        .map(|&i| {
            let s = &all[i];
            let pose = suregrasp_sim::world::Pose2 {
                x: s.part.x * 1000.0,
                y: s.part.y * 1000.0,
                yaw: s.part.yaw,
            };
            let pts = local.iter().map(|&p| pose.apply(p)).collect();
            let face = |k: usize| s.finger_faces.get(k).copied().flatten().map(mm);
            (pts, pose.apply(cof), [face(0), face(1)])
        })
        .collect();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for (pts, _, f) in &poses {
        for p in pts.iter().chain(f.iter().flatten()) {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
    }
    let pad = 15.0;
    let (x0, y0, x1, y1) = (x0 - pad, y0 - pad - 6.0, x1 + pad, y1 + pad);
    let (w, h) = (x1 - x0, y1 - y0);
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
    let px = 900.0_f64.min(6.0 * w).max(300.0);
    let py = px * h / w + 30.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{px:.0}\" height=\"{py:.0}\" viewBox=\"{:.3} {:.3} {w:.3} {:.3}\">\n",
        x0,
        -y1 - 30.0 * w / px,
        h + 30.0 * w / px
    );
    let sw = w / px; // one pixel in mm
    s.push_str(&format!(
        "<rect x=\"{x0:.3}\" y=\"{:.3}\" width=\"{w:.3}\" height=\"{:.3}\" fill=\"white\"/>\n",
        -y1 - 30.0 * sw,
        h + 30.0 * sw
    ));
    s.push_str(&format!(
        "<text x=\"{:.3}\" y=\"{:.3}\" font-family=\"sans-serif\" font-size=\"{:.3}\">{}</text>\n",
        x0 + 8.0 * sw,
        -y1 - 10.0 * sw,
        13.0 * sw,
        escape(&title)
    ));
    let last = poses.len().saturating_sub(1);
    for (i, (pts, c, f)) in poses.iter().enumerate() {
        let t = if last == 0 {
            1.0
        } else {
            i as f64 / last as f64
        };
        let opacity = 0.25 + 0.75 * t;
        let width = if i == last { 2.5 } else { 1.0 } * sw;
        let colour = if i == last { "#1f4e9c" } else { "#555555" };
        let path: Vec<String> = pts
            .iter()
            .map(|p| format!("{:.3},{:.3}", p[0], -p[1]))
            .collect();
        s.push_str(&format!(
            "<polygon points=\"{}\" fill=\"{colour}\" fill-opacity=\"{:.3}\" stroke=\"{colour}\" stroke-opacity=\"{opacity:.3}\" stroke-width=\"{width:.3}\"/>\n",
            path.join(" "),
            0.08 * opacity
        ));
        s.push_str(&format!(
            "<circle cx=\"{:.3}\" cy=\"{:.3}\" r=\"{:.3}\" fill=\"{colour}\" fill-opacity=\"{opacity:.3}\"/>\n",
            c[0],
            -c[1],
            2.0 * sw
        ));
        // The fingers: faces along x of the table frame, drawn as 2 mm bars, finger 1 under
        // the part (SVG y is minus table y), finger 2 over it.
        let (lo, hi) = pts
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p[0]), b.max(p[0])));
        for (k, face) in f.iter().enumerate() {
            let Some(face) = face else { continue };
            let y = if k == 0 { -face[1] } else { -face[1] - 2.0 };
            s.push_str(&format!(
                "<rect x=\"{:.3}\" y=\"{y:.3}\" width=\"{:.3}\" height=\"2\" fill=\"{}\" fill-opacity=\"{:.3}\"/>\n",
                lo - 8.0,
                hi - lo + 16.0,
                if k == 0 { "#b33" } else { "#2a7f3f" },
                if i == last { 0.9 } else { 0.15 + 0.5 * t }
            ));
        }
    }
    // The push direction, from the first finger position.
    if let Some((pts, _, [Some(f), _])) = poses.first() {
        let lo = pts.iter().map(|p| p[0]).fold(f64::MAX, f64::min);
        let (sd, cd) = delta.to_radians().sin_cos();
        let (ax, ay) = (lo - 4.0, f[1] - 6.0);
        let len = 12.0;
        s.push_str(&format!(
            "<line x1=\"{ax:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\" stroke=\"#b33\" stroke-width=\"{:.3}\"/>\n",
            -ay,
            ax + len * cd,
            -(ay + len * sd),
            1.5 * sw
        ));
        s.push_str(&format!(
            "<circle cx=\"{:.3}\" cy=\"{:.3}\" r=\"{:.3}\" fill=\"#b33\"/>\n",
            ax + len * cd,
            -(ay + len * sd),
            3.0 * sw
        ));
    }
    s.push_str("</svg>\n");
    s
}
