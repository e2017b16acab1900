//! Where a report came from: the version and revision, the command, the machine, the
//! date and the wall time.

/// Where a report came from: the lines that let someone rerun it.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// linesail's version, as `linesail --version` gives it.
    pub version: String,
    /// The source revision it was built from (`None`: not built from a git checkout).
    pub revision: Option<String>,
    /// The command that made the report (a command line, or the app's or Python's call).
    pub command: String,
    /// The machine: its name, system and cores.
    pub machine: String,
    /// When, UTC (RFC 3339).
    pub date: String,
    /// How long making it took, s.
    pub wall_s: f64,
}

/// The source revision linesail was built from, where it was built from a git checkout.
pub const REVISION: Option<&str> = option_env!("LINESAIL_REVISION");

#[cfg(not(target_arch = "wasm32"))]
impl Provenance {
    /// The provenance of a report made now on this machine by `command`, which took
    /// `wall_s`: this build's version and revision, the machine's name, system and cores,
    /// and the date (UTC).
    pub fn here(command: String, wall_s: f64) -> Self {
        Provenance {
            version: env!("CARGO_PKG_VERSION").to_string(),
            revision: REVISION.map(str::to_string),
            command,
            machine: machine(),
            date: humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string(),
            wall_s,
        }
    }
}

/// This machine in words: its name, system, architecture and cores.
#[cfg(not(target_arch = "wasm32"))]
pub fn machine() -> String {
    format!(
        "{} ({} {}, {} cores)",
        gethostname::gethostname().to_string_lossy(),
        std::env::consts::OS,
        std::env::consts::ARCH,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    )
}

/// A command line as a shell would take it back: each argument quoted where it holds
/// anything but letters, digits and `-_./=:,+`.
/// The program is named by its file name alone, not the folder it was run from.
pub fn command_line(args: impl IntoIterator<Item = String>) -> String {
    args.into_iter()
        .enumerate()
        .map(|(i, a)| {
            if i == 0 {
                return std::path::Path::new(&a)
                    .file_stem()
                    .map_or(a.clone(), |s| s.to_string_lossy().into_owned());
            }
            if !a.is_empty()
                && a.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+".contains(c))
            {
                a
            } else {
                format!("'{}'", a.replace('\'', "'\\''"))
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_command_line_names_the_program_alone_and_quotes_what_a_shell_would_split() {
        let args = [
            "/opt/bin/linesail",
            "report",
            "f111",
            "--set",
            "pilot.cds_ft2_vs_mach=[[0, 9]]",
            "--out",
            "it's.html",
        ];
        assert_eq!(
            command_line(args.map(String::from)),
            "linesail report f111 --set 'pilot.cds_ft2_vs_mach=[[0, 9]]' --out 'it'\\''s.html'"
        );
    }
}
