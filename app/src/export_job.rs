//! Exports that keep the app live: the diagrams of a document, its folding as an animation, or a picture of the
//! model, made and written while the window goes on drawing, reporting how far they are and stopping when asked;
//! the window shows a progress bar and a cancel button while a long one runs. On the desktop a worker thread makes
//! diagrams and animations. The browser has no threads here: it makes diagrams on the spot, and an animation a
//! picture at a time, each drawn by the window on its own GPU and read back on a later frame
//! ([`ExportJob::start_animation_frames`]), then downloads it; a picture is drawn so on both
//! ([`ExportJob::start_picture`]).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::thread::JoinHandle;

use kamiori_core::Document;
use kamiori_render::diagram::{DiagramError, diagram_steps_with_progress, pdf, sheet, sheet_svg};
use kamiori_render::gpu::PendingReadback;

use crate::animation_file::{
    AnimationOptions, AnimationWriter, FrameRequest, SharedBytes, check_options, output_format,
};
use crate::cli::Failure;

/// An export under way: on a worker thread, or drawn by the window a picture a frame.
pub struct ExportJob {
    pub path: PathBuf,
    /// What is exported, for the window's title ("the diagrams", "the animation").
    pub what: &'static str,
    /// What the progress counts ("step", "picture").
    unit: &'static str,
    done: Arc<AtomicUsize>,
    /// How many there are in all (0 until the worker knows).
    total: Arc<AtomicUsize>,
    cancel: Arc<AtomicBool>,
    work: Work,
}

/// Who makes the file, or what came of it.
enum Work {
    /// A worker thread makes and writes it (desktop).
    #[cfg(not(target_arch = "wasm32"))]
    Thread(JoinHandle<Result<String, String>>),
    /// The window draws its pictures one at a time (see [`ExportJob::draw_frames`]).
    Frames(Box<FramedAnimation>),
    /// The window draws one picture: what to draw (until it is drawn), then the picture on its way back.
    Picture {
        request: Option<Box<FrameRequest>>,
        pending: Option<PendingReadback>,
    },
    /// The outcome, until [`ExportJob::wait`] takes it.
    Finished(Result<String, String>),
    Collected,
}

/// An animation whose pictures the window draws: the writer, the bytes it writes, and the picture on its way back
/// from the GPU.
struct FramedAnimation {
    writer: AnimationWriter<SharedBytes>,
    bytes: SharedBytes,
    pending: Option<PendingReadback>,
}

/// What a cancelled export says.
const CANCELLED: &str = "The export was cancelled; nothing was written.";

fn failure_text(e: Failure) -> String {
    match e {
        Failure::Cancelled(_) => CANCELLED.into(),
        other => other.message().to_string(),
    }
}

impl ExportJob {
    /// Starts exporting `doc`'s diagrams to `path` (.pdf or .svg); the file is written only when all is made.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn start(doc: &Document, path: &Path) -> Result<Self, String> {
        let format = diagram_format(path)?;
        if doc.steps().is_empty() {
            return Err("there are no steps to draw yet".into());
        }
        let total = Arc::new(AtomicUsize::new(doc.steps().len()));
        let (done, cancel) = (Arc::new(AtomicUsize::new(0)), Arc::new(AtomicBool::new(false)));
        let (doc, out) = (doc.clone(), path.to_path_buf());
        let (done_w, cancel_w) = (done.clone(), cancel.clone());
        let worker = std::thread::Builder::new()
            .name("kamiori diagram export".into())
            .spawn(move || {
                let bytes = export_bytes(&doc, &out, format, &mut |k, _| {
                    done_w.store(k, Ordering::Relaxed);
                    !cancel_w.load(Ordering::Relaxed)
                })?;
                std::fs::write(&out, bytes).map_err(|e| format!("{}: {e}", out.display()))?;
                Ok(format!("Exported the diagrams to {}.", out.display()))
            })
            .map_err(|e| format!("the export could not start: {e}"))?;
        Ok(Self {
            path: path.to_path_buf(),
            what: "the diagrams",
            unit: "step",
            done,
            total,
            cancel,
            work: Work::Thread(worker),
        })
    }

    /// Starts writing `doc`'s folding to `path` (.gif or .apng) as `kamiori animate` would with `options`; the
    /// file is renamed into place only when every frame is written.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn start_animation(doc: &Document, path: &Path, options: AnimationOptions) -> Result<Self, String> {
        check_options(path, &options).map_err(failure_text)?;
        if doc.steps().is_empty() {
            return Err("there are no steps to animate yet".into());
        }
        let (done, total, cancel) =
            (Arc::new(AtomicUsize::new(0)), Arc::new(AtomicUsize::new(0)), Arc::new(AtomicBool::new(false)));
        let (doc, out) = (doc.clone(), path.to_path_buf());
        let (done_w, total_w, cancel_w) = (done.clone(), total.clone(), cancel.clone());
        let worker = std::thread::Builder::new()
            .name("kamiori animation export".into())
            .spawn(move || {
                crate::cmd_animate::write_animation(&doc, &out, &options, &mut |k, n| {
                    total_w.store(n, Ordering::Relaxed);
                    done_w.store(k, Ordering::Relaxed);
                    !cancel_w.load(Ordering::Relaxed)
                })
                .map_err(failure_text)?;
                Ok(format!("Exported the animation to {}.", out.display()))
            })
            .map_err(|e| format!("the export could not start: {e}"))?;
        Ok(Self {
            path: path.to_path_buf(),
            what: "the animation",
            unit: "picture",
            done,
            total,
            cancel,
            work: Work::Thread(worker),
        })
    }

    /// Starts `doc`'s folding as an animation (.gif or .apng) whose pictures the window draws, one per call of
    /// [`ExportJob::draw_frames`]; the file is written (downloaded, in the browser) once every picture is in.
    pub fn start_animation_frames(doc: &Document, path: &Path, options: AnimationOptions) -> Result<Self, String> {
        check_options(path, &options).map_err(failure_text)?;
        let format = output_format(path).map_err(failure_text)?;
        let bytes = SharedBytes::default();
        let writer = AnimationWriter::new(doc, &options, format, bytes.clone()).map_err(failure_text)?;
        let total = Arc::new(AtomicUsize::new(writer.progress().1));
        Ok(Self {
            path: path.to_path_buf(),
            what: "the animation",
            unit: "picture",
            done: Arc::new(AtomicUsize::new(0)),
            total,
            cancel: Arc::new(AtomicBool::new(false)),
            work: Work::Frames(Box::new(FramedAnimation { writer, bytes, pending: None })),
        })
    }

    /// A picture of the model (.png) the window draws as `request` says and writes once it is back from the GPU
    /// (a download in the browser). Too quick for a progress window.
    pub fn start_picture(path: &Path, request: FrameRequest) -> Self {
        Self {
            path: path.to_path_buf(),
            what: "the picture",
            unit: "picture",
            done: Arc::new(AtomicUsize::new(0)),
            total: Arc::new(AtomicUsize::new(1)),
            cancel: Arc::new(AtomicBool::new(false)),
            work: Work::Picture { request: Some(Box::new(request)), pending: None },
        }
    }

    /// Whether the window is to draw this job's pictures (then it calls [`ExportJob::draw_frames`] every frame).
    pub fn wants_frames(&self) -> bool {
        matches!(self.work, Work::Frames(_) | Work::Picture { .. })
    }

    /// Whether the job shows a window with its progress and Cancel (a single picture does not).
    pub fn shows_progress(&self) -> bool {
        !matches!(self.work, Work::Picture { .. })
    }

    /// For a job the window draws: takes the picture on its way back once the GPU has it, and asks `draw` for the
    /// next one (it draws the scene and starts reading it back). After the last picture the file is written.
    /// Does nothing for other jobs.
    pub fn draw_frames(&mut self, device: &wgpu::Device, draw: &mut dyn FnMut(&FrameRequest) -> PendingReadback) {
        let outcome = match &mut self.work {
            _ if self.cancel.load(Ordering::Relaxed) => Some(Err(CANCELLED.to_string())),
            Work::Frames(frames) => {
                let outcome = frames.advance(device, draw, &self.path);
                self.done.store(frames.writer.progress().0, Ordering::Relaxed);
                outcome
            }
            Work::Picture { request, pending } => {
                if let Some(request) = request.take() {
                    *pending = Some(draw(&request));
                }
                let image = pending.as_mut().and_then(|p| p.poll(device));
                image.map(|image| {
                    self.done.store(1, Ordering::Relaxed);
                    let image = image.map_err(|e| format!("reading the picture back failed: {e}"))?;
                    let png = kamiori_render::gpu::png_bytes(&opaque(image)).map_err(|e| e.to_string())?;
                    crate::platform::write_bytes(&self.path, &png)?;
                    Ok(format!("Saved a picture to {}.", self.path.display()))
                })
            }
            _ => None,
        };
        if let Some(outcome) = outcome {
            self.work = Work::Finished(outcome);
        }
    }

    /// Steps (or pictures) made so far, of all (0 of 0 until the worker knows how many).
    pub fn progress(&self) -> (usize, usize) {
        let total = self.total.load(Ordering::Relaxed);
        (self.done.load(Ordering::Relaxed).min(total), total)
    }

    /// Asks the worker to stop (nothing is written).
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// Whether the export has finished (then [`ExportJob::wait`] returns at once).
    pub fn is_finished(&self) -> bool {
        match &self.work {
            #[cfg(not(target_arch = "wasm32"))]
            Work::Thread(worker) => worker.is_finished(),
            Work::Frames(_) | Work::Picture { .. } => false,
            Work::Finished(_) | Work::Collected => true,
        }
    }

    /// Waits for the outcome (of a job the window draws: the outcome, or that it has not finished).
    pub fn wait(mut self) -> Result<String, String> {
        match std::mem::replace(&mut self.work, Work::Collected) {
            #[cfg(not(target_arch = "wasm32"))]
            Work::Thread(w) => w.join().unwrap_or_else(|_| Err("the export stopped unexpectedly".into())),
            Work::Frames(_) | Work::Picture { .. } => Err("the export has not finished".into()),
            Work::Finished(outcome) => outcome,
            Work::Collected => Err("the export was already collected".into()),
        }
    }
}

impl FramedAnimation {
    /// One frame's share: the picture back from the GPU into the writer, the next one asked for. The outcome once
    /// there is one.
    fn advance(
        &mut self,
        device: &wgpu::Device,
        draw: &mut dyn FnMut(&FrameRequest) -> PendingReadback,
        path: &Path,
    ) -> Option<Result<String, String>> {
        if let Some(pending) = &mut self.pending {
            let image = match pending.poll(device)? {
                Ok(image) => image,
                Err(e) => return Some(Err(format!("reading a picture back failed: {e}"))),
            };
            self.pending = None;
            if let Err(e) = self.writer.add_frame(&opaque(image)) {
                return Some(Err(failure_text(e)));
            }
        }
        match self.writer.next_frame() {
            Ok(Some(request)) => {
                self.pending = Some(draw(&request));
                None
            }
            Ok(None) => Some(self.write(path)),
            Err(e) => Some(Err(failure_text(e))),
        }
    }

    fn write(&mut self, path: &Path) -> Result<String, String> {
        self.writer.finish().map_err(failure_text)?;
        crate::platform::write_bytes(path, &self.bytes.take())?;
        Ok(format!("Exported the animation to {}.", path.display()))
    }
}

/// A picture with every pixel opaque (the window's canvas is).
fn opaque(mut image: kamiori_render::gpu::RgbaImage) -> kamiori_render::gpu::RgbaImage {
    image.make_opaque();
    image
}

/// The kinds of file diagrams are exported as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DiagramFormat {
    Pdf,
    Svg,
}

/// The format a path's extension asks for.
pub fn diagram_format(path: &Path) -> Result<DiagramFormat, String> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("pdf") => Ok(DiagramFormat::Pdf),
        Some("svg") => Ok(DiagramFormat::Svg),
        _ => Err(format!("{}: diagrams are written as .pdf or .svg", path.display())),
    }
}

/// The diagrams of `doc` as the bytes of a PDF (A4 pages) or an SVG (one sheet), with progress and cancel.
pub fn export_bytes(
    doc: &Document,
    path: &Path,
    format: DiagramFormat,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Vec<u8>, String> {
    let diagrams = diagram_steps_with_progress(doc, progress).map_err(|e| match e {
        DiagramError::Cancelled => "The export was cancelled; nothing was written.".to_string(),
        other => other.to_string(),
    })?;
    let name = crate::cmd_diagrams::model_name(path);
    Ok(match format {
        DiagramFormat::Pdf => pdf::pages_pdf(&name, &sheet::pages(&name, &diagrams)),
        DiagramFormat::Svg => sheet_svg(&sheet::long_sheet(&name, &diagrams)).into_bytes(),
    })
}

/// The export's window while a job runs: where it writes, the progress bar and the cancel button; once the
/// worker is done it asks for [`crate::ui::UiCommand::ExportDone`].
pub fn export_window(ctx: &egui::Context, job: &ExportJob, out: &mut Vec<crate::ui::UiCommand>) {
    if job.is_finished() {
        out.push(crate::ui::UiCommand::ExportDone);
        return;
    }
    if !job.shows_progress() {
        ctx.request_repaint();
        return;
    }
    let (done, total) = job.progress();
    egui::Window::new(format!("Exporting {}", job.what)).collapsible(false).resizable(false).show(ctx, |ui| {
        ui.label(format!("{}: {} {done} of {total}", job.path.display(), job.unit));
        ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).show_percentage());
        if ui.button(egui::RichText::new("Cancel").size(16.0)).clicked() {
            job.cancel();
        }
    });
    if job.wants_frames() {
        ctx.request_repaint(); // the window draws a picture each frame
    } else {
        ctx.request_repaint_after(std::time::Duration::from_millis(50));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::Script;

    fn crane() -> Document {
        let text = include_str!("../../assets/scripts/crane.json");
        Document::from_script(&Script::parse(text).expect("parses")).expect("replays")
    }

    #[test]
    fn an_export_runs_off_the_caller_reports_progress_and_writes_the_pdf() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-job-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("crane.pdf");
        let job = ExportJob::start(&crane(), &path).expect("starts");
        assert_eq!(job.progress().1, 19);
        let message = job.wait().expect("exports");
        assert!(message.contains("crane.pdf"));
        assert!(std::fs::read(&path).expect("written").starts_with(b"%PDF-"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_cancelled_export_writes_nothing() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-cancel-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("crane.svg");
        let job = ExportJob::start(&crane(), &path).expect("starts");
        job.cancel();
        let e = job.wait().expect_err("cancelled");
        assert!(e.contains("cancelled"), "{e}");
        assert!(!path.exists());
        assert!(ExportJob::start(&crane(), &dir.join("crane.png")).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }

    fn kite() -> Document {
        let text = include_str!("../../assets/scripts/kite.json");
        Document::from_script(&Script::parse(text).expect("parses")).expect("replays")
    }

    fn small() -> AnimationOptions {
        AnimationOptions { size: [64, 64], fps: 4, step_seconds: 0.5, ..Default::default() }
    }

    #[test]
    fn an_animation_export_runs_off_the_caller_counts_frames_and_writes_the_gif() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-gif-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("kite.gif");
        let job = ExportJob::start_animation(&kite(), &path, small()).expect("starts");
        assert_eq!((job.what, job.unit), ("the animation", "picture"));
        let finished = loop {
            let (done, total) = job.progress();
            assert!(done <= total, "{done} of {total}");
            if job.is_finished() {
                break job.progress();
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        };
        // 5 steps of 2 frames each, and the flat sheet first, after the 3 pictures the palette is learnt from.
        assert_eq!(finished, (14, 14));
        let message = job.wait().expect("exports");
        assert!(message.contains("kite.gif"), "{message}");
        assert!(std::fs::read(&path).expect("written").starts_with(b"GIF89a"));
        assert!(!dir.join("kite.gif.part").exists());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_cancelled_animation_export_writes_nothing_and_bad_options_are_refused() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-gif-cancel-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("crane.apng");
        // The crane at 30 frames a second: hundreds of frames, so the cancel lands long before the last.
        let many = AnimationOptions { fps: 30, step_seconds: 1.0, ..small() };
        let job = ExportJob::start_animation(&crane(), &path, many).expect("starts");
        job.cancel();
        let e = job.wait().expect_err("cancelled");
        assert!(e.contains("cancelled"), "{e}");
        assert!(!path.exists() && !dir.join("crane.apng.part").exists());
        let mp4 = ExportJob::start_animation(&kite(), &dir.join("kite.mp4"), small()).err().expect("refused");
        assert!(mp4.contains(".gif or .apng"), "{mp4}");
        let fast = AnimationOptions { fps: 0, ..small() };
        assert!(ExportJob::start_animation(&kite(), &path, fast).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Draws a frames job's pictures as the browser's window does, a picture per call, on an offscreen GPU that
    /// is polled, never waited on. Returns how many calls it took.
    fn draw_like_the_window(job: &mut ExportJob, size: [u32; 2]) -> usize {
        let mut offscreen = kamiori_render::gpu::Offscreen::new().expect("a GPU (lavapipe)");
        offscreen.renderer_mut().pixels_per_point = crate::cmd_render::line_scale(size);
        let device = offscreen.device().clone();
        let none = kamiori_render::gpu::Overlays::default();
        for calls in 1..1_000_000 {
            job.draw_frames(&device, &mut |r| {
                offscreen.render_pending(&r.scene, &none, &r.camera, r.size).expect("draws")
            });
            if job.is_finished() {
                return calls;
            }
        }
        panic!("the export never finished");
    }

    #[test]
    fn an_animation_the_window_draws_is_the_file_kamiori_animate_writes() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-frames-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        for name in ["kite.gif", "kite.apng"] {
            let (framed, threaded) = (dir.join(format!("framed-{name}")), dir.join(name));
            let mut job = ExportJob::start_animation_frames(&kite(), &framed, small()).expect("starts");
            assert!(job.wants_frames() && !job.is_finished());
            let total = job.progress().1;
            let calls = draw_like_the_window(&mut job, small().size);
            assert!(calls > total, "one picture a call at most: {calls} calls for {total}");
            assert_eq!(job.progress(), (total, total));
            let message = job.wait().expect("exports");
            assert!(message.contains(&format!("framed-{name}")), "{message}");
            crate::cmd_animate::write_animation(&kite(), &threaded, &small(), &mut |_, _| true).expect("animates");
            let (a, b) = (std::fs::read(&framed).expect("written"), std::fs::read(&threaded).expect("written"));
            assert!(
                a == b,
                "{name}: the window's file ({} bytes) is not kamiori animate's ({} bytes)",
                a.len(),
                b.len()
            );
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_animation_the_window_draws_can_be_cancelled_and_refuses_bad_options() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-frames-cancel-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("crane.gif");
        let mut job = ExportJob::start_animation_frames(&crane(), &path, small()).expect("starts");
        job.cancel();
        draw_like_the_window(&mut job, small().size);
        assert_eq!(job.progress().0, 0, "nothing drawn after the cancel");
        let e = job.wait().expect_err("cancelled");
        assert!(e.contains("cancelled"), "{e}");
        assert!(!path.exists());
        assert!(ExportJob::start_animation_frames(&kite(), &dir.join("kite.mp4"), small()).is_err());
        let empty = Document::from_script(
            &Script::parse(
                r#"{"format": "kamiori-script", "version": 2,
            "paper": {"shape": "square"}, "steps": []}"#,
            )
            .expect("parses"),
        )
        .expect("replays");
        let e = ExportJob::start_animation_frames(&empty, &path, small()).err().expect("refused");
        assert!(e.contains("no steps"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_picture_the_window_draws_is_written_once_it_is_back_and_shows_no_progress_window() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-picture-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("kite.png");
        let doc = kite();
        let scene = kamiori_render::gpu::Scene::from_model(doc.model(), doc.paper(), doc.thickness());
        let camera = kamiori_render::gpu::Camera::iso(scene.sheet_min, scene.sheet_max);
        let mut job = ExportJob::start_picture(&path, FrameRequest { scene, camera, size: [96, 64] });
        assert!(job.wants_frames() && !job.shows_progress() && !job.is_finished());
        draw_like_the_window(&mut job, [96, 64]);
        assert_eq!(job.progress(), (1, 1));
        assert_eq!(job.wait().expect("saved"), format!("Saved a picture to {}.", path.display()));
        let bytes = std::fs::read(&path).expect("written");
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let info = decoder.read_info().expect("a PNG").info().clone();
        assert_eq!((info.width, info.height), (96, 64));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
