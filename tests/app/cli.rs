//! The `linesail` command line, run as a program.

use crate::common;

use common::{json, linesail, refused, stderr, stdout};
use std::path::Path;

#[test]
fn cases_lists_the_builtin_cases() {
    let o = linesail(&["cases"]);
    assert!(o.status.success());
    for name in [
        "f111",
        "f111_paper",
        "f111_pilot_x4",
        "f111_pilot_x4_paper",
        "mach124",
        "ground",
    ] {
        assert!(stdout(&o).lines().any(|l| l.starts_with(name)), "{name}");
    }
}

#[test]
fn run_json_has_the_summary_fields() {
    let o = linesail(&["run", "ground", "--json", "--set", "ties.strength_lb=0"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "line_stretch_s",
        "canopy_stretch_s",
        "peak_riser_tension_lb",
        "max_bow",
        "max_overshoot_ft",
        "bag_speed_at_line_stretch_ft_s",
        "bag_speed_at_canopy_stretch_ft_s",
        "dt_s",
        "steps",
        "events",
    ] {
        assert!(v.get(key).is_some(), "{key} missing");
    }
    assert_eq!(v["case"], "Ground ejection test");
    assert!(v["line_stretch_s"].as_f64().unwrap() > 0.1);
    assert!(v["events"].as_array().unwrap().len() >= 50);
}

#[test]
fn run_prints_a_readable_table() {
    let o = linesail(&["run", "ground", "--events"]);
    assert!(o.status.success());
    let out = stdout(&o);
    assert!(out.contains("line stretch") && out.contains("canopy stretch"));
    assert!(out.contains("LINE STRETCH"));
}

#[test]
fn run_writes_a_whole_csv() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ground.csv");
    let o = linesail(&["run", "ground", "--csv", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "t_s");
    assert!(header.contains(&"n50_y_ft"));
    let rows: Vec<&str> = lines.collect();
    assert!(rows.len() > 170, "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
    // Nothing but the CSV is left in the folder.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn a_failed_run_leaves_no_csv_and_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    let o = linesail(&[
        "run",
        "f111",
        "--set",
        "forebody.weight_lb=1e-300",
        "--set",
        "forebody.cds_ft2=1e6",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("non-finite"), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    refused(&["run", "no_such_case"], "no built-in case of that name");
    refused(&["run", "f111", "--set", "flight.aoa=3"], "flight.aoa_deg");
    refused(
        &["run", "f111", "--set", "lines.nodes=0"],
        "lines.nodes: must be",
    );
    refused(&["run", "f111", "--set", "nonsense"], "PATH=VALUE");
    refused(
        &["run", "f111", "--csv", "/no/such/folder/x.csv"],
        "/no/such/folder",
    );
}

#[test]
fn a_bad_case_file_names_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.ron");
    std::fs::write(&path, "Case(\n  flight: (mach: 1.2,\n  aoa_deg: [),\n)").unwrap();
    let o = linesail(&["run", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let want = format!("{}:3:", path.display());
    assert!(stderr(&o).contains(&want), "{}", stderr(&o));

    std::fs::write(&path, "Case(lines: (count: 0))").unwrap();
    let o = linesail(&["run", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let want = format!("{}: lines.count", path.display());
    assert!(stderr(&o).contains(&want), "{}", stderr(&o));
}

#[test]
fn case_prints_ron_that_loads_back_the_same() {
    let o = linesail(&["case", "f111", "--ron", "--set", "flight.aoa_deg=7"]);
    assert!(o.status.success());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f111.ron");
    std::fs::write(&path, &o.stdout).unwrap();
    let a = linesail(&["case", path.to_str().unwrap()]);
    let b = linesail(&["case", "f111", "--set", "flight.aoa_deg=7"]);
    assert!(a.status.success() && b.status.success());
    assert_eq!(stdout(&a), stdout(&b));
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(v["flight"]["aoa_deg"], 7.0);
}

#[test]
fn converge_runs_the_levels_with_the_step_following_the_segments() {
    let v = json(&[
        "converge",
        "ground",
        "--levels",
        "3",
        "--compare",
        "aero.node_load=paper",
        "--json",
    ]);
    let variants = v["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 2);
    assert_eq!(variants[1]["variant"], "aero.node_load=paper");
    let levels = variants[0]["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 3);
    let dt0 = levels[0]["dt_s"].as_f64().unwrap();
    for (i, l) in levels.iter().enumerate() {
        let f = 1u64 << i;
        assert_eq!(l["factor"], f);
        assert_eq!(l["line_nodes"], 30 * f);
        assert_eq!(l["canopy_nodes"], 20 * f);
        let dt = l["dt_s"].as_f64().unwrap();
        assert!((dt - dt0 / f as f64).abs() < 1e-12 * dt0, "{dt} at {f}x");
    }
    // The ground test converges: line stretch moves by well under 1 % between the finest
    // two, and the analysis says so.
    let a = &variants[0]["analysis"]["line_stretch_s"];
    assert!(a["finest_change"].as_f64().unwrap().abs() < 0.01, "{a}");
    let text = linesail(&["converge", "ground", "--levels", "3"]);
    assert!(text.status.success());
    for needle in [
        "1x",
        "2x",
        "4x",
        "finest chg",
        "order",
        "limit",
        "line stretch (s)",
    ] {
        assert!(
            stdout(&text).contains(needle),
            "{needle}: {}",
            stdout(&text)
        );
    }
}

/// The (line nodes, canopy nodes, dt) of each level of a converge study's first variant.
fn level_shapes(v: &serde_json::Value) -> Vec<(u64, u64, f64)> {
    v["variants"][0]["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                l["line_nodes"].as_u64().unwrap(),
                l["canopy_nodes"].as_u64().unwrap(),
                l["dt_s"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn converge_refines_the_step_alone_and_the_continuous_payout_is_converged_in_it() {
    let v = json(&[
        "converge",
        "f111",
        "--set",
        "bag.payout=continuous",
        "--levels",
        "3",
        "--refine",
        "time",
        "--json",
    ]);
    assert_eq!(v["refine"], "time");
    let shapes = level_shapes(&v);
    let dt0 = shapes[0].2;
    for (i, &(l, c, dt)) in shapes.iter().enumerate() {
        assert_eq!((l, c), (30, 20), "the nodes stay");
        assert!(
            (dt * f64::from(1u32 << i) / dt0 - 1.0).abs() < 1e-12,
            "{dt}"
        );
    }
    // Line stretch within 1 % from dt0 to dt0/4 (docs/validation/timestep.md).
    let ls: Vec<f64> = v["variants"][0]["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["line_stretch_s"].as_f64().unwrap())
        .collect();
    for x in &ls[1..] {
        assert!((x / ls[0] - 1.0).abs() < 0.01, "{ls:?}");
    }
    let text = linesail(&["converge", "ground", "--levels", "2", "--refine", "time"]);
    assert!(stdout(&text).contains("(time: the step halved at each level"));
}

#[test]
fn converge_refines_the_nodes_alone_at_the_finest_step() {
    let args = |refine: &'static str| {
        [
            "converge", "ground", "--levels", "3", "--refine", refine, "--json",
        ]
    };
    let (space, both) = (json(&args("space")), json(&args("both")));
    assert_eq!(space["refine"], "space");
    assert_eq!(both["refine"], "both");
    let (s, b) = (level_shapes(&space), level_shapes(&both));
    let nodes = |x: &[(u64, u64, f64)]| x.iter().map(|t| (t.0, t.1)).collect::<Vec<_>>();
    assert_eq!(nodes(&s), nodes(&b));
    assert!(s.iter().all(|t| t.2 == b[2].2), "{s:?} against {b:?}");
}

#[test]
fn run_check_gives_the_change_at_twice_the_nodes_and_at_half_the_step() {
    let v = json(&["run", "f111", "--check", "--json"]);
    let rows = v["resolution"].as_array().unwrap();
    let row = rows
        .iter()
        .find(|r| r["figure"] == "line_stretch_s")
        .unwrap();
    let nodes = json(&[
        "run",
        "f111",
        "--set",
        "lines.nodes=60",
        "--set",
        "canopy.nodes=40",
        "--json",
    ]);
    assert_eq!(row["value"], v["line_stretch_s"]);
    assert_eq!(row["nodes"], nodes["line_stretch_s"]);
    let dt = v["dt_s"].as_f64().unwrap() / 2.0;
    let step = json(&[
        "run",
        "f111",
        "--set",
        &format!("solver.dt_s={dt}"),
        "--json",
    ]);
    assert_eq!(row["step"], step["line_stretch_s"]);
    let (a, n, h) = (
        row["value"].as_f64().unwrap(),
        row["nodes"].as_f64().unwrap(),
        row["step"].as_f64().unwrap(),
    );
    assert!((row["nodes_change"].as_f64().unwrap() - (n - a) / a).abs() < 1e-12);
    assert!((row["step_change"].as_f64().unwrap() - (h - a) / a).abs() < 1e-12);
    let flagged = (n / a - 1.0).abs() > 0.05 || (h / a - 1.0).abs() > 0.05;
    assert_eq!(row["flagged"], flagged);
    let text = stdout(&linesail(&["run", "ground", "--check"]));
    assert!(
        text.contains("resolution check: change at 2x nodes"),
        "{text}"
    );
    assert!(text.contains("dt/2"), "{text}");
}

#[test]
fn converge_and_fit_refuse_bad_arguments() {
    refused(
        &["converge", "ground", "--refine", "nodes"],
        "use one of space, time, both",
    );
    refused(&["converge", "ground", "--levels", "0"], "--levels");
    refused(&["converge", "ground", "--levels", "7"], "1 to 6");
    refused(
        &["converge", "ground", "--compare", "aero.node_load=bent"],
        "aero.node_load",
    );
    let fit = |vary: &str, target: &str, needle: &str| {
        refused(
            &["fit", "ground", "--vary", vary, "--target", target],
            needle,
        )
    };
    fit(
        "bag.ejection_speed_ft_s=190:150",
        "line_stretch_s=0.1",
        "LO < HI",
    );
    fit(
        "bag.ejection_speed_ft_s=150:150",
        "line_stretch_s=0.1",
        "LO < HI",
    );
    fit(
        "bag.ejection_speed_ft_s=a:150",
        "line_stretch_s=0.1",
        "bad LO",
    );
    fit(
        "bag.ejection_speed_ft_s=150:190",
        "line_stretch=0.1",
        "no such figure",
    );
    fit(
        "bag.ejection_speed_ft_s=150:190",
        "line_stretch=0.1",
        "line_stretch_s",
    );
    fit(
        "bag.ejection_speed_ft_s=150:190",
        "line_stretch_s=0.1+--0.01",
        ">= 0",
    );
    fit(
        "bag.ejection_speed_ft_s=-10:190",
        "line_stretch_s=0.1",
        "bag.ejection_speed_ft_s",
    );
    fit(
        "bag.no_such=1:2",
        "line_stretch_s=0.1",
        "unknown field path",
    );
}

#[test]
fn fit_finds_the_ejection_speed_of_a_ground_test_line_stretch() {
    // Ground test: line stretch falls as the ejection speed rises (sweep_runs_each_value).
    // Aim at the line stretch of 170 ft/s and the fit must find 170 ft/s again.
    let at = |v: &str| {
        let o = linesail(&[
            "run",
            "ground",
            "--json",
            "--set",
            &format!("bag.ejection_speed_ft_s={v}"),
        ]);
        let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        s["line_stretch_s"].as_f64().unwrap()
    };
    let target = format!("line_stretch_s={}+-0.0005", at("170"));
    let fit = [
        "fit",
        "ground",
        "--vary",
        "bag.ejection_speed_ft_s=150:190",
        "--target",
        &target,
        "--grid",
        "5",
    ];
    let v = json(&[&fit[..], &["--rounds", "5", "--json"]].concat());
    let ranges = v["ranges"].as_array().unwrap();
    assert_eq!(ranges.len(), 1, "{v}");
    let (a, b) = (
        ranges[0][0].as_f64().unwrap(),
        ranges[0][1].as_f64().unwrap(),
    );
    assert!(a <= 170.0 && b >= 170.0 && b - a < 10.0, "{a}..{b}");
    assert_eq!(v["best"][0].as_f64().unwrap(), 170.0);
    let text = linesail(&fit);
    assert!(
        stdout(&text).contains("in the band: bag.ejection_speed_ft_s from"),
        "{}",
        stdout(&text)
    );
}

#[test]
fn sweep_runs_each_value() {
    let o = linesail(&[
        "sweep",
        "ground",
        "--vary",
        "bag.ejection_speed_ft_s=150:190:3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ls: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["line_stretch_s"].as_f64().unwrap())
        .collect();
    assert_eq!(ls.len(), 3);
    // Faster ejection, earlier line stretch.
    assert!(ls[0] > ls[1] && ls[1] > ls[2], "{ls:?}");
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "cases",
        "case",
        "run",
        "converge",
        "fit",
        "sweep",
        "render",
        "map",
        "montecarlo",
        "merge",
        "link",
    ] {
        let o = linesail(&[sub, "--help"]);
        assert!(o.status.success(), "{sub}");
        assert!(stdout(&o).contains("Usage"), "{sub}");
    }
    assert!(Path::new(env!("CARGO_BIN_EXE_linesail")).exists());
}

#[test]
fn a_runaway_run_exits_1_naming_the_node_its_speed_and_the_step() {
    let o = linesail(&[
        "run",
        "f111",
        "--set",
        "lines.nodes=120",
        "--set",
        "canopy.nodes=80",
        "--set",
        "lines.bending_stiffness_lb_ft2=3000",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    for part in [
        "runaway",
        "node",
        "ft/s relative to the forebody",
        "t = ",
        "time step 5.194e-6 s",
    ] {
        assert!(e.contains(part), "{part}: {e}");
    }
}

#[test]
fn the_csv_and_json_carry_the_resolution_diagnostics() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f111.csv");
    let o = linesail(&["run", "f111", "--json", "--csv", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let shape = &v["shape_at_line_stretch"];
    for key in [
        "tortuosity",
        "zigzag_rms_deg",
        "zigzag_max_deg",
        "slack_fraction",
    ] {
        assert!(shape[key].as_f64().is_some(), "{key}: {shape}");
    }
    assert!(shape["tortuosity"].as_f64().unwrap() > 1.0);
    assert_eq!(v["line_sail_threshold_ft"].as_f64().unwrap(), 50.0 / 30.0);
    assert!(
        v["max_relative_speed_ft_s"].as_f64().unwrap() < v["runaway_bound_ft_s"].as_f64().unwrap()
    );
    let csv = std::fs::read_to_string(&path).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let t = col("tortuosity");
    // At the line-stretch sample the CSV row holds the summary's shape.
    let ls = v["line_stretch_s"].as_f64().unwrap();
    let row = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .find(|r| r[0].parse::<f64>().unwrap() == ls)
        .expect("a row at line stretch");
    assert_eq!(
        row[t].parse::<f64>().unwrap(),
        shape["tortuosity"].as_f64().unwrap()
    );
    for name in ["zigzag_rms_deg", "zigzag_max_deg", "slack_fraction"] {
        col(name);
    }
}

#[cfg(unix)]
#[test]
fn output_into_a_closed_pipe_ends_quietly() {
    // `linesail converge ... | head -1`: the reader goes away while the table is printed.
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(["sweep", "ground", "--vary", "ties.strength_lb=0:100:40"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // closes the read end before anything is written
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.status.success(), "a closed pipe is not a success");
}

#[test]
fn a_link_carries_the_case_and_its_overrides() {
    let o = linesail(&[
        "link",
        "f111",
        "--set",
        "flight.aoa_deg=12",
        "--url",
        "https://example.org/linesail/#old",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let url = stdout(&o).trim().to_string();
    let payload = url
        .strip_prefix("https://example.org/linesail/#case=")
        .unwrap_or_else(|| panic!("{url}"));
    let c = linesail::case::link::decode(payload).unwrap();
    let want = linesail::case::with_overrides(
        &linesail::case::builtin("f111").unwrap(),
        [("flight.aoa_deg", "12")],
    )
    .unwrap();
    assert_eq!(c, want);
}

#[test]
fn bad_body_bag_input_exits_2_by_field_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let csv = csv.to_str().unwrap();
    let run = |set: &'static str| ["run", "f111", "--set", set, "--csv", csv];
    // An unknown model lists the allowed ones.
    refused(&run("bag.model=sack"), "point");
    refused(&run("bag.model=sack"), "body");
    refused(&run("pilot.after_canopy_stretch=gone"), "attached");
    for (set, field) in [
        ("pilot.bridle_length_ft=-1", "pilot.bridle_length_ft"),
        ("pilot.bridle_strength_lb=NaN", "pilot.bridle_strength_lb"),
        ("bag.lip_friction=-0.2", "bag.lip_friction"),
        ("pilot.fill_time_s=-1", "pilot.fill_time_s"),
        ("bag.weight_lb=0", "bag.weight_lb"),
    ] {
        refused(&run(set), field);
    }
    // With the body on, the pilot must be lighter than the bag it is taken from.
    refused(
        &[
            "run",
            "f111",
            "--set",
            "bag.model=body",
            "--set",
            "pilot.weight_lb=30",
            "--csv",
            csv,
        ],
        "pilot.weight_lb",
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_body_bag_run_prints_its_bridle_s_peak_and_a_point_bag_s_does_not() {
    let o = linesail(&["run", "f111", "--set", "bag.model=body"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("peak bridle tension"), "{}", stdout(&o));
    let v = json(&["run", "f111", "--set", "bag.model=body", "--json"]);
    assert!(v["peak_bridle_tension"]["lb"].as_f64().unwrap() > 0.0);
    let o = linesail(&["run", "f111", "--set", "bag.model=point"]);
    assert!(!stdout(&o).contains("bridle"));
    assert!(json(&["run", "f111", "--set", "bag.model=point", "--json"])
        .get("peak_bridle_tension")
        .is_none());
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stdout_ends_the_command_with_exit_1_and_a_message_not_a_panic() {
    // /dev/full refuses every write with ENOSPC, as a full disk does.
    for args in [
        &["cases"][..],
        &["case", "f111", "--ron"],
        &["run", "ground", "--json"],
        &["run", "ground", "--events"],
        &["sweep", "ground", "--vary", "ties.strength_lb=0:300:2"],
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_linesail"))
            .args(args)
            .stdout(
                std::fs::File::options()
                    .write(true)
                    .open("/dev/full")
                    .unwrap(),
            )
            .output()
            .unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(
            e.contains("writing to standard output: No space left on device"),
            "{args:?}: {e}"
        );
        assert!(!e.contains("panicked"), "{args:?}: {e}");
    }
}
