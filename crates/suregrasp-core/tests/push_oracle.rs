//! The exact push-stability diagram against the definition-level simulator
//! (`suregrasp-oracle`), on random convex parts.
//!
//! For each random part (3-12 vertices: points on a randomly stretched, rotated, scaled and
//! translated ellipse, or the hull of random points; COF strictly inside and not near the
//! boundary; mu in [0, 1.5], sometimes exactly 0) we build the diagram and compare its label at
//! many (delta, phi) moves with the outcome of simulating the push step by step:
//!
//! * uniform moves over the whole diagram (none may fall in no region),
//! * moves in the band `90 - alpha <= delta <= 90 + alpha` (widened by 3 degrees) where the
//!   rotation boundaries bend,
//! * moves inside every region (a random point of a random trapezoid of it),
//!
//! keeping those at least 0.5 degrees (max-norm) from the region's outline; and, in a second
//! test, moves just inside region outlines (down to 1e-6 degrees from them), which is where a
//! wrong branch, bend or clamp would show first.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Diagram, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
mod common;
use common::{angle_diff, ellipse, point_in_region};
use suregrasp_oracle::{simulate_push, PushResult};

/// Moves closer than this to their region's outline are not compared in the main test.
const MARGIN_DEG: f64 = 0.5;

/// A random part, described by numbers proptest can shrink.
#[derive(Clone, Debug)]
struct Spec {
    outline: Vec<[f64; 2]>,
    /// Convex weights of the vertices for the COF, and how far from the centroid towards that
    /// point the COF lies (in `(0, 0.9)`).
    cof_weights: Vec<f64>,
    cof_shrink: f64,
    mu: f64,
    /// Seed for the sampled moves.
    seed: u64,
}

fn outline_strategy() -> impl Strategy<Value = Vec<[f64; 2]>> {
    let on_ellipse = (3usize..=12).prop_flat_map(|n| {
        (
            prop::collection::vec(0.2f64..1.0, n),
            0.15f64..1.0,
            0.0f64..360.0,
            -2.0f64..2.0,
            (-100.0f64..100.0, -100.0f64..100.0),
        )
            .prop_map(|(g, r, t, l, (x, y))| ellipse(&g, r, t, l, [x, y]))
    });
    let hull_of_points = prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..=14)
        .prop_map(|v| v.into_iter().map(|(x, y)| [3.0 * x, y]).collect());
    prop_oneof![3 => on_ellipse, 1 => hull_of_points]
}

fn spec_strategy() -> impl Strategy<Value = Spec> {
    (
        outline_strategy(),
        prop::collection::vec(0.01f64..1.0, 14),
        0.0f64..0.9,
        prop_oneof![1 => Just(0.0), 4 => 0.0f64..1.5],
        any::<u64>(),
    )
        .prop_map(|(outline, cof_weights, cof_shrink, mu, seed)| Spec {
            outline,
            cof_weights,
            cof_shrink,
            mu,
            seed,
        })
}

/// The part of a spec, or `None` when it is degenerate (zero area, COF too near an edge).
fn build(spec: &Spec) -> Option<Part> {
    let (hull, _) = Part::new("hull", &spec.outline, None, spec.mu).ok()?;
    let v = hull.vertices();
    let n = v.len();
    if !(3..=12).contains(&n) {
        return None;
    }
    let centroid = [
        v.iter().map(|p| p[0]).sum::<f64>() / n as f64,
        v.iter().map(|p| p[1]).sum::<f64>() / n as f64,
    ];
    let w = &spec.cof_weights[..n];
    let wsum: f64 = w.iter().sum();
    let target = [
        v.iter().zip(w).map(|(p, w)| p[0] * w).sum::<f64>() / wsum,
        v.iter().zip(w).map(|(p, w)| p[1] * w).sum::<f64>() / wsum,
    ];
    let cof = [
        centroid[0] + spec.cof_shrink * (target[0] - centroid[0]),
        centroid[1] + spec.cof_shrink * (target[1] - centroid[1]),
    ];
    // Not near the boundary: at least 1% of the longest edge from every edge's line.
    for k in 0..n {
        let (a, b) = (v[k], v[(k + 1) % n]);
        let e = [b[0] - a[0], b[1] - a[1]];
        let dist = (e[0] * (cof[1] - a[1]) - e[1] * (cof[0] - a[0])) / e[0].hypot(e[1]);
        if dist < 0.01 * hull.scale() {
            return None;
        }
    }
    Part::new("random", &spec.outline, Some(cof), spec.mu)
        .ok()
        .map(|(p, _)| p)
}

/// Compare the diagram's label at a move with the oracle's outcome; `Err` describes a
/// disagreement.
fn compare(part: &Part, d: &Diagram, delta: f64, phi: f64) -> Result<(), String> {
    let Location::Inside(i) = d.locate(delta, phi) else {
        return Err(format!("move ({delta}, {phi}) is in no region"));
    };
    let region = &d.regions[i];
    let got = simulate_push(part.vertices(), part.cof(), part.mu(), phi, delta);
    let ok = match (region.label, got) {
        (
            Label::Edge { edge },
            PushResult::Settled {
                edge: e, final_phi, ..
            },
        ) => {
            e == edge
                && angle_diff(final_phi, part.xi(edge)).abs() < 1e-6
                && region
                    .final_phi
                    .is_some_and(|f| angle_diff(final_phi, f).abs() < 1e-6)
        }
        (Label::Rolls, PushResult::Rolls { .. }) => true,
        _ => false,
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "diagram says {:?} (margin {:.3e}), oracle says {got:?} at delta {delta}, phi {phi}\n\
             part: vertices {:?}, cof {:?}, mu {}",
            region.label,
            d.margin(delta, phi),
            part.vertices(),
            part.cof(),
            part.mu()
        ))
    }
}

#[derive(Default, Debug)]
struct Stats {
    compared: usize,
    bend_band: usize,
    regions: usize,
    regions_covered: usize,
    rolls: usize,
}

/// Check one part; returns what was compared.
fn check_part(part: &Part, seed: u64) -> Result<Stats, String> {
    let d = push_stability(part);
    let mut rng = StdRng::seed_from_u64(seed);
    let mut st = Stats {
        regions: d.regions.len(),
        ..Stats::default()
    };
    let total: f64 = d.regions.iter().map(|r| r.region.area()).sum();
    if (total - 180.0 * 360.0).abs() > 1e-6 * 180.0 * 360.0 {
        return Err(format!("areas sum to {total}"));
    }
    let try_move = |delta: f64, phi: f64, st: &mut Stats| -> Result<bool, String> {
        if d.margin(delta, phi) <= MARGIN_DEG {
            return Ok(false);
        }
        compare(part, &d, delta, phi)?;
        st.compared += 1;
        Ok(true)
    };
    // Uniform moves: every one lies in a region.
    for _ in 0..16 {
        let (delta, phi) = (
            rng.random_range(1e-6..180.0 - 1e-6),
            rng.random_range(0.0..360.0),
        );
        if d.locate(delta, phi) == Location::Boundary {
            return Err(format!(
                "uniform move ({delta}, {phi}) is in no region; part {:?} cof {:?} mu {}",
                part.vertices(),
                part.cof(),
                part.mu()
            ));
        }
        try_move(delta, phi, &mut st)?;
    }
    // The band where the rotation boundaries bend.
    let alpha = part.alpha();
    let (lo, hi) = (
        (90.0 - alpha - 3.0).max(0.01),
        (90.0 + alpha + 3.0).min(179.99),
    );
    for _ in 0..10 {
        let (delta, phi) = (rng.random_range(lo..hi), rng.random_range(0.0..360.0));
        if try_move(delta, phi, &mut st)? {
            st.bend_band += 1;
        }
    }
    // Every region: up to 3 compared moves, from up to 12 tries.
    for r in 0..d.regions.len() {
        let mut hits = 0;
        for _ in 0..12 {
            if hits == 3 {
                break;
            }
            if let Some((delta, phi)) = point_in_region(&d, r, &mut rng) {
                if try_move(delta, phi, &mut st)? {
                    hits += 1;
                    if d.regions[r].label == Label::Rolls {
                        st.rolls += 1;
                    }
                }
            }
        }
        if hits > 0 {
            st.regions_covered += 1;
        }
    }
    Ok(st)
}

/// Moves just inside the outlines of the regions (1e-6 to 1e-1 degrees in), compared strictly.
fn check_near_boundaries(part: &Part, seed: u64) -> Result<usize, String> {
    let d = push_stability(part);
    let mut rng = StdRng::seed_from_u64(seed ^ 0x5eed);
    let mut compared = 0;
    for (r, region) in d.regions.iter().enumerate() {
        let segs = region.region.outline();
        if segs.is_empty() {
            continue;
        }
        for _ in 0..6 {
            let (a, b) = segs[rng.random_range(0..segs.len())];
            let s = rng.random::<f64>();
            let off = 10f64.powf(rng.random_range(-5.0..-1.0));
            let (dx, dy) = (
                off * rng.random_range(-1.0..1.0),
                off * rng.random_range(-1.0..1.0),
            );
            let delta = a[0] + s * (b[0] - a[0]) + dx;
            let phi = (a[1] + s * (b[1] - a[1]) + dy).rem_euclid(360.0);
            if !(delta > 0.0 && delta < 180.0) {
                continue;
            }
            if d.locate(delta, phi) != Location::Inside(r) || d.margin(delta, phi) < 1e-6 {
                continue;
            }
            compare(part, &d, delta, phi)?;
            compared += 1;
        }
    }
    Ok(compared)
}

/// `cases` by default; `PROPTEST_CASES=N` runs a longer soak.
fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(cases),
        // Failures are reported with the part; fixed ones become named regression tests below.
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(160))]

    #[test]
    fn diagram_labels_match_the_oracle(spec in spec_strategy()) {
        let part = build(&spec);
        prop_assume!(part.is_some());
        let part = part.unwrap();
        if let Err(e) = check_part(&part, spec.seed) {
            prop_assert!(false, "{}", e);
        }
    }
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn diagram_labels_match_the_oracle_just_inside_boundaries(spec in spec_strategy()) {
        let part = build(&spec);
        prop_assume!(part.is_some());
        let part = part.unwrap();
        if let Err(e) = check_near_boundaries(&part, spec.seed) {
            prop_assert!(false, "{}", e);
        }
    }
}

/// Deterministic sweep with fixed seeds: the same checks, plus coverage totals (every region
/// reached, the bend band and the rolling regions well sampled).
#[test]
fn oracle_sweep_covers_every_region_and_the_bend_band() {
    let mut rng = StdRng::seed_from_u64(1985);
    let mut total = Stats::default();
    let mut parts = 0;
    while parts < 60 {
        let n = rng.random_range(3..=12usize);
        let gaps: Vec<f64> = (0..n).map(|_| rng.random_range(0.2..1.0)).collect();
        let spec = Spec {
            outline: ellipse(
                &gaps,
                rng.random_range(0.15..1.0),
                rng.random_range(0.0..360.0),
                rng.random_range(-2.0..2.0),
                [rng.random_range(-10.0..10.0), rng.random_range(-10.0..10.0)],
            ),
            cof_weights: (0..14).map(|_| rng.random_range(0.01..1.0)).collect(),
            cof_shrink: rng.random_range(0.0..0.9),
            mu: if parts % 5 == 0 {
                0.0
            } else {
                rng.random_range(0.0..1.5)
            },
            seed: rng.random(),
        };
        let Some(part) = build(&spec) else { continue };
        parts += 1;
        let st = check_part(&part, spec.seed).unwrap_or_else(|e| panic!("{e}"));
        total.compared += st.compared;
        total.bend_band += st.bend_band;
        total.regions += st.regions;
        total.regions_covered += st.regions_covered;
        total.rolls += st.rolls;
    }
    eprintln!("{total:?}");
    assert!(total.compared > 1500, "{total:?}");
    assert!(total.bend_band > 300, "{total:?}");
    assert!(total.rolls > 30, "{total:?}");
    assert!(
        total.regions_covered as f64 >= 0.95 * total.regions as f64,
        "{total:?}"
    );
}

/// The paper's example triangle (Figure 23) on a 3-degree grid, every move at least 1e-6
/// degrees inside its region.
#[test]
fn paper_triangle_matches_the_oracle_on_a_grid() {
    let (tri, _) = Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap();
    let d = push_stability(&tri);
    let mut compared = 0;
    for i in 0..60 {
        for j in 0..120 {
            let (delta, phi) = (1.5 + 3.0 * i as f64, 0.7 + 3.0 * j as f64);
            if d.margin(delta, phi) > 1e-6 {
                compare(&tri, &d, delta, phi).unwrap_or_else(|e| panic!("{e}"));
                compared += 1;
            }
        }
    }
    assert!(compared > 7000, "{compared}");
}

/// Frictionless finger (alpha = 0: the three decision lines of a band coincide at
/// `phi = phi_c`, and the push direction never matters).
#[test]
fn frictionless_pentagon_matches_the_oracle_and_ignores_delta() {
    let pts = [[0.0, 0.0], [5.0, -1.0], [7.0, 2.0], [3.0, 5.0], [-1.0, 3.0]];
    let (p, _) = Part::new("pentagon", &pts, Some([2.5, 1.5]), 0.0).unwrap();
    let d = push_stability(&p);
    for j in 0..72 {
        let phi = 2.5 + 5.0 * j as f64;
        let at = |delta: f64| match d.locate(delta, phi) {
            Location::Inside(i) => Some(d.regions[i].label),
            _ => None,
        };
        let first = at(10.0);
        for delta in [10.0, 60.0, 90.0, 120.0, 170.0] {
            assert_eq!(at(delta), first, "phi {phi} delta {delta}");
            if d.margin(delta, phi) > 1e-6 {
                compare(&p, &d, delta, phi).unwrap_or_else(|e| panic!("{e}"));
            }
        }
    }
}

/// Found by the near-boundary test: a part 0.02 across, 100 units from the origin, with short
/// edges. The first oracle measured flatness from world coordinates, whose rounding there
/// exceeded its flush tolerance, so it snapped onto an edge, failed to see it flat, and
/// stalled. (The oracle now works about the COF and measures flatness from the orientation.)
#[test]
fn tiny_octagon_far_from_the_origin_matches_the_oracle() {
    let v = [
        [-58.9014648060673, 90.95110738993532],
        [-58.89924848735101, 90.94224683639399],
        [-58.89615211561162, 90.93704933141801],
        [-58.894912907691975, 90.9383886324106],
        [-58.89571718823543, 90.94667406228241],
        [-58.89721689430181, 90.95172482402583],
        [-58.90013431053734, 90.95687210656119],
        [-58.900805102825956, 90.95705377951082],
    ];
    let cof = [-58.89835114149642, 90.9477086339766];
    let (p, _) = Part::new("tiny", &v, Some(cof), 0.15342837180990404).unwrap();
    let d = push_stability(&p);
    compare(&p, &d, 103.04758700338255, 98.05296793276916).unwrap_or_else(|e| panic!("{e}"));
    check_part(&p, 11916817650280948079).unwrap_or_else(|e| panic!("{e}"));
    check_near_boundaries(&p, 11916817650280948079).unwrap_or_else(|e| panic!("{e}"));
}
