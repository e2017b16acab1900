//! A job for a worker, with what it says back: a run streamed in chunks, or a run to its
//! summary alone (a resolution check, a rerun of the rounding probe, a Map cell). What comes
//! back is flat records ([`linesail_core::sim::flat`]), which the web app's worker posts to
//! the page as transferred buffers (docs/guide/web.md, "Workers").
//!
//! The web app's worker module (crates/linesail-worker) runs these: in its Web Workers, or,
//! where workers cannot start, on the page's thread a chunk at a time between frames
//! ([`Working`]). The in-process pool the app's tests drive the worker stepper with runs
//! them too: one code path for all three.

use crate::case;
use crate::sim::{flat, Run};

/// Steps per chunk of a streamed run: a progress report each.
pub const CHUNK: u64 = 2000;

/// What a job is asked to do with its case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Job {
    /// Run it, reporting samples and events as they come, then its summary.
    Run,
    /// Run it to its summary alone.
    Summary,
}

impl Job {
    /// The job's name in a message.
    pub fn name(self) -> &'static str {
        match self {
            Job::Run => "run",
            Job::Summary => "summary",
        }
    }

    /// The job of that name.
    pub fn from_name(name: &str) -> Option<Job> {
        match name {
            "run" => Some(Job::Run),
            "summary" => Some(Job::Summary),
            _ => None,
        }
    }
}

/// What a job says back, in order; [`Reply::Done`], [`Reply::Summary`] or
/// [`Reply::Failed`] is its last word.
#[derive(Debug, Clone, PartialEq)]
pub enum Reply {
    /// More of a [`Job::Run`]: its new samples and events as flat lists
    /// (`Vec<Sample>`, `Vec<Event>`), and the fraction of `t_end` reached.
    Progress {
        /// The samples since the last report, flat.
        samples: Vec<f64>,
        /// The events since the last report, flat.
        events: Vec<f64>,
        /// Fraction of `t_end` reached.
        fraction: f64,
    },
    /// A [`Job::Run`] is over: every sample's filtered riser tension (`Vec<Option<f64>>`,
    /// which needs the whole record) and the summary, flat.
    Done {
        /// The finished timeline's `riser_tension_filtered_lb`, sample by sample, flat.
        filtered: Vec<f64>,
        /// The summary, flat.
        summary: Vec<f64>,
    },
    /// A [`Job::Summary`] is over: the summary, flat.
    Summary(Vec<f64>),
    /// The case did not read or could not run, or its state went non-finite.
    Failed(String),
}

impl Reply {
    /// Whether this is the job's last word.
    pub fn is_last(&self) -> bool {
        !matches!(self, Reply::Progress { .. })
    }
}

/// A job under way, one chunk of steps at a time: what a worker steps through whole, and
/// what the page steps between frames where workers cannot start.
pub struct Working {
    job: Job,
    run: Option<Run>,
    /// Why the case could not be made, until said.
    refused: Option<String>,
    sent_samples: usize,
    sent_events: usize,
}

impl Working {
    /// `job` on the case written as RON in `case_ron`: the text the page holds
    /// ([`case::to_ron`]), which reads back to the same case bit for bit.
    pub fn new(job: Job, case_ron: &str) -> Self {
        let made = case::from_ron(case_ron, "the app's case")
            .map_err(|e| e.to_string())
            .and_then(|c| Run::new(&c).map_err(|e| e.to_string()));
        let (run, refused) = match made {
            Ok(run) => (Some(run), None),
            Err(e) => (None, Some(e)),
        };
        Self {
            job,
            run,
            refused,
            sent_samples: 0,
            sent_events: 0,
        }
    }

    /// Steps one chunk of [`CHUNK`] steps; what it has to say, if anything. `None` once
    /// the last word is said, and also between the chunks of a [`Job::Summary`].
    pub fn chunk(&mut self) -> Option<Reply> {
        if let Some(e) = self.refused.take() {
            return Some(Reply::Failed(e));
        }
        let run = self.run.as_mut()?;
        if !run.is_finished() {
            if let Err(e) = run.advance(CHUNK) {
                self.run = None;
                return Some(Reply::Failed(e.to_string()));
            }
            if self.job == Job::Run {
                let tl = run.timeline();
                let reply = Reply::Progress {
                    samples: flat::encode(&tl.samples[self.sent_samples..].to_vec()),
                    events: flat::encode(&tl.events[self.sent_events..].to_vec()),
                    fraction: run.progress(),
                };
                self.sent_samples = tl.samples.len();
                self.sent_events = tl.events.len();
                return Some(reply);
            }
            return None;
        }
        let run = self.run.take()?;
        Some(match self.job {
            Job::Summary => Reply::Summary(flat::encode(&run.summary())),
            Job::Run => {
                let out = run.into_outcome();
                let filtered: Vec<Option<f64>> = out
                    .timeline
                    .samples
                    .iter()
                    .map(|s| s.riser_tension_filtered_lb)
                    .collect();
                Reply::Done {
                    filtered: flat::encode(&filtered),
                    summary: flat::encode(&out.summary),
                }
            }
        })
    }

    /// Whether the last word is said.
    pub fn is_over(&self) -> bool {
        self.run.is_none() && self.refused.is_none()
    }
}

/// Does `job` on the case written as RON in `case_ron` whole, saying each reply to `reply`
/// as it comes.
pub fn work(job: Job, case_ron: &str, mut reply: impl FnMut(Reply)) {
    let mut w = Working::new(job, case_ron);
    while !w.is_over() {
        if let Some(r) = w.chunk() {
            reply(r);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{Event, Sample, Summary};

    /// The streamed run, read back, is the library's run: every sample (node velocities
    /// included), every event, and the summary.
    #[test]
    fn a_streamed_run_reads_back_as_the_library_s_run() {
        let mut c = case::builtin("f111").unwrap();
        c.loads.filter_hz = Some(200.0);
        let want = crate::run(&c).unwrap();
        let (mut samples, mut events) = (Vec::<Sample>::new(), Vec::<Event>::new());
        let mut last = None;
        let mut chunks = 0;
        work(Job::Run, &case::to_ron(&c), |r| match r {
            Reply::Progress {
                samples: s,
                events: e,
                ..
            } => {
                chunks += 1;
                samples.extend(flat::decode::<Vec<Sample>>(&s).unwrap());
                events.extend(flat::decode::<Vec<Event>>(&e).unwrap());
            }
            other => last = Some(other),
        });
        assert!(chunks > 1, "the run streams in chunks");
        let Some(Reply::Done { filtered, summary }) = last else {
            panic!("no Done: {last:?}")
        };
        let filtered: Vec<Option<f64>> = flat::decode(&filtered).unwrap();
        for (s, f) in samples.iter_mut().zip(filtered) {
            s.riser_tension_filtered_lb = f;
        }
        assert_eq!(samples, want.timeline.samples);
        assert_eq!(events, want.timeline.events);
        let summary: Summary = flat::decode(&summary).unwrap();
        assert_eq!(
            serde_json::to_string(&summary).unwrap(),
            serde_json::to_string(&want.summary).unwrap()
        );
    }

    #[test]
    fn a_case_that_does_not_read_fails_with_its_reason() {
        let mut got = Vec::new();
        work(Job::Summary, "(lines: (count: -3))", |r| got.push(r));
        let [Reply::Failed(e)] = &got[..] else {
            panic!("{got:?}")
        };
        assert!(e.contains("the app's case"), "{e}");
    }
}
