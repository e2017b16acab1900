//! The speed guard: the step's speed-ups (issue 9) reorganise the loops, never the
//! arithmetic, so every built-in case under every model option gives the same bits as the
//! code before them. Each run's whole record (every sample, event and summary figure,
//! written exactly: shortest round-trip decimals) is reduced to a 64-bit FNV-1a digest and
//! compared with `tests/regression/bits.json`, recorded by the code before the speed-ups
//! (commit 04aed82). A change that alters the arithmetic on purpose (a new model, another
//! summation order) re-records it with
//!
//! ```sh
//! LINESAIL_UPDATE_BITS=1 cargo test --test bits
//! ```
//!
//! and says in its README note which figures moved and by how much (`tests/regression.rs`
//! keeps the figures themselves to 1e-6).

mod guard;

use linesail::case::{self, BUILTIN};
use linesail::run;
use serde_json::{Map, Value};

/// Every named option of the model away from its default (MODEL.md's resolved ambiguities,
/// the integrators, the controls), each on every built-in case.
const OPTIONS: [(&str, &str); 11] = [
    ("aero.node_load", "paper"),
    ("aero.node_load", "segment"),
    ("solver.integrator", "euler"),
    ("solver.integrator", "implicit_tension"),
    ("lines.bending_stiffness_lb_ft2", "5"),
    ("lines.hourglass_damping", "0.2"),
    ("aero.reynolds_factor", "true"),
    ("aero.crossflow_mach", "freestream"),
    ("bag.payout", "continuous"),
    ("bag.extraction_stroke_ft", "3"),
    ("forebody.fixed", "true"),
];

/// FNV-1a, 64 bits.
fn digest(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn record_digest(c: &case::Case) -> String {
    let out = run(c).unwrap();
    let mut text = serde_json::to_string(&out.timeline).unwrap();
    text.push_str(&serde_json::to_string(&out.summary).unwrap());
    format!("{:016x}", digest(text.as_bytes()))
}

fn current() -> Map<String, Value> {
    let mut all = Map::new();
    for b in BUILTIN {
        let base = case::builtin(b.name).unwrap();
        all.insert(b.name.into(), Value::String(record_digest(&base)));
        for (field, value) in OPTIONS {
            let c = case::with_overrides(&base, [(field, value)]).unwrap();
            all.insert(
                format!("{} {field}={value}", b.name),
                Value::String(record_digest(&c)),
            );
        }
    }
    all
}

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
    assert_eq!(recorded.len(), BUILTIN.len() * (OPTIONS.len() + 1));
    assert!(
        differ.is_empty(),
        "{} of {} runs no longer give the recorded bits (or are not recorded): {}",
        differ.len(),
        recorded.len(),
        differ.join(", ")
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
