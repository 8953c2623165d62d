// suregrasp view: the page. Plain JavaScript, no build step, nothing from the network: every
// number shown comes from the server's JSON API over the same analysis as the command line.
"use strict";

const FIELDS = ["mu_min", "mu_max", "u_phi", "u_ori", "u_delta", "cof_radius"];
const SVG_NS = "http://www.w3.org/2000/svg";

// What the page holds; `window.__view` exposes counters the browser tests wait on.
const S = {
  part: null, // GET /api/part
  analysis: null, // POST /api/analyze
  kind: "squeeze-grasp",
  seq: 0, // the latest analysis asked
  pinned: null, // {kind, motion, delta, phi}
  hoverTimer: null,
  hoverSeq: 0,
  analyzeTimer: null,
  anim: null, // {sim, playing, start, frame}
};
window.__view = { analyses: 0, queries: 0, sims: 0, frameShown: 0, errors: 0 };

const $ = (id) => document.getElementById(id);

async function api(path, body, headers) {
  const init = body === undefined ? {} : {
    method: "POST",
    headers: headers || { "Content-Type": "application/json" },
    body: headers ? body : JSON.stringify(body),
  };
  const r = await fetch(path, init);
  let j = null;
  try { j = await r.json(); } catch (_) { j = null; }
  if (!r.ok) {
    const e = new Error((j && j.error) || ("error: the server answered " + r.status + " " + r.statusText));
    e.bad = true;
    throw e;
  }
  return j;
}

function showError(msg) {
  const el = $("error");
  el.textContent = msg;
  el.hidden = false;
  window.__view.errors += 1;
}
function clearError() {
  $("error").hidden = true;
  $("error").textContent = "";
}

const fmt = (x, d) => (x === null || x === undefined || Number.isNaN(x)) ? "–" : Number(x).toFixed(d === undefined ? 2 : d);

// ---- the part and its fields ----

function setField(name, value) {
  const text = $("f-" + name);
  const range = $("f-" + name + "-range");
  text.value = value === null || value === undefined ? "" : String(value);
  if (value !== null && value !== undefined && value !== "") {
    const v = Number(value);
    if (v > Number(range.max)) range.max = String(v);
    range.value = String(v);
  }
}

function applyPart(info) {
  S.part = info;
  $("part-label").textContent = info.label + " — " + info.name + ", " + info.vertices + " vertices";
  const w = $("warnings");
  if (info.warnings && info.warnings.length) {
    w.textContent = info.warnings.map((x) => "warning: " + info.label + ": " + x).join("\n");
    w.hidden = false;
  } else {
    w.hidden = true;
  }
  const r = $("f-cof_radius-range");
  r.max = String(Math.max(info.size / 4, 1e-6));
  r.step = String(info.size / 400);
  resetFields();
  S.pinned = null;
  stopAnimation();
  renderPinned(null);
  analyze();
}

function resetFields() {
  const d = S.part.defaults;
  for (const f of FIELDS) setField(f, d[f]);
  $("f-cof_radius").placeholder = d.cof_radius === null ? "file's region" : "";
}

function spec() {
  const s = {};
  for (const f of FIELDS) s[f] = $("f-" + f).value.trim();
  return s;
}

function scheduleAnalyze() {
  clearTimeout(S.analyzeTimer);
  $("spec-status").textContent = "…";
  S.analyzeTimer = setTimeout(analyze, 250);
}

async function analyze() {
  clearTimeout(S.analyzeTimer);
  const seq = ++S.seq;
  $("diagram").classList.add("busy");
  $("spec-status").textContent = "computing…";
  const t0 = performance.now();
  try {
    const asked = spec();
    const a = await api("/api/analyze", { spec: asked });
    if (seq !== S.seq) return; // a newer request is on its way
    S.analysis = a;
    clearError();
    // The last hover's answer was for the old bounds.
    S.hoverSeq += 1;
    $("hover-info").textContent = "Point at a diagram.";
    renderTabs();
    renderDiagram();
    renderRanking();
    $("spec-status").textContent = (a.uncertain ? "guaranteed under " + a.uncertainty + (a.cof_point ? "" : ", COF " + a.cof_region) : "nominal: one friction coefficient, no uncertainty")
      + " (" + Math.round(performance.now() - t0) + " ms)";
    if (S.pinned) pin(S.pinned, false);
    window.__view.lastSpec = asked;
    window.__view.analyses += 1;
  } catch (e) {
    if (seq !== S.seq) return;
    $("spec-status").textContent = "not recomputed: see the message above";
    showError(e.message);
  } finally {
    if (seq === S.seq) $("diagram").classList.remove("busy");
  }
}

// ---- diagrams ----

function renderTabs() {
  const nav = $("tabs");
  nav.textContent = "";
  for (const d of S.analysis.diagrams) {
    const b = document.createElement("button");
    b.type = "button";
    b.dataset.kind = d.kind;
    b.textContent = d.kind + " (" + d.regions + ")";
    b.title = d.about;
    if (d.kind === S.kind) b.classList.add("active");
    b.addEventListener("click", () => { S.kind = d.kind; renderTabs(); renderDiagram(); });
    nav.appendChild(b);
  }
}

function current() {
  return S.analysis.diagrams.find((d) => d.kind === S.kind) || S.analysis.diagrams[0];
}

function diagramSvg() {
  return $("diagram").querySelector("svg");
}

function renderDiagram() {
  const d = current();
  $("about").textContent = d.about + (d.motion ? " Motion: " + d.motion + "." : " (No motion executes this diagram: it shows where squeezes end.)");
  const host = $("diagram");
  host.innerHTML = d.svg;
  const svg = diagramSvg();
  svg.setAttribute("data-kind", d.kind);
  const g = document.createElementNS(SVG_NS, "g");
  g.setAttribute("id", "view-overlay");
  g.setAttribute("clip-path", "url(#sg-plot-clip)");
  g.setAttribute("pointer-events", "none");
  svg.appendChild(g);
  svg.addEventListener("mousemove", onHover);
  svg.addEventListener("mouseleave", () => { clearMark("hover"); });
  svg.addEventListener("click", onClick);
  if (S.pinned && S.pinned.kind === d.kind) drawMark("pinned", S.pinned, S.pinned.answer);
}

// The move at a pointer event: the SVG's own transform to user units, then the plot frame the
// renderer draws with (sent by the server).
function moveAt(evt) {
  const svg = diagramSvg();
  const pt = svg.createSVGPoint();
  pt.x = evt.clientX;
  pt.y = evt.clientY;
  const p = pt.matrixTransform(svg.getScreenCTM().inverse());
  const f = S.part.frame;
  const delta = (p.x - f.left) / f.px_per_deg;
  const phi = 360 - (p.y - f.top) / f.px_per_deg;
  return { delta, phi, inPlot: delta >= 0 && delta <= 180 && phi >= 0 && phi <= 360 };
}

function onHover(evt) {
  const m = moveAt(evt);
  if (!m.inPlot) { clearMark("hover"); return; }
  const mv = { kind: S.kind, delta: m.delta, phi: m.phi };
  drawMark("hover", mv, null);
  clearTimeout(S.hoverTimer);
  S.hoverTimer = setTimeout(async () => {
    const seq = ++S.hoverSeq;
    try {
      const a = await query(mv);
      if (seq !== S.hoverSeq) return;
      $("hover-info").innerHTML = describe(a);
      drawMark("hover", mv, a);
    } catch (e) {
      showError(e.message);
    }
  }, 60);
}

function onClick(evt) {
  const m = moveAt(evt);
  if (!m.inPlot) return;
  const d = current();
  pin({ kind: d.kind, motion: d.motion, delta: m.delta, phi: m.phi }, true);
}

async function query(mv) {
  const a = await api("/api/query", { spec: spec(), kind: mv.kind, delta: mv.delta, phi: mv.phi });
  window.__view.queries += 1;
  return a;
}

// Mark `mv` as the move shown on the right; `run`: also simulate it.
async function pin(mv, run) {
  S.pinned = mv;
  if (S.kind !== mv.kind) { S.kind = mv.kind; renderTabs(); renderDiagram(); }
  markRow();
  try {
    const a = await query(mv);
    if (S.pinned !== mv) return;
    mv.answer = a;
    renderPinned(a);
    drawMark("pinned", mv, a);
    if (run && mv.motion) simulate(mv);
  } catch (e) {
    showError(e.message);
  }
}

function escapeHtml(t) {
  return String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

function feature(f) {
  if (!f) return "?";
  if (f.edge !== undefined) return "e" + f.edge;
  return "V" + f.vertex;
}

// The answer at a move in words (the query's numbers, as `suregrasp query` prints them).
function describe(a) {
  const head = (a.query && a.query.motion ? a.query.motion : a.kind) + " at δ " + fmt(a.delta) + "°, φ " + fmt(a.phi) + "°";
  if (a.location === "invalid") {
    return head + ": <span class=\"no\">not a move</span>: δ must lie in (0, 180)";
  }
  if (!a.query) {
    // seek-avoidance: where the move lies.
    return head + ": " + (a.label ? "in <b>" + a.label + "</b>, " + fmt(a.margin_deg) + "° from its edge" : "<span class=\"no\">in no region</span>");
  }
  const q = a.query;
  if (!q.guaranteed) {
    // The query's own explanation, when it gives one, and its nearest guaranteed moves.
    const why = q.why && q.why.sentence ? ": " + escapeHtml(q.why.sentence)
      : (a.label ? " (region " + a.label + " is not a grasp)" : ": on a boundary, or where no outcome holds for every case");
    const near = (q.nearest_guaranteed || []).slice(0, 4).map((n) =>
      escapeHtml(n.name) + " at δ " + fmt(n.delta) + "°, φ " + fmt(n.phi) + "° (" + fmt(n.distance_deg) + "° away)");
    return head + ": <span class=\"no\">not guaranteed</span>" + why
      + (near.length ? "<br>nearest guaranteed: " + near.join("; ") : "");
  }
  let what;
  if (q.rolls) {
    what = "the part <b>rolls</b>: it never settles";
  } else if (q.outcome && q.outcome.plane2) {
    what = "ends in the grasp <b class=\"outcome\">(" + feature(q.outcome.plane1) + "," + feature(q.outcome.plane2) + ")</b>: "
      + feature(q.outcome.plane1) + " on finger 1, " + feature(q.outcome.plane2) + " on finger 2, final φ " + fmt(q.outcome.final_phi) + "°";
  } else if (q.outcome) {
    what = "settles with <b class=\"outcome\">" + feature(q.outcome.plane1) + "</b> flat on the finger, final φ " + fmt(q.outcome.final_phi) + "°";
  }
  const r = a.rect;
  const tol = r[0] > 0 || r[1] > 0
    ? "; it takes the uncertainty (±" + fmt(r[0], 1) + "° in δ, ±" + fmt(r[1], 1) + "° in φ) and " + fmt(q.margin_deg) + "° more"
    : "";
  return head + ": <span class=\"yes\">guaranteed</span>: " + what
    + "<br>margin <b class=\"margin\">" + fmt(q.margin_deg) + "°</b> (any move within that, in δ and φ, does the same)" + tol;
}

function renderPinned(a) {
  const el = $("pinned-info");
  if (!a) {
    el.innerHTML = "Click a diagram or a row of the ranking.";
    delete el.dataset.guaranteed;
    return;
  }
  el.innerHTML = describe(a);
  el.dataset.guaranteed = String(!!(a.query && a.query.guaranteed));
  el.dataset.margin = String(a.query ? a.query.margin_deg : a.margin_deg);
  el.dataset.delta = String(a.delta);
  el.dataset.phi = String(a.phi);
}

function clearMark(which) {
  const g = document.getElementById("view-overlay");
  if (!g) return;
  for (const el of g.querySelectorAll("." + which)) el.remove();
}

// A move on the plot: its point, the uncertainty rectangle (solid) and, when guaranteed, the
// rectangle it tolerates (the bounds plus its margin, dashed), repeated across the phi seam.
function drawMark(which, mv, a) {
  clearMark(which);
  const g = document.getElementById("view-overlay");
  if (!g || (mv.kind && mv.kind !== S.kind)) return;
  const f = S.part.frame;
  const k = f.px_per_deg;
  const colour = which === "pinned" ? "#b3122e" : "#1f3b5a";
  const rect = (a && a.rect) || (S.analysis && S.analysis.rect) || [0, 0];
  const margin = a && a.query && a.query.guaranteed ? a.query.margin_deg : (a && !a.query ? a.margin_deg : 0);
  const add = (tag, attrs) => {
    const el = document.createElementNS(SVG_NS, tag);
    for (const [n, v] of Object.entries(attrs)) el.setAttribute(n, String(v));
    el.classList.add(which);
    g.appendChild(el);
    return el;
  };
  for (const shift of [-360, 0, 360]) {
    const x = f.left + mv.delta * k;
    const y = f.top + (360 - (mv.phi + shift)) * k;
    if (rect[0] > 0 || rect[1] > 0) {
      add("rect", { x: x - rect[0] * k, y: y - rect[1] * k, width: 2 * rect[0] * k, height: 2 * rect[1] * k, fill: colour, "fill-opacity": 0.12, stroke: colour, "stroke-width": 1.2 });
    }
    if (margin > 0) {
      const hx = (rect[0] + margin) * k;
      const hy = (rect[1] + margin) * k;
      add("rect", { x: x - hx, y: y - hy, width: 2 * hx, height: 2 * hy, fill: "none", stroke: colour, "stroke-width": 1, "stroke-dasharray": "4 3" });
    }
    if (shift === 0) {
      add("circle", { cx: x, cy: y, r: which === "pinned" ? 4 : 3, fill: colour, stroke: "white", "stroke-width": 1 });
    }
  }
}

// ---- the ranking ----

function renderRanking() {
  const body = $("ranking").querySelector("tbody");
  body.textContent = "";
  const rows = S.analysis.ranking;
  $("recommended").textContent = S.analysis.recommended ? "Recommended: " + S.analysis.recommended : "No guaranteed grasp under these bounds.";
  for (const c of rows) {
    const tr = document.createElement("tr");
    tr.dataset.kind = c.grasp_type;
    tr.dataset.delta = String(c.delta);
    tr.dataset.phi = String(c.phi);
    const cells = [c.overall_rank, c.grasp_type, c.label, fmt(c.delta), fmt(c.phi), fmt(c.margin_deg), fmt(c.firmness_deg), fmt(c.balance, 3)];
    cells.forEach((v, i) => {
      const td = document.createElement("td");
      td.textContent = String(v);
      if (i === 1 || i === 2) td.className = "text";
      tr.appendChild(td);
    });
    tr.addEventListener("click", () => pin({ kind: c.grasp_type, motion: c.motion, delta: c.delta, phi: c.phi }, true));
    body.appendChild(tr);
  }
  markRow();
}

function markRow() {
  for (const tr of $("ranking").querySelectorAll("tbody tr")) {
    const p = S.pinned;
    tr.classList.toggle("marked", !!p && tr.dataset.kind === p.kind && Number(tr.dataset.delta) === p.delta && Number(tr.dataset.phi) === p.phi);
  }
}

// ---- the animation ----

async function simulate(mv) {
  stopAnimation();
  $("anim-outcome").textContent = "simulating " + mv.motion + " at δ " + fmt(mv.delta) + "°, φ " + fmt(mv.phi) + "°…";
  try {
    const sim = await api("/api/simulate", { spec: spec(), motion: mv.motion, delta: mv.delta, phi: mv.phi });
    if (S.pinned !== mv) return;
    window.__view.sims += 1;
    startAnimation(sim);
  } catch (e) {
    $("anim-outcome").textContent = "";
    showError(e.message);
  }
}

function stopAnimation() {
  if (S.anim) S.anim.playing = false;
}

function startAnimation(sim) {
  const n = sim.frames.length;
  S.anim = { sim, playing: false, frame: 0, bounds: simBounds(sim) };
  const slider = $("frame-slider");
  slider.max = String(n - 1);
  slider.value = "0";
  slider.disabled = false;
  $("play").disabled = false;
  const predicted = sim.prediction.guaranteed
    ? (sim.prediction.rolls ? "rolls" : (sim.prediction.outcome.plane2 ? "(" + feature(sim.prediction.outcome.plane1) + "," + feature(sim.prediction.outcome.plane2) + ")" : feature(sim.prediction.outcome.plane1)))
    : "no guaranteed outcome";
  $("anim-outcome").textContent = "rapier3d, μ " + sim.mu + " (finger), " + sim.table_mu + " (table): ended " + sim.state + ", " + sim.simulated
    + " at φ " + fmt(sim.final_phi) + "° after " + fmt(sim.sim_time_s) + " s; the analysis predicts " + predicted
    + (sim.agrees === null ? "" : (sim.agrees ? " (agrees)" : " (disagrees)"));
  showFrame(0);
  play();
}

function play() {
  const a = S.anim;
  if (!a) return;
  if (a.frame >= a.sim.frames.length - 1) showFrame(0);
  a.playing = true;
  $("play").textContent = "Pause";
  const frames = a.sim.frames;
  // Simulated time runs twice as fast as the wall clock.
  const t0 = performance.now() - frames[a.frame].t * 500;
  const step = (now) => {
    if (!a.playing || S.anim !== a) return;
    const t = (now - t0) / 500;
    let i = a.frame;
    while (i + 1 < frames.length && frames[i + 1].t <= t) i++;
    if (i !== a.frame) showFrame(i);
    if (i >= frames.length - 1) { a.playing = false; $("play").textContent = "Play"; return; }
    requestAnimationFrame(step);
  };
  requestAnimationFrame(step);
}

function simBounds(sim) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const fr of sim.frames) {
    for (const p of placed(sim.outline_mm, fr).concat(fr.fingers.filter((q) => q))) {
      x0 = Math.min(x0, p[0]); y0 = Math.min(y0, p[1]);
      x1 = Math.max(x1, p[0]); y1 = Math.max(y1, p[1]);
    }
  }
  const pad = 14;
  return [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
}

// The outline at a frame's pose (yaw counter-clockwise, as the simulator's Pose2).
function placed(outline, fr) {
  const c = Math.cos(fr.yaw), s = Math.sin(fr.yaw);
  return outline.map((p) => [c * p[0] - s * p[1] + fr.x, s * p[0] + c * p[1] + fr.y]);
}

function showFrame(i) {
  const a = S.anim;
  a.frame = i;
  const sim = a.sim;
  const fr = sim.frames[i];
  const cv = $("anim");
  const ctx = cv.getContext("2d");
  const [x0, y0, x1, y1] = a.bounds;
  const k = Math.min(cv.width / (x1 - x0), (cv.height - 30) / (y1 - y0));
  const X = (p) => (p[0] - x0) * k;
  const Y = (p) => cv.height - 30 - (p[1] - y0) * k;
  ctx.clearRect(0, 0, cv.width, cv.height);
  ctx.fillStyle = "white";
  ctx.fillRect(0, 0, cv.width, cv.height);
  const poly = (pts, fill, stroke, dash) => {
    ctx.beginPath();
    pts.forEach((p, j) => (j ? ctx.lineTo(X(p), Y(p)) : ctx.moveTo(X(p), Y(p))));
    ctx.closePath();
    ctx.setLineDash(dash || []);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    ctx.strokeStyle = stroke; ctx.lineWidth = 1.5; ctx.stroke();
    ctx.setLineDash([]);
  };
  // Where the part started, dashed.
  poly(placed(sim.outline_mm, sim.frames[0]), null, "#999", [4, 3]);
  const pts = placed(sim.outline_mm, fr);
  poly(pts, "rgba(31,78,156,0.25)", "#1f4e9c");
  // The COF.
  const c = placed([sim.cof_mm], fr)[0];
  ctx.fillStyle = "#1f4e9c";
  ctx.beginPath(); ctx.arc(X(c), Y(c), 3, 0, 2 * Math.PI); ctx.fill();
  // The fingers: faces along the table's x, finger 1 under the part, finger 2 over it.
  const lo = Math.min(...pts.map((p) => p[0])) - 8, hi = Math.max(...pts.map((p) => p[0])) + 8;
  fr.fingers.forEach((f, j) => {
    if (!f) return;
    ctx.fillStyle = j === 0 ? "#b33" : "#2a7f3f";
    const top = j === 0 ? [lo, f[1]] : [lo, f[1] + 4];
    ctx.fillRect(X(top), Y(top), (hi - lo) * k, 4 * k);
  });
  // A 10 mm scale bar.
  ctx.fillStyle = "#222";
  ctx.fillRect(10, cv.height - 14, 10 * k, 3);
  ctx.font = "12px sans-serif";
  ctx.fillText("10 mm", 14 + 10 * k, cv.height - 10);
  ctx.fillText(sim.motion + " δ " + fmt(sim.delta) + "° φ " + fmt(sim.phi) + "°", 10, 16);
  $("frame-slider").value = String(i);
  $("frame-counter").textContent = "frame " + (i + 1) + " / " + sim.frames.length;
  $("anim-time").textContent = "t = " + fmt(fr.t) + " s";
  $("anim-travel").textContent = "finger travel after contact " + fmt(fr.travel_mm, 1) + " mm";
  window.__view.frameShown = i + 1;
}

// ---- loading another part ----

async function upload(file) {
  try {
    const info = await api("/api/part", file, { "X-File-Name": encodeURIComponent(file.name), "Content-Type": "application/octet-stream" });
    clearError();
    applyPart(info);
  } catch (e) {
    showError(e.message);
  }
}

function wire() {
  for (const f of FIELDS) {
    const text = $("f-" + f);
    const range = $("f-" + f + "-range");
    range.addEventListener("input", () => {
      text.value = range.value;
      // Moving one end of the friction interval past the other drags the other along.
      if (f === "mu_min" && Number($("f-mu_max").value) < Number(range.value)) setField("mu_max", range.value);
      if (f === "mu_max" && Number($("f-mu_min").value) > Number(range.value)) setField("mu_min", range.value);
      scheduleAnalyze();
    });
    text.addEventListener("input", () => {
      const v = Number(text.value);
      if (text.value.trim() !== "" && Number.isFinite(v)) range.value = String(v);
      scheduleAnalyze();
    });
  }
  $("reset").addEventListener("click", () => { resetFields(); analyze(); });
  $("play").addEventListener("click", () => {
    if (!S.anim) return;
    if (S.anim.playing) { S.anim.playing = false; $("play").textContent = "Play"; } else play();
  });
  $("frame-slider").addEventListener("input", () => {
    if (!S.anim) return;
    S.anim.playing = false;
    $("play").textContent = "Play";
    showFrame(Number($("frame-slider").value));
  });
  $("file-input").addEventListener("change", (e) => {
    const file = e.target.files[0];
    if (file) upload(file);
    e.target.value = "";
  });
  const overlay = $("drop-overlay");
  document.addEventListener("dragover", (e) => { e.preventDefault(); overlay.hidden = false; });
  document.addEventListener("dragleave", (e) => { if (e.target === overlay || !e.relatedTarget) overlay.hidden = true; });
  document.addEventListener("drop", (e) => {
    e.preventDefault();
    overlay.hidden = true;
    const file = e.dataTransfer && e.dataTransfer.files[0];
    if (file) upload(file);
  });
}

async function start() {
  wire();
  try {
    applyPart(await api("/api/part"));
  } catch (e) {
    showError(e.message);
  }
}

start();
