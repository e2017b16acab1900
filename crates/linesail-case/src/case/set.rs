//! Overrides by field path (`flight.aoa_deg=12`), the way the command line's `--set` and the
//! app's sliders change a case.

use super::{validate, Case};
use crate::error::CaseError;
use serde_json::Value;

/// A case field the app puts on a slider: its path, how it reads and writes the field,
/// and the slider's range. One table serves the app's sliders, [`SLIDER_PATHS`] and the
/// tests that hold each accessor to its path.
#[derive(Debug, Clone, Copy)]
pub struct Slider {
    /// The field's path, as `--set` takes it.
    pub path: &'static str,
    /// The slider's label.
    pub label: &'static str,
    /// The field's unit, as the slider shows it after the value ("" for none).
    pub unit: &'static str,
    /// Smallest and largest value the slider offers, in `unit` (a case file may go past).
    pub range: (f64, f64),
    /// Whether the slider is logarithmic (a factor).
    pub logarithmic: bool,
    /// Reads the field.
    pub get: fn(&Case) -> f64,
    /// Writes the field.
    pub set: fn(&mut Case, f64),
}

/// The app's sliders: angle of attack (deg), Mach, tie strength (lb), pilot drag-area
/// factor (times the case's table).
pub const SLIDERS: [Slider; 4] = [
    Slider {
        path: "flight.aoa_deg",
        label: "angle of attack",
        unit: "deg",
        range: (-45.0, 45.0),
        logarithmic: false,
        get: |c| c.flight.aoa_deg,
        set: |c, v| c.flight.aoa_deg = v,
    },
    Slider {
        path: "flight.mach",
        label: "Mach",
        unit: "",
        range: (0.1, 3.0),
        logarithmic: false,
        get: |c| c.flight.mach,
        set: |c, v| c.flight.mach = v,
    },
    Slider {
        path: "ties.strength_lb",
        label: "tie strength",
        unit: "lb",
        range: (0.0, 2000.0),
        logarithmic: false,
        get: |c| c.ties.strength_lb,
        set: |c, v| c.ties.strength_lb = v,
    },
    Slider {
        path: "pilot.cds_scale",
        label: "pilot drag area",
        unit: "x table",
        range: (0.1, 10.0),
        logarithmic: true,
        get: |c| c.pilot.cds_scale,
        set: |c, v| c.pilot.cds_scale = v,
    },
];

/// The paths the app puts on sliders ([`SLIDERS`]' paths).
pub const SLIDER_PATHS: [&str; 4] = [
    SLIDERS[0].path,
    SLIDERS[1].path,
    SLIDERS[2].path,
    SLIDERS[3].path,
];

/// Every settable path of a case, in file order: each struct field that is not itself a
/// struct (tables and optional lists are set whole).
pub fn leaf_paths() -> Vec<String> {
    let mut out = Vec::new();
    collect(&case_value(&Case::default()), "", &mut out);
    out
}

fn collect(v: &Value, prefix: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (key, child) in map {
                let path = if prefix.is_empty() {
                    key.clone()
                } else {
                    format!("{prefix}.{key}")
                };
                collect(child, &path, out);
            }
        }
        _ => out.push(prefix.to_string()),
    }
}

fn case_value(case: &Case) -> Value {
    serde_json::to_value(case).expect("a case is plain data and always serializes")
}

/// The value of a real-valued field by path (`flight.aoa_deg`): `None` where the path names
/// no field, or a field that is not a real number (a count, a switch, a table).
pub fn real_at(case: &Case, path: &str) -> Option<f64> {
    let root = case_value(case);
    let mut slot = &root;
    for key in path.split('.') {
        slot = slot.as_object()?.get(key)?;
    }
    match slot {
        Value::Number(n) if n.is_f64() => n.as_f64(),
        _ => None,
    }
}

/// Parses a value as JSON, else as RON (tuples for tables), else takes it as a bare word
/// (an option name such as `euler`).
fn parse_value(text: &str) -> Value {
    let text = text.trim();
    if let Ok(v) = serde_json::from_str::<Value>(text) {
        return v;
    }
    if text == "None" {
        return Value::Null;
    }
    if !text.is_empty() && text.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Value::String(text.to_string());
    }
    if let Ok(v) = ron::from_str::<Value>(text) {
        return v;
    }
    Value::String(text.to_string())
}

/// The case with the field at `path` set to `value_text` (not yet validated: see
/// [`with_overrides`]).
pub fn set_path(case: &Case, path: &str, value_text: &str) -> Result<Case, CaseError> {
    let unknown = || CaseError::UnknownPath {
        path: crate::num::clip(path),
        valid: leaf_paths(),
    };
    let mut root = case_value(case);
    let mut slot = &mut root;
    for key in path.split('.') {
        slot = match slot {
            Value::Object(map) => map.get_mut(key).ok_or_else(unknown)?,
            _ => return Err(unknown()),
        };
    }
    if slot.is_object() {
        return Err(unknown());
    }
    // A RON file refuses inf and NaN in a number field (the case reader's finite check),
    // so `--set` does too, bare or as `Some(..)`, rather than let JSON turn them into null
    // (an unset optional).
    if let Some(v) = non_finite(value_text) {
        return Err(match super::limit(path) {
            Some(l) => {
                super::validate::check(l, v).expect_err("a non-finite value is out of range")
            }
            None => CaseError::invalid(path, format!("must be finite, got {v}")),
        });
    }
    if let Some(number) = number_with_unit(value_text).filter(|_| super::limit(path).is_some()) {
        let unit = super::limit(path).map_or("", |l| l.unit);
        let takes = match unit {
            "" | "-" => "a bare number".to_string(),
            unit => format!("a number in {unit}, without the unit"),
        };
        return Err(CaseError::BadValue {
            path: path.to_string(),
            value: crate::num::clip(value_text),
            message: format!("the field takes {takes}: {path}={number}"),
        });
    }
    *slot = parse_value(value_text);
    let bad = |message: String| CaseError::BadValue {
        path: path.to_string(),
        value: crate::num::clip(value_text),
        message: match super::allowed(path) {
            Some(allowed) => format!("{message}; {allowed}"),
            None => message,
        },
    };
    // serde's message quotes the value whole: a long one is cut (to the echo's length,
    // plus room for the words around it).
    serde_json::from_value(root).map_err(|e| {
        let message = e.to_string();
        let near = crate::suggest::for_message(&message);
        bad(format!("{}{near}", crate::num::clip_to(&message, 200)))
    })
}

/// The number of a value written with a unit after it (`20deg`, `300 lb`, `1.5e3ft`): a
/// number field takes the bare number, in the unit its path names.
fn number_with_unit(text: &str) -> Option<&str> {
    let t = text.trim();
    let split = t.find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E')?;
    let (number, unit) = t.split_at(split);
    let number = number.trim();
    let unit_like = unit
        .chars()
        .all(|c| c.is_ascii_alphabetic() || c == '/' || c == '^');
    (unit_like && number.parse::<f64>().is_ok_and(f64::is_finite)).then_some(number)
}

/// The non-finite number `text` spells (`inf`, `-inf`, `NaN`, `Some(inf)`), if it spells
/// one.
fn non_finite(text: &str) -> Option<f64> {
    let t = text.trim();
    let inner = t
        .strip_prefix("Some(")
        .and_then(|r| r.strip_suffix(')'))
        .unwrap_or(t)
        .trim();
    inner.parse::<f64>().ok().filter(|v| !v.is_finite())
}

/// The case with every `(path, value)` override applied in order, then validated.
pub fn with_overrides<'a>(
    case: &Case,
    overrides: impl IntoIterator<Item = (&'a str, &'a str)>,
) -> Result<Case, CaseError> {
    let mut out = case.clone();
    for (path, value) in overrides {
        out = set_path(&out, path, value)?;
    }
    validate(&out)?;
    Ok(out)
}

/// Fields that change no figure of a run, left out of [`title`]: letting a long run go on.
const NOT_IN_TITLE: [&str; 1] = ["solver.allow_long"];

/// Most overrides a [`title`] names one by one; past it, it counts the rest.
pub const TITLE_OVERRIDES: usize = 3;

/// What overrides changed: each leaf field (as [`leaf_paths`] names them) whose value in
/// `case` differs from its value in `base`, with its value in `case`, in file order.
pub fn changes(base: &Case, case: &Case) -> Vec<(String, Value)> {
    let leaves = |c: &Case| {
        let mut out = Vec::new();
        collect_values(case_value(c), String::new(), &mut out);
        out
    };
    let before = leaves(base);
    // A scan, not a map: some 70 fields, and the web module has no room for a sort.
    leaves(case)
        .into_iter()
        .filter(|(path, v)| !before.iter().any(|(p, b)| p == path && b == v))
        .collect()
}

fn collect_values(v: Value, path: String, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(map) => {
            for (key, child) in map {
                let child_path = if path.is_empty() {
                    key
                } else {
                    format!("{path}.{key}")
                };
                collect_values(child, child_path, out);
            }
        }
        other => out.push((path, other)),
    }
}

/// A case's title, as the run's summary, the app's view and every picture show it: the
/// case's name, then in brackets the fields `varied` (a study's axes) and what the
/// overrides set that differs from `base`, the case as loaded: `F-111 release, Mach 1.28,
/// 20 deg [set flight.aoa_deg = 10 deg]`. At most [`TITLE_OVERRIDES`] are named, and the
/// rest counted; the name alone where nothing changed.
pub fn title(base: &Case, case: &Case, varied: &[&str]) -> String {
    let set: Vec<(String, Value)> = changes(base, case)
        .into_iter()
        .filter(|(p, _)| !NOT_IN_TITLE.contains(&p.as_str()) && !varied.contains(&p.as_str()))
        .collect();
    let mut parts: Vec<String> = varied.iter().map(|p| format!("{p} varied")).collect();
    for (path, v) in set.iter().take(TITLE_OVERRIDES) {
        parts.push(format!("set {path} = {}", value_text(path, v)));
    }
    if set.len() > TITLE_OVERRIDES {
        parts.push(format!("{} more set", set.len() - TITLE_OVERRIDES));
    }
    if parts.is_empty() {
        case.name.clone()
    } else {
        format!("{} [{}]", case.name, parts.join("; "))
    }
}

/// A field's value as a title shows it: a number short, with its unit; a name bare.
fn value_text(path: &str, v: &Value) -> String {
    match v {
        Value::Number(n) => {
            let x = crate::num::short(n.as_f64().unwrap_or(f64::NAN));
            match super::limit(path).map(|l| l.unit) {
                Some(unit) if !unit.is_empty() && unit != "-" => format!("{x} {unit}"),
                _ => x,
            }
        }
        Value::String(s) => s.clone(),
        Value::Null => "None".into(),
        Value::Bool(b) => b.to_string(),
        // A table or a list, set whole: too long for a title.
        _ => "(changed)".into(),
    }
}
