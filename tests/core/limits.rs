//! The documented limits (docs/guide/limits.md) against the code's own list, and the
//! limits' refusals at their edges.

use linesail::case::{self, LIMITS};

const PAGE: &str = "docs/guide/limits.md";

/// The page's table, made from [`LIMITS`].
fn table() -> String {
    let mut out = String::from("| field | unit | allowed |\n|---|---|---|\n");
    for l in LIMITS {
        let unit = if l.unit.is_empty() { "" } else { l.unit };
        // The range in code: the code's constants, not a figure the results file computes.
        out.push_str(&format!("| `{}` | {unit} | `{}` |\n", l.path, l.range));
    }
    out
}

#[test]
fn the_page_s_table_is_the_code_s_list() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(PAGE);
    let page = std::fs::read_to_string(&path).unwrap();
    let (head, rest) = page
        .split_once("<!-- limits -->\n")
        .expect("the start marker");
    let (_, tail) = rest.split_once("<!-- /limits -->").expect("the end marker");
    let want = format!("{head}<!-- limits -->\n{}<!-- /limits -->{tail}", table());
    if std::env::var_os("LINESAIL_UPDATE_LIMITS").is_some() {
        std::fs::write(&path, &want).unwrap();
        return;
    }
    assert_eq!(
        page, want,
        "{PAGE} is stale: LINESAIL_UPDATE_LIMITS=1 cargo test --test core limits"
    );
}

#[test]
fn every_numeric_field_has_a_limit_and_each_edge_is_where_the_table_says() {
    let base = case::builtin("f111").unwrap();
    let mut numeric: Vec<String> = case::leaf_paths()
        .into_iter()
        .filter(|p| {
            // A number, or an optional number (unset in f111), but not a table.
            case::real_at(&base, p).is_some()
                || ["lines.count", "lines.nodes", "canopy.nodes"].contains(&p.as_str())
                || case::set_path(&base, p, "0.5").is_ok_and(|c| case::real_at(&c, p).is_some())
        })
        .collect();
    let mut listed: Vec<&str> = LIMITS.iter().map(|l| l.path).collect();
    numeric.sort();
    listed.sort_unstable();
    assert_eq!(numeric, listed, "every numeric field, each once");
    for l in LIMITS {
        let r = l.range;
        let inside = if r.min_open { r.min.next_up() } else { r.min };
        let outside = match (r.integer, r.min_open) {
            (true, _) => r.min - 1.0,
            (false, true) => r.min,
            (false, false) => r.min.next_down(),
        };
        assert!(r.contains(inside) && r.contains(r.max), "{}", l.path);
        assert!(
            !r.contains(outside) && !r.contains(r.max.next_up()),
            "{}",
            l.path
        );
        // Past either end, the case is refused against this field.
        for v in [outside, r.max.next_up(), r.max * 10.0 + 1.0] {
            if r.integer && v < 0.0 {
                continue; // a negative count does not parse as one
            }
            let text = if r.integer {
                format!("{}", v.ceil())
            } else {
                format!("{v:e}")
            };
            let e = case::with_overrides(&base, [(l.path, text.as_str())])
                .err()
                .unwrap_or_else(|| panic!("{} = {text} is accepted", l.path));
            assert!(
                e.to_string().starts_with(&format!("{}: must be", l.path))
                    || e.to_string().starts_with(&format!("{}={text}", l.path)),
                "{} = {text}: {e}",
                l.path
            );
        }
    }
}
