//! End-to-end tests of honest input errors: numbers too large or too small to compute with,
//! lost precision, a default COF the outline is to blame for, self-crossing outlines, a
//! byte-order mark, negative numbers in every form and phi values beyond exact reduction.

use serde_json::Value;
use std::fs;
use std::path::Path;

mod common;
use common::*;

/// Write `text` as `NAME.json` in a fresh folder; run `plan` (into a folder there), `diagram`
/// (both outputs) and `query` on it; check each exits 2 with one message that starts with
/// `error: FILE: field "FIELD": ` and contains every `expect`, and that nothing was written.
fn assert_bad(name: &str, text: &str, field: &str, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(format!("{name}.json"));
    fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let prefix = format!("error: {}: field \"{field}\": ", file.display());
    for args in [
        vec!["plan", s(&file), "--out", s(&out)],
        vec![
            "diagram",
            "push-stability",
            s(&file),
            "--svg",
            s(&out),
            "--json",
            s(&dir.path().join("d.json")),
        ],
        vec![
            "query",
            s(&file),
            "--motion",
            "push",
            "--phi",
            "10",
            "--delta",
            "90",
        ],
    ] {
        let r = run(&args);
        assert_eq!(r.code, 2, "{name} {}: {}", args[0], r.stderr);
        assert_eq!(r.stderr.lines().count(), 1, "{name}: {}", r.stderr);
        assert!(r.stderr.starts_with(&prefix), "{name}: {}", r.stderr);
        for e in expect {
            assert!(r.stderr.contains(e), "{name}: {e:?} not in {}", r.stderr);
        }
        assert!(r.stdout.is_empty(), "{name}: {}", r.stdout);
    }
    assert_eq!(listing(dir.path()), [format!("{name}.json")], "{name}");
}

/// Run `diagram push-stability FILE --json` on `text`; the JSON and stderr.
fn accepted(dir: &Path, name: &str, text: &[u8]) -> (Value, String) {
    let file = dir.join(format!("{name}.json"));
    fs::write(&file, text).unwrap();
    let json = dir.join(format!("{name}-out.json"));
    let r = run(&["diagram", "push-stability", s(&file), "--json", s(&json)]);
    assert_eq!(r.code, 0, "{name}: {}", r.stderr);
    let v = serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap();
    (v, r.stderr)
}

#[test]
fn coordinates_too_large_to_compute_with_are_named_as_such() {
    // Both said something else before: "zero area" and "at least 3 distinct points, found 1".
    assert_bad(
        "overflow",
        r#"{"vertices": [[0, 0], [1e308, 0], [3e307, 2.5e307]], "mu": 0.25}"#,
        "vertices[1]",
        &[
            "vertex 1 (1e308, 0) is too large to compute with",
            "within +-1e100",
            "overflow",
        ],
    );
    assert_bad(
        "overflow2",
        r#"{"vertices": [[-1e308, -1e308], [1e308, -1e308], [0, 1e308]], "mu": 0.25}"#,
        "vertices[0]",
        &["vertex 0 (-1e308, -1e308) is too large to compute with"],
    );
    // Just inside the limit is fine.
    let dir = tempfile::tempdir().unwrap();
    let (v, _) = accepted(
        dir.path(),
        "big",
        br#"{"vertices": [[0, 0], [1e100, 0], [3e99, 2.5e99]], "mu": 0.25}"#,
    );
    assert_eq!(v["part"]["vertices"].as_array().unwrap().len(), 3);
}

#[test]
fn outlines_too_small_to_compute_with_are_named_as_such() {
    assert_bad(
        "underflow",
        r#"{"vertices": [[0, 0], [1e-200, 0], [3e-201, 2.5e-201]], "mu": 0.25}"#,
        "vertices",
        &["the outline is too small to compute with", "underflow"],
    );
    let dir = tempfile::tempdir().unwrap();
    accepted(
        dir.path(),
        "small",
        br#"{"vertices": [[0, 0], [1e-90, 0], [3e-91, 2.5e-91]], "mu": 0.25}"#,
    );
}

#[test]
fn coordinates_large_for_the_parts_size_warn_or_say_the_shape_is_lost() {
    // A 1 mm part at x = 1e12 mm keeps about 4 significant digits: accepted, with a warning.
    let dir = tempfile::tempdir().unwrap();
    let (_, stderr) = accepted(
        dir.path(),
        "far",
        br#"{"vertices": [[1e12, 0], [1.000000000001e12, 0], [1e12, 1]], "mu": 0.25}"#,
    );
    let file = dir.path().join("far.json");
    assert!(
        stderr.starts_with(&format!(
            "warning: {}: the coordinates reach 1.000000000001e12 for an outline 1.4142135623730951 across: a 64-bit float keeps only about 3.8 significant digits",
            file.display()
        )),
        "{stderr}"
    );
    assert!(stderr.contains("subtract a reference point"), "{stderr}");
    // The same part near the origin: no warning.
    let (_, stderr) = accepted(
        dir.path(),
        "near",
        br#"{"vertices": [[0, 0], [1, 0], [0, 1]], "mu": 0.25}"#,
    );
    assert!(stderr.is_empty(), "{stderr}");
    // At 1e17, 1e17 + 1 is 1e17: two points become one, and the message says why.
    assert_bad(
        "merged",
        r#"{"vertices": [[1e17, 0], [100000000000000001, 0], [1e17, 1]], "mu": 0.25}"#,
        "vertices",
        &[
            "keeps only about 0.",
            "too few to compute with (needs at least 3 distinct points, found 2)",
        ],
    );
    // At 1e16 its centroid rounds onto an edge: the message says why.
    assert_bad(
        "lost",
        r#"{"vertices": [[1e16, 0], [1e16, 1], [1.0000000000000002e16, 0.5]], "mu": 0.25}"#,
        "vertices",
        &[
            "at coordinates up to 1.0000000000000002e16 a 64-bit float keeps only about 0.",
            "too few to compute with (no \"cof\" was given, and the default, the area centroid (1e16, 0.5), lies on the boundary",
        ],
    );
}

#[test]
fn a_default_cof_on_the_boundary_is_blamed_on_the_outline() {
    // No "cof": the area centroid of a sliver lies on its long edge.
    assert_bad(
        "sliver",
        r#"{"vertices": [[0, 0], [1, 0], [0.5, 1e-10]], "mu": 0.25}"#,
        "vertices",
        &[
            "no \"cof\" was given, and the default, the area centroid (0.5, 3.3333333333333335e-11), lies on the boundary",
            "the outline is too thin",
        ],
    );
    // A COF the user wrote on the boundary is the COF's fault.
    assert_bad(
        "given",
        r#"{"vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [5, 0], "mu": 0.25}"#,
        "cof",
        &["the COF (5, 0) lies on the boundary"],
    );
}

#[test]
fn a_self_crossing_outline_warns_and_uses_its_hull() {
    let dir = tempfile::tempdir().unwrap();
    // A bow tie (a quadrilateral typed in the wrong order) with uneven loops. Its hull is
    // used; the default COF stays what it was, the centroid of the signed area (1.67, 0.67),
    // and the warning says so.
    let (v, stderr) = accepted(
        dir.path(),
        "bowtie",
        br#"{"vertices": [[0, 0], [4, 0], [0, 3], [1, 3]], "mu": 0.25}"#,
    );
    let file = dir.path().join("bowtie.json");
    assert_eq!(
        stderr.trim_end(),
        format!(
            "warning: {}: the outline crosses itself (input edges 1-2 and 3-0 meet): using its convex hull (fingers of infinite extent only touch the hull); the default COF, the centroid of the outline's signed area, is (1.6666666666666667, 0.6666666666666666), which weighs its loops against each other: give \"cof\" if the part's weight lies elsewhere",
            file.display()
        )
    );
    assert_eq!(
        v["part"]["vertices"].as_array().unwrap().len(),
        4,
        "the hull"
    );
    let cof = v["part"]["cof"].as_array().unwrap();
    assert!(
        (cof[0].as_f64().unwrap() - 5.0 / 3.0).abs() < 1e-12,
        "{cof:?}"
    );
    assert!(
        (cof[1].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-12,
        "{cof:?}"
    );
    // When that centroid falls outside the hull, the error blames the crossing outline.
    assert_bad(
        "bowtie_out",
        r#"{"vertices": [[0, 0], [4, 0], [0, 2], [3, 2]], "mu": 0.25}"#,
        "vertices",
        &["no \"cof\" was given, and the default, the area centroid (2.3333333333333335, -1.3333333333333333), falls outside the convex hull: the outline crosses itself (input edges 1-2 and 3-0 meet)"],
    );
    // A simple non-convex outline (an L) does not cross itself: only the hull warning.
    let (_, stderr) = accepted(
        dir.path(),
        "ell",
        br#"{"vertices": [[0, 0], [4, 0], [4, 1], [1, 1], [1, 3], [0, 3]], "mu": 0.25}"#,
    );
    assert!(!stderr.contains("crosses itself"), "{stderr}");
    assert!(stderr.contains("not convex"), "{stderr}");
    // Touching counts as crossing: a figure eight through one repeated point.
    let (_, stderr) = accepted(
        dir.path(),
        "eight",
        br#"{"vertices": [[0, 0], [2, 1], [4, 0], [4, 2], [2, 1], [0, 2]], "mu": 0.25, "cof": [1, 1]}"#,
    );
    assert!(stderr.contains("crosses itself"), "{stderr}");
    assert!(!stderr.contains("default COF"), "{stderr}");
}

#[test]
fn a_utf8_byte_order_mark_is_accepted() {
    let dir = tempfile::tempdir().unwrap();
    let body = r#"{"vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [2.6, 1.0], "mu": 0.25}"#;
    let (plain, _) = accepted(dir.path(), "plain", body.as_bytes());
    let mut with_bom = b"\xef\xbb\xbf".to_vec();
    with_bom.extend_from_slice(body.as_bytes());
    let (bom, stderr) = accepted(dir.path(), "bom", &with_bom);
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(plain["regions"], bom["regions"]);
    // UTF-16 is named as such.
    let file = dir.path().join("utf16.json");
    let utf16: Vec<u8> = [0xff, 0xfe]
        .into_iter()
        .chain(body.encode_utf16().flat_map(|u| u.to_le_bytes()))
        .collect();
    fs::write(&file, utf16).unwrap();
    let r = run(&["diagram", "push-stability", s(&file)]);
    assert_eq!(r.code, 2);
    assert_eq!(
        r.stderr.trim_end(),
        format!(
            "error: {}: cannot read the part file: the file is UTF-16 (it starts with a UTF-16 byte-order mark); save it as UTF-8",
            file.display()
        )
    );
    // A syntax error after the mark still gives its line and column.
    let file = dir.path().join("bad.json");
    fs::write(&file, b"\xef\xbb\xbf{\"vertices\" [[0, 0]]}").unwrap();
    let r = run(&["diagram", "push-stability", s(&file)]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("line 1, column 13: expected `:`"),
        "{}",
        r.stderr
    );
}

fn query(args: &[&str]) -> Value {
    let tri = example("triangle");
    let mut all = vec!["query", tri.as_str(), "--motion", "push"];
    all.extend_from_slice(args);
    let r = run(&all);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn negative_numbers_parse_in_every_form() {
    let reference = query(&["--phi", "359.5", "--delta", "90"]);
    for phi in [
        &["--phi", "-.5"][..],
        &["--phi=-0.5"],
        &["--phi", "-0.5"],
        &["--phi", "-5e-1"],
    ] {
        let mut args = phi.to_vec();
        args.extend(["--delta", "90"]);
        let q = query(&args);
        assert_eq!(q["phi"], -0.5, "{phi:?}: the question as given");
        assert_eq!(q["outcome"], reference["outcome"], "{phi:?}");
        assert_eq!(q["margin_deg"], reference["margin_deg"], "{phi:?}");
    }
    let q = query(&["--phi", "10", "--delta", "-1e-3"]);
    assert_eq!(q["delta"], -0.001);
    assert_eq!(q["guaranteed"], false);
    // Every value flag takes them (a negative bound is then rejected by its own rule).
    let r = run(&[
        "diagram",
        "push-stability",
        &example("triangle"),
        "--u-phi",
        "-.5",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .starts_with("error: --u-phi: an uncertainty bound must be a finite number of degrees >= 0, got -0.5"),
        "{}",
        r.stderr
    );
}

#[test]
fn phi_is_reduced_exactly_and_huge_phi_is_refused() {
    let reference = query(&["--phi", "10.25", "--delta", "45"]);
    for phi in ["370.25", "-349.75", "720010.25", "-719989.75"] {
        let q = query(&["--phi", phi, "--delta", "45"]);
        assert_eq!(q["margin_deg"], reference["margin_deg"], "{phi}");
        assert_eq!(q["outcome"], reference["outcome"], "{phi}");
    }
    for phi in ["1e15", "-1000000.5"] {
        let r = run(&[
            "query",
            &example("triangle"),
            "--motion",
            "push",
            "--phi",
            phi,
            "--delta",
            "45",
        ]);
        assert_eq!(r.code, 2, "{phi}");
        assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
        assert!(
            r.stderr.starts_with("error: --phi: ") && r.stderr.contains("give phi modulo 360"),
            "{}",
            r.stderr
        );
    }
    let r = run(&[
        "query",
        &example("triangle"),
        "--motion",
        "push",
        "--phi",
        "1e15",
        "--delta",
        "45",
    ]);
    assert!(
        r.stderr.contains("floats near it are 0.125 degrees apart"),
        "{}",
        r.stderr
    );
}
