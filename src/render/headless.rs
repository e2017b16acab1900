//! A wgpu device with no window, an egui context and an egui_wgpu renderer that draw into a
//! texture and read it back.

use crate::view::gpu::DeploymentPipeline;
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use image::RgbaImage;

const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Why a picture could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// No adapter at all: nothing to draw with.
    #[error("no graphics adapter found ({0}). On a machine without a GPU install Mesa's software drivers: `apt-get install mesa-vulkan-drivers` (Vulkan, lavapipe) or `apt-get install libgl1-mesa-dri libegl1` (GL, llvmpipe)")]
    NoAdapter(String),
    /// The adapter would not give a device.
    #[error("the graphics adapter {adapter} refused a device: {message}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// Its reason.
        message: String,
    },
    /// Reading the picture back failed.
    #[error("reading the rendered picture back failed: {0}")]
    Readback(String),
    /// The request itself is wrong (a time outside the run, say).
    #[error("{0}")]
    Input(String),
}

struct Target {
    size: [u32; 2],
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

/// An off-screen renderer. Keep one and render many pictures with it.
pub struct Headless {
    device: wgpu::Device,
    queue: wgpu::Queue,
    renderer: egui_wgpu::Renderer,
    ctx: egui::Context,
    target: Option<Target>,
    adapter: String,
}

impl Headless {
    /// Finds an adapter (a software one is fine) and sets up egui on it.
    pub fn new() -> Result<Self, RenderError> {
        // The native APIs first; GL (llvmpipe through EGL) only when they find nothing, since
        // probing GL also probes the window systems.
        // WGPU_BACKEND (vulkan, gl, ...) overrides the order.
        let mut tried = Vec::new();
        let mut found = None;
        let order = match wgpu::Backends::from_env() {
            Some(b) => vec![b],
            None => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
        };
        for backends in order {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
            });
            match pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            })) {
                Ok(a) => {
                    found = Some(a);
                    break;
                }
                Err(e) => tried.push(format!("{backends:?}: {e}")),
            }
        }
        let adapter = found.ok_or_else(|| RenderError::NoAdapter(tried.join("; ")))?;
        let info = adapter.get_info();
        let name = format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type);
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("linesail headless"),
            required_features: wgpu::Features::empty(),
            required_limits:
                wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device {
            adapter: name.clone(),
            message: e.to_string(),
        })?;
        let mut renderer =
            egui_wgpu::Renderer::new(&device, FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
        DeploymentPipeline::install(&mut renderer, &device, FORMAT);
        let ctx = egui::Context::default();
        crate::view::fonts::install(&ctx);
        Ok(Self {
            device,
            queue,
            renderer,
            ctx,
            target: None,
            adapter: name,
        })
    }

    /// The adapter in use, for reports.
    pub fn adapter_name(&self) -> &str {
        &self.adapter
    }

    fn target(&mut self, size: [u32; 2]) -> &Target {
        if self.target.as_ref().is_none_or(|t| t.size != size) {
            let texture = self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("linesail picture"),
                size: wgpu::Extent3d {
                    width: size[0],
                    height: size[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
            let padded_row = (size[0] * 4).div_ceil(align) * align;
            let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("linesail readback"),
                size: u64::from(padded_row) * u64::from(size[1]),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            self.target = Some(Target {
                size,
                texture,
                view,
                readback,
                padded_row,
            });
        }
        self.target.as_ref().expect("just made")
    }

    /// Runs `ui` for one egui frame of `size` pixels and returns the picture.
    pub fn render(
        &mut self,
        size: [u32; 2],
        ui: impl FnMut(&mut egui::Ui),
    ) -> Result<RgbaImage, RenderError> {
        self.render_passes(size, 1, ui)
    }

    /// Runs `ui` for `passes` egui frames of `size` pixels (at least one) and returns the
    /// last one's picture. Widgets that size themselves from their last frame (a plot's
    /// axes, from its tick labels' widths) are laid out from the second frame on, as in a
    /// window: the study charts take [`crate::charts::PASSES`].
    pub fn render_passes(
        &mut self,
        size: [u32; 2],
        passes: usize,
        mut ui: impl FnMut(&mut egui::Ui),
    ) -> Result<RgbaImage, RenderError> {
        let input = || egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(size[0] as f32, size[1] as f32),
            )),
            ..Default::default()
        };
        let mut textures = egui::TexturesDelta::default();
        for _ in 1..passes {
            // Only laid out; the textures it made (the font atlas) are uploaded below.
            textures.append(self.ctx.run_ui(input(), |root| ui(root)).textures_delta);
        }
        let output = self.ctx.run_ui(input(), |root| ui(root));
        let ppp = output.pixels_per_point;
        textures.append(output.textures_delta);
        let primitives = self.ctx.tessellate(output.shapes, ppp);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.renderer
                    .update_texture(&self.device, &self.queue, *id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: ppp,
        };
        self.target(size);
        let target = self.target.as_ref().expect("made above");
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("linesail picture"),
            });
        let mut commands = self.renderer.update_buffers(
            &self.device,
            &self.queue,
            &mut encoder,
            &primitives,
            &screen,
        );
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("linesail picture"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &target.view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.renderer.render(&mut pass, &primitives, &screen);
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &target.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(target.padded_row),
                    rows_per_image: Some(size[1]),
                },
            },
            wgpu::Extent3d {
                width: size[0],
                height: size[1],
                depth_or_array_layers: 1,
            },
        );
        commands.push(encoder.finish());
        self.queue.submit(commands);
        for id in &textures.free {
            self.renderer.free_texture(id);
        }
        textures.clear();

        self.read_back(size)
    }

    /// The picture just rendered, read back from the target's buffer.
    fn read_back(&self, size: [u32; 2]) -> Result<RgbaImage, RenderError> {
        let target = self.target.as_ref().expect("rendered into");
        let slice = target.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let mut pixels = Vec::with_capacity((size[0] * size[1] * 4) as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for row in data.chunks_exact(target.padded_row as usize) {
                pixels.extend_from_slice(&row[..(size[0] * 4) as usize]);
            }
        }
        target.readback.unmap();
        RgbaImage::from_raw(size[0], size[1], pixels)
            .ok_or_else(|| RenderError::Readback("wrong pixel count".into()))
    }
}
