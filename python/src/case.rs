//! A case behind a handle: built in, read from a file, or changed field by field, with the
//! overrides it was given kept in order (a refinement study's label names them, as the
//! command line's does for `--set`).

use crate::CaseError;
use linesail_core::case::{self, Case};
use pyo3::prelude::*;
use std::path::Path;
use std::sync::Arc;

/// A case: immutable; every change makes a new one.
#[pyclass(module = "linesail._native", frozen)]
#[derive(Clone)]
pub struct CaseData {
    pub case: Arc<Case>,
    /// The overrides applied since it was built or read, (PATH, VALUE) in order.
    pub sets: Vec<(String, String)>,
    /// The case as it was built or read, before the overrides: a study's document names
    /// what they changed, as the command line's does.
    pub base: Arc<Case>,
}

/// The command line's form of a layered error: each context, then the cause.
pub fn message(e: &anyhow::Error) -> String {
    format!("{e:#}")
}

#[pymethods]
impl CaseData {
    /// The built-in case `name`.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        let c = case::builtin(name).map_err(|e| CaseError::new_err(e.to_string()))?;
        Ok(Self::new(c))
    }

    /// The case in the RON file at `path`.
    #[staticmethod]
    fn read(path: &str) -> PyResult<Self> {
        let p = Path::new(path);
        if !p.is_file() {
            return Err(CaseError::new_err(format!(
                "cannot read {path}: no such file"
            )));
        }
        let c = linesail_study::files::read_case(p).map_err(|e| CaseError::new_err(message(&e)))?;
        Ok(Self::new(c))
    }

    /// A case from RON text; `source` names it in messages.
    #[staticmethod]
    fn from_ron(text: &str, source: &str) -> PyResult<Self> {
        let c = case::from_ron(text, source).map_err(|e| CaseError::new_err(e.to_string()))?;
        Ok(Self::new(c))
    }

    /// A new case with `sets` (PATH, VALUE text) applied in order.
    fn with_overrides(&self, sets: Vec<(String, String)>) -> PyResult<Self> {
        let c = case::with_overrides(
            &self.case,
            sets.iter().map(|(p, v)| (p.as_str(), v.as_str())),
        )
        .map_err(|e| CaseError::new_err(e.to_string()))?;
        let mut all = self.sets.clone();
        all.extend(sets);
        Ok(CaseData {
            case: Arc::new(c),
            sets: all,
            base: self.base.clone(),
        })
    }

    /// The case as RON, every default filled in (`linesail case --ron`).
    fn to_ron(&self) -> String {
        case::to_ron(&self.case)
    }

    /// The case as JSON (`linesail case`).
    fn to_json(&self) -> String {
        case::to_json(&self.case)
    }

    /// The case's name.
    #[getter]
    fn name(&self) -> String {
        self.case.name.clone()
    }

    /// The overrides applied, (PATH, VALUE) in order.
    #[getter]
    fn sets(&self) -> Vec<(String, String)> {
        self.sets.clone()
    }

    /// The case named `name` as the command line finds it: the RON file at that path if
    /// there is one, else the built-in case of that name.
    #[staticmethod]
    fn find(name: &str) -> PyResult<Self> {
        let c = linesail_study::files::load_case(name, &[])
            .map_err(|e| CaseError::new_err(message(&e)))?;
        Ok(Self::new(c))
    }
}

impl CaseData {
    fn new(c: Case) -> Self {
        let case = Arc::new(c);
        CaseData {
            base: case.clone(),
            case,
            sets: Vec::new(),
        }
    }

    /// What the overrides changed, by path: a document's `overrides`.
    pub fn overrides(&self) -> serde_json::Map<String, serde_json::Value> {
        linesail_study::report::overrides(&self.base, &self.case)
    }
}
