//! Files: a case found by built-in name or path, a measured-data file read, and output
//! files that appear whole or not at all (written to a temporary file beside the target,
//! then renamed over it). The command line and the Python package read and write through
//! these. (Native only: the web build opens and downloads instead.)

use crate::case::{self, Case};
use crate::CaseError;
use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// The case named `name` (a RON file if one is at that path, else a built-in name) with
/// `sets` (PATH, VALUE) applied in order. A file's syntax error carries its line:column; a
/// value out of range names the field and the file.
pub fn load_case(name: &str, sets: &[(String, String)]) -> Result<Case> {
    let path = Path::new(name);
    let base = if path.is_file() {
        read_case(path)?
    } else {
        case::builtin(name)?
    };
    let case = case::with_overrides(&base, sets.iter().map(|(p, v)| (p.as_str(), v.as_str())))?;
    Ok(case)
}

/// The case in the RON file at `path`.
pub fn read_case(path: &Path) -> Result<Case> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    case::from_ron(&text, &path.display().to_string()).map_err(|e| match e {
        // A range error names the field; say which file it is in too.
        CaseError::Invalid { .. } => anyhow::anyhow!("{}: {e}", path.display()),
        other => anyhow::Error::new(other),
    })
}

/// The measured-data file at `path`.
pub fn load_data(path: &Path) -> Result<crate::measured::Measured> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(crate::measured::from_csv(
        &text,
        &path.display().to_string(),
    )?)
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Writes what `fill` produces to `path` atomically.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut std::io::BufWriter<&mut std::fs::File>) -> std::io::Result<()>,
) -> Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".linesail-")
        .suffix(".part")
        .tempfile_in(dir)
        .with_context(|| {
            format!(
                "cannot write {}: cannot create a file in {}",
                path.display(),
                dir.display()
            )
        })?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        fill(&mut w).with_context(|| format!("cannot write {}", path.display()))?;
        w.flush()
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    // A temporary file is private (0600); the finished output gets the usual 0644.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    tmp.persist(path)
        .map_err(|e| e.error)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
