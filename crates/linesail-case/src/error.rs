//! The library's two error kinds: a case that cannot be run, and a run that broke down.

use std::fmt;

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

/// Which body of the model an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    /// Node 0.
    Forebody,
    /// Chain node j (1..=M).
    Node(usize),
    /// The bag with its pilot parachute.
    Bag,
    /// The pilot parachute on its bridle (`bag.model: body`).
    Pilot,
    /// A point of the bag's rim, its mouth or its back (`bag.model: body`): the bag
    /// turning.
    BagRim,
}

impl fmt::Display for Body {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Body::Forebody => write!(f, "the forebody (node 0)"),
            Body::Node(j) => write!(f, "node {j}"),
            Body::Bag => write!(f, "the bag"),
            Body::Pilot => write!(f, "the pilot parachute"),
            Body::BagRim => write!(f, "the bag's rim (the bag turning)"),
        }
    }
}

/// A run that broke down.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The state became NaN or infinite: the step is too large for this case, or the
    /// inputs drive the model out of its range.
    #[error("the state of {body} became non-finite at t = {time_s:.6} s (time step {dt_s:.3e} s); try a smaller solver.courant or solver.dt_s")]
    NonFinite {
        /// Time at the end of the failing step, s.
        time_s: f64,
        /// The first body found non-finite.
        body: Body,
        /// The time step, s.
        dt_s: f64,
    },
    /// A body outran every speed the model's forces can give it, without any value turning
    /// non-finite (the runaway guard of MODEL.md section 6).
    #[error("runaway: {body} moved at {speed_ft_s:.0} ft/s relative to the forebody at t = {time_s:.6} s (time step {dt_s:.3e} s), past the bound of {bound_ft_s:.0} ft/s that no force of the model can reach; the results would be nonsense. Lower lines.bending_stiffness_lb_ft2, solver.courant or solver.dt_s")]
    Runaway {
        /// Time at the end of the failing step, s.
        time_s: f64,
        /// The first body found too fast.
        body: Body,
        /// Its speed relative to the forebody, ft/s.
        speed_ft_s: f64,
        /// The bound it passed, ft/s.
        bound_ft_s: f64,
        /// The time step, s.
        dt_s: f64,
    },
}

/// Either kind, for callers that do both.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The case could not be run.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The run broke down.
    #[error(transparent)]
    Sim(#[from] SimError),
}
