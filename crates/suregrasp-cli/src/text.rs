//! The human text of `diagram` and `plan`: summaries, the candidates, the ranking table. Names
//! come from the core (labels in the paper's names with input indices:
//! `report::describe_label`; uncertainties: `Uncertainty`'s `Display` and word methods).

use suregrasp_core::analysis::Analysis;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::decision::MARGIN_STEP_DEG;
use suregrasp_core::diagram::{Diagram, DiagramKind, Label};
use suregrasp_core::numeric::{printed_angle, ANGLE_TOL_DEG};
use suregrasp_core::part::Part;
use suregrasp_core::plan::{Candidate, Plan};
use suregrasp_core::region::Region;
use suregrasp_core::report::{describe_edges, describe_label};
use suregrasp_core::uncertainty::Uncertainty;

/// The assumed uncertainty, as the header lines print it.
fn assumed(u: &Uncertainty, cof: &CofRegion) -> String {
    let mu = if u.mu_min == u.mu_max {
        format!("mu {}", u.mu_min)
    } else {
        format!("mu anywhere in [{}, {}]", u.mu_min, u.mu_max)
    };
    let cof = if cof.is_point() {
        String::new()
    } else {
        format!(", {cof}")
    };
    format!("assumed uncertainty: {mu}, {}{cof}", u.bounds_words())
}

/// The caption of a guaranteed diagram's drawing.
pub(crate) fn svg_caption(u: &Uncertainty, cof: &CofRegion) -> String {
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

fn it_them(n: usize) -> &'static str {
    if n == 1 {
        "it"
    } else {
        "them"
    }
}

/// The human summary of a diagram of `a`, one string per line.
pub(crate) fn summary(a: &Analysis, diagram: &Diagram) -> Vec<String> {
    let (part, u, avoid) = (a.part(), &a.spec().uncertainty, a.avoided());
    let mut lines = if a.uncertain() {
        vec![
            format!(
                "{}: {} diagram guaranteed under uncertainty, {} edges, {}, {} regions",
                part.name(),
                diagram.kind.name(),
                part.len(),
                u.friction_with_angles(),
                diagram.regions.len()
            ),
            format!("  {}", assumed(u, &a.spec().cof)),
        ]
    } else {
        vec![format!(
            "{}: {} diagram, {} edges, {}, {} regions",
            part.name(),
            diagram.kind.name(),
            part.len(),
            u.friction_with_angles(),
            diagram.regions.len()
        )]
    };
    if !avoid.is_empty() {
        let it = it_them(avoid.len());
        lines.push(if diagram.kind == DiagramKind::PushStability {
            // The push phase of the grasp diagrams: the second jaw may close at any moment.
            format!(
                "  untouchable: {}; no push below turns the part through an orientation where either jaw lies flat on {it}",
                describe_edges(part, avoid)
            )
        } else {
            format!(
                "  untouchable: {}; no move below lies a finger flat on {it} while pushing, squeezing or in the final grasp",
                describe_edges(part, avoid)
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
        let name = describe_label(part, r.label);
        let final_phi = r.final_phi.map_or(f64::NAN, |f| printed_angle(f, 3));
        lines.push(match r.label {
            Label::Edge { .. } | Label::Grasp { .. } => {
                format!("  {name}: final phi {final_phi:.3}, area {area:.3} deg^2, delta {ranges}")
            }
            Label::Rolls => format!("  rolls: area {area:.3} deg^2, delta {ranges}"),
            Label::Wedged { .. } => format!("  {name} (V-V wedge, avoid): area {area:.3} deg^2"),
        });
    }
    lines
}

/// The plan's lines: the header, each grasp type's candidates, the ranking and the
/// recommendation.
pub(crate) fn plan_lines(a: &Analysis, p: &Plan) -> Vec<String> {
    let (part, u) = (a.part(), &a.spec().uncertainty);
    let uncertain = a.uncertain();
    let mut lines = Vec::new();
    lines.push(format!(
        "{}: {} edges, {}",
        part.name(),
        part.len(),
        u.friction_with_angles()
    ));
    if uncertain {
        lines.push(format!(
            "  {}; every move below is guaranteed for all of it",
            assumed(u, &a.spec().cof)
        ));
    }
    if !p.avoided.is_empty() {
        lines.push(format!(
            "  untouchable: {}; no move below lies a finger flat on {} while pushing, squeezing or in the final grasp",
            describe_edges(part, &p.avoided),
            it_them(p.avoided.len())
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
    lines.extend(ranking_lines(part, p, uncertain, &a.symmetry()));
    lines
}

/// The ranking table across grasp types and the recommendation, with the rule in words.
fn ranking_lines(
    part: &Part,
    p: &Plan,
    uncertain: bool,
    sym: &suregrasp_core::symmetry::Symmetry,
) -> Vec<String> {
    let all = p.ranked();
    // One row per group of grasps that are the same up to the part's symmetry.
    let groups = sym.groups(p);
    let ranked: Vec<(&'static str, &Candidate, usize)> = groups
        .iter()
        .map(|g| {
            let (k, c) = all[g.members[0] - 1];
            (k, c, g.members.len())
        })
        .collect();
    let Some(best) = &p.recommended else {
        return vec![if p.avoided.is_empty() {
            "  recommended: none (no grasp type has a guaranteed move)".to_string()
        } else {
            format!(
                "  recommended: none (no grasp type has a guaranteed move avoiding {})",
                describe_edges(part, &p.avoided)
            )
        }];
    };
    let margin = if uncertain {
        "margin beyond the given uncertainty"
    } else {
        "margin"
    };
    let mut lines = vec![format!(
        "  ranking, every grasp type: by {margin} (equal within one {MARGIN_STEP_DEG} deg step), then firmness (wedging slack, 90 + alpha - max(lambda, rho), deg), then balance (COF over the grasped edge: 1 centred, 0 over an end)"
    )];
    let labels: Vec<String> = ranked
        .iter()
        .map(|(_, c, _)| describe_label(part, c.label))
        .collect();
    let lw = labels.iter().map(String::len).max().unwrap_or(0).max(11);
    let kw = ranked
        .iter()
        .map(|(k, _, _)| k.len())
        .max()
        .unwrap_or(0)
        .max(10);
    lines.push(format!(
        "    {:>4}  {:kw$}  {:lw$}  {:>7}  {:>7}  {:>7}  {:>8}  {:>7}",
        "rank", "grasp type", "final grasp", "phi", "delta", "margin", "firmness", "balance"
    ));
    if sym.order() > 1 {
        lines.push(format!(
            "    (the part turns onto itself {} ways: grasps the same up to that share one row)",
            sym.order()
        ));
    }
    for ((kind, c, count), label) in ranked.iter().zip(&labels) {
        let by = if *count > 1 {
            format!("  x{count} by symmetry")
        } else {
            String::new()
        };
        lines.push(format!(
            "    {:>4}  {kind:kw$}  {label:lw$}  {:>7.2}  {:>7.2}  {:>7.2}  {:>8.2}  {:>7.3}{by}",
            c.overall_rank,
            printed_angle(c.mv.phi, 2),
            c.mv.delta,
            c.margin_deg,
            c.quality.firmness_deg,
            c.quality.balance
        ));
    }
    lines.push(format!(
        "  recommended: {} {}: move phi {:.2} delta {:.2}",
        best.kind,
        describe_label(part, best.candidate.label),
        printed_angle(best.candidate.mv.phi, 2),
        best.candidate.mv.delta
    ));
    lines.push(format!("    why: {}", best.why));
    lines
}

/// One candidate of the plan; under uncertainty with what the move tolerates.
fn candidate_line(part: &Part, c: &Candidate, u: Option<&Uncertainty>) -> String {
    let head = format!(
        "    {}: final phi {:.3}, area {:.1} deg^2; best move delta {:.2} phi {:.2}",
        describe_label(part, c.label),
        printed_angle(c.final_phi, 3),
        c.area_deg2,
        c.mv.delta,
        printed_angle(c.mv.phi, 2),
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

/// A query answer in words: the outcome, or why not and the nearest guaranteed moves.
pub(crate) fn query_lines(a: &Analysis, q: &suregrasp_core::report::QueryReport) -> Vec<String> {
    let part = a.part();
    let head = format!(
        "{} {}: phi {:.2} delta {:.2}",
        part.name(),
        q.motion,
        printed_angle(q.phi, 2),
        q.delta
    );
    let mut lines = Vec::new();
    if q.guaranteed {
        let what = match &q.outcome {
            None => "the part rolls (never settles)".to_string(),
            Some(o) => {
                let f = |r: &suregrasp_core::report::FeatureRef| match r {
                    suregrasp_core::report::FeatureRef::Edge { edge, input } => {
                        format!("e{edge} (input {}-{})", input[0], input[1])
                    }
                    suregrasp_core::report::FeatureRef::Vertex { vertex, input } => {
                        format!("V{vertex} (input {input})")
                    }
                };
                let planes = match (&o.plane1, &o.plane2) {
                    (Some(p1), Some(p2)) => format!("{} on plane #1, {} on plane #2", f(p1), f(p2)),
                    (Some(p1), None) => format!("{} flat on the plane", f(p1)),
                    _ => String::new(),
                };
                format!(
                    "ends with {planes}, final phi {:.3}",
                    printed_angle(o.final_phi, 3)
                )
            }
        };
        lines.push(format!(
            "{head}: guaranteed; {what}; margin {:.2} deg",
            q.margin_deg
        ));
        return lines;
    }
    match &q.why {
        Some(w) => lines.push(format!("{head}: not guaranteed: {}", w.sentence)),
        None => lines.push(format!("{head}: not guaranteed")),
    }
    for n in &q.nearest_guaranteed {
        lines.push(format!(
            "  nearest guaranteed move for {}: phi {:.3} delta {:.3}, {:.3} deg away",
            n.name,
            printed_angle(n.phi, 3),
            n.delta,
            n.distance_deg
        ));
    }
    lines
}
