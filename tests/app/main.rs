//! The tests that need the GUI crates, one binary (one link): the app driven through
//! kittest (`ui`), the deployment view's pictures against references (`render`), and the
//! command line run as a program (`cli`, `cli_render`, `studies`, `measured`), whose
//! renders and PNG charts need the renderer. Built only with the `gui` feature.

#[path = "../common/mod.rs"]
mod common;

mod cli;
mod cli_output;
mod cli_render;
mod hardening;
mod labels;
mod measured;
mod render;
mod report;
mod sizing;
mod studies;
mod ui;
