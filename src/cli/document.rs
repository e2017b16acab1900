//! `linesail report`: a run's or a study's report as one self-contained HTML page
//! (docs/guide/report.md).

use super::{check_writable, load, long, CaseArgs, Failure};
use anyhow::anyhow;
use clap::Args;
use linesail::document::{self, CheckCases, Provenance};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `linesail report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// The HTML file to write (whole or not at all).
    #[arg(long, value_name = "FILE.html")]
    out: PathBuf,
    /// Measured data to set the run against (film points, histories, event times), as
    /// `run --data`.
    #[arg(long, value_name = "FILE.csv")]
    data: Option<PathBuf>,
}

/// Whether `name` is a study's JSON rather than a case.
fn is_json(name: &str) -> bool {
    Path::new(name)
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// Runs `linesail report`.
pub fn report(a: &ReportArgs) -> Result<(), Failure> {
    let started = Instant::now();
    if a.out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .is_none_or(|e| e != "html" && e != "htm")
    {
        return Err(Failure::input(anyhow!(
            "--out {}: the file must end in .html",
            a.out.display()
        )));
    }
    check_writable(&a.out).map_err(Failure::Input)?;
    let command = document::command_line(std::env::args());
    if is_json(&a.case.case) {
        if !a.case.overrides().is_empty() || a.data.is_some() {
            return Err(Failure::input(anyhow!(
                "{}: a study's report lays out its JSON as it is; --set, --long and --data go with a case",
                a.case.case
            )));
        }
        return study(&a.case.case, &a.out, command, started);
    }
    let loaded = load::Loaded::new(&a.case.case, &a.case.overrides()).map_err(Failure::input)?;
    let case = loaded.case.clone();
    let checks = CheckCases::of(&case).map_err(Failure::input)?;
    let data = load::data_arg(a.data.as_deref())?;
    let all = checks.all();
    let (out, rest) = rayon::join(
        || long::run(&case, "run"),
        || {
            all.par_iter()
                .enumerate()
                .map(|(i, c)| {
                    let label = match i {
                        0 => "2x nodes".to_string(),
                        1 => "dt/2".to_string(),
                        k => format!("probe {}", k - 1),
                    };
                    long::run(c, &label).map(|o| o.summary)
                })
                .collect::<Result<Vec<_>, _>>()
        },
    );
    let (out, rest) = (out?, rest?);
    let title = loaded.title(&[]);
    let page = document::checked_run(
        &title,
        &loaded.base,
        &out,
        &rest,
        data.as_ref(),
        pictures(&out, &title, data.as_ref()),
        &Provenance::here(command, started.elapsed().as_secs_f64()),
    );
    linesail::files::write_atomic(&a.out, page.as_bytes()).map_err(Failure::Input)?;
    eprintln!("wrote {} ({} kB)", a.out.display(), page.len() / 1000);
    Ok(())
}

/// The deployment's pictures: the renderer's where this build has one and it starts,
/// else the CPU's SVG drawing of the same instants.
fn pictures(
    out: &linesail::Outcome,
    title: &str,
    data: Option<&linesail::measured::Measured>,
) -> (Vec<document::Shot>, Option<document::Shot>) {
    #[cfg(feature = "gui")]
    {
        match linesail::render::Headless::new()
            .and_then(|mut gpu| linesail::render::report::pictures(&mut gpu, out, title, data))
        {
            Ok(p) => return p,
            Err(e) => eprintln!("the renderer did not start ({e}); the pictures are drawn as SVG"),
        }
    }
    document::svg_pictures(out, title, data)
}

fn study(name: &str, out: &Path, command: String, started: Instant) -> Result<(), Failure> {
    let text = std::fs::read_to_string(name).map_err(|e| {
        Failure::input(anyhow!(
            "{name}: {}",
            if e.kind() == std::io::ErrorKind::NotFound {
                "no such file".to_string()
            } else {
                e.to_string()
            }
        ))
    })?;
    let doc: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
        Failure::input(anyhow!(
            "{name}:{}:{}: not JSON: {}",
            e.line(),
            // serde_json counts a fault at a line's start as column 0.
            e.column().max(1),
            e.to_string().split(" at line").next().unwrap_or_default()
        ))
    })?;
    let page = document::study(
        &doc,
        name,
        &Provenance::here(command, started.elapsed().as_secs_f64()),
    )
    .map_err(|e| Failure::input(anyhow!(e)))?;
    linesail::files::write_atomic(out, page.as_bytes()).map_err(Failure::Input)?;
    eprintln!("wrote {} ({} kB)", out.display(), page.len() / 1000);
    Ok(())
}
