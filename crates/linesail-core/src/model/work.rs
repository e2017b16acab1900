//! What a run will cost, estimated from its model before it starts: its steps, its
//! node-steps (the time it takes) and the memory its records hold. Both have a stated
//! limit (docs/guide/limits.md): past the memory limit a case is refused, past the time
//! limit unless `solver.allow_long` (the command line's `--long`) asks for it.

use crate::error::CaseError;
use crate::num::short_sig;

/// The rate a run's time is estimated at, node-steps per second: a whole run's measured
/// rate on the reference machine, the timeline's recording included (`f111` at 1000 line
/// nodes: 4.7e8 node-steps in 4.9 s; docs/guide/limits.md). The web build runs about 3x
/// slower.
pub const REFERENCE_NODE_STEPS_PER_S: f64 = 1e8;

/// Longest estimated run accepted without `solver.allow_long`, s.
pub const TIME_LIMIT_S: f64 = 60.0;

/// Most memory a run's records may take, bytes (4 GiB): the timeline's samples, the riser's
/// record and, when the case filters its loads, every segment's tension history.
pub const MEMORY_LIMIT_BYTES: f64 = 4.0 * 1024.0 * 1024.0 * 1024.0;

/// Bytes a timeline sample holds per deployed node (position, velocity, tension) and for
/// the rest of it.
const SAMPLE_BYTES_PER_NODE: f64 = 40.0;
const SAMPLE_BYTES: f64 = 320.0;

/// A run's estimated cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Work {
    /// Steps at most: to t_end, and the snatch window's run-on.
    pub steps: f64,
    /// Bodies stepped: the chain's M + 1 nodes.
    pub nodes: usize,
    /// steps x nodes.
    pub node_steps: f64,
    /// Samples the timeline records at most.
    pub samples: f64,
    /// Memory the records take at most, bytes.
    pub memory_bytes: f64,
    /// Of it, the tension histories the load filter keeps, bytes.
    pub filter_bytes: f64,
    /// The time step, s.
    pub dt_s: f64,
}

impl Work {
    /// The cost of a run of `nodes` bodies for `steps` steps of `dt_s` (run-on included),
    /// sampled every `sample_interval_s` to `t_end_s`, keeping `segments` tension histories
    /// when `filtered`.
    pub fn new(
        steps: f64,
        nodes: usize,
        dt_s: f64,
        t_end_s: f64,
        sample_interval_s: f64,
        filtered: bool,
    ) -> Self {
        // A sample at each interval and at each event: a node's deployment, a tie's break.
        let samples = (t_end_s / sample_interval_s).ceil().min(steps) + 1.0 + 2.0 * nodes as f64;
        let filter_bytes = if filtered {
            4.0 * steps * nodes as f64
        } else {
            0.0
        };
        let memory_bytes = samples * (SAMPLE_BYTES + SAMPLE_BYTES_PER_NODE * nodes as f64)
            + 8.0 * steps
            + filter_bytes;
        Self {
            steps,
            nodes,
            node_steps: steps * nodes as f64,
            samples,
            memory_bytes,
            filter_bytes,
            dt_s,
        }
    }

    /// The estimated run time at [`REFERENCE_NODE_STEPS_PER_S`], s: to t_end, the most a
    /// run can take (one that reaches canopy stretch ends sooner).
    pub fn seconds(&self) -> f64 {
        self.node_steps / REFERENCE_NODE_STEPS_PER_S
    }

    /// "1.2e10 node-steps (2.3e8 steps of 5e-9 s x 52 nodes, to t_end), at most about
    /// 5 min": the estimate as messages and the app give it. An upper bound: a run that
    /// reaches canopy stretch ends sooner.
    pub fn describe(&self) -> String {
        format!(
            "{} node-steps ({} steps of {} s x {} nodes, to t_end), at most about {} at the reference rate",
            short_count(self.node_steps),
            short_count(self.steps),
            short_sig(self.dt_s),
            self.nodes,
            duration(self.seconds())
        )
    }

    /// Refuses a run whose records pass [`MEMORY_LIMIT_BYTES`], naming what fills them.
    pub fn check_memory(&self) -> Result<(), CaseError> {
        if self.memory_bytes <= MEMORY_LIMIT_BYTES {
            return Ok(());
        }
        Err(self.memory_refusal())
    }

    /// Why the records are too large (the messages are kept out of the checks' code).
    #[cold]
    #[inline(never)]
    fn memory_refusal(&self) -> CaseError {
        let gib = |b: f64| tenths(b / 1024f64.powi(3), "GiB");
        let timeline = self.samples * (SAMPLE_BYTES + SAMPLE_BYTES_PER_NODE * self.nodes as f64);
        let (field, what) =
            if self.filter_bytes >= timeline && self.filter_bytes >= 8.0 * self.steps {
                (
                    "loads.filter_hz",
                    format!(
                        "the filter's tension histories take {}",
                        gib(self.filter_bytes)
                    ),
                )
            } else if timeline >= 8.0 * self.steps {
                (
                    "solver.sample_interval_s",
                    format!(
                        "the timeline's {} samples of {} nodes take {}",
                        short_count(self.samples),
                        self.nodes,
                        gib(timeline)
                    ),
                )
            } else {
                (
                    "solver.t_end_s",
                    format!(
                        "the riser's record of {} steps takes {}",
                        short_count(self.steps),
                        gib(8.0 * self.steps)
                    ),
                )
            };
        CaseError::invalid(
            field,
            format!(
                "the run's records would take {} ({what}); at most {} are allowed (docs/guide/limits.md)",
                gib(self.memory_bytes),
                gib(MEMORY_LIMIT_BYTES)
            ),
        )
    }

    /// Refuses a run estimated past [`TIME_LIMIT_S`].
    pub fn check_time(&self) -> Result<(), CaseError> {
        if self.seconds() <= TIME_LIMIT_S {
            return Ok(());
        }
        Err(self.time_refusal())
    }

    #[cold]
    #[inline(never)]
    fn time_refusal(&self) -> CaseError {
        CaseError::invalid(
            "solver.allow_long",
            format!(
                "the run is estimated at {}, past the limit of {}: pass --long (or set solver.allow_long: true) to run it, or take fewer nodes (lines.nodes, canopy.nodes) or a longer step (solver.courant, solver.dt_s)",
                self.describe(),
                duration(TIME_LIMIT_S)
            ),
        )
    }
}

/// A count, whole below a million and in exponent form past it: `13672`, `2.3e8`.
fn short_count(n: f64) -> String {
    if n < 1e6 {
        format!("{n:.0}")
    } else {
        short_sig(n)
    }
}

/// "under 1 s", "45 s", "5 min", "2.5 h" (whole numbers but the hours' tenths).
pub fn duration(s: f64) -> String {
    if s < 1.0 {
        "under 1 s".to_string()
    } else if s < 120.0 {
        format!("{} s", s.round() as u64)
    } else if s < 7200.0 {
        format!("{} min", (s / 60.0).round() as u64)
    } else {
        tenths(s / 3600.0, "h")
    }
}

/// `v` to one decimal, in integer arithmetic: "2.5 h", "7.6 GiB".
fn tenths(v: f64, unit: &str) -> String {
    let t = (v * 10.0).round() as u64;
    format!("{}.{} {unit}", t / 10, t % 10)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn node_steps_and_time_by_hand() {
        // 1e6 steps of 1e-6 s on 51 nodes: 5.1e7 node-steps, 0.51 s at 1e8 a second.
        let w = Work::new(1e6, 51, 1e-6, 1.0, 1e-3, false);
        assert_eq!(w.node_steps, 5.1e7);
        assert!((w.seconds() - 0.51).abs() < 1e-12);
        // 1001 + 102 samples of 320 + 40 * 51 bytes, and 8 bytes a step.
        assert_eq!(w.memory_bytes, 1103.0 * 2360.0 + 8e6);
        assert!(w.check_time().is_ok() && w.check_memory().is_ok());
    }

    #[test]
    fn past_the_limits_names_the_field() {
        let w = Work::new(3e9, 51, 1e-9, 3.0, 1e-3, false);
        let e = w.check_time().unwrap_err().to_string();
        assert!(e.starts_with("solver.allow_long: the run is estimated at 1.5e11 node-steps (3e9 steps of 1e-9 s x 51 nodes, to t_end), at most about 26 min"), "{e}");
        let e = w.check_memory().unwrap_err().to_string();
        assert!(
            e.starts_with("solver.t_end_s: the run's records would take 22.4 GiB"),
            "{e}"
        );
        let w = Work::new(1e7, 51, 1e-7, 1.0, 1e-7, false);
        let e = w.check_memory().unwrap_err().to_string();
        assert!(e.starts_with("solver.sample_interval_s:"), "{e}");
        let w = Work::new(1e8, 5001, 1e-8, 1.0, 1e-3, true);
        let e = w.check_memory().unwrap_err().to_string();
        assert!(e.starts_with("loads.filter_hz:"), "{e}");
    }

    #[test]
    fn durations_read_short() {
        assert_eq!(duration(0.0175), "under 1 s");
        assert_eq!(duration(45.2), "45 s");
        assert_eq!(duration(300.0), "5 min");
        assert_eq!(duration(9000.0), "2.5 h");
    }
}
