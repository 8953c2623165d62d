//! From the command line to one analysis request: the part file and the flags read, checked
//! and merged once into the core's `Analysis` (a part and a `Spec`); no command looks at a
//! flag after this.
//!
//! Order of checks (so a typo is reported before a file is read): the flags' values alone,
//! then the part file, then the flags against the part (edge numbers in range, `phi + ori`
//! below 180).

use crate::{examples, partfile, BadInput, SpecArgs, UncertaintyArgs};
use anyhow::Result;
use std::path::Path;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::{Part, PartError};
use suregrasp_core::uncertainty::Uncertainty;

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

/// Validate a `--cof-radius` value (before any file is read).
pub(crate) fn check_cof_radius(r: Option<f64>) -> Result<Option<f64>> {
    match r {
        Some(r) if !(r.is_finite() && r >= 0.0) => Err(bad(format!(
            "--cof-radius: expected a finite distance >= 0 in the part's units, got {r}"
        ))),
        other => Ok(other),
    }
}

/// The flags of a run, checked on their own once (before any part file is read); `batch`
/// applies them to every part.
pub(crate) struct CheckedFlags<'a> {
    flags: &'a SpecArgs,
    /// The friction interval the flags give, if any.
    mu: Option<[f64; 2]>,
    /// The `--avoid-edge` values, 1-based.
    asked: Vec<usize>,
}

/// Check the flags' values alone (the first step of every request).
pub(crate) fn check_flags(flags: &SpecArgs) -> Result<CheckedFlags<'_>> {
    let mu = check_uncertainty_flags(&flags.u)?;
    check_cof_radius(flags.cof_radius)?;
    let asked = parse_edges(&flags.avoid_edge)?;
    Ok(CheckedFlags { flags, mu, asked })
}

/// An analysed request and what only its pictures need from the part file.
pub(crate) struct Request {
    pub analysis: Analysis,
    /// The file's outline as given, before the convex hull (the part keeps only the hull): the
    /// pictures draw it so a notch stays visible.
    pub outline: Vec<[f64; 2]>,
}

/// The validated request of `diagram`, `query` and `plan`: the part file at `path` with the
/// flags `flags` (warnings to stderr), analysed.
pub(crate) fn analysis(path: &Path, flags: &SpecArgs) -> Result<Request> {
    let checked = check_flags(flags)?;
    let label = path.display().to_string();
    let text = read_text(path)?;
    let (request, warnings) = analysis_of_text(&label, &stem_of(path), &text, &checked)?;
    for w in &warnings {
        eprintln!("warning: {label}: {w}");
    }
    Ok(request)
}

/// The request of one part file's text `text` (named `label` in messages, `stem` its default
/// name) under checked flags, and the warnings about its outline (not printed: `batch` puts
/// them in its result line).
pub(crate) fn analysis_of_text(
    label: &str,
    stem: &str,
    text: &str,
    checked: &CheckedFlags<'_>,
) -> Result<(Request, Vec<String>)> {
    let flags = checked.flags;
    let file = partfile::parse(label, stem, text, checked.mu).map_err(anyhow::Error::new)?;
    let u = merged_uncertainty(label, &file.u, &flags.u)?;
    let avoid = avoid_edges(
        label,
        &file.part,
        file.avoid_edges,
        &checked.asked,
        &flags.avoid_edge,
    )?;
    let cof = match flags.cof_radius {
        None => file.cof_region,
        Some(radius) => {
            let disk = CofRegion::Disk {
                center: file.part.cof(),
                radius,
            };
            disk.validate(&file.part)
                .map_err(|e| bad(format!("--cof-radius {radius}: {label}: {}", e.message)))?;
            disk
        }
    };
    let analysis = new_analysis(
        &file.part,
        Spec {
            uncertainty: u,
            avoid,
            cof,
        },
    )?;
    Ok((
        Request {
            analysis,
            outline: file.outline,
        },
        file.warnings.iter().map(|w| w.to_string()).collect(),
    ))
}

/// The request of a built-in example part (`demo`): its file's spec, with `mu` replacing its
/// friction when given.
pub(crate) fn example_analysis(e: &examples::Example, mu: Option<[f64; 2]>) -> Result<Request> {
    // No warnings: a built-in part's are known and said in its description (the L bracket is
    // analysed as its hull), and `demo` would repeat them on every run.
    let p = partfile::parse(&examples::label(e), e.name, e.text, mu).map_err(anyhow::Error::new)?;
    let analysis = new_analysis(
        &p.part,
        Spec {
            uncertainty: p.u,
            avoid: p.avoid_edges,
            cof: p.cof_region,
        },
    )?;
    Ok(Request {
        analysis,
        outline: p.outline,
    })
}

fn new_analysis(part: &Part, spec: Spec) -> Result<Analysis> {
    // Every field was checked above; a refusal here is a bug, not bad input.
    Analysis::new(part, &spec).map_err(|e| anyhow::anyhow!("{e}"))
}

/// The file's uncertainty with the flags' bounds replacing its own.
fn merged_uncertainty(
    label: &str,
    file_u: &Uncertainty,
    flags: &UncertaintyArgs,
) -> Result<Uncertainty> {
    let mut u = *file_u;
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
    Ok(u)
}

/// The `--avoid-edge` values, syntax only (before the part file is read): 1-based.
fn parse_edges(flags: &[String]) -> Result<Vec<usize>> {
    flags.iter().map(|k| parse_edge(k)).collect()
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

/// The untouchable edges of a run, 0-based: the part file's `avoid_edges` and then the
/// `--avoid-edge` flags (`asked`, parsed from `texts`), each flag checked against the part's
/// edges. (The analysis sorts them and drops repeats.)
fn avoid_edges(
    label: &str,
    part: &Part,
    mut avoid: Vec<usize>,
    asked: &[usize],
    texts: &[String],
) -> Result<Vec<usize>> {
    for (k, text) in asked.iter().zip(texts) {
        if *k > part.len() {
            return Err(bad(format!(
                "--avoid-edge {text}: {label} has no edge e{k}: its edges are e1 to e{} (numbered as in the outputs: e1 the longest, counter-clockwise)",
                part.len()
            )));
        }
        avoid.push(k - 1);
    }
    avoid.sort_unstable();
    avoid.dedup();
    Ok(avoid)
}

/// Read a part file's text (a UTF-8 byte-order mark is kept: partfile skips it).
pub(crate) fn read_text(path: &Path) -> Result<String> {
    let label = path.display().to_string();
    let bytes =
        std::fs::read(path).map_err(|e| bad(format!("{label}: cannot read the part file: {e}")))?;
    text_of_bytes(&label, bytes)
}

/// A part file's contents as text (read from disk, or dropped on the viewer's page), named
/// `label` in messages.
pub(crate) fn text_of_bytes(label: &str, bytes: Vec<u8>) -> Result<String> {
    String::from_utf8(bytes).map_err(|e| {
        let what = match e.as_bytes() {
            [0xff, 0xfe, ..] | [0xfe, 0xff, ..] => {
                "the file is UTF-16 (it starts with a UTF-16 byte-order mark); save it as UTF-8"
                    .to_string()
            }
            _ => format!("the file is not UTF-8 text ({})", e.utf8_error()),
        };
        bad(format!("{label}: cannot read the part file: {what}"))
    })
}

/// Parse and validate a part file's text without any flag and without printing its warnings
/// (the viewer shows them on the page).
pub(crate) fn parse_text(label: &str, stem: &str, text: &str) -> Result<partfile::Parsed> {
    partfile::parse(label, stem, text, None).map_err(anyhow::Error::new)
}

/// The default part name of a file: its name without the extension.
pub(crate) fn stem_of(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "part".into())
}

/// Read a part file; `mu` replaces the file's friction.
fn read(path: &Path, mu: Option<[f64; 2]>) -> Result<partfile::Parsed> {
    let label = path.display().to_string();
    let text = read_text(path)?;
    build(&label, &stem_of(path), &text, mu)
}

/// Read, validate and build the part in `path` for a command that uses one friction
/// coefficient and no uncertainty (`simulate`, `validate`): a friction interval or an
/// uncertainty in the file is reported as not used, and the part carries the interval's lowest
/// coefficient. Also returns where the file says the COF may be (its region, if any).
pub(crate) fn load_part_and_cof(path: &Path, mu: Option<f64>) -> Result<(Part, CofRegion)> {
    let p = read(path, mu.map(|m| [m, m]))?;
    if !p.avoid_edges.is_empty() {
        eprintln!(
            "warning: {}: this command has no untouchable edges; ignoring the file's avoid_edges",
            path.display()
        );
    }
    if p.u != Uncertainty::exact(p.part.mu()) {
        eprintln!(
            "warning: {}: this command uses one friction coefficient and no uncertainty; ignoring the file's {}, using mu {}",
            path.display(),
            p.u,
            p.part.mu()
        );
    }
    Ok((p.part, p.cof_region))
}

fn build(label: &str, stem: &str, text: &str, mu: Option<[f64; 2]>) -> Result<partfile::Parsed> {
    let p = partfile::parse(label, stem, text, mu).map_err(anyhow::Error::new)?;
    for w in &p.warnings {
        eprintln!("warning: {label}: {w}");
    }
    Ok(p)
}
