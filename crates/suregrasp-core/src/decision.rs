//! Making the final decision (Section VII): how good a reachable grasp is, beyond the margin of
//! the move that reaches it.
//!
//! * **Firmness**: how far the grasp's wedging angles are from the wedging limit `90 + alpha`
//!   (Figure 34): `firmness = 90 + alpha_lo - max(lambda, rho)` degrees. A grasp with more slack
//!   stays wedged under larger disturbing forces and friction errors; at 0 it is about to slip.
//! * **Balance**: where the COF falls relative to the grasped edge: the COF's projection onto
//!   the edge at parameter `t` (0 at `V_k`, 1 at `V_{k+1}`) gives `balance = 1 - |2t - 1|`: 1
//!   over the edge's middle, 0 over an end, negative beyond it. A well-balanced grasp resists
//!   the part's weight turning it out of the fingers when lifted.
//!
//! Candidates are ranked by margin first (as printed, to 0.01 degree, then rounded down to
//! [`MARGIN_STEP_DEG`] steps, so that moves of practically equal tolerance are not separated by
//! noise, and margins that print alike are never "larger" one than the other), then firmness,
//! then balance, then the margin at [`FIRMNESS_STEP_DEG`] resolution ([`decide`] says which
//! one decided).
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, squeeze::seek_avoidance, decision::quality};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let sa = seek_avoidance(&tri);
//! let q = quality(&tri, &sa.seeks[0], tri.alpha());
//! // e1 against V3: the foot of V3 is well inside e1 (lambda 39.8, rho 19.7 degrees).
//! assert!((q.firmness_deg - (90.0 + tri.alpha() - 39.805571092265)).abs() < 1e-6);
//! assert!(q.balance > 0.0 && q.balance < 1.0);
//! ```

use crate::cof::CofRegion;
use crate::feature::Feature;
use crate::part::Part;
use crate::squeeze::Seek;
use serde::Serialize;
use std::cmp::Ordering;

/// Margins closer than this (degrees) rank as equal, leaving the order to firmness.
pub const MARGIN_STEP_DEG: f64 = 0.5;

/// The quality of one grasp.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Quality {
    /// Slack of the wedge, degrees (`90 + alpha_lo - max(lambda, rho)`).
    pub firmness_deg: f64,
    /// COF placement over the grasped edge: 1 centred, 0 over an end, negative beyond.
    pub balance: f64,
}

/// The quality of the grasp at seek line `seek`, for lowest friction angle `alpha_lo`.
pub fn quality(part: &Part, seek: &Seek, alpha_lo: f64) -> Quality {
    quality_under(part, seek, alpha_lo, &CofRegion::Point)
}

/// [`quality`] with the COF anywhere in `cof`: the balance is the worst over the region (the
/// projection's parameter is linear in the COF, so a polygon's worst is at a vertex and a
/// disk's at a tangent).
pub fn quality_under(part: &Part, seek: &Seek, alpha_lo: f64, cof: &CofRegion) -> Quality {
    let firmness_deg = 90.0 + alpha_lo - seek.lambda.max(seek.rho);
    let edge = match (seek.pair.plane1, seek.pair.plane2) {
        (Feature::Edge(k), _) | (_, Feature::Edge(k)) => k,
        _ => unreachable!("a seek line has an edge"),
    };
    let (t0, t1) = cof.projection_range(part.cof(), part.vertex(edge), part.vertex(edge + 1));
    let off = (2.0 * t0 - 1.0).abs().max((2.0 * t1 - 1.0).abs());
    Quality {
        firmness_deg,
        balance: 1.0 - off,
    }
}

/// Firmness values (degrees) are compared at this resolution, balance at
/// [`BALANCE_STEP`], and margins within one [`MARGIN_STEP_DEG`] step at this one too: values
/// that round to the same multiple are equal. Mirror-image grasps differ only by rounding
/// noise (1e-12), which must not decide a ranking; these are also the precisions the summary
/// prints, so every decision it explains is visible in its numbers.
pub const FIRMNESS_STEP_DEG: f64 = 0.01;
/// The resolution of balance comparisons (see [`FIRMNESS_STEP_DEG`]).
pub const BALANCE_STEP: f64 = 0.001;

/// What decided the order of two candidates ([`decide`]).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Decider {
    /// Their margins are in different [`MARGIN_STEP_DEG`] steps.
    Margin,
    /// Same margin step; firmness differs.
    Firmness,
    /// Same margin step and firmness; balance differs.
    Balance,
    /// Same margin step, firmness and balance; the margins differ at [`FIRMNESS_STEP_DEG`].
    FineMargin,
    /// Equal in all of these.
    Tie,
}

/// The ranking order of two candidates given as `(margin_deg, quality)` (better first), and
/// which criterion decided it.
pub fn decide(a: (f64, Quality), b: (f64, Quality)) -> (Ordering, Decider) {
    let round = |v: f64, step: f64| (v / step).round();
    // Margins are compared as printed (to FIRMNESS_STEP_DEG), so two margins that print alike
    // are in one step: 89.99999999999994 and 90.0 are both "90.00". (The step of the printed
    // value: its hundredths divided by the step's, exactly in integers.)
    let per_step = (MARGIN_STEP_DEG / FIRMNESS_STEP_DEG).round();
    let floor = |m: f64| (round(m, FIRMNESS_STEP_DEG) / per_step).floor();
    let steps = [
        (floor(b.0).total_cmp(&floor(a.0)), Decider::Margin),
        (
            round(b.1.firmness_deg, FIRMNESS_STEP_DEG)
                .total_cmp(&round(a.1.firmness_deg, FIRMNESS_STEP_DEG)),
            Decider::Firmness,
        ),
        (
            round(b.1.balance, BALANCE_STEP).total_cmp(&round(a.1.balance, BALANCE_STEP)),
            Decider::Balance,
        ),
        (
            round(b.0, FIRMNESS_STEP_DEG).total_cmp(&round(a.0, FIRMNESS_STEP_DEG)),
            Decider::FineMargin,
        ),
    ];
    steps
        .into_iter()
        .find(|(o, _)| o.is_ne())
        .unwrap_or((Ordering::Equal, Decider::Tie))
}

/// The ranking order of two candidates given as `(margin_deg, quality)`: better first
/// ([`decide`] without the reason).
pub fn compare(a: (f64, Quality), b: (f64, Quality)) -> Ordering {
    decide(a, b).0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;
    use crate::squeeze::seek_avoidance;

    #[test]
    fn balance_is_one_over_the_middle_and_zero_over_an_end() {
        let (sq, _) = Part::new(
            "sq",
            &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            None,
            0.3,
        )
        .unwrap();
        let sa = seek_avoidance(&sq);
        let s = sa
            .seeks
            .iter()
            .find(|s| s.pair.plane1 == Feature::Edge(0))
            .unwrap();
        assert!((quality(&sq, s, sq.alpha()).balance - 1.0).abs() < 1e-12);
        let (off, _) = Part::new(
            "off",
            &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            Some([1.999, 0.5]),
            0.3,
        )
        .unwrap();
        assert!(quality(&off, s, off.alpha()).balance < 0.01);
    }

    #[test]
    fn ranking_prefers_margin_then_firmness() {
        let q = |f: f64| Quality {
            firmness_deg: f,
            balance: 0.5,
        };
        assert_eq!(compare((10.0, q(1.0)), (5.0, q(50.0))), Ordering::Less);
        // Within one margin step, the firmer grasp ranks first.
        assert_eq!(compare((10.1, q(1.0)), (10.2, q(50.0))), Ordering::Greater);
        assert_eq!(
            decide((10.1, q(1.0)), (10.2, q(50.0))),
            (Ordering::Greater, Decider::Firmness)
        );
        // Rounding noise decides nothing: mirror grasps tie.
        assert_eq!(
            decide((10.2, q(50.0)), (10.2 + 1e-12, q(50.0 - 1e-12))),
            (Ordering::Equal, Decider::Tie)
        );
        assert_eq!(
            decide((10.3, q(50.0)), (10.2, q(50.0))),
            (Ordering::Less, Decider::FineMargin)
        );
        assert_eq!(decide((12.0, q(1.0)), (11.9, q(50.0))).1, Decider::Margin);
        // Regression (issue: "90.00 against 90.00"): margins that print alike share a step.
        assert_ne!(
            decide((90.0, q(1.0)), (89.99999999999994, q(50.0))).1,
            Decider::Margin
        );
        assert_eq!(
            decide((90.0, q(50.0)), (89.99999999999994, q(50.0))),
            (Ordering::Equal, Decider::Tie)
        );
        let t = triangle();
        let sa = seek_avoidance(&t);
        assert!(quality(&t, &sa.seeks[0], t.alpha()).firmness_deg > 60.0);
    }
}
