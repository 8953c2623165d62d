//! End-to-end tests of untouchable edges outside `plan`: `diagram --avoid-edge`, `query
//! --avoid-edge`, the part file's `"avoid_edges"`, and the merge of the two; and how the SVG
//! drawings (`plan`'s too) mark the edges.

use serde_json::{json, Value};
use std::fs;
use std::path::Path;

mod common;
use common::*;

const KINDS: [&str; 6] = [
    "push-stability",
    "seek-avoidance",
    "offset-grasp",
    "offset-grasp-plane2",
    "squeeze-grasp",
    "push-grasp",
];

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&fs::read_to_string(p).unwrap()).unwrap()
}

/// Every 1-based edge number a region label names (`{"edge": k, ...}` anywhere inside it).
fn label_edges(label: &Value) -> Vec<u64> {
    match label {
        Value::Object(m) => {
            let mut v: Vec<u64> = m.get("edge").and_then(Value::as_u64).into_iter().collect();
            for x in m.values() {
                v.extend(label_edges(x));
            }
            v
        }
        _ => Vec::new(),
    }
}

/// The triangle's part file with `extra` fields added, written as `DIR/tri.json`.
fn triangle_with(dir: &Path, extra: &str) -> String {
    let text = fs::read_to_string(example("triangle")).unwrap();
    let body = text.trim_end().strip_suffix('}').unwrap().trim_end();
    let path = dir.join("tri.json");
    fs::write(&path, format!("{body},\n  {extra}\n}}\n")).unwrap();
    path.to_string_lossy().into_owned()
}

fn query(args: &[&str]) -> Value {
    let mut all = vec!["query"];
    all.extend_from_slice(args);
    let r = run(&all);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn diagram_avoiding_an_edge_is_the_diagram_plan_writes_and_holds_no_region_on_it() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let plan_dir = dir.path().join("plan");
    let r = run(&["plan", &tri, "--out", s(&plan_dir), "--avoid-edge", "2"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for kind in KINDS {
        let (with_svg, with_json) = (dir.path().join("w.svg"), dir.path().join("w.json"));
        let (plain_svg, plain_json) = (dir.path().join("p.svg"), dir.path().join("p.json"));
        let r = run(&[
            "diagram",
            kind,
            &tri,
            "--avoid-edge",
            "e2",
            "--svg",
            s(&with_svg),
            "--json",
            s(&with_json),
        ]);
        assert_eq!(r.code, 0, "{kind}: {}", r.stderr);
        let r = run(&[
            "diagram",
            kind,
            &tri,
            "--svg",
            s(&plain_svg),
            "--json",
            s(&plain_json),
        ]);
        assert_eq!(r.code, 0, "{kind}: {}", r.stderr);
        let (w, p) = (read_json(&with_json), read_json(&plain_json));
        assert_eq!(
            w["avoided_edges"],
            json!([{"edge": 2, "input": [1, 2]}]),
            "{kind}"
        );
        assert!(p.get("avoided_edges").is_none(), "{kind}");
        // Avoiding e2 changes every diagram of the triangle, and the drawing too.
        assert_ne!(w["regions"], p["regions"], "{kind}");
        assert_ne!(
            fs::read_to_string(&with_svg).unwrap(),
            fs::read_to_string(&plain_svg).unwrap(),
            "{kind}"
        );
        // The plain diagram has regions on e2 (where the test has teeth); the avoiding one none.
        let holds = |d: &Value| {
            d["regions"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|r| label_edges(&r["label"]).contains(&2))
                .count()
        };
        assert_eq!(holds(&w), 0, "{kind}: {w}");
        if kind == "push-stability" {
            assert_eq!(holds(&p), 1, "{kind}");
        }
        assert!(!w["regions"].as_array().unwrap().is_empty(), "{kind}");
        // Exactly the diagram `plan --avoid-edge 2` writes (no uncertainty: no chosen move
        // drawn, so the SVG is the same too).
        let planned = plan_dir.join(format!("triangle-{kind}"));
        assert_eq!(
            read_json(&planned.with_extension("json")),
            w,
            "{kind}: the diagram's JSON is plan's"
        );
        assert_eq!(
            fs::read_to_string(planned.with_extension("svg")).unwrap(),
            fs::read_to_string(&with_svg).unwrap(),
            "{kind}: the diagram's SVG is plan's"
        );
    }
}

#[test]
fn svg_drawings_mark_the_untouchable_edges_exactly_when_there_are_any() {
    let dir = tempfile::tempdir().unwrap();
    // The part file's e3 and the flag's e2, with and without uncertainty.
    let tri = triangle_with(dir.path(), "\"avoid_edges\": [3]");
    let plain_tri = example("triangle");
    for (name, u) in [("exact", &[][..]), ("uncertain", &["--u-phi", "3"][..])] {
        let (with, plain) = (
            dir.path().join(name),
            dir.path().join(format!("{name}-plain")),
        );
        let mut args = vec!["plan", &tri, "--out", s(&with), "--avoid-edge", "2"];
        args.extend_from_slice(u);
        assert_eq!(run(&args).code, 0, "{name}");
        let mut args = vec!["plan", &plain_tri, "--out", s(&plain)];
        args.extend_from_slice(u);
        assert_eq!(run(&args).code, 0, "{name}");
        for kind in KINDS {
            let svg = fs::read_to_string(with.join(format!("triangle-{kind}.svg"))).unwrap();
            let row = "untouchable: e2 (input 1-2), e3 (input 2-0)";
            assert!(svg.contains(row), "{name} {kind}");
            for e in ["e2", "e3"] {
                let mark = format!("class=\"untouchable-edge\" data-edge=\"{e}\"");
                assert!(svg.contains(&mark), "{name} {kind}: {e}");
            }
            assert!(
                !svg.contains("data-edge=\"e1\"><title>untouchable"),
                "{kind}"
            );
            let svg = fs::read_to_string(plain.join(format!("triangle-{kind}.svg"))).unwrap();
            assert!(!svg.contains("untouchable"), "{name} {kind}");
        }
    }
    // `diagram` draws the same marks.
    let out = dir.path().join("d.svg");
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        &plain_tri,
        "--avoid-edge",
        "2",
        "--svg",
        s(&out),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let svg = fs::read_to_string(&out).unwrap();
    assert!(svg.contains("\nuntouchable: e2 (input 1-2)\n</text>"));
    assert!(svg.contains("class=\"untouchable-legend\""));
    assert!(
        svg.matches("class=\"untouchable-edge\" data-edge=\"e2\"")
            .count()
            >= 2
    );
}

#[test]
fn diagram_summary_names_the_untouchable_edges() {
    let tri = example("triangle");
    let plain = run(&["diagram", "push-stability", &tri]);
    let r = run(&["diagram", "push-stability", &tri, "--avoid-edge", "2"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(plain.stdout.contains("  e2 (input 1-2): final phi"));
    assert!(!plain.stdout.contains("untouchable"));
    assert!(
        r.stdout.contains("  untouchable: e2 (input 1-2); no push below turns the part through an orientation where either jaw lies flat on it"),
        "{}",
        r.stdout
    );
    assert!(
        !r.stdout.contains("  e2 (input 1-2): final phi"),
        "{}",
        r.stdout
    );
    assert!(r.stdout.contains("2 regions"), "{}", r.stdout);
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        &tri,
        "--avoid-edge",
        "3",
        "--avoid-edge",
        "2",
    ]);
    assert!(
        r.stdout.contains("  untouchable: e2 (input 1-2), e3 (input 2-0); no move below lies a finger flat on them while pushing, squeezing or in the final grasp"),
        "{}",
        r.stdout
    );
}

#[test]
fn diagram_under_uncertainty_avoids_too() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let u = [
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
    ];
    let plan_dir = dir.path().join("plan");
    let mut args = vec!["plan", &tri, "--out", s(&plan_dir), "--avoid-edge", "2"];
    args.extend_from_slice(&u);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for kind in ["squeeze-grasp", "push-stability"] {
        let (with, plain) = (dir.path().join("w.json"), dir.path().join("p.json"));
        let mut args = vec![
            "diagram",
            kind,
            &tri,
            "--json",
            s(&with),
            "--avoid-edge",
            "2",
        ];
        args.extend_from_slice(&u);
        assert_eq!(run(&args).code, 0);
        let mut args = vec!["diagram", kind, &tri, "--json", s(&plain)];
        args.extend_from_slice(&u);
        assert_eq!(run(&args).code, 0);
        let (w, p) = (read_json(&with), read_json(&plain));
        assert_eq!(w["uncertainty"]["ori"], 10.0);
        assert_eq!(w["avoided_edges"], json!([{"edge": 2, "input": [1, 2]}]));
        assert_ne!(w["regions"], p["regions"], "{kind}");
        assert_eq!(
            read_json(&plan_dir.join(format!("triangle-{kind}.json"))),
            w,
            "{kind}"
        );
    }
}

#[test]
fn query_is_not_guaranteed_when_the_move_touches_an_avoided_edge() {
    let tri = example("triangle");
    // Squeezing at phi 350 grasps e1 against V3; with e1 untouchable it is not guaranteed.
    let base = ["--motion", "squeeze", "--phi", "350", "--delta", "90"];
    let mut args = vec![tri.as_str()];
    args.extend_from_slice(&base);
    let plain = query(&args);
    assert_eq!(plain["guaranteed"], true);
    assert_eq!(plain["outcome"]["plane1"]["edge"], 1);
    assert!(plain.get("avoided_edges").is_none());
    args.extend_from_slice(&["--avoid-edge", "1"]);
    let q = query(&args);
    assert_eq!(q["guaranteed"], false, "{q}");
    assert!(q.get("outcome").is_none(), "{q}");
    assert_eq!(q["margin_deg"], 0.0);
    assert_eq!(q["avoided_edges"], json!([{"edge": 1, "input": [0, 1]}]));

    // A push that settles on e2, with e2 untouchable.
    let push = [
        tri.as_str(),
        "--motion",
        "push",
        "--phi",
        "190",
        "--delta",
        "45",
    ];
    let plain = query(&push);
    assert_eq!(plain["outcome"]["plane1"]["edge"], 2, "{plain}");
    let mut args = push.to_vec();
    args.extend_from_slice(&["--avoid-edge", "e2"]);
    let q = query(&args);
    assert_eq!(q["guaranteed"], false, "{q}");

    // A push onto e1 that never turns the part past e3: still guaranteed, same outcome.
    let push = [
        tri.as_str(),
        "--motion",
        "push",
        "--phi",
        "350",
        "--delta",
        "90",
    ];
    let plain = query(&push);
    let mut args = push.to_vec();
    args.extend_from_slice(&["--avoid-edge", "3"]);
    let q = query(&args);
    assert_eq!(q["guaranteed"], true, "{q}");
    assert_eq!(q["outcome"], plain["outcome"]);
    assert!(q["margin_deg"].as_f64().unwrap() <= plain["margin_deg"].as_f64().unwrap());
    assert_eq!(q["avoided_edges"], json!([{"edge": 3, "input": [2, 0]}]));
}

#[test]
fn part_file_avoid_edges_mean_what_the_flag_means() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let file = triangle_with(dir.path(), r#""avoid_edges": [2]"#);
    for kind in ["push-stability", "squeeze-grasp"] {
        let (a, b) = (dir.path().join("a.json"), dir.path().join("b.json"));
        let r = run(&["diagram", kind, &file, "--json", s(&a)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let r = run(&["diagram", kind, &tri, "--json", s(&b), "--avoid-edge", "2"]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let (a, b) = (read_json(&a), read_json(&b));
        assert_eq!(a["avoided_edges"], json!([{"edge": 2, "input": [1, 2]}]));
        assert_eq!(a, b, "{kind}");
    }
    let q = query(&[&file, "--motion", "push", "--phi", "190", "--delta", "45"]);
    assert_eq!(q["guaranteed"], false, "{q}");
    assert_eq!(q["avoided_edges"], json!([{"edge": 2, "input": [1, 2]}]));
    let r = run(&["plan", &file, "--out", s(&dir.path().join("p"))]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("  untouchable: e2 (input 1-2); no move below lies a finger flat on it"),
        "{}",
        r.stdout
    );
    let d = read_json(&dir.path().join("p/triangle-squeeze-grasp.json"));
    assert_eq!(d["avoided_edges"], json!([{"edge": 2, "input": [1, 2]}]));
    // An empty list or null is no untouchable edge.
    for extra in [r#""avoid_edges": []"#, r#""avoid_edges": null"#] {
        let file = triangle_with(dir.path(), extra);
        let r = run(&["diagram", "push-stability", &file]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        assert_eq!(r.stdout, run(&["diagram", "push-stability", &tri]).stdout);
    }
}

#[test]
fn flags_add_to_the_part_files_edges() {
    let dir = tempfile::tempdir().unwrap();
    let file = triangle_with(dir.path(), r#""avoid_edges": [3]"#);
    let out = dir.path().join("out.json");
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        &file,
        "--avoid-edge",
        "2",
        "--avoid-edge",
        "3",
        "--json",
        s(&out),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(
        read_json(&out)["avoided_edges"],
        json!([{"edge": 2, "input": [1, 2]}, {"edge": 3, "input": [2, 0]}])
    );
    let q = query(&[
        &file,
        "--motion",
        "offset2",
        "--phi",
        "190",
        "--delta",
        "45",
        "--avoid-edge",
        "2",
    ]);
    assert_eq!(
        q["avoided_edges"],
        json!([{"edge": 2, "input": [1, 2]}, {"edge": 3, "input": [2, 0]}])
    );
    let r = run(&[
        "plan",
        &file,
        "--out",
        s(&dir.path().join("p")),
        "--avoid-edge",
        "e2",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("  untouchable: e2 (input 1-2), e3 (input 2-0); no move below lies a finger flat on them"), "{}", r.stdout);
    // The file's e3 and the flag's e1 together leave the triangle no grasp (e1 holds them all).
    let r = run(&[
        "plan",
        &file,
        "--out",
        s(&dir.path().join("p")),
        "--avoid-edge",
        "1",
    ]);
    assert!(r.stdout.contains(
        "  recommended: none (no grasp type has a guaranteed move avoiding e1 (input 0-1), e3 (input 2-0))"
    ), "{}", r.stdout);
}

#[test]
fn bad_avoid_edges_in_the_file_name_the_field_and_write_nothing() {
    for (extra, expect) in [
        (
            r#""avoid_edges": [1, 4]"#,
            r#"field "avoid_edges[1]": the part has no edge e4: its edges are e1 to e3"#,
        ),
        (
            r#""avoid_edges": [0]"#,
            r#"field "avoid_edges[0]": expected an edge number K >= 1"#,
        ),
        (
            r#""avoid_edges": [2, "e3"]"#,
            r#"field "avoid_edges[1]": expected an edge number K >= 1 (the paper's e1..en, as the outputs name edges: e1 the longest, counter-clockwise), found the string "e3""#,
        ),
        (
            r#""avoid_edges": 2"#,
            r#"field "avoid_edges": expected a list of edge numbers such as [1, 3]"#,
        ),
        (
            r#""avoid_edges": [1, 1e999]"#,
            r#"field "avoid_edges[1]": line 6, column "#,
        ),
        (
            r#""avoid_edge": [1]"#,
            r#"field "avoid_edge": unknown field (did you mean "avoid_edges"?)"#,
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let file = triangle_with(dir.path(), extra);
        let prefix = format!("error: {file}: ");
        let svg = dir.path().join("out.svg");
        let outdir = dir.path().join("out");
        for r in [
            run(&["diagram", "squeeze-grasp", &file, "--svg", s(&svg)]),
            run(&[
                "query", &file, "--motion", "push", "--phi", "10", "--delta", "90",
            ]),
            run(&["plan", &file, "--out", s(&outdir)]),
        ] {
            assert_eq!(r.code, 2, "{extra}: {}", r.stderr);
            assert!(r.stdout.is_empty(), "{extra}: {}", r.stdout);
            assert_eq!(r.stderr.lines().count(), 1, "{extra}: {}", r.stderr);
            assert!(r.stderr.starts_with(&prefix), "{extra}: {}", r.stderr);
            assert!(r.stderr.contains(expect), "{extra}: {}", r.stderr);
        }
        assert_eq!(
            listing(dir.path()),
            ["tri.json"],
            "{extra}: nothing written"
        );
    }
}

#[test]
fn bad_avoid_edge_flags_for_diagram_and_query_name_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let svg = dir.path().join("out.svg");
    for (k, expect) in [
        (
            "4",
            format!("error: --avoid-edge 4: {tri} has no edge e4: its edges are e1 to e3 (numbered as in the outputs: e1 the longest, counter-clockwise)"),
        ),
        ("0", "error: --avoid-edge 0: expected an edge number K >= 1".into()),
        ("e", "error: --avoid-edge e: expected an edge number K >= 1".into()),
        ("-2", "error: --avoid-edge -2: expected an edge number K >= 1".into()),
    ] {
        for r in [
            run(&["diagram", "push-grasp", &tri, "--svg", s(&svg), "--avoid-edge", k]),
            run(&[
                "query", &tri, "--motion", "squeeze", "--phi", "0", "--delta", "90",
                "--avoid-edge", k,
            ]),
        ] {
            assert_eq!(r.code, 2, "{k}: {}", r.stderr);
            assert!(r.stdout.is_empty(), "{k}: {}", r.stdout);
            assert!(r.stderr.starts_with(&expect), "{k}: {}", r.stderr);
        }
        assert!(listing(dir.path()).is_empty(), "{k}: nothing written");
    }
    // The range is the part's: the square has an e4.
    let r = run(&[
        "diagram",
        "push-stability",
        &example("square"),
        "--avoid-edge",
        "4",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn simulate_warns_that_it_ignores_the_files_edges() {
    let dir = tempfile::tempdir().unwrap();
    let file = triangle_with(dir.path(), r#""avoid_edges": [2]"#);
    let r = run(&[
        "simulate", &file, "--motion", "push", "--phi", "190", "--delta", "45",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.contains(&format!(
            "warning: {file}: this command has no untouchable edges; ignoring the file's avoid_edges"
        )),
        "{}",
        r.stderr
    );
}
