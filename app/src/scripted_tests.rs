//! Scripted input: timed pointer events through the recognizer, the tools and the document, asserting on the ops
//! and the model (STYLE.md, "Tests that mean something").

use glam::{DVec2, DVec3};
use kamiori_core::{Document, EdgeKind, Layers, Op, Script};

use crate::app_state::AppState;
use crate::input::{Button, CanvasInput, Phase, PointerEvent, PointerId, PointerKind};

const VIEWPORT: [u32; 2] = [1000, 800];

fn free() -> [DVec2; 2] {
    [DVec2::new(200.0, 0.0), DVec2::new(1000.0, 800.0)]
}

fn script(ops: &str) -> Document {
    let text = format!(
        r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }},
            "steps": [ {{ "title": "Crease", "ops": [ {ops} ] }} ] }}"#
    );
    let script = Script::parse(&text).expect("test script parses");
    Document::from_script(&script).expect("test script replays")
}

/// A sheet creased along y = 0.5, in an app whose history has not started.
fn creased_in_half() -> AppState {
    AppState::new(script(r#"{ "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] }"#), VIEWPORT, free())
}

/// The screen point of a world point on the table, in the app's current view.
fn px(app: &AppState, x: f64, y: f64) -> DVec2 {
    use crate::view::ScreenView;
    app.view.project(DVec3::new(x, y, 0.0))
}

fn event(id: u64, kind: PointerKind, phase: Phase, pos_px: DVec2, time_s: f64) -> CanvasInput {
    CanvasInput::Pointer(PointerEvent {
        id: PointerId(id),
        kind,
        phase,
        button: Button::Primary,
        pos_px,
        pressure: 0.8,
        time_s,
    })
}

/// Moves a contact in `n` even steps from `from` to `to` (world x, y on the table), each 16 ms after the last,
/// projecting with the view as it is at each step (the fold may nudge it).
fn drag(app: &mut AppState, id: u64, kind: PointerKind, from: DVec2, to: DVec2, t0: f64, n: usize) -> f64 {
    let mut t = t0;
    for i in 1..=n {
        t += 0.016;
        let w = from.lerp(to, i as f64 / n as f64);
        let p = px(app, w.x, w.y);
        app.handle(event(id, kind, Phase::Move, p, t));
    }
    t
}

fn fingerprint(app: &AppState) -> String {
    app.doc().script().to_json()
}

fn crease_ends(doc: &Document) -> Vec<[DVec2; 2]> {
    let mesh = &doc.model().mesh;
    mesh.edges()
        .filter(|(_, e)| e.kind == EdgeKind::Crease)
        .map(|(_, e)| e.ends.map(|v| mesh.vertex(v).world.truncate()))
        .collect()
}

fn same_segment(a: [DVec2; 2], b: [DVec2; 2]) -> bool {
    let eps = 1e-9;
    ((a[0] - b[0]).length() < eps && (a[1] - b[1]).length() < eps)
        || ((a[0] - b[1]).length() < eps && (a[1] - b[0]).length() < eps)
}

#[test]
fn a_pen_stroke_across_a_creased_sheet_makes_the_crease_it_previewed_snapped_to_midpoints() {
    let mut app = creased_in_half();
    // Off the sheet just below the bottom side's midpoint, and a little off the top side's midpoint.
    let start = px(&app, 0.5, 0.0) + DVec2::new(7.0, 6.0);
    app.handle(event(1, PointerKind::Pen, Phase::Down, start, 0.0));
    let mut t = 0.0;
    for i in 1..=10 {
        t += 0.016;
        let end = px(&app, 0.5, 1.0) + DVec2::new(-6.0, -5.0);
        app.handle(event(1, PointerKind::Pen, Phase::Move, start.lerp(end, f64::from(i) / 10.0), t));
    }
    let preview = app.overlays();
    let [from, to] = preview.stroke.expect("the stroke is drawn");
    assert!((from - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-12, "start snapped to the midpoint: {from}");
    assert!((to - DVec3::new(0.5, 1.0, 0.0)).length() < 1e-12, "end snapped to the midpoint: {to}");
    assert_eq!(preview.cut_preview.len(), 2, "the stroke splits both halves of the sheet");
    assert_eq!(preview.snap_markers.len(), 2);
    let previewed: Vec<[DVec2; 2]> = preview.cut_preview.iter().map(|s| s.map(|p| p.truncate())).collect();
    let before = crease_ends(app.doc());
    assert_eq!(app.doc().steps().len(), 1, "nothing applied before the lift");

    app.handle(event(1, PointerKind::Pen, Phase::Up, px(&app, 0.5, 1.0), t + 0.016));
    let last = app.doc().steps().last().and_then(|s| s.ops.last()).expect("an op");
    assert_eq!(*last, Op::crease([0.5, 0.0], [0.5, 1.0], Layers::All));
    // The old crease is split where the new one crosses it; every other crease is new.
    let on_old = |c: &[DVec2; 2]| c[0].y == 0.5 && c[1].y == 0.5;
    let made: Vec<[DVec2; 2]> = crease_ends(app.doc()).into_iter().filter(|c| !on_old(c)).collect();
    assert_eq!(made.len(), 2);
    assert_eq!(before.len(), 1);
    for seg in &previewed {
        assert!(made.iter().any(|m| same_segment(*m, *seg)), "preview {seg:?} was made: {made:?}");
    }
    assert!(app.overlays().stroke.is_none(), "the preview is gone after the lift");
    app.undo();
    assert_eq!(crease_ends(app.doc()).len(), before.len(), "one undo takes the stroke back");
}

/// Folds the creased sheet's upper half down by a finger drag from (0.5, 0.9) to (0.5, 0.1).
fn fold_down(app: &mut AppState, t0: f64) -> f64 {
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(app, 0.5, 0.9), t0));
    let t = drag(app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.1), t0, 12);
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(app, 0.5, 0.1), t + 0.016));
    t + 0.016
}

#[test]
fn a_finger_drag_of_180_degrees_folds_in_half() {
    let mut app = creased_in_half();
    let camera = app.view;
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.5, 0.9), 0.0));
    let touched = app.overlays();
    assert!(touched.highlight_face.is_some() && touched.axis.is_some() && touched.rotation_circle.is_some());
    let [a, b] = touched.axis.expect("axis");
    assert!(a.y.abs() > 0.0 && (a.y - 0.5).abs() < 1e-12 && (b.y - 0.5).abs() < 1e-12, "the crease is the axis");
    let t = drag(&mut app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.5), 0.0, 6);
    let halfway =
        app.display_model().mesh.vertices().find(|(_, v)| v.sheet == DVec2::new(0.0, 1.0)).expect("corner").1.world;
    assert!(halfway.z > 0.3, "the flap stands up during the drag: {halfway}");
    assert_eq!(app.doc().steps()[0].ops.len(), 1, "the document waits for the lift");
    let t = drag(&mut app, 1, PointerKind::Finger, DVec2::new(0.5, 0.5), DVec2::new(0.5, 0.1), t, 6);
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, 0.5, 0.1), t + 0.016));

    let step = app.doc().steps().last().expect("a step");
    assert_eq!(step.title, "Valley fold", "the fold joins and names the crease step");
    let Some(Op::Fold { at, angle, axis, .. }) = step.ops.last() else { panic!("a fold: {step:?}") };
    assert_eq!(*angle, 180.0);
    assert!(axis.is_none());
    assert!((DVec2::from(*at) - DVec2::new(0.5, 0.9)).length() < 1e-4, "{at:?}");
    let corner =
        app.doc().model().mesh.vertices().find(|(_, v)| v.sheet == DVec2::new(0.0, 1.0)).expect("corner").1.world;
    assert!(corner.length() < 1e-9, "the top left corner lies on the bottom left: {corner}");
    assert_eq!(app.view.camera.rotation, camera.camera.rotation, "the nudge is undone on lift");
    app.undo();
    assert_eq!(app.view, camera, "undo frames the whole sheet again");
    assert_eq!(app.doc().steps()[0].title, "Crease", "undo gives the step its title back");
    assert_eq!(app.doc().steps()[0].ops.len(), 1);
    app.redo();
    assert_eq!(app.doc().steps()[0].title, "Valley fold");
}

#[test]
fn a_second_finger_on_paper_pins_it_for_the_fold_and_lets_go() {
    let mut app = creased_in_half();
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.5, 0.9), 0.0));
    app.handle(event(2, PointerKind::Finger, Phase::Down, px(&app, 0.3, 0.2), 0.05));
    assert_eq!(app.overlays().pins.len(), 1, "the pin is drawn");
    let t = drag(&mut app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.1), 0.05, 12);
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, 0.5, 0.1), t + 0.016));
    let ops = &app.doc().steps().last().expect("step").ops;
    let names: Vec<&str> = ops.iter().map(|o| o.name()).collect();
    assert_eq!(names, ["crease", "pin", "fold", "unpin"], "the hold is recorded around the fold");
    assert!(app.doc().model().pins.is_empty(), "the pin lasted only as long as the finger");
    assert_eq!(app.overlays().pins.len(), 1, "the finger still holds");
    app.handle(event(2, PointerKind::Finger, Phase::Up, px(&app, 0.3, 0.2), t + 0.1));
    assert!(app.overlays().pins.is_empty());
    app.undo();
    assert_eq!(app.doc().steps()[0].ops.len(), 1, "one undo takes pin, fold and unpin back");
}

#[test]
fn a_pin_on_the_flap_holds_it_and_the_fold_changes_nothing() {
    let mut app = creased_in_half();
    let before = fingerprint(&app);
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.5, 0.9), 0.0));
    app.handle(event(2, PointerKind::Finger, Phase::Down, px(&app, 0.2, 0.8), 0.05));
    let t = drag(&mut app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.1), 0.05, 12);
    assert!(app.message.is_some(), "the user is told the pin holds");
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, 0.5, 0.1), t + 0.016));
    assert_eq!(fingerprint(&app), before);
}

#[test]
fn with_pins_staying_a_second_finger_leaves_a_pin() {
    let mut app = creased_in_half();
    app.settings.pins_stay = true;
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.5, 0.9), 0.0));
    app.handle(event(2, PointerKind::Finger, Phase::Down, px(&app, 0.3, 0.2), 0.05));
    app.handle(event(2, PointerKind::Finger, Phase::Up, px(&app, 0.3, 0.2), 0.1));
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, 0.5, 0.9), 0.2));
    assert_eq!(app.doc().model().pins.len(), 1);
    assert_eq!(app.doc().steps().last().map(|s| s.title.as_str()), Some("Pin"));
}

#[test]
fn two_fingers_on_the_table_move_the_camera_and_change_nothing_in_the_document() {
    let mut app = creased_in_half();
    let before = fingerprint(&app);
    let camera = app.view;
    // The sheet fills the free part but for a margin: these are on the table, right of the sheet.
    let (a, b) = (DVec2::new(985.0, 300.0), DVec2::new(992.0, 350.0));
    assert!(crate::view::cast(&app.doc().model().mesh, &app.view, a).is_some_and(|h| h.face.is_none()));
    app.handle(event(1, PointerKind::Finger, Phase::Down, a, 0.0));
    app.handle(event(2, PointerKind::Finger, Phase::Down, b, 0.02));
    for i in 1..=8 {
        let t = 0.02 + 0.016 * f64::from(i);
        app.handle(event(1, PointerKind::Finger, Phase::Move, a - DVec2::new(1.0, 8.0) * f64::from(i), t));
        app.handle(event(2, PointerKind::Finger, Phase::Move, b + DVec2::new(0.0, 10.0) * f64::from(i), t));
    }
    app.handle(event(1, PointerKind::Finger, Phase::Up, a, 0.3));
    app.handle(event(2, PointerKind::Finger, Phase::Up, b, 0.31));
    assert_ne!(app.view, camera, "the view moved");
    assert!(app.view.camera.zoom > camera.camera.zoom, "spreading the fingers zooms in");
    assert_eq!(fingerprint(&app), before);
    assert!(!app.can_undo());
}

/// The middle of the free part of the window and its width, in pixels.
fn free_centre_and_width() -> (DVec2, f64) {
    let [lo, hi] = free();
    ((lo + hi) / 2.0, hi.x - lo.x)
}

#[test]
fn after_a_fold_the_model_stays_framed_until_the_user_moves_the_camera() {
    let mut app = creased_in_half();
    let (centre, width) = free_centre_and_width();
    let sheet_width = px(&app, 1.0, 0.25).x - px(&app, 0.0, 0.25).x;
    fold_down(&mut app, 0.0);
    // The folded half (y from 0 to 0.5) sits in the middle of the canvas (not in its lower half, where the sheet's
    // framing left it), as wide as the canvas but for a margin.
    let middle = px(&app, 0.5, 0.25);
    assert!((middle - centre).length() < 1.0, "the half's middle {middle} at the canvas's {centre}");
    let half_width = px(&app, 1.0, 0.25).x - px(&app, 0.0, 0.25).x;
    assert!(half_width > 0.85 * width && half_width < width, "{half_width} px (the sheet {sheet_width}, free {width})");
    // Two fingers on the table move the camera: the next fold keeps that view.
    let (a, b) = (DVec2::new(985.0, 700.0), DVec2::new(992.0, 750.0));
    app.handle(event(1, PointerKind::Finger, Phase::Down, a, 1.0));
    app.handle(event(2, PointerKind::Finger, Phase::Down, b, 1.02));
    for i in 1..=8 {
        let t = 1.02 + 0.016 * f64::from(i);
        app.handle(event(1, PointerKind::Finger, Phase::Move, a - DVec2::new(4.0, 0.0) * f64::from(i), t));
        app.handle(event(2, PointerKind::Finger, Phase::Move, b - DVec2::new(4.0, 0.0) * f64::from(i), t));
    }
    app.handle(event(1, PointerKind::Finger, Phase::Up, a, 1.3));
    app.handle(event(2, PointerKind::Finger, Phase::Up, b, 1.31));
    assert!(app.auto_frame.is_none(), "a camera move ends the framing");
    let moved = app.view;
    app.undo();
    assert_eq!(app.view, moved, "undo keeps the view the user chose");
    // A view button frames the model again, and the framing holds after the next change.
    app.frame(crate::camera_control::NamedView::Top);
    fold_down(&mut app, 2.0);
    assert!((px(&app, 0.5, 0.25) - centre).length() < 1.0, "framed again after the view button");
}

/// Runs `setup`, cancels contact 1 (and 2), and checks the document, the preview and the view are as before.
fn cancel_changes_nothing(name: &str, setup: impl FnOnce(&mut AppState) -> f64) {
    let mut app = creased_in_half();
    let (before, camera) = (fingerprint(&app), app.view);
    let t = setup(&mut app);
    app.handle(event(1, PointerKind::Finger, Phase::Cancel, DVec2::ZERO, t + 0.01));
    app.handle(event(1, PointerKind::Pen, Phase::Cancel, DVec2::ZERO, t + 0.01));
    app.handle(event(2, PointerKind::Finger, Phase::Cancel, DVec2::ZERO, t + 0.02));
    assert_eq!(fingerprint(&app), before, "{name}: document");
    let o = app.overlays();
    assert!(o.stroke.is_none() && o.cut_preview.is_empty() && o.axis.is_none() && o.pins.is_empty(), "{name}: {o:?}");
    assert_eq!(app.view, camera, "{name}: view");
    assert!(!app.busy(), "{name}: nothing is down");
    assert!(!app.can_undo(), "{name}: no undo step");
    // And the app still works afterwards.
    fold_down(&mut app, t + 1.0);
    assert_eq!(app.doc().steps()[0].ops.len(), 2, "{name}: a fold after the cancel");
}

#[test]
fn cancel_in_every_state_changes_nothing() {
    cancel_changes_nothing("idle", |_| 0.0);
    cancel_changes_nothing("drawing a crease", |app| {
        // The pointer id of the pen is 1 too; the second cancel above takes it.
        app.handle(event(1, PointerKind::Pen, Phase::Down, px(app, 0.1, 0.1), 0.0));
        drag(app, 1, PointerKind::Pen, DVec2::new(0.1, 0.1), DVec2::new(0.9, 0.8), 0.0, 5)
    });
    cancel_changes_nothing("fold pressed", |app| {
        app.handle(event(1, PointerKind::Finger, Phase::Down, px(app, 0.5, 0.9), 0.0));
        0.0
    });
    cancel_changes_nothing("fold turning, view nudged", |app| {
        app.handle(event(1, PointerKind::Finger, Phase::Down, px(app, 0.5, 0.9), 0.0));
        drag(app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.2), 0.0, 6)
    });
    cancel_changes_nothing("fold turning with a pin", |app| {
        app.handle(event(1, PointerKind::Finger, Phase::Down, px(app, 0.5, 0.9), 0.0));
        app.handle(event(2, PointerKind::Finger, Phase::Down, px(app, 0.3, 0.2), 0.01));
        drag(app, 1, PointerKind::Finger, DVec2::new(0.5, 0.9), DVec2::new(0.5, 0.2), 0.01, 6)
    });
    cancel_changes_nothing("two-finger camera", |app| {
        app.handle(event(1, PointerKind::Finger, Phase::Down, DVec2::new(985.0, 300.0), 0.0));
        app.handle(event(2, PointerKind::Finger, Phase::Down, DVec2::new(992.0, 350.0), 0.01));
        app.handle(event(2, PointerKind::Finger, Phase::Move, DVec2::new(990.0, 450.0), 0.03));
        0.03
    });
}

#[test]
fn a_tap_on_another_crease_of_the_selected_face_makes_it_the_axis() {
    let doc = script(
        r#"{ "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
           { "op": "crease", "from": [0.5, 0.0], "to": [0.5, 1.0] }"#,
    );
    let mut app = AppState::new(doc, VIEWPORT, free());
    // Select the top right quarter by a tap; its automatic axis is one of its two creases.
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.8, 0.7), 0.0));
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, 0.8, 0.7), 0.05));
    let [a, b] = app.overlays().axis.expect("a selected axis");
    let vertical_axis = (a.x - 0.5).abs() < 1e-9 && (b.x - 0.5).abs() < 1e-9;
    // Tap just beside the other crease.
    let other = if vertical_axis {
        px(&app, 0.75, 0.5) + DVec2::new(0.0, -5.0)
    } else {
        px(&app, 0.5, 0.75) + DVec2::new(5.0, 0.0)
    };
    app.handle(event(1, PointerKind::Finger, Phase::Down, other, 1.0));
    app.handle(event(1, PointerKind::Finger, Phase::Up, other, 1.05));
    let [c, d] = app.overlays().axis.expect("still selected");
    let now_vertical = (c.x - 0.5).abs() < 1e-9 && (d.x - 0.5).abs() < 1e-9;
    assert_ne!(vertical_axis, now_vertical, "the tapped crease is the axis now");
    // Fold the quarter over it: about x = 0.5 it lands on the left; about y = 0.5 it lands below.
    let target = if now_vertical { DVec2::new(0.2, 0.7) } else { DVec2::new(0.8, 0.3) };
    app.handle(event(1, PointerKind::Finger, Phase::Down, px(&app, 0.8, 0.7), 2.0));
    let t = drag(&mut app, 1, PointerKind::Finger, DVec2::new(0.8, 0.7), target, 2.0, 10);
    app.handle(event(1, PointerKind::Finger, Phase::Up, px(&app, target.x, target.y), t + 0.016));
    match app.doc().steps().last().and_then(|s| s.ops.last()) {
        Some(Op::Fold { axis: Some(axis), angle, .. }) => {
            assert_eq!(*angle, 180.0);
            let along_x = (axis[0][0] - axis[1][0]).abs() < 1e-9;
            assert_eq!(along_x, now_vertical);
        }
        other => panic!("expected a fold about the named axis, got {other:?}: {:?}", app.message),
    }
}

/// The bird base sample's sheet (its planned creases, no steps) in the app.
fn bird_base_sheet() -> AppState {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/collapse-bird-base.json"))
            .expect("sample");
    let mut script = Script::parse(&text).expect("parses");
    script.steps.clear();
    AppState::new(Document::from_script(&script).expect("replays"), VIEWPORT, free())
}

#[test]
fn the_fold_slider_collapses_live_and_lets_go_as_one_undo_step() {
    use crate::ui::{UiCommand, apply};
    let mut app = bird_base_sheet();
    assert!(app.has_planned_creases());
    assert!(!app.can_undo());
    // A drag from 0 to 100 % in steps: the model follows live, the history waits for the release.
    let mut lifted = 0.0f64;
    for p in [10.0, 30.0, 50.0, 70.0, 90.0, 100.0] {
        apply(&mut app, UiCommand::CollapseTo(p));
        assert!(app.doc().in_transaction());
        let z = app.doc().model().mesh.vertices().map(|(_, v)| v.world.z.abs()).fold(0.0, f64::max);
        if p < 100.0 {
            assert!(z > 0.0, "the paper is off the table at {p} %");
        }
        lifted = lifted.max(z);
    }
    assert!(lifted > 0.05);
    apply(&mut app, UiCommand::CollapseRelease);
    assert!(!app.doc().in_transaction());
    assert_eq!(app.doc().steps().len(), 1, "one step");
    assert_eq!(app.doc().steps()[0].ops, vec![Op::Collapse { percent: 100.0, state: 0 }]);
    let mesh = &app.doc().model().mesh;
    assert!(mesh.vertices().all(|(_, v)| v.world.z.abs() < 1e-9), "flat at 100 %");
    assert!(app.collapse.states.is_some_and(|n| n >= 1));
    app.undo();
    assert!(app.doc().steps().is_empty(), "one undo takes the whole drag back");
    assert!(app.doc().model().mesh.vertices().all(|(_, v)| (v.world - v.sheet.extend(0.0)).length() < 1e-12));
}

/// A pen tap (down and up in one place): at the world point (x, y) of the table, nudged by `nudge` pixels.
fn pen_tap(app: &mut AppState, x: f64, y: f64, nudge: DVec2, time_s: f64) {
    let at = px(app, x, y) + nudge;
    app.handle(event(7, PointerKind::Pen, Phase::Down, at, time_s));
    app.handle(event(7, PointerKind::Pen, Phase::Up, at, time_s + 0.05));
}

/// Whether a crease of the model runs along the line through `a` in direction `dir` (world, top view).
fn crease_along(doc: &Document, a: DVec2, dir: DVec2) -> bool {
    let dir = dir.normalize();
    crease_ends(doc).iter().any(|ends| ends.iter().all(|&p| (p - a).perp_dot(dir).abs() < 1e-9))
}

#[test]
fn the_axiom_tool_shows_both_solutions_of_axiom_5_and_creases_the_one_tapped() {
    let mut app = creased_in_half();
    app.settings.active = crate::tools::ToolKind::Axiom;
    app.settings.axiom = 5;
    // p1 and p2: taps near the two bottom corners snap to them; l1: a tap on the crease y = 0.5.
    pen_tap(&mut app, 0.0, 0.0, DVec2::new(6.0, 5.0), 0.0);
    pen_tap(&mut app, 1.0, 0.0, DVec2::new(-5.0, 6.0), 1.0);
    assert_eq!(app.overlays().snap_markers.len(), 2, "both points are marked");
    assert_eq!(app.doc().steps().len(), 1, "nothing is made while picking");
    pen_tap(&mut app, 0.75, 0.5, DVec2::new(0.0, 4.0), 2.0);
    // (1, 0) swung about (0, 0) lands on y = 0.5 at 30° or 150°: the folds at 15° and 75°, both across the paper.
    let shown = app.overlays().cut_preview;
    let at = |deg: f64| DVec2::new(deg.to_radians().cos(), deg.to_radians().sin());
    let on = |seg: &[DVec3; 2], deg: f64| seg.iter().all(|p| p.truncate().perp_dot(at(deg)).abs() < 1e-9);
    assert!(shown.iter().any(|s| on(s, 15.0)) && shown.iter().any(|s| on(s, 75.0)), "both shown: {shown:?}");
    assert!(shown.iter().all(|s| on(s, 15.0) || on(s, 75.0)));
    // Tap the 75° line.
    let on_75 = at(75.0) * 0.9;
    pen_tap(&mut app, on_75.x, on_75.y, DVec2::ZERO, 3.0);
    let last = app.doc().steps().last().and_then(|s| s.ops.last()).expect("an op").clone();
    let expected = Op::axiom_crease(5, vec![[0.0, 0.0], [1.0, 0.0]], vec![[[0.0, 0.5], [1.0, 0.5]]], 1, Layers::All);
    match (&last, &expected) {
        (Op::Crease { axiom, points, lines, solution, .. }, Op::Crease { lines: want_lines, .. }) => {
            assert_eq!((*axiom, *solution), (Some(5), Some(1)));
            assert_eq!(points, &[[0.0, 0.0], [1.0, 0.0]]);
            let same = |a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]| a == b || [a[1], a[0]] == *b;
            assert!(same(&lines[0], &want_lines[0]), "the tapped crease: {lines:?}");
        }
        _ => panic!("expected an axiom crease, got {last:?}"),
    }
    assert!(crease_along(app.doc(), DVec2::ZERO, at(75.0)), "the crease landed on the 75° line");
    assert!(!crease_along(app.doc(), DVec2::ZERO, at(15.0)), "and not on the other");
    assert!(app.overlays().cut_preview.is_empty(), "the choice is cleared");
    assert!(app.doc().script().to_json().contains("\"axiom\": 5"), "{}", app.doc().script().to_json());
}

#[test]
fn the_axiom_tool_says_when_there_is_no_solution_and_starts_over() {
    let mut app = creased_in_half();
    app.settings.active = crate::tools::ToolKind::Axiom;
    app.settings.axiom = 2;
    pen_tap(&mut app, 0.0, 0.0, DVec2::new(4.0, 4.0), 0.0);
    pen_tap(&mut app, 0.0, 0.0, DVec2::new(-3.0, 5.0), 1.0);
    let said = app.message.as_ref().map(|m| m.text.clone()).unwrap_or_default();
    assert!(said.contains("axiom 2 has infinitely many solutions"), "{said}");
    assert_eq!(app.doc().steps().len(), 1, "nothing made");
    // Starting over: two new taps give the perpendicular bisector x = 0.5, and a tap on it creases it.
    pen_tap(&mut app, 0.0, 1.0, DVec2::ZERO, 2.0);
    pen_tap(&mut app, 1.0, 1.0, DVec2::ZERO, 3.0);
    pen_tap(&mut app, 0.5, 0.8, DVec2::ZERO, 4.0);
    assert!(crease_along(app.doc(), DVec2::new(0.5, 0.0), DVec2::Y), "{:?}", app.message);
}

/// The preliminary-base sample's first `steps` steps, in the app.
fn preliminary_after(steps: usize) -> (AppState, Script) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/preliminary-base.json"))
        .expect("sample");
    let full = Script::parse(&text).expect("parses");
    let mut script = full.clone();
    script.steps.truncate(steps);
    (AppState::new(Document::from_script(&script).expect("replays"), VIEWPORT, free()), full)
}

/// A stroke by `kind` from world (x, y) `a` to `b` on the table.
fn stroke(app: &mut AppState, id: u64, kind: PointerKind, a: DVec2, b: DVec2, t0: f64) -> f64 {
    app.handle(event(id, kind, Phase::Down, px(app, a.x, a.y), t0));
    let t = drag(app, id, kind, a, b, t0, 10);
    app.handle(event(id, kind, Phase::Up, px(app, b.x, b.y), t + 0.016));
    t + 0.016
}

fn said(app: &AppState) -> String {
    app.message.as_ref().map(|m| m.text.clone()).unwrap_or_default()
}

#[test]
fn a_named_valley_is_a_line_then_a_touch_on_the_flap_and_one_undo_step() {
    use crate::tools::{NamedKind, ToolKind};
    let (mut app, _) = preliminary_after(0);
    app.settings.active = ToolKind::Named;
    app.settings.named = NamedKind::Valley;
    // A finger draws the line (there is none yet): across the sheet at y = 0.5, beyond both edges.
    let t = stroke(&mut app, 1, PointerKind::Finger, DVec2::new(-0.1, 0.5), DVec2::new(1.1, 0.5), 0.0);
    assert!(app.doc().steps().is_empty(), "the line alone makes nothing");
    assert!(said(&app).contains("touch the flap"), "{}", said(&app));
    // The touch on the upper half shows the fold made before the finger lifts...
    let at = px(&app, 0.5, 0.8);
    app.handle(event(2, PointerKind::Finger, Phase::Down, at, t + 0.5));
    let shown = app.display_model().into_owned();
    assert!(shown.mesh.vertices().all(|(_, v)| v.world.y <= 0.5 + 1e-9), "the preview shows the half folded down");
    let marked = &app.overlays().snap_markers;
    assert!(
        marked.len() == 1 && (marked[0].truncate() - DVec2::new(0.5, 0.8)).length() < 1e-6,
        "the finger's point is drawn where it touched: {marked:?}"
    );
    assert!(app.doc().steps().is_empty(), "still nothing made");
    // ...and the lift makes it: one step, one op, version 2, the paper as previewed.
    app.handle(event(2, PointerKind::Finger, Phase::Up, at, t + 0.55));
    assert_eq!(app.doc().steps().len(), 1, "{}", said(&app));
    match app.doc().steps()[0].ops.as_slice() {
        [Op::Valley { from, to, at, .. }] => {
            assert!((from[1] - 0.5).abs() < 1e-9 && (to[1] - 0.5).abs() < 1e-9, "the line y = 0.5: {from:?} {to:?}");
            assert!((at[1] - 0.8).abs() < 1e-6, "the flap touched: {at:?}");
        }
        other => panic!("expected one valley, got {other:?}"),
    }
    assert_eq!(app.doc().script().version, 2);
    assert!(app.play_last_step, "the fold made plays itself on the canvas");
    let mesh = &app.doc().model().mesh;
    assert!(mesh.vertices().all(|(_, v)| v.world.y <= 0.5 + 1e-9 && v.world.z.abs() < 1e-6), "folded flat in half");
    app.undo();
    assert!(app.doc().steps().is_empty(), "one undo takes it back");
}

#[test]
fn a_named_squash_on_the_preliminary_flap_makes_what_the_script_makes() {
    use crate::tools::{NamedKind, ToolKind};
    let (mut app, full) = preliminary_after(2);
    app.settings.active = ToolKind::Named;
    app.settings.named = NamedKind::Squash;
    // The pen draws the spine's ray (from the centre toward the corner), a finger touches the flap.
    let t = stroke(&mut app, 1, PointerKind::Pen, DVec2::new(0.5, 0.5), DVec2::new(1.0, 0.0), 0.0);
    let at = px(&app, 0.45, 0.2);
    app.handle(event(2, PointerKind::Finger, Phase::Down, at, t + 0.5));
    app.handle(event(2, PointerKind::Finger, Phase::Up, at, t + 0.55));
    assert_eq!(app.doc().steps().len(), 3, "{}", said(&app));
    assert!(matches!(app.doc().steps()[2].ops.as_slice(), [Op::Squash { .. }]));
    let mut three = full.clone();
    three.steps.truncate(3);
    let want = Document::from_script(&three).expect("replays");
    let (got, want) = (&app.doc().model().mesh, &want.model().mesh);
    assert_eq!(got.faces().count(), want.faces().count());
    let far = got.vertices().map(|(_, v)| {
        want.vertices()
            .map(|(_, w)| (w.sheet - v.sheet).length() + (w.world - v.world).length())
            .fold(f64::MAX, f64::min)
    });
    assert!(far.fold(0.0, f64::max) < 1e-6, "the squash the script makes");
}

/// The first `steps` steps of a sample script, as a document.
fn sample_after(name: &str, steps: usize) -> Document {
    let path = format!("{}/../assets/scripts/{name}", env!("CARGO_MANIFEST_DIR"));
    let mut script = Script::parse(&std::fs::read_to_string(&path).expect("sample")).expect("parses");
    script.steps.truncate(steps);
    Document::from_script(&script).expect("replays")
}

/// How far apart two meshes' paper lies: for each vertex of `got`, the nearest of `want` in sheet and world.
fn paper_distance(got: &kamiori_core::Mesh, want: &kamiori_core::Mesh) -> f64 {
    got.vertices()
        .map(|(_, v)| {
            want.vertices()
                .map(|(_, w)| (w.sheet - v.sheet).length() + (w.world - v.world).length())
                .fold(f64::MAX, f64::min)
        })
        .fold(0.0, f64::max)
}

#[test]
fn every_named_fold_of_the_palette_made_by_pen_and_finger_is_the_fold_its_script_op_makes() {
    use crate::tools::{NamedKind, ToolKind};
    let plain = || sample_after("kite.json", 0);
    // A plain square folded in half along from -> to, the part on `at`'s side over.
    let in_half = |from: [f64; 2], to: [f64; 2], at: [f64; 2]| {
        let mut doc = plain();
        doc.begin_step("Fold in half");
        doc.apply(Op::Valley { from, to, at, layers: kamiori_core::FlapLayers::ALL }).expect("in half");
        doc
    };
    let diagonal = || in_half([0.0, 0.0], [1.0, 1.0], [0.2, 0.8]);
    let halved = || in_half([0.0, 0.5], [1.0, 0.5], [0.5, 0.8]);
    // (what, the paper before, the palette's fold, the pen's line from -> to, the finger's touch)
    type Case = (&'static str, Document, NamedKind, [f64; 2], [f64; 2], [f64; 2]);
    let cases: Vec<Case> = vec![
        ("mountain", plain(), NamedKind::Mountain, [0.0, 0.5], [1.0, 0.5], [0.5, 0.8]),
        (
            "inside reverse",
            sample_after("kite-reverse-folds.json", 3),
            NamedKind::ReverseInside,
            [0.35, 0.25],
            [0.25, 0.45],
            [0.1, 0.1],
        ),
        (
            "outside reverse",
            sample_after("kite-reverse-folds.json", 4),
            NamedKind::ReverseOutside,
            [0.9, 0.8],
            [0.8, 1.0],
            [0.97, 0.97],
        ),
        (
            "petal",
            sample_after("bird-base.json", 6),
            NamedKind::Petal,
            [0.792893218813, 0.5],
            [0.5, 0.207106781187],
            [0.9, 0.1],
        ),
        (
            "open sink",
            sample_after("preliminary-base.json", 5),
            NamedKind::SinkOpen,
            [0.5, 0.3],
            [0.3, 0.5],
            [0.45, 0.45],
        ),
        (
            "closed sink",
            sample_after("preliminary-base.json", 5),
            NamedKind::SinkClosed,
            [0.5, 0.3],
            [0.3, 0.5],
            [0.45, 0.45],
        ),
        ("rabbit ear", diagonal(), NamedKind::RabbitEar, [1.0, 0.0], [1.0, 1.0], [0.7, 0.3]),
        ("pleat", plain(), NamedKind::Pleat, [0.0, 0.5], [1.0, 0.5], [0.5, 0.8]),
        ("crimp", halved(), NamedKind::Crimp, [0.6, 0.0], [0.6, 0.5], [0.9, 0.25]),
    ];
    for (what, before, kind, from, to, at) in cases {
        let width = 0.1;
        let mut want = before.clone();
        want.begin_step(kind.title());
        want.apply(kind.op(from, to, at, width)).unwrap_or_else(|e| panic!("{what}: the script op: {e}"));
        let steps = before.steps().len();
        let mut app = AppState::new(before, VIEWPORT, free());
        app.settings.active = ToolKind::Named;
        app.settings.named = kind;
        app.settings.pleat_width = width;
        let t = stroke(&mut app, 1, PointerKind::Pen, DVec2::from(from), DVec2::from(to), 0.0);
        let touch = px(&app, at[0], at[1]);
        app.handle(event(2, PointerKind::Finger, Phase::Down, touch, t + 0.5));
        app.handle(event(2, PointerKind::Finger, Phase::Up, touch, t + 0.55));
        assert_eq!(app.doc().steps().len(), steps + 1, "{what}: one step made: {}", said(&app));
        let made = &app.doc().steps()[steps].ops;
        assert_eq!(made.len(), 1, "{what}: one op");
        assert_eq!(std::mem::discriminant(&made[0]), std::mem::discriminant(&kind.op(from, to, at, width)), "{what}");
        let far = paper_distance(&app.doc().model().mesh, &want.model().mesh);
        assert!(far < 1e-6, "{what}: the paper as the script op leaves it ({far} off)");
        app.undo();
        assert_eq!(app.doc().steps().len(), steps, "{what}: one undo takes it back");
    }
}

#[test]
fn a_named_fold_the_paper_refuses_says_why_keeps_the_line_and_changes_nothing() {
    use crate::tools::{NamedKind, ToolKind};
    let (mut app, _) = preliminary_after(0);
    app.settings.active = ToolKind::Named;
    app.settings.named = NamedKind::Squash;
    let before = fingerprint(&app);
    let t = stroke(&mut app, 1, PointerKind::Pen, DVec2::new(0.5, 0.5), DVec2::new(1.0, 0.0), 0.0);
    let at = px(&app, 0.45, 0.2);
    app.handle(event(2, PointerKind::Finger, Phase::Down, at, t + 0.5));
    app.handle(event(2, PointerKind::Finger, Phase::Up, at, t + 0.55));
    assert_eq!(fingerprint(&app), before, "nothing made");
    let text = said(&app);
    assert!(text.starts_with("Squash: ") && text.contains("Touch another flap"), "{text}");
    assert!(app.overlays().stroke.is_some(), "the line stays");
    // With the line kept, the palette's valley takes the next touch.
    app.settings.named = NamedKind::Valley;
    app.handle(event(3, PointerKind::Finger, Phase::Down, at, t + 1.0));
    app.handle(event(3, PointerKind::Finger, Phase::Up, at, t + 1.05));
    assert!(matches!(app.doc().steps().last().map(|s| s.ops.as_slice()), Some([Op::Valley { .. }])), "{}", said(&app));
}
