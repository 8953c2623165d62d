//! The final decision with a setup (Section VII, "Making the Final Decision": "optimal pushing
//! distance", "avoiding nearby obstacles"): executable candidates first, ranked by margin step,
//! then the worst-case push length, then the plan's firmness and balance; the rejected ones
//! after them, in the plan's order, each with its reasons.

use super::{motion_of, start_set, GripperMotion, Support};
use crate::analysis::Analysis;
use crate::decision::{decide, Decider};
use crate::diagram::DiagramKind;
use crate::plan::{Candidate, Plan};
use crate::setup::Setup;
use std::cmp::Ordering;

/// Push lengths that fall in the same step of this fraction of the part's longest edge rank as
/// equal (as margins do in 0.5-degree steps: a difference below what the placement resolves
/// decides nothing, and steps, unlike "within x of each other", order a list consistently).
pub const PUSH_STEP_OF_SCALE: f64 = 0.05;

/// One candidate with its motion, in the executable ranking.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranked {
    /// Its grasp type (diagram kind name).
    pub kind: &'static str,
    /// The candidate, as [`Analysis::plan`] has it (its ranks are the plan's).
    pub candidate: Candidate,
    /// Its motion.
    pub motion: GripperMotion,
    /// 1-based rank in the executable ranking.
    pub rank: usize,
}

/// A plan with a motion for every candidate.
#[derive(Clone, Debug)]
pub struct ExecutablePlan {
    /// The plan, unchanged.
    pub plan: Plan,
    /// Every candidate with its motion: the executable ones first (by margin step, worst-case
    /// push length, then the plan's order), then the others in the plan's order.
    pub ranked: Vec<Ranked>,
    /// Why the first executable candidate ranks first; `None` when none is executable.
    pub why: Option<String>,
}

impl ExecutablePlan {
    /// The first executable candidate, if any.
    pub fn recommended(&self) -> Option<&Ranked> {
        self.ranked.first().filter(|r| r.motion.executable())
    }
}

fn push_steps(r: &Ranked, step: f64) -> f64 {
    r.motion
        .push_length
        .map_or(f64::INFINITY, |p| (p / step).floor())
}

/// The order of two executable candidates, and what decided it (`None`: the push length).
fn order(a: &Ranked, b: &Ranked, step: f64) -> (Ordering, Option<Decider>) {
    let key = |r: &Ranked| (r.candidate.margin_deg, r.candidate.quality);
    let (o, d) = decide(key(a), key(b));
    if d == Decider::Margin {
        return (o, Some(d));
    }
    let p = push_steps(a, step).total_cmp(&push_steps(b, step));
    if p.is_ne() {
        return (p, None);
    }
    (o, Some(d))
}

pub(super) fn executable_plan(a: &Analysis, setup: &Setup) -> ExecutablePlan {
    let plan = a.plan();
    let s = Support::new(a.part());
    // The part's start set is the candidates' common one (table frame): once.
    let set = start_set(a.part(), &s, setup, a.spec().uncertainty.phi_total());
    let mut all: Vec<Ranked> = plan
        .ranked()
        .into_iter()
        .map(|(kind, c)| {
            let k = DiagramKind::from_name(kind).expect("a grasp type is a diagram kind");
            Ranked {
                kind,
                candidate: c.clone(),
                motion: motion_of(a, &s, setup, &set, k, c),
                rank: 0,
            }
        })
        .collect();
    let step = PUSH_STEP_OF_SCALE * a.part().scale();
    // Stable: ties keep the plan's order.
    let (mut ok, rest): (Vec<Ranked>, Vec<Ranked>) =
        all.drain(..).partition(|r| r.motion.executable());
    ok.sort_by(|x, y| order(x, y, step).0);
    let why = ok.first().map(|best| why(best, ok.get(1), step));
    let mut ranked = ok;
    ranked.extend(rest);
    for (i, r) in ranked.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    ExecutablePlan { plan, ranked, why }
}

fn push_words(r: &Ranked) -> String {
    r.motion
        .push_length
        .map_or("unbounded".into(), |p| format!("{p:.2}"))
}

fn why(best: &Ranked, next: Option<&Ranked>, step: f64) -> String {
    let name = |r: &Ranked| format!("{} {}", r.kind, r.candidate.label);
    let Some(n) = next else {
        return format!(
            "the only executable candidate: {}, margin {:.2} deg, worst-case push {}",
            name(best),
            best.candidate.margin_deg,
            push_words(best)
        );
    };
    match order(best, n, step).1 {
        Some(Decider::Margin) => format!(
            "executable, with the largest margin: {:.2} deg against {:.2} deg for the next executable, {}",
            best.candidate.margin_deg,
            n.candidate.margin_deg,
            name(n)
        ),
        None => format!(
            "executable; margin {:.2} deg, in the same 0.5 deg step as the next executable, {} ({:.2} deg), so the shorter worst-case push decides: {} against {}",
            best.candidate.margin_deg,
            name(n),
            n.candidate.margin_deg,
            push_words(best),
            push_words(n)
        ),
        Some(d) => format!(
            "executable; margin and worst-case push (in steps of {:.3}) tie with the next executable, {}, so {} decides as in the plan",
            step,
            name(n),
            match d {
                Decider::Firmness => "firmness",
                Decider::Balance => "balance",
                Decider::FineMargin => "the finer margin",
                _ => "the plan's order",
            }
        ),
    }
}
