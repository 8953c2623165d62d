//! Render every diagram kind of three parts to SVG files:
//! `cargo run -p suregrasp-render --example render_squeeze -- DIR`.
//!
//! Writes `PART-KIND.svg` for the triangle of the paper's Figure 23, the pentagon and the
//! rectangle of `parts/` and each of push-stability, seek-avoidance, offset-grasp,
//! offset-grasp-plane2, squeeze-grasp and push-grasp into DIR (default: the current
//! directory).
use suregrasp_core::{grasp, part::Part, push::push_stability};

fn main() {
    let dir = std::env::args().nth(1).unwrap_or_else(|| ".".to_string());
    let parts = [
        Part::new(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        ),
        Part::new(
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
        ),
        Part::new(
            "rectangle",
            &[[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
            Some([10.0, 5.0]),
            0.25,
        ),
    ];
    for part in parts {
        let part = part.unwrap().0;
        let diagrams = [
            push_stability(&part),
            grasp::seek_avoidance_diagram(&part),
            grasp::offset_grasp(&part),
            grasp::offset_grasp_plane2(&part),
            grasp::squeeze_grasp(&part),
            grasp::push_grasp(&part),
        ];
        for d in diagrams {
            let svg = suregrasp_render::diagram_svg(&part, &d);
            let path = format!("{dir}/{}-{}.svg", part.name(), d.kind.name());
            std::fs::write(&path, &svg).unwrap();
            println!("{path}: {} regions, {} bytes", d.regions.len(), svg.len());
        }
    }
}
