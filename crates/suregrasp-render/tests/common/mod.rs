//! What the picture tests share: the shipped example parts (built here as in `parts/*.json`),
//! their diagrams, a small reader of the SVG the crate writes, and text boxes estimated the
//! way the layout code estimates them (glyph advances of the embedded font, the font's
//! ascent and descent).

#![allow(dead_code)]

use std::collections::HashMap;

use suregrasp_core::diagram::Diagram;
use suregrasp_core::part::Part;
use suregrasp_core::{grasp, push::push_stability};
use suregrasp_render::fonts::{text_width, Weight, ASCENT_EM, DESCENT_EM};
use svg::node::element::tag::Type;
use svg::parser::Event;

/// The five shipped example parts (`parts/*.json`).
pub fn shipped_parts() -> Vec<Part> {
    let c = 9.238795325112868;
    let s = 3.826834323650898;
    type Spec = (&'static str, Vec<[f64; 2]>, [f64; 2], f64);
    let specs: Vec<Spec> = vec![
        (
            "triangle",
            vec![[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            [2.6, 1.0],
            0.25,
        ),
        (
            "square",
            vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            [5.0, 5.0],
            0.25,
        ),
        (
            "rectangle",
            vec![[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
            [10.0, 5.0],
            0.25,
        ),
        (
            "octagon",
            vec![
                [-s, -c],
                [s, -c],
                [c, -s],
                [c, s],
                [s, c],
                [-s, c],
                [-c, s],
                [-c, -s],
            ],
            [0.0, 0.0],
            1.0,
        ),
        (
            "pentagon",
            vec![
                [0.0, 0.0],
                [12.0, 0.0],
                [14.0, 6.0],
                [6.0, 11.0],
                [-2.0, 5.0],
            ],
            [5.5, 4.0],
            0.3,
        ),
    ];
    specs
        .into_iter()
        .map(|(name, pts, cof, mu)| Part::new(name, &pts, Some(cof), mu).unwrap().0)
        .collect()
}

/// Every diagram kind of a part.
pub fn all_diagrams(p: &Part) -> Vec<Diagram> {
    vec![
        push_stability(p),
        grasp::seek_avoidance_diagram(p),
        grasp::offset_grasp(p),
        grasp::offset_grasp_plane2(p),
        grasp::squeeze_grasp(p),
        grasp::push_grasp(p),
    ]
}

/// An L bracket: non-convex, its notch at the top right.
pub const BRACKET: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [10.0, 0.0],
    [10.0, 3.0],
    [3.0, 3.0],
    [3.0, 8.0],
    [0.0, 8.0],
];

/// One element: tag, attributes, text content (for `<text>`), the indices of its ancestors.
#[derive(Debug, Clone)]
pub struct El {
    pub tag: String,
    pub attrs: HashMap<String, String>,
    pub text: String,
    pub parents: Vec<usize>,
}

impl El {
    pub fn num(&self, k: &str) -> f64 {
        self.attrs
            .get(k)
            .unwrap_or_else(|| panic!("{} has no {k}: {:?}", self.tag, self.attrs))
            .parse()
            .unwrap_or_else(|e| panic!("{k} of {}: {e}", self.tag))
    }

    pub fn class(&self) -> &str {
        self.attrs.get("class").map_or("", String::as_str)
    }

    pub fn has_class(&self, c: &str) -> bool {
        self.class().split(' ').any(|x| x == c)
    }
}

/// The elements of a document, in order.
pub fn elements(doc: &str) -> Vec<El> {
    let mut out: Vec<El> = Vec::new();
    let mut open_text: Option<usize> = None;
    let mut open: Vec<usize> = Vec::new();
    for ev in svg::read(doc).unwrap() {
        match ev {
            Event::Tag(name, kind, attrs) => {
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

/// The box `[x0, y0, x1, y1]` a `<text>` element's glyphs take, estimated as the layout code
/// does: the advance width in the embedded font (bold if the element says so), from
/// `ASCENT_EM` above the baseline to `DESCENT_EM` below, placed by `text-anchor`, and turned
/// by a `rotate(a x y)` transform (multiples of 90 degrees).
pub fn text_box(t: &El) -> [f64; 4] {
    let size = t.num("font-size");
    let bold = t.attrs.get("font-weight").is_some_and(|w| w == "bold");
    let w = text_width(
        &t.text,
        size,
        if bold { Weight::Bold } else { Weight::Normal },
    );
    let (x, y) = (t.num("x"), t.num("y"));
    let x0 = match t.attrs.get("text-anchor").map(String::as_str) {
        Some("middle") => x - w / 2.0,
        Some("end") => x - w,
        _ => x,
    };
    let b = [x0, y - ASCENT_EM * size, x0 + w, y + DESCENT_EM * size];
    match t.attrs.get("transform") {
        Some(tr) if tr.starts_with("rotate(") => {
            let v: Vec<f64> = tr["rotate(".len()..tr.len() - 1]
                .split([' ', ','])
                .filter(|s| !s.is_empty())
                .map(|s| s.parse().unwrap())
                .collect();
            let (a, cx, cy) = (v[0], v[1], v[2]);
            let rot = |p: [f64; 2]| {
                let (s, c) = a.to_radians().sin_cos();
                let (dx, dy) = (p[0] - cx, p[1] - cy);
                [cx + c * dx - s * dy, cy + s * dx + c * dy]
            };
            let corners = [[b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]].map(rot);
            let xs = corners.map(|p| p[0]);
            let ys = corners.map(|p| p[1]);
            [
                xs.iter().copied().fold(f64::MAX, f64::min),
                ys.iter().copied().fold(f64::MAX, f64::min),
                xs.iter().copied().fold(f64::MIN, f64::max),
                ys.iter().copied().fold(f64::MIN, f64::max),
            ]
        }
        _ => b,
    }
}

pub fn overlap(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// Every pair of `<text>` elements (with text) whose boxes overlap, as readable strings.
pub fn overlapping_texts(doc: &str) -> Vec<String> {
    let els = elements(doc);
    let texts: Vec<(&El, [f64; 4])> = els
        .iter()
        .filter(|e| e.tag == "text" && !e.text.trim().is_empty())
        .map(|e| (e, text_box(e)))
        .collect();
    let mut out = Vec::new();
    for i in 0..texts.len() {
        for j in i + 1..texts.len() {
            if overlap(texts[i].1, texts[j].1) {
                out.push(format!(
                    "{:?} {:?} vs {:?} {:?}",
                    texts[i].0.text, texts[i].1, texts[j].0.text, texts[j].1
                ));
            }
        }
    }
    out
}

/// The plot's frame (class `frame`): `[x, y, w, h]`; delta 0-180 across, phi 0-360 up.
pub fn frame(els: &[El]) -> [f64; 4] {
    let f = els.iter().find(|e| e.has_class("frame")).expect("a frame");
    [f.num("x"), f.num("y"), f.num("width"), f.num("height")]
}

/// Screen point of `(delta, phi)` in a plot with frame `f`.
pub fn to_screen(f: [f64; 4], p: [f64; 2]) -> [f64; 2] {
    [
        f[0] + p[0] / 180.0 * f[2],
        f[1] + f[3] - p[1] / 360.0 * f[3],
    ]
}

/// `data-anchor="delta phi"`.
pub fn anchor(e: &El) -> [f64; 2] {
    let v: Vec<f64> = e.attrs["data-anchor"]
        .split(' ')
        .map(|s| s.parse().unwrap())
        .collect();
    [v[0], v[1]]
}

/// The points of a path's `d` as the crate writes it (`M x y` and `L x y` only).
pub fn path_points(d: &str) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    let mut nums: Vec<f64> = Vec::new();
    let mut cur = String::new();
    let flush = |cur: &mut String, nums: &mut Vec<f64>| {
        if !cur.is_empty() {
            nums.push(cur.parse().unwrap());
            cur.clear();
        }
    };
    for ch in d.chars() {
        match ch {
            'M' | 'L' | 'Z' | ' ' | ',' => flush(&mut cur, &mut nums),
            _ => cur.push(ch),
        }
    }
    flush(&mut cur, &mut nums);
    for pair in nums.chunks_exact(2) {
        out.push([pair[0], pair[1]]);
    }
    out
}
