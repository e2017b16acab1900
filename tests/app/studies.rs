//! Design studies from the command line: `map`, `montecarlo`, sharding and `merge`.

use crate::common;

use common::{json, linesail, refused, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A small, fast map of the F-111 over angle of attack and pilot factor.
const X: &str = "flight.aoa_deg=0:30:4";
const Y: &str = "pilot.cds_scale=0.5:3.5:4";

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn run_env(args: &[&str], env: &[(&str, &str)]) -> std::process::Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_linesail"));
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().unwrap()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn every_cell_is_the_run_of_its_case() {
    let v = json(&["map", "f111", "--x", X, "--y", Y, "--json"]);
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 16);
    let f111 = linesail::case::builtin("f111").unwrap();
    // Two cells by hand: x runs fastest.
    for (k, aoa, pilot) in [(1, "10", "0.5"), (14, "20", "3.5")] {
        let c = linesail::case::with_overrides(
            &f111,
            [("flight.aoa_deg", aoa), ("pilot.cds_scale", pilot)],
        )
        .unwrap();
        let s = linesail::run(&c).unwrap().summary;
        assert_eq!(
            cells[k]["max_overshoot_ft"].as_f64(),
            s.max_overshoot_ft,
            "cell {k}"
        );
        assert_eq!(
            cells[k]["line_sail"].as_bool(),
            Some(s.line_sail),
            "cell {k}"
        );
        assert_eq!(
            cells[k]["peak_riser_tension_lb"].as_f64(),
            Some(s.peak_riser_tension_lb)
        );
    }
    // The case's own point: 20 deg at factor 1.
    assert_eq!(v["point"], serde_json::json!([20.0, 1.0]));
    // The pilot answer per angle is the smallest factor from which no cell sails.
    let answers = v["smallest_pilot_factor_without_sail"].as_array().unwrap();
    assert_eq!(answers.len(), 4);
    let factors = [0.5, 1.5, 2.5, 3.5];
    for (ix, a) in answers.iter().enumerate() {
        let sails: Vec<bool> = (0..4)
            .map(|iy| cells[iy * 4 + ix]["line_sail"].as_bool().unwrap())
            .collect();
        let first_clear = (0..4).rev().take_while(|&iy| !sails[iy]).last();
        assert_eq!(
            a["grid"].as_f64(),
            first_clear.map(|iy| factors[iy]),
            "aoa {ix}"
        );
        if let (Some(iy), Some(b)) = (first_clear, a["interpolated"].as_f64()) {
            assert!(iy > 0 && b > factors[iy - 1] && b <= factors[iy], "{b}");
        }
    }
    // At 0 deg nothing sails; at 30 deg and factor 0.5 the lines do.
    assert_eq!(answers[0]["grid"].as_f64(), Some(0.5));
    assert_eq!(cells[3]["line_sail"].as_bool(), Some(true));
    // The boundary runs between sailing and clear cells: every segment's end lies on a
    // cell edge whose two ends disagree.
    let b = v["boundary"].as_array().unwrap();
    assert!(!b.is_empty());
    let (xs, ys) = ([0.0, 10.0, 20.0, 30.0], factors);
    let sail = |ix: usize, iy: usize| cells[iy * 4 + ix]["line_sail"].as_bool().unwrap();
    for seg in b {
        for p in seg.as_array().unwrap() {
            let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            // On a horizontal edge (y a grid value, x between two) or a vertical one.
            let on_edge = |vals: &[f64], v: f64| vals.iter().position(|&g| (g - v).abs() < 1e-9);
            let between = |vals: &[f64], v: f64| {
                (0..vals.len() - 1).find(|&k| vals[k] <= v && v <= vals[k + 1])
            };
            let disagree = match (on_edge(&ys, y), on_edge(&xs, x)) {
                (Some(iy), _) => between(&xs, x).is_some_and(|k| sail(k, iy) != sail(k + 1, iy)),
                (None, Some(ix)) => between(&ys, y).is_some_and(|k| sail(ix, k) != sail(ix, k + 1)),
                (None, None) => false,
            };
            assert!(
                disagree,
                "boundary point ({x}, {y}) is not between a sailing and a clear cell"
            );
        }
    }
}

#[test]
fn the_map_is_the_same_whatever_the_thread_count() {
    let d = tmp();
    let out = |threads: &str| {
        let csv = d.path().join(format!("map{threads}.csv"));
        let o = run_env(
            &[
                "map",
                "f111",
                "--x",
                X,
                "--y",
                Y,
                "--csv",
                csv.to_str().unwrap(),
            ],
            &[("RAYON_NUM_THREADS", threads)],
        );
        assert!(o.status.success(), "{}", stderr(&o));
        (read(&csv), o.stdout)
    };
    let one = out("1");
    assert_eq!(one, out("2"));
    let text = String::from_utf8(one.0).unwrap();
    assert_eq!(text.lines().count(), 17);
    assert!(text.starts_with("ix,iy,flight.aoa_deg,pilot.cds_scale,line_sail,line_stretch_s,"));
}

#[test]
fn the_map_picture_has_its_scale_boundary_and_point() {
    let d = tmp();
    let png = d.path().join("map.png");
    let o = linesail(&[
        "map",
        "f111",
        "--x",
        X,
        "--y",
        Y,
        "--png",
        png.to_str().unwrap(),
        "--size",
        "800x500",
        "--mark",
        "20,3.5,pilot x4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = common::png_of_size(&png, (800, 500));
    let count = |f: &dyn Fn(&image::Rgba<u8>) -> bool| img.pixels().filter(|p| f(p)).count();
    // The colour bar's ends (viridis' first and last stops), the case's red diamond, the
    // orange mark and the white boundary all appear.
    let near = |c: [u8; 3]| {
        move |p: &image::Rgba<u8>| (0..3).all(|k| (p[k] as i32 - c[k] as i32).abs() <= 6)
    };
    assert!(count(&near([68, 1, 84])) > 200, "no low end of the scale");
    assert!(
        count(&near([253, 231, 37])) > 100,
        "no high end of the scale"
    );
    assert!(count(&near([230, 40, 40])) > 20, "no case point");
    assert!(count(&near([255, 140, 0])) > 10, "no mark");
}

fn shard_args<'a>(base: &[&'a str], i: usize, n: usize, part: &'a str) -> Vec<String> {
    let mut a: Vec<String> = base.iter().map(|s| s.to_string()).collect();
    a.extend([
        "--shard".into(),
        format!("{i}/{n}"),
        "--part".into(),
        part.into(),
    ]);
    a
}

/// Runs `base` as `n` shards in `n` processes at once; the part files.
fn shards(base: &[&str], n: usize, dir: &Path) -> Vec<PathBuf> {
    let parts: Vec<PathBuf> = (0..n).map(|i| dir.join(format!("part{i}.json"))).collect();
    let children: Vec<_> = (0..n)
        .map(|i| {
            Command::new(env!("CARGO_BIN_EXE_linesail"))
                .args(shard_args(base, i, n, parts[i].to_str().unwrap()))
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
    }
    parts
}

fn merge(parts: &[PathBuf], out: &Path) -> std::process::Output {
    let mut args = vec!["merge".to_string()];
    args.extend(parts.iter().map(|p| p.to_str().unwrap().to_string()));
    args.extend(["--out".into(), out.to_str().unwrap().into()]);
    let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    linesail(&a)
}

#[test]
fn a_map_in_four_shards_merges_to_the_same_bytes() {
    let d = tmp();
    let base = ["map", "f111", "--x", X, "--y", Y, "--size", "640x400"];
    let whole_csv = d.path().join("whole.csv");
    let whole_png = d.path().join("whole.png");
    let mut args = base.to_vec();
    args.extend([
        "--csv",
        whole_csv.to_str().unwrap(),
        "--png",
        whole_png.to_str().unwrap(),
        "--json",
    ]);
    let whole = linesail(&args);
    assert!(whole.status.success(), "{}", stderr(&whole));
    let parts = shards(&base, 4, d.path());
    for (ext, reference) in [
        ("csv", read(&whole_csv)),
        ("png", read(&whole_png)),
        ("json", whole.stdout.clone()),
    ] {
        let out = d.path().join(format!("merged.{ext}"));
        let o = merge(&parts, &out);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(
            read(&out) == reference,
            "merged .{ext} differs from the one-process run"
        );
    }
    // Merge refuses a missing part, naming the items and the shard; nothing is written.
    let out = d.path().join("partial.csv");
    let o = merge(&parts[..3], &out);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("4 of 16 items are missing: 3, 7, 11, 15")
            && stderr(&o).contains("3/4"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    // ... a part given twice.
    let twice = [
        parts[0].clone(),
        parts[1].clone(),
        parts[1].clone(),
        parts[2].clone(),
        parts[3].clone(),
    ];
    let o = merge(&twice, &out);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("item 1 is in both"), "{}", stderr(&o));
    // ... and a part of another study (another metric).
    let mut other = base.to_vec();
    other.extend(["--metric", "line_stretch_s"]);
    let odd = d.path().join("odd.json");
    let o = linesail(
        &shard_args(&other, 3, 4, odd.to_str().unwrap())
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = merge(
        &[parts[0].clone(), parts[1].clone(), parts[2].clone(), odd],
        &out,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("odd.json is a part of a different study")
            && stderr(&o).contains("parameters"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
}

#[test]
fn shard_auto_reads_slurm_and_kubernetes() {
    let d = tmp();
    let base = [
        "sweep",
        "ground",
        "--vary",
        "bag.ejection_speed_ft_s=150:200:5",
    ];
    let part = d.path().join("p.json");
    let mut a: Vec<&str> = base.to_vec();
    a.extend(["--shard", "auto", "--part", part.to_str().unwrap()]);
    let o = run_env(
        &a,
        &[
            ("SLURM_ARRAY_TASK_ID", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let p: serde_json::Value = serde_json::from_slice(&read(&part)).unwrap();
    assert_eq!(p["shard"], serde_json::json!({"index": 1, "count": 3}));
    let items: Vec<u64> = p["items"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i[0].as_u64().unwrap())
        .collect();
    assert_eq!(items, [1, 4]);
    let mut k = a.clone();
    k.extend(["--shards", "2"]);
    let o = run_env(&k, &[("JOB_COMPLETION_INDEX", "1")]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p: serde_json::Value = serde_json::from_slice(&read(&part)).unwrap();
    assert_eq!(p["shard"], serde_json::json!({"index": 1, "count": 2}));
    let o = run_env(&a, &[("JOB_COMPLETION_INDEX", "1")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--shards N"), "{}", stderr(&o));
}

#[test]
fn a_sharded_sweep_merges_to_its_json_and_csv() {
    let d = tmp();
    let base = ["sweep", "ground", "--vary", "ties.strength_lb=0:300:4"];
    let csv = d.path().join("w.csv");
    let mut a = base.to_vec();
    a.extend(["--json", "--csv", csv.to_str().unwrap()]);
    let whole = linesail(&a);
    assert!(whole.status.success(), "{}", stderr(&whole));
    let parts = shards(&base, 3, d.path());
    let out = d.path().join("m.json");
    assert!(merge(&parts, &out).status.success());
    assert_eq!(read(&out), whole.stdout);
    let out = d.path().join("m.csv");
    assert!(merge(&parts, &out).status.success());
    assert_eq!(read(&out), read(&csv));
}

const SPREAD: &str = "cases/f111_dispersions.ron";

#[test]
fn monte_carlo_is_reproducible_and_shards_merge_exactly() {
    let d = tmp();
    let base = [
        "montecarlo",
        "f111",
        "--spread",
        SPREAD,
        "--n",
        "24",
        "--seed",
        "11",
        "--size",
        "640x400",
    ];
    let csv = d.path().join("w.csv");
    let mut a = base.to_vec();
    a.extend(["--csv", csv.to_str().unwrap(), "--json"]);
    let one = run_env(&a, &[("RAYON_NUM_THREADS", "1")]);
    assert!(one.status.success(), "{}", stderr(&one));
    let csv1 = read(&csv);
    let two = run_env(&a, &[("RAYON_NUM_THREADS", "2")]);
    assert_eq!(one.stdout, two.stdout);
    assert_eq!(csv1, read(&csv));
    let parts = shards(&base, 3, d.path());
    for (ext, reference) in [("csv", csv1.clone()), ("json", one.stdout.clone())] {
        let out = d.path().join(format!("m.{ext}"));
        let o = merge(&parts, &out);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(read(&out) == reference, "merged .{ext} differs");
    }
    // The summary is the statistics of the CSV's rows.
    let v: serde_json::Value = serde_json::from_slice(&one.stdout).unwrap();
    let text = String::from_utf8(csv1).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 24);
    let ls: Vec<f64> = rows
        .iter()
        .map(|r| r[col("line_stretch_s")].parse().unwrap())
        .collect();
    let mean = ls.iter().sum::<f64>() / 24.0;
    assert!((v["figures"]["line_stretch_s"]["mean"].as_f64().unwrap() - mean).abs() < 1e-12);
    let sails = rows
        .iter()
        .filter(|r| r[col("line_sail")] == "true")
        .count();
    assert_eq!(v["line_sail"]["k"].as_u64(), Some(sails as u64));
    // Every drawn input lies in its entry's range: pilot factor 0.55 to 1.45, ejection
    // 40 to 60 ft/s, and the inputs vary from sample to sample.
    let pilot: Vec<f64> = rows
        .iter()
        .map(|r| r[col("pilot.cds_scale")].parse().unwrap())
        .collect();
    assert!(pilot.iter().all(|p| (0.55..=1.45).contains(p)), "{pilot:?}");
    let ej: Vec<f64> = rows
        .iter()
        .map(|r| r[col("bag.ejection_speed_ft_s")].parse().unwrap())
        .collect();
    assert!(ej.iter().all(|e| (40.0..=60.0).contains(e)));
    assert!(ej.windows(2).all(|w| w[0] != w[1]));
    // A drawn sample reruns to its row: sample 5 by hand.
    let r = &rows[5];
    let f111 = linesail::case::builtin("f111").unwrap();
    let names = [
        "canopy.weight_lb",
        "canopy.bag_friction_lb",
        "bag.ejection_speed_ft_s",
        "pilot.cds_scale",
        "lines.weight_lb_per_ft",
    ];
    let c = linesail::case::with_overrides(&f111, names.iter().map(|n| (*n, r[col(n)]))).unwrap();
    let s = linesail::run(&c).unwrap().summary;
    assert_eq!(
        r[col("line_stretch_s")].parse::<f64>().ok(),
        s.line_stretch_s
    );
    // A different seed draws different samples.
    let mut b = base.to_vec();
    b.extend(["--seed", "12", "--json"]);
    let other = linesail(&b);
    assert_ne!(other.stdout, one.stdout);
}

/// The rounding probe (docs/validation/rounding.md): each sample's time step moved by at most 1e-12 of itself.
#[test]
fn the_rounding_probe_moves_only_the_rounding() {
    let d = tmp();
    let probe = |case: &str, sets: &[&str]| {
        let csv = d.path().join(format!("{case}.csv"));
        let mut args = vec![
            "montecarlo",
            case,
            "--spread",
            "cases/rounding_probe.ron",
            "--n",
            "16",
            "--seed",
            "1",
            "--csv",
            csv.to_str().unwrap(),
            "--json",
        ];
        for set in sets {
            args.extend(["--set", set]);
        }
        let o = linesail(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = String::from_utf8(read(&csv)).unwrap();
        let header: Vec<String> = text
            .lines()
            .next()
            .unwrap()
            .split(',')
            .map(String::from)
            .collect();
        let col = |name: &str| header.iter().position(|h| h == name).unwrap();
        let courant: Vec<f64> = text
            .lines()
            .skip(1)
            .map(|l| {
                l.split(',')
                    .nth(col("solver.courant"))
                    .unwrap()
                    .parse()
                    .unwrap()
            })
            .collect();
        (
            serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap(),
            courant,
        )
    };
    let (ground, courant) = probe("ground", &[]);
    // Every sample's step differs, by at most 1e-12 of the case's courant 0.25.
    assert_eq!(courant.len(), 16);
    assert!(
        courant
            .iter()
            .all(|c| (c / 0.25 - 1.0).abs() <= 1.0000001e-12),
        "{courant:?}"
    );
    assert!(courant.windows(2).all(|w| w[0] != w[1]));
    assert!(courant.iter().any(|&c| c != 0.25));
    // The ground test does not sail and takes one path: its times do not move.
    let sd = |v: &serde_json::Value, k: &str| {
        v["figures"][k]["sd"].as_f64().unwrap() / v["figures"][k]["mean"].as_f64().unwrap()
    };
    assert!(sd(&ground, "line_stretch_s") < 1e-9, "{ground}");
    assert!(sd(&ground, "canopy_stretch_s") < 1e-9);
    // The sailing F-111 with MODEL.md's point bag passes its tie breaks at other steps: its
    // peak riser tension spreads by percent (the body bag calms it at these nodes:
    // docs/validation/rounding.md).
    let (f111, _) = probe("f111", &["bag.model=point"]);
    assert!(sd(&f111, "peak_riser_tension_lb") > 0.02, "{f111}");
    assert!(sd(&f111, "line_stretch_s") < 0.01);
}

#[test]
fn the_histograms_draw() {
    let d = tmp();
    let png = d.path().join("h.png");
    let o = linesail(&[
        "montecarlo",
        "f111",
        "--spread",
        SPREAD,
        "--n",
        "12",
        "--png",
        png.to_str().unwrap(),
        "--size",
        "900x600",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = common::png_of_size(&png, (900, 600));
    // Bars in the histogram blue.
    let bars = img
        .pixels()
        .filter(|p| p[0] == 30 && p[1] == 70 && p[2] == 170)
        .count();
    assert!(bars > 100, "{bars} bar pixels");
    assert!(stdout(&o).contains("line sail in"), "{}", stdout(&o));
}

#[test]
fn bad_study_input_is_refused_and_writes_nothing() {
    let d = tmp();
    let csv = d.path().join("x.csv");
    let c = csv.to_str().unwrap();
    for (x, needle) in [
        (
            "flight.aoa_deg=0:40:0",
            "--x flight.aoa_deg=0:40:0: N must be from 1 to 1000",
        ),
        ("flight.aoa_deg=0:40:1001", "N must be from 1 to 1000"),
        ("flight.aoa_deg=40:0:5", "LO < HI"),
        ("flight.aoa_deg=0:0:5", "LO < HI"),
        ("flight.aoa=0:40:5", "unknown field path `flight.aoa`"),
        ("lines.nodes=10:20:3", "not a real-valued field"),
        ("flight.aoa_deg=0:200:3", "between -180 and 180"),
    ] {
        refused(&["map", "f111", "--x", x, "--y", Y, "--csv", c], needle);
    }
    refused(
        &[
            "map", "f111", "--x", X, "--y", Y, "--metric", "nope", "--csv", c,
        ],
        "--metric nope: no such figure",
    );
    refused(
        &["map", "f111", "--x", X, "--y", X, "--csv", c],
        "two different fields",
    );
    refused(
        &[
            "map", "f111", "--x", X, "--y", Y, "--shard", "4/4", "--part", c,
        ],
        "--shard 4/4: shard index 4 must be below the count 4",
    );
    refused(
        &[
            "map", "f111", "--x", X, "--y", Y, "--shard", "1/4", "--part", c, "--csv", c,
        ],
        "merge the parts",
    );
    refused(
        &["montecarlo", "f111", "--spread", SPREAD, "--n", "0"],
        "--n must be from 1",
    );
    // A bad spread file: its file, line and column, and what is allowed.
    let spread = d.path().join("bad.ron");
    std::fs::write(
        &spread,
        "Spread(inputs: [\n  (path: \"canopy.weight_lb\", dist: Normal(sd: -2.0)),\n])\n",
    )
    .unwrap();
    refused(
        &[
            "montecarlo",
            "f111",
            "--spread",
            spread.to_str().unwrap(),
            "--csv",
            c,
        ],
        &format!(
            "{}:2:10: inputs[0] (canopy.weight_lb): sd must be finite and >= 0",
            spread.display()
        ),
    );
    std::fs::write(
        &spread,
        "Spread(inputs: [\n  (path: \"canopy.weight_lb\", dist: Normal(sd: 25.0)),\n])\n",
    )
    .unwrap();
    refused(
        &[
            "montecarlo",
            "f111",
            "--spread",
            spread.to_str().unwrap(),
            "--csv",
            c,
        ],
        "add a truncation",
    );
    std::fs::write(&spread, "Spread(inputs: [\n  (path: \"canopy.weight_lb\", dist: Uniform(lo: 0.0, hi: 300.0)),\n])\n").unwrap();
    refused(
        &[
            "montecarlo",
            "f111",
            "--spread",
            spread.to_str().unwrap(),
            "--csv",
            c,
        ],
        "lower end 0 leaves the field's allowed range",
    );
    std::fs::write(
        &spread,
        "Spread(inputs: [\n  (path: \"canopy.weight_lb\", dist: Uniform(lo: 0.0 hi: 300.0)),\n])\n",
    )
    .unwrap();
    refused(
        &[
            "montecarlo",
            "f111",
            "--spread",
            spread.to_str().unwrap(),
            "--csv",
            c,
        ],
        &format!("{}:2:", spread.display()),
    );
    assert!(!csv.exists(), "a refused study wrote its output");
    // Merge: not a part file, a bad extension.
    std::fs::write(&spread, "{}").unwrap();
    refused(
        &["merge", spread.to_str().unwrap(), "--out", c],
        "not a linesail part file",
    );
    refused(
        &["merge", spread.to_str().unwrap(), "--out", "x.txt"],
        "must be .json, .csv or .png",
    );
    assert!(!csv.exists());
}

/// Writes an executable script.
fn script(path: &Path, text: &str) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::write(path, text).unwrap();
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn the_slurm_example_shards_and_merges_as_a_job_array() {
    // A fake cluster: `linesail` on PATH, and an `sbatch` that records what it was given.
    let d = tmp();
    let bin = d.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_linesail"), bin.join("linesail")).unwrap();
    let log = d.path().join("sbatch.log");
    script(
        &bin.join("sbatch"),
        &format!(
            "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > {}\n",
            log.display()
        ),
    );
    let out = d.path().join("out");
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap());
    for id in 1..=4 {
        let o = Command::new("bash")
            .arg("examples/slurm_map.sh")
            .envs([
                ("PATH", path.as_str()),
                ("OUT", out.to_str().unwrap()),
                ("X", X),
                ("Y", Y),
                ("SLURM_ARRAY_JOB_ID", "77"),
                ("SLURM_ARRAY_TASK_ID", &id.to_string()),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_MAX", "4"),
                ("SLURM_CPUS_PER_TASK", "1"),
            ])
            .output()
            .unwrap();
        assert!(o.status.success(), "task {id}: {}", stderr(&o));
    }
    // The last task submitted the merge after the array; run what it submitted.
    let args = std::fs::read_to_string(&log).unwrap();
    let args: Vec<&str> = args.lines().collect();
    assert!(args.contains(&"--dependency=afterok:77"), "{args:?}");
    let wrap = args[args.iter().position(|a| *a == "--wrap").unwrap() + 1];
    let o = Command::new("sh")
        .args(["-c", wrap])
        .env("PATH", &path)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let whole = d.path().join("whole.csv");
    let o = linesail(&[
        "map",
        "f111",
        "--x",
        X,
        "--y",
        Y,
        "--csv",
        whole.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(read(&out.join("map.csv")), read(&whole));
    assert!(read(&out.join("map.png")).starts_with(b"\x89PNG"));
}

#[test]
fn the_kubernetes_example_runs_its_index() {
    // The container's arguments, as the YAML gives them, for one index of the Indexed Job,
    // with $(JOB_COMPLETION_INDEX) expanded as Kubernetes expands it (the image has no
    // shell: the command is the program, `/linesail`, as Containerfile puts it).
    let yaml = std::fs::read_to_string("examples/k8s_map_job.yaml").unwrap();
    let lines: Vec<&str> = yaml.lines().collect();
    assert!(
        lines
            .iter()
            .any(|l| l.trim() == r#"command: ["/linesail"]"#),
        "the Job runs the image's /linesail"
    );
    let start = lines.iter().position(|l| l.trim() == "args:").unwrap() + 1;
    let end = start
        + lines[start..]
            .iter()
            .position(|l| l.trim().starts_with("resources:"))
            .unwrap();
    let args: Vec<String> = lines[start..end]
        .iter()
        .map(|l| {
            l.trim()
                .strip_prefix("- ")
                .unwrap()
                .trim_matches('"')
                .to_string()
        })
        .collect();
    let completions: usize = yaml
        .lines()
        .find_map(|l| l.trim().strip_prefix("completions:"))
        .and_then(|v| v.split('#').next())
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    let joined = args.join(" ");
    assert!(
        joined.contains(&format!("--shards {completions}")),
        "{joined}"
    );
    let d = tmp();
    let args: Vec<String> = args
        .iter()
        .map(|a| {
            a.replace("$(JOB_COMPLETION_INDEX)", "5")
                .replace("/out/", &format!("{}/", d.path().display()))
        })
        .collect();
    let o = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(&args)
        .env("JOB_COMPLETION_INDEX", "5")
        .output()
        .unwrap();
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let part: serde_json::Value =
        serde_json::from_slice(&read(&d.path().join("part_5.json"))).unwrap();
    assert_eq!(
        part["shard"],
        serde_json::json!({"index": 5, "count": completions})
    );
    let total = part["total"].as_u64().unwrap() as usize;
    assert_eq!(total, 81 * 61);
    let items = part["items"].as_array().unwrap();
    assert_eq!(items.len(), (total - 5).div_ceil(completions));
    assert!(items
        .iter()
        .all(|i| i[0].as_u64().unwrap() as usize % completions == 5));
}
