//! Finds a case by built-in name or file path and applies `--set` overrides.

use anyhow::{Context, Result};
use linesail::case::{self, Case};
use linesail::CaseError;
use std::path::Path;

/// Parses `PATH=VALUE`.
pub fn parse_set(s: &str) -> Result<(String, String), String> {
    let (p, v) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}` is not PATH=VALUE (for example flight.aoa_deg=12)"))?;
    Ok((p.trim().to_string(), v.trim().to_string()))
}

/// The case named `name` (a built-in name, or a RON file) with `sets` applied.
pub fn load_case(name: &str, sets: &[(String, String)]) -> Result<Case> {
    let path = Path::new(name);
    let base = if path.is_file() {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        case::from_ron(&text, &path.display().to_string()).map_err(|e| match e {
            // A range error names the field; say which file it is in too.
            CaseError::Invalid { .. } => anyhow::anyhow!("{}: {e}", path.display()),
            other => anyhow::Error::new(other),
        })?
    } else {
        case::builtin(name)?
    };
    let case = case::with_overrides(&base, sets.iter().map(|(p, v)| (p.as_str(), v.as_str())))?;
    Ok(case)
}

/// The measured-data file at `path`.
pub fn load_data(path: &Path) -> Result<linesail::measured::Measured> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(linesail::measured::from_csv(
        &text,
        &path.display().to_string(),
    )?)
}
