//! The simulation's speed in WebAssembly without a browser: built for wasm32 with the web
//! build's profile, its exported `run_cases(n)` runs four built-in cases `n` times and
//! returns the sum of their canopy stretch times, and `tests/web/wasm_speed.mjs` times it
//! under node (docs/speed.md). On a native target it runs them once and prints that sum.

/// Runs the `f111`, `f111_paper`, `f111_pilot_x4` and `ground` cases `n` times; the sum of their canopy stretch times, s (NaN if
/// one fails), so that nothing is optimised away.
#[no_mangle]
pub extern "C" fn run_cases(n: u32) -> f64 {
    let mut sum = 0.0;
    for _ in 0..n {
        for name in ["f111", "f111_paper", "f111_pilot_x4", "ground"] {
            let case = linesail::case::builtin(name).expect("a built-in case");
            sum += match linesail::run(&case) {
                Ok(o) => o.summary.canopy_stretch_s.unwrap_or(f64::NAN),
                Err(_) => f64::NAN,
            };
        }
    }
    sum
}

fn main() {
    println!("{}", run_cases(1));
}
