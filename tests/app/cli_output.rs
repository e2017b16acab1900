//! The command line's output as a newcomer reads it: titles that name what ran, suggestions
//! for typos, numbers to their study's precision, tables that fit the terminal, and the
//! refinement study's rows in `run`'s words.

use crate::common;

use common::{json, linesail, refused, stderr, stdout};
use std::process::Command;

#[test]
fn a_summary_names_the_overrides_that_differ_from_the_case() {
    let o = linesail(&["run", "ground", "--set", "flight.aoa_deg=10"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = stdout(&o).lines().next().unwrap().to_string();
    assert_eq!(first, "Ground ejection test [set flight.aoa_deg = 10 deg]");
    // An override that changes nothing, and --long (no figure moves), are not named.
    let o = linesail(&["run", "ground", "--set", "flight.aoa_deg=0", "--long"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().next(), Some("Ground ejection test"));
}

#[test]
fn the_json_carries_the_case_name_and_the_overrides_apart() {
    let v = json(&[
        "run",
        "ground",
        "--json",
        "--set",
        "flight.aoa_deg=10",
        "--set",
        "solver.integrator=euler",
    ]);
    assert_eq!(v["case"], "Ground ejection test");
    assert_eq!(v["overrides"]["flight.aoa_deg"], 10.0);
    assert_eq!(v["overrides"]["solver.integrator"], "euler");
    assert_eq!(v["overrides"].as_object().unwrap().len(), 2);
    // A run as the case gives it has no overrides to carry, and a study carries its own.
    let map = json(&common::ground_map(&[
        "--set",
        "forebody.weight_lb=3000",
        "--json",
    ]));
    assert_eq!(map["case"], "Ground ejection test");
    assert_eq!(map["overrides"]["forebody.weight_lb"], 3000.0);
    let v = json(&["run", "ground", "--json"]);
    assert!(v.get("overrides").is_none());
}

#[test]
fn a_study_title_names_its_axes_as_varied_and_its_overrides() {
    let o = linesail(&[
        "map",
        "ground",
        "--x",
        "flight.aoa_deg=0:10:3",
        "--y",
        "ties.strength_lb=0:300:2",
        "--set",
        "forebody.weight_lb=3000",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = stdout(&o).lines().next().unwrap().to_string();
    assert!(
        first.starts_with(
            "Ground ejection test [flight.aoa_deg varied; ties.strength_lb varied; set forebody.weight_lb = 3000 lb]"
        ),
        "{first}"
    );
}

#[test]
fn a_mistyped_name_gets_the_nearest_one() {
    refused(&["run", "f11"], "did you mean `f111`?");
    refused(
        &["run", "f111", "--set", "flight.aoa=10"],
        "did you mean `flight.aoa_deg`?",
    );
    refused(
        &["run", "f111", "--set", "solver.integrator=eulr"],
        "did you mean `euler`?",
    );
    // clap's own suggestions for a subcommand and an option.
    refused(&["sweeep", "f111"], "a similar subcommand exists: 'sweep'");
    refused(
        &["run", "f111", "--sett", "x=1"],
        "a similar argument exists: '--set'",
    );
}

#[test]
fn an_unknown_path_lists_its_section_not_every_field() {
    let o = linesail(&["run", "f111", "--set", "flight.aoa=10"]);
    let e = stderr(&o);
    assert!(
        e.contains("flight.mach") && e.contains("flight.altitude_ft"),
        "{e}"
    );
    assert!(!e.contains("pilot.cds_scale"), "{e}");
    // A path in no section lists the sections.
    refused(
        &["run", "f111", "--set", "flite.aoa_deg=10"],
        "The sections are",
    );
}

#[test]
fn a_missing_file_is_named_as_missing() {
    refused(&["run", "my.ron"], "my.ron: no such file");
    refused(&["run", "cases/nope/f111.ron"], "no such file");
    let dir = tempfile::tempdir().unwrap();
    refused(&["run", dir.path().to_str().unwrap()], "not a case file");
}

#[test]
fn a_number_with_a_unit_is_told_the_field_s_unit() {
    refused(
        &["run", "f111", "--set", "flight.aoa_deg=20deg"],
        "flight.aoa_deg=20deg: the field takes a number in deg, without the unit: flight.aoa_deg=20",
    );
    refused(
        &["run", "f111", "--set", "flight.mach=1.2M"],
        "takes a bare number: flight.mach=1.2",
    );
}

/// The heading line of a map table (the line after the title).
fn headings(out: &str) -> Vec<String> {
    out.lines()
        .nth(1)
        .unwrap()
        .split('|')
        .nth(1)
        .unwrap()
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

#[test]
fn a_map_prints_its_axes_to_the_grid_step_in_one_format() {
    let o = linesail(&[
        "map",
        "ground",
        "--x",
        "ties.strength_lb=0:1:7",
        "--y",
        "flight.aoa_deg=0:30:2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    // A step of 1/6: three decimals on every heading, none of the twelve-digit values.
    assert_eq!(
        headings(&out),
        ["0.000", "0.167", "0.333", "0.500", "0.667", "0.833", "1.000"],
        "{out}"
    );
    let rows: Vec<&str> = out.lines().skip(2).take(2).collect();
    assert!(rows[0].trim_start().starts_with("30 |"), "{out}");
    assert!(rows[1].trim_start().starts_with("0 |"), "{out}");
}

#[test]
fn a_wide_table_wraps_to_the_terminal_s_width() {
    let run = |columns: Option<&str>| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_linesail"));
        c.args([
            "map",
            "ground",
            "--x",
            "flight.aoa_deg=0:20:21",
            "--y",
            "ties.strength_lb=0:300:2",
        ]);
        match columns {
            Some(w) => c.env("COLUMNS", w),
            None => c.env_remove("COLUMNS"),
        };
        let o = c.output().unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    let wide = run(None);
    let narrow = run(Some("80"));
    // Piped with no width given, one block; at 80 columns, blocks within 80.
    assert!(wide.lines().nth(1).unwrap().len() > 80, "{wide}");
    let table: Vec<&str> = narrow
        .lines()
        .skip(1)
        .take_while(|l| !l.starts_with("smallest"))
        .collect();
    assert!(table.iter().all(|l| l.chars().count() <= 80), "{narrow}");
    assert!(
        table.iter().filter(|l| l.is_empty()).count() >= 1,
        "{narrow}"
    );
    // Every value of the axis is a heading once, whichever the width.
    let heads = |t: &str| {
        t.lines()
            .filter(|l| l.trim_start().starts_with('|'))
            .flat_map(|l| {
                l.split('|')
                    .nth(1)
                    .unwrap()
                    .split_whitespace()
                    .map(str::to_string)
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(heads(&wide).len(), 21, "{wide}");
    assert_eq!(heads(&narrow), heads(&wide), "{narrow}");
}

#[test]
fn cases_lines_up_its_titles() {
    let o = linesail(&["cases"]);
    let out = stdout(&o);
    let starts: Vec<usize> = out
        .lines()
        .map(|l| l.find(|c: char| c.is_ascii_uppercase()).unwrap())
        .collect();
    assert!(starts.windows(2).all(|w| w[0] == w[1]), "{out}");
}

#[test]
fn converge_names_its_rows_as_run_does_and_says_why_a_row_is_empty() {
    let o = linesail(&["converge", "ground", "--levels", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let summary = stdout(&linesail(&["run", "ground"]));
    for row in [
        "line stretch",
        "canopy stretch",
        "raw: snatch at l.s.",
        "raw: smallest margin",
    ] {
        assert!(out.contains(&format!("  {row} (")), "{row}: {out}");
        assert!(summary.contains(&format!("  {row} ")), "{row}: {summary}");
    }
    assert!(!out.contains("line_stretch_s"), "{out}");
    // Three levels ran: no row says there were fewer, and the filtered ones say why they
    // are empty.
    assert!(!out.contains("fewer than 3"), "{out}");
    let filtered: Vec<&str> = out.lines().filter(|l| l.contains("filtered:")).collect();
    assert_eq!(filtered.len(), 4, "{out}");
    assert!(
        filtered
            .iter()
            .all(|l| l.ends_with("not computed: the case does not filter (loads.filter_hz)")),
        "{out}"
    );
}
