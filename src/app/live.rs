//! The run the app is showing: its case and the timeline as it arrives from the stepper.

use super::runner::RunUpdate;
use crate::case::Case;
use crate::sim::{Outcome, Summary, Timeline};
use web_time::Duration;

/// The newest run and what has arrived of it.
#[derive(Debug, Clone)]
pub struct LiveRun {
    /// Which request this is.
    pub generation: u64,
    /// Its case.
    pub case: Case,
    /// Samples and events so far.
    pub timeline: Timeline,
    /// The finished run.
    pub outcome: Option<Outcome>,
    /// Why it failed, if it did.
    pub error: Option<String>,
    /// Fraction of t_end reached.
    pub fraction: f64,
    /// Wall time the whole run took.
    pub elapsed: Option<Duration>,
    /// Sample times, for the time control.
    pub times: Vec<f64>,
    /// The resolution check: the same case at twice the nodes (`None` until it is back).
    pub check: Option<Result<Summary, String>>,
}

impl LiveRun {
    /// A run just requested.
    pub fn new(generation: u64, case: Case) -> Self {
        Self {
            generation,
            case,
            timeline: Timeline::default(),
            outcome: None,
            error: None,
            fraction: 0.0,
            elapsed: None,
            times: Vec::new(),
            check: None,
        }
    }

    /// Takes in an update; those of older runs are ignored. Returns whether it applied.
    pub fn absorb(&mut self, update: RunUpdate) -> bool {
        match update {
            RunUpdate::Progress {
                generation,
                samples,
                events,
                fraction,
            } if generation == self.generation => {
                self.times.extend(samples.iter().map(|s| s.t_s));
                self.timeline.samples.extend(samples);
                self.timeline.events.extend(events);
                self.fraction = fraction;
                true
            }
            RunUpdate::Done {
                generation,
                outcome,
                elapsed,
            } if generation == self.generation => {
                // Every sample and event has already streamed in with the progress reports.
                debug_assert_eq!(self.timeline.samples.len(), outcome.timeline.samples.len());
                self.outcome = Some(*outcome);
                self.elapsed = Some(elapsed);
                self.fraction = 1.0;
                true
            }
            RunUpdate::Checked { generation, result } if generation == self.generation => {
                self.check = Some(result.map(|s| *s));
                true
            }
            RunUpdate::Failed {
                generation,
                message,
            } if generation == self.generation => {
                self.error = Some(message);
                true
            }
            _ => false,
        }
    }

    /// Whether the run is still coming in.
    pub fn running(&self) -> bool {
        self.outcome.is_none() && self.error.is_none()
    }
}
