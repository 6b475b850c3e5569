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

use kamiori_render::gpu::{Offscreen, Overlays, RenderError};

pub use crate::animation_file::{AnimationOptions, check_options};
use crate::animation_file::{AnimationWriter, output_format};
use crate::cli::{AnimateArgs, Failure, load_document};
use crate::cmd_render::{line_scale, parse_size};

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
    let part = part_path(output);
    let file =
        File::create(&part).map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", output.display())))?;
    let shown_size = format!("{}x{}", options.size[0], options.size[1]);
    let result = (|| {
        let started = Instant::now();
        let mut writer = AnimationWriter::new(doc, options, format, BufWriter::new(file))?;
        let mut offscreen = Offscreen::new().map_err(|e| Failure::Internal(e.to_string()))?;
        offscreen.renderer_mut().pixels_per_point = line_scale(options.size);
        let mut render_s = 0.0;
        loop {
            let (done, total) = writer.progress();
            if !progress(done, total) {
                return Err(Failure::Cancelled(format!("{}: cancelled; nothing written", output.display())));
            }
            let Some(request) = writer.next_frame()? else { break };
            let clock = Instant::now();
            let image =
                offscreen.render(&request.scene, &Overlays::default(), &request.camera, request.size).map_err(|e| {
                    match e {
                        RenderError::BadSize { .. } => Failure::BadInput(format!("--size {shown_size}: {e}")),
                        other => Failure::Internal(other.to_string()),
                    }
                })?;
            render_s += clock.elapsed().as_secs_f64();
            writer.add_frame(&image)?;
        }
        let (frames, _) = writer.progress();
        let timings = writer.timings;
        writer.finish()?;
        if std::env::var("KAMIORI_TIMINGS").is_ok_and(|v| v == "1") {
            eprintln!(
                "timings: {frames} pictures in {:.2} s (models {:.2} s, rendering {render_s:.2} s, encoding {:.2} s)",
                started.elapsed().as_secs_f64(),
                timings.models_s,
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
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} pictures, {eta} left") {
        bar.set_style(style);
    }
    bar
}

/// `OUT.gif` -> `OUT.gif.part`, in the same directory (so the rename at the end stays on one file system).
fn part_path(output: &Path) -> PathBuf {
    let mut name = output.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    name.push(".part");
    output.with_file_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_are_written_beside_as_part() {
        assert_eq!(part_path(Path::new("/tmp/x/a.gif")), Path::new("/tmp/x/a.gif.part"));
    }
}
