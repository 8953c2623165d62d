//! 3-D parts end to end: `poses` and `plan` on meshes (the shipped ones and meshes written
//! here), their JSON, the tipping check, and the errors.
mod common;
use common::{example, listing, parts_dir, run, s};
use serde_json::Value;
use std::fs;

fn mesh(name: &str) -> String {
    parts_dir()
        .join("meshes")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// An ASCII STL of the prism of the convex counter-clockwise polygon `p` (mm) from z = 0 to h.
fn prism_stl(p: &[[f64; 2]], h: f64) -> String {
    let n = p.len();
    let c = [
        p.iter().map(|v| v[0]).sum::<f64>() / n as f64,
        p.iter().map(|v| v[1]).sum::<f64>() / n as f64,
    ];
    let mut tris: Vec<[[f64; 3]; 3]> = Vec::new();
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        // Bottom (facing down: clockwise seen from above), top, and the side.
        tris.push([[c[0], c[1], 0.0], [b[0], b[1], 0.0], [a[0], a[1], 0.0]]);
        tris.push([[c[0], c[1], h], [a[0], a[1], h], [b[0], b[1], h]]);
        tris.push([[a[0], a[1], 0.0], [b[0], b[1], 0.0], [b[0], b[1], h]]);
        tris.push([[a[0], a[1], 0.0], [b[0], b[1], h], [a[0], a[1], h]]);
    }
    let mut out = String::from("solid prism\n");
    for t in tris {
        out += "facet normal 0 0 0\nouter loop\n";
        for v in t {
            out += &format!("vertex {} {} {}\n", v[0], v[1], v[2]);
        }
        out += "endloop\nendfacet\n";
    }
    out + "endsolid prism\n"
}

#[test]
fn poses_of_the_shipped_bracket() {
    let dir = tempfile::tempdir().unwrap();
    let (j, svg) = (dir.path().join("p.json"), dir.path().join("p.svg"));
    let r = run(&[
        "poses",
        &mesh("bracket.stl"),
        "--json",
        s(&j),
        "--svg",
        s(&svg),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("bracket: 5 stable poses"), "{}", r.stdout);
    let v: Value = serde_json::from_str(&fs::read_to_string(&j).unwrap()).unwrap();
    assert_eq!(v["kind"], "poses");
    let poses = v["poses"].as_array().unwrap();
    assert_eq!(poses.len(), 5);
    let total: f64 = poses
        .iter()
        .map(|p| p["probability"].as_f64().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-9, "{total}");
    // Most probable first; each with a footprint and an outline around the origin.
    for w in poses.windows(2) {
        assert!(w[0]["probability"].as_f64() >= w[1]["probability"].as_f64());
    }
    for p in poses {
        assert!(p["outline_mm"].as_array().unwrap().len() >= 3);
        assert!(p["margin_mm"].as_f64().unwrap() > 0.0);
        assert!(p.get("plan").is_none());
    }
    assert!(fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

/// A triangular prism standing on its base plans like the polygon part file of its section.
#[test]
fn a_prism_mesh_plans_like_its_cross_section() {
    let dir = tempfile::tempdir().unwrap();
    // The shipped triangle (mm), extruded 3 mm: it rests on its caps (and edges are unstable
    // for so flat a prism).
    let tri = [[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]];
    let stl = dir.path().join("tri.stl");
    fs::write(&stl, prism_stl(&tri, 3.0)).unwrap();
    let j = dir.path().join("plan.json");
    let r = run(&[
        "plan",
        s(&stl),
        "--mu",
        "0.25",
        "--out",
        s(&dir.path().join("out")),
        "--json",
        s(&j),
        "--table-mu",
        "0",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = serde_json::from_str(&fs::read_to_string(&j).unwrap()).unwrap();
    assert_eq!(v["kind"], "mesh-plan");
    // The part file's triangle, with the mesh's COF (its centroid: the prism is uniform).
    let part = dir.path().join("section.json");
    fs::write(
        &part,
        r#"{"name": "section", "vertices": [[0,0],[10,0],[3,2.5]], "mu": 0.25}"#,
    )
    .unwrap();
    let pj = dir.path().join("p.json");
    let r2 = run(&[
        "plan",
        s(&part),
        "--out",
        s(&dir.path().join("o2")),
        "--json",
        s(&pj),
    ]);
    assert_eq!(r2.code, 0, "{}", r2.stderr);
    let flat: Value = serde_json::from_str(&fs::read_to_string(&pj).unwrap()).unwrap();
    let margins = |plan: &Value| {
        let mut m: Vec<String> = plan["ranking"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                format!(
                    "{} {:.6}",
                    c["grasp_type"],
                    c["margin_deg"].as_f64().unwrap()
                )
            })
            .collect();
        m.sort();
        m
    };
    // One of the poses (the bottom cap; the top cap is its mirror image) has the same plan.
    let matched = v["poses"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p.get("plan").is_some())
        .any(|p| margins(&p["plan"]) == margins(&flat));
    assert!(matched, "no pose plans like the section:\n{}", r.stdout);
    // Every pose wrote its six diagrams.
    let files = listing(&dir.path().join("out"));
    assert!(
        files.iter().any(|f| f == "tri-pose1-squeeze-grasp.svg"),
        "{files:?}"
    );
    assert!(files.iter().any(|f| f == "tri-poses.svg"), "{files:?}");
}

/// A square post standing on its end tips under pushes at its top on a grippy table; lying
/// down it does not; without table friction nothing tips.
#[test]
fn tipping_rejects_the_standing_post() {
    let dir = tempfile::tempdir().unwrap();
    let stl = dir.path().join("post.stl");
    fs::write(
        &stl,
        prism_stl(&[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]], 80.0),
    )
    .unwrap();
    let plan = |table: &str| {
        let j = dir.path().join(format!("{table}.json"));
        let r = run(&[
            "plan",
            s(&stl),
            "--mu",
            "0.3",
            "--table-mu",
            table,
            "--out",
            s(&dir.path().join(format!("o{table}"))),
            "--json",
            s(&j),
        ]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        (
            r.stdout,
            serde_json::from_str::<Value>(&fs::read_to_string(&j).unwrap()).unwrap(),
        )
    };
    let (text, v) = plan("0.6");
    let standing: Vec<&Value> = v["poses"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["top_mm"].as_f64().unwrap() > 70.0)
        .collect();
    assert!(!standing.is_empty());
    for p in &standing {
        assert!(p["recommended"].is_null(), "{p}");
        assert!(p["tipping"]
            .as_array()
            .unwrap()
            .iter()
            .all(|t| t["safe"] == false));
    }
    assert!(text.contains("can tip the part"), "{text}");
    let lying = v["poses"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["top_mm"].as_f64().unwrap() < 20.0)
        .unwrap();
    assert!(!lying["recommended"].is_null(), "{lying}");
    let (_, v0) = plan("0");
    for p in v0["poses"].as_array().unwrap() {
        if let Some(t) = p["tipping"].as_array() {
            assert!(t.iter().all(|t| t["safe"] == true));
        }
    }
}

#[test]
fn mesh_errors_name_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    // No friction.
    let r = run(&["plan", &mesh("wedge.stl"), "--out", s(dir.path())]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("a mesh has no friction coefficient"),
        "{}",
        r.stderr
    );
    // Edges of a mesh.
    let r = run(&[
        "plan",
        &mesh("wedge.stl"),
        "--mu",
        "0.3",
        "--avoid-edge",
        "1",
        "--out",
        s(dir.path()),
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--avoid-edge"), "{}", r.stderr);
    // Mesh options for a part file.
    let r = run(&[
        "plan",
        &example("triangle"),
        "--table-mu",
        "0.3",
        "--out",
        s(dir.path()),
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("are for meshes"), "{}", r.stderr);
    // A broken mesh file names the file.
    let bad = dir.path().join("open.stl");
    fs::write(&bad, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n").unwrap();
    let r = run(&["poses", s(&bad)]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("open.stl"), "{}", r.stderr);
    let r = run(&["poses", &mesh("wedge.stl"), "--unit", "furlong"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--unit furlong"), "{}", r.stderr);
    let r = run(&["poses", &mesh("wedge.stl"), "--finger-band", "5", "2"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--finger-band"), "{}", r.stderr);
    // Nothing was written.
    assert!(
        listing(dir.path()).iter().all(|f| f == "open.stl"),
        "{:?}",
        listing(dir.path())
    );
}
