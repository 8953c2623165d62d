//! End-to-end tests of `suregrasp batch`: the results are `plan`'s part by part and in input
//! order whatever the number of threads; bad parts are error lines with their line numbers and
//! `plan`'s messages, and the batch goes on; `--resume` after a torn file or a killed run gives
//! the file an uninterrupted run gives; bad command lines exit 2 and write nothing.

use serde_json::Value;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

mod common;
use common::*;

/// A small deterministic generator (xorshift64*), so the tests need no random crate.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random convex part file (as a JSON object): `n` points on an ellipse at random angles,
/// a random friction coefficient, sometimes a COF off the centroid.
fn random_part(rng: &mut Rng, name: &str, n: usize) -> Value {
    let mut angles: Vec<f64> = (0..n).map(|_| rng.next() * std::f64::consts::TAU).collect();
    angles.sort_by(f64::total_cmp);
    let (a, b) = (1.0 + 3.0 * rng.next(), 0.5 + 2.0 * rng.next());
    let vertices: Vec<[f64; 2]> = angles.iter().map(|t| [a * t.cos(), b * t.sin()]).collect();
    let mu = ((0.05 + 0.75 * rng.next()) * 100.0).round() / 100.0;
    let mut part = serde_json::json!({"name": name, "vertices": vertices, "mu": mu});
    if rng.next() < 0.3 {
        // A COF off the centroid, strictly inside: the vertices' mean moved a tenth of the
        // way to the first vertex.
        let (cx, cy) = vertices.iter().fold((0.0, 0.0), |(x, y), v| {
            (x + v[0] / n as f64, y + v[1] / n as f64)
        });
        let v0 = vertices[0];
        part["cof"] = serde_json::json!([0.9 * cx + 0.1 * v0[0], 0.9 * cy + 0.1 * v0[1]]);
    }
    part
}

/// A folder with the shipped parts and `random` random ones (3 to 10 vertices).
fn catalogue(dir: &Path, random: usize) -> Vec<PathBuf> {
    fs::create_dir_all(dir).unwrap();
    for e in fs::read_dir(parts_dir()).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") {
            fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
        }
    }
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for i in 0..random {
        let n = 3 + i % 8;
        let part = random_part(&mut rng, &format!("random{i:03}"), n);
        fs::write(dir.join(format!("random{i:03}.json")), part.to_string()).unwrap();
    }
    let mut files: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
}

/// The JSON lines of a results file.
fn lines(path: &Path) -> Vec<Value> {
    fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect()
}

fn kind(v: &Value) -> &str {
    v["kind"].as_str().unwrap()
}

/// `plan PART --json` of one part with extra flags: its plan document.
fn plan_json(tmp: &Path, part: &Path, flags: &[&str]) -> Value {
    let out = tmp.join("plan-out");
    let json = tmp.join("plan.json");
    let mut args = vec!["plan", s(part), "--out", s(&out), "--json", s(&json)];
    args.extend_from_slice(flags);
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    serde_json::from_str(&fs::read_to_string(&json).unwrap()).unwrap()
}

fn batch(args: &[&str]) -> Run {
    let mut all = vec!["batch"];
    all.extend_from_slice(args);
    run(&all)
}

/// Each part's batch line holds what `plan` says of it: the same ranking (every grasp type's
/// candidates with their moves and margins) and the same recommended move.
fn check_against_plan(tmp: &Path, files: &[PathBuf], results: &Path, flags: &[&str]) {
    let got = lines(results);
    assert_eq!(kind(&got[0]), "batch-header");
    assert_eq!(kind(got.last().unwrap()), "batch-summary");
    let parts = &got[1..got.len() - 1];
    assert_eq!(parts.len(), files.len());
    let mut guaranteed = 0;
    for (i, (line, file)) in parts.iter().zip(files).enumerate() {
        assert_eq!(kind(line), "batch-result", "{line}");
        assert_eq!(line["index"], i as u64);
        // In input order: the folder's files by name.
        assert_eq!(
            line["source"]["file"]
                .as_str()
                .map(|f| Path::new(f).file_name()),
            Some(file.file_name()),
            "{line}"
        );
        let plan = plan_json(tmp, file, flags);
        assert_eq!(line["name"], plan["part"]["name"]);
        assert_eq!(line["ranking"], plan["ranking"], "{}", file.display());
        assert_eq!(
            line["recommended"],
            plan["recommended"],
            "{}",
            file.display()
        );
        assert_eq!(line["grasp_types"], plan["grasp_types"]);
        assert_eq!(line["avoided_edges"], plan["avoided_edges"]);
        assert_eq!(line.get("uncertainty"), plan.get("uncertainty"));
        assert_eq!(line.get("cof_region"), plan.get("cof_region"));
        guaranteed += usize::from(!plan["recommended"].is_null());
    }
    let summary = got.last().unwrap();
    assert_eq!(summary["parts"], files.len());
    assert_eq!(summary["planned"], files.len());
    assert_eq!(summary["failed"], 0);
    assert_eq!(summary["no_guaranteed_grasp"], files.len() - guaranteed);
}

#[test]
fn results_are_plans_part_by_part_in_input_order_with_one_or_two_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let files = catalogue(&tmp.path().join("parts"), 24);
    let folder = tmp.path().join("parts");
    let mut texts = Vec::new();
    for jobs in ["1", "2"] {
        let out = tmp.path().join(format!("results-{jobs}.jsonl"));
        let r = batch(&[s(&folder), "--out", s(&out), "--jobs", jobs, "--no-timings"]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        assert!(
            r.stderr.contains(&format!("{} parts", files.len())),
            "{}",
            r.stderr
        );
        texts.push(fs::read_to_string(&out).unwrap());
    }
    assert_eq!(texts[0], texts[1], "the threads change nothing");
    check_against_plan(tmp.path(), &files, &tmp.path().join("results-2.jsonl"), &[]);
}

#[test]
fn results_under_uncertainty_and_a_cof_region_are_plans_part_by_part() {
    let tmp = tempfile::tempdir().unwrap();
    let files = catalogue(&tmp.path().join("parts"), 6);
    // The paper's Figure 3 uncertainty, and a COF known to a small disk.
    for flags in [
        &[
            "--mu-min",
            "0.15",
            "--mu-max",
            "0.35",
            "--u-ori",
            "50",
            "--u-phi",
            "5",
            "--u-delta",
            "5",
        ][..],
        &["--cof-radius", "0.02", "--u-phi", "2", "--avoid-edge", "e1"][..],
    ] {
        let out = tmp.path().join("results.jsonl");
        let mut args = vec![
            s(&tmp.path().join("parts")).to_string(),
            "--out".into(),
            s(&out).to_string(),
            "--jobs".into(),
            "2".into(),
            "--force".into(),
        ];
        args.extend(flags.iter().map(|f| f.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let r = batch(&args);
        assert_eq!(r.code, 0, "{}", r.stderr);
        check_against_plan(tmp.path(), &files, &out, flags);
        // Timings are there unless --no-timings.
        let got = lines(&out);
        assert!(got[1]["timings"]["plan_us"].is_u64(), "{}", got[1]);
        assert!(got.last().unwrap()["time_s"].is_f64());
    }
}

#[test]
fn a_jsonl_file_gives_the_plans_of_the_same_parts_in_a_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let files = catalogue(&tmp.path().join("parts"), 10);
    let jsonl: String = files
        .iter()
        .map(|f| {
            let v: Value = serde_json::from_str(&fs::read_to_string(f).unwrap()).unwrap();
            format!("{v}\n")
        })
        .collect();
    fs::write(tmp.path().join("parts.jsonl"), jsonl).unwrap();
    let (a, b) = (tmp.path().join("a.jsonl"), tmp.path().join("b.jsonl"));
    let folder = tmp.path().join("parts");
    assert_eq!(batch(&[s(&folder), "--out", s(&a), "--no-timings"]).code, 0);
    let r = batch(&[
        s(&tmp.path().join("parts.jsonl")),
        "--out",
        s(&b),
        "--no-timings",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let (a, b) = (lines(&a), lines(&b));
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(&b).enumerate().skip(1) {
        if kind(x) == "batch-summary" {
            assert_eq!(x, y);
            continue;
        }
        assert_eq!(y["source"]["line"], i as u64, "one part a line, 1-based");
        for k in ["name", "ranking", "recommended", "grasp_types"] {
            assert_eq!(x[k], y[k], "{k} of line {i}");
        }
    }
}

#[test]
fn bad_lines_are_reported_with_their_line_numbers_and_plans_message_and_the_batch_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let good = r#"{"vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [2.6, 1.0], "mu": 0.25}"#;
    let bad = [
        r#"{"vertices": [[0, 0], [1, 0]], "mu": 0.3}"#,
        r#"{"vertices": [[0, 0], [4, 0], [4, 1], [0, 1]], "mu": -1}"#,
        r#"{"vertices": [[0, 0], [4, 0], [4, 1], [0, 1]], "mu": 0.3, "colour": 1}"#,
        r#"{"vertices": [[0, 0], [4, 0], [4, 1], [0, 1]], "mu": 0.3"#,
        r#"{"vertices": [[0, 0], [4, 0], [4, 1], [0, 1]], "mu": 0.3, "cof": [9, 9]}"#,
        "[1, 2, 3]",
    ];
    // Line numbers: good, bad0, blank, good, bad1.. bad5, good.
    let mut text = format!("{good}\n{}\n\n{good}\n", bad[0]);
    for b in &bad[1..] {
        text.push_str(b);
        text.push('\n');
    }
    text.push_str(good); // (no final newline)
    let input = tmp.path().join("mixed.jsonl");
    fs::write(&input, &text).unwrap();
    let out = tmp.path().join("r.jsonl");
    let r = batch(&[s(&input), "--out", s(&out), "--no-timings", "--jobs", "2"]);
    assert_eq!(r.code, 1, "some parts failed: exit 1 ({})", r.stderr);
    assert!(r.stderr.contains("3 planned"), "{}", r.stderr);
    assert!(r.stderr.contains("6 failed"), "{}", r.stderr);
    let got = lines(&out);
    let parts = &got[1..got.len() - 1];
    let expect_lines = [1u64, 2, 4, 5, 6, 7, 8, 9, 10];
    assert_eq!(parts.len(), expect_lines.len());
    let mut bad_texts = bad.iter();
    for (i, (line, n)) in parts.iter().zip(expect_lines).enumerate() {
        assert_eq!(line["index"], i as u64);
        assert_eq!(line["source"]["line"], n, "{line}");
        if [1, 4, 10].contains(&n) {
            assert_eq!(kind(line), "batch-result", "{line}");
            assert_eq!(line["name"], format!("mixed-{n}"), "default name");
            continue;
        }
        assert_eq!(kind(line), "batch-error", "{line}");
        // The message `plan` prints for the same text in a file (after "error: "), with the
        // file named as INPUT:LINE.
        let part = tmp.path().join("one.json");
        fs::write(&part, bad_texts.next().unwrap()).unwrap();
        let p = run(&["plan", s(&part), "--out", s(&tmp.path().join("o"))]);
        assert_eq!(p.code, 2, "{}", p.stderr);
        let expected = p
            .stderr
            .trim_end()
            .strip_prefix("error: ")
            .unwrap()
            .replace(
                &part.display().to_string(),
                &format!("{}:{n}", input.display()),
            );
        assert_eq!(line["message"], expected.as_str());
        let field = line["field"].as_str();
        match n {
            2 => assert_eq!(field, Some("vertices")),
            5 => assert_eq!(field, Some("mu")),
            6 => assert_eq!(field, Some("colour")),
            8 => assert_eq!(field, Some("cof")),
            _ => assert_eq!(field, None, "{line}"),
        }
    }
    let summary = got.last().unwrap();
    assert_eq!(
        (
            &summary["parts"],
            &summary["planned"],
            &summary["failed"],
            &summary["no_guaranteed_grasp"]
        ),
        (&9.into(), &3.into(), &6.into(), &0.into())
    );
}

/// An uncut run's file, for the resume tests: `n` random 10-gons (and a bad line) in JSONL.
fn jsonl_input(dir: &Path, n: usize) -> PathBuf {
    let mut rng = Rng(42);
    let mut text = String::new();
    for i in 0..n {
        if i == 7 {
            text.push_str("{\"vertices\": 3}\n");
        }
        text.push_str(&random_part(&mut rng, &format!("p{i}"), 10).to_string());
        text.push('\n');
    }
    let path = dir.join("parts.jsonl");
    fs::write(&path, text).unwrap();
    path
}

#[test]
fn resume_after_a_torn_file_gives_the_file_of_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let input = jsonl_input(tmp.path(), 40);
    let whole = tmp.path().join("whole.jsonl");
    let r = batch(&[s(&input), "--out", s(&whole), "--no-timings"]);
    assert_eq!(r.code, 1, "one bad line: {}", r.stderr);
    let full = fs::read(&whole).unwrap();
    let ends: Vec<usize> = full
        .iter()
        .enumerate()
        .filter(|(_, &b)| b == b'\n')
        .map(|(i, _)| i + 1)
        .collect();
    // Cut inside the header, exactly after it, inside and at the end of part lines, inside
    // the summary, and the whole file (resuming a finished batch changes nothing).
    let mut cuts = vec![0, ends[0] / 2, ends[0], ends[0] + 5, ends[3], ends[3] + 1];
    cuts.extend([
        ends[20] - 1,
        ends[ends.len() - 2],
        full.len() - 3,
        full.len(),
    ]);
    for (jobs, cut) in cuts.into_iter().enumerate() {
        let part = tmp.path().join("part.jsonl");
        fs::write(&part, &full[..cut]).unwrap();
        let jobs = (1 + jobs % 2).to_string();
        let r = batch(&[
            s(&input),
            "--out",
            s(&part),
            "--no-timings",
            "--resume",
            "--jobs",
            &jobs,
        ]);
        assert_eq!(r.code, 1, "{}", r.stderr);
        assert!(
            fs::read(&part).unwrap() == full,
            "resumed after cutting at byte {cut}: a different file"
        );
    }
}

#[test]
fn resume_with_timings_differs_from_an_uninterrupted_run_only_in_the_timings() {
    let tmp = tempfile::tempdir().unwrap();
    let input = jsonl_input(tmp.path(), 20);
    let whole = tmp.path().join("whole.jsonl");
    batch(&[s(&input), "--out", s(&whole)]);
    let full = fs::read_to_string(&whole).unwrap();
    let cut = full.match_indices('\n').nth(9).unwrap().0 + 40;
    let part = tmp.path().join("part.jsonl");
    fs::write(&part, &full[..cut]).unwrap();
    batch(&[s(&input), "--out", s(&part), "--resume"]);
    let strip = |p: &Path| -> Vec<Value> {
        lines(p)
            .into_iter()
            .map(|mut v| {
                let o = v.as_object_mut().unwrap();
                o.remove("timings");
                o.remove("time_s");
                v
            })
            .collect()
    };
    let (a, b) = (strip(&whole), strip(&part));
    assert_eq!(a, b);
    assert!(lines(&part)[1]["timings"]["read_us"].is_u64());
}

#[test]
fn resume_after_a_killed_run_gives_the_file_of_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let input = jsonl_input(tmp.path(), 3000);
    let whole = tmp.path().join("whole.jsonl");
    assert_eq!(
        batch(&[s(&input), "--out", s(&whole), "--no-timings"]).code,
        1
    );
    let full = fs::read(&whole).unwrap();
    let header = full.iter().position(|&b| b == b'\n').unwrap() + 1;
    let killed = tmp.path().join("killed.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_suregrasp"))
        .args([
            "batch",
            s(&input),
            "--out",
            s(&killed),
            "--no-timings",
            "--jobs",
            "1",
        ])
        .spawn()
        .unwrap();
    // Kill it once some parts are written, before it is done.
    let start = Instant::now();
    while fs::metadata(&killed).map_or(0, |m| m.len()) <= header as u64 {
        assert!(start.elapsed() < Duration::from_secs(60), "no progress");
        std::thread::sleep(Duration::from_millis(1));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let partial = fs::read(&killed).unwrap();
    assert!(partial.len() < full.len(), "killed before the end");
    assert_eq!(
        &full[..partial.len()],
        &partial[..],
        "a prefix of the whole"
    );
    let r = batch(&[s(&input), "--out", s(&killed), "--no-timings", "--resume"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stderr.contains("already in"), "{}", r.stderr);
    assert!(fs::read(&killed).unwrap() == full, "a different file");
}

#[test]
fn resume_refuses_other_flags_another_input_and_a_changed_file() {
    let tmp = tempfile::tempdir().unwrap();
    let input = jsonl_input(tmp.path(), 12);
    let out = tmp.path().join("r.jsonl");
    batch(&[s(&input), "--out", s(&out), "--no-timings"]);
    let full = fs::read_to_string(&out).unwrap();
    let cut: String = full.lines().take(5).map(|l| format!("{l}\n")).collect();
    fs::write(&out, &cut).unwrap();
    let r = batch(&[
        s(&input),
        "--out",
        s(&out),
        "--no-timings",
        "--resume",
        "--u-phi",
        "3",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("other flags"), "{}", r.stderr);
    // A changed input (fewer parts than done).
    let short = tmp.path().join("short.jsonl");
    fs::write(
        &short,
        fs::read_to_string(&input).unwrap().lines().next().unwrap(),
    )
    .unwrap();
    let r = batch(&[s(&short), "--out", s(&out), "--no-timings", "--resume"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    // A line that is not a batch line in the middle.
    let mut broken: Vec<&str> = cut.lines().collect();
    broken[2] = "{\"kind\": \"something\"}";
    fs::write(&out, broken.join("\n") + "\n").unwrap();
    let r = batch(&[s(&input), "--out", s(&out), "--no-timings", "--resume"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("line 3"), "{}", r.stderr);
    // Every refusal left the file as it was.
    assert_eq!(fs::read_to_string(&out).unwrap(), broken.join("\n") + "\n");
}

#[test]
fn bad_command_lines_exit_2_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let input = jsonl_input(tmp.path(), 2);
    let out = tmp.path().join("r.jsonl");
    let o = s(&out);
    let i = s(&input);
    let missing = tmp.path().join("missing.jsonl");
    let folder = tmp.path().join("folder");
    fs::create_dir(&folder).unwrap();
    let nowhere = tmp.path().join("no/such/dir/r.jsonl");
    let triangle = example("triangle");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--out", o], "INPUT"),
        (vec![s(&missing), "--out", o], "no such file or folder"),
        (vec![i], "--out"),
        (vec![i, "--out", s(&folder)], "a directory"),
        (vec![i, "--out", s(&nowhere)], "--out"),
        (vec![i, "--out", i], "INPUT"),
        (vec![i, "--out", o, "--jobs", "0"], "--jobs"),
        (vec![i, "--out", o, "--jobs", "two"], "--jobs"),
        (vec![i, "--out", o, "--mu", "-1"], "--mu"),
        (vec![i, "--out", o, "--cof-radius", "-0.5"], "--cof-radius"),
        (vec![i, "--out", o, "--avoid-edge", "x"], "--avoid-edge"),
        (vec![i, "--out", o, "--resume", "--force"], "--force"),
        (vec![&triangle, "--out", o], "one part file"),
    ];
    for (args, says) in cases {
        let r = batch(&args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains(says),
            "{args:?}: {says:?} not in {}",
            r.stderr
        );
        assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
        assert!(!out.exists(), "{args:?} wrote {o}");
    }
    // An existing RESULTS is kept unless --resume or --force.
    fs::write(&out, "precious\n").unwrap();
    let r = batch(&[i, "--out", o]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("--resume") && r.stderr.contains("--force"));
    assert_eq!(fs::read_to_string(&out).unwrap(), "precious\n");
    let r = batch(&[i, "--out", o, "--resume"]);
    assert_eq!(r.code, 2, "not a results file: {}", r.stderr);
    assert_eq!(fs::read_to_string(&out).unwrap(), "precious\n");
    let r = batch(&[i, "--out", o, "--force"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(kind(&lines(&out)[0]), "batch-header");
}
