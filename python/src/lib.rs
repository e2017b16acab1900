//! The `linesail._native` extension module: the simulation core, its studies and (with the
//! `render` feature) its renderer, reached from Python. The Python package
//! (python/linesail/__init__.py) wraps it in the documented API; this layer only converts.
//! Cases and runs stay Rust values behind handles; summaries and study results cross as the
//! same JSON the command line prints (`linesail_study::report`), and histories as
//! bytearrays that NumPy views without a copy (docs/guide/python.md).
//!
//! Nothing here panics into Python: bad input raises `CaseError` with the command line's
//! message, a failed run `RunError`, and a panic on a worker thread becomes a `RunError`.

mod case;
mod job;
mod run;
mod studies;

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    linesail,
    CaseError,
    PyValueError,
    "Bad input: a case file, field path, value or study argument. The message is the \
     command line's (file:line:column, or the field and what is allowed)."
);
create_exception!(
    linesail,
    RunError,
    PyRuntimeError,
    "A run that failed: the runaway guard, a step the chain cannot follow, or an internal \
     error."
);
create_exception!(
    linesail,
    RenderError,
    PyRuntimeError,
    "No picture: the package was built without its renderer, or no graphics adapter was \
     found."
);

/// The built-in cases: (name, title) pairs, in the command line's order.
#[pyfunction]
fn builtin_cases() -> Vec<(&'static str, &'static str)> {
    linesail_core::case::BUILTIN
        .iter()
        .map(|b| (b.name, b.title))
        .collect()
}

/// Every case field a study or `set` can change, as PATH strings.
#[pyfunction]
fn field_paths() -> Vec<String> {
    linesail_core::case::leaf_paths()
}

/// Whether this build has the renderer (the `render` feature).
#[pyfunction]
fn has_renderer() -> bool {
    cfg!(feature = "render")
}

/// Each of `n` runs of `case` timed in this process, s, as the command line's `run` calls
/// the core, with no Python in the loop: the baseline of the overhead benchmark
/// (python/bench/overhead.py).
#[pyfunction]
fn time_runs(py: Python<'_>, case: &case::CaseData, n: usize) -> PyResult<Vec<f64>> {
    py.detach(|| {
        (0..n)
            .map(|_| {
                let t = std::time::Instant::now();
                let out = linesail_core::run(&case.case);
                let s = t.elapsed().as_secs_f64();
                out.map(|_| s).map_err(|e| RunError::new_err(e.to_string()))
            })
            .collect()
    })
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("CaseError", m.py().get_type::<CaseError>())?;
    m.add("RunError", m.py().get_type::<RunError>())?;
    m.add("RenderError", m.py().get_type::<RenderError>())?;
    m.add_function(wrap_pyfunction!(builtin_cases, m)?)?;
    m.add_function(wrap_pyfunction!(field_paths, m)?)?;
    m.add_function(wrap_pyfunction!(has_renderer, m)?)?;
    m.add_function(wrap_pyfunction!(time_runs, m)?)?;
    m.add_class::<case::CaseData>()?;
    m.add_class::<run::RunData>()?;
    m.add_class::<job::Job>()?;
    m.add_function(wrap_pyfunction!(studies::start_run, m)?)?;
    m.add_function(wrap_pyfunction!(studies::start_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(studies::start_map, m)?)?;
    m.add_function(wrap_pyfunction!(studies::start_montecarlo, m)?)?;
    m.add_function(wrap_pyfunction!(studies::start_size, m)?)?;
    m.add_function(wrap_pyfunction!(studies::start_converge, m)?)?;
    Ok(())
}
