//! Pictures a reader can read (issue 16, item 2): every region of every diagram of the shipped
//! parts is labelled in it (or by a leader line ending in it), no two texts overlap, empty
//! regions are neither labelled nor sketched, colours run out into patterns, and a non-convex
//! part keeps its notch.

mod common;

use std::collections::HashSet;

use common::*;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{DiagramKind, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
use suregrasp_core::uncertainty::{guaranteed, Uncertainty};
use suregrasp_core::{feature::Feature, grasp};
use suregrasp_render::{
    diagram_svg, diagram_svg_with, guaranteed_svg_with, svg_to_png, DrawOptions, Options,
};

/// The region name as drawn (`e2`, `(e1,V3)`, `wedged (V1,V2)`, `rolls`).
fn name(label: Label) -> String {
    let f = |x: Feature| match x {
        Feature::Edge(k) => format!("e{}", k + 1),
        Feature::Vertex(i) => format!("V{}", i + 1),
    };
    match label {
        Label::Edge { edge } => format!("e{}", edge + 1),
        Label::Rolls => "rolls".to_string(),
        Label::Grasp { plane1, plane2 } => format!("({},{})", f(plane1), f(plane2)),
        Label::Wedged { plane1, plane2 } => format!("wedged ({},{})", f(plane1), f(plane2)),
    }
}

/// Where a point of a diagram lies: the name of its region, if inside one.
fn located(d: &suregrasp_core::diagram::Diagram, p: [f64; 2]) -> Option<String> {
    match d.locate(p[0], p[1]) {
        Location::Inside(i) => Some(name(d.regions[i].label)),
        _ => None,
    }
}

fn near(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
}

#[test]
fn every_region_of_every_shipped_diagram_has_a_label_in_it() {
    let mut leaders = 0;
    let mut inside = 0;
    for p in shipped_parts() {
        for d in all_diagrams(&p) {
            let what = format!("{} {}", p.name(), d.kind.name());
            let doc = diagram_svg(&p, &d);
            let els = elements(&doc);
            let f = frame(&els);
            let mut labelled: HashSet<String> = HashSet::new();
            // Labels inside regions: their anchor (the text's centre) lies in the region named.
            for t in els
                .iter()
                .filter(|e| e.has_class("region-label") && !e.has_class("callout"))
            {
                let a = anchor(t);
                assert_eq!(t.attrs["data-label"], t.text, "{what}");
                assert_eq!(
                    located(&d, a).as_deref(),
                    Some(t.text.as_str()),
                    "{what}: {a:?}"
                );
                // The anchor is where the text is drawn (centred, 0.35 em under the baseline).
                let at = [t.num("x"), t.num("y") - 0.35 * t.num("font-size")];
                assert!(near(at, to_screen(f, a), 0.02), "{what}: {at:?} vs {a:?}");
                // The text stays inside the plot.
                let b = text_box(t);
                assert!(b[0] >= f[0] && b[2] <= f[0] + f[2], "{what}: {}", t.text);
                assert!(b[1] >= f[1] && b[3] <= f[1] + f[3], "{what}: {}", t.text);
                labelled.insert(t.text.clone());
                inside += 1;
            }
            // Callouts: the leader of that name ends in the region named, where its dot is.
            for t in els.iter().filter(|e| e.has_class("callout")) {
                let a = anchor(t);
                assert_eq!(
                    located(&d, a).as_deref(),
                    Some(t.text.as_str()),
                    "{what}: {a:?}"
                );
                let leader = els
                    .iter()
                    .position(|e| {
                        e.has_class("leader")
                            && e.attrs["data-label"] == t.text
                            && e.attrs["data-anchor"] == t.attrs["data-anchor"]
                    })
                    .unwrap_or_else(|| panic!("{what}: no leader for {}", t.text));
                let kids: Vec<&El> = els.iter().filter(|e| e.parents.contains(&leader)).collect();
                let line = kids.iter().find(|e| e.has_class("leader-line")).unwrap();
                let pts = path_points(&line.attrs["d"]);
                let end = *pts.last().unwrap();
                assert!(near(end, to_screen(f, a), 0.02), "{what}: {end:?}");
                // It starts beside its text, right of the plot.
                assert!(pts[0][0] > f[0] + f[2] && pts[0][0] <= t.num("x"), "{what}");
                assert!((pts[0][1] - (t.num("y") - 0.35 * t.num("font-size"))).abs() < 0.02);
                let dot = kids.iter().find(|e| e.has_class("leader-anchor")).unwrap();
                assert!(near([dot.num("cx"), dot.num("cy")], end, 0.02), "{what}");
                labelled.insert(t.text.clone());
                leaders += 1;
            }
            // Every region with area has at least one; regions without area have none.
            for r in &d.regions {
                let n = name(r.label);
                let drawn = r.region.area() > 1e-9 && !r.region.polygons().is_empty();
                assert_eq!(labelled.contains(&n), drawn, "{what}: {n}");
            }
        }
    }
    // The test has teeth: both kinds occur among the shipped diagrams.
    assert!(
        leaders >= 5 && inside >= 50,
        "{leaders} leaders, {inside} inside"
    );
}

#[test]
fn no_two_texts_overlap() {
    let mut docs: Vec<(String, String)> = Vec::new();
    for p in shipped_parts() {
        for d in all_diagrams(&p) {
            docs.push((
                format!("{} {}", p.name(), d.kind.name()),
                diagram_svg(&p, &d),
            ));
        }
    }
    // With untouchable edges, under uncertainty, and a non-convex part with its outline.
    let tri = &shipped_parts()[0];
    for d in all_diagrams(tri) {
        let doc = diagram_svg_with(tri, &d, &Options { avoid: &[1, 2] });
        docs.push((format!("triangle avoiding {}", d.kind.name()), doc));
    }
    let u = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };
    for kind in [DiagramKind::PushStability, DiagramKind::SqueezeGrasp] {
        let nominal = all_diagrams(tri)
            .into_iter()
            .find(|d| d.kind == kind)
            .unwrap();
        let g = guaranteed(tri, kind, &u);
        let doc = guaranteed_svg_with(
            tri,
            &nominal,
            &g,
            Some(([90.0, 0.0], [5.0, 55.0])),
            "under Brost's Figure 3 uncertainty: mu 0.15 to 0.35, gripper +-5, part +-50, direction +-5 degrees",
            &Options { avoid: &[0] },
        );
        docs.push((format!("triangle guaranteed {}", kind.name()), doc));
    }
    let (bracket, _) = Part::new("bracket", &BRACKET, None, 0.3).unwrap();
    // With a COF region too: the labels keep off its outline as well.
    let region = CofRegion::Disk {
        center: bracket.cof(),
        radius: 0.8,
    };
    let opts = DrawOptions {
        avoid: &[2],
        input_outline: Some(&BRACKET),
        cof_region: Some(&region),
    };
    for d in all_diagrams(&bracket) {
        let doc = diagram_svg_with(&bracket, &d, opts);
        docs.push((format!("bracket {}", d.kind.name()), doc));
    }
    // A many-sided part (no per-feature labels but e1's) and a part with 12 edges (callouts,
    // patterned colours, crowded part labels).
    for (n, what) in [(60usize, "60-gon"), (12, "12-gon")] {
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let a = (360.0 / n as f64 * k as f64 + 1.0).to_radians();
                [2.0 * a.cos(), a.sin()]
            })
            .collect();
        let (p, _) = Part::new(what, &pts, None, 0.3).unwrap();
        for d in all_diagrams(&p) {
            docs.push((format!("{what} {}", d.kind.name()), diagram_svg(&p, &d)));
        }
    }
    let mut checked = 0;
    for (what, doc) in &docs {
        let bad = overlapping_texts(doc);
        assert!(bad.is_empty(), "{what}: {}", bad.join("\n"));
        checked += elements(doc).iter().filter(|e| e.tag == "text").count();
    }
    assert!(checked > 3000, "{checked}");
}

#[test]
fn the_overlap_test_has_teeth() {
    // Two texts drawn over one another are found.
    let doc = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="40"><text x="10" y="20" font-size="12">input #4</text><text x="30" y="22" font-size="12" font-weight="bold">e4</text><text x="10" y="38" font-size="12">clear</text></svg>"#;
    let bad = overlapping_texts(doc);
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].contains("input #4") && bad[0].contains("e4"));
}

#[test]
fn empty_regions_are_neither_labelled_nor_sketched() {
    // The octagon's seek/avoidance basins are lines (area 0): eight grasps with no room.
    let oct = &shipped_parts()[3];
    let d = grasp::seek_avoidance_diagram(oct);
    let empty: Vec<String> = d
        .regions
        .iter()
        .filter(|r| r.region.polygons().is_empty())
        .map(|r| name(r.label))
        .collect();
    assert_eq!(empty.len(), 8, "{empty:?}");
    let els = elements(&diagram_svg(oct, &d));
    for n in &empty {
        assert!(
            !els.iter().any(|e| e.attrs.get("data-label") == Some(n)),
            "{n} is drawn"
        );
    }
    assert!(!els.iter().any(|e| e.has_class("grasp-sketch")));
    // The push-grasp diagram of the same part has all eight grasps, sketched once each.
    let d = grasp::push_grasp(oct);
    let els = elements(&diagram_svg(oct, &d));
    let sketches: HashSet<&str> = els
        .iter()
        .filter(|e| e.has_class("grasp-sketch"))
        .map(|e| e.attrs["data-label"].as_str())
        .collect();
    assert_eq!(sketches.len(), 8);
}

#[test]
fn colours_run_out_into_patterns_and_stay_distinct() {
    // The pentagon's seek/avoidance diagram has ten grasps: the last two patterned.
    let pent = &shipped_parts()[4];
    let doc = diagram_svg(pent, &grasp::seek_avoidance_diagram(pent));
    let els = elements(&doc);
    let fills: Vec<(&str, &str)> = els
        .iter()
        .filter(|e| e.has_class("region") && !e.attrs["fill"].contains("avoid-hatch"))
        .map(|e| (e.attrs["data-label"].as_str(), e.attrs["fill"].as_str()))
        .collect();
    let labels: HashSet<&str> = fills.iter().map(|f| f.0).collect();
    let paints: HashSet<&str> = fills.iter().map(|f| f.1).collect();
    assert_eq!(labels.len(), 10);
    assert_eq!(paints.len(), 10, "one paint per grasp: {fills:?}");
    let patterned: Vec<&&str> = paints
        .iter()
        .filter(|p| p.starts_with("url(#sg-"))
        .collect();
    assert_eq!(patterned.len(), 2, "{paints:?}");
    for p in patterned {
        let id = &p["url(#".len()..p.len() - 1];
        assert!(
            els.iter()
                .any(|e| e.tag == "pattern" && e.attrs["id"] == id),
            "{id} defined"
        );
    }
}

/// The colour of the PNG pixel at SVG point `p` (scale 2).
fn pixel(png: &[u8], p: [f64; 2]) -> [u8; 3] {
    let img = resvg::tiny_skia::Pixmap::decode_png(png).unwrap();
    let (x, y) = ((p[0] * 2.0).round() as u32, (p[1] * 2.0).round() as u32);
    let c = img.pixel(x, y).unwrap();
    [c.red(), c.green(), c.blue()]
}

#[test]
fn a_non_convex_part_is_drawn_with_its_notch() {
    let (bracket, _) = Part::new("bracket", &BRACKET, None, 0.3).unwrap();
    assert_eq!(bracket.len(), 5, "the hull drops the notch vertex");
    let d = push_stability(&bracket);
    let with = diagram_svg_with(
        &bracket,
        &d,
        DrawOptions {
            input_outline: Some(&BRACKET),
            ..DrawOptions::default()
        },
    );
    let els = elements(&with);
    // The outline has all six vertices, the notch corner (3, 3) among them; the hull edge
    // over the notch is dashed.
    let outline = els
        .iter()
        .find(|e| e.has_class("input-outline"))
        .expect("outline");
    let pts = path_points(&outline.attrs["d"]);
    assert_eq!(pts.len(), 6);
    let bridge: Vec<&El> = els.iter().filter(|e| e.has_class("hull-only")).collect();
    assert_eq!(bridge.len(), 1);
    assert!(bridge[0].attrs.contains_key("stroke-dasharray"));
    // Its input index is named.
    assert!(els
        .iter()
        .any(|e| e.has_class("part-inner-label") && e.text == "#3"));
    // In the picture: a point inside the notch (inside the hull, outside the outline) shows
    // the panel's background, not the part's fill. The notch spans x in (3, 10), y in (3, 8):
    // map it through the drawn outline (its vertices are the input's, in order).
    let (p3, p4) = (pts[3], pts[4]); // (3, 3) and (3, 8) on screen
    let (p2, _) = (pts[2], pts[1]); // (10, 3)
    let notch = [
        p3[0] + 0.25 * (p2[0] - p3[0]),
        p3[1] + 0.25 * (p4[1] - p3[1]),
    ];
    let material = [
        pts[0][0] + 0.1 * (p2[0] - pts[0][0]),
        pts[0][1] + 0.5 * (p3[1] - pts[0][1]),
    ];
    let png = svg_to_png(&with, 2.0).unwrap();
    let (hole, solid) = (pixel(&png, notch), pixel(&png, material));
    assert_eq!(solid, [0xee, 0xee, 0xee], "the part's fill");
    assert_ne!(hole, solid, "the notch is not filled");
    // Without the outline, the hull is filled there (the test can fail).
    let without = diagram_svg(&bracket, &d);
    assert!(!without.contains("input-outline"));
    let els = elements(&without);
    let hull: Vec<[f64; 2]> = els
        .iter()
        .filter(|e| e.has_class("part-edge"))
        .map(|e| [e.num("x1"), e.num("y1")])
        .collect();
    assert_eq!(hull.len(), 5);
    // The same drawing scale and place (the outline's box is the hull's): the notch point is
    // now inside the filled hull.
    let png = svg_to_png(&without, 2.0).unwrap();
    assert_eq!(pixel(&png, notch), [0xee, 0xee, 0xee]);
    // An outline that is not the part's is ignored.
    let other = diagram_svg_with(
        &bracket,
        &d,
        DrawOptions {
            input_outline: Some(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
            ..DrawOptions::default()
        },
    );
    assert_eq!(other, without);
}

#[test]
fn region_labels_keep_off_the_chosen_move() {
    // The triangle under Brost's Figure 3 uncertainty with the move `demo` draws (delta 135.9,
    // phi 3.8: inside the thin guaranteed (e1,V3) strip near phi 0, where the label would
    // otherwise sit on the marker).
    let tri = &shipped_parts()[0];
    let u = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };
    let kind = DiagramKind::SqueezeGrasp;
    let nominal = all_diagrams(tri)
        .into_iter()
        .find(|d| d.kind == kind)
        .unwrap();
    let g = guaranteed(tri, kind, &u);
    let doc = guaranteed_svg_with(
        tri,
        &nominal,
        &g,
        Some(([135.9, 3.8], [5.0, 55.0])),
        "Figure 3",
        &Options::default(),
    );
    let els = elements(&doc);
    let rect = els
        .iter()
        .find(|e| e.has_class("uncertainty-rectangle"))
        .unwrap();
    let pts = path_points(&rect.attrs["d"]);
    assert_eq!(pts.len() % 4, 0);
    let dot = els.iter().find(|e| e.has_class("chosen-move")).unwrap();
    let (cx, cy, r) = (dot.num("cx"), dot.num("cy"), dot.num("r"));
    let labels: Vec<&El> = els
        .iter()
        .filter(|e| e.tag == "text" && e.has_class("region-label"))
        .collect();
    assert!(labels.len() >= 2, "{}", labels.len());
    for l in labels {
        let b = text_box(l);
        assert!(
            !overlap(b, [cx - r, cy - r, cx + r, cy + r]),
            "{} at {b:?} over the chosen move",
            l.text
        );
        for ring in pts.chunks(4) {
            for i in 0..4 {
                let (a, c) = (ring[i], ring[(i + 1) % 4]);
                for t in 0..=50 {
                    let t = f64::from(t) / 50.0;
                    let q = [a[0] + t * (c[0] - a[0]), a[1] + t * (c[1] - a[1])];
                    let inside = q[0] > b[0] && q[0] < b[2] && q[1] > b[1] && q[1] < b[3];
                    assert!(!inside, "{} at {b:?} over the rectangle at {q:?}", l.text);
                }
            }
        }
    }
}
