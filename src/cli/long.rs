//! Long runs on the command line: a progress bar on a terminal, and Ctrl-C that stops the
//! run cleanly, before anything is written (docs/guide/limits.md).

use super::{classify, Failure};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use linesail::{Case, Outcome, Run};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Once, OnceLock};

/// Set by Ctrl-C while a watched run goes on.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static HANDLER: Once = Once::new();
/// The bars of runs going on at once (`run --check` steps three), one line each.
static BARS: OnceLock<MultiProgress> = OnceLock::new();

/// Runs estimated longer than this show a progress bar (on a terminal), s.
const PROGRESS_AFTER_S: f64 = 2.0;

/// Steps between looks at the interrupt flag and the bar: a few milliseconds of work.
const CHUNK_STEPS: u64 = 4096;

/// Ctrl-C from now on stops a watched run at its next chunk instead of killing the process
/// (which would be safe for the files, written whole or not at all, but says nothing).
fn catch_interrupt() {
    HANDLER.call_once(|| {
        // Where no handler can be set, Ctrl-C keeps its default: the process ends.
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    });
}

/// Runs `case` to its end as `linesail::run` does, with a progress bar (named `label`) when its estimate
/// passes [`PROGRESS_AFTER_S`] and stderr is a terminal, stopping on Ctrl-C with exit 130
/// and nothing written.
pub fn run(case: &Case, label: &str) -> Result<Outcome, Failure> {
    let mut r = Run::new(case).map_err(|e| classify(e.into()))?;
    let work = r.simulation().model().work;
    let bar = (work.seconds() > PROGRESS_AFTER_S).then(|| {
        catch_interrupt();
        let bar = BARS
            .get_or_init(MultiProgress::new)
            .add(ProgressBar::new(1000));
        // Short enough for an 80-column terminal; the percentage is of t_end, as the
        // estimate is (a run that reaches canopy stretch stops sooner).
        bar.set_style(
            ProgressStyle::with_template(
                "{msg} [{bar:24}] {percent:>3}% of t_end {elapsed_precise}",
            )
            .expect("a valid template")
            .progress_chars("=> "),
        );
        bar.set_message(format!(
            "{label}, at most {}",
            linesail::model::work::duration(work.seconds())
        ));
        bar
    });
    while !r.is_finished() {
        r.advance(CHUNK_STEPS).map_err(|e| classify(e.into()))?;
        if let Some(bar) = &bar {
            bar.set_position((r.progress() * 1000.0) as u64);
        }
        if INTERRUPTED.load(Ordering::SeqCst) {
            if let Some(bar) = &bar {
                bar.abandon();
            }
            return Err(Failure::Interrupted(format!(
                "interrupted at t = {:.4} s of {}: nothing written",
                r.simulation().state().t_s,
                case.name
            )));
        }
    }
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    Ok(r.into_outcome())
}
