//! Print the push-stability regions of the example triangle (the one of Figure 23).
use suregrasp_core::{part::Part, push::push_stability};
fn main() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    for k in 0..tri.len() {
        println!("e{} xi = {:.3}", k + 1, tri.xi(k));
    }
    let d = push_stability(&tri);
    for r in &d.regions {
        println!("{:?} area {:.1}", r.label, r.region.area());
        for t in r.region.trapezoids() {
            println!(
                "  [{:.2},{:.2}] lo {:.2}->{:.2} hi {:.2}->{:.2}",
                t.d0, t.d1, t.lo0, t.lo1, t.hi0, t.hi1
            );
        }
    }
    for b in &d.boundaries {
        println!("{:?} {:?} {:?}", b.kind, b.from, b.to);
    }
}
