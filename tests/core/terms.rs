//! The force terms' table in CONTRIBUTING.md, "Adding a force term", is the declared list
//! (`linesail_core::sim::terms::TERMS`), written from it: `LINESAIL_UPDATE_TERMS=1 cargo
//! test --test core terms::` rewrites it.

use linesail::sim::terms::{Path, TERMS};

const BEGIN: &str = "<!-- force terms: begin (written from sim::terms::TERMS) -->\n";
const END: &str = "<!-- force terms: end -->";

/// The table, a row a term: its name, when it applies, its paths and its source.
fn table() -> String {
    let mut out = String::from("| term | applies when | paths | defined in |\n|---|---|---|---|\n");
    for t in TERMS {
        let paths: Vec<&str> = t
            .paths
            .iter()
            .map(|p| match p {
                Path::Plain => "plain",
                Path::Fused => "fused",
                Path::Packed => "packed",
            })
            .collect();
        out.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            t.name,
            t.when,
            paths.join(", "),
            t.source
        ));
    }
    out
}

#[test]
fn the_contributing_guide_lists_the_declared_force_terms() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("CONTRIBUTING.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let (Some(a), Some(b)) = (text.find(BEGIN), text.find(END)) else {
        panic!("CONTRIBUTING.md has no force terms' table between its markers");
    };
    let written = &text[a + BEGIN.len()..b];
    let want = table();
    if written != want {
        if std::env::var_os("LINESAIL_UPDATE_TERMS").is_some() {
            let new = format!("{}{BEGIN}{want}{}", &text[..a], &text[b..]);
            std::fs::write(&path, new).unwrap();
            return;
        }
        panic!(
            "CONTRIBUTING.md's force terms differ from sim::terms::TERMS; rerun with \
             LINESAIL_UPDATE_TERMS=1:\n{want}"
        );
    }
}
