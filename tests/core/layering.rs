//! No two modules of a crate import each other (ARCHITECTURE.md, "The layers"): within
//! `linesail`, `linesail-case`, `linesail-core` and `linesail-study`, every path a module
//! names (`use crate::...`, `super::...`, or inline) is resolved to the module that holds
//! it, and no pair of modules, neither inside the other, names each other. A module may
//! use its parent's items, and a parent its children's. The crates themselves run one way
//! by their manifests.

use regex::Regex;
use std::collections::{BTreeSet, HashMap, HashSet};
use std::path::Path;

/// Each crate's source folder.
const CRATES: &[&str] = &[
    "src",
    "crates/linesail-case/src",
    "crates/linesail-core/src",
    "crates/linesail-study/src",
];

/// The module path of a source file, from its crate's folder: `view/scene.rs` is
/// `view::scene`, `app/mod.rs` is `app`.
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

#[test]
fn no_two_modules_import_each_other() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = Regex::new(r"\b(crate|super|self)((?:::\w+)+)").unwrap();
    let mut checked = 0;
    for krate in CRATES {
        let dir = root.join(krate);
        let mut sources: HashMap<Vec<String>, String> = HashMap::new();
        for e in walkdir::WalkDir::new(&dir)
            .into_iter()
            .filter_map(Result::ok)
        {
            if e.path().extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(e.path()).unwrap();
                // The code, without its unit tests and its comments.
                let code: String = text
                    .split("#[cfg(test)]")
                    .next()
                    .unwrap()
                    .lines()
                    .filter(|l| !l.trim_start().starts_with("//"))
                    .collect::<Vec<_>>()
                    .join("\n");
                let rel = e.path().strip_prefix(&dir).unwrap();
                if rel.ends_with("tests.rs") {
                    continue;
                }
                sources.insert(module_of(rel), code);
            }
        }
        let modules: HashSet<Vec<String>> = sources.keys().cloned().collect();
        // The module that holds a path: its longest prefix that is a module.
        let holder = |mut p: Vec<String>| {
            while !p.is_empty() && !modules.contains(&p) {
                p.pop();
            }
            p
        };
        let mut uses: HashMap<Vec<String>, BTreeSet<Vec<String>>> = HashMap::new();
        for (module, code) in &sources {
            for c in path.captures_iter(code) {
                let rest: Vec<String> = c[2]
                    .trim_start_matches("::")
                    .split("::")
                    .map(str::to_string)
                    .collect();
                let mut target = match &c[1] {
                    "crate" => Vec::new(),
                    _ => module.clone(),
                };
                let mut rest = rest.as_slice();
                if &c[1] == "super" {
                    target.pop();
                    while rest.first().is_some_and(|s| s == "super") {
                        target.pop();
                        rest = &rest[1..];
                    }
                }
                target.extend(rest.iter().cloned());
                let held = holder(target);
                let related = held.starts_with(module) || module.starts_with(&held);
                if !related {
                    uses.entry(module.clone()).or_default().insert(held);
                }
            }
        }
        let mut both = Vec::new();
        for (a, targets) in &uses {
            for b in targets {
                checked += 1;
                if a < b && uses.get(b).is_some_and(|t| t.contains(a)) {
                    both.push(format!("{krate}: {} and {}", a.join("::"), b.join("::")));
                }
            }
        }
        assert!(
            both.is_empty(),
            "modules that import each other:\n{}",
            both.join("\n")
        );
    }
    assert!(checked > 100, "{checked} imports between modules");
}
