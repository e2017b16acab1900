//! A finished run behind a handle: its summary as `linesail run --json` prints it, its
//! history as one column-major bytearray of float64 (NumPy views it without a copy), the
//! chain at an instant, and, with the `render` feature, the view as PNG.

use crate::{CaseError, RenderError, RunError};
use linesail_core::sim::Outcome;
use linesail_study::document::{self, CheckCases, Provenance, Shot};
use linesail_study::export::history_columns;
use linesail_study::measured::Measured;
use linesail_study::report::RunReport;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};
use rayon::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// A run's outcome.
#[pyclass(module = "linesail._native", frozen)]
pub struct RunData {
    pub out: Arc<Outcome>,
    /// The case as loaded, before its overrides (a report marks what they changed).
    pub base: Arc<linesail_core::case::Case>,
    /// What the case's overrides changed, by path (the summary's `overrides`).
    pub overrides: serde_json::Map<String, serde_json::Value>,
}

/// Fills `buf` with the native-endian bytes of `values`.
fn put(buf: &mut [u8], values: impl Iterator<Item = f64>) {
    for (chunk, v) in buf.chunks_exact_mut(8).zip(values) {
        chunk.copy_from_slice(&v.to_ne_bytes());
    }
}

#[pymethods]
impl RunData {
    /// The summary, as the JSON object `linesail run --json` prints.
    fn summary_json(&self) -> String {
        let r = RunReport {
            case: &self.out.case.name,
            overrides: self.overrides.clone(),
            summary: &self.out.summary,
            measured: None,
            resolution: None,
        };
        serde_json::to_string(&r).expect("a summary always serializes")
    }

    /// The history's column names (the CSV's header).
    fn history_names(&self) -> Vec<String> {
        history_columns(&self.out)
            .into_iter()
            .map(|c| c.name)
            .collect()
    }

    /// The history: (rows, bytearray of columns x rows float64, column-major), NaN where
    /// the CSV is blank.
    fn history<'py>(&self, py: Python<'py>) -> PyResult<(usize, Bound<'py, PyByteArray>)> {
        let cols = history_columns(&self.out);
        let samples = &self.out.timeline.samples;
        let rows = samples.len();
        let bytes = PyByteArray::new_with(py, cols.len() * rows * 8, |buf| {
            for (c, col) in cols.iter().enumerate() {
                let part = &mut buf[c * rows * 8..(c + 1) * rows * 8];
                put(
                    part,
                    samples.iter().map(|s| col.value(s).unwrap_or(f64::NAN)),
                );
            }
            Ok(())
        })?;
        Ok((rows, bytes))
    }

    /// The recorded sample nearest to `t_s` (the earlier on a tie), as the view and
    /// `render` take it: (its time, forebody x y, bag x y, nodes as a bytearray of n x 2
    /// float64, tensions of segments 0..=k as a list, deployed count). Positions are in the
    /// earth frame, ft; tensions lb.
    #[allow(clippy::type_complexity)]
    fn chain_at<'py>(
        &self,
        py: Python<'py>,
        t_s: f64,
    ) -> PyResult<(
        f64,
        [f64; 2],
        [f64; 2],
        Bound<'py, PyByteArray>,
        Vec<f64>,
        usize,
    )> {
        let tl = &self.out.timeline;
        let end = tl.samples.last().map_or(0.0, |s| s.t_s);
        if !(t_s.is_finite() && (-1e-12..=end + 1e-12).contains(&t_s)) {
            return Err(CaseError::new_err(format!(
                "t = {t_s} s is outside the run, which is recorded from 0 to {end} s"
            )));
        }
        let s = tl.nearest(t_s).expect("a run has samples");
        let nodes = PyByteArray::new_with(py, s.nodes.len() * 16, |buf| {
            put(buf, s.nodes.iter().flat_map(|p| [p.x, p.y]));
            Ok(())
        })?;
        Ok((
            s.t_s,
            [s.forebody_pos.x, s.forebody_pos.y],
            [s.bag_pos.x, s.bag_pos.y],
            nodes,
            s.tensions_lb.clone(),
            s.deployed,
        ))
    }

    /// Writes the run's report to `path`, as `linesail report` does (docs/guide/report.md):
    /// the resolution check and the rounding probe run here, on every core, without the
    /// GIL; `data` is a measured-data CSV to set the run against. Returns the page's size in
    /// bytes.
    #[pyo3(signature = (path, data=None))]
    fn write_report(
        &self,
        py: Python<'_>,
        path: PathBuf,
        data: Option<PathBuf>,
    ) -> PyResult<usize> {
        let started = Instant::now();
        if !path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"))
        {
            return Err(CaseError::new_err(format!(
                "{}: the file must end in .html",
                path.display()
            )));
        }
        let data = data
            .map(|d| linesail_study::files::load_data(&d))
            .transpose()
            .map_err(|e| CaseError::new_err(format!("{e:#}")))?;
        let out = &self.out;
        let checks = CheckCases::of(&out.case).map_err(|e| CaseError::new_err(e.to_string()))?;
        let command = format!(
            "python: linesail.run({:?}).report({:?})",
            out.case.name,
            path.display().to_string()
        );
        py.detach(|| {
            let all = checks.all();
            let rest = all
                .par_iter()
                .map(|c| linesail_core::run(c).map(|o| o.summary))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| RunError::new_err(e.to_string()))?;
            let title = linesail_core::case::title(&self.base, &out.case, &[]);
            let page = document::checked_run(
                &title,
                &self.base,
                out,
                &rest,
                data.as_ref(),
                pictures(out, &title, data.as_ref()),
                &Provenance::here(command, started.elapsed().as_secs_f64()),
            );
            linesail_study::files::write_atomic(&path, page.as_bytes())
                .map_err(|e| CaseError::new_err(format!("{e:#}")))?;
            Ok(page.len())
        })
    }

    /// The view at `times` (overlaid), `width` x `height` px, as PNG bytes.
    fn render_png<'py>(
        &self,
        py: Python<'py>,
        times: Vec<f64>,
        width: u32,
        height: u32,
    ) -> PyResult<Bound<'py, PyBytes>> {
        let (lo, hi) = linesail_study::export::SIZE_RANGE;
        for side in [width, height] {
            if !(lo..=hi).contains(&side) {
                return Err(CaseError::new_err(format!(
                    "size {width}x{height}: each side must be {lo} to {hi} px"
                )));
            }
        }
        let png = py.detach(|| picture(&self.out, &times, [width, height]))?;
        Ok(PyBytes::new(py, &png))
    }
}

/// The report's deployment pictures: the renderer's where the package has it and it
/// starts, else the CPU's SVG drawing, as the command line chooses.
#[cfg(feature = "render")]
fn pictures(out: &Outcome, title: &str, data: Option<&Measured>) -> (Vec<Shot>, Option<Shot>) {
    linesail::render::Headless::new()
        .and_then(|mut gpu| linesail::render::report::pictures(&mut gpu, out, title, data))
        .unwrap_or_else(|_| document::svg_pictures(out, title, data))
}

#[cfg(not(feature = "render"))]
fn pictures(out: &Outcome, title: &str, data: Option<&Measured>) -> (Vec<Shot>, Option<Shot>) {
    document::svg_pictures(out, title, data)
}

#[cfg(feature = "render")]
fn picture(out: &Outcome, times: &[f64], size: [u32; 2]) -> PyResult<Vec<u8>> {
    use linesail::render::{encode_png, render_scene, Headless};
    use linesail::view::{Scene, ViewControl};
    let scene = Scene::at_times(out, times).map_err(|e| CaseError::new_err(e.to_string()))?;
    let mut gpu = Headless::new().map_err(|e| {
        RenderError::new_err(format!(
            "{e}; on a machine without a GPU, install Mesa's software Vulkan driver (Debian: mesa-vulkan-drivers)"
        ))
    })?;
    let img = render_scene(&mut gpu, &scene, ViewControl::default(), size)
        .map_err(|e| RenderError::new_err(e.to_string()))?;
    Ok(encode_png(&img))
}

#[cfg(not(feature = "render"))]
fn picture(_: &Outcome, _: &[f64], _: [u32; 2]) -> PyResult<Vec<u8>> {
    Err(RenderError::new_err(
        "this linesail was built without its renderer (the `render` feature); reinstall with \
         pip install ./python --config-settings=maturin.build-args=\"--features render\"",
    ))
}
