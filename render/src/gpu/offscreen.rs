//! Headless rendering: a device of its own (a GPU, or lavapipe on machines without one), a target texture and a
//! read-back into an [`RgbaImage`]: blocking ([`Offscreen::render`]), or asked for on later frames
//! ([`PendingReadback`], for a page, which cannot wait for the GPU).

use std::sync::{Arc, Mutex};

use super::camera::Camera;
use super::overlays::Overlays;
use super::renderer::Renderer;
use super::scene::Scene;
use super::{RenderError, RgbaImage};

/// Offscreen pictures are 8-bit RGBA; by default the target is sRGB and the hardware encodes.
const DEFAULT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The formats that read back as [`RgbaImage`] bytes without swizzling.
const FORMATS: [wgpu::TextureFormat; 2] = [wgpu::TextureFormat::Rgba8UnormSrgb, wgpu::TextureFormat::Rgba8Unorm];
const BYTES_PER_PIXEL: u32 = 4;

/// A target texture and its read-back buffer, for one size.
struct Target {
    size: [u32; 2],
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    readback: wgpu::Buffer,
    /// Row pitch of `readback` (wgpu wants multiples of 256 bytes).
    padded_row: u32,
}

/// Draws scenes into images, without a window.
pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    renderer: Renderer,
    target: Option<Target>,
    adapter: wgpu::AdapterInfo,
}

impl Offscreen {
    /// Opens a headless device (backends from `WGPU_BACKEND`, else whatever the system offers). Fails with
    /// [`RenderError::NoAdapter`], saying what to install, where there is no graphics driver at all.
    pub fn new() -> Result<Self, RenderError> {
        Self::with_format(DEFAULT_FORMAT)
    }

    /// As [`Offscreen::new`], drawing into `Rgba8UnormSrgb` (the default) or `Rgba8Unorm` (where the shaders
    /// encode sRGB themselves, as on a window surface without an sRGB format). Other formats fall back to the
    /// default.
    pub fn with_format(format: wgpu::TextureFormat) -> Result<Self, RenderError> {
        let format = if FORMATS.contains(&format) { format } else { DEFAULT_FORMAT };
        let adapter = find_adapter()?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("kamiori offscreen"),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        let renderer = Renderer::new(&device, format);
        Ok(Self { device, queue, renderer, target: None, adapter: adapter.get_info() })
    }

    /// The adapter in use, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub fn adapter_name(&self) -> String {
        format!("{} ({:?})", self.adapter.name, self.adapter.backend)
    }

    /// The renderer, e.g. to set [`Renderer::pixels_per_point`].
    pub fn renderer_mut(&mut self) -> &mut Renderer {
        &mut self.renderer
    }

    /// Draws one picture of `size_px` = [width, height] pixels.
    pub fn render(
        &mut self,
        scene: &Scene,
        overlays: &Overlays,
        camera: &Camera,
        size_px: [u32; 2],
    ) -> Result<RgbaImage, RenderError> {
        let max = self.device.limits().max_texture_dimension_2d;
        if size_px.iter().any(|&s| s == 0 || s > max) {
            return Err(RenderError::BadSize { width: size_px[0], height: size_px[1], max });
        }
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        self.ensure_target(size_px);
        let target = self.target.as_ref().ok_or_else(|| RenderError::Gpu("no target texture".into()))?;
        let mut encoder =
            self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("kamiori offscreen") });
        self.renderer.draw(&self.device, &self.queue, &mut encoder, &target.view, size_px, scene, overlays, camera);
        encoder.copy_texture_to_buffer(
            target.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &target.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(target.padded_row),
                    rows_per_image: Some(size_px[1]),
                },
            },
            extent(size_px),
        );
        self.queue.submit([encoder.finish()]);
        let errors = [pollster::block_on(memory.pop()), pollster::block_on(validation.pop())];
        if let Some(error) = errors.into_iter().flatten().next() {
            return Err(RenderError::Gpu(error.to_string()));
        }
        read_back(&self.device, target)
    }

    /// Draws one picture as [`Offscreen::render`] does, without waiting for it: the image comes from
    /// [`PendingReadback::poll`] with [`Offscreen::device`] once the GPU is done.
    pub fn render_pending(
        &mut self,
        scene: &Scene,
        overlays: &Overlays,
        camera: &Camera,
        size_px: [u32; 2],
    ) -> Result<PendingReadback, RenderError> {
        let max = self.device.limits().max_texture_dimension_2d;
        if size_px.iter().any(|&s| s == 0 || s > max) {
            return Err(RenderError::BadSize { width: size_px[0], height: size_px[1], max });
        }
        self.ensure_target(size_px);
        let target = self.target.as_ref().ok_or_else(|| RenderError::Gpu("no target texture".into()))?;
        let mut encoder =
            self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("kamiori offscreen") });
        self.renderer.draw(&self.device, &self.queue, &mut encoder, &target.view, size_px, scene, overlays, camera);
        self.queue.submit([encoder.finish()]);
        Ok(PendingReadback::start(&self.device, &self.queue, &target.texture))
    }

    /// The device the pictures are drawn on (to poll a [`PendingReadback`] with).
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    fn ensure_target(&mut self, size: [u32; 2]) {
        if self.target.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kamiori offscreen target"),
            size: extent(size),
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.renderer.target_format(),
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let padded_row = (size[0] * BYTES_PER_PIXEL).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("kamiori offscreen read-back"),
            size: u64::from(padded_row) * u64::from(size[1]),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.target = Some(Target { size, texture, view, readback, padded_row });
    }
}

/// An adapter from the backends `WGPU_BACKEND` names; without it, Vulkan (or Metal, DX12) first and GL only
/// when they have none: probing GL through EGL wakes libwayland, which complains on headless machines.
fn find_adapter() -> Result<wgpu::Adapter, RenderError> {
    let request = |backends: Option<wgpu::Backends>| {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        if let Some(backends) = backends {
            desc.backends = backends;
        }
        let instance = wgpu::Instance::new(desc);
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
    };
    let chosen = std::env::var_os("WGPU_BACKEND").is_some();
    let first = request((!chosen).then_some(wgpu::Backends::PRIMARY));
    match first {
        Err(_) if !chosen => request(Some(wgpu::Backends::GL)),
        other => other,
    }
    .map_err(|e| RenderError::NoAdapter(e.to_string()))
}

fn extent(size: [u32; 2]) -> wgpu::Extent3d {
    wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 }
}

/// A picture on its way back from the GPU, asked for on later frames instead of waited for: a page cannot block
/// on the GPU (the browser maps buffers in its own time). [`PendingReadback::start`] copies a texture that has
/// been drawn into a buffer of its own and asks for the mapping; [`PendingReadback::poll`] gives the image once
/// the mapping has come.
pub struct PendingReadback {
    buffer: wgpu::Buffer,
    size: [u32; 2],
    padded_row: u32,
    /// The texture's pixels are BGRA (a window surface's format) and are swapped into RGBA.
    bgra: bool,
    /// Set by the mapping's callback.
    mapped: Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>,
    taken: bool,
}

impl PendingReadback {
    /// Copies `texture` (8-bit RGBA or BGRA, with `COPY_SRC`; drawn by work already submitted) into a new
    /// buffer and asks for it to be mapped.
    pub fn start(device: &wgpu::Device, queue: &wgpu::Queue, texture: &wgpu::Texture) -> Self {
        let size = [texture.width(), texture.height()];
        let padded_row = (size[0] * BYTES_PER_PIXEL).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("kamiori pending read-back"),
            size: u64::from(padded_row) * u64::from(size[1]),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder =
            device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("kamiori read-back copy") });
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(size[1]),
                },
            },
            extent(size),
        );
        queue.submit([encoder.finish()]);
        let mapped = Arc::new(Mutex::new(None));
        let done = mapped.clone();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |result| {
            if let Ok(mut slot) = done.lock() {
                *slot = Some(result);
            }
        });
        let bgra = matches!(texture.format(), wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb);
        Self { buffer, size, padded_row, bgra, mapped, taken: false }
    }

    /// Waits for the GPU and gives the image: the blocking read-back (the app's screenshots and pictures).
    pub fn wait(mut self, device: &wgpu::Device) -> Result<RgbaImage, RenderError> {
        device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| RenderError::Readback(e.to_string()))?;
        self.poll(device).unwrap_or_else(|| Err(RenderError::Readback("the GPU did not map the picture".into())))
    }

    /// The picture's size in pixels.
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// Lets the device run its callbacks without waiting, then gives the image once it has been mapped (once:
    /// later calls give an error); `None` while the GPU is still at it.
    pub fn poll(&mut self, device: &wgpu::Device) -> Option<Result<RgbaImage, RenderError>> {
        if self.taken {
            return Some(Err(RenderError::Readback("the picture was already taken".into())));
        }
        if let Err(e) = device.poll(wgpu::PollType::Poll) {
            return Some(Err(RenderError::Readback(e.to_string())));
        }
        let result = self.mapped.lock().ok().and_then(|mut slot| slot.take())?;
        self.taken = true;
        Some(
            result
                .map_err(|e| RenderError::Readback(e.to_string()))
                .and_then(|()| self.copy_out().map_err(RenderError::Readback)),
        )
    }

    fn copy_out(&self) -> Result<RgbaImage, String> {
        let slice = self.buffer.slice(..);
        let mut image = {
            let mapped = slice.get_mapped_range().map_err(|e| e.to_string())?;
            unpad(&mapped, self.size, self.padded_row)
        };
        self.buffer.unmap();
        if self.bgra {
            for p in image.pixels.chunks_exact_mut(4) {
                p.swap(0, 2);
            }
        }
        Ok(image)
    }
}

/// The rows of a mapped read-back buffer without their padding.
fn unpad(mapped: &[u8], [width, height]: [u32; 2], padded_row: u32) -> RgbaImage {
    let row = (width * BYTES_PER_PIXEL) as usize;
    let mut pixels = Vec::with_capacity(row * height as usize);
    for chunk in mapped.chunks(padded_row as usize).take(height as usize) {
        pixels.extend_from_slice(&chunk[..row]);
    }
    RgbaImage { width, height, pixels }
}

/// Maps the read-back buffer, waits for the GPU, and copies the rows out without their padding.
fn read_back(device: &wgpu::Device, target: &Target) -> Result<RgbaImage, RenderError> {
    let (sender, receiver) = std::sync::mpsc::channel();
    let slice = target.readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, move |result| {
        // The receiver waits below; a send can only fail once it has given up.
        let _ = sender.send(result);
    });
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| RenderError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let image = {
        let mapped = slice.get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
        unpad(&mapped, target.size, target.padded_row)
    };
    target.readback.unmap();
    Ok(image)
}

#[cfg(test)]
mod tests {
    use kamiori_core::{Document, Script};

    use super::*;

    /// A sheet folded in half (to 120°) and the iso camera on it.
    fn half_folded() -> (Scene, Camera) {
        let script = Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": {}, "steps": [ { "title": "half", "ops": [
                { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
                { "op": "fold", "at": [0.5, 0.9], "angle": 120 } ] } ] }"#,
        )
        .expect("a valid script");
        let doc = Document::from_script(&script).expect("the script replays");
        let scene = Scene::from_model(doc.model(), doc.paper(), doc.thickness());
        let camera = Camera::iso(scene.sheet_min, scene.sheet_max);
        (scene, camera)
    }

    /// A sheet folded in half, drawn at 300x200 (rows of 1200 bytes padded to 1280): the picture that comes back
    /// by polling is the blocking one's, pixel for pixel.
    #[test]
    fn a_pending_read_back_gives_the_blocking_picture() {
        let (scene, camera) = half_folded();
        let size = [300, 200];
        let mut offscreen = Offscreen::new().expect("the render tests need a graphics adapter");
        let blocking = offscreen.render(&scene, &Overlays::default(), &camera, size).expect("drawn");
        let mut pending = offscreen.render_pending(&scene, &Overlays::default(), &camera, size).expect("started");
        assert_eq!(pending.size(), size);
        // Polled as a page would, on frame after frame (a bound instead of a clock: a hang fails the test).
        let polled = (0..1_000_000)
            .find_map(|_| {
                std::thread::yield_now();
                pending.poll(offscreen.device())
            })
            .expect("the picture came back")
            .expect("read back");
        assert_eq!(polled, blocking);
        let background = blocking.pixel(0, 0).expect("a corner");
        assert!(blocking.pixels.chunks_exact(4).any(|p| p != background), "the paper is in the picture");
        assert!(matches!(pending.poll(offscreen.device()), Some(Err(RenderError::Readback(_)))), "taken once");
    }

    /// The live view's renderer without multisampling (software GPUs) draws the 4× picture but for the edges'
    /// antialiasing, and one renderer drawing at two sizes by turns (a window and an export's pictures) keeps
    /// each size's targets: the same picture every time.
    #[test]
    fn one_sample_draws_the_picture_but_its_edges_and_sizes_can_alternate() {
        let (scene, camera) = half_folded();
        let none = Overlays::default();
        let mut offscreen = Offscreen::new().expect("the render tests need a graphics adapter");
        let antialiased = offscreen.render(&scene, &none, &camera, [200, 160]).expect("drawn");
        let format = offscreen.renderer.target_format();
        offscreen.renderer = Renderer::with_samples(&offscreen.device, format, crate::gpu::NO_MSAA);
        assert_eq!(offscreen.renderer.samples(), crate::gpu::NO_MSAA);
        let plain = offscreen.render(&scene, &none, &camera, [200, 160]).expect("drawn");
        let close = |a: &[u8], b: &[u8]| a.iter().zip(b).all(|(x, y)| x.abs_diff(*y) <= 8);
        let pixels = |i: &RgbaImage| i.pixels.chunks_exact(4).map(<[u8]>::to_vec).collect::<Vec<_>>();
        let (a, p) = (pixels(&antialiased), pixels(&plain));
        let same = a.iter().zip(&p).filter(|(x, y)| close(x, y)).count();
        assert!(same as f64 >= 0.97 * a.len() as f64, "{same} of {} pixels as at 4×", a.len());
        assert!(same < a.len(), "the edges are not antialiased");
        let small = offscreen.render(&scene, &none, &camera, [64, 48]).expect("drawn");
        assert_eq!(offscreen.render(&scene, &none, &camera, [200, 160]).expect("drawn"), plain);
        assert_eq!(offscreen.render(&scene, &none, &camera, [64, 48]).expect("drawn"), small);
    }
}
