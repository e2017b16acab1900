//! The regression guard: every built-in case's summary figures, and the F-111 refinement
//! table, against the values recorded in `tests/regression/figures.json` (reviewed with the
//! change that made them). The arithmetic is deterministic, so the tolerance is 1e-6
//! relative: a deliberate change of the model, a default or a case shows here as a table of
//! what moved, and is re-recorded with
//!
//! ```sh
//! LINESAIL_UPDATE_REGRESSION=1 cargo test --test core regression::
//! ```
//!
//! (then read `git diff tests/regression/figures.json` before committing). The paper's
//! published figures are checked elsewhere (`tests/core/paper.rs`), with the paper's tolerances.

use crate::guard;

use guard::{figures, moved, TOLERANCE};
use linesail::case::{self, BUILTIN};
use linesail::run;
use linesail::study;
use serde_json::{Map, Value};

/// What the guard records now: `case` -> figures, and `f111 at Nx` for the refinement levels.
fn current() -> Map<String, Value> {
    let mut all = Map::new();
    for b in BUILTIN {
        let s = run(&case::builtin(b.name).unwrap()).unwrap().summary;
        all.insert(b.name.into(), Value::Object(figures(&s)));
    }
    // The loads through the telemetry filter (off in every built-in case).
    let filtered = case::with_overrides(
        &case::builtin("f111").unwrap(),
        [("loads.filter_hz", "1000")],
    )
    .unwrap();
    all.insert(
        "f111 filtered at 1 kHz".into(),
        Value::Object(figures(&run(&filtered).unwrap().summary)),
    );
    // The continuous payout (the paper's discrete release in every built-in case).
    let smooth = case::with_overrides(
        &case::builtin("f111").unwrap(),
        [("bag.payout", "continuous")],
    )
    .unwrap();
    all.insert(
        "f111 continuous payout".into(),
        Value::Object(figures(&run(&smooth).unwrap().summary)),
    );
    for level in
        study::refinement_levels(&case::builtin("f111").unwrap(), 4, study::Refine::Both).unwrap()
    {
        let s = run(&level.variant.case).unwrap().summary;
        all.insert(
            format!("f111 at {}", level.variant.label),
            Value::Object(figures(&s)),
        );
    }
    all
}

#[test]
fn every_builtin_figure_is_where_it_was_recorded() {
    let now = current();
    let Some(recorded) = guard::recorded("figures.json", "LINESAIL_UPDATE_REGRESSION", &now) else {
        return;
    };
    let mut rows = Vec::new();
    for (run_name, want) in &recorded {
        let Some(got) = now.get(run_name) else {
            rows.push(format!("{run_name:<22} (no longer run)"));
            continue;
        };
        for (key, w) in want.as_object().unwrap() {
            let g = &got[key.as_str()];
            if moved(w, g) {
                let change = match (w.as_f64(), g.as_f64()) {
                    (Some(a), Some(b)) if a != 0.0 => {
                        format!("{:+.4} %", (b - a) / a.abs() * 100.0)
                    }
                    _ => String::new(),
                };
                rows.push(format!(
                    "{run_name:<22} {key:<34} {w:>22} -> {g:<22} {change}"
                ));
            }
        }
    }
    for (run_name, got) in &now {
        match recorded.get(run_name) {
            None => rows.push(format!("{run_name:<22} (not recorded)")),
            Some(want) => {
                for key in got.as_object().unwrap().keys() {
                    if want.get(key).is_none() {
                        rows.push(format!(
                            "{run_name:<22} {key:<34} (a new figure, not recorded)"
                        ));
                    }
                }
            }
        }
    }
    assert!(
        rows.is_empty(),
        "{} figures moved past {TOLERANCE:e} relative (a deliberate change: LINESAIL_UPDATE_REGRESSION=1 cargo test --test core regression::, then review the diff):\n{}",
        rows.len(),
        rows.join("\n")
    );
}
