//! Instructions in the app: the timeline (play, pause, scrub through the steps with the folds moving, from
//! [`crate::animation`]) and the diagram preview of a step (the picture `kamiori diagrams` prints), with an export
//! button.

use std::sync::Arc;

use egui::{Button, RichText, Vec2};
use kamiori_core::{Model, Script};
use kamiori_render::diagram::{Diagrams, diagram_steps, render_pixmap};

use super::panels::TARGET_PT;
use super::{FileAction, UiCommand, UiState};
use crate::animation::Animator;
use crate::app_state::AppState;

/// A model computed by the timeline, handed to the canvas (compared by identity: it is only ever replaced).
#[derive(Clone, Debug)]
pub struct Shown(pub Arc<Model>);

impl PartialEq for Shown {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Steps a second while playing.
const STEPS_PER_SECOND: f64 = 0.8;
/// Steps a second when a named fold just made plays itself (short: the tools rest while it plays).
const JUST_MADE_STEPS_PER_SECOND: f64 = 1.6;
/// Side of the preview's picture, in pixels.
const PREVIEW_PX: u32 = 420;

/// The timeline's state: where it is (0 = before step 1, n = after step n) and whether it plays.
#[derive(Default)]
pub struct Timeline {
    animator: Option<(Script, Animator)>,
    pub position: f64,
    pub playing: bool,
    /// Whether the canvas shows the timeline (since Play or a scrub, until "Now").
    pub active: bool,
    /// The position shown last, so an unchanged slider computes nothing.
    shown: Option<f64>,
    /// Playing the step just made: at its end the canvas goes back to now by itself.
    just_made: bool,
    last_time: Option<f64>,
}

impl std::fmt::Debug for Timeline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Timeline").field("position", &self.position).field("playing", &self.playing).finish()
    }
}

impl Clone for Timeline {
    fn clone(&self) -> Self {
        Self {
            animator: None,
            position: self.position,
            playing: self.playing,
            active: false,
            shown: None,
            just_made: false,
            last_time: None,
        }
    }
}

/// The diagram preview's state: open or not, and its pictures (made again when the script changes).
#[derive(Default)]
pub struct Preview {
    pub open: bool,
    diagrams: Option<(Script, Diagrams)>,
    texture: Option<(usize, egui::TextureHandle)>,
}

impl std::fmt::Debug for Preview {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Preview").field("open", &self.open).finish()
    }
}

impl Clone for Preview {
    fn clone(&self) -> Self {
        Self { open: self.open, diagrams: None, texture: None }
    }
}

/// The timeline bar: play/pause, the slider over the steps, "Now" to go back to folding.
pub fn timeline_bar(ui: &mut egui::Ui, app: &AppState, st: &mut UiState, out: &mut Vec<UiCommand>) {
    let steps = app.doc().steps().len();
    let tl = &mut st.timeline;
    if steps == 0 {
        ui.label(RichText::new("Fold something: the timeline plays the steps back.").size(15.0));
        return;
    }
    let now = ui.input(|i| i.time);
    if app.play_last_step {
        out.push(UiCommand::PlayLastStepTaken);
        if !tl.active {
            *tl = Timeline {
                animator: tl.animator.take(),
                position: (steps - 1) as f64,
                playing: true,
                active: true,
                just_made: true,
                ..Timeline::default()
            };
        }
    }
    ui.horizontal(|ui| {
        let label = if tl.playing { "Pause" } else { "Play" };
        if ui.add(Button::new(RichText::new(label).size(16.0)).min_size(Vec2::new(90.0, TARGET_PT))).clicked() {
            tl.just_made = false;
            tl.playing = !tl.playing;
            tl.active = true;
            if tl.playing && tl.position >= steps as f64 {
                tl.position = 0.0;
            }
            tl.last_time = None;
        }
        let width = (ui.available_width() - 110.0).max(120.0);
        ui.spacing_mut().slider_width = width;
        let slider = egui::Slider::new(&mut tl.position, 0.0..=steps as f64).show_value(false);
        if ui.add(slider).changed() {
            tl.just_made = false;
            tl.playing = false;
            tl.active = true;
        }
        if ui.add(Button::new(RichText::new("Now").size(16.0)).min_size(Vec2::new(90.0, TARGET_PT))).clicked() {
            tl.playing = false;
            tl.active = false;
            tl.just_made = false;
            tl.shown = None;
            tl.position = steps as f64;
            out.push(UiCommand::Playback(None));
        }
    });
    if !tl.active {
        // At rest the slider stands at "now", the end of the last step.
        tl.position = steps as f64;
        return;
    }
    if tl.playing {
        let dt = tl.last_time.map_or(0.0, |t| now - t);
        let speed = if tl.just_made { JUST_MADE_STEPS_PER_SECOND } else { STEPS_PER_SECOND };
        tl.position = (tl.position + dt * speed).min(steps as f64);
        tl.last_time = Some(now);
        if tl.position >= steps as f64 {
            tl.playing = false;
            if tl.just_made {
                // As "Now": back to the document's paper and the tools.
                tl.just_made = false;
                tl.active = false;
                tl.shown = None;
                out.push(UiCommand::Playback(None));
                return;
            }
        }
        ui.ctx().request_repaint();
    }
    if tl.shown == Some(tl.position) {
        return;
    }
    if tl.animator.as_ref().is_none_or(|(s, _)| s != app.doc().script()) {
        match Animator::new(app.doc()) {
            Ok(a) => tl.animator = Some((app.doc().script().clone(), a)),
            Err(e) => {
                tl.playing = false;
                out.push(UiCommand::Say(format!("The steps do not play back: {e}")));
                return;
            }
        }
    }
    let Some((_, animator)) = tl.animator.as_mut() else { return };
    let (step, t) = moment(tl.position, steps);
    match animator.model_at(step, t) {
        Ok(model) => {
            tl.shown = Some(tl.position);
            out.push(UiCommand::Playback(Some((step, Shown(Arc::new(model))))));
        }
        Err(e) => {
            tl.playing = false;
            out.push(UiCommand::Say(format!("Step {} does not play back: {e}", step + 1)));
        }
    }
}

/// A timeline position (0..=steps) as (step from 0, fraction of it).
pub fn moment(position: f64, steps: usize) -> (usize, f64) {
    let p = if position.is_finite() { position.clamp(0.0, steps as f64) } else { 0.0 };
    let step = (p.floor() as usize).min(steps.saturating_sub(1));
    (step, p - step as f64)
}

/// The diagram preview window: the step being viewed (else the last), its picture, back and forth, export.
pub fn preview_window(ctx: &egui::Context, app: &AppState, st: &mut UiState, out: &mut Vec<UiCommand>) {
    if !st.preview.open {
        return;
    }
    let steps = app.doc().steps().len();
    let mut open = true;
    let stale = st.preview.diagrams.as_ref().is_none_or(|(s, _)| s != app.doc().script());
    if stale && steps > 0 {
        st.preview.texture = None;
        st.preview.diagrams = diagram_steps(app.doc()).ok().map(|d| (app.doc().script().clone(), d));
    }
    let index = app.viewing_step.unwrap_or(steps.saturating_sub(1)).min(steps.saturating_sub(1));
    egui::Window::new("Diagram").collapsible(true).resizable(false).open(&mut open).show(ctx, |ui| {
        let Some((_, diagrams)) = &st.preview.diagrams else {
            ui.label("Fold something: each step gets a diagram.");
            return;
        };
        let Some(step) = diagrams.steps.get(index) else { return };
        ui.label(RichText::new(format!("{}. {}", step.number, step.title)).size(17.0).strong());
        if st.preview.texture.as_ref().is_none_or(|(i, _)| *i != index)
            && let Ok(pixmap) = render_pixmap(&step.drawing, PREVIEW_PX)
        {
            let size = [pixmap.width() as usize, pixmap.height() as usize];
            let image = egui::ColorImage::from_rgba_premultiplied(size, pixmap.data());
            st.preview.texture =
                Some((index, ctx.load_texture("kamiori diagram", image, egui::TextureOptions::LINEAR)));
        }
        if let Some((_, texture)) = &st.preview.texture {
            ui.add(egui::Image::new(texture).fit_to_exact_size(Vec2::splat(PREVIEW_PX as f32 * 0.75)));
        }
        ui.horizontal(|ui| {
            let button = |text: &str| Button::new(RichText::new(text).size(16.0)).min_size(Vec2::new(80.0, TARGET_PT));
            if ui.add_enabled(index > 0, button("Back")).clicked() {
                out.push(UiCommand::ShowStep(Some(index - 1)));
            }
            if ui.add_enabled(index + 1 < steps, button("Next")).clicked() {
                out.push(UiCommand::ShowStep(Some(index + 1)));
            }
            if ui.add(button("Export…")).clicked() {
                st.file = Some(FileAction::ExportDiagrams);
            }
        });
    });
    if !open {
        st.preview.open = false;
    }
}

/// The diagrams of the document as PDF (A4 pages) or SVG (one sheet), by the path's extension, made on the spot
/// (the browser; the desktop exports off the UI thread, [`crate::export_job`]).
#[cfg(any(test, target_arch = "wasm32"))]
pub fn export_diagrams(app: &AppState, path: &std::path::Path) -> Result<Vec<u8>, String> {
    use crate::export_job::{diagram_format, export_bytes};
    let format = diagram_format(path)?;
    if app.doc().steps().is_empty() {
        return Err("there are no steps to draw yet".into());
    }
    export_bytes(app.doc(), path, format, &mut |_, _| true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;
    use kamiori_core::Document;

    fn app() -> AppState {
        let script = Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" }, "steps": [
                { "title": "Fold in half", "ops": [ { "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
                                                    { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#,
        )
        .expect("parses");
        let doc = Document::from_script(&script).expect("replays");
        AppState::new(doc, [800, 600], [DVec2::ZERO, DVec2::new(800.0, 600.0)])
    }

    /// One egui frame of the timeline bar; its commands.
    fn timeline_frame(app: &AppState, st: &mut UiState) -> Vec<UiCommand> {
        let ctx = egui::Context::default();
        let mut out = Vec::new();
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| timeline_bar(ui, app, st, &mut out));
        output.textures_delta.clear();
        out
    }

    #[test]
    fn the_timeline_shows_nothing_until_used_then_the_fold_partway() {
        let mut app = app();
        let mut st = UiState::default();
        assert!(timeline_frame(&app, &mut st).is_empty(), "an untouched timeline leaves the canvas alone");
        st.timeline.active = true;
        st.timeline.position = 0.5;
        let commands = timeline_frame(&app, &mut st);
        let [UiCommand::Playback(Some((0, shown)))] = commands.as_slice() else { panic!("{commands:?}") };
        // Halfway through the fold the top edge stands over the crease.
        let corner = shown.0.mesh.vertices().find(|(_, v)| v.sheet == DVec2::new(0.0, 1.0)).expect("corner").1.world;
        assert!((corner - glam::DVec3::new(0.0, 0.5, 0.5)).length() < 1e-9, "{corner}");
        for c in commands {
            super::super::apply(&mut app, c);
        }
        assert_eq!(app.viewing_step, Some(0));
        assert!((app.display_model().mesh.vertices().map(|(_, v)| v.world.z).fold(0.0, f64::max) - 0.5).abs() < 1e-9);
        // The same position again computes nothing; "Now" (Playback(None)) gives the canvas back.
        assert!(timeline_frame(&app, &mut st).is_empty());
        super::super::apply(&mut app, UiCommand::Playback(None));
        assert_eq!(app.viewing_step, None);
        assert!(app.playback.is_none());
    }

    /// One egui frame of the timeline bar at `time` seconds; its commands, applied to the app.
    fn timeline_frame_at(app: &mut AppState, st: &mut UiState, time: f64) -> Vec<UiCommand> {
        let ctx = egui::Context::default();
        let mut out = Vec::new();
        let input = egui::RawInput { time: Some(time), ..Default::default() };
        let mut output = ctx.run_ui(input, |ui| timeline_bar(ui, app, st, &mut out));
        output.textures_delta.clear();
        for c in out.clone() {
            super::super::apply(app, c);
        }
        out
    }

    #[test]
    fn a_step_just_made_plays_itself_once_and_gives_the_canvas_back() {
        let mut app = app();
        let mut st = UiState::default();
        app.play_last_step = true;
        let first = timeline_frame_at(&mut app, &mut st, 10.0);
        assert!(
            matches!(first.as_slice(), [UiCommand::PlayLastStepTaken, UiCommand::Playback(Some((0, _)))]),
            "{first:?}"
        );
        assert!(!app.play_last_step, "taken once");
        // A third of a second later the fold is on its way: the top edge off the table.
        let midway = timeline_frame_at(&mut app, &mut st, 10.3);
        let [UiCommand::Playback(Some((0, shown)))] = midway.as_slice() else { panic!("{midway:?}") };
        let lifted = shown.0.mesh.vertices().map(|(_, v)| v.world.z).fold(0.0, f64::max);
        assert!(lifted > 0.1, "the paper moves: {lifted}");
        assert_eq!(app.viewing_step, Some(0));
        // At the step's end the canvas is given back, as "Now" would.
        let end = timeline_frame_at(&mut app, &mut st, 11.0);
        assert!(matches!(end.as_slice(), [UiCommand::Playback(None)]), "{end:?}");
        assert_eq!(app.viewing_step, None);
        assert!(app.playback.is_none() && !st.timeline.active);
        assert!(timeline_frame_at(&mut app, &mut st, 12.0).is_empty(), "and stays quiet");
    }

    #[test]
    fn diagrams_export_as_pdf_or_svg_by_the_extension() {
        let app = app();
        let pdf = export_diagrams(&app, std::path::Path::new("kite.pdf")).expect("pdf");
        assert!(pdf.starts_with(b"%PDF-"));
        let svg = String::from_utf8(export_diagrams(&app, std::path::Path::new("a.svg")).expect("svg")).expect("utf8");
        assert!(svg.contains(r#"class="symbol valley-fold""#));
        assert!(export_diagrams(&app, std::path::Path::new("a.doc")).is_err());
    }

    #[test]
    fn positions_name_a_step_and_how_far_into_it() {
        assert_eq!(moment(0.0, 3), (0, 0.0));
        assert_eq!(moment(1.5, 3), (1, 0.5));
        assert_eq!(moment(3.0, 3), (2, 1.0));
        assert_eq!(moment(f64::NAN, 3), (0, 0.0));
        assert_eq!(moment(9.0, 0), (0, 0.0));
    }
}
