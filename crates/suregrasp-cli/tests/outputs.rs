//! End-to-end tests of where and how outputs are written: part names that are not plain file
//! names, destinations that are not regular files, links, unwritable folders, and sets of
//! files that are published whole or not at all (also when the process is killed).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

mod common;
use common::*;

const TRI: &str = r#""vertices": [[0, 0], [10, 0], [3, 2.5]], "mu": 0.25"#;

/// Every path under `dir`, relative, sorted (folders end with `/`), hidden ones included.
fn tree(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, at: &Path, out: &mut Vec<String>) {
        for e in fs::read_dir(at).unwrap() {
            let p = e.unwrap().path();
            let rel = p.strip_prefix(root).unwrap().to_string_lossy().into_owned();
            let meta = fs::symlink_metadata(&p).unwrap();
            if meta.is_dir() {
                out.push(format!("{rel}/"));
                walk(root, &p, out);
            } else {
                out.push(rel);
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, dir, &mut v);
    v.sort();
    v
}

/// The files of `dir` (not folders) with their contents.
fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                fs::read(&p).unwrap(),
            )
        })
        .collect()
}

fn assert_one_error(r: &Run, code: i32, starts: &str, has: &[&str]) {
    assert_eq!(r.code, code, "{}", r.stderr);
    assert_eq!(r.stderr.lines().count(), 1, "one message: {}", r.stderr);
    assert!(r.stderr.starts_with(starts), "{}", r.stderr);
    for h in has {
        assert!(r.stderr.contains(h), "{h:?} not in {}", r.stderr);
    }
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

#[test]
fn part_names_that_are_not_plain_file_names_are_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path().join("a").join("b");
    fs::create_dir_all(&work).unwrap();
    let abs = dir.path().join("abs").to_string_lossy().into_owned();
    let long = "x".repeat(300);
    for (name, why) in [
        ("../../escaped", "contains a path separator '/'"),
        ("sub/dir", "contains a path separator '/'"),
        (abs.as_str(), "contains a path separator '/'"),
        ("a\\u0000b", "contains a NUL character"),
        (long.as_str(), "the name has 300 characters"),
        ("..", "starts with \".\""),
        (".", "starts with \".\""),
        (".hidden", "starts with \".\""),
        ("-rf", "starts with \"-\""),
        ("two words", "contains a space"),
        ("tab\\there", "contains the control character '\\t'"),
    ] {
        let file = work.join("p.json");
        fs::write(&file, format!(r#"{{"name": "{name}", {TRI}}}"#)).unwrap();
        let out = work.join("out");
        let prefix = format!("error: {}: field \"name\": ", file.display());
        let r = run_in(Some(&work), &["plan", s(&file), "--out", s(&out)]);
        assert_one_error(
            &r,
            2,
            &prefix,
            &[why, "a part name is used in output file names"],
        );
        // Names are part of the file's validity: every command refuses them.
        let r = run(&[
            "query",
            s(&file),
            "--motion",
            "push",
            "--phi",
            "10",
            "--delta",
            "90",
        ]);
        assert_one_error(&r, 2, &prefix, &[why]);
        assert_eq!(tree(dir.path()), ["a/", "a/b/", "a/b/p.json"], "{name:?}");
    }
}

#[test]
fn a_default_name_from_an_odd_file_name_is_made_plain() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(".my part (v2).json");
    fs::write(&file, format!("{{{TRI}}}")).unwrap();
    let out = dir.path().join("out");
    let r = run(&["plan", s(&file), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let files = listing(&out);
    assert_eq!(files.len(), 12, "{files:?}");
    assert!(
        files.contains(&"_my_part__v2_-push-stability.svg".to_string()),
        "{files:?}"
    );
}

/// `--json PATH` for `plan` and `diagram`, with everything else in `dir`.
fn json_to(dir: &Path, path: &Path) -> [Run; 2] {
    let tri = example("triangle");
    [
        run(&[
            "plan",
            &tri,
            "--out",
            s(&dir.join("out")),
            "--json",
            s(path),
        ]),
        run(&["diagram", "push-stability", &tri, "--json", s(path)]),
    ]
}

#[cfg(unix)]
fn mkfifo(p: &Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo {}", p.display());
}

#[cfg(unix)]
#[test]
fn outputs_that_are_not_regular_files_are_refused_and_left_as_they_are() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo");
    mkfifo(&fifo);
    let folder = dir.path().join("folder");
    fs::create_dir(&folder).unwrap();
    // Our own full device (major 1, minor 7, as /dev/full): only root may make one.
    let full = dir.path().join("full");
    let have_full = Command::new("mknod")
        .args([s(&full), "c", "1", "7"])
        .status()
        .is_ok_and(|s| s.success());
    if !have_full {
        eprintln!("skipping the character-device case: mknod needs root");
    }
    let mut cases = vec![
        (
            fifo.clone(),
            "it is a FIFO (named pipe), not a regular file",
        ),
        (folder.clone(), "it is a directory, not a regular file"),
    ];
    if have_full {
        cases.push((full.clone(), "it is a character device, not a regular file"));
    }
    for (path, why) in &cases {
        for r in json_to(dir.path(), path) {
            assert_one_error(
                &r,
                1,
                &format!("error: cannot write {}: ", path.display()),
                &[why, "refusing to write to or replace it"],
            );
            assert!(r.stdout.is_empty(), "{}", r.stdout);
        }
    }
    assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    assert!(fs::symlink_metadata(&folder).unwrap().is_dir());
    if have_full {
        assert!(fs::symlink_metadata(&full)
            .unwrap()
            .file_type()
            .is_char_device());
    }
    // Nothing else: no diagram files, no plan files, no staging folders.
    let mut expect = vec!["fifo".to_string(), "folder/".to_string()];
    if have_full {
        expect.push("full".into());
    }
    expect.sort();
    assert_eq!(tree(dir.path()), expect);

    // The same inside --out: one FIFO among the twelve names refuses the whole set.
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let blocked = out.join("triangle-offset-grasp.json");
    mkfifo(&blocked);
    let r = run(&["plan", &example("triangle"), "--out", s(&out)]);
    assert_one_error(
        &r,
        1,
        &format!("error: cannot write {}: it is a FIFO", blocked.display()),
        &[],
    );
    assert_eq!(tree(&out), ["triangle-offset-grasp.json"]);
    assert!(fs::symlink_metadata(&blocked)
        .unwrap()
        .file_type()
        .is_fifo());
}

#[cfg(unix)]
#[test]
fn named_links_are_written_through_and_links_in_out_are_refused() {
    use std::os::unix::fs::symlink;
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    // --json LINK -> an existing file: the target gets the new contents, the link stays.
    let target = dir.path().join("target.json");
    fs::write(&target, "old").unwrap();
    let link = dir.path().join("link.json");
    symlink("target.json", &link).unwrap();
    let r = run(&["diagram", "push-stability", &tri, "--json", s(&link)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let v: serde_json::Value = serde_json::from_str(&fs::read_to_string(&target).unwrap()).unwrap();
    assert_eq!(v["kind"], "push-stability");
    // A link to a file not there yet: created through the link.
    let dangling = dir.path().join("dangling.json");
    symlink("made.json", &dangling).unwrap();
    let r = run(&["diagram", "push-stability", &tri, "--json", s(&dangling)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(dir.path().join("made.json").is_file());
    assert!(fs::symlink_metadata(&dangling)
        .unwrap()
        .file_type()
        .is_symlink());
    // A link to a folder: refused, naming the link's target.
    fs::create_dir(dir.path().join("d")).unwrap();
    let to_dir = dir.path().join("to-dir.json");
    symlink("d", &to_dir).unwrap();
    let r = run(&["diagram", "push-stability", &tri, "--json", s(&to_dir)]);
    assert_one_error(
        &r,
        1,
        &format!(
            "error: cannot write {}: it (the target of the link",
            to_dir.display()
        ),
        &["is a directory"],
    );
    assert!(listing(&dir.path().join("d")).is_empty());

    // In --out, where the names are derived from the part: a link is refused, whatever it
    // points at, and nothing of the set is written.
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let elsewhere = dir.path().join("elsewhere.svg");
    fs::write(&elsewhere, "keep me").unwrap();
    symlink(&elsewhere, out.join("triangle-push-grasp.svg")).unwrap();
    let r = run(&["plan", &tri, "--out", s(&out)]);
    assert_one_error(
        &r,
        1,
        &format!(
            "error: cannot write {}: it is a symbolic link",
            out.join("triangle-push-grasp.svg").display()
        ),
        &[],
    );
    assert_eq!(fs::read_to_string(&elsewhere).unwrap(), "keep me");
    assert_eq!(listing(&out), ["triangle-push-grasp.svg"]);
}

#[cfg(target_os = "linux")]
#[test]
fn an_unwritable_folder_is_a_write_failure_and_nothing_is_written() {
    // /proc refuses new files even to root.
    let r = run(&[
        "diagram",
        "push-stability",
        &example("triangle"),
        "--json",
        "/proc/suregrasp-test.json",
    ]);
    assert_one_error(
        &r,
        1,
        "error: cannot write /proc/suregrasp-test.json: cannot create a staging folder in /proc",
        &[],
    );
    assert!(!Path::new("/proc/suregrasp-test.json").exists());

    {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let ro = dir.path().join("ro");
        fs::create_dir(&ro).unwrap();
        fs::set_permissions(&ro, fs::Permissions::from_mode(0o555)).unwrap();
        // Root writes into a read-only folder anyway: the permission case tests nothing then.
        if fs::write(ro.join("probe"), "").is_ok() {
            eprintln!("skipping the read-only folder case: running as root, which ignores permission bits");
            let _ = fs::remove_file(ro.join("probe"));
        } else {
            let r = run(&["plan", &example("triangle"), "--out", s(&ro)]);
            assert_one_error(&r, 1, "error: cannot write ", &["staging folder"]);
            assert!(listing(&ro).is_empty());
        }
        fs::set_permissions(&ro, fs::Permissions::from_mode(0o755)).unwrap();
    }
}

#[test]
fn two_outputs_naming_one_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let clash = out.join("triangle-push-stability.json");
    let r = run(&[
        "plan",
        &example("triangle"),
        "--out",
        s(&out),
        "--json",
        s(&clash),
    ]);
    assert_one_error(&r, 1, "error: cannot write ", &["same file"]);
    assert!(listing(&out).is_empty());
}

/// A random convex `n`-gon's part file (points on an ellipse at sorted pseudo-random angles).
fn big_part(dir: &Path, n: usize) -> PathBuf {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut angles: Vec<f64> = (0..n)
        .map(|_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * std::f64::consts::TAU
        })
        .collect();
    angles.sort_by(f64::total_cmp);
    let pts: Vec<String> = angles
        .iter()
        .map(|a| format!("[{:.9}, {:.9}]", 30.0 * a.cos(), 20.0 * a.sin()))
        .collect();
    let file = dir.join("big.json");
    fs::write(
        &file,
        format!(
            r#"{{"name": "big", "vertices": [{}], "mu": 0.25}}"#,
            pts.join(", ")
        ),
    )
    .unwrap();
    file
}

#[cfg(unix)]
#[test]
fn a_plan_killed_at_any_moment_leaves_the_old_set_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let part = big_part(dir.path(), 1500);
    let plan = |out: &Path, mu: &str| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_suregrasp"));
        c.args(["plan", s(&part), "--out", s(out), "--mu", mu]);
        c
    };
    // The old set (mu 0.25) and, elsewhere, the new one (mu 0.4) the killed runs would write.
    let old_dir = dir.path().join("old");
    let new_dir = dir.path().join("new");
    assert!(plan(&old_dir, "0.25").output().unwrap().status.success());
    let t0 = Instant::now();
    assert!(plan(&new_dir, "0.4").output().unwrap().status.success());
    let full = t0.elapsed();
    let (old, new) = (contents(&old_dir), contents(&new_dir));
    assert_eq!(old.len(), 12);
    assert_eq!(
        old.keys().collect::<Vec<_>>(),
        new.keys().collect::<Vec<_>>()
    );
    assert!(old.iter().all(|(k, v)| new[k] != *v), "the sets differ");

    let (mut olds, mut news) = (0, 0);
    for k in 1..=12 {
        let out = dir.path().join(format!("run{k}"));
        fs::create_dir(&out).unwrap();
        for (name, bytes) in &old {
            fs::write(out.join(name), bytes).unwrap();
        }
        let mut child = plan(&out, "0.4")
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(full.mul_f64(k as f64 / 12.0));
        let _ = child.kill(); // SIGKILL
        let _ = child.wait();
        let now = contents(&out);
        assert_eq!(
            now.keys().collect::<Vec<_>>(),
            old.keys().collect::<Vec<_>>()
        );
        // Every file is the whole old one or the whole new one, never a part of either.
        let fresh: Vec<&String> = now.keys().filter(|n| now[*n] == new[*n]).collect();
        for (n, bytes) in &now {
            assert!(
                *bytes == old[n] || *bytes == new[n],
                "run {k}: {n} is neither"
            );
        }
        match fresh.len() {
            0 => olds += 1,
            12 => news += 1,
            // Killed between two renames (documented): the rest wait, complete, in staging.
            _ => {
                let staged: Vec<PathBuf> = fs::read_dir(&out)
                    .unwrap()
                    .map(|e| e.unwrap().path())
                    .filter(|p| p.is_dir())
                    .collect();
                assert_eq!(staged.len(), 1, "run {k}");
                for n in now.keys().filter(|n| now[*n] != new[*n]) {
                    assert_eq!(fs::read(staged[0].join(n)).unwrap(), new[n], "run {k}: {n}");
                }
            }
        }
    }
    eprintln!("killed runs: {olds} left the old set, {news} the new one (full run {full:?})");
    assert!(olds > 0, "some kills land before publishing");
}

#[cfg(unix)]
#[test]
fn a_plan_killed_while_writing_its_files_leaves_the_old_set() {
    // A file-size limit kills the process (SIGXFSZ) at the first file larger than it: here
    // the third of the set, after two smaller ones were written (a writer that put each file
    // in place as soon as it was written would have replaced those two).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let tri = example("triangle");
    let r = run(&["plan", &tri, "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let old = contents(&out);
    let reference = dir.path().join("reference");
    let r = run(&["plan", &tri, "--out", s(&reference), "--mu", "0.4"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let new = contents(&reference);
    // Written in this order: push-stability (svg, json), then seek-avoidance.
    let first_two = new["triangle-push-stability.svg"]
        .len()
        .max(new["triangle-push-stability.json"].len());
    let third = new["triangle-seek-avoidance.svg"].len();
    // `ulimit -f` counts 512-byte blocks in POSIX shells, 1024 in some: probe which.
    let probe = dir.path().join("probe");
    let killed_at_600 = !Command::new("sh")
        .arg("-c")
        .arg("ulimit -f 1 && printf '%0600d' 0 > \"$0\"")
        .arg(&probe)
        .status()
        .unwrap()
        .success();
    let block = if killed_at_600 { 512 } else { 1024 };
    let limit = first_two / block + 1;
    assert!(
        limit * block < third,
        "{first_two} {third}: the third file must exceed the limit"
    );
    let status = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -f {limit} && exec \"$0\" plan \"$1\" --out \"$2\" --mu 0.4 > /dev/null 2>&1"
        ))
        .args([env!("CARGO_BIN_EXE_suregrasp"), &tri, s(&out)])
        .status()
        .unwrap();
    assert!(!status.success(), "the limit must stop it: {status:?}");
    assert_eq!(contents(&out), old, "the old set, untouched");
    // Besides, one hidden staging folder holding the files written so far, never a file of
    // the set.
    let extra: Vec<String> = tree(&out)
        .into_iter()
        .filter(|p| !old.contains_key(p))
        .collect();
    assert!(
        !extra.is_empty() && extra.iter().all(|p| p.starts_with(".suregrasp-staging-")),
        "{extra:?}"
    );
    assert!(
        extra
            .iter()
            .any(|p| p.ends_with("/triangle-push-stability.json")),
        "{extra:?}"
    );
    // And the next run publishes the new set whole.
    let r = run(&["plan", &tri, "--out", s(&out), "--mu", "0.4"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(contents(&out), new);
}

#[test]
fn a_huge_part_is_drawn_simplified_and_its_json_is_exact() {
    let dir = tempfile::tempdir().unwrap();
    let part = big_part(dir.path(), 3000);
    let out = dir.path().join("out");
    let t0 = Instant::now();
    let r = run(&["plan", s(&part), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(t0.elapsed() < Duration::from_secs(120));
    let mut svg_bytes = 0;
    for name in listing(&out) {
        let text = fs::read_to_string(out.join(&name)).unwrap();
        if name.ends_with(".svg") {
            svg_bytes += text.len();
            assert!(
                text.contains("drawing simplified for a part of 3000 vertices"),
                "{name}"
            );
            // The part drawn as one outline of far fewer points than its 3000 vertices.
            let at = text.find("class=\"part-outline\"").expect(&name);
            let d = &text[text[..at].rfind("<path").unwrap()..];
            let d = &d[d.find(" d=\"").unwrap() + 4..];
            let d = &d[..d.find('"').unwrap()];
            let points = d.matches('L').count() + 1;
            assert!((50..1000).contains(&points), "{name}: {points}");
            assert!(!text.contains("class=\"part-edge\""), "{name}");
        } else {
            let v: serde_json::Value = serde_json::from_str(&text).unwrap();
            assert_eq!(
                v["part"]["vertices"].as_array().unwrap().len(),
                3000,
                "{name}"
            );
        }
    }
    // Drawn exactly, these six SVGs take about 6 kB per vertex (18 MB here).
    assert!(svg_bytes < 6_000_000, "{svg_bytes}");
}
