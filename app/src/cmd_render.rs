//! `kamiori render`: 3D pictures, wgpu offscreen.

use kamiori_core::Document;
use kamiori_render::gpu::{Camera, Offscreen, Overlays, RenderError, Scene, save_png};

use crate::cli::{Failure, RenderArgs, load_document_at_frame};

/// `kamiori render INPUT -o OUT.png [--step N] [--size WxH] [--view top|bottom|iso]`: the model at the end of
/// step N (default: the final one) framed as the unfolded sheet, so every step of a script lines up.
pub fn run(args: &RenderArgs) -> Result<(), Failure> {
    let input = args.input.display();
    let size = parse_size(&args.size).ok_or_else(|| {
        Failure::BadInput(format!("--size `{}` is not WIDTHxHEIGHT in pixels (e.g. 1024x768)", args.size))
    })?;
    let doc = load_document_at_frame(&args.input, args.frame)?;
    let model = match args.step {
        None => std::borrow::Cow::Borrowed(doc.model()),
        Some(n) => step_model(&doc, n).map_err(|m| Failure::BadInput(format!("{input}: {m}")))?,
    };
    let scene = Scene::from_model(&model, doc.paper(), doc.thickness());
    let camera = {
        let (min, max) = scene.world_bounds();
        Camera::named_box(&args.view, min.as_dvec3(), max.as_dvec3())
    }
    .ok_or_else(|| {
        Failure::BadInput(format!("--view `{}` is not one of {}", args.view, Camera::VIEW_NAMES.join(", ")))
    })?;
    let mut offscreen = Offscreen::new().map_err(internal)?;
    offscreen.renderer_mut().pixels_per_point = line_scale(size);
    let image = offscreen.render(&scene, &Overlays::default(), &camera, size).map_err(|e| match e {
        RenderError::BadSize { .. } => Failure::BadInput(format!("--size {}: {e}", args.size)),
        other => internal(other),
    })?;
    save_png(&image, &args.output).map_err(|e| Failure::BadInput(e.to_string()))
}

/// Lines and markers are drawn as on a screen this many pixels high, and thicken in larger pictures.
const REFERENCE_SIDE_PX: f32 = 512.0;

pub(crate) fn line_scale(size: [u32; 2]) -> f32 {
    (size[0].min(size[1]) as f32 / REFERENCE_SIDE_PX).max(1.0)
}

/// The model at the end of step `n` (from 1).
fn step_model(doc: &Document, n: usize) -> Result<std::borrow::Cow<'_, kamiori_core::Model>, String> {
    let count = doc.steps().len();
    if n == 0 || n > count {
        let range = if count == 0 { "it has no steps".to_string() } else { format!("steps run from 1 to {count}") };
        return Err(format!("there is no step {n} ({range})"));
    }
    Ok(doc.model_after_step(n - 1))
}

/// `WIDTHxHEIGHT`, both positive.
pub(crate) fn parse_size(text: &str) -> Option<[u32; 2]> {
    let (w, h) = text.trim().split_once(['x', 'X'])?;
    let size = [w.trim().parse().ok()?, h.trim().parse().ok()?];
    size.iter().all(|&s| s > 0).then_some(size)
}

fn internal(e: RenderError) -> Failure {
    Failure::Internal(e.to_string())
}

#[cfg(test)]
mod tests {
    use super::parse_size;

    #[test]
    fn sizes_parse_as_width_by_height() {
        assert_eq!(parse_size("1024x768"), Some([1024, 768]));
        assert_eq!(parse_size("64X32"), Some([64, 32]));
        assert_eq!(parse_size("0x10"), None);
        assert_eq!(parse_size("1024"), None);
        assert_eq!(parse_size("axb"), None);
    }
}
