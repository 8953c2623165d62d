//! End-to-end tests of the `suregrasp` binary.

use serde_json::Value;
use std::fs;
use std::process::{Command, Stdio};

mod common;
use common::*;

fn query(part: &str, phi: &str, delta: &str) -> Value {
    let r = run(&[
        "query", part, "--motion", "push", "--phi", phi, "--delta", delta,
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 1, "one line: {}", r.stdout);
    serde_json::from_str(&r.stdout).expect("query prints JSON")
}

/// Write `text` as `<name>.json` in a fresh directory, run `diagram` (asking for both outputs)
/// and `query` on it, and check: exit code 2, one message on stderr that starts with
/// `error: FILE: ` and contains every `expect`, and no file created.
fn assert_bad(name: &str, text: &str, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(format!("{name}.json"));
    fs::write(&file, text).unwrap();
    let svg = dir.path().join("out.svg");
    let json = dir.path().join("out.json");
    let prefix = format!("error: {}: ", file.display());
    let runs = [
        run(&[
            "diagram",
            "push-stability",
            s(&file),
            "--svg",
            s(&svg),
            "--json",
            s(&json),
        ]),
        run(&[
            "query",
            s(&file),
            "--motion",
            "push",
            "--phi",
            "10",
            "--delta",
            "90",
        ]),
    ];
    for r in runs {
        assert_eq!(r.code, 2, "{name}: {}", r.stderr);
        assert!(r.stdout.is_empty(), "{name}: stdout {}", r.stdout);
        assert_eq!(
            r.stderr.lines().count(),
            1,
            "{name}: one message: {}",
            r.stderr
        );
        assert!(
            r.stderr.starts_with(&prefix),
            "{name}: names the file: {}",
            r.stderr
        );
        for e in expect {
            assert!(r.stderr.contains(e), "{name}: {e:?} not in {}", r.stderr);
        }
        assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    }
    assert_eq!(listing(dir.path()), vec![format!("{name}.json")], "{name}");
}

const TRI: &str = r#""vertices": [[0, 0], [10, 0], [3, 2.5]]"#;

// ----- bad input ---------------------------------------------------------------------------

#[test]
fn malformed_json_gives_line_and_column() {
    assert_bad(
        "syntax",
        "{\n  \"vertices\": [[0, 0], [10, 0], [3, 2.5]],\n  \"mu\" 0.25\n}\n",
        &["line 3, column 8: expected `:`"],
    );
    assert_bad(
        "comma",
        "{\"vertices\": [[0, 0], [10, 0] [3, 2.5]], \"mu\": 0.25}",
        &["field \"vertices\": line 1, column 31: expected `,` or `]`"],
    );
    assert_bad(
        "trailing",
        &format!("{{{TRI}, \"mu\": 0.25}} x"),
        &["trailing characters"],
    );
    assert_bad("empty", "  \n", &["the file is empty"]);
    assert_bad(
        "eof",
        "{\"vertices\": [[0, 0]",
        &["field \"vertices\": line 1, column 20: EOF while parsing"],
    );
}

#[test]
fn missing_fields() {
    assert_bad(
        "novertices",
        r#"{"mu": 0.25}"#,
        &["field \"vertices\": missing"],
    );
    assert_bad("nomu", &format!("{{{TRI}}}"), &["field \"mu\": missing"]);
}

#[test]
fn wrong_types() {
    assert_bad(
        "three",
        r#"{"vertices": [[0, 0], [10, 0, 1], [3, 2.5]], "mu": 0.25}"#,
        &["field \"vertices[1]\": expected a point [x, y] of two numbers, found an array of 3 values"],
    );
    assert_bad(
        "string_vertex",
        r#"{"vertices": [[0, 0], [10, 0], "3, 2.5"], "mu": 0.25}"#,
        &[
            "field \"vertices[2]\": expected a point [x, y]",
            "found the string",
        ],
    );
    assert_bad(
        "string_coord",
        r#"{"vertices": [[0, 0], [10, "0"], [3, 2.5]], "mu": 0.25}"#,
        &["field \"vertices[1][1]\": expected a number, found the string \"0\""],
    );
    assert_bad(
        "vertices_number",
        r#"{"vertices": 3, "mu": 0.25}"#,
        &["field \"vertices\": expected a list of [x, y] points, found the number 3"],
    );
    assert_bad(
        "cof3",
        &format!("{{{TRI}, \"cof\": [1, 1, 1], \"mu\": 0.25}}"),
        &["field \"cof\": expected a point [x, y] of two numbers"],
    );
    assert_bad(
        "mu_string",
        &format!("{{{TRI}, \"mu\": \"0.25\"}}"),
        &["field \"mu\": expected a number, found the string \"0.25\""],
    );
    assert_bad(
        "name_number",
        &format!("{{\"name\": 7, {TRI}, \"mu\": 0.25}}"),
        &["field \"name\": expected a string"],
    );
    assert_bad(
        "name_empty",
        &format!("{{\"name\": \" \", {TRI}, \"mu\": 0.25}}"),
        &["field \"name\": the name is empty; a part name is used in output file names"],
    );
    assert_bad(
        "array",
        "[[0, 0], [10, 0], [3, 2.5]]",
        &["expected a JSON object", "found an array of 3 values"],
    );
}

#[test]
fn too_few_points_and_zero_area() {
    assert_bad(
        "two",
        r#"{"vertices": [[0, 0], [10, 0]], "mu": 0.25}"#,
        &["field \"vertices\": needs at least 3 distinct points, found 2"],
    );
    assert_bad(
        "repeated",
        r#"{"vertices": [[0, 0], [10, 0], [0, 0]], "mu": 0.25}"#,
        &["field \"vertices\": needs at least 3 distinct points, found 2"],
    );
    assert_bad(
        "collinear",
        r#"{"vertices": [[0, 0], [1, 1], [2, 2], [5, 5]], "mu": 0.25}"#,
        &["field \"vertices\": the outline has zero area"],
    );
}

#[test]
fn non_finite_numbers() {
    assert_bad(
        "inf_vertex",
        r#"{"vertices": [[0, 0], [1e999, 0], [3, 2.5]], "mu": 0.25}"#,
        &["field \"vertices[1][0]\": line 1, column 28: number out of range"],
    );
    assert_bad(
        "inf_cof",
        &format!("{{{TRI}, \"cof\": [2, -1e999], \"mu\": 0.25}}"),
        &["field \"cof[1]\"", "number out of range"],
    );
    assert_bad(
        "inf_mu",
        &format!("{{{TRI}, \"mu\": 1e400}}"),
        &["field \"mu\"", "number out of range"],
    );
}

#[test]
fn cof_outside_or_on_boundary() {
    assert_bad(
        "cof_outside",
        &format!("{{{TRI}, \"cof\": [5, 5], \"mu\": 0.25}}"),
        &["field \"cof\": the COF (5, 5) lies outside the part's convex hull"],
    );
    assert_bad(
        "cof_boundary",
        &format!("{{{TRI}, \"cof\": [4, 0], \"mu\": 0.25}}"),
        &[
            "field \"cof\": the COF (4, 0) lies on the boundary",
            "strictly inside",
        ],
    );
}

#[test]
fn bad_mu() {
    assert_bad(
        "negative_mu",
        &format!("{{{TRI}, \"mu\": -0.1}}"),
        &["field \"mu\": the friction coefficient must be a finite number >= 0, got -0.1"],
    );
    // The interval form is accepted now; a bad interval names its field (more cases in
    // tests/uncertainty.rs).
    assert_bad(
        "interval_mu",
        &format!("{{{TRI}, \"mu\": {{\"min\": 0.3, \"max\": 0.2}}}}"),
        &["field \"mu\": the friction interval has min 0.3 > max 0.2"],
    );
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("interval.json");
    fs::write(
        &part,
        format!("{{{TRI}, \"mu\": {{\"min\": 0.2, \"max\": 0.3}}}}"),
    )
    .unwrap();
    let r = run(&[
        "query",
        s(&part),
        "--motion",
        "push",
        "--phi",
        "10",
        "--delta",
        "90",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let q: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(q["uncertainty"]["mu_min"], 0.2);
    assert_eq!(q["uncertainty"]["mu_max"], 0.3);
}

#[test]
fn unknown_and_repeated_fields() {
    assert_bad(
        "colour",
        &format!("{{{TRI}, \"mu\": 0.25, \"colour\": \"red\"}}"),
        &["field \"colour\": unknown field"],
    );
    assert_bad(
        "typo",
        r#"{"vertice": [[0, 0], [10, 0], [3, 2.5]], "mu": 0.25}"#,
        &["field \"vertice\": unknown field (did you mean \"vertices\"?)"],
    );
    // The uncertainty object is accepted now; an unknown field inside it is caught like the
    // others (more cases in tests/uncertainty.rs).
    assert_bad(
        "uncertainty",
        &format!("{{{TRI}, \"mu\": 0.25, \"uncertainty\": {{\"phy\": 1}}}}"),
        &["field \"uncertainty.phy\": unknown field (did you mean \"phi\"?)"],
    );
    assert_bad(
        "duplicate",
        &format!("{{{TRI}, \"mu\": 0.25, \"mu\": 0.3}}"),
        &["field \"mu\"", "appears more than once"],
    );
}

#[test]
fn missing_or_unreadable_part_file() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.json");
    let out = dir.path().join("out.json");
    let r = run(&["diagram", "push-stability", s(&missing), "--json", s(&out)]);
    assert_eq!(r.code, 2);
    assert!(r
        .stderr
        .starts_with(&format!("error: {}: cannot read", missing.display())));
    // A directory is not a part file either.
    let r = run(&[
        "query",
        s(dir.path()),
        "--motion",
        "push",
        "--phi",
        "1",
        "--delta",
        "90",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("cannot read the part file"));
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn bad_command_line_values() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.json");
    let tri = example("triangle");
    for (mu, expect) in [
        (
            "-1",
            "error: --mu: the friction coefficient must be a finite number >= 0, got -1",
        ),
        (
            "nan",
            "error: --mu: the friction coefficient must be a finite number >= 0, got NaN",
        ),
        (
            "1e999",
            "error: --mu: the friction coefficient must be a finite number >= 0, got inf",
        ),
        ("abc", "--mu"),
    ] {
        let r = run(&[
            "diagram",
            "push-stability",
            &tri,
            "--mu",
            mu,
            "--json",
            s(&out),
        ]);
        assert_eq!(r.code, 2, "{mu}: {}", r.stderr);
        assert!(r.stderr.contains(expect), "{mu}: {}", r.stderr);
    }
    for (flag, v) in [("--phi", "nan"), ("--delta", "inf"), ("--phi", "-1e999")] {
        let (phi, delta) = if flag == "--phi" {
            (v, "90")
        } else {
            ("10", v)
        };
        let r = run(&[
            "query", &tri, "--motion", "push", "--phi", phi, "--delta", delta,
        ]);
        assert_eq!(r.code, 2, "{flag} {v}: {}", r.stderr);
        assert!(
            r.stderr
                .starts_with(&format!("error: {flag}: expected a finite number")),
            "{}",
            r.stderr
        );
    }
    // Usage errors (clap) also exit 2.
    for args in [
        vec!["diagram", "seek-avoid", tri.as_str()],
        vec![
            "query", &tri, "--motion", "grab", "--phi", "1", "--delta", "2",
        ],
        vec!["query", &tri, "--phi", "1", "--delta", "2"],
        vec!["frobnicate"],
    ] {
        let r = run(&args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
    }
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn refuses_to_overwrite_the_part_file_or_write_one_file_twice() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("tri.json");
    fs::copy(example("triangle"), &part).unwrap();
    let before = fs::read_to_string(&part).unwrap();
    let r = run(&["diagram", "push-stability", s(&part), "--json", s(&part)]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("that is the part file"), "{}", r.stderr);
    assert_eq!(fs::read_to_string(&part).unwrap(), before);
    let x = dir.path().join("x");
    let r = run(&[
        "diagram",
        "push-stability",
        s(&part),
        "--json",
        s(&x),
        "--svg",
        s(&x),
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("name the same file"), "{}", r.stderr);
    assert_eq!(listing(dir.path()), vec!["tri.json"]);
}

#[test]
fn an_unwritable_output_is_a_failure_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("out.svg");
    let json = dir.path().join("no-such-dir").join("out.json");
    let r = run(&[
        "diagram",
        "push-stability",
        &example("triangle"),
        "--svg",
        s(&svg),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stderr.contains("cannot write"), "{}", r.stderr);
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

// ----- queries -----------------------------------------------------------------------------

#[test]
fn query_inside_e2_region_of_the_triangle() {
    let q = query(&example("triangle"), "230", "45");
    assert_eq!(q["motion"], "push");
    assert_eq!(q["phi"], 230.0);
    assert_eq!(q["delta"], 45.0);
    assert_eq!(q["guaranteed"], true);
    assert_eq!(q["rolls"], false);
    assert_eq!(q["outcome"]["plane1"]["edge"], 2);
    assert_eq!(q["outcome"]["plane1"]["input"], serde_json::json!([1, 2]));
    let final_phi = q["outcome"]["final_phi"].as_f64().unwrap();
    assert!((final_phi - 199.654).abs() < 1e-3, "{final_phi}");
    assert!(q["margin_deg"].as_f64().unwrap() > 0.0);
    // phi is taken mod 360.
    let q2 = query(&example("triangle"), "-130", "45");
    assert_eq!(q2["outcome"], q["outcome"]);
}

#[test]
fn query_on_a_boundary_is_not_guaranteed() {
    let q = query(&example("triangle"), "263.65980825409014", "30");
    assert_eq!(q["guaranteed"], false);
    assert_eq!(q["rolls"], false);
    assert!(q.get("outcome").is_none(), "{q}");
    assert_eq!(q["margin_deg"], 0.0);
}

#[test]
fn query_at_the_middle_of_every_dividing_boundary_is_not_guaranteed() {
    // Divergent lines and dashed verticals divide regions; a convergent (edge-flat) line lies
    // inside its edge's region.
    let dir = tempfile::tempdir().unwrap();
    for name in ["triangle", "pentagon", "octagon"] {
        let json = dir.path().join(format!("{name}.json"));
        let r = run(&[
            "diagram",
            "push-stability",
            &example(name),
            "--json",
            s(&json),
        ]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let d: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
        let boundaries = d["boundaries"].as_array().unwrap();
        assert!(!boundaries.is_empty());
        for b in boundaries.iter().filter(|b| b["kind"] != "convergent") {
            let (from, to) = (&b["from"], &b["to"]);
            let delta = 0.5 * (from[0].as_f64().unwrap() + to[0].as_f64().unwrap());
            let phi = 0.5 * (from[1].as_f64().unwrap() + to[1].as_f64().unwrap());
            let q = query(&example(name), &phi.to_string(), &delta.to_string());
            assert_eq!(q["guaranteed"], false, "{name}: {b} -> {q}");
        }
    }
}

#[test]
fn query_outside_the_delta_range_is_not_guaranteed() {
    for delta in ["0", "180", "200", "-45"] {
        let q = query(&example("triangle"), "230", delta);
        assert_eq!(q["guaranteed"], false, "{delta}");
        assert!(q.get("outcome").is_none());
    }
}

#[test]
fn octagon_rolls_at_small_delta_and_settles_near_90() {
    let q = query(&example("octagon"), "10", "30");
    assert_eq!(q["guaranteed"], true);
    assert_eq!(q["rolls"], true);
    assert!(q.get("outcome").is_none());
    let q = query(&example("octagon"), "10", "90");
    assert_eq!(q["guaranteed"], true);
    assert_eq!(q["rolls"], false);
    assert_eq!(q["outcome"]["plane1"]["edge"], 1);
}

#[test]
fn mu_override_replaces_the_files_mu() {
    // The octagon rolls at delta = 30 with its file's mu = 1, but not with mu = 0.1.
    let oct = example("octagon");
    let r = run(&[
        "query", &oct, "--motion", "push", "--phi", "10", "--delta", "30", "--mu", "0.1",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let q: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(q["rolls"], false, "{q}");
    // The file may omit mu when --mu is given.
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("nomu.json");
    fs::write(&part, format!("{{{TRI}}}")).unwrap();
    let json = dir.path().join("d.json");
    let r = run(&[
        "diagram",
        "push-stability",
        s(&part),
        "--mu",
        "0.5",
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let d: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(d["part"]["mu"], 0.5);
    assert_eq!(d["part"]["name"], "nomu", "name defaults to the file stem");
}

// ----- diagrams ----------------------------------------------------------------------------

#[test]
fn diagram_json_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("tri.svg");
    let json = dir.path().join("tri.json");
    let r = run(&[
        "diagram",
        "push-stability",
        &example("triangle"),
        "--svg",
        s(&svg),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 2, "{}", r.stdout);
    assert_eq!(listing(dir.path()), vec!["tri.json", "tri.svg"]);

    let text = fs::read_to_string(&svg).unwrap();
    let head = text.trim_start();
    assert!(
        head.starts_with("<svg") || head.starts_with("<?xml"),
        "{head:.40}"
    );

    let d: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(d["schema"], "suregrasp/1");
    assert_eq!(d["kind"], "push-stability");
    assert_eq!(d["part"]["name"], "triangle");
    let edges = d["part"]["edges"].as_array().unwrap();
    assert_eq!(edges.len(), 3);
    assert_eq!(edges[1]["edge"], 2);
    assert_eq!(edges[1]["input"], serde_json::json!([1, 2]));
    let regions = d["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 3);
    let mut total = 0.0;
    for r in regions {
        assert!(!r["polygons"].as_array().unwrap().is_empty());
        total += r["area_deg2"].as_f64().unwrap();
    }
    assert!((total - 64800.0).abs() < 1e-6, "{total}");
}

#[test]
fn diagram_areas_partition_the_plane_for_every_example() {
    let dir = tempfile::tempdir().unwrap();
    for name in NAMES {
        let json = dir.path().join(format!("{name}.json"));
        let r = run(&[
            "diagram",
            "push-stability",
            &example(name),
            "--json",
            s(&json),
        ]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let d: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
        let total: f64 = d["regions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["area_deg2"].as_f64().unwrap())
            .sum();
        assert!((total - 64800.0).abs() < 1e-6, "{name}: {total}");
    }
}

/// The points of an SVG path made of `M`/`L` commands and a closing `Z`.
fn path_points(d: &str) -> Vec<[f64; 2]> {
    d.trim_end_matches('Z')
        .split(['M', 'L'])
        .filter(|p| !p.trim().is_empty())
        .map(|p| {
            let v: Vec<f64> = p.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1]]
        })
        .collect()
}

#[test]
fn a_non_convex_part_is_drawn_with_its_notch() {
    // The part file's own vertices (not the hull's five) reach the picture: the shipped L
    // bracket and a user's copy of it, by `diagram` and by `plan`.
    let dir = tempfile::tempdir().unwrap();
    let mine = dir.path().join("mine.json");
    let file: Value =
        serde_json::from_str(&fs::read_to_string(example("l-bracket")).unwrap()).unwrap();
    let l: Vec<[f64; 2]> = serde_json::from_value(file["vertices"].clone()).unwrap();
    assert_eq!(l.len(), 6);
    fs::write(
        &mine,
        r#"{"vertices": [[0, 0], [10, 0], [10, 3], [3, 3], [3, 8], [0, 8]], "mu": 0.3}"#,
    )
    .unwrap();
    for part in [example("l-bracket"), s(&mine).to_string()] {
        let svg = dir.path().join("d.svg");
        let r = run(&["diagram", "push-stability", &part, "--svg", s(&svg)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let text = fs::read_to_string(&svg).unwrap();
        let needle = "class=\"input-outline\" d=\"";
        let at = text.find(needle).expect("the outline is drawn") + needle.len();
        let pts = path_points(&text[at..at + text[at..].find('"').unwrap()]);
        // The drawing is the outline scaled and flipped (SVG y down): every vertex, in order.
        assert_eq!(pts.len(), l.len(), "{pts:?}");
        let k = (pts[1][0] - pts[0][0]) / (l[1][0] - l[0][0]);
        for (p, q) in pts.iter().zip(&l) {
            assert!((p[0] - (pts[0][0] + k * q[0])).abs() < 0.6, "{p:?} {q:?}");
            assert!((p[1] - (pts[0][1] - k * q[1])).abs() < 0.6, "{p:?} {q:?}");
        }
        // The hull edge over the notch (input 2-4) is dashed, and only that one.
        assert_eq!(text.matches("part-edge hull-only").count(), 1, "{part}");
    }
    let out = dir.path().join("out");
    let r = run(&["plan", &example("l-bracket"), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for k in KINDS {
        let text = fs::read_to_string(out.join(format!("l-bracket-{k}.svg"))).unwrap();
        assert!(text.contains("class=\"input-outline\""), "{k}");
    }
    // A convex part's outline is its hull: nothing extra is drawn.
    let svg = dir.path().join("t.svg");
    let r = run(&[
        "diagram",
        "push-stability",
        &example("triangle"),
        "--svg",
        s(&svg),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let text = fs::read_to_string(&svg).unwrap();
    assert!(!text.contains("input-outline") && !text.contains("hull-only"));
}

#[test]
fn diagram_summary_without_output_files() {
    let r = run(&["diagram", "push-stability", &example("triangle")]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(lines.len(), 4, "{}", r.stdout);
    assert!(lines[0].starts_with("triangle: push-stability diagram, 3 edges"));
    assert!(
        lines[1].contains("e1 (input 0-1): final phi 0.000"),
        "{}",
        lines[1]
    );
    assert!(
        lines[2].contains("e2 (input 1-2): final phi 199.654")
            && lines[2].contains("0.000 to 94.722"),
        "{}",
        lines[2]
    );
    let r = run(&["diagram", "push-stability", &example("octagon")]);
    assert!(
        r.stdout
            .contains("rolls: area 48600.000 deg^2, delta 0.000 to 67.500 and 112.500 to 180.000"),
        "{}",
        r.stdout
    );
}

#[test]
fn non_convex_outline_warns_and_succeeds() {
    let dir = tempfile::tempdir().unwrap();
    let part = dir.path().join("dent.json");
    fs::write(
        &part,
        r#"{"vertices": [[0, 0], [10, 0], [10, 10], [5, 8], [0, 10]], "mu": 0.25}"#,
    )
    .unwrap();
    let r = run(&["diagram", "push-stability", s(&part)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.starts_with(&format!(
            "warning: {}: the outline is not convex",
            part.display()
        )),
        "{}",
        r.stderr
    );
    assert!(r.stdout.contains("4 edges"), "{}", r.stdout);
}

// ----- demo and parts ----------------------------------------------------------------------

const NAMES: [&str; 6] = [
    "triangle",
    "square",
    "rectangle",
    "octagon",
    "pentagon",
    "l-bracket",
];

/// The diagram kinds `plan` (and so `demo`) writes for every part.
const KINDS: [&str; 6] = [
    "push-stability",
    "seek-avoidance",
    "offset-grasp",
    "offset-grasp-plane2",
    "squeeze-grasp",
    "push-grasp",
];

fn wrote_lines(stdout: &str) -> usize {
    stdout.lines().filter(|l| l.starts_with("wrote ")).count()
}

#[test]
fn demo_writes_every_diagram_of_every_example() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("demo");
    let r = run(&["demo", "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(wrote_lines(&r.stdout), 86, "{}", r.stdout);
    let mut expected: Vec<String> = NAMES
        .iter()
        .flat_map(|n| {
            KINDS
                .iter()
                .flat_map(move |k| [format!("{n}-{k}.json"), format!("{n}-{k}.svg")])
        })
        .collect();
    // And the triangle under the uncertainty of the paper's Figure 3.
    expected.extend([
        "triangle-figure3-squeeze-grasp.json".to_string(),
        "triangle-figure3-squeeze-grasp.svg".to_string(),
    ]);
    // And the four example meshes: their poses (picture and JSON) and their plans.
    for m in ["bracket", "hex-nut", "t-part", "wedge"] {
        for f in ["poses.svg", "poses.json", "plan.json"] {
            expected.push(format!("{m}-{f}"));
        }
    }
    expected.sort();
    assert_eq!(listing(&out), expected);
    for n in NAMES {
        let path = out.join(format!("{n}-push-stability.json"));
        assert!(r.stdout.contains(&format!("wrote {}", path.display())));
        let d: Value = serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(d["part"]["name"], n);
    }
    // The plan summary names each grasp type, and says so when one has no guaranteed move
    // (the pentagon, like the paper's roly-pointy, has no squeeze-grasp).
    assert!(r.stdout.contains("pentagon: 5 edges"), "{}", r.stdout);
    let pent = &r.stdout[r.stdout.find("pentagon: 5 edges").unwrap()..];
    assert!(pent.contains("squeeze-grasp: no guaranteed move"), "{pent}");
    assert!(
        pent.contains("offset-grasp: 5 reachable grasp(s)"),
        "{pent}"
    );
}

#[test]
fn demo_works_from_any_directory_with_the_default_out() {
    let dir = tempfile::tempdir().unwrap();
    let r = run_in(Some(dir.path()), &["demo"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(listing(&dir.path().join("suregrasp-out")).len(), 86);
}

#[test]
fn demo_writes_nothing_when_one_file_cannot_be_written() {
    let dir = tempfile::tempdir().unwrap();
    // A directory where one output file should go: the whole set is refused before anything
    // is written (the 86 files are published together or not at all).
    fs::create_dir(dir.path().join("square-push-stability.svg")).unwrap();
    let r = run(&["demo", "--out", s(dir.path())]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("square-push-stability.svg: it is a directory"),
        "{}",
        r.stderr
    );
    assert_eq!(wrote_lines(&r.stdout), 0, "{}", r.stdout);
    assert_eq!(
        listing(dir.path()),
        ["square-push-stability.svg"],
        "nothing written, no staging folder left"
    );
    assert!(dir.path().join("square-push-stability.svg").is_dir());
}

#[test]
fn plan_writes_twelve_files_and_the_best_moves() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let r = run(&["plan", &tri, "--out", s(dir.path())]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(listing(dir.path()).len(), 12);
    // The triangle's squeeze grasps (Figure 46): e1 against V3, both ways round.
    assert!(
        r.stdout.contains("squeeze-grasp: 2 reachable grasp(s)"),
        "{}",
        r.stdout
    );
    assert!(r.stdout.contains("(e1,V3) [e1 = input 0-1, V3 = input 2]"));
}

#[test]
fn squeeze_query_reports_both_features() {
    let tri = example("triangle");
    let r = run(&[
        "query", &tri, "--motion", "squeeze", "--phi", "10", "--delta", "90",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = serde_json::from_str(r.stdout.trim()).unwrap();
    assert_eq!(v["motion"], "squeeze");
    assert_eq!(v["guaranteed"], true);
    assert_eq!(v["outcome"]["plane1"]["edge"], 1);
    assert_eq!(v["outcome"]["plane2"]["vertex"], 3);
    assert_eq!(v["outcome"]["plane2"]["input"], 2);
    // Inside an avoidance band (phi 90: V1 against V2) squeezing wedges: not guaranteed.
    let r = run(&[
        "query", &tri, "--motion", "squeeze", "--phi", "90", "--delta", "90",
    ]);
    let v: Value = serde_json::from_str(r.stdout.trim()).unwrap();
    assert_eq!(v["guaranteed"], false);
    assert!(v.get("outcome").is_none());
}

#[test]
fn parts_lists_and_writes_the_embedded_examples() {
    let r = run(&["parts"]);
    assert_eq!(r.code, 0);
    let names: Vec<&str> = r
        .stdout
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(names, NAMES);

    let dir = tempfile::tempdir().unwrap();
    let r = run(&["parts", "--write", s(dir.path())]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for n in NAMES {
        let written = fs::read_to_string(dir.path().join(format!("{n}.json"))).unwrap();
        assert_eq!(written, fs::read_to_string(example(n)).unwrap(), "{n}");
        let d: Value = serde_json::from_str(&written).unwrap();
        assert_eq!(d["name"], n, "the name matches the file stem");
    }
    // Existing files are kept unless --force.
    fs::write(dir.path().join("square.json"), "mine").unwrap();
    let r = run(&["parts", "--write", s(dir.path())]);
    assert_eq!(r.code, 1);
    assert!(r.stderr.contains("already exists"), "{}", r.stderr);
    assert_eq!(
        fs::read_to_string(dir.path().join("square.json")).unwrap(),
        "mine"
    );
    let r = run(&["parts", "--write", s(dir.path()), "--force"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(
        fs::read_to_string(dir.path().join("square.json")).unwrap(),
        fs::read_to_string(example("square")).unwrap()
    );
}

#[test]
fn every_shipped_part_file_is_embedded() {
    let dir = parts_dir();
    let mut shipped: Vec<String> = listing(&dir)
        .into_iter()
        .filter(|f| f.ends_with(".json"))
        .collect();
    shipped.sort();
    let mut embedded: Vec<String> = NAMES.iter().map(|n| format!("{n}.json")).collect();
    embedded.sort();
    assert_eq!(shipped, embedded);
}

// ----- process behaviour -------------------------------------------------------------------

#[test]
fn a_closed_stdout_is_not_an_error() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_suregrasp"))
        .args(["diagram", "push-stability", &example("octagon")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

#[test]
fn help_and_version_exit_zero() {
    for args in [vec!["--help"], vec!["--version"], vec!["query", "--help"]] {
        let r = run(&args);
        assert_eq!(r.code, 0, "{args:?}");
        assert!(!r.stdout.is_empty());
    }
    let r = run(&["diagram", "--help"]);
    assert!(r.stdout.contains("push-stability"));
}

// ----- plan: the final decision (ranking, untouchable edges) --------------------------------

/// The ranking table rows of a plan's stdout: (rank, grasp type, the rest of the row).
fn ranking_rows(stdout: &str) -> Vec<(usize, String, String)> {
    stdout
        .lines()
        .skip_while(|l| !l.starts_with("  ranking, every grasp type:"))
        .skip(2)
        .take_while(|l| !l.starts_with("  recommended:"))
        .map(|l| {
            let mut w = l.split_whitespace();
            let rank = w.next().unwrap().parse().unwrap();
            let kind = w.next().unwrap().to_string();
            (rank, kind, w.collect::<Vec<_>>().join(" "))
        })
        .collect()
}

#[test]
fn plan_ranks_every_candidate_and_explains_the_ranking() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let r = run(&["plan", &tri, "--out", s(dir.path())]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout.contains(
            "  ranking, every grasp type: by margin (equal within one 0.5 deg step), then firmness"
        ),
        "{}",
        r.stdout
    );
    let header = r
        .stdout
        .lines()
        .find(|l| l.trim_start().starts_with("rank  grasp type"))
        .expect("a table header");
    for col in [
        "final grasp",
        "phi",
        "delta",
        "margin",
        "firmness",
        "balance",
    ] {
        assert!(header.contains(col), "{header}");
    }
    let rows = ranking_rows(&r.stdout);
    // Two grasps (e1 against V3, both ways round) in each of the four grasp types.
    assert_eq!(rows.len(), 8, "{}", r.stdout);
    for (i, (rank, _, rest)) in rows.iter().enumerate() {
        assert_eq!(*rank, i + 1);
        assert!(
            rest.contains("[e1 = input 0-1, V3 = input 2]")
                || rest.contains("[V3 = input 2, e1 = input 0-1]"),
            "{rest}"
        );
    }
    // The push-grasp onto e1 may start anywhere in delta: margin 90, first.
    assert_eq!(rows[0].1, "push-grasp");
    assert!(r.stdout.contains(
        "  recommended: push-grasp (V3,e1) [V3 = input 2, e1 = input 0-1]: move phi 173.33 delta 90.00"
    ), "{}", r.stdout);
    assert!(
        r.stdout.contains("    why: largest margin: 90.00 deg, against 75.96 deg for the next, offset-grasp (V3,e1)"),
        "{}",
        r.stdout
    );
    // No untouchable line without --avoid-edge, and no plan file without --json.
    assert!(!r.stdout.contains("untouchable"));
    assert_eq!(listing(dir.path()).len(), 12);
}

#[test]
fn plan_avoids_edges_named_like_the_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    // e1 holds every grasp of the triangle: nothing is left.
    let r = run(&["plan", &tri, "--out", s(dir.path()), "--avoid-edge", "1"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("  untouchable: e1 (input 0-1); no move below lies a finger flat on it"),
        "{}",
        r.stdout
    );
    for kind in [
        "squeeze-grasp",
        "offset-grasp",
        "offset-grasp-plane2",
        "push-grasp",
    ] {
        assert!(
            r.stdout.contains(&format!("  {kind}: no guaranteed move")),
            "{}",
            r.stdout
        );
    }
    assert!(r.stdout.contains(
        "  recommended: none (no grasp type has a guaranteed move avoiding e1 (input 0-1))"
    ));
    // `2` and `e2` name the same edge; the JSON plan lists it and no candidate holds it.
    let json = dir.path().join("plan.json");
    let a = run(&["plan", &tri, "--out", s(dir.path()), "--avoid-edge", "2"]);
    let b = run(&[
        "plan",
        &tri,
        "--out",
        s(dir.path()),
        "--avoid-edge",
        "e2",
        "--json",
        s(&json),
    ]);
    assert_eq!(b.code, 0, "{}", b.stderr);
    assert_eq!(
        a.stdout,
        b.stdout.replace(&format!("wrote {}\n", json.display()), "")
    );
    assert!(b.stdout.contains(&format!("wrote {}", json.display())));
    let p: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(p["schema"], "suregrasp/1");
    assert_eq!(p["kind"], "plan");
    assert_eq!(
        p["avoided_edges"],
        serde_json::json!([{"edge": 2, "input": [1, 2]}])
    );
    assert_eq!(
        p["grasp_types"][0],
        serde_json::json!({"kind": "squeeze-grasp", "candidates": 2})
    );
    let ranking = p["ranking"].as_array().unwrap();
    assert_eq!(ranking.len(), 8);
    for (i, c) in ranking.iter().enumerate() {
        assert_eq!(c["overall_rank"], i + 1);
        for plane in ["plane1", "plane2"] {
            assert_ne!(c["label"][plane]["edge"], 2, "{c}");
        }
        for f in [
            "grasp_type",
            "rank",
            "final_phi",
            "area_deg2",
            "phi",
            "delta",
            "margin_deg",
            "firmness_deg",
            "balance",
        ] {
            assert!(!c[f].is_null(), "{f} in {c}");
        }
        assert!(c.get("tolerated").is_none());
    }
    let rec = &p["recommended"];
    assert!(
        rec["why"].as_str().unwrap().starts_with("largest margin"),
        "{rec}"
    );
    let mut without_why = rec.clone();
    without_why.as_object_mut().unwrap().remove("why");
    assert_eq!(&without_why, &ranking[0]);
    assert!(p.get("uncertainty").is_none());
    // The diagrams written say what they avoid.
    let d: Value = serde_json::from_str(
        &fs::read_to_string(dir.path().join("triangle-push-stability.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        d["avoided_edges"],
        serde_json::json!([{"edge": 2, "input": [1, 2]}])
    );
    // Several edges: repeat the flag.
    let r = run(&[
        "plan",
        &tri,
        "--out",
        s(dir.path()),
        "--avoid-edge",
        "2",
        "--avoid-edge",
        "3",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("  untouchable: e2 (input 1-2), e3 (input 2-0); no move below lies a finger flat on them"), "{}", r.stdout);
}

#[test]
fn plan_json_under_uncertainty_says_what_each_move_tolerates() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let json = dir.path().join("plan.json");
    let r = run(&[
        "plan",
        &tri,
        "--out",
        s(dir.path()),
        "--mu-min",
        "0.15",
        "--mu-max",
        "0.35",
        "--u-phi",
        "5",
        "--u-ori",
        "10",
        "--u-delta",
        "5",
        "--avoid-edge",
        "3",
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout.contains("by margin beyond the given uncertainty"),
        "{}",
        r.stdout
    );
    let p: Value = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(p["uncertainty"]["ori"], 10.0);
    let c = &p["ranking"][0];
    let m = c["margin_deg"].as_f64().unwrap();
    assert_eq!(c["tolerated"]["delta"].as_f64().unwrap(), 5.0 + m);
    assert_eq!(c["tolerated"]["phi"].as_f64().unwrap(), 15.0 + m);
}

#[test]
fn bad_avoid_edge_names_the_flag_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let out = dir.path().join("out");
    for (k, expect) in [
        ("4", "error: --avoid-edge 4: "),
        ("0", "error: --avoid-edge 0: expected an edge number K >= 1"),
        (
            "-1",
            "error: --avoid-edge -1: expected an edge number K >= 1",
        ),
        ("x", "error: --avoid-edge x: expected an edge number K >= 1"),
    ] {
        let r = run(&["plan", &tri, "--out", s(&out), "--avoid-edge", k]);
        assert_eq!(r.code, 2, "{k}: {}", r.stderr);
        assert!(r.stderr.starts_with(expect), "{k}: {}", r.stderr);
        assert!(!out.exists(), "{k}: nothing written");
    }
    let r = run(&["plan", &tri, "--out", s(&out), "--avoid-edge", "4"]);
    assert!(
        r.stderr.contains("has no edge e4: its edges are e1 to e3"),
        "{}",
        r.stderr
    );
    // --json may not overwrite the part file.
    let part = dir.path().join("tri.json");
    fs::copy(&tri, &part).unwrap();
    let r = run(&["plan", s(&part), "--out", s(&out), "--json", s(&part)]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("--json"), "{}", r.stderr);
    assert!(!out.exists());
}
