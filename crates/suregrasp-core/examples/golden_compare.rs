//! Compare two dumps written by `golden_dump` and report every difference: regions (labels,
//! areas beyond `--area-tol`, default 1e-5 square degrees), probe moves that changed label, plan
//! candidates (label, move beyond `--move-tol` degrees, default 1e-3, margin beyond
//! `--margin-tol`, default 1e-5) and recommendations. Exit code 1 when anything differs.
//!
//! Run: `cargo run --release -p suregrasp-core --example golden_compare -- A.jsonl B.jsonl
//! [--area-tol X] [--move-tol X] [--margin-tol X] [--no-moves]` (`--no-moves` ignores the
//! chosen moves and the recommendation's wording, for changes that may legitimately move them).
use serde_json::Value;
use std::collections::BTreeMap;

fn load(path: &str) -> BTreeMap<(String, String), Value> {
    let text = std::fs::read_to_string(path).expect("read dump");
    text.lines()
        .map(|l| {
            let v: Value = serde_json::from_str(l).expect("json line");
            let key = (
                v["part"].as_str().unwrap_or("").to_string(),
                v["mode"].as_str().unwrap_or("").to_string(),
            );
            (key, v)
        })
        .collect()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (a, b) = (load(&args[1]), load(&args[2]));
    let opt = |name: &str, default: f64| {
        args.iter()
            .position(|x| x == name)
            .and_then(|i| args.get(i + 1))
            .map_or(default, |s| s.parse().expect("number"))
    };
    let (area_tol, move_tol, margin_tol) = (
        opt("--area-tol", 1e-5),
        opt("--move-tol", 1e-3),
        opt("--margin-tol", 1e-5),
    );
    let moves = !args.iter().any(|x| x == "--no-moves");
    let mut diffs = 0usize;
    let mut probe_diffs = 0usize;
    let mut report = |s: String| {
        diffs += 1;
        if diffs <= 100_000 {
            println!("{s}");
        }
    };
    for (key, va) in &a {
        let Some(vb) = b.get(key) else {
            report(format!("{key:?}: missing in second dump"));
            continue;
        };
        let (da, db) = (
            va["diagrams"].as_array().unwrap(),
            vb["diagrams"].as_array().unwrap(),
        );
        for (x, y) in da.iter().zip(db) {
            let kind = x["kind"].as_str().unwrap_or("");
            let (ra, rb) = (
                x["regions"].as_array().unwrap(),
                y["regions"].as_array().unwrap(),
            );
            // Areas per label (a region may come as one or several records).
            let sum = |rs: &Vec<Value>| {
                let mut m: BTreeMap<String, f64> = BTreeMap::new();
                for r in rs {
                    *m.entry(r["label"].as_str().unwrap_or("").to_string())
                        .or_default() += num(&r["area"]);
                }
                m
            };
            let (sa, sb) = (sum(ra), sum(rb));
            for (l, &ar) in &sa {
                let br = sb.get(l).copied().unwrap_or(0.0);
                if (ar - br).abs() > area_tol.max(1e-9 * ar.abs()) {
                    report(format!("{key:?} {kind} {l}: area {ar} -> {br}"));
                }
            }
            for (l, &br) in &sb {
                if !sa.contains_key(l) && br > area_tol {
                    report(format!("{key:?} {kind} {l}: new region, area {br}"));
                }
            }
            let (pa, pb) = (
                x["probes"].as_str().unwrap_or(""),
                y["probes"].as_str().unwrap_or(""),
            );
            let changed = pa.chars().zip(pb.chars()).filter(|(p, q)| p != q).count();
            if changed > 0 {
                probe_diffs += changed;
                report(format!("{key:?} {kind}: {changed} probe moves changed"));
            }
        }
        let (ca, cb) = (
            va["plan"]["ranking"].as_array().unwrap(),
            vb["plan"]["ranking"].as_array().unwrap(),
        );
        if ca.len() != cb.len() {
            report(format!("{key:?}: {} candidates -> {}", ca.len(), cb.len()));
        }
        let by = |cs: &Vec<Value>| {
            cs.iter()
                .map(|c| {
                    (
                        format!(
                            "{} {}",
                            c["type"].as_str().unwrap_or(""),
                            c["label"].as_str().unwrap_or("")
                        ),
                        c.clone(),
                    )
                })
                .collect::<BTreeMap<_, _>>()
        };
        let (ma, mb) = (by(ca), by(cb));
        for (k, x) in &ma {
            let Some(y) = mb.get(k) else {
                report(format!("{key:?}: candidate {k} gone"));
                continue;
            };
            let dm = (num(&x["margin"]) - num(&y["margin"])).abs();
            if dm > margin_tol {
                report(format!(
                    "{key:?}: {k} margin {} -> {}",
                    x["margin"], y["margin"]
                ));
            }
            if moves {
                let dphi =
                    ((num(&x["phi"]) - num(&y["phi"]) + 180.0).rem_euclid(360.0) - 180.0).abs();
                let dd = (num(&x["delta"]) - num(&y["delta"])).abs();
                if dphi > move_tol || dd > move_tol {
                    report(format!(
                        "{key:?}: {k} move ({}, {}) -> ({}, {})",
                        x["delta"], x["phi"], y["delta"], y["phi"]
                    ));
                }
            }
        }
        for k in mb.keys() {
            if !ma.contains_key(k) {
                report(format!("{key:?}: new candidate {k}"));
            }
        }
        let rec = |v: &Value| {
            let r = &v["plan"]["recommended"];
            if moves {
                r.to_string()
            } else {
                format!("{} {}", r["type"], r["label"])
            }
        };
        if rec(va) != rec(vb) {
            report(format!("{key:?}: recommended {} -> {}", rec(va), rec(vb)));
        }
    }
    println!(
        "{} records compared, {diffs} differences ({probe_diffs} probe moves)",
        a.len()
    );
    std::process::exit(i32::from(diffs > 0));
}
