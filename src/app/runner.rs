//! The seam that steps the simulation for the app. Native: a named background thread.
//! Web: the same [`Run`] stepped on the main thread inside a per-frame time budget. The
//! rest of the app sees only [`Stepper`] and [`RunUpdate`].
//!
//! A job runs the case, then its resolution check, then its rounding probe, then the cells
//! of a map if one was asked for: the later work never delays the earlier, and a newer
//! case drops all of it.

use crate::case::Case;
use crate::sim::{Event, Outcome, Run, Sample, Summary};
use crate::study::{self, map::MapSpec, Item};
use std::collections::VecDeque;
use web_time::{Duration, Instant};

/// Steps per chunk between checks for cancellation and progress reports.
const CHUNK: u64 = 2000;

/// What a stepper reports about the run it was last given.
#[derive(Debug, Clone)]
pub enum RunUpdate {
    /// More of the run: samples and events since the last report, and how far it is.
    Progress {
        /// The run this belongs to.
        generation: u64,
        /// New samples, in order.
        samples: Vec<Sample>,
        /// New events, in order.
        events: Vec<Event>,
        /// Fraction of t_end reached.
        fraction: f64,
    },
    /// The run is over.
    Done {
        /// The run this belongs to.
        generation: u64,
        /// Its case, timeline and summary.
        outcome: Box<Outcome>,
        /// Wall time it took.
        elapsed: Duration,
    },
    /// One resolution check of the run: the same case at twice the nodes, or at half the
    /// step (they run after the run itself is done, so they never delay it).
    Checked {
        /// The run this belongs to.
        generation: u64,
        /// Which check this is.
        check: Check,
        /// The refined run's summary, or why it failed.
        result: Result<Box<Summary>, String>,
    },
    /// The rounding probe of the run: the same case rerun
    /// [`study::rounding::PROBES`] times with its time step moved by at most 1e-12 of
    /// itself (after the resolution check).
    Probed {
        /// The run this belongs to.
        generation: u64,
        /// The reruns' summaries, or why one failed.
        result: Result<Vec<Summary>, String>,
    },
    /// One cell of the map asked for with [`Stepper::start_map`].
    MapCell {
        /// The run this belongs to.
        generation: u64,
        /// The cell's index in its map.
        index: usize,
        /// Its run.
        item: Item,
    },
    /// The case could not be run, or its state went non-finite.
    Failed {
        /// The run this belongs to.
        generation: u64,
        /// Why.
        message: String,
    },
}

/// Cells of a map to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct MapRequest {
    /// The map.
    pub spec: MapSpec,
    /// The cells still wanted, in the order to run them.
    pub cells: Vec<usize>,
}

/// Runs cases for the app, newest first: starting a run abandons the one before.
pub trait Stepper {
    /// Starts running `case`; its updates carry `generation`.
    fn start(&mut self, generation: u64, case: Case);
    /// Asks for cells of a map of `case`, the case of run `generation`: after that run, its
    /// check and its probe if they are still going, at once if not. A newer [`Stepper::start`]
    /// cancels it.
    fn start_map(&mut self, generation: u64, case: Case, map: MapRequest);
    /// Updates that have arrived since the last call.
    fn poll(&mut self) -> Vec<RunUpdate>;
    /// Whether it wakes the app whenever it has news, so that the app need not draw every
    /// frame while it works (the web's pool of workers: a frame there is costly); `false`
    /// by default.
    fn wakes(&self) -> bool {
        false
    }
    /// Something the status line should say about how runs are stepped, once (the web's
    /// fallback from workers to frames); `None` by default.
    fn notice(&mut self) -> Option<String> {
        None
    }
}

/// A map being computed, one cell's run at a time.
struct MapJob {
    spec: MapSpec,
    case: Case,
    cells: VecDeque<usize>,
    current: Option<(usize, Run)>,
}

/// Refinement factor of the resolution checks: twice the nodes, half the step.
pub const CHECK_FACTOR: u32 = study::resolution::FACTOR;

/// A resolution check: what it refines. The Courant rule ties the step to the segments,
/// so the node check halves both; the step check halves the step alone and tells the
/// time error from the space error (docs/validation/convergence.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Check {
    /// The case at [`CHECK_FACTOR`] times the nodes, the step following the segments.
    Nodes,
    /// The case at its step over [`CHECK_FACTOR`], the nodes as given.
    Step,
}

impl Check {
    /// The checks, in the order they run.
    pub const ALL: [Check; 2] = [Check::Nodes, Check::Step];

    /// The check's case.
    pub fn case(self, case: &Case) -> Result<Case, crate::CaseError> {
        match self {
            Check::Nodes => study::resolution::nodes_case(case),
            Check::Step => study::resolution::step_case(case),
        }
    }
}

/// The rounding probe's reruns, one at a time.
struct Probe {
    cases: VecDeque<Case>,
    current: Option<Run>,
    summaries: Vec<Summary>,
}

impl Probe {
    /// The probe of `case`, or why its reruns cannot be made.
    fn new(case: &Case) -> Result<Self, String> {
        let cases = study::rounding::probe_cases(case, study::rounding::PROBES)?;
        Ok(Self {
            cases: cases.into(),
            current: None,
            summaries: Vec::new(),
        })
    }

    /// Steps the current rerun one chunk (starting the next if none is going); the
    /// summaries once every rerun is done, or why one failed.
    fn chunk(&mut self) -> Option<Result<Vec<Summary>, String>> {
        if self.current.is_none() {
            let Some(case) = self.cases.pop_front() else {
                return Some(Ok(std::mem::take(&mut self.summaries)));
            };
            match Run::new(&case) {
                Ok(run) => self.current = Some(run),
                Err(e) => return Some(Err(e.to_string())),
            }
        }
        let run = self.current.as_mut().expect("a rerun is going");
        if let Err(e) = run.advance(CHUNK) {
            return Some(Err(e.to_string()));
        }
        if run.is_finished() {
            self.summaries.push(run.summary());
            self.current = None;
            if self.cases.is_empty() {
                return Some(Ok(std::mem::take(&mut self.summaries)));
            }
        }
        None
    }
}

/// A run being stepped, with what of it has been reported, then its resolution check and
/// its rounding probe.
struct Job {
    generation: u64,
    /// The run (`None` in a job of map cells only).
    run: Option<Run>,
    sent_samples: usize,
    sent_events: usize,
    started: Instant,
    /// The resolution checks still to come (see [`Check`]), made once the run is done and
    /// stepped in turn: each check's run, or why it could not be made.
    checks: std::collections::VecDeque<(Check, Result<Run, String>)>,
    /// The rounding probe, made once the run is done and stepped after the check.
    probe: Option<Result<Probe, String>>,
    /// The run itself is done and reported.
    reported: bool,
    /// The map's cells, computed after the check and the probe.
    map: Option<MapJob>,
}

impl Job {
    fn new(generation: u64, case: Case) -> Result<Self, RunUpdate> {
        match Run::new(&case) {
            Ok(run) => Ok(Self {
                generation,
                run: Some(run),
                sent_samples: 0,
                sent_events: 0,
                started: Instant::now(),
                checks: Default::default(),
                probe: None,
                reported: false,
                map: None,
            }),
            Err(e) => Err(RunUpdate::Failed {
                generation,
                message: e.to_string(),
            }),
        }
    }

    /// A job of map cells only: the run, its check and its probe are already in.
    fn map_only(generation: u64, case: Case, map: MapRequest) -> Self {
        let mut job = Self {
            generation,
            run: None,
            sent_samples: 0,
            sent_events: 0,
            started: Instant::now(),
            checks: Default::default(),
            probe: None,
            reported: true,
            map: None,
        };
        job.add_map(case, map);
        job
    }

    /// Adds cells to compute after the check and the probe.
    fn add_map(&mut self, case: Case, map: MapRequest) {
        match &mut self.map {
            Some(m) if m.spec == map.spec && m.case == case => {
                for c in map.cells {
                    if !m.cells.contains(&c) && m.current.as_ref().is_none_or(|(i, _)| *i != c) {
                        m.cells.push_back(c);
                    }
                }
            }
            _ => {
                self.map = Some(MapJob {
                    spec: map.spec,
                    case,
                    cells: map.cells.into(),
                    current: None,
                })
            }
        }
    }

    /// Steps one chunk; returns the updates it makes and whether the job is over.
    fn chunk(&mut self) -> (Vec<RunUpdate>, bool) {
        if self.reported {
            if !self.checks.is_empty() {
                let (out, done) = self.check_chunk();
                if done {
                    self.checks.pop_front();
                }
                let over = self.checks.is_empty() && self.probe.is_none() && self.map_done();
                return (out, over);
            }
            if self.probe.is_some() {
                let out = self.probe_chunk();
                return (out, self.probe.is_none() && self.map_done());
            }
            return self.map_chunk();
        }
        let Some(run) = &mut self.run else {
            self.reported = true;
            return (Vec::new(), false);
        };
        if let Err(e) = run.advance(CHUNK) {
            // The run is lost, but a map asked of its case is not.
            self.reported = true;
            return (
                vec![RunUpdate::Failed {
                    generation: self.generation,
                    message: e.to_string(),
                }],
                self.map_done(),
            );
        }
        let tl = run.timeline();
        let mut out = vec![RunUpdate::Progress {
            generation: self.generation,
            samples: tl.samples[self.sent_samples..].to_vec(),
            events: tl.events[self.sent_events..].to_vec(),
            fraction: run.progress(),
        }];
        self.sent_samples = tl.samples.len();
        self.sent_events = tl.events.len();
        if !run.is_finished() {
            return (out, false);
        }
        out.push(RunUpdate::Done {
            generation: self.generation,
            outcome: Box::new(run.outcome()),
            elapsed: self.started.elapsed(),
        });
        self.reported = true;
        self.probe = Some(Probe::new(run.case()));
        let case = run.case().clone();
        self.checks = Check::ALL
            .into_iter()
            .map(|check| {
                let run = check.case(&case).and_then(|c| Run::new(&c));
                (check, run.map_err(|e| e.to_string()))
            })
            .collect();
        (out, false)
    }

    /// Steps the rounding probe one chunk; its update once it is done (and it is gone).
    fn probe_chunk(&mut self) -> Vec<RunUpdate> {
        let result = match &mut self.probe {
            None => return Vec::new(),
            Some(Err(e)) => Some(Err(e.clone())),
            Some(Ok(p)) => p.chunk(),
        };
        let Some(result) = result else {
            return Vec::new();
        };
        self.probe = None;
        vec![RunUpdate::Probed {
            generation: self.generation,
            result,
        }]
    }

    fn checked(&self, check: Check, result: Result<Box<Summary>, String>) -> RunUpdate {
        RunUpdate::Checked {
            generation: self.generation,
            check,
            result,
        }
    }

    /// Steps the first resolution check one chunk; whether it is over.
    fn check_chunk(&mut self) -> (Vec<RunUpdate>, bool) {
        let Some((check, run)) = self.checks.front_mut() else {
            return (Vec::new(), true);
        };
        let check = *check;
        let run = match run {
            Ok(run) => run,
            Err(e) => {
                let e = e.clone();
                return (vec![self.checked(check, Err(e))], true);
            }
        };
        if let Err(e) = run.advance(CHUNK) {
            return (vec![self.checked(check, Err(e.to_string()))], true);
        }
        if !run.is_finished() {
            return (Vec::new(), false);
        }
        let summary = Box::new(run.summary());
        (vec![self.checked(check, Ok(summary))], true)
    }

    /// Whether no map cell is left.
    fn map_done(&self) -> bool {
        self.map
            .as_ref()
            .is_none_or(|m| m.cells.is_empty() && m.current.is_none())
    }

    /// Steps the map's current cell one chunk (starting the next cell if none is going).
    fn map_chunk(&mut self) -> (Vec<RunUpdate>, bool) {
        let generation = self.generation;
        let Some(m) = &mut self.map else {
            return (Vec::new(), true);
        };
        let cell = |index: usize, item: Item| RunUpdate::MapCell {
            generation,
            index,
            item,
        };
        if m.current.is_none() {
            let Some(i) = m.cells.pop_front() else {
                return (Vec::new(), true);
            };
            match m.spec.case(&m.case, i).and_then(|c| Run::new(&c)) {
                Ok(run) => m.current = Some((i, run)),
                Err(e) => {
                    let u = cell(i, Item::failed(e.to_string()));
                    return (vec![u], m.cells.is_empty());
                }
            }
        }
        let (i, run) = m.current.as_mut().expect("a cell is going");
        let i = *i;
        let item = match run.advance(CHUNK) {
            Err(e) => Item::failed(e.to_string()),
            Ok(_) if run.is_finished() => Item::from_summary(&run.summary()),
            Ok(_) => return (Vec::new(), false),
        };
        m.current = None;
        (vec![cell(i, item)], m.cells.is_empty())
    }
}

/// Steps on the caller's thread, at most `budget` of wall time per [`Stepper::poll`]: the
/// web build's stepper (no threads there), usable anywhere.
pub struct FrameStepper {
    job: Option<Job>,
    pending: Vec<RunUpdate>,
    budget: Duration,
}

impl FrameStepper {
    /// A stepper that spends at most `budget` per poll.
    pub fn new(budget: Duration) -> Self {
        Self {
            job: None,
            pending: Vec::new(),
            budget,
        }
    }
}

impl Stepper for FrameStepper {
    fn start(&mut self, generation: u64, case: Case) {
        match Job::new(generation, case) {
            Ok(job) => self.job = Some(job),
            Err(failed) => {
                self.job = None;
                self.pending.push(failed);
            }
        }
    }

    fn start_map(&mut self, generation: u64, case: Case, map: MapRequest) {
        match &mut self.job {
            Some(job) if job.generation == generation => job.add_map(case, map),
            _ => self.job = Some(Job::map_only(generation, case, map)),
        }
    }

    fn poll(&mut self) -> Vec<RunUpdate> {
        let mut out = std::mem::take(&mut self.pending);
        let start = Instant::now();
        while let Some(job) = &mut self.job {
            let (updates, done) = job.chunk();
            out.extend(updates);
            if done {
                self.job = None;
            }
            if start.elapsed() >= self.budget {
                break;
            }
        }
        out
    }
}

#[cfg(not(target_arch = "wasm32"))]
pub use native::ThreadStepper;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use super::{Job, MapRequest, RunUpdate, Stepper};
    use crate::case::Case;
    use std::collections::VecDeque;
    use std::sync::atomic::{AtomicU64, Ordering};
    use std::sync::mpsc::{channel, Receiver, Sender};
    use std::sync::Arc;

    /// What the app sends the thread.
    enum Msg {
        Run(u64, Case),
        Map(u64, Case, MapRequest),
    }

    /// Steps on a background thread named `linesail-sim`; `wake` is called whenever an
    /// update is ready (the app passes a repaint request).
    pub struct ThreadStepper {
        jobs: Sender<Msg>,
        updates: Receiver<RunUpdate>,
        latest: Arc<AtomicU64>,
    }

    impl ThreadStepper {
        /// Starts the thread.
        pub fn new(wake: impl Fn() + Send + 'static) -> Self {
            let (jobs, job_rx) = channel::<Msg>();
            let (tx, updates) = channel();
            let latest = Arc::new(AtomicU64::new(0));
            let current = latest.clone();
            std::thread::Builder::new()
                .name("linesail-sim".into())
                .spawn(move || worker(job_rx, tx, current, wake))
                .expect("the simulation thread starts");
            Self {
                jobs,
                updates,
                latest,
            }
        }
    }

    /// Moves what has arrived into `queue`, attaching maps asked of `job`'s run to it.
    fn take_in(rx: &Receiver<Msg>, queue: &mut VecDeque<Msg>, job: Option<&mut Job>) {
        queue.extend(rx.try_iter());
        // Only the newest run matters, with the maps asked of it after it.
        if let Some(k) = queue.iter().rposition(|m| matches!(m, Msg::Run(..))) {
            queue.drain(..k);
        }
        if let Some(job) = job {
            let g = job.generation;
            let mut rest = VecDeque::new();
            for m in queue.drain(..) {
                match m {
                    Msg::Map(mg, case, req) if mg == g => job.add_map(case, req),
                    other => rest.push_back(other),
                }
            }
            *queue = rest;
        }
    }

    fn worker(jobs: Receiver<Msg>, tx: Sender<RunUpdate>, latest: Arc<AtomicU64>, wake: impl Fn()) {
        let mut queue: VecDeque<Msg> = VecDeque::new();
        loop {
            if queue.is_empty() {
                match jobs.recv() {
                    Ok(m) => queue.push_back(m),
                    Err(_) => return,
                }
            }
            take_in(&jobs, &mut queue, None);
            let mut job = match queue.pop_front().expect("a message") {
                Msg::Run(generation, case) => match Job::new(generation, case) {
                    Ok(job) => job,
                    Err(failed) => {
                        let _ = tx.send(failed);
                        wake();
                        continue;
                    }
                },
                Msg::Map(generation, case, req) => Job::map_only(generation, case, req),
            };
            take_in(&jobs, &mut queue, Some(&mut job));
            loop {
                if latest.load(Ordering::Acquire) != job.generation {
                    break; // a newer case is waiting: drop this run
                }
                let (updates, done) = job.chunk();
                for u in updates {
                    if tx.send(u).is_err() {
                        return;
                    }
                }
                wake();
                // Maps asked while this job ran join it before it can end.
                take_in(&jobs, &mut queue, Some(&mut job));
                if done && job.map_done() {
                    break;
                }
            }
        }
    }

    impl Stepper for ThreadStepper {
        fn start(&mut self, generation: u64, case: Case) {
            self.latest.store(generation, Ordering::Release);
            let _ = self.jobs.send(Msg::Run(generation, case));
        }

        fn start_map(&mut self, generation: u64, case: Case, map: MapRequest) {
            let _ = self.jobs.send(Msg::Map(generation, case, map));
        }

        fn poll(&mut self) -> Vec<RunUpdate> {
            self.updates.try_iter().collect()
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    fn drain(s: &mut dyn Stepper, generation: u64) -> Box<Outcome> {
        for _ in 0..100_000 {
            for u in s.poll() {
                match u {
                    RunUpdate::Done {
                        generation: g,
                        outcome,
                        ..
                    } if g == generation => return outcome,
                    RunUpdate::Failed { message, .. } => panic!("{message}"),
                    _ => {}
                }
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        panic!("no result");
    }

    #[test]
    fn both_steppers_give_the_library_result() {
        let case = crate::case::builtin("ground").unwrap();
        let direct = crate::run(&case).unwrap();
        let mut frame = FrameStepper::new(Duration::from_millis(2));
        frame.start(1, case.clone());
        assert_eq!(drain(&mut frame, 1).summary, direct.summary);
        #[cfg(not(target_arch = "wasm32"))]
        {
            let mut thread = ThreadStepper::new(|| {});
            thread.start(7, case);
            assert_eq!(drain(&mut thread, 7).summary, direct.summary);
        }
    }

    #[test]
    fn progress_streams_the_whole_timeline() {
        let case = crate::case::builtin("f111").unwrap();
        let mut s = FrameStepper::new(Duration::from_micros(1));
        s.start(3, case);
        let mut samples = Vec::new();
        let mut reports = 0;
        let outcome = loop {
            let mut done = None;
            for u in s.poll() {
                match u {
                    RunUpdate::Progress { samples: new, .. } => {
                        reports += 1;
                        samples.extend(new);
                    }
                    RunUpdate::Done { outcome, .. } => done = Some(outcome),
                    RunUpdate::Checked { .. } | RunUpdate::Probed { .. } => {}
                    RunUpdate::MapCell { .. } => panic!("no map was asked for"),
                    RunUpdate::Failed { message, .. } => panic!("{message}"),
                }
            }
            if let Some(o) = done {
                break o;
            }
        };
        assert!(reports > 5, "{reports} reports");
        assert_eq!(samples, outcome.timeline.samples);
    }

    #[test]
    fn a_newer_start_replaces_the_older_run() {
        let f111 = crate::case::builtin("f111").unwrap();
        let ground = crate::case::builtin("ground").unwrap();
        let mut s = FrameStepper::new(Duration::from_millis(50));
        s.start(1, f111);
        s.start(2, ground.clone());
        let out = drain(&mut s, 2);
        assert_eq!(out.case, ground);
    }

    /// Polls `s` until an update of kind `last` (done, checked or probed) comes: the kinds
    /// in the order they came, and that last update.
    fn poll_until(s: &mut FrameStepper, last: &str) -> (Vec<&'static str>, RunUpdate) {
        let mut kinds = Vec::new();
        loop {
            for u in s.poll() {
                let kind = match &u {
                    RunUpdate::Done { .. } => "done",
                    RunUpdate::Checked { .. } => "checked",
                    RunUpdate::Probed { .. } => "probed",
                    RunUpdate::Failed { message, .. } => panic!("{message}"),
                    _ => continue,
                };
                kinds.push(kind);
                if kind == last {
                    return (kinds, u);
                }
            }
        }
    }

    #[test]
    fn the_resolution_check_follows_the_run_at_twice_the_nodes() {
        let case = crate::case::builtin("ground").unwrap();
        let fine = crate::run(&study::refined(&case, CHECK_FACTOR).unwrap()).unwrap();
        let half = crate::run(&study::refined_step(&case, CHECK_FACTOR).unwrap()).unwrap();
        let mut s = FrameStepper::new(Duration::from_millis(2));
        s.start(5, case);
        let (order, last) = poll_until(&mut s, "checked");
        let RunUpdate::Checked {
            generation: 5,
            check: Check::Nodes,
            result,
        } = last
        else {
            panic!("not the node check of run 5");
        };
        let checked = result.unwrap();
        assert_eq!(order, ["done", "checked"]);
        assert_eq!(*checked, fine.summary);
        assert_eq!(checked.line_nodes, 60);
        // Then the step check: the nodes as given, at half the step.
        let (_, last) = poll_until(&mut s, "checked");
        let RunUpdate::Checked {
            generation: 5,
            check: Check::Step,
            result,
        } = last
        else {
            panic!("not the step check of run 5");
        };
        let checked = result.unwrap();
        assert_eq!(*checked, half.summary);
        assert_eq!(checked.line_nodes, 30);
        assert_eq!(checked.dt_s, fine.summary.dt_s);
        assert!((checked.courant - 0.125).abs() < 1e-12);
    }

    #[test]
    fn the_rounding_probe_follows_the_check_with_the_probe_s_reruns() {
        let case = crate::case::builtin("ground").unwrap();
        let reruns: Vec<Summary> = study::rounding::probe_cases(&case, study::rounding::PROBES)
            .unwrap()
            .iter()
            .map(|c| crate::run(c).unwrap().summary)
            .collect();
        let mut s = FrameStepper::new(Duration::from_millis(2));
        s.start(6, case);
        let (order, last) = poll_until(&mut s, "probed");
        let RunUpdate::Probed {
            generation: 6,
            result,
        } = last
        else {
            panic!("not the probe of run 6");
        };
        let probed = result.unwrap();
        assert_eq!(order, ["done", "checked", "checked", "probed"]);
        assert_eq!(probed.len(), study::rounding::PROBES);
        assert_eq!(probed, reruns);
        // Each rerun's step differs from the run's, by at most 1e-12 of it.
        assert!(probed
            .iter()
            .all(|p| p.courant != 0.25 && (p.courant / 0.25 - 1.0).abs() <= 1.0000001e-12));
    }

    /// A 3 x 2 map of angle of attack and pilot factor, every cell wanted.
    pub(crate) fn small_map() -> MapRequest {
        let spec = MapSpec {
            x: study::Axis {
                path: "flight.aoa_deg".into(),
                lo: 0.0,
                hi: 30.0,
                n: 3,
            },
            y: study::Axis {
                path: "pilot.cds_scale".into(),
                lo: 1.0,
                hi: 4.0,
                n: 2,
            },
            metric: study::map::DEFAULT_METRIC.into(),
        };
        MapRequest {
            spec,
            cells: (0..6).collect(),
        }
    }

    /// Polls until `n` map cells of `generation` are in; every update in order.
    fn until_cells(s: &mut dyn Stepper, generation: u64, n: usize) -> Vec<RunUpdate> {
        let mut all = Vec::new();
        for _ in 0..200_000 {
            all.extend(s.poll());
            let cells = all
                .iter()
                .filter(
                    |u| matches!(u, RunUpdate::MapCell { generation: g, .. } if *g == generation),
                )
                .count();
            if cells >= n {
                return all;
            }
            std::thread::sleep(Duration::from_micros(200));
        }
        panic!("the map never finished");
    }

    #[test]
    fn the_map_follows_the_run_and_its_check_on_both_steppers() {
        let case = crate::case::builtin("f111").unwrap();
        let req = small_map();
        let want: Vec<Item> = (0..6).map(|i| req.spec.run_cell(&case, i)).collect();
        let frame = FrameStepper::new(Duration::from_millis(5));
        let mut steppers: Vec<Box<dyn Stepper>> = vec![Box::new(frame)];
        #[cfg(not(target_arch = "wasm32"))]
        steppers.push(Box::new(ThreadStepper::new(|| {})));
        for s in &mut steppers {
            s.start(1, case.clone());
            s.start_map(1, case.clone(), req.clone());
            let all = until_cells(s.as_mut(), 1, 6);
            let kinds: Vec<&str> = all
                .iter()
                .filter_map(|u| match u {
                    RunUpdate::Done { .. } => Some("done"),
                    RunUpdate::Checked { .. } => Some("checked"),
                    RunUpdate::MapCell { .. } => Some("cell"),
                    _ => None,
                })
                .collect();
            assert_eq!(
                kinds,
                ["done", "checked", "checked", "cell", "cell", "cell", "cell", "cell", "cell"]
            );
            for u in &all {
                if let RunUpdate::MapCell { index, item, .. } = u {
                    assert_eq!(item, &want[*index], "cell {index}");
                }
            }
            // Asked again once the job is over, a map runs alone.
            s.start_map(
                1,
                case.clone(),
                MapRequest {
                    spec: req.spec.clone(),
                    cells: vec![4],
                },
            );
            let again = until_cells(s.as_mut(), 1, 1);
            assert!(again
                .iter()
                .all(|u| matches!(u, RunUpdate::MapCell { index: 4, .. })));
        }
    }

    #[test]
    fn a_newer_case_cancels_the_map_in_flight() {
        let f111 = crate::case::builtin("f111").unwrap();
        let ground = crate::case::builtin("ground").unwrap();
        let mut s = FrameStepper::new(Duration::from_millis(2));
        s.start(1, f111.clone());
        s.start_map(1, f111, small_map());
        until_cells(&mut s, 1, 1);
        s.start(2, ground.clone());
        let mut rest = Vec::new();
        let out = loop {
            let mut done = None;
            for u in s.poll() {
                if let RunUpdate::Done {
                    generation: 2,
                    outcome,
                    ..
                } = &u
                {
                    done = Some(outcome.clone());
                }
                rest.push(u);
            }
            if let Some(o) = done {
                break o;
            }
        };
        assert_eq!(out.case, ground);
        for _ in 0..2000 {
            rest.extend(s.poll());
        }
        assert!(
            !rest.iter().any(|u| matches!(u, RunUpdate::MapCell { .. })),
            "a cell of the cancelled map came after the new case"
        );
    }

    #[test]
    fn a_bad_case_reports_failure() {
        let mut c = crate::case::builtin("ground").unwrap();
        c.lines.nodes = 0;
        let mut s = FrameStepper::new(Duration::from_millis(5));
        s.start(4, c);
        let u = s.poll();
        assert!(
            matches!(&u[0], RunUpdate::Failed { generation: 4, message } if message.contains("lines.nodes"))
        );
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn the_thread_abandons_a_stale_run_after_the_chunk_in_hand() {
        use std::sync::{mpsc, Mutex};
        // The worker calls `wake` after each chunk; here `wake` waits at a gate until the
        // test has started a newer run, so the thread is caught between two chunks of the
        // old one, deterministically.
        let (open, gate) = mpsc::channel::<()>();
        let gate = Mutex::new(gate);
        let mut s = ThreadStepper::new(move || {
            let _ = gate.lock().unwrap().recv_timeout(Duration::from_secs(10));
        });
        let f111 = crate::case::builtin("f111").unwrap();
        let steps = crate::model::Model::new(&f111).unwrap().max_steps;
        assert!(steps > 3 * CHUNK, "the old run needs several chunks");
        let ground = crate::case::builtin("ground").unwrap();
        s.start(1, f111);
        // Wait for the first chunk's report: the worker is now at the gate.
        let first = loop {
            let u = s.poll();
            if !u.is_empty() {
                break u;
            }
            std::thread::sleep(Duration::from_millis(1));
        };
        assert!(
            matches!(first[..], [RunUpdate::Progress { generation: 1, .. }]),
            "{first:?}"
        );
        s.start(2, ground.clone());
        drop(open); // the gate stays open from now on
                    // Everything the thread sends until the new run's check: the new run, whole, and
                    // nothing more of the old one.
        let mut rest = Vec::new();
        for _ in 0..20_000 {
            rest.extend(s.poll());
            if rest.iter().any(|u| matches!(u, RunUpdate::Checked { .. })) {
                break;
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        assert!(rest
            .iter()
            .any(|u| matches!(u, RunUpdate::Checked { generation: 2, .. })));
        let done = rest.iter().find_map(|u| match u {
            RunUpdate::Done {
                generation: 2,
                outcome,
                ..
            } => Some(outcome),
            _ => None,
        });
        assert_eq!(done.unwrap().case, ground);
        let stale = rest.iter().filter(|u| {
            matches!(
                u,
                RunUpdate::Progress { generation: 1, .. }
                    | RunUpdate::Done { generation: 1, .. }
                    | RunUpdate::Checked { generation: 1, .. }
            )
        });
        assert_eq!(stale.count(), 0);
    }
}
