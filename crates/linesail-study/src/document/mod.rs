//! The report an engineer hands on (`linesail report`, the app's "Export report...",
//! Python's `Run.report`): one self-contained HTML page with the case in full, the
//! deployment's pictures, its time histories as SVG charts, the events and loads, the
//! checks that say how far to trust them, and where it all came from. Built here, from a
//! run and its checks, so that every face writes the same page (docs/guide/report.md).
//!
//! The page embeds the JSON it was made from (`<script id="linesail-data">`): `run` is
//! exactly what `linesail run --json --check` prints, and every figure the page shows is a
//! cell that names its place in that document (`data-json`) and its exact value
//! (`data-value`), so that a reader, or a test, can hold the page to the numbers.

pub mod chart;
mod checks;
pub mod html;
mod page;
mod pictures;
mod provenance;
mod run;
pub mod scene;
mod study;

pub use checks::{checks_from, CheckCases, Checks};
pub use pictures::{
    film_caption, film_times, instant_caption, instants, overlay_caption, svg_pictures, Instants,
    Picture, Shot, OVERLAY_INSTANTS,
};
#[cfg(not(target_arch = "wasm32"))]
pub use provenance::machine;
pub use provenance::{command_line, Provenance, REVISION};
pub use run::{case_digest, checked_run, data_json, field_unit, run, RunDoc};
pub use study::study;
