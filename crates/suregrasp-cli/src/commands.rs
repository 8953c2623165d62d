//! The subcommands.

use crate::examples::{self, EXAMPLES};
use crate::output::{write_all, Out};
use crate::QueryArgs;
use crate::{
    partfile, BadInput, DemoArgs, DiagramArgs, DiagramKindArg, Motion, PartsArgs, PlanArgs,
};
use anyhow::{anyhow, Context, Result};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use suregrasp_core::diagram::{Diagram, Label};
use suregrasp_core::numeric::ANGLE_TOL_DEG;
use suregrasp_core::part::{Part, PartError};
use suregrasp_core::push::push_stability;
use suregrasp_core::region::Region;
use suregrasp_core::report::{self, DiagramReport, FeatureRef};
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

/// Read, validate and build the part in `path`; warnings go to stderr.
pub(crate) fn load_part(path: &Path, mu: Option<f64>) -> Result<Part> {
    let label = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("{label}: cannot read the part file: {e}")))?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "part".into());
    build(&label, &stem, &text, mu)
}

fn build(label: &str, stem: &str, text: &str, mu: Option<f64>) -> Result<Part> {
    let (part, warnings) = partfile::parse(label, stem, text, mu).map_err(anyhow::Error::new)?;
    for w in &warnings {
        eprintln!("warning: {label}: {w}");
    }
    Ok(part)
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

/// The SVG and JSON documents of a diagram.
fn documents(part: &Part, diagram: &Diagram) -> Result<(String, String)> {
    let svg = suregrasp_render::diagram_svg(part, diagram);
    let mut json = serde_json::to_string_pretty(&DiagramReport::new(part, diagram))
        .context("cannot serialize the diagram")?;
    json.push('\n');
    Ok((svg, json))
}

/// Both paths name one existing file.
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// `suregrasp diagram KIND PART [--mu X] [--svg FILE] [--json FILE]`.
pub fn diagram(a: &DiagramArgs, out: &mut Out) -> Result<ExitCode> {
    let mu = check_mu(a.mu)?;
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
    let part = load_part(&a.part, mu)?;
    let diagram = compute(a.kind, &part);
    if a.svg.is_none() && a.json.is_none() {
        for line in summary(&part, &diagram) {
            out.line(&line)?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let (svg, json) = documents(&part, &diagram)?;
    let mut files = Vec::new();
    if let Some(p) = &a.svg {
        files.push((p.clone(), svg));
    }
    if let Some(p) = &a.json {
        files.push((p.clone(), json));
    }
    write_all(&files)?;
    for (p, _) in &files {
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
fn summary(part: &Part, diagram: &Diagram) -> Vec<String> {
    let mut lines = vec![format!(
        "{}: {} diagram, {} edges, mu {} (friction angle {:.3} deg), {} regions",
        part.name(),
        diagram.kind.name(),
        part.len(),
        part.mu(),
        part.alpha(),
        diagram.regions.len()
    )];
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

/// `suregrasp query PART --motion push --phi DEG --delta DEG [--mu X]`.
pub fn query(a: &QueryArgs, out: &mut Out) -> Result<ExitCode> {
    let phi = check_angle("--phi", a.phi)?;
    let delta = check_angle("--delta", a.delta)?;
    let mu = check_mu(a.mu)?;
    let part = load_part(&a.part, mu)?;
    let (name, kind) = match a.motion {
        Motion::Push => ("push", DiagramKindArg::PushStability),
        Motion::Squeeze => ("squeeze", DiagramKindArg::SqueezeGrasp),
        Motion::Offset => ("offset", DiagramKindArg::OffsetGrasp),
        Motion::Offset2 => ("offset2", DiagramKindArg::OffsetGraspPlane2),
        Motion::PushGrasp => ("push-grasp", DiagramKindArg::PushGrasp),
    };
    let diagram = compute(kind, &part);
    let line = serde_json::to_string(&report::query(&part, &diagram, name, phi, delta))
        .context("cannot serialize the answer")?;
    out.line(&line)?;
    Ok(ExitCode::SUCCESS)
}

/// `suregrasp demo [--out DIR]`: `plan` for every built-in example part.
pub fn demo(a: &DemoArgs, out: &mut Out) -> Result<ExitCode> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    let mut failed = 0;
    let mut total = 0;
    for e in EXAMPLES {
        match build(&examples::label(e), e.name, e.text, None) {
            Ok(part) => {
                let (f, t) = plan_part(&part, &a.out, out)?;
                failed += f;
                total += t;
            }
            Err(err) => {
                eprintln!("error: {err:#}");
                failed += 1;
                total += 1;
            }
        }
    }
    finish(failed, total)
}

/// `suregrasp plan PART [--out DIR] [--mu X]`.
pub fn plan(a: &PlanArgs, out: &mut Out) -> Result<ExitCode> {
    let mu = check_mu(a.mu)?;
    let part = load_part(&a.part, mu)?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    let (failed, total) = plan_part(&part, &a.out, out)?;
    finish(failed, total)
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

/// Write every diagram of `part` into `dir` and print the plan. Returns (failed, total) files.
fn plan_part(part: &Part, dir: &Path, out: &mut Out) -> Result<(usize, usize)> {
    let p = planner::plan(part);
    let (mut failed, mut total) = (0, 0);
    for d in &p.diagrams {
        let (svg, json) = documents(part, d)?;
        let stem = format!("{}-{}", part.name(), d.kind.name());
        for (ext, text) in [("svg", svg), ("json", json)] {
            total += 1;
            let path = dir.join(format!("{stem}.{ext}"));
            match write_all(&[(path.clone(), text)]) {
                Ok(()) => out.line(&format!("wrote {}", path.display()))?,
                Err(err) => {
                    eprintln!("error: {err:#}");
                    failed += 1;
                }
            }
        }
    }
    out.line(&format!(
        "{}: {} edges, mu {} (friction angle {:.3} deg)",
        part.name(),
        part.len(),
        part.mu(),
        part.alpha()
    ))?;
    for g in &p.grasp_types {
        if g.candidates.is_empty() {
            out.line(&format!("  {}: no guaranteed move", g.kind))?;
            continue;
        }
        out.line(&format!(
            "  {}: {} reachable grasp(s), best first",
            g.kind,
            g.candidates.len()
        ))?;
        for c in &g.candidates {
            out.line(&format!(
                "    {}: final phi {:.3}, area {:.1} deg^2; best move delta {:.2} phi {:.2}, margin {:.2} deg",
                label_text(part, c.label),
                c.final_phi,
                c.area_deg2,
                c.delta,
                c.phi,
                c.margin_deg
            ))?;
        }
    }
    Ok((failed, total))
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
            write_all(&[(path.clone(), e.text.to_string())])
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
