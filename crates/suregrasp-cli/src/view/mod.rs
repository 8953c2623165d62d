//! `suregrasp view PART [--port P]`: the interactive viewer, a local web app.
//!
//! A small HTTP server (axum on tokio) bound to `127.0.0.1` only — any other `--host` is
//! refused, and [`serve`] checks the address again — serves one page whose HTML, JavaScript and
//! CSS are embedded in the binary (`include_str!`, no build step, nothing fetched from the
//! network), and a JSON API over the same analysis request as the other commands
//! ([`crate::request`]):
//!
//! | route | answer |
//! | --- | --- |
//! | `GET /api/part` | the part loaded, the file's spec (the fields' defaults), the diagram kinds and the plot frame ([`suregrasp_render::plot_frame`]) |
//! | `POST /api/analyze` `{spec}` | every diagram as the SVG `plan` writes, the plan's ranking |
//! | `POST /api/query` `{spec, kind, delta, phi}` | the `query` answer in that diagram, its location and the uncertainty rectangle |
//! | `POST /api/simulate` `{spec, motion, delta, phi}` | the physics run (`simulate`): every snapshot of the part and fingers |
//! | `POST /api/part` (the file's bytes, `X-File-Name`) | a dropped part file, parsed by [`crate::partfile`] |
//!
//! A spec is the page's fields as typed (`{"mu_min": "0.15", "u_ori": "", ...}`), each read
//! like its command-line flag (an empty field: the file's value), so every bad value gets the
//! message the command line gives, as `{"error": "error: ..."}` with status 400.
//!
//! The last analysis is kept, keyed by its spec, so hovering asks only `Diagram::locate` and
//! `margin` of diagrams already computed.
//!
//! # Example
//!
//! ```text
//! $ suregrasp view parts/triangle.json --port 8750
//! suregrasp view: http://127.0.0.1:8750/ (parts/triangle.json; Ctrl-C stops)
//! ```

use crate::output::Out;
use crate::request::{self, bad};
use crate::{BadInput, SpecArgs, UncertaintyArgs};
use anyhow::{anyhow, Context, Result};
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::{header, HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use clap::Args;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::net::{Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};
use suregrasp_core::analysis::Analysis;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::{DiagramKind, Location, Move};
use suregrasp_core::motion::Motion;
use suregrasp_core::plan::Plan;

const INDEX_HTML: &str = include_str!("assets/index.html");
const APP_JS: &str = include_str!("assets/app.js");
const APP_CSS: &str = include_str!("assets/app.css");

/// The largest part file the page may drop (bytes): far above any outline the analysis plans
/// interactively.
const MAX_UPLOAD: usize = 16 << 20;

/// The simulated time between the animation's frames (at most; seconds): 30 frames per
/// simulated second, snapshots of the run itself (the physics is the same run as `simulate`'s).
const ANIMATION_FRAME_S: f64 = 1.0 / 30.0;

#[derive(Args, Debug)]
pub struct ViewArgs {
    /// The part file (JSON) to open first; others can be dropped on the page.
    pub part: PathBuf,
    /// The TCP port on 127.0.0.1 (0: any free port, printed).
    #[arg(long, default_value_t = 8750)]
    pub port: u16,
    /// The address to listen on: only 127.0.0.1 (or `localhost`) is accepted, so that nothing
    /// but this machine can reach the viewer.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
}

/// The address to bind for `--host host --port port`: loopback only.
pub(crate) fn bind_address(host: &str, port: u16) -> Result<SocketAddr> {
    match host {
        "127.0.0.1" | "localhost" => Ok(SocketAddr::from((Ipv4Addr::LOCALHOST, port))),
        other => Err(bad(format!(
            "--host {other}: the viewer listens on 127.0.0.1 only (this machine; `localhost` is the same), never on another address, so nothing on the network can reach it"
        ))),
    }
}

/// The part file the page shows: its bytes, as named in messages.
#[derive(Clone)]
struct PartFile {
    label: String,
    stem: String,
    text: String,
    warnings: Vec<String>,
}

/// An analysis under one spec, with its plan (the diagrams in the order of
/// [`DiagramKind::ALL`]).
struct Computed {
    key: String,
    analysis: Analysis,
    /// The file's outline as given (the pictures draw a notch the hull hides).
    outline: Vec<[f64; 2]>,
    plan: Plan,
}

struct App {
    part: Mutex<PartFile>,
    last: Mutex<Option<Arc<Computed>>>,
}

/// The page's fields, as typed; an empty or absent field is the file's value.
#[derive(Deserialize, Serialize, Default, Clone, Debug)]
#[serde(default, deny_unknown_fields)]
struct PageSpec {
    mu_min: String,
    mu_max: String,
    u_phi: String,
    u_ori: String,
    u_delta: String,
    cof_radius: String,
}

/// A field read like clap reads its flag.
fn number(text: &str, flag: &str) -> Result<Option<f64>> {
    let t = text.trim();
    if t.is_empty() {
        return Ok(None);
    }
    t.parse::<f64>().map(Some).map_err(|_| {
        bad(format!(
            "invalid value '{t}' for '{flag}': invalid float literal"
        ))
    })
}

impl PageSpec {
    fn flags(&self) -> Result<SpecArgs> {
        let (lo, hi) = (
            number(&self.mu_min, "--mu-min <A>")?,
            number(&self.mu_max, "--mu-max <B>")?,
        );
        match (lo, hi) {
            (Some(_), None) => return Err(bad(
                "the following required arguments were not provided: --mu-max <B> (with --mu-min)"
                    .into(),
            )),
            (None, Some(_)) => return Err(bad(
                "the following required arguments were not provided: --mu-min <A> (with --mu-max)"
                    .into(),
            )),
            _ => {}
        }
        Ok(SpecArgs {
            u: UncertaintyArgs {
                mu: None,
                mu_min: lo,
                mu_max: hi,
                u_phi: number(&self.u_phi, "--u-phi <DEG>")?,
                u_ori: number(&self.u_ori, "--u-ori <DEG>")?,
                u_delta: number(&self.u_delta, "--u-delta <DEG>")?,
            },
            avoid_edge: Vec::new(),
            cof_radius: number(&self.cof_radius, "--cof-radius <R>")?,
        })
    }
}

/// An error answer: the command line's message (`error: ...`), status 400 for bad input.
fn failure(err: anyhow::Error) -> Response {
    let status = if err.downcast_ref::<BadInput>().is_some() {
        StatusCode::BAD_REQUEST
    } else {
        StatusCode::INTERNAL_SERVER_ERROR
    };
    (status, Json(json!({ "error": format!("error: {err:#}") }))).into_response()
}

/// Run the blocking `f` off the async workers; its error becomes an error answer.
async fn blocking<F>(f: F) -> Response
where
    F: FnOnce() -> Result<Value> + Send + 'static,
{
    match tokio::task::spawn_blocking(f).await {
        Ok(Ok(v)) => Json(v).into_response(),
        Ok(Err(e)) => failure(e),
        Err(e) => failure(anyhow!("the computation failed: {e}")),
    }
}

impl App {
    fn part(&self) -> PartFile {
        self.part.lock().expect("not poisoned").clone()
    }

    /// The analysis under `spec` of the current part, reused when asked again.
    fn computed(&self, spec: &PageSpec) -> Result<Arc<Computed>> {
        let file = self.part();
        let key = format!(
            "{}\n{}\n{}",
            file.label,
            file.text.len(),
            serde_json::to_string(spec)?
        );
        if let Some(c) = self.last.lock().expect("not poisoned").as_ref() {
            if c.key == key {
                return Ok(c.clone());
            }
        }
        let flags = spec.flags()?;
        let checked = request::check_flags(&flags)?;
        let (request, _) =
            request::analysis_of_text(&file.label, &file.stem, &file.text, &checked)?;
        let plan = request.analysis.plan();
        let c = Arc::new(Computed {
            key,
            analysis: request.analysis,
            outline: request.outline,
            plan,
        });
        *self.last.lock().expect("not poisoned") = Some(c.clone());
        Ok(c)
    }
}

/// The motion a diagram kind answers for (none for seek-avoidance).
fn motion_of(kind: DiagramKind) -> Option<Motion> {
    Motion::ALL.into_iter().find(|m| m.diagram_kind() == kind)
}

fn kind_named(name: &str) -> Result<DiagramKind> {
    DiagramKind::from_name(name).ok_or_else(|| bad(format!("no diagram kind {name:?}")))
}

/// What the page shows about the part file: its name, the file's own spec, the kinds.
fn part_info(file: &PartFile) -> Result<Value> {
    let parsed = request::parse_text(&file.label, &file.stem, &file.text)?;
    let u = parsed.u;
    let cof_radius = match &parsed.cof_region {
        CofRegion::Point => Some(0.0),
        CofRegion::Disk { radius, .. } => Some(*radius),
        CofRegion::Polygon { .. } => None,
    };
    let f = suregrasp_render::plot_frame();
    Ok(json!({
        "label": file.label,
        "name": parsed.part.name(),
        "vertices": parsed.part.len(),
        "size": part_size(&parsed.part),
        "warnings": file.warnings,
        "defaults": {
            "mu_min": u.mu_min, "mu_max": u.mu_max,
            "u_phi": u.phi, "u_ori": u.ori, "u_delta": u.delta,
            "cof_radius": cof_radius,
            "cof_region": parsed.cof_region.to_string(),
        },
        "kinds": DiagramKind::ALL.iter().map(|k| json!({
            "name": k.name(), "about": k.about(), "motion": motion_of(*k).map(|m| m.name()),
        })).collect::<Vec<_>>(),
        "frame": { "left": f.left, "top": f.top, "px_per_deg": f.px_per_deg },
    }))
}

/// The part's diameter in its units (the scale of the COF radius slider).
fn part_size(p: &suregrasp_core::part::Part) -> f64 {
    let v = p.vertices();
    let mut d: f64 = 0.0;
    for a in v {
        for b in v {
            d = d.max(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt());
        }
    }
    d
}

/// Every diagram as the SVG `plan` writes (guaranteed ones over the faint nominal), and the
/// ranking.
fn analyze(c: &Computed) -> Result<Value> {
    let a = &c.analysis;
    let nominal = a.uncertain().then(|| a.nominal().diagrams());
    let mut diagrams = Vec::new();
    for (i, d) in c.plan.diagrams.iter().enumerate() {
        let (svg, _) = crate::documents::diagram_documents(
            a,
            Some(&c.outline),
            d,
            nominal.as_ref().map(|n| &n[i]),
            None,
        )?;
        diagrams.push(json!({
            "kind": d.kind.name(),
            "about": d.kind.about(),
            "motion": motion_of(d.kind).map(|m| m.name()),
            "regions": d.regions.len(),
            "svg": svg,
        }));
    }
    let ranking: Vec<Value> = c
        .plan
        .ranked()
        .into_iter()
        .map(|(kind, cand)| {
            json!({
                "overall_rank": cand.overall_rank,
                "grasp_type": kind,
                "motion": kind_named(kind).ok().and_then(motion_of).map(|m| m.name()),
                "label": cand.label.to_string(),
                "delta": cand.mv.delta,
                "phi": cand.mv.phi,
                "margin_deg": cand.margin_deg,
                "firmness_deg": cand.quality.firmness_deg,
                "balance": cand.quality.balance,
                "final_phi": cand.final_phi,
            })
        })
        .collect();
    let u = a.spec().uncertainty;
    Ok(json!({
        "diagrams": diagrams,
        "ranking": ranking,
        "recommended": c.plan.recommended.as_ref().map(|r| r.why.clone()),
        "uncertain": a.uncertain(),
        "uncertainty": u.to_string(),
        "cof_region": a.spec().cof.to_string(),
        "cof_point": a.spec().cof.is_point(),
        "rect": [u.delta, u.phi_total()],
    }))
}

#[derive(Deserialize)]
struct MoveRequest {
    #[serde(default)]
    spec: PageSpec,
    kind: Option<String>,
    motion: Option<String>,
    delta: f64,
    phi: f64,
}

impl MoveRequest {
    fn checked(&self) -> Result<(f64, f64)> {
        let phi = request::check_phi("--phi", self.phi)?;
        let delta = request::check_angle("--delta", self.delta)?;
        Ok((delta, phi))
    }
}

/// The `query` answer at a move of one diagram (for seek-avoidance, which no motion
/// executes, only where the move lies).
fn query(c: &Computed, r: &MoveRequest) -> Result<Value> {
    let kind = kind_named(r.kind.as_deref().unwrap_or("push-stability"))?;
    let (delta, phi) = r.checked()?;
    let d = c
        .plan
        .diagrams
        .iter()
        .find(|d| d.kind == kind)
        .context("every kind is planned")?;
    let (location, label) = match d.locate(delta, phi) {
        Location::Inside(i) => ("inside", Some(d.regions[i].label.to_string())),
        // (On a boundary, or in no region.)
        Location::Boundary => ("none", None),
        Location::Outside => ("invalid", None),
    };
    let answer = match motion_of(kind) {
        Some(m) => {
            let mv = Move { delta, phi };
            // `Analysis::query`'s answer, on the diagram already computed.
            let mut report = suregrasp_core::report::query(c.analysis.part(), d, m, mv);
            c.analysis.explain_into(&mut report, m, mv);
            let line = crate::documents::query_line(&c.analysis, report, r.phi)?;
            serde_json::from_str::<Value>(&line)?
        }
        None => Value::Null,
    };
    let margin = match location {
        "inside" => d.margin(delta, phi),
        _ => 0.0,
    };
    let u = c.analysis.spec().uncertainty;
    Ok(json!({
        "kind": kind.name(),
        "delta": delta,
        "phi": phi,
        "location": location,
        "label": label,
        "margin_deg": margin,
        "query": answer,
        "rect": [u.delta, u.phi_total()],
    }))
}

/// One move in the physics simulation, as `simulate` runs it (the part at the spec's lowest
/// friction coefficient, its own COF), with every snapshot in millimetres.
fn simulate(c: &Computed, r: &MoveRequest) -> Result<Value> {
    let motion = match r.motion.as_deref() {
        Some(name) => Motion::from_name(name).ok_or_else(|| bad(format!("no motion {name:?}")))?,
        None => motion_of(kind_named(r.kind.as_deref().unwrap_or("push-stability"))?)
            .ok_or_else(|| bad("the seek-avoidance diagram has no motion to simulate".into()))?,
    };
    let (delta, phi) = r.checked()?;
    if !(delta > 0.0 && delta < 180.0) {
        return Err(bad(format!(
            "--delta: the fingers move into the part, so 0 < delta < 180; got {delta}"
        )));
    }
    let part = c.analysis.part();
    let table_mu = crate::simulate::DEFAULT_TABLE_MU;
    let res = suregrasp_sim::simulate(
        part,
        &suregrasp_sim::Move {
            motion,
            phi,
            delta,
            delay: None,
        },
        suregrasp_sim::Friction {
            finger_mu: part.mu(),
            table_mu,
        },
        &suregrasp_sim::Settings {
            snapshot_every_s: ANIMATION_FRAME_S,
            ..suregrasp_sim::Settings::default()
        },
    )
    .map_err(crate::simulate::sim_error)?;
    let mm = res.trajectory.scale_m_per_unit * 1000.0;
    let outline: Vec<[f64; 2]> = part
        .vertices()
        .iter()
        .map(|p| [p[0] * mm, p[1] * mm])
        .collect();
    let frames: Vec<Value> = res
        .snapshots
        .iter()
        .map(|s| {
            json!({
                "t": s.time_s,
                "travel_mm": s.normal_travel * 1000.0,
                "x": s.part.x * 1000.0,
                "y": s.part.y * 1000.0,
                "yaw": s.part.yaw,
                "fingers": s.finger_faces.iter().map(|f| f.map(|p| [p[0] * 1000.0, p[1] * 1000.0])).collect::<Vec<_>>(),
            })
        })
        .collect();
    let prediction = c.analysis.query(motion, Move { delta, phi });
    let label = match c.analysis.diagram(motion.diagram_kind()).locate(delta, phi) {
        Location::Inside(i) => Some(c.analysis.diagram(motion.diagram_kind()).regions[i].label),
        _ => None,
    };
    Ok(json!({
        "motion": motion.name(),
        "delta": delta,
        "phi": phi,
        "mu": part.mu(),
        "table_mu": table_mu,
        "state": res.end.name(),
        "simulated": suregrasp_sim::validate::outcome_name(&res),
        "final_phi": res.final_phi,
        "sim_time_s": res.trajectory.sim_time_s,
        "normal_travel_mm": res.trajectory.normal_travel_m * 1000.0,
        "outline_mm": outline,
        "cof_mm": [part.cof()[0] * mm, part.cof()[1] * mm],
        "frames": frames,
        "prediction": prediction,
        "agrees": suregrasp_sim::validate::agrees(label, &res),
    }))
}

async fn get_part(State(app): State<Arc<App>>) -> Response {
    blocking(move || part_info(&app.part())).await
}

/// A dropped part file: parsed as the command line parses `PART`, named by its file name.
async fn post_part(State(app): State<Arc<App>>, headers: HeaderMap, body: Bytes) -> Response {
    let name = headers
        .get("x-file-name")
        .and_then(|v| v.to_str().ok())
        .map(percent_decoded)
        .map(|s| s.rsplit(['/', '\\']).next().unwrap_or(&s).to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "dropped.json".into());
    blocking(move || {
        let stem = request::stem_of(std::path::Path::new(&name));
        let text = request::text_of_bytes(&name, body.to_vec())?;
        // The file and its own spec, as the command line would find them.
        let none = SpecArgs::default();
        let (_, warnings) =
            request::analysis_of_text(&name, &stem, &text, &request::check_flags(&none)?)?;
        let file = PartFile {
            label: name,
            stem,
            text,
            warnings,
        };
        let info = part_info(&file)?;
        *app.part.lock().expect("not poisoned") = file;
        *app.last.lock().expect("not poisoned") = None;
        Ok(info)
    })
    .await
}

/// A header value as the page sends a file name (`encodeURIComponent`), decoded; bytes that
/// are not UTF-8 are replaced.
fn percent_decoded(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        match (
            b[i],
            b.get(i + 1).copied().and_then(hex),
            b.get(i + 2).copied().and_then(hex),
        ) {
            (b'%', Some(h), Some(l)) => {
                out.push((h * 16 + l) as u8);
                i += 3;
            }
            (c, _, _) => {
                out.push(c);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[derive(Deserialize)]
struct AnalyzeRequest {
    #[serde(default)]
    spec: PageSpec,
}

async fn post_analyze(State(app): State<Arc<App>>, Json(r): Json<AnalyzeRequest>) -> Response {
    blocking(move || analyze(&*app.computed(&r.spec)?)).await
}

async fn post_query(State(app): State<Arc<App>>, Json(r): Json<MoveRequest>) -> Response {
    blocking(move || query(&*app.computed(&r.spec)?, &r)).await
}

async fn post_simulate(State(app): State<Arc<App>>, Json(r): Json<MoveRequest>) -> Response {
    blocking(move || simulate(&*app.computed(&r.spec)?, &r)).await
}

fn asset(kind: &'static str, body: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, kind),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        body,
    )
        .into_response()
}

fn router(app: Arc<App>) -> Router {
    Router::new()
        .route(
            "/",
            get(|| async { asset("text/html; charset=utf-8", INDEX_HTML) }),
        )
        .route(
            "/app.js",
            get(|| async { asset("text/javascript; charset=utf-8", APP_JS) }),
        )
        .route(
            "/app.css",
            get(|| async { asset("text/css; charset=utf-8", APP_CSS) }),
        )
        .route(
            "/favicon.ico",
            get(|| async { StatusCode::NO_CONTENT.into_response() }),
        )
        .route("/api/part", get(get_part).post(post_part))
        .route("/api/analyze", axum::routing::post(post_analyze))
        .route("/api/query", axum::routing::post(post_query))
        .route("/api/simulate", axum::routing::post(post_simulate))
        .layer(DefaultBodyLimit::max(MAX_UPLOAD))
        .with_state(app)
}

/// Serve the viewer on `addr` (loopback only) until Ctrl-C; `ready` is told the address
/// bound (the port chosen when `addr`'s is 0).
fn serve(
    app: Arc<App>,
    addr: SocketAddr,
    ready: impl FnOnce(SocketAddr) -> Result<()>,
) -> Result<()> {
    if !addr.ip().is_loopback() || addr.ip() != std::net::IpAddr::V4(Ipv4Addr::LOCALHOST) {
        return Err(bad(format!("{addr}: the viewer binds 127.0.0.1 only")));
    }
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .context("cannot start the server's runtime")?;
    rt.block_on(async move {
        let listener = tokio::net::TcpListener::bind(addr).await.map_err(|e| {
            anyhow!("cannot listen on {addr}: {e} (choose another --port; 0 picks a free one)")
        })?;
        let bound = listener.local_addr()?;
        ready(bound)?;
        axum::serve(listener, router(app))
            .with_graceful_shutdown(async {
                let _ = tokio::signal::ctrl_c().await;
            })
            .await
            .context("the server failed")
    })
}

/// `suregrasp view PART [--port P] [--host 127.0.0.1]`.
pub fn view(a: &ViewArgs, out: &mut Out) -> Result<ExitCode> {
    let addr = bind_address(&a.host, a.port)?;
    let label = a.part.display().to_string();
    let text = request::read_text(&a.part)?;
    // The file must be one the command line accepts, before anything is served.
    let none = SpecArgs::default();
    let (_, warnings) = request::analysis_of_text(
        &label,
        &request::stem_of(&a.part),
        &text,
        &request::check_flags(&none)?,
    )?;
    for w in &warnings {
        eprintln!("warning: {label}: {w}");
    }
    let app = Arc::new(App {
        part: Mutex::new(PartFile {
            label: label.clone(),
            stem: request::stem_of(&a.part),
            text,
            warnings,
        }),
        last: Mutex::new(None),
    });
    serve(app, addr, |bound| {
        out.line(&format!(
            "suregrasp view: http://{bound}/ ({label}; Ctrl-C stops)"
        ))
    })?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_loopback_is_accepted() {
        assert_eq!(
            bind_address("127.0.0.1", 80).unwrap(),
            SocketAddr::from(([127, 0, 0, 1], 80))
        );
        assert!(bind_address("localhost", 0).unwrap().ip().is_loopback());
        for host in [
            "0.0.0.0",
            "::",
            "::1",
            "192.168.1.10",
            "10.0.0.1",
            "example.com",
            "",
        ] {
            let e = bind_address(host, 8750).unwrap_err();
            assert!(e.downcast_ref::<BadInput>().is_some(), "{host}");
            assert!(e.to_string().contains("127.0.0.1 only"), "{e}");
        }
        // The server itself refuses any other address, whoever calls it.
        let app = Arc::new(App {
            part: Mutex::new(PartFile {
                label: "x".into(),
                stem: "x".into(),
                text: String::new(),
                warnings: Vec::new(),
            }),
            last: Mutex::new(None),
        });
        for addr in ["0.0.0.0:0", "127.0.0.2:0", "[::1]:0"] {
            let addr: SocketAddr = addr.parse().unwrap();
            let e = serve(app.clone(), addr, |_| panic!("bound {addr}")).unwrap_err();
            assert!(e.to_string().contains("127.0.0.1 only"), "{e}");
        }
    }

    #[test]
    fn file_names_are_decoded() {
        assert_eq!(percent_decoded("bad%20part%C3%A9.json"), "bad parté.json");
        assert_eq!(percent_decoded("50%.json"), "50%.json");
        assert_eq!(percent_decoded("%zz"), "%zz");
    }

    #[test]
    fn fields_read_like_their_flags() {
        let s = PageSpec {
            u_phi: "abc".into(),
            ..PageSpec::default()
        };
        assert_eq!(
            s.flags().unwrap_err().to_string(),
            "invalid value 'abc' for '--u-phi <DEG>': invalid float literal"
        );
        let s = PageSpec {
            mu_min: "0.1".into(),
            ..PageSpec::default()
        };
        assert!(s.flags().unwrap_err().to_string().contains("--mu-max"));
        let s = PageSpec {
            mu_min: " 0.1".into(),
            mu_max: "0.3 ".into(),
            u_delta: "5".into(),
            ..PageSpec::default()
        };
        let f = s.flags().unwrap();
        assert_eq!(
            (f.u.mu_min, f.u.mu_max, f.u.u_delta, f.u.u_phi),
            (Some(0.1), Some(0.3), Some(5.0), None)
        );
    }
}
