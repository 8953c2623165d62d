//! Diagrams: labelled regions of the (delta, phi) plane and their drawn boundaries.
//!
//! A [`Diagram`] is a plain value: the regions (each an exact [`Region`] with the outcome that
//! every move inside it is guaranteed to reach) and the boundary segments the paper draws
//! (convergent double lines, divergent single lines, dashed partial-convergence verticals:
//! Figures 18 and 23). Point location answers "what happens if I move like this?".
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability, diagram::Location};
//! let (tri, _) = Part::new("tri", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let d = push_stability(&tri);
//! // Exactly on the e1 edge-flat line with delta = 90 the move is inside e1's region.
//! assert!(matches!(d.locate(90.0, 0.0), Location::Inside(_)));
//! // delta outside (0, 180) is not a push.
//! assert_eq!(d.locate(190.0, 0.0), Location::Outside);
//! ```

use crate::feature::Feature;
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use crate::region::Region;
use serde::Serialize;

/// What a diagram describes.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DiagramKind {
    /// One plane pushing (Figure 23).
    PushStability,
    /// Squeezing with both planes touching at once: basins, seek lines, avoidance (Figure 42).
    SeekAvoidance,
    /// Plane #1 touches first, pushes for any time, then squeezes (Figure 44b).
    OffsetGrasp,
    /// Plane #2 touches first, in plane #1's coordinates (Figure 45b).
    OffsetGraspPlane2,
    /// Either plane may touch first (Figure 46): the intersection of the two offset diagrams.
    SqueezeGrasp,
    /// Plane #1 pushes until the part settles, then plane #2 closes (Figure 58).
    PushGrasp,
}

impl DiagramKind {
    /// Every diagram, in the paper's order (and the order plans list them).
    pub const ALL: [DiagramKind; 6] = [
        DiagramKind::PushStability,
        DiagramKind::SeekAvoidance,
        DiagramKind::OffsetGrasp,
        DiagramKind::OffsetGraspPlane2,
        DiagramKind::SqueezeGrasp,
        DiagramKind::PushGrasp,
    ];

    /// The kind called `name` ([`DiagramKind::name`]).
    pub fn from_name(name: &str) -> Option<DiagramKind> {
        DiagramKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// What the diagram shows, in a line (with the paper's figure).
    pub fn about(self) -> &'static str {
        match self {
            DiagramKind::PushStability => "one plane pushing the part (Brost's Figure 23)",
            DiagramKind::SeekAvoidance => {
                "both planes touching at once: seek lines, avoidance regions, basins (Figure 42)"
            }
            DiagramKind::OffsetGrasp => "plane #1 touches first, then squeezes (Figure 44b)",
            DiagramKind::OffsetGraspPlane2 => {
                "plane #2 touches first, in plane #1's coordinates (Figure 45b)"
            }
            DiagramKind::SqueezeGrasp => "either plane may touch first (Figure 46)",
            DiagramKind::PushGrasp => {
                "plane #1 pushes until the part settles, then plane #2 closes (Figure 58)"
            }
        }
    }

    /// `true` for the diagrams of two-finger motions (all but push-stability).
    pub fn is_squeezing(self) -> bool {
        self != DiagramKind::PushStability
    }

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            DiagramKind::PushStability => "push-stability",
            DiagramKind::SeekAvoidance => "seek-avoidance",
            DiagramKind::OffsetGrasp => "offset-grasp",
            DiagramKind::OffsetGraspPlane2 => "offset-grasp-plane2",
            DiagramKind::SqueezeGrasp => "squeeze-grasp",
            DiagramKind::PushGrasp => "push-grasp",
        }
    }
}

/// The guaranteed outcome of every move in a region.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum Label {
    /// Pushing ends with this edge (0-based, paper's numbering) flat and stable on the plane.
    Edge {
        /// 0-based edge index: `edge = 0` is `e1`.
        edge: usize,
    },
    /// The part rolls forever: no edge is stable at this delta.
    Rolls,
    /// Squeezing ends in this stable grasp (a seek line, Figure 37).
    Grasp {
        /// Feature flat against plane #1 (or touching it).
        plane1: Feature,
        /// Feature touching plane #2.
        plane2: Feature,
    },
    /// Squeezing here wedges on two vertices with no edge flat (an avoidance region, Figure
    /// 41): not a stable grasp.
    Wedged {
        /// Vertex on plane #1.
        plane1: Feature,
        /// Vertex on plane #2.
        plane2: Feature,
    },
}

/// The paper's name of a label: `e2`, `rolls`, `(e1,V3)` (plane #1's feature first), `wedged
/// (V1,V2)`.
impl std::fmt::Display for Label {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Label::Edge { edge } => write!(f, "{}", Feature::Edge(*edge)),
            Label::Rolls => f.write_str("rolls"),
            Label::Grasp { plane1, plane2 } => write!(f, "({plane1},{plane2})"),
            Label::Wedged { plane1, plane2 } => write!(f, "wedged ({plane1},{plane2})"),
        }
    }
}

/// A move: the motion direction and the plane orientation, degrees (the paper's `(delta,
/// phi)`, the diagrams' axes).
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Move {
    /// Motion direction, counter-clockwise from the plane, `0 < delta < 180`.
    pub delta: f64,
    /// Plane orientation, clockwise from `e1`.
    pub phi: f64,
}

/// A region with its label.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LabelledRegion {
    /// The outcome of every move inside.
    pub label: Label,
    /// Orientation phi at the end of the move (`xi_k` for an edge), degrees; `None` when the
    /// part rolls or wedges.
    pub final_phi: Option<f64>,
    /// The exact region.
    pub region: Region,
}

/// How a boundary is drawn (Figure 18, Figure 23).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryKind {
    /// Rotation turns away from it on both sides: single line.
    Divergent,
    /// A stable edge-flat line: double line.
    Convergent,
    /// The vertical end of a partially convergent edge (delta fixed during a move): dashed.
    Partial,
    /// A seek line: a stable squeeze grasp (Figure 42, heavy dashed).
    Seek,
    /// The edge of a (V-V) avoidance region (Figure 41).
    Avoidance,
    /// The outline of a region of a combined diagram (Figures 44-46, 58).
    Outline,
}

/// One drawn boundary segment, `[delta, phi]` end points with phi in `[0, 360]`.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Boundary {
    /// How to draw it.
    pub kind: BoundaryKind,
    /// Start.
    pub from: [f64; 2],
    /// End.
    pub to: [f64; 2],
}

impl Boundary {
    /// A segment with unwrapped phi, cut at the seam and wrapped into `[0, 360]`.
    pub fn wrapped(kind: BoundaryKind, from: [f64; 2], to: [f64; 2]) -> Vec<Boundary> {
        let mut out = Vec::new();
        Boundary::wrapped_into(kind, from, to, &mut out);
        out
    }

    /// [`Boundary::wrapped`], appended to `out` (no allocation per segment: diagrams add every
    /// outline segment of every region this way).
    pub fn wrapped_into(kind: BoundaryKind, from: [f64; 2], to: [f64; 2], out: &mut Vec<Boundary>) {
        if (from[0] - to[0]).abs() + (from[1] - to[1]).abs() <= ANGLE_TOL_DEG {
            return;
        }
        let (a, b) = if from[1] <= to[1] {
            (from, to)
        } else {
            (to, from)
        };
        let lerp = |s: f64| [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])];
        let mut piece = |s0: f64, s1: f64| {
            let (p, q) = (lerp(s0), lerp(s1));
            if (p[0] - q[0]).abs() + (p[1] - q[1]).abs() <= ANGLE_TOL_DEG {
                return;
            }
            let base = (0.5 * (p[1] + q[1]) / 360.0).floor() * 360.0;
            out.push(Boundary {
                kind,
                from: [p[0], p[1] - base],
                to: [q[0], q[1] - base],
            });
        };
        // Cut at every multiple of 360 strictly inside.
        let mut prev = 0.0;
        let mut k = (a[1] / 360.0).floor() + 1.0;
        while k * 360.0 < b[1] {
            let s = (k * 360.0 - a[1]) / (b[1] - a[1]);
            if s > 0.0 && s < 1.0 {
                piece(prev, s);
                prev = s;
            }
            k += 1.0;
        }
        piece(prev, 1.0);
    }
}

/// A computed diagram.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagram {
    /// What it describes.
    pub kind: DiagramKind,
    /// Friction angle used, degrees.
    pub alpha: f64,
    /// Labelled regions.
    pub regions: Vec<LabelledRegion>,
    /// Boundaries to draw.
    pub boundaries: Vec<Boundary>,
}

/// Where a move falls in a diagram.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Location {
    /// Strictly inside region `i` (more than [`ANGLE_TOL_DEG`] from its outline).
    Inside(usize),
    /// On a boundary, or in no region: no guaranteed outcome.
    Boundary,
    /// `delta` outside `(0, 180)`: not a valid move.
    Outside,
}

impl Diagram {
    /// Locate the move `(delta, phi)` (degrees; phi taken mod 360).
    pub fn locate(&self, delta: f64, phi: f64) -> Location {
        if delta <= 0.0 || delta >= 180.0 || delta.is_nan() || !phi.is_finite() {
            return Location::Outside;
        }
        let phi = norm360(phi);
        for (i, r) in self.regions.iter().enumerate() {
            if r.region.contains(delta, phi) {
                return Location::Inside(i);
            }
        }
        Location::Boundary
    }

    /// Max-norm distance in (delta, phi), degrees, from the move to the nearest boundary of the
    /// region holding it (0 on a boundary or outside).
    pub fn margin(&self, delta: f64, phi: f64) -> f64 {
        match self.locate(delta, phi) {
            Location::Inside(i) => self.regions[i].region.margin(delta, norm360(phi)),
            _ => 0.0,
        }
    }

    /// A diagram whose boundaries are its regions' outlines (combined diagrams).
    pub fn from_regions(
        kind: DiagramKind,
        alpha: f64,
        regions: Vec<LabelledRegion>,
        mut extra: Vec<Boundary>,
    ) -> Diagram {
        for r in &regions {
            for (a, b) in r.region.outline() {
                Boundary::wrapped_into(BoundaryKind::Outline, a, b, &mut extra);
            }
        }
        Diagram {
            kind,
            alpha,
            regions,
            boundaries: extra,
        }
    }

    /// Total area of regions with this label, square degrees.
    pub fn area_of(&self, label: Label) -> f64 {
        self.regions
            .iter()
            .filter(|r| r.label == label)
            .map(|r| r.region.area())
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapped_boundaries_split_at_the_seam() {
        let b = Boundary::wrapped(BoundaryKind::Divergent, [0.0, 350.0], [20.0, 370.0]);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].to, [10.0, 360.0]);
        assert_eq!(b[1].from, [10.0, 0.0]);
        let b = Boundary::wrapped(BoundaryKind::Partial, [5.0, -30.0], [5.0, -10.0]);
        assert_eq!(b[0].from, [5.0, 330.0]);
    }
}
