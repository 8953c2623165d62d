//! Untouchable edges (Section VII) in every drawing.

use super::*;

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
