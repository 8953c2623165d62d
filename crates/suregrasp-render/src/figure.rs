//! The whole figure of one diagram: title, plot (regions, lines, boundaries, labels, axes),
//! the part panel and, on squeezing diagrams, the final-configuration sketches, then the
//! legends; the public entry points [`diagram_svg`] and [`diagram_svg_with`] and their
//! [`Options`].
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &push_stability(&tri));
//! assert!(svg.contains("class=\"region\""));
//! ```

use std::collections::HashSet;

use svg::node::element::{ClipPath, Definitions, Group, Line, Pattern, Rectangle, Title};
use svg::Document;

use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{Diagram, DiagramKind, Label};
use suregrasp_core::part::Part;

use crate::axes::{axes, plane2_axes};
use crate::draw::text;
use crate::frame::{
    x_of, HEIGHT, PANEL_H, PANEL_W, PANEL_X, PANEL_Y, PLOT_H, PLOT_W, SQ_PANEL_X, SQ_PART_H, X0, Y0,
};
use crate::labels::{empty_note, margin_labels, plan_region_labels};
use crate::legend::{push_legend, squeezing_legend, untouchable_legend};
use crate::names::{part_name, visible};
use crate::outline::Outline;
use crate::palette::Palette;
use crate::part_panel::part_panel;
use crate::regions::{boundaries, drawn_boundaries, edge_lines, regions};
use crate::simplify;
use crate::sketches::sketches;
use crate::style::{self, num, FONT_FAMILY, MAX_LABELLED_FEATURES, SMALL_SIZE, TITLE_SIZE};

/// Render `diagram` of `part` as a standalone SVG document: the diagram in the paper's axes
/// (delta 0-180 across, phi 0-360 up) with the part drawn beside it; squeezing diagrams also
/// get plane #2's axes and a sketch of every grasp's final configuration.
pub fn diagram_svg(part: &Part, diagram: &Diagram) -> String {
    diagram_svg_with(part, diagram, DrawOptions::default())
}

/// The untouchable edges to mark, the options of today's callers; a drawing takes
/// [`DrawOptions`], which adds the user's outline, and converts these into it (`&Options`
/// works wherever `&DrawOptions` does). The default marks nothing and draws exactly what
/// [`diagram_svg`] and [`guaranteed_svg`](crate::guaranteed_svg) draw.
///
/// (Two types rather than one field more here: a field more would break every
/// `Options { avoid }` written today.)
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

/// What a drawing adds to the diagram itself: the marks of [`Options`] and the part's real
/// outline. The default adds nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DrawOptions<'a> {
    /// Untouchable edges, as [`Options::avoid`].
    pub avoid: &'a [usize],
    /// The user's outline, as given to [`Part::new`] (either winding, input order). [`Part`]
    /// keeps only the convex hull, so a non-convex part is drawn as its hull unless its outline
    /// is given here: then the part drawing and the final-configuration sketches fill the
    /// outline (class `input-outline`), draw the hull's edges dashed where they bridge a notch
    /// (class `part-edge hull-only`) and name the vertices inside the hull by input index
    /// (class `part-inner-label`). An outline that is not the part's (a hull vertex missing at
    /// its input index) is ignored.
    pub input_outline: Option<&'a [[f64; 2]]>,
    /// Where the COF may be, when only a region of it is known (Section VI's uncertainty in
    /// the part's pressure distribution): drawn in the part panel around the COF's circled
    /// cross, outlined and lightly filled (class `cof-region`, `data-kind` `disk` or
    /// `polygon`), with a note under the part. `None` or [`CofRegion::Point`]: the COF alone.
    /// The diagram itself is not changed: pass the one guaranteed over the region.
    pub cof_region: Option<&'a CofRegion>,
}

impl<'a> From<&Options<'a>> for DrawOptions<'a> {
    fn from(o: &Options<'a>) -> DrawOptions<'a> {
        DrawOptions {
            avoid: o.avoid,
            input_outline: None,
            cof_region: None,
        }
    }
}

impl<'a> From<&DrawOptions<'a>> for DrawOptions<'a> {
    fn from(o: &DrawOptions<'a>) -> DrawOptions<'a> {
        *o
    }
}

/// [`diagram_svg`] with the marks of `options` (a `&DrawOptions`, or a `&Options`).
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
pub fn diagram_svg_with<'a>(
    part: &Part,
    diagram: &Diagram,
    options: impl Into<DrawOptions<'a>>,
) -> String {
    compose(part, diagram, None, &options.into())
}

/// The untouchable edges of `options` that `part` has, ascending, without repeats.
pub(crate) fn untouchable(part: &Part, options: &DrawOptions) -> Vec<usize> {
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
pub(crate) struct Overlay {
    /// Replaces the title.
    pub(crate) title: String,
    /// Drawn beneath the regions.
    pub(crate) under: Group,
    /// Drawn over the regions, their boundaries and labels, beneath the axes.
    pub(crate) over: Option<Group>,
    /// Screen segments of `over` the region labels keep clear of where they can (the chosen
    /// move's rectangle and dot), so no label sits on the marker.
    pub(crate) keep_off: Vec<([f64; 2], [f64; 2])>,
    /// Legend rows below the usual legend: the group from `[x, top]`, and its bottom.
    pub(crate) legend: Box<dyn Fn(f64, f64) -> (Group, f64)>,
}

/// The title of the plain drawing of `diagram`.
pub(crate) fn plain_title(part: &Part, diagram: &Diagram) -> String {
    format!(
        "{} — {} — μ = {}, α = {:.2}°",
        part_name(part),
        diagram.kind.name(),
        part.mu(),
        diagram.alpha
    )
}

/// The drawing of `diagram`, with `overlay`'s additions if any and the marks of `options`.
pub(crate) fn compose(
    part: &Part,
    diagram: &Diagram,
    overlay: Option<&Overlay>,
    options: &DrawOptions,
) -> String {
    let n = part.len();
    let avoid = untouchable(part, options);
    let outline = Outline::new(part, options.input_outline);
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
        .add(boundaries(&drawn, n > simplify::HUGE));
    let keep_off = overlay.map_or(&[][..], |o| &o.keep_off[..]);
    let labels = plan_region_labels(part, diagram, &drawn, keep_off, &palette, squeezing);
    plot = plot.add(labels.inside());
    if let Some(over) = overlay.and_then(|o| o.over.as_ref()) {
        plot = plot.add(over.clone());
    }
    // The callout column right of the margin labels (and of plane #2's axis), the side panel
    // moved right to make room for it.
    let (base_x, column_x) = if squeezing {
        (SQ_PANEL_X, SQ_PANEL_X)
    } else {
        (PANEL_X, x_of(180.0) + 40.0)
    };
    let panel_x = if labels.has_callouts() {
        base_x.max(column_x + labels.column_width() + 16.0)
    } else {
        base_x
    };
    plot = plot.add(labels.leaders(column_x));
    plot = plot.add(axes(squeezing)).add(margin_labels(
        part,
        &palette.edges,
        &stable,
        labelled,
        squeezing,
    ));
    // Whole pixels, so a PNG at scale 1 has no half-covered edge.
    let width = (panel_x + PANEL_W + 16.0).ceil();
    let (mut height, mut side, legend_x, legend_bottom) = if squeezing {
        plot = plot.add(plane2_axes());
        if !diagram.regions.iter().any(visible) {
            plot = plot.add(empty_note(&drawn));
        }
        let part_box = [panel_x, PANEL_Y, PANEL_W, SQ_PART_H];
        let (sketches, bottom) = sketches(
            part,
            &outline,
            diagram,
            &palette,
            &avoid,
            [panel_x, PANEL_Y + SQ_PART_H + 12.0, PANEL_W],
        );
        let (legend, bottom) = squeezing_legend(diagram, panel_x, bottom + 26.0);
        let side = Group::new()
            .add(part_panel(
                part,
                &outline,
                &palette.edges,
                &stable,
                labelled,
                &avoid,
                options.cof_region,
                part_box,
            ))
            .add(sketches)
            .add(legend);
        (HEIGHT.max(bottom + 16.0), side, panel_x, bottom)
    } else {
        let has_rolls = diagram.regions.iter().any(|r| r.label == Label::Rolls);
        let part_box = [panel_x, PANEL_Y, PANEL_W, PANEL_H];
        let (legend, bottom) = push_legend(has_rolls, panel_x + 10.0, PANEL_Y + PANEL_H + 28.0);
        let side = Group::new()
            .add(part_panel(
                part,
                &outline,
                &palette.edges,
                &stable,
                labelled,
                &avoid,
                options.cof_region,
                part_box,
            ))
            .add(legend);
        (HEIGHT, side, panel_x, bottom)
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

    let height = height.ceil();
    let doc = Document::new()
        .set("width", num(width))
        .set("height", num(height))
        .set("viewBox", format!("0 0 {} {}", num(width), num(height)))
        .set("font-family", FONT_FAMILY)
        .add(Title::new(title.clone()))
        .add(definitions(palette.count()))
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
            // Under the plot (above it, squeezing diagrams have plane #2's delta axis).
            text(
                X0 - 90.0,
                Y0 + PLOT_H + 52.0,
                &simplify::note(n),
                SMALL_SIZE,
                "start",
            )
            .set("class", "simplified-note")
            .set("fill", "#555555"),
        )
    } else {
        doc
    };
    doc.add(plot)
        .add(labels.column(column_x))
        .add(side)
        .to_string()
}

fn definitions(colours: usize) -> Definitions {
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
    let mut defs = Definitions::new().add(hatch).add(avoid).add(clip);
    for p in crate::palette::patterns(colours) {
        defs = defs.add(p);
    }
    defs
}
