//! SVG rendering of suregrasp diagrams in the style of Brost 1985's figures.
//!
//! (Placeholder API: being implemented.)

use suregrasp_core::{diagram::Diagram, part::Part};

/// Render `diagram` of `part` as a standalone SVG document: the diagram in the paper's axes
/// (delta 0-180 across, phi 0-360 up) with the part drawn beside it.
pub fn diagram_svg(part: &Part, diagram: &Diagram) -> String {
    let _ = (part, diagram);
    String::from("<svg xmlns=\"http://www.w3.org/2000/svg\"/>")
}
