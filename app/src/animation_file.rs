//! An animation file made a frame at a time, on any platform: which frames there are (the moments of
//! [`crate::animation`], each framed as `kamiori render` frames a model), and their encoding as a GIF or an APNG.
//!
//! [`AnimationWriter`] asks for one picture after another ([`AnimationWriter::next_frame`]) and takes each once it
//! is drawn ([`AnimationWriter::add_frame`]), so whoever draws can take its time: `kamiori animate` and the desktop
//! export draw on an offscreen GPU and wait, the browser draws on the window's device and gets the picture back on
//! a later frame (see [`crate::export_job`]).

use std::io::Write;
use std::path::Path;

use kamiori_core::{Document, Model};
use kamiori_render::diagram::View;
use kamiori_render::gpu::{Camera, RgbaImage, Scene};

use crate::animation::{Animator, frame_times};
use crate::cli::Failure;
use crate::platform::Instant;

/// The last frame stays this long (GIF centiseconds), so a looping animation shows the finished model.
const FINAL_HOLD_CS: u16 = 200;
const MAX_FPS: u32 = 100;
const MAX_STEP_SECONDS: f64 = 60.0;
/// The view of a step that sets none, when no view is asked for.
const DEFAULT_VIEW: &str = "iso";
/// The view of a step that sets none and whose diagram is seen from below.
const DEFAULT_VIEW_BELOW: &str = "iso-below";
/// GIF's NeuQuant: 1 learns from every pixel it is given (best), 30 from one in 30 (fastest).
const GIF_SAMPLE_FACTOR: i32 = 10;

/// What an animation is made with (the command line's flags, or the app's defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationOptions {
    /// Frame size in pixels.
    pub size: [u32; 2],
    pub fps: u32,
    /// Seconds each step's folds take.
    pub step_seconds: f64,
    /// One view for every frame; `None`: each step's own (iso where it sets none).
    pub view: Option<String>,
}

impl Default for AnimationOptions {
    /// As `kamiori animate` without flags: 600×600, 15 frames a second, a second a step, each step's own view.
    fn default() -> Self {
        Self { size: [600, 600], fps: 15, step_seconds: 1.0, view: None }
    }
}

/// The kinds of animation file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Gif,
    Apng,
}

/// The kind of file an output's extension asks for (.gif, or .apng / .png).
pub fn output_format(output: &Path) -> Result<Format, Failure> {
    let ext = output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("gif") => Ok(Format::Gif),
        Some("apng" | "png") => Ok(Format::Apng),
        _ => Err(Failure::BadInput(format!("{}: the output must end in .gif or .apng", output.display()))),
    }
}

/// Refuses what no animation can be made with: the output's kind, a size, a frame rate or a step time.
pub fn check_options(output: &Path, options: &AnimationOptions) -> Result<(), Failure> {
    let format = output_format(output)?;
    let size = options.size;
    let shown = format!("{}x{}", size[0], size[1]);
    if format == Format::Gif && size.iter().any(|&s| s > u32::from(u16::MAX)) {
        return Err(Failure::BadInput(format!("--size {shown}: a GIF is at most 65535 pixels a side")));
    }
    if options.fps == 0 || options.fps > MAX_FPS {
        return Err(Failure::BadInput(format!("--fps {}: give 1 to {MAX_FPS} frames a second", options.fps)));
    }
    let seconds = options.step_seconds;
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= MAX_STEP_SECONDS) {
        return Err(Failure::BadInput(format!(
            "--step-seconds {seconds}: give a time above 0 and up to {MAX_STEP_SECONDS}"
        )));
    }
    if let Some(view) = &options.view
        && !Camera::VIEW_NAMES.contains(&view.as_str())
    {
        return Err(Failure::BadInput(format!("--view `{view}` is not one of {}", Camera::VIEW_NAMES.join(", "))));
    }
    Ok(())
}

/// The view of each step's frames: the one asked for, else the step's own, else iso from the side its diagram is
/// seen from (`iso`, or `iso-below` where the diagram turns the paper over to show what the step moves).
pub fn step_views(doc: &Document, asked: Option<&str>) -> Vec<&'static str> {
    if let Some(view) = asked.and_then(|a| Camera::VIEW_NAMES.iter().find(|&&v| v == a)) {
        return vec![view; doc.steps().len()];
    }
    // The diagrams replay the script once more; should that fail, every step is seen from above.
    let sides = kamiori_render::diagram::diagram_steps(doc).map(|d| d.sides).unwrap_or_default();
    doc.steps()
        .iter()
        .enumerate()
        .map(|(s, step)| match (step.view, sides.get(s)) {
            (Some(view), _) => view.name(),
            (None, Some(View::Bottom)) => DEFAULT_VIEW_BELOW,
            (None, _) => DEFAULT_VIEW,
        })
        .collect()
}

/// One picture an animation needs: the scene and the camera it is seen with, at the animation's size.
pub struct FrameRequest {
    pub scene: Scene,
    pub camera: Camera,
    pub size: [u32; 2],
}

/// Seconds an [`AnimationWriter`] spent on models and on encoding (`KAMIORI_TIMINGS=1`).
#[derive(Debug, Default, Clone, Copy)]
pub struct WriterTimings {
    pub models_s: f64,
    pub encode_s: f64,
}

/// Makes an animation file from pictures drawn elsewhere, one at a time: [`next_frame`](Self::next_frame) says
/// what to draw, [`add_frame`](Self::add_frame) takes it, until `next_frame` has nothing more; then
/// [`finish`](Self::finish). A GIF first asks for three pictures its palette is learnt from (the flat sheet, the
/// first step and the finished model), then the frames.
pub struct AnimationWriter<W: Write> {
    paper: kamiori_core::PaperSpec,
    thickness: f64,
    animator: Animator,
    format: Format,
    size: [u32; 2],
    fps: u32,
    times: Vec<(usize, f64)>,
    views: Vec<&'static str>,
    /// The camera of a frame whose model has no box to fit (the flat sheet's, from the first view).
    fallback: Camera,
    /// GIF: the models the palette is learnt from, still to be drawn, and those drawn.
    samples_left: Vec<(Model, &'static str)>,
    sampled: Vec<RgbaImage>,
    /// The output, until the encoder takes it.
    out: Option<W>,
    encoder: Option<Encoder<W>>,
    /// Pictures asked for and pictures taken (samples included).
    asked: usize,
    taken: usize,
    pub timings: WriterTimings,
}

impl<W: Write> AnimationWriter<W> {
    /// A writer of `doc`'s folding as `format`, into `out`. Refuses bad options and a document with no steps.
    pub fn new(doc: &Document, options: &AnimationOptions, format: Format, out: W) -> Result<Self, Failure> {
        if doc.steps().is_empty() {
            return Err(Failure::BadInput("there are no steps to animate yet".into()));
        }
        let mut animator = Animator::new(doc).map_err(Failure::Internal)?;
        let start = animator.model_at(0, 0.0).map_err(Failure::Internal)?;
        let views = step_views(doc, options.view.as_deref());
        let first_view = views.first().copied().unwrap_or(DEFAULT_VIEW);
        let first = Scene::from_model(&start, doc.paper(), doc.thickness());
        let fallback = Camera::named(first_view, first.sheet_min, first.sheet_max)
            .ok_or_else(|| Failure::Internal(format!("view `{first_view}` has no camera")))?;
        let per_step = ((f64::from(options.fps) * options.step_seconds).round() as usize).max(1);
        let times = frame_times(doc.steps().len(), per_step);
        let samples_left = match format {
            Format::Gif => {
                let last_view = views.last().copied().unwrap_or(DEFAULT_VIEW);
                // Drawn in this order (popped from the back).
                vec![
                    (doc.model().clone(), last_view),
                    (doc.model_after_step(0).into_owned(), first_view),
                    (start, first_view),
                ]
            }
            Format::Apng => Vec::new(),
        };
        Ok(Self {
            paper: doc.paper().clone(),
            thickness: doc.thickness(),
            animator,
            format,
            size: options.size,
            fps: options.fps,
            times,
            views,
            fallback,
            samples_left,
            sampled: Vec::new(),
            out: Some(out),
            encoder: None,
            asked: 0,
            taken: 0,
            timings: WriterTimings::default(),
        })
    }

    /// Pictures taken so far, of all the file needs (palette samples included).
    pub fn progress(&self) -> (usize, usize) {
        (self.taken, self.total())
    }

    fn total(&self) -> usize {
        self.times.len() + if self.format == Format::Gif { 3 } else { 0 }
    }

    /// The picture to draw next, or `None` when every frame is in. Asking again before the last picture asked
    /// for has been added is refused.
    pub fn next_frame(&mut self) -> Result<Option<FrameRequest>, Failure> {
        if self.asked > self.taken {
            return Err(Failure::Internal("the animation asked for a picture it has not been given".into()));
        }
        let (model, view) = if let Some(sample) = self.samples_left.pop() {
            sample
        } else {
            let k = self.asked - (self.total() - self.times.len());
            let Some(&(step, t)) = self.times.get(k) else { return Ok(None) };
            let clock = Instant::now();
            let model = self.animator.model_at(step, t).map_err(Failure::Internal)?;
            self.timings.models_s += clock.elapsed().as_secs_f64();
            (model, self.views[step])
        };
        self.asked += 1;
        let scene = Scene::from_model(&model, &self.paper, self.thickness);
        // Each frame framed to the model as it stands, as `kamiori render` frames it: the camera follows the
        // paper as it folds smaller.
        let (min, max) = scene.world_bounds();
        let camera = Camera::named_box(view, min.as_dvec3(), max.as_dvec3()).unwrap_or(self.fallback);
        Ok(Some(FrameRequest { scene, camera, size: self.size }))
    }

    /// Takes the picture last asked for.
    pub fn add_frame(&mut self, image: &RgbaImage) -> Result<(), Failure> {
        if self.asked != self.taken + 1 {
            return Err(Failure::Internal("the animation was given a picture it did not ask for".into()));
        }
        if [image.width, image.height] != self.size {
            return Err(Failure::Internal(format!(
                "the animation was given a {}x{} picture for a {}x{} frame",
                image.width, image.height, self.size[0], self.size[1]
            )));
        }
        self.taken += 1;
        let clock = Instant::now();
        let samples = self.total() - self.times.len();
        if self.taken <= samples {
            self.sampled.push(image.clone());
        }
        if self.encoder.is_none() && self.taken >= samples {
            let out = self.out.take().ok_or_else(|| Failure::Internal("the animation's output is gone".into()))?;
            self.encoder = Some(match self.format {
                Format::Gif => Encoder::gif(out, self.size, &std::mem::take(&mut self.sampled))?,
                Format::Apng => Encoder::apng(out, self.size, self.times.len(), self.fps)?,
            });
        }
        let last = self.taken == self.total();
        if self.taken > samples
            && let Some(encoder) = &mut self.encoder
        {
            let delay_cs = (100.0 / f64::from(self.fps)).round().max(1.0) as u16;
            encoder.frame(image, if last { FINAL_HOLD_CS } else { delay_cs }, last)?;
        }
        self.timings.encode_s += clock.elapsed().as_secs_f64();
        Ok(())
    }

    /// Ends the file once every frame is in (once: the encoder is gone after).
    pub fn finish(&mut self) -> Result<(), Failure> {
        if self.taken != self.total() {
            return Err(Failure::Internal(format!(
                "the animation has {} of its {} pictures",
                self.taken,
                self.total()
            )));
        }
        self.encoder.take().ok_or_else(|| Failure::Internal("the animation has no encoder".into()))?.finish()
    }
}

/// The encoder of one animation.
enum Encoder<W: Write> {
    Gif { encoder: gif::Encoder<W>, palette: Palette, size: [u32; 2] },
    Apng { writer: png::Writer<W> },
}

fn encode_failure(e: impl std::fmt::Display) -> Failure {
    Failure::Internal(format!("encoding the animation failed: {e}"))
}

impl<W: Write> Encoder<W> {
    fn gif(out: W, size: [u32; 2], sample: &[RgbaImage]) -> Result<Self, Failure> {
        let palette = Palette::learn(sample);
        let mut encoder =
            gif::Encoder::new(out, size[0] as u16, size[1] as u16, &palette.rgb).map_err(encode_failure)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(encode_failure)?;
        Ok(Self::Gif { encoder, palette, size })
    }

    fn apng(out: W, size: [u32; 2], frames: usize, fps: u32) -> Result<Self, Failure> {
        let mut encoder = png::Encoder::new(out, size[0], size[1]);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_animated(frames as u32, 0).map_err(encode_failure)?;
        encoder.set_frame_delay(1, fps as u16).map_err(encode_failure)?;
        let writer = encoder.write_header().map_err(encode_failure)?;
        Ok(Self::Apng { writer })
    }

    fn frame(&mut self, image: &RgbaImage, delay_cs: u16, last: bool) -> Result<(), Failure> {
        match self {
            Self::Gif { encoder, palette, size } => {
                let indices = palette.indices(&image.pixels);
                let frame = gif::Frame {
                    width: size[0] as u16,
                    height: size[1] as u16,
                    delay: delay_cs,
                    buffer: std::borrow::Cow::Owned(indices),
                    ..gif::Frame::default()
                };
                encoder.write_frame(&frame).map_err(encode_failure)
            }
            Self::Apng { writer } => {
                if last {
                    writer.set_frame_delay(delay_cs, 100).map_err(encode_failure)?;
                }
                writer.write_image_data(&image.pixels).map_err(encode_failure)
            }
        }
    }

    fn finish(self) -> Result<(), Failure> {
        match self {
            Self::Gif { encoder, .. } => {
                let mut out = encoder.into_inner().map_err(encode_failure)?;
                out.flush().map_err(encode_failure)
            }
            Self::Apng { writer } => writer.finish().map_err(encode_failure),
        }
    }
}

/// Bytes written into memory that stay reachable after the encoder that wrote them is gone (png's writer
/// does not give its output back).
#[derive(Clone, Default)]
pub struct SharedBytes(std::sync::Arc<std::sync::Mutex<Vec<u8>>>);

impl SharedBytes {
    /// The bytes written so far.
    pub fn take(&self) -> Vec<u8> {
        self.0.lock().map(|mut b| std::mem::take(&mut *b)).unwrap_or_default()
    }
}

impl Write for SharedBytes {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.lock().map_err(|_| std::io::Error::other("the buffer was poisoned"))?.extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// A 256-colour palette learnt once (NeuQuant), and a cache of the colours already looked up: 2^16 slots of
/// (24-bit colour + 1, its index) chosen by a hash of the colour, a colour that finds its slot taken by another
/// looked up again (the palette's answer is the same either way). A picture of folded paper holds a few thousand
/// colours; the cache is 512 KiB, where a table of every colour would be 32 MiB to fill before the first frame.
struct Palette {
    quant: color_quant::NeuQuant,
    rgb: Vec<u8>,
    cache: Vec<(u32, u8)>,
}

/// The palette is learnt from every `PALETTE_SAMPLE_STRIDE`-th pixel of every such row of its pictures.
const PALETTE_SAMPLE_STRIDE: usize = 3;
const CACHE_BITS: u32 = 16;

impl Palette {
    fn learn(sample: &[RgbaImage]) -> Self {
        // Every third pixel of every third row: the same colours in the same shares, for a ninth of the learning.
        let stride = PALETTE_SAMPLE_STRIDE;
        let mut pixels = Vec::new();
        for image in sample {
            let w = image.width as usize;
            for row in image.pixels.chunks_exact(4 * w).step_by(stride) {
                for p in row.chunks_exact(4).step_by(stride) {
                    pixels.extend_from_slice(p);
                }
            }
        }
        let quant = color_quant::NeuQuant::new(GIF_SAMPLE_FACTOR, 256, &pixels);
        let rgb = quant.color_map_rgb();
        Self { quant, rgb, cache: vec![(0, 0); 1 << CACHE_BITS] }
    }

    fn indices(&mut self, rgba: &[u8]) -> Vec<u8> {
        let mut out = Vec::with_capacity(rgba.len() / 4);
        for p in rgba.chunks_exact(4) {
            let colour = (u32::from(p[0]) << 16) | (u32::from(p[1]) << 8) | u32::from(p[2]);
            let slot = (colour.wrapping_mul(0x9E37_79B1) >> (32 - CACHE_BITS)) as usize;
            let (kept, index) = self.cache[slot];
            if kept == colour + 1 {
                out.push(index);
            } else {
                let index = self.quant.index_of(&[p[0], p[1], p[2], 255]) as u8;
                self.cache[slot] = (colour + 1, index);
                out.push(index);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_are_gif_or_apng() {
        assert_eq!(output_format(Path::new("a.GIF")).ok(), Some(Format::Gif));
        assert_eq!(output_format(Path::new("a.apng")).ok(), Some(Format::Apng));
        assert!(output_format(Path::new("a.mp4")).is_err());
    }

    #[test]
    fn a_step_whose_diagram_is_seen_from_below_is_animated_from_below() {
        // In half; then the back layer's corner folded (turned over, folded, turned back: its diagram shows it from
        // below); then a step with a view of its own.
        let text = r#"{"format": "kamiori-script", "version": 2, "paper": {"shape": "square"}, "steps": [
            {"title": "half", "ops": [{"op": "valley", "from": [0, 0.5], "to": [1, 0.5], "at": [0.5, 0.9]}]},
            {"title": "back corner", "ops": [{"op": "turn_over"},
                {"op": "valley", "from": [0.6, 0], "to": [1, 0.4], "at": [0.9, 0.1], "layers": 1}, {"op": "turn_over"}]},
            {"title": "seen", "view": "top", "ops": [{"op": "rotate_model", "degrees": 90}]}]}"#;
        let doc =
            kamiori_core::Document::from_script(&kamiori_core::Script::parse(text).expect("parses")).expect("folds");
        assert_eq!(step_views(&doc, None), ["iso", "iso-below", "top"]);
        assert_eq!(step_views(&doc, Some("bottom")), ["bottom"; 3]);
    }

    fn kite() -> Document {
        let text = include_str!("../../assets/scripts/kite.json");
        Document::from_script(&kamiori_core::Script::parse(text).expect("parses")).expect("replays")
    }

    /// A flat picture of the frame's size, its colour from the frame's number, so each frame differs.
    fn picture(request: &FrameRequest, k: usize) -> RgbaImage {
        flat(request.size, k)
    }

    fn flat([w, h]: [u32; 2], k: usize) -> RgbaImage {
        let shade = (k * 37 % 256) as u8;
        RgbaImage { width: w, height: h, pixels: [shade, 255 - shade, 128, 255].repeat((w * h) as usize) }
    }

    #[test]
    fn a_writer_asks_for_each_picture_once_and_refuses_them_out_of_turn() {
        let options = AnimationOptions { size: [8, 6], fps: 2, step_seconds: 1.0, ..Default::default() };
        let doc = kite();
        for format in [Format::Gif, Format::Apng] {
            let bytes = SharedBytes::default();
            let mut writer = AnimationWriter::new(&doc, &options, format, bytes.clone()).expect("starts");
            let frames = 1 + 2 * doc.steps().len();
            let samples = if format == Format::Gif { 3 } else { 0 };
            assert_eq!(writer.progress(), (0, frames + samples));
            assert!(writer.add_frame(&flat([8, 6], 0)).is_err(), "nothing asked yet");
            let mut k = 0;
            while let Some(request) = writer.next_frame().expect("asks") {
                assert!(writer.next_frame().is_err(), "one picture at a time");
                let mut wrong = picture(&request, k);
                wrong.width = 4;
                assert!(writer.add_frame(&wrong).is_err(), "a picture of the wrong size");
                writer.add_frame(&picture(&request, k)).expect("takes");
                k += 1;
            }
            assert_eq!(k, frames + samples);
            assert_eq!(writer.progress(), (k, k));
            writer.finish().expect("finishes");
            let file = bytes.take();
            match format {
                Format::Gif => {
                    let mut decoder = gif::DecodeOptions::new().read_info(file.as_slice()).expect("a GIF");
                    let mut count = 0;
                    while decoder.read_next_frame().expect("a frame").is_some() {
                        count += 1;
                    }
                    assert_eq!(count, frames, "one GIF frame per moment");
                }
                Format::Apng => assert!(file.starts_with(b"\x89PNG") && file.windows(4).any(|w| w == b"acTL")),
            }
        }
    }

    #[test]
    fn an_unfinished_writer_does_not_finish() {
        let options = AnimationOptions { size: [8, 8], fps: 1, step_seconds: 1.0, ..Default::default() };
        let mut writer = AnimationWriter::new(&kite(), &options, Format::Apng, SharedBytes::default()).expect("starts");
        let request = writer.next_frame().expect("asks").expect("a frame");
        writer.add_frame(&picture(&request, 0)).expect("takes");
        assert!(writer.finish().is_err());
    }
}
