//! The renderer: pipelines, per-frame buffers and the MSAA targets; one render pass per [`Renderer::draw`].
//!
//! Draw order within the pass: paper (depth-tested and written, layers lifted by rank, a slope-scaled depth bias
//! so lines on a tilted face are not half hidden by it), the highlight tint (same depth, blended), model edges
//! (depth-tested, lifted half a layer), then overlay lines and markers (no depth test).

use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt;

use super::camera::Camera;
use super::geometry::{self, LineInstance, PaperVertex, PointInstance};
use super::overlays::Overlays;
use super::scene::{LAYER_GAP, Scene};
use super::style;

/// Samples per pixel of the antialiased colour and depth targets.
pub const MSAA_SAMPLES: u32 = 4;
/// Samples per pixel without multisampling: a GPU that draws in software (SwiftShader, lavapipe) keeps up with a
/// live view only so (in the browser tests a fold drag's frames come 116 ms apart on WebGPU at 4×, 33 ms at 1×).
pub const NO_MSAA: u32 = 1;
/// The table under the paper (sRGB).
pub const TABLE_COLOR: [u8; 3] = [0x30, 0x36, 0x3d];
/// Depth format of the pass.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The paper is pushed back by this many times its depth slope per pixel, so that a line of a couple of pixels
/// drawn on a tilted face stays in front of it.
const FACE_SLOPE_BIAS: f32 = 2.0;

/// The per-frame uniforms (`common.wgsl`, `Frame`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct FrameUniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light_dir: [f32; 4],
    front: [f32; 4],
    back: [f32; 4],
    highlight: [f32; 4],
    viewport: [f32; 2],
    layer_gap: f32,
    encode_srgb: f32,
    px_scale: f32,
    ambient: f32,
    diffuse: f32,
    rim_px: f32,
}

/// A vertex or instance buffer that grows as needed and is rewritten every frame.
struct FrameBuffer {
    label: &'static str,
    buffer: Option<wgpu::Buffer>,
    /// How many elements the last upload held.
    count: u32,
}

impl FrameBuffer {
    fn new(label: &'static str) -> Self {
        Self { label, buffer: None, count: 0 }
    }

    fn upload<T: Pod>(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[T]) {
        self.count = data.len() as u32;
        let bytes: &[u8] = bytemuck::cast_slice(data);
        if bytes.is_empty() {
            return;
        }
        match &self.buffer {
            Some(b) if b.size() >= bytes.len() as u64 => queue.write_buffer(b, 0, bytes),
            _ => {
                let size = (bytes.len() as u64).next_power_of_two().max(256);
                let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(self.label),
                    size,
                    usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                queue.write_buffer(&buffer, 0, bytes);
                self.buffer = Some(buffer);
            }
        }
    }

    /// The buffer's filled part, when it holds anything.
    fn filled(&self) -> Option<(wgpu::BufferSlice<'_>, u32)> {
        let buffer = self.buffer.as_ref().filter(|_| self.count > 0)?;
        Some((buffer.slice(..), self.count))
    }
}

/// How many sizes' targets a renderer keeps.
const TARGET_SIZES_KEPT: usize = 2;

/// The MSAA colour (none without multisampling: the pass draws into the target itself) and depth targets, for
/// one size.
struct Targets {
    size: [u32; 2],
    color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

/// The pipelines of a pass.
struct Pipelines {
    paper: wgpu::RenderPipeline,
    highlight: wgpu::RenderPipeline,
    model_lines: wgpu::RenderPipeline,
    overlay_lines: wgpu::RenderPipeline,
    points: wgpu::RenderPipeline,
}

/// Draws scenes into textures of one format (a window surface's, or an offscreen image's).
pub struct Renderer {
    target_format: wgpu::TextureFormat,
    /// Samples per pixel: [`MSAA_SAMPLES`] or [`NO_MSAA`].
    samples: u32,
    pipelines: Pipelines,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    paper: FrameBuffer,
    highlight: FrameBuffer,
    model_lines: FrameBuffer,
    overlay_lines: FrameBuffer,
    points: FrameBuffer,
    /// The targets of the last sizes drawn at, the latest last (a window that also draws an export's pictures
    /// keeps both instead of making them anew twice a frame).
    targets: Vec<Targets>,
    /// Physical pixels per logical pixel: scales every line width and marker size (HiDPI screens). Default 1.
    pub pixels_per_point: f32,
}

impl Renderer {
    /// Pipelines for drawing into textures of `target_format` (sRGB or not: the shaders encode when needed), with
    /// [`MSAA_SAMPLES`] samples a pixel.
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        Self::with_samples(device, target_format, MSAA_SAMPLES)
    }

    /// As [`Renderer::new`] with `samples` a pixel: [`MSAA_SAMPLES`], or [`NO_MSAA`] (any other count is taken as
    /// [`MSAA_SAMPLES`]).
    pub fn with_samples(device: &wgpu::Device, target_format: wgpu::TextureFormat, samples: u32) -> Self {
        let samples = if samples == NO_MSAA { NO_MSAA } else { MSAA_SAMPLES };
        let uniforms = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("kamiori frame uniforms"),
            contents: bytemuck::bytes_of(&FrameUniforms::zeroed()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kamiori frame"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("kamiori frame"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniforms.as_entire_binding() }],
        });
        Self {
            target_format,
            samples,
            pipelines: Pipelines::new(device, &layout, target_format, samples),
            uniforms,
            bind_group,
            paper: FrameBuffer::new("kamiori paper"),
            highlight: FrameBuffer::new("kamiori highlight"),
            model_lines: FrameBuffer::new("kamiori edges"),
            overlay_lines: FrameBuffer::new("kamiori overlay lines"),
            points: FrameBuffer::new("kamiori markers"),
            targets: Vec::new(),
            pixels_per_point: 1.0,
        }
    }

    /// The format this renderer draws into.
    pub fn target_format(&self) -> wgpu::TextureFormat {
        self.target_format
    }

    /// Samples per pixel.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Clears to the table colour and draws scene + overlays into `target` (resolving MSAA), in its own render
    /// pass. `target` must have the renderer's format and be `size_px` large. Uploads this frame's data with
    /// `queue.write_buffer`, so call it once per submitted encoder. Draws nothing for an empty size.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        scene: &Scene,
        overlays: &Overlays,
        camera: &Camera,
    ) {
        if size_px[0] == 0 || size_px[1] == 0 {
            return;
        }
        self.ensure_targets(device, size_px);
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&self.frame_uniforms(size_px, scene, camera)));
        self.paper.upload(device, queue, &geometry::paper_vertices(scene));
        self.highlight.upload(device, queue, &geometry::highlight_vertices(scene, overlays.highlight_face));
        self.model_lines.upload(device, queue, &geometry::model_lines(scene));
        self.overlay_lines.upload(device, queue, &geometry::overlay_lines(overlays));
        self.points.upload(device, queue, &geometry::overlay_points(overlays));
        let Some(targets) = self.targets.last() else { return };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("kamiori scene"),
            color_attachments: &[Some(match &targets.color {
                Some(msaa) => wgpu::RenderPassColorAttachment {
                    view: msaa,
                    depth_slice: None,
                    resolve_target: Some(target),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(self.clear_color()),
                        store: wgpu::StoreOp::Discard,
                    },
                },
                None => wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(self.clear_color()),
                        store: wgpu::StoreOp::Store,
                    },
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.bind_group, &[]);
        let p = &self.pipelines;
        draw_vertices(&mut pass, &p.paper, &self.paper);
        draw_vertices(&mut pass, &p.highlight, &self.highlight);
        draw_instances(&mut pass, &p.model_lines, &self.model_lines);
        draw_instances(&mut pass, &p.overlay_lines, &self.overlay_lines);
        draw_instances(&mut pass, &p.points, &self.points);
    }

    /// Makes the targets of `size` the last of [`Renderer::targets`], made if none is kept.
    fn ensure_targets(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if let Some(k) = self.targets.iter().position(|t| t.size == size) {
            let kept = self.targets.remove(k);
            self.targets.push(kept);
            return;
        }
        if self.targets.len() >= TARGET_SIZES_KEPT {
            self.targets.remove(0);
        }
        let texture = |label, format| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 },
                    mip_level_count: 1,
                    sample_count: self.samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        self.targets.push(Targets {
            size,
            color: (self.samples > NO_MSAA).then(|| texture("kamiori msaa colour", self.target_format)),
            depth: texture("kamiori msaa depth", DEPTH_FORMAT),
        });
    }

    fn frame_uniforms(&self, size_px: [u32; 2], scene: &Scene, camera: &Camera) -> FrameUniforms {
        let aspect = f64::from(size_px[0]) / f64::from(size_px[1]);
        let [lx, ly, lz] = style::LIGHT_FROM_VIEW.map(f64::from);
        let light = (camera.right() * lx + camera.up() * ly - camera.forward() * lz).normalize();
        let highlight = style::linear(style::HIGHLIGHT_COLOR);
        FrameUniforms {
            view_proj: camera.view_proj(aspect as f32).to_cols_array_2d(),
            eye: camera.eye_for_shader(aspect).as_vec4().to_array(),
            light_dir: light.as_vec3().extend(0.0).to_array(),
            front: style::linear_rgb(scene.front.0),
            back: style::linear_rgb(scene.back.0),
            highlight,
            viewport: [size_px[0] as f32, size_px[1] as f32],
            layer_gap: (LAYER_GAP * scene.sheet_size) as f32,
            encode_srgb: if self.target_format.is_srgb() { 0.0 } else { 1.0 },
            px_scale: self.pixels_per_point,
            ambient: style::AMBIENT,
            diffuse: style::DIFFUSE,
            rim_px: style::MARKER_RIM_PX,
        }
    }

    /// The table colour as the clear value: linear for an sRGB target (the hardware encodes it), else encoded.
    fn clear_color(&self) -> wgpu::Color {
        let [r, g, b] = if self.target_format.is_srgb() {
            TABLE_COLOR.map(|c| f64::from(style::srgb_to_linear(c)))
        } else {
            TABLE_COLOR.map(|c| f64::from(c) / 255.0)
        };
        wgpu::Color { r, g, b, a: 1.0 }
    }
}

fn draw_vertices(pass: &mut wgpu::RenderPass<'_>, pipeline: &wgpu::RenderPipeline, buffer: &FrameBuffer) {
    if let Some((slice, count)) = buffer.filled() {
        pass.set_pipeline(pipeline);
        pass.set_vertex_buffer(0, slice);
        pass.draw(0..count, 0..1);
    }
}

/// Instanced quads: six vertices per instance, made in the vertex shader.
fn draw_instances(pass: &mut wgpu::RenderPass<'_>, pipeline: &wgpu::RenderPipeline, buffer: &FrameBuffer) {
    if let Some((slice, count)) = buffer.filled() {
        pass.set_pipeline(pipeline);
        pass.set_vertex_buffer(0, slice);
        pass.draw(0..6, 0..count);
    }
}

const PAPER_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32, 3 => Float32];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 8] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32, 2 => Float32x3, 3 => Float32, 4 => Float32x4, 5 => Float32x3, 6 => Float32,
    7 => Float32
];
const POINT_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32, 2 => Float32x4, 3 => Float32x4];

/// Straight-alpha blending that keeps the target opaque.
const OVER: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::SrcAlpha,
        dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
        operation: wgpu::BlendOperation::Add,
    },
};

/// One pipeline's choices.
struct PipelineSpec<'a> {
    label: &'static str,
    module: &'a wgpu::ShaderModule,
    vertex: &'static str,
    fragment: &'static str,
    buffer: wgpu::VertexBufferLayout<'static>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    bias: wgpu::DepthBiasState,
    blend: Option<wgpu::BlendState>,
}

impl Pipelines {
    fn new(
        device: &wgpu::Device,
        bind_layout: &wgpu::BindGroupLayout,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kamiori"),
            bind_group_layouts: &[Some(bind_layout)],
            immediate_size: 0,
        });
        let module = |label, body: &str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(format!("{}\n{body}", include_str!("shaders/common.wgsl")).into()),
            })
        };
        let paper = module("kamiori paper", include_str!("shaders/paper.wgsl"));
        let lines = module("kamiori lines", include_str!("shaders/lines.wgsl"));
        let points = module("kamiori points", include_str!("shaders/points.wgsl"));
        let build = |spec: PipelineSpec| build_pipeline(device, &layout, format, samples, spec);
        let face_bias = wgpu::DepthBiasState { constant: 0, slope_scale: FACE_SLOPE_BIAS, clamp: 0.0 };
        let paper_buffer = vertex_layout::<PaperVertex>(wgpu::VertexStepMode::Vertex, &PAPER_ATTRIBUTES);
        let line_buffer = vertex_layout::<LineInstance>(wgpu::VertexStepMode::Instance, &LINE_ATTRIBUTES);
        let point_buffer = vertex_layout::<PointInstance>(wgpu::VertexStepMode::Instance, &POINT_ATTRIBUTES);
        let spec = |label, module, vertex, fragment, buffer| PipelineSpec {
            label,
            module,
            vertex,
            fragment,
            buffer,
            depth_write: false,
            depth_compare: wgpu::CompareFunction::Always,
            bias: wgpu::DepthBiasState::default(),
            blend: Some(OVER),
        };
        use wgpu::CompareFunction::{Less, LessEqual};
        Self {
            paper: build(PipelineSpec {
                depth_write: true,
                depth_compare: Less,
                bias: face_bias,
                blend: None,
                ..spec("kamiori paper", &paper, "vs_paper", "fs_paper", paper_buffer.clone())
            }),
            highlight: build(PipelineSpec {
                depth_compare: LessEqual,
                bias: face_bias,
                ..spec("kamiori highlight", &paper, "vs_paper", "fs_highlight", paper_buffer)
            }),
            model_lines: build(PipelineSpec {
                depth_compare: LessEqual,
                ..spec("kamiori edges", &lines, "vs_model_line", "fs_line", line_buffer.clone())
            }),
            overlay_lines: build(spec("kamiori overlay lines", &lines, "vs_overlay_line", "fs_line", line_buffer)),
            points: build(spec("kamiori markers", &points, "vs_point", "fs_point", point_buffer)),
        }
    }
}

fn vertex_layout<T>(
    step_mode: wgpu::VertexStepMode,
    attributes: &'static [wgpu::VertexAttribute],
) -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout { array_stride: std::mem::size_of::<T>() as u64, step_mode, attributes }
}

fn build_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
    samples: u32,
    spec: PipelineSpec,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some(spec.vertex),
            compilation_options: Default::default(),
            buffers: &[Some(spec.buffer)],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            // Paper has two sides: nothing is culled.
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(spec.depth_write),
            depth_compare: Some(spec.depth_compare),
            stencil: wgpu::StencilState::default(),
            bias: spec.bias,
        }),
        multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some(spec.fragment),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState { format, blend: spec.blend, write_mask: wgpu::ColorWrites::ALL })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
