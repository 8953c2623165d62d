//! 3-D parts on the command line: `poses PART.stl` (the stable resting poses) and `plan
//! PART.stl` (every pose's planar part planned, with the tipping check): the mesh read and
//! checked by `suregrasp-mesh`, each pose's planar part analysed by the core under the flags'
//! uncertainty (`suregrasp_mesh::plan`).

use crate::documents::diagram_documents;
use crate::output::{png_of, write_set, Out, OutFile};
use crate::request::check_cof_radius;
use crate::request::{bad, check_uncertainty_flags};
use crate::{SpecArgs, UncertaintyArgs};
use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use suregrasp_core::report::{describe_label, CandidateReport, PlanReport, SCHEMA};
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_mesh::plan::{plan_poses, PosePlan, PoseRequest, TipCheck};
use suregrasp_mesh::{mass_properties, Mesh, MeshError, Unit};

/// The mesh options of `poses` and `plan` (for a mesh file only).
#[derive(Args, Debug, Default, Clone)]
pub struct MeshArgs {
    /// Meshes: the file's length unit, `mm` (the default), `m` or `inch`.
    #[arg(long, value_name = "UNIT")]
    pub unit: Option<String>,
    /// Meshes: the centre of mass (in the file's unit), if not the uniform solid's.
    #[arg(long, num_args = 3, value_names = ["X", "Y", "Z"], allow_hyphen_values = true)]
    pub com: Option<Vec<f64>>,
    /// Meshes: the heights above the table the fingers cover (in the file's unit); default: from
    /// the table to the part's top.
    #[arg(long, num_args = 2, value_names = ["LO", "HI"], allow_hyphen_values = true)]
    pub finger_band: Option<Vec<f64>>,
    /// Meshes: the highest table friction coefficient the tipping check allows (default 0.5).
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub table_mu: Option<f64>,
}

impl MeshArgs {
    fn given(&self) -> bool {
        self.unit.is_some()
            || self.com.is_some()
            || self.finger_band.is_some()
            || self.table_mu.is_some()
    }
}

/// `suregrasp poses MESH [--unit U] [--com X Y Z] [--json FILE] [--svg FILE] [--png FILE]`.
#[derive(Args, Debug)]
pub struct PosesArgs {
    /// The mesh (STL, binary or ASCII, or OBJ).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub m: MeshArgs,
    /// Write the poses as JSON to FILE.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the poses' drawing (each pose in a simple 3-D view beside its footprint and
    /// outline) as SVG to FILE.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write the poses' drawing as PNG to FILE (drawn in-process at the SVG's size).
    #[arg(long, value_name = "FILE")]
    pub png: Option<PathBuf>,
}

/// The table friction bound when `--table-mu` is not given.
pub const DEFAULT_TABLE_MU: f64 = 0.5;

/// `true` when `path` names a mesh file (by its extension).
pub fn is_mesh(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| matches!(e.to_ascii_lowercase().as_str(), "stl" | "obj"))
}

/// Refuse mesh options for a polygon part file.
pub fn no_mesh_options(m: &MeshArgs, part: &Path) -> Result<()> {
    if m.given() {
        return Err(bad(format!(
            "--unit, --com, --finger-band and --table-mu are for meshes (.stl, .obj); {} is a part file",
            part.display()
        )));
    }
    Ok(())
}

/// A read mesh and what its analysis needs.
struct Loaded {
    name: String,
    unit: Unit,
    mesh: Mesh,
    com: [f64; 3],
    band: Option<(f64, f64)>,
    table_mu: f64,
}

fn mesh_error(label: &str, e: MeshError) -> anyhow::Error {
    bad(format!("{label}: {e}"))
}

fn load(path: &Path, m: &MeshArgs) -> Result<Loaded> {
    let label = path.display().to_string();
    let unit = match &m.unit {
        None => Unit::Mm,
        Some(u) => {
            Unit::parse(u).ok_or_else(|| bad(format!("--unit {u}: expected mm, m or inch")))?
        }
    };
    let scale = unit.metres();
    let table_mu = match m.table_mu {
        None => DEFAULT_TABLE_MU,
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => {
            return Err(bad(format!(
                "--table-mu: the friction coefficient must be a finite number >= 0, got {t}"
            )))
        }
    };
    for (flag, v) in [("--com", &m.com), ("--finger-band", &m.finger_band)] {
        if let Some(v) = v {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(bad(format!("{flag}: expected finite numbers, got {x}")));
            }
        }
    }
    let band = m.finger_band.as_ref().map(|b| (b[0] * scale, b[1] * scale));
    if let Some((lo, hi)) = band {
        if !(lo >= 0.0 && hi > lo) {
            return Err(bad(format!(
                "--finger-band {} {}: expected 0 <= LO < HI (heights above the table)",
                lo / scale,
                hi / scale
            )));
        }
    }
    let mesh = Mesh::read(path, unit).map_err(|e| mesh_error(&label, e))?;
    for w in mesh.warnings() {
        eprintln!("warning: {label}: {w}");
    }
    let com = match &m.com {
        Some(c) => [c[0] * scale, c[1] * scale, c[2] * scale],
        None => mass_properties(&mesh).centre_of_mass,
    };
    let name = path
        .file_stem()
        .map(|s| crate::partfile::default_name(&s.to_string_lossy()))
        .unwrap_or_else(|| "mesh".into());
    Ok(Loaded {
        name,
        unit,
        mesh,
        com,
        band,
        table_mu,
    })
}

#[derive(Serialize)]
struct PoseDoc {
    pose: usize,
    probability: f64,
    /// Distance of the centre of mass's projection from the footprint's boundary, mm.
    margin_mm: f64,
    /// Height of the part's top, mm.
    top_mm: f64,
    /// The centre of mass's height, mm.
    com_height_mm: f64,
    /// Footprint on the table, mm, the pose's frame (the centre of mass above the origin).
    footprint_mm: Vec<[f64; 2]>,
    /// The outline the fingers meet, mm, same frame.
    outline_mm: Vec<[f64; 2]>,
    /// Rotation from the mesh frame to the pose (quaternion x, y, z, w).
    quaternion: [f64; 4],
    #[serde(skip_serializing_if = "Option::is_none")]
    plan: Option<PlanReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    tipping: Option<Vec<TipCheck>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    recommended: Option<CandidateReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

#[derive(Serialize)]
struct MeshDoc<'a> {
    schema: &'static str,
    kind: &'static str,
    name: &'a str,
    triangles: usize,
    /// Centre of mass, mm, mesh frame.
    centre_of_mass_mm: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    finger_band_mm: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    table_mu_max: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    poses: Vec<PoseDoc>,
}

fn mm2(v: &[[f64; 2]]) -> Vec<[f64; 2]> {
    v.iter().map(|p| [p[0] * 1e3, p[1] * 1e3]).collect()
}

fn pose_doc(p: &PosePlan, with_plan: bool) -> PoseDoc {
    let (plan, tipping, recommended, error) = match (&p.result, with_plan) {
        (_, false) => (None, None, None, None),
        (Ok(r), true) => {
            let part = r.analysis.part();
            let u = r
                .analysis
                .uncertain()
                .then_some(&r.analysis.spec().uncertainty);
            let ranked = r.plan.ranked();
            (
                Some(PlanReport::new(part, &r.plan, u).with_symmetry(
                    part,
                    &r.analysis.symmetry(),
                    &r.plan,
                )),
                Some(r.tipping.clone()),
                r.recommended
                    .map(|i| CandidateReport::new(part, ranked[i].0, ranked[i].1, u)),
                None,
            )
        }
        (Err(e), true) => (None, None, None, Some(e.clone())),
    };
    PoseDoc {
        pose: p.index,
        probability: p.pose.probability,
        margin_mm: p.pose.margin * 1e3,
        top_mm: p.pose.top * 1e3,
        com_height_mm: p.pose.com_height * 1e3,
        footprint_mm: mm2(&p.pose.footprint),
        outline_mm: mm2(&p.outline.outline),
        quaternion: p.pose.quaternion(),
        plan,
        tipping,
        recommended,
        error,
    }
}

/// The poses with their outlines (no plans): the default band, no uncertainty.
fn poses_only(l: &Loaded) -> Result<Vec<PosePlan>> {
    let req = PoseRequest {
        band: l.band,
        uncertainty: Uncertainty::exact(0.0),
        table_mu_max: l.table_mu,
        avoid: Vec::new(),
        cof_radius_mm: 0.0,
    };
    plan_poses(&l.name, &l.mesh, l.com, &req).map_err(|e| bad(format!("{}: {e}", l.name)))
}

/// `suregrasp poses MESH ...`.
pub fn poses(a: &PosesArgs, out: &mut Out) -> Result<ExitCode> {
    let outputs = [("--json", &a.json), ("--svg", &a.svg), ("--png", &a.png)];
    crate::commands::distinct_outputs(&outputs)?;
    let l = load(&a.mesh, &a.m)?;
    let plans = poses_only(&l)?;
    let mut files = Vec::new();
    if let Some(p) = &a.json {
        files.push(OutFile::named(p, mesh_json(&l, &plans, None, false)?));
    }
    if a.svg.is_some() || a.png.is_some() {
        let svg = poses_svg(&l, &plans);
        let png = a.png.as_ref().map(|p| png_of(&svg, p)).transpose()?;
        if let Some(p) = &a.svg {
            files.push(OutFile::named(p, svg));
        }
        if let (Some(p), Some(png)) = (&a.png, png) {
            files.push(OutFile::named(p, png));
        }
    }
    let wrote: Vec<String> = files
        .iter()
        .map(|f| format!("wrote {}", f.path.display()))
        .collect();
    write_set(files)?;
    for line in wrote {
        out.line(&line)?;
    }
    out.line(&format!(
        "{}: {} stable poses ({} triangles, unit {:?}), most probable first",
        l.name,
        plans.len(),
        l.mesh.triangles().len(),
        l.unit
    ))?;
    for p in &plans {
        out.line(&pose_line(p))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn pose_line(p: &PosePlan) -> String {
    format!(
        "  pose {}: probability {:.3}, stability margin {:.2} mm, height {:.2} mm, outline {} vertices",
        p.index,
        p.pose.probability,
        p.pose.margin * 1e3,
        p.pose.top * 1e3,
        p.outline.outline.len()
    )
}

fn poses_svg(l: &Loaded, plans: &[PosePlan]) -> String {
    let poses: Vec<_> = plans.iter().map(|p| p.pose.clone()).collect();
    let outlines: Vec<_> = plans.iter().map(|p| p.outline.clone()).collect();
    suregrasp_render::poses::poses_svg(&l.name, &l.mesh, &poses, &outlines)
}

fn mesh_json(
    l: &Loaded,
    plans: &[PosePlan],
    u: Option<&Uncertainty>,
    with_plan: bool,
) -> Result<String> {
    let doc = MeshDoc {
        schema: SCHEMA,
        kind: if with_plan { "mesh-plan" } else { "poses" },
        name: &l.name,
        triangles: l.mesh.triangles().len(),
        centre_of_mass_mm: l.com.map(|c| c * 1e3),
        finger_band_mm: l.band.map(|(a, b)| [a * 1e3, b * 1e3]),
        table_mu_max: with_plan.then_some(l.table_mu),
        uncertainty: u.copied(),
        poses: plans.iter().map(|p| pose_doc(p, with_plan)).collect(),
    };
    let mut s = serde_json::to_string_pretty(&doc).context("cannot serialize the poses")?;
    s.push('\n');
    Ok(s)
}

/// What a mesh plan writes and prints (not yet written).
pub struct MeshPlanned {
    pub files: Vec<OutFile>,
    pub lines: Vec<String>,
}

/// Plan every pose of the mesh at `path` under the spec flags; with `diagrams`, each pose's
/// six diagrams are among the files.
pub fn plan_mesh(
    path: &Path,
    m: &MeshArgs,
    spec: &SpecArgs,
    dir: &Path,
    json: Option<&Path>,
    diagrams: bool,
) -> Result<MeshPlanned> {
    if !spec.avoid_edge.is_empty() {
        return Err(bad(format!(
            "--avoid-edge: {} is a mesh: its poses' edges differ from pose to pose, so edges cannot be named for all of them",
            path.display()
        )));
    }
    let cof_radius = check_cof_radius(spec.cof_radius)?.unwrap_or(0.0);
    let l = load(path, m)?;
    let u = uncertainty_of(&spec.u, path)?;
    plan_loaded(&l, &u, cof_radius, dir, json, diagrams)
}

/// The friction and bounds a mesh is planned under: the flags alone (a mesh has no friction of
/// its own, so `--mu` or `--mu-min`/`--mu-max` is required).
fn uncertainty_of(flags: &UncertaintyArgs, path: &Path) -> Result<Uncertainty> {
    let Some([lo, hi]) = check_uncertainty_flags(flags)? else {
        return Err(bad(format!(
            "{}: a mesh has no friction coefficient: give --mu X or --mu-min A --mu-max B",
            path.display()
        )));
    };
    let u = Uncertainty {
        mu_min: lo,
        mu_max: hi,
        phi: flags.u_phi.unwrap_or(0.0),
        ori: flags.u_ori.unwrap_or(0.0),
        delta: flags.u_delta.unwrap_or(0.0),
    };
    u.validate()
        .map_err(|e| bad(format!("--u-phi with --u-ori: {}", e.message)))?;
    Ok(u)
}

fn plan_loaded(
    l: &Loaded,
    u: &Uncertainty,
    cof_radius_mm: f64,
    dir: &Path,
    json: Option<&Path>,
    diagrams: bool,
) -> Result<MeshPlanned> {
    let req = PoseRequest {
        band: l.band,
        uncertainty: *u,
        table_mu_max: l.table_mu,
        avoid: Vec::new(),
        cof_radius_mm,
    };
    let plans =
        plan_poses(&l.name, &l.mesh, l.com, &req).map_err(|e| bad(format!("{}: {e}", l.name)))?;
    let mut files = vec![
        OutFile::derived(
            dir.join(format!("{}-poses.svg", l.name)),
            poses_svg(l, &plans),
        ),
        OutFile::derived(
            dir.join(format!("{}-poses.json", l.name)),
            mesh_json(l, &plans, None, false)?,
        ),
    ];
    let stated = (!u.is_exact()).then_some(u);
    let plan_json = mesh_json(l, &plans, stated, true)?;
    match json {
        Some(p) => files.push(OutFile::named(p, plan_json)),
        None => files.push(OutFile::derived(
            dir.join(format!("{}-plan.json", l.name)),
            plan_json,
        )),
    }
    let mut lines = vec![format!(
        "{}: {} stable poses, most probable first; {}; tipping checked for table friction up to {}{}",
        l.name,
        plans.len(),
        if u.is_exact() {
            u.friction_with_angles()
        } else {
            u.to_string()
        },
        l.table_mu,
        match l.band {
            Some((a, b)) => format!(", fingers from {:.2} to {:.2} mm", a * 1e3, b * 1e3),
            None => ", fingers over each pose's whole height".to_string(),
        }
    )];
    for p in &plans {
        lines.push(pose_line(p));
        match &p.result {
            Err(e) => lines.push(format!("    no plan: {e}")),
            Ok(r) => {
                let part = r.analysis.part();
                let ranked = r.plan.ranked();
                if ranked.is_empty() {
                    lines.push("    no guaranteed grasp".into());
                } else if let Some(i) = r.recommended {
                    let (kind, c) = ranked[i];
                    let t = &r.tipping[i];
                    lines.push(format!(
                        "    recommended: {kind} {}: move phi {:.2} delta {:.2}, margin {:.2} deg; safe from tipping (fingers up to {:.1} mm would be)",
                        describe_label(part, c.label),
                        suregrasp_core::numeric::printed_angle(c.mv.phi, 2),
                        c.mv.delta,
                        c.margin_deg,
                        t.max_safe_height_m * 1e3
                    ));
                    if i > 0 {
                        lines.push(format!(
                            "    ({i} better-ranked grasp(s) rejected: a push of theirs can tip the part)"
                        ));
                    }
                } else {
                    let best = r
                        .tipping
                        .iter()
                        .map(|t| t.max_safe_height_m)
                        .fold(0.0, f64::max);
                    lines.push(format!(
                        "    every guaranteed grasp ({}) can tip the part; the safest needs the fingers below {:.1} mm",
                        ranked.len(),
                        best * 1e3
                    ));
                }
                if diagrams {
                    let nominal = r
                        .analysis
                        .uncertain()
                        .then(|| r.analysis.nominal().diagrams());
                    for (k, d) in r.plan.diagrams.iter().enumerate() {
                        let chosen = r
                            .plan
                            .grasp_types
                            .iter()
                            .find(|g| g.kind == d.kind.name())
                            .and_then(|g| g.candidates.first())
                            .map(|c| c.mv);
                        // (A pose's outline is convex: the hull of its band's section.)
                        let (svg, json) = diagram_documents(
                            &r.analysis,
                            None,
                            d,
                            nominal.as_ref().map(|n| &n[k]),
                            chosen,
                        )?;
                        let stem = format!("{}-{}", part.name(), d.kind.name());
                        files.push(OutFile::derived(dir.join(format!("{stem}.svg")), svg));
                        files.push(OutFile::derived(dir.join(format!("{stem}.json")), json));
                    }
                }
            }
        }
    }
    Ok(MeshPlanned { files, lines })
}

/// The example meshes shipped in `parts/meshes/`, for `demo`.
pub const EXAMPLE_MESHES: &[(&str, &[u8])] = &[
    (
        "bracket.stl",
        include_bytes!("../../../parts/meshes/bracket.stl"),
    ),
    (
        "hex-nut.stl",
        include_bytes!("../../../parts/meshes/hex-nut.stl"),
    ),
    (
        "wedge.stl",
        include_bytes!("../../../parts/meshes/wedge.stl"),
    ),
    (
        "t-part.obj",
        include_bytes!("../../../parts/meshes/t-part.obj"),
    ),
];

/// `demo`'s part for the meshes: each example mesh's poses and plans (mu 0.3, no
/// uncertainty), without the per-pose diagrams.
pub fn demo_meshes(dir: &Path) -> Result<Vec<MeshPlanned>> {
    let mut out = Vec::new();
    for (file, bytes) in EXAMPLE_MESHES {
        let label = format!("parts/meshes/{file} (built in)");
        let mesh = if file.ends_with(".obj") {
            Mesh::from_obj(*bytes, Unit::Mm)
        } else {
            Mesh::from_stl(*bytes, Unit::Mm)
        }
        .map_err(|e| anyhow::anyhow!("{label}: {e}"))?;
        let com = mass_properties(&mesh).centre_of_mass;
        let name = file.split('.').next().unwrap_or(file).to_string();
        let l = Loaded {
            name,
            unit: Unit::Mm,
            mesh,
            com,
            band: None,
            table_mu: DEFAULT_TABLE_MU,
        };
        out.push(plan_loaded(
            &l,
            &Uncertainty::exact(0.3),
            0.0,
            dir,
            None,
            false,
        )?);
    }
    Ok(out)
}
