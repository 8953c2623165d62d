//! Reading and validating part files (JSON).
//!
//! (Over 600 lines: one validator per field plus the path-recording JSON reader and their
//! tests; the fields' rules read best in one place.)
//!
//! ```json
//! {"name": "triangle", "vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [2.6, 1.0], "mu": 0.25}
//! ```
//!
//! * `vertices` (required): at least three `[x, y]` points, either winding; a non-convex outline
//!   is replaced by its convex hull (with a warning).
//! * `mu` (required unless `--mu` or `--mu-min`/`--mu-max` is given): the finger-part friction
//!   coefficient, a number `>= 0`, or an interval `{"min": a, "max": b}` (`0 <= a <= b`) when it
//!   is only known to lie in between.
//! * `cof` (optional): the centre of friction `[x, y]`, strictly inside the hull; default: the
//!   area centroid of the outline. When it is known only to a region: `{"center": [x, y],
//!   "radius": r}` (a disk; `center` optional, default the area centroid) or `{"polygon": [[x,
//!   y], ...]}` (convex, either winding; its area centroid is the nominal COF). The region must
//!   lie strictly inside the hull.
//! * `name` (optional): a non-empty string; default: the file name without its extension.
//! * `uncertainty` (optional): `{"phi": D, "ori": D, "delta": D}`, the +- bounds in degrees of
//!   the gripper orientation, the part orientation and the motion direction; each field
//!   optional (default 0). `"shape": E` (a vertex tolerance) is read and must be 0: a shape
//!   tolerance is not analysed yet, and a nonzero one is refused rather than ignored.
//! * `avoid_edges` (optional): a list of untouchable edges (Section VII, e.g. wet glue), as the
//!   paper's 1-based edge numbers the outputs use (`e1` the longest, counter-clockwise): `[1, 3]`.
//!   Each must be an integer from 1 to the part's number of edges (after the hull is taken);
//!   repeats are allowed and count once. The command line's `--avoid-edge` adds to the list.
//!
//! `null` for an optional field (or an optional field of `uncertainty`) is the same as leaving
//! it out. Unknown and repeated fields are errors, inside `mu` and `uncertainty` too. Whether
//! the bounds make sense (none negative, `min <= max`, `phi + ori < 180`, `delta < 90`) is
//! decided by [`Uncertainty::validate`], whose message is reported.
//!
//! Every problem becomes one [`BadInput`] message naming the file, the field and the problem.

use crate::BadInput;
use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};
use std::cell::RefCell;
use std::fmt;
use suregrasp_core::cof::CofRegion;
use suregrasp_core::part::{Part, PartError, PartWarning};
use suregrasp_core::uncertainty::Uncertainty;

/// The fields a part file may have, in the order they are documented.
pub const FIELDS: [&str; 6] = [
    "name",
    "vertices",
    "cof",
    "mu",
    "uncertainty",
    "avoid_edges",
];

/// The fields of the `uncertainty` object, in the order they are documented.
pub const UNCERTAINTY_FIELDS: [&str; 4] = ["phi", "ori", "delta", "shape"];

/// The fields of the region forms of `cof`.
pub const COF_FIELDS: [&str; 3] = ["center", "radius", "polygon"];

/// The fields of the interval form of `mu`.
pub const MU_FIELDS: [&str; 2] = ["min", "max"];

/// The interval form of `mu`, as messages show it.
const MU_INTERVAL: &str = r#"{"min": a, "max": b}"#;

/// A validated part file.
#[derive(Debug)]
pub struct Parsed {
    /// The part, built with the lowest friction coefficient.
    pub part: Part,
    /// The file's `vertices` as given (input order, before the convex hull): the real outline
    /// the pictures draw, notches included (`DrawOptions::input_outline`).
    pub outline: Vec<[f64; 2]>,
    /// The uncertainty the file states: its friction interval (after any override) and its
    /// angle bounds, zero when absent.
    pub u: Uncertainty,
    /// The warnings about its outline.
    pub warnings: Vec<PartWarning>,
    /// The file's untouchable edges (`avoid_edges`), 0-based, in the file's order (repeats
    /// kept); empty when absent.
    pub avoid_edges: Vec<usize>,
    /// Where the file says the COF may be ([`CofRegion::Point`] for a point or no `cof`),
    /// validated against the part.
    pub cof_region: CofRegion,
}

/// The longest part name: output names add up to 28 characters (`-figure3`,
/// `-offset-grasp-plane2.json`) and must stay well within the usual 255-byte limit.
pub const NAME_MAX: usize = 100;

/// The rule for part names, as messages say it.
const NAME_RULE: &str = "a part name is used in output file names, so it may contain only the letters A-Z and a-z, the digits 0-9, '.', '_' and '-', must start with a letter, a digit or '_', and may have at most 100 characters";

/// Why `name` cannot be a part name, if it cannot: it becomes the start of output file names
/// (`NAME-push-stability.svg`), so it must be one plain, portable file-name component.
pub fn name_problem(name: &str) -> Option<String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-');
    let first_ok = |c: char| c.is_ascii_alphanumeric() || c == '_';
    if name.trim().is_empty() {
        return Some("the name is empty".into());
    }
    let count = name.chars().count();
    if count > NAME_MAX {
        return Some(format!("the name has {count} characters"));
    }
    if let Some(c) = name.chars().find(|&c| !allowed(c)) {
        let what = match c {
            '/' | '\\' => format!("a path separator {c:?}"),
            '\0' => "a NUL character".to_string(),
            c if c.is_control() => format!("the control character {:?}", c),
            ' ' => "a space".to_string(),
            c => format!("the character {c:?}"),
        };
        return Some(format!("the name {name:?} contains {what}"));
    }
    if !name.starts_with(first_ok) {
        return Some(format!("the name {name:?} starts with {:?}", &name[..1]));
    }
    None
}

/// The default part name: the file name without its extension, made a valid name (every
/// other character replaced by '_', a leading '.' or '-' by '_', cut to [`NAME_MAX`]).
pub(crate) fn default_name(stem: &str) -> String {
    let mut name: String = stem
        .chars()
        .take(NAME_MAX)
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect();
    // (Every character is ASCII now, so the first is one byte.)
    if !name.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_') {
        name.replace_range(..1, "_");
    }
    if name.is_empty() {
        name.push_str("part");
    }
    name
}

/// What an edge number is, as messages say it.
const EDGE_NUMBER: &str =
    "an edge number K >= 1 (the paper's e1..en, as the outputs name edges: e1 the longest, counter-clockwise)";

/// Parse and validate the text of a part file.
///
/// `label` is how the file is named in messages (its path as given); `stem` is the default part
/// name; `mu_override` is a (validated) friction interval `[min, max]` from the command line
/// (`--mu X` is `[X, X]`) that replaces the file's `mu`. The file's own `mu`, if any, must be
/// valid all the same.
pub fn parse(
    label: &str,
    stem: &str,
    text: &str,
    mu_override: Option<[f64; 2]>,
) -> Result<Parsed, BadInput> {
    let fail = |field: Option<&str>, problem: String| {
        BadInput(match field {
            Some(f) => format!("{label}: field \"{f}\": {problem}"),
            None => format!("{label}: {problem}"),
        })
    };
    // A UTF-8 byte-order mark (as some Windows editors write) is not JSON; skip it.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(fail(
            None,
            "the file is empty; expected a JSON object such as {\"vertices\": [[x, y], ...], \"mu\": 0.25}"
                .into(),
        ));
    }
    let value = parse_json(text).map_err(|(path, problem)| fail(path.as_deref(), problem))?;
    let Value::Object(obj) = value else {
        return Err(fail(
            None,
            format!(
                "expected a JSON object such as {{\"vertices\": [[x, y], ...], \"mu\": 0.25}}, found {}",
                describe(&value)
            ),
        ));
    };
    for key in obj.keys() {
        if !FIELDS.contains(&key.as_str()) {
            let hint = match suggest(key) {
                Some(s) => format!(" (did you mean \"{s}\"?)"),
                None => String::new(),
            };
            return Err(fail(
                Some(key),
                format!(
                    "unknown field{hint}; a part file has the fields \"name\", \"vertices\", \"cof\", \"mu\", \"uncertainty\" and \"avoid_edges\""
                ),
            ));
        }
    }
    let present = |k: &str| obj.get(k).filter(|v| !v.is_null());

    let name = match present("name") {
        None => default_name(stem),
        Some(Value::String(s)) => match name_problem(s) {
            None => s.clone(),
            Some(problem) => return Err(fail(Some("name"), format!("{problem}; {NAME_RULE}"))),
        },
        Some(v) => {
            return Err(fail(
                Some("name"),
                format!("expected a string, found {}", describe(v)),
            ))
        }
    };

    let vertices = match present("vertices") {
        None => {
            return Err(fail(
                Some("vertices"),
                "missing; give the outline as a list of [x, y] points, e.g. [[0, 0], [10, 0], [3, 2.5]]"
                    .into(),
            ))
        }
        Some(Value::Array(items)) => {
            let mut pts = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                let field = format!("vertices[{i}]");
                pts.push(point(item).map_err(|(sub, p)| fail(Some(&format!("{field}{sub}")), p))?);
            }
            pts
        }
        Some(v) => {
            return Err(fail(
                Some("vertices"),
                format!("expected a list of [x, y] points, found {}", describe(v)),
            ))
        }
    };

    // The COF: a point, or a region (a disk or a polygon) whose centre is the nominal COF.
    enum CofForm {
        Point(Option<[f64; 2]>),
        Disk(Option<[f64; 2]>, f64),
        Polygon(Vec<[f64; 2]>),
    }
    let cof_form = match present("cof") {
        None => CofForm::Point(None),
        Some(Value::Object(fields)) => {
            check_keys(fields, &COF_FIELDS, "the region form of \"cof\"", |k| {
                format!("cof.{k}")
            })
            .map_err(|(f, p)| fail(Some(&f), p))?;
            let get = |k: &str| fields.get(k).filter(|v| !v.is_null());
            match (get("center"), get("radius"), get("polygon")) {
                (_, Some(_), Some(_)) | (Some(_), None, Some(_)) => {
                    return Err(fail(
                        Some("cof"),
                        "give either a disk {\"center\": [x, y], \"radius\": r} or a polygon {\"polygon\": [[x, y], ...]}, not both".into(),
                    ))
                }
                (c, Some(r), None) => {
                    let center = match c {
                        None => None,
                        Some(v) => Some(
                            point(v).map_err(|(sub, p)| fail(Some(&format!("cof.center{sub}")), p))?,
                        ),
                    };
                    let radius = match r {
                        Value::Number(n) => n.as_f64().unwrap_or(f64::NAN),
                        other => {
                            return Err(fail(
                                Some("cof.radius"),
                                format!("expected a number, found {}", describe(other)),
                            ))
                        }
                    };
                    if !(radius.is_finite() && radius >= 0.0) {
                        return Err(fail(
                            Some("cof.radius"),
                            format!("the radius must be a finite number >= 0, not {radius}"),
                        ));
                    }
                    CofForm::Disk(center, radius)
                }
                (Some(_), None, None) => {
                    return Err(fail(
                        Some("cof.radius"),
                        "missing; a COF disk is {\"center\": [x, y], \"radius\": r} (for a known COF give the point [x, y] itself)".into(),
                    ))
                }
                (None, None, Some(Value::Array(items))) => {
                    let mut pts = Vec::with_capacity(items.len());
                    for (i, item) in items.iter().enumerate() {
                        pts.push(point(item).map_err(|(sub, p)| {
                            fail(Some(&format!("cof.polygon[{i}]{sub}")), p)
                        })?);
                    }
                    CofForm::Polygon(pts)
                }
                (None, None, Some(v)) => {
                    return Err(fail(
                        Some("cof.polygon"),
                        format!("expected a list of [x, y] points, found {}", describe(v)),
                    ))
                }
                (None, None, None) => {
                    return Err(fail(
                        Some("cof"),
                        "an empty region; give {\"center\": [x, y], \"radius\": r} or {\"polygon\": [[x, y], ...]}".into(),
                    ))
                }
            }
        }
        Some(v) => CofForm::Point(Some(
            point(v).map_err(|(sub, p)| fail(Some(&format!("cof{sub}")), p))?,
        )),
    };
    let cof = match &cof_form {
        CofForm::Point(c) | CofForm::Disk(c, _) => *c,
        CofForm::Polygon(pts) => {
            if pts.len() < 3 {
                return Err(fail(
                    Some("cof.polygon"),
                    format!("a COF polygon needs at least 3 vertices, not {}", pts.len()),
                ));
            }
            Some(polygon_centroid(pts))
        }
    };

    // The file's friction: one number or an interval, each value checked on its own.
    let check_mu = |field: &str, v: &Value| -> Result<f64, BadInput> {
        let Value::Number(n) = v else {
            return Err(fail(
                Some(field),
                format!("expected a number, found {}", describe(v)),
            ));
        };
        let mu = n.as_f64().unwrap_or(f64::NAN);
        Uncertainty::exact(mu)
            .validate()
            .map_err(|e| fail(Some(field), e.message))?;
        Ok(mu)
    };
    let file_mu: Option<[f64; 2]> = match present("mu") {
        None => None,
        Some(Value::Object(interval)) => {
            check_keys(interval, &MU_FIELDS, "the interval form of \"mu\"", |k| {
                format!("mu.{k}")
            })
            .map_err(|(f, p)| fail(Some(&f), p))?;
            let mut bounds = [0.0; 2];
            for (slot, key) in bounds.iter_mut().zip(MU_FIELDS) {
                let field = format!("mu.{key}");
                *slot = match interval.get(key).filter(|v| !v.is_null()) {
                    None => {
                        return Err(fail(
                            Some(&field),
                            "missing; the interval form of \"mu\" is {\"min\": a, \"max\": b}, e.g. {\"min\": 0.15, \"max\": 0.35}"
                                .into(),
                        ))
                    }
                    Some(v) => check_mu(&field, v)?,
                };
            }
            let u = Uncertainty {
                mu_min: bounds[0],
                mu_max: bounds[1],
                ..Uncertainty::exact(0.0)
            };
            u.validate().map_err(|e| fail(Some(e.field), e.message))?;
            Some(bounds)
        }
        Some(Value::Number(_)) => {
            let mu = check_mu("mu", &obj["mu"])?;
            Some([mu, mu])
        }
        Some(v) => {
            let problem = format!(
                "expected a number, found {} (for a friction interval: {MU_INTERVAL})",
                describe(v)
            );
            return Err(fail(Some("mu"), problem));
        }
    };
    let [mu_min, mu_max] = match (mu_override, file_mu) {
        (Some(mu), _) | (None, Some(mu)) => mu,
        (None, None) => return Err(fail(
            Some("mu"),
            "missing; give the finger-part friction coefficient, e.g. \"mu\": 0.25 (or pass --mu)"
                .into(),
        )),
    };

    let mut u = Uncertainty {
        mu_min,
        mu_max,
        ..Uncertainty::exact(0.0)
    };
    match present("uncertainty") {
        None => {}
        Some(Value::Object(fields)) => {
            check_keys(fields, &UNCERTAINTY_FIELDS, "the \"uncertainty\" object", |k| {
                format!("uncertainty.{k}")
            })
            .map_err(|(f, p)| fail(Some(&f), p))?;
            for key in UNCERTAINTY_FIELDS {
                let field = format!("uncertainty.{key}");
                let Some(v) = fields.get(key).filter(|v| !v.is_null()) else {
                    continue;
                };
                let Value::Number(n) = v else {
                    return Err(fail(
                        Some(&field),
                        format!("expected a number of degrees, found {}", describe(v)),
                    ));
                };
                let d = n.as_f64().unwrap_or(f64::NAN);
                if key == "shape" {
                    if !(d.is_finite() && d >= 0.0) {
                        return Err(fail(
                            Some(&field),
                            format!("expected a tolerance >= 0 in the part's units, found {d}"),
                        ));
                    }
                    if d > 0.0 {
                        return Err(fail(
                            Some(&field),
                            format!("a shape tolerance ({d}) is not analysed yet: suregrasp would treat the outline as exact and could promise moves that fail; remove it (or set 0), or grow the COF region and the angle bounds to cover it"),
                        ));
                    }
                    continue;
                }
                // Each bound on its own first, so the message names the field at fault.
                let mut alone = Uncertainty::exact(0.0);
                *angle_mut(&mut alone, key) = d;
                alone
                    .validate()
                    .map_err(|e| fail(Some(&field), e.message))?;
                *angle_mut(&mut u, key) = d;
            }
            // Then together (phi + ori).
            u.validate().map_err(|e| fail(Some(e.field), e.message))?;
        }
        Some(v) => {
            return Err(fail(
                Some("uncertainty"),
                format!(
                    "expected an object such as {{\"phi\": 2, \"ori\": 10, \"delta\": 3}} (+- bounds in degrees), found {}",
                    describe(v)
                ),
            ))
        }
    }
    // The untouchable edges' form now; their range once the part (its hull) is known.
    let mut avoid: Vec<(String, u64)> = Vec::new();
    match present("avoid_edges") {
        None => {}
        Some(Value::Array(items)) => {
            for (i, item) in items.iter().enumerate() {
                let field = format!("avoid_edges[{i}]");
                match item.as_u64() {
                    Some(k) if k >= 1 => avoid.push((field, k)),
                    _ => {
                        return Err(fail(
                            Some(&field),
                            format!("expected {EDGE_NUMBER}, found {}", describe(item)),
                        ))
                    }
                }
            }
        }
        Some(v) => {
            return Err(fail(
                Some("avoid_edges"),
                format!(
                    "expected a list of edge numbers such as [1, 3] (the paper's 1-based e1..en, as the outputs name edges), found {}",
                    describe(v)
                ),
            ))
        }
    }
    let mu = mu_min;

    let (part, warnings) = Part::new(&name, &vertices, cof, mu).map_err(|e| {
        let field = match &e {
            PartError::NonFiniteVertex { index, .. }
            | PartError::CoordinateTooLarge { index, .. } => format!("vertices[{index}]"),
            other => other.field().to_string(),
        };
        fail(Some(&field), e.to_string())
    })?;
    let cof_region = match cof_form {
        CofForm::Point(_) => CofRegion::Point,
        CofForm::Disk(center, radius) => CofRegion::Disk {
            center: center.unwrap_or(part.cof()),
            radius,
        },
        CofForm::Polygon(vertices) => CofRegion::Polygon { vertices },
    };
    cof_region
        .validate(&part)
        .map_err(|e| fail(Some(e.field), e.message))?;
    let mut avoid_edges = Vec::with_capacity(avoid.len());
    for (field, k) in avoid {
        match usize::try_from(k) {
            Ok(k) if k <= part.len() => avoid_edges.push(k - 1),
            _ => {
                return Err(fail(
                    Some(&field),
                    format!(
                        "the part has no edge e{k}: its edges are e1 to e{} (numbered as in the outputs: e1 the longest, counter-clockwise)",
                        part.len()
                    ),
                ))
            }
        }
    }
    Ok(Parsed {
        part,
        outline: vertices,
        u,
        warnings,
        avoid_edges,
        cof_region,
    })
}

/// The area centroid of a polygon (the nominal COF of a COF polygon); the mean of its vertices
/// when it has no area (then [`CofRegion::validate`] refuses it).
fn polygon_centroid(v: &[[f64; 2]]) -> [f64; 2] {
    let m = v.len();
    let (mut cx, mut cy, mut a2) = (0.0, 0.0, 0.0);
    for i in 0..m {
        let (p, q) = (v[i], v[(i + 1) % m]);
        let w = p[0] * q[1] - q[0] * p[1];
        cx += (p[0] + q[0]) * w;
        cy += (p[1] + q[1]) * w;
        a2 += w;
    }
    if a2.abs() > 0.0 && (cx / a2).is_finite() && (cy / a2).is_finite() {
        [cx / (3.0 * a2), cy / (3.0 * a2)]
    } else {
        let k = m as f64;
        [
            v.iter().map(|p| p[0]).sum::<f64>() / k,
            v.iter().map(|p| p[1]).sum::<f64>() / k,
        ]
    }
}

/// The angle bound `key` (`phi`, `ori` or `delta`) of `u`.
fn angle_mut<'a>(u: &'a mut Uncertainty, key: &str) -> &'a mut f64 {
    match key {
        "phi" => &mut u.phi,
        "ori" => &mut u.ori,
        _ => &mut u.delta,
    }
}

/// Reject a key of the nested object `obj` that is not in `known`; on error, the field's path
/// (from `path`) and the problem. `what` names the object in the message.
fn check_keys(
    obj: &Map<String, Value>,
    known: &[&str],
    what: &str,
    path: impl Fn(&str) -> String,
) -> Result<(), (String, String)> {
    for key in obj.keys() {
        if !known.contains(&key.as_str()) {
            let names: Vec<String> = known.iter().map(|k| format!("\"{k}\"")).collect();
            let list = match names.split_last() {
                Some((last, rest)) if !rest.is_empty() => {
                    format!("{} and {last}", rest.join(", "))
                }
                _ => names.join(""),
            };
            let hint = match closest(key, known) {
                Some(s) => format!(" (did you mean \"{s}\"?)"),
                None => String::new(),
            };
            return Err((
                path(key),
                format!("unknown field{hint}; {what} has the fields {list}"),
            ));
        }
    }
    Ok(())
}

/// A point `[x, y]`; on error, the sub-path (`""` or `"[k]"`) and the problem.
fn point(v: &Value) -> Result<[f64; 2], (String, String)> {
    match v {
        Value::Array(xs) if xs.len() == 2 => {
            let mut p = [0.0; 2];
            for (k, x) in xs.iter().enumerate() {
                p[k] = match x {
                    Value::Number(n) => n.as_f64().unwrap_or(f64::NAN),
                    other => {
                        return Err((
                            format!("[{k}]"),
                            format!("expected a number, found {}", describe(other)),
                        ))
                    }
                };
                if !p[k].is_finite() {
                    return Err((format!("[{k}]"), "the number is not finite".into()));
                }
            }
            Ok(p)
        }
        other => Err((
            String::new(),
            format!(
                "expected a point [x, y] of two numbers, found {}",
                describe(other)
            ),
        )),
    }
}

/// "a string", "an array of 3 values", ...
fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string {s:?}"),
        Value::Array(a) if a.len() == 1 => "an array of 1 value".into(),
        Value::Array(a) => format!("an array of {} values", a.len()),
        Value::Object(_) => "an object".into(),
    }
}

/// The known field closest to an unknown one, ignoring case (edit distance at most 1 for short
/// names, 2 up to five letters, 3 beyond).
fn suggest(unknown: &str) -> Option<&'static str> {
    closest(unknown, &FIELDS)
}

/// The name in `known` closest to `unknown`, by the rule of [`suggest`].
fn closest<'a>(unknown: &str, known: &[&'a str]) -> Option<&'a str> {
    let u = unknown.to_ascii_lowercase();
    let limit = match u.chars().count() {
        0..=3 => 1,
        4..=5 => 2,
        _ => 3,
    };
    known
        .iter()
        .map(|f| (edit_distance(&u, f), *f))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, f)| f)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

// ---------------------------------------------------------------------------------------------
// JSON with paths: serde_json's parser, plus a record of which field was being read when it
// failed (so "number out of range at line 3 column 14" can name `vertices[1][0]`), and duplicate
// keys rejected instead of silently keeping the last.

/// Parse `text` as one JSON value; on error, the path of the innermost field being read (if
/// any) and the problem with its line and column.
fn parse_json(text: &str) -> Result<Value, (Option<String>, String)> {
    let failed_at = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    let result = Seed {
        path: String::new(),
        failed_at: &failed_at,
    }
    .deserialize(&mut de)
    .and_then(|v| de.end().map(|()| v));
    result.map_err(|e| {
        let path = failed_at.into_inner().filter(|p: &String| !p.is_empty());
        (path, json_problem(&e))
    })
}

fn json_problem(e: &serde_json::Error) -> String {
    let full = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    let msg = full.strip_suffix(&suffix).unwrap_or(&full);
    let msg = if msg == "number out of range" {
        "number out of range (not a finite 64-bit floating-point number)"
    } else {
        msg
    };
    if e.line() == 0 {
        msg.to_string()
    } else {
        format!("line {}, column {}: {msg}", e.line(), e.column())
    }
}

struct Seed<'a> {
    path: String,
    failed_at: &'a RefCell<Option<String>>,
}

impl<'de> DeserializeSeed<'de> for Seed<'_> {
    type Value = Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        let failed_at = self.failed_at;
        let path = self.path.clone();
        let r = d.deserialize_any(self);
        if r.is_err() {
            let mut slot = failed_at.borrow_mut();
            if slot.is_none() {
                *slot = Some(path);
            }
        }
        r
    }
}

impl<'de> Visitor<'de> for Seed<'_> {
    type Value = Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| E::custom("number out of range"))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        loop {
            let seed = Seed {
                path: format!("{}[{}]", self.path, out.len()),
                failed_at: self.failed_at,
            };
            match seq.next_element_seed(seed)? {
                Some(v) => out.push(v),
                None => return Ok(Value::Array(out)),
            }
        }
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let path = if self.path.is_empty() {
                key.clone()
            } else {
                format!("{}.{key}", self.path)
            };
            if out.contains_key(&key) {
                *self.failed_at.borrow_mut() = Some(path);
                return Err(de::Error::custom("the field appears more than once"));
            }
            let v = map.next_value_seed(Seed {
                path,
                failed_at: self.failed_at,
            })?;
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse("p.json", "p", text, None).unwrap_err().0
    }

    const TRI: &str = r#""vertices": [[0, 0], [10, 0], [3, 2.5]]"#;

    #[test]
    fn interval_mu_and_uncertainty() {
        let Parsed { part: p, u, .. } = parse(
            "p.json",
            "p",
            &format!(
                r#"{{{TRI}, "mu": {{"min": 0.15, "max": 0.35}}, "uncertainty": {{"phi": 5, "ori": 50, "delta": null}}}}"#
            ),
            None,
        )
        .unwrap();
        assert_eq!(p.mu(), 0.15);
        assert_eq!(
            u,
            Uncertainty {
                mu_min: 0.15,
                mu_max: 0.35,
                phi: 5.0,
                ori: 50.0,
                delta: 0.0
            }
        );
        // A plain mu and no uncertainty: exact.
        let u = parse("p.json", "p", &format!(r#"{{{TRI}, "mu": 0.3}}"#), None)
            .unwrap()
            .u;
        assert_eq!(u, Uncertainty::exact(0.3));
        // An override replaces the interval, which must still be valid.
        let Parsed { part: p, u, .. } = parse(
            "p.json",
            "p",
            &format!(r#"{{{TRI}, "mu": {{"min": 0.1, "max": 0.2}}}}"#),
            Some([0.4, 0.5]),
        )
        .unwrap();
        assert_eq!((p.mu(), u.mu_min, u.mu_max), (0.4, 0.4, 0.5));
        let e = parse(
            "p.json",
            "p",
            &format!(r#"{{{TRI}, "mu": {{"min": 0.3, "max": 0.2}}}}"#),
            Some([0.4, 0.5]),
        )
        .unwrap_err()
        .0;
        assert!(e.contains("field \"mu\""), "{e}");
    }

    /// Issue 12: the COF as a disk (centre optional: the part's default COF) or a polygon
    /// (nominal COF its centroid); bad regions name their field.
    #[test]
    fn cof_regions_parse_and_bad_ones_name_their_field() {
        let region = |cof: &str| {
            parse(
                "p.json",
                "p",
                &format!(r#"{{{TRI}, "mu": 0.2, "cof": {cof}}}"#),
                None,
            )
            .map(|p| (p.part.cof(), p.cof_region))
            .map_err(|e| e.0)
        };
        let (c, r) = region(r#"{"center": [3, 1], "radius": 0.2}"#).unwrap();
        assert_eq!(c, [3.0, 1.0]);
        assert_eq!(
            r,
            CofRegion::Disk {
                center: [3.0, 1.0],
                radius: 0.2
            }
        );
        let (c, r) = region(r#"{"radius": 0.1}"#).unwrap();
        assert_eq!(
            r,
            CofRegion::Disk {
                center: c,
                radius: 0.1
            }
        );
        let (c, r) =
            region(r#"{"polygon": [[2.5, 0.5], [3.5, 0.5], [3.5, 1.5], [2.5, 1.5]]}"#).unwrap();
        assert!(
            (c[0] - 3.0).abs() < 1e-12 && (c[1] - 1.0).abs() < 1e-12,
            "{c:?}"
        );
        assert!(matches!(r, CofRegion::Polygon { ref vertices } if vertices.len() == 4));
        let (_, r) = region("[3, 1]").unwrap();
        assert_eq!(r, CofRegion::Point);
        for (cof, expect) in [
            (r#"{"center": [3, 1]}"#, "field \"cof.radius\": missing"),
            (
                r#"{"center": [3, 1], "radius": -1}"#,
                "field \"cof.radius\": the radius must be a finite number >= 0",
            ),
            (
                r#"{"center": [3, 1], "radius": "1"}"#,
                "field \"cof.radius\": expected a number",
            ),
            (r#"{"center": [3, 1], "radius": 5}"#, "field \"cof.radius\""),
            (r#"{"center": [3], "radius": 0.1}"#, "field \"cof.center"),
            (r#"{"radius": 0.1, "polygon": [[0, 0]]}"#, "not both"),
            (
                r#"{"polygon": [[2, 0.5], [3, 0.5]]}"#,
                "at least 3 vertices",
            ),
            (
                r#"{"polygon": 4}"#,
                "field \"cof.polygon\": expected a list",
            ),
            (
                r#"{"polygon": [[1, 0.5], [9, 0.5], [3, 2.4]]}"#,
                "field \"cof.polygon",
            ),
            (
                r#"{"centre": [3, 1], "radius": 0.1}"#,
                "field \"cof.centre\": unknown field",
            ),
            ("{}", "field \"cof\": an empty region"),
        ] {
            let e = region(cof).unwrap_err();
            assert!(e.contains(expect), "{cof}: {e}");
        }
        let e = err(&format!(
            r#"{{{TRI}, "mu": 0.2, "uncertainty": {{"shape": 0.1}}}}"#
        ));
        assert!(
            e.contains("field \"uncertainty.shape\"") && e.contains("not analysed"),
            "{e}"
        );
        assert!(parse(
            "p.json",
            "p",
            &format!(r#"{{{TRI}, "mu": 0.2, "uncertainty": {{"shape": 0}}}}"#),
            None
        )
        .is_ok());
    }

    #[test]
    fn bad_intervals_and_bounds_name_their_field() {
        for (text, expect) in [
            (r#""mu": {"min": -0.1, "max": 0.2}"#, "field \"mu.min\": the friction coefficient must be a finite number >= 0, got -0.1"),
            (r#""mu": {"min": 0.1, "max": -2}"#, "field \"mu.max\""),
            (r#""mu": {"min": 0.3, "max": 0.2}"#, "field \"mu\": the friction interval has min 0.3 > max 0.2"),
            (r#""mu": {"min": 0.3}"#, "field \"mu.max\": missing"),
            (r#""mu": {"min": 0.1, "max": 0.2, "mid": 0.15}"#, "field \"mu.mid\": unknown field"),
            (r#""mu": {"min": "0.1", "max": 0.2}"#, "field \"mu.min\": expected a number"),
            (r#""mu": [0.1, 0.2]"#, "field \"mu\": expected a number, found an array of 2 values (for a friction interval"),
            (r#""mu": 0.2, "uncertainty": {"ori": -1}"#, "field \"uncertainty.ori\": an uncertainty bound must be a finite number of degrees >= 0, got -1"),
            (r#""mu": 0.2, "uncertainty": {"ori": 200}"#, "field \"uncertainty.ori\": phi + ori = 200"),
            (r#""mu": 0.2, "uncertainty": {"phi": 100, "ori": 80}"#, "field \"uncertainty.phi\": phi + ori = 180 degrees covers every orientation"),
            (r#""mu": 0.2, "uncertainty": {"delta": 90}"#, "field \"uncertainty.delta\": delta = 90 degrees covers every direction"),
            (r#""mu": 0.2, "uncertainty": {"psi": 1}"#, "field \"uncertainty.psi\": unknown field (did you mean \"phi\"?); the \"uncertainty\" object has the fields \"phi\", \"ori\", \"delta\" and \"shape\""),
            (r#""mu": 0.2, "uncertainty": {"phi": "1"}"#, "field \"uncertainty.phi\": expected a number of degrees"),
            (r#""mu": 0.2, "uncertainty": 5"#, "field \"uncertainty\": expected an object"),
        ] {
            let e = err(&format!("{{{TRI}, {text}}}"));
            assert!(e.contains(expect), "{text}: {e}");
        }
    }

    #[test]
    fn paths_name_the_failing_field() {
        let e = err(r#"{"vertices": [[0, 0], [1, 1e999], [0, 1]], "mu": 0.1}"#);
        assert!(e.contains("field \"vertices[1][1]\""), "{e}");
        assert!(e.contains("out of range"), "{e}");
        let e = err(r#"{"vertices": [[0, 0] [1, 0]], "mu": 0.1}"#);
        assert!(
            e.starts_with("p.json: field \"vertices\": line 1, column 22"),
            "{e}"
        );
        let e = err(r#"{"mu": 0.1, "mu": 0.2}"#);
        assert!(
            e.contains("field \"mu\"") && e.contains("more than once"),
            "{e}"
        );
        let e = err(r#"{"vertices": [], "mu": 0.1} x"#);
        assert!(
            e.starts_with("p.json: line 1, column 29: trailing characters"),
            "{e}"
        );
    }

    #[test]
    fn avoid_edges_are_one_based_and_checked_against_the_hull() {
        let parsed = |extra: &str| {
            parse(
                "p.json",
                "p",
                &format!(r#"{{{TRI}, "mu": 0.2, {extra}}}"#),
                None,
            )
        };
        // 1-based in the file, 0-based after; order and repeats kept (the planner dedups).
        let p = parsed(r#""avoid_edges": [3, 1, 3]"#).unwrap();
        assert_eq!(p.avoid_edges, [2, 0, 2]);
        assert!(parsed(r#""avoid_edges": []"#)
            .unwrap()
            .avoid_edges
            .is_empty());
        for (text, expect) in [
            (r#""avoid_edges": [1, 4]"#, "p.json: field \"avoid_edges[1]\": the part has no edge e4: its edges are e1 to e3"),
            (r#""avoid_edges": [0]"#, "field \"avoid_edges[0]\": expected an edge number K >= 1 (the paper's e1..en, as the outputs name edges: e1 the longest, counter-clockwise), found the number 0"),
            (r#""avoid_edges": [2, -1]"#, "field \"avoid_edges[1]\": expected an edge number K >= 1"),
            (r#""avoid_edges": [1.5]"#, "found the number 1.5"),
            (r#""avoid_edges": ["e2"]"#, "field \"avoid_edges[0]\": expected an edge number K >= 1 (the paper's e1..en, as the outputs name edges: e1 the longest, counter-clockwise), found the string \"e2\""),
            (r#""avoid_edges": 2"#, "field \"avoid_edges\": expected a list of edge numbers such as [1, 3]"),
            (r#""avoid_edges": [18446744073709551616]"#, "field \"avoid_edges[0]\": expected an edge number"),
            (r#""avoid_edge": [1]"#, "field \"avoid_edge\": unknown field (did you mean \"avoid_edges\"?)"),
        ] {
            let e = parsed(text).unwrap_err().0;
            assert!(e.contains(expect), "{text}: {e}");
        }
        // A vertex inside the hull is dropped: the square has four edges, not five.
        let e = parse(
            "q.json",
            "q",
            r#"{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]], "mu": 0.2, "avoid_edges": [5]}"#,
            None,
        )
        .unwrap_err()
        .0;
        assert!(
            e.contains("field \"avoid_edges[0]\": the part has no edge e5: its edges are e1 to e4"),
            "{e}"
        );
    }

    #[test]
    fn suggestions_for_typos() {
        assert_eq!(suggest("vertex"), Some("vertices"));
        assert_eq!(suggest("MU"), Some("mu"));
        assert_eq!(suggest("cog"), Some("cof"));
        assert_eq!(suggest("vertexes"), Some("vertices"));
        assert_eq!(suggest("Name"), Some("name"));
        assert_eq!(suggest("colour"), None);
        assert_eq!(suggest("points"), None);
        assert_eq!(suggest("uncertainy"), Some("uncertainty"));
        assert_eq!(closest("ory", &UNCERTAINTY_FIELDS), Some("ori"));
        assert_eq!(closest("maximum", &MU_FIELDS), None);
    }

    #[test]
    fn defaults_and_override() {
        let Parsed {
            part: p,
            warnings: w,
            avoid_edges,
            ..
        } = parse(
            "x.json",
            "stem",
            r#"{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]], "cof": null, "avoid_edges": null}"#,
            Some([0.5, 0.5]),
        )
        .unwrap();
        assert!(avoid_edges.is_empty());
        assert!(w.is_empty());
        assert_eq!(p.name(), "stem");
        assert_eq!(p.cof(), [1.0, 1.0]);
        assert_eq!(p.mu(), 0.5);
    }
}
