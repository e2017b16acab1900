//! Parses `--set` and finds a case by built-in name or file path (`files::load_case`, shared
//! with the Python package).

use linesail::Case;
use serde_json::{Map, Value};

pub use linesail::files::{load_case, load_data};

/// Parses `PATH=VALUE`.
pub fn parse_set(s: &str) -> Result<(String, String), String> {
    let (p, v) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}` is not PATH=VALUE (for example flight.aoa_deg=12)"))?;
    Ok((p.trim().to_string(), v.trim().to_string()))
}

/// A case as a command loaded it: with its overrides applied, and as it was before them,
/// so that titles and JSON can say what the overrides changed.
pub struct Loaded {
    /// The case as run.
    pub case: Case,
    /// The case as its file or built-in name gives it.
    pub base: Case,
}

impl Loaded {
    /// The case `name` with `sets` applied (errors as [`load_case`]'s).
    pub fn new(name: &str, sets: &[(String, String)]) -> anyhow::Result<Self> {
        let base = load_case(name, &[])?;
        let case = linesail::case::with_overrides(
            &base,
            sets.iter().map(|(p, v)| (p.as_str(), v.as_str())),
        )?;
        Ok(Self { case, base })
    }

    /// The title of what runs: the name and what the overrides set (`case::title`), the
    /// fields in `varied` named as varied.
    pub fn title(&self, varied: &[&str]) -> String {
        linesail::case::title(&self.base, &self.case, varied)
    }

    /// The fields the overrides changed, by path, with their values: the JSON's
    /// `overrides`.
    pub fn overrides(&self) -> Map<String, Value> {
        linesail::report::overrides(&self.base, &self.case)
    }
}
