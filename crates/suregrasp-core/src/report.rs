//! The stable, documented JSON shapes of suregrasp's output (schema `suregrasp/1`).
//!
//! Everything a user reads carries the paper's 1-based labels (`e1`, `V1`) and the user's own
//! input vertex indices. The shapes are documented in the README ("JSON output"); a change to
//! them is a change of the schema version.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability, report::{DiagramReport, query}};
//! use suregrasp_core::{diagram::Move, motion::Motion};
//! let (p, _) = Part::new("sq", &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None, 0.25).unwrap();
//! let d = push_stability(&p);
//! let json = serde_json::to_value(DiagramReport::new(&p, &d)).unwrap();
//! assert_eq!(json["kind"], "push-stability");
//! let q = query(&p, &d, Motion::Push, Move { delta: 90.0, phi: 10.0 });
//! assert!(q.guaranteed);
//! assert_eq!(q.outcome.unwrap().plane1.unwrap().edge(), Some(1));
//! ```

use crate::diagram::{Boundary, Diagram, Label, Location, Move};
use crate::feature::Feature;
use crate::motion::Motion;
use crate::part::Part;
use serde::Serialize;

/// Schema tag written into every JSON document.
pub const SCHEMA: &str = "suregrasp/1";

/// A feature of the part: an edge or a vertex, with paper label and input indices.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum FeatureRef {
    /// Edge `e_k` (1-based) between input vertices `input[0]` and `input[1]`.
    Edge {
        /// 1-based edge label.
        edge: usize,
        /// Input indices of `V_k` and `V_{k+1}`.
        input: [usize; 2],
    },
    /// Vertex `V_k` (1-based) at input index `input`.
    Vertex {
        /// 1-based vertex label.
        vertex: usize,
        /// Input index.
        input: usize,
    },
}

impl FeatureRef {
    /// The edge's feature from a 0-based edge index.
    pub fn edge_of(part: &Part, edge: usize) -> FeatureRef {
        FeatureRef::Edge {
            edge: Part::edge_label(edge),
            input: part.edge_input(edge),
        }
    }
    /// The JSON form of a 0-based feature.
    pub fn of(part: &Part, f: Feature) -> FeatureRef {
        match f {
            Feature::Edge(k) => FeatureRef::edge_of(part, k),
            Feature::Vertex(i) => FeatureRef::Vertex {
                vertex: i + 1,
                input: part.input_index(i),
            },
        }
    }
    /// The 1-based edge label, if an edge.
    pub fn edge(&self) -> Option<usize> {
        match self {
            FeatureRef::Edge { edge, .. } => Some(*edge),
            FeatureRef::Vertex { .. } => None,
        }
    }
}

/// An edge of the renumbered part.
#[derive(Clone, Debug, Serialize)]
pub struct EdgeReport {
    /// 1-based label.
    pub edge: usize,
    /// Input indices of its ends (`V_k`, `V_{k+1}`).
    pub input: [usize; 2],
    /// Edge-angle xi, degrees.
    pub xi: f64,
    /// Length, input units.
    pub length: f64,
}

/// The renumbered part.
#[derive(Clone, Debug, Serialize)]
pub struct PartReport {
    /// Name from the part file.
    pub name: String,
    /// Vertices in the paper's order (`vertices[0]` is `V1`), input units.
    pub vertices: Vec<[f64; 2]>,
    /// Input index of each vertex, same order.
    pub input_index: Vec<usize>,
    /// Edges `e1..en`.
    pub edges: Vec<EdgeReport>,
    /// Centre of friction.
    pub cof: [f64; 2],
    /// Finger-part friction coefficient.
    pub mu: f64,
    /// Friction angle atan(mu), degrees.
    pub alpha_deg: f64,
}

impl PartReport {
    /// Describe `part`.
    pub fn new(part: &Part) -> PartReport {
        PartReport {
            name: part.name().to_string(),
            vertices: part.vertices().to_vec(),
            input_index: part.input_indices().to_vec(),
            edges: (0..part.len())
                .map(|k| EdgeReport {
                    edge: Part::edge_label(k),
                    input: part.edge_input(k),
                    xi: part.xi(k),
                    length: part.edge_length(k),
                })
                .collect(),
            cof: part.cof(),
            mu: part.mu(),
            alpha_deg: part.alpha(),
        }
    }
}

/// A region's label in JSON: `{"edge":k,"input":[i,j]}` or `{"rolls":true}`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum LabelReport {
    /// Settles on a feature.
    Feature(FeatureRef),
    /// Rolls forever.
    Rolls {
        /// Always true.
        rolls: bool,
    },
    /// A stable grasp: the features against plane #1 and plane #2.
    Grasp {
        /// Feature on plane #1.
        plane1: FeatureRef,
        /// Feature on plane #2.
        plane2: FeatureRef,
    },
    /// A (V-V) wedge with no edge flat (avoidance region).
    Wedged {
        /// Always true.
        wedged: bool,
        /// Vertex on plane #1.
        plane1: FeatureRef,
        /// Vertex on plane #2.
        plane2: FeatureRef,
    },
}

impl LabelReport {
    /// The JSON label of `label`.
    pub fn new(part: &Part, label: Label) -> LabelReport {
        match label {
            Label::Edge { edge } => LabelReport::Feature(FeatureRef::edge_of(part, edge)),
            Label::Rolls => LabelReport::Rolls { rolls: true },
            Label::Grasp { plane1, plane2 } => LabelReport::Grasp {
                plane1: FeatureRef::of(part, plane1),
                plane2: FeatureRef::of(part, plane2),
            },
            Label::Wedged { plane1, plane2 } => LabelReport::Wedged {
                wedged: true,
                plane1: FeatureRef::of(part, plane1),
                plane2: FeatureRef::of(part, plane2),
            },
        }
    }
}

/// One region in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct RegionReport {
    /// Outcome.
    pub label: LabelReport,
    /// Final phi (degrees), absent when the part rolls.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_phi: Option<f64>,
    /// Area, square degrees.
    pub area_deg2: f64,
    /// Outline polygons, `[delta, phi]` points, counter-clockwise, phi in `[0, 360]`: one per
    /// connected piece of the strip (a piece crossing `phi = 0` comes as two).
    pub polygons: Vec<Vec<[f64; 2]>>,
    /// Holes in those polygons, clockwise; absent when there are none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub holes: Vec<Vec<[f64; 2]>>,
}

/// A diagram in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct DiagramReport {
    /// Schema tag, [`SCHEMA`].
    pub schema: &'static str,
    /// Diagram kind, e.g. `push-stability`.
    pub kind: &'static str,
    /// The renumbered part.
    pub part: PartReport,
    /// Regions.
    pub regions: Vec<RegionReport>,
    /// Boundary segments to draw.
    pub boundaries: Vec<Boundary>,
}

impl DiagramReport {
    /// Describe `diagram` of `part`.
    pub fn new(part: &Part, diagram: &Diagram) -> DiagramReport {
        DiagramReport {
            schema: SCHEMA,
            kind: diagram.kind.name(),
            part: PartReport::new(part),
            regions: diagram
                .regions
                .iter()
                .map(|r| RegionReport {
                    label: LabelReport::new(part, r.label),
                    final_phi: r.final_phi,
                    area_deg2: r.region.area(),
                    polygons: r.region.polygons(),
                    holes: r.region.holes(),
                })
                .collect(),
            boundaries: diagram.boundaries.clone(),
        }
    }
}

/// The outcome of a guaranteed move.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OutcomeReport {
    /// Orientation phi at the end (degrees).
    pub final_phi: f64,
    /// Feature flat against plane #1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plane1: Option<FeatureRef>,
    /// Feature touching plane #2 (squeezing motions).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plane2: Option<FeatureRef>,
}

/// The answer to "what happens if I move like this?".
///
/// Only `plane1` is filled for a push; squeezing motions also carry `plane2`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QueryReport {
    /// `push`, `squeeze`, `offset`, `offset2` or `push-grasp`.
    pub motion: &'static str,
    /// Plane orientation, degrees.
    pub phi: f64,
    /// Motion direction, degrees.
    pub delta: f64,
    /// The outcome is certain (false on a boundary or for an invalid delta).
    pub guaranteed: bool,
    /// The part never settles (then `guaranteed` is true and `outcome` absent).
    pub rolls: bool,
    /// What the move achieves, when guaranteed and settling.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome: Option<OutcomeReport>,
    /// Max-norm distance (degrees) in (delta, phi) to the nearest boundary of the move's region.
    pub margin_deg: f64,
    /// Why the move is not guaranteed (absent when it is; [`crate::analysis::Analysis::query`]
    /// fills it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<WhyReport>,
    /// When not guaranteed: per reachable grasp, the nearest guaranteed move (absent when
    /// guaranteed or when the diagram has none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub nearest_guaranteed: Vec<NearestReport>,
}

/// One possible outcome of a move that is not guaranteed, in JSON.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PossibleReport {
    /// The outcome (`{"rolls": true}` for rolling, `{"wedged": true, ...}` for a wedge).
    pub label: LabelReport,
    /// The paper's name: `e2`, `(e1,V3)`, `rolls`.
    pub name: String,
    /// Final phi, degrees; absent when rolling or wedging.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_phi: Option<f64>,
    /// Under a friction interval: the lowest and highest coefficient it was seen at.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu: Option<[f64; 2]>,
    /// For `first_touch`: the plane touching first to reach it (1 or 2).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_plane: Option<u8>,
}

/// Why a move is not guaranteed, in JSON ([`crate::explain::Why`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WhyReport {
    /// `invalid_delta`, `wedges`, `delta_range`, `rectangle`, `on_boundary`, `first_touch`,
    /// `rolls`, `trajectory`, `friction`, `cof` or `no_region`.
    pub kind: crate::explain::WhyKind,
    /// For `on_boundary`: `divergent`, `partial`, `seek`, `avoidance`, `convergent` or
    /// `outline`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary: Option<crate::diagram::BoundaryKind>,
    /// The outcomes possible there.
    pub outcomes: Vec<PossibleReport>,
    /// The list may be incomplete (`rectangle`: the rectangle also meets moves with no
    /// guaranteed outcome; `trajectory`, `first_touch`: the push passes orientations outside
    /// every squeeze basin); absent when false.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub uncovered: bool,
    /// The reason in a sentence.
    pub sentence: String,
}

impl WhyReport {
    /// The JSON form of `w`.
    pub fn new(part: &Part, w: &crate::explain::Why) -> WhyReport {
        WhyReport {
            kind: w.kind,
            boundary: w.boundary,
            outcomes: w
                .outcomes
                .iter()
                .map(|p| PossibleReport {
                    label: LabelReport::new(part, p.label),
                    name: p.label.to_string(),
                    final_phi: p.final_phi,
                    mu: p.mu,
                    first_plane: p.first,
                })
                .collect(),
            uncovered: w.uncovered,
            sentence: w.sentence.clone(),
        }
    }
}

/// The nearest guaranteed move of one grasp, in JSON ([`crate::explain::Nearest`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NearestReport {
    /// The grasp (an edge for a push).
    pub label: LabelReport,
    /// Its paper name.
    pub name: String,
    /// Its final phi, degrees.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_phi: Option<f64>,
    /// The move's plane orientation, degrees in `[0, 360)`.
    pub phi: f64,
    /// The move's direction, degrees.
    pub delta: f64,
    /// Exact max-norm distance (degrees) from the asked move to the grasp's region.
    pub distance_deg: f64,
}

impl NearestReport {
    /// The JSON form of `n`.
    pub fn new(part: &Part, n: &crate::explain::Nearest) -> NearestReport {
        NearestReport {
            label: LabelReport::new(part, n.label),
            name: n.label.to_string(),
            final_phi: n.final_phi,
            phi: n.mv.phi,
            delta: n.mv.delta,
            distance_deg: n.distance_deg,
        }
    }
}

/// Answer a query for `motion` at `mv` on the diagram that describes it
/// ([`Motion::diagram_kind`]).
pub fn query(part: &Part, diagram: &Diagram, motion: Motion, mv: Move) -> QueryReport {
    let Move { delta, phi } = mv;
    let motion = motion.name();
    let mut q = QueryReport {
        motion,
        phi,
        delta,
        guaranteed: false,
        rolls: false,
        outcome: None,
        margin_deg: 0.0,
        why: None,
        nearest_guaranteed: Vec::new(),
    };
    if let Location::Inside(i) = diagram.locate(delta, phi) {
        let r = &diagram.regions[i];
        q.guaranteed = true;
        q.margin_deg = diagram.margin(delta, phi);
        match r.label {
            Label::Rolls => q.rolls = true,
            Label::Edge { edge } => {
                q.outcome = Some(OutcomeReport {
                    final_phi: r.final_phi.unwrap_or(f64::NAN),
                    plane1: Some(FeatureRef::edge_of(part, edge)),
                    plane2: None,
                })
            }
            Label::Grasp { plane1, plane2 } => {
                q.outcome = Some(OutcomeReport {
                    final_phi: r.final_phi.unwrap_or(f64::NAN),
                    plane1: Some(FeatureRef::of(part, plane1)),
                    plane2: Some(FeatureRef::of(part, plane2)),
                })
            }
            Label::Wedged { .. } => {
                // A certain (V-V) wedge is not a grasp: report it as not guaranteed.
                q.guaranteed = false;
                q.margin_deg = 0.0;
            }
        }
    }
    q
}

/// How much uncertainty a candidate's move tolerates ([`crate::plan::Candidate::tolerated`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ToleratedReport {
    /// +- degrees in delta.
    pub delta: f64,
    /// +- degrees in phi (gripper and part orientation together).
    pub phi: f64,
}

/// One ranked candidate of a plan in JSON.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CandidateReport {
    /// Its grasp type: `squeeze-grasp`, `offset-grasp`, `offset-grasp-plane2` or `push-grasp`.
    pub grasp_type: &'static str,
    /// 1-based rank within its grasp type.
    pub rank: usize,
    /// 1-based rank across all grasp types.
    pub overall_rank: usize,
    /// The final grasp.
    pub label: LabelReport,
    /// Plane #1 orientation at the end, degrees.
    pub final_phi: f64,
    /// Area of the (guaranteed) region of moves reaching it, square degrees.
    pub area_deg2: f64,
    /// The chosen move's plane orientation, degrees in `[0, 360)`.
    pub phi: f64,
    /// The chosen move's direction, degrees.
    pub delta: f64,
    /// The move's margin, degrees (under uncertainty: beyond the given bounds).
    pub margin_deg: f64,
    /// Wedging slack of the grasp, degrees ([`crate::decision::Quality::firmness_deg`]).
    pub firmness_deg: f64,
    /// COF placement over the grasped edge ([`crate::decision::Quality::balance`]).
    pub balance: f64,
    /// Only under uncertainty: what the move tolerates, the given bounds plus the margin.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerated: Option<ToleratedReport>,
}

impl CandidateReport {
    /// Describe candidate `c` of grasp type `grasp_type`; `u` when planned under uncertainty.
    pub fn new(
        part: &Part,
        grasp_type: &'static str,
        c: &crate::plan::Candidate,
        u: Option<&crate::uncertainty::Uncertainty>,
    ) -> CandidateReport {
        CandidateReport {
            grasp_type,
            rank: c.rank,
            overall_rank: c.overall_rank,
            label: LabelReport::new(part, c.label),
            final_phi: c.final_phi,
            area_deg2: c.area_deg2,
            phi: c.mv.phi,
            delta: c.mv.delta,
            margin_deg: c.margin_deg,
            firmness_deg: c.quality.firmness_deg,
            balance: c.quality.balance,
            tolerated: u.map(|u| {
                let [delta, phi] = c.tolerated(u);
                ToleratedReport { delta, phi }
            }),
        }
    }
}

/// The recommended candidate and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RecommendationReport {
    /// The candidate (its `overall_rank` is 1).
    #[serde(flatten)]
    pub candidate: CandidateReport,
    /// Why it ranks first, in words.
    pub why: String,
}

/// A plan in JSON (`"kind": "plan"`): the ranking of every grasp type's candidates and the
/// recommendation. The diagrams are separate documents ([`DiagramReport`]).
#[derive(Clone, Debug, Serialize)]
pub struct PlanReport {
    /// Schema tag, [`SCHEMA`].
    pub schema: &'static str,
    /// Always `plan`.
    pub kind: &'static str,
    /// The renumbered part.
    pub part: PartReport,
    /// The untouchable edges the plan avoids (`FEATURE` edges), possibly none.
    pub avoided_edges: Vec<FeatureRef>,
    /// Grasp types in the order planned, with how many candidates each has.
    pub grasp_types: Vec<GraspTypeCount>,
    /// Every candidate of every grasp type, best first.
    pub ranking: Vec<CandidateReport>,
    /// The first of `ranking` with the reason; `null` when there is no candidate.
    pub recommended: Option<RecommendationReport>,
    /// The part's rotations onto itself ([`PlanReport::with_symmetry`]); absent when not given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub symmetry: Option<SymmetryReport>,
    /// The ranking's candidates grouped by symmetry, in ranking order of each group's best
    /// member (one group per candidate without symmetry); absent when not given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub groups: Option<Vec<GroupReport>>,
}

/// A part's rotational symmetry in JSON.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SymmetryReport {
    /// The number of rotations onto itself, the identity included (1: none).
    pub order: usize,
    /// The turns, degrees counter-clockwise about the COF, the identity excluded.
    pub rotations_deg: Vec<f64>,
}

/// A group of candidates that are the same grasp up to the part's symmetry.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupReport {
    /// Their grasp type.
    pub grasp_type: &'static str,
    /// How many.
    pub count: usize,
    /// The members' `overall_rank`s, ascending (the first is the group's row).
    pub members: Vec<usize>,
    /// The members' final grasps, in the same order.
    pub labels: Vec<LabelReport>,
}

/// A grasp type of a plan and its number of candidates.
#[derive(Clone, Debug, Serialize)]
pub struct GraspTypeCount {
    /// Diagram kind name.
    pub kind: &'static str,
    /// Number of reachable final grasps (0: no guaranteed move).
    pub candidates: usize,
}

impl PlanReport {
    /// Describe plan `p` of `part`; `u` when it was planned under (non-exact) uncertainty.
    pub fn new(
        part: &Part,
        p: &crate::plan::Plan,
        u: Option<&crate::uncertainty::Uncertainty>,
    ) -> PlanReport {
        PlanReport {
            schema: SCHEMA,
            kind: "plan",
            part: PartReport::new(part),
            avoided_edges: p
                .avoided
                .iter()
                .map(|&k| FeatureRef::edge_of(part, k))
                .collect(),
            grasp_types: p
                .grasp_types
                .iter()
                .map(|g| GraspTypeCount {
                    kind: g.kind,
                    candidates: g.candidates.len(),
                })
                .collect(),
            ranking: p
                .ranked()
                .into_iter()
                .map(|(kind, c)| CandidateReport::new(part, kind, c, u))
                .collect(),
            recommended: p.recommended.as_ref().map(|r| RecommendationReport {
                candidate: CandidateReport::new(part, r.kind, &r.candidate, u),
                why: r.why.clone(),
            }),
            symmetry: None,
            groups: None,
        }
    }

    /// The same report with the part's symmetry and the ranking grouped by it.
    pub fn with_symmetry(
        mut self,
        part: &Part,
        sym: &crate::symmetry::Symmetry,
        p: &crate::plan::Plan,
    ) -> PlanReport {
        let ranked = p.ranked();
        self.symmetry = Some(SymmetryReport {
            order: sym.order(),
            rotations_deg: sym.rotations.iter().map(|r| r.angle_deg).collect(),
        });
        self.groups = Some(
            sym.groups(p)
                .into_iter()
                .map(|g| GroupReport {
                    grasp_type: g.grasp_type,
                    count: g.members.len(),
                    labels: g
                        .members
                        .iter()
                        .filter_map(|&r| ranked.get(r - 1))
                        .map(|(_, c)| LabelReport::new(part, c.label))
                        .collect(),
                    members: g.members,
                })
                .collect(),
        );
        self
    }
}

/// A label in the paper's names with the user's input indices, as the command line's text
/// prints it: `(e1,V3) [e1 = input 0-1, V3 = input 2]`, `e2 (input 1-2)`, `rolls`.
pub fn describe_label(part: &Part, label: Label) -> String {
    let f = |x: Feature| match FeatureRef::of(part, x) {
        FeatureRef::Edge { edge, input } => format!("e{edge} = input {}-{}", input[0], input[1]),
        FeatureRef::Vertex { vertex, input } => format!("V{vertex} = input {input}"),
    };
    match label {
        Label::Grasp { plane1, plane2 } => {
            format!("{label} [{}, {}]", f(plane1), f(plane2))
        }
        Label::Wedged { plane1, plane2 } => {
            format!("({plane1},{plane2}) [{}, {}]", f(plane1), f(plane2))
        }
        Label::Edge { edge } => describe_edges(part, &[edge]),
        Label::Rolls => label.to_string(),
    }
}

/// Edges (0-based) in the paper's names with their input indices: `e1 (input 0-1), e3 (input
/// 2-0)`.
pub fn describe_edges(part: &Part, edges: &[usize]) -> String {
    edges
        .iter()
        .map(|&k| {
            let [i, j] = part.edge_input(k);
            format!("{} (input {i}-{j})", Feature::Edge(k))
        })
        .collect::<Vec<_>>()
        .join(", ")
}
