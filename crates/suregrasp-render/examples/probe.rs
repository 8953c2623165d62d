use suregrasp_core::{grasp, part::Part};
fn main() {
    let c = 9.238795325112868;
    let s = 3.826834323650898;
    let pts = vec![
        [-s, -c],
        [s, -c],
        [c, -s],
        [c, s],
        [s, c],
        [-s, c],
        [-c, s],
        [-c, -s],
    ];
    let (p, _) = Part::new("octagon", &pts, Some([0.0, 0.0]), 1.0).unwrap();
    for d in [grasp::seek_avoidance_diagram(&p), grasp::push_grasp(&p)] {
        for r in &d.regions {
            println!(
                "{:?} {:?} area {} polys {}",
                d.kind,
                r.label,
                r.region.area(),
                r.region.polygons().len()
            );
        }
    }
    let pts = [
        [0.0, 0.0],
        [12.0, 0.0],
        [14.0, 6.0],
        [6.0, 11.0],
        [-2.0, 5.0],
    ];
    let (p, _) = Part::new("pentagon", &pts, Some([5.5, 4.0]), 0.3).unwrap();
    for d in [grasp::seek_avoidance_diagram(&p), grasp::offset_grasp(&p)] {
        for r in &d.regions {
            println!(
                "{:?} {:?} area {} polys {}",
                d.kind,
                r.label,
                r.region.area(),
                r.region.polygons().len()
            );
        }
    }
}
