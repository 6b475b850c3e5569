//! `kamiori animate`: the folding as a GIF or an APNG, each frame drawn by the 3D renderer (wgpu offscreen) with
//! the camera of `kamiori render` (each frame framed to the model as it stands), the moments from
//! [`crate::animation`].
//!
//! The file is written beside the output as `OUT.part` and renamed at the end; Ctrl-C stops between frames and
//! removes it. A progress bar shows on stderr when it is a terminal.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use kamiori_core::Model;
use kamiori_render::diagram::View;
use kamiori_render::gpu::{Camera, Offscreen, Overlays, RenderError, RgbaImage, Scene};

use crate::animation::{Animator, frame_times};
use crate::cli::{AnimateArgs, Failure, load_document};
use crate::cmd_render::{line_scale, parse_size};

/// The last frame stays this long (GIF centiseconds), so a looping animation shows the finished model.
const FINAL_HOLD_CS: u16 = 200;
const MAX_FPS: u32 = 100;
const MAX_STEP_SECONDS: f64 = 60.0;
/// The view of a step that sets none, when --view is not given.
const DEFAULT_VIEW: &str = "iso";
/// The view of a step that sets none and whose diagram is seen from below.
const DEFAULT_VIEW_BELOW: &str = "iso-below";
/// GIF's NeuQuant: 1 learns from every pixel of the sample frames (best), 30 from one in 30 (fastest).
const GIF_SAMPLE_FACTOR: i32 = 10;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Gif,
    Apng,
}

/// What `run` measured, printed with `KAMIORI_TIMINGS=1`.
#[derive(Debug, Default)]
struct Timings {
    models_s: f64,
    render_s: f64,
    encode_s: f64,
}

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

pub fn run(args: &AnimateArgs) -> Result<(), Failure> {
    let size = parse_size(&args.size).ok_or_else(|| {
        Failure::BadInput(format!("--size `{}` is not WIDTHxHEIGHT in pixels (e.g. 600x600)", args.size))
    })?;
    let options = AnimationOptions { size, fps: args.fps, step_seconds: args.step_seconds, view: args.view.clone() };
    check_options(&args.output, &options)?;
    let doc = load_document(&args.input)?;
    if doc.steps().is_empty() {
        return Err(Failure::BadInput(format!(
            "{}: it records no steps, so there is nothing to animate",
            args.input.display()
        )));
    }
    let cancelled = Arc::new(AtomicBool::new(false));
    let flag = cancelled.clone();
    // Only one handler per process: a second animation in one process keeps the first handler (same flag role).
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    let bar = progress_bar(0);
    let result = write_animation(&doc, &args.output, &options, &mut |done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        !cancelled.load(Ordering::SeqCst)
    });
    match &result {
        Ok(()) => bar.finish_and_clear(),
        Err(_) => bar.abandon(),
    }
    result.map_err(|e| match e {
        Failure::Internal(m) => Failure::Internal(format!("{}: {m}", args.input.display())),
        other => other,
    })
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
fn step_views<'a>(doc: &kamiori_core::Document, asked: Option<&'a str>) -> Vec<&'a str> {
    if let Some(view) = asked {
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

/// Draws `doc`'s folding and writes it to `output` (.gif or .apng): into `OUT.part`, renamed at the end, removed
/// on failure. `progress(frames done, frames in all)` is called before each frame; it returns `false` to stop
/// (then nothing is written and the error is [`Failure::Cancelled`]).
pub fn write_animation(
    doc: &kamiori_core::Document,
    output: &Path,
    options: &AnimationOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<(), Failure> {
    check_options(output, options)?;
    let format = output_format(output)?;
    let size = options.size;
    if doc.steps().is_empty() {
        return Err(Failure::BadInput("there are no steps to animate yet".into()));
    }
    let mut animator = Animator::new(doc).map_err(Failure::Internal)?;
    let start = animator.model_at(0, 0.0).map_err(Failure::Internal)?;
    let first = Scene::from_model(&start, doc.paper(), doc.thickness());
    let step_views = step_views(doc, options.view.as_deref());
    let first_view = step_views.first().copied().unwrap_or(DEFAULT_VIEW);
    let camera = Camera::named(first_view, first.sheet_min, first.sheet_max)
        .ok_or_else(|| Failure::Internal(format!("view `{first_view}` has no camera")))?;
    let per_step = ((f64::from(options.fps) * options.step_seconds).round() as usize).max(1);
    let times = frame_times(doc.steps().len(), per_step);

    let mut offscreen = Offscreen::new().map_err(|e| Failure::Internal(e.to_string()))?;
    offscreen.renderer_mut().pixels_per_point = line_scale(size);
    let shown_size = format!("{}x{}", size[0], size[1]);
    let mut draw = |model: &Model, view: &str| -> Result<RgbaImage, Failure> {
        let scene = Scene::from_model(model, doc.paper(), doc.thickness());
        // Each frame framed to the model as it stands, as `kamiori render` frames it: the camera follows the
        // paper as it folds smaller.
        let (min, max) = scene.world_bounds();
        let framed = Camera::named_box(view, min.as_dvec3(), max.as_dvec3()).unwrap_or(camera);
        offscreen.render(&scene, &Overlays::default(), &framed, size).map_err(|e| match e {
            RenderError::BadSize { .. } => Failure::BadInput(format!("--size {shown_size}: {e}")),
            other => Failure::Internal(other.to_string()),
        })
    };

    let part = part_path(output);
    let file =
        File::create(&part).map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", output.display())))?;
    let result = (|| {
        let mut timings = Timings::default();
        let started = Instant::now();
        let mut encoder = match format {
            Format::Gif => {
                // One palette for every frame, learnt from the flat sheet, the first step and the finished model.
                let last_view = step_views.last().copied().unwrap_or(DEFAULT_VIEW);
                let sample = [
                    draw(&start, first_view)?,
                    draw(&doc.model_after_step(0), first_view)?,
                    draw(doc.model(), last_view)?,
                ];
                Encoder::gif(BufWriter::new(file), size, &sample)?
            }
            Format::Apng => Encoder::apng(BufWriter::new(file), size, times.len(), options.fps)?,
        };
        let delay_cs = (100.0 / f64::from(options.fps)).round().max(1.0) as u16;
        for (k, &(step, t)) in times.iter().enumerate() {
            if !progress(k, times.len()) {
                return Err(Failure::Cancelled(format!("{}: cancelled; nothing written", output.display())));
            }
            let clock = Instant::now();
            let model = animator.model_at(step, t).map_err(Failure::Internal)?;
            timings.models_s += clock.elapsed().as_secs_f64();
            let clock = Instant::now();
            let image = draw(&model, step_views[step])?;
            timings.render_s += clock.elapsed().as_secs_f64();
            let clock = Instant::now();
            let last = k + 1 == times.len();
            encoder.frame(&image, if last { FINAL_HOLD_CS } else { delay_cs }, last)?;
            timings.encode_s += clock.elapsed().as_secs_f64();
        }
        progress(times.len(), times.len());
        encoder.finish()?;
        if std::env::var("KAMIORI_TIMINGS").is_ok_and(|v| v == "1") {
            eprintln!(
                "timings: {} frames in {:.2} s (models {:.2} s, rendering {:.2} s, encoding {:.2} s)",
                times.len(),
                started.elapsed().as_secs_f64(),
                timings.models_s,
                timings.render_s,
                timings.encode_s
            );
        }
        Ok(())
    })();
    match result {
        Ok(()) => std::fs::rename(&part, output)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", output.display()))),
        Err(e) => {
            let _ = std::fs::remove_file(&part);
            Err(e)
        }
    }
}

fn progress_bar(len: u64) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::with_draw_target(Some(len), indicatif::ProgressDrawTarget::stderr());
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {eta} left") {
        bar.set_style(style);
    }
    bar
}

fn output_format(output: &Path) -> Result<Format, Failure> {
    let ext = output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("gif") => Ok(Format::Gif),
        Some("apng" | "png") => Ok(Format::Apng),
        _ => Err(Failure::BadInput(format!("{}: the output must end in .gif or .apng", output.display()))),
    }
}

/// `OUT.gif` -> `OUT.gif.part`, in the same directory (so the rename at the end stays on one file system).
fn part_path(output: &Path) -> PathBuf {
    let mut name = output.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    name.push(".part");
    output.with_file_name(name)
}

/// The encoder of one animation.
enum Encoder {
    Gif { encoder: gif::Encoder<BufWriter<File>>, palette: Palette, size: [u32; 2] },
    Apng { writer: png::Writer<BufWriter<File>> },
}

fn encode_failure(e: impl std::fmt::Display) -> Failure {
    Failure::Internal(format!("encoding the animation failed: {e}"))
}

impl Encoder {
    fn gif(file: BufWriter<File>, size: [u32; 2], sample: &[RgbaImage]) -> Result<Self, Failure> {
        let palette = Palette::learn(sample);
        let mut encoder =
            gif::Encoder::new(file, size[0] as u16, size[1] as u16, &palette.rgb).map_err(encode_failure)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(encode_failure)?;
        Ok(Self::Gif { encoder, palette, size })
    }

    fn apng(file: BufWriter<File>, size: [u32; 2], frames: usize, fps: u32) -> Result<Self, Failure> {
        let mut encoder = png::Encoder::new(file, size[0], size[1]);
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
                let mut file = encoder.into_inner().map_err(encode_failure)?;
                std::io::Write::flush(&mut file).map_err(encode_failure)
            }
            Self::Apng { writer } => writer.finish().map_err(encode_failure),
        }
    }
}

/// A 256-colour palette learnt once (NeuQuant), and a table of the colours already looked up (indexed by the
/// 24-bit colour; `UNKNOWN` until first seen): 32 MiB, one index per pixel however many frames.
struct Palette {
    quant: color_quant::NeuQuant,
    rgb: Vec<u8>,
    table: Vec<u16>,
}

const UNKNOWN: u16 = u16::MAX;

impl Palette {
    fn learn(sample: &[RgbaImage]) -> Self {
        let pixels: Vec<u8> = sample.iter().flat_map(|i| i.pixels.iter().copied()).collect();
        let quant = color_quant::NeuQuant::new(GIF_SAMPLE_FACTOR, 256, &pixels);
        let rgb = quant.color_map_rgb();
        Self { quant, rgb, table: vec![UNKNOWN; 1 << 24] }
    }

    fn indices(&mut self, rgba: &[u8]) -> Vec<u8> {
        let mut out = Vec::with_capacity(rgba.len() / 4);
        for p in rgba.chunks_exact(4) {
            let key = (usize::from(p[0]) << 16) | (usize::from(p[1]) << 8) | usize::from(p[2]);
            let mut index = self.table[key];
            if index == UNKNOWN {
                index = self.quant.index_of(&[p[0], p[1], p[2], 255]) as u16;
                self.table[key] = index;
            }
            out.push(index as u8);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_are_gif_or_apng_written_beside_as_part() {
        assert_eq!(output_format(Path::new("a.GIF")).ok(), Some(Format::Gif));
        assert_eq!(output_format(Path::new("a.apng")).ok(), Some(Format::Apng));
        assert!(output_format(Path::new("a.mp4")).is_err());
        assert_eq!(part_path(Path::new("/tmp/x/a.gif")), Path::new("/tmp/x/a.gif.part"));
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
}
