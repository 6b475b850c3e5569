//! Every way an op or a script can be refused: a clear error naming step and op, and nothing changed.

mod common;

use common::*;
use kamiori_core::{Document, Layers, Op, OpError, PaperSpec, Script, ScriptError};

/// Applies `op` to a document made by `setup` and checks it fails with a message containing `expected`,
/// leaving the model and the history exactly as they were.
fn refused(setup: &[Op], op: Op, expected: &str) {
    let mut doc = square_with(setup);
    let before = (doc.model().mesh.world_positions(), doc.model().mesh.face_count(), doc.script().clone());
    let err = doc.apply(op).expect_err("the op must be refused");
    assert!(err.to_string().contains(expected), "`{err}` should mention `{expected}`");
    assert_eq!(before, (doc.model().mesh.world_positions(), doc.model().mesh.face_count(), doc.script().clone()));
}

#[test]
fn a_stroke_of_zero_length_is_refused() {
    refused(&[], crease([0.5, 0.5], [0.5, 0.5]), "zero length");
}

#[test]
fn a_stroke_that_crosses_no_paper_is_refused() {
    refused(&[], crease([2.0, 2.0], [3.0, 2.5]), "crosses no paper");
}

#[test]
fn a_stroke_with_nan_is_refused() {
    refused(&[], crease([f64::NAN, 0.0], [1.0, 1.0]), "finite");
}

#[test]
fn a_fold_with_nothing_under_the_touch_is_refused() {
    refused(&[crease([0.0, 0.5], [1.0, 0.5])], fold([1.5, 1.5], 90.0), "no paper under");
}

#[test]
fn a_fold_of_an_uncreased_face_is_refused() {
    refused(&[], fold([0.5, 0.5], 90.0), "no crease");
}

#[test]
fn a_fold_about_a_crease_that_does_not_divide_the_paper_is_refused() {
    // A crease in one half only (the second stroke ends on the first crease): folding the corner about it would
    // tear the sheet along the rest of the line.
    let setup = [crease([0.0, 0.5], [1.0, 0.5]), crease([0.5, 0.5], [0.5, 1.0])];
    let axis = Some([[0.5, 0.0], [0.5, 1.0]]);
    refused(&setup, Op::Fold { at: [0.9, 0.9], angle: 90.0, axis, layers: Layers::Top, unfold: false }, "tear");
}

#[test]
fn a_fold_that_would_move_pinned_paper_is_refused() {
    refused(&[crease([0.0, 0.5], [1.0, 0.5]), Op::Pin { at: [0.5, 0.9] }], fold([0.5, 0.8], 90.0), "pinned");
}

#[test]
fn a_named_axis_that_is_no_crease_is_refused() {
    let axis = Some([[0.0, 0.2], [1.0, 0.2]]);
    refused(
        &[crease([0.0, 0.5], [1.0, 0.5])],
        Op::Fold { at: [0.5, 0.9], angle: 90.0, axis, layers: Layers::Top, unfold: false },
        "named axis",
    );
}

#[test]
fn an_infinite_angle_is_refused() {
    refused(&[crease([0.0, 0.5], [1.0, 0.5])], fold([0.5, 0.9], f64::INFINITY), "finite");
}

#[test]
fn unpinning_where_there_is_no_pin_is_refused() {
    refused(&[Op::Pin { at: [0.2, 0.2] }], Op::Unpin { at: [0.8, 0.8] }, "no pin");
}

#[test]
fn pinning_or_dragging_off_the_paper_is_refused() {
    refused(&[], Op::Pin { at: [-1.0, 0.5] }, "no paper under");
    refused(&[], Op::Drag { at: [-1.0, 0.5], to: [0.0, 0.0, 1.0] }, "no paper under");
}

/// Parses and replays a script, returning the error's message.
fn script_error(text: &str) -> String {
    match Script::parse(text) {
        Err(e) => e.to_string(),
        Ok(script) => Document::from_script(&script).err().map(|e| e.to_string()).expect("the script must be refused"),
    }
}

fn with_ops(ops: &str) -> String {
    format!(
        r#"{{ "format": "kamiori-script", "version": 1, "steps": [ {{ "title": "a", "ops": [] }}, {{ "title": "b", "ops": [ {ops} ] }} ] }}"#
    )
}

#[test]
fn bad_scripts_say_what_and_where() {
    let cases = [
        ("{ not json", "not JSON"),
        (r#"{ "format": "other", "version": 1, "steps": [] }"#, "kamiori-script"),
        (r#"{ "format": "kamiori-script", "version": 3, "steps": [] }"#, "version 3"),
        (r#"{ "format": "kamiori-script", "version": 1 }"#, "missing `steps`"),
        (r#"{ "format": "kamiori-script", "version": 1, "steps": [], "colour": 1 }"#, "unknown key `colour`"),
        (
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "rect", "size": 2 }, "steps": [] }"#,
            "[width, height]",
        ),
        (
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square", "size": -1 }, "steps": [] }"#,
            "positive",
        ),
        (r#"{ "format": "kamiori-script", "version": 1, "paper": { "front": "red" }, "steps": [] }"#, "#rrggbb"),
        (r#"{ "format": "kamiori-script", "version": 1, "solver": "magic", "steps": [] }"#, "solver"),
        (&with_ops(r#"{ "op": "folt", "at": [0, 0], "angle": 1 }"#), "step 2 op 1"),
        (&with_ops(r#"{ "op": "fold", "at": [0.5, 0.5] }"#), "missing field `angle`"),
        (&with_ops(r#"{ "op": "crease", "from": [0, 0], "to": [1, 1], "colour": 3 }"#), "unknown field `colour`"),
        (
            &with_ops(
                r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }, { "op": "fold", "at": [5, 5], "angle": 90 }"#,
            ),
            "step 2 op 2 (fold): there is no paper",
        ),
    ];
    for (text, expected) in cases {
        let message = script_error(text);
        assert!(message.contains(expected), "`{message}` should contain `{expected}`");
        assert!(!message.contains('\n'), "one line: {message}");
    }
}

#[test]
fn a_failed_replay_reports_the_op_error() {
    let err = Document::from_script(
        &Script::parse(&with_ops(r#"{ "op": "fold", "at": [0.5, 0.5], "angle": 90 }"#)).expect("parses"),
    )
    .expect_err("no crease");
    assert!(matches!(err, ScriptError::Failed { step: 2, op: 1, source: OpError::Fold(_), .. }));
}

#[test]
fn an_unknown_paper_shape_is_refused() {
    let message =
        script_error(r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "circle" }, "steps": [] }"#);
    assert!(message.contains("circle"), "{message}");
    assert!(Document::new(PaperSpec::default()).is_ok());
}

#[test]
fn a_diverging_solver_is_rolled_back_and_reported() {
    let mut doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), crease([0.5, 0.0], [0.5, 1.0])]);
    doc.set_solver(kamiori_core::SolverMode::Furuta2006);
    let mut params = *doc.params();
    params.furuta.k = 40.0; // explicit Euler with Δt = 1 cannot hold springs this stiff
    params.furuta.damping = 0.0;
    doc.set_params(params);
    let before = doc.model().mesh.world_positions();
    let err = doc.apply(fold([0.25, 0.9], 90.0)).expect_err("must diverge");
    assert!(err.to_string().contains("diverged"), "{err}");
    assert_eq!(doc.model().mesh.world_positions(), before);
}

#[test]
fn a_crease_pattern_whose_creases_leave_a_sliver_outside_the_border_opens_without_it() {
    // Found by the `opx` fuzzer (kept as its regression seed): a crease ends 4e-8 outside the border near a
    // corner, and its piece there (within the weld distance, so kept) closed a sliver face outside the border:
    // the sheet had a border edge with faces on both sides. The sliver is dropped, and said so.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../fuzz/regressions/opx/border-edge-with-two-faces.opx");
    let text = std::fs::read_to_string(path).expect("the regression seed");
    let (doc, notes) = kamiori_core::io::read_document_with_notes(&text).expect("opens");
    let mesh = &doc.model().mesh;
    mesh.validate().expect("a sheet that holds together");
    let area: f64 = mesh.face_ids().map(|f| mesh.face_area(f)).sum();
    let outline = kamiori_core::geometry::signed_area(mesh.outline());
    assert!((area - outline).abs() <= 1e-9 * outline, "the faces cover the outline and no more: {area} vs {outline}");
    assert!(notes.iter().any(|n| n.contains("outside the sheet")), "the note says what was left out: {notes:?}");
}
