//! The files `diagram` and `plan` write: each diagram's SVG and JSON, the plan's JSON, and the
//! query answer (schema `suregrasp/1`, documented in the README), all from one analysis.

use crate::text::svg_caption;
use anyhow::{Context, Result};
use serde::Serialize;
use suregrasp_core::analysis::Analysis;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{Diagram, Move};
use suregrasp_core::part::Part;
use suregrasp_core::plan::Plan;
use suregrasp_core::report::{self, DiagramReport, FeatureRef, QueryReport};
use suregrasp_core::uncertainty::Uncertainty;

/// A diagram's JSON document: the report, plus the untouchable edges it avoids and the
/// uncertainty it is guaranteed under when there are any.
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
    /// Where the COF may be, when it is a region.
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
}

/// The plan's JSON document, plus the uncertainty it was planned under when that is not exact.
#[derive(Serialize)]
struct PlanDoc {
    #[serde(flatten)]
    report: report::PlanReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    /// `plan --setup`: every candidate's motion (absent without a setup).
    #[serde(skip_serializing_if = "Option::is_none")]
    execution: Option<suregrasp_core::execution::report::ExecutionReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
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
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
}

/// The JSON form of untouchable edges (0-based).
pub(crate) fn avoided_refs(part: &Part, avoid: &[usize]) -> Vec<FeatureRef> {
    avoid
        .iter()
        .map(|&k| FeatureRef::edge_of(part, k))
        .collect()
}

/// The uncertainty a document states: the spec's, when it is more than one coefficient.
pub(crate) fn stated(a: &Analysis) -> Option<Uncertainty> {
    a.uncertain().then_some(a.spec().uncertainty)
}

/// The COF region a document states, when there is one.
pub(crate) fn stated_cof(a: &Analysis) -> Option<CofRegion> {
    let c = &a.spec().cof;
    (!c.is_point()).then(|| c.clone())
}

/// The SVG and JSON documents of `diagram` of analysis `a`. Under uncertainty the SVG draws
/// the nominal diagram `nominal` faintly beneath, and `chosen` (a move) with the rectangle of
/// the given uncertainty. `outline` is the user's outline before the hull (drawn with the
/// hull dashed over its notches), when there is one.
pub(crate) fn diagram_documents(
    a: &Analysis,
    outline: Option<&[[f64; 2]]>,
    diagram: &Diagram,
    nominal: Option<&Diagram>,
    chosen: Option<Move>,
) -> Result<(String, String)> {
    let part = a.part();
    let u = &a.spec().uncertainty;
    let options = suregrasp_render::DrawOptions {
        avoid: a.avoided(),
        input_outline: outline,
        cof_region: Some(&a.spec().cof),
    };
    let svg = match nominal.filter(|_| a.uncertain()) {
        None => suregrasp_render::diagram_svg_with(part, diagram, options),
        Some(n) => suregrasp_render::guaranteed_svg_with(
            part,
            n,
            diagram,
            chosen.map(|m| ([m.delta, m.phi], [u.delta, u.phi_total()])),
            &svg_caption(u, &a.spec().cof),
            options,
        ),
    };
    let doc = DiagramDoc {
        report: DiagramReport::new(part, diagram),
        avoided_edges: &avoided_refs(part, a.avoided()),
        uncertainty: stated(a),
        cof_region: stated_cof(a),
    };
    let mut json = to_json(part, &doc).context("cannot serialize the diagram")?;
    json.push('\n');
    Ok((svg, json))
}

/// The plan's JSON document.
pub(crate) fn plan_document(a: &Analysis, p: &Plan) -> Result<String> {
    plan_document_with(a, p, None)
}

/// The plan's JSON document with the motions of `plan --setup`, when given.
pub(crate) fn plan_document_with(
    a: &Analysis,
    p: &Plan,
    execution: Option<suregrasp_core::execution::report::ExecutionReport>,
) -> Result<String> {
    let u = stated(a);
    let doc = PlanDoc {
        report: report::PlanReport::new(a.part(), p, u.as_ref()).with_symmetry(
            a.part(),
            &a.symmetry(),
            p,
        ),
        uncertainty: u,
        execution,
        cof_region: stated_cof(a),
    };
    let mut text = to_json(a.part(), &doc).context("cannot serialize the plan")?;
    text.push('\n');
    Ok(text)
}

/// A query answer as one line of JSON; `asked_phi` is phi as the user gave it (the answer
/// repeats the question; the reduction mod 360 is only for computing).
pub(crate) fn query_line(a: &Analysis, mut report: QueryReport, asked_phi: f64) -> Result<String> {
    report.phi = asked_phi;
    let doc = QueryDoc {
        report,
        avoided_edges: avoided_refs(a.part(), a.avoided()),
        uncertainty: stated(a),
        cof_region: stated_cof(a),
    };
    serde_json::to_string(&doc).context("cannot serialize the answer")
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
