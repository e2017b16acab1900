//! Off-screen rendering: the same egui view the app shows, drawn by wgpu into a texture and
//! read back as an image. Works on a machine without a GPU through Mesa's software adapters
//! (lavapipe for Vulkan, llvmpipe for GL).

pub mod animation;
mod headless;
pub mod report;
pub mod text;

pub use crate::export::{encode_png, parse_size, SIZE_RANGE};
pub use headless::{Headless, RenderError};

use crate::view::{self, Scene, ViewControl};
use image::RgbaImage;

/// Renders one scene of a run (with an optional explicit view box) to an image.
pub fn render_scene(
    gpu: &mut Headless,
    scene: &Scene,
    control: ViewControl,
    size: [u32; 2],
) -> Result<RgbaImage, RenderError> {
    let mut control = control;
    gpu.render(size, |ui| {
        view::show(ui, scene, None, &mut control, 0);
    })
}
