//! The squeezing diagrams (Figures 29, 42, 44-46, 58): labels, sketches, axes, colours.

use super::*;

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
    // The core's push-grasp diagram carries its seek lines; the picture draws each once.
    assert!(d.boundaries.iter().any(|b| b.kind == BoundaryKind::Seek));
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
