//! Golden comparison support: dump the diagrams and plans of the shipped parts and of a few
//! hundred seeded random parts as stable text (one JSON object per line), so that a change that
//! should not change results can prove it by diffing two dumps (`examples/golden_compare.rs`).
//!
//! Run: `cargo run --release -p suregrasp-core --example golden_dump -- OUT.jsonl [N]`
//! (N random parts, default 300). Each line holds one part under one setting (`nominal`, the
//! paper's Figure 3 uncertainty, a tiny friction interval): every diagram's regions (label, final
//! phi, area) and the label found at a fixed grid of probe moves, and the plan's candidates
//! (grasp type, label, move, margin) and recommendation. Numbers are rounded (areas and margins
//! to 1e-6, moves to 1e-4 degrees) so that rounding noise does not show; with `GOLDEN_PRECISE=1`
//! they are written unrounded.
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};
use std::io::Write;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::{Diagram, Label, Location};
use suregrasp_core::part::Part;
use suregrasp_core::plan::{plan, Plan};
use suregrasp_core::uncertainty::Uncertainty;

fn round(v: f64, step: f64) -> Value {
    // GOLDEN_PRECISE=1 writes the values unrounded, to prove a change moves nothing beyond the
    // last digits (compare with tight tolerances).
    if v.is_finite() && std::env::var_os("GOLDEN_PRECISE").is_some() {
        json!(v)
    } else if v.is_finite() {
        json!((v / step).round() * step)
    } else {
        Value::Null
    }
}

fn label(l: Label) -> String {
    format!("{l:?}")
}

fn diagram(d: &Diagram) -> Value {
    let mut regions: Vec<Value> = d
        .regions
        .iter()
        .map(|r| {
            json!({
                "label": label(r.label),
                "final_phi": round(r.final_phi.unwrap_or(f64::NAN), 1e-6),
                "area": round(r.region.area(), 1e-6),
            })
        })
        .collect();
    regions.sort_by_key(|v| v.to_string());
    let mut probes = String::new();
    for i in 0..18 {
        for j in 0..24 {
            let (delta, phi) = (5.123 + 10.0 * i as f64, 3.217 + 15.0 * j as f64);
            let c = match d.locate(delta, phi) {
                Location::Inside(k) => {
                    // A compact code per label: its index among the sorted labels.
                    let mut labels: Vec<String> =
                        d.regions.iter().map(|r| label(r.label)).collect();
                    labels.sort();
                    labels.dedup();
                    let want = label(d.regions[k].label);
                    let idx = labels.iter().position(|l| *l == want).unwrap_or(0);
                    char::from_digit((idx % 36) as u32, 36).unwrap_or('?')
                }
                _ => '.',
            };
            probes.push(c);
        }
    }
    json!({"kind": d.kind.name(), "regions": regions, "probes": probes})
}

fn plan_value(p: &Plan) -> Value {
    let cands: Vec<Value> = p
        .ranked()
        .into_iter()
        .map(|(kind, c)| {
            json!({
                "type": kind,
                "label": label(c.label),
                "final_phi": round(c.final_phi, 1e-6),
                "phi": round(c.mv.phi, 1e-4),
                "delta": round(c.mv.delta, 1e-4),
                "margin": round(c.margin_deg, 1e-6),
                "area": round(c.area_deg2, 1e-6),
            })
        })
        .collect();
    let rec = p
        .recommended
        .as_ref()
        .map(|r| json!({"type": r.kind, "label": label(r.candidate.label), "why": r.why}));
    json!({"ranking": cands, "recommended": rec})
}

fn under(p: &Part, u: &Uncertainty) -> Plan {
    Analysis::new(p, &Spec::under(*u)).unwrap().plan()
}

fn random_part(rng: &mut rand::rngs::StdRng, i: usize) -> Option<Part> {
    let n = rng.random_range(3..12);
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|_| [rng.random_range(-2.0..2.0), rng.random_range(-1.0..1.0)])
        .collect();
    let mu = if rng.random_bool(0.1) {
        0.0
    } else {
        rng.random_range(0.0..1.0)
    };
    let (p, _) = Part::new(&format!("random{i}"), &pts, None, mu).ok()?;
    (p.area() > 0.1).then_some(p)
}

fn shipped() -> Vec<Part> {
    let mk = |name: &str, v: &[[f64; 2]], cof: Option<[f64; 2]>, mu: f64| {
        Part::new(name, v, cof, mu).expect("shipped part").0
    };
    let octagon: Vec<[f64; 2]> = (0..8)
        .map(|k| {
            let a = (22.5 + 45.0 * k as f64).to_radians();
            [a.cos(), a.sin()]
        })
        .collect();
    vec![
        mk(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        ),
        mk(
            "square",
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
            None,
            0.25,
        ),
        mk(
            "rectangle",
            &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            None,
            0.3,
        ),
        mk("octagon", &octagon, None, 1.0),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = args.get(1).expect("usage: golden_dump OUT.jsonl [N]");
    let n: usize = args.get(2).map_or(300, |s| s.parse().expect("N"));
    let mut f = std::io::BufWriter::new(std::fs::File::create(out).expect("create"));
    let mut rng = rand::rngs::StdRng::seed_from_u64(20261218);
    let mut parts = shipped();
    let mut i = 0;
    while parts.len() < 4 + n {
        if let Some(p) = random_part(&mut rng, i) {
            parts.push(p);
        }
        i += 1;
    }
    let fig3 = Uncertainty {
        mu_min: 0.15,
        mu_max: 0.35,
        phi: 5.0,
        ori: 50.0,
        delta: 5.0,
    };
    if let Ok(name) = std::env::var("GOLDEN_PART") {
        // Print one part as a part file, for debugging a difference.
        let p = parts
            .iter()
            .find(|p| p.name() == name)
            .expect("no such part");
        println!(
            "{}",
            json!({"name": p.name(), "vertices": p.vertices(), "cof": p.cof(), "mu": p.mu()})
        );
        return;
    }
    for p in &parts {
        let tiny = Uncertainty {
            mu_max: p.mu() + 0.05,
            phi: 2.0,
            ori: 3.0,
            delta: 2.0,
            ..Uncertainty::exact(p.mu())
        };
        for (mode, pl) in [
            ("nominal", plan(p)),
            ("figure3", under(&p.with_mu(0.15).unwrap(), &fig3)),
            ("small", under(p, &tiny)),
        ] {
            let v = json!({
                "part": p.name(),
                "mode": mode,
                "diagrams": pl.diagrams.iter().map(diagram).collect::<Vec<_>>(),
                "plan": plan_value(&pl),
            });
            writeln!(f, "{v}").expect("write");
        }
    }
}
