//! `linesail report` as a program: a run's page against `run --json --check`, its pictures
//! from the renderer, the same bytes twice, each study's page from the study's JSON, and
//! bad input refused before anything is written.

use crate::common::{json, linesail, page, refused, stderr, GROUND_MAP};
use std::path::Path;

fn report(args: &[&str], out: &Path) -> String {
    let mut all = vec!["report"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = linesail(&all);
    assert!(o.status.success(), "{all:?}: {}", stderr(&o));
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn the_f111_report_shows_run_json_checks_figure_for_figure_with_the_renderers_pictures() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("r.html");
    let html = report(&["f111"], &out);
    let p = page::parse(&html);
    assert_eq!(
        p.data["run"],
        json(&["run", "f111", "--json", "--check"]),
        "the page's run is `run --json --check`'s"
    );
    let n = page::check_figures(&p);
    assert!(n > 150, "{n} figure cells");
    // The overlay, line stretch and canopy stretch from the renderer; the charts as SVG.
    assert_eq!(p.pngs.len(), 3);
    for png in &p.pngs {
        let img = image::load_from_memory(png).expect("the embedded PNG decodes");
        assert_eq!((img.width(), img.height()), (1200, 675));
    }
    assert_eq!(p.svgs, 6);
    page::assert_self_contained(&html);
    assert!(
        html.contains("<div class=\"warning\">The lines sail"),
        "the sailing case is read by distribution"
    );
    // The same command again: the same bytes but for the date and the wall time.
    let again = report(&["f111"], &out);
    let (a, b) = (page::without_date(&html), page::without_date(&again));
    let differ = a.lines().zip(b.lines()).position(|(x, y)| x != y);
    assert!(a == b, "the reports differ first at line {differ:?}");
}

#[test]
fn a_report_with_overrides_and_data_marks_them_and_shows_the_comparison() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("g.html");
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ground_test.csv");
    let html = report(
        &["ground", "--set", "ties.strength_lb=200", "--data", data],
        &out,
    );
    let p = page::parse(&html);
    let expected = json(&[
        "run",
        "ground",
        "--set",
        "ties.strength_lb=200",
        "--data",
        data,
        "--json",
        "--check",
    ]);
    assert_eq!(p.data["run"], expected);
    assert_eq!(expected["overrides"]["ties.strength_lb"], 200.0);
    page::check_figures(&p);
    assert!(
        html.contains("<h1>Ground ejection test [set ties.strength_lb = 200 lb]</h1>"),
        "the title names the override"
    );
    assert!(html.contains("<tr class=\"set\"><th><code>ties.strength_lb</code></th><td>200.0</td><td>lb</td><td class=\"warn\">set (was 150.0)</td></tr>"));
    assert!(html.contains("<h2 id=\"measured\">Against measured data"));
    assert!(
        expected["measured"]["rms_all_ft"].is_number(),
        "the ground test's film is compared"
    );
    assert!(p
        .cells
        .iter()
        .any(|c| c.pointer == "/run/measured/rms_all_ft"));
    // The film's frames drawn with the model at their instants: a fourth picture.
    assert_eq!(p.pngs.len(), 4);
}

#[test]
fn each_studys_report_shows_its_json() {
    let d = tempfile::tempdir().unwrap();
    let studies: [(&str, Vec<&str>); 4] = [
        ("map", GROUND_MAP.to_vec()),
        (
            "size",
            vec![
                "size",
                "f111",
                "--vary",
                "pilot.cds_scale=0.25:8",
                "--smallest",
                "--over",
                "flight.aoa_deg=0:30:4",
                "--over",
                "flight.mach=1.1:1.3:2",
                "--require",
                "no_sail",
            ],
        ),
        ("converge", vec!["converge", "ground", "--levels", "2"]),
        (
            "montecarlo",
            vec![
                "montecarlo",
                "ground",
                "--spread",
                concat!(env!("CARGO_MANIFEST_DIR"), "/cases/rounding_probe.ron"),
                "--n",
                "4",
            ],
        ),
    ];
    for (kind, args) in studies {
        let mut args = args.clone();
        args.push("--json");
        let o = linesail(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let file = d.path().join(format!("{kind}.json"));
        std::fs::write(&file, &o.stdout).unwrap();
        let html = report(
            &[file.to_str().unwrap()],
            &d.path().join(format!("{kind}.html")),
        );
        let p = page::parse(&html);
        let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(p.data[kind], doc, "{kind}");
        let n = page::check_figures(&p);
        assert!(n >= 10, "{kind}: {n} cells");
        page::assert_self_contained(&html);
    }
}

#[test]
fn bad_input_is_refused_before_anything_is_written() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("r.html");
    let o = out.to_str().unwrap();
    refused(
        &[
            "report",
            "f111",
            "--out",
            d.path().join("r.png").to_str().unwrap(),
        ],
        "the file must end in .html",
    );
    refused(
        &["report", "f111", "--out", "/no/such/folder/r.html"],
        "no folder /no/such/folder",
    );
    refused(&["report", "f11", "--out", o], "did you mean `f111`?");
    refused(
        &["report", "f111", "--set", "flight.aoa=10", "--out", o],
        "flight.aoa_deg",
    );
    refused(
        &["report", "f111", "--set", "lines.nodes=0", "--out", o],
        "lines.nodes",
    );
    let bad = d.path().join("bad.json");
    std::fs::write(&bad, "{\n  \"cells\": [1,\n").unwrap();
    refused(
        &["report", bad.to_str().unwrap(), "--out", o],
        "bad.json:3:1: not JSON",
    );
    std::fs::write(&bad, "{\"x\": 1}").unwrap();
    refused(
        &["report", bad.to_str().unwrap(), "--out", o],
        "not the JSON of `converge`, `map`, `montecarlo` or `size`",
    );
    refused(
        &[
            "report",
            bad.to_str().unwrap(),
            "--set",
            "flight.aoa_deg=1",
            "--out",
            o,
        ],
        "--set, --long and --data go with a case",
    );
    refused(
        &["report", "missing.json", "--out", o],
        "missing.json: no such file",
    );
    assert!(!out.exists(), "a refused report wrote its file");
    let left: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 1, "only the test's own bad.json: {left:?}");
}
