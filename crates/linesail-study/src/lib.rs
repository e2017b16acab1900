//! linesail's studies, measured data and exports: everything the command line and the app
//! do with several runs or with files, and nothing that draws. The cluster jobs and the
//! headless `linesail` (`--no-default-features`) build on this crate and the simulation
//! core alone; see ARCHITECTURE.md.
//!
//! Units are the paper's: ft, s, slug, lbf, with angles in degrees in cases.

#![warn(missing_docs)]

pub mod document;
pub mod export;
#[cfg(not(target_arch = "wasm32"))]
pub mod files;
pub mod job;
pub mod measured;
pub mod report;
pub mod study;

// The core's modules under the names the studies use.
use linesail_core::{case, error, model, num, sim};
use linesail_core::{run, Case, CaseError};
