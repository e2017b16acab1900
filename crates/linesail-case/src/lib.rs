//! # linesail-case
//!
//! The bottom layer of linesail: a deployment case (the paper's inputs, with units and
//! defaults in its doc comments), its RON and JSON files, `--set` paths, validation,
//! built-in cases and links; the piecewise-linear tables, the standard atmosphere, units,
//! and the error of a case that cannot be run. It knows nothing of the model built from a case;
//! `linesail-core` (the model and the simulation) builds on it, and both are re-exported
//! by `linesail` under the same module names.
//!
//! ```
//! let f111 = linesail_case::case::builtin("f111").unwrap();
//! assert_eq!(f111.flight.mach, 1.28);
//! ```

#![warn(missing_docs)]

pub mod atmosphere;
pub mod case;
pub mod error;
pub mod num;
pub mod suggest;
pub mod table;
pub mod units;

pub use case::Case;
pub use error::CaseError;
