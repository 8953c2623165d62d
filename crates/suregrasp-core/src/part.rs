//! The part: a convex polygon with a centre of friction (COF) and a finger-part friction
//! coefficient, renumbered to the paper's convention (Section II, "Notation", Figure 6).
//!
//! (Over 600 lines: the part's construction is one pipeline of checks, each with its error and
//! the field it blames; the self-crossing sweep and the tests are already apart, in
//! `part/crossing.rs` and `part/tests.rs`.)
//!
//! * Vertices counter-clockwise; edge `e_i` runs from `V_i` to `V_{i+1}` (so `V_i` is the
//!   clockwise end of `e_i`); `e_1` is the longest edge (ties: the edge whose start vertex has
//!   the lowest input index).
//! * The edge-angle `xi_i` is measured clockwise from the vector of `e_1` to the vector of `e_i`;
//!   `xi_1 = 0` and the values decrease with `i` (mod 360): `xi_2 = 360 - ext_2`, and so on.
//! * A non-convex outline is replaced by its convex hull (infinite fingers only see the hull,
//!   Section II "Assumptions" (1)); collinear and repeated vertices are dropped. Every vertex keeps
//!   the index it had in the user's input ([`Part::input_index`]).
//!
//! Internally vertices and edges are 0-based (`vertices()[0]` is `V_1`, edge 0 is `e_1`); the
//! paper's 1-based labels appear only at the interface ([`Part::edge_label`]).
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::part::Part;
//! // A clockwise 2:1 rectangle whose longest edge is not first in the input.
//! let (part, warnings) = Part::new("rect", &[[0.0, 0.0], [0.0, 1.0], [2.0, 1.0], [2.0, 0.0]], None, 0.3).unwrap();
//! assert!(warnings.is_empty());
//! assert_eq!(part.len(), 4);
//! assert_eq!(part.edge_length(0), 2.0); // e1 is a long edge
//! assert_eq!(part.xi(0), 0.0);
//! assert!((part.xi(1) - 270.0).abs() < 1e-12); // e2 turns 90 degrees counter-clockwise
//! assert_eq!(part.cof(), [1.0, 0.5]);
//! ```

use crate::numeric::{
    cross3, cw_angle, friction_angle, orient, Orientation, BOUNDARY_REL_TOL, COLLINEAR_SIN_TOL,
    DUPLICATE_REL_TOL, LENGTH_TIE_REL_TOL,
};
use serde::Serialize;

mod crossing;
use crossing::self_crossing;

/// The largest coordinate magnitude accepted. Areas and centroids use squares and cubes of
/// lengths, and the exact predicates split products further: beyond this they overflow a
/// 64-bit float (1e308) and the outline would be judged on infinities. (A limit on the input,
/// not a tolerance, so it lives here rather than in `numeric`.)
pub const MAX_COORD: f64 = 1e100;
/// The smallest outline accepted (bounding-box diagonal): below it cubes of lengths underflow.
pub const MIN_SIZE: f64 = 1e-100;
/// Fewer significant digits than this for the outline's shape (its size against the spacing
/// of 64-bit floats at its largest coordinate) get a [`PartWarning::Imprecise`].
pub const MIN_DIGITS: f64 = 6.0;

/// Why a part description was rejected. Each variant names the field at fault
/// ([`PartError::field`]); the `Display` text is the message shown to users.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PartError {
    /// A coordinate is NaN or infinite.
    #[error("vertex {index} has a non-finite coordinate ({x}, {y})")]
    NonFiniteVertex { index: usize, x: f64, y: f64 },
    /// Fewer than three distinct points.
    #[error("needs at least 3 distinct points, found {distinct}")]
    TooFewPoints { distinct: usize },
    /// All points on one line.
    #[error("the outline has zero area (all points are collinear)")]
    ZeroArea,
    /// The COF has a non-finite coordinate.
    #[error("the COF ({x}, {y}) has a non-finite coordinate")]
    NonFiniteCof { x: f64, y: f64 },
    /// The COF lies outside the convex hull.
    #[error("the COF ({x}, {y}) lies outside the part's convex hull")]
    CofOutside { x: f64, y: f64 },
    /// The COF lies on the hull's boundary (the analysis needs it strictly inside).
    #[error("the COF ({x}, {y}) lies on the boundary of the part (edge between input vertices {i} and {j}); it must be strictly inside")]
    CofOnBoundary { x: f64, y: f64, i: usize, j: usize },
    /// mu is negative or not finite.
    #[error("the friction coefficient must be a finite number >= 0, got {mu}")]
    BadMu { mu: f64 },
    /// A coordinate beyond [`MAX_COORD`].
    #[error("vertex {index} ({}, {}) is too large to compute with: coordinates must lie within +-1e100 (squares and cubes of lengths would overflow a 64-bit float); scale the outline down, any unit will do", show(*x), show(*y))]
    CoordinateTooLarge { index: usize, x: f64, y: f64 },
    /// The outline spans less than [`MIN_SIZE`].
    #[error("the outline is too small to compute with: it spans {}, below 1e-100 (squares and cubes of its lengths would underflow a 64-bit float); scale it up, any unit will do", show(*size))]
    TooSmall { size: f64 },
    /// Too few distinct points, zero area or a default COF on the boundary, because the
    /// coordinates are too large for the outline's size (see [`PartWarning::Imprecise`]).
    #[error("at coordinates up to {} a 64-bit float keeps only about {digits:.1} significant digits of an outline {} across, too few to compute with ({found}); subtract a reference point (e.g. the first vertex) from every vertex", show(*max_abs), show(*size))]
    ShapeLost {
        max_abs: f64,
        size: f64,
        digits: f64,
        found: String,
    },
    /// No COF was given and the default (the area centroid) is on the hull's boundary: the
    /// outline's fault, not the COF's.
    #[error("no \"cof\" was given, and the default, the area centroid ({}, {}), lies on the boundary of the convex hull (edge between input vertices {i} and {j}): {why}; check the vertices or give a \"cof\"", show(*x), show(*y))]
    DefaultCofOnBoundary {
        x: f64,
        y: f64,
        i: usize,
        j: usize,
        why: String,
    },
    /// No COF was given and the default fell outside the hull: `why` (the outline crosses
    /// itself, or rounding on a sliver).
    #[error("no \"cof\" was given, and the default, the area centroid ({}, {}), falls outside the convex hull: {why}; check the vertices or give a \"cof\"", show(*x), show(*y))]
    DefaultCofOutside { x: f64, y: f64, why: String },
}

impl PartError {
    /// The part-file field this error is about: `"vertices"`, `"cof"` or `"mu"`.
    pub fn field(&self) -> &'static str {
        match self {
            PartError::NonFiniteVertex { .. }
            | PartError::TooFewPoints { .. }
            | PartError::ZeroArea
            | PartError::CoordinateTooLarge { .. }
            | PartError::TooSmall { .. }
            | PartError::ShapeLost { .. }
            | PartError::DefaultCofOnBoundary { .. }
            | PartError::DefaultCofOutside { .. } => "vertices",
            PartError::NonFiniteCof { .. }
            | PartError::CofOutside { .. }
            | PartError::CofOnBoundary { .. } => "cof",
            PartError::BadMu { .. } => "mu",
        }
    }
}

/// Something about the input that was accepted but changed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PartWarning {
    /// The outline was not convex; these input vertices lie inside the hull and were dropped.
    NotConvex { dropped: Vec<usize> },
    /// Input vertices that repeat an earlier point or lie on a straight edge; dropped.
    Redundant { dropped: Vec<usize> },
    /// The outline crosses or touches itself (these two input edges, by the input indices of
    /// their ends): its convex hull is used. When no COF was given, `default_cof` is the
    /// default all the same, the centroid of the outline's signed area, which weighs its loops
    /// against each other (kept, so that every outline accepted before is read the same).
    SelfIntersecting {
        edges: [[usize; 2]; 2],
        default_cof: Option<[f64; 2]>,
    },
    /// The coordinates are so large for the outline's size that fewer than [`MIN_DIGITS`]
    /// significant digits describe its shape.
    Imprecise {
        max_abs: f64,
        size: f64,
        digits: f64,
    },
}

impl std::fmt::Display for PartWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PartWarning::NotConvex { dropped } => write!(
                f,
                "the outline is not convex: using its convex hull (fingers of infinite extent only touch the hull); input vertices {dropped:?} are inside it"
            ),
            PartWarning::Redundant { dropped } => write!(
                f,
                "input vertices {dropped:?} repeat a point or lie on a straight edge and were dropped"
            ),
            PartWarning::SelfIntersecting { edges: [a, b], default_cof } => {
                write!(
                    f,
                    "the outline crosses itself (input edges {}-{} and {}-{} meet): using its convex hull (fingers of infinite extent only touch the hull)",
                    a[0], a[1], b[0], b[1]
                )?;
                match default_cof {
                    Some(c) => write!(
                        f,
                        "; the default COF, the centroid of the outline's signed area, is ({}, {}), which weighs its loops against each other: give \"cof\" if the part's weight lies elsewhere",
                        show(c[0]),
                        show(c[1])
                    ),
                    None => Ok(()),
                }
            }
            PartWarning::Imprecise { max_abs, size, digits } => write!(
                f,
                "the coordinates reach {} for an outline {} across: a 64-bit float keeps only about {digits:.1} significant digits of its shape (fewer than 6), so results may be off; subtract a reference point (e.g. the first vertex) from every vertex",
                show(*max_abs),
                show(*size)
            ),
        }
    }
}

/// A convex part in the paper's numbering.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    name: String,
    vertices: Vec<[f64; 2]>,
    input_index: Vec<usize>,
    xi: Vec<f64>,
    cof: [f64; 2],
    mu: f64,
}

impl Part {
    /// Build a part from the user's outline (either winding), an optional COF (default: the area
    /// centroid of the outline as given) and the finger-part friction coefficient `mu`.
    ///
    /// Returns the part and the warnings about what was changed (hull, dropped vertices).
    pub fn new(
        name: &str,
        outline: &[[f64; 2]],
        cof: Option<[f64; 2]>,
        mu: f64,
    ) -> Result<(Part, Vec<PartWarning>), PartError> {
        for (index, p) in outline.iter().enumerate() {
            if !p[0].is_finite() || !p[1].is_finite() {
                return Err(PartError::NonFiniteVertex {
                    index,
                    x: p[0],
                    y: p[1],
                });
            }
        }
        for (index, p) in outline.iter().enumerate() {
            if p[0].abs() > MAX_COORD || p[1].abs() > MAX_COORD {
                return Err(PartError::CoordinateTooLarge {
                    index,
                    x: p[0],
                    y: p[1],
                });
            }
        }
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(PartError::BadMu { mu });
        }
        if let Some(c) = cof {
            if !c[0].is_finite() || !c[1].is_finite() {
                return Err(PartError::NonFiniteCof { x: c[0], y: c[1] });
            }
        }
        let diameter = bbox_diagonal(outline);
        if diameter > 0.0 && diameter < MIN_SIZE {
            return Err(PartError::TooSmall { size: diameter });
        }
        // How many significant digits the outline's shape keeps: its size against the spacing
        // of floats at its largest coordinate (at most max_abs * EPSILON).
        let max_abs = outline
            .iter()
            .flat_map(|p| [p[0].abs(), p[1].abs()])
            .fold(0.0, f64::max);
        let digits = if diameter > 0.0 {
            (diameter / (max_abs * f64::EPSILON)).log10()
        } else {
            f64::INFINITY
        };
        let imprecise = digits < MIN_DIGITS;
        // Too few points, no area or a centroid on an edge at such a precision is the
        // coordinates' magnitude at fault.
        let lost = |e: PartError| {
            if imprecise {
                PartError::ShapeLost {
                    max_abs,
                    size: diameter,
                    digits: digits.max(0.0),
                    found: e.to_string(),
                }
            } else {
                e
            }
        };
        // Repeated points: keep the first occurrence. A grid of cell size tol*diameter finds
        // near neighbours in linear time (only the 3x3 neighbouring cells can hold one).
        let cell = (DUPLICATE_REL_TOL * diameter).max(f64::MIN_POSITIVE);
        let key = |p: [f64; 2]| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
        let mut grid: std::collections::HashMap<(i64, i64), Vec<usize>> =
            std::collections::HashMap::new();
        let mut distinct: Vec<usize> = Vec::new();
        let mut redundant = Vec::new();
        for (i, p) in outline.iter().enumerate() {
            let (kx, ky) = key(*p);
            let dup = (-1..=1).any(|dx| {
                (-1..=1).any(|dy| {
                    // (Saturating: a key cast from a huge quotient saturates at the i64 range.)
                    grid.get(&(kx.saturating_add(dx), ky.saturating_add(dy)))
                        .is_some_and(|v| {
                            v.iter()
                                .any(|&j| dist(outline[j], *p) <= DUPLICATE_REL_TOL * diameter)
                        })
                })
            });
            if dup {
                redundant.push(i);
            } else {
                distinct.push(i);
                grid.entry((kx, ky)).or_default().push(i);
            }
        }
        if distinct.len() < 3 {
            return Err(lost(PartError::TooFewPoints {
                distinct: distinct.len(),
            }));
        }
        let hull = convex_hull(outline, &distinct);
        if hull.len() < 3 {
            return Err(lost(PartError::ZeroArea));
        }
        // Drop nearly-collinear hull vertices (the exact hull already dropped exact ones).
        let hull = drop_collinear(outline, hull);
        if hull.len() < 3 {
            return Err(lost(PartError::ZeroArea));
        }
        let on_hull: std::collections::HashSet<usize> = hull.iter().copied().collect();
        let mut inside = Vec::new();
        for &i in &distinct {
            if !on_hull.contains(&i) {
                // Inside the hull strictly, or on a hull edge (collinear: redundant).
                if point_strictly_inside(outline, &hull, outline[i], diameter) {
                    inside.push(i);
                } else {
                    redundant.push(i);
                }
            }
        }
        redundant.sort_unstable();
        let mut warnings = Vec::new();
        if !inside.is_empty() {
            warnings.push(PartWarning::NotConvex { dropped: inside });
        }
        if !redundant.is_empty() {
            warnings.push(PartWarning::Redundant { dropped: redundant });
        }
        if imprecise {
            warnings.push(PartWarning::Imprecise {
                max_abs,
                size: diameter,
                digits,
            });
        }
        let given = cof.is_some();
        let cof = match cof {
            Some(c) => c,
            None => area_centroid(outline).unwrap_or_else(|| area_centroid_of(outline, &hull)),
        };
        // A crossing outline is warned about before any error below, so that a default COF
        // falling outside can say why.
        let mut crossed = None;
        if let Some(edges) = self_crossing(outline) {
            let w = PartWarning::SelfIntersecting {
                edges,
                default_cof: (!given).then_some(cof),
            };
            let [a, b] = edges;
            crossed = Some(format!(
                "the outline crosses itself (input edges {}-{} and {}-{} meet), and the centroid of its signed area weighs its loops against each other",
                a[0], a[1], b[0], b[1]
            ));
            warnings.push(w);
        }
        // COF strictly inside. A COF beyond the outline's box is outside (and would overflow
        // the products below when far out).
        let outside = || {
            if given {
                PartError::CofOutside {
                    x: cof[0],
                    y: cof[1],
                }
            } else {
                lost(PartError::DefaultCofOutside {
                    x: cof[0],
                    y: cof[1],
                    why: crossed
                        .clone()
                        .unwrap_or_else(|| "rounding on a very thin outline".into()),
                })
            }
        };
        let (lo, hi) = bbox(outline);
        if cof[0] < lo[0] || cof[0] > hi[0] || cof[1] < lo[1] || cof[1] > hi[1] {
            return Err(outside());
        }
        let n = hull.len();
        for k in 0..n {
            let a = outline[hull[k]];
            let b = outline[hull[(k + 1) % n]];
            match orient(a, b, cof) {
                Orientation::Clockwise => return Err(outside()),
                _ => {
                    let d = cross3(a, b, cof) / dist(a, b);
                    if d <= BOUNDARY_REL_TOL * diameter {
                        let (x, y, i, j) = (cof[0], cof[1], hull[k], hull[(k + 1) % n]);
                        return Err(if given {
                            PartError::CofOnBoundary { x, y, i, j }
                        } else {
                            lost(PartError::DefaultCofOnBoundary {
                                x,
                                y,
                                i,
                                j,
                                why: crossed.clone().unwrap_or_else(|| {
                                    "the outline is too thin for a centre strictly inside".into()
                                }),
                            })
                        });
                    }
                }
            }
        }
        // Renumber: e1 = longest edge, ties to the lowest input index of its start vertex.
        let len = |k: usize| dist(outline[hull[k]], outline[hull[(k + 1) % n]]);
        let mut best = 0;
        for k in 1..n {
            let (lk, lb) = (len(k), len(best));
            // Lengths equal up to rounding are a tie (a regular polygon's e1 is then the edge
            // starting at the lowest input index, not whichever rounding made longest).
            let tie = (lk - lb).abs() <= LENGTH_TIE_REL_TOL * lb;
            if (lk > lb && !tie) || (tie && hull[k] < hull[best]) {
                best = k;
            }
        }
        let input_index: Vec<usize> = (0..n).map(|k| hull[(best + k) % n]).collect();
        let vertices: Vec<[f64; 2]> = input_index.iter().map(|&i| outline[i]).collect();
        let e1 = sub(vertices[1], vertices[0]);
        let xi = (0..n)
            .map(|k| cw_angle(e1, sub(vertices[(k + 1) % n], vertices[k])))
            .collect();
        Ok((
            Part {
                name: name.to_string(),
                vertices,
                input_index,
                xi,
                cof,
                mu,
            },
            warnings,
        ))
    }

    /// The same part with another friction coefficient.
    pub fn with_mu(&self, mu: f64) -> Result<Part, PartError> {
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(PartError::BadMu { mu });
        }
        Ok(Part { mu, ..self.clone() })
    }

    /// The same part with its COF at `cof` (numbering and input indices unchanged).
    ///
    /// # Errors
    ///
    /// As [`Part::new`] for a COF outside the part or on its boundary.
    pub fn with_cof(&self, cof: [f64; 2]) -> Result<Part, PartError> {
        Part::new(&self.name, &self.vertices, Some(cof), self.mu)?;
        Ok(Part {
            cof,
            ..self.clone()
        })
    }

    /// The part's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Number of vertices (= number of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }
    /// Always false: a part has at least three vertices.
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Vertices in the paper's order: `vertices()[i]` is `V_{i+1}`.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }
    /// Vertex `i` (0-based), wrapping.
    pub fn vertex(&self, i: usize) -> [f64; 2] {
        self.vertices[i % self.vertices.len()]
    }
    /// The user's input index of vertex `i` (0-based, i.e. `V_{i+1}`).
    pub fn input_index(&self, i: usize) -> usize {
        self.input_index[i % self.input_index.len()]
    }
    /// All input indices, in the paper's order.
    pub fn input_indices(&self) -> &[usize] {
        &self.input_index
    }
    /// Edge-angle `xi` of edge `k` (0-based: `xi(0)` is `xi_1 = 0`), degrees in `[0, 360)`.
    pub fn xi(&self, k: usize) -> f64 {
        self.xi[k % self.xi.len()]
    }
    /// Length of edge `k` (0-based).
    pub fn edge_length(&self, k: usize) -> f64 {
        dist(self.vertex(k), self.vertex(k + 1))
    }
    /// Input indices `[i, j]` of the ends of edge `k` (0-based): `V_k` then `V_{k+1}`.
    pub fn edge_input(&self, k: usize) -> [usize; 2] {
        [self.input_index(k), self.input_index(k + 1)]
    }
    /// The paper's 1-based label of edge `k`: `e_{k+1}`.
    pub fn edge_label(k: usize) -> usize {
        k + 1
    }
    /// Centre of friction.
    pub fn cof(&self) -> [f64; 2] {
        self.cof
    }
    /// Finger-part friction coefficient.
    pub fn mu(&self) -> f64 {
        self.mu
    }
    /// Friction angle alpha = atan(mu), degrees.
    pub fn alpha(&self) -> f64 {
        friction_angle(self.mu)
    }
    /// Length of the longest edge, e1 (the part's scale).
    pub fn scale(&self) -> f64 {
        self.edge_length(0)
    }
    /// Area of the (convex) part.
    pub fn area(&self) -> f64 {
        let n = self.len();
        (0..n)
            .map(|i| cross3([0.0, 0.0], self.vertex(i), self.vertex(i + 1)))
            .sum::<f64>()
            / 2.0
    }
}

/// A number for messages: as Rust prints it between 1e-3 and 1e9, else in exponent form
/// (`1e308`, not 309 digits).
fn show(v: f64) -> String {
    if v == 0.0 || (1e-3..1e9).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The corners `(min, max)` of the points' bounding box.
fn bbox(pts: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn bbox_diagonal(pts: &[[f64; 2]]) -> f64 {
    if pts.is_empty() {
        return 0.0;
    }
    let (lo, hi) = bbox(pts);
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

/// Andrew's monotone chain over the given indices, with the exact orientation predicate:
/// counter-clockwise, exactly-collinear points dropped. Written here (not taken from `geo`)
/// because we must keep each hull vertex's input index.
pub(crate) fn convex_hull(pts: &[[f64; 2]], idx: &[usize]) -> Vec<usize> {
    let mut order: Vec<usize> = idx.to_vec();
    order.sort_by(|&a, &b| {
        pts[a][0]
            .total_cmp(&pts[b][0])
            .then(pts[a][1].total_cmp(&pts[b][1]))
    });
    let mut hull: Vec<usize> = Vec::with_capacity(order.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &usize>> = if pass == 0 {
            Box::new(order.iter())
        } else {
            Box::new(order.iter().rev())
        };
        for &i in iter {
            while hull.len() >= start + 2 {
                let a = pts[hull[hull.len() - 2]];
                let b = pts[hull[hull.len() - 1]];
                if orient(a, b, pts[i]) == Orientation::CounterClockwise {
                    break;
                }
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
    }
    hull
}

fn drop_collinear(pts: &[[f64; 2]], mut hull: Vec<usize>) -> Vec<usize> {
    // One linear pass per round, each vertex judged against the last kept one and its next
    // neighbour; rounds repeat until nothing changes (almost always one round).
    loop {
        let n = hull.len();
        if n < 3 {
            return hull;
        }
        let mut kept: Vec<usize> = Vec::with_capacity(n);
        for k in 0..n {
            let a = pts[*kept.last().unwrap_or(&hull[n - 1])];
            let b = pts[hull[k]];
            let c = pts[hull[(k + 1) % n]];
            let s = cross3(a, b, c) / (dist(a, b) * dist(b, c));
            if s.abs() >= COLLINEAR_SIN_TOL {
                kept.push(hull[k]);
            }
        }
        if kept.len() == n {
            return hull;
        }
        hull = kept;
    }
}

fn point_strictly_inside(pts: &[[f64; 2]], hull: &[usize], p: [f64; 2], diameter: f64) -> bool {
    let n = hull.len();
    (0..n).all(|k| {
        let a = pts[hull[k]];
        let b = pts[hull[(k + 1) % n]];
        cross3(a, b, p) / dist(a, b) > DUPLICATE_REL_TOL * diameter
    })
}

/// Area centroid of the outline as given (shoelace); `None` if its signed area is ~0 (e.g. a
/// self-overlapping outline).
fn area_centroid(pts: &[[f64; 2]]) -> Option<[f64; 2]> {
    let n = pts.len();
    let o = pts[0];
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let p = sub(pts[i], o);
        let q = sub(pts[(i + 1) % n], o);
        let c = p[0] * q[1] - q[0] * p[1];
        a += c;
        cx += (p[0] + q[0]) * c;
        cy += (p[1] + q[1]) * c;
    }
    let scale = bbox_diagonal(pts);
    if a.abs() <= 1e-12 * scale * scale {
        return None;
    }
    Some([o[0] + cx / (3.0 * a), o[1] + cy / (3.0 * a)])
}

fn area_centroid_of(pts: &[[f64; 2]], hull: &[usize]) -> [f64; 2] {
    let h: Vec<[f64; 2]> = hull.iter().map(|&i| pts[i]).collect();
    area_centroid(&h).expect("a hull with >= 3 non-collinear vertices has area")
}

#[cfg(test)]
mod tests;
