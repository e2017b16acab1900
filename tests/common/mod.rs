//! Helpers shared by the tests of both binaries: running the built `linesail`, reading its
//! pictures, and the F-111 test's line-stretch fit.
#![allow(dead_code)]

pub mod page;

use std::process::{Command, Output};

/// A map of the ground test over two values of each of two inputs: the smallest study that
/// runs, writes parts and draws (`linesail` then what a test adds).
pub const GROUND_MAP: [&str; 6] = [
    "map",
    "ground",
    "--x",
    "flight.aoa_deg=0:10:2",
    "--y",
    "ties.strength_lb=0:300:2",
];

/// `GROUND_MAP` with `more` after it.
pub fn ground_map<'a>(more: &[&'a str]) -> Vec<&'a str> {
    GROUND_MAP
        .iter()
        .copied()
        .chain(more.iter().copied())
        .collect()
}

/// Runs the built `linesail` binary (its tables unwrapped, whatever `COLUMNS` the shell
/// exports).
pub fn linesail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(args)
        .env_remove("COLUMNS")
        .output()
        .expect("the binary runs")
}

/// Its standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Its standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts that `args` are refused as bad input (exit 2) with `needle` in the message.
pub fn refused(args: &[&str], needle: &str) {
    let o = linesail(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
}

/// Runs `args`, requires success and parses standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let o = linesail(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("JSON on standard output")
}

/// The PNG file at `path`, decoded, after asserting that it is `size` (width, height) px.
pub fn png_of_size(path: &std::path::Path, size: (u32, u32)) -> image::RgbaImage {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8();
    assert_eq!(img.dimensions(), size, "{}: size", path.display());
    img
}

/// The pilot drag-area table the paper's fit starts from, CDS ft^2 against Mach (before its
/// factor), as `--set pilot.cds_ft2_vs_mach=` takes it.
pub const PAPER_PILOT_START: &str = "[[0,9],[0.8,8.5],[1,7],[1.2,5],[1.4,4.5],[2,4]]";

/// A `fit` of the F-111 drop test's line stretch, 0.33 +- 0.02 s, over `lo..hi` with a
/// first grid of `grid` points and `rounds` bisection rounds.
pub fn line_stretch_fit(lo: f64, hi: f64, grid: usize, rounds: usize) -> linesail::study::FitSpec {
    linesail::study::FitSpec {
        lo,
        hi,
        target: linesail::study::Target {
            value: 0.33,
            band: 0.02,
        },
        grid,
        rounds,
    }
}
