//! The subcommands `diagram`, `query`, `plan`, `demo` and `parts`: each turns its arguments
//! into one analysis request ([`crate::request`]), asks the core, and writes the answer
//! ([`crate::documents`], [`crate::text`], [`crate::output`]).

use crate::documents::{diagram_documents, plan_document, query_line};
use crate::examples::EXAMPLES;
use crate::output::{add_pngs, png_of, resolve, write_set, Dest, Out, OutFile};
use crate::request::{self, bad, check_angle, check_phi, check_uncertainty_flags, Request};
use crate::{DemoArgs, DiagramArgs, PartsArgs, PlanArgs, QueryArgs};
use anyhow::{anyhow, Context, Result};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use suregrasp_core::analysis::Analysis;
use suregrasp_core::diagram::{DiagramKind, Move};
use suregrasp_core::uncertainty::Uncertainty;

/// The uncertainty of the paper's Figure 3 (the triangle, `demo`): friction in (0.15, 0.35),
/// part orientation +-50 degrees, gripper orientation and motion direction +-5 degrees.
const FIGURE3: Uncertainty = Uncertainty {
    mu_min: 0.15,
    mu_max: 0.35,
    phi: 5.0,
    ori: 50.0,
    delta: 5.0,
};

/// Both paths name one existing file.
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Refuse an output path that is the part file.
fn not_the_part(flag: &str, out: &Path, part: &Path) -> Result<()> {
    if same_file(out, part) {
        return Err(bad(format!(
            "{flag} {}: that is the part file; refusing to overwrite it",
            out.display()
        )));
    }
    Ok(())
}

/// Refuse two output flags naming one file (`--svg` and `--png`, say).
pub(crate) fn distinct_outputs(outputs: &[(&str, &Option<PathBuf>)]) -> Result<()> {
    for (i, (fa, a)) in outputs.iter().enumerate() {
        for (fb, b) in &outputs[i + 1..] {
            if let (Some(a), Some(b)) = (a, b) {
                let resolved = |p: &Path| resolve(p, Dest::Named).ok();
                if a == b || same_file(a, b) || resolved(a).is_some_and(|r| Some(r) == resolved(b))
                {
                    return Err(bad(format!(
                        "{fa} and {fb} name the same file: {}",
                        a.display()
                    )));
                }
            }
        }
    }
    Ok(())
}

/// `suregrasp diagram KIND PART [SPEC] [--svg FILE] [--png FILE] [--json FILE]`.
pub fn diagram(a: &DiagramArgs, out: &mut Out) -> Result<ExitCode> {
    check_uncertainty_flags(&a.spec.u)?;
    let outputs = [("--svg", &a.svg), ("--png", &a.png), ("--json", &a.json)];
    distinct_outputs(&outputs)?;
    for (flag, p) in outputs {
        if let Some(p) = p {
            not_the_part(flag, p, &a.part)?;
        }
    }
    let Request { analysis, outline } = request::analysis(&a.part, &a.spec)?;
    // Refused destinations fail before the computation; write_set checks again.
    for p in outputs.iter().filter_map(|(_, p)| p.as_ref()) {
        resolve(p, Dest::Named)?;
    }
    let diagram = analysis.diagram(a.kind);
    if outputs.iter().all(|(_, p)| p.is_none()) {
        for line in crate::text::summary(&analysis, &diagram) {
            out.line(&line)?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    // The faint nominal diagram beneath a guaranteed one avoids the same edges (as `plan`
    // draws it).
    let nominal = analysis
        .uncertain()
        .then(|| analysis.nominal().diagram(a.kind));
    let (svg, json) =
        diagram_documents(&analysis, Some(&outline), &diagram, nominal.as_ref(), None)?;
    let png = a.png.as_ref().map(|p| png_of(&svg, p)).transpose()?;
    let mut files = Vec::new();
    if let Some(p) = &a.svg {
        files.push(OutFile::named(p, svg));
    }
    if let (Some(p), Some(png)) = (&a.png, png) {
        files.push(OutFile::named(p, png));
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

/// `suregrasp query PART --motion M --phi DEG --delta DEG [SPEC]`.
///
/// Under uncertainty the move is located in the guaranteed diagram, so `guaranteed` accounts
/// for all of it and `margin_deg` is the extra uncertainty the move still absorbs. With
/// untouchable edges it is located in the diagram that avoids them.
pub fn query(a: &QueryArgs, out: &mut Out) -> Result<ExitCode> {
    let phi = check_phi("--phi", a.phi)?;
    let delta = check_angle("--delta", a.delta)?;
    let analysis = request::analysis(&a.part, &a.spec)?.analysis;
    let mut report = analysis.query(a.motion, Move { delta, phi });
    if a.text {
        report.phi = a.phi;
        for l in crate::text::query_lines(&analysis, &report) {
            out.line(&l)?;
        }
    } else {
        out.line(&query_line(&analysis, report, a.phi)?)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// `suregrasp demo [--out DIR]`: `plan` for every built-in example part.
pub fn demo(a: &DemoArgs, out: &mut Out) -> Result<ExitCode> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    // Every part's files form one set, published together once all are written; the lines
    // are printed after, in the order of the parts.
    let mut planned: Vec<Planned> = Vec::new();
    // (The built-in parts are valid; a failure here is a bug.)
    for e in EXAMPLES {
        let Request { analysis, outline } = request::example_analysis(e, None)
            .map_err(|err| anyhow!("built-in example {}: {err:#}", e.name))?;
        let files = Files::all(analysis.part().name());
        planned.push(plan_part(&analysis, Some(&outline), &a.out, &files)?);
    }
    // The paper's Figure 3: the triangle under friction and pose uncertainty.
    let e = &EXAMPLES[0];
    let Request {
        analysis: triangle,
        outline,
    } = request::example_analysis(e, Some([FIGURE3.mu_min, FIGURE3.mu_max]))
        .map_err(|err| anyhow!("built-in example {}: {err:#}", e.name))?;
    let analysis = Analysis::new(
        triangle.part(),
        &suregrasp_core::analysis::Spec {
            avoid: triangle.avoided().to_vec(),
            ..suregrasp_core::analysis::Spec::under(FIGURE3)
        },
    )
    .map_err(|err| anyhow!("{err}"))?;
    let files = Files {
        stem: format!("{}-figure3", analysis.part().name()),
        kinds: Some(&[DiagramKind::SqueezeGrasp]),
        json: None,
        setup: None,
    };
    let mut p = plan_part(&analysis, Some(&outline), &a.out, &files)?;
    p.header = Some(format!(
        "{} under the uncertainty of Brost's Figure 3:",
        analysis.part().name()
    ));
    planned.push(p);
    // The example meshes: each stable pose planned (poses, drawing and plan JSON; the per-pose
    // diagrams only with `plan MESH`).
    for m in crate::meshes::demo_meshes(&a.out)? {
        planned.push(Planned {
            header: None,
            files: m.files,
            lines: m.lines,
        });
    }
    if a.png {
        for p in &mut planned {
            add_pngs(&mut p.files)?;
        }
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

/// `suregrasp plan PART [--out DIR] [SPEC] [--json FILE]`.
pub fn plan(a: &PlanArgs, out: &mut Out) -> Result<ExitCode> {
    if let Some(j) = &a.json {
        not_the_part("--json", j, &a.part)?;
    }
    if crate::meshes::is_mesh(&a.part) {
        if a.setup.is_some() {
            return Err(request::bad(format!(
                "--setup: {} is a mesh: motions are computed for a planar part file only (plan one pose's outline as a part file)",
                a.part.display()
            )));
        }
        return plan_mesh(a, out);
    }
    crate::meshes::no_mesh_options(&a.mesh, &a.part)?;
    let Request { analysis, outline } = request::analysis(&a.part, &a.spec)?;
    if a.setup.is_some() && !analysis.spec().cof.is_point() {
        // The motions' bounds (offsets, pushing distance, drift) are derived for one known
        // COF; a region would need each of them over the region.
        return Err(request::bad(
            "--setup: the motions assume the part's own centre of friction; a COF region (--cof-radius or the part file's) is not supported with --setup".into(),
        ));
    }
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
    // The setup (issue 11): read after the part file, so its errors come in the same order as
    // every other input's.
    let setup = match &a.setup {
        Some(path) => Some(crate::motions::read_setup(path)?),
        None => None,
    };
    let files = Files {
        json: a.json.clone(),
        setup,
        ..Files::all(analysis.part().name())
    };
    let mut planned = plan_part(&analysis, Some(&outline), &a.out, &files)?;
    if a.png {
        add_pngs(&mut planned.files)?;
    }
    publish(vec![planned], out)
}

/// `plan MESH`: every stable pose planned (its six diagrams, the poses' drawing and JSON, the
/// plan JSON), printed pose by pose.
fn plan_mesh(a: &PlanArgs, out: &mut Out) -> Result<ExitCode> {
    check_uncertainty_flags(&a.spec.u)?;
    if let Some(j) = a.json.as_ref().filter(|j| {
        j.parent()
            .is_none_or(|d| d.as_os_str().is_empty() || d.exists())
    }) {
        resolve(j, Dest::Named)?;
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create the directory {}", a.out.display()))?;
    let mut m =
        crate::meshes::plan_mesh(&a.part, &a.mesh, &a.spec, &a.out, a.json.as_deref(), true)?;
    if a.png {
        add_pngs(&mut m.files)?;
    }
    publish(
        vec![Planned {
            header: None,
            files: m.files,
            lines: m.lines,
        }],
        out,
    )
}

/// Which diagrams `plan_part` writes, and how it names them (`STEM-KIND.svg`, `.json`), and
/// where the plan's own JSON goes, if anywhere.
struct Files {
    stem: String,
    /// `None`: all six.
    kinds: Option<&'static [DiagramKind]>,
    /// The plan document (`--json`).
    json: Option<PathBuf>,
    /// `plan --setup`: each candidate's motion, in the plan document and the lines, and the
    /// recommended motion's drawing.
    setup: Option<suregrasp_core::setup::Setup>,
}

impl Files {
    fn all(stem: &str) -> Files {
        Files {
            stem: stem.to_string(),
            kinds: None,
            json: None,
            setup: None,
        }
    }
}

/// A plan ready to publish: its files and the lines to print after them.
struct Planned {
    header: Option<String>,
    files: Vec<OutFile>,
    lines: Vec<String>,
}

/// The diagrams of analysis `a` named by `files` in `dir` (and the plan document if asked)
/// and the plan's lines; nothing is written yet. `outline`: the user's, before the hull.
fn plan_part(
    a: &Analysis,
    outline: Option<&[[f64; 2]]>,
    dir: &Path,
    files: &Files,
) -> Result<Planned> {
    let p = a.plan();
    // Under uncertainty each guaranteed diagram is drawn over the nominal one.
    let nominal = a.uncertain().then(|| a.nominal().diagrams());
    let mut written = Vec::new();
    for (i, d) in p.diagrams.iter().enumerate() {
        if files.kinds.is_some_and(|k| !k.contains(&d.kind)) {
            continue;
        }
        let chosen = p
            .grasp_types
            .iter()
            .find(|g| g.kind == d.kind.name())
            .and_then(|g| g.candidates.first())
            .map(|c| c.mv);
        let (svg, json) =
            diagram_documents(a, outline, d, nominal.as_ref().map(|n| &n[i]), chosen)?;
        let stem = format!("{}-{}", files.stem, d.kind.name());
        for (ext, text) in [("svg", svg), ("json", json)] {
            written.push(OutFile::derived(dir.join(format!("{stem}.{ext}")), text));
        }
    }
    let mut lines = crate::text::plan_lines(a, &p);
    let Some(setup) = &files.setup else {
        if let Some(path) = &files.json {
            written.push(OutFile::named(path, plan_document(a, &p)?));
        }
        return Ok(Planned {
            header: None,
            files: written,
            lines,
        });
    };
    // With a setup: the motions (crate::motions), added to the document, the lines and the
    // files.
    let ep = crate::motions::executable(a, setup)?;
    if let Some(path) = &files.json {
        written.push(OutFile::named(
            path,
            crate::motions::plan_document(a, &p, &ep, setup)?,
        ));
    }
    let (name, svg) = crate::motions::motion_svg(a, &ep, setup);
    written.push(OutFile::derived(
        dir.join(format!("{}-{name}.svg", files.stem)),
        svg,
    ));
    lines.extend(crate::motions::lines(a, &ep));
    Ok(Planned {
        header: None,
        files: written,
        lines,
    })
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
