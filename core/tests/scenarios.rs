//! Folding scenarios with known answers, checked on the model and on the FOLD output.

mod common;

use common::*;
use glam::DVec3;
use kamiori_core::{Layers, Op, SolverMode, TurnAxis};

const EXACT: f64 = 1e-9;

#[test]
fn folding_in_half_puts_the_top_edge_on_the_bottom_edge_as_a_valley() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 180.0)]);
    assert_eq!(doc.model().mesh.face_count(), 2);
    assert!((world_at(&doc, [0.0, 1.0]) - DVec3::ZERO).length() < EXACT);
    assert!((world_at(&doc, [1.0, 1.0]) - DVec3::X).length() < EXACT);
    assert!((world_at(&doc, [0.0, 0.0]) - DVec3::ZERO).length() < EXACT, "the bottom half stays");
    assert_eq!(crease_counts(&doc), (0, 1, 0));
    assert!(isometry_error(&doc.model().mesh) < EXACT);
}

#[test]
fn folding_on_the_diagonal_carries_a_corner_onto_the_opposite_one() {
    let doc = square_with(&[crease([0.0, 0.0], [1.0, 1.0]), fold([0.1, 0.9], 180.0)]);
    assert!((world_at(&doc, [0.0, 1.0]) - DVec3::X).length() < EXACT);
    assert_eq!(crease_counts(&doc), (0, 1, 0));
}

#[test]
fn fold_and_unfold_leaves_a_flat_crease_and_a_flat_sheet() {
    let unfold = Op::Fold { at: [0.5, 0.9], angle: 180.0, axis: None, layers: Layers::Top, unfold: true };
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), unfold]);
    assert_eq!(crease_counts(&doc), (0, 0, 1));
    assert!(
        doc.model()
            .mesh
            .vertices()
            .all(|(_, v)| v.world.z.abs() < EXACT && (v.world.truncate() - v.sheet).length() < EXACT)
    );
}

#[test]
fn a_negative_angle_is_a_mountain_fold_and_the_flap_goes_underneath() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], -180.0)]);
    assert_eq!(crease_counts(&doc), (1, 0, 0));
    let top = kamiori_core::pick_top(&doc.model().mesh, glam::DVec2::new(0.5, 0.25)).expect("paper");
    assert!(top.sheet.y < 0.5, "seen from above the unfolded bottom half is on top, got sheet {:?}", top.sheet);
}

#[test]
fn a_valley_made_on_the_back_is_a_mountain_in_the_crease_pattern() {
    let doc = square_with(&[
        crease([0.0, 0.5], [1.0, 0.5]),
        Op::TurnOver { axis: TurnAxis::Vertical },
        fold([0.5, 0.9], 180.0),
    ]);
    assert_eq!(crease_counts(&doc), (1, 0, 0));
}

#[test]
fn turning_over_mirrors_left_and_right_and_keeps_the_sheet_flat() {
    let doc = square_with(&[Op::TurnOver { axis: TurnAxis::Vertical }]);
    assert!((world_at(&doc, [0.0, 0.0]) - DVec3::X).length() < EXACT);
    assert!(doc.model().mesh.face_normal(kamiori_core::FaceId::from_index(0)).z < -0.999, "the back faces the viewer");
}

#[test]
fn rotating_the_model_turns_it_about_its_centre() {
    let doc = square_with(&[Op::RotateModel { degrees: 90.0 }]);
    assert!((world_at(&doc, [0.0, 0.0]) - DVec3::new(1.0, 0.0, 0.0)).length() < EXACT);
}

#[test]
fn folding_two_layers_at_once_makes_a_vertex_that_obeys_maekawa_and_kawasaki() {
    // Fold in half on the diagonal, then fold the two-layer triangle in half again through both layers.
    let ops = [
        crease([0.0, 0.0], [1.0, 1.0]),
        fold([0.1, 0.9], 180.0),
        crease([0.5, 0.5], [1.0, 0.0]),
        Op::Fold { at: [0.9, 0.6], angle: 180.0, axis: None, layers: Layers::All, unfold: false },
    ];
    let doc = square_with(&ops);
    assert!(doc.model().mesh.vertices().all(|(_, v)| v.world.z.abs() < EXACT), "flat folded");
    let (m, v, _) = crease_counts(&doc);
    assert_eq!(m + v, 4, "the diagonal plus the second crease through two layers (two mirror segments, one split)");
    assert_eq!(check_flat_foldability(&doc), 1, "one interior vertex, at the centre");
    assert!(isometry_error(&doc.model().mesh) < EXACT);
}

#[test]
fn a_crease_through_two_layers_makes_two_mirror_segments_in_sheet_space() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 180.0), crease([0.3, 0.0], [0.3, 0.5])]);
    let mesh = &doc.model().mesh;
    let creases: Vec<_> = mesh.edges().filter(|(_, e)| e.born_step == Some(2)).collect();
    assert_eq!(creases.len(), 2);
    for (_, e) in creases {
        let [a, b] = e.ends.map(|v| mesh.vertex(v).sheet);
        assert!((a.x - 0.3).abs() < EXACT && (b.x - 0.3).abs() < EXACT, "vertical at u = 0.3");
    }
}

#[test]
fn a_half_way_fold_lifts_the_far_corner_by_its_distance_to_the_axis() {
    let doc = square_with(&[crease([0.0, 0.25], [1.0, 0.25]), fold([0.5, 0.9], 90.0)]);
    let corner = world_at(&doc, [0.0, 1.0]);
    assert!((corner - DVec3::new(0.0, 0.25, 0.75)).length() < EXACT, "got {corner}");
    let fold = kamiori_core::to_fold(&doc);
    let angles: Vec<f64> =
        fold["edges_foldAngle"].as_array().expect("angles").iter().filter_map(|a| a.as_f64()).collect();
    assert!(angles.iter().any(|a| (a - 90.0).abs() < 1e-9), "{angles:?}");
}

#[test]
fn the_axis_is_the_crossed_crease_farthest_from_the_touch() {
    // Two parallel creases: touching the middle strip near the upper crease turns it about the lower one.
    let doc = square_with(&[crease([0.0, 0.3], [1.0, 0.3]), crease([0.0, 0.6], [1.0, 0.6]), fold([0.5, 0.55], 90.0)]);
    assert!(world_at(&doc, [0.0, 0.3]).z.abs() < EXACT, "the lower crease is the hinge");
    assert!((world_at(&doc, [0.0, 0.6]).z - 0.3).abs() < EXACT, "the upper crease lifts");
}

#[test]
fn a_named_axis_overrides_the_automatic_choice() {
    let axis = Some([[0.0, 0.6], [1.0, 0.6]]);
    let op = Op::Fold { at: [0.5, 0.55], angle: 90.0, axis, layers: Layers::Top, unfold: false };
    let doc = square_with(&[crease([0.0, 0.3], [1.0, 0.3]), crease([0.0, 0.6], [1.0, 0.6]), op]);
    assert!(world_at(&doc, [0.0, 0.3]).z > 0.29, "the lower crease lifts now");
    assert!(world_at(&doc, [0.0, 0.6]).z.abs() < EXACT);
}

#[test]
fn creasing_where_a_crease_already_is_adds_nothing() {
    let once = square_with(&[crease([0.0, 0.5], [1.0, 0.5])]);
    let twice = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), crease([0.2, 0.5], [0.9, 0.5])]);
    assert_eq!(once.model().mesh.face_count(), twice.model().mesh.face_count());
    assert_eq!(once.model().mesh.edge_count(), twice.model().mesh.edge_count());
}

#[test]
fn crossing_creases_share_a_vertex_and_split_both_neighbours() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), crease([0.5, 0.0], [0.5, 1.0])]);
    assert_eq!(doc.model().mesh.face_count(), 4);
    let centre =
        doc.model().mesh.vertices().filter(|(_, v)| (v.sheet - glam::DVec2::splat(0.5)).length() < 1e-9).count();
    assert_eq!(centre, 1);
    doc.model().mesh.validate().expect("conforming");
}

#[test]
fn layers_top_creases_only_the_upper_layer() {
    let top = Op::crease([0.3, 0.0], [0.3, 0.5], Layers::Top);
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 180.0), top]);
    let mesh = &doc.model().mesh;
    let new: Vec<_> = mesh.edges().filter(|(_, e)| e.born_step == Some(2)).collect();
    assert_eq!(new.len(), 1);
    let a = mesh.vertex(new[0].1.ends[0]).sheet;
    assert!(a.y >= 0.5 - EXACT, "the flap (upper half of the sheet) is the top layer, got {a}");
}

#[test]
fn a_drag_against_a_pin_swings_the_flap_as_far_as_the_paper_allows() {
    let ops =
        [crease([0.0, 0.5], [1.0, 0.5]), Op::Pin { at: [0.5, 0.25] }, Op::Drag { at: [0.5, 0.9], to: [0.5, 0.5, 2.0] }];
    let mut doc = square_with(&ops[..2]);
    doc.begin_step("drag");
    let report = doc.apply(ops[2].clone()).expect("drag");
    let shortfall = report.drag_shortfall.expect("a drag reports its shortfall");
    assert!((shortfall - 1.6).abs() < 1e-3, "the point 0.4 from the hinge can rise to 0.4 of 2.0: {shortfall}");
    assert!(!report.notes.is_empty(), "a drag that falls short says so");
    for corner in [[0.0, 0.0], [1.0, 0.0]] {
        assert!((world_at(&doc, corner) - glam::DVec2::from(corner).extend(0.0)).length() < EXACT, "pinned half stays");
    }
    let lifted = world_at(&doc, [0.0, 1.0]);
    // The kinematic pull converges to it within its 30-step budget to about 1e-3 (Gauss-Newton toward a far goal).
    assert!((lifted - DVec3::new(0.0, 0.5, 0.5)).length() < 2e-3, "the flap stands up toward the target: {lifted}");
    assert!(isometry_error(&doc.model().mesh) < 1e-6);
}

#[test]
fn a_drag_without_pins_carries_the_sheet_to_the_target() {
    let mut doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5])]);
    let report = doc.apply(Op::Drag { at: [0.5, 0.9], to: [0.5, 0.9, 0.3] }).expect("drag");
    assert!(report.drag_shortfall.expect("shortfall") < 1e-6);
    assert!(isometry_error(&doc.model().mesh) < 1e-6);
}

#[test]
fn furuta_mode_folds_a_single_flap_in_half() {
    let mut doc = kamiori_core::Document::new(kamiori_core::PaperSpec::default()).expect("square");
    doc.set_solver(SolverMode::Furuta2006);
    doc.apply(crease([0.0, 0.5], [1.0, 0.5])).expect("crease");
    doc.apply(fold([0.5, 0.9], 180.0)).expect("fold");
    assert!((world_at(&doc, [0.0, 1.0]) - DVec3::ZERO).length() < 1e-6);
    assert_eq!(crease_counts(&doc), (0, 1, 0));
}

#[test]
fn furuta_mode_springs_hold_lengths_roughly_while_the_default_mode_is_exact() {
    // The paper's neighbours follow by springs: the quad beside the touched one swings along and bends out of
    // plane, which all-pairs springs resist only weakly (the reason the default solver exists).
    let ops = r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }, { "op": "crease", "from": [0.5, 0], "to": [0.5, 1] },
        { "op": "fold", "at": [0.25, 0.9], "angle": 90 }, { "op": "settle" }"#;
    let script = |solver: &str| {
        format!(
            r#"{{ "format": "kamiori-script", "version": 1, "solver": "{solver}", "steps": [ {{ "title": "t", "ops": [ {ops} ] }} ] }}"#
        )
    };
    let furuta = replay(&script("furuta2006"));
    let default = replay(&script("default"));
    let furuta_error = isometry_error(&furuta.model().mesh);
    assert!(furuta_error < 1e-3, "springs keep lengths to a thousandth: {furuta_error}");
    assert!(isometry_error(&default.model().mesh) < 1e-9);
    assert!(planarity_error(&default.model().mesh) < 1e-9);
    assert!(world_at(&furuta, [1.0, 1.0]).z > 0.1, "the neighbour quad follows the touched one up");
}

#[test]
fn rectangle_and_polygon_sheets_fold() {
    let rect = replay(
        r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "rect", "size": [2, 1] }, "steps": [ { "title": "t", "ops": [
        { "op": "crease", "from": [1, 0], "to": [1, 1] }, { "op": "fold", "at": [1.9, 0.5], "angle": 180 } ] } ] }"#,
    );
    assert!((world_at(&rect, [2.0, 0.0]) - DVec3::ZERO).length() < EXACT);
    let l_shape = replay(
        r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "polygon", "points": [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]] },
        "steps": [ { "title": "t", "ops": [ { "op": "crease", "from": [0, 0.5], "to": [2, 0.5] }, { "op": "fold", "at": [0.5, 1.8], "angle": 180 } ] } ] }"#,
    );
    assert!((world_at(&l_shape, [0.0, 2.0]) - DVec3::new(0.0, -1.0, 0.0)).length() < EXACT);
    l_shape.model().mesh.validate().expect("valid");
}

#[test]
fn undo_and_redo_walk_the_history() {
    let mut doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 180.0)]);
    let folded = doc.model().mesh.world_positions();
    assert!(doc.undo());
    assert!(
        doc.model()
            .mesh
            .vertices()
            .all(|(_, v)| v.world.z.abs() < EXACT && v.world.y <= 1.0 + EXACT && v.world.y >= 0.5 - EXACT
                || v.sheet.y <= 0.5 + EXACT)
    );
    assert_eq!(doc.steps().len(), 1);
    assert!(doc.redo().expect("redo"));
    assert_eq!(doc.model().mesh.world_positions(), folded);
    assert_eq!(doc.steps().len(), 2);
}

#[test]
fn each_frame_of_the_fold_file_holds_its_step() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 90.0), crease([0.5, 0.0], [0.5, 0.5])]);
    let fold = kamiori_core::to_fold(&doc);
    let frames = fold["file_frames"].as_array().expect("frames");
    assert_eq!(frames.len(), 3);
    let letters = |f: &serde_json::Value| {
        f["edges_assignment"]
            .as_array()
            .expect("a")
            .iter()
            .map(|a| a.as_str().unwrap_or("?").to_string())
            .collect::<Vec<_>>()
    };
    let first = letters(&frames[0]);
    assert_eq!(first.iter().filter(|a| *a == "F").count(), 2, "step 1: the crease (split in two later) is made, flat");
    assert_eq!(first.iter().filter(|a| *a == "J").count(), 1, "step 1: the later crease is not made yet");
    let second = letters(&frames[1]);
    assert_eq!(second.iter().filter(|a| *a == "V").count(), 2, "step 2: both halves of the first crease fold");
    // The later crease's vertex at sheet (0.5, 0.5) lies on the fold line in every frame; at (0.5, 0) on the table.
    let vertex_count = fold["vertices_coords"].as_array().expect("v").len();
    for f in frames {
        assert_eq!(f["vertices_coords"].as_array().expect("v").len(), vertex_count);
        assert_eq!(f["frame_parent"], 0);
    }
}

#[test]
fn a_saved_fold_file_reopens_to_the_same_state() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 120.0), crease([0.2, 0.0], [0.2, 1.0])]);
    let text = serde_json::to_string(&kamiori_core::to_fold(&doc)).expect("json");
    let reopened = kamiori_core::read_document(&text).expect("reopens");
    assert_eq!(reopened.model().mesh.world_positions(), doc.model().mesh.world_positions());
    assert_eq!(reopened.script(), doc.script());
}

#[test]
fn the_same_script_gives_the_same_bytes() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/fold-in-half.json"))
        .expect("sample");
    let once = serde_json::to_string(&kamiori_core::to_fold(&replay(&text))).expect("json");
    let again = serde_json::to_string(&kamiori_core::to_fold(&replay(&text))).expect("json");
    assert_eq!(once, again);
}

#[test]
fn a_stroke_over_a_standing_flap_cuts_it_too() {
    // The flap stands at 90° along y = 0.5; the stroke's vertical plane x = 0.3 cuts the table half and the flap.
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 90.0), crease([0.3, 0.0], [0.3, 1.0])]);
    let mesh = &doc.model().mesh;
    assert_eq!(mesh.face_count(), 4);
    let new: Vec<_> = mesh.edges().filter(|(_, e)| e.born_step == Some(2)).collect();
    assert_eq!(new.len(), 2);
    for (_, e) in new {
        assert!(e.ends.iter().all(|&v| (mesh.vertex(v).sheet.x - 0.3).abs() < EXACT));
    }
    mesh.validate().expect("valid");
}

#[test]
fn fold_frames_order_the_layers_they_stack() {
    let doc = square_with(&[crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 180.0)]);
    let fold = kamiori_core::to_fold(&doc);
    let orders = fold["file_frames"][1]["faceOrders"].as_array().expect("orders").clone();
    assert_eq!(orders.len(), 2, "{orders:?}");
    // The flap lies on the base's front (normal) side, and the base on the flap's normal side too (it faces down).
    for o in &orders {
        assert_eq!(o[2], 1, "{orders:?}");
    }
    let letter = replay(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/letter-fold.json"))
            .expect("sample"),
    );
    let fold = kamiori_core::to_fold(&letter);
    let last = &fold["file_frames"][2]["faceOrders"];
    assert_eq!(last.as_array().map(Vec::len), Some(6), "three layers, every pair both ways: {last}");
    let flat = kamiori_core::to_fold(&square_with(&[crease([0.0, 0.5], [1.0, 0.5])]));
    assert_eq!(flat["file_frames"][0]["faceOrders"].as_array().map(Vec::len), Some(0), "side by side is not stacked");
}
