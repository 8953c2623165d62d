//! End-to-end tests of `suregrasp simulate` and `suregrasp validate`.

use serde_json::Value;
use std::fs;

mod common;
use common::*;

fn simulate(extra: &[&str]) -> Value {
    let mut args = vec!["simulate"];
    args.extend_from_slice(extra);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 1, "one line: {}", r.stdout);
    serde_json::from_str(&r.stdout).expect("simulate prints JSON")
}

#[test]
fn simulate_a_push_prints_the_outcome_in_the_querys_shape() {
    let tri = example("triangle");
    let j = simulate(&[&tri, "--motion", "push", "--phi", "230", "--delta", "45"]);
    assert_eq!(j["motion"], "push");
    assert_eq!(j["phi"], 230.0);
    assert_eq!(j["delta"], 45.0);
    assert_eq!(j["mu"], 0.25);
    assert_eq!(j["table_mu"], 0.3);
    assert_eq!(j["state"], "stable");
    assert_eq!(j["rolls"], false);
    assert_eq!(j["outcome"]["plane1"]["edge"], 2);
    assert_eq!(j["outcome"]["plane1"]["input"], serde_json::json!([1, 2]));
    let phi = j["outcome"]["final_phi"].as_f64().unwrap();
    assert!((phi - 199.654).abs() < 0.2, "{phi}");
    // The prediction is the query's answer, and they agree.
    assert_eq!(j["prediction"]["outcome"]["plane1"]["edge"], 2);
    assert_eq!(j["agrees"], true);
    let t = &j["trajectory"];
    assert!(t["steps"].as_u64().unwrap() > 100);
    assert!(t["rotation_deg"].as_f64().unwrap() < -25.0);
    assert!(t["normal_travel_m"].as_f64().unwrap() > 0.0);
    assert!(j["wall_ms"].as_f64().unwrap() > 0.0);
}

#[test]
fn simulate_detects_rolling_and_takes_the_table_friction() {
    let oct = example("octagon");
    let j = simulate(&[
        &oct,
        "--motion",
        "push",
        "--phi",
        "10",
        "--delta",
        "30",
        "--table-mu",
        "0.6",
    ]);
    assert_eq!(j["state"], "rolling");
    assert_eq!(j["rolls"], true);
    assert_eq!(j["table_mu"], 0.6);
    assert_eq!(j["prediction"]["rolls"], true);
    assert_eq!(j["agrees"], true);
}

#[test]
fn simulate_a_square_pushed_flat_stays_flat_and_mu_can_be_replaced() {
    let sq = example("square");
    let j = simulate(&[
        &sq, "--motion", "push", "--phi", "0", "--delta", "90", "--mu", "0.5",
    ]);
    assert_eq!(j["mu"], 0.5);
    assert_eq!(j["state"], "stable");
    assert_eq!(j["outcome"]["plane1"]["edge"], 1);
    assert!(j["trajectory"]["rotation_deg"].as_f64().unwrap().abs() < 0.1);
}

#[test]
fn simulate_writes_snapshots_as_svg() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("push.svg");
    let tri = example("triangle");
    let j = simulate(&[
        &tri,
        "--motion",
        "push",
        "--phi",
        "100",
        "--delta",
        "90",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(j["state"], "stable");
    let text = fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    assert!(text.contains("triangle: push, phi 100.00, delta 90.00: stable on e3"));
    // The poses (at least at rest, at contact and at the end), each with finger 1's face, and
    // the picture's axes, scale bar and arrowheads (suregrasp-render's simulation module).
    assert!(text.matches("class=\"pose\"").count() >= 3);
    assert!(text.matches("class=\"finger\" data-finger=\"1\"").count() >= 3);
    for class in [
        "axis-x",
        "axis-y",
        "scale-bar",
        "motion",
        "cof-path",
        "time-stamp",
    ] {
        assert!(text.contains(&format!("class=\"{class}\"")), "{class}");
    }
    assert!(text.contains("<marker") && text.contains("marker-end=\"url(#sg-arrow-1)\""));
}

#[test]
fn simulate_squeezes_with_both_fingers_and_draws_them() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("squeeze.svg");
    let tri = example("triangle");
    // Squeezed 8 degrees off e1: the triangle's (e1,V3) grasp, predicted by squeeze-grasp.
    let j = simulate(&[
        &tri,
        "--motion",
        "squeeze",
        "--phi",
        "8",
        "--delta",
        "90",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(j["motion"], "squeeze");
    assert_eq!(j["state"], "stable");
    assert_eq!(j["simulated"], "(e1,V3)");
    assert_eq!(j["outcome"]["plane1"]["edge"], 1);
    assert_eq!(j["outcome"]["plane2"]["vertex"], 3);
    assert_eq!(j["prediction"]["motion"], "squeeze");
    assert_eq!(j["prediction"]["outcome"]["plane2"]["vertex"], 3);
    assert_eq!(j["agrees"], true);
    assert!(j.get("delay_mm").is_none());
    let sq = &j["trajectory"]["squeeze"];
    assert!(sq["clamp_depth_m"].as_f64().unwrap() > 0.0);
    assert!(sq["squeeze_rotation_deg"].as_f64().unwrap() < -5.0);
    let text = fs::read_to_string(&svg).unwrap();
    assert!(text.contains("triangle: squeeze, phi 8.00, delta 90.00: (e1,V3)"));
    // Both fingers drawn, each with its direction of motion.
    for k in ["1", "2"] {
        assert!(
            text.contains(&format!("class=\"finger\" data-finger=\"{k}\"")),
            "{k}"
        );
        assert!(
            text.contains(&format!("class=\"motion\" data-finger=\"{k}\"")),
            "{k}"
        );
    }

    // Finger 2 first, 5 mm of push, then the squeeze: the other side's grasp.
    let j = simulate(&[
        &tri, "--motion", "offset2", "--phi", "190", "--delta", "30", "--delay", "5",
    ]);
    assert_eq!(j["delay_mm"], 5.0);
    assert_eq!(j["simulated"], "(V3,e1)");
    assert_eq!(j["trajectory"]["squeeze"]["first_finger"], 2);
    assert_eq!(j["prediction"]["motion"], "offset2");

    // A square squeezed across its diagonal wedges; squeeze-grasp promises nothing there.
    let sq = example("square");
    let j = simulate(&[&sq, "--motion", "squeeze", "--phi", "40", "--delta", "90"]);
    assert_eq!(j["state"], "wedged");
    assert_eq!(j["simulated"], "wedged (V1,V3)");
    assert_eq!(j["prediction"]["guaranteed"], false);
    assert_eq!(j["agrees"], serde_json::Value::Null);
}

#[test]
fn simulate_refuses_what_it_cannot_do() {
    let tri = example("triangle");
    for (m, msg) in [
        ("squeeze", "--delay applies only to offset and offset2"),
        ("push-grasp", "--delay applies only to offset and offset2"),
    ] {
        let r = run(&[
            "simulate", &tri, "--motion", m, "--phi", "0", "--delta", "90", "--delay", "5",
        ]);
        assert_eq!(r.code, 2, "{m}");
        assert!(r.stderr.contains(msg), "{m}: {}", r.stderr);
        assert!(r.stdout.is_empty());
    }
    for (m, d) in [("offset", "-1"), ("offset2", "nan"), ("offset", "1e9")] {
        let r = run(&[
            "simulate", &tri, "--motion", m, "--phi", "0", "--delta", "90", "--delay", d,
        ]);
        assert_eq!(r.code, 2, "{m} {d}");
        assert!(r.stderr.contains("error: --delay: "), "{}", r.stderr);
    }
    let r = run(&[
        "simulate", &tri, "--motion", "offset", "--phi", "0", "--delta", "180",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--delta: the fingers move into the part"));
    let cases: &[(&[&str], &str)] = &[
        (&["--delta", "0"], "--delta: a push moves into the part"),
        (&["--delta", "180"], "--delta: a push moves into the part"),
        (&["--delta", "nan"], "--delta: expected a finite number"),
        (&["--delta", "90", "--delay", "3"], "--delay applies only"),
        (&["--delta", "90", "--mu", "-1"], "--mu:"),
        (&["--delta", "90", "--table-mu", "-0.5"], "--table-mu:"),
    ];
    for (extra, msg) in cases {
        let mut args = vec!["simulate", &tri, "--motion", "push", "--phi", "0"];
        args.extend_from_slice(extra);
        let r = run(&args);
        assert_eq!(r.code, 2, "{extra:?}: {}", r.stderr);
        assert!(r.stderr.contains(msg), "{extra:?}: {}", r.stderr);
    }
    let r = run(&[
        "simulate",
        "no-such.json",
        "--motion",
        "push",
        "--phi",
        "0",
        "--delta",
        "90",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("cannot read the part file"));
    let r = run(&[
        "simulate", &tri, "--motion", "push", "--phi", "0", "--delta", "90", "--svg", &tri,
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("refusing to overwrite it"));
}

/// The JSON report without its wall-clock numbers.
fn without_timing(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("timing");
    v
}

#[test]
fn validate_prints_tables_and_the_same_seed_gives_the_same_report() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let mut reports = Vec::new();
    for (i, jobs) in ["2", "1"].iter().enumerate() {
        let json = dir.path().join(format!("v{i}.json"));
        let r = run(&[
            "validate",
            &tri,
            "--samples",
            "10",
            "--seed",
            "11",
            "--jobs",
            jobs,
            "--json",
            json.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        // No progress bar when stderr is not a terminal.
        assert!(r.stderr.is_empty(), "{}", r.stderr);
        assert!(r.stdout.contains(
            "## triangle: push-stability (10 moves: 6 deep, 3 near, 1 on boundaries; seed 11)"
        ));
        // Every squeezing diagram too, with outside moves where it leaves some uncovered.
        assert!(r.stdout.contains(
            "## triangle: seek-avoidance (10 moves: 6 deep, 3 near, 1 on boundaries; seed 11)"
        ));
        assert!(r.stdout.contains(
            "## triangle: push-grasp (10 moves: 6 deep, 3 near, 1 on boundaries; seed 11)"
        ));
        for d in ["offset-grasp", "offset-grasp-plane2", "squeeze-grasp"] {
            assert!(
                r.stdout.contains(&format!(
                    "## triangle: {d} (10 moves: 5 deep, 3 near, 1 on boundaries, 1 outside; seed 11)"
                )),
                "{d}: {}",
                r.stdout
            );
        }
        assert!(r.stdout.contains("Total: 60 moves in"));
        assert!(r.stdout.contains("| predicted \\ simulated |"));
        assert!(r
            .stdout
            .contains("| margin (degrees) | moves | agree | agreement |"));
        assert!(r
            .stdout
            .contains("more than 3 degrees inside: 6/6 (100.0%)"));
        assert!(r.stdout.contains("Timing: 10 moves in"));
        assert!(r.stdout.contains("| (e1,V3) |"), "{}", r.stdout);
        assert!(r.stdout.contains(&format!("wrote {}", json.display())));
        let v: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(v["schema"], "suregrasp/1");
        assert_eq!(v["kind"], "validation");
        assert_eq!(v["diagrams"][0]["diagram"], "push-stability");
        assert_eq!(v["diagrams"][0]["trials"].as_array().unwrap().len(), 10);
        assert_eq!(v["diagrams"][0]["trials"][0]["motion"], "push");
        let names: Vec<&str> = v["diagrams"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["diagram"].as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            [
                "push-stability",
                "seek-avoidance",
                "offset-grasp",
                "offset-grasp-plane2",
                "squeeze-grasp",
                "push-grasp"
            ]
        );
        assert_eq!(v["diagrams"][2]["trials"][0]["motion"], "offset");
        assert_eq!(v["diagrams"][5]["trials"][0]["motion"], "push-grasp");
        assert_eq!(v["not_validated"], serde_json::json!([]));
        assert_eq!(v["timing"]["moves"], 60);
        assert_eq!(v["timing"]["per_diagram"].as_array().unwrap().len(), 6);
        reports.push(without_timing(v));
    }
    assert_eq!(reports[0], reports[1]);
}

#[test]
fn validate_refuses_bad_options() {
    let tri = example("triangle");
    for (extra, msg) in [
        (vec!["--samples", "0"], "--samples: must be at least 1"),
        (vec!["--jobs", "0"], "--jobs: must be at least 1"),
        (vec!["--table-mu", "-1"], "--table-mu:"),
        (vec!["--json", tri.as_str()], "refusing to overwrite it"),
    ] {
        let mut args = vec!["validate", tri.as_str()];
        args.extend(extra.iter().copied());
        let r = run(&args);
        assert_eq!(r.code, 2, "{extra:?}: {}", r.stderr);
        assert!(r.stderr.contains(msg), "{extra:?}: {}", r.stderr);
    }
}
