//! End-to-end tests of uncertainty on the command line (the paper's Section VI): the interval
//! form of `mu` and the `uncertainty` object in part files, the `--mu-min`/`--mu-max`/`--u-*`
//! flags, and what `diagram`, `query`, `plan` and `demo` make of them.

use serde_json::Value;
use std::fs;
use std::path::Path;

mod common;
use common::*;

/// The shipped triangle's outline and COF (Brost's Figure 23), without `mu`.
const TRI: &str = r#""vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [2.6, 1.0]"#;

/// The paper's Figure 3 setting as flags.
const FIGURE3: [&str; 10] = [
    "--mu-min",
    "0.15",
    "--mu-max",
    "0.35",
    "--u-phi",
    "5",
    "--u-ori",
    "50",
    "--u-delta",
    "5",
];

/// One query's JSON answer (exit code 0, one line).
fn query(part: &str, motion: &str, phi: &str, delta: &str, extra: &[&str]) -> Value {
    let mut args = vec![
        "query", part, "--motion", motion, "--phi", phi, "--delta", delta,
    ];
    args.extend_from_slice(extra);
    let r = run(&args);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 1, "{}", r.stdout);
    serde_json::from_str(&r.stdout).expect("query prints JSON")
}

fn margin(q: &Value) -> f64 {
    q["margin_deg"].as_f64().expect("margin_deg")
}

/// Run `diagram` (both outputs), `query` and `plan` on `part` (a file in `dir`) with `flags`;
/// each must exit 2 with one `error:` message (clap's usage errors have several lines) holding
/// every `expect`, print nothing on stdout and leave `dir` as it was.
fn assert_rejected(dir: &Path, part: &Path, flags: &[&str], expect: &[&str]) {
    let before = listing(dir);
    let svg = dir.join("out.svg");
    let json = dir.join("out.json");
    let plan_out = dir.join("plan-out");
    let mut runs: Vec<Vec<&str>> = vec![
        vec![
            "diagram",
            "squeeze-grasp",
            s(part),
            "--svg",
            s(&svg),
            "--json",
            s(&json),
        ],
        vec![
            "query",
            s(part),
            "--motion",
            "push",
            "--phi",
            "10",
            "--delta",
            "90",
        ],
        vec!["plan", s(part), "--out", s(&plan_out)],
    ];
    for args in &mut runs {
        args.extend_from_slice(flags);
        let r = run(args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(r.stdout.is_empty(), "{args:?}: stdout {}", r.stdout);
        assert!(r.stderr.starts_with("error: "), "{args:?}: {}", r.stderr);
        assert_eq!(
            r.stderr.matches("error:").count(),
            1,
            "{args:?}: one message: {}",
            r.stderr
        );
        for e in expect {
            assert!(r.stderr.contains(e), "{args:?}: {e:?} not in {}", r.stderr);
        }
        assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    }
    assert_eq!(listing(dir), before, "no output file");
}

// ----- part files --------------------------------------------------------------------------

#[test]
fn interval_mu_and_uncertainty_object_are_accepted() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("fig3.json");
    fs::write(
        &part,
        format!(
            r#"{{"name": "triangle", {TRI}, "mu": {{"min": 0.15, "max": 0.35}},
                "uncertainty": {{"phi": 5, "ori": 50, "delta": 5}}}}"#
        ),
    )
    .unwrap();
    let (svg, json) = (dir.path().join("d.svg"), dir.path().join("d.json"));
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        s(&part),
        "--svg",
        s(&svg),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    let d: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(
        d["uncertainty"],
        serde_json::json!({"mu_min": 0.15, "mu_max": 0.35, "phi": 5.0, "ori": 50.0, "delta": 5.0})
    );
    // The part carries the interval's low end; the interval is in "uncertainty".
    assert_eq!(d["part"]["mu"], 0.15);
    // Both squeeze grasps of the triangle survive (Figure 3), much smaller than nominally.
    let regions = d["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 2, "{regions:?}");
    for r in regions {
        let area = r["area_deg2"].as_f64().unwrap();
        assert!(area > 100.0 && area < 5000.0, "{area}");
    }
    let svg_text = fs::read_to_string(&svg).unwrap();
    assert!(svg_text.contains("guaranteed under uncertainty"));
    assert!(svg_text.contains("class=\"nominal\""));

    // The same uncertainty given by flags gives the same document.
    let plain = dir.path().join("plain.json");
    fs::write(
        &plain,
        format!(r#"{{"name": "triangle", {TRI}, "mu": 0.25}}"#),
    )
    .unwrap();
    let json2 = dir.path().join("d2.json");
    let mut args = vec!["diagram", "squeeze-grasp", s(&plain), "--json", s(&json2)];
    args.extend_from_slice(&FIGURE3);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(
        fs::read_to_string(&json).unwrap(),
        fs::read_to_string(&json2).unwrap()
    );

    // Each field of the uncertainty object is optional, and null is the same as absent.
    let some = dir.path().join("some.json");
    fs::write(
        &some,
        format!(r#"{{{TRI}, "mu": 0.25, "uncertainty": {{"ori": 10, "delta": null}}}}"#),
    )
    .unwrap();
    let q = query(s(&some), "push", "230", "45", &[]);
    assert_eq!(
        q["uncertainty"],
        serde_json::json!({"mu_min": 0.25, "mu_max": 0.25, "phi": 0.0, "ori": 10.0, "delta": 0.0})
    );
}

#[test]
fn no_uncertainty_gives_the_output_of_before() {
    // A point interval and an all-zero uncertainty object are exact: the output is the plain
    // one, byte for byte, with no "uncertainty" member.
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("triangle.json");
    fs::write(
        &part,
        format!(
            r#"{{"name": "triangle", {TRI}, "mu": {{"min": 0.25, "max": 0.25}}, "uncertainty": {{"phi": 0}}}}"#
        ),
    )
    .unwrap();
    let tri = example("triangle");
    for motion in ["push", "squeeze", "push-grasp"] {
        let a = run(&[
            "query",
            s(&part),
            "--motion",
            motion,
            "--phi",
            "230",
            "--delta",
            "45",
        ]);
        let b = run(&[
            "query", &tri, "--motion", motion, "--phi", "230", "--delta", "45",
        ]);
        assert_eq!(a.code, 0, "{}", a.stderr);
        assert_eq!(a.stdout, b.stdout);
        assert!(!a.stdout.contains("uncertainty"));
    }
    let (j1, j2) = (dir.path().join("a.json"), dir.path().join("b.json"));
    for (p, j) in [(s(&part), &j1), (tri.as_str(), &j2)] {
        let r = run(&["diagram", "squeeze-grasp", p, "--json", s(j)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
    }
    let (a, b) = (
        fs::read_to_string(&j1).unwrap(),
        fs::read_to_string(&j2).unwrap(),
    );
    assert_eq!(a, b);
    assert!(!a.contains("\"uncertainty\""));
}

#[test]
fn bad_part_files_name_the_field() {
    let dir = tempfile::tempdir().unwrap();
    for (name, body, expect) in [
        (
            "negative_min",
            r#""mu": {"min": -0.1, "max": 0.3}"#,
            "field \"mu.min\": the friction coefficient must be a finite number >= 0, got -0.1",
        ),
        (
            "negative_max",
            r#""mu": {"min": 0.1, "max": -3}"#,
            "field \"mu.max\": the friction coefficient must be a finite number >= 0, got -3",
        ),
        (
            "min_above_max",
            r#""mu": {"min": 0.4, "max": 0.3}"#,
            "field \"mu\": the friction interval has min 0.4 > max 0.3",
        ),
        (
            "missing_max",
            r#""mu": {"min": 0.1}"#,
            "field \"mu.max\": missing",
        ),
        (
            "unknown_in_mu",
            r#""mu": {"min": 0.1, "max": 0.2, "nominal": 0.15}"#,
            "field \"mu.nominal\": unknown field; the interval form of \"mu\" has the fields \"min\" and \"max\"",
        ),
        (
            "mu_array",
            r#""mu": [0.1, 0.2]"#,
            "field \"mu\": expected a number, found an array of 2 values (for a friction interval: {\"min\": a, \"max\": b})",
        ),
        (
            "negative_ori",
            r#""mu": 0.25, "uncertainty": {"ori": -5}"#,
            "field \"uncertainty.ori\": an uncertainty bound must be a finite number of degrees >= 0, got -5",
        ),
        (
            "negative_delta",
            r#""mu": 0.25, "uncertainty": {"delta": -0.5}"#,
            "field \"uncertainty.delta\": an uncertainty bound must be a finite number of degrees >= 0, got -0.5",
        ),
        (
            "phi_plus_ori",
            r#""mu": 0.25, "uncertainty": {"phi": 30, "ori": 150}"#,
            "field \"uncertainty.phi\": phi + ori = 180 degrees covers every orientation (it must be below 180)",
        ),
        (
            "ori_alone",
            r#""mu": 0.25, "uncertainty": {"ori": 200}"#,
            "field \"uncertainty.ori\": phi + ori = 200 degrees covers every orientation",
        ),
        (
            "delta_90",
            r#""mu": 0.25, "uncertainty": {"delta": 90}"#,
            "field \"uncertainty.delta\": delta = 90 degrees covers every direction (it must be below 90)",
        ),
        (
            "unknown_in_uncertainty",
            r#""mu": 0.25, "uncertainty": {"phi": 1, "mu": 0.1}"#,
            "field \"uncertainty.mu\": unknown field; the \"uncertainty\" object has the fields \"phi\", \"ori\", \"delta\" and \"shape\"",
        ),
        (
            "typo_in_uncertainty",
            r#""mu": 0.25, "uncertainty": {"delat": 1}"#,
            "field \"uncertainty.delat\": unknown field (did you mean \"delta\"?)",
        ),
        (
            "string_bound",
            r#""mu": 0.25, "uncertainty": {"phi": "5"}"#,
            "field \"uncertainty.phi\": expected a number of degrees, found the string \"5\"",
        ),
        (
            "uncertainty_number",
            r#""mu": 0.25, "uncertainty": 5"#,
            "field \"uncertainty\": expected an object such as {\"phi\": 2, \"ori\": 10, \"delta\": 3}",
        ),
        (
            "typo_top_level",
            r#""mu": 0.25, "uncertainity": {}"#,
            "field \"uncertainity\": unknown field (did you mean \"uncertainty\"?)",
        ),
    ] {
        let part = dir.path().join(format!("{name}.json"));
        fs::write(&part, format!("{{{TRI}, {body}}}")).unwrap();
        let prefix = format!("error: {}: ", part.display());
        assert_rejected(dir.path(), &part, &[], &[&prefix, expect]);
    }
    // The file must be valid even where a flag replaces the value.
    let part = dir.path().join("min_above_max.json");
    assert_rejected(
        dir.path(),
        &part,
        &["--mu", "0.3"],
        &["field \"mu\": the friction interval has min 0.4 > max 0.3"],
    );
}

// ----- flags -------------------------------------------------------------------------------

#[test]
fn bad_flags_name_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("tri.json");
    fs::copy(example("triangle"), &part).unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["--mu-min", "0.1"], vec!["--mu-max"]),
        (vec!["--mu-max", "0.1"], vec!["--mu-min"]),
        (
            vec!["--mu", "0.2", "--mu-min", "0.1", "--mu-max", "0.3"],
            vec!["--mu <X>", "cannot be used with", "--mu-min"],
        ),
        (
            vec!["--mu-min", "0.4", "--mu-max", "0.2"],
            vec!["error: --mu-min/--mu-max: the friction interval has min 0.4 > max 0.2"],
        ),
        (
            vec!["--mu-min", "-0.1", "--mu-max", "0.2"],
            vec!["error: --mu-min: the friction coefficient must be a finite number >= 0, got -0.1"],
        ),
        (
            vec!["--mu-min", "0.1", "--mu-max", "inf"],
            vec!["error: --mu-max: the friction coefficient must be a finite number >= 0, got inf"],
        ),
        (
            vec!["--u-phi", "-1"],
            vec!["error: --u-phi: an uncertainty bound must be a finite number of degrees >= 0, got -1"],
        ),
        (
            vec!["--u-ori", "nan"],
            vec!["error: --u-ori: an uncertainty bound must be a finite number of degrees >= 0, got NaN"],
        ),
        (
            vec!["--u-delta", "90"],
            vec!["error: --u-delta: delta = 90 degrees covers every direction (it must be below 90)"],
        ),
        (
            vec!["--u-ori", "180"],
            vec!["error: --u-ori: phi + ori = 180 degrees covers every orientation"],
        ),
        (
            vec!["--u-phi", "100", "--u-ori", "80"],
            vec!["error: --u-phi with --u-ori: phi + ori = 180 degrees covers every orientation"],
        ),
        (vec!["--u-phi", "abc"], vec!["--u-phi"]),
        (
            vec!["--cof-radius", "-0.1"],
            vec!["error: --cof-radius: expected a finite distance >= 0 in the part's units, got -0.1"],
        ),
        (vec!["--cof-radius", "5"], vec!["error: --cof-radius 5: "]),
    ];
    for (flags, expect) in &cases {
        assert_rejected(dir.path(), &part, flags, expect);
    }
    // A flag that is fine on its own but not with the file's other bound names both.
    let ori = dir.path().join("ori.json");
    fs::write(
        &ori,
        format!(r#"{{{TRI}, "mu": 0.25, "uncertainty": {{"ori": 100}}}}"#),
    )
    .unwrap();
    assert_rejected(
        dir.path(),
        &ori,
        &["--u-phi", "90"],
        &[&format!(
            "error: --u-phi with {}'s uncertainty.ori = 100: phi + ori = 190 degrees covers every orientation",
            ori.display()
        )],
    );
}

#[test]
fn flags_replace_the_files_values() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("wide.json");
    fs::write(
        &part,
        format!(
            r#"{{"name": "triangle", {TRI}, "mu": {{"min": 0.1, "max": 0.5}}, "uncertainty": {{"phi": 2, "ori": 60}}}}"#
        ),
    )
    .unwrap();
    let q = query(s(&part), "push", "230", "45", &[]);
    assert_eq!(q["guaranteed"], false, "{q}");
    // Each flag replaces its own value; the others stay the file's.
    let q = query(
        s(&part),
        "push",
        "230",
        "45",
        &["--u-ori", "10", "--mu", "0.25"],
    );
    assert_eq!(
        q["uncertainty"],
        serde_json::json!({"mu_min": 0.25, "mu_max": 0.25, "phi": 2.0, "ori": 10.0, "delta": 0.0})
    );
    assert_eq!(q["guaranteed"], true, "{q}");
    // Replacing everything by nothing gives the plain answer of the shipped triangle.
    let zero = [
        "--mu",
        "0.25",
        "--u-phi",
        "0",
        "--u-ori",
        "0",
        "--u-delta",
        "0",
    ];
    let q = query(s(&part), "push", "230", "45", &zero);
    assert_eq!(q, query(&example("triangle"), "push", "230", "45", &[]));
    assert!(q.get("uncertainty").is_none());
}

// ----- queries -----------------------------------------------------------------------------

#[test]
fn guaranteed_without_uncertainty_but_not_with_60_degrees_of_part_orientation_error() {
    let tri = example("triangle");
    for (motion, phi, delta) in [("push", "230", "45"), ("squeeze", "10", "90")] {
        let q = query(&tri, motion, phi, delta, &[]);
        assert_eq!(q["guaranteed"], true, "{q}");
        assert!(q.get("uncertainty").is_none());
        let u = query(&tri, motion, phi, delta, &["--u-ori", "60"]);
        assert_eq!(u["guaranteed"], false, "{u}");
        assert_eq!(margin(&u), 0.0);
        assert!(u.get("outcome").is_none());
        assert_eq!(u["uncertainty"]["ori"], 60.0);
        assert_eq!(u["uncertainty"]["mu_min"], 0.25);
    }
    // A smaller error leaves the squeeze guaranteed, with the same outcome.
    let q = query(&tri, "squeeze", "10", "90", &["--u-ori", "20"]);
    assert_eq!(q["guaranteed"], true, "{q}");
    assert_eq!(q["outcome"]["plane1"]["edge"], 1);
    assert_eq!(q["outcome"]["plane2"]["vertex"], 3);
}

#[test]
fn margin_shrinks_by_exactly_the_added_phi_uncertainty() {
    // The triangle's push (delta 45, phi 230) lies in e2's region, which at delta < 75.96 runs
    // from phi 180.895 up to phi 263.660 (both rounded) between two horizontal boundaries (the region also
    // ends at delta 0 and, further right, at a 45-degree boundary and the vertical delta =
    // 94.72). The nearest boundary is the upper horizontal one, 33.66 degrees away in phi;
    // every other one is more than 40 away. Eroding by +-U in phi moves a horizontal boundary
    // by exactly U (a 45-degree one by U too, which brings it only U/2 nearer in the max-norm;
    // a vertical one not at all), so the nearest boundary stays the same and the margin, the
    // extra uncertainty the move absorbs, drops by exactly U. Gripper and part orientation
    // errors add up. Direction error moves none of the boundaries near the move (only the
    // far delta = 0 end), so the margin stays.
    let tri = example("triangle");
    let nominal = margin(&query(&tri, "push", "230", "45", &[]));
    // (The answer USAGE.md shows.)
    assert!((nominal - 33.659_808_254_090_14).abs() < 1e-9, "{nominal}");
    for (flags, less) in [
        (vec!["--u-phi", "3"], 3.0),
        (vec!["--u-ori", "3"], 3.0),
        (vec!["--u-phi", "2", "--u-ori", "5"], 7.0),
        (vec!["--u-delta", "3"], 0.0),
        (vec!["--u-delta", "10", "--u-phi", "1.5"], 1.5),
    ] {
        let q = query(&tri, "push", "230", "45", &flags);
        assert_eq!(q["guaranteed"], true, "{flags:?}: {q}");
        assert_eq!(q["outcome"]["plane1"]["edge"], 2, "{flags:?}");
        assert!(
            (margin(&q) - (nominal - less)).abs() < 1e-9,
            "{flags:?}: margin {} vs {nominal} - {less}",
            margin(&q)
        );
    }
}

// ----- plan and demo -----------------------------------------------------------------------

/// The `tolerates +-X deg in delta and +-Y deg in phi (a margin of M deg beyond the given)`
/// numbers of a plan line.
fn tolerances(line: &str) -> [f64; 3] {
    let num = |after: &str, upto: &str| -> f64 {
        let rest = &line[line
            .find(after)
            .unwrap_or_else(|| panic!("{after} in {line}"))
            + after.len()..];
        rest[..rest.find(upto).unwrap()].parse().unwrap()
    };
    [
        num("tolerates +-", " deg in delta"),
        num("and +-", " deg in phi"),
        num("a margin of ", " deg beyond"),
    ]
}

#[test]
fn plan_under_the_figure3_setting_lists_both_squeeze_grasps() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let mut args = vec!["plan", tri.as_str(), "--out", s(dir.path())];
    args.extend_from_slice(&FIGURE3);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(listing(dir.path()).len(), 12);
    let lines: Vec<&str> = r
        .stdout
        .lines()
        .filter(|l| !l.starts_with("wrote "))
        .collect();
    // The top says which uncertainty was assumed.
    assert_eq!(
        lines[0],
        "triangle: 3 edges, mu 0.15 to 0.35 (friction angle 8.531 to 19.290 deg)"
    );
    assert!(
        lines[1].starts_with(
            "  assumed uncertainty: mu anywhere in [0.15, 0.35], +-5 deg in delta, +-5 deg gripper and +-50 deg part orientation (+-55 deg in phi)"
        ),
        "{}",
        lines[1]
    );
    assert_eq!(
        lines[2],
        "  squeeze-grasp: 2 reachable grasp(s), best first"
    );
    // The two grasps are mirror images with equal margins: either may come first.
    for label in [
        "(e1,V3) [e1 = input 0-1, V3 = input 2]",
        "(V3,e1) [V3 = input 2, e1 = input 0-1]",
    ] {
        let line = *lines[3..5]
            .iter()
            .find(|l| l.starts_with(&format!("    {label}: ")))
            .unwrap_or_else(|| panic!("{label} in {:?}", &lines[3..5]));
        let [d, phi, m] = tolerances(line);
        assert!(m > 1.0, "{line}");
        // Tolerated = given + margin (to the printed precision).
        assert!((d - (5.0 + m)).abs() < 0.011, "{line}");
        assert!((phi - (55.0 + m)).abs() < 0.011, "{line}");
    }
    // The diagrams written are the guaranteed ones, with the uncertainty in their JSON.
    let d: Value = serde_json::from_str(
        &fs::read_to_string(dir.path().join("triangle-squeeze-grasp.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(d["uncertainty"]["ori"], 50.0);
    assert_eq!(d["regions"].as_array().unwrap().len(), 2);
    let svg = fs::read_to_string(dir.path().join("triangle-squeeze-grasp.svg")).unwrap();
    assert!(svg.contains("class=\"chosen\""), "the best move is marked");
    assert!(svg.contains("class=\"nominal\""));
    // The summary of the same diagram says the same.
    let mut args = vec!["diagram", "squeeze-grasp", tri.as_str()];
    args.extend_from_slice(&FIGURE3);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.starts_with(
        "triangle: squeeze-grasp diagram guaranteed under uncertainty, 3 edges, mu 0.15 to 0.35"
    ));
    assert_eq!(r.stdout.lines().count(), 4, "{}", r.stdout);
}

#[test]
fn demo_adds_the_figure3_diagram() {
    let dir = tempfile::tempdir().unwrap();
    let r = run(&["demo", "--out", s(dir.path())]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let files = listing(dir.path());
    assert_eq!(files.len(), 86);
    assert!(files.contains(&"triangle-figure3-squeeze-grasp.svg".to_string()));
    let d: Value = serde_json::from_str(
        &fs::read_to_string(dir.path().join("triangle-figure3-squeeze-grasp.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        d["uncertainty"],
        serde_json::json!({"mu_min": 0.15, "mu_max": 0.35, "phi": 5.0, "ori": 50.0, "delta": 5.0})
    );
    assert_eq!(d["kind"], "squeeze-grasp");
    assert_eq!(d["regions"].as_array().unwrap().len(), 2);
    // The plan lines for it follow the five plain plans.
    let at = r
        .stdout
        .find("triangle under the uncertainty of Brost's Figure 3:")
        .expect("the Figure 3 plan");
    let fig3 = &r.stdout[at..];
    assert!(fig3.contains("  assumed uncertainty: mu anywhere in [0.15, 0.35]"));
    assert!(
        fig3.contains("squeeze-grasp: 2 reachable grasp(s)"),
        "{fig3}"
    );
    assert!(fig3.contains("tolerates +-"));
    // The plain plans are unchanged: no uncertainty in them.
    assert!(!r.stdout[..at].contains("tolerates"));
}

#[test]
fn simulate_reports_that_it_ignores_the_uncertainty() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("fig3.json");
    fs::write(
        &part,
        format!(r#"{{{TRI}, "mu": {{"min": 0.15, "max": 0.35}}, "uncertainty": {{"ori": 50}}}}"#),
    )
    .unwrap();
    let r = run(&[
        "simulate",
        s(&part),
        "--motion",
        "push",
        "--phi",
        "230",
        "--delta",
        "45",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.contains("warning:") && r.stderr.contains("using mu 0.15"),
        "{}",
        r.stderr
    );
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["mu"], 0.15);
}

/// Issue 12: `--cof-radius` (or a disk in the part file) makes the diagrams guaranteed for every
/// COF in the disk: the JSON echoes the region, a query keeps its outcome with less margin, and a
/// larger disk never leaves more.
#[test]
fn a_cof_disk_is_echoed_and_only_ever_shrinks_the_margin() {
    let tri = example("triangle");
    let (motion, phi, delta) = ("push", "230", "45");
    let q0 = query(&tri, motion, phi, delta, &[]);
    assert_eq!(q0["guaranteed"], true, "{q0}");
    assert!(q0.get("cof_region").is_none(), "{q0}");
    let mut last = margin(&q0);
    for r in ["0.05", "0.15", "0.3"] {
        let q = query(&tri, motion, phi, delta, &["--cof-radius", r]);
        assert_eq!(q["cof_region"]["kind"], "disk", "{q}");
        assert_eq!(q["cof_region"]["radius"].as_f64(), r.parse::<f64>().ok());
        assert_eq!(q["cof_region"]["center"][0], 2.6);
        assert!(
            margin(&q) <= last + 1e-9,
            "radius {r}: {} > {last}",
            margin(&q)
        );
        if q["guaranteed"] == true {
            assert_eq!(q["outcome"], q0["outcome"], "{q}");
        }
        last = margin(&q);
    }
    assert!(last < margin(&q0), "a 0.3 disk costs margin: {last}");
    // The same disk from the part file gives the same answer as the flag.
    let dir = tempfile::tempdir().unwrap();
    let disk = dir.path().join("disk.json");
    fs::write(
        &disk,
        r#"{"vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": {"center": [2.6, 1.0], "radius": 0.15}, "mu": 0.25}"#,
    )
    .unwrap();
    let a = query(disk.to_str().unwrap(), motion, phi, delta, &[]);
    let b = query(&tri, motion, phi, delta, &["--cof-radius", "0.15"]);
    assert_eq!(a["margin_deg"], b["margin_deg"]);
    assert_eq!(a["guaranteed"], b["guaranteed"]);
    // A radius of 0 is the known COF: the answer of before, with no region echoed.
    let z = query(&tri, motion, phi, delta, &["--cof-radius", "0"]);
    assert_eq!(z["margin_deg"], q0["margin_deg"]);
    assert!(z.get("cof_region").is_none(), "{z}");
}

/// The pictures show the COF region: a disk (`--cof-radius`) or the file's polygon in the part
/// drawing of every diagram `plan` writes, and in the caption; a point shows none.
#[test]
fn the_cof_region_is_drawn_in_the_part_panel_and_the_caption() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let svg = dir.path().join("d.svg");
    let r = run(&[
        "diagram",
        "push-stability",
        &tri,
        "--cof-radius",
        "0.3",
        "--svg",
        s(&svg),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let text = fs::read_to_string(&svg).unwrap();
    assert_eq!(
        text.matches("class=\"cof-region\" data-kind=\"disk\"")
            .count(),
        1
    );
    // (The caption wraps: its lines are separate texts.)
    assert!(text.contains("COF within 0.3 of"), "the caption");
    assert!(text.contains("where the COF may be"), "the note");
    // The file's polygon, in every diagram of a plan.
    let poly = dir.path().join("poly.json");
    fs::write(
        &poly,
        r#"{"name": "poly", "vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": {"polygon": [[2.4, 0.8], [2.8, 0.8], [2.6, 1.2]]}, "mu": 0.25}"#,
    )
    .unwrap();
    let out = dir.path().join("out");
    let r = run(&["plan", s(&poly), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for f in listing(&out).iter().filter(|f| f.ends_with(".svg")) {
        let text = fs::read_to_string(out.join(f)).unwrap();
        assert_eq!(
            text.matches("class=\"cof-region\" data-kind=\"polygon\"")
                .count(),
            1,
            "{f}"
        );
        assert!(text.contains("COF anywhere in the"), "{f}");
    }
    // The known COF: no region.
    let r = run(&["diagram", "push-stability", &tri, "--svg", s(&svg)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!fs::read_to_string(&svg).unwrap().contains("cof-region"));
}
