//! The library's tests, one binary (one link): the model's formulas against hand values,
//! the deployment against the paper and analytic limits, the case files, the regression
//! and bits guards, and the results file the docs quote (`results`). None needs the GUI
//! crates, so `cargo test --no-default-features` runs them too. CONTRIBUTING.md lists what
//! each module holds.

#[path = "../common/mod.rs"]
mod common;
#[path = "../guard/mod.rs"]
mod guard;

mod bag;
mod bits;
mod cases;
mod citations;
mod deployment;
mod document;
mod fields;
mod formulas;
mod headless;
mod inspect;
mod invariants;
mod layering;
mod limits;
mod loads;
mod options;
mod paper;
mod payout;
mod regression;
mod resolved;
mod results;
mod sensitivity;
mod study_pages;
mod terms;
