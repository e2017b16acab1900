//! Off-screen rendering: the same egui view the app shows, drawn by wgpu into a texture and
//! read back as an image. Works on a machine without a GPU through Mesa's software adapters
//! (lavapipe for Vulkan, llvmpipe for GL).

pub mod animation;
mod headless;

pub use crate::export::encode_png;
pub use headless::{Headless, RenderError};

use crate::view::{self, Scene, ViewControl};
use image::RgbaImage;

/// Smallest and largest image side, px.
pub const SIZE_RANGE: (u32, u32) = (64, 8192);

/// Parses `WIDTHxHEIGHT` in pixels.
pub fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT (for example 1920x1080)"))?;
    let side = |v: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: `{v}` is not a whole number of pixels"))?;
        if (SIZE_RANGE.0..=SIZE_RANGE.1).contains(&n) {
            Ok(n)
        } else {
            Err(format!(
                "`{s}`: each side must be {} to {} px",
                SIZE_RANGE.0, SIZE_RANGE.1
            ))
        }
    };
    Ok([side(w)?, side(h)?])
}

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
