//! What the squeezing diagrams (Figures 29, 42, 44-46, 58) add to the push-stability drawing:
//! the grasp colours, plane #2's axes, the "no guaranteed move" note, the final-configuration
//! sketches and the legend.

use svg::node::element::{Circle, Group, Line, Path, Rectangle, Title};

use suregrasp_core::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label};
use suregrasp_core::feature::Feature;
use suregrasp_core::numeric::rotate_cw;
use suregrasp_core::part::Part;
use suregrasp_core::squeeze::seek_avoidance;

use crate::style::{self, edge_colour, num, text_width, EdgeColour, NEUTRAL_TEXT};
use crate::{
    centred_text, feature_name, label_name, polygon_d, segment_d, text, x_of, y_of, EDGE_LINE_DOTS,
    PLOT_H, PLOT_W, SEEK_DASH, SQ_AXIS_ROOM, TICK_SIZE, X0, Y0,
};

/// More grasps than this get no sketches (they would be too small to read).
const MAX_SKETCHES: usize = 24;
/// Thickness of a finger in the sketches.
pub(crate) const FINGER_W: f64 = 5.0;
/// Size of the contact features' names in the sketches.
const CONTACT_LABEL_SIZE: f64 = 9.5;

/// The colours of one drawing: per edge (push-stability regions, the part drawing) and per
/// grasp, indexed by the grasp's seek line among the part's seek lines in ascending phi, so
/// the colour of a grasp depends only on the part, never on the diagram.
pub(crate) struct Palette {
    /// Edge `k`'s colour.
    pub edges: Vec<EdgeColour>,
    /// The part's seek lines: `(plane1, plane2, phi)`, ascending phi (empty for push
    /// diagrams, which need none).
    seeks: Vec<(Feature, Feature, f64)>,
}

impl Palette {
    pub fn new(part: &Part, squeezing: bool) -> Palette {
        let seeks = if squeezing {
            seek_avoidance(part)
                .seeks
                .iter()
                .map(|s| (s.pair.plane1, s.pair.plane2, s.phi))
                .collect()
        } else {
            Vec::new()
        };
        Palette {
            edges: (0..part.len()).map(edge_colour).collect(),
            seeks,
        }
    }

    /// The index of a grasp label among the part's seek lines.
    pub fn grasp_index(&self, label: Label) -> Option<usize> {
        let Label::Grasp { plane1, plane2 } = label else {
            return None;
        };
        self.seeks
            .iter()
            .position(|&(a, b, _)| a == plane1 && b == plane2)
    }

    /// The colour of a grasp label (grey for one that is not a seek line of the part).
    pub fn grasp(&self, label: Label) -> EdgeColour {
        self.grasp_index(label)
            .map_or_else(style::unknown_grasp_colour, edge_colour)
    }

    /// The part's seek lines as drawn boundaries.
    pub fn seek_lines(&self) -> Vec<Boundary> {
        self.seeks
            .iter()
            .flat_map(|&(_, _, phi)| {
                Boundary::wrapped(BoundaryKind::Seek, [0.0, phi], [180.0, phi])
            })
            .collect()
    }
}

/// A number with a white halo, legible over the dotted edge extensions.
fn haloed(t: svg::node::element::Text) -> svg::node::element::Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
}

/// Plane #2's axes (Figure 29): `phi2 = phi1 + 180` on the right, `delta2 = 180 - delta1` along
/// the top, ticks every 30 degrees (at the same places as plane #1's).
pub(crate) fn plane2_axes() -> Group {
    let (xl, xr, yt, yb) = (x_of(0.0), x_of(180.0), y_of(360.0), y_of(0.0));
    let mut right = Group::new().set("class", "axis-right");
    let mut ticks = String::new();
    for k in 0..=12 {
        let phi1 = 30 * k;
        let phi2 = (phi1 + 180) % 360;
        segment_d(
            &mut ticks,
            [xr, y_of(phi1 as f64)],
            [xr + 5.0, y_of(phi1 as f64)],
        );
        let label = if phi2 == 0 {
            "0/360".to_string()
        } else {
            phi2.to_string()
        };
        right = right.add(haloed(text(
            xr + 7.0,
            y_of(phi1 as f64) + 0.35 * TICK_SIZE,
            &label,
            TICK_SIZE,
            "start",
        )));
    }
    right = right.add(
        Path::new()
            .set("d", ticks)
            .set("stroke", "#222")
            .set("stroke-width", 0.8),
    );
    // Past the e_k labels (which sit past the numbers).
    let (tx, ty) = (xr + SQ_AXIS_ROOM + 48.0, 0.5 * (yt + yb));
    right = right.add(
        text(tx, ty, "φ₂ (deg)", crate::AXIS_TITLE_SIZE, "middle")
            .set("class", "axis-title")
            .set("transform", format!("rotate(-90 {} {})", num(tx), num(ty))),
    );

    let mut top = Group::new().set("class", "axis-top");
    let mut ticks = String::new();
    for k in 0..=6 {
        let delta1 = 30 * k;
        segment_d(
            &mut ticks,
            [x_of(delta1 as f64), yt - 5.0],
            [x_of(delta1 as f64), yt],
        );
        top = top.add(text(
            x_of(delta1 as f64),
            yt - 7.0,
            &(180 - delta1).to_string(),
            TICK_SIZE,
            "middle",
        ));
    }
    top = top
        .add(
            Path::new()
                .set("d", ticks)
                .set("stroke", "#222")
                .set("stroke-width", 0.8),
        )
        .add(
            text(
                0.5 * (xl + xr),
                yt - 12.0 - TICK_SIZE,
                "δ₂ (deg)",
                crate::AXIS_TITLE_SIZE,
                "middle",
            )
            .set("class", "axis-title"),
        );
    Group::new().add(right).add(top)
}

/// "no guaranteed move" in an empty diagram (the paper's white space, all of it), in the
/// roomiest gap between the drawn lines (`drawn`, diagram coordinates).
pub(crate) fn empty_note(drawn: &[Boundary]) -> Group {
    let msg = "no guaranteed move";
    let size = 15.0;
    let (w, h) = (text_width(msg, size) + 20.0, size + 14.0);
    let frame = [
        [X0, Y0],
        [X0 + PLOT_W, Y0],
        [X0 + PLOT_W, Y0 + PLOT_H],
        [X0, Y0 + PLOT_H],
    ];
    let lines: Vec<([f64; 2], [f64; 2])> = drawn
        .iter()
        .map(|b| (crate::screen(b.from), crate::screen(b.to)))
        .collect();
    let c = crate::layout::label_spot(&frame, &lines, w + 6.0, h + 6.0)
        .filter(|&(_, fit)| fit >= 1.0)
        .map_or([X0 + PLOT_W / 2.0, Y0 + PLOT_H / 2.0], |(c, _)| c);
    Group::new()
        .set("class", "empty-note")
        .add(
            Rectangle::new()
                .set("x", num(c[0] - w / 2.0))
                .set("y", num(c[1] - h / 2.0))
                .set("width", num(w))
                .set("height", num(h))
                .set("rx", 4)
                .set("fill", "white")
                .set("stroke", "#888888")
                .set("stroke-width", 0.8),
        )
        .add(
            centred_text(c, msg, size)
                .set("font-weight", "bold")
                .set("fill", NEUTRAL_TEXT),
        )
}

/// One grasp to sketch.
struct Grasp {
    label: Label,
    plane1: Feature,
    plane2: Feature,
    phi: f64,
    colour: EdgeColour,
}

/// The distinct grasps of `diagram`, in the order of the part's seek lines.
fn grasps(diagram: &Diagram, palette: &Palette) -> Vec<Grasp> {
    let mut out: Vec<(usize, Grasp)> = Vec::new();
    for r in &diagram.regions {
        let Label::Grasp { plane1, plane2 } = r.label else {
            continue;
        };
        if out.iter().any(|(_, g)| g.label == r.label) {
            continue;
        }
        let order = palette.grasp_index(r.label).unwrap_or(usize::MAX);
        out.push((
            order,
            Grasp {
                label: r.label,
                plane1,
                plane2,
                phi: r.final_phi.unwrap_or(f64::NAN),
                colour: palette.grasp(r.label),
            },
        ));
    }
    out.sort_by_key(|(k, _)| *k);
    out.into_iter().map(|(_, g)| g).collect()
}

/// The final configurations of the diagram's grasps, in a grid below the part drawing: `at`
/// is `[x, top, width]`. Returns the group and the bottom of what it drew.
pub(crate) fn sketches(
    part: &Part,
    diagram: &Diagram,
    palette: &Palette,
    avoid: &[usize],
    at: [f64; 3],
) -> (Group, f64) {
    let [x, top, w] = at;
    let gs = grasps(diagram, palette);
    let mut g = Group::new().set("class", "final-configurations");
    if gs.is_empty() {
        return (g, top);
    }
    g = g.add(
        text(
            x + 2.0,
            top + 12.0,
            "final configurations (plane #1 below, #2 above)",
            crate::LABEL_SIZE,
            "start",
        )
        .set("class", "sketches-title"),
    );
    let top = top + 20.0;
    if gs.len() > MAX_SKETCHES {
        let note = format!("{} grasps: too many to sketch", gs.len());
        g = g.add(text(x + 2.0, top + 12.0, &note, 10.5, "start").set("fill", "#444444"));
        return (g, top + 16.0);
    }
    let cols = match gs.len() {
        0..=4 => 2,
        5..=9 => 3,
        _ => 4,
    };
    let gap = 8.0;
    let cw = (w - gap * (cols - 1) as f64) / cols as f64;
    let ch = (cw * 0.78).clamp(86.0, 130.0);
    let mut bottom = top;
    for (i, gr) in gs.iter().enumerate() {
        let (r, c) = (i / cols, i % cols);
        let cell = [
            x + c as f64 * (cw + gap),
            top + r as f64 * (ch + gap),
            cw,
            ch,
        ];
        bottom = bottom.max(cell[1] + ch);
        g = g.add(sketch(part, gr, avoid, cell));
    }
    (g, bottom)
}

/// One final configuration in the cell `[x, y, w, h]`: the part in the grasp's orientation
/// between the two fingers, with its contact features highlighted and its untouchable edges
/// (`avoid`) marked.
fn sketch(part: &Part, gr: &Grasp, avoid: &[usize], cell: [f64; 4]) -> Group {
    let [x, y, w, h] = cell;
    let name = label_name(gr.label);
    let mut g = Group::new()
        .set("class", "grasp-sketch")
        .set("data-label", name.clone())
        .add(Title::new(format!(
            "{name}: {} on plane #1, {} on plane #2, φ₁ = {:.2}°",
            feature_name(gr.plane1),
            feature_name(gr.plane2),
            gr.phi
        )))
        .add(
            Rectangle::new()
                .set("class", "sketch-cell")
                .set("x", num(x))
                .set("y", num(y))
                .set("width", num(w))
                .set("height", num(h))
                .set("rx", 5)
                .set("fill", gr.colour.light.clone())
                .set("stroke", gr.colour.stroke.clone())
                .set("stroke-width", 1.0),
        )
        .add(
            text(x + 6.0, y + 14.0, &name, 11.5, "start")
                .set("class", "sketch-label")
                .set("font-weight", "bold")
                .set("fill", gr.colour.text.clone()),
        )
        .add(
            text(
                x + w / 2.0,
                y + h - 5.0,
                &format!("φ₁ = {}°", num(gr.phi)),
                9.0,
                "middle",
            )
            .set("fill", "#555555"),
        );

    // The grasp's frame: the planes' direction d (e1 turned clockwise by phi) and the normal n
    // into the part (the part lies to the plane's left); (u, v) = (p.d, p.n).
    let e1 = [
        part.vertex(1)[0] - part.vertex(0)[0],
        part.vertex(1)[1] - part.vertex(0)[1],
    ];
    let d = rotate_cw(e1, gr.phi);
    let nrm = [-d[1], d[0]];
    let uv: Vec<[f64; 2]> = part
        .vertices()
        .iter()
        .map(|p| [p[0] * d[0] + p[1] * d[1], p[0] * nrm[0] + p[1] * nrm[1]])
        .collect();
    let (mut u0, mut u1, mut v0, mut v1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in &uv {
        u0 = u0.min(p[0]);
        u1 = u1.max(p[0]);
        v0 = v0.min(p[1]);
        v1 = v1.max(p[1]);
    }
    // Room: the label row above, phi below; the contact features' names left of the fingers,
    // "#1" / "#2" right of them. The fingers run across the whole sketch (they are planes);
    // the part fits in the middle 80%.
    let names = [feature_name(gr.plane1), feature_name(gr.plane2)];
    let name_w = names
        .iter()
        .map(|t| text_width(t, CONTACT_LABEL_SIZE))
        .fold(0.0, f64::max);
    let (fx0, fx1) = (x + 8.0 + name_w + 3.0, x + w - 6.0 - 14.0);
    let (ay0, ay1) = (y + 22.0 + FINGER_W, y + h - 15.0 - FINGER_W);
    let s = (0.8 * (fx1 - fx0) / (u1 - u0).max(1e-300)).min((ay1 - ay0) / (v1 - v0).max(1e-300));
    let (cx, cy) = (0.5 * (fx0 + fx1), 0.5 * (ay0 + ay1));
    let (um, vm) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
    let map = |p: [f64; 2]| [cx + (p[0] - um) * s, cy - (p[1] - vm) * s];
    let pts: Vec<[f64; 2]> = uv.iter().map(|&p| map(p)).collect();
    let (y_plane1, y_plane2) = (map([um, v0])[1], map([um, v1])[1]);

    // The fingers: plane #1 below the part, plane #2 above, touching it; each tagged with its
    // number on the right and the feature it touches on the left.
    for (plane, y_top) in [(1, y_plane1), (2, y_plane2 - FINGER_W)] {
        let mid = y_top + FINGER_W / 2.0 + 0.35 * CONTACT_LABEL_SIZE;
        g = g
            .add(
                Rectangle::new()
                    .set("class", "finger")
                    .set("data-plane", plane)
                    .set("x", num(fx0))
                    .set("y", num(y_top))
                    .set("width", num(fx1 - fx0))
                    .set("height", num(FINGER_W))
                    .set("fill", style::FINGER),
            )
            .add(text(fx1 + 2.5, mid, &format!("#{plane}"), 8.5, "start").set("fill", "#555555"))
            .add(
                text(fx0 - 3.0, mid, &names[plane - 1], CONTACT_LABEL_SIZE, "end")
                    .set("class", "contact-label")
                    .set("font-weight", "bold")
                    .set("fill", gr.colour.text.clone()),
            );
    }
    let mut outline = String::new();
    if pts.len() > crate::simplify::HUGE {
        polygon_d(
            &mut outline,
            &crate::simplify::polygon(&pts, crate::simplify::TOL_PX),
        );
    } else {
        polygon_d(&mut outline, &pts);
    }
    g = g.add(
        Path::new()
            .set("class", "sketch-part")
            .set("d", outline)
            .set("fill", "#e9e9e9")
            .set("stroke", "#222222")
            .set("stroke-width", 1.1)
            .set("stroke-linejoin", "round"),
    );
    let n = pts.len();
    for &k in avoid {
        g = g.add(crate::untouchable_mark(
            part,
            k,
            pts[k],
            pts[(k + 1) % n],
            0.6,
        ));
    }
    // The contacts, and their names outside the fingers.
    for (plane, f) in [(1, gr.plane1), (2, gr.plane2)] {
        match f {
            Feature::Edge(k) => {
                let (a, b) = (pts[k % n], pts[(k + 1) % n]);
                g = g.add(
                    Line::new()
                        .set("class", "contact")
                        .set("data-feature", feature_name(f))
                        .set("data-plane", plane)
                        .set("x1", num(a[0]))
                        .set("y1", num(a[1]))
                        .set("x2", num(b[0]))
                        .set("y2", num(b[1]))
                        .set("stroke", gr.colour.stroke.clone())
                        .set("stroke-width", 3.4)
                        .set("stroke-linecap", "round"),
                );
            }
            Feature::Vertex(i) => {
                let p = pts[i % n];
                g = g.add(
                    Circle::new()
                        .set("class", "contact")
                        .set("data-feature", feature_name(f))
                        .set("data-plane", plane)
                        .set("cx", num(p[0]))
                        .set("cy", num(p[1]))
                        .set("r", 3.2)
                        .set("fill", gr.colour.stroke.clone())
                        .set("stroke", "#222222")
                        .set("stroke-width", 0.8),
                );
            }
        }
    }
    g
}

/// One sentence (or two) on what the diagram shows, wrapped for the legend.
fn description(kind: DiagramKind) -> &'static [&'static str] {
    match kind {
        DiagramKind::SeekAvoidance => &[
            "Seek/avoidance (Figure 42): both planes touch at once,",
            "then squeeze; phi alone decides (delta plays no part).",
        ],
        DiagramKind::OffsetGrasp => &[
            "Offset-grasp (Figure 44): plane #1 touches first, pushes",
            "for any time, then plane #2 closes and they squeeze.",
        ],
        DiagramKind::OffsetGraspPlane2 => &[
            "Offset-grasp, plane #2 first (Figure 45), drawn in",
            "plane #1's coordinates.",
        ],
        DiagramKind::SqueezeGrasp => &[
            "Squeeze-grasp (Figure 46): the move is guaranteed",
            "whichever plane touches first.",
        ],
        DiagramKind::PushGrasp => &[
            "Push-grasp (Figure 58): plane #1 pushes until the part",
            "settles, then plane #2 closes and they squeeze.",
        ],
        DiagramKind::PushStability => &[],
    }
}

/// The squeezing diagrams' legend, from `y` down; returns it and its bottom.
pub(crate) fn legend(diagram: &Diagram, x: f64, y: f64) -> (Group, f64) {
    let x = x + 10.0;
    let row = 21.0;
    let mut g = Group::new().set("class", "legend");
    let seek_avoidance = diagram.kind == DiagramKind::SeekAvoidance;
    let has_wedged = diagram
        .regions
        .iter()
        .any(|r| matches!(r.label, Label::Wedged { .. }));
    let mut yy = y;
    let caption =
        |g: Group, yy: f64, s: &str| g.add(text(x + 44.0, yy + 0.35 * 11.0, s, 11.0, "start"));
    let line = |d: String| {
        Path::new()
            .set("class", "legend-sample")
            .set("d", d)
            .set("fill", "none")
            .set("stroke", "black")
    };

    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    g = g.add(
        line(d)
            .set("stroke-width", 2.6)
            .set("stroke-dasharray", SEEK_DASH),
    );
    g = caption(g, yy, "seek line: a stable grasp, squeezing stops");
    yy += row;
    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    if seek_avoidance {
        g = g.add(line(d).set("stroke", "#333333").set("stroke-width", 1.0));
        g = caption(g, yy, "end of an avoidance region");
    } else {
        g = g.add(line(d).set("stroke-width", 1.0));
        g = caption(g, yy, "region outline");
    }
    yy += row;
    let swatch = |fill: &str, yy: f64| {
        Rectangle::new()
            .set("class", "legend-swatch")
            .set("x", num(x))
            .set("y", num(yy - 7.0))
            .set("width", 34)
            .set("height", 14)
            .set("fill", fill.to_string())
            .set("stroke", "#888888")
            .set("stroke-width", 0.6)
    };
    if seek_avoidance {
        g = g.add(swatch(&edge_colour(0).light, yy));
        g = caption(g, yy, "basin: squeezing ends on its seek line");
        yy += row;
        if has_wedged {
            g = g.add(swatch("url(#sg-avoid-hatch)", yy));
            g = caption(g, yy, "avoidance region: wedged on two vertices");
            yy += row;
        }
    } else {
        g = g.add(swatch(&edge_colour(0).fill, yy));
        g = caption(g, yy, "(f1,f2): the move ends in this grasp");
        yy += row;
        g = g.add(swatch("white", yy));
        g = caption(g, yy, "white: no guaranteed move");
        yy += row;
    }
    let mut d = String::new();
    segment_d(&mut d, [x, yy], [x + 34.0, yy]);
    g = g.add(
        line(d)
            .set("stroke", "#6b6b6b")
            .set("stroke-width", 0.7)
            .set("stroke-dasharray", EDGE_LINE_DOTS),
    );
    g = caption(g, yy, "edge-flat line φ₁ = ξk, labelled ek");
    yy += row - 4.0;

    let mut notes: Vec<&str> = description(diagram.kind).to_vec();
    notes.extend([
        "(f1,f2): f1 on plane #1, f2 on plane #2 at the end.",
        "φ₁, δ₁: plane #1 (as in pushing); φ₂ = φ₁ + 180 and",
        "δ₂ = 180 − δ₁: the same move seen by plane #2.",
    ]);
    for note in notes {
        yy += 15.0;
        g = g.add(text(x, yy, note, 10.5, "start").set("fill", "#444444"));
    }
    (g, yy)
}
