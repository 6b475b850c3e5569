//! The egui panels around the canvas. They read the app state and emit [`UiCommand`]s, applied once per frame
//! (egui's model): the panels never change the document themselves.

use egui::{Button, Color32, RichText, Ui, Vec2};
use kamiori_core::{Layers, SolverMode};

use super::{FileAction, UiCommand, UiState};
use crate::app_state::AppState;
use crate::camera_control::NamedView;
use crate::tools::{NamedKind, ToolKind};

/// Every button is at least this big, in points: a finger's target.
pub const TARGET_PT: f32 = 44.0;
/// Width of the side panels, in points.
pub const PANEL_WIDTH_PT: f32 = 196.0;

fn big(ui: &mut Ui, label: &str, selected: bool) -> bool {
    let button = Button::selectable(selected, RichText::new(label).size(17.0))
        .min_size(Vec2::new(ui.available_width(), TARGET_PT));
    ui.add(button).clicked()
}

fn pair(ui: &mut Ui, a: (&str, bool), b: (&str, bool)) -> (bool, bool) {
    let w = (ui.available_width() - ui.spacing().item_spacing.x) / 2.0;
    let mut out = (false, false);
    ui.horizontal(|ui| {
        out.0 =
            ui.add(Button::selectable(a.1, RichText::new(a.0).size(16.0)).min_size(Vec2::new(w, TARGET_PT))).clicked();
        out.1 =
            ui.add(Button::selectable(b.1, RichText::new(b.0).size(16.0)).min_size(Vec2::new(w, TARGET_PT))).clicked();
    });
    out
}

/// What axiom `n` folds, in a few words.
fn axiom_hint(n: u8) -> &'static str {
    match n {
        1 => "1: through two points",
        2 => "2: a point onto a point",
        3 => "3: an edge onto an edge",
        4 => "4: through a point, square to an edge",
        5 => "5: through a point, a point onto an edge",
        6 => "6: two points onto two edges",
        _ => "7: a point onto an edge, square to an edge",
    }
}

/// Icons of the palette per row, each a finger's target at least.
const ICONS_PER_ROW: usize = 3;

/// The named folds as a grid of diagram icons, each captioned, with the chosen one's name and hint below (and the
/// width of a pleat or crimp).
fn named_palette(ui: &mut Ui, app: &AppState, out: &mut Vec<UiCommand>) {
    let gap = ui.spacing().item_spacing.x;
    // Clear of the panel's scroll bar, which floats over its right edge.
    let width = ui.available_width() - ui.spacing().scroll.bar_width;
    let w = ((width - gap * (ICONS_PER_ROW - 1) as f32) / ICONS_PER_ROW as f32).max(TARGET_PT);
    for row in NamedKind::PALETTE.chunks(ICONS_PER_ROW) {
        ui.horizontal(|ui| {
            for &kind in row {
                if icon_button(ui, kind, app.settings.named == kind, Vec2::new(w, TARGET_PT + 14.0)).clicked() {
                    out.push(UiCommand::SetNamed(kind));
                }
            }
        });
    }
    let kind = app.settings.named;
    if matches!(kind, NamedKind::Pleat | NamedKind::Crimp) {
        let mut width = app.settings.pleat_width;
        let slider = egui::Slider::new(&mut width, 0.02..=0.5).text("width").fixed_decimals(2);
        if ui.add_sized(Vec2::new(ui.available_width(), TARGET_PT), slider).changed() {
            out.push(UiCommand::PleatWidth(width));
        }
    }
    ui.label(RichText::new(format!("{}: {}, then touch the flap that moves.", kind.label(), kind.line_hint())).small());
}

/// One icon of the palette: the fold's diagram symbol over its caption, highlighted while chosen.
fn icon_button(ui: &mut Ui, kind: NamedKind, selected: bool, size: Vec2) -> egui::Response {
    captioned_icon(ui, size, kind.label(), kind.caption(), selected, |painter, icon, colour| {
        super::fold_icons::paint(painter, icon, kind, colour)
    })
}

/// A button of a drawn icon over a small caption (the palette's, the rail's): `name` for its hover text and to
/// assistive technology, `paint` draws the icon in the square it gets, in the button's text colour.
fn captioned_icon(
    ui: &mut Ui,
    size: Vec2,
    name: &str,
    caption: &str,
    selected: bool,
    paint: impl FnOnce(&egui::Painter, egui::Rect, Color32),
) -> egui::Response {
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click());
    let response = response.on_hover_text(name);
    response.widget_info(|| egui::WidgetInfo::selected(egui::Role::Button, ui.is_enabled(), selected, name));
    if ui.is_rect_visible(rect) {
        let visuals = ui.style().interact_selectable(&response, selected);
        let painter = ui.painter();
        painter.rect(rect, visuals.corner_radius, visuals.weak_bg_fill, visuals.bg_stroke, egui::StrokeKind::Inside);
        let colour = if ui.is_enabled() { visuals.fg_stroke.color } else { ui.visuals().weak_text_color() };
        let caption_h = 14.0;
        let side = (rect.height() - caption_h - 6.0).min(rect.width() - 8.0);
        let icon =
            egui::Rect::from_center_size(egui::pos2(rect.center().x, rect.top() + 3.0 + side / 2.0), Vec2::splat(side));
        paint(painter, icon, colour);
        painter.text(
            egui::pos2(rect.center().x, rect.bottom() - 2.0),
            egui::Align2::CENTER_BOTTOM,
            caption,
            egui::FontId::proportional(10.5),
            colour,
        );
    }
    response
}

/// Width of the compact tool rail, in points: one finger target and its margins.
pub const RAIL_WIDTH_PT: f32 = 64.0;

/// What a rail button shows: a drawn icon (the fonts have no such symbols), or the named fold's palette icon.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum RailIcon {
    Tool(ToolKind),
    Annotate,
    Undo,
    Redo,
}

/// Draws a rail icon in `rect` (square) with lines of `colour`.
fn paint_rail_icon(painter: &egui::Painter, rect: egui::Rect, icon: RailIcon, named: NamedKind, colour: Color32) {
    use egui::{Shape, Stroke, pos2};
    let stroke = Stroke::new(2.0, colour);
    let at = |x: f32, y: f32| pos2(rect.left() + x * rect.width(), rect.top() + y * rect.height());
    // An arc round (cx, cy) from angle a0 to a1 (radians, y down) with an arrow head at its end.
    let arc_arrow = |cx: f32, cy: f32, r: f32, a0: f32, a1: f32| {
        let points: Vec<egui::Pos2> = (0..=12)
            .map(|i| {
                let a = a0 + (a1 - a0) * i as f32 / 12.0;
                at(cx + r * a.cos(), cy + r * a.sin())
            })
            .collect();
        let (end, before) = (points[12], points[10]);
        let dir = (end - before).normalized();
        let side = dir.rot90() * 0.18 * rect.width();
        let back = end - dir * 0.2 * rect.width();
        painter.add(Shape::line(points, stroke));
        painter.add(Shape::line(vec![back + side, end, back - side], stroke));
    };
    match icon {
        RailIcon::Tool(ToolKind::Named) => super::fold_icons::paint(painter, rect, named, colour),
        // A flap turning over its crease.
        RailIcon::Tool(ToolKind::Fold) => {
            painter.line_segment([at(0.1, 0.85), at(0.9, 0.85)], stroke);
            arc_arrow(0.5, 0.85, 0.32, std::f32::consts::PI * 1.05, std::f32::consts::PI * 1.95);
        }
        // A dashed crease line across a sheet's corner.
        RailIcon::Tool(ToolKind::Crease) => {
            painter.rect_stroke(
                egui::Rect::from_min_max(at(0.12, 0.12), at(0.88, 0.88)),
                0.0,
                Stroke::new(1.0, colour),
                egui::StrokeKind::Inside,
            );
            painter.add(Shape::dashed_line(&[at(0.12, 0.88), at(0.88, 0.12)], stroke, 4.0, 3.0));
        }
        // A pin: its head and its point.
        RailIcon::Tool(ToolKind::Pin) => {
            painter.circle_filled(at(0.5, 0.32), 0.18 * rect.width(), colour);
            painter.line_segment([at(0.5, 0.45), at(0.5, 0.92)], stroke);
        }
        // A point pulled: a dot and the arrow it moves along.
        RailIcon::Tool(ToolKind::Drag) => {
            painter.circle_filled(at(0.22, 0.78), 0.09 * rect.width(), colour);
            painter.arrow(at(0.3, 0.7), at(0.88, 0.12) - at(0.3, 0.7), stroke);
        }
        // Two points and the line through them (axiom 1).
        RailIcon::Tool(ToolKind::Axiom) => {
            painter.line_segment([at(0.05, 0.8), at(0.95, 0.2)], stroke);
            painter.circle_filled(at(0.3, 0.633), 0.09 * rect.width(), colour);
            painter.circle_filled(at(0.7, 0.367), 0.09 * rect.width(), colour);
        }
        // A pen writing a line.
        RailIcon::Annotate => {
            painter.line_segment([at(0.35, 0.65), at(0.85, 0.15)], Stroke::new(4.0, colour));
            painter.line_segment([at(0.35, 0.65), at(0.25, 0.75)], stroke);
            painter.add(Shape::line(vec![at(0.1, 0.92), at(0.3, 0.86), at(0.5, 0.92), at(0.7, 0.86)], stroke));
        }
        RailIcon::Undo => arc_arrow(0.5, 0.55, 0.32, std::f32::consts::PI * 0.1, -std::f32::consts::PI * 1.0),
        RailIcon::Redo => arc_arrow(0.5, 0.55, 0.32, std::f32::consts::PI * 0.9, std::f32::consts::PI * 2.0),
    }
}

/// One button of the rail: a drawn icon over a short caption, a finger target.
fn rail_button(ui: &mut Ui, icon: RailIcon, caption: &str, named: NamedKind, selected: bool) -> egui::Response {
    let size = Vec2::new(ui.available_width().max(TARGET_PT), TARGET_PT + 12.0);
    captioned_icon(ui, size, caption, caption, selected, |painter, rect, colour| {
        paint_rail_icon(painter, rect, icon, named, colour)
    })
}

/// The compact tool rail (the panels folded away to leave the canvas): the tools, Annotate, Undo and Redo as
/// icon buttons. The full panels come back with the corner button over the canvas.
pub fn tool_rail(ui: &mut Ui, app: &AppState, out: &mut Vec<UiCommand>) {
    let named = app.settings.named;
    ui.add_space(6.0);
    for kind in [ToolKind::Fold, ToolKind::Crease, ToolKind::Pin, ToolKind::Drag, ToolKind::Axiom, ToolKind::Named] {
        let caption = if kind == ToolKind::Named { "Named" } else { kind.label() };
        if rail_button(ui, RailIcon::Tool(kind), caption, named, app.settings.active == kind).clicked() {
            out.push(UiCommand::SetTool(kind));
        }
    }
    ui.separator();
    if rail_button(ui, RailIcon::Annotate, "Notes", named, app.annotate.on).clicked() {
        out.push(UiCommand::Annotate(!app.annotate.on));
    }
    ui.separator();
    if ui.add_enabled_ui(app.can_undo(), |ui| rail_button(ui, RailIcon::Undo, "Undo", named, false)).inner.clicked() {
        out.push(UiCommand::Undo);
    }
    if ui.add_enabled_ui(app.can_redo(), |ui| rail_button(ui, RailIcon::Redo, "Redo", named, false)).inner.clicked() {
        out.push(UiCommand::Redo);
    }
}

/// The left panel: tools, layers, pins, undo, the view and the model's turns, the solver.
pub fn tools_panel(ui: &mut Ui, app: &AppState, out: &mut Vec<UiCommand>) {
    ui.add_space(6.0);
    ui.heading("Kamiori");
    ui.separator();
    ui.label("Tool (finger, mouse)");
    for kind in [ToolKind::Fold, ToolKind::Crease, ToolKind::Pin, ToolKind::Drag, ToolKind::Axiom, ToolKind::Named] {
        if big(ui, kind.label(), app.settings.active == kind) {
            out.push(UiCommand::SetTool(kind));
        }
    }
    if app.settings.active == ToolKind::Axiom {
        ui.horizontal_wrapped(|ui| {
            for n in 1..=7u8 {
                let chosen = app.settings.axiom == n;
                let digit = Button::selectable(chosen, RichText::new(n.to_string()).size(16.0));
                if ui.add(digit.min_size(Vec2::splat(TARGET_PT))).clicked() {
                    out.push(UiCommand::SetAxiom(n));
                }
            }
        });
        ui.label(RichText::new(axiom_hint(app.settings.axiom)).small());
    }
    if app.settings.active == ToolKind::Named {
        named_palette(ui, app, out);
    }
    ui.label(RichText::new("A pen creases (or draws the axiom's or the named fold's line).").small());
    crate::annotate::annotate_panel(ui, &app.annotate, out);
    ui.separator();
    ui.label("Layers");
    let l = app.settings.layers;
    let (top, all) = pair(ui, ("Top", l == Layers::Top), ("All", l == Layers::All));
    if top {
        out.push(UiCommand::SetLayers(Layers::Top));
    }
    if all {
        out.push(UiCommand::SetLayers(Layers::All));
    }
    if big(ui, "Pins stay", app.settings.pins_stay) {
        out.push(UiCommand::PinsStay(!app.settings.pins_stay));
    }
    if big(ui, "Fold & unfold", app.settings.unfold) {
        out.push(UiCommand::UnfoldAfterFold(!app.settings.unfold));
    }
    ui.separator();
    let w = (ui.available_width() - ui.spacing().item_spacing.x) / 2.0;
    ui.horizontal(|ui| {
        if ui
            .add_enabled(
                app.can_undo(),
                Button::new(RichText::new("Undo").size(16.0)).min_size(Vec2::new(w, TARGET_PT)),
            )
            .clicked()
        {
            out.push(UiCommand::Undo);
        }
        if ui
            .add_enabled(
                app.can_redo(),
                Button::new(RichText::new("Redo").size(16.0)).min_size(Vec2::new(w, TARGET_PT)),
            )
            .clicked()
        {
            out.push(UiCommand::Redo);
        }
    });
    ui.separator();
    ui.label("View");
    let (top, iso) = pair(ui, ("Top", false), ("3D", false));
    if top {
        out.push(UiCommand::LookDown);
    }
    if iso {
        out.push(UiCommand::Frame(NamedView::Iso));
    }
    if big(ui, "From below", false) {
        out.push(UiCommand::Frame(NamedView::Bottom));
    }
    if big(ui, "Reset view", false) {
        out.push(UiCommand::Frame(NamedView::Top));
    }
    ui.label("Model");
    if big(ui, "Turn over", false) {
        out.push(UiCommand::TurnOver);
    }
    let (left, right) = pair(ui, ("Left 90°", false), ("Right 90°", false));
    if left {
        out.push(UiCommand::Rotate(90.0));
    }
    if right {
        out.push(UiCommand::Rotate(-90.0));
    }
    if app.has_planned_creases() {
        ui.separator();
        collapse_bar(ui, app, out);
    }
    ui.separator();
    ui.label("Solver");
    let s = app.doc().solver();
    let (d, f) = pair(ui, ("Default", s == SolverMode::Default), ("2006", s == SolverMode::Furuta2006));
    if d {
        out.push(UiCommand::Solver(SolverMode::Default));
    }
    if f {
        out.push(UiCommand::Solver(SolverMode::Furuta2006));
    }
}

/// The fold slider of a sheet with planned creases (0–100 %, live while dragged, one undo step on release) and,
/// once flat with several layer orders, a stepper through them: "◀ 2 / 144 ▶".
pub fn collapse_bar(ui: &mut Ui, app: &AppState, out: &mut Vec<UiCommand>) {
    ui.label("Fold the pattern");
    let mut percent = app.collapse.percent;
    ui.spacing_mut().slider_width = ui.available_width() - 52.0;
    let slider = egui::Slider::new(&mut percent, 0.0..=100.0).suffix(" %").fixed_decimals(0);
    let response = ui.add_sized(Vec2::new(ui.available_width(), TARGET_PT), slider);
    if response.changed() {
        out.push(UiCommand::CollapseTo(percent));
    }
    if response.drag_stopped() || (response.changed() && !response.dragged()) {
        out.push(UiCommand::CollapseRelease);
    }
    if let (Some(n), true) = (app.collapse.states, app.collapse.percent >= 100.0) {
        let state = app.collapse.state.min(n.saturating_sub(1));
        let w = (ui.available_width() - 2.0 * ui.spacing().item_spacing.x) / 3.0;
        ui.horizontal(|ui| {
            let back = Button::new(RichText::new("◀").size(16.0)).min_size(Vec2::new(w, TARGET_PT));
            if ui.add_enabled(state > 0, back).clicked() {
                out.push(UiCommand::CollapseState(state - 1));
            }
            ui.add_sized(Vec2::new(w, TARGET_PT), egui::Label::new(RichText::new(format!("{} / {n}", state + 1))));
            let next = Button::new(RichText::new("▶").size(16.0)).min_size(Vec2::new(w, TARGET_PT));
            if ui.add_enabled(state + 1 < n, next).clicked() {
                out.push(UiCommand::CollapseState(state + 1));
            }
        });
        ui.label(RichText::new("Flat states (layer orders)").small());
    }
}

/// The right panel: files, and the list of steps (tap to see the model then; titles editable).
pub fn steps_panel(ui: &mut Ui, app: &AppState, st: &mut UiState, out: &mut Vec<UiCommand>) {
    ui.add_space(6.0);
    let (new, open) = pair(ui, ("New", false), ("Open", false));
    if new {
        st.new_sheet_open = true;
    }
    if open {
        st.file = Some(FileAction::Open);
    }
    let (save, fold) = pair(ui, ("Save", false), ("FOLD", false));
    if save {
        st.file = Some(FileAction::SaveScript);
    }
    if fold {
        st.file = Some(FileAction::SaveFold);
    }
    let (cp, pic) = pair(ui, ("CP", false), ("Picture", false));
    if cp {
        st.file = Some(FileAction::ExportCp);
    }
    if pic {
        st.file = Some(FileAction::ExportPicture);
    }
    let (diagram, diagrams) = pair(ui, ("Diagram", st.preview.open), ("Diagrams", false));
    if diagram {
        st.preview.open = !st.preview.open;
    }
    if diagrams {
        st.file = Some(FileAction::ExportDiagrams);
    }
    let (model, animation) = pair(ui, ("3D model", false), ("Animation", false));
    if model {
        st.file = Some(FileAction::ExportModel);
    }
    if animation {
        st.file = Some(FileAction::ExportAnimation);
    }
    ui.separator();
    ui.heading("Steps");
    if big(ui, "Now", app.viewing_step.is_none()) {
        out.push(UiCommand::ShowStep(None));
    }
    egui::ScrollArea::vertical().show(ui, |ui| {
        for (i, step) in app.doc().steps().iter().enumerate() {
            let viewing = app.viewing_step == Some(i);
            if st.editing == Some(i) {
                let edit = ui.add(
                    egui::TextEdit::singleline(&mut st.edit_text).min_size(Vec2::new(ui.available_width(), TARGET_PT)),
                );
                if edit.lost_focus() {
                    out.push(UiCommand::RenameStep(i, st.edit_text.clone()));
                    st.editing = None;
                }
                continue;
            }
            let label = format!("{}. {}", i + 1, step.title);
            let response = ui.add(
                Button::selectable(viewing, RichText::new(label).size(15.0))
                    .min_size(Vec2::new(ui.available_width(), TARGET_PT)),
            );
            if response.clicked() {
                if viewing {
                    st.editing = Some(i);
                    st.edit_text = step.title.clone();
                } else {
                    out.push(UiCommand::ShowStep(Some(i)));
                }
            }
        }
        if !app.doc().steps().is_empty() {
            ui.label(RichText::new("Tap a step to see it; tap it again to rename it.").small());
        }
    });
}

/// The message line at the bottom of the canvas.
pub fn message_bar(ctx: &egui::Context, text: &str, out: &mut Vec<UiCommand>) {
    egui::Area::new(egui::Id::unique("kamiori message"))
        .anchor(egui::Align2::CENTER_BOTTOM, Vec2::new(0.0, -16.0))
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style()).fill(Color32::from_rgb(0x3a, 0x2a, 0x10)).show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label(RichText::new(text).size(16.0).color(Color32::WHITE));
                    if ui.add(Button::new("OK").min_size(Vec2::splat(TARGET_PT))).clicked() {
                        out.push(UiCommand::DismissMessage);
                    }
                });
            });
        });
}
