//! The inputs an adversarial user tried, each refused with exit 2 and a message naming the
//! field (or run), none a panic, an abort or a run without bound (docs/guide/limits.md).
//! The fuzzing harness (tests/fuzz) looks for more.

use crate::common::{self, linesail, refused, stderr};
use std::path::Path;
use std::process::Command;

/// `linesail run f111 --set SET` is refused with `says` in its message.
fn set_refused(set: &str, says: &str) {
    refused(&["run", "f111", "--set", set], says);
}

#[test]
fn set_refuses_what_a_ron_file_refuses_naming_the_field_and_its_range() {
    for v in ["-inf", "Some(inf)", "Some(nan)", "inf", "NaN"] {
        set_refused(
            &format!("solver.dt_s={v}"),
            "solver.dt_s: must be a finite number > 0 and <= 1 s, got",
        );
    }
    for (v, got) in [("-inf", "-inf"), ("nan", "NaN")] {
        set_refused(
            &format!("flight.aoa_deg={v}"),
            &format!("flight.aoa_deg: must be a finite number between -180 and 180 deg, got {got}"),
        );
    }
}

#[test]
fn messages_print_short_numbers_and_blame_the_field_that_was_set() {
    for (set, says) in [
        ("flight.aoa_deg=1e300", "flight.aoa_deg: must be between -180 and 180 deg, got 1e300 deg"),
        ("lines.length_ft=1e300", "lines.length_ft: must be > 0 and <= 10000 ft, got 1e300 ft"),
        ("lines.break_strain=2.3e-308", "lines.break_strain: must be between 0.0001 and 1, got 2.3e-308"),
        ("lines.count=-1", "lines.count=-1: invalid value: integer `-1`, expected u32; must be an integer from 1 to 1000"),
    ] {
        set_refused(set, says);
    }
    // A RON integer error names the field and its range.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("c.ron");
    std::fs::write(&f, "(\n    lines: (\n        count: -1,\n    ),\n)\n").unwrap();
    refused(
        &["run", f.to_str().unwrap()],
        ":3:17: lines.count: Integer is out of bounds; must be an integer from 1 to 1000",
    );
    // Echoed input is cut.
    let long = "9".repeat(100_000);
    let o = linesail(&["run", "f111", "--set", &format!("flight.aoa_deg=x{long}")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).len() < 400, "{}", stderr(&o));
    assert!(stderr(&o).contains("(100001 characters)"), "{}", stderr(&o));
}

#[test]
fn counts_that_would_exhaust_memory_are_refused_before_allocating() {
    for v in ["1e-9", "1e-300", "5e-324"] {
        set_refused(
            &format!("ties.spacing_ft={v}"),
            "ties; at most 10000 are allowed (a spacing >= 0.005 ft)",
        );
    }
    // Through a map axis and a spread file, refused when read.
    refused(
        &[
            "map",
            "f111",
            "--x",
            "ties.spacing_ft=1e-9:1:2",
            "--y",
            "flight.aoa_deg=0:10:2",
        ],
        "ties.spacing_ft: 1e-9 ft along lines.length_ft 50 ft makes 5e10 ties",
    );
    let dir = tempfile::tempdir().unwrap();
    let spread = dir.path().join("s.ron");
    std::fs::write(
        &spread,
        "Spread(inputs: [(path: \"ties.spacing_ft\", dist: Uniform(lo: 1e-9, hi: 2e-9))])",
    )
    .unwrap();
    refused(
        &[
            "montecarlo",
            "f111",
            "--spread",
            spread.to_str().unwrap(),
            "--n",
            "2",
        ],
        "at most 10000 are allowed",
    );
    set_refused(
        "lines.count=4294967295",
        "lines.count: must be an integer from 1 to 1000, got 4294967295",
    );
}

#[test]
fn a_run_estimated_past_a_minute_is_refused_with_its_estimate() {
    set_refused(
        "lines.nodes=5000",
        "solver.allow_long: the run is estimated at 4.1e10 node-steps (8200000 steps of 1.2e-7 s x 5021 nodes, to t_end), at most about 7 min at the reference rate, past the limit of 60 s: pass --long",
    );
    // A step of 1e-9 s: 1e9 steps, whose riser record alone would take 7.6 GiB.
    set_refused(
        "solver.dt_s=1e-9",
        "solver.t_end_s: the run's records would take 7.6 GiB (the riser's record of 1e9 steps takes 7.6 GiB); at most 4.0 GiB",
    );
    // --long lifts the time limit but not the memory one.
    refused(
        &["run", "f111", "--long", "--set", "solver.dt_s=1e-9"],
        "at most 4.0 GiB",
    );
}

#[test]
fn a_long_run_asked_for_stops_cleanly_on_ctrl_c_writing_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("long.csv");
    let child = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args([
            "run",
            "f111",
            "--long",
            "--set",
            "lines.nodes=5000",
            "--csv",
        ])
        .arg(&csv)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(stderr(&o).contains("nothing written"), "{}", stderr(&o));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// An edit of a part file's JSON.
type Edit = Box<dyn Fn(&mut serde_json::Value)>;

/// A one-shard part of a small map, edited by `edit`, merged to `out`.
fn merge_edited(
    dir: &Path,
    edit: impl Fn(&mut serde_json::Value),
    out: &str,
) -> std::process::Output {
    let part = dir.join("p.json");
    if !part.exists() {
        let o = linesail(&common::ground_map(&[
            "--shard",
            "0/1",
            "--part",
            part.to_str().unwrap(),
        ]));
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&part).unwrap()).unwrap();
    edit(&mut v);
    let edited = dir.join("edited.json");
    std::fs::write(&edited, v.to_string()).unwrap();
    let o = linesail(&[
        "merge",
        edited.to_str().unwrap(),
        "--out",
        dir.join(out).to_str().unwrap(),
    ]);
    assert!(!dir.join(out).exists(), "a refused merge wrote {out}");
    o
}

#[test]
fn merge_validates_every_part_in_full_before_it_allocates_or_writes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: Vec<(Edit, &str, &str)> = vec![
        (Box::new(|v| { v["total"] = 0.into(); v["items"] = serde_json::json!([]); }), "out.json", "total must be from 1 to 1000000 items, got 0"),
        (Box::new(|v| v["fingerprint"]["params"]["spec"]["x"]["n"] = 3.into()), "out.json", "the parts hold 4 items, but their parameters make 6 cells"),
        (Box::new(|v| v["fingerprint"]["params"]["spec"]["x"]["n"] = 0.into()), "out.json", "the parts' x axis: N must be from 1 to 1000, got 0"),
        (Box::new(|v| v["shard"]["count"] = 0.into()), "out.json", "shard: the shard count must be at least 1"),
        (Box::new(|v| v["total"] = u64::MAX.into()), "out.json", "total must be from 1 to 1000000 items, got 18446744073709551615"),
        (Box::new(|v| v["total"] = 10_000_000_000u64.into()), "out.json", "got 10000000000"),
        (Box::new(|v| v["fingerprint"]["params"]["size"] = serde_json::json!([0, 0])), "out.png", "the parts' picture size 0x0: each side must be 64 to 8192 px"),
        (Box::new(|v| v["fingerprint"]["params"]["size"] = serde_json::json!([100000, 100000])), "out.png", "size 100000x100000"),
        (Box::new(|v| v["fingerprint"]["case"]["lines"]["nodes"] = 0.into()), "out.json", "the parts' case is not a valid case: lines.nodes: must be an integer from 1 to 5000, got 0"),
        (Box::new(|v| v["fingerprint"]["params"]["spec"]["x"]["path"] = "nope.x".into()), "out.json", "the parts' x axis: unknown field path `nope.x`"),
    ];
    for (edit, out, needle) in cases {
        let o = merge_edited(d, edit, out);
        assert_eq!(o.status.code(), Some(2), "{needle}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{needle}: {}", stderr(&o));
    }
}

#[test]
fn a_picture_without_a_desktop_session_prints_no_wayland_error() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("map.png");
    let o = Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(common::ground_map(&["--png"]))
        .arg(&png)
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("XDG_RUNTIME_DIR"), "{}", stderr(&o));
    assert!(png.exists());
}

#[test]
fn a_killed_write_s_temporary_file_is_removed_by_the_next_write() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    // pid 4294967 is past Linux's largest (2^22): no process runs it.
    let stale = dir.path().join(".linesail-run.csv.4294967.Ab12Cd.part");
    std::fs::write(&stale, "half a file").unwrap();
    let o = linesail(&["run", "ground", "--csv", csv.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stale.exists());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}
