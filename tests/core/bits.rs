//! The bits guard: the step's speed-ups (the packed passes, docs/performance/speed.md)
//! reorganise the loops, never the arithmetic, so every built-in case under every model
//! option gives the same bits as the plain step. Each run's whole record (every sample,
//! event and summary figure, written exactly: shortest round-trip decimals) is reduced to a
//! 64-bit FNV-1a digest and compared with `tests/regression/bits.json`, recorded by the
//! plain step before any packed pass existed. A change that alters the arithmetic on
//! purpose (a new model, another summation order) re-records it with
//!
//! ```sh
//! LINESAIL_UPDATE_BITS=1 cargo test --test core bits::
//! ```
//!
//! and says in the CHANGELOG which figures moved and by how much (`regression` keeps the
//! figures themselves to 1e-6; CONTRIBUTING.md, "Re-recording").

use crate::guard;
#[path = "../guard/bits.rs"]
mod runs;

use linesail::case::{self, BUILTIN};
use linesail::run;
use runs::{current, digest, options, NUMERIC};

#[test]
fn every_case_and_option_gives_the_bits_recorded_before_the_speed_ups() {
    let now = current();
    let Some(recorded) = guard::recorded("bits.json", "LINESAIL_UPDATE_BITS", &now) else {
        return;
    };
    let mut differ: Vec<&str> = recorded
        .iter()
        .filter(|(name, want)| now.get(name.as_str()) != Some(want))
        .map(|(name, _)| name.as_str())
        .collect();
    differ.extend(
        now.keys()
            .filter(|name| !recorded.contains_key(name.as_str()))
            .map(String::as_str),
    );
    let runs: usize = BUILTIN
        .iter()
        .map(|b| options(&case::builtin(b.name).unwrap()).len() + 1)
        .sum();
    assert_eq!(recorded.len(), runs);
    assert!(
        differ.is_empty(),
        "{} of {} runs no longer give the recorded bits (or are not recorded): {}",
        differ.len(),
        recorded.len(),
        differ.join(", ")
    );
}

#[test]
fn the_guard_runs_every_named_option_of_the_case_and_of_the_options_page() {
    let f111 = case::builtin("f111").unwrap();
    let got = options(&f111);
    let has = |field: &str| got.iter().any(|(f, _)| f == field);
    // Read from the case: every other name of each option, every switch turned over.
    for (field, value) in [
        ("bag.model", "point"),
        ("bag.payout", "discrete"),
        ("bag.payout", "crossing"),
        ("bag.crossflow", "cylinder"),
        ("pilot.after_canopy_stretch", "released"),
        ("aero.node_load", "paper"),
        ("aero.node_load", "segment"),
        ("aero.crossflow_mach", "freestream"),
        ("aero.skin_friction", "prandtl"),
        ("solver.integrator", "euler"),
        ("solver.integrator", "implicit_tension"),
        ("canopy.normal_force", "false"),
        ("canopy.skin_friction", "false"),
        ("aero.reynolds_factor", "true"),
        ("forebody.fixed", "true"),
        ("flight.gravity", "false"),
    ] {
        assert!(
            got.contains(&(field.to_string(), value.to_string())),
            "{field}={value} is not run"
        );
    }
    // No free text, no value it already has.
    assert!(!has("name") && !has("notes"));
    assert!(!got.contains(&("bag.model".into(), "body".into())));
    // Every field the options page lists is run.
    let page = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/model/options.md"
    ))
    .unwrap();
    let mut listed = 0;
    for row in page.lines().filter(|l| l.starts_with("| `")) {
        let first = row.split('|').nth(1).unwrap();
        for field in first.split('`').skip(1).step_by(2) {
            listed += 1;
            assert!(
                has(field),
                "{field}, on the options page, is not run by the guard"
            );
        }
    }
    assert!(listed >= 20, "{listed} fields read from the options page");
    // The numeric list names real fields, each away from the case's value.
    let plain = serde_json::to_value(&f111).unwrap();
    for (field, value) in NUMERIC {
        let c = runs::with_option(&f111, field, value);
        assert_ne!(serde_json::to_value(&c).unwrap(), plain, "{field}={value}");
    }
}

/// Every term of the chain's force (the declared list, `sim::terms::TERMS`) applies in some
/// run of the guard: a term added with a switch the guard does not turn fails here.
#[test]
fn every_force_term_applies_in_some_run_of_the_guard() {
    use linesail::sim::terms::TERMS;
    let models: Vec<linesail::model::Model> = BUILTIN
        .iter()
        .flat_map(|b| {
            let base = case::builtin(b.name).unwrap();
            let mut cases = vec![base.clone()];
            cases.extend(
                options(&base)
                    .iter()
                    .map(|(f, v)| runs::with_option(&base, f, v)),
            );
            cases
        })
        .filter_map(|c| linesail::model::Model::new(&c).ok())
        .collect();
    let missing: Vec<&str> = TERMS
        .iter()
        .filter(|t| !models.iter().any(|m| (t.applies)(m)))
        .map(|t| t.name)
        .collect();
    assert!(
        missing.is_empty(),
        "no run of the guard has these terms (add their switch to NUMERIC in tests/guard/bits.rs): {}",
        missing.join("; ")
    );
}

#[test]
fn the_digest_sees_a_one_ulp_change() {
    // A record that differs from another in one bit of one figure has another digest.
    let a = serde_json::to_string(&0.1_f64).unwrap();
    let b = serde_json::to_string(&0.1_f64.next_up()).unwrap();
    assert_ne!(a, b);
    assert_ne!(digest(a.as_bytes()), digest(b.as_bytes()));
}
