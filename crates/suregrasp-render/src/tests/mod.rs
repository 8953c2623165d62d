//! Structural tests of the rendered SVG: facts about the drawing that a wrong renderer would
//! get wrong (counts, classes, positions), not a byte-exact snapshot. Here the SVG reader and
//! the parts they share; the tests in `push` (push-stability), `squeezing` (the five squeezing
//! diagrams) and `untouchable` (untouchable edges, also under uncertainty).

mod push;
mod squeezing;
mod untouchable;

use std::collections::HashSet;

use suregrasp_core::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label};
use suregrasp_core::feature::Feature;
use suregrasp_core::part::Part;

use crate::frame::{
    screen, x_of, y_of, HEIGHT, PANEL_Y, PLOT_H, PLOT_W, SCALE, SQ_AXIS_ROOM, SQ_PANEL_X,
    SQ_PART_H, WIDTH, X0, Y0,
};
use crate::names::label_name;
use crate::palette::edge_colour;
use crate::sketches;
use crate::style::{self, num, text_width, AXIS_TITLE_SIZE, FONT_FAMILY, TICK_SIZE};
use crate::{
    diagram_svg, diagram_svg_with, guaranteed_svg_with, guaranteed_svg_with_caption, Options,
};
use suregrasp_core::grasp;
use suregrasp_core::push::push_stability;
use svg::node::element::path::{Command, Data};
use svg::parser::Event;

fn triangle() -> Part {
    Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap()
    .0
}

/// One element of the document: tag name, attributes, its text (for `<text>`) and the indices
/// of the elements it is nested in (outermost first).
#[derive(Debug)]
struct El {
    tag: String,
    attrs: std::collections::HashMap<String, String>,
    text: String,
    parents: Vec<usize>,
}

fn elements(doc: &str) -> Vec<El> {
    let mut out: Vec<El> = Vec::new();
    let mut open_text: Option<usize> = None;
    let mut open: Vec<usize> = Vec::new();
    for ev in svg::read(doc).unwrap() {
        match ev {
            Event::Tag(name, kind, attrs) => {
                use svg::node::element::tag::Type;
                if kind == Type::End {
                    if name == "text" {
                        open_text = None;
                    }
                    open.pop();
                    continue;
                }
                out.push(El {
                    tag: name.to_string(),
                    attrs: attrs
                        .iter()
                        .map(|(k, v)| (k.clone(), v.to_string()))
                        .collect(),
                    text: String::new(),
                    parents: open.clone(),
                });
                if kind == Type::Start {
                    open.push(out.len() - 1);
                    if name == "text" {
                        open_text = Some(out.len() - 1);
                    }
                }
            }
            Event::Text(t) => {
                if let Some(i) = open_text {
                    out[i].text.push_str(t);
                }
            }
            _ => {}
        }
    }
    out
}

fn with_class<'a>(els: &'a [El], class: &str) -> Vec<&'a El> {
    els.iter()
        .filter(|e| e.attrs.get("class").is_some_and(|c| c == class))
        .collect()
}

/// The straight segments of a path's `d` (M x y L x y pairs).
fn segments(d: &str) -> Vec<([f32; 2], [f32; 2])> {
    let data = Data::parse(d).unwrap();
    let mut out = Vec::new();
    let mut at = [0.0f32; 2];
    for c in data.iter() {
        match c {
            Command::Move(_, p) => at = [p[0], p[1]],
            Command::Line(_, p) => {
                let to = [p[0], p[1]];
                out.push((at, to));
                at = to;
            }
            _ => {}
        }
    }
    out
}

fn pentagon() -> Part {
    let pts = [
        [0.0, 0.0],
        [12.0, 0.0],
        [14.0, 6.0],
        [6.0, 11.0],
        [-2.0, 5.0],
    ];
    Part::new("pentagon", &pts, Some([5.5, 4.0]), 0.3)
        .unwrap()
        .0
}

fn rectangle() -> Part {
    let pts = [[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]];
    Part::new("rectangle", &pts, Some([10.0, 5.0]), 0.25)
        .unwrap()
        .0
}

/// The five squeezing diagrams of a part.
fn squeezing_diagrams(p: &Part) -> Vec<Diagram> {
    vec![
        grasp::seek_avoidance_diagram(p),
        grasp::offset_grasp(p),
        grasp::offset_grasp_plane2(p),
        grasp::squeeze_grasp(p),
        grasp::push_grasp(p),
    ]
}

fn attr(e: &El, k: &str) -> f64 {
    e.attrs[k].parse().unwrap()
}

/// The elements nested in element `i`.
fn inside(els: &[El], i: usize) -> Vec<&El> {
    els.iter().filter(|e| e.parents.contains(&i)).collect()
}

/// Indices of the elements of `class`.
fn indices_of(els: &[El], class: &str) -> Vec<usize> {
    (0..els.len())
        .filter(|&i| els[i].attrs.get("class").is_some_and(|c| c == class))
        .collect()
}

/// The texts nested in the (single) element of `class`.
fn texts_in<'a>(els: &'a [El], class: &str) -> Vec<&'a El> {
    let groups = indices_of(els, class);
    assert_eq!(groups.len(), 1, "{class}");
    inside(els, groups[0])
        .into_iter()
        .filter(|e| e.tag == "text")
        .collect()
}

/// The (delta, phi) where a region label sits (undoing `centred_text`'s baseline offset).
fn label_point(l: &El) -> (f64, f64) {
    let size = attr(l, "font-size");
    let (lx, ly) = (attr(l, "x"), attr(l, "y") - 0.35 * size);
    ((lx - X0) / SCALE, (Y0 + PLOT_H - ly) / SCALE)
}

const E1V3: Label = Label::Grasp {
    plane1: Feature::Edge(0),
    plane2: Feature::Vertex(2),
};
const V3E1: Label = Label::Grasp {
    plane1: Feature::Vertex(2),
    plane2: Feature::Edge(0),
};

/// Approximate box of a text element: `[x0, y0, x1, y1]`.
fn text_box(t: &El) -> [f64; 4] {
    let size = attr(t, "font-size");
    let w = text_width(&t.text, size);
    let (x, y) = (attr(t, "x"), attr(t, "y"));
    let x0 = match t.attrs.get("text-anchor").map(String::as_str) {
        Some("middle") => x - w / 2.0,
        Some("end") => x - w,
        _ => x,
    };
    [x0, y - 0.8 * size, x0 + w, y + 0.2 * size]
}

fn overlap(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// The endpoints of a `<line>`, rounded as the document writes them.
fn line_ends(e: &El) -> [[String; 2]; 2] {
    let a = |k: &str| e.attrs[k].clone();
    [[a("x1"), a("y1")], [a("x2"), a("y2")]]
}

/// The frame a viewer maps pointer positions with is the plot every drawing clips to: the
/// clip rectangle of a plain and of a guaranteed squeezing drawing spans (0..180) x (0..360)
/// in the frame.
#[test]
fn plot_frame_is_the_clipped_plot_of_every_drawing() {
    let tri = triangle();
    let f = crate::plot_frame();
    let d = grasp::squeeze_grasp(&tri);
    for svg in [
        diagram_svg(&tri, &push_stability(&tri)),
        crate::guaranteed_svg(&tri, &d, &d, Some(([90.0, 10.0], [5.0, 5.0]))),
    ] {
        let at = svg.find("id=\"sg-plot-clip\"").expect("a plot clip");
        let rect = &svg[at..at + svg[at..].find("/>").unwrap()];
        let attr = |name: &str| -> f64 {
            let key = format!(" {name}=\"");
            let i = rect.find(&key).unwrap() + key.len();
            rect[i..i + rect[i..].find('"').unwrap()].parse().unwrap()
        };
        let [x0, y1] = f.to_svg(0.0, 360.0);
        let [x1, y0] = f.to_svg(180.0, 0.0);
        assert!((attr("x") - x0).abs() < 0.01 && (attr("y") - y1).abs() < 0.01);
        assert!((attr("width") - (x1 - x0)).abs() < 0.01);
        assert!((attr("height") - (y0 - y1)).abs() < 0.01);
    }
}
