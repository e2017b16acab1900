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
use runs::{current, digest, OPTIONS};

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
