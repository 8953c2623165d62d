//! Validation of the shipped example parts against the simulation.
//!
//! The default run validates the triangle on a small sample (a few seconds on 2 cores). Set
//! `SUREGRASP_VALIDATION_SAMPLES=N` for a larger sample, and run the ignored tests
//! (`cargo test -p suregrasp-sim --release --test validation -- --ignored`) for every shipped
//! part.

use suregrasp_core::part::Part;
use suregrasp_core::push::push_stability;
use suregrasp_sim::validate::{run_trials, sample_moves, DiagramValidation, Trial, NEAR_DEG};
use suregrasp_sim::Settings;

/// A shipped part file (vertices, optional COF, mu).
fn shipped(text: &str) -> Part {
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let pt = |p: &serde_json::Value| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()];
    let pts: Vec<[f64; 2]> = v["vertices"].as_array().unwrap().iter().map(pt).collect();
    let cof = v.get("cof").filter(|c| !c.is_null()).map(pt);
    let name = v["name"].as_str().unwrap();
    Part::new(name, &pts, cof, v["mu"].as_f64().unwrap())
        .unwrap()
        .0
}

const TRIANGLE: &str = include_str!("../../../parts/triangle.json");
const SQUARE: &str = include_str!("../../../parts/square.json");
const RECTANGLE: &str = include_str!("../../../parts/rectangle.json");
const OCTAGON: &str = include_str!("../../../parts/octagon.json");
const PENTAGON: &str = include_str!("../../../parts/pentagon.json");

fn samples(default: usize) -> usize {
    std::env::var("SUREGRASP_VALIDATION_SAMPLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn validate(part: &Part, n: usize, seed: u64, jobs: usize) -> Vec<Trial> {
    let d = push_stability(part);
    let s = sample_moves(&d, n, seed, None);
    run_trials(part, &s, &Settings::default(), jobs, &|| {})
        .unwrap()
        .into_iter()
        .map(|(t, _)| t)
        .collect()
}

/// Every move more than NEAR_DEG inside its region agrees with the simulation.
fn assert_deep_agreement(part: &Part, n: usize, seed: u64) -> DiagramValidation {
    let v = DiagramValidation::new("push-stability", validate(part, n, seed, 2));
    let bad: Vec<&Trial> = v
        .disagreements
        .iter()
        .filter(|t| t.sample.margin_deg > NEAR_DEG)
        .collect();
    assert!(
        bad.is_empty(),
        "{}: disagreements more than {NEAR_DEG} degrees inside: {bad:#?}",
        part.name()
    );
    assert!(v.deep > 0);
    assert_eq!(v.deep, v.deep_agree);
    v
}

#[test]
fn the_shipped_triangle_agrees_more_than_3_degrees_inside_its_regions() {
    let v = assert_deep_agreement(&shipped(TRIANGLE), samples(24), 20261214);
    assert!(v.deep >= 14);
}

#[test]
fn the_same_seed_gives_the_same_report_on_any_number_of_threads() {
    let part = shipped(TRIANGLE);
    let a = validate(&part, 6, 5, 2);
    let b = validate(&part, 6, 5, 1);
    assert_eq!(a, b);
    assert_eq!(
        DiagramValidation::new("push-stability", a),
        DiagramValidation::new("push-stability", b)
    );
}

#[test]
#[ignore = "large: every shipped part; run with --ignored"]
fn every_shipped_part_agrees_more_than_3_degrees_inside_its_regions() {
    for text in [TRIANGLE, SQUARE, RECTANGLE, OCTAGON, PENTAGON] {
        assert_deep_agreement(&shipped(text), samples(100), 1);
    }
}

/// Issue 12: the triangle with its COF known only to a 0.3-unit disk. The diagrams guaranteed
/// for the disk, each move simulated with a COF drawn in it (a third on the boundary): every
/// move more than NEAR_DEG inside its region agrees, for the push and for push-grasp.
#[test]
fn a_cof_disk_agrees_more_than_3_degrees_inside_its_regions() {
    use suregrasp_core::cof::CofRegion;
    use suregrasp_sim::validate::{diagrams_under, draw_cofs};
    let part = shipped(TRIANGLE);
    let region = CofRegion::Disk {
        center: part.cof(),
        radius: 0.3,
    };
    let all = diagrams_under(&part, &region);
    for (k, d) in all.iter().enumerate() {
        if !matches!(
            d.kind,
            suregrasp_core::diagram::DiagramKind::PushStability
                | suregrasp_core::diagram::DiagramKind::PushGrasp
        ) {
            continue;
        }
        let mut s = sample_moves(d, samples(16), 20261218 + k as u64, None);
        draw_cofs(&mut s, &part, &region, 7 + k as u64);
        assert!(s.iter().all(|m| m.cof.is_some()));
        let trials: Vec<Trial> = run_trials(&part, &s, &Settings::default(), 2, &|| {})
            .unwrap()
            .into_iter()
            .map(|(t, _)| t)
            .collect();
        let v = DiagramValidation::new(d.kind.name(), trials);
        let bad: Vec<&Trial> = v
            .disagreements
            .iter()
            .filter(|t| t.sample.margin_deg > NEAR_DEG)
            .collect();
        assert!(bad.is_empty(), "{}: {bad:#?}", d.kind.name());
        assert!(v.deep >= 6, "{}: {} deep moves", d.kind.name(), v.deep);
        assert_eq!(v.deep, v.deep_agree);
    }
}
