//! SVG rendering of suregrasp diagrams in the style of Brost 1985's figures.
//!
//! [`diagram_svg`] draws a push-stability diagram the way the paper's Figure 23 does, with the
//! part beside it:
//!
//! * **Axes.** `delta` (push direction, 0-180) across, `phi` (plane orientation, 0-360) up, both
//!   to the same scale so the 45-degree boundaries look like 45 degrees; ticks and numbers every
//!   30 degrees.
//! * **Features.** Each edge-flat line `phi = xi_k` is a thin line across the diagram, labelled
//!   `e_k` at the right margin (`e1` both at 0 and at 360, which are the same line). The vertex
//!   first-contact bands are marked on a bracket in the left margin and labelled `V_i` (band of
//!   `V_i` between `xi_i` below and `xi_{i-1}` above).
//! * **Regions.** Every labelled region is filled with a colour of its own (the same as its
//!   edge's in the part drawing; Paul Tol's colour-blind-safe "light" scheme, then the same
//!   colours hatched, dotted or cross-hatched once its eight run out) and every polygon of it
//!   is labelled (`e2`): inside, at the largest size that fits, or, when none fits, in a
//!   callout column right of the plot joined by a leader line to a dot inside the region
//!   (`labels`). The region where the part rolls forever is hatched grey and labelled `rolls`.
//!   Regions without area (the octagon's seek/avoidance basins) are not drawn, labelled or
//!   sketched.
//! * **Boundaries.** Convergent (an edge lies flat and stays) as a double line, divergent as a
//!   single bold line, and the ends of partial convergence (`delta` fixed) dashed.
//! * **Part.** The polygon in the user's coordinates, scaled to fit, with its edges `e_k` in
//!   their regions' colours (black when the edge is never stable), its vertices `V_i` with the
//!   user's input index (`input #3`) and the centre of friction as a circled cross; every label
//!   placed clear of the others and of the drawing. With the user's outline
//!   ([`DrawOptions::input_outline`]) a non-convex part is drawn as it is, the hull's edges
//!   dashed where they bridge a notch (`outline`). A COF region
//!   ([`DrawOptions::cof_region`]: a disk or a polygon) is drawn to scale around the COF's
//!   cross, outlined and lightly filled.
//!
//! The squeezing diagrams (seek/avoidance, offset-grasp for either plane, squeeze-grasp and
//! push-grasp: Figures 42, 44-46, 58) use the same axes and add:
//!
//! * **Plane #2's axes** (Figure 29): `phi2 = phi1 + 180` on the right (180 at `phi1 = 0`,
//!   `0/360` at `phi1 = 180`) and `delta2 = 180 - delta1` along the top. The `e_k` labels of
//!   the edge-flat lines (dotted here, so they do not read as region outlines) move out past
//!   the `phi2` numbers, their lines continued to them by dotted leaders.
//! * **Grasps.** Every region labelled with a grasp `(f1,f2)` (`f1` on plane #1, `f2` on plane
//!   #2) is filled with that grasp's colour, one per seek line of the part in ascending phi
//!   ([`seek_avoidance`](suregrasp_core::squeeze::seek_avoidance)), so one grasp has the same
//!   colour in every diagram of the part; outlines are thin lines, seek lines heavy dashed and
//!   the space where no move is guaranteed stays white. A diagram with no region says "no
//!   guaranteed move" in the plot. In the seek/avoidance diagram the basins are only lightly
//!   shaded and the (V-V) avoidance regions hatched (`wedged (V1,V2)`).
//! * **Final configurations.** Beside the (smaller) part drawing, one sketch per grasp of the
//!   diagram: the part between the two fingers (thick bars; plane #1 below, its direction `e1`
//!   turned clockwise by the grasp's `phi1`, the part on its left; plane #2 above), the two
//!   contact features in the grasp's colour, labelled like the regions.
//! * The push-grasp diagram's seek lines are drawn once each: the core's diagram carries them,
//!   and a diagram without them gets them from the part's seek/avoidance analysis (exact, like
//!   everything else).
//!
//! * **Untouchable edges** (Section VII, [`Options::avoid`]): thick, dashed in a warning
//!   colour over a pale band, in the part drawing and in every final-configuration sketch, and
//!   named in a legend row `untouchable: e2 (input 1-2)`. Without any, nothing is added.
//!
//! [`guaranteed_svg`] draws a diagram guaranteed under uncertainty (Figures 3, 59-61) the same
//! way, over the nominal diagram drawn faintly (class `nominal`), with the chosen move and its
//! uncertainty rectangle (class `chosen`) and legend rows explaining both
//! (`uncertainty-legend`).
//!
//! Everything drawn is the computed geometry itself: region polygons from
//! [`Region::polygons`](suregrasp_core::region::Region::polygons) and boundary segments from
//! [`Diagram::boundaries`](suregrasp_core::diagram::Diagram::boundaries), written as exact vector paths (coordinates rounded to 1/100 px).
//! Nothing is rasterised or sampled.
//!
//! Parts with more than 2000 vertices are drawn simplified, within 0.05 px, and say so in a note
//! under the plot (see the `simplify` module); the analysis and the JSON are never simplified.
//!
//! Parts with more than 24 edges get no per-feature labels (they would overlap); only `e1` and
//! `V1` are named in the part drawing, so the numbering can still be read.
//!
//! No two texts of a picture overlap (the layout measures text with the glyph advances of the
//! font it names first, DejaVu Sans, embedded in the crate: [`fonts`]).
//!
//! [`svg_to_png`] turns any of these SVGs into PNG bytes in-process (`resvg`), with the
//! embedded font, so text renders the same on any machine. [`simulation::simulation_svg`] draws
//! one simulated move from plain data (no dependency on the physics crate); [`poses`] the
//! stable poses of a 3-D part.
//!
//! The SVG is self-contained (`<pattern>`s in `<defs>` for the hatches, ids prefixed `sg-`)
//! and its elements carry classes for styling and tests: `region` (with `data-label`),
//! `region-label` (with `data-label` and `data-anchor`, the label's point in diagram
//! coordinates `delta phi`), `region-label callout`, `leader` (with `data-label` and
//! `data-anchor`, where its line ends) holding `leader-line` and `leader-anchor`, `frame`,
//! `edge-line`, `boundary divergent|convergent|partial|seek|avoidance|outline`,
//! `edge-label`, `band-label`, `part-edge` (`part-edge hull-only` over a notch),
//! `part-edge-label`, `part-vertex-label`, `part-inner-label`, `input-outline`, `cof`,
//! `cof-region` (with `data-kind`, when a region is given); on
//! squeezing diagrams also `axis-right`, `axis-top`, `edge-extension`, `grasp-sketch` (with
//! `data-label`), `finger` (with `data-plane`), `contact` (with `data-feature`,
//! `data-plane`), `sketch-label` and `empty-note`; with untouchable edges
//! ([`Options::avoid`], [`diagram_svg_with`]) also `untouchable-edge` (with `data-edge`) and
//! `untouchable-legend`.
//!
//! The modules, each drawing one thing (none imports from a module that imports it): `frame`
//! (the figure's geometry), `style`, `palette`, [`fonts`], `draw` (SVG primitives), `names`
//! (what is read from the core's types for text), `layout` (label fitting, spreading,
//! placing), `outline`, `axes`, `regions` (fills and boundaries), `labels`, `part_panel`,
//! `sketches`, `legend`, `figure` (the whole picture, [`diagram_svg`]), `shrunk`
//! ([`guaranteed_svg`]), `simplify` (huge parts), [`png`], [`simulation`], [`poses`].
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &push_stability(&tri));
//! assert!(svg.starts_with("<svg"));
//! assert!(svg.contains("triangle — push-stability — μ = 0.25, α = 14.04°"));
//! // std::fs::write("triangle.svg", svg).unwrap();
//! ```

mod axes;
mod draw;
mod figure;
pub mod fonts;
mod frame;
mod labels;
mod layout;
mod legend;
pub mod motion;
mod names;
mod outline;
mod palette;
mod part_panel;
pub mod png;
pub mod poses;
mod regions;
mod shrunk;
mod simplify;
pub mod simulation;
mod sketches;
mod style;

pub use figure::{diagram_svg, diagram_svg_with, DrawOptions, Options};
pub use frame::{plot_frame, PlotFrame};
pub use png::{svg_to_png, RenderError};
pub use shrunk::{guaranteed_svg, guaranteed_svg_with, guaranteed_svg_with_caption};
/// Parts with more vertices than this are drawn simplified (see the crate docs).
pub use simplify::HUGE as SIMPLIFY_ABOVE;
pub use simulation::{simulation_svg, SimSnapshot, Simulation};

#[cfg(test)]
mod tests;
