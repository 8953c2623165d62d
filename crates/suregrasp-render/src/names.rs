//! The names drawn for regions and features: the paper's 1-based labels (`e2`, `V3`,
//! `(e1,V3)`, `wedged (V1,V2)`, `rolls`) and input indices. The one place that reads the
//! core's label types for text, so a change there is met here.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::grasp::squeeze_grasp(&tri));
//! assert!(svg.contains("data-label=\"(e1,V3)\"") && svg.contains("data-label=\"(V3,e1)\""));
//! ```

use suregrasp_core::diagram::{Label, LabelledRegion};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;

/// The part's name, or `part` when it has none.
pub(crate) fn part_name(part: &Part) -> &str {
    if part.name().is_empty() {
        "part"
    } else {
        part.name()
    }
}

pub(crate) fn label_name(label: Label) -> String {
    match label {
        Label::Edge { edge } => format!("e{}", Part::edge_label(edge)),
        Label::Rolls => "rolls".to_string(),
        Label::Grasp { plane1, plane2 } => {
            format!("({},{})", feature_name(plane1), feature_name(plane2))
        }
        Label::Wedged { plane1, plane2 } => {
            format!("wedged ({},{})", feature_name(plane1), feature_name(plane2))
        }
    }
}

/// `e1`, `V3`: the paper's 1-based names.
pub(crate) fn feature_name(f: Feature) -> String {
    match f {
        Feature::Edge(k) => format!("e{}", Part::edge_label(k)),
        Feature::Vertex(i) => format!("V{}", i + 1),
    }
}

/// `e2 (input 1-2)`: an edge's paper name and its ends' input indices, as the CLI prints it.
pub(crate) fn edge_with_input(part: &Part, k: usize) -> String {
    let [i, j] = part.edge_input(k);
    format!("e{} (input {i}-{j})", Part::edge_label(k))
}

/// Regions with less area than this (square degrees) are not drawn: no fill, no label, no
/// sketch of their grasp (the octagon's seek/avoidance basins are lines, of area 0).
pub(crate) const MIN_AREA_DEG2: f64 = 1e-9;

/// Whether a region is drawn: it has a polygon and area.
pub(crate) fn visible(r: &LabelledRegion) -> bool {
    r.region.area() > MIN_AREA_DEG2 && !r.region.polygons().is_empty()
}

/// The orientation a region's moves end in, degrees (`None` when the part rolls or wedges).
/// The one place that reads `LabelledRegion::final_phi`.
pub(crate) fn final_phi(r: &LabelledRegion) -> Option<f64> {
    r.final_phi.filter(|p| p.is_finite())
}
