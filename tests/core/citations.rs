//! Every file and heading the docs and the code cite exists (CONTRIBUTING.md, "Docs"):
//! - a markdown link's file, and its `#anchor` as a heading of that file (GitHub's slugs);
//! - a citation in prose or in a comment, a page's file name, a comma and a heading in
//!   double quotes, as a heading of that page (or the part of one before its colon);
//! - MODEL.md's sections by number, on docs/model/MODEL.md, the copy of the project's
//!   shared physics contract, which is held equal to it where the shared folder is there.

use pulldown_cmark::{Event, HeadingLevel, Parser, Tag, TagEnd};
use regex::Regex;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Folders that are not the project's own text: builds, installs, copies.
const SKIP: &[&str] = &[
    "target",
    "dist",
    "node_modules",
    ".git",
    ".venv",
    "build",
    "wheels",
    "maturin",
];

/// The project's files of the given extensions, relative to the root.
fn files(exts: &[&str]) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = walkdir::WalkDir::new(root())
        .into_iter()
        .filter_entry(|e| !SKIP.contains(&e.file_name().to_string_lossy().as_ref()))
        .filter_map(Result::ok)
        .filter(|e| e.file_type().is_file())
        .filter(|e| {
            e.path()
                .extension()
                .is_some_and(|x| exts.contains(&x.to_string_lossy().as_ref()))
        })
        .map(|e| e.path().strip_prefix(root()).unwrap().to_path_buf())
        .collect();
    out.sort();
    out
}

/// GitHub's anchor of a heading: lower case, letters, digits, `-` and `_` kept, spaces to
/// `-`, everything else dropped.
fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// A page's headings, as text (code spans without their backticks) and as anchors (a
/// repeated heading's anchor takes -1, -2, ...).
fn headings(text: &str) -> (Vec<String>, Vec<String>) {
    let mut titles = Vec::new();
    let mut current: Option<String> = None;
    for event in Parser::new(text) {
        match event {
            Event::Start(Tag::Heading { .. }) => current = Some(String::new()),
            Event::Text(t) | Event::Code(t) => {
                if let Some(c) = &mut current {
                    c.push_str(&t);
                }
            }
            Event::End(TagEnd::Heading(_)) => titles.extend(current.take()),
            _ => {}
        }
    }
    let mut seen: HashMap<String, usize> = HashMap::new();
    let anchors = titles
        .iter()
        .map(|t| {
            let s = slug(t);
            let n = seen.entry(s.clone()).or_insert(0);
            *n += 1;
            if *n == 1 {
                s
            } else {
                format!("{s}-{}", *n - 1)
            }
        })
        .collect();
    (titles, anchors)
}

/// The markdown links of a page: their targets, relative ones only.
fn links(text: &str) -> Vec<String> {
    Parser::new(text)
        .filter_map(|e| match e {
            Event::Start(Tag::Link { dest_url, .. })
            | Event::Start(Tag::Image { dest_url, .. }) => Some(dest_url.to_string()),
            _ => None,
        })
        .filter(|d| !d.contains("://") && !d.starts_with("mailto:"))
        .collect()
}

/// Where a page cited from `from` as `cited` may be: beside the citing file, from the
/// root, or any page of the project whose path ends so (prose often names a page alone).
fn pages_cited(from: &Path, cited: &str, pages: &[PathBuf]) -> Vec<PathBuf> {
    let beside = from.parent().unwrap_or(Path::new("")).join(cited);
    let mut out: Vec<PathBuf> = [beside, PathBuf::from(cited)]
        .into_iter()
        .filter(|p| root().join(p).is_file())
        .collect();
    if out.is_empty() {
        out.extend(
            pages
                .iter()
                .filter(|p| {
                    p.ends_with(cited) || p.to_string_lossy().ends_with(&format!("/{cited}"))
                })
                .cloned(),
        );
    }
    out
}

#[test]
fn every_link_in_the_docs_reaches_its_file_and_heading() {
    let pages = files(&["md"]);
    assert!(pages.len() > 30, "{} pages", pages.len());
    let mut broken = Vec::new();
    let mut checked = 0;
    for page in &pages {
        let text = std::fs::read_to_string(root().join(page)).unwrap();
        for link in links(&text) {
            let (file, anchor) = match link.split_once('#') {
                Some((f, a)) => (f, Some(a)),
                None => (link.as_str(), None),
            };
            let target = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            checked += 1;
            let path = root().join(&target);
            if !path.exists() {
                broken.push(format!("{}: {link}: no such file", page.display()));
                continue;
            }
            if let Some(anchor) = anchor.filter(|a| !a.is_empty()) {
                if path.extension().is_some_and(|x| x == "md") {
                    let (_, anchors) = headings(&std::fs::read_to_string(&path).unwrap());
                    if !anchors.iter().any(|a| a == anchor) {
                        broken.push(format!("{}: {link}: no such heading", page.display()));
                    }
                }
            }
        }
    }
    assert!(checked > 300, "{checked} links");
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn every_heading_cited_by_name_exists() {
    // A page's name, a comma and a heading in quotes (speed.md's "The web build", in the
    // manner this comment may not use), in the docs, the code's comments and the scripts.
    let cite = Regex::new(r#"([A-Za-z0-9_./-]+\.md)(?:'s)?,?\s+"([^"\n]+)""#).unwrap();
    let pages = files(&["md"]);
    let mut titles: HashMap<PathBuf, Vec<String>> = HashMap::new();
    for p in &pages {
        let (t, _) = headings(&std::fs::read_to_string(root().join(p)).unwrap());
        titles.insert(
            p.clone(),
            t.iter().map(|t| t.trim().to_lowercase()).collect(),
        );
    }
    // A comment's lines run on: joined, a citation broken over two lines reads whole.
    let line_break = Regex::new(r"\n\s*(//[/!]?|#)?\s*").unwrap();
    let mut broken = Vec::new();
    let mut checked = 0;
    for file in files(&["md", "rs", "py", "pyi", "sh", "toml", "mjs", "html"]) {
        let text = std::fs::read_to_string(root().join(&file)).unwrap();
        let joined = line_break.replace_all(&text, " ");
        for c in cite.captures_iter(&joined) {
            let (page, heading) = (&c[1], c[2].trim().to_lowercase());
            let found = pages_cited(&file, page, &pages);
            if found.is_empty() {
                broken.push(format!("{}: {page}: no such page", file.display()));
                continue;
            }
            checked += 1;
            // A heading "Their cause: the chain's odd-even mode" may be cited by the part
            // before its colon.
            let names = |t: &String| t == &heading || t.split(':').next() == Some(&heading);
            if !found
                .iter()
                .any(|p| titles.get(p).is_some_and(|t| t.iter().any(names)))
            {
                broken.push(format!(
                    "{}: {page}, \"{}\": no such heading",
                    file.display(),
                    &c[2]
                ));
            }
        }
    }
    assert!(checked > 50, "{checked} citations");
    assert!(
        broken.is_empty(),
        "broken citations:\n{}",
        broken.join("\n")
    );
}

#[test]
fn model_md_is_the_shared_contract_and_every_section_cited_is_in_it() {
    let copy = std::fs::read_to_string(root().join("docs/model/MODEL.md")).unwrap();
    // The shared folder sits beside the repository where the project is worked on; a
    // clone elsewhere has only the copy.
    if let Ok(shared) = std::fs::read_to_string(root().join("../shared/MODEL.md")) {
        assert!(
            shared == copy,
            "docs/model/MODEL.md differs from ../shared/MODEL.md: copy it over"
        );
    }
    let sections: Vec<u32> = Parser::new(&copy)
        .scan(false, |in_h2, e| {
            Some(match e {
                Event::Start(Tag::Heading {
                    level: HeadingLevel::H2,
                    ..
                }) => {
                    *in_h2 = true;
                    None
                }
                Event::End(TagEnd::Heading(_)) => {
                    *in_h2 = false;
                    None
                }
                Event::Text(t) if *in_h2 => t.split('.').next().and_then(|n| n.parse().ok()),
                _ => None,
            })
        })
        .flatten()
        .collect();
    assert_eq!(sections, (1..=10).collect::<Vec<_>>());
    let cite = Regex::new(r"MODEL\.md(?:'s)?\s+sections?\s+(\d+)").unwrap();
    let mut cited = 0;
    for file in files(&["md", "rs", "py", "pyi", "sh"]) {
        let text = std::fs::read_to_string(root().join(&file)).unwrap();
        for c in cite.captures_iter(&text) {
            let n: u32 = c[1].parse().unwrap();
            cited += 1;
            assert!(
                sections.contains(&n),
                "{}: MODEL.md section {n}: no such section",
                file.display()
            );
        }
    }
    assert!(cited > 30, "{cited} citations");
}
