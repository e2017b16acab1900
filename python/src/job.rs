//! Long calls run on the worker pool (rayon's, which the studies' runs share) while Python
//! waits in short, GIL-free slices (`Job.wait`), so that other Python threads go on and
//! Ctrl-C is seen within a slice. A cancelled job stops taking new runs; the runs in hand
//! finish and are dropped. The pool's threads outlive the calls, so a short run costs no
//! thread start (docs/performance/speed.md, "Python").

use crate::{run::RunData, CaseError, RunError};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// What a job gives back.
pub enum Done {
    /// One run.
    Run(RunData),
    /// A study's JSON document, as the command line prints it.
    Document(String),
}

/// Why a job gave nothing.
pub enum Failed {
    /// Bad input found while running (the message is the command line's).
    Case(String),
    /// A run failed.
    Run(String),
    /// Cancelled before it finished.
    Cancelled,
}

/// Progress and cancellation, shared with the worker.
#[derive(Default)]
pub struct Control {
    /// Work done, in the job's units (runs, or node-steps for a refinement study).
    pub done: AtomicU64,
    /// Set to stop taking new runs.
    pub cancel: AtomicBool,
}

impl Control {
    /// Whether the job was cancelled.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
}

/// Runs `run(i)` for every i in 0..n on all cores, in index order, counting each into
/// `ctl.done`; `None` if cancelled first.
pub fn run_items<T: Send>(
    n: usize,
    ctl: &Control,
    run: impl Fn(usize) -> T + Sync,
) -> Option<Vec<T>> {
    let out: Vec<Option<T>> = (0..n)
        .into_par_iter()
        .map(|i| {
            if ctl.cancelled() {
                return None;
            }
            let r = run(i);
            ctl.done.fetch_add(1, Ordering::Relaxed);
            Some(r)
        })
        .collect();
    out.into_iter().collect()
}

type Outcome = Result<Done, Failed>;

/// A call in progress: `wait` until it is done, then `result`.
#[pyclass(module = "linesail._native", frozen)]
pub struct Job {
    total: u64,
    ctl: Arc<Control>,
    rx: Mutex<Option<Receiver<Outcome>>>,
    outcome: Mutex<Option<Outcome>>,
}

impl Job {
    /// Starts `work` on the pool; `total` is the work it will count.
    pub fn start(total: u64, work: impl FnOnce(&Control) -> Outcome + Send + 'static) -> Job {
        let ctl = Arc::new(Control::default());
        let (tx, rx) = mpsc::channel();
        let theirs = ctl.clone();
        rayon::spawn(move || {
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(&theirs)))
                .unwrap_or_else(|p| {
                    let what = p
                        .downcast_ref::<&str>()
                        .map(|s| s.to_string())
                        .or_else(|| p.downcast_ref::<String>().cloned())
                        .unwrap_or_else(|| "unknown".into());
                    Err(Failed::Run(format!("internal error (a panic): {what}")))
                });
            // The receiver is gone only if Python dropped the job; nothing to tell.
            let _ = tx.send(r);
        });
        Job {
            total,
            ctl,
            rx: Mutex::new(Some(rx)),
            outcome: Mutex::new(None),
        }
    }
}

#[pymethods]
impl Job {
    /// The work the job will count when done (runs, or node-steps for a refinement study).
    #[getter]
    fn total(&self) -> u64 {
        self.total
    }

    /// The work counted so far.
    fn done(&self) -> u64 {
        self.ctl.done.load(Ordering::Relaxed)
    }

    /// Waits up to `timeout_s` seconds without holding the GIL; whether the job is done.
    fn wait(&self, py: Python<'_>, timeout_s: f64) -> bool {
        if self.outcome.lock().expect("not poisoned").is_some() {
            return true;
        }
        let timeout = Duration::from_secs_f64(timeout_s.clamp(0.0, 3600.0));
        let got = py.detach(|| {
            let rx = self.rx.lock().expect("not poisoned");
            match rx.as_ref() {
                Some(rx) => match rx.recv_timeout(timeout) {
                    Ok(o) => Some(o),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => Some(Err(Failed::Run(
                        "internal error: the worker vanished".into(),
                    ))),
                },
                // The outcome came in an earlier wait (and may have been taken).
                None => Some(Err(Failed::Run(
                    "the job's result was already taken".into(),
                ))),
            }
        });
        match got {
            Some(o) => {
                *self.outcome.lock().expect("not poisoned") = Some(o);
                *self.rx.lock().expect("not poisoned") = None;
                true
            }
            None => false,
        }
    }

    /// Stops taking new runs.
    fn cancel(&self) {
        self.ctl.cancel.store(true, Ordering::Relaxed);
    }

    /// The result: a `RunData` or a study's JSON text; raises what the job raised.
    fn result(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let mut slot = self.outcome.lock().expect("not poisoned");
        match slot.take() {
            None => Err(RunError::new_err("the job is not done: wait() first")),
            Some(Ok(Done::Run(r))) => Ok(Py::new(py, r)?.into_any()),
            Some(Ok(Done::Document(text))) => Ok(text.into_pyobject(py)?.into_any().unbind()),
            Some(Err(Failed::Case(m))) => Err(CaseError::new_err(m)),
            Some(Err(Failed::Run(m))) => Err(RunError::new_err(m)),
            Some(Err(Failed::Cancelled)) => Err(RunError::new_err("cancelled")),
        }
    }
}
