//! Annotate mode: the pen (or any tool contact) writes ink on the step being viewed (else the last step), its
//! pressure giving the width, and a tap places a text note. Each stroke and each note is one document change
//! (one undo entry), stored with the step in the script (version 2, `notes`) and drawn on the diagrams.

use glam::{DVec2, DVec3};
use kamiori_core::{Mesh, Note};

use crate::input::{ToolGesture, ToolPhase};
use crate::view::{ScreenView, cast};

/// Ink width at no pressure and at full pressure, in sheet sizes.
const INK_WIDTH_LIGHT: f64 = 0.002;
const INK_WIDTH_FULL: f64 = 0.012;
/// The text a tap places when none was typed.
pub const DEFAULT_NOTE_TEXT: &str = "Note";
/// Note coordinates and widths are kept to this many parts of a sheet unit (short JSON that reads back the same).
const NOTE_PRECISION: f64 = 1e6;

fn rounded(x: f64) -> f64 {
    (x * NOTE_PRECISION).round() / NOTE_PRECISION
}

/// Annotate mode's state: on or off, the stroke being written, the text the next tap places.
#[derive(Clone, Debug, Default)]
pub struct Annotate {
    pub on: bool,
    /// The text a tap places (empty: [`DEFAULT_NOTE_TEXT`]).
    pub note_text: String,
    stroke: Vec<[f64; 3]>,
}

impl Annotate {
    /// Takes a tool gesture; returns the note it finishes (a stroke on lift, a text note on a tap).
    pub fn handle(&mut self, g: &ToolGesture, mesh: &Mesh, view: &dyn ScreenView) -> Option<Note> {
        let world = cast(mesh, view, g.pos_px).map(|h| h.world).unwrap_or(DVec3::ZERO);
        let width = (INK_WIDTH_LIGHT + (INK_WIDTH_FULL - INK_WIDTH_LIGHT) * g.pressure.clamp(0.0, 1.0)) * mesh.size();
        let point = [rounded(world.x), rounded(world.y), rounded(width)];
        let world = DVec3::new(point[0], point[1], world.z);
        match g.phase {
            ToolPhase::Begin => {
                self.stroke = vec![point];
                None
            }
            ToolPhase::Move => {
                if self.stroke.last().is_none_or(|p| DVec2::new(p[0], p[1]) != world.truncate()) {
                    self.stroke.push(point);
                }
                None
            }
            ToolPhase::End { tap } => {
                let stroke = std::mem::take(&mut self.stroke);
                if tap || stroke.len() < 2 {
                    let at = stroke.first().map_or([world.x, world.y], |p| [p[0], p[1]]);
                    let text = if self.note_text.trim().is_empty() { DEFAULT_NOTE_TEXT } else { self.note_text.trim() };
                    Some(Note::Text { text: text.to_string(), at })
                } else {
                    Some(Note::Ink { ink: stroke })
                }
            }
            ToolPhase::Cancel => {
                self.stroke.clear();
                None
            }
        }
    }

    /// The stroke being written (world x, y, width), for the canvas to show.
    pub fn stroke(&self) -> &[[f64; 3]] {
        &self.stroke
    }
}

/// The Annotate switch and the note text field (desktop and browser panels).
pub fn annotate_panel(ui: &mut egui::Ui, annotate: &Annotate, out: &mut Vec<crate::ui::UiCommand>) {
    use crate::ui::UiCommand;
    let label = egui::RichText::new("Annotate").size(17.0);
    let target = egui::Vec2::new(ui.available_width(), crate::ui::panels::TARGET_PT);
    if ui.add(egui::Button::selectable(annotate.on, label).min_size(target)).clicked() {
        out.push(UiCommand::Annotate(!annotate.on));
    }
    if annotate.on {
        ui.label(egui::RichText::new("The pen writes on the step; a tap places this note:").small());
        let mut text = annotate.note_text.clone();
        if ui.add(egui::TextEdit::singleline(&mut text).min_size(target)).changed() {
            out.push(UiCommand::NoteText(text));
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;
    use kamiori_core::{Document, Script};
    use kamiori_render::diagram::{diagram_steps, drawing_svg};

    use crate::app_state::AppState;
    use crate::input::{Button, CanvasInput, Phase, PointerEvent, PointerId, PointerKind};
    use crate::view::ScreenView;

    fn pen(app: &mut AppState, phase: Phase, x: f64, y: f64, pressure: f64, time_s: f64) {
        let pos_px = app.view.project(DVec3::new(x, y, 0.0));
        let e = PointerEvent {
            id: PointerId(7),
            kind: PointerKind::Pen,
            phase,
            button: Button::Primary,
            pos_px,
            pressure,
            time_s,
        };
        app.handle(CanvasInput::Pointer(e));
    }

    #[test]
    fn pen_ink_and_a_tapped_note_are_saved_reopened_and_drawn_on_the_diagram() {
        let text = r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" }, "steps": [
            { "title": "Fold in half", "ops": [ { "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
                                                { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#;
        let doc = Document::from_script(&Script::parse(text).expect("parses")).expect("replays");
        let mut app = AppState::new(doc, [1000, 800], [glam::DVec2::new(200.0, 0.0), glam::DVec2::new(1000.0, 800.0)]);
        crate::ui::apply(&mut app, crate::ui::UiCommand::Annotate(true));
        crate::ui::apply(&mut app, crate::ui::UiCommand::NoteText("Crease hard".into()));
        let ops_before = app.doc().steps()[0].ops.clone();
        // A stroke pressed harder as it goes, then a tap.
        let mut t = 0.0;
        pen(&mut app, Phase::Down, 0.2, 0.3, 0.2, t);
        for k in 1..=10 {
            t += 0.016;
            pen(&mut app, Phase::Move, 0.2 + 0.05 * k as f64, 0.3, 0.2 + 0.08 * k as f64, t);
        }
        pen(&mut app, Phase::Up, 0.7, 0.3, 1.0, t + 0.016);
        pen(&mut app, Phase::Down, 0.4, 0.2, 0.5, t + 1.0);
        pen(&mut app, Phase::Up, 0.4, 0.2, 0.5, t + 1.05);
        let step = &app.doc().steps()[0];
        assert_eq!(step.ops, ops_before, "annotating folds nothing");
        assert_eq!(step.notes.len(), 2, "{:?}", step.notes);
        let kamiori_core::Note::Ink { ink } = &step.notes[0] else { panic!("ink first: {:?}", step.notes) };
        assert!(ink.len() >= 5 && ink.last().expect("points")[2] > 2.0 * ink[0][2], "pressure widens: {ink:?}");
        assert!(matches!(&step.notes[1], kamiori_core::Note::Text { text, .. } if text == "Crease hard"));

        // Saved, reopened, drawn.
        let saved = app.doc().script().to_json();
        assert!(saved.contains("\"version\": 2") && saved.contains("\"notes\""), "{saved}");
        let reopened = Document::from_script(&Script::parse(&saved).expect("reparses")).expect("replays");
        assert_eq!(reopened.script().to_json(), saved);
        let svg = drawing_svg(&diagram_steps(&reopened).expect("diagrams").steps[0].drawing);
        assert!(svg.contains(r#"<g class="note ink">"#) && svg.contains(">Crease hard</text>"), "{svg}");

        // One undo takes the tapped note back, the next the stroke.
        app.undo();
        assert_eq!(app.doc().steps()[0].notes.len(), 1);
        app.undo();
        assert!(app.doc().steps()[0].notes.is_empty());
    }
}
