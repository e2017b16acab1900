//! Each case field's doc comment states its default ("Default 20.", "Default `body`."),
//! and the default is what `Case::default()` holds: a test reads the section structs'
//! doc comments (crates/linesail-case/src/case/mod.rs) and holds each stated default to
//! the value, a number exactly (or, where the default has no short decimal, to the
//! precision it is written with). A field whose doc and default
//! differ, or that states no default, fails here.

use linesail::case::Case;
use regex::Regex;
use serde_json::Value;

/// The fields whose default is a table, stated in words ("MODEL.md's starting table").
const TABLES: &[&str] = &[
    "pilot.cds_ft2_vs_mach",
    "aero.cylinder_cd_vs_mach",
    "aero.cylinder_cd_vs_reynolds",
];

/// Every section field of the case source: (path, its doc comment joined).
fn documented_fields() -> Vec<(String, String)> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates/linesail-case/src/case/mod.rs");
    let src = std::fs::read_to_string(path).unwrap();
    let structs = Regex::new(r"(?s)pub struct (\w+) \{\n(.*?)\n\}").unwrap();
    let field = Regex::new(r"^pub (\w+):\s*(.+),$").unwrap();
    let mut bodies = std::collections::HashMap::new();
    for c in structs.captures_iter(&src) {
        bodies.insert(c[1].to_string(), c[2].to_string());
    }
    // The case's sections: its fields whose type is a struct of the same file.
    let fields_of = |body: &str| -> Vec<(String, String, String)> {
        let mut out = Vec::new();
        let mut doc: Vec<String> = Vec::new();
        for line in body.lines().map(str::trim) {
            if let Some(d) = line.strip_prefix("///") {
                doc.push(d.trim().to_string());
            } else if let Some(f) = field.captures(line) {
                out.push((f[1].to_string(), f[2].to_string(), doc.join(" ")));
                doc.clear();
            }
        }
        out
    };
    let mut out = Vec::new();
    for (section, ty, _) in fields_of(&bodies["Case"]) {
        let Some(body) = bodies.get(&ty) else {
            continue; // name, notes: plain text
        };
        for (name, _, doc) in fields_of(body) {
            out.push((format!("{section}.{name}"), doc));
        }
    }
    out
}

#[test]
fn every_fields_doc_states_the_default_it_has() {
    let defaults = serde_json::to_value(Case::default()).unwrap();
    let stated =
        Regex::new(r"Default:?\s+(`[^`]+`|-?[0-9][0-9.e+-]*|true|false|none|None)").unwrap();
    let fields = documented_fields();
    assert!(fields.len() > 60, "{} fields", fields.len());
    let mut wrong = Vec::new();
    for (path, doc) in &fields {
        let (section, name) = path.split_once('.').unwrap();
        let value = &defaults[section][name];
        assert!(
            !matches!(value, Value::Null) || doc.contains("None") || doc.contains("none"),
            "{path}: not in the case's JSON"
        );
        if TABLES.contains(&path.as_str()) {
            assert!(
                value.as_array().is_some_and(|a| !a.is_empty()),
                "{path}: {value}"
            );
            continue;
        }
        let Some(c) = stated.captures(doc) else {
            wrong.push(format!("{path}: states no default (\"{doc}\")"));
            continue;
        };
        let text = c[1].trim_end_matches('.').trim_matches('`');
        let holds = match (text, value) {
            ("none" | "None", Value::Null) => true,
            ("true", Value::Bool(b)) => *b,
            ("false", Value::Bool(b)) => !*b,
            (t, Value::String(s)) => t == s,
            (t, Value::Number(n)) => match t.parse::<f64>() {
                // Exactly, or to the precision it is written with where the default has
                // no short decimal ("3.333" for 10 / 3).
                Ok(d) => {
                    let v = n.as_f64().unwrap();
                    let decimals = t.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
                    let long = format!("{v}").len() > 8;
                    v == d || (long && (v - d).abs() <= 0.5 * 10f64.powi(-decimals))
                }
                Err(_) => false,
            },
            _ => false,
        };
        if !holds {
            wrong.push(format!(
                "{path}: the doc says {text}, the default is {value}"
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
