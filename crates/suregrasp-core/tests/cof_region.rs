//! The diagrams with the COF anywhere in a region (issue 12, `crate::cof`) against the
//! definition-level simulators run at COFs drawn in the region — its centre, its boundary, the
//! exact tangent points of the rays from every vertex (where each band's bound is reached) and
//! random interior points — and at frictions across the interval, ends included.
//!
//! * Soundness: a move in a guaranteed region ends in its label for every one of them.
//! * Exactness of push-stability: a move outside every region (by a margin) has two different
//!   outcomes among them.
//! * Tightness of the combined diagrams (sound, not exact: bands are bounded separately): the
//!   share of moves whose sampled outcomes all agree that the diagram keeps.
//! * A zero region is the known COF; a region shrinking to a point converges to it; a larger
//!   region never adds a move.
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{Diagram, DiagramKind, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_oracle::squeeze::SqueezeResult;
use suregrasp_oracle::{simulate_push, PushResult};

mod common;
use common::{agrees, executions, point_in_region, random_part};

/// The distance from the part's COF to the nearest edge line.
fn clearance(part: &Part) -> f64 {
    let c = part.cof();
    (0..part.len())
        .map(|k| {
            let (a, b) = (part.vertex(k), part.vertex(k + 1));
            let e = [b[0] - a[0], b[1] - a[1]];
            ((c[1] - a[1]) * e[0] - (c[0] - a[0]) * e[1]) / e[0].hypot(e[1])
        })
        .fold(f64::INFINITY, f64::min)
}

fn disk(part: &Part, fraction: f64) -> CofRegion {
    CofRegion::Disk {
        center: part.cof(),
        radius: fraction * clearance(part),
    }
}

/// COFs to try: the centre, 16 boundary points, the two tangent points seen from each vertex
/// (a hair inside), and `random` uniform interior points.
fn cof_samples(part: &Part, region: &CofRegion, random: usize, rng: &mut StdRng) -> Vec<[f64; 2]> {
    let mut out = region.sample_boundary(part.cof(), 16);
    if let CofRegion::Disk { center, radius } = region {
        let r = radius * (1.0 - 1e-9);
        for v in part.vertices() {
            let d = [center[0] - v[0], center[1] - v[1]];
            let dist = d[0].hypot(d[1]);
            let half = (r / dist).asin();
            let len = (dist * dist - r * r).sqrt();
            for s in [-1.0, 1.0] {
                let (sn, cs) = (s * half).sin_cos();
                let u = [
                    (d[0] * cs - d[1] * sn) / dist,
                    (d[0] * sn + d[1] * cs) / dist,
                ];
                out.push([v[0] + len * u[0], v[1] + len * u[1]]);
            }
        }
    }
    for _ in 0..random {
        out.push(region.point_at(part.cof(), rng.random(), rng.random()));
    }
    out
}

fn push_label(part: &Part, c: [f64; 2], mu: f64, delta: f64, phi: f64) -> Option<Label> {
    match simulate_push(part.vertices(), c, mu, phi, delta) {
        PushResult::Settled { edge, .. } => Some(Label::Edge { edge }),
        PushResult::Rolls { .. } => Some(Label::Rolls),
        PushResult::Ambiguous => None,
    }
}

/// A grasp's identity from an oracle squeeze (features and final phi to 1e-6 degrees).
fn grasp_key(got: &SqueezeResult) -> Option<String> {
    match got {
        SqueezeResult::Grasp {
            plane1,
            plane2,
            final_phi,
        } => Some(format!(
            "{plane1:?}-{plane2:?}-{}",
            (final_phi.rem_euclid(360.0) * 1e6).round()
        )),
        _ => None,
    }
}

const KINDS: [DiagramKind; 5] = [
    DiagramKind::PushStability,
    DiagramKind::PushGrasp,
    DiagramKind::OffsetGrasp,
    DiagramKind::OffsetGraspPlane2,
    DiagramKind::SqueezeGrasp,
];

fn analysis(part: &Part, u: Uncertainty, cof: CofRegion) -> Analysis {
    Analysis::new(
        part,
        &Spec {
            cof,
            ..Spec::under(u)
        },
    )
    .unwrap()
}

proptest! {
    #![proptest_config(Config {
        cases: 16,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    })]

    #[test]
    fn guaranteed_moves_hold_for_every_cof_in_the_disk_and_every_friction(
        part in random_part(3..8, 0.0..0.8),
        fraction in 0.05f64..0.7,
        width in prop_oneof![Just(0.0), 0.0f64..0.2],
        seed in any::<u64>(),
    ) {
        let mut rng = StdRng::seed_from_u64(seed);
        let u = Uncertainty { mu_max: part.mu() + width, ..Uncertainty::exact(part.mu()) };
        let region = disk(&part, fraction);
        let a = analysis(&part, u, region.clone());
        let cofs = cof_samples(&part, &region, 4, &mut rng);
        let mus = [u.mu_min, u.mu_max, 0.5 * (u.mu_min + u.mu_max)];
        for kind in KINDS {
            let d = a.diagram(kind);
            for r in 0..d.regions.len() {
                for _ in 0..2 {
                    let Some((delta, phi)) = point_in_region(&d, r, &mut rng) else { continue };
                    if d.regions[r].region.margin(delta, phi) < 0.05 {
                        continue;
                    }
                    let (want, final_phi) = (d.regions[r].label, d.regions[r].final_phi);
                    for &c in &cofs {
                        for &mu in &mus {
                            if kind == DiagramKind::PushStability {
                                let got = push_label(&part, c, mu, delta, phi);
                                prop_assert_eq!(got, Some(want),
                                    "push ({}, {}) cof {:?} mu {}: {:?}", delta, phi, c, mu, region);
                                continue;
                            }
                            for (first, delay, got) in executions(kind, &part, c, mu, delta, phi, &mut rng) {
                                prop_assert!(agrees(want, final_phi, got),
                                    "{:?} ({}, {}) labelled {:?}: cof {:?} mu {} {:?} first, {:?}: {:?}; {:?}",
                                    kind, delta, phi, want, c, mu, first, delay, got, region);
                            }
                        }
                    }
                }
            }
        }
    }

    /// Push-stability under a COF disk is exact: a move in no guaranteed region (and not
    /// within 0.05 degrees of one) ends differently for two of the sampled COFs and
    /// frictions (the tangent points and the interval's ends reach every band's bounds).
    #[test]
    fn push_stability_under_a_cof_disk_is_exact(
        part in random_part(3..8, 0.0..0.8),
        fraction in 0.05f64..0.7,
        width in prop_oneof![Just(0.0), 0.0f64..0.2],
        seed in any::<u64>(),
    ) {
        let mut rng = StdRng::seed_from_u64(seed);
        let u = Uncertainty { mu_max: part.mu() + width, ..Uncertainty::exact(part.mu()) };
        let region = disk(&part, fraction);
        let d = analysis(&part, u, region.clone()).diagram(DiagramKind::PushStability);
        let cofs = cof_samples(&part, &region, 0, &mut rng);
        let outside = |delta: f64, phi: f64| {
            [(0.0, 0.0), (0.05, 0.0), (-0.05, 0.0), (0.0, 0.05), (0.0, -0.05)]
                .iter()
                .all(|(a, b)| matches!(d.locate(delta + a, phi + b), Location::Outside))
        };
        let mut checked = 0;
        for _ in 0..400 {
            if checked >= 6 {
                break;
            }
            let (delta, phi) = (rng.random_range(1.0..179.0), rng.random_range(0.0..360.0));
            if !outside(delta, phi) {
                continue;
            }
            let mut seen: Vec<Option<Label>> = Vec::new();
            for &c in &cofs {
                for mu in [u.mu_min, u.mu_max] {
                    let got = push_label(&part, c, mu, delta, phi);
                    if !seen.contains(&got) {
                        seen.push(got);
                    }
                }
            }
            if seen == [Some(Label::Rolls)] {
                continue; // the rolling region is under-claimed by design (module docs)
            }
            prop_assert!(seen.len() >= 2,
                "push ({}, {}) is in no region but always gives {:?}; {:?}", delta, phi, seen, region);
            checked += 1;
        }
    }
}

/// The share of moves whose sampled outcomes all agree on one grasp that the sound diagram
/// guarantees, over random parts: measured, printed, and held above a floor (the sampling
/// only finds fewer disagreements than there are, so the share is a lower bound).
#[test]
fn cof_region_keeps_most_of_the_sampled_guaranteed_moves() {
    let mut rng = StdRng::seed_from_u64(12);
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = random_part(3..8, 0.1..0.6);
    for kind in [
        DiagramKind::PushGrasp,
        DiagramKind::OffsetGrasp,
        DiagramKind::SqueezeGrasp,
    ] {
        let (mut sampled, mut kept) = (0usize, 0usize);
        for _ in 0..8 {
            let part = strategy.new_tree(&mut runner).unwrap().current();
            let region = disk(&part, 0.3);
            let a = analysis(&part, Uncertainty::exact(part.mu()), region.clone());
            let d: Diagram = a.diagram(kind);
            // Moves where the answer is in doubt: in the known COF's regions.
            let nominal =
                analysis(&part, Uncertainty::exact(part.mu()), CofRegion::Point).diagram(kind);
            let cofs = cof_samples(&part, &region, 2, &mut rng);
            let moves: Vec<(f64, f64)> = (0..nominal.regions.len())
                .flat_map(|r| (0..12).map(move |_| r))
                .filter_map(|r| point_in_region(&nominal, r, &mut rng))
                .collect();
            for (delta, phi) in moves {
                let mut keys: Vec<Option<String>> = Vec::new();
                for &c in &cofs {
                    for (_, _, got) in executions(kind, &part, c, part.mu(), delta, phi, &mut rng) {
                        let k = grasp_key(&got);
                        if !keys.contains(&k) {
                            keys.push(k);
                        }
                    }
                }
                if keys.len() != 1 || keys[0].is_none() {
                    continue;
                }
                sampled += 1;
                if matches!(d.locate(delta, phi), Location::Inside(_)) {
                    kept += 1;
                }
            }
        }
        let share = kept as f64 / sampled.max(1) as f64;
        println!("{kind:?}: the COF disk's diagram keeps {kept} of {sampled} sampled-guaranteed moves ({:.1}%)", 100.0 * share);
        assert!(
            sampled >= 50,
            "{kind:?}: too few sampled-guaranteed moves ({sampled})"
        );
        assert!(share > 0.8, "{kind:?}: keeps only {kept} of {sampled}");
    }
}

#[test]
fn a_zero_region_is_the_known_cof_and_a_shrinking_one_converges_to_it() {
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = random_part(3..9, 0.0..0.8);
    for _ in 0..20 {
        let part = strategy.new_tree(&mut runner).unwrap().current();
        let u = Uncertainty::exact(part.mu());
        let known = analysis(&part, u, CofRegion::Point);
        let zero = analysis(&part, u, disk(&part, 0.0));
        let tiny = analysis(&part, u, disk(&part, 1e-9));
        let small = analysis(&part, u, disk(&part, 0.2));
        let large = analysis(&part, u, disk(&part, 0.6));
        let mut rng = StdRng::seed_from_u64(7);
        for kind in KINDS {
            let k = known.diagram(kind);
            assert_eq!(zero.diagram(kind), k, "{kind:?}");
            // The tiny disk takes the outcome-set path, the known COF the unions: same regions.
            let t = tiny.diagram(kind);
            let area = |d: &Diagram| d.regions.iter().map(|r| r.region.area()).sum::<f64>();
            assert!(
                (area(&t) - area(&k)).abs() < 1e-3,
                "{kind:?}: {} vs {}",
                area(&t),
                area(&k)
            );
            assert_eq!(t.regions.len(), k.regions.len(), "{kind:?}");
            // More uncertainty never adds a move.
            let (s, l) = (small.diagram(kind), large.diagram(kind));
            for _ in 0..300 {
                let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
                for (wide, narrow) in [(&l, &s), (&s, &k)] {
                    if let Location::Inside(i) = wide.locate(delta, phi) {
                        if matches!(wide.regions[i].label, Label::Rolls) {
                            continue;
                        }
                        match narrow.locate(delta, phi) {
                            Location::Inside(j) => assert_eq!(
                                narrow.regions[j].label, wide.regions[i].label,
                                "{kind:?} ({delta}, {phi})"
                            ),
                            other => panic!("{kind:?} ({delta}, {phi}): guaranteed with the larger disk, {other:?} with the smaller"),
                        }
                    }
                }
            }
        }
    }
}
