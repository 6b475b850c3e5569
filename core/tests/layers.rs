//! Stacked layers stay stacked: layer order, thickness offsets, `faceOrders` and contact between faces that are
//! not neighbours.

mod common;

use common::*;
use glam::{DVec2, DVec3};
use kamiori_core::{Document, FaceId, Layers, Op};

/// The face whose sheet outline holds `sheet`, by its centre.
fn face_at(doc: &Document, sheet: [f64; 2]) -> FaceId {
    let p = DVec2::from(sheet);
    let mesh = &doc.model().mesh;
    mesh.face_ids()
        .find(|&f| {
            let pts = mesh.face_sheet(f);
            let n = pts.len();
            (0..n).all(|i| kamiori_core::geom::cross2(pts[(i + 1) % n] - pts[i], p - pts[i]) >= 0.0)
        })
        .unwrap_or_else(|| panic!("no face at sheet {sheet:?}"))
}

/// Height (world z) of a flat face once lifted by its layer offset.
fn lifted_z(doc: &Document, offsets: &[DVec3], f: FaceId) -> f64 {
    let mesh = &doc.model().mesh;
    mesh.vertex(mesh.face(f).vertices[0]).world.z + offsets[f.index()].z
}

fn letter_fold() -> Document {
    replay(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/letter-fold.json"))
            .expect("sample"),
    )
}

#[test]
fn letter_fold_has_three_layers_bottom_third_on_top_each_one_thickness_apart() {
    let doc = letter_fold();
    let t = doc.thickness();
    assert!((t - 0.001).abs() < 1e-12, "default thickness is a thousandth of the sheet");
    let offsets = doc.layer_offsets();
    let (bottom, middle, top) = (face_at(&doc, [0.3, 0.1]), face_at(&doc, [0.3, 0.5]), face_at(&doc, [0.3, 0.9]));
    let z = |f| lifted_z(&doc, &offsets, f);
    assert!(z(middle).abs() < 1e-12, "the middle third stays on the table");
    assert!((z(top) - t).abs() < 1e-12, "the top third lies one thickness up: {}", z(top));
    assert!((z(bottom) - 2.0 * t).abs() < 1e-12, "the bottom third lies on top: {}", z(bottom));
    let hit = kamiori_core::pick::pick_top(&doc.model().mesh, DVec2::new(0.3, 0.5)).expect("paper");
    assert_eq!(hit.face, bottom, "seen from above, the bottom third is on top");
}

#[test]
fn folding_in_half_twice_gives_four_layers_in_the_order_paper_gives() {
    let all = |at, axis| Op::Fold { at, angle: 180.0, axis: Some(axis), layers: Layers::All, unfold: false };
    let doc = square_with(&[
        crease([0.0, 0.5], [1.0, 0.5]),
        fold([0.5, 0.9], 180.0),
        crease([0.5, -0.1], [0.5, 0.6]),
        all([0.9, 0.25], [[0.5, 0.0], [0.5, 1.0]]),
    ]);
    let t = doc.thickness();
    let offsets = doc.layer_offsets();
    // Bottom to top: the lower-left quarter (never moved), the upper-left (folded once), the upper-right (folded
    // twice, face up again), the lower-right (folded once, face down, on top).
    let order = [[0.25, 0.25], [0.25, 0.75], [0.75, 0.75], [0.75, 0.25]];
    for (k, sheet) in order.iter().enumerate() {
        let f = face_at(&doc, *sheet);
        let z = lifted_z(&doc, &offsets, f);
        assert!((z - k as f64 * t).abs() < 1e-12, "quarter at sheet {sheet:?} should be layer {k}, lies at {z}");
    }
    let top = kamiori_core::pick::pick_top(&doc.model().mesh, DVec2::new(0.25, 0.25)).expect("paper");
    assert_eq!(top.face, face_at(&doc, [0.75, 0.25]));
}

#[test]
fn a_flap_landing_on_one_layer_sits_one_thickness_up_though_a_higher_rank_lies_elsewhere() {
    // The top strip lands on the upper half of the middle; then the bottom strip lands on its lower half, where
    // only the middle lies: one layer up, although its rank is now above the top strip's.
    let doc = square_with(&[
        crease([-0.1, 0.75], [1.1, 0.75]),
        fold([0.5, 0.9], 180.0),
        crease([-0.1, 0.25], [1.1, 0.25]),
        fold([0.5, 0.1], 180.0),
    ]);
    let offsets = doc.layer_offsets();
    let (bottom, top) = (face_at(&doc, [0.5, 0.1]), face_at(&doc, [0.5, 0.9]));
    assert!(doc.model().mesh.face(bottom).stack != doc.model().mesh.face(top).stack);
    assert!((lifted_z(&doc, &offsets, bottom) - doc.thickness()).abs() < 1e-12);
    assert!((lifted_z(&doc, &offsets, top) - doc.thickness()).abs() < 1e-12);
}

#[test]
fn fold_frames_carry_face_orders_that_agree_with_the_lifted_layers() {
    let doc = letter_fold();
    let fold = kamiori_core::fold_file::to_fold(&doc);
    let orders = fold["file_frames"][2]["faceOrders"].as_array().expect("orders").clone();
    assert_eq!(orders.len(), 6);
    let offsets = doc.layer_offsets();
    let mesh = &doc.model().mesh;
    for o in &orders {
        let [f, g, s] = [0, 1, 2].map(|i| o[i].as_i64().expect("int"));
        let (f, g) = (FaceId(f as u32), FaceId(g as u32));
        let side = (lifted_z(&doc, &offsets, f) - lifted_z(&doc, &offsets, g)) * mesh.face_normal(g).z;
        assert_eq!(side.signum() as i64, s, "{o}");
    }
}

#[test]
fn a_top_flap_bound_to_uncreased_layers_under_it_cannot_fold_alone() {
    // Fold in half, crease only the top layer on a diagonal, then fold that top triangle alone: its folded edge
    // joins it to the bottom layer, which has no crease there.
    let mut doc = square_with(&[
        crease([0.0, 0.5], [1.0, 0.5]),
        fold([0.5, 0.9], 180.0),
        Op::Crease { from: [0.0, 0.0], to: [0.5, 0.5], layers: Layers::Top },
    ]);
    let axis = Some([[0.0, 0.0], [0.5, 0.5]]);
    let err = doc
        .apply(Op::Fold { at: [0.1, 0.4], angle: 180.0, axis, layers: Layers::Top, unfold: false })
        .expect_err("the top flap is bound");
    assert!(err.to_string().contains("cannot turn alone without tearing"), "{err}");
}

#[test]
fn a_flap_cannot_turn_into_the_layers_lying_on_it() {
    // Letter fold: the bottom third lies on top; turned away from the viewer it would go down through the others.
    let mut doc = letter_fold();
    let axis = Some([[0.0, 1.0 / 3.0], [0.75, 1.0 / 3.0]]);
    let err = doc
        .apply(Op::Fold { at: [0.375, 0.5], angle: -180.0, axis, layers: Layers::Top, unfold: false })
        .expect_err("blocked");
    assert!(err.to_string().contains("pass through"), "{err}");
}

#[test]
fn a_flap_swung_onto_a_standing_flap_stops_short_instead_of_passing_through() {
    // The bottom strip stands up at y = 0.25; folding the top half down over it would go through it.
    let mut doc =
        square_with(&[crease([-0.1, 0.5], [1.1, 0.5]), crease([-0.1, 0.25], [1.1, 0.25]), fold([0.5, 0.1], 90.0)]);
    let axis = Some([[0.0, 0.5], [1.0, 0.5]]);
    let err = doc
        .apply(Op::Fold { at: [0.5, 0.9], angle: 180.0, axis, layers: Layers::Top, unfold: false })
        .expect_err("passes through");
    assert!(err.to_string().contains("would pass through paper"), "{err}");
    // Half way it is clear of the standing strip.
    doc.apply(Op::Fold { at: [0.5, 0.9], angle: 90.0, axis, layers: Layers::Top, unfold: false }).expect("clear");
}

/// The flap of a top strip folded down onto the sheet, with the sheet pinned where the flap does not lie.
fn strip_on_pinned_sheet(mode: kamiori_core::SolverMode) -> Document {
    let mut doc = Document::new(kamiori_core::PaperSpec::default()).expect("square");
    doc.set_solver(mode);
    for op in [crease([-0.1, 0.75], [1.1, 0.75]), fold([0.5, 0.9], 180.0), Op::Pin { at: [0.5, 0.25] }] {
        doc.apply(op).expect("setup");
    }
    doc
}

#[test]
fn a_flap_dragged_down_into_the_sheet_under_it_stays_on_top() {
    let mut doc = strip_on_pinned_sheet(kamiori_core::SolverMode::Default);
    let report = doc.apply(Op::Drag { at: [0.5, 0.55], to: [0.5, 0.55, -0.3] }).expect("drag");
    assert!(report.drag_shortfall.expect("shortfall") > 0.1, "the sheet under the flap stops it");
    let mesh = &doc.model().mesh;
    let flap = face_at(&doc, [0.5, 0.9]);
    for v in &mesh.face(flap).vertices {
        assert!(mesh.vertex(*v).world.z > -1e-6, "flap vertex below the sheet: {}", mesh.vertex(*v).world);
    }
    assert!(isometry_error(mesh) < 1e-6 * mesh.size(), "rigid once settled: {}", isometry_error(mesh));
}
