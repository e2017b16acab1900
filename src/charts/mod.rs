//! Charts of studies, drawn with egui_plot, so that the app and the headless renderer draw
//! them with the same code.

pub mod colormap;
pub mod convergence;
pub mod histogram;
pub mod map;
