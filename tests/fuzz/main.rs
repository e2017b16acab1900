//! The fuzzing harness: random inputs, mutated from a corpus of real ones, into every
//! reader a user's file or argument reaches (the case parser, `--set`, the spread reader,
//! the measured-data reader and `merge`), each required to refuse or accept, never to
//! panic, abort or run without bound. proptest drives it on stable Rust and shrinks a
//! finding to its smallest input.
//!
//! Each target runs for a time budget, `LINESAIL_FUZZ_SECONDS` (default 4 s, CI's short
//! run), from the seed `LINESAIL_FUZZ_SEED` (default fixed, so that a plain `cargo test`
//! runs the same inputs each time on the same machine). CONTRIBUTING.md ("Fuzzing") says how
//! to run it longer.

#[path = "../common/mod.rs"]
mod common;
mod corpus;
mod targets;

use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::time::{Duration, Instant};

/// The budget of one target.
fn budget() -> Duration {
    let s = std::env::var("LINESAIL_FUZZ_SECONDS")
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s >= 0.0)
        .unwrap_or(4.0);
    Duration::from_secs_f64(s)
}

/// The harness's configuration: batches of `batch` cases, no persisted failures (a finding
/// is reported and shrunk at once; the regression tests keep the ones found).
fn config(batch: u32) -> Config {
    Config {
        cases: batch,
        failure_persistence: None,
        ..Config::default()
    }
}

/// A runner on the harness's seed, from which each batch's own runner draws its RNG.
fn master() -> TestRunner {
    let seed: u64 = std::env::var("LINESAIL_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x11_5A11);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    TestRunner::new_with_rng(config(1), TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
}

/// Runs `test` over `strategy` in batches until the budget is spent (at least one batch),
/// failing on the first finding with its shrunk input. Returns the cases run.
fn fuzz<S: proptest::strategy::Strategy>(
    name: &str,
    batch: u32,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), proptest::test_runner::TestCaseError>,
) -> u64
where
    S::Value: std::fmt::Debug,
{
    let deadline = Instant::now() + budget();
    let mut master = master();
    let mut cases = 0;
    loop {
        // A runner counts its cases once: each batch takes a new one, on the next RNG.
        let mut runner = TestRunner::new_with_rng(config(batch), master.new_rng());
        if let Err(e) = runner.run(&strategy, &test) {
            panic!("fuzz target {name}: {e}");
        }
        cases += u64::from(batch);
        if Instant::now() >= deadline {
            break;
        }
    }
    eprintln!("fuzz target {name}: {cases} cases, no finding");
    cases
}
