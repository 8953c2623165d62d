//! The README's performance plot: time against n, log-log, from criterion's output of
//! `cargo bench -p suregrasp-core --bench diagrams`, as an SVG.
//!
//! Run: `cargo run --release -p suregrasp-core --example bench_plot -- [CRITERION_DIR]
//! [OUT.svg] [--before NAME]` (defaults `target/criterion`, `docs/performance.svg`). Each
//! group is a line of its mean times (`new/estimates.json`); with `--before NAME` the saved
//! criterion baseline of that name (e.g. `base`, the previous run) is drawn dashed beneath it.
//! Grey guides show slopes 1 and 2 (O(n) and O(n^2)).
use serde_json::Value;
use std::fmt::Write;
use std::path::Path;

const GROUPS: [(&str, &str, &str); 5] = [
    ("push_stability", "push-stability diagram", "#7f7f7f"),
    ("six_diagrams", "all six diagrams", "#1f77b4"),
    ("plan_nominal", "plan, nominal", "#2ca02c"),
    (
        "plan_uncertain",
        "plan, Figure 3 (random n-gons)",
        "#ff7f0e",
    ),
    (
        "plan_uncertain_grasping",
        "plan, Figure 3 (parts with grasps)",
        "#d62728",
    ),
];

/// `(n, mean seconds)` of a group's benchmarks in `which` (`new` or a baseline name).
fn series(dir: &Path, group: &str, which: &str) -> Vec<(f64, f64)> {
    let Ok(entries) = std::fs::read_dir(dir.join(group)) else {
        return Vec::new();
    };
    let mut v: Vec<(f64, f64)> = entries
        .filter_map(|e| {
            let e = e.ok()?;
            let n: f64 = e.file_name().to_str()?.parse().ok()?;
            let text = std::fs::read_to_string(e.path().join(which).join("estimates.json")).ok()?;
            let j: Value = serde_json::from_str(&text).ok()?;
            Some((n, j["mean"]["point_estimate"].as_f64()? * 1e-9))
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let before = args
        .iter()
        .position(|a| a == "--before")
        .and_then(|i| args.get(i + 1).cloned());
    let plain: Vec<&String> = args
        .iter()
        .enumerate()
        .filter(|(i, a)| !a.starts_with("--") && (*i == 0 || args[i - 1] != "--before"))
        .map(|(_, a)| a)
        .collect();
    let dir = Path::new(plain.first().map_or("target/criterion", |s| s.as_str())).to_path_buf();
    let out = plain.get(1).map_or("docs/performance.svg", |s| s.as_str());
    let (w, h, ml, mr, mt, mb) = (760.0, 520.0, 70.0, 250.0, 30.0, 50.0);
    // Axes: n from 1 to 10^4.5, time from 1 us to 10 s (decades).
    let (x0, x1, y0, y1) = (0.3f64, 4.3f64, -6.0f64, 1.0f64);
    let px = |n: f64| ml + (n.log10() - x0) / (x1 - x0) * (w - ml - mr);
    let py = |t: f64| mt + (y1 - t.log10()) / (y1 - y0) * (h - mt - mb);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">
<rect width="{w}" height="{h}" fill="white"/>
"#
    );
    for e in (y0 as i32)..=(y1 as i32) {
        let y = py(10f64.powi(e));
        let label = match e {
            -6 => "1 µs".to_string(),
            -5 => "10 µs".to_string(),
            -4 => "100 µs".to_string(),
            -3 => "1 ms".to_string(),
            -2 => "10 ms".to_string(),
            -1 => "100 ms".to_string(),
            0 => "1 s".to_string(),
            _ => "10 s".to_string(),
        };
        let _ = writeln!(
            s,
            r##"<line x1="{ml}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e5e5e5"/><text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"##,
            w - mr,
            ml - 6.0,
            y + 4.0
        );
    }
    for n in [3.0, 10.0, 100.0, 1000.0, 10000.0] {
        let x = px(n);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{mt}" x2="{x:.1}" y2="{:.1}" stroke="#e5e5e5"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{n}</text>"##,
            h - mb,
            h - mb + 16.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">vertices n (log)</text>
<text x="16" y="{:.1}" transform="rotate(-90 16 {:.1})" text-anchor="middle">time per call (log)</text>
<rect x="{ml}" y="{mt}" width="{:.1}" height="{:.1}" fill="none" stroke="black"/>"#,
        ml + 0.5 * (w - ml - mr),
        h - 12.0,
        mt + 0.5 * (h - mt - mb),
        mt + 0.5 * (h - mt - mb),
        w - ml - mr,
        h - mt - mb
    );
    // Slope guides through (10, 100 us): O(n) and O(n^2).
    for (slope, name) in [(1.0, "O(n)"), (2.0, "O(n²)")] {
        let (a, b) = (10f64, 10f64.powf(x1));
        let (ta, tb) = (1e-4, 1e-4 * (b / a).powf(slope));
        let (tb, b) = if tb > 10f64.powf(y1) {
            (10f64.powf(y1), a * (10f64.powf(y1) / ta).powf(1.0 / slope))
        } else {
            (tb, b)
        };
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#bbbbbb" stroke-dasharray="2 4"/><text x="{:.1}" y="{:.1}" fill="#999999" text-anchor="end">{name}</text>"##,
            px(a),
            py(ta),
            px(b),
            py(tb),
            px(b) - 4.0,
            py(tb) + 16.0
        );
    }
    let mut legend_y = mt + 10.0;
    for (group, name, colour) in GROUPS {
        let now = series(&dir, group, "new");
        if now.is_empty() {
            continue;
        }
        let path = |pts: &[(f64, f64)]| {
            pts.iter()
                .map(|&(n, t)| format!("{:.1},{:.1}", px(n), py(t)))
                .collect::<Vec<_>>()
                .join(" ")
        };
        if let Some(b) = &before {
            let old = series(&dir, group, b);
            if !old.is_empty() {
                let _ = writeln!(
                    s,
                    r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-opacity="0.45" stroke-width="1.5" stroke-dasharray="6 4"/>"#,
                    path(&old)
                );
            }
        }
        let _ = writeln!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"/>"#,
            path(&now)
        );
        for &(n, t) in &now {
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{colour}"/>"#,
                px(n),
                py(t)
            );
        }
        let lx = w - mr + 14.0;
        let _ = writeln!(
            s,
            r#"<line x1="{lx}" y1="{legend_y}" x2="{:.1}" y2="{legend_y}" stroke="{colour}" stroke-width="2"/><text x="{:.1}" y="{:.1}">{name}</text>"#,
            lx + 22.0,
            lx + 28.0,
            legend_y + 4.0
        );
        legend_y += 20.0;
    }
    if before.is_some() {
        let lx = w - mr + 14.0;
        let _ = writeln!(
            s,
            r##"<line x1="{lx}" y1="{legend_y}" x2="{:.1}" y2="{legend_y}" stroke="#555555" stroke-opacity="0.45" stroke-width="1.5" stroke-dasharray="6 4"/><text x="{:.1}" y="{:.1}">before (dashed)</text>"##,
            lx + 22.0,
            lx + 28.0,
            legend_y + 4.0
        );
    }
    s.push_str("</svg>\n");
    std::fs::write(out, s).expect("write the SVG");
    eprintln!("wrote {out}");
}
