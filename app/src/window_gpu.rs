//! The window's GPU: the surface, device and renderers it draws with, and their set-up, which the desktop waits
//! for when the window opens and the page (which cannot wait) gets a few frames later ([`GpuSetup`]).

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use kamiori_render::gpu::{Overlays, RgbaImage, Scene};
use winit::event_loop::OwnedDisplayHandle;
use winit::window::Window;

use crate::platform::{self, GpuBackend};

/// The GPU resources of the window.
pub struct Gpu {
    pub surface: wgpu::Surface<'static>,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub config: wgpu::SurfaceConfiguration,
    pub renderer: kamiori_render::gpu::Renderer,
    pub egui_renderer: egui_wgpu::Renderer,
    pub adapter_name: String,
}

/// What a frame draws: the scene with its overlays as the camera sees it, and egui's panels over it (none in an
/// export's picture).
#[derive(Clone, Copy)]
pub struct FrameContent<'a> {
    pub scene: &'a Scene,
    pub overlays: &'a Overlays,
    pub camera: &'a kamiori_render::gpu::Camera,
    pub egui: Option<(&'a [egui::ClippedPrimitive], &'a egui_wgpu::ScreenDescriptor)>,
}

/// The window's GPU while it is being set up.
pub struct GpuSetup(Rc<RefCell<Option<Result<Gpu, String>>>>);

impl GpuSetup {
    /// Starts setting the GPU up for `window`; asks the window for a frame when it is done (on the desktop, before
    /// this returns).
    pub fn start(window: Arc<Window>, display: OwnedDisplayHandle, backend: GpuBackend) -> Self {
        let slot = Rc::new(RefCell::new(None));
        let done = Rc::clone(&slot);
        platform::run_task(async move {
            let instance = platform::gpu_instance(backend, display).await;
            let gpu = Gpu::new(&instance, window.clone()).await;
            *done.borrow_mut() = Some(gpu);
            window.request_redraw();
        });
        Self(slot)
    }

    /// The GPU, or why there is none, once the set-up is done (once).
    pub fn take(&self) -> Option<Result<Gpu, String>> {
        self.0.borrow_mut().take()
    }
}

/// The limits the window's device asks for, on every platform: what WebGL2 guarantees, at the adapter's
/// resolution. The page and the desktop draw alike, and what a browser would lack shows on the desktop first.
fn device_limits(adapter: &wgpu::Adapter) -> wgpu::Limits {
    wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits())
}

/// Samples per pixel of the live view: 4× MSAA, but none on a GPU that draws in software (a CPU adapter:
/// lavapipe, llvmpipe, SwiftShader, which WebGL names and WebGPU marks as a fallback adapter), where the
/// multisampled targets would set the pace of every frame; `asked` (1 or 4) overrides.
fn live_view_samples(info: &wgpu::AdapterInfo, asked: Option<u32>) -> u32 {
    use kamiori_render::gpu::{MSAA_SAMPLES, NO_MSAA};
    if let Some(n) = asked.filter(|n| [NO_MSAA, MSAA_SAMPLES].contains(n)) {
        return n;
    }
    let name = info.name.to_ascii_lowercase();
    let software = info.device_type == wgpu::DeviceType::Cpu
        || ["swiftshader", "llvmpipe", "lavapipe", "softpipe"].iter().any(|s| name.contains(s));
    if software { NO_MSAA } else { MSAA_SAMPLES }
}

impl Gpu {
    /// Opens the GPU for `window` and makes the renderers for its surface; a failure says why, and what to do.
    async fn new(instance: &wgpu::Instance, window: Arc<Window>) -> Result<Self, String> {
        let size = window.inner_size();
        let surface = instance.create_surface(window).map_err(|e| format!("cannot draw into the window: {e}"))?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions { compatible_surface: Some(&surface), ..Default::default() })
            .await
            .map_err(|e| {
                format!(
                    "no graphics adapter found ({e}); install a Vulkan driver, e.g. `apt-get install mesa-vulkan-drivers libvulkan1`"
                )
            })?;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("kamiori window"),
                required_limits: device_limits(&adapter),
                ..Default::default()
            })
            .await
            .map_err(|e| format!("the graphics device could not be opened: {e}"))?;
        let caps = surface.get_capabilities(&adapter);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(wgpu::TextureFormat::is_srgb)
            .or(caps.formats.first().copied())
            .ok_or("the window offers no pixel format")?;
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps.alpha_modes.first().copied().unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
            color_space: wgpu::SurfaceColorSpace::Auto,
        };
        surface.configure(&device, &config);
        // A browser's WebGL2 may lack what a shader needs: say so instead of stopping with a panic.
        let scopes = [wgpu::ErrorFilter::Internal, wgpu::ErrorFilter::Validation].map(|f| device.push_error_scope(f));
        let info = adapter.get_info();
        let samples = live_view_samples(&info, crate::platform::asked_msaa());
        let renderer = kamiori_render::gpu::Renderer::with_samples(&device, format, samples);
        let egui_renderer = egui_wgpu::Renderer::new(&device, format, egui_wgpu::RendererOptions::default());
        for scope in scopes.into_iter().rev() {
            if let Some(e) = scope.pop().await {
                let backend = adapter.get_info().backend;
                return Err(format!("this browser's graphics ({backend:?}) cannot draw Kamiori: {e}"));
            }
        }
        Ok(Self {
            surface,
            device,
            queue,
            config,
            renderer,
            egui_renderer,
            adapter_name: format!("{} ({:?}, {samples}× MSAA)", info.name, info.backend),
        })
    }

    pub fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.device, &self.config);
        }
    }

    /// Encodes and submits one frame into `target`: the scene's pass, then egui's over it.
    pub fn draw(&mut self, target: &wgpu::TextureView, size: [u32; 2], content: &FrameContent) {
        let mut encoder =
            self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("kamiori frame") });
        let FrameContent { scene, overlays, camera, egui } = *content;
        self.renderer.draw(&self.device, &self.queue, &mut encoder, target, size, scene, overlays, camera);
        let mut extra = Vec::new();
        if let Some((jobs, screen)) = egui {
            extra = self.egui_renderer.update_buffers(&self.device, &self.queue, &mut encoder, jobs, screen);
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.egui_renderer.render(&mut pass.forget_lifetime(), jobs, screen);
        }
        self.queue.submit(extra.into_iter().chain(std::iter::once(encoder.finish())));
    }

    /// Draws a frame into a new texture of the window's format that can be copied from.
    pub fn draw_to_texture(&mut self, size: [u32; 2], content: &FrameContent) -> wgpu::Texture {
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kamiori capture"),
            size: wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.draw(&view, size, content);
        texture
    }

    /// Draws a frame into a texture of the window's format and reads it back (the screenshot, pictures).
    pub fn capture(&mut self, size: [u32; 2], content: &FrameContent) -> Result<RgbaImage, String> {
        let texture = self.draw_to_texture(size, content);
        let mut image = kamiori_render::gpu::PendingReadback::start(&self.device, &self.queue, &texture)
            .wait(&self.device)
            .map_err(|e| format!("reading the frame back failed: {e}"))?;
        image.make_opaque();
        Ok(image)
    }
}
