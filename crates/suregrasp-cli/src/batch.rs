//! `suregrasp batch INPUT --out RESULTS.jsonl`: plan a catalogue of parts, one JSON line per
//! part, in input order, across cores.
//!
//! INPUT is a folder of part files (its `*.json` files, by file name) or a JSONL file (one
//! part-file object per line; blank lines skipped). Each part goes through the same request
//! as `plan` ([`crate::request::analysis_of_text`]), so a bad part's error line carries the
//! message `plan` prints for it, and a good part's line the plan JSON's shapes
//! ([`suregrasp_core::report`]).
//!
//! # Streaming, order and memory
//!
//! The input is read a window at a time (`WINDOW_PER_JOB` parts per thread); the window is
//! planned in parallel (rayon, `--jobs` threads) and its lines written in input order before
//! the next window is read. Memory is one window of parts and their lines, whatever the
//! input's length (a folder's file names are listed and sorted first: one path per file).
//!
//! # Interruptions
//!
//! Unlike `plan`'s sets of files (staged and renamed into place, [`crate::output`]), RESULTS
//! is appended in place, so a long batch keeps what it has done: each window's lines are
//! written as one buffer of whole lines. A kill can leave at most a torn last line; `--resume`
//! drops it, checks that the file was written for the same input and flags (its first line,
//! `batch-header`), skips the parts already done and appends the rest, so the final file is
//! the one an uninterrupted run writes (timings aside; `--no-timings` leaves them out).

use crate::documents::{avoided_refs, stated, stated_cof};
use crate::output::{resolve, Dest};
use crate::request::{self, bad, CheckedFlags};
use crate::SpecArgs;
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use serde_json::Value;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::report::{
    CandidateReport, FeatureRef, GraspTypeCount, PlanReport, RecommendationReport, SCHEMA,
};
use suregrasp_core::uncertainty::Uncertainty;

/// Parts in flight per thread: enough that the threads rarely wait for the slowest part of a
/// window, few enough that memory stays small.
const WINDOW_PER_JOB: usize = 256;

#[derive(Args, Debug)]
pub struct BatchArgs {
    /// A folder of part files (its *.json files, in file-name order; not its subfolders) or a
    /// JSONL file (one part-file JSON object per line).
    pub input: PathBuf,
    /// The results file (JSON lines): a batch-header line, one line per part in input order,
    /// a batch-summary line.
    #[arg(long, value_name = "RESULTS")]
    pub out: PathBuf,
    /// Threads planning in parallel (default: the number of cores). The results do not depend
    /// on it.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    #[command(flatten)]
    pub spec: SpecArgs,
    /// Continue an interrupted batch: keep RESULTS' complete lines (a torn last line is
    /// dropped), skip the parts they cover, append the rest. The input and the flags must be
    /// those of the run that wrote RESULTS.
    #[arg(long, conflicts_with = "force")]
    pub resume: bool,
    /// Replace an existing RESULTS (without it, an existing RESULTS is refused).
    #[arg(long)]
    pub force: bool,
    /// Leave the timings out (the per-part "timings" and the summary's "time_s"), so that the
    /// file is the same from run to run.
    #[arg(long)]
    pub no_timings: bool,
}

/// Where a part came from.
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "lowercase")]
enum Source {
    /// A part file of the folder (its path as the folder was given, plus its name).
    File(String),
    /// A line of the JSONL file, 1-based.
    Line(u64),
}

/// One part of the input, not yet read (a file) or read (a line).
struct Item {
    index: u64,
    source: Source,
    body: Body,
}

enum Body {
    File(PathBuf),
    /// The line's text, or why it is not text.
    Text(std::result::Result<String, String>),
}

/// The parts of INPUT, in order.
enum Input {
    Folder(std::vec::IntoIter<PathBuf>),
    Lines {
        label: String,
        reader: BufReader<File>,
        line: u64,
    },
}

impl Input {
    /// The next part and its source, `None` at the end; an error reading INPUT itself.
    fn next_source(&mut self) -> Result<Option<(Source, Body)>> {
        match self {
            Input::Folder(files) => Ok(files
                .next()
                .map(|p| (Source::File(p.display().to_string()), Body::File(p)))),
            Input::Lines {
                label,
                reader,
                line,
            } => {
                let mut buf = Vec::new();
                loop {
                    buf.clear();
                    let n = reader
                        .read_until(b'\n', &mut buf)
                        .with_context(|| format!("cannot read {label}"))?;
                    if n == 0 {
                        return Ok(None);
                    }
                    *line += 1;
                    if buf.iter().all(u8::is_ascii_whitespace) {
                        continue;
                    }
                    // The line without its terminator, so that a JSON error's position is
                    // the one `plan` gives for the same text in a file.
                    while matches!(buf.last(), Some(b'\n' | b'\r')) {
                        buf.pop();
                    }
                    let text = String::from_utf8(std::mem::take(&mut buf)).map_err(|e| {
                        format!(
                            "{label}:{line}: cannot read the part: the line is not UTF-8 text ({})",
                            e.utf8_error()
                        )
                    });
                    return Ok(Some((Source::Line(*line), Body::Text(text))));
                }
            }
        }
    }
}

/// What is known about the whole run, shared by the threads.
struct Ctx<'a> {
    flags: CheckedFlags<'a>,
    /// INPUT as messages name it.
    label: String,
    /// INPUT's file name without its extension: a line's default part name is `STEM-LINE`.
    stem: String,
    timings: bool,
}

/// How a part ended, for the summary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tally {
    Planned { guaranteed: bool },
    Failed,
}

#[derive(Default)]
struct Counts {
    planned: u64,
    failed: u64,
    no_guaranteed: u64,
}

impl Counts {
    fn add(&mut self, t: Tally) {
        match t {
            Tally::Planned { guaranteed } => {
                self.planned += 1;
                self.no_guaranteed += u64::from(!guaranteed);
            }
            Tally::Failed => self.failed += 1,
        }
    }
    fn parts(&self) -> u64 {
        self.planned + self.failed
    }
}

/// The first line of RESULTS: what it was computed from, checked by `--resume`.
#[derive(Serialize)]
struct Header<'a> {
    schema: &'static str,
    kind: &'static str,
    /// INPUT, absolute.
    input: String,
    /// The uncertainty and edge flags as given (null: not given).
    spec: &'a SpecArgs,
    timings: bool,
}

#[derive(Serialize)]
struct Timings {
    /// Reading and validating the part file and the request, microseconds.
    read_us: u64,
    /// The plan (every diagram, every best move, the ranking), microseconds.
    plan_us: u64,
}

/// A planned part.
#[derive(Serialize)]
struct ResultLine<'a> {
    schema: &'static str,
    kind: &'static str,
    index: u64,
    source: &'a Source,
    name: &'a str,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    warnings: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<Uncertainty>,
    #[serde(skip_serializing_if = "Option::is_none")]
    cof_region: Option<CofRegion>,
    avoided_edges: Vec<FeatureRef>,
    grasp_types: Vec<GraspTypeCount>,
    ranking: Vec<CandidateReport>,
    recommended: Option<RecommendationReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    timings: Option<Timings>,
}

/// A part that could not be planned.
#[derive(Serialize)]
struct ErrorLine<'a> {
    schema: &'static str,
    kind: &'static str,
    index: u64,
    source: &'a Source,
    /// The part-file field at fault, when the message names one.
    field: Option<String>,
    /// What `plan` prints for this part (after `error: `).
    message: String,
}

#[derive(Serialize)]
struct SummaryLine {
    schema: &'static str,
    kind: &'static str,
    parts: u64,
    planned: u64,
    failed: u64,
    no_guaranteed_grasp: u64,
    /// The wall time of the run that wrote this line (a resumed run: its own part).
    #[serde(skip_serializing_if = "Option::is_none")]
    time_s: Option<f64>,
}

/// The field a message names (`field "vertices[2]"`), if any.
fn field_of(message: &str) -> Option<String> {
    let rest = &message[message.find("field \"")? + 7..];
    Some(rest[..rest.find('"')?].to_string())
}

fn json_line<T: Serialize>(v: &T) -> String {
    // (Plain structs of numbers and strings: serialization cannot fail.)
    serde_json::to_string(v).expect("a batch line serializes")
}

fn error_line(item: &Item, message: String) -> (String, Tally) {
    let line = json_line(&ErrorLine {
        schema: SCHEMA,
        kind: "batch-error",
        index: item.index,
        source: &item.source,
        field: field_of(&message),
        message,
    });
    (line, Tally::Failed)
}

/// Plan one part: its line and its tally. Never fails: a bad part is an error line; a panic
/// (a bug) is caught and reported as the part's error so the batch goes on.
fn process(ctx: &Ctx<'_>, item: &Item) -> (String, Tally) {
    let run = || -> Result<(String, Tally)> {
        let t0 = Instant::now();
        let (label, stem, text) = match &item.body {
            Body::File(path) => (
                path.display().to_string(),
                request::stem_of(path),
                request::read_text(path)?,
            ),
            Body::Text(Ok(text)) => {
                let Source::Line(n) = item.source else {
                    unreachable!("text comes from lines")
                };
                (
                    format!("{}:{n}", ctx.label),
                    format!("{}-{n}", ctx.stem),
                    text.clone(),
                )
            }
            Body::Text(Err(message)) => return Err(bad(message.clone())),
        };
        let (request, warnings) = request::analysis_of_text(&label, &stem, &text, &ctx.flags)?;
        let a = request.analysis;
        let t1 = Instant::now();
        let p = a.plan();
        let t2 = Instant::now();
        let u = stated(&a);
        let report = PlanReport::new(a.part(), &p, u.as_ref());
        let line = json_line(&ResultLine {
            schema: SCHEMA,
            kind: "batch-result",
            index: item.index,
            source: &item.source,
            name: a.part().name(),
            warnings,
            uncertainty: u,
            cof_region: stated_cof(&a),
            avoided_edges: avoided_refs(a.part(), a.avoided()),
            grasp_types: report.grasp_types,
            ranking: report.ranking,
            recommended: report.recommended,
            timings: ctx.timings.then(|| Timings {
                read_us: (t1 - t0).as_micros() as u64,
                plan_us: (t2 - t1).as_micros() as u64,
            }),
        });
        Ok((
            line,
            Tally::Planned {
                guaranteed: p.recommended.is_some(),
            },
        ))
    };
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
        Ok(Ok(done)) => done,
        Ok(Err(e)) => error_line(item, format!("{e:#}")),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".into());
            error_line(
                item,
                format!(
                    "internal error while planning this part (a bug; please report it): {what}"
                ),
            )
        }
    }
}

/// The `*.json` files of a folder (not hidden, not subfolders, not `exclude`), by name.
fn folder_parts(dir: &Path, exclude: Option<&Path>) -> Result<Vec<PathBuf>> {
    let shown = dir.display();
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| bad(format!("cannot read {shown}: {e}")))? {
        let entry = entry.map_err(|e| bad(format!("cannot read {shown}: {e}")))?;
        let name = entry.file_name();
        let name_s = name.to_string_lossy();
        let is_json = Path::new(&name)
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case("json"));
        if !is_json || name_s.starts_with('.') {
            continue;
        }
        let path = entry.path();
        // (Links are followed: a link to a part file is a part.)
        if !path.is_file() {
            continue;
        }
        if exclude.is_some_and(|x| x.file_name() == Some(&name)) {
            continue;
        }
        files.push(path);
    }
    files.sort_by(|a, b| a.file_name().cmp(&b.file_name()));
    Ok(files)
}

/// Open INPUT; also how many parts it has when that is cheap to know (a folder) or wanted (a
/// progress bar on a terminal: the lines are counted first).
fn open_input(a: &BatchArgs, out_real: &Path, counting: bool) -> Result<(Input, Option<u64>)> {
    let shown = a.input.display();
    let meta = std::fs::metadata(&a.input).map_err(|e| bad(format!("INPUT {shown}: {e}")))?;
    if meta.is_dir() {
        let dir_real =
            std::fs::canonicalize(&a.input).map_err(|e| bad(format!("INPUT {shown}: {e}")))?;
        let exclude = (out_real.parent() == Some(dir_real.as_path())).then_some(out_real);
        let files = folder_parts(&a.input, exclude)?;
        if files.is_empty() {
            eprintln!("warning: INPUT {shown} has no part files (*.json); the batch is empty");
        }
        let n = files.len() as u64;
        return Ok((Input::Folder(files.into_iter()), Some(n)));
    }
    if a.input
        .extension()
        .is_some_and(|x| x.eq_ignore_ascii_case("json"))
    {
        return Err(bad(format!(
            "INPUT {shown}: a .json file is one part file; batch takes a folder of part files or a JSONL file (one part-file object per line, e.g. parts.jsonl). For one part use `suregrasp plan {shown}`"
        )));
    }
    let open = || File::open(&a.input).map_err(|e| bad(format!("INPUT {shown}: {e}")));
    let count = if counting {
        let mut r = BufReader::new(open()?);
        let mut buf = Vec::new();
        let mut n = 0u64;
        while r
            .read_until(b'\n', &mut buf)
            .with_context(|| format!("cannot read {shown}"))?
            > 0
        {
            n += u64::from(!buf.iter().all(u8::is_ascii_whitespace));
            buf.clear();
        }
        Some(n)
    } else {
        None
    };
    Ok((
        Input::Lines {
            label: shown.to_string(),
            reader: BufReader::with_capacity(1 << 16, open()?),
            line: 0,
        },
        count,
    ))
}

/// What `--resume` keeps of RESULTS.
struct Kept {
    /// Bytes of complete lines kept (the header and the parts' lines).
    len: u64,
    counts: Counts,
    /// The last kept part line's source, to check against the input.
    last_source: Option<Value>,
}

/// Read RESULTS for `--resume`: its complete lines, checked against `header`; a torn last
/// line and a final summary line are not kept. `None`: nothing to keep (no header yet).
fn scan_results(path: &Path, header: &Value) -> Result<Option<Kept>> {
    let shown = path.display();
    let file = match File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(bad(format!("--resume: cannot read {shown}: {e}"))),
    };
    let mut r = BufReader::new(file);
    let mut buf = Vec::new();
    let mut len = 0u64;
    let mut counts = Counts::default();
    let mut last_source = None;
    let mut line_no = 0u64;
    let mut summary_at: Option<u64> = None;
    loop {
        buf.clear();
        let n = r
            .read_until(b'\n', &mut buf)
            .with_context(|| format!("cannot read {shown}"))?;
        if n == 0 || buf.last() != Some(&b'\n') {
            // The end, or a line torn by an interruption: dropped.
            break;
        }
        line_no += 1;
        let corrupt = |why: String| {
            bad(format!(
                "--resume: {shown} line {line_no}: {why}; it is not a results file of an interrupted batch of these parts (use --force to start over)"
            ))
        };
        if let Some(at) = summary_at {
            return Err(corrupt(format!(
                "a line follows the batch-summary of line {at}"
            )));
        }
        let v: Value = serde_json::from_slice(&buf)
            .map_err(|e| corrupt(format!("not a complete JSON line ({e})")))?;
        let kind = v.get("kind").and_then(Value::as_str).unwrap_or("");
        if line_no == 1 {
            if kind != "batch-header" {
                return Err(corrupt("expected the batch-header line".into()));
            }
            if &v != header {
                return Err(bad(format!(
                    "--resume: {shown} was written for another input or other flags:\n  it has   {}\n  this run {}\n(resume with the same INPUT and flags, or use --force to start over)",
                    String::from_utf8_lossy(&buf).trim_end(),
                    serde_json::to_string(header).expect("a header serializes")
                )));
            }
            len += n as u64;
            continue;
        }
        match kind {
            "batch-result" | "batch-error" => {
                let index = v.get("index").and_then(Value::as_u64);
                if index != Some(counts.parts()) {
                    return Err(corrupt(format!(
                        "expected the line of part index {}",
                        counts.parts()
                    )));
                }
                counts.add(if kind == "batch-error" {
                    Tally::Failed
                } else {
                    Tally::Planned {
                        guaranteed: !v.get("recommended").is_none_or(Value::is_null),
                    }
                });
                last_source = v.get("source").cloned();
                len += n as u64;
            }
            "batch-summary" => summary_at = Some(line_no),
            _ => return Err(corrupt(format!("unexpected line kind {kind:?}"))),
        }
    }
    Ok((len > 0).then_some(Kept {
        len,
        counts,
        last_source,
    }))
}

/// `suregrasp batch INPUT --out RESULTS [--jobs N] [SPEC] [--resume | --force] [--no-timings]`.
pub fn batch(a: &BatchArgs) -> Result<ExitCode> {
    let started = Instant::now();
    let flags = request::check_flags(&a.spec)?;
    let jobs = match a.jobs {
        Some(0) => return Err(bad("--jobs 0: expected at least one thread".into())),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let out_shown = a.out.display();
    if !a.input.exists() {
        return Err(bad(format!(
            "INPUT {}: no such file or folder",
            a.input.display()
        )));
    }
    let out_real = resolve(&a.out, Dest::Named).map_err(|e| bad(format!("--out: {e:#}")))?;
    if crate::commands::same_file(&a.out, &a.input) {
        return Err(bad(format!(
            "--out {out_shown}: that is INPUT; refusing to overwrite it"
        )));
    }
    let exists = out_real.exists();
    if exists && !a.resume && !a.force {
        return Err(bad(format!(
            "--out {out_shown} already exists: use --resume to continue the batch that wrote it, or --force to replace it"
        )));
    }
    let input_abs = std::fs::canonicalize(&a.input)
        .map_err(|e| bad(format!("INPUT {}: {e}", a.input.display())))?;
    let header = serde_json::to_value(Header {
        schema: SCHEMA,
        kind: "batch-header",
        input: input_abs.display().to_string(),
        spec: &a.spec,
        timings: !a.no_timings,
    })
    .expect("a header serializes");
    let kept = if a.resume {
        scan_results(&out_real, &header)?
    } else {
        None
    };

    let terminal = std::io::stderr().is_terminal();
    let (mut input, total) = open_input(a, &out_real, terminal)?;
    let ctx = Ctx {
        flags,
        label: a.input.display().to_string(),
        stem: request::stem_of(&a.input),
        timings: !a.no_timings,
    };

    // Skip what RESULTS already has, checking that it is this input's.
    let mut counts = Counts::default();
    let mut last_source = None;
    for _ in 0..kept.as_ref().map_or(0, |k| k.counts.parts()) {
        match input.next_source()? {
            Some((s, _)) => last_source = Some(s),
            None => {
                return Err(bad(format!(
                "--resume: {out_shown} has more parts than INPUT {} (use --force to start over)",
                a.input.display()
            )))
            }
        }
    }
    if let (Some(k), Some(s)) = (&kept, &last_source) {
        let ours = serde_json::to_value(s).expect("a source serializes");
        if k.last_source.as_ref() != Some(&ours) {
            return Err(bad(format!(
                "--resume: {out_shown}'s part {} came from {}, but INPUT's from {ours} (the input changed; use --force to start over)",
                k.counts.parts(),
                k.last_source.as_ref().map_or("nowhere".into(), Value::to_string)
            )));
        }
    }

    let mut file = match &kept {
        Some(k) => {
            let f = OpenOptions::new()
                .write(true)
                .open(&out_real)
                .with_context(|| format!("cannot open {out_shown}"))?;
            // Drop a torn line and an old summary: appended lines follow the last kept one.
            f.set_len(k.len)
                .with_context(|| format!("cannot truncate {out_shown}"))?;
            drop(f);
            OpenOptions::new()
                .append(true)
                .open(&out_real)
                .with_context(|| format!("cannot open {out_shown}"))?
        }
        None => {
            let mut f =
                File::create(&out_real).with_context(|| format!("cannot create {out_shown}"))?;
            writeln!(f, "{header}").with_context(|| format!("cannot write {out_shown}"))?;
            f
        }
    };
    let resumed = kept.as_ref().map_or(0, |k| k.counts.parts());
    if let Some(k) = kept {
        counts = k.counts;
    }

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("cannot start the worker threads")?;
    let bar = if terminal {
        ProgressBar::with_draw_target(total, ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "[{elapsed_precise}] {wide_bar} {pos}/{len} parts (eta {eta})",
        )
        .expect("a valid template"),
    );
    bar.set_position(resumed);

    // The windows' lines go to a writer thread (at most one window queued), so that writing
    // one window overlaps planning the next.
    let (tx, rx) = std::sync::mpsc::sync_channel::<String>(1);
    let writer = std::thread::spawn(move || -> std::io::Result<File> {
        for buf in rx {
            // One write of whole lines per window: a kill tears at most the last line.
            file.write_all(buf.as_bytes())?;
            file.flush()?;
        }
        Ok(file)
    });
    let window = WINDOW_PER_JOB * jobs;
    let mut items: Vec<Item> = Vec::with_capacity(window);
    loop {
        items.clear();
        while items.len() < window {
            let Some((source, body)) = input.next_source()? else {
                break;
            };
            let index = counts.parts() + items.len() as u64;
            items.push(Item {
                index,
                source,
                body,
            });
        }
        if items.is_empty() {
            break;
        }
        let done: Vec<(String, Tally)> = {
            use rayon::prelude::*;
            // (The bar counts parts planned; the window is written just after.)
            pool.install(|| {
                items
                    .par_iter()
                    .map(|it| {
                        let done = process(&ctx, it);
                        bar.inc(1);
                        done
                    })
                    .collect()
            })
        };
        let mut buf = String::with_capacity(done.iter().map(|(l, _)| l.len() + 1).sum());
        for (line, tally) in &done {
            buf.push_str(line);
            buf.push('\n');
            counts.add(*tally);
        }
        if tx.send(buf).is_err() {
            // The writer failed: its error is reported below.
            break;
        }
    }
    drop(tx);
    let mut file = writer
        .join()
        .map_err(|_| anyhow::anyhow!("the writer thread panicked"))?
        .with_context(|| format!("cannot write {out_shown}"))?;
    bar.finish_and_clear();

    let elapsed = started.elapsed().as_secs_f64();
    let summary = SummaryLine {
        schema: SCHEMA,
        kind: "batch-summary",
        parts: counts.parts(),
        planned: counts.planned,
        failed: counts.failed,
        no_guaranteed_grasp: counts.no_guaranteed,
        time_s: (!a.no_timings).then_some(elapsed),
    };
    writeln!(file, "{}", json_line(&summary))
        .and_then(|()| file.sync_all())
        .with_context(|| format!("cannot write {out_shown}"))?;
    let this_run = counts.parts() - resumed;
    // (`this_run` counts failed parts too: it is the throughput of the run.)
    let resumed_note = if resumed > 0 {
        format!(" ({resumed} already in {out_shown} were kept)")
    } else {
        String::new()
    };
    eprintln!(
        "batch: {} parts: {} planned ({} with no guaranteed grasp), {} failed; {this_run} parts done in {elapsed:.3} s ({:.0} parts/s, {jobs} threads){resumed_note}; results in {out_shown}",
        counts.parts(),
        counts.planned,
        counts.no_guaranteed,
        counts.failed,
        this_run as f64 / elapsed.max(1e-9),
    );
    Ok(if counts.failed > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

#[cfg(test)]
mod tests {
    use super::field_of;

    #[test]
    fn field_is_read_from_a_message() {
        assert_eq!(
            field_of(r#"p.jsonl:3: field "vertices[2]": expected [x, y]"#).as_deref(),
            Some("vertices[2]")
        );
        assert_eq!(field_of("p.jsonl:3: the file is empty"), None);
    }
}
