//! Print the regions of the example triangle's diagrams (the part of Figures 23 and 46).
use suregrasp_core::{grasp, part::Part, push::push_stability, squeeze::seek_avoidance};
fn main() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let sa = seek_avoidance(&tri);
    for p in &sa.pairs {
        if p.is_point() {
            let (l, r) = suregrasp_core::squeeze::wedging_angles(&tri, p, p.phi_min);
            println!(
                "pair {:?}-{:?} at {:.3}: lambda {:.12} rho {:.12} (90+alpha = {:.12})",
                p.plane1,
                p.plane2,
                p.phi_min,
                l,
                r,
                90.0 + tri.alpha()
            );
        }
    }
    for s in &sa.seeks {
        println!(
            "seek {:?}-{:?} phi {:.3} lambda {:.2} rho {:.2}",
            s.pair.plane1, s.pair.plane2, s.phi, s.lambda, s.rho
        );
    }
    for a in &sa.avoidances {
        println!(
            "avoid {:?}-{:?} ({:.3}, {:.3}) phi_s {:.3}",
            a.pair.plane1, a.pair.plane2, a.lo, a.hi, a.phi_s
        );
    }
    for b in &sa.basins {
        println!("basin seek {} ({:.3}, {:.3})", b.seek, b.lo, b.hi);
    }
    for d in [
        push_stability(&tri),
        grasp::offset_grasp(&tri),
        grasp::offset_grasp_plane2(&tri),
        grasp::squeeze_grasp(&tri),
        grasp::push_grasp(&tri),
    ] {
        println!("== {}", d.kind.name());
        for r in &d.regions {
            println!(
                "{:?} final {:?} area {:.1}",
                r.label,
                r.final_phi,
                r.region.area()
            );
            for t in r.region.trapezoids() {
                println!(
                    "  [{:.2},{:.2}] lo {:.2}->{:.2} hi {:.2}->{:.2}",
                    t.d0, t.d1, t.lo0, t.lo1, t.hi0, t.hi1
                );
            }
        }
    }
}
