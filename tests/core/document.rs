//! The report's page as the library makes it, with the CPU's SVG pictures (the headless
//! build's): well formed, every figure the run's JSON, nothing outside itself, the same
//! bytes twice; and each study's page from its JSON.

use crate::common::page;
use linesail::document::{self, CheckCases, Provenance, RunDoc};
use linesail::{case, report, study};

fn provenance() -> Provenance {
    Provenance {
        version: "0.1.0".into(),
        revision: None,
        command: "test".into(),
        machine: "test machine".into(),
        date: "2026-12-25T00:00:00Z".into(),
        wall_s: 1.0,
    }
}

/// The ground test at 10 deg, with its checks, as `linesail report ground --set
/// flight.aoa_deg=10` makes it in a build without the renderer.
fn ground_page(prov: &Provenance) -> (String, serde_json::Value) {
    let base = case::builtin("ground").unwrap();
    let c = case::with_overrides(&base, [("flight.aoa_deg", "10")]).unwrap();
    let out = linesail::run(&c).unwrap();
    let checks = CheckCases::of(&c).unwrap();
    let rest: Vec<_> = checks
        .all()
        .iter()
        .map(|k| linesail::run(k).unwrap().summary)
        .collect();
    let title = case::title(&base, &c, &[]);
    let html = document::checked_run(
        &title,
        &base,
        &out,
        &rest,
        None,
        document::svg_pictures(&out, &title, None),
        prov,
    );
    let (rows, _) = document::checks_from(&out.summary, &rest);
    // What `linesail run --json --check` prints for the same case.
    let json = serde_json::to_value(report::RunReport {
        case: &c.name,
        overrides: report::overrides(&base, &c),
        summary: &out.summary,
        measured: None,
        resolution: Some(&rows),
    })
    .unwrap();
    (html, json)
}

#[test]
fn a_run_report_is_well_formed_and_shows_the_runs_json_figure_for_figure() {
    let (html, json) = ground_page(&provenance());
    let p = page::parse(&html);
    assert_eq!(
        p.data["run"], json,
        "the embedded run is `run --json --check`'s"
    );
    let n = page::check_figures(&p);
    // The summary, the loads, the checks (value, 2x nodes, dt/2 per figure) and each event.
    let events = json["events"].as_array().unwrap().len();
    assert!(n > 2 * events + 40, "{n} figure cells for {events} events");
    for key in [
        "/run/line_stretch_s",
        "/run/loads/raw/canopy_stretch_snatch/lb",
        "/run/loads/raw/smallest_margin/margin",
        "/run/resolution/0/nodes",
    ] {
        assert!(
            p.cells.iter().any(|c| c.pointer == key),
            "the page shows {key}"
        );
    }
    // The overlay, line stretch and canopy stretch, and the six charts, all SVG.
    assert_eq!(p.svgs, 3 + 6);
    assert!(p.pngs.is_empty());
    let probe = &p.data["rounding_probe"];
    assert_eq!(probe["reruns"], study::rounding::PROBES);
    assert_eq!(
        probe["figures"]["line_stretch_s"][0], json["line_stretch_s"],
        "the probe's values start with the run's"
    );
    page::assert_self_contained(&html);
    assert!(
        html.contains("<tr class=\"set\"><th><code>flight.aoa_deg</code>"),
        "the override is marked in the case table"
    );
    assert!(html.contains(&document::case_digest(
        &case::with_overrides(
            &case::builtin("ground").unwrap(),
            [("flight.aoa_deg", "10")]
        )
        .unwrap()
    )));
}

#[test]
fn a_report_is_the_same_bytes_twice_but_for_its_date_and_wall_time() {
    let a = ground_page(&provenance()).0;
    let later = Provenance {
        date: "2027-01-01T12:00:00Z".into(),
        wall_s: 9.5,
        ..provenance()
    };
    let b = ground_page(&later).0;
    assert_ne!(a, b);
    assert_eq!(page::without_date(&a), page::without_date(&b));
    assert_eq!(
        a.lines().count() - page::without_date(&a).lines().count(),
        2,
        "the date and the wall time are one line each"
    );
}

#[test]
fn a_report_without_checks_says_so_in_red() {
    let c = case::builtin("ground").unwrap();
    let out = linesail::run(&c).unwrap();
    let doc = RunDoc {
        title: "Ground",
        base: &c,
        outcome: &out,
        checks: None,
        data: None,
        pictures: vec![],
        film_picture: None,
    };
    let html = document::run(&doc, &provenance());
    assert!(html.contains(
        "<div class=\"warning\">The resolution check and the rounding probe were not made"
    ));
    page::check_figures(&page::parse(&html));
}

#[test]
fn a_study_report_shows_its_json_figure_for_figure() {
    let c = case::builtin("ground").unwrap();
    // A converge study of two levels, as `linesail converge ground --levels 2` runs it.
    let levels = study::refinement_levels(&c, 2, study::Refine::Both).unwrap();
    let summaries = levels
        .iter()
        .map(|l| linesail::run(&l.variant.case).unwrap().summary)
        .collect();
    let st = study::LevelStudy {
        label: "the case".into(),
        refine: study::Refine::Both,
        levels,
        summaries,
    };
    let conv = report::converge(&c, study::Refine::Both, &[st]);
    // A Monte Carlo of the rounding probe, 4 samples.
    let inputs = study::spread::resolve_all(&study::rounding::probe_spread(), &c).unwrap();
    let samples: Vec<_> = (0..4)
        .map(|i| study::montecarlo::run_sample(&c, &inputs, 1, i))
        .collect();
    let mc = report::montecarlo(
        &c,
        &report::MonteCarloAsked {
            spread: "rounding_probe.ron",
            inputs: &inputs,
            n: 4,
            seed: 1,
        },
        &study::montecarlo::summarise(&samples),
    );
    for (kind, doc) in [("converge", conv), ("montecarlo", mc)] {
        let html = document::study(&doc, "study.json", &provenance()).unwrap();
        let p = page::parse(&html);
        assert_eq!(
            p.data[kind], doc,
            "{kind}: the embedded JSON is the study's"
        );
        let n = page::check_figures(&p);
        assert!(n > 10, "{kind}: {n} figure cells");
        page::assert_self_contained(&html);
    }
    let err = document::study(&serde_json::json!({"a": 1}), "x.json", &provenance()).unwrap_err();
    assert!(
        err.contains("x.json: not the JSON of `converge`, `map`, `montecarlo` or `size`"),
        "{err}"
    );
}
