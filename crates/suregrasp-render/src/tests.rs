//! Structural tests of the rendered SVG: facts about the drawing that a wrong renderer would
//! get wrong (counts, classes, positions), not a byte-exact snapshot.

use std::collections::HashSet;

use suregrasp_core::contact_pairs::Feature;
use suregrasp_core::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label};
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

#[test]
fn triangle_diagram_has_the_papers_structure() {
    let tri = triangle();
    let d = push_stability(&tri);
    let doc = diagram_svg(&tri, &d);
    let els = elements(&doc);

    // Root: the declared size.
    let root = &els[0];
    assert_eq!(root.tag, "svg");
    assert_eq!(
        root.attrs["viewBox"],
        format!("0 0 {} {}", num(WIDTH), num(HEIGHT))
    );
    assert_eq!(root.attrs["font-family"], FONT_FAMILY);

    // Title line.
    let title = with_class(&els, "title");
    assert_eq!(title.len(), 1);
    assert_eq!(
        title[0].text,
        "triangle — push-stability — μ = 0.25, α = 14.04°"
    );

    // One region label per edge's region, e1's in both its pieces (below phi = 0 + alpha and
    // above 360 - alpha), each inside its own colour's region.
    let mut labels: Vec<&str> = with_class(&els, "region-label")
        .iter()
        .map(|e| e.text.as_str())
        .collect();
    labels.sort_unstable();
    assert_eq!(labels, ["e1", "e1", "e2", "e3"]);
    let regions = with_class(&els, "region");
    assert_eq!(regions.len(), 3);
    let fills: HashSet<&str> = regions.iter().map(|r| r.attrs["fill"].as_str()).collect();
    assert_eq!(fills.len(), 3, "distinct colours per region");

    // Every region label sits inside its own region: mapped back to (delta, phi), the diagram
    // locates it in the region of that name.
    for l in with_class(&els, "region-label") {
        let (lx, ly): (f64, f64) = (l.attrs["x"].parse().unwrap(), l.attrs["y"].parse().unwrap());
        // The text is centred on its spot: undo the baseline offset of `centred_text`.
        let ly = ly - 0.35 * attr(l, "font-size");
        let (delta, phi) = ((lx - X0) / SCALE, (Y0 + PLOT_H - ly) / SCALE);
        match d.locate(delta, phi) {
            suregrasp_core::diagram::Location::Inside(r) => {
                assert_eq!(label_name(d.regions[r].label), l.text, "({delta}, {phi})")
            }
            other => panic!("label {} at ({delta}, {phi}): {other:?}", l.text),
        }
    }

    // One dashed boundary, the end of e2's partial convergence at delta = 94.72 (the paper's
    // value), drawn exactly where the diagram puts it.
    let partial = with_class(&els, "boundary partial");
    assert_eq!(partial.len(), 1);
    assert!(partial[0].attrs.contains_key("stroke-dasharray"));
    let want: Vec<&Boundary> = d
        .boundaries
        .iter()
        .filter(|b| b.kind == BoundaryKind::Partial)
        .collect();
    assert_eq!(want.len(), 1);
    assert!((want[0].from[0] - 94.722).abs() < 1e-3);
    let s = segments(&partial[0].attrs["d"]);
    assert_eq!(s.len(), 1);
    let close = |p: [f32; 2], q: [f64; 2]| {
        let q = screen(q);
        (p[0] as f64 - q[0]).abs() < 0.01 && (p[1] as f64 - q[1]).abs() < 0.01
    };
    assert!(
        close(s[0].0, want[0].from) && close(s[0].1, want[0].to),
        "{s:?}"
    );

    // Three convergent boundaries, each a double line: pairs of parallel horizontal segments
    // 2.6 px apart; e1's (on the seam) is drawn at phi = 0 and at phi = 360.
    let conv = with_class(&els, "boundary convergent");
    assert_eq!(conv.len(), 3);
    let mut centres: Vec<f32> = Vec::new();
    for c in &conv {
        let s = segments(&c.attrs["d"]);
        assert!(s.len() == 2 || s.len() == 4, "{s:?}");
        for pair in s.chunks(2) {
            let (a, b) = (pair[0], pair[1]);
            assert_eq!(a.0[1], a.1[1], "horizontal");
            assert_eq!(b.0[1], b.1[1], "horizontal");
            assert!(((a.0[1] - b.0[1]).abs() - 2.6).abs() < 0.02);
            centres.push(0.5 * (a.0[1] + b.0[1]));
        }
    }
    centres.sort_by(f32::total_cmp);
    let mut want: Vec<f32> = [0.0, 360.0, tri.xi(1), tri.xi(2)]
        .iter()
        .map(|&p| y_of(p) as f32)
        .collect();
    want.sort_by(f32::total_cmp);
    for (c, w) in centres.iter().zip(&want) {
        assert!((c - w).abs() < 0.02, "{centres:?} vs {want:?}");
    }

    // Divergent boundaries are single lines: one segment per diagram boundary.
    let div = with_class(&els, "boundary divergent");
    let n_div = d
        .boundaries
        .iter()
        .filter(|b| b.kind == BoundaryKind::Divergent)
        .count();
    assert_eq!(div.len(), n_div);
    assert!(div.iter().all(|e| segments(&e.attrs["d"]).len() == 1));

    // Margin labels: e1 twice (0 and 360), e2, e3; bands V1, V3, V2 bottom to top.
    let mut edge_labels: Vec<&str> = with_class(&els, "edge-label")
        .iter()
        .map(|e| e.text.as_str())
        .collect();
    edge_labels.sort_unstable();
    assert_eq!(edge_labels, ["e1", "e1", "e2", "e3"]);
    let mut bands: Vec<(f64, &str)> = with_class(&els, "band-label")
        .iter()
        .map(|e| (-e.attrs["y"].parse::<f64>().unwrap(), e.text.as_str()))
        .collect();
    bands.sort_by(|a, b| a.0.total_cmp(&b.0));
    let names: Vec<&str> = bands.iter().map(|b| b.1).collect();
    assert_eq!(names, ["V1", "V3", "V2"]);

    // The part: three coloured edges with matching label colours, vertices with input indices,
    // the COF.
    assert_eq!(with_class(&els, "part-edge").len(), 3);
    let part_labels = with_class(&els, "part-edge-label");
    assert_eq!(part_labels.len(), 3);
    for k in 0..3 {
        let l = part_labels
            .iter()
            .find(|e| e.text == format!("e{}", k + 1))
            .unwrap();
        assert_eq!(l.attrs["fill"], edge_colour(k).text);
    }
    let texts: Vec<&str> = els
        .iter()
        .filter(|e| e.tag == "text")
        .map(|e| e.text.as_str())
        .collect();
    for s in ["input #0", "input #1", "input #2", "V1", "V2", "V3", "COF"] {
        assert!(texts.contains(&s), "{s}");
    }
    assert_eq!(with_class(&els, "cof").len(), 1);
    // No rolls region for this part.
    assert!(!doc.contains("data-label=\"rolls\""));
}

#[test]
fn octagon_rolls_outside_the_middle_strip() {
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = (22.5 + 45.0 * k as f64).to_radians();
            [a.cos(), a.sin()]
        })
        .collect();
    let (oct, _) = Part::new("octagon", &pts, None, 1.0).unwrap();
    let d = push_stability(&oct);
    let doc = diagram_svg(&oct, &d);
    let els = elements(&doc);
    let rolls: Vec<&El> = with_class(&els, "region")
        .into_iter()
        .filter(|e| e.attrs["data-label"] == "rolls")
        .collect();
    assert_eq!(rolls.len(), 1);
    assert_eq!(rolls[0].attrs["fill"], "url(#sg-rolls-hatch)");
    // Two strips: delta (0, 67.5) and (112.5, 180).
    let xs: Vec<f32> = segments(&rolls[0].attrs["d"])
        .iter()
        .flat_map(|s| [s.0[0], s.1[0]])
        .collect();
    for want in [0.0, 67.5, 112.5, 180.0] {
        let x = x_of(want) as f32;
        assert!(xs.iter().any(|v| (v - x).abs() < 0.01), "{want}");
    }
    let labels: Vec<&str> = with_class(&els, "region-label")
        .iter()
        .map(|e| e.text.as_str())
        .collect();
    assert!(labels.contains(&"rolls"));
    // Every edge's region and both pieces of e1's and of the rolling region (either side of
    // the stable middle strip).
    assert_eq!(labels.len(), 11, "{labels:?}");
}

#[test]
fn many_sided_parts_drop_per_feature_labels() {
    let pts: Vec<[f64; 2]> = (0..60)
        .map(|k| {
            let a = (6.0 * k as f64 + 1.0).to_radians();
            [2.0 * a.cos(), a.sin()]
        })
        .collect();
    let (p, _) = Part::new("ellipse", &pts, None, 0.3).unwrap();
    let doc = diagram_svg(&p, &push_stability(&p));
    let els = elements(&doc);
    assert!(with_class(&els, "edge-label").is_empty());
    assert!(with_class(&els, "band-label").is_empty());
    let part_labels: Vec<&str> = with_class(&els, "part-edge-label")
        .iter()
        .map(|e| e.text.as_str())
        .collect();
    assert_eq!(part_labels.len(), 1);
    assert!(part_labels[0].starts_with("e1 from V1 (input #"));
    assert!(with_class(&els, "part-vertex-label").is_empty());
    assert_eq!(with_class(&els, "part-edge").len(), 60);
}

// ----- squeezing diagrams --------------------------------------------------------------------

use suregrasp_core::grasp;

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

#[test]
fn triangle_squeeze_grasp_has_two_labelled_grasps_and_their_sketches() {
    let tri = triangle();
    let d = grasp::squeeze_grasp(&tri);
    let doc = diagram_svg(&tri, &d);
    let els = elements(&doc);
    assert_eq!(
        with_class(&els, "title")[0].text,
        "triangle — squeeze-grasp — μ = 0.25, α = 14.04°"
    );

    // Exactly two region labels, each inside the region of its name.
    let labels = with_class(&els, "region-label");
    let mut names: Vec<&str> = labels.iter().map(|e| e.text.as_str()).collect();
    names.sort_unstable();
    // (e1,V3) is labelled in both its pieces, at the bottom and the top.
    assert_eq!(names, ["(V3,e1)", "(e1,V3)", "(e1,V3)"]);
    for l in &labels {
        let (delta, phi) = label_point(l);
        match d.locate(delta, phi) {
            suregrasp_core::diagram::Location::Inside(r) => {
                assert_eq!(label_name(d.regions[r].label), l.text, "({delta}, {phi})")
            }
            other => panic!("label {} at ({delta}, {phi}): {other:?}", l.text),
        }
    }
    // Shaded by grasp: (e1,V3) is the part's first seek line, (V3,e1) the second.
    for r in with_class(&els, "region") {
        let k = match r.attrs["data-label"].as_str() {
            "(e1,V3)" => 0,
            "(V3,e1)" => 1,
            other => panic!("{other}"),
        };
        assert_eq!(r.attrs["fill"], edge_colour(k).fill);
    }
    assert!(with_class(&els, "empty-note").is_empty());

    // Two final-configuration sketches, labelled like the regions, each with two fingers and
    // its two contacts.
    let sketches = indices_of(&els, "grasp-sketch");
    let mut sk: Vec<&str> = sketches
        .iter()
        .map(|&i| els[i].attrs["data-label"].as_str())
        .collect();
    sk.sort_unstable();
    assert_eq!(sk, ["(V3,e1)", "(e1,V3)"]);
    for &i in &sketches {
        let kids = inside(&els, i);
        let label = &els[i].attrs["data-label"];
        let caption: Vec<&&El> = kids
            .iter()
            .filter(|e| e.attrs.get("class").is_some_and(|c| c == "sketch-label"))
            .collect();
        assert_eq!(caption.len(), 1);
        assert_eq!(&caption[0].text, label);
        let finger = |plane: &str| -> &El {
            let f: Vec<&&El> = kids
                .iter()
                .filter(|e| {
                    e.attrs.get("class").is_some_and(|c| c == "finger")
                        && e.attrs["data-plane"] == plane
                })
                .collect();
            assert_eq!(f.len(), 1);
            f[0]
        };
        let contact = |plane: &str| -> &El {
            let f: Vec<&&El> = kids
                .iter()
                .filter(|e| {
                    e.attrs.get("class").is_some_and(|c| c == "contact")
                        && e.attrs["data-plane"] == plane
                })
                .collect();
            assert_eq!(f.len(), 1);
            f[0]
        };
        let (f1, f2) = (finger("1"), finger("2"));
        // Plane #1 below (larger y), the two parallel.
        assert!(attr(f1, "y") > attr(f2, "y"));
        assert_eq!(f1.attrs["x"], f2.attrs["x"]);
        assert_eq!(f1.attrs["width"], f2.attrs["width"]);
        let (c1, c2) = (contact("1"), contact("2"));
        // The contacts touch their fingers: plane #1's top, plane #2's bottom.
        let top1 = attr(f1, "y");
        let bottom2 = attr(f2, "y") + sketches::FINGER_W;
        let near = |a: f64, b: f64| (a - b).abs() < 0.02;
        let (edge, vertex, edge_y, vertex_y) = if label == "(e1,V3)" {
            (c1, c2, top1, bottom2)
        } else {
            (c2, c1, bottom2, top1)
        };
        assert_eq!(edge.tag, "line");
        assert_eq!(edge.attrs["data-feature"], "e1");
        assert!(near(attr(edge, "y1"), edge_y) && near(attr(edge, "y2"), edge_y));
        assert_eq!(vertex.tag, "circle");
        assert_eq!(vertex.attrs["data-feature"], "V3");
        assert!(near(attr(vertex, "cy"), vertex_y));
        // The sketch is the grasp's colour.
        let k = if label == "(e1,V3)" { 0 } else { 1 };
        assert_eq!(edge.attrs["stroke"], edge_colour(k).stroke);
        // The part in the grasp: V3 (0-based 2) lies right of V1 in the (e1,V3) sketch
        // (plane direction e1) and left of it in the (V3,e1) one (turned by 180).
        let part = kids
            .iter()
            .find(|e| e.attrs.get("class").is_some_and(|c| c == "sketch-part"))
            .unwrap();
        let segs = segments(&part.attrs["d"]);
        let mut pts: Vec<[f32; 2]> = segs.iter().map(|s| s.0).collect();
        pts.push(segs.last().unwrap().1);
        assert_eq!(pts.len(), 3);
        if k == 0 {
            assert!(pts[0][0] < pts[1][0] && pts[0][0] < pts[2][0]);
        } else {
            assert!(pts[0][0] > pts[1][0] && pts[0][0] > pts[2][0]);
        }
    }

    // Seek lines, heavy dashed, across the diagram at phi 0 (drawn at 0 and 360) and 180.
    let mut ys: Vec<f32> = Vec::new();
    for b in with_class(&els, "boundary seek") {
        assert!(b.attrs.contains_key("stroke-dasharray"));
        for (a, c) in segments(&b.attrs["d"]) {
            assert_eq!(a[1], c[1]);
            assert_eq!((a[0], c[0]), (x_of(0.0) as f32, x_of(180.0) as f32));
            ys.push(a[1]);
        }
    }
    ys.sort_by(f32::total_cmp);
    assert_eq!(ys, [360.0, 180.0, 0.0].map(|p| y_of(p) as f32).to_vec());
}

#[test]
fn plane2_axes_on_squeezing_diagrams_only() {
    let tri = triangle();
    let els = elements(&diagram_svg(&tri, &push_stability(&tri)));
    assert!(with_class(&els, "axis-right").is_empty());
    assert!(with_class(&els, "axis-top").is_empty());
    assert!(with_class(&els, "grasp-sketch").is_empty());
    assert!(!els.iter().any(|e| e.text.contains("φ₂")));
    for d in squeezing_diagrams(&tri) {
        let els = elements(&diagram_svg(&tri, &d));
        // Right: phi2 = phi1 + 180, one number per tick.
        let right = texts_in(&els, "axis-right");
        let at = |phi1: f64| -> Vec<&str> {
            right
                .iter()
                .filter(|t| (attr(t, "y") - (y_of(phi1) + 0.35 * TICK_SIZE)).abs() < 0.01)
                .map(|t| t.text.as_str())
                .collect()
        };
        assert_eq!(at(0.0), ["180"]);
        assert_eq!(at(90.0), ["270"]);
        assert_eq!(at(180.0), ["0/360"]);
        assert_eq!(at(270.0), ["90"]);
        assert_eq!(at(360.0), ["180"]);
        assert!(right.iter().any(|t| t.text == "φ₂ (deg)"));
        // Top: delta2 = 180 - delta1, reversed.
        let top = texts_in(&els, "axis-top");
        let at = |delta1: f64| -> Vec<&str> {
            top.iter()
                .filter(|t| (attr(t, "x") - x_of(delta1)).abs() < 0.01)
                .map(|t| t.text.as_str())
                .collect()
        };
        assert_eq!(at(0.0), ["180"]);
        assert_eq!(at(60.0), ["120"]);
        assert_eq!(at(180.0), ["0"]);
        assert!(top.iter().any(|t| t.text == "δ₂ (deg)"));
        // Plane #1's titles say so.
        let texts: Vec<&str> = els.iter().map(|e| e.text.as_str()).collect();
        assert!(texts.contains(&"φ₁ (deg)") && texts.contains(&"δ₁ (deg)"));
        // The title names the kind.
        let want = format!("triangle — {} — μ = 0.25, α = 14.04°", d.kind.name());
        assert_eq!(with_class(&els, "title")[0].text, want);
    }
}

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

#[test]
fn edge_labels_clear_the_phi2_axis() {
    for p in [triangle(), pentagon(), rectangle()] {
        let els = elements(&diagram_svg(&p, &grasp::squeeze_grasp(&p)));
        let numbers: Vec<[f64; 4]> = texts_in(&els, "axis-right")
            .iter()
            .filter(|t| !t.text.contains("deg"))
            .map(|t| text_box(t))
            .collect();
        assert_eq!(numbers.len(), 13);
        let title = texts_in(&els, "axis-right")
            .into_iter()
            .find(|t| t.text.contains("deg"))
            .map(|t| attr(t, "x"))
            .unwrap();
        let labels = with_class(&els, "edge-label");
        assert_eq!(labels.len(), p.len() + 1);
        for l in labels {
            let b = text_box(l);
            assert!(b[0] >= x_of(180.0) + SQ_AXIS_ROOM, "{}: {b:?}", p.name());
            // Clear of the rotated phi2 title (about half a line either side of its x).
            assert!(b[2] < title - AXIS_TITLE_SIZE * 0.6, "{}: {b:?}", p.name());
            for n in &numbers {
                assert!(!overlap(b, *n), "{}: {} {b:?} {n:?}", p.name(), l.text);
            }
        }
        // The lines reach their labels: one dotted extension per label, across the numbers.
        let ext = with_class(&els, "edge-extension");
        assert_eq!(ext.len(), 1);
        let segs = segments(&ext[0].attrs["d"]);
        assert_eq!(segs.len(), p.len() + 1);
        for (a, b) in segs {
            assert_eq!(a[0], x_of(180.0) as f32);
            assert_eq!(b[0], (x_of(180.0) + SQ_AXIS_ROOM) as f32);
        }
    }
}

#[test]
fn triangle_seek_avoidance_hatches_the_avoidance_regions() {
    let tri = triangle();
    let d = grasp::seek_avoidance_diagram(&tri);
    let doc = diagram_svg(&tri, &d);
    let els = elements(&doc);
    // The hatch pattern is defined, and used for exactly the two avoidance regions.
    let pattern: Vec<&El> = els
        .iter()
        .filter(|e| e.tag == "pattern" && e.attrs["id"] == "sg-avoid-hatch")
        .collect();
    assert_eq!(pattern.len(), 1);
    let regions = with_class(&els, "region");
    let hatched: Vec<&&El> = regions
        .iter()
        .filter(|r| r.attrs["fill"] == "url(#sg-avoid-hatch)")
        .collect();
    let mut names: Vec<&str> = hatched
        .iter()
        .map(|r| r.attrs["data-label"].as_str())
        .collect();
    names.sort_unstable();
    assert_eq!(names, ["wedged (V1,V2)", "wedged (V2,V1)"]);
    // The bands (75.96, 104.04) and (255.96, 284.04), full width.
    let mut bands: Vec<(f32, f32)> = hatched
        .iter()
        .map(|r| {
            let ys: Vec<f32> = segments(&r.attrs["d"]).iter().map(|s| s.0[1]).collect();
            let xs: Vec<f32> = segments(&r.attrs["d"]).iter().map(|s| s.0[0]).collect();
            assert!(xs.contains(&(x_of(0.0) as f32)) && xs.contains(&(x_of(180.0) as f32)));
            (
                ys.iter().copied().fold(f32::MAX, f32::min),
                ys.iter().copied().fold(f32::MIN, f32::max),
            )
        })
        .collect();
    bands.sort_by(|a, b| b.0.total_cmp(&a.0));
    for ((top, bottom), (lo, hi)) in bands.iter().zip([(75.96, 104.04), (255.96, 284.04)]) {
        assert!((*bottom as f64 - y_of(lo)).abs() < 0.05, "{bands:?}");
        assert!((*top as f64 - y_of(hi)).abs() < 0.05, "{bands:?}");
    }
    // Their edges as thin lines, four of them.
    let edges: usize = with_class(&els, "boundary avoidance")
        .iter()
        .map(|e| segments(&e.attrs["d"]).len())
        .sum();
    assert_eq!(edges, 4);
    // Basins only lightly shaded, by their grasp.
    for r in regions
        .iter()
        .filter(|r| !r.attrs["fill"].starts_with("url("))
    {
        let k = match r.attrs["data-label"].as_str() {
            "(e1,V3)" => 0,
            "(V3,e1)" => 1,
            other => panic!("{other}"),
        };
        assert_eq!(r.attrs["fill"], edge_colour(k).light);
    }
    // Dashed seek lines at 0 (and 360) and 180.
    let seeks: Vec<f32> = with_class(&els, "boundary seek")
        .iter()
        .flat_map(|b| segments(&b.attrs["d"]))
        .map(|s| s.0[1])
        .collect();
    assert_eq!(seeks.len(), 3);
    for phi in [0.0, 180.0, 360.0] {
        assert!(seeks.contains(&(y_of(phi) as f32)), "{phi}");
    }
    assert_eq!(with_class(&els, "grasp-sketch").len(), 2);
    assert_eq!(
        with_class(&els, "title")[0].text,
        "triangle — seek-avoidance — μ = 0.25, α = 14.04°"
    );
}

#[test]
fn a_grasp_has_one_colour_in_every_diagram_of_the_part() {
    let tri = triangle();
    for d in squeezing_diagrams(&tri) {
        let els = elements(&diagram_svg(&tri, &d));
        let pale = d.kind == DiagramKind::SeekAvoidance;
        for (label, k) in [(E1V3, 0), (V3E1, 1)] {
            let c = edge_colour(k);
            let name = label_name(label);
            let fills: HashSet<&str> = with_class(&els, "region")
                .iter()
                .filter(|r| r.attrs["data-label"] == name)
                .map(|r| r.attrs["fill"].as_str())
                .collect();
            let want = if pale {
                c.light.as_str()
            } else {
                c.fill.as_str()
            };
            assert_eq!(fills, HashSet::from([want]), "{} {name}", d.kind.name());
            let sketch = indices_of(&els, "grasp-sketch")
                .into_iter()
                .find(|&i| els[i].attrs["data-label"] == name)
                .unwrap();
            let cell = inside(&els, sketch)
                .into_iter()
                .find(|e| e.attrs.get("class").is_some_and(|c| c == "sketch-cell"))
                .unwrap();
            assert_eq!(cell.attrs["fill"], c.light);
            assert_eq!(cell.attrs["stroke"], c.stroke);
        }
    }
}

#[test]
fn push_grasp_shows_the_seek_lines() {
    let tri = triangle();
    let d = grasp::push_grasp(&tri);
    assert!(!d.boundaries.iter().any(|b| b.kind == BoundaryKind::Seek));
    let els = elements(&diagram_svg(&tri, &d));
    let mut ys: Vec<f32> = with_class(&els, "boundary seek")
        .iter()
        .flat_map(|b| segments(&b.attrs["d"]))
        .map(|s| s.0[1])
        .collect();
    ys.sort_by(f32::total_cmp);
    assert_eq!(ys, [360.0, 180.0, 0.0].map(|p| y_of(p) as f32).to_vec());
    // Region outlines thin and solid.
    let outlines = with_class(&els, "boundary outline");
    assert!(!outlines.is_empty());
    for o in outlines {
        assert!(!o.attrs.contains_key("stroke-dasharray"));
        assert!(attr(o, "stroke-width") <= 1.0);
    }
}

#[test]
fn an_empty_diagram_says_so() {
    let p = pentagon();
    let d = grasp::squeeze_grasp(&p);
    assert!(d.regions.is_empty());
    let els = elements(&diagram_svg(&p, &d));
    let note = indices_of(&els, "empty-note");
    assert_eq!(note.len(), 1);
    let texts: Vec<&str> = inside(&els, note[0])
        .iter()
        .filter(|e| e.tag == "text")
        .map(|e| e.text.as_str())
        .collect();
    assert_eq!(texts, ["no guaranteed move"]);
    // In the plot.
    let t = inside(&els, note[0])
        .into_iter()
        .find(|e| e.tag == "text")
        .unwrap();
    let (x, y) = (attr(t, "x"), attr(t, "y"));
    assert!(x > X0 && x < X0 + PLOT_W && y > Y0 && y < Y0 + PLOT_H);
    assert!(with_class(&els, "region").is_empty());
    assert!(with_class(&els, "grasp-sketch").is_empty());
    // The diagrams with regions have no such note.
    for d in squeezing_diagrams(&p)
        .into_iter()
        .filter(|d| !d.regions.is_empty())
    {
        let els = elements(&diagram_svg(&p, &d));
        assert!(
            with_class(&els, "empty-note").is_empty(),
            "{}",
            d.kind.name()
        );
    }
}

#[test]
fn every_sketch_fits_in_the_document() {
    for p in [triangle(), pentagon(), rectangle()] {
        for d in squeezing_diagrams(&p) {
            let doc = diagram_svg(&p, &d);
            let els = elements(&doc);
            let (w, h) = (attr(&els[0], "width"), attr(&els[0], "height"));
            let grasps: HashSet<Label> = d
                .regions
                .iter()
                .map(|r| r.label)
                .filter(|l| matches!(l, Label::Grasp { .. }))
                .collect();
            let cells = with_class(&els, "sketch-cell");
            assert_eq!(cells.len(), grasps.len(), "{} {}", p.name(), d.kind.name());
            let mut boxes: Vec<[f64; 4]> = Vec::new();
            for c in cells {
                let b = [
                    attr(c, "x"),
                    attr(c, "y"),
                    attr(c, "x") + attr(c, "width"),
                    attr(c, "y") + attr(c, "height"),
                ];
                assert!(b[0] >= SQ_PANEL_X && b[2] <= w && b[3] <= h, "{b:?}");
                // Below the part drawing, not on one another.
                assert!(b[1] >= PANEL_Y + SQ_PART_H);
                assert!(boxes.iter().all(|o| !overlap(*o, b)));
                boxes.push(b);
            }
            // The document grows to hold everything (prose widths are only estimated, so
            // only where texts start is checked across).
            for t in els.iter().filter(|e| e.tag == "text") {
                let b = text_box(t);
                assert!(b[3] <= h && b[0] < w, "{} {}", t.text, d.kind.name());
            }
        }
    }
}

/// The endpoints of a `<line>`, rounded as the document writes them.
fn line_ends(e: &El) -> [[String; 2]; 2] {
    let a = |k: &str| e.attrs[k].clone();
    [[a("x1"), a("y1")], [a("x2"), a("y2")]]
}

#[test]
fn untouchable_edges_are_marked_exactly_when_avoided() {
    let tri = triangle();
    let mut diagrams = vec![push_stability(&tri)];
    diagrams.extend(squeezing_diagrams(&tri));
    for d in &diagrams {
        let kind = d.kind.name();
        let plain = diagram_svg(&tri, d);
        assert!(!plain.contains("untouchable"), "{kind}");
        assert_eq!(
            diagram_svg_with(&tri, d, &Options::default()),
            plain,
            "{kind}"
        );
        // Out-of-range indices are ignored; with nothing left, nothing is marked.
        assert_eq!(
            diagram_svg_with(&tri, d, &Options { avoid: &[3, 7] }),
            plain,
            "{kind}"
        );

        // Edge e2 (0-based 1, input vertices 1-2), given twice.
        let doc = diagram_svg_with(&tri, d, &Options { avoid: &[1, 1] });
        let els = elements(&doc);
        let (w, h) = (attr(&els[0], "width"), attr(&els[0], "height"));
        let marks = indices_of(&els, "untouchable-edge");
        let sketches = indices_of(&els, "grasp-sketch");
        let part_at = indices_of(&els, "part")[0];
        // One mark in the part drawing, one in every final-configuration sketch.
        assert_eq!(marks.len(), 1 + sketches.len(), "{kind}");
        if kind != "push-stability" && kind != "seek-avoidance" {
            assert!(!sketches.is_empty(), "{kind}: the test has teeth");
        }
        for &m in &marks {
            assert_eq!(els[m].attrs["data-edge"], "e2", "{kind}");
            let in_part = els[m].parents.contains(&part_at);
            let in_sketch = sketches.iter().any(|s| els[m].parents.contains(s));
            assert!(in_part != in_sketch, "{kind}: a mark is in one drawing");
        }
        // The part drawing's mark lies exactly on the drawn edge e2.
        let edge = with_class(&els, "part-edge")
            .into_iter()
            .find(|e| e.attrs["data-edge"] == "e2")
            .unwrap();
        let panel_mark = marks
            .iter()
            .find(|&&m| els[m].parents.contains(&part_at))
            .unwrap();
        let lines: Vec<&El> = inside(&els, *panel_mark)
            .into_iter()
            .filter(|e| e.tag == "line")
            .collect();
        assert_eq!(lines.len(), 2, "{kind}: band and dashes");
        for l in &lines {
            assert_eq!(line_ends(l), line_ends(edge), "{kind}");
        }
        assert!(lines
            .iter()
            .any(|l| l.attrs["stroke"] == style::UNTOUCHABLE
                && l.attrs.contains_key("stroke-dasharray")));
        // The legend row, inside the document.
        let legend = indices_of(&els, "untouchable-legend");
        assert_eq!(legend.len(), 1, "{kind}");
        let texts: Vec<&El> = inside(&els, legend[0])
            .into_iter()
            .filter(|e| e.tag == "text")
            .collect();
        assert_eq!(texts[0].text, "untouchable: e2 (input 1-2)", "{kind}");
        for t in &texts {
            let b = text_box(t);
            assert!(b[3] <= h && b[0] < w, "{kind}: {}", t.text);
        }
        // Everything else is the plain drawing: the same regions.
        assert_eq!(
            with_class(&els, "region").len(),
            with_class(&elements(&plain), "region").len()
        );
    }
}

#[test]
fn several_untouchable_edges_share_the_legend_two_a_line() {
    let tri = triangle();
    let d = grasp::squeeze_grasp(&tri);
    let doc = diagram_svg_with(&tri, &d, &Options { avoid: &[2, 0, 1] });
    let els = elements(&doc);
    let legend = indices_of(&els, "untouchable-legend")[0];
    let texts: Vec<String> = inside(&els, legend)
        .into_iter()
        .filter(|e| e.tag == "text")
        .map(|e| e.text.clone())
        .collect();
    assert_eq!(
        texts,
        [
            "untouchable: e1 (input 0-1), e2 (input 1-2),",
            "e3 (input 2-0)",
            "no move may lie a finger flat on them (Section VII).",
        ]
    );
    let marked: Vec<String> = with_class(&els, "untouchable-edge")
        .iter()
        .filter(|e| e.parents.contains(&indices_of(&els, "part")[0]))
        .map(|e| e.attrs["data-edge"].clone())
        .collect();
    assert_eq!(marked, ["e1", "e2", "e3"]);
}

#[test]
fn guaranteed_drawings_mark_untouchable_edges_above_the_uncertainty_legend() {
    use suregrasp_core::uncertainty::{guaranteed, Uncertainty};
    let tri = triangle();
    let u = Uncertainty {
        phi: 3.0,
        ..Uncertainty::exact(0.25)
    };
    let nominal = grasp::squeeze_grasp(&tri);
    let g = guaranteed(&tri, DiagramKind::SqueezeGrasp, &u);
    let chosen = Some(([90.0, 0.0], [0.0, 3.0]));
    let plain = guaranteed_svg_with_caption(&tri, &nominal, &g, chosen, "under phi 3");
    assert!(!plain.contains("untouchable"));
    assert_eq!(
        guaranteed_svg_with(
            &tri,
            &nominal,
            &g,
            chosen,
            "under phi 3",
            &Options::default()
        ),
        plain
    );
    let doc = guaranteed_svg_with(
        &tri,
        &nominal,
        &g,
        chosen,
        "under phi 3",
        &Options { avoid: &[2] },
    );
    let els = elements(&doc);
    assert!(!with_class(&els, "untouchable-edge").is_empty());
    let rows = indices_of(&els, "untouchable-legend");
    let unc = indices_of(&els, "uncertainty-legend");
    assert_eq!((rows.len(), unc.len()), (1, 1));
    let first_y = |i: usize| {
        inside(&els, i)
            .into_iter()
            .find(|e| e.tag == "text")
            .map(|e| attr(e, "y"))
            .unwrap()
    };
    assert!(
        first_y(rows[0]) < first_y(unc[0]),
        "the rows do not overlap"
    );
    assert!(doc.contains("untouchable: e3 (input 2-0)"));
}
