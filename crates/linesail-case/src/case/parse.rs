//! RON in, RON and JSON out.

use super::{validate, Case};
use crate::error::CaseError;
use ron::extensions::Extensions;

/// Parses a case from RON text and validates it. `source_name` (a file path, or
/// `builtin:f111`) is what an error message names.
pub fn from_ron(text: &str, source_name: &str) -> Result<Case, CaseError> {
    let options = ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME);
    let syntax = |e: ron::error::SpannedError, field: Option<String>| {
        let code = e.code.to_string();
        let message = match field {
            Some(path) => match super::allowed(&path) {
                Some(allowed) => format!("{path}: {code}; {allowed}"),
                None => format!("{path}: {code}"),
            },
            None => code,
        };
        CaseError::Syntax {
            source_name: source_name.to_string(),
            line: e.span.start.line,
            col: e.span.start.col,
            message,
        }
    };
    let case: Case = options
        .from_str(text)
        .map_err(|e: ron::error::SpannedError| {
            let field = field_at(text, e.span.start.line, e.span.start.col);
            syntax(e, field)
        })?;
    validate(&case)?;
    Ok(case)
}

/// The path of the field whose value holds 1-based `line`:`col` of a case's RON text
/// (`lines.count`), read off the keys open there; `None` outside every field. RON's errors
/// give a place but not the field, and a deserializer that tracks the path (the
/// serde_path_to_error crate) costs the web module about 40 kB for the same answer.
#[cold]
#[inline(never)]
fn field_at(text: &str, line: usize, col: usize) -> Option<String> {
    let b = text.as_bytes();
    // Byte offset of line:col (columns count characters).
    let mut at = 0;
    for _ in 1..line {
        at += b[at..].iter().position(|&c| c == b'\n')? + 1;
    }
    let end = text[at..]
        .char_indices()
        .nth(col.saturating_sub(1))
        .map_or(text.len(), |(i, _)| at + i);
    // The key set at each open bracket's depth, and where the last identifier began.
    let mut keys: Vec<Option<&str>> = vec![None];
    let (mut i, mut word): (usize, Option<&str>) = (0, None);
    while i < end {
        let c = b[i];
        if c.is_ascii_alphanumeric() || c == b'_' {
            let start = i;
            while i < end && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            word = Some(&text[start..i]);
            continue;
        }
        match c {
            // A string or a comment: skipped whole.
            b'"' => {
                i += 1;
                while i < end && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < end && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < end && !(b[i] == b'*' && b[i + 1] == b'/') {
                    i += 1;
                }
                i += 1;
            }
            b':' => {
                if let (Some(w), Some(slot)) = (word, keys.last_mut()) {
                    *slot = Some(w);
                }
            }
            b'(' | b'[' => keys.push(None),
            b')' | b']' if keys.len() > 1 => {
                keys.pop();
            }
            b',' => {
                if let Some(slot) = keys.last_mut() {
                    *slot = None;
                }
            }
            _ => {}
        }
        if !c.is_ascii_whitespace() {
            word = None;
        }
        i += 1;
    }
    let path: Vec<&str> = keys.into_iter().flatten().collect();
    (!path.is_empty()).then(|| path.join("."))
}

/// The case as RON, every field written out; [`from_ron`] reads it back to the same case.
pub fn to_ron(case: &Case) -> String {
    let config = ron::ser::PrettyConfig::new()
        .struct_names(false)
        .indentor("    ".to_string());
    let body = ron::ser::to_string_pretty(case, config)
        .expect("a case is plain data and always serializes");
    format!("Case{body}\n")
}

/// The case as pretty JSON, every field written out.
pub fn to_json(case: &Case) -> String {
    serde_json::to_string_pretty(case).expect("a case is plain data and always serializes")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_field_at_a_place_is_read_off_the_open_keys() {
        let text = "Case(\n    name: \"a: (b\", // c: (\n    lines: (\n        count: -1,\n        nodes: 3,\n    ),\n    loads: (filter_hz: Some(x)),\n    pilot: (cds_ft2_vs_mach: [(0.0, 9.0), (1.0, x)]),\n)\n";
        assert_eq!(field_at(text, 4, 16).as_deref(), Some("lines.count"));
        assert_eq!(field_at(text, 5, 16).as_deref(), Some("lines.nodes"));
        // Between two fields of a section: the section.
        assert_eq!(field_at(text, 5, 9).as_deref(), Some("lines"));
        assert_eq!(field_at(text, 7, 29).as_deref(), Some("loads.filter_hz"));
        assert_eq!(
            field_at(text, 8, 45).as_deref(),
            Some("pilot.cds_ft2_vs_mach")
        );
        assert_eq!(field_at(text, 1, 1), None);
        // A place past the text, or on a line that does not exist, reads the whole text.
        assert_eq!(field_at(text, 99, 1), None);
    }

    #[test]
    fn a_ron_integer_error_names_the_field_and_its_range() {
        let e = from_ron("(\n    lines: (\n        count: -1,\n    ),\n)\n", "c.ron")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "c.ron:3:17: lines.count: Integer is out of bounds; must be an integer from 1 to 1000"
        );
    }
}
