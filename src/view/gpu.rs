//! The wgpu side of the deployment view: instanced markers and segments drawn inside egui's
//! render pass through an `egui_wgpu` paint callback, so that the window and the off-screen
//! renderer share one pipeline. Shaders: `shaders/deployment.wgsl`.

use super::frame::Mapping;
use bytemuck::{Pod, Zeroable};
use eframe::egui::{self, PaintCallbackInfo};
use eframe::egui_wgpu::{self, wgpu, CallbackResources, CallbackTrait, ScreenDescriptor};
use std::collections::HashMap;
use std::sync::Arc;

const SHADER: &str = include_str!("../../shaders/deployment.wgsl");

/// Marker shapes, as the shader numbers them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum MarkerKind {
    /// "+": a suspension-line node.
    Plus = 0,
    /// Ring: a canopy node, or the pilot parachute.
    Ring = 1,
    /// Square outline filled from the bottom: the bag with its packed material.
    Bag = 2,
    /// Filled disc.
    Disc = 3,
}

/// One marker: a point of the forebody frame and its shape.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct MarkerInstance {
    /// Position, ft, relative to the mapping's centre.
    pub pos: [f32; 2],
    /// Size, points.
    pub size_pt: f32,
    /// A [`MarkerKind`].
    pub kind: u32,
    /// Fill level of a bag marker, 0 to 1.
    pub fill: f32,
    /// Colour, sRGB components 0 to 1 (not premultiplied).
    pub color: [f32; 4],
}

/// One segment, drawn as a capsule.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct SegmentInstance {
    /// Ends, ft, relative to the mapping's centre.
    pub a: [f32; 2],
    /// Second end.
    pub b: [f32; 2],
    /// Width, points (or ft when `width_in_ft` is 1).
    pub width: f32,
    /// 1: `width` is in ft (the forebody); 0: in points.
    pub width_in_ft: f32,
    /// Dash period, points (0: solid).
    pub dash_pt: f32,
    /// Colour, sRGB components 0 to 1 (not premultiplied).
    pub color: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
struct Uniforms {
    scale: [f32; 2],
    offset: [f32; 2],
    px_to_clip: [f32; 2],
    px_per_ft: f32,
    px_per_point: f32,
}

/// What one view draws with the GPU in a frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Instances {
    /// Segments, drawn first.
    pub segments: Vec<SegmentInstance>,
    /// Markers, drawn over the segments.
    pub markers: Vec<MarkerInstance>,
}

struct ViewBuffers {
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    segments: wgpu::Buffer,
    markers: wgpu::Buffer,
    n_segments: u32,
    n_markers: u32,
}

/// The pipelines, kept in egui_wgpu's callback resources; one set of buffers per view.
pub struct DeploymentPipeline {
    fill: wgpu::RenderPipeline,
    segments: wgpu::RenderPipeline,
    markers: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    views: HashMap<u64, ViewBuffers>,
}

fn attrs<const N: usize>(formats: [wgpu::VertexFormat; N]) -> Vec<wgpu::VertexAttribute> {
    let mut offset = 0;
    formats
        .iter()
        .enumerate()
        .map(|(i, &format)| {
            let a = wgpu::VertexAttribute {
                format,
                offset,
                shader_location: i as u32,
            };
            offset += format.size();
            a
        })
        .collect()
}

/// A pipeline drawing one instance per segment or marker with entry points `vs` and `fs`,
/// premultiplied alpha blended over the target.
fn instanced_pipeline(
    device: &wgpu::Device,
    (module, layout, format): (
        &wgpu::ShaderModule,
        &wgpu::PipelineLayout,
        wgpu::TextureFormat,
    ),
    (vs, fs): (&str, &str),
    stride: usize,
    attributes: &[wgpu::VertexAttribute],
) -> wgpu::RenderPipeline {
    pipeline(
        device,
        PipelineParts {
            label: vs,
            module,
            layout: Some(layout),
            entries: (vs, fs),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: stride as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes,
            })],
            target: wgpu::ColorTargetState {
                format,
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            },
        },
    )
}

/// The pipeline filling the view's rectangle with the white page, unblended.
fn fill_pipeline(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    pipeline(
        device,
        PipelineParts {
            label: "linesail background",
            module,
            layout: None,
            entries: ("vs_fill", "fs_fill"),
            buffers: &[],
            target: wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            },
        },
    )
}

/// What the view's pipelines differ in.
struct PipelineParts<'a> {
    label: &'a str,
    module: &'a wgpu::ShaderModule,
    layout: Option<&'a wgpu::PipelineLayout>,
    /// The vertex and fragment entry points.
    entries: (&'a str, &'a str),
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    target: wgpu::ColorTargetState,
}

/// A pipeline of the view's shader, triangles without depth or multisampling.
fn pipeline(device: &wgpu::Device, p: PipelineParts<'_>) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(p.label),
        layout: p.layout,
        vertex: wgpu::VertexState {
            module: p.module,
            entry_point: Some(p.entries.0),
            compilation_options: Default::default(),
            buffers: p.buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module: p.module,
            entry_point: Some(p.entries.1),
            compilation_options: Default::default(),
            targets: &[Some(p.target)],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    })
}

impl DeploymentPipeline {
    /// Builds the pipelines for a target of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        use wgpu::VertexFormat as F;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("linesail deployment view"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("linesail view uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<Uniforms>() as u64),
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("linesail view"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let segment_attrs = attrs([
            F::Float32x2,
            F::Float32x2,
            F::Float32,
            F::Float32,
            F::Float32,
            F::Float32x4,
        ]);
        let marker_attrs = attrs([
            F::Float32x2,
            F::Float32,
            F::Uint32,
            F::Float32,
            F::Float32x4,
        ]);
        let make = |vs: &str, fs: &str, stride: usize, attributes: &[wgpu::VertexAttribute]| {
            instanced_pipeline(
                device,
                (&module, &pipeline_layout, format),
                (vs, fs),
                stride,
                attributes,
            )
        };
        let fill = fill_pipeline(device, &module, format);
        Self {
            fill,
            segments: make(
                "vs_segment",
                "fs_segment",
                std::mem::size_of::<SegmentInstance>(),
                &segment_attrs,
            ),
            markers: make(
                "vs_marker",
                "fs_marker",
                std::mem::size_of::<MarkerInstance>(),
                &marker_attrs,
            ),
            layout,
            views: HashMap::new(),
        }
    }

    /// Puts the pipelines into an egui_wgpu renderer, for targets of `format`.
    pub fn install(
        renderer: &mut egui_wgpu::Renderer,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
    ) {
        renderer
            .callback_resources
            .insert(Self::new(device, format));
    }

    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        key: u64,
        u: Uniforms,
        inst: &Instances,
    ) {
        let seg_bytes: &[u8] = bytemuck::cast_slice(&inst.segments);
        let mark_bytes: &[u8] = bytemuck::cast_slice(&inst.markers);
        let fits = |b: &wgpu::Buffer, n: usize| b.size() >= n.max(1) as u64;
        let layout = &self.layout;
        let make_buffer = |label: &str, size: usize, usage: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                // Grow by doubling so that a growing run reallocates rarely.
                size: (size.max(256) as u64).next_power_of_two(),
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let view = self.views.entry(key).or_insert_with(|| {
            let uniform = make_buffer(
                "linesail uniforms",
                std::mem::size_of::<Uniforms>(),
                wgpu::BufferUsages::UNIFORM,
            );
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("linesail view"),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                }],
            });
            ViewBuffers {
                uniform,
                bind_group,
                segments: make_buffer(
                    "linesail segments",
                    seg_bytes.len(),
                    wgpu::BufferUsages::VERTEX,
                ),
                markers: make_buffer(
                    "linesail markers",
                    mark_bytes.len(),
                    wgpu::BufferUsages::VERTEX,
                ),
                n_segments: 0,
                n_markers: 0,
            }
        });
        if !fits(&view.segments, seg_bytes.len()) {
            view.segments = make_buffer(
                "linesail segments",
                seg_bytes.len(),
                wgpu::BufferUsages::VERTEX,
            );
        }
        if !fits(&view.markers, mark_bytes.len()) {
            view.markers = make_buffer(
                "linesail markers",
                mark_bytes.len(),
                wgpu::BufferUsages::VERTEX,
            );
        }
        queue.write_buffer(&view.uniform, 0, bytemuck::bytes_of(&u));
        if !seg_bytes.is_empty() {
            queue.write_buffer(&view.segments, 0, seg_bytes);
        }
        if !mark_bytes.is_empty() {
            queue.write_buffer(&view.markers, 0, mark_bytes);
        }
        view.n_segments = inst.segments.len() as u32;
        view.n_markers = inst.markers.len() as u32;
    }

    fn paint(&self, key: u64, screen_px: [u32; 2], pass: &mut wgpu::RenderPass<'static>) {
        let Some(view) = self.views.get(&key) else {
            return;
        };
        // Draw in whole-screen coordinates; egui has set the scissor to the view's clip rect.
        pass.set_viewport(0.0, 0.0, screen_px[0] as f32, screen_px[1] as f32, 0.0, 1.0);
        pass.set_bind_group(0, &view.bind_group, &[]);
        if view.n_segments > 0 {
            pass.set_pipeline(&self.segments);
            pass.set_vertex_buffer(0, view.segments.slice(..));
            pass.draw(0..6, 0..view.n_segments);
        }
        if view.n_markers > 0 {
            pass.set_pipeline(&self.markers);
            pass.set_vertex_buffer(0, view.markers.slice(..));
            pass.draw(0..6, 0..view.n_markers);
        }
    }
}

/// Paints the view's white background over the callback's rectangle.
pub struct BackgroundCallback;

impl BackgroundCallback {
    /// The egui shape that draws it.
    pub fn shape(rect: egui::Rect) -> egui::Shape {
        egui::Shape::Callback(egui_wgpu::Callback::new_paint_callback(rect, Self))
    }
}

impl CallbackTrait for BackgroundCallback {
    fn paint(
        &self,
        _info: PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(p) = resources.get::<DeploymentPipeline>() {
            pass.set_pipeline(&p.fill);
            pass.draw(0..6, 0..1);
        }
    }
}

/// The paint callback of one deployment view in one frame.
pub struct DeploymentCallback {
    /// Which view's buffers to use (views drawn in the same frame need different keys).
    pub key: u64,
    /// Frame to screen.
    pub mapping: Mapping,
    /// What to draw.
    pub instances: Arc<Instances>,
}

impl DeploymentCallback {
    /// The egui shape that draws it.
    pub fn shape(self, rect: egui::Rect) -> egui::Shape {
        egui::Shape::Callback(egui_wgpu::Callback::new_paint_callback(rect, self))
    }

    fn uniforms(&self, screen: &ScreenDescriptor) -> Uniforms {
        let ppp = screen.pixels_per_point;
        let [w, h] = [
            screen.size_in_pixels[0] as f32,
            screen.size_in_pixels[1] as f32,
        ];
        let c = self.mapping.rect.center();
        let s = self.mapping.scale as f32;
        Uniforms {
            scale: [s * ppp * 2.0 / w, s * ppp * 2.0 / h],
            offset: [c.x * ppp * 2.0 / w - 1.0, 1.0 - c.y * ppp * 2.0 / h],
            px_to_clip: [2.0 / w, 2.0 / h],
            px_per_ft: s * ppp,
            px_per_point: ppp,
        }
    }
}

impl CallbackTrait for DeploymentCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let u = self.uniforms(screen);
        if let Some(p) = resources.get_mut::<DeploymentPipeline>() {
            p.upload(device, queue, self.key, u, &self.instances);
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(p) = resources.get::<DeploymentPipeline>() {
            p.paint(self.key, info.screen_size_px, pass);
        }
    }
}
