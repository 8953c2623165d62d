//! The subcommands.
//!
//! (Over 600 lines: issue 10's request refactor splits it; until then the commands stay in one
//! file so that the refactor starts from one place.)

use crate::examples::{self, EXAMPLES};
use crate::output::{resolve, write_set, Dest, Out, OutFile};
use crate::QueryArgs;
use crate::{
    partfile, BadInput, DemoArgs, DiagramArgs, DiagramKindArg, Motion, PartsArgs, PlanArgs,
    UncertaintyArgs,
};
use anyhow::{anyhow, Context, Result};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use suregrasp_core::diagram::{Diagram, DiagramKind, Label};
use suregrasp_core::numeric::{friction_angle, ANGLE_TOL_DEG};
use suregrasp_core::part::{Part, PartError};
use suregrasp_core::plan::Candidate;
use suregrasp_core::push::push_stability;
use suregrasp_core::region::Region;
use suregrasp_core::report::{self, DiagramReport, FeatureRef, QueryReport};
use suregrasp_core::uncertainty::{self, Uncertainty};
use suregrasp_core::{grasp, plan as planner};

pub(crate) fn bad(msg: String) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg))
}

/// Validate a `--mu` value.
pub(crate) fn check_mu(mu: Option<f64>) -> Result<Option<f64>> {
    match mu {
        Some(m) if !(m.is_finite() && m >= 0.0) => {
            Err(bad(format!("--mu: {}", PartError::BadMu { mu: m })))
        }
        other => Ok(other),
    }
}

/// Validate an angle given on the command line.
pub(crate) fn check_angle(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(format!(
            "{flag}: expected a finite number of degrees, got {v}"
        )))
    }
}

/// The largest `|phi|` accepted (degrees). Up to here a 64-bit float holds phi to 1.2e-10
/// degrees or better, below the analysis's `ANGLE_TOL_DEG`, and the reduction modulo 360 is
/// exact; beyond, the number typed may already not be the number held (at 1e15 floats are
/// 0.125 degrees apart).
pub(crate) const MAX_PHI: f64 = 1e6;

/// Validate a `phi` given on the command line and reduce it modulo 360, exactly, before any
/// arithmetic (`rem_euclid` of floats is exact; a result rounded up to 360 is 0).
pub(crate) fn check_phi(flag: &str, v: f64) -> Result<f64> {
    let v = check_angle(flag, v)?;
    if v.abs() > MAX_PHI {
        let spacing = 2f64.powi(v.abs().log2().floor() as i32 - 52);
        return Err(bad(format!(
            "{flag}: {v:e} degrees is too large to be an exact orientation (64-bit floats near it are {spacing} degrees apart); give phi modulo 360 (|phi| at most {MAX_PHI:e})"
        )));
    }
    let r = v.rem_euclid(360.0);
    Ok(if r >= 360.0 { 0.0 } else { r })
}

/// The uncertainty of the paper's Figure 3 (the triangle, `demo`): friction in (0.15, 0.35),
/// part orientation +-50 degrees, gripper orientation and motion direction +-5 degrees.
const FIGURE3: Uncertainty = Uncertainty {
    mu_min: 0.15,
    mu_max: 0.35,
    phi: 5.0,
    ori: 50.0,
    delta: 5.0,
};

/// The friction and uncertainty flags, validated on their own (before the part file is read):
/// the friction interval they give (`--mu X` is `[X, X]`), if any.
pub(crate) fn check_uncertainty_flags(f: &UncertaintyArgs) -> Result<Option<[f64; 2]>> {
    for (flag, v) in [
        ("--u-phi", f.u_phi),
        ("--u-ori", f.u_ori),
        ("--u-delta", f.u_delta),
    ] {
        let Some(v) = v else { continue };
        let mut alone = Uncertainty::exact(0.0);
        match flag {
            "--u-phi" => alone.phi = v,
            "--u-ori" => alone.ori = v,
            _ => alone.delta = v,
        }
        alone
            .validate()
            .map_err(|e| bad(format!("{flag}: {}", e.message)))?;
    }
    if let Some(m) = check_mu(f.mu)? {
        return Ok(Some([m, m]));
    }
    let (Some(lo), Some(hi)) = (f.mu_min, f.mu_max) else {
        // (clap insists on both or neither.)
        return Ok(None);
    };
    for (flag, v) in [("--mu-min", lo), ("--mu-max", hi)] {
        Uncertainty::exact(v)
            .validate()
            .map_err(|e| bad(format!("{flag}: {}", e.message)))?;
    }
    Uncertainty {
        mu_min: lo,
        mu_max: hi,
        ..Uncertainty::exact(0.0)
    }
    .validate()
    .map_err(|e| bad(format!("--mu-min/--mu-max: {}", e.message)))?;
    Ok(Some([lo, hi]))
}

/// A part read for `diagram`, `query` or `plan`: the part (with the lowest friction
/// coefficient), the uncertainty, and the file's untouchable edges (0-based, as in the file).
pub(crate) struct Loaded {
    pub part: Part,
    pub u: Uncertainty,
    pub file_avoid: Vec<usize>,
}

/// Read, validate and build the part in `path` with the uncertainty of its file, the flags
/// replacing the file's values; warnings go to stderr. The part carries the lowest friction
/// coefficient; the interval is in the uncertainty.
pub(crate) fn load(path: &Path, flags: &UncertaintyArgs) -> Result<Loaded> {
    let mu = check_uncertainty_flags(flags)?;
    let label = path.display().to_string();
    let (part, file_u, file_avoid) = read(path, mu)?;
    let mut u = file_u;
    for (v, slot) in [
        (flags.u_phi, &mut u.phi),
        (flags.u_ori, &mut u.ori),
        (flags.u_delta, &mut u.delta),
    ] {
        if let Some(v) = v {
            *slot = v;
        }
    }
    // Each value is valid on its own (the file's and the flags'); only phi + ori can fail, and
    // only when a flag changed one of them.
    u.validate().map_err(|e| {
        if !matches!(e.field, "uncertainty.phi" | "uncertainty.ori") {
            return bad(format!("{label}: field \"{}\": {}", e.field, e.message));
        }
        let mut names: Vec<String> = Vec::new();
        for (flag, given, field, file_v) in [
            ("--u-phi", flags.u_phi, "uncertainty.phi", file_u.phi),
            ("--u-ori", flags.u_ori, "uncertainty.ori", file_u.ori),
        ] {
            names.push(match given {
                Some(_) => flag.to_string(),
                None => format!("{label}'s {field} = {file_v}"),
            });
        }
        bad(format!("{}: {}", names.join(" with "), e.message))
    })?;
    Ok(Loaded {
        part,
        u,
        file_avoid,
    })
}

/// The `--avoid-edge` values, syntax only (before the part file is read): 1-based.
fn parse_edges(flags: &[String]) -> Result<Vec<usize>> {
    flags.iter().map(|k| parse_edge(k)).collect()
}

/// The untouchable edges of a run, 0-based: the part file's `avoid_edges` and then the
/// `--avoid-edge` flags (`asked`, parsed from `texts`), each flag checked against the part's
/// edges. (The planner sorts them and drops repeats.)
fn avoid_edges(
    path: &Path,
    loaded: &Loaded,
    asked: &[usize],
    texts: &[String],
) -> Result<Vec<usize>> {
    let part = &loaded.part;
    let mut avoid = loaded.file_avoid.clone();
    for (k, text) in asked.iter().zip(texts) {
        if *k > part.len() {
            return Err(bad(format!(
                "--avoid-edge {text}: {} has no edge e{k}: its edges are e1 to e{} (numbered as in the outputs: e1 the longest, counter-clockwise)",
                path.display(),
                part.len()
            )));
        }
        avoid.push(k - 1);
    }
    avoid.sort_unstable();
    avoid.dedup();
    Ok(avoid)
}

/// The JSON form of untouchable edges (0-based).
fn avoided_refs(part: &Part, avoid: &[usize]) -> Vec<FeatureRef> {
    avoid
        .iter()
        .map(|&k| FeatureRef::edge_of(part, k))
        .collect()
}

/// Read a part file; `mu` replaces the file's friction. Also the file's untouchable edges.
fn read(path: &Path, mu: Option<[f64; 2]>) -> Result<(Part, Uncertainty, Vec<usize>)> {
    let label = path.display().to_string();
    let bytes =
        std::fs::read(path).map_err(|e| bad(format!("{label}: cannot read the part file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        // (A UTF-8 byte-order mark is fine: partfile skips it.)
        let what = match e.as_bytes() {
            [0xff, 0xfe, ..] | [0xfe, 0xff, ..] => {
                "the file is UTF-16 (it starts with a UTF-16 byte-order mark); save it as UTF-8"
                    .to_string()
            }
            _ => format!("the file is not UTF-8 text ({})", e.utf8_error()),
        };
        bad(format!("{label}: cannot read the part file: {what}"))
    })?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "part".into());
    build(&label, &stem, &text, mu)
}

/// Read, validate and build the part in `path` for a command that uses one friction
/// coefficient and no uncertainty (`simulate`, `validate`): a friction interval or an
/// uncertainty in the file is reported as not used, and the part carries the interval's lowest
/// coefficient.
pub(crate) fn load_part(path: &Path, mu: Option<f64>) -> Result<Part> {
    let (part, u, avoid) = read(path, mu.map(|m| [m, m]))?;
    if !avoid.is_empty() {
        eprintln!(
            "warning: {}: this command has no untouchable edges; ignoring the file's avoid_edges",
            path.display()
        );
    }
    if u != Uncertainty::exact(part.mu()) {
        eprintln!(
            "warning: {}: this command uses one friction coefficient and no uncertainty; ignoring the file's {}, using mu {}",
            path.display(),
            describe_uncertainty(&u),
            part.mu()
        );
    }
    Ok(part)
}

fn build(
    label: &str,
    stem: &str,
    text: &str,
    mu: Option<[f64; 2]>,
) -> Result<(Part, Uncertainty, Vec<usize>)> {
    let p = partfile::parse(label, stem, text, mu).map_err(anyhow::Error::new)?;
    for w in &p.warnings {
        eprintln!("warning: {label}: {w}");
    }
    Ok((p.part, p.u, p.avoid_edges))
}

/// `u` in words, e.g. `mu 0.15 to 0.35, +-5 deg in delta, +-5 deg gripper and +-50 deg part
/// orientation (+-55 deg in phi)`.
pub(crate) fn describe_uncertainty(u: &Uncertainty) -> String {
    let mu = if u.mu_min == u.mu_max {
        format!("mu {}", u.mu_min)
    } else {
        format!("mu {} to {}", u.mu_min, u.mu_max)
    };
    format!(
        "{mu}, +-{} deg in delta, +-{} deg gripper and +-{} deg part orientation (+-{} deg in phi)",
        u.delta,
        u.phi,
        u.ori,
        u.phi_total()
    )
}

/// The part's friction as the header lines print it: `mu 0.25 (friction angle 14.036 deg)`,
/// or for an interval `mu 0.15 to 0.35 (friction angle 8.531 to 19.290 deg)`.
fn friction_text(u: &Uncertainty) -> String {
    if u.mu_min == u.mu_max {
        format!(
            "mu {} (friction angle {:.3} deg)",
            u.mu_min,
            friction_angle(u.mu_min)
        )
    } else {
        format!(
            "mu {} to {} (friction angle {:.3} to {:.3} deg)",
            u.mu_min,
            u.mu_max,
            friction_angle(u.mu_min),
            friction_angle(u.mu_max)
        )
    }
}

/// The assumed uncertainty, as the header lines print it.
fn assumed_text(u: &Uncertainty) -> String {
    let mu = if u.mu_min == u.mu_max {
        format!("mu {}", u.mu_min)
    } else {
        format!("mu anywhere in [{}, {}]", u.mu_min, u.mu_max)
    };
    format!(
        "assumed uncertainty: {mu}, +-{} deg in delta, +-{} deg gripper and +-{} deg part orientation (+-{} deg in phi)",
        u.delta,
        u.phi,
        u.ori,
        u.phi_total()
    )
}

/// The caption of a guaranteed diagram's drawing.
fn svg_caption(u: &Uncertainty) -> String {
    let mu = if u.mu_min == u.mu_max {
        format!("μ = {}", u.mu_min)
    } else {
        format!("μ anywhere in [{}, {}]", u.mu_min, u.mu_max)
    };
    format!(
        "Assumed: {mu}; ±{}° in δ; ±{}° gripper and ±{}° part orientation, so ±{}° in φ. Faint: without uncertainty, at μ = {}.",
        u.delta,
        u.phi,
        u.ori,
        u.phi_total(),
        0.5 * (u.mu_min + u.mu_max)
    )
}

/// `u` is more than one known friction coefficient.
fn uncertain(part: &Part, u: &Uncertainty) -> bool {
    *u != Uncertainty::exact(part.mu())
}

fn kind_of(kind: DiagramKindArg) -> DiagramKind {
    match kind {
        DiagramKindArg::PushStability => DiagramKind::PushStability,
        DiagramKindArg::SeekAvoidance => DiagramKind::SeekAvoidance,
        DiagramKindArg::OffsetGrasp => DiagramKind::OffsetGrasp,
        DiagramKindArg::OffsetGraspPlane2 => DiagramKind::OffsetGraspPlane2,
        DiagramKindArg::SqueezeGrasp => DiagramKind::SqueezeGrasp,
        DiagramKindArg::PushGrasp => DiagramKind::PushGrasp,
    }
}

/// The diagram of `kind` for `part` under `u` with the edges `avoid` (0-based, in range)
/// untouchable: the nominal diagram when `u` is exact, else the guaranteed one. With edges to
/// avoid it is the diagram `plan` writes: the analysis (robust under uncertainty) cut by
/// [`grasp::Analysis::avoiding`], then eroded.
fn compute_under(kind: DiagramKindArg, part: &Part, u: &Uncertainty, avoid: &[usize]) -> Diagram {
    if avoid.is_empty() {
        return if uncertain(part, u) {
            uncertainty::guaranteed(part, kind_of(kind), u)
        } else {
            compute(kind, part)
        };
    }
    let a = if uncertain(part, u) {
        uncertainty::analysis(part, u)
    } else {
        grasp::Analysis::new(part)
    };
    uncertainty::guaranteed_with(part, kind_of(kind), u, &a.avoiding(part, avoid))
}

/// The part at the middle of the friction interval: the nominal diagrams drawn faintly under
/// the guaranteed ones.
fn nominal_part(part: &Part, u: &Uncertainty) -> Part {
    part.with_mu(0.5 * (u.mu_min + u.mu_max))
        .unwrap_or_else(|_| part.clone())
}

fn compute(kind: DiagramKindArg, part: &Part) -> Diagram {
    match kind {
        DiagramKindArg::PushStability => push_stability(part),
        DiagramKindArg::SeekAvoidance => grasp::seek_avoidance_diagram(part),
        DiagramKindArg::OffsetGrasp => grasp::offset_grasp(part),
        DiagramKindArg::OffsetGraspPlane2 => grasp::offset_grasp_plane2(part),
        DiagramKindArg::SqueezeGrasp => grasp::squeeze_grasp(part),
        DiagramKindArg::PushGrasp => grasp::push_grasp(part),
    }
}

/// A diagram's JSON document: the report, plus the uncertainty it is guaranteed under when
/// that is not exact.
#[derive(Serialize)]
struct DiagramDoc<'a> {
    #[serde(flatten)]
    report: DiagramReport,
    /// The untouchable edges the diagram avoids (`--avoid-edge`, the part file's
    /// `avoid_edges`); absent when none.
    #[serde(skip_serializing_if = "<[FeatureRef]>::is_empty")]
    avoided_edges: &'a [FeatureRef],
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
}

/// The plan's JSON document, plus the uncertainty it was planned under when that is not exact.
#[derive(Serialize)]
struct PlanDoc {
    #[serde(flatten)]
    report: report::PlanReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
}

/// A query answer, plus the untouchable edges and the uncertainty it was located under when
/// there are any and that is not exact.
#[derive(Serialize)]
struct QueryDoc {
    #[serde(flatten)]
    report: QueryReport,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    avoided_edges: Vec<FeatureRef>,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
}

/// How a diagram under uncertainty is drawn: the nominal diagram beneath it, and the chosen
/// move (with the rectangle of the given uncertainty) if any.
struct Guaranteed<'a> {
    u: &'a Uncertainty,
    nominal: &'a Diagram,
    chosen: Option<[f64; 2]>,
}

/// The SVG and JSON documents of a diagram avoiding the untouchable edges `avoid` (0-based;
/// the SVG marks them, the JSON lists them); `g` when it is the guaranteed diagram under a
/// non-exact uncertainty.
fn documents(
    part: &Part,
    diagram: &Diagram,
    g: Option<&Guaranteed>,
    avoid: &[usize],
) -> Result<(String, String)> {
    let options = suregrasp_render::Options { avoid };
    let svg = match g {
        None => suregrasp_render::diagram_svg_with(part, diagram, &options),
        Some(g) => suregrasp_render::guaranteed_svg_with(
            part,
            g.nominal,
            diagram,
            g.chosen.map(|c| (c, [g.u.delta, g.u.phi_total()])),
            &svg_caption(g.u),
            &options,
        ),
    };
    let doc = DiagramDoc {
        report: DiagramReport::new(part, diagram),
        avoided_edges: &avoided_refs(part, avoid),
        uncertainty: g.map(|g| *g.u),
    };
    let mut json = to_json(part, &doc).context("cannot serialize the diagram")?;
    json.push('\n');
    Ok((svg, json))
}

/// Pretty JSON; compact (the same numbers, half the bytes) for parts drawn simplified, whose
/// diagram files run to megabytes per diagram.
fn to_json<T: Serialize>(part: &Part, doc: &T) -> serde_json::Result<String> {
    if part.len() > suregrasp_render::SIMPLIFY_ABOVE {
        serde_json::to_string(doc)
    } else {
        serde_json::to_string_pretty(doc)
    }
}

/// Both paths name one existing file.
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// `suregrasp diagram KIND PART [--mu X | --mu-min A --mu-max B] [--u-phi D] [--u-ori D]
/// [--u-delta D] [--avoid-edge K]... [--svg FILE] [--json FILE]`.
pub fn diagram(a: &DiagramArgs, out: &mut Out) -> Result<ExitCode> {
    check_uncertainty_flags(&a.u)?;
    let asked = parse_edges(&a.avoid_edge)?;
    if let (Some(s), Some(j)) = (&a.svg, &a.json) {
        if s == j || same_file(s, j) {
            return Err(bad(format!(
                "--svg and --json name the same file: {}",
                s.display()
            )));
        }
    }
    for (flag, p) in [("--svg", &a.svg), ("--json", &a.json)] {
        if let Some(p) = p {
            if same_file(p, &a.part) {
                return Err(bad(format!(
                    "{flag} {}: that is the part file; refusing to overwrite it",
                    p.display()
                )));
            }
        }
    }
    let loaded = load(&a.part, &a.u)?;
    let avoid = avoid_edges(&a.part, &loaded, &asked, &a.avoid_edge)?;
    let Loaded { part, u, .. } = loaded;
    // Refused destinations fail before the computation; write_set checks again.
    for p in [&a.svg, &a.json].into_iter().flatten() {
        resolve(p, Dest::Named)?;
    }
    let diagram = compute_under(a.kind, &part, &u, &avoid);
    if a.svg.is_none() && a.json.is_none() {
        for line in summary(&part, &diagram, &u, &avoid) {
            out.line(&line)?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let nominal;
    let g = if uncertain(&part, &u) {
        // The faint nominal diagram beneath avoids the same edges (as `plan` draws it).
        let n = nominal_part(&part, &u);
        nominal = compute_under(a.kind, &n, &Uncertainty::exact(n.mu()), &avoid);
        Some(Guaranteed {
            u: &u,
            nominal: &nominal,
            chosen: None,
        })
    } else {
        None
    };
    let (svg, json) = documents(&part, &diagram, g.as_ref(), &avoid)?;
    let mut files = Vec::new();
    if let Some(p) = &a.svg {
        files.push(OutFile::named(p, svg));
    }
    if let Some(p) = &a.json {
        files.push(OutFile::named(p, json));
    }
    let paths: Vec<PathBuf> = files.iter().map(|f| f.path.clone()).collect();
    write_set(files)?;
    for p in &paths {
        out.line(&format!("wrote {}", p.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The delta intervals a region covers.
fn delta_ranges(region: &Region) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = Vec::new();
    for t in region.trapezoids() {
        match v.last_mut() {
            Some(last) if t.d0 <= last.1 + ANGLE_TOL_DEG => last.1 = last.1.max(t.d1),
            _ => v.push((t.d0, t.d1)),
        }
    }
    v
}

/// The human summary of a diagram, one string per line.
fn summary(part: &Part, diagram: &Diagram, u: &Uncertainty, avoid: &[usize]) -> Vec<String> {
    let mut lines = if uncertain(part, u) {
        vec![
            format!(
                "{}: {} diagram guaranteed under uncertainty, {} edges, {}, {} regions",
                part.name(),
                diagram.kind.name(),
                part.len(),
                friction_text(u),
                diagram.regions.len()
            ),
            format!("  {}", assumed_text(u)),
        ]
    } else {
        vec![format!(
            "{}: {} diagram, {} edges, mu {} (friction angle {:.3} deg), {} regions",
            part.name(),
            diagram.kind.name(),
            part.len(),
            part.mu(),
            part.alpha(),
            diagram.regions.len()
        )]
    };
    if !avoid.is_empty() {
        let it = if avoid.len() == 1 { "it" } else { "them" };
        lines.push(if diagram.kind == DiagramKind::PushStability {
            // The push phase of the grasp diagrams: the second jaw may close at any moment.
            format!(
                "  untouchable: {}; no push below turns the part through an orientation where either jaw lies flat on {it}",
                edges_text(part, avoid)
            )
        } else {
            format!(
                "  untouchable: {}; no move below lies a finger flat on {it} while pushing, squeezing or in the final grasp",
                edges_text(part, avoid)
            )
        });
    }
    for r in &diagram.regions {
        let ranges = delta_ranges(&r.region)
            .iter()
            .map(|(a, b)| format!("{a:.3} to {b:.3}"))
            .collect::<Vec<_>>()
            .join(" and ");
        let area = r.region.area();
        lines.push(match r.label {
            Label::Edge { edge } => {
                let [i, j] = part.edge_input(edge);
                format!(
                    "  e{} (input {i}-{j}): final phi {:.3}, area {area:.3} deg^2, delta {ranges}",
                    Part::edge_label(edge),
                    r.final_phi
                )
            }
            Label::Rolls => format!("  rolls: area {area:.3} deg^2, delta {ranges}"),
            Label::Grasp { .. } => format!(
                "  {}: final phi {:.3}, area {area:.3} deg^2, delta {ranges}",
                label_text(part, r.label),
                r.final_phi
            ),
            Label::Wedged { .. } => format!(
                "  {} (V-V wedge, avoid): area {area:.3} deg^2",
                label_text(part, r.label)
            ),
        });
    }
    lines
}

/// `suregrasp query PART --motion push --phi DEG --delta DEG [--mu X | --mu-min A --mu-max B]
/// [--u-phi D] [--u-ori D] [--u-delta D] [--avoid-edge K]...`.
///
/// Under uncertainty the move is located in the guaranteed diagram, so `guaranteed` accounts
/// for all of it and `margin_deg` is the extra uncertainty the move still absorbs. With
/// untouchable edges it is located in the diagram that avoids them.
pub fn query(a: &QueryArgs, out: &mut Out) -> Result<ExitCode> {
    let phi = check_phi("--phi", a.phi)?;
    let delta = check_angle("--delta", a.delta)?;
    let asked = parse_edges(&a.avoid_edge)?;
    let loaded = load(&a.part, &a.u)?;
    let avoid = avoid_edges(&a.part, &loaded, &asked, &a.avoid_edge)?;
    let Loaded { part, u, .. } = loaded;
    let (name, kind) = match a.motion {
        Motion::Push => ("push", DiagramKindArg::PushStability),
        Motion::Squeeze => ("squeeze", DiagramKindArg::SqueezeGrasp),
        Motion::Offset => ("offset", DiagramKindArg::OffsetGrasp),
        Motion::Offset2 => ("offset2", DiagramKindArg::OffsetGraspPlane2),
        Motion::PushGrasp => ("push-grasp", DiagramKindArg::PushGrasp),
    };
    let diagram = compute_under(kind, &part, &u, &avoid);
    let mut report = report::query(&part, &diagram, name, phi, delta);
    // The answer repeats the question as given (the reduction is only for computing).
    report.phi = a.phi;
    let doc = QueryDoc {
        report,
        avoided_edges: avoided_refs(&part, &avoid),
        uncertainty: uncertain(&part, &u).then_some(u),
    };
    let line = serde_json::to_string(&doc).context("cannot serialize the answer")?;
    out.line(&line)?;
    Ok(ExitCode::SUCCESS)
}

/// `suregrasp demo [--out DIR]`: `plan` for every built-in example part.
pub fn demo(a: &DemoArgs, out: &mut Out) -> Result<ExitCode> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    // Every part's files form one set, published together once all are written; the lines
    // are printed after, in the order of the parts.
    let mut planned: Vec<Planned> = Vec::new();
    for e in EXAMPLES {
        match build(&examples::label(e), e.name, e.text, None) {
            Ok((part, u, avoid)) => {
                let files = Files {
                    avoid,
                    ..Files::all(part.name())
                };
                planned.push(plan_part(&part, &u, &a.out, &files)?);
            }
            // The built-in parts are valid; a failure here is a bug.
            Err(err) => return Err(anyhow!("built-in example {}: {err:#}", e.name)),
        }
    }
    // The paper's Figure 3: the triangle under friction and pose uncertainty.
    let e = &EXAMPLES[0];
    match build(
        &examples::label(e),
        e.name,
        e.text,
        Some([FIGURE3.mu_min, FIGURE3.mu_max]),
    ) {
        Ok((part, _, avoid)) => {
            let u = FIGURE3;
            let files = Files {
                stem: format!("{}-figure3", part.name()),
                kinds: Some(&[DiagramKind::SqueezeGrasp]),
                avoid,
                ..Files::all(part.name())
            };
            let mut p = plan_part(&part, &u, &a.out, &files)?;
            p.header = Some(format!(
                "{} under the uncertainty of Brost's Figure 3:",
                part.name()
            ));
            planned.push(p);
        }
        Err(err) => return Err(anyhow!("built-in example {}: {err:#}", e.name)),
    }
    publish(planned, out)
}

/// Write every planned file as one set, then print each plan: its header, a `wrote FILE`
/// line per file, its lines.
fn publish(planned: Vec<Planned>, out: &mut Out) -> Result<ExitCode> {
    let mut files = Vec::new();
    let mut texts = Vec::new();
    for p in planned {
        let wrote: Vec<String> = p
            .files
            .iter()
            .map(|f| format!("wrote {}", f.path.display()))
            .collect();
        files.extend(p.files);
        texts.push((p.header, wrote, p.lines));
    }
    write_set(files)?;
    for (header, wrote, lines) in texts {
        for line in header.iter().chain(&wrote).chain(&lines) {
            out.line(line)?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `suregrasp plan PART [--out DIR] [--mu X | --mu-min A --mu-max B] [--u-phi D] [--u-ori D]
/// [--u-delta D] [--avoid-edge K]... [--json FILE]`.
pub fn plan(a: &PlanArgs, out: &mut Out) -> Result<ExitCode> {
    // The edge numbers' syntax is checked before the part file is read; their range after.
    let asked = parse_edges(&a.avoid_edge)?;
    if let Some(j) = &a.json {
        if same_file(j, &a.part) {
            return Err(bad(format!(
                "--json {}: that is the part file; refusing to overwrite it",
                j.display()
            )));
        }
    }
    let loaded = load(&a.part, &a.u)?;
    let avoid = avoid_edges(&a.part, &loaded, &asked, &a.avoid_edge)?;
    let Loaded { part, u, .. } = loaded;
    // A destination that will be refused fails now, not after the computation (and before
    // --out is created); write_set checks again.
    // (A --json inside a --out not yet made is checked when written.)
    if let Some(j) = a.json.as_ref().filter(|j| {
        j.parent()
            .is_none_or(|d| d.as_os_str().is_empty() || d.exists())
    }) {
        resolve(j, Dest::Named)?;
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    let files = Files {
        avoid,
        json: a.json.clone(),
        ..Files::all(part.name())
    };
    publish(vec![plan_part(&part, &u, &a.out, &files)?], out)
}

/// An `--avoid-edge` value: a 1-based edge number, `K` or `eK`.
fn parse_edge(text: &str) -> Result<usize> {
    let digits = text
        .strip_prefix('e')
        .or_else(|| text.strip_prefix('E'))
        .unwrap_or(text);
    match digits.parse::<usize>() {
        Ok(k) if k >= 1 => Ok(k),
        _ => Err(bad(format!(
            "--avoid-edge {text}: expected an edge number K >= 1 (the paper's e1..en, as the outputs name edges; `2` or `e2`)"
        ))),
    }
}

/// The 1-based, input-indexed text of a label, e.g. `(e1,V3) [e1 = input 0-1, V3 = input 2]`.
fn label_text(part: &Part, label: Label) -> String {
    let f = |x: suregrasp_core::contact_pairs::Feature| match FeatureRef::of(part, x) {
        FeatureRef::Edge { edge, input } => (
            format!("e{edge}"),
            format!("e{edge} = input {}-{}", input[0], input[1]),
        ),
        FeatureRef::Vertex { vertex, input } => {
            (format!("V{vertex}"), format!("V{vertex} = input {input}"))
        }
    };
    match label {
        Label::Grasp { plane1, plane2 } | Label::Wedged { plane1, plane2 } => {
            let ((a, an), (b, bn)) = (f(plane1), f(plane2));
            format!("({a},{b}) [{an}, {bn}]")
        }
        Label::Edge { edge } => format!("e{}", edge + 1),
        Label::Rolls => "rolls".into(),
    }
}

/// Which diagrams `plan_part` writes, and how it names them (`STEM-KIND.svg`, `.json`); the
/// untouchable edges it plans with, and where the plan's own JSON goes, if anywhere.
struct Files {
    stem: String,
    /// `None`: all six.
    kinds: Option<&'static [DiagramKind]>,
    /// Untouchable edges, 0-based.
    avoid: Vec<usize>,
    /// The plan document (`--json`).
    json: Option<PathBuf>,
}

impl Files {
    fn all(stem: &str) -> Files {
        Files {
            stem: stem.to_string(),
            kinds: None,
            avoid: Vec::new(),
            json: None,
        }
    }
}

/// A plan ready to publish: its files and the lines to print after them.
struct Planned {
    header: Option<String>,
    files: Vec<OutFile>,
    lines: Vec<String>,
}

/// The diagrams of `part` under `u` named by `files` in `dir` (and the plan document if asked)
/// and the plan's lines; nothing is written yet.
fn plan_part(part: &Part, u: &Uncertainty, dir: &Path, files: &Files) -> Result<Planned> {
    let uncertain = uncertain(part, u);
    // Edge indices were checked against this part by the caller; a failure here is a bug.
    let plan_under = |part: &Part, u: &Uncertainty| {
        planner::plan_with(part, u, &files.avoid).map_err(|e| anyhow!("{e}"))
    };
    let (p, nominal) = if uncertain {
        let nominal = nominal_part(part, u);
        (
            plan_under(part, u)?,
            Some(plan_under(&nominal, &Uncertainty::exact(nominal.mu()))?.diagrams),
        )
    } else {
        (plan_under(part, u)?, None)
    };
    let mut written = Vec::new();
    let mut lines = Vec::new();
    for (i, d) in p.diagrams.iter().enumerate() {
        if files.kinds.is_some_and(|k| !k.contains(&d.kind)) {
            continue;
        }
        let g = nominal.as_ref().map(|n| Guaranteed {
            u,
            nominal: &n[i],
            chosen: p
                .grasp_types
                .iter()
                .find(|g| g.kind == d.kind.name())
                .and_then(|g| g.candidates.first())
                .map(|c| [c.delta, c.phi]),
        });
        let (svg, json) = documents(part, d, g.as_ref(), &p.avoided)?;
        let stem = format!("{}-{}", files.stem, d.kind.name());
        for (ext, text) in [("svg", svg), ("json", json)] {
            written.push(OutFile::derived(dir.join(format!("{stem}.{ext}")), text));
        }
    }
    if let Some(path) = &files.json {
        let doc = PlanDoc {
            report: report::PlanReport::new(part, &p, uncertain.then_some(u)),
            uncertainty: uncertain.then_some(*u),
        };
        let mut text = to_json(part, &doc).context("cannot serialize the plan")?;
        text.push('\n');
        written.push(OutFile::named(path, text));
    }
    if uncertain {
        lines.push(format!(
            "{}: {} edges, {}",
            part.name(),
            part.len(),
            friction_text(u)
        ));
        lines.push(format!(
            "  {}; every move below is guaranteed for all of it",
            assumed_text(u)
        ));
    } else {
        lines.push(format!(
            "{}: {} edges, mu {} (friction angle {:.3} deg)",
            part.name(),
            part.len(),
            part.mu(),
            part.alpha()
        ));
    }
    if !p.avoided.is_empty() {
        lines.push(format!(
            "  untouchable: {}; no move below lies a finger flat on {} while pushing, squeezing or in the final grasp",
            edges_text(part, &p.avoided),
            if p.avoided.len() == 1 { "it" } else { "them" }
        ));
    }
    for g in &p.grasp_types {
        if g.candidates.is_empty() {
            lines.push(format!("  {}: no guaranteed move", g.kind));
            continue;
        }
        lines.push(format!(
            "  {}: {} reachable grasp(s), best first",
            g.kind,
            g.candidates.len()
        ));
        for c in &g.candidates {
            lines.push(candidate_line(part, c, uncertain.then_some(u)));
        }
    }
    lines.extend(ranking_lines(part, &p, uncertain));
    Ok(Planned {
        header: None,
        files: written,
        lines,
    })
}

/// Edges as `e1 (input 0-1), e3 (input 2-0)`.
fn edges_text(part: &Part, edges: &[usize]) -> String {
    edges
        .iter()
        .map(|&k| {
            let [i, j] = part.edge_input(k);
            format!("e{} (input {i}-{j})", Part::edge_label(k))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The ranking table across grasp types and the recommendation, with the rule in words.
fn ranking_lines(part: &Part, p: &planner::Plan, uncertain: bool) -> Vec<String> {
    let ranked = p.ranked();
    let Some(best) = &p.recommended else {
        return vec![if p.avoided.is_empty() {
            "  recommended: none (no grasp type has a guaranteed move)".to_string()
        } else {
            format!(
                "  recommended: none (no grasp type has a guaranteed move avoiding {})",
                edges_text(part, &p.avoided)
            )
        }];
    };
    let margin = if uncertain {
        "margin beyond the given uncertainty"
    } else {
        "margin"
    };
    let mut lines = vec![format!(
        "  ranking, every grasp type: by {margin} (equal within one {} deg step), then firmness (wedging slack, 90 + alpha - max(lambda, rho), deg), then balance (COF over the grasped edge: 1 centred, 0 over an end)",
        suregrasp_core::decision::MARGIN_STEP_DEG
    )];
    let labels: Vec<String> = ranked
        .iter()
        .map(|(_, c)| label_text(part, c.label))
        .collect();
    let lw = labels.iter().map(String::len).max().unwrap_or(0).max(11);
    let kw = ranked
        .iter()
        .map(|(k, _)| k.len())
        .max()
        .unwrap_or(0)
        .max(10);
    lines.push(format!(
        "    {:>4}  {:kw$}  {:lw$}  {:>7}  {:>7}  {:>7}  {:>8}  {:>7}",
        "rank", "grasp type", "final grasp", "phi", "delta", "margin", "firmness", "balance"
    ));
    for ((kind, c), label) in ranked.iter().zip(&labels) {
        lines.push(format!(
            "    {:>4}  {kind:kw$}  {label:lw$}  {:>7.2}  {:>7.2}  {:>7.2}  {:>8.2}  {:>7.3}",
            c.overall_rank, c.phi, c.delta, c.margin_deg, c.quality.firmness_deg, c.quality.balance
        ));
    }
    lines.push(format!(
        "  recommended: {} {}: move phi {:.2} delta {:.2}",
        best.kind,
        label_text(part, best.candidate.label),
        best.candidate.phi,
        best.candidate.delta
    ));
    lines.push(format!("    why: {}", best.why));
    lines
}

/// One candidate of the plan; under uncertainty with what the move tolerates.
fn candidate_line(part: &Part, c: &Candidate, u: Option<&Uncertainty>) -> String {
    let head = format!(
        "    {}: final phi {:.3}, area {:.1} deg^2; best move delta {:.2} phi {:.2}",
        label_text(part, c.label),
        c.final_phi,
        c.area_deg2,
        c.delta,
        c.phi,
    );
    match u {
        None => format!("{head}, margin {:.2} deg", c.margin_deg),
        Some(u) => {
            let [d, phi] = c.tolerated(u);
            format!(
                "{head}; tolerates +-{d:.2} deg in delta and +-{phi:.2} deg in phi (a margin of {:.2} deg beyond the given)",
                c.margin_deg
            )
        }
    }
}

fn finish(failed: usize, total: usize) -> Result<ExitCode> {
    if failed == 0 {
        Ok(ExitCode::SUCCESS)
    } else {
        Err(anyhow!("{failed} of {total} files could not be written"))
    }
}

/// `suregrasp parts [--write DIR [--force]]`.
pub fn parts(a: &PartsArgs, out: &mut Out) -> Result<ExitCode> {
    let Some(dir) = &a.write else {
        let width = EXAMPLES.iter().map(|e| e.name.len()).max().unwrap_or(0);
        for e in EXAMPLES {
            out.line(&format!("{:width$}  {}", e.name, e.about))?;
        }
        return Ok(ExitCode::SUCCESS);
    };
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the directory {}", dir.display()))?;
    let mut failed = 0;
    for e in EXAMPLES {
        let path: PathBuf = dir.join(e.file);
        let result = if !a.force && path.symlink_metadata().is_ok() {
            Err(anyhow!(
                "{} already exists (use --force to replace it)",
                path.display()
            ))
        } else {
            write_set(vec![OutFile::derived(path.clone(), e.text.to_string())])
        };
        match result {
            Ok(()) => out.line(&format!("wrote {}", path.display()))?,
            Err(err) => {
                eprintln!("error: {err:#}");
                failed += 1;
            }
        }
    }
    finish(failed, EXAMPLES.len())
}
