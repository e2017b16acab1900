//! Helpers shared by the command-line tests.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the built `linesail` binary.
pub fn linesail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_linesail"))
        .args(args)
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
