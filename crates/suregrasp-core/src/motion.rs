//! The motions a plan can prescribe, and the diagram that answers for each (Sections III-V).
//!
//! | motion | fingers | diagram |
//! |---|---|---|
//! | `push` | plane #1 alone | push-stability (Figure 23) |
//! | `squeeze` | both; either may touch first | squeeze-grasp (Figure 46) |
//! | `offset` | both; plane #1 touches first | offset-grasp (Figure 44b) |
//! | `offset2` | both; plane #2 touches first | offset-grasp-plane2 (Figure 45b) |
//! | `push-grasp` | plane #1 pushes until the part settles, then plane #2 closes | push-grasp (Figure 58) |
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{motion::Motion, diagram::DiagramKind};
//! assert_eq!(Motion::from_name("offset2"), Some(Motion::Offset2));
//! assert_eq!(Motion::PushGrasp.diagram_kind(), DiagramKind::PushGrasp);
//! assert_eq!(Motion::ALL.len(), 5);
//! ```

use crate::diagram::DiagramKind;
use serde::Serialize;

/// A motion of the gripper.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// One plane pushing the part.
    Push,
    /// Two planes squeezing; either may touch first.
    Squeeze,
    /// Two planes squeezing; plane #1 touches first and may push for a while.
    Offset,
    /// Two planes squeezing; plane #2 touches first and may push for a while.
    Offset2,
    /// Plane #1 pushes until the part settles, then plane #2 closes.
    PushGrasp,
}

impl Motion {
    /// Every motion, in the order of the table above.
    pub const ALL: [Motion; 5] = [
        Motion::Push,
        Motion::Squeeze,
        Motion::Offset,
        Motion::Offset2,
        Motion::PushGrasp,
    ];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Push => "push",
            Motion::Squeeze => "squeeze",
            Motion::Offset => "offset",
            Motion::Offset2 => "offset2",
            Motion::PushGrasp => "push-grasp",
        }
    }

    /// The motion called `name`.
    pub fn from_name(name: &str) -> Option<Motion> {
        Motion::ALL.into_iter().find(|m| m.name() == name)
    }

    /// What the motion does, in a line.
    pub fn about(self) -> &'static str {
        match self {
            Motion::Push => "one plane pushing the part",
            Motion::Squeeze => "two planes squeezing; either may touch first",
            Motion::Offset => "two planes squeezing; plane #1 touches first",
            Motion::Offset2 => "two planes squeezing; plane #2 touches first",
            Motion::PushGrasp => "plane #1 pushes until the part settles, then plane #2 closes",
        }
    }

    /// The diagram that tells what the motion does.
    pub fn diagram_kind(self) -> DiagramKind {
        match self {
            Motion::Push => DiagramKind::PushStability,
            Motion::Squeeze => DiagramKind::SqueezeGrasp,
            Motion::Offset => DiagramKind::OffsetGrasp,
            Motion::Offset2 => DiagramKind::OffsetGraspPlane2,
            Motion::PushGrasp => DiagramKind::PushGrasp,
        }
    }

    /// The motion a grasp type's candidates are executed with (`None` for the diagrams that
    /// are no motion of their own: seek-avoidance).
    pub fn of_kind(kind: DiagramKind) -> Option<Motion> {
        Motion::ALL.into_iter().find(|m| m.diagram_kind() == kind)
    }

    /// How many fingers touch the part.
    pub fn fingers(self) -> usize {
        match self {
            Motion::Push => 1,
            _ => 2,
        }
    }
}

impl std::fmt::Display for Motion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
