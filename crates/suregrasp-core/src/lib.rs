//! # suregrasp-core
//!
//! The exact analysis behind suregrasp, after R. C. Brost, *Planning Robot Grasping Motions in
//! the Presence of Uncertainty* (CMU-RI-TR-85-12, 1985). Pure: no I/O, no printing, no
//! rendering; every result is a plain value.
//!
//! | module | what | paper |
//! |---|---|---|
//! | [`analysis`] | one request: a part and a spec (friction, bounds, COF region, untouchable edges); its diagrams, plan, answers | — |
//! | [`numeric`] | orientation predicate, angle normalisation, named tolerances, friction angles | — |
//! | [`part`] | the part, renumbered to the paper's convention | Section II, Figure 6 |
//! | [`feature`] | vertices and edges in the paper's names | Figure 6 |
//! | [`region`] | exact regions of the `(delta, phi)` cylinder as canonical vertical-sided trapezoids; exact best move | — |
//! | [`diagram`] | diagram kinds, labels, moves, labelled regions, boundaries, point location, margins | Figures 18, 23 |
//! | [`motion`] | the motions and the diagram answering for each | — |
//! | [`push`] | one-plane pushing: bands, rotation boundaries, push-stability diagram (also under a friction interval) | Section III, Figures 10-24, 63 |
//! | [`contact_pairs`] | features the two squeezing planes touch at once | Section IV, Figures 30-33 |
//! | [`squeeze`] | wedging, seek lines, avoidance regions, squeeze basins | Section IV, Figures 34-43 |
//! | [`grasp`] | offset-grasp, squeeze-grasp, push-grasp diagrams; untouchable edges | Sections IV-V, VII; Figures 44-46, 58 |
//! | [`outcomes`] | outcome sets under a friction interval: exact push-grasp and offset-grasp regions | Section VI |
//! | [`cof`] | a centre of friction known only to a region (disk, convex polygon): its support lines per push band | Section VI (the COF it takes as known), Figure 13 |
//! | [`uncertainty`] | guaranteed regions under friction, orientation and direction error | Section VI, Figures 3, 59-65 |
//! | [`explain`] | why a move is not guaranteed (possible outcomes, what decides); the nearest guaranteed move of each grasp | Sections III-VI |
//! | [`symmetry`] | rotations of the part onto itself; grasps the same up to them | — |
//! | [`decision`] | grasp firmness and balance, ranking | Section VII |
//! | [`plan`] | every diagram and the best move of each grasp | Section VII |
//! | [`report`] | the documented JSON shapes | — |
//! | [`setup`] | the gripper, the part's placement and its uncertainty, obstacles, the part's body | issue 11 |
//! | [`execution`] | each candidate's gripper motion in the table frame: start, offset, pushing distance, finger length, obstacles, waypoints; the executable ranking | Sections II, VII; the reference note |
//!
//! Conventions (the paper's): angles in degrees; `phi` is measured clockwise from `e1` to the
//! plane, `delta` counter-clockwise from the plane to the push direction, `0 < delta < 180`;
//! a clockwise turn of the part moves a move's point straight down in the diagram.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{analysis::{Analysis, Spec}, diagram::Move, motion::Motion, part::Part};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let a = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
//! let q = a.query(Motion::Push, Move { delta: 45.0, phi: 230.0 });
//! assert!(q.guaranteed);
//! assert_eq!(q.outcome.unwrap().plane1.unwrap().edge(), Some(2)); // settles on e2
//! ```

pub mod analysis;
pub mod cof;
pub mod contact_pairs;
pub mod decision;
pub mod diagram;
pub mod execution;
pub mod explain;
pub mod feature;
pub mod grasp;
pub mod motion;
pub mod numeric;
pub mod outcomes;
pub mod part;
pub mod plan;
pub mod push;
pub mod region;
pub mod report;
pub mod setup;
pub mod squeeze;
pub mod symmetry;
pub mod uncertainty;

/// Parts shared by the unit tests.
#[cfg(test)]
pub(crate) mod fixtures {
    use crate::part::Part;

    /// The example triangle of the paper's figures (Figure 23's features; see `parts/`).
    pub fn triangle() -> Part {
        Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap()
        .0
    }
}
