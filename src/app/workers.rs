//! The web's stepper: the app's runs as jobs for a pool of Web Workers (docs/guide/web.md,
//! "Workers"). A run, each resolution check, each of the rounding probe's reruns and each Map
//! cell is a job ([`linesail_study::job`]); the workers step them in the worker module while
//! the page only draws. The run's samples stream back in chunks, so the view and the plots
//! grow as they do on the desktop.
//!
//! What the app sees is the [`Stepper`] it sees natively, in the same order: a run's
//! `Checked` and `Probed` come after its `Done`, whatever order the pool finishes them in.
//! A newer run cancels every job of the older one (a worker busy with one is stopped), so
//! nothing of a superseded run reaches the view. Where workers cannot start, the pool steps
//! the same jobs on the page's thread between frames, from the same worker module (so the
//! app's module carries no stepping of its own), and the stepper says so once
//! ([`Stepper::notice`]).

use super::runner::{Check, MapRequest, RunUpdate, Stepper};

use crate::case::{self, Case};
use crate::sim::{flat, Event, Outcome, Sample, Summary, Timeline};
use crate::study::{self, map::MapSpec, Item};
use linesail_study::job::{Job, Reply};
use std::collections::BTreeMap;
use web_time::Instant;

/// How urgent a job is: the pool starts the most urgent first, in the order posted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Priority {
    /// A run: what the view waits for.
    Run = 0,
    /// A resolution check or a probe rerun.
    Check = 1,
    /// A Map cell.
    Cell = 2,
}

/// Where the jobs go: the page's pool of workers, or an in-process one in tests.
pub trait Pool {
    /// Whether it wakes the app when a reply lands (so the app need not draw every frame
    /// while jobs are out). `false` by default.
    fn wakes(&self) -> bool {
        false
    }
    /// Queues job `id`: `job` on the case written as `case_ron`.
    fn post(&mut self, id: u64, job: Job, priority: Priority, case_ron: &str);
    /// Drops job `id`, stopping the worker that has it.
    fn cancel(&mut self, id: u64);
    /// The replies that have arrived, with their jobs' ids, in order.
    fn take(&mut self) -> Vec<(u64, Reply)>;
    /// Why the workers could not start, once that is known: the pool then steps its jobs
    /// on the page's thread.
    fn broken(&self) -> Option<String>;
}

/// What a job out in the pool is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Task {
    Run,
    Check(Check),
    Probe(usize),
    Cell(usize),
}

/// The run being streamed: what the `Done` is built from.
struct Streaming {
    case: Case,
    timeline: Timeline,
    started: Instant,
    done: bool,
}

/// A stepper whose jobs run in a [`Pool`].
pub struct WorkerStepper<P: Pool> {
    pool: P,
    generation: u64,
    next_id: u64,
    out: BTreeMap<u64, Task>,
    run: Option<Streaming>,
    /// `Checked` and `Probed` that came before the run's `Done`.
    held: Vec<RunUpdate>,
    /// The probe's reruns back so far, by index, and how many there are.
    probe: (Vec<Option<Summary>>, usize),
    /// The map being computed: its spec and case.
    map: Option<(MapSpec, Case)>,
    pending: Vec<RunUpdate>,
    /// Whether the pool's word on its workers is said.
    noticed: bool,
}

impl<P: Pool> WorkerStepper<P> {
    /// A stepper posting to `pool`.
    pub fn new(pool: P) -> Self {
        Self {
            pool,
            generation: 0,
            next_id: 0,
            out: BTreeMap::new(),
            run: None,
            held: Vec::new(),
            probe: (Vec::new(), 0),
            map: None,
            pending: Vec::new(),
            noticed: false,
        }
    }

    fn post(&mut self, task: Task, job: Job, case: &Case) {
        self.next_id += 1;
        let priority = match task {
            Task::Run => Priority::Run,
            Task::Check(_) | Task::Probe(_) => Priority::Check,
            Task::Cell(_) => Priority::Cell,
        };
        self.pool
            .post(self.next_id, job, priority, &case::to_ron(case));
        self.out.insert(self.next_id, task);
    }

    /// Cancels the jobs out that `drop` picks.
    fn cancel_where(&mut self, drop: impl Fn(Task) -> bool) {
        let ids: Vec<u64> = self
            .out
            .iter()
            .filter(|(_, t)| drop(**t))
            .map(|(id, _)| *id)
            .collect();
        for id in ids {
            self.pool.cancel(id);
            self.out.remove(&id);
        }
    }

    /// An update of the run's checks or probe: at once if the run is done, else held.
    fn after_run(&mut self, u: RunUpdate) {
        if self.run.as_ref().is_none_or(|r| r.done) {
            self.pending.push(u);
        } else {
            self.held.push(u);
        }
    }

    fn map_cells(&mut self, map: MapRequest) {
        let Some((spec, case)) = self.map.clone() else {
            return;
        };
        for i in map.cells {
            if self.out.values().any(|t| *t == Task::Cell(i)) {
                continue;
            }
            match spec.case(&case, i) {
                Ok(c) => self.post(Task::Cell(i), Job::Summary, &c),
                Err(e) => self.pending.push(RunUpdate::MapCell {
                    generation: self.generation,
                    index: i,
                    item: Item::failed(e.to_string()),
                }),
            }
        }
    }

    /// Takes in one reply of job `id`.
    fn absorb(&mut self, id: u64, reply: Reply) {
        let Some(&task) = self.out.get(&id) else {
            return; // a cancelled job's last words
        };
        if reply.is_last() {
            self.out.remove(&id);
        }
        let generation = self.generation;
        match (task, reply) {
            (
                Task::Run,
                Reply::Progress {
                    samples,
                    events,
                    fraction,
                },
            ) => self.progress(&samples, &events, fraction),
            (Task::Run, Reply::Done { filtered, summary }) => self.done(&filtered, &summary),
            (Task::Run, Reply::Failed(message)) => self.run_failed(message),
            (Task::Run, Reply::Summary(_)) => {}
            (Task::Check(check), reply) => {
                let result = summary_of(reply).map(Box::new);
                self.after_run(RunUpdate::Checked {
                    generation,
                    check,
                    result,
                });
            }
            (Task::Probe(i), reply) => self.probed(i, summary_of(reply)),
            (Task::Cell(index), reply) => {
                let item = match summary_of(reply) {
                    Ok(s) => Item::from_summary(&s),
                    Err(e) => Item::failed(e),
                };
                self.pending.push(RunUpdate::MapCell {
                    generation,
                    index,
                    item,
                });
            }
        }
    }

    /// More of the run: its samples and events, flat.
    fn progress(&mut self, samples: &[f64], events: &[f64], fraction: f64) {
        let got = flat::decode::<Vec<Sample>>(samples)
            .and_then(|s| Ok((s, flat::decode::<Vec<Event>>(events)?)));
        match got {
            Ok((samples, events)) => {
                if let Some(r) = &mut self.run {
                    r.timeline.samples.extend(samples.iter().cloned());
                    r.timeline.events.extend(events.iter().copied());
                }
                self.pending.push(RunUpdate::Progress {
                    generation: self.generation,
                    samples,
                    events,
                    fraction,
                });
            }
            Err(e) => self.run_failed(e.to_string()),
        }
    }

    /// The run is over: its timeline is the samples streamed, with the filtered riser
    /// tension that needed the whole record; the checks and the probe held for it follow.
    fn done(&mut self, filtered: &[f64], summary: &[f64]) {
        let got = flat::decode::<Vec<Option<f64>>>(filtered)
            .and_then(|f| Ok((f, flat::decode::<Summary>(summary)?)));
        let Some(r) = self.run.as_mut() else {
            return;
        };
        match got {
            Ok((filtered, summary)) => {
                let mut timeline = std::mem::take(&mut r.timeline);
                for (s, f) in timeline.samples.iter_mut().zip(filtered) {
                    s.riser_tension_filtered_lb = f;
                }
                r.done = true;
                self.pending.push(RunUpdate::Done {
                    generation: self.generation,
                    outcome: Box::new(Outcome {
                        case: r.case.clone(),
                        timeline,
                        summary,
                    }),
                    elapsed: r.started.elapsed(),
                });
                self.pending.append(&mut self.held);
            }
            Err(e) => self.run_failed(e.to_string()),
        }
    }

    /// Rerun `i` of the rounding probe is back: the probe is in once all are, and lost
    /// with the first that fails.
    fn probed(&mut self, i: usize, got: Result<Summary, String>) {
        let generation = self.generation;
        match got {
            Ok(s) => {
                self.probe.0[i] = Some(s);
                if self.probe.0.iter().all(Option::is_some) && self.probe.1 > 0 {
                    let all = std::mem::take(&mut self.probe.0).into_iter().flatten();
                    self.probe.1 = 0;
                    self.after_run(RunUpdate::Probed {
                        generation,
                        result: Ok(all.collect()),
                    });
                }
            }
            Err(e) => {
                self.cancel_where(|t| matches!(t, Task::Probe(_)));
                self.probe = (Vec::new(), 0);
                self.after_run(RunUpdate::Probed {
                    generation,
                    result: Err(e),
                });
            }
        }
    }

    /// The run is lost: so are its checks and its probe, but not a map asked of its case.
    fn run_failed(&mut self, message: String) {
        self.cancel_where(|t| matches!(t, Task::Run | Task::Check(_) | Task::Probe(_)));
        self.run = None;
        self.held.clear();
        self.probe = (Vec::new(), 0);
        self.pending.push(RunUpdate::Failed {
            generation: self.generation,
            message,
        });
    }
}

/// The summary a `Summary` reply carries, or why there is none.
fn summary_of(reply: Reply) -> Result<Summary, String> {
    match reply {
        Reply::Summary(s) => flat::decode(&s).map_err(|e| e.to_string()),
        Reply::Failed(e) => Err(e),
        // Not a summary job's reply: a worker that answered another job.
        Reply::Progress { .. } | Reply::Done { .. } => {
            Err("a summary job replied with a run's records".into())
        }
    }
}

impl<P: Pool> Stepper for WorkerStepper<P> {
    fn start(&mut self, generation: u64, case: Case) {
        self.cancel_where(|_| true);
        self.generation = generation;
        self.held.clear();
        self.map = None;
        self.run = Some(Streaming {
            case: case.clone(),
            timeline: Timeline::default(),
            started: Instant::now(),
            done: false,
        });
        self.post(Task::Run, Job::Run, &case);
        for check in Check::ALL {
            match check.case(&case) {
                Ok(c) => self.post(Task::Check(check), Job::Summary, &c),
                Err(e) => self.held.push(RunUpdate::Checked {
                    generation,
                    check,
                    result: Err(e.to_string()),
                }),
            }
        }
        match study::rounding::probe_cases(&case, study::rounding::PROBES) {
            Ok(cases) => {
                self.probe = (vec![None; cases.len()], cases.len());
                for (i, c) in cases.iter().enumerate() {
                    self.post(Task::Probe(i), Job::Summary, c);
                }
            }
            Err(e) => {
                self.probe = (Vec::new(), 0);
                self.held.push(RunUpdate::Probed {
                    generation,
                    result: Err(e),
                });
            }
        }
    }

    fn start_map(&mut self, generation: u64, case: Case, map: MapRequest) {
        if generation != self.generation {
            // A map of a run this stepper was not given: it alone is wanted.
            self.cancel_where(|_| true);
            self.generation = generation;
            self.run = None;
            self.held.clear();
            self.map = None;
        }
        if self
            .map
            .as_ref()
            .is_none_or(|(s, c)| *s != map.spec || *c != case)
        {
            self.cancel_where(|t| matches!(t, Task::Cell(_)));
            self.map = Some((map.spec.clone(), case));
        }
        self.map_cells(map);
    }

    fn poll(&mut self) -> Vec<RunUpdate> {
        for (id, reply) in self.pool.take() {
            self.absorb(id, reply);
        }
        std::mem::take(&mut self.pending)
    }

    fn wakes(&self) -> bool {
        self.pool.wakes()
    }

    fn notice(&mut self) -> Option<String> {
        if self.noticed {
            return None;
        }
        let why = self.pool.broken()?;
        self.noticed = true;
        Some(format!(
            "{why}: the simulation steps on the page between frames, which is slower"
        ))
    }
}

#[cfg(target_arch = "wasm32")]
pub use js::JsPool;

/// The page's pool (index.html, `linesailPool`), shared by every stepper of the page.
#[cfg(target_arch = "wasm32")]
mod js {
    use super::{Job, Pool, Priority, Reply};
    use std::sync::atomic::{AtomicU32, Ordering};
    use wasm_bindgen::prelude::*;

    #[wasm_bindgen]
    extern "C" {
        #[wasm_bindgen(js_namespace = linesailPool, js_name = post)]
        fn pool_post(owner: u32, id: f64, job: &str, priority: u32, case: &str);
        #[wasm_bindgen(js_namespace = linesailPool, js_name = cancel)]
        fn pool_cancel(owner: u32, id: f64);
        #[wasm_bindgen(js_namespace = linesailPool, js_name = take)]
        fn pool_take(owner: u32) -> js_sys::Array;
        #[wasm_bindgen(js_namespace = linesailPool, js_name = broken)]
        fn pool_broken() -> Option<String>;
        #[wasm_bindgen(js_namespace = linesailPool, js_name = onNews)]
        fn pool_on_news(owner: u32, wake: &Closure<dyn Fn()>);
    }

    /// Steppers share the page's pool; each reads only its own replies.
    static OWNERS: AtomicU32 = AtomicU32::new(0);

    /// The page's pool, as one stepper sees it.
    #[derive(Debug)]
    pub struct JsPool {
        owner: u32,
    }

    impl JsPool {
        /// The pool, calling `wake` whenever a reply of this stepper's lands.
        pub fn new(wake: impl Fn() + 'static) -> Self {
            let owner = OWNERS.fetch_add(1, Ordering::Relaxed);
            let wake = Closure::<dyn Fn()>::new(wake);
            pool_on_news(owner, &wake);
            // The page keeps it for the page's life, as the stepper lives as long.
            wake.forget();
            Self { owner }
        }
    }

    fn get(o: &JsValue, key: &str) -> JsValue {
        js_sys::Reflect::get(o, &key.into()).unwrap_or(JsValue::UNDEFINED)
    }

    fn list(o: &JsValue, key: &str) -> Vec<f64> {
        get(o, key)
            .dyn_into::<js_sys::Float64Array>()
            .map(|a| a.to_vec())
            .unwrap_or_default()
    }

    /// One message of a worker as its reply.
    fn reply(m: &JsValue) -> Reply {
        match get(m, "kind").as_string().as_deref() {
            Some("progress") => Reply::Progress {
                samples: list(m, "samples"),
                events: list(m, "events"),
                fraction: get(m, "fraction").as_f64().unwrap_or(0.0),
            },
            Some("done") => Reply::Done {
                filtered: list(m, "filtered"),
                summary: list(m, "summary"),
            },
            Some("summary") => Reply::Summary(list(m, "summary")),
            _ => Reply::Failed(
                get(m, "error")
                    .as_string()
                    .unwrap_or_else(|| "the worker gave no reason".into()),
            ),
        }
    }

    impl Pool for JsPool {
        fn wakes(&self) -> bool {
            true
        }
        fn post(&mut self, id: u64, job: Job, priority: Priority, case_ron: &str) {
            pool_post(self.owner, id as f64, job.name(), priority as u32, case_ron);
        }
        fn cancel(&mut self, id: u64) {
            pool_cancel(self.owner, id as f64);
        }
        fn take(&mut self) -> Vec<(u64, Reply)> {
            pool_take(self.owner)
                .iter()
                .map(|m| (get(&m, "id").as_f64().unwrap_or(0.0) as u64, reply(&m)))
                .collect()
        }
        fn broken(&self) -> Option<String> {
            pool_broken()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::runner::FrameStepper;
    use web_time::Duration;

    /// The pool in process: each `take` runs the most urgent queued job whole, through
    /// the worker's own code ([`linesail_study::job::work`]), as one worker would.
    #[derive(Default)]
    struct LocalPool {
        queue: Vec<(u64, Job, Priority, String)>,
        broken: Option<String>,
        ran: Vec<(u64, Priority)>,
    }

    impl Pool for LocalPool {
        fn post(&mut self, id: u64, job: Job, priority: Priority, case_ron: &str) {
            self.queue.push((id, job, priority, case_ron.to_string()));
        }
        fn cancel(&mut self, id: u64) {
            self.queue.retain(|j| j.0 != id);
        }
        fn take(&mut self) -> Vec<(u64, Reply)> {
            let Some(k) = (0..self.queue.len()).min_by_key(|&k| (self.queue[k].2, k)) else {
                return Vec::new();
            };
            let (id, job, priority, ron) = self.queue.remove(k);
            self.ran.push((id, priority));
            let mut out = Vec::new();
            linesail_study::job::work(job, &ron, |r| out.push((id, r)));
            out
        }
        fn broken(&self) -> Option<String> {
            self.broken.clone()
        }
    }

    fn pool() -> LocalPool {
        LocalPool::default()
    }

    fn drain(s: &mut dyn Stepper, until: impl Fn(&[RunUpdate]) -> bool) -> Vec<RunUpdate> {
        let mut all = Vec::new();
        for _ in 0..2_000_000 {
            all.extend(s.poll());
            if until(&all) {
                return all;
            }
        }
        panic!("the stepper did not finish: {} updates", all.len())
    }

    fn kinds(us: &[RunUpdate]) -> Vec<&'static str> {
        us.iter()
            .map(|u| match u {
                RunUpdate::Progress { .. } => "progress",
                RunUpdate::Done { .. } => "done",
                RunUpdate::Checked { .. } => "checked",
                RunUpdate::Probed { .. } => "probed",
                RunUpdate::MapCell { .. } => "cell",
                RunUpdate::Failed { .. } => "failed",
            })
            .collect()
    }

    fn probed(us: &[RunUpdate]) -> bool {
        us.iter().any(|u| matches!(u, RunUpdate::Probed { .. }))
    }

    /// The run, its checks and its probe come back as the frame stepper gives them, bit
    /// for bit, in the same order of kinds (the run's progress aside).
    #[test]
    fn the_workers_give_the_frame_stepper_s_updates() {
        let case = case::builtin("f111").unwrap();
        let mut w = WorkerStepper::new(pool());
        let mut f = FrameStepper::new(Duration::from_secs(60));
        w.start(1, case.clone());
        f.start(1, case);
        let a = drain(&mut w, probed);
        let b = drain(&mut f, probed);
        let finished = |us: &[RunUpdate]| -> Vec<RunUpdate> {
            us.iter()
                .filter(|u| !matches!(u, RunUpdate::Progress { .. }))
                .cloned()
                .collect()
        };
        let (fa, fb) = (finished(&a), finished(&b));
        assert_eq!(kinds(&fa), ["done", "checked", "checked", "probed"]);
        assert_eq!(kinds(&fa), kinds(&fb));
        let text = |u: &RunUpdate| -> String {
            match u {
                RunUpdate::Done { outcome, .. } => format!(
                    "{}{}",
                    serde_json::to_string(&outcome.timeline).unwrap(),
                    serde_json::to_string(&outcome.summary).unwrap()
                ),
                RunUpdate::Checked { check, result, .. } => format!(
                    "{check:?}{}",
                    serde_json::to_string(result.as_ref().unwrap()).unwrap()
                ),
                RunUpdate::Probed { result, .. } => {
                    serde_json::to_string(result.as_ref().unwrap()).unwrap()
                }
                _ => unreachable!(),
            }
        };
        for (x, y) in fa.iter().zip(&fb) {
            assert!(text(x) == text(y), "a worker's update differs");
        }
        // The streamed samples are the finished timeline's, node velocities included.
        let streamed: Vec<Sample> = a
            .iter()
            .flat_map(|u| match u {
                RunUpdate::Progress { samples, .. } => samples.clone(),
                _ => Vec::new(),
            })
            .collect();
        let RunUpdate::Done { outcome, .. } = &fa[0] else {
            unreachable!()
        };
        assert_eq!(streamed.len(), outcome.timeline.samples.len());
        for (s, t) in streamed.iter().zip(&outcome.timeline.samples) {
            assert_eq!(s.node_vels, t.node_vels);
            assert_eq!(s.nodes, t.nodes);
        }
    }

    /// A check that comes back before its run is held until the run's `Done`.
    #[test]
    fn a_check_back_before_the_run_waits_for_it() {
        let case = case::builtin("ground").unwrap();
        // The run goes last: every other job is more urgent for this pool.
        let mut w = WorkerStepper::new(pool());
        w.start(1, case);
        let run = w.pool.queue.iter().position(|j| j.1 == Job::Run).unwrap();
        let run = w.pool.queue.remove(run);
        w.pool.queue.push((run.0, run.1, Priority::Cell, run.3));
        let a = drain(&mut w, probed);
        let kinds = kinds(&a);
        let done = kinds.iter().position(|k| *k == "done").unwrap();
        assert_eq!(&kinds[done..], ["done", "checked", "checked", "probed"]);
    }

    /// A newer run cancels every job of the older, and nothing of the older comes back.
    #[test]
    fn a_newer_run_cancels_the_older_s_jobs() {
        let mut w = WorkerStepper::new(pool());
        w.start(1, case::builtin("f111").unwrap());
        let jobs = w.pool.queue.len();
        assert_eq!(
            jobs,
            3 + study::rounding::PROBES,
            "the run, two checks and the probe"
        );
        w.start(2, case::builtin("ground").unwrap());
        assert_eq!(w.pool.queue.len(), jobs, "the older jobs are gone");
        let a = drain(&mut w, probed);
        assert!(a.iter().all(|u| match u {
            RunUpdate::Progress { generation, .. }
            | RunUpdate::Done { generation, .. }
            | RunUpdate::Checked { generation, .. }
            | RunUpdate::Probed { generation, .. } => *generation == 2,
            _ => false,
        }));
    }

    /// Map cells are the least urgent jobs, each the frame stepper's cell; a newer map
    /// drops the older's cells still queued.
    #[test]
    fn map_cells_come_after_the_run_s_jobs() {
        let case = case::builtin("ground").unwrap();
        let spec = crate::app::runner::tests::small_map().spec;
        let req = MapRequest {
            spec: spec.clone(),
            cells: vec![0, 1, 2],
        };
        let mut w = WorkerStepper::new(pool());
        w.start(1, case.clone());
        w.start_map(1, case.clone(), req.clone());
        w.start_map(1, case.clone(), req.clone());
        assert_eq!(
            w.pool.queue.len(),
            3 + study::rounding::PROBES + 3,
            "no cell twice"
        );
        let cells = |us: &[RunUpdate]| {
            us.iter()
                .filter(|u| matches!(u, RunUpdate::MapCell { .. }))
                .count()
        };
        let a = drain(&mut w, |us| cells(us) == 3);
        let k = kinds(&a);
        assert!(k.iter().position(|x| *x == "cell") > k.iter().position(|x| *x == "probed"));
        for u in &a {
            if let RunUpdate::MapCell { index, item, .. } = u {
                let want = Item::run(&spec.case(&case, *index).unwrap());
                assert_eq!(format!("{item:?}"), format!("{want:?}"));
            }
        }
        let mut other = spec.clone();
        other.x.n += 1;
        w.start_map(1, case.clone(), req);
        w.start_map(
            1,
            case,
            MapRequest {
                spec: other,
                cells: vec![5],
            },
        );
        assert_eq!(w.pool.queue.len(), 1, "the older map's cells are dropped");
    }

    /// Where the pool's workers could not start (it steps on the page then), the status
    /// line says why, once.
    #[test]
    fn a_pool_without_workers_is_said_once() {
        let mut w = WorkerStepper::new(pool());
        assert!(w.notice().is_none());
        w.pool.broken = Some("linesail_worker_loader.js: 404".into());
        let notice = w.notice().unwrap();
        assert!(
            notice.starts_with("linesail_worker_loader.js: 404: the simulation steps on the page"),
            "{notice}"
        );
        assert!(w.notice().is_none(), "said once");
    }

    /// A case the run refuses fails the run alone: its checks and probe are dropped.
    #[test]
    fn a_refused_run_drops_its_checks() {
        let mut case = case::builtin("ground").unwrap();
        case.lines.nodes = 0;
        let mut w = WorkerStepper::new(pool());
        w.start(1, case);
        let a = drain(&mut w, |us| {
            us.iter().any(|u| matches!(u, RunUpdate::Failed { .. }))
        });
        assert_eq!(kinds(&a), ["failed"]);
        assert!(w.out.is_empty(), "nothing of it is left out in the pool");
    }
}
