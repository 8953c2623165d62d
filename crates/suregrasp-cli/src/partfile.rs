//! Reading and validating part files (JSON).
//!
//! ```json
//! {"name": "triangle", "vertices": [[0, 0], [10, 0], [3, 2.5]], "cof": [2.6, 1.0], "mu": 0.25}
//! ```
//!
//! * `vertices` (required): at least three `[x, y]` points, either winding; a non-convex outline
//!   is replaced by its convex hull (with a warning).
//! * `mu` (required unless `--mu` is given): the finger-part friction coefficient, a number
//!   `>= 0`.
//! * `cof` (optional): the centre of friction `[x, y]`, strictly inside the hull; default: the
//!   area centroid of the outline.
//! * `name` (optional): a non-empty string; default: the file name without its extension.
//!
//! `null` for an optional field is the same as leaving it out. Unknown and repeated fields are
//! errors. The interval form of `mu` and the `uncertainty` object are reserved for a later
//! version and rejected with a "not supported yet" message.
//!
//! Every problem becomes one [`BadInput`] message naming the file, the field and the problem.

use crate::BadInput;
use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};
use std::cell::RefCell;
use std::fmt;
use suregrasp_core::part::{Part, PartError, PartWarning};

/// The fields a part file may have, in the order they are documented.
pub const FIELDS: [&str; 4] = ["name", "vertices", "cof", "mu"];

/// Parse and validate the text of a part file.
///
/// `label` is how the file is named in messages (its path as given); `stem` is the default part
/// name; `mu_override` is a (validated) `--mu` that replaces the file's `mu`.
pub fn parse(
    label: &str,
    stem: &str,
    text: &str,
    mu_override: Option<f64>,
) -> Result<(Part, Vec<PartWarning>), BadInput> {
    let fail = |field: Option<&str>, problem: String| {
        BadInput(match field {
            Some(f) => format!("{label}: field \"{f}\": {problem}"),
            None => format!("{label}: {problem}"),
        })
    };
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
        if key == "uncertainty" {
            return Err(fail(
                Some(key),
                "uncertainty is not supported yet (a later version will accept it); remove the field"
                    .into(),
            ));
        }
        if !FIELDS.contains(&key.as_str()) {
            let hint = match suggest(key) {
                Some(s) => format!(" (did you mean \"{s}\"?)"),
                None => String::new(),
            };
            return Err(fail(
                Some(key),
                format!(
                    "unknown field{hint}; a part file has the fields \"name\", \"vertices\", \"cof\" and \"mu\""
                ),
            ));
        }
    }
    let present = |k: &str| obj.get(k).filter(|v| !v.is_null());

    let name = match present("name") {
        None => stem.to_string(),
        Some(Value::String(s)) if !s.trim().is_empty() => s.clone(),
        Some(Value::String(_)) => {
            return Err(fail(Some("name"), "the name must not be empty".into()))
        }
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

    let cof = match present("cof") {
        None => None,
        Some(v) => Some(point(v).map_err(|(sub, p)| fail(Some(&format!("cof{sub}")), p))?),
    };

    let file_mu = match present("mu") {
        None => None,
        Some(Value::Number(n)) => {
            let mu = n.as_f64().unwrap_or(f64::NAN);
            if !(mu.is_finite() && mu >= 0.0) {
                return Err(fail(Some("mu"), PartError::BadMu { mu }.to_string()));
            }
            Some(mu)
        }
        Some(Value::Object(_)) => return Err(fail(
            Some("mu"),
            "the interval form {\"min\": a, \"max\": b} is not supported yet; give a single number"
                .into(),
        )),
        Some(v) => {
            return Err(fail(
                Some("mu"),
                format!("expected a number, found {}", describe(v)),
            ))
        }
    };
    let mu = match (mu_override, file_mu) {
        (Some(mu), _) | (None, Some(mu)) => mu,
        (None, None) => return Err(fail(
            Some("mu"),
            "missing; give the finger-part friction coefficient, e.g. \"mu\": 0.25 (or pass --mu)"
                .into(),
        )),
    };

    Part::new(&name, &vertices, cof, mu).map_err(|e| {
        let field = match &e {
            PartError::NonFiniteVertex { index, .. } => format!("vertices[{index}]"),
            other => other.field().to_string(),
        };
        fail(Some(&field), e.to_string())
    })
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
    let u = unknown.to_ascii_lowercase();
    let limit = match u.chars().count() {
        0..=3 => 1,
        4..=5 => 2,
        _ => 3,
    };
    FIELDS
        .iter()
        .chain(["uncertainty"].iter())
        .map(|f| (edit_distance(&u, f), *f))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, f)| f)
        .filter(|f| *f != "uncertainty")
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
    fn suggestions_for_typos() {
        assert_eq!(suggest("vertex"), Some("vertices"));
        assert_eq!(suggest("MU"), Some("mu"));
        assert_eq!(suggest("cog"), Some("cof"));
        assert_eq!(suggest("vertexes"), Some("vertices"));
        assert_eq!(suggest("Name"), Some("name"));
        assert_eq!(suggest("colour"), None);
        assert_eq!(suggest("points"), None);
        assert_eq!(suggest("uncertainy"), None);
    }

    #[test]
    fn defaults_and_override() {
        let (p, w) = parse(
            "x.json",
            "stem",
            r#"{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]], "cof": null}"#,
            Some(0.5),
        )
        .unwrap();
        assert!(w.is_empty());
        assert_eq!(p.name(), "stem");
        assert_eq!(p.cof(), [1.0, 1.0]);
        assert_eq!(p.mu(), 0.5);
    }
}
