//! Every diagram of the five shipped example parts as SVG and PNG:
//! `cargo run --release -p suregrasp-render --example pictures -- DIR` (default
//! `suregrasp-out/pictures`). The parts are built here as in `parts/*.json`.
use suregrasp_core::{grasp, part::Part, push::push_stability};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "suregrasp-out/pictures".to_string());
    std::fs::create_dir_all(&dir)?;
    let c = 9.238795325112868;
    let s = 3.826834323650898;
    let parts = [
        (
            "triangle",
            vec![[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        ),
        (
            "square",
            vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            Some([5.0, 5.0]),
            0.25,
        ),
        (
            "rectangle",
            vec![[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
            Some([10.0, 5.0]),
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
            Some([0.0, 0.0]),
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
            Some([5.5, 4.0]),
            0.3,
        ),
    ];
    for (name, pts, cof, mu) in parts {
        let (part, _) = Part::new(name, &pts, cof, mu)?;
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
            let stem = format!("{dir}/{name}-{}", d.kind.name());
            std::fs::write(format!("{stem}.svg"), &svg)?;
            std::fs::write(
                format!("{stem}.png"),
                suregrasp_render::svg_to_png(&svg, 1.0)?,
            )?;
            println!("{stem}.svg/.png: {} regions", d.regions.len());
        }
    }
    // A non-convex part: an L bracket, drawn with its outline (the hull dashed over the notch).
    let l = [
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 3.0],
        [3.0, 3.0],
        [3.0, 8.0],
        [0.0, 8.0],
    ];
    let (part, _) = Part::new("bracket", &l, None, 0.3)?;
    let opts = suregrasp_render::DrawOptions {
        input_outline: Some(&l),
        ..Default::default()
    };
    for d in [push_stability(&part), grasp::squeeze_grasp(&part)] {
        let svg = suregrasp_render::diagram_svg_with(&part, &d, opts);
        let stem = format!("{dir}/bracket-{}", d.kind.name());
        std::fs::write(format!("{stem}.svg"), &svg)?;
        std::fs::write(
            format!("{stem}.png"),
            suregrasp_render::svg_to_png(&svg, 1.0)?,
        )?;
        println!("{stem}.svg/.png: {} regions", d.regions.len());
    }
    Ok(())
}
