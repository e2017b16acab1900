//! "Export report...": the shown run's report, the page `linesail report` writes
//! (docs/guide/report.md), made from what the app already has: the run, its resolution
//! check and its rounding probe. The desktop's; the web's page is built in a Web Worker of
//! its own module (`crates/linesail-worker`), the app's module having no room for the
//! page builder (docs/guide/report.md, "From the app and Python").

use super::live::LiveRun;
use crate::case::Case;
use crate::document::{self, Checks, Provenance, RunDoc};
use crate::measured::Measured;

/// What the app calls itself in a report's provenance.
pub const COMMAND: &str = "linesail app: Export report...";

/// The report of the shown run, or why there is none yet: the run and its checks must be
/// over. `original` is the case as opened, before the app's controls changed it.
pub fn page(
    live: &LiveRun,
    original: &Case,
    data: Option<&Measured>,
    provenance: impl FnOnce() -> Provenance,
) -> Result<String, String> {
    let out = live
        .outcome
        .as_ref()
        .ok_or("the run has not finished yet")?;
    let pending = "the resolution check and the rounding probe are still running";
    fn checked<'a, T>(
        c: &'a Option<Result<T, String>>,
        pending: &str,
    ) -> Result<Option<&'a T>, String> {
        c.as_ref()
            .ok_or_else(|| pending.to_string())
            .map(|r| r.as_ref().ok())
    }
    let nodes = checked(&live.check, pending)?;
    let step = checked(&live.check_step, pending)?;
    let probe = checked(&live.probe, pending)?;
    // A check that failed leaves the report without checks; the page says so.
    let rows = nodes
        .zip(step)
        .map(|(n, s)| crate::study::resolution::rows(&out.summary, n, s));
    let checks = rows
        .as_deref()
        .zip(probe)
        .map(|(resolution, probe)| Checks {
            resolution,
            probe: probe.as_slice(),
        });
    let comparison = data.map(|d| crate::measured::compare(d, &out.timeline, &out.case));
    // The renderer's pictures, or the CPU's SVG drawing where it does not start.
    let (pictures, film_picture) = pictures(out, &live.title, data);
    let doc = RunDoc {
        title: &live.title,
        base: original,
        outcome: out,
        checks,
        data: data.zip(comparison.as_ref()),
        pictures,
        film_picture,
    };
    Ok(document::run(&doc, &provenance()))
}

fn pictures(
    out: &crate::sim::Outcome,
    title: &str,
    data: Option<&Measured>,
) -> (Vec<document::Shot>, Option<document::Shot>) {
    crate::render::Headless::new()
        .and_then(|mut gpu| crate::render::report::pictures(&mut gpu, out, title, data))
        .unwrap_or_else(|_| document::svg_pictures(out, title, data))
}
