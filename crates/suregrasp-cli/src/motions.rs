//! `plan --setup`: each candidate's gripper motion (the core's `execution`), in the plan
//! document's `"execution"` member, in the printed lines and drawn (the recommended motion, or
//! the first candidate's when none is executable).

use crate::documents::plan_document_with;
use crate::request::bad;
use anyhow::{anyhow, Result};
use std::path::Path;
use suregrasp_core::analysis::Analysis;
use suregrasp_core::execution::report::ExecutionReport;
use suregrasp_core::execution::ExecutablePlan;
use suregrasp_core::plan::Plan;
use suregrasp_core::report::describe_label;
use suregrasp_core::setup::Setup;

/// Read and validate a setup file.
pub(crate) fn read_setup(path: &Path) -> Result<Setup> {
    let label = path.display().to_string();
    let bytes = std::fs::read(path)
        .map_err(|e| bad(format!("{label}: cannot read the setup file: {e}")))?;
    let text = String::from_utf8(bytes)
        .map_err(|e| bad(format!("{label}: the setup file is not UTF-8 text ({e})")))?;
    crate::setupfile::parse(&label, &text).map_err(anyhow::Error::new)
}

/// The executable plan of `a` for a validated `setup`.
pub(crate) fn executable(a: &Analysis, setup: &Setup) -> Result<ExecutablePlan> {
    // (The file was validated; a refusal here is a bug.)
    a.executable_plan(setup).map_err(|e| anyhow!("{e}"))
}

/// The plan document with the motions.
pub(crate) fn plan_document(
    a: &Analysis,
    p: &Plan,
    ep: &ExecutablePlan,
    setup: &Setup,
) -> Result<String> {
    plan_document_with(a, p, Some(ExecutionReport::new(a.part(), ep, setup)))
}

/// The drawing of the recommended motion (`motion`), or of the first candidate's when none is
/// executable (`motion-rejected`): the file name's kind and the SVG.
pub(crate) fn motion_svg(a: &Analysis, ep: &ExecutablePlan, setup: &Setup) -> (String, String) {
    let part = a.part();
    match ep.ranked.first() {
        None => (
            "motion".into(),
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"40\"><text x=\"8\" y=\"24\">no candidate: no motion to draw</text></svg>\n".into(),
        ),
        Some(r) => {
            let title = format!(
                "{}: {} {}, phi {:.2}, delta {:.2}, margin {:.2} deg",
                part.name(),
                r.kind,
                r.candidate.label,
                r.candidate.mv.phi,
                r.candidate.mv.delta,
                r.candidate.margin_deg
            );
            let name = if r.motion.executable() {
                "motion"
            } else {
                "motion-rejected"
            };
            (
                name.into(),
                suregrasp_render::motion::motion_svg(part, setup, &r.motion, &title),
            )
        }
    }
}

/// The printed lines: the executable ranking, the recommended motion's waypoints, and why each
/// rejected candidate is.
pub(crate) fn lines(a: &Analysis, ep: &ExecutablePlan) -> Vec<String> {
    let part = a.part();
    let mut out = vec![
        "  with the setup: executable candidates first (by margin step, then the worst-case push length, then as ranked above):".to_string(),
        format!(
            "    {:>4}  {:>4}  {:19}  {:28}  {:>7}  {:>8}  {:>8}  {:>8}",
            "rank", "plan", "grasp type", "final grasp", "margin", "opening", "push", "fingers"
        ),
    ];
    for r in &ep.ranked {
        let m = &r.motion;
        out.push(format!(
            "    {:>4}  {:>4}  {:19}  {:28}  {:>7.2}  {:>8.2}  {:>8}  {:>8}  {}",
            r.rank,
            r.candidate.overall_rank,
            r.kind,
            r.candidate.label.to_string(),
            r.candidate.margin_deg,
            m.start_opening,
            m.push_length.map_or("none".into(), |x| format!("{x:.2}")),
            m.finger_length_needed
                .map_or("none".into(), |x| format!("{x:.2}")),
            if m.executable() {
                "executable"
            } else {
                "rejected"
            }
        ));
    }
    match ep.recommended() {
        None => out.push(
            "  recommended motion: none (no candidate is executable with this setup)".to_string(),
        ),
        Some(r) => {
            let m = &r.motion;
            out.push(format!(
                "  recommended motion: {} {}, gripper heading {:.2} deg (table frame)",
                r.kind,
                describe_label(part, r.candidate.label),
                m.heading_deg
            ));
            for w in &m.waypoints {
                out.push(format!(
                    "    {:6}  centre ({:.3}, {:.3})  opening {:.3}  wrist ({:.3}, {:.3})",
                    w.name, w.centre[0], w.centre[1], w.opening, w.wrist[0], w.wrist[1]
                ));
            }
            let f = &m.final_state;
            out.push(format!(
                "    grasp: part e1 at {:.2} deg, COF {:.3} from finger #1, along the fingers within [{:.3}, {:.3}] of the centre",
                f.part_heading_deg, f.across, f.along[0], f.along[1]
            ));
            out.push(format!(
                "    guarantees: for every pose in the set, every friction and error within the bounds; worst-case push {} (a bound for any support within the outline; reference note section 1, case A)",
                m.push_length.map_or("none".into(), |x| format!("{x:.3}"))
            ));
            if let Some(why) = &ep.why {
                out.push(format!("    why: {why}"));
            }
        }
    }
    for r in ep.ranked.iter().filter(|r| !r.motion.executable()) {
        for why in &r.motion.rejections {
            out.push(format!(
                "  rejected {} {}: {why}",
                r.kind, r.candidate.label
            ));
        }
    }
    out
}
