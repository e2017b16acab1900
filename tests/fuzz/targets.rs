//! The fuzz targets, one test each, and the property test of `--set`'s documented ranges.

use super::corpus::{self, Edit, Leaf};
use super::fuzz;
use linesail::case::{self, Case, LIMITS};
use linesail::{CaseError, Run};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// Steps an accepted case is run for: enough to reach the first deployment and tie
/// checks, few enough that any accepted case takes milliseconds.
const STEPS: u64 = 64;

/// What the command line does with an accepted case, up to a bounded number of steps:
/// builds its model (which checks the work and memory limits) and steps it. A case error
/// (exit 2) or a run's failure (exit 1) is an answer; only a panic is a finding.
fn exercise(c: &Case) {
    if let Ok(mut r) = Run::new(c) {
        let _ = r.advance(STEPS);
    }
}

fn f111() -> &'static Case {
    static C: OnceLock<Case> = OnceLock::new();
    C.get_or_init(|| case::builtin("f111").unwrap())
}

#[test]
fn the_case_parser_refuses_or_accepts_mutated_cases() {
    let seeds = corpus::cases();
    let n = seeds.len();
    fuzz(
        "case parser",
        32,
        (0..n, corpus::edits()),
        |(i, edits): (usize, Vec<Edit>)| {
            let text = corpus::apply(seeds[i], &edits);
            match case::from_ron(&text, "fuzz.ron") {
                Err(CaseError::Syntax { line, col, .. }) => {
                    prop_assert!(line >= 1 && col >= 1, "a location from 1");
                }
                Err(_) => {}
                Ok(c) => {
                    // What is accepted prints as RON that reads back the same.
                    let back = case::from_ron(&case::to_ron(&c), "back.ron");
                    prop_assert_eq!(back.as_ref(), Ok(&c));
                    exercise(&c);
                }
            }
            Ok(())
        },
    );
}

/// Values `--set` is given: the tokens, random finite numbers at every scale, and words.
fn set_values() -> impl Strategy<Value = String> {
    let toks = corpus::tokens();
    prop_oneof![
        prop::sample::select(toks),
        any::<f64>().prop_map(|v| format!("{v}")),
        any::<i64>().prop_map(|v| v.to_string()),
        "[a-z_().,0-9]{0,12}",
    ]
}

#[test]
fn set_refuses_or_accepts_any_value_on_any_path() {
    let mut paths = case::leaf_paths();
    paths.extend([
        "nope".into(),
        "flight".into(),
        "flight.aoa_deg.x".into(),
        "".into(),
    ]);
    fuzz(
        "--set",
        64,
        (prop::sample::select(paths), set_values()),
        |(path, value): (String, String)| {
            if let Ok(c) = case::with_overrides(f111(), [(path.as_str(), value.as_str())]) {
                exercise(&c);
            }
            Ok(())
        },
    );
}

/// A value in `range`: either end (the open one's nearest inside), a uniform draw, or a
/// log-uniform draw over the positive part, whole for a count.
fn in_range(r: case::Range) -> impl Strategy<Value = f64> {
    let lo = if r.min_open { r.min.next_up() } else { r.min };
    let hi = r.max;
    let tiny = lo.max(f64::MIN_POSITIVE);
    let uniform = (0.0..=1.0f64).prop_map(move |u| lo + (hi - lo) * u);
    let log = (0.0..=1.0f64).prop_map(move |u| {
        let (a, b) = (tiny.log10(), hi.log10());
        10f64.powf(a + (b - a) * u).clamp(lo, hi)
    });
    prop_oneof![Just(lo), Just(hi), uniform, log].prop_map(move |v| {
        if r.integer {
            v.round().clamp(lo.ceil(), hi.floor())
        } else {
            v
        }
    })
}

/// The property of the documented ranges: any finite value of a numeric field within its
/// range (docs/guide/limits.md), set on a built-in case, is accepted or refused with a case
/// error (exit 2 on the command line), never a panic, and a case accepted runs.
#[test]
fn any_value_in_a_field_s_documented_range_is_accepted_or_refused() {
    let names: Vec<&str> = case::BUILTIN.iter().map(|b| b.name).collect();
    let strategy = (0..LIMITS.len(), prop::sample::select(names))
        .prop_flat_map(|(k, name)| (Just(k), Just(name), in_range(LIMITS[k].range)));
    fuzz(
        "documented ranges",
        64,
        strategy,
        |(k, name, v): (usize, &str, f64)| {
            let l = &LIMITS[k];
            prop_assert!(
                l.range.contains(v),
                "{} {v} drawn outside its range",
                l.path
            );
            let base = case::builtin(name).unwrap();
            match case::with_overrides(&base, [(l.path, format!("{v}").as_str())]) {
                Ok(c) => {
                    prop_assert_eq!((l.get)(&c), Some(v));
                    exercise(&c);
                }
                Err(e) => {
                    // A refusal says what is wrong in words, naming a field.
                    let text = e.to_string();
                    prop_assert!(text.contains('.') && text.len() < 2000, "{text}");
                }
            }
            Ok(())
        },
    );
}

#[test]
fn the_spread_reader_refuses_or_accepts_mutated_spreads() {
    fuzz("spread reader", 32, corpus::edits(), |edits: Vec<Edit>| {
        let text = corpus::apply(corpus::SPREAD, &edits);
        if let Ok(inputs) = linesail::study::spread::parse(&text, "fuzz.ron", f111()) {
            for i in 0..3 {
                if let Ok((_, c)) = linesail::study::montecarlo::sample_case(f111(), &inputs, 7, i)
                {
                    exercise(&c);
                }
            }
        }
        Ok(())
    });
}

#[test]
fn the_measured_data_reader_refuses_or_accepts_mutated_files() {
    static GROUND: OnceLock<linesail::Outcome> = OnceLock::new();
    let ground = GROUND.get_or_init(|| linesail::run(&case::builtin("ground").unwrap()).unwrap());
    fuzz(
        "measured-data reader",
        32,
        corpus::edits(),
        |edits: Vec<Edit>| {
            let text = corpus::apply(corpus::MEASURED, &edits);
            match linesail::measured::from_csv(&text, "fuzz.csv") {
                Ok(d) => {
                    let _ = linesail::measured::compare(&d, &ground.timeline, &ground.case);
                }
                Err(e) => {
                    let m = e.to_string();
                    prop_assert!(m.starts_with("fuzz.csv:") && m.len() < 2000, "{m}");
                }
            }
            Ok(())
        },
    );
}

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_linesail")
}

/// Part files of each study kind, made once by the command line: a 2x2 map, a two-sample
/// Monte Carlo and a two-value sweep of the ground case, each in one shard of one.
fn parts(dir: &Path) -> Vec<serde_json::Value> {
    let studies: [&[&str]; 3] = [
        &crate::common::GROUND_MAP,
        &[
            "montecarlo",
            "ground",
            "--spread",
            "cases/f111_dispersions.ron",
            "--n",
            "2",
        ],
        &["sweep", "ground", "--vary", "flight.aoa_deg=0,10"],
    ];
    studies
        .iter()
        .enumerate()
        .map(|(i, args)| {
            let part = dir.join(format!("seed{i}.json"));
            let out = Command::new(bin())
                .args(*args)
                .args(["--shard", "0/1", "--part"])
                .arg(&part)
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            serde_json::from_str(&std::fs::read_to_string(&part).unwrap()).unwrap()
        })
        .collect()
}

/// `merge` of one edited part: exit 0 with a whole output, or exit 2 with a message;
/// never a panic, an abort or a half-written output.
fn merge_one(dir: &Path, part: &serde_json::Value, out: &str) -> Result<(), TestCaseError> {
    let file = dir.join("part.json");
    std::fs::write(&file, serde_json::to_string(part).unwrap()).unwrap();
    let target: PathBuf = dir.join(out);
    let _ = std::fs::remove_file(&target);
    let o = Command::new(bin())
        .arg("merge")
        .arg(&file)
        .arg("--out")
        .arg(&target)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    match o.status.code() {
        Some(0) => {
            let text = std::fs::read_to_string(&target).unwrap();
            if out.ends_with(".json") {
                prop_assert!(serde_json::from_str::<serde_json::Value>(&text).is_ok());
            }
        }
        Some(2) => {
            prop_assert!(
                err.starts_with("error: ") && !err.contains("panicked"),
                "{err}"
            );
            prop_assert!(!target.exists(), "a refused merge wrote {out}");
        }
        other => prop_assert!(false, "merge exited {other:?}: {err}"),
    }
    Ok(())
}

#[test]
fn merge_refuses_or_merges_edited_parts() {
    let dir = tempfile::tempdir().unwrap();
    let seeds = parts(dir.path());
    let n = seeds.len();
    fuzz(
        "merge",
        8,
        (0..n, corpus::leaf_edits(), any::<bool>()),
        |(i, edits, csv): (usize, Vec<Leaf>, bool)| {
            let part = corpus::apply_leaves(&seeds[i], &edits);
            merge_one(dir.path(), &part, if csv { "out.csv" } else { "out.json" })
        },
    );
}
