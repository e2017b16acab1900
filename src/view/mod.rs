//! The deployment view, the paper's Fig. 11 and 12: the forebody, the chain of line ("+")
//! and canopy (circle) nodes, the bag and its pilot parachute, in the forebody's frame.
//!
//! [`scene`] says what is drawn (plain data), [`framing`] which part of it is shown,
//! [`frame`] where (ft to pixels), [`paint`]
//! draws it as an egui widget and [`gpu`] holds the wgpu pipeline that draws the markers;
//! [`fonts`] are the fonts it writes with.

pub mod axes;
pub mod fonts;
pub mod frame;
pub mod framing;
pub mod gpu;
pub mod paint;
pub mod scene;

pub use frame::{Mapping, ViewBox};
pub use framing::{Follow, Framing};
pub use paint::{show, ViewControl};
pub use scene::Scene;
