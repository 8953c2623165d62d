//! SVG rendering of suregrasp diagrams in the style of Brost 1985's figures.
//!
//! (Over 600 lines: the figure's parts share many private helpers; issue 10's refactor splits
//! it.)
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
//! * **Regions.** Every labelled region is filled with a light colour of its own (the same hue
//!   as its edge in the part drawing) and labelled inside its largest polygon (`e2`); the region
//!   where the part rolls forever is hatched grey and labelled `rolls`.
//! * **Boundaries.** Convergent (an edge lies flat and stays) as a double line, divergent as a
//!   single bold line, and the ends of partial convergence (`delta` fixed) dashed.
//! * **Part.** The polygon in the user's coordinates, scaled to fit, with its edges `e_k` in
//!   their regions' colours (black when the edge is never stable), its vertices `V_i` with the
//!   user's input index (`input #3`) and the centre of friction as a circled cross.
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
//! * The push-grasp diagram carries no seek lines of its own; they are added from the part's
//!   seek/avoidance analysis (exact, like everything else).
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
//! [`Diagram::boundaries`], written as exact vector paths (coordinates rounded to 1/100 px).
//! Nothing is rasterised or sampled.
//!
//! Parts with more than 2000 vertices are drawn simplified, within 0.05 px, and say so in a note
//! under the title (see the `simplify` module); the analysis and the JSON are never simplified.
//!
//! Parts with more than 24 edges get no per-feature labels (they would overlap); only `e1` and
//! `V1` are named in the part drawing, so the numbering can still be read.
//!
//! The SVG is self-contained (two `<pattern>`s in `<defs>` for the hatches, ids prefixed
//! `sg-`) and its elements carry classes for styling and tests: `region` (with `data-label`),
//! `region-label`, `edge-line`, `boundary divergent|convergent|partial|seek|avoidance|outline`,
//! `edge-label`, `band-label`, `part-edge`, `part-edge-label`, `part-vertex-label`, `cof`; on
//! squeezing diagrams also `axis-right`, `axis-top`, `edge-extension`, `grasp-sketch` (with
//! `data-label`), `finger` (with `data-plane`), `contact` (with `data-feature`,
//! `data-plane`), `sketch-label` and `empty-note`; with untouchable edges
//! ([`Options::avoid`], [`diagram_svg_with`]) also `untouchable-edge` (with `data-edge`) and
//! `untouchable-legend`.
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

mod layout;
pub mod motion;
pub mod poses;
mod shrunk;
mod simplify;
mod squeezing;
mod style;

pub use shrunk::{guaranteed_svg, guaranteed_svg_with, guaranteed_svg_with_caption};
/// Parts with more vertices than this are drawn simplified (see the crate docs).
pub use simplify::HUGE as SIMPLIFY_ABOVE;

use std::collections::HashSet;
use std::fmt::Write as _;

use svg::node::element::{
    Circle, ClipPath, Definitions, Group, Line, Path, Pattern, Rectangle, Text, Title,
};
use svg::Document;

use suregrasp_core::diagram::{
    Boundary, BoundaryKind, Diagram, DiagramKind, Label, LabelledRegion,
};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;
use suregrasp_core::push::bands;

use squeezing::Palette;
use style::{num, text_width, EdgeColour, FONT_FAMILY, NEUTRAL_TEXT};

/// Parts with more edges than this get no per-feature labels.
const MAX_LABELLED_FEATURES: usize = 24;

/// Dash pattern of the edge-flat lines on squeezing diagrams (and their leaders).
const EDGE_LINE_DOTS: &str = "1.5 2.5";
/// Dash pattern of seek lines: heavy dashes (Figure 42).
const SEEK_DASH: &str = "10 5";

/// A boundary this close (degrees) to phi = 0 or 360 lies on the seam and is drawn on both.
const SEAM_TOL: f64 = 1e-9;

/// Pixels per degree, on both axes.
const SCALE: f64 = 1.6;
/// Left edge of the diagram's plot area.
const X0: f64 = 104.0;
/// Top of the plot area (phi = 360); room above for the title and, on squeezing diagrams, the
/// delta2 axis.
const Y0: f64 = 72.0;
const PLOT_W: f64 = 180.0 * SCALE;
const PLOT_H: f64 = 360.0 * SCALE;
/// The part panel, right of the diagram.
const PANEL_X: f64 = X0 + PLOT_W + 64.0;
const PANEL_Y: f64 = Y0;
const PANEL_W: f64 = 340.0;
const PANEL_H: f64 = 330.0;
const WIDTH: f64 = PANEL_X + PANEL_W + 16.0;
const HEIGHT: f64 = Y0 + PLOT_H + 58.0;
/// Squeezing diagrams: the extra room right of the frame for the phi2 numbers (the `e_k`
/// labels move out past them), the panel moved right by as much, and the part box's height
/// (the final-configuration sketches go below it).
const SQ_AXIS_ROOM: f64 = 44.0;
const SQ_PANEL_X: f64 = PANEL_X + SQ_AXIS_ROOM;
const SQ_WIDTH: f64 = SQ_PANEL_X + PANEL_W + 16.0;
const SQ_PART_H: f64 = 240.0;

const TITLE_SIZE: f64 = 16.0;
const AXIS_TITLE_SIZE: f64 = 13.0;
const TICK_SIZE: f64 = 11.0;
const LABEL_SIZE: f64 = 12.0;
const REGION_LABEL_SIZE: f64 = 15.0;
const SMALL_REGION_LABEL_SIZE: f64 = 12.0;
const WEDGED_LABEL_SIZE: f64 = 12.0;
const SMALL_SIZE: f64 = 9.5;

fn x_of(delta: f64) -> f64 {
    X0 + delta * SCALE
}

fn y_of(phi: f64) -> f64 {
    Y0 + PLOT_H - phi * SCALE
}

fn screen(p: [f64; 2]) -> [f64; 2] {
    [x_of(p[0]), y_of(p[1])]
}

/// Render `diagram` of `part` as a standalone SVG document: the diagram in the paper's axes
/// (delta 0-180 across, phi 0-360 up) with the part drawn beside it; squeezing diagrams also
/// get plane #2's axes and a sketch of every grasp's final configuration.
pub fn diagram_svg(part: &Part, diagram: &Diagram) -> String {
    diagram_svg_with(part, diagram, &Options::default())
}

/// What a drawing marks besides the diagram itself. The default marks nothing and draws
/// exactly what [`diagram_svg`] and [`guaranteed_svg`] draw.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options<'a> {
    /// Untouchable edges (Section VII, e.g. wet glue), 0-based as [`Part`] numbers them (`0`
    /// is `e1`); indices past the part's last edge are ignored. Each is drawn thick, dashed in
    /// a warning colour (class `untouchable-edge`, with `data-edge`) in the part drawing and in
    /// the final-configuration sketches, and named in a legend row (class
    /// `untouchable-legend`): `untouchable: e2 (input 1-2)`. The diagram itself is not changed:
    /// pass the diagram that avoids them (`grasp::Analysis::avoiding`).
    pub avoid: &'a [usize],
}

/// [`diagram_svg`] with the marks of `options`.
///
/// # Example
///
/// ```
/// use suregrasp_core::{grasp::squeeze_grasp, part::Part};
/// use suregrasp_render::{diagram_svg_with, Options};
/// let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
///     .unwrap();
/// let d = squeeze_grasp(&tri); // in practice: the diagram that avoids edge e2
/// let svg = diagram_svg_with(&tri, &d, &Options { avoid: &[1] });
/// assert!(svg.contains("class=\"untouchable-edge\" data-edge=\"e2\""));
/// assert!(svg.contains("untouchable: e2 (input "));
/// assert_eq!(diagram_svg_with(&tri, &d, &Options::default()), suregrasp_render::diagram_svg(&tri, &d));
/// ```
pub fn diagram_svg_with(part: &Part, diagram: &Diagram, options: &Options) -> String {
    compose(part, diagram, None, options)
}

/// The untouchable edges of `options` that `part` has, ascending, without repeats.
fn untouchable(part: &Part, options: &Options) -> Vec<usize> {
    let mut v: Vec<usize> = options
        .avoid
        .iter()
        .copied()
        .filter(|&k| k < part.len())
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// What a drawing adds to the plain diagram drawing (the guaranteed diagrams of `shrunk.rs`).
struct Overlay {
    /// Replaces the title.
    title: String,
    /// Drawn beneath the regions.
    under: Group,
    /// Drawn over the regions, their boundaries and labels, beneath the axes.
    over: Option<Group>,
    /// Legend rows below the usual legend: the group from `[x, top]`, and its bottom.
    legend: Box<dyn Fn(f64, f64) -> (Group, f64)>,
}

/// The title of the plain drawing of `diagram`.
fn plain_title(part: &Part, diagram: &Diagram) -> String {
    format!(
        "{} — {} — μ = {}, α = {:.2}°",
        part_name(part),
        diagram.kind.name(),
        part.mu(),
        diagram.alpha
    )
}

/// The part's name, or `part` when it has none.
fn part_name(part: &Part) -> &str {
    if part.name().is_empty() {
        "part"
    } else {
        part.name()
    }
}

/// The boundaries drawn for `diagram`: its own, plus the part's seek lines on a push-grasp
/// diagram (which has none of its own).
fn drawn_boundaries(diagram: &Diagram, palette: &Palette) -> Vec<Boundary> {
    let mut drawn = diagram.boundaries.clone();
    if diagram.kind == DiagramKind::PushGrasp && !drawn.iter().any(|b| b.kind == BoundaryKind::Seek)
    {
        drawn.extend(palette.seek_lines());
    }
    drawn
}

/// The drawing of `diagram`, with `overlay`'s additions if any and the marks of `options`.
fn compose(part: &Part, diagram: &Diagram, overlay: Option<&Overlay>, options: &Options) -> String {
    let n = part.len();
    let avoid = untouchable(part, options);
    let labelled = n <= MAX_LABELLED_FEATURES;
    let squeezing = diagram.kind != DiagramKind::PushStability;
    let palette = Palette::new(part, squeezing);
    let stable: HashSet<usize> = diagram
        .regions
        .iter()
        .filter_map(|r| match r.label {
            Label::Edge { edge } => Some(edge),
            _ => None,
        })
        .collect();
    let title = overlay.map_or_else(|| plain_title(part, diagram), |o| o.title.clone());
    // The push-grasp diagram has no seek lines of its own (its regions are push regions); they
    // come from the part's seek/avoidance analysis, so every squeezing diagram shows them.
    let drawn = drawn_boundaries(diagram, &palette);

    let mut plot = Group::new();
    if let Some(o) = overlay {
        plot = plot.add(o.under.clone());
    }
    plot = plot
        .add(regions(part, diagram, &palette))
        .add(edge_lines(part, squeezing))
        .add(boundaries(&drawn, n > simplify::HUGE))
        .add(region_labels(part, diagram, &drawn, &palette, squeezing));
    if let Some(over) = overlay.and_then(|o| o.over.as_ref()) {
        plot = plot.add(over.clone());
    }
    plot = plot.add(axes(squeezing)).add(margin_labels(
        part,
        &palette.edges,
        &stable,
        labelled,
        squeezing,
    ));
    let (width, mut height, mut side, legend_x, legend_bottom) = if squeezing {
        plot = plot.add(squeezing::plane2_axes());
        if !diagram
            .regions
            .iter()
            .any(|r| !r.region.polygons().is_empty())
        {
            plot = plot.add(squeezing::empty_note(&drawn));
        }
        let part_box = [SQ_PANEL_X, PANEL_Y, PANEL_W, SQ_PART_H];
        let (sketches, bottom) = squeezing::sketches(
            part,
            diagram,
            &palette,
            &avoid,
            [SQ_PANEL_X, PANEL_Y + SQ_PART_H + 12.0, PANEL_W],
        );
        let (legend, bottom) = squeezing::legend(diagram, SQ_PANEL_X, bottom + 26.0);
        let side = Group::new()
            .add(part_panel(
                part,
                &palette.edges,
                &stable,
                labelled,
                &avoid,
                part_box,
            ))
            .add(sketches)
            .add(legend);
        (
            SQ_WIDTH,
            HEIGHT.max(bottom + 16.0),
            side,
            SQ_PANEL_X,
            bottom,
        )
    } else {
        let has_rolls = diagram.regions.iter().any(|r| r.label == Label::Rolls);
        let part_box = [PANEL_X, PANEL_Y, PANEL_W, PANEL_H];
        let (legend, bottom) = legend(has_rolls);
        let side = Group::new()
            .add(part_panel(
                part,
                &palette.edges,
                &stable,
                labelled,
                &avoid,
                part_box,
            ))
            .add(legend);
        (WIDTH, HEIGHT, side, PANEL_X, bottom)
    };
    let mut legend_bottom = legend_bottom;
    if !avoid.is_empty() {
        let (rows, bottom) = untouchable_legend(part, &avoid, legend_x, legend_bottom + 20.0);
        side = side.add(rows);
        height = height.max(bottom + 16.0);
        legend_bottom = bottom;
    }
    if let Some(o) = overlay {
        let (extra, bottom) = (o.legend)(legend_x, legend_bottom + 20.0);
        side = side.add(extra);
        height = height.max(bottom + 16.0);
    }

    let doc = Document::new()
        .set("width", num(width))
        .set("height", num(height))
        .set("viewBox", format!("0 0 {} {}", num(width), num(height)))
        .set("font-family", FONT_FAMILY)
        .add(Title::new(title.clone()))
        .add(definitions())
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
        .add(
            text(X0 - 90.0, 28.0, &title, TITLE_SIZE, "start")
                .set("font-weight", "bold")
                .set("class", "title"),
        );
    let doc = if n > simplify::HUGE {
        doc.add(
            text(X0 - 90.0, 44.0, &simplify::note(n), SMALL_SIZE, "start")
                .set("class", "simplified-note")
                .set("fill", "#555555"),
        )
    } else {
        doc
    };
    doc.add(plot).add(side).to_string()
}

fn definitions() -> Definitions {
    let hatch = Pattern::new()
        .set("id", "sg-rolls-hatch")
        .set("patternUnits", "userSpaceOnUse")
        .set("width", 7)
        .set("height", 7)
        .set("patternTransform", "rotate(45)")
        .add(
            Rectangle::new()
                .set("width", 7)
                .set("height", 7)
                .set("fill", style::ROLLS_BACKGROUND),
        )
        .add(
            Line::new()
                .set("x1", 0)
                .set("y1", 0)
                .set("x2", 0)
                .set("y2", 7)
                .set("stroke", style::ROLLS_HATCH)
                .set("stroke-width", 2),
        );
    // Avoidance regions: dark diagonals the other way on white, so they read as "not a basin".
    let avoid = Pattern::new()
        .set("id", "sg-avoid-hatch")
        .set("patternUnits", "userSpaceOnUse")
        .set("width", 6)
        .set("height", 6)
        .set("patternTransform", "rotate(-45)")
        .add(
            Rectangle::new()
                .set("width", 6)
                .set("height", 6)
                .set("fill", style::AVOID_BACKGROUND),
        )
        .add(
            Line::new()
                .set("x1", 0)
                .set("y1", 0)
                .set("x2", 0)
                .set("y2", 6)
                .set("stroke", style::AVOID_HATCH)
                .set("stroke-width", 1.4),
        );
    let clip = ClipPath::new().set("id", "sg-plot-clip").add(
        Rectangle::new()
            .set("x", num(X0))
            .set("y", num(Y0))
            .set("width", num(PLOT_W))
            .set("height", num(PLOT_H)),
    );
    Definitions::new().add(hatch).add(avoid).add(clip)
}

fn text(x: f64, y: f64, content: &str, size: f64, anchor: &str) -> Text {
    Text::new(content)
        .set("x", num(x))
        .set("y", num(y))
        .set("font-size", num(size))
        .set("text-anchor", anchor)
}

/// Text centred (both ways) on `c`.
fn centred_text(c: [f64; 2], content: &str, size: f64) -> Text {
    // The optical centre of lower-case and digit glyphs sits about 0.35 em above the baseline.
    text(c[0], c[1] + 0.35 * size, content, size, "middle")
}

fn label_name(label: Label) -> String {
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
fn feature_name(f: Feature) -> String {
    match f {
        Feature::Edge(k) => format!("e{}", Part::edge_label(k)),
        Feature::Vertex(i) => format!("V{}", i + 1),
    }
}

fn polygon_d(d: &mut String, pts: &[[f64; 2]]) {
    for (i, p) in pts.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { "M" } else { "L" },
            num(p[0]),
            num(p[1])
        );
    }
    d.push('Z');
}

/// An open polyline.
fn polyline_d(d: &mut String, pts: &[[f64; 2]]) {
    for (i, p) in pts.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { "M" } else { "L" },
            num(p[0]),
            num(p[1])
        );
    }
}

fn segment_d(d: &mut String, a: [f64; 2], b: [f64; 2]) {
    let _ = write!(
        d,
        "M{} {}L{} {}",
        num(a[0]),
        num(a[1]),
        num(b[0]),
        num(b[1])
    );
}

fn regions(part: &Part, diagram: &Diagram, palette: &Palette) -> Group {
    let colours = &palette.edges;
    let huge = part.len() > simplify::HUGE;
    let mut merged: Vec<(String, String, String, usize)> = Vec::new();
    let mut g = Group::new().set("class", "regions");
    for r in &diagram.regions {
        let mut d = String::new();
        // Outer rings and holes in one path, filled even-odd.
        for poly in r.region.rings() {
            let pts: Vec<[f64; 2]> = poly.iter().map(|&p| screen(p)).collect();
            if huge {
                polygon_d(&mut d, &simplify::polygon(&pts, simplify::TOL_PX));
            } else {
                polygon_d(&mut d, &pts);
            }
        }
        if d.is_empty() {
            continue;
        }
        let (fill, seam_stroke, tip) = match r.label {
            Label::Edge { edge } => {
                let [i, j] = part.edge_input(edge);
                (
                    colours[edge].fill.clone(),
                    colours[edge].fill.clone(),
                    format!(
                        "e{}: the push ends with e{} (input vertices #{i}-#{j}) flat on the plane, φ = {:.2}°",
                        edge + 1,
                        edge + 1,
                        r.final_phi.unwrap_or(f64::NAN)
                    ),
                )
            }
            Label::Rolls => (
                "url(#sg-rolls-hatch)".to_string(),
                "none".to_string(),
                "rolls: no edge is stable at these deltas; the part rolls forever".to_string(),
            ),
            Label::Grasp { plane1, plane2 } => {
                let c = palette.grasp(r.label);
                // Figure 42 shades basins lightly: they are where squeezing goes, not moves
                // the diagram guarantees with pushing.
                let fill = if diagram.kind == DiagramKind::SeekAvoidance {
                    c.light
                } else {
                    c.fill
                };
                (
                    fill.clone(),
                    fill,
                    format!(
                        "{}: squeezing ends with {} on plane #1 and {} on plane #2, φ₁ = {:.2}°",
                        label_name(r.label),
                        feature_name(plane1),
                        feature_name(plane2),
                        r.final_phi.unwrap_or(f64::NAN)
                    ),
                )
            }
            Label::Wedged { plane1, plane2 } => (
                "url(#sg-avoid-hatch)".to_string(),
                "none".to_string(),
                format!(
                    "{}: avoidance region: squeezing wedges on {} (plane #1) and {} (plane #2) with no edge flat",
                    label_name(r.label),
                    feature_name(plane1),
                    feature_name(plane2)
                ),
            ),
        };
        if huge {
            // One path per fill, without tooltips (no pointer finds a sub-pixel region); the
            // regions do not overlap, so their union draws the same.
            match merged
                .iter_mut()
                .find(|(f, s, _, _)| *f == fill && *s == seam_stroke)
            {
                Some(m) => {
                    m.2.push_str(&d);
                    m.3 += 1;
                }
                None => merged.push((fill, seam_stroke, d, 1)),
            }
            continue;
        }
        g = g.add(
            Path::new()
                .set("class", "region")
                .set("data-label", label_name(r.label))
                .set("d", d)
                .set("fill", fill)
                .set("fill-rule", "evenodd")
                // A hairline of the same colour closes anti-aliasing seams between neighbours.
                .set("stroke", seam_stroke)
                .set("stroke-width", 0.6)
                .add(Title::new(tip)),
        );
    }
    for (fill, stroke, d, count) in merged {
        g = g.add(
            Path::new()
                .set("class", "region")
                .set("data-regions", count)
                .set("d", d)
                .set("fill", fill)
                .set("fill-rule", "evenodd")
                .set("stroke", stroke)
                .set("stroke-width", 0.6),
        );
    }
    g
}

/// The edge-flat lines `phi = xi_k`; dotted on squeezing diagrams, where thin solid lines are
/// region outlines.
fn edge_lines(part: &Part, squeezing: bool) -> Group {
    let n = part.len();
    // Many edge lines would grey out the diagram: fade them with the count.
    let opacity = if n <= MAX_LABELLED_FEATURES {
        0.9
    } else {
        (0.9 * MAX_LABELLED_FEATURES as f64 / n as f64).max(0.08)
    };
    let mut d = String::new();
    // (A huge part's lines closer than the drawing tolerance to the last one drawn are left
    // out; xi decreases with k.)
    let mut last = f64::NAN;
    for k in 0..n {
        let xi = part.xi(k);
        if n > simplify::HUGE && (y_of(xi) - last).abs() < simplify::TOL_PX {
            continue;
        }
        last = y_of(xi);
        segment_d(&mut d, [x_of(0.0), y_of(xi)], [x_of(180.0), y_of(xi)]);
        if k == 0 {
            segment_d(&mut d, [x_of(0.0), y_of(360.0)], [x_of(180.0), y_of(360.0)]);
        }
    }
    let path = Path::new()
        .set("class", "edge-line")
        .set("d", d)
        .set("fill", "none")
        .set("stroke", "#6b6b6b")
        .set("stroke-opacity", num(opacity))
        .set("stroke-width", 0.7);
    Group::new().add(if squeezing {
        path.set("stroke-dasharray", EDGE_LINE_DOTS)
    } else {
        path
    })
}

/// Boundaries in diagram order, one path each; a segment lying on the seam (phi = 0 or 360) is
/// drawn on both copies of the seam, in the same path. `huge`: one path per kind, its segments
/// joined and simplified (see `simplify`).
fn boundaries(bs: &[Boundary], huge: bool) -> Group {
    let mut g = Group::new().set("class", "boundaries");
    // Partial, then divergent, then convergent on top (the double lines read best unbroken);
    // outlines and avoidance edges under the seek lines, which lie on region edges.
    for kind in [
        BoundaryKind::Outline,
        BoundaryKind::Avoidance,
        BoundaryKind::Partial,
        BoundaryKind::Divergent,
        BoundaryKind::Convergent,
        BoundaryKind::Seek,
    ] {
        let copies_of = |b: &Boundary| {
            let mut copies = vec![(b.from, b.to)];
            let on = |v: f64| (b.from[1] - v).abs() <= SEAM_TOL && (b.to[1] - v).abs() <= SEAM_TOL;
            if on(0.0) {
                copies.push(([b.from[0], 360.0], [b.to[0], 360.0]));
            } else if on(360.0) {
                copies.push(([b.from[0], 0.0], [b.to[0], 0.0]));
            }
            copies
                .into_iter()
                .map(|(f, t)| (screen(f), screen(t)))
                .collect::<Vec<_>>()
        };
        let draw = |d: &mut String, a: [f64; 2], c: [f64; 2]| {
            if kind == BoundaryKind::Convergent {
                // Two parallel lines, 2.6 px apart centre to centre.
                let (dx, dy) = (c[0] - a[0], c[1] - a[1]);
                let len = dx.hypot(dy).max(1e-12);
                let (ox, oy) = (-dy / len * 1.3, dx / len * 1.3);
                segment_d(d, [a[0] + ox, a[1] + oy], [c[0] + ox, c[1] + oy]);
                segment_d(d, [a[0] - ox, a[1] - oy], [c[0] - ox, c[1] - oy]);
            } else {
                segment_d(d, a, c);
            }
        };
        let paths: Vec<String> = if huge {
            let segs: Vec<([f64; 2], [f64; 2])> = bs
                .iter()
                .filter(|b| b.kind == kind)
                .flat_map(copies_of)
                .collect();
            let mut d = String::new();
            for chain in simplify::chains(&segs, simplify::TOL_PX) {
                if kind == BoundaryKind::Convergent {
                    for w in chain.windows(2) {
                        draw(&mut d, w[0], w[1]);
                    }
                } else {
                    polyline_d(&mut d, &chain);
                }
            }
            if d.is_empty() {
                Vec::new()
            } else {
                vec![d]
            }
        } else {
            bs.iter()
                .filter(|b| b.kind == kind)
                .map(|b| {
                    let mut d = String::new();
                    for (a, c) in copies_of(b) {
                        draw(&mut d, a, c);
                    }
                    d
                })
                .collect()
        };
        for d in paths {
            let path = Path::new()
                .set("d", d)
                .set("fill", "none")
                .set("stroke", "black");
            g = g.add(match kind {
                // Round caps join the bends smoothly; the clip keeps them off the frame.
                BoundaryKind::Divergent => path
                    .set("class", "boundary divergent")
                    .set("stroke-width", 2.2)
                    .set("stroke-linecap", "round")
                    .set("clip-path", "url(#sg-plot-clip)"),
                BoundaryKind::Convergent => path
                    .set("class", "boundary convergent")
                    .set("stroke-width", 1.3),
                BoundaryKind::Partial => path
                    .set("class", "boundary partial")
                    .set("stroke-width", 1.8)
                    .set("stroke-dasharray", "7 4"),
                BoundaryKind::Seek => path
                    .set("class", "boundary seek")
                    .set("stroke-width", 2.6)
                    .set("stroke-dasharray", SEEK_DASH),
                BoundaryKind::Avoidance => path
                    .set("class", "boundary avoidance")
                    .set("stroke", "#333333")
                    .set("stroke-width", 1.0),
                // Thin, square-joined: the outlines of combined diagrams (Figures 44-46, 58).
                BoundaryKind::Outline => path
                    .set("class", "boundary outline")
                    .set("stroke-width", 1.0)
                    .set("stroke-linecap", "square"),
            });
        }
    }
    g
}

/// Each region's label, inside its largest polygon: clear of every drawn line if possible, else
/// clear of the boundaries, else just inside the polygon; left out when it does not fit.
fn region_labels(
    part: &Part,
    diagram: &Diagram,
    drawn: &[Boundary],
    palette: &Palette,
    squeezing: bool,
) -> Group {
    let mut g = Group::new().set("class", "region-labels");
    let boundary_segs: Vec<([f64; 2], [f64; 2])> = drawn
        .iter()
        .map(|b| (screen(b.from), screen(b.to)))
        .collect();
    let mut all_segs = boundary_segs.clone();
    for k in 0..part.len() {
        let y = y_of(part.xi(k));
        all_segs.push(([x_of(0.0), y], [x_of(180.0), y]));
    }
    for LabelledRegion { label, region, .. } in &diagram.regions {
        let name = label_name(*label);
        let polys = region.polygons();
        let Some(largest) = polys
            .iter()
            .max_by(|a, b| layout::area(a).abs().total_cmp(&layout::area(b).abs()))
        else {
            continue;
        };
        let pts: Vec<[f64; 2]> = largest.iter().map(|&p| screen(p)).collect();
        // Avoidance regions are named quietly (the hatch says it all); squeezing diagrams
        // try a smaller size before letting a label cross a line (their seek lines often run
        // through the middle of a narrow region).
        let wedged = matches!(label, Label::Wedged { .. });
        let sizes: &[f64] = match (wedged, squeezing) {
            (true, _) => &[WEDGED_LABEL_SIZE],
            (false, true) => &[REGION_LABEL_SIZE, SMALL_REGION_LABEL_SIZE],
            (false, false) => &[REGION_LABEL_SIZE],
        };
        // (Squeezing diagrams' heavy seek lines need a little more room.)
        let pad = if squeezing { 6.0 } else { 4.0 };
        let box_of = |size: f64| (text_width(&name, size) + 8.0, size + pad);
        let clear = sizes.iter().flat_map(|&size| {
            [all_segs.as_slice(), boundary_segs.as_slice()]
                .into_iter()
                .map(move |obstacles| (size, obstacles))
        });
        let crossing = sizes.iter().map(|&size| (size, &[][..]));
        let spot = clear.chain(crossing).find_map(|(size, obstacles)| {
            let (w, h) = box_of(size);
            layout::label_spot(&pts, obstacles, w, h)
                .filter(|&(_, fit)| fit >= 1.0)
                .map(|(c, _)| (c, size))
        });
        // No room: an unreadable label is worse than none.
        let Some((c, size)) = spot else {
            continue;
        };
        let colour = match label {
            Label::Edge { edge } => palette.edges[*edge].text.clone(),
            Label::Grasp { .. } => palette.grasp(*label).text,
            Label::Rolls | Label::Wedged { .. } => NEUTRAL_TEXT.to_string(),
        };
        g = g.add(
            centred_text(c, &name, size)
                .set("class", "region-label")
                .set("font-weight", if wedged { "normal" } else { "bold" })
                .set("fill", colour)
                .set("stroke", "white")
                .set("stroke-width", 3)
                .set("stroke-linejoin", "round")
                .set("paint-order", "stroke"),
        );
    }
    g
}

/// The frame, phi (left) and delta (bottom) with ticks every 30 degrees; on squeezing diagrams
/// they are plane #1's, `φ₁` and `δ₁`.
fn axes(squeezing: bool) -> Group {
    let (xl, xr, yt, yb) = (x_of(0.0), x_of(180.0), y_of(360.0), y_of(0.0));
    let mut g = Group::new().set("class", "axes").add(
        Rectangle::new()
            .set("class", "frame")
            .set("x", num(xl))
            .set("y", num(yt))
            .set("width", num(PLOT_W))
            .set("height", num(PLOT_H))
            .set("fill", "none")
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    let mut ticks = String::new();
    for k in 0..=6 {
        let delta = 30.0 * k as f64;
        segment_d(&mut ticks, [x_of(delta), yb], [x_of(delta), yb + 5.0]);
        g = g.add(text(
            x_of(delta),
            yb + 7.0 + TICK_SIZE,
            &format!("{}", 30 * k),
            TICK_SIZE,
            "middle",
        ));
    }
    for k in 0..=12 {
        let phi = 30.0 * k as f64;
        segment_d(&mut ticks, [xl - 5.0, y_of(phi)], [xl, y_of(phi)]);
        g = g.add(text(
            xl - 7.0,
            y_of(phi) + 0.35 * TICK_SIZE,
            &format!("{}", 30 * k),
            TICK_SIZE,
            "end",
        ));
    }
    g = g.add(
        Path::new()
            .set("d", ticks)
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    g = g.add(text(
        0.5 * (xl + xr),
        yb + 12.0 + TICK_SIZE + AXIS_TITLE_SIZE,
        if squeezing { "δ₁ (deg)" } else { "δ (deg)" },
        AXIS_TITLE_SIZE,
        "middle",
    ));
    let (tx, ty) = (X0 - 84.0, 0.5 * (yt + yb));
    g.add(
        text(
            tx,
            ty,
            if squeezing { "φ₁ (deg)" } else { "φ (deg)" },
            AXIS_TITLE_SIZE,
            "middle",
        )
        .set("transform", format!("rotate(-90 {} {})", num(tx), num(ty))),
    )
}

/// `e_k` at the right end of each edge-flat line and the vertex bands `V_i` on a bracket in the
/// left margin, spread apart where they would touch. On squeezing diagrams the `e_k` labels
/// sit past the phi2 numbers, each line continued to its label by a dotted extension (the
/// numbers, drawn later with a white halo, stay legible over it).
fn margin_labels(
    part: &Part,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    squeezing: bool,
) -> Group {
    let mut g = Group::new().set("class", "margin-labels");
    if !labelled {
        return g;
    }
    let n = part.len();
    let gap = LABEL_SIZE + 1.0;
    let (top, bottom) = (y_of(360.0) - 6.0, y_of(0.0) + 6.0);
    let mut leaders = String::new();

    // Right margin: e_k at phi = xi_k (e1 at 0 and at 360).
    let mut wanted: Vec<(f64, usize)> = (0..n).map(|k| (y_of(part.xi(k)), k)).collect();
    wanted.push((y_of(360.0), 0));
    let ys: Vec<f64> = wanted.iter().map(|w| w.0).collect();
    if let Some(placed) = layout::spread(&ys, gap, top, bottom) {
        let mut xr = x_of(180.0);
        if squeezing {
            let mut ext = String::new();
            for &(want, _) in &wanted {
                segment_d(&mut ext, [xr, want], [xr + SQ_AXIS_ROOM, want]);
            }
            g = g.add(
                Path::new()
                    .set("class", "edge-extension")
                    .set("d", ext)
                    .set("fill", "none")
                    .set("stroke", "#8a8a8a")
                    .set("stroke-width", 0.7)
                    .set("stroke-dasharray", EDGE_LINE_DOTS),
            );
            xr += SQ_AXIS_ROOM;
        }
        for (&(want, k), &y) in wanted.iter().zip(&placed) {
            let colour = if stable.contains(&k) {
                colours[k].text.as_str()
            } else {
                NEUTRAL_TEXT
            };
            segment_d(&mut leaders, [xr, want], [xr + 4.0, want]);
            segment_d(&mut leaders, [xr + 4.0, want], [xr + 8.0, y]);
            g = g.add(
                text(
                    xr + 10.0,
                    y + 0.35 * LABEL_SIZE,
                    &format!("e{}", k + 1),
                    LABEL_SIZE,
                    "start",
                )
                .set("class", "edge-label")
                .set("fill", colour),
            );
        }
    }

    // Left margin: the bands, on a bracket with ticks at the band ends.
    let bs = bands(part);
    let xb = X0 - 36.0;
    let mut bracket = String::new();
    segment_d(&mut bracket, [xb, y_of(0.0)], [xb, y_of(360.0)]);
    for b in &bs {
        segment_d(&mut bracket, [xb, y_of(b.lo)], [xb + 5.0, y_of(b.lo)]);
    }
    segment_d(&mut bracket, [xb, y_of(360.0)], [xb + 5.0, y_of(360.0)]);
    g = g.add(
        Path::new()
            .set("class", "band-bracket")
            .set("d", bracket)
            .set("fill", "none")
            .set("stroke", "#444")
            .set("stroke-width", 0.9),
    );
    let ys: Vec<f64> = bs.iter().map(|b| y_of(0.5 * (b.lo + b.hi))).collect();
    if let Some(placed) = layout::spread(&ys, gap, top, bottom) {
        for (b, (&want, &y)) in bs.iter().zip(ys.iter().zip(&placed)) {
            if (want - y).abs() > 0.5 {
                segment_d(&mut leaders, [xb, want], [xb - 4.0, y]);
            }
            g = g.add(
                text(
                    xb - 5.0,
                    y + 0.35 * LABEL_SIZE,
                    &format!("V{}", b.vertex + 1),
                    LABEL_SIZE,
                    "end",
                )
                .set("class", "band-label"),
            );
        }
    }
    g.add(
        Path::new()
            .set("d", leaders)
            .set("fill", "none")
            .set("stroke", "#555")
            .set("stroke-width", 0.7),
    )
}

/// Centre for a `w` x `h` label pushed out from anchor `p` along unit direction `u` so that its
/// box starts `r` px away.
fn pushed_out(p: [f64; 2], u: [f64; 2], r: f64, w: f64, h: f64) -> [f64; 2] {
    let extent = u[0].abs() * w / 2.0 + u[1].abs() * h / 2.0;
    [p[0] + u[0] * (r + extent), p[1] + u[1] * (r + extent)]
}

fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = v[0].hypot(v[1]);
    if l > 0.0 {
        [v[0] / l, v[1] / l]
    } else {
        [0.0, -1.0]
    }
}

/// The part in the box `[x, y, w, h]`, its untouchable edges (`avoid`) marked.
fn part_panel(
    part: &Part,
    colours: &[EdgeColour],
    stable: &HashSet<usize>,
    labelled: bool,
    avoid: &[usize],
    panel: [f64; 4],
) -> Group {
    let n = part.len();
    let [panel_x, panel_y, panel_w, panel_h] = panel;
    let mut g = Group::new().set("class", "part").add(
        Rectangle::new()
            .set("x", num(panel_x))
            .set("y", num(panel_y))
            .set("width", num(panel_w))
            .set("height", num(panel_h))
            .set("rx", 6)
            .set("fill", "#fbfbfb")
            .set("stroke", "#bbbbbb")
            .set("stroke-width", 0.8),
    );
    g = g.add(text(
        panel_x + 10.0,
        panel_y + 18.0,
        &format!("part (input coordinates), {n} vertices"),
        LABEL_SIZE,
        "start",
    ));

    // Fit the outline into the panel, leaving room for labels; y up.
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in part.vertices() {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    let pad = if labelled { 58.0 } else { 30.0 };
    let (ax, ay, aw, ah) = (
        panel_x + pad,
        panel_y + 26.0 + pad,
        panel_w - 2.0 * pad,
        panel_h - 26.0 - 2.0 * pad,
    );
    let s = (aw / (x1 - x0).max(1e-300)).min(ah / (y1 - y0).max(1e-300));
    let (cx, cy) = (ax + aw / 2.0, ay + ah / 2.0);
    let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let map = |p: [f64; 2]| [cx + (p[0] - mx) * s, cy - (p[1] - my) * s];
    let vs: Vec<[f64; 2]> = part.vertices().iter().map(|&p| map(p)).collect();

    let huge = n > simplify::HUGE;
    let mut outline = String::new();
    if huge {
        polygon_d(&mut outline, &simplify::polygon(&vs, simplify::TOL_PX));
    } else {
        polygon_d(&mut outline, &vs);
    }
    g = g.add(
        Path::new()
            .set("d", outline.clone())
            .set("fill", "#eeeeee")
            .set("stroke", "none"),
    );
    if huge {
        // One outline instead of one coloured line per (sub-pixel) edge.
        g = g.add(
            Path::new()
                .set("class", "part-outline")
                .set("d", outline)
                .set("fill", "none")
                .set("stroke", "#222222")
                .set("stroke-width", 1.6)
                .set("stroke-linejoin", "round"),
        );
    }
    // Outward normal of edge k on screen: the part is counter-clockwise in y-up coordinates, so
    // clockwise on screen (y down), where the outward side of direction (dx, dy) is (-dy, dx).
    let normal = |k: usize| {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        unit([a[1] - b[1], b[0] - a[0]])
    };
    for k in (0..n).filter(|_| !huge) {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        let (stroke, width) = if stable.contains(&k) {
            (colours[k].stroke.as_str(), 3.2)
        } else {
            ("#222222", 1.6)
        };
        g = g.add(
            Line::new()
                .set("class", "part-edge")
                .set("data-edge", format!("e{}", k + 1))
                .set("x1", num(a[0]))
                .set("y1", num(a[1]))
                .set("x2", num(b[0]))
                .set("y2", num(b[1]))
                .set("stroke", stroke)
                .set("stroke-width", width)
                .set("stroke-linecap", "round"),
        );
    }
    for &k in avoid {
        g = g.add(untouchable_mark(part, k, vs[k], vs[(k + 1) % n], 1.0));
    }
    for k in (0..n).filter(|&k| labelled || k == 0) {
        let (a, b) = (vs[k], vs[(k + 1) % n]);
        // Without per-vertex labels, e1's label also says where the numbering starts.
        let name = if labelled {
            format!("e{}", k + 1)
        } else {
            format!("e1 from V1 (input #{})", part.input_index(0))
        };
        let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        let (w, h) = (text_width(&name, LABEL_SIZE), LABEL_SIZE);
        let gap = if labelled { 5.0 } else { 12.0 };
        let c = pushed_out(mid, normal(k), gap, w, h);
        if !labelled {
            // A leader from the (short) edge to the side of the label box facing it.
            let (dx, dy) = (mid[0] - c[0], mid[1] - c[1]);
            let t = 1.0 / (dx.abs() / (w / 2.0 + 2.0)).max(dy.abs() / (h / 2.0 + 2.0));
            let mut d = String::new();
            segment_d(&mut d, mid, [c[0] + t * dx, c[1] + t * dy]);
            g = g.add(
                Path::new()
                    .set("d", d)
                    .set("stroke", "#555555")
                    .set("stroke-width", 0.8),
            );
        }
        let colour = if avoid.contains(&k) {
            style::UNTOUCHABLE_TEXT
        } else if stable.contains(&k) {
            colours[k].text.as_str()
        } else {
            NEUTRAL_TEXT
        };
        g = g.add(
            centred_text(c, &name, LABEL_SIZE)
                .set("class", "part-edge-label")
                .set("font-weight", "bold")
                .set("fill", colour),
        );
    }
    let mut dots = Group::new();
    if !labelled {
        let v = vs[0];
        dots = dots.add(
            Circle::new()
                .set("cx", num(v[0]))
                .set("cy", num(v[1]))
                .set("r", 2.4)
                .set("fill", "black"),
        );
    }
    for k in (0..n).filter(|_| labelled) {
        let v = vs[k];
        dots = dots.add(
            Circle::new()
                .set("cx", num(v[0]))
                .set("cy", num(v[1]))
                .set("r", 2.4)
                .set("fill", "black"),
        );
        // Vertex V_{k+1} joins e_k (before) and e_{k+1} (after).
        let u = unit({
            let (p, q) = (normal((k + n - 1) % n), normal(k));
            [p[0] + q[0], p[1] + q[1]]
        });
        let (name, input) = (
            format!("V{}", k + 1),
            format!("input #{}", part.input_index(k)),
        );
        let w = text_width(&name, LABEL_SIZE).max(text_width(&input, SMALL_SIZE));
        let h = LABEL_SIZE + SMALL_SIZE + 2.0;
        let c = pushed_out(v, u, 4.0, w, h);
        let top = c[1] - h / 2.0;
        g = g.add(
            Group::new()
                .set("class", "part-vertex-label")
                .add(text(
                    c[0],
                    top + LABEL_SIZE * 0.85,
                    &name,
                    LABEL_SIZE,
                    "middle",
                ))
                .add(
                    text(c[0], top + h - 1.0, &input, SMALL_SIZE, "middle").set("fill", "#666666"),
                ),
        );
    }
    g = g.add(dots);

    // The COF: a circled cross.
    let c = map(part.cof());
    let r = 5.0;
    let mut cross = String::new();
    segment_d(&mut cross, [c[0] - r, c[1]], [c[0] + r, c[1]]);
    segment_d(&mut cross, [c[0], c[1] - r], [c[0], c[1] + r]);
    g.add(
        Group::new()
            .set("class", "cof")
            .add(
                Circle::new()
                    .set("cx", num(c[0]))
                    .set("cy", num(c[1]))
                    .set("r", r)
                    .set("fill", "white")
                    .set("stroke", "black")
                    .set("stroke-width", 1.2),
            )
            .add(
                Path::new()
                    .set("d", cross)
                    .set("stroke", "black")
                    .set("stroke-width", 1.2),
            )
            .add(text(c[0] + 8.0, c[1] - 6.0, "COF", SMALL_SIZE, "start")),
    )
}

/// `e2 (input 1-2)`: an edge's paper name and its ends' input indices, as the CLI prints it.
fn edge_with_input(part: &Part, k: usize) -> String {
    let [i, j] = part.edge_input(k);
    format!("e{} (input {i}-{j})", Part::edge_label(k))
}

/// The mark of untouchable edge `k` drawn from `a` to `b` (screen), `scale` times the part
/// drawing's size: a wide pale band in the warning colour under a thick dashed line.
fn untouchable_mark(part: &Part, k: usize, a: [f64; 2], b: [f64; 2], scale: f64) -> Group {
    let line = || {
        Line::new()
            .set("x1", num(a[0]))
            .set("y1", num(a[1]))
            .set("x2", num(b[0]))
            .set("y2", num(b[1]))
    };
    Group::new()
        .set("class", "untouchable-edge")
        .set("data-edge", format!("e{}", Part::edge_label(k)))
        .add(Title::new(format!(
            "untouchable: {} (no finger may lie flat on it)",
            edge_with_input(part, k)
        )))
        .add(
            line()
                .set("stroke", style::UNTOUCHABLE_BAND)
                .set("stroke-width", num(9.0 * scale))
                .set("stroke-linecap", "round"),
        )
        .add(
            line()
                .set("stroke", style::UNTOUCHABLE)
                .set("stroke-width", num(3.4 * scale))
                .set(
                    "stroke-dasharray",
                    format!("{} {}", num(6.0 * scale), num(3.5 * scale)),
                )
                .set("stroke-linecap", "butt"),
        )
}

/// The legend rows naming the untouchable edges `avoid` (not empty), from `[x, top]`; returns
/// them and their bottom.
fn untouchable_legend(part: &Part, avoid: &[usize], x: f64, top: f64) -> (Group, f64) {
    let x = x + 10.0;
    let mut g = Group::new().set("class", "untouchable-legend");
    let mut d = String::new();
    segment_d(&mut d, [x + 3.0, top], [x + 31.0, top]);
    let sample = |width: f64, stroke: &str| {
        Path::new()
            .set("d", d.clone())
            .set("fill", "none")
            .set("stroke", stroke.to_string())
            .set("stroke-width", width)
    };
    g = g
        .add(sample(9.0, style::UNTOUCHABLE_BAND).set("stroke-linecap", "round"))
        .add(sample(3.4, style::UNTOUCHABLE).set("stroke-dasharray", "6 3.5"));
    // Two edges a line, so the row fits the panel.
    let names: Vec<String> = avoid.iter().map(|&k| edge_with_input(part, k)).collect();
    let mut y = top;
    for (i, chunk) in names.chunks(2).enumerate() {
        let head = if i == 0 { "untouchable: " } else { "" };
        let tail = if (i + 1) * 2 < names.len() { "," } else { "" };
        g = g.add(
            text(
                x + 44.0,
                y + 0.35 * 11.0,
                &format!("{head}{}{tail}", chunk.join(", ")),
                11.0,
                "start",
            )
            .set("fill", style::UNTOUCHABLE_TEXT),
        );
        y += 15.0;
    }
    let note = "no move may lie a finger flat on it (Section VII).";
    let note = if avoid.len() == 1 {
        note.to_string()
    } else {
        note.replace(" it ", " them ")
    };
    g = g.add(text(x, y + 4.0, &note, 10.5, "start").set("fill", "#444444"));
    (g, y + 4.0)
}

/// Line styles, explained; returns the legend and its bottom.
fn legend(has_rolls: bool) -> (Group, f64) {
    let x = PANEL_X + 10.0;
    let mut y = PANEL_Y + PANEL_H + 28.0;
    let mut g = Group::new().set("class", "legend");
    let sample = |d: String| {
        Path::new()
            .set("class", "legend-sample")
            .set("d", d)
            .set("fill", "none")
            .set("stroke", "black")
    };
    let row = 22.0;
    let mut items: Vec<(Path, &str)> = Vec::new();
    let mut d = String::new();
    segment_d(&mut d, [x, y - 1.3], [x + 34.0, y - 1.3]);
    segment_d(&mut d, [x, y + 1.3], [x + 34.0, y + 1.3]);
    items.push((
        sample(d).set("stroke-width", 1.3),
        "convergent: the edge lands flat and stays",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + row], [x + 34.0, y + row]);
    items.push((
        sample(d).set("stroke-width", 2.2),
        "divergent: the part turns away on both sides",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + 2.0 * row], [x + 34.0, y + 2.0 * row]);
    items.push((
        sample(d)
            .set("stroke-width", 1.8)
            .set("stroke-dasharray", "7 4"),
        "partial: the edge's stability ends (δ fixed)",
    ));
    let mut d = String::new();
    segment_d(&mut d, [x, y + 3.0 * row], [x + 34.0, y + 3.0 * row]);
    items.push((
        sample(d).set("stroke", "#6b6b6b").set("stroke-width", 0.7),
        "edge-flat line φ = ξk, labelled ek",
    ));
    for (k, (p, caption)) in items.into_iter().enumerate() {
        let yy = y + k as f64 * row;
        g = g
            .add(p)
            .add(text(x + 44.0, yy + 0.35 * 11.0, caption, 11.0, "start"));
    }
    y += 4.0 * row;
    if has_rolls {
        g = g
            .add(
                Rectangle::new()
                    .set("x", num(x))
                    .set("y", num(y - 7.0))
                    .set("width", 34)
                    .set("height", 14)
                    .set("fill", "url(#sg-rolls-hatch)"),
            )
            .add(text(
                x + 44.0,
                y + 0.35 * 11.0,
                "rolls: no edge is stable, the part rolls forever",
                11.0,
                "start",
            ));
        y += row;
    }
    let notes = [
        "A region's label is the edge that ends flat on the plane.",
        "φ: plane angle, clockwise from e1; δ: push direction,",
        "counter-clockwise from the plane. V: vertex contact bands.",
    ];
    for (k, note) in notes.iter().enumerate() {
        g = g.add(text(x, y + 6.0 + k as f64 * 15.0, note, 10.5, "start").set("fill", "#444444"));
    }
    (g, y + 6.0 + (notes.len() - 1) as f64 * 15.0)
}

#[cfg(test)]
mod tests;
