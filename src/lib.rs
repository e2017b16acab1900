//! # linesail
//!
//! The lines-first parachute deployment model of "Prediction of Parachute Line Sail During
//! Lines-First Deployment" (see `MODEL.md` in the shared folder): a forebody, a chain of line
//! and canopy mass nodes paid out of a deployment bag, and the bag with its pilot parachute,
//! integrated in the plane of flight.
//!
//! The simulation is plain computation: a [`case::Case`] in, a recorded [`sim::Timeline`]
//! and [`sim::Summary`] out. It reads no files, starts no threads and draws nothing, and
//! lives in its own crate, `linesail-core` (crates/linesail-core), whose modules this one
//! re-exports under the same names; the views, studies, command line and app are here.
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

pub mod app;
pub mod charts;
pub mod export;
#[cfg(not(target_arch = "wasm32"))]
pub mod files;
pub mod measured;
#[cfg(not(target_arch = "wasm32"))]
pub mod render;
pub mod study;
pub mod view;

// The simulation core, its own crate (crates/linesail-core), under its modules' names.
pub use linesail_core::{atmosphere, case, error, model, signal, sim, table, units};

pub use case::Case;
pub use error::{CaseError, Error, SimError};
pub use sim::{run, Outcome, Run, Simulation, Summary, Timeline};
