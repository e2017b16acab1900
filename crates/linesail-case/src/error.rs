//! A case that cannot be run: bad syntax, a value out of its range, a bad override. A run
//! that broke down is the simulation's error (`linesail_core::error::SimError`).

/// A case that cannot be built or run: bad syntax, a value out of range, a bad override.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The RON text does not parse, or names a field that does not exist.
    #[error("{source_name}:{line}:{col}: {message}")]
    Syntax {
        /// The file (or `cases/NAME.ron` for a built-in case).
        source_name: String,
        /// Line, from 1.
        line: usize,
        /// Column, from 1.
        col: usize,
        /// What is wrong there.
        message: String,
    },
    /// A value is out of its allowed range.
    #[error("{field}: {message}")]
    Invalid {
        /// The field's path, `lines.nodes`.
        field: String,
        /// What is allowed, and what was given.
        message: String,
    },
    /// A `--set` path that names no field.
    #[error("{}", unknown_path(path, valid))]
    UnknownPath {
        /// The path given.
        path: String,
        /// Every valid path.
        valid: Vec<String>,
    },
    /// A `--set` value of the wrong type for its field.
    #[error("{path}={value}: {message}")]
    BadValue {
        /// The path given.
        path: String,
        /// The value given.
        value: String,
        /// Why it does not fit the field.
        message: String,
    },
    /// A case name that is neither built in nor a file.
    #[error(
        "no case `{name}`: no such file, and no built-in case of that name{} (built in: {})",
        crate::suggest::did_you_mean(name, known.iter().map(String::as_str)),
        known.join(", ")
    )]
    UnknownCase {
        /// The name given.
        name: String,
        /// The built-in case names.
        known: Vec<String>,
    },
}

/// An unknown path's message: the nearest path, then the fields of the section it names,
/// or the sections where it names none (all 70-odd paths would bury the suggestion).
fn unknown_path(path: &str, valid: &[String]) -> String {
    let near = crate::suggest::did_you_mean(path, valid.iter().map(String::as_str));
    let section = path.split('.').next().unwrap_or_default();
    let in_section: Vec<&str> = valid
        .iter()
        .map(String::as_str)
        .filter(|v| v.split('.').next() == Some(section))
        .collect();
    let listing = if in_section.is_empty() {
        let mut sections: Vec<&str> = valid.iter().filter_map(|v| v.split('.').next()).collect();
        sections.dedup();
        format!(
            "The sections are {} (`linesail case CASE` prints every field).",
            sections.join(", ")
        )
    } else {
        format!(
            "The fields of `{section}` are:\n  {}",
            in_section.join("\n  ")
        )
    };
    format!("unknown field path `{path}`{near}\n{listing}")
}

impl CaseError {
    /// An invalid value of `field` (its path in the case, e.g. `flight.mach`), and why.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        CaseError::Invalid {
            field: field.into(),
            message: message.into(),
        }
    }
}
