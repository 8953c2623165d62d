use super::*;
use crate::grasp::{offset_grasp_with, push_grasp_with};
use rand::{Rng, SeedableRng};

fn random_parts(count: usize, seed: u64) -> Vec<Part> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut out = Vec::new();
    while out.len() < count {
        let n = rng.random_range(3..10);
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.random_range(-2.0..2.0), rng.random_range(-1.0..1.0)])
            .collect();
        let mu = rng.random_range(0.0..1.0);
        if let Ok((p, _)) = Part::new("r", &pts, None, mu) {
            if p.area() > 0.1 {
                out.push(p);
            }
        }
    }
    out
}

/// The per-band construction with one friction value is the nominal one (unions of push
/// regions, clipped to basins): two independent constructions of the same sets.
#[test]
fn one_friction_value_gives_the_nominal_regions() {
    for (i, part) in random_parts(60, 7).iter().enumerate() {
        let a = Ingredients::new(part);
        for offset in [false, true] {
            let nominal = if offset {
                offset_grasp_with(part, &a)
            } else {
                push_grasp_with(part, &a)
            };
            let banded = regions(part, &a, offset);
            let mut seen = 0;
            for (s, r) in &banded {
                let seek = &a.squeeze.seeks[*s];
                let label = crate::diagram::Label::Grasp {
                    plane1: seek.pair.plane1,
                    plane2: seek.pair.plane2,
                };
                let want = nominal
                    .regions
                    .iter()
                    .find(|x| {
                        x.label == label
                            && x.final_phi
                                .is_some_and(|f| (f - norm360(seek.phi)).abs() < 1e-9)
                    })
                    .map(|x| &x.region);
                let Some(want) = want else {
                    panic!(
                        "part {i} offset {offset}: {label:?} only in the banded regions (area {})",
                        r.area()
                    );
                };
                seen += 1;
                let diff = r.difference(want).area() + want.difference(r).area();
                assert!(
                    diff < 1e-6,
                    "part {i} offset {offset} {label:?}: symmetric difference {diff}"
                );
            }
            assert_eq!(seen, nominal.regions.len(), "part {i} offset {offset}");
        }
    }
}
