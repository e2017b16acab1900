//! # linesail-core
//!
//! linesail's simulation, as a plain library: the lines-first parachute deployment model of
//! "Prediction of Parachute Line Sail During Lines-First Deployment" (the physics contract
//! is docs/model/MODEL.md), the model's constants and the step. A [`case::Case`] in (from
//! `linesail-case`, re-exported here), a recorded [`sim::Timeline`] and [`sim::Summary`]
//! out; it reads no files, starts no threads and draws nothing. The `linesail` crate
//! re-exports every module here under the same name, and builds the command line, the
//! views, the studies and the app on it. The web's worker module compiles this crate for
//! speed and the rest for size (the root Cargo.toml's `wasm-worker` profile).
//!
//! Units are the paper's: ft, s, slug, lbf, with angles in degrees in cases.
//!
//! ```
//! use linesail_core::case;
//! let ground = case::builtin("ground").unwrap();
//! let out = linesail_core::run(&ground).unwrap();
//! assert!(out.summary.canopy_stretch_s.is_some());
//! ```

#![warn(missing_docs)]

// The case layer below (crates/linesail-case), under its modules' names.
pub use linesail_case::{atmosphere, case, num, table, units};

pub mod error;
pub mod model;
pub mod signal;
pub mod sim;

pub use case::Case;
pub use error::{CaseError, Error, SimError};
pub use sim::{run, Outcome, Run, Simulation, Summary, Timeline};
