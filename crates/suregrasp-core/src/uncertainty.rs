//! Guaranteed moves under bounded uncertainty (Section VI, Figures 3, 59-65).
//!
//! **The model.** The friction coefficient is unknown, anywhere in `[mu_min, mu_max]`, but
//! fixed during a motion (the paper's reading of `U_mu`); the gripper orientation, the part's
//! orientation and the motion direction are off by at most `U_phi`, `U_ori`, `U_delta`. A move
//! is guaranteed for a label iff its outcome is that label for every friction coefficient in
//! the interval and for every start in the uncertainty rectangle around it: `delta +-
//! U_delta` and `phi +- (U_phi + U_ori)` (gripper and part orientation both shift phi).
//! Friction that changes *during* a motion is not modelled. Computed exactly in two steps:
//!
//! 1. **Friction interval, by outcome sets** (not by shrinking): a start's outcome is the set
//!    of what it reaches over the interval. Push-stability: the flow is surely down below
//!    `t_min` and surely up above `t_max` of each band
//!    ([`crate::push::push_stability_robust`]), so an edge whose stability depends on the
//!    friction (the paper's indeterminate stability, Figure 63) bounds no region of its own,
//!    and a start inside an indeterminate strip, whose two sides reach different edges, is in
//!    no region; where both sides reach the same edge it is in that edge's region. Push-grasp,
//!    offset-grasp and squeeze-grasp: a start is guaranteed iff for every friction value the
//!    push ends where squeezing (at that same value) reaches the grasp, so a strip whose every
//!    side leads to the grasp belongs to the grasp's region ([`crate::outcomes`]): as the
//!    interval shrinks the regions converge to the nominal ones. Squeezing: seek lines must
//!    wedge for the lowest friction, basins shrink as the friction grows (avoidance regions
//!    widen, edge pairs that wedge for part of the interval become traps), so the basin that
//!    holds for every value is the highest friction's ([`crate::squeeze::seek_avoidance_robust`],
//!    [`crate::squeeze::BasinFamily`]).
//! 2. **Orientation and direction, by erosion**: each label's region is eroded by the rectangle
//!    ([`crate::region::Region::erode`]): a move survives iff the whole rectangle around it lies
//!    in the region of the same label. A move whose delta interval leaves `(0, 180)` is not
//!    guaranteed (the regions end there).
//!
//! **Where this differs from the paper's procedure.** Brost shrinks each region of the nominal
//! diagram by the friction uncertainty as a band around the boundaries that move with `mu`,
//! then by the rectangle. Step 1 instead computes the outcome for every `mu`, which is exact
//! where the paper's shrinking is approximate: a trajectory that crosses an edge line stable
//! for only some friction values (the part may stop there) leads to the grasp only if stopping
//! there does too; a squeeze pair that wedges for part of the interval is a possible trap; and
//! a divergent line between two pushes that lead to the same grasp is no boundary of it. The
//! erosion of step 2 is the paper's, done exactly on the regions' trapezoids.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, uncertainty::{Uncertainty, guaranteed}, diagram::DiagramKind};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! // The paper's Figure 3 setting.
//! let u = Uncertainty { mu_min: 0.15, mu_max: 0.35, phi: 5.0, ori: 50.0, delta: 5.0 };
//! u.validate().unwrap();
//! let d = guaranteed(&tri, DiagramKind::SqueezeGrasp, &u);
//! assert!(!d.regions.is_empty()); // guaranteed squeeze moves remain
//! ```

use crate::diagram::{BoundaryKind, Diagram, DiagramKind, LabelledRegion};
use crate::grasp::{
    offset_grasp_plane2_with, offset_grasp_with, push_grasp_with, seek_avoidance_diagram_with,
    squeeze_grasp_with, Ingredients,
};
use crate::numeric::{friction_angle, FrictionAngles};
use crate::part::Part;
use serde::Serialize;

/// The uncertainty a plan must tolerate. Angles are +- bounds in degrees.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Uncertainty {
    /// Lowest finger-part friction coefficient.
    pub mu_min: f64,
    /// Highest.
    pub mu_max: f64,
    /// Gripper (plane) orientation error, +- degrees.
    pub phi: f64,
    /// Part orientation error, +- degrees.
    pub ori: f64,
    /// Motion direction error, +- degrees.
    pub delta: f64,
}

/// Why an uncertainty specification was rejected; `field` names the part-file field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct UncertaintyError {
    /// `mu`, `uncertainty.phi`, `uncertainty.ori` or `uncertainty.delta`.
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

impl Uncertainty {
    /// No uncertainty but the given friction.
    pub fn exact(mu: f64) -> Uncertainty {
        Uncertainty {
            mu_min: mu,
            mu_max: mu,
            phi: 0.0,
            ori: 0.0,
            delta: 0.0,
        }
    }

    /// The total phi half-width of the uncertainty rectangle.
    pub fn phi_total(&self) -> f64 {
        self.phi + self.ori
    }

    /// Reject bounds that are negative, not finite, out of order, or so large the question is
    /// meaningless (`U_phi + U_ori >= 180`: every orientation; `U_delta >= 90`: every direction).
    pub fn validate(&self) -> Result<(), UncertaintyError> {
        let err = |field, message: String| Err(UncertaintyError { field, message });
        for (field, v) in [("mu", self.mu_min), ("mu", self.mu_max)] {
            if !(v.is_finite() && v >= 0.0) {
                return err(
                    field,
                    format!("the friction coefficient must be a finite number >= 0, got {v}"),
                );
            }
        }
        if self.mu_min > self.mu_max {
            return err(
                "mu",
                format!(
                    "the friction interval has min {} > max {}",
                    self.mu_min, self.mu_max
                ),
            );
        }
        for (field, v) in [
            ("uncertainty.phi", self.phi),
            ("uncertainty.ori", self.ori),
            ("uncertainty.delta", self.delta),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return err(
                    field,
                    format!(
                        "an uncertainty bound must be a finite number of degrees >= 0, got {v}"
                    ),
                );
            }
        }
        if self.phi_total() >= 180.0 {
            return err(
                "uncertainty.phi",
                format!(
                    "phi + ori = {} degrees covers every orientation (it must be below 180)",
                    self.phi_total()
                ),
            );
        }
        if self.delta >= 90.0 {
            return err(
                "uncertainty.delta",
                format!(
                    "delta = {} degrees covers every direction (it must be below 90)",
                    self.delta
                ),
            );
        }
        Ok(())
    }

    /// The friction angles of the coefficient interval, degrees.
    pub fn angles(&self) -> FrictionAngles {
        FrictionAngles::of_mu(self.mu_min, self.mu_max)
    }

    /// `true` for one known friction coefficient and no bounds.
    pub fn is_exact(&self) -> bool {
        *self == Uncertainty::exact(self.mu_min)
    }

    /// The friction in words: `mu 0.25` or `mu 0.15 to 0.35`.
    pub fn friction_words(&self) -> String {
        if self.mu_min == self.mu_max {
            format!("mu {}", self.mu_min)
        } else {
            format!("mu {} to {}", self.mu_min, self.mu_max)
        }
    }

    /// The friction with its angles: `mu 0.25 (friction angle 14.036 deg)`, or for an interval
    /// `mu 0.15 to 0.35 (friction angle 8.531 to 19.290 deg)`.
    pub fn friction_with_angles(&self) -> String {
        if self.mu_min == self.mu_max {
            format!(
                "mu {} (friction angle {:.3} deg)",
                self.mu_min,
                friction_angle(self.mu_min)
            )
        } else {
            format!(
                "mu {} to {} (friction angle {:.3} to {:.3} deg)",
                self.mu_min,
                self.mu_max,
                friction_angle(self.mu_min),
                friction_angle(self.mu_max)
            )
        }
    }

    /// The bounds in words: `+-5 deg in delta, +-5 deg gripper and +-50 deg part orientation
    /// (+-55 deg in phi)`.
    pub fn bounds_words(&self) -> String {
        format!(
            "+-{} deg in delta, +-{} deg gripper and +-{} deg part orientation (+-{} deg in phi)",
            self.delta,
            self.phi,
            self.ori,
            self.phi_total()
        )
    }
}

/// `mu 0.15 to 0.35, +-5 deg in delta, +-5 deg gripper and +-50 deg part orientation (+-55 deg
/// in phi)`: every message and summary names an uncertainty this way.
impl std::fmt::Display for Uncertainty {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}, {}", self.friction_words(), self.bounds_words())
    }
}

/// The diagram of `kind` guaranteed under `u` (a one-line convenience for
/// [`crate::analysis::Analysis::diagram`] with nothing untouchable).
pub fn guaranteed(part: &Part, kind: DiagramKind, u: &Uncertainty) -> Diagram {
    crate::analysis::Analysis::new(part, &crate::analysis::Spec::under(*u))
        .expect("a valid uncertainty")
        .diagram(kind)
}

/// The diagram of `kind` from the ingredients `a` (robust for `u`'s friction interval, cut
/// for untouchable edges), eroded by `u`'s rectangle.
pub(crate) fn guaranteed_from(
    part: &Part,
    kind: DiagramKind,
    u: &Uncertainty,
    a: &Ingredients,
) -> Diagram {
    let d = match kind {
        DiagramKind::PushStability => a.push.clone(),
        DiagramKind::SeekAvoidance => seek_avoidance_diagram_with(part, a),
        DiagramKind::OffsetGrasp => offset_grasp_with(part, a),
        DiagramKind::OffsetGraspPlane2 => offset_grasp_plane2_with(part, a),
        DiagramKind::SqueezeGrasp => squeeze_grasp_with(part, a),
        DiagramKind::PushGrasp => push_grasp_with(part, a),
    };
    erode(d, u)
}

/// Every diagram of [`DiagramKind::ALL`] from the ingredients `a`, eroded by `u`'s rectangle
/// (the same as [`guaranteed_from`] kind by kind, sharing the offset pieces).
pub(crate) fn all_guaranteed_from(part: &Part, u: &Uncertainty, a: &Ingredients) -> Vec<Diagram> {
    crate::grasp::all_diagrams_with(part, a)
        .into_iter()
        .map(|d| erode(d, u))
        .collect()
}

/// Erode every region of `d` by the uncertainty rectangle of `u`. The outlines are the eroded
/// regions'; the seek lines (where the grasps are) are kept.
pub fn erode(d: Diagram, u: &Uncertainty) -> Diagram {
    if u.delta == 0.0 && u.phi_total() == 0.0 {
        return d;
    }
    let seeks = d
        .boundaries
        .iter()
        .filter(|b| b.kind == BoundaryKind::Seek)
        .copied()
        .collect();
    let regions: Vec<LabelledRegion> = d
        .regions
        .into_iter()
        .map(|r| LabelledRegion {
            region: r.region.erode(u.delta, u.phi_total()),
            ..r
        })
        .filter(|r| !r.region.is_empty())
        .collect();
    Diagram::from_regions(d.kind, d.alpha, regions, seeks)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;

    #[test]
    fn rejects_meaningless_bounds_naming_the_field() {
        let ok = Uncertainty::exact(0.3);
        assert!(ok.validate().is_ok());
        let e = Uncertainty {
            ori: 100.0,
            phi: 80.0,
            ..ok
        }
        .validate()
        .unwrap_err();
        assert_eq!(e.field, "uncertainty.phi");
        let e = Uncertainty {
            mu_min: 0.5,
            mu_max: 0.2,
            ..ok
        }
        .validate()
        .unwrap_err();
        assert_eq!(e.field, "mu");
        let e = Uncertainty { delta: -1.0, ..ok }.validate().unwrap_err();
        assert_eq!(e.field, "uncertainty.delta");
    }

    #[test]
    fn zero_uncertainty_equals_the_nominal_diagrams() {
        let p = triangle();
        let u = Uncertainty::exact(p.mu());
        for kind in [
            DiagramKind::PushStability,
            DiagramKind::SqueezeGrasp,
            DiagramKind::PushGrasp,
        ] {
            let g = guaranteed(&p, kind, &u);
            let n = match kind {
                DiagramKind::PushStability => crate::push::push_stability(&p),
                DiagramKind::SqueezeGrasp => crate::grasp::squeeze_grasp(&p),
                _ => crate::grasp::push_grasp(&p),
            };
            assert_eq!(g, n, "{kind:?}");
        }
    }
}
