//! One analysis request: a part and a [`Spec`] (the friction interval, the pose and direction
//! bounds, the untouchable edges), and everything asked of it: each diagram guaranteed under
//! the spec, the plan, the answer for one move. Every caller (the command line, the renderer,
//! the physics validation, the tests) goes through here, so a new input is one field of the
//! spec and one step of [`Analysis::new`].
//!
//! The steps: the friction interval gives the robust push flow and squeeze basins
//! ([`crate::grasp::Ingredients::robust`]; one coefficient is the nominal analysis); the
//! untouchable edges cut them ([`crate::grasp::Ingredients::avoiding`]); each diagram is
//! combined from them and eroded by the uncertainty rectangle
//! ([`crate::uncertainty::erode`]).
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::analysis::{Analysis, Spec};
//! use suregrasp_core::diagram::{DiagramKind, Move};
//! use suregrasp_core::motion::Motion;
//! use suregrasp_core::part::Part;
//! use suregrasp_core::uncertainty::Uncertainty;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! // The paper's Figure 3 setting.
//! let figure3 = Uncertainty { mu_min: 0.15, mu_max: 0.35, phi: 5.0, ori: 50.0, delta: 5.0 };
//! let a = Analysis::new(&tri, &Spec::under(figure3)).unwrap();
//! let d = a.diagram(DiagramKind::SqueezeGrasp);
//! assert_eq!(d.regions.len(), 2); // both grasps of e1 against V3 survive
//! let p = a.plan();
//! let best = &p.grasp_types[0].candidates[0]; // the best squeeze
//! assert!(a.query(Motion::Squeeze, best.mv).guaranteed);
//! // With e2 untouchable as well, every squeeze would lie a finger on it at some point.
//! let wet = Analysis::new(&tri, &Spec { avoid: vec![1], ..Spec::under(figure3) }).unwrap();
//! assert!(wet.diagram(DiagramKind::SqueezeGrasp).regions.is_empty());
//! ```

use crate::cof::{CofRegion, CofRegionError};
use crate::diagram::{Diagram, DiagramKind, Move};
use crate::grasp::Ingredients;
use crate::motion::Motion;
use crate::part::Part;
use crate::plan::{NoSuchEdge, Plan};
use crate::report::QueryReport;
use crate::uncertainty::{Uncertainty, UncertaintyError};

/// What an analysis must hold for, beyond the part itself.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The friction interval and the gripper orientation, part orientation and motion
    /// direction bounds.
    pub uncertainty: Uncertainty,
    /// Untouchable edges, 0-based (any order; repeats count once): no move may lie a finger
    /// flat on them (Section VII).
    pub avoid: Vec<usize>,
    /// Where the centre of friction may be ([`crate::cof`]); [`CofRegion::Point`] is the
    /// part's own COF.
    pub cof: CofRegion,
}

impl Spec {
    /// The part's own friction coefficient, no bounds, nothing to avoid.
    pub fn nominal(part: &Part) -> Spec {
        Spec {
            uncertainty: Uncertainty::exact(part.mu()),
            avoid: Vec::new(),
            cof: CofRegion::Point,
        }
    }
    /// Exactly this uncertainty, nothing to avoid.
    pub fn under(uncertainty: Uncertainty) -> Spec {
        Spec {
            uncertainty,
            avoid: Vec::new(),
            cof: CofRegion::Point,
        }
    }
}

/// Why a spec cannot be analysed for a part.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// A bound is meaningless ([`Uncertainty::validate`]).
    #[error(transparent)]
    Uncertainty(#[from] UncertaintyError),
    /// An untouchable edge the part does not have.
    #[error(transparent)]
    NoSuchEdge(#[from] NoSuchEdge),
    /// A COF region that is malformed or leaves the part ([`CofRegion::validate`]).
    #[error(transparent)]
    Cof(#[from] CofRegionError),
}

/// A part analysed under a spec.
#[derive(Clone, Debug)]
pub struct Analysis {
    part: Part,
    spec: Spec,
    ingredients: Ingredients,
}

impl Analysis {
    /// Analyse `part` under `spec`. The part is taken at the lowest friction coefficient of the
    /// spec (as its reports say).
    ///
    /// # Errors
    ///
    /// [`SpecError`] for meaningless bounds or an edge the part does not have.
    pub fn new(part: &Part, spec: &Spec) -> Result<Analysis, SpecError> {
        let u = spec.uncertainty;
        u.validate()?;
        spec.cof.validate(part)?;
        if let Some(&edge) = spec.avoid.iter().find(|&&k| k >= part.len()) {
            return Err(NoSuchEdge {
                edge,
                edges: part.len(),
            }
            .into());
        }
        let mut avoid = spec.avoid.clone();
        avoid.sort_unstable();
        avoid.dedup();
        let part = if part.mu() == u.mu_min {
            part.clone()
        } else {
            part.with_mu(u.mu_min)
                .expect("a validated friction coefficient")
        };
        // A disk of radius 0 is the point itself (one analysis path for both).
        let cof = if spec.cof.is_point() {
            CofRegion::Point
        } else {
            spec.cof.clone()
        };
        let ingredients =
            Ingredients::under(&part, u.angles(), cof.clone()).avoiding(&part, &avoid);
        Ok(Analysis {
            part,
            spec: Spec {
                uncertainty: u,
                avoid,
                cof,
            },
            ingredients,
        })
    }

    /// The part (at the spec's lowest friction coefficient).
    pub fn part(&self) -> &Part {
        &self.part
    }
    /// The spec (untouchable edges sorted, without repeats).
    pub fn spec(&self) -> &Spec {
        &self.spec
    }
    /// The untouchable edges, 0-based, ascending.
    pub fn avoided(&self) -> &[usize] {
        &self.spec.avoid
    }
    /// `true` unless the spec is one known friction coefficient and no bounds: the diagrams are
    /// then guaranteed ones, and a margin is what a move absorbs beyond the bounds.
    pub fn uncertain(&self) -> bool {
        !self.spec.uncertainty.is_exact() || !self.spec.cof.is_point()
    }
    /// What the diagrams are combined from.
    pub fn ingredients(&self) -> &Ingredients {
        &self.ingredients
    }

    /// The diagram of `kind` guaranteed under the spec, with every boundary its picture draws
    /// (seek lines included).
    pub fn diagram(&self, kind: DiagramKind) -> Diagram {
        crate::uncertainty::guaranteed_from(
            &self.part,
            kind,
            &self.spec.uncertainty,
            &self.ingredients,
        )
    }

    /// Every diagram, in the order of [`DiagramKind::ALL`].
    pub fn diagrams(&self) -> Vec<Diagram> {
        crate::uncertainty::all_guaranteed_from(
            &self.part,
            &self.spec.uncertainty,
            &self.ingredients,
        )
    }

    /// The same part without uncertainty, at the middle of the friction interval, avoiding the
    /// same edges: the nominal diagrams drawn faintly beneath the guaranteed ones.
    pub fn nominal(&self) -> Analysis {
        let u = &self.spec.uncertainty;
        let mid = 0.5 * (u.mu_min + u.mu_max);
        Analysis::new(
            &self.part,
            &Spec {
                uncertainty: Uncertainty::exact(mid),
                avoid: self.spec.avoid.clone(),
                cof: CofRegion::Point,
            },
        )
        .expect("the spec was valid")
    }

    /// The plan: every diagram, the best move of each grasp, the ranking and the
    /// recommendation ([`crate::plan`]).
    pub fn plan(&self) -> Plan {
        crate::plan::plan_of(self)
    }

    /// What the move `mv` of `motion` does under the spec ([`crate::report::query`]); when
    /// it is not guaranteed, why ([`crate::explain::explain`]) and the nearest guaranteed move
    /// of each grasp ([`crate::explain::nearest`]).
    pub fn query(&self, motion: Motion, mv: Move) -> QueryReport {
        let mut q =
            crate::report::query(&self.part, &self.diagram(motion.diagram_kind()), motion, mv);
        self.explain_into(&mut q, motion, mv);
        q
    }

    /// Fill `q` (an answer for `mv` of `motion` from this analysis's diagram, e.g. by
    /// [`crate::report::query`]) with why and the nearest guaranteed moves when it is not
    /// guaranteed: what [`Analysis::query`] returns.
    pub fn explain_into(&self, q: &mut QueryReport, motion: Motion, mv: Move) {
        if !q.guaranteed {
            q.why = crate::explain::explain(self, motion, mv)
                .map(|w| crate::report::WhyReport::new(&self.part, &w));
            q.nearest_guaranteed = crate::explain::nearest(self, motion, mv)
                .iter()
                .map(|n| crate::report::NearestReport::new(&self.part, n))
                .collect();
        }
    }

    /// The rotations of the part onto itself that keep the spec ([`crate::symmetry`]).
    pub fn symmetry(&self) -> crate::symmetry::Symmetry {
        crate::symmetry::Symmetry::of(&self.part, &self.spec)
    }
}
