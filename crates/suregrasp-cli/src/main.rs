//! `suregrasp`: the command-line tool of the exact planner for sensorless grasping after
//! Brost 1985. See `USAGE.md` beside this crate's `Cargo.toml` for the user documentation.
//!
//! Exit codes: 0 success; 1 failure while writing output (or some items of a batch failed);
//! 2 bad input (a part file, a command-line value, or a usage error reported by clap).

mod batch;
mod commands;
mod documents;
mod examples;
mod execute;
mod meshes;
mod motions;
mod output;
mod partfile;
mod request;
mod setupfile;
mod simulate;
mod text;
mod validate;
mod view;

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use suregrasp_core::diagram::DiagramKind;
use suregrasp_core::motion::Motion;

/// A problem with the user's input: reported as one message, exit code 2.
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// Exact planner for sensorless robot grasping (after Brost 1985).
///
/// Angles are in degrees: phi is measured clockwise from the part's edge e1 to the plane, delta
/// counter-clockwise from the plane to the push direction (0 < delta < 180).
#[derive(Parser, Debug)]
#[command(name = "suregrasp", version, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Compute a diagram of a part; write it as SVG and/or JSON, or print a summary.
    Diagram(DiagramArgs),
    /// Tell what one motion does to a part (one line of JSON).
    Query(QueryArgs),
    /// The main job: every diagram of a part into a directory, and the best move of every
    /// guaranteed grasp on stdout. For a mesh (.stl, .obj): every stable pose planned, with the
    /// tipping check.
    Plan(PlanArgs),
    /// The stable resting poses of a 3-D part (a mesh: STL or OBJ), with their probabilities,
    /// margins, footprints and the outlines the fingers meet.
    Poses(meshes::PosesArgs),
    /// Plan a catalogue: every part of a folder of part files or of a JSONL file (one part per
    /// line), in parallel, one JSON line per part in input order into RESULTS.
    Batch(batch::BatchArgs),
    /// Run `plan` on every built-in example part, into one directory.
    Demo(DemoArgs),
    /// List the built-in example parts, or copy their files out.
    Parts(PartsArgs),
    /// Run one move in the physics simulation and tell what happened (one line of JSON).
    Simulate(simulate::SimulateArgs),
    /// Check the diagrams against the physics simulation on sampled moves.
    Validate(validate::ValidateArgs),
    /// Open the interactive viewer: a local web page (on 127.0.0.1 only) with every diagram,
    /// the answer at any move under the pointer, live uncertainty sliders, the plan's ranking
    /// and the physics run of a move animated.
    View(view::ViewArgs),
    /// Run a planned motion (`plan --setup --json`) in the physics simulation at the part's
    /// real size, with errors drawn inside the plan's bounds.
    Execute(execute::ExecuteArgs),
}

/// The diagram kinds as clap values: the core's names, each with its description.
fn kind_values() -> impl clap::builder::TypedValueParser<Value = DiagramKind> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        DiagramKind::ALL.map(|k| PossibleValue::new(k.name()).help(k.about())),
    )
    .map(|s| DiagramKind::from_name(&s).expect("a possible value"))
}

/// The motions as clap values.
pub(crate) fn motion_values() -> impl clap::builder::TypedValueParser<Value = Motion> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(Motion::ALL.map(|m| PossibleValue::new(m.name()).help(m.about())))
        .map(|s| Motion::from_name(&s).expect("a possible value"))
}

/// What an analysis must hold for (the core's `Spec`): the friction, the uncertainty bounds
/// and the untouchable edges. Each replaces (the edges add to) the part file's.
#[derive(Args, Debug, Default, Clone, serde::Serialize)]
pub struct SpecArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub u: UncertaintyArgs,
    /// Make edge eK untouchable (e.g. wet glue): no move may lie a finger flat on it while
    /// pushing, squeezing or in the final grasp. K is the paper's 1-based edge number (`2` or
    /// `e2`, as the outputs name edges); repeat the flag for several edges. Adds to the part
    /// file's "avoid_edges".
    #[arg(long = "avoid-edge", value_name = "K", allow_hyphen_values = true)]
    pub avoid_edge: Vec<String>,
    /// The centre of friction is known only to within R (the part's units) of the file's COF
    /// (given or default): every answer then holds for every COF in that disk. Replaces a
    /// region the file's "cof" gives.
    #[arg(long = "cof-radius", value_name = "R", allow_hyphen_values = true)]
    pub cof_radius: Option<f64>,
}

/// The friction coefficient and the uncertainty bounds: each replaces the part file's value.
#[derive(Args, Debug, Default, Clone, serde::Serialize)]
pub struct UncertaintyArgs {
    /// Finger-part friction coefficient, replacing the file's "mu" (a single value: no friction
    /// uncertainty).
    #[arg(
        long,
        value_name = "X",
        allow_hyphen_values = true,
        conflicts_with_all = ["mu_min", "mu_max"]
    )]
    pub mu: Option<f64>,
    /// Lowest friction coefficient, with --mu-max: the friction is only known to lie in
    /// [A, B] (replaces the file's "mu").
    #[arg(
        long,
        value_name = "A",
        allow_hyphen_values = true,
        requires = "mu_max"
    )]
    pub mu_min: Option<f64>,
    /// Highest friction coefficient, with --mu-min.
    #[arg(
        long,
        value_name = "B",
        allow_hyphen_values = true,
        requires = "mu_min"
    )]
    pub mu_max: Option<f64>,
    /// Gripper (plane) orientation error, +- degrees (replaces the file's uncertainty.phi).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub u_phi: Option<f64>,
    /// Part orientation error, +- degrees (replaces the file's uncertainty.ori).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub u_ori: Option<f64>,
    /// Motion direction error, +- degrees (replaces the file's uncertainty.delta).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub u_delta: Option<f64>,
}

#[derive(Args, Debug)]
pub struct DiagramArgs {
    /// The diagram to compute.
    #[arg(value_parser = kind_values())]
    pub kind: DiagramKind,
    /// The part file (JSON).
    pub part: PathBuf,
    #[command(flatten)]
    pub spec: SpecArgs,
    /// Write the diagram as SVG to FILE.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write the diagram as PNG to FILE (the SVG's picture at its size, drawn in-process).
    #[arg(long, value_name = "FILE")]
    pub png: Option<PathBuf>,
    /// Write the diagram as JSON (schema suregrasp/1) to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct QueryArgs {
    /// The part file (JSON).
    pub part: PathBuf,
    /// The motion.
    #[arg(long, value_parser = motion_values())]
    pub motion: Motion,
    /// Plane orientation, degrees clockwise from e1 (any value; taken mod 360).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub phi: f64,
    /// Push direction, degrees counter-clockwise from the plane; outside (0, 180) the answer is
    /// "not guaranteed".
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub delta: f64,
    /// Print the answer in words (the outcome, or why not and the nearest guaranteed move of
    /// each grasp) instead of one line of JSON.
    #[arg(long)]
    pub text: bool,
    #[command(flatten)]
    pub spec: SpecArgs,
}

#[derive(Args, Debug)]
pub struct PlanArgs {
    /// The part file (JSON), or a mesh (STL, OBJ).
    pub part: PathBuf,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "suregrasp-out")]
    pub out: PathBuf,
    #[command(flatten)]
    pub spec: SpecArgs,
    /// Also write the plan (the ranking and the recommendation) as JSON (schema suregrasp/1,
    /// "kind": "plan"; for a mesh "kind": "mesh-plan") to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Also write each SVG's picture as PNG beside it (NAME-KIND.png).
    #[arg(long)]
    pub png: bool,
    /// The gripper, where the part lies (with its x-y uncertainty), the obstacles and the part's
    /// body (a setup file, JSON; see USAGE): adds each candidate's motion in the table frame,
    /// ranks executable candidates first and draws the recommended motion (NAME-motion.svg).
    #[arg(long, value_name = "FILE")]
    pub setup: Option<PathBuf>,
    #[command(flatten)]
    pub mesh: meshes::MeshArgs,
}

#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "suregrasp-out")]
    pub out: PathBuf,
    /// Also write each SVG's picture as PNG beside it (NAME-KIND.png).
    #[arg(long)]
    pub png: bool,
}

#[derive(Args, Debug)]
pub struct PartsArgs {
    /// Copy the example part files into DIR (created if missing) as starting points.
    #[arg(long, value_name = "DIR")]
    pub write: Option<PathBuf>,
    /// With --write: replace files that already exist.
    #[arg(long, requires = "write")]
    pub force: bool,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
        }
    };
    let mut out = output::Out::default();
    let result = match cli.command {
        Command::Diagram(a) => commands::diagram(&a, &mut out),
        Command::Query(a) => commands::query(&a, &mut out),
        Command::Plan(a) => commands::plan(&a, &mut out),
        Command::Poses(a) => meshes::poses(&a, &mut out),
        Command::Batch(a) => batch::batch(&a),
        Command::Demo(a) => commands::demo(&a, &mut out),
        Command::Parts(a) => commands::parts(&a, &mut out),
        Command::Simulate(a) => simulate::simulate(&a, &mut out),
        Command::Validate(a) => validate::validate(&a, &mut out),
        Command::View(a) => view::view(&a, &mut out),
        Command::Execute(a) => execute::execute(&a, &mut out),
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            if err.downcast_ref::<BadInput>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
