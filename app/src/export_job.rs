//! Long exports off the UI thread (desktop): the diagrams of a document, or its folding as an animation, made
//! and written by a worker thread that reports how far it is and stops when asked; the window shows a progress
//! bar and a cancel button while it runs. (The browser has no threads here: it exports diagrams on the spot, and
//! animations are left to the desktop app and `kamiori animate`.)

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread::JoinHandle;

use kamiori_core::Document;
use kamiori_render::diagram::{DiagramError, diagram_steps_with_progress, pdf, sheet, sheet_svg};

/// An export running on its own thread.
pub struct ExportJob {
    pub path: PathBuf,
    /// What is exported, for the window's title ("the diagrams", "the animation").
    pub what: &'static str,
    /// What the progress counts ("step", "frame").
    unit: &'static str,
    done: Arc<AtomicUsize>,
    /// How many there are in all (0 until the worker knows).
    total: Arc<AtomicUsize>,
    cancel: Arc<AtomicBool>,
    worker: Option<JoinHandle<Result<String, String>>>,
}

impl ExportJob {
    /// Starts exporting `doc`'s diagrams to `path` (.pdf or .svg); the file is written only when all is made.
    pub fn start(doc: &Document, path: &Path) -> Result<Self, String> {
        let format = diagram_format(path)?;
        if doc.steps().is_empty() {
            return Err("there are no steps to draw yet".into());
        }
        let total = Arc::new(AtomicUsize::new(doc_steps(doc)));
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
            worker: Some(worker),
        })
    }

    /// Starts writing `doc`'s folding to `path` (.gif or .apng) as `kamiori animate` would with `options`; the
    /// file is renamed into place only when every frame is written.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn start_animation(
        doc: &Document,
        path: &Path,
        options: crate::cmd_animate::AnimationOptions,
    ) -> Result<Self, String> {
        crate::cmd_animate::check_options(path, &options).map_err(|e| e.message().to_string())?;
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
                .map_err(|e| match e {
                    crate::cli::Failure::Cancelled(_) => "The export was cancelled; nothing was written.".into(),
                    other => other.message().to_string(),
                })?;
                Ok(format!("Exported the animation to {}.", out.display()))
            })
            .map_err(|e| format!("the export could not start: {e}"))?;
        Ok(Self {
            path: path.to_path_buf(),
            what: "the animation",
            unit: "frame",
            done,
            total,
            cancel,
            worker: Some(worker),
        })
    }

    /// Steps (or frames) made so far, of all (0 of 0 until the worker knows how many).
    pub fn progress(&self) -> (usize, usize) {
        let total = self.total.load(Ordering::Relaxed);
        (self.done.load(Ordering::Relaxed).min(total), total)
    }

    /// Asks the worker to stop (nothing is written).
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// Whether the worker has finished (then [`ExportJob::wait`] returns at once).
    pub fn is_finished(&self) -> bool {
        self.worker.as_ref().is_none_or(JoinHandle::is_finished)
    }

    /// Waits for the outcome.
    pub fn wait(mut self) -> Result<String, String> {
        match self.worker.take() {
            Some(w) => w.join().unwrap_or_else(|_| Err("the export stopped unexpectedly".into())),
            None => Err("the export was already collected".into()),
        }
    }
}

fn doc_steps(doc: &Document) -> usize {
    doc.steps().len()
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
    let (done, total) = job.progress();
    egui::Window::new(format!("Exporting {}", job.what)).collapsible(false).resizable(false).show(ctx, |ui| {
        ui.label(format!("{}: {} {done} of {total}", job.path.display(), job.unit));
        ui.add(egui::ProgressBar::new(done as f32 / total.max(1) as f32).show_percentage());
        if ui.button(egui::RichText::new("Cancel").size(16.0)).clicked() {
            job.cancel();
        }
    });
    ctx.request_repaint_after(std::time::Duration::from_millis(50));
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

    fn small() -> crate::cmd_animate::AnimationOptions {
        crate::cmd_animate::AnimationOptions { size: [64, 64], fps: 4, step_seconds: 0.5, ..Default::default() }
    }

    #[test]
    fn an_animation_export_runs_off_the_caller_counts_frames_and_writes_the_gif() {
        let dir = std::env::temp_dir().join(format!("kamiori-export-gif-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("kite.gif");
        let job = ExportJob::start_animation(&kite(), &path, small()).expect("starts");
        assert_eq!((job.what, job.unit), ("the animation", "frame"));
        let finished = loop {
            let (done, total) = job.progress();
            assert!(done <= total, "{done} of {total}");
            if job.is_finished() {
                break job.progress();
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        };
        // 5 steps of 2 frames each, and the flat sheet first: all of them made.
        assert_eq!(finished, (11, 11));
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
        let many = crate::cmd_animate::AnimationOptions { fps: 30, step_seconds: 1.0, ..small() };
        let job = ExportJob::start_animation(&crane(), &path, many).expect("starts");
        job.cancel();
        let e = job.wait().expect_err("cancelled");
        assert!(e.contains("cancelled"), "{e}");
        assert!(!path.exists() && !dir.join("crane.apng.part").exists());
        let mp4 = ExportJob::start_animation(&kite(), &dir.join("kite.mp4"), small()).err().expect("refused");
        assert!(mp4.contains(".gif or .apng"), "{mp4}");
        let fast = crate::cmd_animate::AnimationOptions { fps: 0, ..small() };
        assert!(ExportJob::start_animation(&kite(), &path, fast).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
