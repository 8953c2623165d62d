//! Checking what Python passes in, with the command line's messages: every error is an
//! `InputError(field, problem)` whose problem is the text the CLI prints after `field "...":`
//! for the same value in a part file (or after the flag, for a query's `phi` and `delta`).
//! The values are checked by the core (`Part::new`, `Uncertainty::validate`) as the CLI checks
//! them; only the part-name rule and the `phi` limit are copies of the CLI's
//! (`partfile::name_problem`, `request::check_phi`), kept in step by the Python tests, which
//! compare every message with the CLI's.

use pyo3::prelude::*;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::{Part, PartError};
use suregrasp_core::uncertainty::Uncertainty;

pyo3::import_exception!(suregrasp._errors, InputError);
pyo3::import_exception!(suregrasp._errors, InternalError);

/// An `InputError` naming `field`.
pub fn input_error(field: impl Into<String>, problem: impl Into<String>) -> PyErr {
    InputError::new_err((field.into(), problem.into()))
}

/// Run `f` with the interpreter released (other Python threads run meanwhile), turning a
/// panic into `InternalError` instead of letting it cross into Python.
pub fn detached<T: Send>(py: Python<'_>, f: impl FnOnce() -> T + Send) -> PyResult<T> {
    py.detach(|| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".into());
            InternalError::new_err(format!(
                "internal error (a bug in suregrasp, please report it): {what}"
            ))
        })
}

/// The longest part name (the CLI's `partfile::NAME_MAX`).
const NAME_MAX: usize = 100;

/// The rule for part names, as the CLI's messages say it.
const NAME_RULE: &str = "a part name is used in output file names, so it may contain only the letters A-Z and a-z, the digits 0-9, '.', '_' and '-', must start with a letter, a digit or '_', and may have at most 100 characters";

/// Why `name` cannot be a part name (the CLI's rule: names become output file names).
fn name_problem(name: &str) -> Option<String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-');
    let first_ok = |c: char| c.is_ascii_alphanumeric() || c == '_';
    if name.trim().is_empty() {
        return Some("the name is empty".into());
    }
    let count = name.chars().count();
    if count > NAME_MAX {
        return Some(format!("the name has {count} characters"));
    }
    if let Some(c) = name.chars().find(|&c| !allowed(c)) {
        let what = match c {
            '/' | '\\' => format!("a path separator {c:?}"),
            '\0' => "a NUL character".to_string(),
            c if c.is_control() => format!("the control character {:?}", c),
            ' ' => "a space".to_string(),
            c => format!("the character {c:?}"),
        };
        return Some(format!("the name {name:?} contains {what}"));
    }
    if !name.starts_with(first_ok) {
        return Some(format!("the name {name:?} starts with {:?}", &name[..1]));
    }
    None
}

/// Check a part name.
pub fn check_name(name: &str) -> PyResult<()> {
    match name_problem(name) {
        None => Ok(()),
        Some(problem) => Err(input_error("name", format!("{problem}; {NAME_RULE}"))),
    }
}

/// A friction coefficient or interval, checked as a part file's `mu`: `[mu, mu]` for one
/// value, `[min, max]` for an interval (`max` given).
pub fn check_mu(mu: f64, max: Option<f64>) -> PyResult<[f64; 2]> {
    let alone = |field: &str, v: f64| {
        Uncertainty::exact(v)
            .validate()
            .map_err(|e| input_error(field, e.message))
    };
    let Some(max) = max else {
        alone("mu", mu)?;
        return Ok([mu, mu]);
    };
    alone("mu.min", mu)?;
    alone("mu.max", max)?;
    Uncertainty {
        mu_min: mu,
        mu_max: max,
        ..Uncertainty::exact(0.0)
    }
    .validate()
    .map_err(|e| input_error(e.field, e.message))?;
    Ok([mu, max])
}

/// The uncertainty bounds, each on its own first (so the message names the field at fault),
/// then together (`phi + ori`), as a part file's `uncertainty`.
pub fn check_bounds(phi: f64, ori: f64, delta: f64) -> PyResult<()> {
    let mut u = Uncertainty::exact(0.0);
    for (key, v) in [("phi", phi), ("ori", ori), ("delta", delta)] {
        let mut alone = Uncertainty::exact(0.0);
        *angle_mut(&mut alone, key) = v;
        alone
            .validate()
            .map_err(|e| input_error(format!("uncertainty.{key}"), e.message))?;
        *angle_mut(&mut u, key) = v;
    }
    u.validate().map_err(|e| input_error(e.field, e.message))
}

fn angle_mut<'a>(u: &'a mut Uncertainty, key: &str) -> &'a mut f64 {
    match key {
        "phi" => &mut u.phi,
        "ori" => &mut u.ori,
        _ => &mut u.delta,
    }
}

/// The part, or the error `Part::new` gives with the field the CLI names.
pub fn new_part(
    name: &str,
    vertices: &[[f64; 2]],
    cof: Option<[f64; 2]>,
    mu: f64,
) -> PyResult<(Part, Vec<String>)> {
    match Part::new(name, vertices, cof, mu) {
        Ok((part, warnings)) => Ok((part, warnings.iter().map(|w| w.to_string()).collect())),
        Err(e) => {
            let field = match &e {
                PartError::NonFiniteVertex { index, .. }
                | PartError::CoordinateTooLarge { index, .. } => format!("vertices[{index}]"),
                other => other.field().to_string(),
            };
            Err(input_error(field, e.to_string()))
        }
    }
}

/// Untouchable edges, 1-based as given (`avoid_edges[i]`, each already an integer >= 1),
/// checked against the part's edges: 0-based.
pub fn check_edges(part: &Part, edges: &[u64]) -> PyResult<Vec<usize>> {
    edges
        .iter()
        .enumerate()
        .map(|(i, &k)| match usize::try_from(k) {
            Ok(k) if k >= 1 && k <= part.len() => Ok(k - 1),
            _ => Err(input_error(
                format!("avoid_edges[{i}]"),
                format!(
                    "the part has no edge e{k}: its edges are e1 to e{} (numbered as in the outputs: e1 the longest, counter-clockwise)",
                    part.len()
                ),
            )),
        })
        .collect()
}

/// A COF disk's radius, checked as a part file's `cof.radius` (before any part is known).
pub fn check_cof_radius(radius: f64) -> PyResult<()> {
    if radius.is_finite() && radius >= 0.0 {
        Ok(())
    } else {
        Err(input_error(
            "cof.radius",
            format!("the radius must be a finite number >= 0, not {radius}"),
        ))
    }
}

/// Where the COF may be, from a spec's `cof` (a disk: `radius` and its `center`, default the
/// part's COF as in a part file; a polygon: `polygon`; neither: the part's point), checked
/// against `part` with the part file's fields and messages ([`CofRegion::validate`]).
pub fn cof_region(
    part: &Part,
    radius: Option<f64>,
    center: Option<[f64; 2]>,
    polygon: Option<Vec<[f64; 2]>>,
) -> PyResult<CofRegion> {
    let region = match (polygon, radius) {
        (Some(vertices), _) => CofRegion::Polygon { vertices },
        (None, Some(radius)) => CofRegion::Disk {
            center: center.unwrap_or(part.cof()),
            radius,
        },
        (None, None) => CofRegion::Point,
    };
    region
        .validate(part)
        .map_err(|e| input_error(e.field, e.message))?;
    Ok(region)
}

/// An angle (degrees), finite (the CLI's `check_angle`).
pub fn check_angle(field: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(input_error(
            field,
            format!("expected a finite number of degrees, got {v}"),
        ))
    }
}

/// The largest `|phi|` accepted (the CLI's `request::MAX_PHI`).
const MAX_PHI: f64 = 1e6;

/// A plane orientation, finite and at most [`MAX_PHI`], reduced modulo 360 exactly (the
/// CLI's `check_phi`).
pub fn check_phi(field: &str, v: f64) -> PyResult<f64> {
    let v = check_angle(field, v)?;
    if v.abs() > MAX_PHI {
        let spacing = 2f64.powi(v.abs().log2().floor() as i32 - 52);
        return Err(input_error(
            field,
            format!(
                "{v:e} degrees is too large to be an exact orientation (64-bit floats near it are {spacing} degrees apart); give phi modulo 360 (|phi| at most {MAX_PHI:e})"
            ),
        ));
    }
    let r = v.rem_euclid(360.0);
    Ok(if r >= 360.0 { 0.0 } else { r })
}

/// A friction coefficient given to a simulation (`mu`, `table_mu`).
#[cfg(feature = "sim")]
pub fn check_coefficient(field: &str, v: Option<f64>) -> PyResult<Option<f64>> {
    match v {
        Some(m) if !(m.is_finite() && m >= 0.0) => Err(input_error(
            field,
            format!("the friction coefficient must be a finite number >= 0, got {m}"),
        )),
        other => Ok(other),
    }
}
