//! Parses `--set` and finds a case by built-in name or file path (`files::load_case`, shared
//! with the Python package).

pub use linesail::files::{load_case, load_data};

/// Parses `PATH=VALUE`.
pub fn parse_set(s: &str) -> Result<(String, String), String> {
    let (p, v) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}` is not PATH=VALUE (for example flight.aoa_deg=12)"))?;
    Ok((p.trim().to_string(), v.trim().to_string()))
}
