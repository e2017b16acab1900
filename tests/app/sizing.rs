//! `linesail size`: the search against the map it replaces, dispersions against
//! `montecarlo`, shards, the chart and the refusals.

use crate::common;

use common::{json, linesail, refused, stderr, stdout};
use linesail::study::size::clopper_pearson_upper;
use serde_json::Value;
use std::path::{Path, PathBuf};

const VARY: &str = "pilot.cds_scale=0.25:8";
const OVER: &str = "flight.aoa_deg=0:30:7";

fn size_args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["size", "f111", "--vary", VARY, "--smallest"];
    a.extend_from_slice(extra);
    a
}

#[test]
fn the_sizing_finds_the_maps_boundary_in_fewer_runs() {
    let sized = json(&size_args(&[
        "--over",
        OVER,
        "--require",
        "no_sail",
        "--json",
    ]));
    assert_eq!(sized["design"]["steps"], 64);
    let tol = sized["design"]["tolerance"].as_f64().unwrap();
    assert_eq!(tol, 7.75 / 64.0);
    // The map on the same lattice: 65 pilot factors, 0.25 to 8, the same cases.
    let map = json(&[
        "map",
        "f111",
        "--x",
        OVER,
        "--y",
        "pilot.cds_scale=0.25:8:65",
        "--json",
    ]);
    let map_runs = map["cells"].as_array().unwrap().len();
    assert_eq!(sized["map_runs"].as_u64().unwrap() as usize, map_runs);
    let runs = sized["runs"].as_u64().unwrap() as usize;
    assert!(
        runs < map_runs / 2,
        "{runs} runs against the map's {map_runs}"
    );
    let answers = map["smallest_pilot_factor_without_sail"]
        .as_array()
        .unwrap();
    let points = sized["points"].as_array().unwrap();
    assert_eq!(points.len(), 7);
    let mut worst = (f64::NEG_INFINITY, usize::MAX);
    for (i, (p, a)) in points.iter().zip(answers).enumerate() {
        assert_eq!(p["at"][0], a["at"]);
        let mapped = a["grid"].as_f64().expect("the map finds a boundary");
        let v = p["value"].as_f64().unwrap();
        assert!(
            (v - mapped).abs() <= tol * 1.000001,
            "at {} deg: size {v}, map {mapped}",
            a["at"]
        );
        if v > worst.0 {
            worst = (v, i);
        }
    }
    // The answer is the worst point's, and no_sail binds there.
    let answer = &sized["answer"];
    assert_eq!(answer["value"].as_f64().unwrap(), worst.0);
    assert_eq!(answer["point"].as_u64().unwrap() as usize, worst.1);
    assert_eq!(answer["binding"], serde_json::json!(["no_sail"]));
    assert_eq!(sized["case_value"], 1.0);
    assert_eq!(sized["case_meets"], false);
}

#[test]
fn under_dispersions_the_answer_passes_montecarlo_at_its_value() {
    let (n, p, c, seed) = ("40", 0.1, 0.9, "3");
    let sized = json(&size_args(&[
        "--require",
        "no_sail",
        "--spread",
        "cases/f111_dispersions.ron",
        "--n",
        n,
        "--p",
        "0.1",
        "--confidence",
        "0.9",
        "--seed",
        seed,
        "--json",
    ]));
    let answer = sized["answer"]["value"].as_f64().unwrap();
    // `montecarlo` with the same draws at a pilot factor: (sailed, samples, P).
    let sails_at = |pilot: f64| {
        let set = format!("pilot.cds_scale={pilot}");
        let mc = json(&[
            "montecarlo",
            "f111",
            "--set",
            &set,
            "--spread",
            "cases/f111_dispersions.ron",
            "--n",
            n,
            "--seed",
            seed,
            "--json",
        ]);
        let s = &mc["line_sail"];
        (
            s["k"].as_u64().unwrap() as usize,
            s["n"].as_u64().unwrap() as usize,
            s["p"].as_f64().unwrap(),
        )
    };
    let (k, runs, share) = sails_at(answer);
    assert_eq!(runs, 40);
    assert!(share < p);
    assert!(clopper_pearson_upper(k, runs, c) < p, "{k} of {runs}");
    // One step below, the same draws fail the bound: the answer is the boundary.
    let points = sized["points"].as_array().unwrap();
    let below = points[0]["bracket"][0].as_f64().unwrap();
    let (k, runs, _) = sails_at(below);
    assert!(
        clopper_pearson_upper(k, runs, c) >= p,
        "{k} of {runs} at {below}"
    );
    // The verdict's counts are montecarlo's.
    let at_answer = points[0]["evaluations"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["value"].as_f64() == Some(answer))
        .unwrap();
    assert_eq!(at_answer["by"], "spread");
    assert_eq!(at_answer["runs"], 40);
}

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn sharded_and_merged_sizings_are_the_unsharded_bytes() {
    let dir = tmp();
    let base = size_args(&[
        "--over",
        "flight.aoa_deg=0:30:4",
        "--over",
        "flight.mach=1.0:1.4:3",
        "--require",
        "no_sail",
        "--size",
        "640x400",
    ]);
    let whole = linesail(&[base.as_slice(), &["--json"]].concat());
    assert!(whole.status.success(), "{}", stderr(&whole));
    let png = dir.path().join("whole.png");
    let o = linesail(&[base.as_slice(), &["--png", png.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    // Three lines (one per Mach) over two shards: one shard takes two, the other one.
    let parts: Vec<PathBuf> = (0..2)
        .map(|i| {
            let part = dir.path().join(format!("part{i}.json"));
            let shard = format!("{i}/2");
            let o = linesail(
                &[
                    base.as_slice(),
                    &["--shard", &shard, "--part", part.to_str().unwrap()],
                ]
                .concat(),
            );
            assert!(o.status.success(), "{}", stderr(&o));
            part
        })
        .collect();
    for (ext, want) in [("json", whole.stdout.clone()), ("png", read(&png))] {
        let out = dir.path().join(format!("merged.{ext}"));
        let mut args = vec!["merge".to_string()];
        args.extend(parts.iter().map(|p| p.display().to_string()));
        args.extend(["--out".into(), out.display().to_string()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = linesail(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(
            read(&out) == want,
            "merged .{ext} differs from the unsharded output"
        );
    }
    // The points along Mach: 4 x 3, the first axis fastest.
    let v: Value = serde_json::from_slice(&whole.stdout).unwrap();
    let at: Vec<Vec<f64>> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| serde_json::from_value(p["at"].clone()).unwrap())
        .collect();
    assert_eq!(at[1], vec![10.0, 1.0]);
    assert_eq!(at[4], vec![0.0, 1.2]);
}

#[test]
fn the_chart_marks_the_governing_point_and_colours_what_binds() {
    let dir = tmp();
    let png = dir.path().join("size.png");
    let o = linesail(&size_args(&[
        "--over",
        OVER,
        "--require",
        "no_sail",
        "--png",
        png.to_str().unwrap(),
        "--size",
        "800x500",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let img = common::png_of_size(&png, (800, 500));
    let count = |rgb: [u8; 3]| img.pixels().filter(|p| p.0[..3] == rgb).count();
    // no_sail's red dots (six points bind; 0 deg is free, grey) and the black ring.
    assert!(count([200, 40, 40]) > 6 * 40, "{}", count([200, 40, 40]));
    assert!(count([120, 120, 120]) > 40, "{}", count([120, 120, 120]));
    assert!(count([0, 0, 0]) > 30, "{}", count([0, 0, 0]));
    // The table says the same.
    let o = linesail(&size_args(&["--over", OVER, "--require", "no_sail"]));
    let text = stdout(&o);
    assert!(text.contains("answer: pilot.cds_scale = "), "{text}");
    assert!(
        text.contains("governed by flight.aoa_deg = 30 (no_sail)"),
        "{text}"
    );
    assert!(text.contains("runs: "), "{text}");
    // The F-111's own pilot (x1) is short of the envelope's answer.
    assert!(
        text.contains("this case: pilot.cds_scale = 1, short of the answer "),
        "{text}"
    );
}

#[test]
fn bad_sizing_input_is_refused_before_any_run_and_writes_nothing() {
    let dir = tmp();
    let png = dir.path().join("x.png");
    let p = png.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--vary", "pilot.nope=1:2"], "pilot.nope"),
        (&["--vary", "pilot.cds_scale=2:1"], "LO < HI"),
        (
            &["--require", "snatch<=5"],
            "not a figure; the figures are no_sail and",
        ),
        (
            &["--require", "line_stretch_s<=soon"],
            "is not a finite number",
        ),
        (
            &["--require", "line_stretch_s"],
            "neither no_sail nor FIGURE<=X",
        ),
        (
            &["--require", "no_sail", "--over", "pilot.cds_scale=1:2:3"],
            "names the design input itself",
        ),
        (
            &[
                "--require",
                "no_sail",
                "--over",
                "flight.aoa_deg=0:1:2",
                "--over",
                "flight.mach=1:1.2:2",
                "--over",
                "forebody.weight_lb=1000:2000:2",
                "--over",
                "canopy.weight_lb=10:20:2",
            ],
            "at most 3 envelope axes",
        ),
        (
            &[
                "--require",
                "no_sail",
                "--spread",
                "cases/f111_dispersions.ron",
                "--p",
                "1.5",
            ],
            "--p must lie strictly between 0 and 1",
        ),
        (
            &[
                "--require",
                "no_sail",
                "--spread",
                "cases/f111_dispersions.ron",
                "--n",
                "10",
            ],
            "take --n 230 or more",
        ),
        (
            &["--require", "filtered_smallest_margin>=0.5"],
            "the case does not filter its loads",
        ),
        (
            &["--require", "no_sail", "--tol", "0"],
            "--tol must be a number above 0",
        ),
        (
            &["--require", "canopy_stretch_snatch_lb<=120000"],
            "infeasible: no value of pilot.cds_scale in 0.25..8",
        ),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["size", "f111", "--smallest"];
        if !extra.contains(&"--vary") {
            args.extend(["--vary", VARY]);
        }
        if !extra.contains(&"--require") {
            args.extend(["--require", "no_sail"]);
        }
        args.extend_from_slice(extra);
        args.extend(["--png", p]);
        refused(&args, needle);
        assert!(!png.exists(), "{args:?} wrote its picture");
    }
    // A spread that would set an envelope axis outright rather than spread about it.
    let spread = dir.path().join("aoa.ron");
    std::fs::write(
        &spread,
        r#"Spread(inputs: [(path: "flight.aoa_deg", dist: Uniform(lo: 10.0, hi: 30.0))])"#,
    )
    .unwrap();
    refused(
        &size_args(&[
            "--require",
            "no_sail",
            "--over",
            OVER,
            "--spread",
            spread.to_str().unwrap(),
            "--n",
            "300",
            "--png",
            p,
        ]),
        "inputs[0] (flight.aoa_deg) would replace the value the sizing sets",
    );
    assert!(!png.exists());
    // --p without --spread, and neither --smallest nor --largest: usage errors.
    refused(
        &size_args(&["--require", "no_sail", "--p", "0.1"]),
        "--spread",
    );
    refused(
        &["size", "f111", "--vary", VARY, "--require", "no_sail"],
        "--smallest",
    );
}
