//! `plan --setup` and `execute` end to end (issue 11): the motion in the plan's text, JSON and
//! drawing; the execution report; bad setups and plan documents refused with their field and
//! exit code 2, nothing written.

mod common;

use common::{example, listing, parts_dir, run, s};
use serde_json::Value;
use std::fs;

fn setup_file(name: &str) -> String {
    parts_dir()
        .join("setups")
        .join(format!("{name}.json"))
        .to_string_lossy()
        .into_owned()
}

#[test]
fn plan_with_a_setup_prints_writes_and_draws_the_recommended_motion() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let json = dir.path().join("plan.json");
    let tri = example("triangle");
    let setup = setup_file("triangle");
    let r = run(&[
        "plan",
        &tri,
        "--setup",
        &setup,
        "--out",
        s(&out),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("recommended motion: "), "{}", r.stdout);
    assert!(r.stdout.contains("guarantees: "));
    assert!(listing(&out).contains(&"triangle-motion.svg".to_string()));
    let svg = fs::read_to_string(out.join("triangle-motion.svg")).unwrap();
    assert!(svg.contains("class=\"swept\"") && svg.contains("class=\"finger-start\""));
    // The shipped setup's obstacles are far from the triangle's motion: named, not drawn.
    assert!(svg.contains("out of the view (farther than 15 % of the motion's size): wall, box"));
    let v: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    let e = &v["execution"];
    let ranking = e["ranking"].as_array().unwrap();
    // Executable candidates first, and the recommended one is the first.
    let exec: Vec<bool> = ranking
        .iter()
        .map(|c| c["executable"].as_bool().unwrap())
        .collect();
    assert!(exec[0]);
    assert!(exec.windows(2).all(|w| w[0] || !w[1]), "{exec:?}");
    for c in ranking {
        // A rejected candidate says why; an executable one has none.
        let why = c["rejections"].as_array().unwrap();
        assert_eq!(c["executable"].as_bool().unwrap(), why.is_empty());
    }
    let m = &ranking[0]["motion"];
    let way = m["waypoints"].as_array().unwrap();
    assert_eq!(way[0]["name"], "start");
    assert_eq!(way[way.len() - 1]["name"], "grip");
    // The grip closes to the final grasp's width, the start is wider and fits the gripper.
    let (w0, w1) = (
        way[0]["opening"].as_f64().unwrap(),
        way[way.len() - 1]["opening"].as_f64().unwrap(),
    );
    assert!(w1 < w0 && w0 <= 30.0);
    assert!((w1 - m["final"]["opening"].as_f64().unwrap()).abs() < 1e-9);
    assert!(m["finger_length_needed"].as_f64().unwrap() <= 40.0);
    // Without a setup the plan has no motions.
    let plain = dir.path().join("plain.json");
    let r = run(&["plan", &tri, "--out", s(&out), "--json", s(&plain)]);
    assert_eq!(r.code, 0);
    let v: Value = serde_json::from_str(&fs::read_to_string(&plain).unwrap()).unwrap();
    assert!(v.get("execution").is_none());
}

#[test]
fn a_bad_setup_names_its_field_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.json");
    let text = fs::read_to_string(setup_file("triangle")).unwrap();
    fs::write(&bad, text.replace("\"mass\": 0.1", "\"mass\": -1")).unwrap();
    let out = dir.path().join("out");
    let json = dir.path().join("plan.json");
    let r = run(&[
        "plan",
        &example("triangle"),
        "--setup",
        s(&bad),
        "--out",
        s(&out),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("field \"part.mass\" (line 5)"),
        "{}",
        r.stderr
    );
    assert!(!json.exists());
    assert!(!out.exists() || listing(&out).is_empty());
}

#[test]
fn execute_confirms_the_recommended_motion_and_refuses_what_is_not_a_plan() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("plan.json");
    let r = run(&[
        "plan",
        &example("triangle"),
        "--setup",
        &setup_file("triangle"),
        "--out",
        s(&dir.path().join("out")),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let report = dir.path().join("report.json");
    let r = run(&[
        "execute",
        s(&json),
        "--samples",
        "6",
        "--jobs",
        "2",
        "--json",
        s(&report),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("6/6 succeeded"), "{}", r.stdout);
    let v: Value = serde_json::from_str(&fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(v["kind"], "execution");
    let sm = &v["summary"];
    assert_eq!(sm["succeeded"], 6);
    assert_eq!(sm["finger_end_touches"], 0);
    assert_eq!(sm["obstacle_touches"], 0);
    assert_eq!(sm["outside_residual"], 0);
    assert!(sm["largest_push_ratio"].as_f64().unwrap() <= 1.0);
    assert_eq!(v["executions"].as_array().unwrap().len(), 6);
    // The same seed gives the same draws.
    let again = dir.path().join("again.json");
    let r = run(&[
        "execute",
        s(&json),
        "--samples",
        "6",
        "--jobs",
        "1",
        "--json",
        s(&again),
    ]);
    assert_eq!(r.code, 0);
    let w: Value = serde_json::from_str(&fs::read_to_string(&again).unwrap()).unwrap();
    for i in 0..6 {
        assert_eq!(v["executions"][i]["draw"], w["executions"][i]["draw"]);
    }

    // Refusals: a document that is not a plan with motions, a rank out of range.
    let not_plan = dir.path().join("not.json");
    fs::write(&not_plan, "{\"kind\": \"plan\"}").unwrap();
    let r = run(&["execute", s(&not_plan), "--samples", "2"]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("field \"part.vertices\" is missing"),
        "{}",
        r.stderr
    );
    let r = run(&[
        "execute",
        s(&json),
        "--rank",
        "99",
        "--json",
        s(&dir.path().join("x.json")),
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--rank 99"), "{}", r.stderr);
    assert!(!dir.path().join("x.json").exists());
}

#[test]
fn a_setup_with_a_cof_region_is_refused() {
    // The motions are derived for one known COF (main's COF regions are not carried into them).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let r = run(&[
        "plan",
        &example("triangle"),
        "--setup",
        &setup_file("triangle"),
        "--cof-radius",
        "0.2",
        "--out",
        s(&out),
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("--setup: the motions assume"),
        "{}",
        r.stderr
    );
    assert!(!out.exists() || listing(&out).is_empty());
}
