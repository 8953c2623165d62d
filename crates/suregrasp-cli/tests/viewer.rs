//! `suregrasp view` in a real headless browser: Debian's `chromium` driven through
//! `chromium-driver` (WebDriver, with fantoccini), against the real binary serving on
//! 127.0.0.1. Every answer the page shows is compared with the core's own (`Analysis::query`
//! at the move the page says it clicked) and every error message with the command line's.
//! Screenshots are written to `target/viewer-screenshots/` and checked loosely (size, not
//! blank, a few colours). Every wait is bounded; the whole browser test is too.
//!
//! `.ci/run` installs chromium and chromium-driver; without them this test fails saying so.

mod common;

use common::{parts_dir, run, run_in};
use fantoccini::actions::{InputSource, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{json, Value};
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::Move;
use suregrasp_core::motion::Motion;
use suregrasp_core::part::Part;
use suregrasp_core::report::QueryReport;
use suregrasp_core::uncertainty::Uncertainty;

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// The whole browser session must finish within this.
const TEST_LIMIT: Duration = Duration::from_secs(240);
/// Any one wait for the page.
const WAIT: Duration = Duration::from_secs(30);
const WINDOW: (u32, u32) = (1600, 1100);

/// A child process killed when dropped (the test's own, by its id).
struct Killed(Child);
impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// `suregrasp view PART --port 0`, and the URL it printed.
fn start_viewer(part: &Path) -> (Killed, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_suregrasp"))
        .args(["view", part.to_str().unwrap(), "--port", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start suregrasp view");
    let stdout = child.stdout.take().unwrap();
    let child = Killed(child);
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let _ = BufReader::new(stdout).read_line(&mut line);
        let _ = tx.send(line);
    });
    let line = rx
        .recv_timeout(Duration::from_secs(30))
        .expect("suregrasp view printed its address within 30 s");
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://"))
        .unwrap_or_else(|| panic!("no URL in {line:?}"))
        .to_string();
    assert!(url.starts_with("http://127.0.0.1:"), "{url}");
    (child, url)
}

/// A free loopback port (bound and released).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// chromedriver on a free loopback port, once it answers.
fn start_chromedriver() -> (Killed, u16) {
    for exe in [CHROMIUM, CHROMEDRIVER] {
        assert!(
            Path::new(exe).exists(),
            "{exe} is missing: install Debian's chromium and chromium-driver (.ci/run does)"
        );
    }
    let port = free_port();
    let child = Command::new(CHROMEDRIVER)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start chromedriver");
    let child = Killed(child);
    let t0 = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            t0.elapsed() < WAIT,
            "chromedriver did not listen within 30 s"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    (child, port)
}

fn screenshots_dir() -> PathBuf {
    // target/ of the workspace (CARGO_MANIFEST_DIR is crates/suregrasp-cli).
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/viewer-screenshots");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A decoded screenshot.
struct Shot {
    w: usize,
    h: usize,
    rgba: Vec<u8>,
}

impl Shot {
    fn px(&self, x: usize, y: usize) -> [u8; 3] {
        let i = (y * self.w + x) * 4;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2]]
    }
    /// Pixels in the box `[x0, x1) x [y0, y1)` (clamped) within `tol` of `rgb` per channel.
    fn count_near(&self, rgb: [u8; 3], tol: u8, area: [usize; 4]) -> usize {
        let [x0, y0, x1, y1] = area;
        let mut n = 0;
        for y in y0..y1.min(self.h) {
            for x in x0..x1.min(self.w) {
                let p = self.px(x, y);
                if (0..3).all(|k| p[k].abs_diff(rgb[k]) <= tol) {
                    n += 1;
                }
            }
        }
        n
    }
    fn distinct_colours(&self) -> usize {
        let mut seen = std::collections::HashSet::new();
        for c in self.rgba.chunks_exact(4) {
            seen.insert([c[0] >> 3, c[1] >> 3, c[2] >> 3]);
        }
        seen.len()
    }
    fn everywhere(&self) -> [usize; 4] {
        [0, 0, self.w, self.h]
    }
}

/// Take a screenshot, save it as `name.png`, decode it and check the loose facts every
/// screenshot of the page has: the window's size, not blank, the header's colour on top.
async fn screenshot(c: &Client, name: &str) -> Shot {
    let bytes = c.screenshot().await.expect("screenshot");
    let path = screenshots_dir().join(format!("{name}.png"));
    std::fs::write(&path, &bytes).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    assert_eq!(info.bit_depth, png::BitDepth::Eight, "{name}");
    let rgba = match info.color_type {
        png::ColorType::Rgba => buf[..info.buffer_size()].to_vec(),
        png::ColorType::Rgb => buf[..info.buffer_size()]
            .chunks_exact(3)
            .flat_map(|p| [p[0], p[1], p[2], 255])
            .collect(),
        other => panic!("{name}: unexpected PNG colour type {other:?}"),
    };
    let shot = Shot {
        w: info.width as usize,
        h: info.height as usize,
        rgba,
    };
    let (vw, vh) = viewport(c).await;
    assert_eq!((shot.w, shot.h), (vw, vh), "{name}: the viewport's size");
    assert!(
        shot.distinct_colours() > 40,
        "{name}: nearly blank ({} colours)",
        shot.distinct_colours()
    );
    // The header bar (#1f3b5a) across the top.
    let header = shot.count_near([0x1f, 0x3b, 0x5a], 6, [0, 0, shot.w, 30]);
    assert!(header > shot.w * 10, "{name}: no header ({header} px)");
    shot
}

async fn viewport(c: &Client) -> (usize, usize) {
    let v = js(c, "return [window.innerWidth, window.innerHeight];").await;
    (
        v[0].as_u64().unwrap() as usize,
        v[1].as_u64().unwrap() as usize,
    )
}

async fn js(c: &Client, script: &str) -> Value {
    c.execute(script, vec![])
        .await
        .unwrap_or_else(|e| panic!("script failed: {e}: {script}"))
}

/// Wait (bounded) until `script` returns true.
async fn wait_until(c: &Client, what: &str, script: &str) {
    let t0 = Instant::now();
    loop {
        if js(c, script).await == Value::Bool(true) {
            return;
        }
        if t0.elapsed() > WAIT {
            let errors = js(c, "return window.__viewErrors;").await;
            let shown = js(c, "return document.getElementById('error').textContent;").await;
            panic!(
                "timed out waiting for {what} ({script}); page errors {errors}, error box {shown}"
            );
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

async fn counter(c: &Client, name: &str) -> u64 {
    js(c, &format!("return window.__view.{name};"))
        .await
        .as_u64()
        .unwrap()
}

async fn text_of(c: &Client, css: &str) -> String {
    c.find(Locator::Css(css))
        .await
        .unwrap_or_else(|e| panic!("{css}: {e}"))
        .text()
        .await
        .unwrap()
}

/// chromedriver's browser log (its `se/log` command): every console message and failed load.
#[derive(Debug)]
struct BrowserLog;
impl fantoccini::wd::WebDriverCompatibleCommand for BrowserLog {
    fn endpoint(
        &self,
        base: &url::Url,
        session: Option<&str>,
    ) -> Result<url::Url, url::ParseError> {
        base.join(&format!("session/{}/se/log", session.unwrap_or("")))
    }
    fn method_and_body(&self, _: &url::Url) -> (http::Method, Option<String>) {
        (
            http::Method::POST,
            Some(json!({"type": "browser"}).to_string()),
        )
    }
}

/// No error on the page: none caught by the page's own handlers, none in the browser's log
/// since the last look.
async fn assert_no_console_errors(c: &Client, when: &str) {
    assert_console_errors(c, when, &[]).await;
}

/// As [`assert_no_console_errors`], except exactly the refusals `expected` (the route of each
/// bad request the test made, answered 400 with the message, which the browser logs).
async fn assert_console_errors(c: &Client, when: &str, expected: &[&str]) {
    let errors = js(c, "return window.__viewErrors;").await;
    assert_eq!(errors, json!([]), "{when}: page errors");
    let log = c.issue_cmd(BrowserLog).await.expect("the browser log");
    let severe: Vec<&Value> = log
        .as_array()
        .expect("log entries")
        .iter()
        .filter(|e| e["level"] == "SEVERE")
        .collect();
    let refusals: Vec<String> = severe
        .iter()
        .filter_map(|e| {
            let m = e["message"].as_str()?;
            let route = m.split_whitespace().next()?.splitn(4, '/').nth(3)?;
            (e["source"] == "network" && m.ends_with("status of 400 (Bad Request)"))
                .then(|| format!("/{route}"))
        })
        .collect();
    assert_eq!(refusals, expected, "{when}: refused requests {severe:?}");
    assert_eq!(
        severe.len(),
        refusals.len(),
        "{when}: console errors {severe:?}"
    );
}

/// The viewport point of the move `(delta, phi)` in the diagram on the page: the renderer's
/// plot frame in SVG units, then the SVG element's box on the screen (computed here, not by
/// the page).
async fn client_point(c: &Client, delta: f64, phi: f64) -> (f64, f64) {
    let v = js(
        c,
        "const s = document.querySelector('#diagram svg'); const r = s.getBoundingClientRect(); \
         const b = s.viewBox.baseVal; return [r.left, r.top, r.width, r.height, b.x, b.y, b.width, b.height];",
    )
    .await;
    let n: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let [x, y] = suregrasp_render::plot_frame().to_svg(delta, phi);
    (
        n[0] + (x - n[4]) * n[2] / n[6],
        n[1] + (y - n[5]) * n[3] / n[7],
    )
}

async fn click_at(c: &Client, x: f64, y: f64) {
    let mouse = MouseActions::new("mouse".into())
        .then(PointerAction::MoveTo {
            duration: None,
            x: x.round(),
            y: y.round(),
        })
        .then(PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        })
        .then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
    c.perform_actions(mouse).await.expect("click");
}

fn triangle() -> Part {
    Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap()
    .0
}

/// The marked move as the page reports it: its (delta, phi), guaranteed, margin text,
/// outcome text.
async fn pinned(c: &Client) -> (f64, f64, bool, String, String) {
    let v = js(
        c,
        "const p = document.getElementById('pinned-info'); const t = (s) => { const e = p.querySelector(s); return e ? e.textContent : ''; }; \
         return [Number(p.dataset.delta), Number(p.dataset.phi), p.dataset.guaranteed, t('.margin'), t('.outcome')];",
    )
    .await;
    (
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2] == "true",
        v[3].as_str().unwrap().to_string(),
        v[4].as_str().unwrap().to_string(),
    )
}

fn check_answer(page: &(f64, f64, bool, String, String), q: &QueryReport, outcome: &str) {
    assert!(q.guaranteed, "{q:?}");
    assert_eq!(page.2, q.guaranteed);
    assert_eq!(page.3, format!("{:.2}°", q.margin_deg), "margin");
    assert_eq!(page.4, outcome);
}

/// The error line the command line prints for `args` (run in `dir`).
fn cli_error(dir: &Path, args: &[&str]) -> String {
    let r = run_in(Some(dir), args);
    assert_eq!(r.code, 2, "{}", r.stderr);
    r.stderr.lines().next().unwrap().to_string()
}

async fn session(url: &str) -> (Killed, Client, tempfile::TempDir) {
    let (driver, port) = start_chromedriver();
    let profile = tempfile::tempdir().unwrap();
    let args = vec![
        "--headless".to_string(),
        "--no-sandbox".into(),
        "--disable-gpu".into(),
        "--disable-quic".into(),
        "--no-first-run".into(),
        "--disable-background-networking".into(),
        "--disable-component-update".into(),
        "--disable-sync".into(),
        "--hide-scrollbars".into(),
        format!("--window-size={},{}", WINDOW.0, WINDOW.1),
        format!("--user-data-dir={}", profile.path().display()),
    ];
    let mut caps = serde_json::Map::new();
    caps.insert(
        "goog:chromeOptions".into(),
        json!({ "binary": CHROMIUM, "args": args }),
    );
    caps.insert("goog:loggingPrefs".into(), json!({ "browser": "ALL" }));
    let connector = hyper_util::client::legacy::connect::HttpConnector::new();
    let client = tokio::time::timeout(
        WAIT,
        ClientBuilder::new(connector)
            .capabilities(caps)
            .connect(&format!("http://127.0.0.1:{port}")),
    )
    .await
    .expect("a browser session within 30 s")
    .expect("a browser session");
    client.goto(url).await.expect("open the page");
    (driver, client, profile)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_viewer_in_a_headless_browser() {
    let (_viewer, url) = start_viewer(&parts_dir().join("triangle.json"));
    let (_driver, c, _profile) = session(&url).await;
    let result = tokio::time::timeout(TEST_LIMIT, browse(&c)).await;
    let _ = c.close().await;
    result.expect("the browser test finished within its time limit");
}

async fn browse(c: &Client) {
    let tri = triangle();
    // 1. The page loads, every diagram renders, no console error.
    wait_until(
        c,
        "the first analysis",
        "return window.__view.analyses >= 1;",
    )
    .await;
    let tabs = js(
        c,
        "return [...document.querySelectorAll('#tabs button')].map(b => b.dataset.kind);",
    )
    .await;
    assert_eq!(
        tabs,
        json!([
            "push-stability",
            "seek-avoidance",
            "offset-grasp",
            "offset-grasp-plane2",
            "squeeze-grasp",
            "push-grasp"
        ])
    );
    // The squeeze-grasp diagram first, with its two regions drawn as paths.
    let regions = js(
        c,
        "return document.querySelectorAll('#diagram svg path.region').length;",
    )
    .await;
    assert!(regions.as_u64().unwrap() >= 2, "{regions}");
    assert!(text_of(c, "#part-label").await.contains("triangle.json"));
    let rows = js(
        c,
        "return document.querySelectorAll('#ranking tbody tr').length;",
    )
    .await;
    assert_eq!(
        rows.as_u64().unwrap() as usize,
        Analysis::new(&tri, &Spec::nominal(&tri))
            .unwrap()
            .plan()
            .ranked()
            .len()
    );
    assert_no_console_errors(c, "after loading").await;
    let shot = screenshot(c, "01-loaded").await;
    // The squeeze-grasp regions' pastel fills somewhere on the page (light blue of (e1,V3)).
    let coloured = (0..shot.h)
        .step_by(2)
        .flat_map(|y| (0..shot.w).step_by(2).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = shot.px(x, y);
            p[2] > 200 && p[0] < 215 && p[2] - p[0].min(p[2]) > 25
        })
        .count();
    assert!(coloured > 2000, "the diagram's blue region: {coloured} px");

    // 2. The push-stability diagram; a click at (delta 45, phi 230): guaranteed, settles on e2,
    // with the core's margin at the move the page located.
    c.find(Locator::Css("#tabs button[data-kind='push-stability']"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_until(
        c,
        "the push-stability diagram",
        "return document.querySelector('#diagram svg').dataset.kind === 'push-stability';",
    )
    .await;
    let q0 = counter(c, "queries").await;
    let (x, y) = client_point(c, 45.0, 230.0).await;
    click_at(c, x, y).await;
    wait_until(c, "the click's answer", &format!("return window.__view.queries > {q0} && document.getElementById('pinned-info').dataset.delta !== undefined;")).await;
    let page = pinned(c).await;
    assert!(
        (page.0 - 45.0).abs() < 0.7 && (page.1 - 230.0).abs() < 0.7,
        "clicked at {page:?}"
    );
    let nominal = Analysis::new(&tri, &Spec::nominal(&tri)).unwrap();
    let q = nominal.query(
        Motion::Push,
        Move {
            delta: page.0,
            phi: page.1,
        },
    );
    check_answer(&page, &q, "e2");
    assert_eq!(
        q.outcome.as_ref().unwrap().plane1.as_ref().unwrap(),
        &suregrasp_core::report::FeatureRef::edge_of(&tri, 1)
    );
    // The pinned mark is drawn on the plot.
    let marks = js(
        c,
        "return document.querySelectorAll('#view-overlay .pinned').length;",
    )
    .await;
    assert!(marks.as_u64().unwrap() >= 1);
    // Hovering elsewhere answers too (a region the core puts there).
    let (hx, hy) = client_point(c, 120.0, 20.0).await;
    let mouse = MouseActions::new("mouse".into()).then(PointerAction::MoveTo {
        duration: None,
        x: hx.round(),
        y: hy.round(),
    });
    c.perform_actions(mouse).await.unwrap();
    // (The answer for the click's own position may still arrive first.)
    wait_until(
        c,
        "the hover answer",
        "return document.getElementById('hover-info').textContent.startsWith('push at δ 1');",
    )
    .await;
    let hover = text_of(c, "#hover-info").await;
    let hovered: Vec<f64> = hover["push at δ ".len()..]
        .split(['°', 'φ', ',', ':'])
        .filter_map(|t| t.trim().parse().ok())
        .take(2)
        .collect();
    let hq = nominal.query(
        Motion::Push,
        Move {
            delta: hovered[0],
            phi: hovered[1],
        },
    );
    assert!(
        (hovered[0] - 120.0).abs() < 0.7 && (hovered[1] - 20.0).abs() < 0.7,
        "{hover}"
    );
    assert_eq!(
        hover.contains(": guaranteed"),
        hq.guaranteed,
        "{hover} vs {hq:?}"
    );

    // 3. The animation of the click's move plays: the frame counter advances, and the run ends
    // with e2 flat (as `simulate` says).
    wait_until(c, "the simulation", "return window.__view.sims >= 1;").await;
    let frames = |s: String| -> (usize, usize) {
        let t: Vec<usize> = s
            .trim_start_matches("frame ")
            .split(" / ")
            .map(|n| n.parse().unwrap())
            .collect();
        (t[0], t[1])
    };
    let (f1, n) = frames(text_of(c, "#frame-counter").await);
    assert!(n >= 5, "only {n} frames");
    tokio::time::sleep(Duration::from_millis(700)).await;
    let t_mid = text_of(c, "#anim-time").await;
    screenshot(c, "02-push-clicked-animating").await;
    let (f2, _) = frames(text_of(c, "#frame-counter").await);
    assert!(
        f2 > f1,
        "the animation did not advance: frame {f1} then {f2}"
    );
    wait_until(
        c,
        "the last frame",
        &format!(
            "return document.getElementById('frame-counter').textContent === 'frame {n} / {n}';"
        ),
    )
    .await;
    let t_end = text_of(c, "#anim-time").await;
    assert_ne!(t_mid, t_end);
    let outcome = text_of(c, "#anim-outcome").await;
    assert!(
        outcome.contains("stable, e2") && outcome.contains("(agrees)"),
        "{outcome}"
    );
    let shot = screenshot(c, "03-push-animated").await;
    // The part drawn in the canvas (its fill over white) and the marked move's red on the plot.
    let canvas = js(c, "const r = document.getElementById('anim').getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom];").await;
    let cv: Vec<usize> = canvas
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap().max(0.0) as usize)
        .collect();
    let part_px = shot.count_near([0xc7, 0xd3, 0xe6], 12, [cv[0], cv[1], cv[2], cv[3]]);
    assert!(part_px > 200, "the part in the animation: {part_px} px");
    let finger_px = shot.count_near([0xbb, 0x33, 0x33], 10, [cv[0], cv[1], cv[2], cv[3]]);
    assert!(
        finger_px > 100,
        "the finger in the animation: {finger_px} px"
    );
    assert!(
        shot.count_near([0xb3, 0x12, 0x2e], 12, shot.everywhere()) > 10,
        "the marked move"
    );
    assert_no_console_errors(c, "after the animation").await;

    // 4. A slider: the part orientation bound to 30 degrees (60 steps of 0.5 with the arrow
    // key). The guaranteed region changes, and the marked move's margin is the core's under
    // that bound.
    let before = js(c, "return [...document.querySelectorAll('#diagram svg path.region')].map(p => p.getAttribute('d')).join('|');").await;
    let a0 = counter(c, "analyses").await;
    let slider = c.find(Locator::Id("f-u_ori-range")).await.unwrap();
    let right: String = std::iter::repeat_n('\u{E014}', 40).collect();
    slider.send_keys(&right).await.unwrap();
    wait_until(
        c,
        "the recomputed diagrams",
        &format!("return window.__view.analyses > {a0} && window.__view.lastSpec.u_ori === '20';"),
    )
    .await;
    assert_eq!(
        js(c, "return document.getElementById('f-u_ori').value;").await,
        json!("20")
    );
    let ori = 20.0;
    let after = js(c, "return [...document.querySelectorAll('#diagram svg path.region')].map(p => p.getAttribute('d')).join('|');").await;
    assert_ne!(before, after, "the guaranteed region did not change");
    let nominal_layer = js(
        c,
        "return document.querySelectorAll('#diagram svg g.nominal').length;",
    )
    .await;
    assert_eq!(
        nominal_layer,
        json!(1),
        "the nominal diagram drawn faintly beneath"
    );
    let u = Uncertainty {
        ori,
        ..Uncertainty::exact(0.25)
    };
    let guaranteed = Analysis::new(&tri, &Spec::under(u)).unwrap();
    let q = guaranteed.query(
        Motion::Push,
        Move {
            delta: page.0,
            phi: page.1,
        },
    );
    wait_until(c, "the re-asked marked move", &format!("return document.querySelector('#pinned-info .margin') !== null && document.querySelector('#pinned-info .margin').textContent === '{:.2}°';", q.margin_deg)).await;
    let page2 = pinned(c).await;
    check_answer(&page2, &q, "e2");
    assert!(
        q.margin_deg
            < nominal
                .query(
                    Motion::Push,
                    Move {
                        delta: page.0,
                        phi: page.1
                    }
                )
                .margin_deg
    );
    // A move the bound leaves unguaranteed: the hover gives the query's own reason.
    let (hx, hy) = client_point(c, 45.0, 272.0).await;
    let mouse = MouseActions::new("mouse".into()).then(PointerAction::MoveTo {
        duration: None,
        x: hx.round(),
        y: hy.round(),
    });
    c.perform_actions(mouse).await.unwrap();
    wait_until(
        c,
        "the unguaranteed hover",
        "return document.getElementById('hover-info').textContent.includes('not guaranteed');",
    )
    .await;
    let hover = text_of(c, "#hover-info").await;
    let at: Vec<f64> = hover["push at δ ".len()..]
        .split(['°', 'φ', ',', ':'])
        .filter_map(|t| t.trim().parse().ok())
        .take(2)
        .collect();
    let hq = guaranteed.query(
        Motion::Push,
        Move {
            delta: at[0],
            phi: at[1],
        },
    );
    assert!(!hq.guaranteed, "{hq:?}");
    if let Some(why) = &hq.why {
        assert!(hover.contains(&why.sentence), "{hover} vs {}", why.sentence);
    }
    screenshot(c, "04-slider-ori").await;

    // 5. A ranking row marks its move (and switches to its diagram).
    c.find(Locator::Css("#ranking tbody tr"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    wait_until(c, "the row's move", "return document.querySelector('#ranking tbody tr.marked') !== null && document.querySelectorAll('#view-overlay .pinned').length > 0;").await;
    let row = js(c, "const r = document.querySelector('#ranking tbody tr'); return [r.dataset.kind, Number(r.dataset.delta), Number(r.dataset.phi)];").await;
    let shown = js(
        c,
        "return document.querySelector('#diagram svg').dataset.kind;",
    )
    .await;
    assert_eq!(shown, row[0]);
    let plan = guaranteed.plan();
    let (kind, best) = plan.ranked()[0];
    assert_eq!(row[0], json!(kind));
    assert_eq!(
        (row[1].as_f64().unwrap(), row[2].as_f64().unwrap()),
        (best.mv.delta, best.mv.phi)
    );

    assert_no_console_errors(c, "before the bad inputs").await;

    // 6. Bad input gets the command line's message: a field, then dropped part files.
    let dir = tempfile::tempdir().unwrap();
    let field = c.find(Locator::Id("f-u_phi")).await.unwrap();
    field.clear().await.unwrap();
    field.send_keys("abc").await.unwrap();
    let expected = cli_error(
        dir.path(),
        &[
            "query",
            parts_dir().join("triangle.json").to_str().unwrap(),
            "--motion",
            "push",
            "--phi",
            "0",
            "--delta",
            "90",
            "--u-phi",
            "abc",
        ],
    );
    wait_until(
        c,
        "the field's error",
        "return !document.getElementById('error').hidden;",
    )
    .await;
    assert_eq!(text_of(c, "#error").await, expected);
    field.clear().await.unwrap();
    field.send_keys("0").await.unwrap();
    wait_until(
        c,
        "the error cleared",
        "return document.getElementById('error').hidden;",
    )
    .await;
    for (name, text) in [
        (
            "bad-part.json",
            r#"{"vertices": [[0, 0], [1, 0]], "mu": 0.25}"#,
        ),
        (
            "syntax.json",
            "{\n  \"vertices\": [[0, 0], [1, 0], [0, 1]],\n  \"mu\": \n}\n",
        ),
        (
            "negative-mu.json",
            r#"{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": -0.5}"#,
        ),
    ] {
        std::fs::write(dir.path().join(name), text).unwrap();
        let expected = cli_error(
            dir.path(),
            &[
                "query", name, "--motion", "push", "--phi", "0", "--delta", "90",
            ],
        );
        let e0 = counter(c, "errors").await;
        c.execute(
            "const dt = new DataTransfer(); dt.items.add(new File([arguments[1]], arguments[0], {type: 'application/json'})); \
             document.getElementById('diagram').dispatchEvent(new DragEvent('drop', {dataTransfer: dt, bubbles: true, cancelable: true}));",
            vec![json!(name), json!(text)],
        )
        .await
        .unwrap();
        wait_until(
            c,
            "the dropped file's error",
            &format!("return window.__view.errors > {e0};"),
        )
        .await;
        assert_eq!(text_of(c, "#error").await, expected, "{name}");
        // The part shown is still the triangle.
        assert!(text_of(c, "#part-label").await.contains("triangle.json"));
    }
    let shot = screenshot(c, "05-bad-part-file").await;
    assert!(
        shot.count_near([0xfd, 0xe8, 0xe8], 4, shot.everywhere()) > 2000,
        "the error box"
    );

    // 7. A good file through the file picker replaces the part.
    let a0 = counter(c, "analyses").await;
    let input = c.find(Locator::Id("file-input")).await.unwrap();
    input
        .send_keys(
            parts_dir()
                .join("square.json")
                .canonicalize()
                .unwrap()
                .to_str()
                .unwrap(),
        )
        .await
        .unwrap();
    wait_until(c, "the square", &format!("return window.__view.analyses > {a0} && document.getElementById('part-label').textContent.startsWith('square.json');")).await;
    assert!(js(c, "return document.getElementById('error').hidden;").await == json!(true));
    screenshot(c, "06-square-loaded").await;
    let refused = ["/api/analyze", "/api/part", "/api/part", "/api/part"];
    assert_console_errors(c, "at the end", &refused).await;
}

#[test]
fn the_viewer_binds_loopback_only() {
    let tri = parts_dir().join("triangle.json");
    for host in [
        "0.0.0.0",
        "::",
        "::1",
        "192.168.1.20",
        "10.1.2.3",
        "my-laptop.local",
    ] {
        let r = run(&["view", tri.to_str().unwrap(), "--host", host, "--port", "0"]);
        assert_eq!(r.code, 2, "{host}: {}", r.stderr);
        assert!(r.stderr.contains("127.0.0.1 only"), "{}", r.stderr);
        assert!(r.stdout.is_empty(), "{host}: served: {}", r.stdout);
    }
    // localhost is 127.0.0.1; what it binds is what it prints.
    let (_v, url) = start_viewer(&tri);
    let port: u16 = url
        .trim_end_matches('/')
        .rsplit(':')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(std::net::TcpStream::connect(("127.0.0.1", port)).is_ok());
}

#[test]
fn a_bad_part_file_is_refused_before_serving() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.json"),
        r#"{"vertices": [[0, 0], [1, 0]]}"#,
    )
    .unwrap();
    let view = run_in(Some(dir.path()), &["view", "bad.json", "--port", "0"]);
    let query = run_in(
        Some(dir.path()),
        &[
            "query", "bad.json", "--motion", "push", "--phi", "0", "--delta", "90",
        ],
    );
    assert_eq!((view.code, query.code), (2, 2));
    assert_eq!(view.stderr, query.stderr);
    assert!(view.stdout.is_empty());
}
