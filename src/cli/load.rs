//! Parses `--set` and finds a case by built-in name or file path (`files::load_case`, shared
//! with the Python package).

use linesail::Case;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

pub use linesail::files::{load_case, load_data};

/// The measured data of `--data`, where given, refused as bad input when it does not read.
pub fn data_arg(
    path: Option<&std::path::Path>,
) -> Result<Option<linesail::measured::Measured>, super::Failure> {
    path.map(load_data)
        .transpose()
        .map_err(super::Failure::input)
}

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

    /// A study's heading: its title with the fields in `varied`, and the overrides.
    pub fn heading(&self, varied: &[&str]) -> Heading {
        Heading {
            title: self.title(varied),
            overrides: self.overrides(),
        }
        .clipped()
    }
}

/// Most characters of a title a part file carries (an edited part cannot make a chart's
/// title pages long).
pub const TITLE_CHARS: usize = 300;

/// What a sharded study says of its case beyond the case itself, carried in its part files
/// so that a merge heads its outputs as the unsharded study does: the title
/// (`case::title`) and the overrides' changes, the JSON's `overrides`. Empty in the parts
/// of an older linesail.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Heading {
    /// The title, at most [`TITLE_CHARS`] characters.
    #[serde(default)]
    pub title: String,
    /// What the overrides changed, by path.
    #[serde(default)]
    pub overrides: Map<String, Value>,
}

impl Heading {
    /// The title, or the case's name where the parts carry none.
    pub fn title<'a>(&'a self, case: &'a Case) -> &'a str {
        if self.title.is_empty() {
            &case.name
        } else {
            &self.title
        }
    }

    /// The heading with its title cut to [`TITLE_CHARS`].
    pub fn clipped(mut self) -> Self {
        self.title = linesail::num::clip_to(&self.title, TITLE_CHARS);
        self
    }
}
