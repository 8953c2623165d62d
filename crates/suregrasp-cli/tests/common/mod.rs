//! Helpers shared by the end-to-end tests: run the real binary, find the shipped parts.
// Each test file uses a different subset.
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What a run of `suregrasp` did.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Run `suregrasp` with `args`, in `dir` if given.
pub fn run_in(dir: Option<&Path>, args: &[&str]) -> Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_suregrasp"));
    cmd.args(args);
    if let Some(d) = dir {
        cmd.current_dir(d);
    }
    let out = cmd.output().expect("run suregrasp");
    Run {
        code: out.status.code().expect("exit code"),
        stdout: String::from_utf8(out.stdout).expect("utf-8 stdout"),
        stderr: String::from_utf8(out.stderr).expect("utf-8 stderr"),
    }
}

/// Run `suregrasp` with `args` in the current directory.
pub fn run(args: &[&str]) -> Run {
    run_in(None, args)
}

/// The path of a shipped example part, `parts/NAME.json`.
pub fn example(name: &str) -> String {
    parts_dir()
        .join(format!("{name}.json"))
        .to_string_lossy()
        .into_owned()
}

/// The repository's `parts/` folder.
pub fn parts_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../parts")
}

/// The file names in `dir`, sorted.
pub fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A path as `&str` for an argument list.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}
