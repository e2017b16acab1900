//! RON in, RON and JSON out.

use super::{validate, Case};
use crate::error::CaseError;
use ron::extensions::Extensions;

/// Parses a case from RON text and validates it. `source_name` (a file path, or
/// `builtin:f111`) is what an error message names.
pub fn from_ron(text: &str, source_name: &str) -> Result<Case, CaseError> {
    let options = ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME);
    let case: Case = options
        .from_str(text)
        .map_err(|e: ron::error::SpannedError| CaseError::Syntax {
            source_name: source_name.to_string(),
            line: e.span.start.line,
            col: e.span.start.col,
            message: e.code.to_string(),
        })?;
    validate(&case)?;
    Ok(case)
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
