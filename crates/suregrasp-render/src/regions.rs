//! The plot's contents: the regions, filled by label; the edge-flat lines; the boundaries the
//! paper draws (convergent double, divergent single, partial dashed, seek heavy dashed,
//! avoidance and outline thin), each a path of the exact computed segments.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25)
//!     .unwrap();
//! let svg = suregrasp_render::diagram_svg(&tri, &suregrasp_core::push::push_stability(&tri));
//! assert_eq!(svg.matches("class=\"region\"").count(), 3);
//! assert_eq!(svg.matches("class=\"boundary convergent\"").count(), 3);
//! assert_eq!(svg.matches("class=\"boundary partial\"").count(), 1);
//! ```

use svg::node::element::{Group, Path, Title};

use suregrasp_core::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label};
use suregrasp_core::part::Part;

use crate::draw::{polygon_d, polyline_d, segment_d};
use crate::frame::{screen, x_of, y_of};
use crate::names::{feature_name, final_phi, label_name};
use crate::palette::Palette;
use crate::simplify;
use crate::style::{num, EDGE_LINE_DOTS, MAX_LABELLED_FEATURES, SEEK_DASH};

/// A boundary this close (degrees) to phi = 0 or 360 lies on the seam and is drawn on both.
const SEAM_TOL: f64 = 1e-9;

/// The boundaries drawn for `diagram`: its own, plus the part's seek lines on a push-grasp
/// diagram (which has none of its own).
pub(crate) fn drawn_boundaries(diagram: &Diagram, palette: &Palette) -> Vec<Boundary> {
    let mut drawn = diagram.boundaries.clone();
    if diagram.kind == DiagramKind::PushGrasp && !drawn.iter().any(|b| b.kind == BoundaryKind::Seek)
    {
        drawn.extend(palette.seek_lines());
    }
    drawn
}

pub(crate) fn regions(part: &Part, diagram: &Diagram, palette: &Palette) -> Group {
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
                    colours[edge].solid.clone(),
                    format!(
                        "e{}: the push ends with e{} (input vertices #{i}-#{j}) flat on the plane, φ = {:.2}°",
                        edge + 1,
                        edge + 1,
                        final_phi(r).unwrap_or(f64::NAN)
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
                    fill,
                    c.solid,
                    format!(
                        "{}: squeezing ends with {} on plane #1 and {} on plane #2, φ₁ = {:.2}°",
                        label_name(r.label),
                        feature_name(plane1),
                        feature_name(plane2),
                        final_phi(r).unwrap_or(f64::NAN)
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
pub(crate) fn edge_lines(part: &Part, squeezing: bool) -> Group {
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
pub(crate) fn boundaries(bs: &[Boundary], huge: bool) -> Group {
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
