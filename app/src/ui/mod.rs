//! The egui side of the app: the panels ([`panels`]), the file and new-sheet windows, and the commands they emit,
//! applied to the app state once per frame ([`apply`]). Files are named in a path field (no file dialog crate;
//! it works the same everywhere).

mod fold_icons;
pub mod instructions;
pub mod panels;

use std::path::{Path, PathBuf};

use egui::{Button, RichText, Vec2};
use kamiori_core::{
    Color, CreasePattern, Document, Layers, Op, PaperShape, PaperSize, PaperSpec, SolverMode, TurnAxis, fold_file,
};
use kamiori_render::cp::{CpOptions, render_png, render_svg};

use crate::app_state::AppState;
use crate::camera_control::NamedView;
use crate::cmd_export::{Format3d, export_files};
use crate::platform;
use crate::tools::ToolKind;
use panels::TARGET_PT;

/// What the user asked for this frame.
#[derive(Clone, Debug, PartialEq)]
pub enum UiCommand {
    SetTool(ToolKind),
    /// The axiom (1 to 7) the axiom tool makes.
    SetAxiom(u8),
    /// The fold the named-fold tool makes.
    SetNamed(crate::tools::NamedKind),
    /// A pleat's or crimp's width.
    PleatWidth(f64),
    /// Annotate mode on or off (see [`crate::annotate`]).
    Annotate(bool),
    /// The text a tap places in Annotate mode.
    NoteText(String),
    /// The background diagram export has finished: collect its outcome.
    ExportDone,
    SetLayers(Layers),
    PinsStay(bool),
    /// Folds return flat (precrease) or stay.
    UnfoldAfterFold(bool),
    Undo,
    Redo,
    LookDown,
    Frame(NamedView),
    TurnOver,
    Rotate(f64),
    Solver(SolverMode),
    ShowStep(Option<usize>),
    RenameStep(usize, String),
    NewSheet(PaperSpec),
    File(FileAction, PathBuf),
    DismissMessage,
    /// The answer to the recovery question: restore the autosaved work (true) or discard it.
    Recover(bool),
    /// Open the offered file (true), or keep the document and drop the offer.
    TakeOffer(bool),
    /// Show the timeline's model at this step (None: back to the document).
    Playback(Option<(usize, instructions::Shown)>),
    /// A line for the message bar.
    Say(String),
    /// The fold slider moved (percent, live: one transaction while dragging).
    CollapseTo(f64),
    /// The timeline has started playing the step just made.
    PlayLastStepTaken,
    /// The fold slider let go: the drag becomes one undo step.
    CollapseRelease,
    /// Show flat state n (from 0) of the collapsed pattern.
    CollapseState(usize),
}

/// The file windows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileAction {
    Open,
    SaveScript,
    SaveFold,
    ExportCp,
    ExportPicture,
    ExportDiagrams,
    /// The folding as an animation (GIF or APNG), made while the app goes on (see [`crate::export_job`]).
    ExportAnimation,
    /// The paper in 3D: OBJ, STL or glTF binary.
    ExportModel,
}

impl FileAction {
    fn title(self) -> &'static str {
        match self {
            FileAction::Open => "Open a fold script, FOLD or crease pattern (.cp, .opx, .svg)",
            FileAction::SaveScript => "Save the fold script (.json)",
            FileAction::SaveFold => "Save as FOLD (.fold)",
            FileAction::ExportCp => "Export the crease pattern (.png or .svg)",
            FileAction::ExportPicture => "Export a picture of the model (.png)",
            FileAction::ExportDiagrams => "Export the instruction diagrams (.pdf or .svg)",
            FileAction::ExportAnimation => "Export the folding as an animation (.gif or .apng)",
            FileAction::ExportModel => "Export the model in 3D (.glb animated, .obj or .stl)",
        }
    }
    fn default_name(self) -> &'static str {
        match self {
            FileAction::Open | FileAction::SaveScript => "kamiori.json",
            FileAction::SaveFold => "kamiori.fold",
            FileAction::ExportCp => "kamiori-cp.svg",
            FileAction::ExportPicture => "kamiori.png",
            FileAction::ExportDiagrams => "kamiori-diagrams.pdf",
            FileAction::ExportAnimation => "kamiori.gif",
            FileAction::ExportModel => "kamiori.glb",
        }
    }
}

/// The panels' own state (what is being edited or asked), apart from the document.
#[derive(Clone, Debug)]
pub struct UiState {
    pub file: Option<FileAction>,
    pub path_text: String,
    pub new_sheet_open: bool,
    pub new_rect: bool,
    pub new_width: f64,
    pub new_height: f64,
    pub new_front: [u8; 3],
    pub new_back: [u8; 3],
    pub editing: Option<usize>,
    pub edit_text: String,
    pub timeline: instructions::Timeline,
    pub preview: instructions::Preview,
    /// The panels folded away to a rail of tool icons, leaving the canvas (the corner button over the canvas).
    pub compact: bool,
}

impl Default for UiState {
    fn default() -> Self {
        let paper = PaperSpec::default();
        Self {
            file: None,
            path_text: String::new(),
            new_sheet_open: false,
            new_rect: false,
            new_width: 1.0,
            new_height: 1.5,
            new_front: paper.front.0,
            new_back: paper.back.0,
            editing: None,
            edit_text: String::new(),
            timeline: instructions::Timeline::default(),
            preview: instructions::Preview::default(),
            compact: false,
        }
    }
}

/// Lays out the panels and windows; returns the commands and the canvas rectangle left free (points).
pub fn build(
    ui: &mut egui::Ui,
    app: &AppState,
    st: &mut UiState,
    caption: Option<&str>,
) -> (Vec<UiCommand>, egui::Rect) {
    let mut out = Vec::new();
    if st.compact {
        egui::Panel::left("rail").resizable(false).exact_size(panels::RAIL_WIDTH_PT).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| panels::tool_rail(ui, app, &mut out));
        });
    } else {
        egui::Panel::left("tools").resizable(false).exact_size(panels::PANEL_WIDTH_PT).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| panels::tools_panel(ui, app, &mut out));
        });
        egui::Panel::right("steps").resizable(false).exact_size(panels::PANEL_WIDTH_PT).show(ui, |ui| {
            panels::steps_panel(ui, app, st, &mut out);
        });
    }
    egui::Panel::bottom("timeline").resizable(false).show(ui, |ui| {
        instructions::timeline_bar(ui, app, st, &mut out);
    });
    let free = ui.available_rect_before_wrap();
    let ctx = ui.ctx().clone();
    if let Some(text) = caption {
        egui::Area::new(egui::Id::unique("kamiori caption")).fixed_pos(free.left_top() + Vec2::new(12.0, 10.0)).show(
            &ctx,
            |ui| {
                ui.add(egui::Label::new(RichText::new(text).size(20.0).color(egui::Color32::WHITE)).extend());
            },
        );
    }
    if let Some(step) = app.viewing_step {
        let text = format!("Step {} of {}", step + 1, app.doc().steps().len());
        egui::Area::new(egui::Id::unique("kamiori viewing")).fixed_pos(free.left_top() + Vec2::new(12.0, 10.0)).show(
            &ctx,
            |ui| {
                ui.add(egui::Label::new(RichText::new(text).size(20.0).color(egui::Color32::WHITE)).extend());
            },
        );
    }
    compact_toggle(&ctx, free, st);
    if let Some(offer) = &app.offer {
        offer_banner(&ctx, free, &offer.name, &mut out);
    }
    if let Some(recovery) = &app.recovery {
        recovery_window(&ctx, &recovery.question(), &mut out);
    }
    file_window(&ctx, st, &mut out);
    instructions::preview_window(&ctx, app, st, &mut out);
    if let Some(job) = &app.export {
        crate::export_job::export_window(&ctx, job, &mut out);
    }
    new_sheet_window(&ctx, st, &mut out);
    if let Some(m) = &app.message {
        panels::message_bar(&ctx, &m.text, &mut out);
    }
    (out, free)
}

/// The corner button over the canvas that folds the panels away to the tool rail, and brings them back.
fn compact_toggle(ctx: &egui::Context, free: egui::Rect, st: &mut UiState) {
    let (glyph, hint) = if st.compact { ("»", "Show the panels") } else { ("«", "Fold the panels away") };
    egui::Area::new(egui::Id::unique("kamiori compact toggle"))
        .order(egui::Order::Foreground)
        .fixed_pos(free.right_top() + Vec2::new(-8.0, 8.0))
        .pivot(egui::Align2::RIGHT_TOP)
        .show(ctx, |ui| {
            let button = Button::new(RichText::new(glyph).size(22.0)).min_size(Vec2::splat(panels::TARGET_PT));
            if ui.add(button).on_hover_text(hint).clicked() {
                st.compact = !st.compact;
            }
        });
}

/// "Open NAME from the link" above the canvas, beside the work kept (a layer of its own, over the canvas).
fn offer_banner(ctx: &egui::Context, free: egui::Rect, name: &str, out: &mut Vec<UiCommand>) {
    egui::Area::new(egui::Id::unique("kamiori offer"))
        .order(egui::Order::Foreground)
        .fixed_pos(free.center_top() + Vec2::new(0.0, 12.0))
        .pivot(egui::Align2::CENTER_TOP)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    let open = Button::new(RichText::new(format!("Open {name} from the link")).size(16.0));
                    if ui.add(open.min_size(Vec2::new(140.0, TARGET_PT))).clicked() {
                        out.push(UiCommand::TakeOffer(true));
                    }
                    let keep = Button::new(RichText::new("Keep my work").size(16.0));
                    if ui.add(keep.min_size(Vec2::new(140.0, TARGET_PT))).clicked() {
                        out.push(UiCommand::TakeOffer(false));
                    }
                });
            });
        });
}

/// Restore or Discard: the work an autosave kept (it stays on the screen until answered).
fn recovery_window(ctx: &egui::Context, question: &str, out: &mut Vec<UiCommand>) {
    egui::Window::new("Unsaved work")
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, Vec2::ZERO)
        .show(ctx, |ui| {
            ui.label(RichText::new(question).size(16.0));
            ui.horizontal(|ui| {
                if ui
                    .add(Button::new(RichText::new("Restore").size(16.0)).min_size(Vec2::new(140.0, TARGET_PT)))
                    .clicked()
                {
                    out.push(UiCommand::Recover(true));
                }
                if ui
                    .add(Button::new(RichText::new("Discard").size(16.0)).min_size(Vec2::new(140.0, TARGET_PT)))
                    .clicked()
                {
                    out.push(UiCommand::Recover(false));
                }
            });
        });
}

fn file_window(ctx: &egui::Context, st: &mut UiState, out: &mut Vec<UiCommand>) {
    let Some(action) = st.file else { return };
    if st.path_text.is_empty() {
        st.path_text = action.default_name().to_string();
    }
    let mut open = true;
    let mut done = false;
    egui::Window::new(action.title()).collapsible(false).resizable(false).open(&mut open).show(ctx, |ui| {
        ui.label("Path:");
        let edit = ui.add(
            egui::TextEdit::singleline(&mut st.path_text).desired_width(360.0).min_size(Vec2::new(360.0, TARGET_PT)),
        );
        let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if action == FileAction::ExportCp {
            format_buttons(ui, &mut st.path_text, &["svg", "png"]);
        }
        if action == FileAction::ExportDiagrams {
            format_buttons(ui, &mut st.path_text, &["pdf", "svg"]);
        }
        if action == FileAction::ExportAnimation {
            format_buttons(ui, &mut st.path_text, &["gif", "apng"]);
        }
        if action == FileAction::ExportModel {
            format_buttons(ui, &mut st.path_text, &["glb", "obj", "stl"]);
        }
        ui.horizontal(|ui| {
            if ui.add(Button::new(RichText::new("OK").size(16.0)).min_size(Vec2::new(100.0, TARGET_PT))).clicked()
                || enter
            {
                out.push(UiCommand::File(action, PathBuf::from(st.path_text.trim())));
                done = true;
            }
            if ui.add(Button::new(RichText::new("Cancel").size(16.0)).min_size(Vec2::new(100.0, TARGET_PT))).clicked() {
                done = true;
            }
        });
    });
    if done || !open {
        st.file = None;
        st.path_text.clear();
    }
}

/// The format by a tap (a tablet in the browser has no keyboard to type the extension with).
fn format_buttons(ui: &mut egui::Ui, path_text: &mut String, extensions: &[&str]) {
    ui.horizontal(|ui| {
        for &ext in extensions {
            let path = Path::new(path_text.trim());
            let chosen = path.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext));
            let button = Button::selectable(chosen, RichText::new(ext.to_uppercase()).size(16.0));
            if ui.add(button.min_size(Vec2::new(100.0, TARGET_PT))).clicked() {
                *path_text = path.with_extension(ext).display().to_string();
            }
        }
    });
}

fn new_sheet_window(ctx: &egui::Context, st: &mut UiState, out: &mut Vec<UiCommand>) {
    if !st.new_sheet_open {
        return;
    }
    let mut open = true;
    let mut done = false;
    egui::Window::new("New sheet").collapsible(false).resizable(false).open(&mut open).show(ctx, |ui| {
        ui.horizontal(|ui| {
            if ui.add(Button::selectable(!st.new_rect, "Square").min_size(Vec2::new(110.0, TARGET_PT))).clicked() {
                st.new_rect = false;
            }
            if ui.add(Button::selectable(st.new_rect, "Rectangle").min_size(Vec2::new(110.0, TARGET_PT))).clicked() {
                st.new_rect = true;
            }
        });
        if st.new_rect {
            ui.horizontal(|ui| {
                ui.label("Width");
                ui.add(egui::DragValue::new(&mut st.new_width).range(0.1..=10.0).speed(0.01));
                ui.label("Height");
                ui.add(egui::DragValue::new(&mut st.new_height).range(0.1..=10.0).speed(0.01));
            });
        }
        ui.horizontal(|ui| {
            ui.label("Front");
            ui.color_edit_button_srgb(&mut st.new_front);
            ui.label("Back");
            ui.color_edit_button_srgb(&mut st.new_back);
        });
        if ui
            .add(Button::new(RichText::new("Start folding").size(16.0)).min_size(Vec2::new(220.0, TARGET_PT)))
            .clicked()
        {
            let (shape, size) = if st.new_rect {
                (PaperShape::Rect, Some(PaperSize::Dims([st.new_width, st.new_height])))
            } else {
                (PaperShape::Square, None)
            };
            let paper =
                PaperSpec { shape, size, front: Color(st.new_front), back: Color(st.new_back), ..PaperSpec::default() };
            out.push(UiCommand::NewSheet(paper));
            done = true;
        }
    });
    if done || !open {
        st.new_sheet_open = false;
    }
}

/// Applies a command. A picture export needs the GPU: its path is handed back for the window to draw.
pub fn apply(app: &mut AppState, command: UiCommand) -> Option<PathBuf> {
    match command {
        UiCommand::SetTool(kind) => app.settings.active = kind,
        UiCommand::SetAxiom(n) => app.settings.axiom = n,
        UiCommand::SetNamed(kind) => app.settings.named = kind,
        UiCommand::PleatWidth(w) => app.settings.pleat_width = w,
        UiCommand::Annotate(on) => app.annotate.on = on,
        UiCommand::NoteText(text) => app.annotate.note_text = text,
        UiCommand::ExportDone => {
            if let Some(job) = app.export.take() {
                let text = job.wait().unwrap_or_else(|e| e);
                app.say(text);
            }
        }
        UiCommand::SetLayers(layers) => app.settings.layers = layers,
        UiCommand::PinsStay(on) => app.settings.pins_stay = on,
        UiCommand::UnfoldAfterFold(on) => app.settings.unfold = on,
        UiCommand::Undo => app.undo(),
        UiCommand::Redo => app.redo(),
        UiCommand::LookDown => {
            app.view.look_down();
            app.auto_frame = None;
            app.revision += 1;
        }
        UiCommand::Frame(named) => app.frame(named),
        UiCommand::TurnOver => app.button_op(Op::TurnOver { axis: TurnAxis::Vertical }, "Turn over"),
        UiCommand::Rotate(degrees) => app.button_op(Op::RotateModel { degrees }, "Rotate"),
        UiCommand::Solver(mode) => app.set_solver(mode),
        UiCommand::ShowStep(step) => {
            app.playback = None;
            app.viewing_step = step;
            app.revision += 1;
        }
        UiCommand::RenameStep(i, title) => app.rename_step(i, &title),
        UiCommand::NewSheet(paper) => match Document::new(paper) {
            Ok(doc) => app.replace_document(doc),
            Err(e) => app.say(format!("That sheet cannot be made: {e}")),
        },
        UiCommand::File(FileAction::ExportPicture, path) => return Some(path),
        UiCommand::File(action, path) => {
            let result = file_action(app, action, &path);
            match result {
                Ok(done) => app.say(done),
                Err(e) => app.say(e),
            }
        }
        UiCommand::DismissMessage => app.message = None,
        UiCommand::Recover(restore) => recover(app, restore),
        UiCommand::TakeOffer(take) => {
            if let Some(offer) = app.offer.take()
                && take
            {
                app.replace_document(*offer.doc);
                app.say(format!("Opened {}.", offer.name));
            }
        }
        UiCommand::Playback(shown) => {
            app.viewing_step = shown.as_ref().map(|s| s.0);
            app.playback = shown.map(|s| s.1.0);
            app.revision += 1;
        }
        UiCommand::Say(text) => app.say(text),
        UiCommand::CollapseTo(percent) => app.collapse_to(percent),
        UiCommand::PlayLastStepTaken => app.play_last_step = false,
        UiCommand::CollapseRelease => app.collapse_release(),
        UiCommand::CollapseState(state) => app.collapse_state(state),
    }
    None
}

/// Restores the offered autosave (the document it holds replaces this one, at the step that was shown) or
/// discards it (the file goes).
fn recover(app: &mut AppState, restore: bool) {
    let Some(recovery) = app.recovery.take() else { return };
    if !restore {
        match platform::remove_file(&recovery.path) {
            Ok(()) => app.say("Discarded the unsaved work."),
            Err(e) => app.say(format!("The unsaved work could not be discarded: {e}")),
        }
        return;
    }
    match Document::from_script(&recovery.autosave.script) {
        Ok(doc) => {
            let steps = doc.steps().len();
            app.replace_document(doc);
            app.viewing_step = recovery.autosave.viewing_step.filter(|&s| s < steps);
            if recovery.autosave.file.is_some() {
                app.file = recovery.autosave.file;
            }
            app.say(format!("Restored {steps} step{} of unsaved work.", if steps == 1 { "" } else { "s" }));
        }
        Err(e) => app.say(format!("The unsaved work could not be restored: {e}")),
    }
}

/// "Opened NAME.", with what an imported crease pattern left out (dangling or outside lines, aux lines).
pub(crate) fn opened_message(name: &str, notes: &[String]) -> String {
    let notes: String = notes.iter().map(|n| format!(" Note: {n}.")).collect();
    format!("Opened {name}.{notes}")
}

fn file_action(app: &mut AppState, action: FileAction, path: &Path) -> Result<String, String> {
    match action {
        FileAction::Open => {
            let text = platform::read_text(path)?;
            let (doc, notes) =
                fold_file::read_document_with_notes(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            app.replace_document(doc);
            app.file = Some(path.to_path_buf());
            Ok(opened_message(&path.display().to_string(), &notes))
        }
        FileAction::SaveScript => {
            platform::write_bytes(path, app.doc().script().to_json().as_bytes())?;
            if app.file.is_none()
                && let Some(untitled) = platform::autosave_path(None)
            {
                // The untitled work is in a file now: its autosave has done its job.
                let _ = platform::remove_file(&untitled);
            }
            app.file = Some(path.to_path_buf());
            Ok(format!("Saved {}.", path.display()))
        }
        FileAction::SaveFold => {
            let json = serde_json::to_string_pretty(&fold_file::to_fold(app.doc())).map_err(|e| e.to_string())?;
            platform::write_bytes(path, json.as_bytes())?;
            Ok(format!("Saved {}.", path.display()))
        }
        FileAction::ExportCp => {
            let cp = CreasePattern::from_mesh(&app.doc().model().mesh);
            let opts = CpOptions::default();
            let svg = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("svg"));
            let bytes = if svg { render_svg(&cp, &opts).map(String::into_bytes) } else { render_png(&cp, &opts) };
            platform::write_bytes(path, &bytes.map_err(|e| e.to_string())?)?;
            Ok(format!("Exported the crease pattern to {}.", path.display()))
        }
        FileAction::ExportPicture => Err("pictures are drawn by the window".into()),
        #[cfg(not(target_arch = "wasm32"))]
        FileAction::ExportDiagrams => {
            if app.export.is_some() {
                return Err("An export is running: wait for it or cancel it.".into());
            }
            app.export = Some(crate::export_job::ExportJob::start(app.doc(), path)?);
            Ok(format!("Exporting the diagrams to {}…", path.display()))
        }
        #[cfg(target_arch = "wasm32")]
        FileAction::ExportDiagrams => {
            let bytes = instructions::export_diagrams(app, path)?;
            platform::write_bytes(path, &bytes)?;
            Ok(format!("Exported the diagrams to {}.", path.display()))
        }
        #[cfg(not(target_arch = "wasm32"))]
        FileAction::ExportAnimation => {
            if app.export.is_some() {
                return Err("An export is running: wait for it or cancel it.".into());
            }
            let options = crate::animation_file::AnimationOptions::default();
            app.export = Some(crate::export_job::ExportJob::start_animation(app.doc(), path, options)?);
            Ok(format!("Exporting the animation to {}…", path.display()))
        }
        // The browser draws the pictures itself, one a frame, and downloads the file at the end.
        #[cfg(target_arch = "wasm32")]
        FileAction::ExportAnimation => {
            if app.export.is_some() {
                return Err("An export is running: wait for it or cancel it.".into());
            }
            let options = crate::animation_file::AnimationOptions::default();
            app.export = Some(crate::export_job::ExportJob::start_animation_frames(app.doc(), path, options)?);
            Ok(format!("Exporting the animation to {}…", path.display()))
        }
        FileAction::ExportModel => {
            let format = Format3d::of(path)?;
            let files = export_files(app.doc(), format, None, path);
            for (file, bytes) in &files {
                platform::write_bytes(file, bytes)?;
            }
            let names: Vec<String> = files.iter().map(|(f, _)| f.display().to_string()).collect();
            Ok(format!("Exported the model to {}.", names.join(" and ")))
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec2;
    use kamiori_core::{Document, PaperSpec};

    use super::{UiCommand, UiState, build, panels};
    use crate::app_state::AppState;
    use crate::tools::ToolKind;

    const SCREEN: [f32; 2] = [1200.0, 760.0];

    /// One egui frame of the whole interface with these pointer events (a press and a release make a click);
    /// its commands and the canvas rectangle the panels leave.
    fn frame(
        ctx: &egui::Context,
        app: &AppState,
        st: &mut UiState,
        events: Vec<egui::Event>,
    ) -> (Vec<UiCommand>, egui::Rect) {
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(SCREEN[0], SCREEN[1]))),
            events,
            ..Default::default()
        };
        let mut result = (Vec::new(), egui::Rect::NOTHING);
        let mut output = ctx.run_ui(input, |ui| result = build(ui, app, st, None));
        output.textures_delta.clear();
        result
    }

    /// A tap at `pos`: the press and the release in two frames (egui's click), then a frame to settle.
    fn tap(ctx: &egui::Context, app: &AppState, st: &mut UiState, pos: egui::Pos2) -> Vec<UiCommand> {
        let button = |pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::default(),
        };
        let mut out = frame(ctx, app, st, vec![egui::Event::PointerMoved(pos), button(true)]).0;
        out.extend(frame(ctx, app, st, vec![button(false)]).0);
        out.extend(frame(ctx, app, st, vec![egui::Event::PointerGone]).0);
        out
    }

    #[test]
    fn the_corner_button_folds_the_panels_to_a_tool_rail_and_back() {
        let doc = Document::new(PaperSpec::default()).expect("a square");
        let app = AppState::new(doc, [1200, 760], [DVec2::ZERO, DVec2::new(1200.0, 760.0)]);
        let (ctx, mut st) = (egui::Context::default(), UiState::default());
        // egui lays a window out in a sizing pass first.
        frame(&ctx, &app, &mut st, Vec::new());
        let (_, free) = frame(&ctx, &app, &mut st, Vec::new());
        assert!((free.width() - (SCREEN[0] - 2.0 * panels::PANEL_WIDTH_PT)).abs() < 8.0, "both panels: {free:?}");
        // The corner button sits in the canvas's top right corner.
        let corner = free.right_top() + egui::vec2(-8.0 - panels::TARGET_PT / 2.0, 8.0 + panels::TARGET_PT / 2.0);
        tap(&ctx, &app, &mut st, corner);
        assert!(st.compact, "the tap folds the panels away");
        let (_, free) = frame(&ctx, &app, &mut st, Vec::new());
        assert!((free.width() - (SCREEN[0] - panels::RAIL_WIDTH_PT)).abs() < 8.0, "only the rail: {free:?}");
        assert!(free.width() > 0.9 * SCREEN[0], "the canvas takes the window: {free:?}");
        // The rail's second button is the crease tool, a finger target.
        let crease = egui::pos2(panels::RAIL_WIDTH_PT / 2.0, 6.0 + 8.0 + (panels::TARGET_PT + 12.0) * 1.5 + 4.0);
        let commands = tap(&ctx, &app, &mut st, crease);
        assert!(
            commands.iter().any(|c| matches!(c, UiCommand::SetTool(ToolKind::Crease))),
            "the rail chooses the crease tool: {commands:?}"
        );
        // And the corner button (now at the rail's side of the window's top right) brings the panels back.
        let corner = free.right_top() + egui::vec2(-8.0 - panels::TARGET_PT / 2.0, 8.0 + panels::TARGET_PT / 2.0);
        tap(&ctx, &app, &mut st, corner);
        assert!(!st.compact, "the panels come back");
    }
}
