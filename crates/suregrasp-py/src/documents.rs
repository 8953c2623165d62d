//! The JSON documents, exactly as the command line writes them (schema `suregrasp/1`): a
//! diagram file, the plan file (`plan --json`) and a query answer. The shapes are the core's
//! [`suregrasp_core::report`] types; the thin wrappers below add what the CLI's
//! `documents.rs` adds (the untouchable edges, the uncertainty, the COF region) in the same order with the
//! same rules, and the Python tests compare every document with the CLI's output byte for
//! byte.

use serde::Serialize;
use suregrasp_core::analysis::Analysis;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::Diagram;
use suregrasp_core::part::Part;
use suregrasp_core::plan::Plan;
use suregrasp_core::report::{DiagramReport, FeatureRef, PlanReport, QueryReport};
use suregrasp_core::uncertainty::Uncertainty;

/// A diagram file: the report, plus the untouchable edges and the uncertainty when there are.
#[derive(Serialize)]
struct DiagramDoc<'a> {
    #[serde(flatten)]
    report: DiagramReport,
    #[serde(skip_serializing_if = "<[FeatureRef]>::is_empty")]
    avoided_edges: &'a [FeatureRef],
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    /// Where the COF may be, when it is a region.
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
}

/// The plan file, plus the uncertainty when it is not exact.
#[derive(Serialize)]
struct PlanDoc {
    #[serde(flatten)]
    report: PlanReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    /// Where the COF may be, when it is a region.
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
}

/// A query answer, plus the untouchable edges and the uncertainty when there are.
#[derive(Serialize)]
struct QueryDoc {
    #[serde(flatten)]
    report: QueryReport,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    avoided_edges: Vec<FeatureRef>,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    /// Where the COF may be, when it is a region.
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
}

/// The JSON form of untouchable edges (0-based).
pub fn avoided_refs(part: &Part, avoid: &[usize]) -> Vec<FeatureRef> {
    avoid
        .iter()
        .map(|&k| FeatureRef::edge_of(part, k))
        .collect()
}

/// The uncertainty a document states: the spec's, when it is more than one coefficient.
fn stated(a: &Analysis) -> Option<Uncertainty> {
    a.uncertain().then_some(a.spec().uncertainty)
}

/// The COF region a document states, when there is one.
fn stated_cof(a: &Analysis) -> Option<CofRegion> {
    let c = &a.spec().cof;
    (!c.is_point()).then(|| c.clone())
}

/// Pretty JSON and a final newline; compact for parts drawn simplified (as the CLI).
fn file_text<T: Serialize>(part: &Part, doc: &T) -> serde_json::Result<String> {
    let mut text = if part.len() > suregrasp_render::SIMPLIFY_ABOVE {
        serde_json::to_string(doc)?
    } else {
        serde_json::to_string_pretty(doc)?
    };
    text.push('\n');
    Ok(text)
}

/// The text of the diagram file the CLI writes for `diagram` of `a`.
pub fn diagram_json(a: &Analysis, diagram: &Diagram) -> serde_json::Result<String> {
    let part = a.part();
    let doc = DiagramDoc {
        report: DiagramReport::new(part, diagram),
        avoided_edges: &avoided_refs(part, a.avoided()),
        uncertainty: stated(a),
        cof_region: stated_cof(a),
    };
    file_text(part, &doc)
}

/// The text of the CLI's `plan --json` file.
pub fn plan_json(a: &Analysis, p: &Plan) -> serde_json::Result<String> {
    let u = stated(a);
    let doc = PlanDoc {
        report: PlanReport::new(a.part(), p, u.as_ref()).with_symmetry(a.part(), &a.symmetry(), p),
        uncertainty: u,
        cof_region: stated_cof(a),
    };
    file_text(a.part(), &doc)
}

/// The CLI's query answer line (without the newline); `asked_phi` is phi as given.
pub fn query_json(
    a: &Analysis,
    mut report: QueryReport,
    asked_phi: f64,
) -> serde_json::Result<String> {
    report.phi = asked_phi;
    let doc = QueryDoc {
        report,
        avoided_edges: avoided_refs(a.part(), a.avoided()),
        uncertainty: stated(a),
        cof_region: stated_cof(a),
    };
    serde_json::to_string(&doc)
}

/// The SVG the CLI draws for `diagram` of `a`: under uncertainty over the nominal diagram
/// `nominal`, with the chosen move `chosen` and the rectangle of the given uncertainty;
/// `outline` is the part's vertices as given (drawn with its notches, the COF region too, as
/// the CLI's `documents::diagram_documents` draws them).
pub fn diagram_svg(
    a: &Analysis,
    outline: &[[f64; 2]],
    diagram: &Diagram,
    nominal: Option<&Diagram>,
    chosen: Option<suregrasp_core::diagram::Move>,
) -> String {
    let part = a.part();
    let u = &a.spec().uncertainty;
    let options = suregrasp_render::DrawOptions {
        avoid: a.avoided(),
        input_outline: Some(outline),
        cof_region: Some(&a.spec().cof),
    };
    match nominal.filter(|_| a.uncertain()) {
        None => suregrasp_render::diagram_svg_with(part, diagram, options),
        Some(n) => suregrasp_render::guaranteed_svg_with(
            part,
            n,
            diagram,
            chosen.map(|m| ([m.delta, m.phi], [u.delta, u.phi_total()])),
            &svg_caption(u, &a.spec().cof),
            options,
        ),
    }
}

/// The caption of a guaranteed diagram, as the CLI writes it (a copy of its
/// `text::svg_caption`; the tests compare the SVGs with the CLI's).
fn svg_caption(u: &Uncertainty, cof: &CofRegion) -> String {
    let mu = if u.mu_min == u.mu_max {
        format!("μ = {}", u.mu_min)
    } else {
        format!("μ anywhere in [{}, {}]", u.mu_min, u.mu_max)
    };
    format!(
        "Assumed: {mu}; ±{}° in δ; ±{}° gripper and ±{}° part orientation, so ±{}° in φ{}. Faint: without uncertainty, at μ = {}.",
        u.delta,
        u.phi,
        u.ori,
        u.phi_total(),
        if cof.is_point() {
            String::new()
        } else {
            format!("; {cof}")
        },
        0.5 * (u.mu_min + u.mu_max)
    )
}
