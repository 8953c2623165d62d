//! Properties of the push-stability diagram that hold whatever the analysis does inside:
//! invariance under rigid motions and scaling of the input, under renumbering of the input
//! (another starting vertex, the other winding), the mirror symmetry
//! `(delta, phi) -> (180 - delta, 360 - phi)`, areas that tile the pushing space, and the
//! named cases whose answers are known by hand.
//!
//! Diagrams of two descriptions of one part are compared through the user's INPUT vertex
//! indices (an edge is the unordered pair of input indices of its ends), never through the
//! internal numbering, which the description may change.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Diagram, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
use suregrasp_core::report::FeatureRef;

const FULL_AREA: f64 = 180.0 * 360.0;

/// A random convex part as the user would give it: outline (counter-clockwise, on a stretched
/// ellipse), COF and mu. Parts whose two longest edges are nearly equal are rejected: which of
/// them is `e1` (and so where phi = 0 is) is then decided by rounding.
#[derive(Clone, Debug)]
struct Input {
    outline: Vec<[f64; 2]>,
    cof: [f64; 2],
    mu: f64,
    seed: u64,
}

fn input_strategy() -> impl Strategy<Value = Input> {
    (3usize..=12)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(0.2f64..1.0, n),
                0.2f64..1.0,
                0.0f64..360.0,
                prop::collection::vec(0.05f64..1.0, n),
                0.0f64..0.85,
                prop_oneof![1 => Just(0.0), 1 => Just(1.0), 4 => 0.0f64..1.5],
                any::<u64>(),
            )
        })
        .prop_map(|(gaps, ratio, turn, w, shrink, mu, seed)| {
            let total: f64 = gaps.iter().sum();
            let (s, c) = turn.to_radians().sin_cos();
            let mut t = 0.0_f64;
            let outline: Vec<[f64; 2]> = gaps
                .iter()
                .map(|g| {
                    let (x, y) = (2.0 * t.cos(), 2.0 * ratio * t.sin());
                    t += g / total * std::f64::consts::TAU;
                    [1.0 + c * x - s * y, -2.0 + s * x + c * y]
                })
                .collect();
            let n = outline.len() as f64;
            let centroid = [
                outline.iter().map(|p| p[0]).sum::<f64>() / n,
                outline.iter().map(|p| p[1]).sum::<f64>() / n,
            ];
            let wsum: f64 = w.iter().sum();
            let target = [
                outline.iter().zip(&w).map(|(p, w)| p[0] * w).sum::<f64>() / wsum,
                outline.iter().zip(&w).map(|(p, w)| p[1] * w).sum::<f64>() / wsum,
            ];
            let cof = [
                centroid[0] + shrink * (target[0] - centroid[0]),
                centroid[1] + shrink * (target[1] - centroid[1]),
            ];
            Input {
                outline,
                cof,
                mu,
                seed,
            }
        })
        .prop_filter("unique longest edge, COF off the boundary", |i| {
            usable(&i.outline, i.cof)
        })
}

fn usable(outline: &[[f64; 2]], cof: [f64; 2]) -> bool {
    let n = outline.len();
    let mut lens: Vec<f64> = (0..n)
        .map(|k| dist(outline[k], outline[(k + 1) % n]))
        .collect();
    lens.sort_by(|a, b| b.total_cmp(a));
    if lens[0] - lens[1] < 1e-6 * lens[0] {
        return false;
    }
    (0..n).all(|k| {
        let (a, b) = (outline[k], outline[(k + 1) % n]);
        let cross = (b[0] - a[0]) * (cof[1] - a[1]) - (b[1] - a[1]) * (cof[0] - a[0]);
        cross / dist(a, b) > 0.01 * lens[0]
    })
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn part(outline: &[[f64; 2]], cof: [f64; 2], mu: f64) -> Part {
    Part::new("p", outline, Some(cof), mu)
        .unwrap_or_else(|e| panic!("{e}: {outline:?} {cof:?}"))
        .0
}

/// A label in input terms: the sorted input indices of the edge's ends (through
/// [`FeatureRef`]), mapped by `map`; `None` for rolling.
fn key(p: &Part, label: Label, map: &dyn Fn(usize) -> usize) -> Option<[usize; 2]> {
    match label {
        Label::Edge { edge } => match FeatureRef::edge_of(p, edge) {
            FeatureRef::Edge { input, .. } => {
                let (a, b) = (map(input[0]), map(input[1]));
                Some([a.min(b), a.max(b)])
            }
            FeatureRef::Vertex { .. } => unreachable!("an edge's feature is an edge"),
        },
        Label::Rolls => None,
        other => panic!("not a push-stability label: {other:?}"),
    }
}

/// Sorted (key, area) of every region.
fn areas(p: &Part, d: &Diagram, map: &dyn Fn(usize) -> usize) -> Vec<(Option<[usize; 2]>, f64)> {
    let mut v: Vec<_> = d
        .regions
        .iter()
        .map(|r| (key(p, r.label, map), r.region.area()))
        .collect();
    v.sort_by_key(|a| a.0);
    v
}

/// Diagram `b` (of part `pb`, whose input index `i` is input index `map(i)` of `pa`) is
/// diagram `a` with moves sent through `moved`: same regions (by input edge) with the same
/// areas, and the same label at random moves.
#[allow(clippy::too_many_arguments)]
fn assert_same(
    pa: &Part,
    a: &Diagram,
    pb: &Part,
    b: &Diagram,
    map: &dyn Fn(usize) -> usize,
    moved: &dyn Fn(f64, f64) -> (f64, f64),
    seed: u64,
    what: &str,
) -> Result<(), TestCaseError> {
    let ka = areas(pa, a, &|i| i);
    let kb = areas(pb, b, map);
    prop_assert_eq!(ka.len(), kb.len(), "{}: region count", what);
    for (x, y) in ka.iter().zip(&kb) {
        prop_assert_eq!(x.0, y.0, "{}: region labels", what);
        prop_assert!(
            (x.1 - y.1).abs() < 1e-6,
            "{}: area of {:?}: {} vs {}",
            what,
            x.0,
            x.1,
            y.1
        );
    }
    let mut rng = StdRng::seed_from_u64(seed);
    for _ in 0..60 {
        let (delta, phi) = (rng.random_range(0.01..179.99), rng.random_range(0.0..360.0));
        let Location::Inside(i) = a.locate(delta, phi) else {
            continue;
        };
        if a.margin(delta, phi) < 1e-5 {
            continue;
        }
        let (db, pb_phi) = moved(delta, phi);
        let Location::Inside(j) = b.locate(db, pb_phi) else {
            return Err(TestCaseError::fail(format!(
                "{what}: ({delta}, {phi}) is in {:?} but ({db}, {pb_phi}) is in no region",
                a.regions[i].label
            )));
        };
        prop_assert_eq!(
            key(pa, a.regions[i].label, &|i| i),
            key(pb, b.regions[j].label, map),
            "{}: label at ({}, {})",
            what,
            delta,
            phi
        );
    }
    Ok(())
}

fn same_move(d: f64, p: f64) -> (f64, f64) {
    (d, p)
}

fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(cases),
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    }
}

fn transform(outline: &[[f64; 2]], f: impl Fn([f64; 2]) -> [f64; 2]) -> Vec<[f64; 2]> {
    outline.iter().map(|&p| f(p)).collect()
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn areas_tile_the_pushing_space(inp in input_strategy()) {
        let p = part(&inp.outline, inp.cof, inp.mu);
        let d = push_stability(&p);
        let total: f64 = d.regions.iter().map(|r| r.region.area()).sum();
        prop_assert!((total - FULL_AREA).abs() < 1e-6, "areas sum to {}", total);
        for r in &d.regions {
            prop_assert!(r.region.area() > 0.0);
        }
        // Each edge labels at most one region, and so does rolling.
        let mut labels: Vec<_> = d.regions.iter().map(|r| r.label).collect();
        let n = labels.len();
        labels.sort_by_key(|l| key(&p, *l, &|i| i));
        labels.dedup();
        prop_assert_eq!(labels.len(), n);
    }

    #[test]
    fn invariant_under_translation(inp in input_strategy(), dx in -1e3f64..1e3, dy in -1e3f64..1e3) {
        let (pa, pb) = (
            part(&inp.outline, inp.cof, inp.mu),
            part(&transform(&inp.outline, |p| [p[0] + dx, p[1] + dy]), [inp.cof[0] + dx, inp.cof[1] + dy], inp.mu),
        );
        let (a, b) = (push_stability(&pa), push_stability(&pb));
        assert_same(&pa, &a, &pb, &b, &|i| i, &same_move, inp.seed, "translation")?;
    }

    #[test]
    fn invariant_under_uniform_scaling(
        inp in input_strategy(),
        s in prop_oneof![Just(1e-3), Just(1e4), Just(1e-9), Just(1e9), (-3.0f64..4.0).prop_map(|e| 10f64.powf(e))],
    ) {
        let (pa, pb) = (
            part(&inp.outline, inp.cof, inp.mu),
            part(&transform(&inp.outline, |p| [s * p[0], s * p[1]]), [s * inp.cof[0], s * inp.cof[1]], inp.mu),
        );
        let (a, b) = (push_stability(&pa), push_stability(&pb));
        assert_same(&pa, &a, &pb, &b, &|i| i, &same_move, inp.seed, &format!("scale {s}"))?;
    }

    #[test]
    fn invariant_under_rotation_of_the_input(inp in input_strategy(), turn in 0.0f64..360.0) {
        let (s, c) = turn.to_radians().sin_cos();
        let r = |p: [f64; 2]| [c * p[0] - s * p[1], s * p[0] + c * p[1]];
        let (pa, pb) = (
            part(&inp.outline, inp.cof, inp.mu),
            part(&transform(&inp.outline, r), r(inp.cof), inp.mu),
        );
        let (a, b) = (push_stability(&pa), push_stability(&pb));
        assert_same(&pa, &a, &pb, &b, &|i| i, &same_move, inp.seed, &format!("rotation {turn}"))?;
    }

    #[test]
    fn invariant_under_change_of_starting_vertex_and_winding(
        inp in input_strategy(),
        shift in 0usize..12,
        reverse in any::<bool>(),
    ) {
        let n = inp.outline.len();
        let shift = shift % n;
        // Input index i of the new outline is input index orig(i) of the original one.
        let orig = move |i: usize| {
            let j = (i + shift) % n;
            if reverse { n - 1 - j } else { j }
        };
        let mut base = inp.outline.clone();
        if reverse {
            base.reverse();
        }
        let outline: Vec<[f64; 2]> = (0..n).map(|i| base[(i + shift) % n]).collect();
        for (i, p) in outline.iter().enumerate() {
            prop_assert_eq!(*p, inp.outline[orig(i)]);
        }
        let (pa, pb) = (part(&inp.outline, inp.cof, inp.mu), part(&outline, inp.cof, inp.mu));
        let (a, b) = (push_stability(&pa), push_stability(&pb));
        assert_same(&pa, &a, &pb, &b, &orig, &same_move, inp.seed, &format!("shift {shift} reverse {reverse}"))?;
    }

    #[test]
    fn mirror_image_gives_the_mirrored_diagram(inp in input_strategy()) {
        let m = |p: [f64; 2]| [-p[0], p[1]];
        let (pa, pb) = (
            part(&inp.outline, inp.cof, inp.mu),
            part(&transform(&inp.outline, m), m(inp.cof), inp.mu),
        );
        let (a, b) = (push_stability(&pa), push_stability(&pb));
        // The mirror keeps input indices; e1 is the same physical edge (it is the unique
        // longest), traversed the other way.
        assert_same(&pa, &a, &pb, &b, &|i| i, &|d, p| (180.0 - d, 360.0 - p), inp.seed, "mirror")?;
        for r in &a.regions {
            if let Label::Edge { edge } = r.label {
                let k = key(&pa, r.label, &|i| i);
                let rb = b.regions.iter().find(|s| key(&pb, s.label, &|i| i) == k).unwrap();
                let mirrored = (360.0 - pa.xi(edge)).rem_euclid(360.0);
                let f = rb.final_phi.expect("an edge's final phi");
                let diff = (f - mirrored + 180.0).rem_euclid(360.0) - 180.0;
                prop_assert!(diff.abs() < 1e-9, "final phi {} vs {}", f, mirrored);
            }
        }
    }
}

fn label_at(d: &Diagram, delta: f64, phi: f64) -> Option<Label> {
    match d.locate(delta, phi) {
        Location::Inside(i) => Some(d.regions[i].label),
        _ => None,
    }
}

fn regular(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let t = (i as f64 * 360.0 / n as f64).to_radians();
            [t.cos(), t.sin()]
        })
        .collect()
}

/// A square with its COF at the centre, pushed straight (delta = 90), ends on the edge the
/// plane starts nearest: for phi within 45 degrees of an edge's xi, that edge, whatever mu.
#[test]
fn square_central_cof_pushed_straight_settles_on_the_nearest_edge() {
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    for mu in [0.0, 0.1, 0.25, 0.5, 1.0, 1.5] {
        let p = part(&sq, [0.5, 0.5], mu);
        let d = push_stability(&p);
        for k in 0..4 {
            let xi = p.xi(k);
            for off in [-44.9, -30.0, -10.0, -1e-3, 0.0, 1e-3, 10.0, 30.0, 44.9] {
                assert_eq!(
                    label_at(&d, 90.0, xi + off),
                    Some(Label::Edge { edge: k }),
                    "mu {mu} edge {k} phi {}",
                    xi + off
                );
            }
            // Exactly half-way between two edges the plane's normal points at the COF: no
            // guaranteed outcome.
            assert_eq!(d.locate(90.0, xi + 45.0), Location::Boundary, "mu {mu}");
        }
    }
}

/// The regular octagon with mu = 1 (alpha = 45, bands 45 degrees wide, COF at the centre) is
/// push-stable only for 67.5 < delta < 112.5: it rolls outside, and every edge is stable
/// inside.
#[test]
fn regular_octagon_mu_one_is_stable_only_for_delta_between_67_5_and_112_5() {
    let p = part(&regular(8), [0.0, 0.0], 1.0);
    let d = push_stability(&p);
    assert_eq!(d.regions.len(), 9);
    assert!((d.area_of(Label::Rolls) - 2.0 * 67.5 * 360.0).abs() < 1e-6);
    for k in 0..8 {
        let r = d
            .regions
            .iter()
            .find(|r| r.label == Label::Edge { edge: k })
            .expect("every edge has a region");
        let t = r.region.trapezoids();
        let d0 = t.iter().map(|t| t.d0).fold(f64::INFINITY, f64::min);
        let d1 = t.iter().map(|t| t.d1).fold(f64::NEG_INFINITY, f64::max);
        assert!(
            (d0 - 67.5).abs() < 1e-9 && (d1 - 112.5).abs() < 1e-9,
            "{d0} {d1}"
        );
        assert!((r.region.area() - 45.0 * 45.0).abs() < 1e-6);
    }
    for delta in [0.5, 20.0, 67.0, 113.0, 150.0, 179.5] {
        for j in 0..36 {
            let phi = 10.0 * j as f64 + 0.3;
            assert_eq!(
                label_at(&d, delta, phi),
                Some(Label::Rolls),
                "{delta} {phi}"
            );
        }
    }
    for delta in [68.0, 80.0, 90.0, 100.0, 112.0] {
        for k in 0..8 {
            let xi = p.xi(k);
            for off in [-0.4, 0.0, 0.4] {
                assert_eq!(
                    label_at(&d, delta, xi + off),
                    Some(Label::Edge { edge: k }),
                    "delta {delta} edge {k}"
                );
            }
        }
    }
}

/// The example triangle of the paper's Figure 23 (the crate's doc example): three regions
/// plus rolling, areas tiling the space, mirrored by its mirror image.
#[test]
fn paper_triangle_tiles_and_mirrors() {
    let pts = [[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]];
    let p = part(&pts, [2.6, 1.0], 0.25);
    let d = push_stability(&p);
    let total: f64 = d.regions.iter().map(|r| r.region.area()).sum();
    assert!((total - FULL_AREA).abs() < 1e-6);
    let m = part(&transform(&pts, |q| [-q[0], q[1]]), [-2.6, 1.0], 0.25);
    let dm = push_stability(&m);
    assert_same(
        &p,
        &d,
        &m,
        &dm,
        &|i| i,
        &|a, b| (180.0 - a, 360.0 - b),
        7,
        "mirror",
    )
    .unwrap();
}

/// Extreme scales keep the diagram: a 1e-3 and a 1e4 copy of a skewed pentagon.
#[test]
fn pentagon_at_tiny_and_huge_scales_keeps_its_diagram() {
    let pts = [[0.0, 0.0], [5.0, -1.0], [7.0, 2.0], [3.0, 5.0], [-1.0, 3.0]];
    let cof = [2.5, 1.5];
    let p = part(&pts, cof, 0.4);
    let d = push_stability(&p);
    for s in [1e-3, 1e4] {
        let q = part(
            &transform(&pts, |v| [s * v[0], s * v[1]]),
            [s * cof[0], s * cof[1]],
            0.4,
        );
        let dq = push_stability(&q);
        assert_same(&p, &d, &q, &dq, &|i| i, &same_move, 11, "scale").unwrap();
    }
}
