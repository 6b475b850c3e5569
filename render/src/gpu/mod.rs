//! The wgpu 3D renderer: the folded paper, two-sided and lit, with its creases and the app's overlays, drawn into
//! a window surface ([`Renderer`]) or offscreen into an image ([`Offscreen`]).
//!
//! The pipeline: `Model -> Scene::from_model` (plain data, f32 once here) `-> Renderer::draw(scene, overlays,
//! camera)` (one MSAA render pass that resolves into the caller's target).
//!
//! ```no_run
//! use kamiori_core::{Document, Script};
//! use kamiori_render::gpu::{Camera, Offscreen, Overlays, Scene, save_png};
//!
//! let script = Script::parse(r#"{ "format": "kamiori-script", "version": 1, "paper": {}, "steps": [] }"#)?;
//! let doc = Document::from_script(&script)?;
//! let scene = Scene::from_model(doc.model(), doc.paper(), doc.thickness());
//! let camera = Camera::top(scene.sheet_min, scene.sheet_max);
//! let image = Offscreen::new()?.render(&scene, &Overlays::default(), &camera, [512, 512])?;
//! save_png(&image, "sheet.png")?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Coordinates
//! World space is the core's (z toward the viewer of the top view). Screen pixels have their origin at the top
//! left of the viewport, x right, y down. Layers that lie in one plane are told apart by their stack rank: the
//! depth of each face is nudged toward the camera by `rank * layer gap` (see [`scene`]), so the picture shows
//! them in stack order without moving anything on screen.

mod camera;
mod geometry;
mod offscreen;
mod overlays;
mod renderer;
pub mod scene;
pub mod style;

use std::path::Path;

pub use camera::{Camera, FIELD_OF_VIEW_DEG, FRAME_MARGIN, ORBIT_RAD_PER_PX, Projection, ZOOM_RANGE};
pub use offscreen::{Offscreen, PendingReadback};
pub use overlays::{Circle, Overlays};
pub use renderer::{MSAA_SAMPLES, NO_MSAA, Renderer, TABLE_COLOR};
pub use scene::{LineKind, Scene, SceneBend, SceneEdge, SceneFace};
/// The wgpu this renderer is built with, for callers that need its types.
pub use wgpu;

/// What can go wrong drawing a picture.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No GPU or software rasteriser could be found.
    #[error(
        "no graphics adapter found ({0}); install a Vulkan driver, e.g. `apt-get install mesa-vulkan-drivers \
         libvulkan1` (lavapipe, a software renderer), or a GPU driver"
    )]
    NoAdapter(String),
    /// The adapter would not give a device.
    #[error("the graphics device could not be opened: {0}")]
    Device(String),
    /// The requested picture is empty or larger than the device can draw.
    #[error("image size {width}x{height} is not possible here (each side from 1 to {max} pixels)")]
    BadSize { width: u32, height: u32, max: u32 },
    /// wgpu reported an error while drawing.
    #[error("drawing failed: {0}")]
    Gpu(String),
    /// The picture could not be read back from the device.
    #[error("reading the picture back failed: {0}")]
    Readback(String),
    /// The PNG could not be written.
    #[error("{path}: {message}")]
    Png { path: String, message: String },
}

/// An 8-bit RGBA picture, rows top to bottom, sRGB colour, unpremultiplied alpha.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    /// The pixel at column `x`, row `y` (from the top), or `None` outside the picture.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = ((y * self.width + x) * 4) as usize;
        self.pixels.get(i..i + 4).and_then(|p| p.try_into().ok())
    }

    /// Every pixel made opaque (a window's surface may leave alpha as it likes; a window or a page is opaque).
    pub fn make_opaque(&mut self) {
        for p in self.pixels.chunks_exact_mut(4) {
            p[3] = 255;
        }
    }
}

/// `image` as an 8-bit RGBA PNG (sRGB), in memory.
pub fn png_bytes(image: &RgbaImage) -> Result<Vec<u8>, crate::png::EncodingError> {
    let pixels = crate::png::Pixels::Rgba(&image.pixels);
    crate::png::encode(image.width, image.height, pixels, crate::png::Compression::default(), true)
}

/// Writes `image` as an 8-bit RGBA PNG.
pub fn save_png(image: &RgbaImage, path: impl AsRef<Path>) -> Result<(), RenderError> {
    let path = path.as_ref();
    let fail = |message: String| RenderError::Png { path: path.display().to_string(), message };
    let bytes = png_bytes(image).map_err(|e| fail(e.to_string()))?;
    std::fs::write(path, bytes).map_err(|e| fail(e.to_string()))
}

/// Reads an 8-bit RGBA PNG (as [`save_png`] writes them; golden images).
pub fn load_png(path: impl AsRef<Path>) -> Result<RgbaImage, RenderError> {
    let path = path.as_ref();
    let fail = |message: String| RenderError::Png { path: path.display().to_string(), message };
    let file = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
    let mut reader = png::Decoder::new(std::io::BufReader::new(file)).read_info().map_err(|e| fail(e.to_string()))?;
    let size = reader.output_buffer_size().ok_or_else(|| fail("the image is too large".into()))?;
    let mut pixels = vec![0; size];
    let info = reader.next_frame(&mut pixels).map_err(|e| fail(e.to_string()))?;
    if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
        return Err(fail(format!("expected 8-bit RGBA, found {:?} {:?}", info.color_type, info.bit_depth)));
    }
    pixels.truncate(info.buffer_size());
    Ok(RgbaImage { width: info.width, height: info.height, pixels })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_adapter_says_what_to_install() {
        let message = RenderError::NoAdapter("No suitable graphics adapter found".into()).to_string();
        assert!(message.contains("mesa-vulkan-drivers"), "{message}");
    }

    #[test]
    fn png_round_trips() {
        let image = RgbaImage { width: 2, height: 1, pixels: vec![1, 2, 3, 255, 200, 100, 50, 128] };
        let path = std::env::temp_dir().join(format!("kamiori-png-{}.png", std::process::id()));
        save_png(&image, &path).expect("writes");
        let back = load_png(&path).expect("reads");
        let _ = std::fs::remove_file(&path);
        assert_eq!(back, image);
        assert_eq!(back.pixel(1, 0), Some([200, 100, 50, 128]));
        assert_eq!(back.pixel(2, 0), None);
    }
}
