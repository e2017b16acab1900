//! The run the app is showing: its case and the timeline as it arrives from the stepper.

use super::runner::{Check, RunUpdate};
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
    /// Its title: the case's name and what the app's controls changed (`case::title`),
    /// made once per run rather than per frame; the name alone until set.
    pub title: String,
    /// Samples and events so far.
    pub timeline: Timeline,
    /// The finished run.
    pub outcome: Option<Outcome>,
    /// Why it failed, if it did.
    pub error: Option<String>,
    /// Fraction of t_end reached.
    pub fraction: f64,
    /// The run's estimated time at the reference rate, s (docs/guide/limits.md; `None`
    /// where the case is refused).
    pub estimate_s: Option<f64>,
    /// Wall time the whole run took.
    pub elapsed: Option<Duration>,
    /// Sample times, for the time control.
    pub times: Vec<f64>,
    /// The resolution check: the same case at twice the nodes (`None` until it is back).
    pub check: Option<Result<Summary, String>>,
    /// The step check: the same case at half the step (`None` until it is back).
    pub check_step: Option<Result<Summary, String>>,
    /// The rounding probe: the case's reruns with the step moved by at most 1e-12 of
    /// itself (`None` until they are back).
    pub probe: Option<Result<Vec<Summary>, String>>,
}

impl LiveRun {
    /// A run just requested.
    pub fn new(generation: u64, case: Case) -> Self {
        let estimate_s = crate::model::Model::new(&case)
            .ok()
            .map(|m| m.work.seconds());
        Self {
            generation,
            title: case.name.clone(),
            case,
            timeline: Timeline::default(),
            outcome: None,
            error: None,
            fraction: 0.0,
            estimate_s,
            elapsed: None,
            times: Vec::new(),
            check: None,
            check_step: None,
            probe: None,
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
                // Every sample and event has already streamed in with the progress reports;
                // the finished timeline adds what needs the whole record (the filtered riser
                // tension).
                debug_assert_eq!(self.timeline.samples.len(), outcome.timeline.samples.len());
                self.timeline = outcome.timeline.clone();
                self.outcome = Some(*outcome);
                self.elapsed = Some(elapsed);
                self.fraction = 1.0;
                true
            }
            RunUpdate::Checked {
                generation,
                check,
                result,
            } if generation == self.generation => {
                let got = Some(result.map(|s| *s));
                match check {
                    Check::Nodes => self.check = got,
                    Check::Step => self.check_step = got,
                }
                true
            }
            RunUpdate::Probed { generation, result } if generation == self.generation => {
                self.probe = Some(result);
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

    /// Whether the run, its resolution check or its rounding probe is still coming in (a
    /// stepper that works between frames needs frames until all are done).
    pub fn busy(&self) -> bool {
        self.running()
            || (self.error.is_none()
                && (self.check.is_none() || self.check_step.is_none() || self.probe.is_none()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::runner::{FrameStepper, Stepper};

    #[test]
    fn busy_until_the_run_its_resolution_check_and_its_probe_are_in() {
        let case = crate::case::builtin("ground").unwrap();
        let mut live = LiveRun::new(1, case.clone());
        let mut stepper = FrameStepper::new(Duration::from_millis(1));
        stepper.start(1, case);
        let mut saw_done_but_busy = false;
        for _ in 0..100_000 {
            for u in stepper.poll() {
                live.absorb(u);
            }
            if !live.running() && live.busy() {
                saw_done_but_busy = true;
            }
            if !live.busy() {
                break;
            }
        }
        assert!(saw_done_but_busy, "the check comes after the run");
        assert!(!live.busy());
        let check = live.check.as_ref().unwrap().as_ref().unwrap();
        assert_eq!(check.line_nodes, 60);
        let probe = live.probe.as_ref().unwrap().as_ref().unwrap();
        assert_eq!(probe.len(), crate::study::rounding::PROBES);
    }
}
