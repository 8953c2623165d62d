//! The COF region in the part drawing (`DrawOptions::cof_region`): a disk or a polygon drawn
//! to the part's scale around the COF's mark, outlined and lightly filled, with its note; a
//! point (or a disk of radius 0) draws nothing extra; the labels keep off its outline.

mod common;

use common::*;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::grasp;
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
use suregrasp_render::{diagram_svg, diagram_svg_with, DrawOptions};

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

fn with_region(part: &Part, squeeze: bool, region: &CofRegion) -> String {
    let d = if squeeze {
        grasp::squeeze_grasp(part)
    } else {
        push_stability(part)
    };
    let opts = DrawOptions {
        cof_region: Some(region),
        ..DrawOptions::default()
    };
    diagram_svg_with(part, &d, opts)
}

/// The part drawing's map from part to screen, found from the drawn edges: `(origin, scale)`
/// with screen = origin + scale * (x, -y).
fn part_map(part: &Part, els: &[El]) -> ([f64; 2], f64) {
    let edge = |k: usize| {
        let e = els
            .iter()
            .find(|e| e.has_class("part-edge") && e.attrs["data-edge"] == format!("e{}", k + 1))
            .unwrap();
        ([e.num("x1"), e.num("y1")], [e.num("x2"), e.num("y2")])
    };
    let (a, b) = edge(0);
    let (pa, pb) = (part.vertex(0), part.vertex(1));
    let s = (b[0] - a[0]).hypot(b[1] - a[1]) / (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
    ([a[0] - s * pa[0], a[1] + s * pa[1]], s)
}

fn screen(m: ([f64; 2], f64), p: [f64; 2]) -> [f64; 2] {
    [m.0[0] + m.1 * p[0], m.0[1] - m.1 * p[1]]
}

fn close(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
}

/// The centre of the COF's circled cross.
fn cof_mark(els: &[El]) -> [f64; 2] {
    let g = els.iter().position(|e| e.has_class("cof")).unwrap();
    let c = els
        .iter()
        .find(|e| e.tag == "circle" && e.parents.contains(&g))
        .unwrap();
    [c.num("cx"), c.num("cy")]
}

#[test]
fn a_disk_is_drawn_to_scale_around_the_cof() {
    let p = pentagon();
    for (radius, squeeze) in [(1.5, false), (0.4, true)] {
        let region = CofRegion::Disk {
            center: p.cof(),
            radius,
        };
        let doc = with_region(&p, squeeze, &region);
        let els = elements(&doc);
        let g = els.iter().position(|e| e.has_class("cof-region")).unwrap();
        assert_eq!(els[g].attrs["data-kind"], "disk");
        let c = els
            .iter()
            .find(|e| e.tag == "circle" && e.parents.contains(&g))
            .unwrap();
        let m = part_map(&p, &els);
        let centre = [c.num("cx"), c.num("cy")];
        assert!(close(centre, screen(m, p.cof()), 0.02), "{centre:?}");
        assert!(close(centre, cof_mark(&els), 0.02));
        assert!(
            (c.num("r") - radius * m.1).abs() < 0.02,
            "r {} for {radius} at {} px per unit",
            c.num("r"),
            m.1
        );
        // Outlined and lightly filled, under the COF's mark.
        assert_eq!(c.attrs["stroke"], c.attrs["fill"]);
        let opacity: f64 = c.attrs["fill-opacity"].parse().unwrap();
        assert!(opacity > 0.05 && opacity < 0.4, "{opacity}");
        let cof = els.iter().position(|e| e.has_class("cof")).unwrap();
        assert!(g < cof);
        assert!(doc.contains("where the COF may be"));
        assert!(overlapping_texts(&doc).is_empty());
    }
}

#[test]
fn a_polygon_is_drawn_at_its_vertices() {
    let p = pentagon();
    let square = vec![[4.5, 3.0], [6.5, 3.0], [6.5, 5.0], [4.5, 5.0]];
    let region = CofRegion::Polygon {
        vertices: square.clone(),
    };
    let doc = with_region(&p, false, &region);
    let els = elements(&doc);
    let g = els.iter().position(|e| e.has_class("cof-region")).unwrap();
    assert_eq!(els[g].attrs["data-kind"], "polygon");
    let path = els
        .iter()
        .find(|e| e.tag == "path" && e.parents.contains(&g))
        .unwrap();
    let pts = path_points(&path.attrs["d"]);
    let m = part_map(&p, &els);
    assert_eq!(pts.len(), square.len());
    for (got, want) in pts.iter().zip(&square) {
        assert!(close(*got, screen(m, *want), 0.02), "{got:?} {want:?}");
    }
    // The COF label is not drawn across the region's outline.
    let label = els.iter().find(|e| e.has_class("cof-label")).unwrap();
    let b = text_box(label);
    for i in 0..pts.len() {
        let (a, c) = (pts[i], pts[(i + 1) % pts.len()]);
        for t in 0..=20 {
            let t = t as f64 / 20.0;
            let q = [a[0] + t * (c[0] - a[0]), a[1] + t * (c[1] - a[1])];
            let inside = q[0] > b[0] && q[0] < b[2] && q[1] > b[1] && q[1] < b[3];
            assert!(
                !inside,
                "the COF label {b:?} is over the region's outline at {q:?}"
            );
        }
    }
}

#[test]
fn a_point_draws_nothing_more() {
    let p = pentagon();
    let plain = diagram_svg(&p, &push_stability(&p));
    for region in [
        CofRegion::Point,
        CofRegion::Disk {
            center: p.cof(),
            radius: 0.0,
        },
    ] {
        assert_eq!(with_region(&p, false, &region), plain, "{region:?}");
    }
}
