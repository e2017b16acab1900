//! The figures the regression guard records of a run, and what counts as a figure having
//! moved: shared by the guard (`tests/core/regression.rs`) and the test that the guard notices a
//! 1 % change of any physical constant (`tests/core/sensitivity.rs`); and the recorded file
//! both guards (`tests/core/regression.rs`, `tests/core/bits.rs`) read or re-record.
#![allow(dead_code)]

use linesail::study::FIGURES;
use linesail::Summary;
use serde_json::{json, Map, Value};
use std::path::Path;

/// What `tests/regression/<file>` recorded, or `None` after recording `now` there because
/// the environment variable `update` is set (the deliberate re-recording).
pub fn recorded(file: &str, update: &str, now: &Map<String, Value>) -> Option<Map<String, Value>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regression")
        .join(file);
    if std::env::var_os(update).is_some() {
        let text = serde_json::to_string_pretty(&Value::Object(now.clone())).unwrap() + "\n";
        std::fs::write(&path, text).unwrap();
        return None;
    }
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} ({update}=1 records it)", path.display()));
    Some(serde_json::from_str(&text).unwrap())
}

/// Relative tolerance: far above the arithmetic's noise (none: runs are deterministic),
/// far below any physical change.
pub const TOLERANCE: f64 = 1e-6;

/// The guarded figures of a run, by name.
pub fn figures(s: &Summary) -> Map<String, Value> {
    let mut o = Map::new();
    for f in FIGURES {
        o.insert(f.key.into(), json!((f.get)(s)));
    }
    o.insert("steps".into(), json!(s.steps));
    o.insert("tie_breaks".into(), json!(s.tie_breaks));
    o.insert("events".into(), json!(s.events.len()));
    o.insert("line_sail".into(), json!(s.line_sail));
    o.insert(
        "max_relative_speed_ft_s".into(),
        json!(s.max_relative_speed_ft_s),
    );
    o
}

/// Relative change from `want` to `got`: a number's, or infinity where a value appeared,
/// vanished or changed kind (a flag, a count of events).
pub fn change(want: &Value, got: &Value) -> f64 {
    match (want, got) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
        }
        (a, b) if a == b => 0.0,
        _ => f64::INFINITY,
    }
}

/// Whether a figure moved past the tolerance.
pub fn moved(want: &Value, got: &Value) -> bool {
    change(want, got) > TOLERANCE
}
