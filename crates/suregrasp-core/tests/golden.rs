//! Golden push-stability diagrams of the shipped example parts, dumped as stable text (insta).
//!
//! The parts are written out here (not read from `parts/`) so the analysis crate's tests stand
//! alone; `crates/suregrasp-cli/tests` checks that the shipped files are these parts.
use suregrasp_core::diagram::{Diagram, Label};
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;

fn dump(part: &Part, d: &Diagram) -> String {
    let mut s = String::new();
    let r6 = |x: f64| format!("{:.6}", x + 0.0);
    for k in 0..part.len() {
        s += &format!(
            "e{} input {:?} xi {}\n",
            k + 1,
            part.edge_input(k),
            r6(part.xi(k))
        );
    }
    for r in &d.regions {
        let name = match r.label {
            Label::Edge { edge } => format!("e{}", edge + 1),
            Label::Rolls => "rolls".to_string(),
            Label::Grasp { plane1, plane2 } => format!("grasp {plane1:?}-{plane2:?}"),
            Label::Wedged { plane1, plane2 } => format!("wedged {plane1:?}-{plane2:?}"),
        };
        s += &format!("region {name} area {}\n", r6(r.region.area()));
        for t in r.region.trapezoids() {
            s += &format!(
                "  delta [{}, {}] lo {} -> {} hi {} -> {}\n",
                r6(t.d0),
                r6(t.d1),
                r6(t.lo0),
                r6(t.lo1),
                r6(t.hi0),
                r6(t.hi1)
            );
        }
    }
    s
}

fn check(name: &str, pts: &[[f64; 2]], cof: Option<[f64; 2]>, mu: f64) {
    let (p, _) = Part::new(name, pts, cof, mu).unwrap();
    let d = push_stability(&p);
    insta::assert_snapshot!(name, dump(&p, &d));
}

#[test]
fn golden_triangle() {
    check(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    );
}

#[test]
fn golden_square() {
    check(
        "square",
        &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
        None,
        0.25,
    );
}

#[test]
fn golden_rectangle() {
    check(
        "rectangle",
        &[[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
        None,
        0.25,
    );
}

#[test]
fn golden_octagon() {
    let pts: Vec<[f64; 2]> = (0..8)
        .map(|i| {
            let a = (22.5 + 45.0 * i as f64).to_radians();
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    check("octagon", &pts, Some([0.0, 0.0]), 1.0);
}

#[test]
fn golden_pentagon() {
    check(
        "pentagon",
        &[
            [0.0, 0.0],
            [12.0, 0.0],
            [14.0, 6.0],
            [6.0, 11.0],
            [-2.0, 5.0],
        ],
        Some([5.5, 4.0]),
        0.3,
    );
}
