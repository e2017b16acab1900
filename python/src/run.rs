//! A finished run behind a handle: its summary as `linesail run --json` prints it, its
//! history as one column-major bytearray of float64 (NumPy views it without a copy), the
//! chain at an instant, and, with the `render` feature, the view as PNG.

use crate::{CaseError, RenderError};
use linesail_core::sim::Outcome;
use linesail_study::export::history_columns;
use linesail_study::report::RunReport;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};
use std::sync::Arc;

/// A run's outcome.
#[pyclass(module = "linesail._native", frozen)]
pub struct RunData {
    pub out: Arc<Outcome>,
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
