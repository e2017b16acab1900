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
    } else if path.exists() {
        anyhow::bail!("{name}: not a case file (a folder, or not a regular file)");
    } else if looks_like_a_path(name) {
        anyhow::bail!("{name}: no such file");
    } else {
        case::builtin(name)?
    };
    let case = case::with_overrides(&base, sets.iter().map(|(p, v)| (p.as_str(), v.as_str())))?;
    Ok(case)
}

/// Whether a case name that is no file was meant as one: it has a folder or an extension,
/// which no built-in name has.
fn looks_like_a_path(name: &str) -> bool {
    name.contains(['/', '\\', '.'])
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

/// The start of the names of `path`'s temporary files: `.linesail-NAME.`, then the writing
/// process's id, a dot, random letters and `.part`.
fn part_prefix(path: &Path) -> String {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!(".linesail-{name}.")
}

/// Removes the temporary files a killed write of the same target left in `dir`: those
/// whose writing process no longer runs on this machine. A live writer's file is left
/// alone, and so is every other file. Best effort: what cannot be read or removed stays.
fn remove_stale_parts(dir: &Path, prefix: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(rest) = name
            .to_str()
            .and_then(|n| n.strip_prefix(prefix))
            .filter(|r| r.ends_with(".part"))
        else {
            continue;
        };
        let Some(pid) = rest.split('.').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !process_runs(pid) {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// Whether process `pid` runs on this machine (where that cannot be told: yes, so that
/// nothing is removed).
fn process_runs(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = i32::try_from(pid) else {
            return true;
        };
        // SAFETY: signal 0 sends nothing; it only asks whether the process exists.
        let r = unsafe { libc::kill(pid, 0) };
        r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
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
    let prefix = part_prefix(path);
    remove_stale_parts(dir, &prefix);
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!("{prefix}{}.", std::process::id()))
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

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn a_killed_write_s_part_is_removed_by_the_next_write() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("map.json");
        // What a killed process left: a pid that runs no process (above the kernel's pid
        // limit), and a live one's (this test's parent, pid 1's child chain: pid 1 runs).
        let dead = dir.path().join(".linesail-map.json.4294967.abcdef.part");
        let live = dir.path().join(".linesail-map.json.1.ghijkl.part");
        let other = dir.path().join(".linesail-other.json.4294967.mnopqr.part");
        for p in [&dead, &live, &other] {
            std::fs::write(p, "half").unwrap();
        }
        write_atomic(&target, b"whole").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"whole");
        assert!(!dead.exists(), "the dead writer's part stays");
        assert!(live.exists(), "a live writer's part was removed");
        assert!(other.exists(), "another target's part was removed");
        let left: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert_eq!(left.len(), 3, "{left:?}");
    }
}
