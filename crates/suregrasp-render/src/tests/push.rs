//! The push-stability drawing (Figure 23).

use super::*;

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
