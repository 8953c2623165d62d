//! Reading and validating setup files (JSON): the gripper, where the part lies and how well
//! that is known, the obstacles, the part's body (issue 11; the core's `setup::Setup`).
//!
//! ```json
//! {
//!   "units": "cm",
//!   "gripper": {"max_opening": 15, "finger_length": 30, "finger_thickness": 1,
//!               "closing": {"speed_ratio": 1}, "positioning_error": 0.1},
//!   "part": {"x": 40, "y": 20, "theta": 0, "xy": {"radius": 0.5}, "height": 2, "mass": 0.06},
//!   "obstacles": [{"name": "wall", "vertices": [[20, 40], [60, 40], [60, 42], [20, 42]]}]
//! }
//! ```
//!
//! Every field is required but `gripper.closing` (default `{"speed_ratio": 1}`),
//! `obstacles` (default none) and an obstacle's `name` (default `obstacles[K]`). Unknown and
//! repeated fields are errors; every message names the file, the field and its line.

use crate::BadInput;
use serde_json::Value;
use suregrasp_core::setup::{Body, Closing, Gripper, Obstacle, Placement, Setup, XyUncertainty};

/// The fields of each object, as documented.
const TOP: [&str; 4] = ["units", "gripper", "part", "obstacles"];
const GRIPPER: [&str; 5] = [
    "max_opening",
    "finger_length",
    "finger_thickness",
    "closing",
    "positioning_error",
];
const CLOSING: [&str; 2] = ["speed_ratio", "fixed"];
const PART: [&str; 6] = ["x", "y", "theta", "xy", "height", "mass"];
const XY_DISK: [&str; 1] = ["radius"];
const XY_BOX: [&str; 2] = ["box", "angle"];
const OBSTACLE: [&str; 2] = ["name", "vertices"];
/// Named units and their metres.
const UNITS: [(&str, f64); 4] = [("m", 1.0), ("cm", 0.01), ("mm", 0.001), ("in", 0.0254)];

/// Where each field's value starts: a path (`gripper.closing.fixed`, `obstacles[1].vertices[2]`)
/// and its line, from a scan of the text (serde_json has checked the syntax already).
struct Lines(Vec<(String, usize)>);

impl Lines {
    fn scan(text: &str) -> Lines {
        let b = text.as_bytes();
        let mut out = Vec::new();
        let mut i = 0;
        value(b, &mut i, String::new(), &mut out);
        Lines(out)
    }
    fn of(&self, path: &str) -> Option<usize> {
        // The field itself, else its nearest enclosing field.
        let mut p = path.to_string();
        loop {
            if let Some((_, l)) = self.0.iter().find(|(q, _)| *q == p) {
                return Some(*l);
            }
            let cut = p.rfind(['.', '['])?;
            p.truncate(cut);
        }
    }
}

fn line_at(b: &[u8], i: usize) -> usize {
    1 + b[..i.min(b.len())].iter().filter(|&&c| c == b'\n').count()
}

fn skip_ws(b: &[u8], i: &mut usize) {
    while *i < b.len() && (b[*i] as char).is_ascii_whitespace() {
        *i += 1;
    }
}

fn string(b: &[u8], i: &mut usize) -> String {
    let start = *i + 1;
    *i += 1;
    while *i < b.len() && b[*i] != b'"' {
        if b[*i] == b'\\' {
            *i += 1;
        }
        *i += 1;
    }
    let s = String::from_utf8_lossy(&b[start..(*i).min(b.len())]).into_owned();
    *i += 1;
    s
}

fn value(b: &[u8], i: &mut usize, path: String, out: &mut Vec<(String, usize)>) {
    skip_ws(b, i);
    if *i >= b.len() {
        return;
    }
    out.push((path.clone(), line_at(b, *i)));
    match b[*i] {
        b'{' => {
            *i += 1;
            loop {
                skip_ws(b, i);
                if *i >= b.len() || b[*i] == b'}' {
                    *i += 1;
                    return;
                }
                if b[*i] == b',' {
                    *i += 1;
                    continue;
                }
                let key = string(b, i);
                skip_ws(b, i);
                *i += 1; // ':'
                let p = if path.is_empty() {
                    key
                } else {
                    format!("{path}.{key}")
                };
                value(b, i, p, out);
            }
        }
        b'[' => {
            *i += 1;
            let mut k = 0;
            loop {
                skip_ws(b, i);
                if *i >= b.len() || b[*i] == b']' {
                    *i += 1;
                    return;
                }
                if b[*i] == b',' {
                    *i += 1;
                    continue;
                }
                value(b, i, format!("{path}[{k}]"), out);
                k += 1;
            }
        }
        b'"' => {
            string(b, i);
        }
        _ => {
            while *i < b.len() && !matches!(b[*i], b',' | b'}' | b']') {
                *i += 1;
            }
        }
    }
}

/// The reader of one file: every failure is a message with the file, the field and its line.
struct Reader<'a> {
    label: &'a str,
    lines: Lines,
}

type R<T> = Result<T, BadInput>;

impl Reader<'_> {
    fn fail(&self, field: &str, problem: impl std::fmt::Display) -> BadInput {
        match self.lines.of(field) {
            Some(l) => BadInput(format!(
                "{}: field \"{field}\" (line {l}): {problem}",
                self.label
            )),
            None => BadInput(format!("{}: field \"{field}\": {problem}", self.label)),
        }
    }

    fn object<'v>(
        &self,
        v: &'v Value,
        field: &str,
        known: &[&str],
    ) -> R<&'v serde_json::Map<String, Value>> {
        let Value::Object(m) = v else {
            return Err(self.fail(field, format!("expected an object, found {}", describe(v))));
        };
        for k in m.keys() {
            if !known.contains(&k.as_str()) {
                let list = known
                    .iter()
                    .map(|f| format!("\"{f}\""))
                    .collect::<Vec<_>>()
                    .join(", ");
                let at = if field.is_empty() {
                    k.clone()
                } else {
                    format!("{field}.{k}")
                };
                let what = if field.is_empty() {
                    "a setup file".to_string()
                } else {
                    format!("\"{field}\"")
                };
                return Err(self.fail(&at, format!("unknown field; {what} has the fields {list}")));
            }
        }
        Ok(m)
    }

    fn get<'v>(
        &self,
        m: &'v serde_json::Map<String, Value>,
        field: &str,
        key: &str,
    ) -> R<&'v Value> {
        m.get(key).filter(|v| !v.is_null()).ok_or_else(|| {
            let at = if field.is_empty() {
                key.to_string()
            } else {
                format!("{field}.{key}")
            };
            self.fail(&at, "missing")
        })
    }

    fn number(&self, v: &Value, field: &str) -> R<f64> {
        match v {
            Value::Number(n) => n
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| self.fail(field, "the number is not finite")),
            other => Err(self.fail(
                field,
                format!("expected a number, found {}", describe(other)),
            )),
        }
    }

    fn num(&self, m: &serde_json::Map<String, Value>, field: &str, key: &str) -> R<f64> {
        self.number(self.get(m, field, key)?, &format!("{field}.{key}"))
    }

    fn point(&self, v: &Value, field: &str) -> R<[f64; 2]> {
        match v {
            Value::Array(xs) if xs.len() == 2 => Ok([
                self.number(&xs[0], &format!("{field}[0]"))?,
                self.number(&xs[1], &format!("{field}[1]"))?,
            ]),
            other => Err(self.fail(
                field,
                format!("expected a point [x, y], found {}", describe(other)),
            )),
        }
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string {s:?}"),
        Value::Array(a) => format!("an array of {} values", a.len()),
        Value::Object(_) => "an object".into(),
    }
}

/// Parse and validate the text of a setup file; `label` names it in messages.
pub fn parse(label: &str, text: &str) -> Result<Setup, BadInput> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let value: Value = serde_json::from_str(text).map_err(|e| {
        BadInput(format!(
            "{label}: line {}, column {}: {}",
            e.line(),
            e.column(),
            {
                let full = e.to_string();
                let suffix = format!(" at line {} column {}", e.line(), e.column());
                full.strip_suffix(&suffix).unwrap_or(&full).to_string()
            }
        ))
    })?;
    let r = Reader {
        label,
        lines: Lines::scan(text),
    };
    if let Some(dup) = duplicate(&r.lines) {
        return Err(r.fail(&dup, "the field appears more than once"));
    }
    let top = r.object(&value, "", &TOP)?;
    let unit_m = match r.get(top, "", "units")? {
        Value::String(s) => UNITS
            .iter()
            .find(|(n, _)| n == s)
            .map(|(_, m)| *m)
            .ok_or_else(|| {
                r.fail(
                    "units",
                    format!("unknown unit {s:?}; give \"m\", \"cm\", \"mm\", \"in\" or the metres per unit as a number"),
                )
            })?,
        v => r.number(v, "units")?,
    };
    let g = r.object(r.get(top, "", "gripper")?, "gripper", &GRIPPER)?;
    let closing = match g.get("closing").filter(|v| !v.is_null()) {
        None => Closing::Both { speed_ratio: 1.0 },
        Some(v) => {
            let c = r.object(v, "gripper.closing", &CLOSING)?;
            match (c.get("speed_ratio"), c.get("fixed")) {
                (Some(s), None) => Closing::Both {
                    speed_ratio: r.number(s, "gripper.closing.speed_ratio")?,
                },
                (None, Some(f)) => match f.as_u64() {
                    Some(k @ (1 | 2)) => Closing::Fixed { finger: k as u8 },
                    _ => {
                        return Err(r.fail(
                            "gripper.closing.fixed",
                            format!("expected the finger that stays, 1 or 2, found {}", describe(f)),
                        ))
                    }
                },
                _ => {
                    return Err(r.fail(
                        "gripper.closing",
                        "give exactly one of \"speed_ratio\" (finger #2's speed over finger #1's) and \"fixed\" (the finger that stays, 1 or 2)",
                    ))
                }
            }
        }
    };
    let gripper = Gripper {
        max_opening: r.num(g, "gripper", "max_opening")?,
        finger_length: r.num(g, "gripper", "finger_length")?,
        finger_thickness: r.num(g, "gripper", "finger_thickness")?,
        closing,
        positioning_error: r.num(g, "gripper", "positioning_error")?,
    };
    let p = r.object(r.get(top, "", "part")?, "part", &PART)?;
    let xy_v = r.get(p, "part", "xy")?;
    let xy = match xy_v {
        Value::Object(m) if m.contains_key("radius") => {
            let m = r.object(xy_v, "part.xy", &XY_DISK)?;
            XyUncertainty::Disk {
                radius: r.num(m, "part.xy", "radius")?,
            }
        }
        Value::Object(m) if m.contains_key("box") => {
            let m = r.object(xy_v, "part.xy", &XY_BOX)?;
            let half = r.point(r.get(m, "part.xy", "box")?, "part.xy.box")?;
            let angle = match m.get("angle").filter(|v| !v.is_null()) {
                None => 0.0,
                Some(a) => r.number(a, "part.xy.angle")?,
            };
            XyUncertainty::Box { half, angle }
        }
        other => {
            return Err(r.fail(
                "part.xy",
                format!(
                    "expected {{\"radius\": R}} (a disk) or {{\"box\": [bx, by], \"angle\": DEG}} (half sizes), found {}",
                    describe(other)
                ),
            ))
        }
    };
    let placement = Placement {
        x: r.num(p, "part", "x")?,
        y: r.num(p, "part", "y")?,
        theta: r.num(p, "part", "theta")?,
        xy,
    };
    let body = Body {
        unit_m,
        height: r.num(p, "part", "height")?,
        mass_kg: r.num(p, "part", "mass")?,
    };
    let mut obstacles = Vec::new();
    match top.get("obstacles").filter(|v| !v.is_null()) {
        None => {}
        Some(Value::Array(items)) => {
            for (k, item) in items.iter().enumerate() {
                let field = format!("obstacles[{k}]");
                let o = r.object(item, &field, &OBSTACLE)?;
                let name = match o.get("name").filter(|v| !v.is_null()) {
                    None => field.clone(),
                    Some(Value::String(s)) => s.clone(),
                    Some(v) => {
                        return Err(r.fail(
                            &format!("{field}.name"),
                            format!("expected a string, found {}", describe(v)),
                        ))
                    }
                };
                let vfield = format!("{field}.vertices");
                let vertices = match r.get(o, &field, "vertices")? {
                    Value::Array(pts) => pts
                        .iter()
                        .enumerate()
                        .map(|(i, q)| r.point(q, &format!("{vfield}[{i}]")))
                        .collect::<R<Vec<_>>>()?,
                    v => {
                        return Err(r.fail(
                            &vfield,
                            format!("expected a list of [x, y] points, found {}", describe(v)),
                        ))
                    }
                };
                obstacles.push(Obstacle { name, vertices });
            }
        }
        Some(v) => {
            return Err(r.fail(
                "obstacles",
                format!("expected a list of obstacles, found {}", describe(v)),
            ))
        }
    }
    let setup = Setup {
        gripper,
        placement,
        obstacles,
        body,
    };
    setup.validate().map_err(|e| {
        // The core names fields as this file does, except the obstacles' own.
        r.fail(&e.field, e.message)
    })?;
    Ok(setup)
}

/// A path that appears twice in the scan (a repeated field), if any.
fn duplicate(lines: &Lines) -> Option<String> {
    let mut seen = std::collections::HashSet::new();
    lines
        .0
        .iter()
        .find(|(p, _)| !p.is_empty() && !seen.insert(p.clone()))
        .map(|(p, _)| p.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"{
  "units": "cm",
  "gripper": {"max_opening": 15, "finger_length": 30, "finger_thickness": 1,
              "closing": {"fixed": 2}, "positioning_error": 0.1},
  "part": {"x": 40, "y": 20, "theta": 0, "xy": {"box": [1, 0.5], "angle": 30},
           "height": 2, "mass": 0.06},
  "obstacles": [{"name": "wall", "vertices": [[20, 40], [60, 40], [60, 42], [20, 42]]}]
}"#;

    #[test]
    fn a_good_file_reads_whole() {
        let s = parse("s.json", GOOD).unwrap();
        assert_eq!(s.body.unit_m, 0.01);
        assert_eq!(s.gripper.closing, Closing::Fixed { finger: 2 });
        assert_eq!(
            s.placement.xy,
            XyUncertainty::Box {
                half: [1.0, 0.5],
                angle: 30.0
            }
        );
        assert_eq!(s.obstacles[0].name, "wall");
    }

    #[test]
    fn every_error_names_file_field_and_line() {
        for (from, to, expect) in [
            ("\"theta\": 0", "\"theta\": 0, \"phi\": 1", "s.json: field \"part.phi\" (line 5): unknown field"),
            ("\"mass\": 0.06", "\"mass\": -1", "s.json: field \"part.mass\" (line 6): expected a finite number > 0, got -1"),
            ("{\"fixed\": 2}", "{\"fixed\": 3}", "field \"gripper.closing.fixed\" (line 4): expected the finger that stays, 1 or 2"),
            ("\"finger_length\": 30", "\"finger_length\": \"long\"", "field \"gripper.finger_length\" (line 3): expected a number, found the string \"long\""),
            ("[60, 42], [20, 42]", "[60, 42], [20, 42], [40, 30], [40, 50]", "field \"obstacles[0].vertices\" (line 7): not a simple polygon"),
            ("\"cm\"", "\"furlong\"", "field \"units\" (line 2): unknown unit"),
            ("\"max_opening\": 15, ", "", "field \"gripper.max_opening\" (line 3): missing"),
            ("\"x\": 40", "\"x\": 40, \"x\": 41", "field \"part.x\" (line 5): the field appears more than once"),
            ("{\"box\": [1, 0.5], \"angle\": 30}", "{\"radius\": 1, \"angle\": 30}", "field \"part.xy.angle\" (line 5): unknown field"),
        ] {
            assert!(GOOD.contains(from), "{from}");
            let e = parse("s.json", &GOOD.replace(from, to)).unwrap_err().0;
            assert!(e.contains(expect), "{to}: {e}");
        }
        let e = parse("s.json", "{\"units\": 1,}").unwrap_err().0;
        assert!(e.starts_with("s.json: line 1, column 13"), "{e}");
    }
}
