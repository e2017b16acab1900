//! The headless `linesail` (built without the `gui` feature): it runs and shards studies,
//! and refuses everything that draws with exit status 2, before running anything and
//! without writing a file. Its tests run only in that build:
//!
//! ```sh
//! cargo test --no-default-features --test core headless::
//! ```
//!
//! (CI runs them; the default build's tests of the same commands are in `tests/app`.)

#![cfg(not(feature = "gui"))]

use crate::common::{linesail, stderr};
use std::path::Path;

/// Asserts that `args` are refused as needing the renderer: exit 2, the message naming
/// `what` and the `gui` feature, and nothing at `out` if given.
fn refused_without_renderer(args: &[&str], what: &str, out: Option<&Path>) {
    let o = linesail(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains(what) && e.contains("needs the renderer"),
        "{args:?}: {e}"
    );
    assert!(e.contains("gui"), "{args:?}: names the feature: {e}");
    if let Some(p) = out {
        assert!(!p.exists(), "{args:?} wrote {}", p.display());
    }
}

#[test]
fn render_and_the_app_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let png = d.path().join("f.png");
    let p = png.to_str().unwrap();
    refused_without_renderer(
        &["render", "f111", "--time", "0.15", "--out", p],
        "`linesail render`",
        Some(&png),
    );
    refused_without_renderer(&[], "the desktop app", None);
}

/// The studies are large (a 336-run map, 1000 samples, 16x nodes): the refusal comes
/// before them, as the commands check their outputs first.
#[test]
fn picture_outputs_of_studies_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let png = d.path().join("m.png");
    let p = png.to_str().unwrap();
    let map = [
        "map",
        "f111",
        "--x",
        "flight.aoa_deg=0:40:21",
        "--y",
        "pilot.cds_scale=0.25:4:16",
        "--png",
        p,
    ];
    refused_without_renderer(&map, "--png", Some(&png));
    let mc = [
        "montecarlo",
        "f111",
        "--spread",
        "cases/f111_dispersions.ron",
        "--n",
        "1000",
        "--png",
        p,
    ];
    refused_without_renderer(&mc, "--png", Some(&png));
    let conv = ["converge", "f111", "--levels", "5", "--plot", p];
    refused_without_renderer(&conv, "--plot", Some(&png));
    let size = [
        "size",
        "f111",
        "--vary",
        "pilot.cds_scale=0.25:8",
        "--smallest",
        "--over",
        "flight.aoa_deg=0:30:7",
        "--require",
        "no_sail",
        "--png",
        p,
    ];
    refused_without_renderer(&size, "--png", Some(&png));
}

/// The headless build sizes as the full one does: the same JSON (the full build's tests
/// hold it against the map).
#[test]
fn the_headless_build_sizes() {
    let o = linesail(&[
        "size",
        "f111",
        "--vary",
        "pilot.cds_scale=0.25:8",
        "--smallest",
        "--require",
        "no_sail",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let answer = v["answer"]["value"].as_f64().unwrap();
    // The F-111 at 20 deg: the map's boundary lies near 3.9 (docs/validation/results.md).
    assert!((3.5..4.5).contains(&answer), "{answer}");
    assert_eq!(v["answer"]["binding"], serde_json::json!(["no_sail"]));
}

#[test]
fn a_shard_runs_and_its_merge_refuses_only_a_picture() {
    let d = tempfile::tempdir().unwrap();
    let parts: Vec<String> = (0..2)
        .map(|i| {
            let part = d.path().join(format!("p{i}.json"));
            let o = linesail(&[
                "map",
                "ground",
                "--x",
                "flight.aoa_deg=0:10:3",
                "--y",
                "ties.strength_lb=0:300:2",
                "--shard",
                &format!("{i}/2"),
                "--part",
                part.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{}", stderr(&o));
            part.to_str().unwrap().to_string()
        })
        .collect();
    let csv = d.path().join("m.csv");
    let o = linesail(&[
        "merge",
        &parts[0],
        &parts[1],
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Every cell of the 3 x 2 map, once.
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("ix,iy,"), "{text}");
    assert_eq!(text.lines().count(), 1 + 6, "{text}");
    let png = d.path().join("m.png");
    refused_without_renderer(
        &[
            "merge",
            &parts[0],
            &parts[1],
            "--out",
            png.to_str().unwrap(),
        ],
        "--out FILE.png",
        Some(&png),
    );
}

#[test]
fn the_headless_report_draws_its_pictures_as_svg_and_shows_run_json() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("r.html");
    let o = linesail(&["report", "f111", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(&out).unwrap();
    let p = crate::common::page::parse(&html);
    let run = linesail(&["run", "f111", "--json", "--check"]);
    let run: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(p.data["run"], run);
    crate::common::page::check_figures(&p);
    // Three deployment pictures and six charts, all drawn on the CPU.
    assert!(p.pngs.is_empty());
    assert_eq!(p.svgs, 9);
    crate::common::page::assert_self_contained(&html);
}
