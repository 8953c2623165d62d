//! Features of a part: its vertices and edges, in the paper's numbering (Section II,
//! "Notation", Figure 6).
//!
//! Internally 0-based (`Vertex(0)` is `V1`, `Edge(0)` is `e1`, the longest edge); displayed
//! 1-based, as the paper and every output name them. [`crate::report::FeatureRef`] adds the
//! user's input vertex indices.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::feature::Feature;
//! assert_eq!(Feature::Edge(0).to_string(), "e1");
//! assert_eq!(Feature::Vertex(2).to_string(), "V3");
//! ```

use serde::Serialize;

/// A feature of the part, 0-based in the paper's numbering.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Feature {
    /// Vertex `V_{i+1}`.
    Vertex(usize),
    /// Edge `e_{k+1}`.
    Edge(usize),
}

impl Feature {
    /// The 0-based edge index, if an edge.
    pub fn edge(self) -> Option<usize> {
        match self {
            Feature::Edge(k) => Some(k),
            Feature::Vertex(_) => None,
        }
    }
}

impl std::fmt::Display for Feature {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Feature::Vertex(i) => write!(f, "V{}", i + 1),
            Feature::Edge(k) => write!(f, "e{}", k + 1),
        }
    }
}
