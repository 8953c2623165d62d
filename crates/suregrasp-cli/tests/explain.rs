//! Answers that explain, end to end: a query that is not guaranteed says why (JSON `why`,
//! and `--text`), lists the nearest guaranteed move of each grasp (each guaranteed when asked
//! back), plans of symmetric parts group their ranking, and no angle prints as 360.

mod common;

use common::{example, run, s};
use serde_json::Value;
use std::fs;

fn query(args: &[&str]) -> Value {
    let mut all = vec!["query"];
    all.extend_from_slice(args);
    let r = run(&all);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 1, "{}", r.stdout);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn a_move_on_the_divergent_boundary_says_why_and_where_to_go() {
    let tri = example("triangle");
    let q = query(&[
        &tri,
        "--motion",
        "push",
        "--phi",
        "263.65980825409014",
        "--delta",
        "30",
    ]);
    assert_eq!(q["guaranteed"], false);
    let why = &q["why"];
    assert_eq!(why["kind"], "on_boundary", "{q}");
    assert_eq!(why["boundary"], "divergent");
    let names: Vec<&str> = why["outcomes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["e1", "e2"]);
    assert_eq!(
        why["outcomes"][0]["label"]["input"],
        serde_json::json!([0, 1])
    );
    assert!(why["sentence"].as_str().unwrap().contains("divergent"));
    // Every nearest guaranteed move is guaranteed, with the grasp it was given for.
    let nearest = q["nearest_guaranteed"].as_array().unwrap();
    assert_eq!(nearest.len(), 3);
    for n in nearest {
        let (phi, delta) = (n["phi"].to_string(), n["delta"].to_string());
        let back = query(&[&tri, "--motion", "push", "--phi", &phi, "--delta", &delta]);
        assert_eq!(back["guaranteed"], true, "{n}");
        assert_eq!(back["outcome"]["plane1"], n["label"]);
        assert!(back.get("why").is_none());
        let d = n["distance_deg"].as_f64().unwrap();
        assert!((0.0..360.0).contains(&d));
    }
    // The text form says the same in words.
    let r = run(&[
        "query",
        &tri,
        "--motion",
        "push",
        "--phi",
        "263.65980825409014",
        "--delta",
        "30",
        "--text",
    ]);
    assert_eq!(r.code, 0);
    assert!(
        r.stdout
            .contains("not guaranteed: on the divergent boundary"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains("nearest guaranteed move for e3"),
        "{}",
        r.stdout
    );
}

#[test]
fn uncertainty_and_friction_reasons() {
    let tri = example("triangle");
    let q = query(&[
        &tri, "--motion", "push", "--phi", "230", "--delta", "45", "--u-ori", "60",
    ]);
    assert_eq!(q["why"]["kind"], "rectangle", "{q}");
    assert!(q["why"]["sentence"]
        .as_str()
        .unwrap()
        .contains("phi +- 60 crosses the boundary"));
    let q = query(&[
        &tri,
        "--motion",
        "push",
        "--phi",
        "230",
        "--delta",
        "3",
        "--u-delta",
        "5",
    ]);
    assert_eq!(q["why"]["kind"], "delta_range", "{q}");
    let q = query(&[
        &tri, "--motion", "squeeze", "--phi", "100", "--delta", "90", "--mu-min", "0.15",
        "--mu-max", "0.35",
    ]);
    assert_eq!(q["why"]["kind"], "friction", "{q}");
    let outs = q["why"]["outcomes"].as_array().unwrap();
    assert!(outs.len() >= 2);
    for o in outs {
        let mu = o["mu"].as_array().unwrap();
        assert!(mu[0].as_f64().unwrap() >= 0.15 && mu[1].as_f64().unwrap() <= 0.35);
    }
    assert!(q["why"]["sentence"]
        .as_str()
        .unwrap()
        .ends_with("depending on friction"));
    let q = query(&[&tri, "--motion", "push", "--phi", "230", "--delta", "200"]);
    assert_eq!(q["why"]["kind"], "invalid_delta");
    // A guaranteed answer is as before: no why, no nearest.
    let q = query(&[&tri, "--motion", "push", "--phi", "230", "--delta", "45"]);
    assert!(
        q.get("why").is_none() && q.get("nearest_guaranteed").is_none(),
        "{q}"
    );
}

#[test]
fn symmetric_parts_group_their_ranking() {
    let dir = tempfile::tempdir().unwrap();
    for (name, order) in [
        ("octagon", 8),
        ("square", 4),
        ("triangle", 1),
        ("pentagon", 1),
    ] {
        let json = dir.path().join(format!("{name}-plan.json"));
        let out = dir.path().join(name);
        let r = run(&["plan", &example(name), "--out", s(&out), "--json", s(&json)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let p: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(p["symmetry"]["order"], order, "{name}");
        let ranking = p["ranking"].as_array().unwrap();
        let groups = p["groups"].as_array().unwrap();
        let total: u64 = groups.iter().map(|g| g["count"].as_u64().unwrap()).sum();
        assert_eq!(total as usize, ranking.len());
        for g in groups {
            let members = g["members"].as_array().unwrap();
            assert_eq!(members.len() as u64, g["count"].as_u64().unwrap());
            assert_eq!(g["labels"].as_array().unwrap().len(), members.len());
            if order > 1 {
                assert_eq!(members.len(), order, "{name}: {g}");
            }
            for m in members {
                let c = &ranking[m.as_u64().unwrap() as usize - 1];
                assert_eq!(c["grasp_type"], g["grasp_type"]);
            }
        }
        let text = &r.stdout;
        if order > 1 {
            assert!(text.contains(&format!("x{order} by symmetry")), "{text}");
        } else {
            assert!(!text.contains("by symmetry"), "{text}");
        }
        assert!(!text.contains("360.00"), "{name}: {text}");
    }
}
