//! Named folds played as motion (`named::fold_frames`): every frame keeps each face an isometry of its sheet
//! shape and no two faces cross each other.

mod common;

use common::replay;
use kamiori_core::named::fold_frames;
use kamiori_core::{Document, Op, crosses};

/// A version-2 script of one step of these ops.
fn script(ops: &str) -> String {
    format!(
        r#"{{ "format": "kamiori-script", "version": 2, "paper": {{ "shape": "square" }}, "steps": [ {{ "title": "s", "ops": [ {ops} ] }} ] }}"#
    )
}

/// Plays the last op of `doc`'s last step as motion and checks every frame.
fn check_motion(mut doc: Document, op: Op, what: &str) {
    let before = doc.model().mesh.clone();
    doc.begin_step(what);
    doc.apply(op).expect(what);
    let after = doc.model().mesh.clone();
    let frames = fold_frames(&before, &after, 12).expect("a path between two flat states");
    assert_eq!(frames.len(), 12);
    let size = after.size();
    let mut lifted = false;
    for (k, frame) in frames.iter().enumerate() {
        let mut mesh = after.clone();
        mesh.set_world_positions(frame);
        let rigid = mesh.rigidity_error();
        assert!(rigid < 1e-6 * size, "{what}, frame {k}: faces rigid ({rigid})");
        lifted |= frame.iter().any(|p| p.z.abs() > 0.05 * size);
        let faces: Vec<_> = mesh.face_ids().collect();
        for (i, &f) in faces.iter().enumerate() {
            for &g in &faces[i + 1..] {
                let (p, q) = (mesh.face_world(f), mesh.face_world(g));
                assert!(!crosses(&p, &q, 1e-6 * size), "{what}, frame {k}: faces {f:?} and {g:?} cross");
            }
        }
    }
    let heights: Vec<f64> = frames.iter().map(|f| f.iter().fold(0.0f64, |m, p| m.max(p.z.abs()))).collect();
    assert!(lifted, "{what}: the paper moves through 3D, not a jump: heights {heights:?}");
}

#[test]
fn a_valley_fold_in_half_moves_rigidly_through_3d() {
    let doc = replay(&script(r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }"#));
    let op: Op = serde_json::from_str(
        r#"{ "op": "valley", "from": [0, 0.5], "to": [1, 0.5], "at": [0.5, 0.9], "layers": "all" }"#,
    )
    .expect("op");
    check_motion(doc, op, "valley in half");
}

#[test]
fn a_valley_fold_of_a_folded_flap_moves_rigidly_through_3d() {
    let doc = replay(&script(r#"{ "op": "valley", "from": [0, 0], "to": [1, 1], "at": [0.2, 0.8], "layers": "all" }"#));
    let op: Op = serde_json::from_str(
        r#"{ "op": "valley", "from": [1, 0], "to": [0.5, 0.5], "at": [0.9, 0.5], "layers": "all" }"#,
    )
    .expect("op");
    check_motion(doc, op, "valley of a folded triangle");
}

#[test]
fn an_inside_reverse_fold_moves_rigidly_through_3d_without_crossing() {
    let doc = replay(&script(r#"{ "op": "valley", "from": [0, 0], "to": [1, 1], "at": [0.2, 0.8], "layers": "all" }"#));
    let op: Op = serde_json::from_str(
        r#"{ "op": "reverse", "from": [0.3, 0.0], "to": [0.3, 0.3], "at": [0.1, 0.05], "kind": "inside" }"#,
    )
    .expect("op");
    check_motion(doc, op, "inside reverse fold");
}
