//! The squeezing analysis against the two-plane simulator (`suregrasp_oracle::squeeze`), on
//! random convex parts and the shipped examples.
//!
//! For each random part (3-10 vertices: points on a randomly stretched, rotated, scaled and
//! translated ellipse, or the hull of random points; COF strictly inside and not near the
//! boundary; mu in [0, 1], sometimes exactly 0) we build the seek/avoidance, offset-grasp (both
//! planes), squeeze-grasp and push-grasp diagrams, and run moves inside their regions (at least
//! [`MARGIN_DEG`] from the region's outline) through the oracle with the executions each
//! diagram promises to cover:
//!
//! * offset-grasp: plane #1 touches first and pushes for a delay (none, random amounts of
//!   turning up to the push's whole rotation, until settled), then plane #2 arrives;
//! * offset-grasp-plane2: the same with plane #2 first;
//! * squeeze-grasp: both of those;
//! * push-grasp: plane #1 pushes until the part settles, then squeezes;
//! * seek/avoidance: both planes touch at once.
//!
//! Every execution must end in the region's grasp (same features, same final phi), or for an
//! avoidance region in the V-V wedge. Moves outside every squeeze-grasp region are run through
//! both planes and several delays: some execution must differ. The plane #2 diagram must be
//! the plane #1 diagram turned by 180 degrees and reflected about `delta = 90`. Named cases:
//! the shipped pentagon, octagon and triangle.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use suregrasp_core::diagram::{Diagram, DiagramKind, Label, Location};
use suregrasp_core::feature::Feature as CoreFeature;
use suregrasp_core::grasp::{
    offset_grasp, offset_grasp_plane2, push_grasp, seek_avoidance_diagram, squeeze_grasp,
};
use suregrasp_core::part::Part;
use suregrasp_oracle::squeeze::{simulate_squeeze, squeeze_from, Delay, Plane, SqueezeResult};
use suregrasp_oracle::{push_for, Pushed};

mod common;
use common::{agrees, angle_diff, ellipse, point_in_region};

/// Moves closer than this (max-norm, degrees) to their region's outline are not compared.
const MARGIN_DEG: f64 = 0.5;
/// [`MARGIN_DEG`], or `SQUEEZE_ORACLE_MARGIN` for a soak closer to the outlines (the oracle
/// is exact up to rounding: snapping makes each edge arrival exact).
fn inside_margin() -> f64 {
    std::env::var("SQUEEZE_ORACLE_MARGIN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(MARGIN_DEG)
}

/// Random delays per plane and move (besides none and until settled).
const RANDOM_DELAYS: usize = 2;

/// A random part as in `push_oracle.rs` (3-10 hull vertices, COF at least 1% of the longest
/// edge inside every edge, mu in [0, 1], one part in five frictionless), or `None` when the
/// draw is degenerate.
fn random_part(rng: &mut StdRng, frictionless: bool) -> Option<Part> {
    let outline: Vec<[f64; 2]> = if rng.random_bool(0.75) {
        let n = rng.random_range(3..=10usize);
        let gaps: Vec<f64> = (0..n).map(|_| rng.random_range(0.2..1.0)).collect();
        ellipse(
            &gaps,
            rng.random_range(0.15..1.0),
            rng.random_range(0.0..360.0),
            rng.random_range(-2.0..2.0),
            [rng.random_range(-50.0..50.0), rng.random_range(-50.0..50.0)],
        )
    } else {
        let m = rng.random_range(3..=12usize);
        (0..m)
            .map(|_| {
                [
                    3.0 * rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                ]
            })
            .collect()
    };
    let weights: Vec<f64> = (0..outline.len())
        .map(|_| rng.random_range(0.01..1.0))
        .collect();
    let shrink = rng.random_range(0.0..0.9);
    let mu = if frictionless {
        0.0
    } else {
        rng.random_range(0.0..1.0)
    };
    let (hull, _) = Part::new("hull", &outline, None, mu).ok()?;
    let v = hull.vertices();
    let n = v.len();
    if !(3..=10).contains(&n) {
        return None;
    }
    let centroid = [
        v.iter().map(|p| p[0]).sum::<f64>() / n as f64,
        v.iter().map(|p| p[1]).sum::<f64>() / n as f64,
    ];
    let w = &weights[..n];
    let wsum: f64 = w.iter().sum();
    let target = [
        v.iter().zip(w).map(|(p, w)| p[0] * w).sum::<f64>() / wsum,
        v.iter().zip(w).map(|(p, w)| p[1] * w).sum::<f64>() / wsum,
    ];
    let cof = [
        centroid[0] + shrink * (target[0] - centroid[0]),
        centroid[1] + shrink * (target[1] - centroid[1]),
    ];
    for k in 0..n {
        let (a, b) = (v[k], v[(k + 1) % n]);
        let e = [b[0] - a[0], b[1] - a[1]];
        let dist = (e[0] * (cof[1] - a[1]) - e[1] * (cof[0] - a[0])) / e[0].hypot(e[1]);
        if dist < 0.01 * hull.scale() {
            return None;
        }
    }
    Part::new("random", &outline, Some(cof), mu)
        .ok()
        .map(|(p, _)| p)
}

/// The random parts of a sweep: `count` parts from `seed`, every fifth frictionless. For a
/// soak, `SQUEEZE_ORACLE_PARTS=N` sets the count and `SQUEEZE_ORACLE_SEED=S` mixes into the
/// seed.
fn parts(seed: u64, count: usize) -> Vec<(Part, u64)> {
    let env = |name: &str| std::env::var(name).ok().and_then(|s| s.parse::<u64>().ok());
    let count = env("SQUEEZE_ORACLE_PARTS").map_or(count, |n| n as usize);
    let mut rng = StdRng::seed_from_u64(seed ^ env("SQUEEZE_ORACLE_SEED").unwrap_or(0));
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let frictionless = out.len() % 5 == 0;
        if let Some(p) = random_part(&mut rng, frictionless) {
            out.push((p, rng.random()));
        }
    }
    out
}

/// The push of plane `first` alone, until it settles (or rolls).
fn push_alone(part: &Part, delta: f64, phi: f64, first: Plane) -> Pushed {
    let (p, d) = match first {
        Plane::One => (phi, delta),
        Plane::Two => ((phi + 180.0).rem_euclid(360.0), 180.0 - delta),
    };
    push_for(part.vertices(), part.cof(), part.mu(), p, d, f64::INFINITY)
}

/// Delays to try: none, `k` random amounts of turning within the push's own rotation (a full
/// turn when it rolls), and until settled.
fn delays(
    part: &Part,
    delta: f64,
    phi: f64,
    first: Plane,
    k: usize,
    rng: &mut StdRng,
) -> Vec<Delay> {
    let whole = match push_alone(part, delta, phi, first) {
        Pushed::Settled { rotation_deg, .. } => rotation_deg.abs(),
        _ => 360.0,
    };
    let mut out = vec![Delay::Rotation(0.0)];
    if whole > 0.0 {
        out.extend((0..k).map(|_| Delay::Rotation(rng.random::<f64>() * whole)));
    }
    out.push(Delay::UntilSettled);
    out
}

fn describe(part: &Part) -> String {
    format!(
        "part: vertices {:?}, cof {:?}, mu {}",
        part.vertices(),
        part.cof(),
        part.mu()
    )
}

/// What each diagram promises: the executions of a move that must all end in its label.
fn executions(
    kind: DiagramKind,
    part: &Part,
    delta: f64,
    phi: f64,
    rng: &mut StdRng,
) -> Vec<(Plane, Option<Delay>)> {
    let firsts: &[Plane] = match kind {
        DiagramKind::OffsetGrasp => &[Plane::One],
        DiagramKind::OffsetGraspPlane2 => &[Plane::Two],
        DiagramKind::SqueezeGrasp => &[Plane::One, Plane::Two],
        DiagramKind::PushGrasp => return vec![(Plane::One, Some(Delay::UntilSettled))],
        // Both planes at once: no push.
        _ => return vec![(Plane::One, None)],
    };
    firsts
        .iter()
        .flat_map(|&f| {
            delays(part, delta, phi, f, RANDOM_DELAYS, rng)
                .into_iter()
                .map(move |d| (f, Some(d)))
        })
        .collect()
}

fn run(part: &Part, delta: f64, phi: f64, first: Plane, delay: Option<Delay>) -> SqueezeResult {
    match delay {
        None => squeeze_from(part.vertices(), part.mu(), phi),
        Some(d) => simulate_squeeze(part.vertices(), part.cof(), part.mu(), phi, delta, first, d),
    }
}

#[derive(Default, Debug, Clone, Copy)]
struct Stats {
    parts: usize,
    regions: usize,
    regions_covered: usize,
    moves: usize,
    executions: usize,
    wedged: usize,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.parts += o.parts;
        self.regions += o.regions;
        self.regions_covered += o.regions_covered;
        self.moves += o.moves;
        self.executions += o.executions;
        self.wedged += o.wedged;
    }
}

/// Up to `per_region` moves in every region of `d` (from 8 tries each), every execution the
/// diagram covers compared with the oracle.
fn check_regions(part: &Part, d: &Diagram, per_region: usize, seed: u64) -> Result<Stats, String> {
    let mut rng = StdRng::seed_from_u64(seed);
    let margin = inside_margin();
    let mut st = Stats {
        parts: 1,
        regions: d.regions.len(),
        ..Stats::default()
    };
    for (r, region) in d.regions.iter().enumerate() {
        let mut hits = 0;
        for _ in 0..8 {
            if hits == per_region {
                break;
            }
            let Some((delta, phi)) = point_in_region(d, r, &mut rng) else {
                continue;
            };
            if d.locate(delta, phi) != Location::Inside(r) || d.margin(delta, phi) <= margin {
                continue;
            }
            hits += 1;
            st.moves += 1;
            for (first, delay) in executions(d.kind, part, delta, phi, &mut rng) {
                let got = run(part, delta, phi, first, delay);
                st.executions += 1;
                if !agrees(region.label, region.final_phi, got) {
                    return Err(format!(
                        "{} diagram says {:?} (final phi {}, margin {:.3}) at delta {delta}, \
                         phi {phi}; oracle with {first:?} first, delay {delay:?} says {got:?}\n{}",
                        d.kind.name(),
                        region.label,
                        region.final_phi.unwrap_or(f64::NAN),
                        d.margin(delta, phi),
                        describe(part)
                    ));
                }
                if matches!(got, SqueezeResult::Wedged { .. }) {
                    st.wedged += 1;
                }
            }
        }
        if hits > 0 {
            st.regions_covered += 1;
        }
    }
    Ok(st)
}

/// Run `build` over the sweep's parts and check its regions.
fn sweep(seed: u64, count: usize, per_region: usize, build: fn(&Part) -> Diagram) -> Stats {
    let mut total = Stats::default();
    for (part, s) in parts(seed, count) {
        let d = build(&part);
        total += check_regions(&part, &d, per_region, s).unwrap_or_else(|e| panic!("{e}"));
    }
    eprintln!("{total:?}");
    total
}

/// Parts per sweep (the sweeps share them: the same seed).
const PARTS: usize = 80;
const SEED: u64 = 1985;

#[test]
fn offset_grasp_regions_grasp_with_plane1_first_after_any_delay() {
    let st = sweep(SEED, PARTS, 2, offset_grasp);
    assert!(st.moves > 60, "{st:?}");
    assert!(
        st.regions_covered as f64 >= 0.8 * st.regions as f64,
        "{st:?}"
    );
}

#[test]
fn offset_grasp_plane2_regions_grasp_with_plane2_first_after_any_delay() {
    let st = sweep(SEED, PARTS, 2, offset_grasp_plane2);
    assert!(st.moves > 60, "{st:?}");
    assert!(
        st.regions_covered as f64 >= 0.8 * st.regions as f64,
        "{st:?}"
    );
}

#[test]
fn squeeze_grasp_regions_grasp_whichever_plane_is_first() {
    let st = sweep(SEED, PARTS, 2, squeeze_grasp);
    assert!(st.moves > 20, "{st:?}");
}

#[test]
fn push_grasp_regions_grasp_after_pushing_until_settled() {
    let st = sweep(SEED, PARTS, 3, push_grasp);
    assert!(st.moves > 150, "{st:?}");
    assert!(
        st.regions_covered as f64 >= 0.9 * st.regions as f64,
        "{st:?}"
    );
}

#[test]
fn seek_avoidance_regions_grasp_or_wedge_with_both_planes_at_once() {
    let st = sweep(SEED, PARTS, 3, seek_avoidance_diagram);
    assert!(st.moves > 150, "{st:?}");
    assert!(st.wedged > 20, "{st:?}");
}

/// Moves just inside the outlines of every region (1e-5 to 1e-1 degrees in, at least 1e-6 from
/// the outline), every execution the diagram covers compared with the oracle: where a wrong
/// clip, shift or basin end would show first.
fn check_near_outlines(
    part: &Part,
    d: &Diagram,
    per_region: usize,
    seed: u64,
) -> Result<usize, String> {
    let mut rng = StdRng::seed_from_u64(seed ^ 0x5eed);
    let mut compared = 0;
    for (r, region) in d.regions.iter().enumerate() {
        let segs = region.region.outline();
        if segs.is_empty() {
            continue;
        }
        for _ in 0..per_region {
            let (a, b) = segs[rng.random_range(0..segs.len())];
            let s = rng.random::<f64>();
            let off = 10f64.powf(rng.random_range(-5.0..-1.0));
            let delta = a[0] + s * (b[0] - a[0]) + off * rng.random_range(-1.0..1.0);
            let phi =
                (a[1] + s * (b[1] - a[1]) + off * rng.random_range(-1.0..1.0)).rem_euclid(360.0);
            if !(delta > 0.0 && delta < 180.0)
                || d.locate(delta, phi) != Location::Inside(r)
                || d.margin(delta, phi) < 1e-6
            {
                continue;
            }
            for (first, delay) in executions(d.kind, part, delta, phi, &mut rng) {
                let got = run(part, delta, phi, first, delay);
                if !agrees(region.label, region.final_phi, got) {
                    return Err(format!(
                        "{} diagram says {:?} (final phi {}, margin {:.3e}) at delta {delta}, \
                         phi {phi}; oracle with {first:?} first, delay {delay:?} says {got:?}\n{}",
                        d.kind.name(),
                        region.label,
                        region.final_phi.unwrap_or(f64::NAN),
                        d.margin(delta, phi),
                        describe(part)
                    ));
                }
                compared += 1;
            }
        }
    }
    Ok(compared)
}

#[test]
fn every_diagram_holds_just_inside_its_outlines() {
    let builds: [fn(&Part) -> Diagram; 5] = [
        seek_avoidance_diagram,
        offset_grasp,
        offset_grasp_plane2,
        squeeze_grasp,
        push_grasp,
    ];
    let mut compared = 0;
    for (part, seed) in parts(SEED ^ 0x0b0d, PARTS / 2) {
        for build in builds {
            let d = build(&part);
            compared += check_near_outlines(&part, &d, 3, seed).unwrap_or_else(|e| panic!("{e}"));
        }
    }
    eprintln!("near outlines: {compared} executions");
    assert!(compared > 1000, "{compared}");
}

/// The distance (max-norm, degrees) from a move to the nearest region outline of `d`.
fn clearance(d: &Diagram, delta: f64, phi: f64) -> f64 {
    d.regions
        .iter()
        .map(|r| r.region.margin(delta, phi))
        .fold(f64::INFINITY, f64::min)
}

/// The executions that could spoil a move outside a combined diagram: the diagram's own
/// executions with more random delays, and for push-grasp, when the push rolls forever, plane
/// #2 arriving after random amounts of rolling.
fn spoilers(
    kind: DiagramKind,
    part: &Part,
    delta: f64,
    phi: f64,
    rng: &mut StdRng,
) -> Vec<(Plane, Delay)> {
    let firsts: &[Plane] = match kind {
        DiagramKind::OffsetGrasp => &[Plane::One],
        DiagramKind::OffsetGraspPlane2 => &[Plane::Two],
        DiagramKind::SqueezeGrasp => &[Plane::One, Plane::Two],
        DiagramKind::PushGrasp => {
            if push_alone(part, delta, phi, Plane::One).is_settled() {
                return vec![(Plane::One, Delay::UntilSettled)];
            }
            &[Plane::One]
        }
        other => panic!("{other:?} is not a combined diagram"),
    };
    firsts
        .iter()
        .flat_map(|&f| {
            delays(part, delta, phi, f, 4, rng)
                .into_iter()
                .map(move |d| (f, d))
        })
        .collect()
}

/// `true` when every outcome is the same grasp (same features, same final phi).
fn one_grasp(outcomes: &[SqueezeResult]) -> bool {
    outcomes.iter().all(|o| match (*o, outcomes[0]) {
        (
            SqueezeResult::Grasp {
                plane1,
                plane2,
                final_phi,
            },
            SqueezeResult::Grasp {
                plane1: p1,
                plane2: p2,
                final_phi: f,
            },
        ) => (plane1, plane2) == (p1, p2) && angle_diff(final_phi, f).abs() < 1e-6,
        _ => false,
    })
}

/// Moves outside every region of a combined diagram (and more than [`MARGIN_DEG`] from every
/// outline) are not guaranteed: across the executions the diagram covers, the outcomes are
/// not all one and the same grasp. Returns (moves, executions).
fn check_outside(
    build: fn(&Part) -> Diagram,
    count: usize,
    tries: usize,
    seed: u64,
) -> (usize, usize) {
    let mut rng = StdRng::seed_from_u64(seed);
    let (mut moves, mut executions) = (0, 0);
    let mut failures = Vec::new();
    for (part, _) in parts(SEED, count) {
        let d = build(&part);
        let mut tried = 0;
        for _ in 0..tries {
            if tried == 4 {
                break;
            }
            let (delta, phi) = (rng.random_range(0.5..179.5), rng.random_range(0.0..360.0));
            if d.locate(delta, phi) != Location::Boundary || clearance(&d, delta, phi) <= MARGIN_DEG
            {
                continue;
            }
            tried += 1;
            moves += 1;
            let outcomes: Vec<SqueezeResult> = spoilers(d.kind, &part, delta, phi, &mut rng)
                .into_iter()
                .map(|(first, delay)| run(&part, delta, phi, first, Some(delay)))
                .collect();
            executions += outcomes.len();
            if one_grasp(&outcomes) {
                failures.push(format!(
                    "{}: outside every region at delta {delta}, phi {phi}, yet always {:?}\n{}",
                    d.kind.name(),
                    outcomes[0],
                    describe(&part)
                ));
            }
        }
    }
    eprintln!("outside moves {moves}, executions {executions}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    (moves, executions)
}

#[test]
fn moves_outside_the_squeeze_grasp_diagram_are_not_guaranteed() {
    let (moves, _) = check_outside(squeeze_grasp, PARTS, 40, SEED ^ 0x0075);
    assert!(moves > 100, "{moves}");
}

#[test]
fn moves_outside_the_offset_grasp_diagrams_are_not_guaranteed() {
    let (moves, _) = check_outside(offset_grasp, PARTS, 40, SEED ^ 0x0076);
    assert!(moves > 100, "{moves}");
    let (moves, _) = check_outside(offset_grasp_plane2, PARTS, 40, SEED ^ 0x0077);
    assert!(moves > 100, "{moves}");
}

#[test]
fn moves_outside_the_push_grasp_diagram_are_not_guaranteed() {
    // Push-grasp covers most moves: what is left is rolling pushes and pushes that settle
    // where the squeeze wedges.
    let (moves, _) = check_outside(push_grasp, 5 * PARTS, 400, SEED ^ 0x0078);
    assert!(moves > 30, "{moves}");
}

/// The seek/avoidance diagram covers every move but its boundaries: every orientation flows
/// into a basin or is wedged.
#[test]
fn seek_avoidance_diagram_covers_everything() {
    for (part, _) in parts(SEED, PARTS) {
        let d = seek_avoidance_diagram(&part);
        let total: f64 = d.regions.iter().map(|r| r.region.area()).sum();
        assert!(
            (total - 180.0 * 360.0).abs() < 1e-6 * 180.0 * 360.0,
            "areas sum to {total}\n{}",
            describe(&part)
        );
    }
}

fn swap(label: Label) -> Label {
    match label {
        Label::Grasp { plane1, plane2 } => Label::Grasp {
            plane1: plane2,
            plane2: plane1,
        },
        other => other,
    }
}

/// The plane #2 diagram is the plane #1 diagram turned by 180 degrees in phi and reflected
/// about delta = 90, with the grasps' features swapped.
#[test]
fn plane2_diagram_is_the_plane1_diagram_turned_and_reflected() {
    let mut rng = StdRng::seed_from_u64(SEED ^ 0x0180);
    let mut compared = 0;
    for (part, _) in parts(SEED, PARTS) {
        let (o1, o2) = (offset_grasp(&part), offset_grasp_plane2(&part));
        let at = |d: &Diagram, delta: f64, phi: f64| match d.locate(delta, phi) {
            Location::Inside(i) => Some((
                d.regions[i].label,
                d.regions[i].final_phi.unwrap_or(f64::NAN),
            )),
            _ => None,
        };
        for _ in 0..300 {
            let (delta, phi) = (rng.random_range(0.1..179.9), rng.random_range(0.0..360.0));
            let (m1, m2) = (o1.margin(180.0 - delta, phi + 180.0), o2.margin(delta, phi));
            if m1.max(m2) <= 1e-6 || (m1 > 0.0 && m1 <= 1e-6) || (m2 > 0.0 && m2 <= 1e-6) {
                continue;
            }
            let one = at(&o1, 180.0 - delta, phi + 180.0).map(|(l, f)| (swap(l), f + 180.0));
            let two = at(&o2, delta, phi);
            let same = match (one, two) {
                (None, None) => true,
                (Some((l1, f1)), Some((l2, f2))) => l1 == l2 && angle_diff(f1, f2).abs() < 1e-9,
                _ => false,
            };
            assert!(
                same,
                "plane #2 diagram at ({delta}, {phi}) is {two:?}; the plane #1 diagram at \
                 ({}, {}) turned gives {one:?}\n{}",
                180.0 - delta,
                phi + 180.0,
                describe(&part)
            );
            compared += 1;
        }
    }
    assert!(compared > 5000, "{compared}");
}

/// A shipped example part, `parts/NAME.json`.
fn shipped(name: &str) -> Part {
    let path = format!("{}/../../parts/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let point = |p: &serde_json::Value| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()];
    let vertices: Vec<[f64; 2]> = v["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(point)
        .collect();
    Part::new(
        name,
        &vertices,
        Some(point(&v["cof"])),
        v["mu"].as_f64().unwrap(),
    )
    .unwrap()
    .0
}

#[test]
fn shipped_examples_are_the_named_cases() {
    let p = shipped("pentagon");
    assert_eq!(p.len(), 5);
    assert_eq!((p.cof(), p.mu()), ([5.5, 4.0], 0.3));
    let o = shipped("octagon");
    assert_eq!((o.len(), o.mu()), (8, 1.0));
    for v in o.vertices() {
        let a = v[1].atan2(v[0]).to_degrees();
        assert!((v[0].hypot(v[1]) - 10.0).abs() < 1e-9);
        assert!(
            ((a - 22.5).rem_euclid(45.0) + 1e-9).rem_euclid(45.0) < 2e-9,
            "{a}"
        );
    }
    let t = shipped("triangle");
    assert_eq!((t.cof(), t.mu()), ([2.6, 1.0], 0.25));
}

/// The shipped pentagon is a roly-pointy part: no squeeze-grasp at all, yet grasps by offset
/// and by push. Its offset-grasp moves work with plane #1 first and really fail for some
/// delay when plane #2 touches first.
#[test]
fn pentagon_has_offset_and_push_grasps_but_no_squeeze_grasp() {
    let p = shipped("pentagon");
    assert!(squeeze_grasp(&p).regions.is_empty());
    let o1 = offset_grasp(&p);
    assert!(!o1.regions.is_empty());
    assert!(!push_grasp(&p).regions.is_empty());
    check_regions(&p, &o1, 4, 7).unwrap_or_else(|e| panic!("{e}"));
    check_regions(&p, &push_grasp(&p), 4, 8).unwrap_or_else(|e| panic!("{e}"));
    let mut rng = StdRng::seed_from_u64(9);
    let mut moves = 0;
    for (r, region) in o1.regions.iter().enumerate() {
        for _ in 0..6 {
            let Some((delta, phi)) = point_in_region(&o1, r, &mut rng) else {
                continue;
            };
            if o1.margin(delta, phi) <= MARGIN_DEG {
                continue;
            }
            let fails = delays(&p, delta, phi, Plane::Two, 6, &mut rng)
                .into_iter()
                .any(|d| {
                    !agrees(
                        region.label,
                        region.final_phi,
                        run(&p, delta, phi, Plane::Two, Some(d)),
                    )
                });
            assert!(
                fails,
                "offset move ({delta}, {phi}) grasps {:?} with plane #2 first too",
                region.label
            );
            moves += 1;
        }
    }
    assert!(moves >= 6, "{moves}");
}

/// The shipped octagon (mu = 1, alpha = 45): every V-V squeeze wedges, so only a push that
/// settles flat before plane #2 arrives grasps.
#[test]
fn octagon_grasps_only_by_pushing_until_settled() {
    let p = shipped("octagon");
    assert!(offset_grasp(&p).regions.is_empty());
    assert!(offset_grasp_plane2(&p).regions.is_empty());
    assert!(squeeze_grasp(&p).regions.is_empty());
    let pg = push_grasp(&p);
    assert!(!pg.regions.is_empty());
    let st = check_regions(&p, &pg, 6, 10).unwrap_or_else(|e| panic!("{e}"));
    assert!(st.moves >= pg.regions.len(), "{st:?}");
    // In those regions, the other plane arriving early (no push) wedges on two vertices.
    let mut rng = StdRng::seed_from_u64(11);
    for r in 0..pg.regions.len() {
        for _ in 0..4 {
            let Some((delta, phi)) = point_in_region(&pg, r, &mut rng) else {
                continue;
            };
            let off_flat = (0..8).all(|k| angle_diff(phi, p.xi(k)).abs() > MARGIN_DEG);
            if pg.margin(delta, phi) <= MARGIN_DEG || !off_flat {
                continue;
            }
            let got = run(&p, delta, phi, Plane::One, Some(Delay::Rotation(0.0)));
            assert!(
                matches!(got, SqueezeResult::Wedged { .. }),
                "({delta}, {phi}): {got:?}"
            );
        }
    }
}

/// The paper's triangle: squeeze-grasps e1 against V3 both ways round.
#[test]
fn triangle_squeeze_grasps_e1_against_v3_both_ways() {
    let t = shipped("triangle");
    let d = squeeze_grasp(&t);
    let labels: Vec<Label> = d.regions.iter().map(|r| r.label).collect();
    for (a, b) in [
        (CoreFeature::Edge(0), CoreFeature::Vertex(2)),
        (CoreFeature::Vertex(2), CoreFeature::Edge(0)),
    ] {
        assert!(
            labels.contains(&Label::Grasp {
                plane1: a,
                plane2: b
            }),
            "{labels:?}"
        );
    }
    let st = check_regions(&t, &d, 8, 12).unwrap_or_else(|e| panic!("{e}"));
    assert!(st.moves >= 16, "{st:?}");
}
