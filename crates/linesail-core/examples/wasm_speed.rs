//! The simulation in WebAssembly without a browser, built for wasm32 with the web build's
//! profile (docs/performance/speed.md, "The web build"):
//!
//! - `run_cases(n)` runs four built-in cases `n` times and returns the sum of their canopy
//!   stretch times, and `tests/web/wasm_speed.mjs` times it under node;
//! - `bits_json()` runs the bits guard's runs (`tests/guard/bits.rs`) and returns their
//!   digests as JSON (its length from `bits_json_len()`), and `tests/web/wasm_bits.mjs`
//!   holds them against `tests/regression/bits.json`, the native build's.
//!
//! On a native target it runs the four cases once and prints that sum.

use linesail_core::{case, run};
use std::sync::atomic::{AtomicUsize, Ordering};

#[path = "../../../tests/guard/bits.rs"]
#[allow(dead_code)]
mod runs;

/// Runs the `f111`, `f111_paper`, `f111_pilot_x4` and `ground` cases `n` times; the sum of
/// their canopy stretch times, s (NaN if one fails), so that nothing is optimised away.
#[no_mangle]
pub extern "C" fn run_cases(n: u32) -> f64 {
    let mut sum = 0.0;
    for _ in 0..n {
        for name in ["f111", "f111_paper", "f111_pilot_x4", "ground"] {
            let case = case::builtin(name).expect("a built-in case");
            sum += match run(&case) {
                Ok(o) => o.summary.canopy_stretch_s.unwrap_or(f64::NAN),
                Err(_) => f64::NAN,
            };
        }
    }
    sum
}

static BITS_LEN: AtomicUsize = AtomicUsize::new(0);

/// The bits guard's digests as JSON text in the module's memory (leaked: the module is
/// run once); its length in bytes from [`bits_json_len`].
#[no_mangle]
pub extern "C" fn bits_json() -> *const u8 {
    let text = serde_json::Value::Object(runs::current()).to_string();
    BITS_LEN.store(text.len(), Ordering::Relaxed);
    Box::leak(text.into_boxed_str()).as_ptr()
}

/// The length of the text [`bits_json`] returned last, bytes.
#[no_mangle]
pub extern "C" fn bits_json_len() -> usize {
    BITS_LEN.load(Ordering::Relaxed)
}

fn main() {
    println!("{}", run_cases(1));
}
