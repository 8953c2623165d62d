//! A part's rotational symmetry, and the grasps of a plan that are the same up to it.
//!
//! A rotation of the plane maps the analysis onto itself when it maps the outline and the
//! centre of friction onto themselves (friction is uniform, so nothing else enters the
//! physics), and the untouchable edges and the COF region as well. Such a rotation fixes the
//! COF, so it is a turn about the COF taking vertex `V_i` to `V_{i+s}` for one shift `s`;
//! every edge `e_k` then goes to `e_{k+s}`, every plane orientation `phi` to
//! `phi + (xi_{k+s} - xi_k)` (the same for every `k`), and every diagram region of a grasp to
//! the region of the mapped grasp, with the same margin, firmness and balance: the two grasps
//! are one grasp for a user. Detected exactly up to [`SYMMETRY_REL_TOL`] (relative to `e1`'s
//! length): a shift is a symmetry when every rotated vertex lands that close to its image.
//!
//! **Mirrors are not used.** A mirror maps the outline of a symmetric part onto itself too, but
//! it reverses the sense of phi and of delta (a clockwise turn becomes counter-clockwise; the
//! mirrored move is `(180 - delta, -phi)` about the axis): the mirrored grasp is reached by a
//! different motion and is a different entry of the diagram, not a relabelling of the same
//! one, so the ranking keeps mirror images as separate rows.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, symmetry::Symmetry, analysis::Spec};
//! let (sq, _) = Part::new("square", &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None, 0.25).unwrap();
//! let s = Symmetry::of(&sq, &Spec::nominal(&sq));
//! assert_eq!(s.order(), 4); // turns by 0, 90, 180, 270 degrees
//! let (tri, _) = Part::new("tri", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], None, 0.25).unwrap();
//! assert_eq!(Symmetry::of(&tri, &Spec::nominal(&tri)).order(), 1);
//! ```

use crate::analysis::Spec;
use crate::cof::CofRegion;
use crate::diagram::Label;
use crate::feature::Feature;
use crate::numeric::{norm180, norm360, SYMMETRY_REL_TOL};
use crate::part::Part;
use crate::plan::Plan;
use serde::Serialize;

/// One rotation of the part onto itself (not the identity).
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Rotation {
    /// `V_i` goes to `V_{i+shift}`, `e_k` to `e_{k+shift}` (0-based, mod n).
    pub shift: usize,
    /// The turn, degrees counter-clockwise about the COF, in `(0, 360)`.
    pub angle_deg: f64,
    /// What it adds to a plane orientation phi: `xi_{k+shift} - xi_k`, in `[0, 360)`.
    pub phi_shift_deg: f64,
}

/// The rotations of a part (with its spec) onto itself.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Symmetry {
    /// Every rotation but the identity, by shift.
    pub rotations: Vec<Rotation>,
    /// The number of edges.
    #[serde(skip)]
    n: usize,
}

impl Symmetry {
    /// The rotations of `part` about its COF that map its outline onto itself, and the spec's
    /// untouchable edges and COF region too.
    pub fn of(part: &Part, spec: &Spec) -> Symmetry {
        let n = part.len();
        let c = part.cof();
        let tol = SYMMETRY_REL_TOL * part.scale();
        let v = part.vertices();
        let rel = |p: [f64; 2]| [p[0] - c[0], p[1] - c[1]];
        let rotate = |p: [f64; 2], t: f64| {
            let (s, co) = t.to_radians().sin_cos();
            [co * p[0] - s * p[1], s * p[0] + co * p[1]]
        };
        let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs().max((a[1] - b[1]).abs()) <= tol;
        let heading = |p: [f64; 2]| p[1].atan2(p[0]).to_degrees();
        let mut avoid = spec.avoid.clone();
        avoid.sort_unstable();
        avoid.dedup();
        let mut rotations = Vec::new();
        for s in 1..n {
            let angle = norm360(heading(rel(v[s])) - heading(rel(v[0])));
            let outline = (0..n).all(|i| close(rotate(rel(v[i]), angle), rel(v[(i + s) % n])));
            if !outline {
                continue;
            }
            let mut mapped: Vec<usize> = avoid.iter().map(|&k| (k + s) % n).collect();
            mapped.sort_unstable();
            if mapped != avoid {
                continue;
            }
            let cof_ok = match &spec.cof {
                CofRegion::Point => true,
                CofRegion::Disk { center, .. } => close(rotate(rel(*center), angle), rel(*center)),
                CofRegion::Polygon { vertices } => vertices.iter().all(|&p| {
                    let q = rotate(rel(p), angle);
                    vertices.iter().any(|&r| close(q, rel(r)))
                }),
            };
            if !cof_ok {
                continue;
            }
            rotations.push(Rotation {
                shift: s,
                angle_deg: angle,
                phi_shift_deg: norm360(part.xi(s % n) - part.xi(0)),
            });
        }
        Symmetry { rotations, n }
    }

    /// The order of the rotation group (1: no symmetry).
    pub fn order(&self) -> usize {
        self.rotations.len() + 1
    }

    /// `label` under rotation `r`.
    pub fn map_label(&self, r: &Rotation, label: Label) -> Label {
        let n = self.n;
        let f = |x: Feature| match x {
            Feature::Edge(k) => Feature::Edge((k + r.shift) % n),
            Feature::Vertex(i) => Feature::Vertex((i + r.shift) % n),
        };
        match label {
            Label::Edge { edge } => Label::Edge {
                edge: (edge + r.shift) % n,
            },
            Label::Rolls => Label::Rolls,
            Label::Grasp { plane1, plane2 } => Label::Grasp {
                plane1: f(plane1),
                plane2: f(plane2),
            },
            Label::Wedged { plane1, plane2 } => Label::Wedged {
                plane1: f(plane1),
                plane2: f(plane2),
            },
        }
    }

    /// `true` when a rotation takes the grasp `(a, phi_a)` (label, final phi) to `(b, phi_b)`.
    pub fn same_grasp(&self, a: (Label, f64), b: (Label, f64)) -> bool {
        if a == b {
            return true;
        }
        self.rotations.iter().any(|r| {
            self.map_label(r, a.0) == b.0 && norm180(a.1 + r.phi_shift_deg - b.1).abs() <= 1e-6
        })
    }

    /// The plan's candidates grouped by symmetry: per group the grasp type and the members'
    /// overall ranks (ascending), groups in the order of their best member. Without symmetry
    /// every candidate is its own group.
    pub fn groups(&self, plan: &Plan) -> Vec<Group> {
        let mut groups: Vec<Group> = Vec::new();
        for (kind, c) in plan.ranked() {
            let key = (c.label, c.final_phi);
            let found = groups
                .iter_mut()
                .find(|g| g.grasp_type == kind && self.same_grasp((g.label, g.final_phi), key));
            match found {
                Some(g) => g.members.push(c.overall_rank),
                None => groups.push(Group {
                    grasp_type: kind,
                    label: c.label,
                    final_phi: c.final_phi,
                    members: vec![c.overall_rank],
                }),
            }
        }
        groups
    }
}

/// Candidates of one grasp type that are the same grasp up to the part's symmetry.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Group {
    /// The grasp type (diagram kind name).
    pub grasp_type: &'static str,
    /// The best member's final grasp.
    pub label: Label,
    /// The best member's final phi.
    pub final_phi: f64,
    /// Overall ranks of the members, ascending (the first is the group's row).
    pub members: Vec<usize>,
}
