//! # linesail
//!
//! The lines-first parachute deployment model of "Prediction of Parachute Line Sail During
//! Lines-First Deployment" (its physics contract is docs/model/MODEL.md): a forebody, a chain of line
//! and canopy mass nodes paid out of a deployment bag, and the bag with its pilot parachute,
//! integrated in the plane of flight.
//!
//! The simulation is plain computation: a [`case::Case`] in, a recorded [`sim::Timeline`]
//! and [`sim::Summary`] out. It reads no files, starts no threads and draws nothing, and
//! lives in its own crate, `linesail-core` (crates/linesail-core); the studies, measured
//! data and exports live in `linesail-study` (crates/linesail-study). This crate re-exports
//! both under the same module names, and adds the deployment view, its renderer, the
//! charts and the app behind the `gui` feature (default on). ARCHITECTURE.md has the map.
//!
//! Units are the paper's: ft, s, slug, lbf, with angles in degrees in cases.
//!
//! ```
//! use linesail::case;
//! let f111 = case::builtin("f111").unwrap();
//! let steeper = case::with_overrides(&f111, [("flight.aoa_deg", "30")]).unwrap();
//! let out = linesail::run(&steeper).unwrap();
//! println!("line stretch {:?} s, max overshoot {:?} ft",
//!     out.summary.line_stretch_s, out.summary.max_overshoot_ft);
//! ```

#![warn(missing_docs)]

#[cfg(feature = "gui")]
pub mod app;
#[cfg(feature = "gui")]
pub mod charts;
#[cfg(all(feature = "gui", not(target_arch = "wasm32")))]
pub mod render;
#[cfg(feature = "gui")]
pub mod view;

// Studies, measured data and exports: no GUI (crates/linesail-study).
#[cfg(not(target_arch = "wasm32"))]
pub use linesail_study::files;
pub use linesail_study::{document, export, measured, report, study};

// The simulation core, its own crate (crates/linesail-core), under its modules' names.
pub use linesail_core::{atmosphere, case, error, model, num, signal, sim, table, units};

pub use case::Case;
pub use error::{CaseError, Error, SimError};
pub use sim::{run, Outcome, Run, Simulation, Summary, Timeline};
