//! `suregrasp._suregrasp`: the extension module under the `suregrasp` Python package
//! (`python/suregrasp/`). It holds the core's values (a part, an analysis, a diagram, a plan)
//! and hands Python the command line's JSON documents ([`documents`]) and SVG pictures; the
//! Python package turns them into typed objects. Every computation runs with the interpreter
//! released ([`inputs::detached`]), so threads over parts run in parallel; every bad input
//! raises `suregrasp.InputError(field, problem)` with the CLI's message ([`inputs`]), and a
//! panic becomes `suregrasp.InternalError` instead of crossing into Python.

use pyo3::prelude::*;
use std::sync::Arc;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::{Diagram, DiagramKind, Location, Move};
use suregrasp_core::motion::Motion;
use suregrasp_core::part::Part;
use suregrasp_core::plan::Plan;
use suregrasp_core::report::PartReport;
use suregrasp_core::uncertainty::Uncertainty;

mod documents;
mod inputs;
#[cfg(feature = "sim")]
mod sim;

use inputs::{check_angle, check_phi, detached, input_error, InternalError};

/// A JSON serialization failure (never expected: every value is plain data).
fn json_error(e: serde_json::Error) -> PyErr {
    InternalError::new_err(format!("cannot serialize: {e}"))
}

/// The diagram kind called `name`.
fn kind_named(name: &str) -> PyResult<DiagramKind> {
    DiagramKind::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = DiagramKind::ALL.iter().map(|k| k.name()).collect();
        input_error(
            "kind",
            format!(
                "unknown diagram kind {name:?}; the kinds are {}",
                names.join(", ")
            ),
        )
    })
}

/// The motion called `name`.
fn motion_named(name: &str) -> PyResult<Motion> {
    Motion::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Motion::ALL.iter().map(|m| m.name()).collect();
        input_error(
            "motion",
            format!(
                "unknown motion {name:?}; the motions are {}",
                names.join(", ")
            ),
        )
    })
}

/// Points from native-endian float64 bytes (a C-contiguous `(n, 2)` array).
fn points(bytes: &[u8]) -> PyResult<Vec<[f64; 2]>> {
    if bytes.len() % 16 != 0 {
        return Err(InternalError::new_err(
            "vertex buffer is not a whole number of float64 pairs",
        ));
    }
    Ok(bytes
        .chunks_exact(16)
        .map(|c| {
            let f = |b: &[u8]| f64::from_ne_bytes(b.try_into().expect("8 bytes"));
            [f(&c[..8]), f(&c[8..])]
        })
        .collect())
}

/// A part: the core's `Part` (at the lowest friction coefficient) and its friction interval.
#[pyclass(frozen, module = "suregrasp._suregrasp")]
struct NativePart {
    part: Arc<Part>,
    mu: [f64; 2],
    /// The vertices as given, before the hull: the SVGs draw this outline (notches included),
    /// as the CLI does.
    outline: Arc<Vec<[f64; 2]>>,
}

#[pymethods]
impl NativePart {
    /// Build a part; `vertices` are `(n, 2)` float64 bytes, `mu_max` is given for an
    /// interval. Returns the part and the warnings about its outline.
    #[staticmethod]
    #[pyo3(signature = (name, vertices, cof, mu, mu_max=None))]
    fn new(
        py: Python<'_>,
        name: &str,
        vertices: &[u8],
        cof: Option<[f64; 2]>,
        mu: f64,
        mu_max: Option<f64>,
    ) -> PyResult<(NativePart, Vec<String>)> {
        inputs::check_name(name)?;
        let mu = inputs::check_mu(mu, mu_max)?;
        let vertices = points(vertices)?;
        let name = name.to_string();
        let (part, warnings) = detached(py, || inputs::new_part(&name, &vertices, cof, mu[0]))??;
        Ok((
            NativePart {
                part: Arc::new(part),
                mu,
                outline: Arc::new(vertices),
            },
            warnings,
        ))
    }

    /// The part's JSON form (the `part` member of every document).
    fn report_json(&self) -> PyResult<String> {
        serde_json::to_string(&PartReport::new(&self.part)).map_err(json_error)
    }

    /// Number of vertices (and edges) after the hull.
    fn __len__(&self) -> usize {
        self.part.len()
    }

    /// The friction interval `(min, max)` (equal for one coefficient).
    #[getter]
    fn mu(&self) -> (f64, f64) {
        (self.mu[0], self.mu[1])
    }

    /// Analyse the part: `mu` the friction interval (`None`: the part's own), the +- bounds in
    /// degrees, untouchable edges 1-based (each already an integer >= 1), the COF region (a
    /// disk: `cof_radius` about `cof_center`, default the part's COF; a polygon:
    /// `cof_polygon`; none: the part's COF).
    #[pyo3(signature = (mu, phi, ori, delta, avoid_edges, cof_radius=None, cof_center=None, cof_polygon=None))]
    #[allow(clippy::too_many_arguments)]
    fn analyse(
        &self,
        py: Python<'_>,
        mu: Option<(f64, f64)>,
        phi: f64,
        ori: f64,
        delta: f64,
        avoid_edges: Vec<u64>,
        cof_radius: Option<f64>,
        cof_center: Option<[f64; 2]>,
        cof_polygon: Option<Vec<[f64; 2]>>,
    ) -> PyResult<NativeAnalysis> {
        inputs::check_bounds(phi, ori, delta)?;
        let [mu_min, mu_max] = match mu {
            Some((lo, hi)) => [lo, hi],
            None => self.mu,
        };
        let avoid = inputs::check_edges(&self.part, &avoid_edges)?;
        let cof = inputs::cof_region(&self.part, cof_radius, cof_center, cof_polygon)?;
        let spec = Spec {
            uncertainty: Uncertainty {
                mu_min,
                mu_max,
                phi,
                ori,
                delta,
            },
            avoid,
            cof,
        };
        let part = Arc::clone(&self.part);
        let analysis = detached(py, move || Analysis::new(&part, &spec))?
            // Every field was checked above; a refusal here would be a bug.
            .map_err(|e| InternalError::new_err(e.to_string()))?;
        Ok(NativeAnalysis {
            analysis: Arc::new(analysis),
            outline: Arc::clone(&self.outline),
        })
    }
}

/// Check a friction coefficient or interval (`Spec(mu=...)`); `max` for an interval.
#[pyfunction]
#[pyo3(signature = (mu, max=None))]
fn check_mu(mu: f64, max: Option<f64>) -> PyResult<(f64, f64)> {
    let [a, b] = inputs::check_mu(mu, max)?;
    Ok((a, b))
}

/// Check uncertainty bounds (`Spec(phi=..., ori=..., delta=...)`).
#[pyfunction]
fn check_bounds(phi: f64, ori: f64, delta: f64) -> PyResult<()> {
    inputs::check_bounds(phi, ori, delta)
}

/// Check a COF disk's radius (`Spec(cof=...)`).
#[pyfunction]
fn check_cof_radius(radius: f64) -> PyResult<()> {
    inputs::check_cof_radius(radius)
}

/// A part analysed under a spec.
#[pyclass(frozen, module = "suregrasp._suregrasp")]
struct NativeAnalysis {
    analysis: Arc<Analysis>,
    outline: Arc<Vec<[f64; 2]>>,
}

impl NativeAnalysis {
    fn wrap(&self, diagram: Diagram, chosen: Option<Move>) -> NativeDiagram {
        NativeDiagram {
            analysis: Arc::clone(&self.analysis),
            outline: Arc::clone(&self.outline),
            diagram: Arc::new(diagram),
            chosen,
        }
    }
}

#[pymethods]
impl NativeAnalysis {
    /// The diagram of `kind` guaranteed under the spec.
    fn diagram(&self, py: Python<'_>, kind: &str) -> PyResult<NativeDiagram> {
        let kind = kind_named(kind)?;
        let a = &self.analysis;
        let d = detached(py, || a.diagram(kind))?;
        Ok(self.wrap(d, None))
    }

    /// The plan.
    fn plan(&self, py: Python<'_>) -> PyResult<NativePlan> {
        let a = &self.analysis;
        let plan = detached(py, || a.plan())?;
        Ok(NativePlan {
            analysis: Arc::clone(&self.analysis),
            outline: Arc::clone(&self.outline),
            plan: Arc::new(plan),
        })
    }

    /// The CLI's query answer (JSON) for `motion` at `(phi, delta)`.
    fn query(&self, py: Python<'_>, motion: &str, phi: f64, delta: f64) -> PyResult<String> {
        let motion = motion_named(motion)?;
        let reduced = check_phi("phi", phi)?;
        let delta = check_angle("delta", delta)?;
        let a = &self.analysis;
        let report = detached(py, || {
            a.query(
                motion,
                Move {
                    delta,
                    phi: reduced,
                },
            )
        })?;
        documents::query_json(a, report, phi).map_err(json_error)
    }

    /// The part as analysed (at the lowest friction coefficient), JSON.
    fn part_json(&self) -> PyResult<String> {
        serde_json::to_string(&PartReport::new(self.analysis.part())).map_err(json_error)
    }

    /// `(mu_min, mu_max, phi, ori, delta)`.
    #[getter]
    fn uncertainty(&self) -> (f64, f64, f64, f64, f64) {
        let u = self.analysis.spec().uncertainty;
        (u.mu_min, u.mu_max, u.phi, u.ori, u.delta)
    }

    /// The untouchable edges, 1-based, ascending, without repeats.
    #[getter]
    fn avoided_edges(&self) -> Vec<usize> {
        self.analysis.avoided().iter().map(|k| k + 1).collect()
    }

    /// The COF region analysed for (the documents' `cof_region`), JSON; `None` for the
    /// part's own COF (or a disk of radius 0, which is that point).
    fn cof_region_json(&self) -> PyResult<Option<String>> {
        let c = &self.analysis.spec().cof;
        if c.is_point() {
            return Ok(None);
        }
        serde_json::to_string(c).map(Some).map_err(json_error)
    }

    /// `True` unless one friction coefficient and no bounds and the COF known.
    #[getter]
    fn uncertain(&self) -> bool {
        self.analysis.uncertain()
    }

    /// Rust's own time for `n` plans of this analysis, seconds (for the overhead benchmark).
    fn _time_plans(&self, py: Python<'_>, n: usize) -> PyResult<f64> {
        let a = &self.analysis;
        detached(py, || {
            let t = std::time::Instant::now();
            for _ in 0..n {
                std::hint::black_box(a.plan());
            }
            t.elapsed().as_secs_f64()
        })
    }
}

/// One diagram of an analysis (with the move a plan chose in it, if it came from a plan).
#[pyclass(frozen, module = "suregrasp._suregrasp")]
struct NativeDiagram {
    analysis: Arc<Analysis>,
    outline: Arc<Vec<[f64; 2]>>,
    diagram: Arc<Diagram>,
    chosen: Option<Move>,
}

#[pymethods]
impl NativeDiagram {
    /// The kind's name.
    #[getter]
    fn kind(&self) -> &'static str {
        self.diagram.kind.name()
    }

    /// The text of the CLI's diagram file.
    fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        let (a, d) = (&self.analysis, &self.diagram);
        detached(py, || documents::diagram_json(a, d))?.map_err(json_error)
    }

    /// The CLI's SVG picture (under uncertainty over the nominal diagram, with the plan's
    /// move when the diagram came from a plan).
    fn to_svg(&self, py: Python<'_>) -> PyResult<String> {
        let (a, d, chosen) = (&self.analysis, &self.diagram, self.chosen);
        let outline = &self.outline;
        detached(py, || {
            let nominal = a.uncertain().then(|| a.nominal().diagram(d.kind));
            documents::diagram_svg(a, outline, d, nominal.as_ref(), chosen)
        })
    }

    /// The index of the region strictly holding the move, if any.
    fn locate(&self, phi: f64, delta: f64) -> PyResult<Option<usize>> {
        let phi = check_phi("phi", phi)?;
        let delta = check_angle("delta", delta)?;
        Ok(match self.diagram.locate(delta, phi) {
            Location::Inside(i) => Some(i),
            Location::Boundary | Location::Outside => None,
        })
    }

    /// The max-norm margin of the move in its region, degrees (0 on a boundary or outside).
    fn margin(&self, phi: f64, delta: f64) -> PyResult<f64> {
        let phi = check_phi("phi", phi)?;
        let delta = check_angle("delta", delta)?;
        Ok(self.diagram.margin(delta, phi))
    }

    /// The CLI's query answer (JSON) for the diagram's motion at `(phi, delta)`.
    fn query(&self, phi: f64, delta: f64) -> PyResult<String> {
        let kind = self.diagram.kind;
        let Some(motion) = Motion::of_kind(kind) else {
            return Err(input_error(
                "kind",
                format!(
                    "the {} diagram answers for no motion of its own; query the squeeze-grasp, offset-grasp, offset-grasp-plane2, push-grasp or push-stability diagram",
                    kind.name()
                ),
            ));
        };
        let reduced = check_phi("phi", phi)?;
        let delta = check_angle("delta", delta)?;
        let a = &self.analysis;
        let mv = Move {
            delta,
            phi: reduced,
        };
        let mut report = suregrasp_core::report::query(a.part(), &self.diagram, motion, mv);
        // Why not, and the nearest guaranteed moves, as the CLI's answer has them.
        a.explain_into(&mut report, motion, mv);
        documents::query_json(a, report, phi).map_err(json_error)
    }

    /// The plan's chosen move in this diagram, `(phi, delta)`, if it came from a plan.
    #[getter]
    fn chosen(&self) -> Option<(f64, f64)> {
        self.chosen.map(|m| (m.phi, m.delta))
    }
}

/// A plan of an analysis.
#[pyclass(frozen, module = "suregrasp._suregrasp")]
struct NativePlan {
    analysis: Arc<Analysis>,
    outline: Arc<Vec<[f64; 2]>>,
    plan: Arc<Plan>,
}

#[pymethods]
impl NativePlan {
    /// The text of the CLI's `plan --json` file.
    fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        let (a, p) = (&self.analysis, &self.plan);
        detached(py, || documents::plan_json(a, p))?.map_err(json_error)
    }

    /// Every diagram of the plan, each with its grasp type's best move (as `plan` draws them).
    fn diagrams(&self) -> Vec<NativeDiagram> {
        let p = &self.plan;
        p.diagrams
            .iter()
            .map(|d| {
                let chosen = p
                    .grasp_types
                    .iter()
                    .find(|g| g.kind == d.kind.name())
                    .and_then(|g| g.candidates.first())
                    .map(|c| c.mv);
                NativeDiagram {
                    analysis: Arc::clone(&self.analysis),
                    outline: Arc::clone(&self.outline),
                    diagram: Arc::new(d.clone()),
                    chosen,
                }
            })
            .collect()
    }
}

/// Whether the physics simulation was built in.
const HAS_SIM: bool = cfg!(feature = "sim");

#[pymodule]
fn _suregrasp(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativePart>()?;
    m.add_class::<NativeAnalysis>()?;
    m.add_class::<NativeDiagram>()?;
    m.add_class::<NativePlan>()?;
    m.add_function(wrap_pyfunction!(check_mu, m)?)?;
    m.add_function(wrap_pyfunction!(check_bounds, m)?)?;
    m.add_function(wrap_pyfunction!(check_cof_radius, m)?)?;
    m.add("HAS_SIM", HAS_SIM)?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    m.add("KINDS", DiagramKind::ALL.map(|k| k.name()).to_vec())?;
    m.add("MOTIONS", Motion::ALL.map(|k| k.name()).to_vec())?;
    #[cfg(feature = "sim")]
    sim::register(m)?;
    Ok(())
}
