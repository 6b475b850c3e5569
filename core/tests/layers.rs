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
            (0..n).all(|i| kamiori_core::geometry::cross2(pts[(i + 1) % n] - pts[i], p - pts[i]) >= 0.0)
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
    let hit = kamiori_core::pick_top(&doc.model().mesh, DVec2::new(0.3, 0.5)).expect("paper");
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
    let top = kamiori_core::pick_top(&doc.model().mesh, DVec2::new(0.25, 0.25)).expect("paper");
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
    let fold = kamiori_core::to_fold(&doc);
    let orders = fold["file_frames"][2]["faceOrders"].as_array().expect("orders").clone();
    assert_eq!(orders.len(), 6);
    let offsets = doc.layer_offsets();
    let mesh = &doc.model().mesh;
    for o in &orders {
        let [f, g, s] = [0, 1, 2].map(|i| o[i].as_i64().expect("int"));
        let (f, g) = (FaceId::from_index(f as usize), FaceId::from_index(g as usize));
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
        Op::crease([0.0, 0.0], [0.5, 0.5], Layers::Top),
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

#[test]
fn a_flap_folded_over_a_small_standing_flap_is_refused_though_no_sample_of_the_turn_crosses_it() {
    // A strip 0.004 wide along the bottom edge stands up: 0.004 tall, 0.496 from the top half's crease. Folded down
    // over it, the top half reaches its top only in the last half degree of the turn, after the last sample the
    // sweep takes: the strip's still corners pass through the moving half between samples.
    let mut doc =
        square_with(&[crease([-0.1, 0.5], [1.1, 0.5]), crease([-0.1, 0.004], [1.1, 0.004]), fold([0.5, 0.002], 90.0)]);
    let before = doc.model().mesh.world_positions();
    let axis = Some([[0.0, 0.5], [1.0, 0.5]]);
    let err = doc
        .apply(Op::Fold { at: [0.5, 0.9], angle: 180.0, axis, layers: Layers::Top, unfold: false })
        .expect_err("through the standing strip");
    assert!(err.to_string().contains("would pass through paper"), "{err}");
    assert_eq!(doc.model().mesh.world_positions(), before, "a refused fold moves nothing");
    // Folded only part of the way (its far edge stays above the strip's top), it is clear.
    doc.apply(Op::Fold { at: [0.5, 0.9], angle: 170.0, axis, layers: Layers::Top, unfold: false }).expect("clear");
}

/// The sheet creased at y = 0.5 and at `strip` (under it), its top half turned up by 135° so that it leans over the
/// bottom half like a roof: its plane meets the table at y = 0.5 at 45°.
fn under_a_roof(strip: f64) -> Document {
    square_with(&[
        crease([-0.1, 0.5], [1.1, 0.5]),
        crease([-0.1, strip], [1.1, strip]),
        Op::Fold {
            at: [0.5, 0.9],
            angle: 135.0,
            axis: Some([[0.0, 0.5], [1.0, 0.5]]),
            layers: Layers::Top,
            unfold: false,
        },
    ])
}

/// Folds the bottom strip (below y = `strip`) over onto the bottom half by 180°.
fn fold_bottom_strip(doc: &mut Document, strip: f64) -> Result<(), kamiori_core::OpError> {
    let axis = Some([[0.0, strip], [1.0, strip]]);
    doc.apply(Op::Fold { at: [0.5, 0.05], angle: 180.0, axis, layers: Layers::Top, unfold: false }).map(|_| ())
}

#[test]
fn a_flap_swung_through_the_gap_under_a_leaning_layer_goes_through_the_gap() {
    // The roof passes 0.3 · sin 45° ≈ 0.212 above the crease at y = 0.2: a strip 0.2 wide turns under it (its box
    // meets the roof's during the turn, so only the exact test lets it through) and lands on the bottom half.
    let mut doc = under_a_roof(0.2);
    fold_bottom_strip(&mut doc, 0.2).expect("the strip fits through the gap under the roof");
    let offsets = doc.layer_offsets();
    let (strip, base) = (face_at(&doc, [0.5, 0.1]), face_at(&doc, [0.5, 0.3]));
    assert!((lifted_z(&doc, &offsets, strip) - doc.thickness()).abs() < 1e-12, "the strip lies on the bottom half");
    assert!(lifted_z(&doc, &offsets, base).abs() < 1e-12);
    let tip = world_at(&doc, [1.0, 0.0]);
    assert!((tip - DVec3::new(1.0, 0.4, 0.0)).length() < 1e-9, "the strip's corner lands at y = 0.4: {tip}");
}

#[test]
fn a_flap_too_wide_for_the_gap_under_a_leaning_layer_is_refused() {
    // 0.25 wide, the strip would pass through the roof (0.25 · sin 45° ≈ 0.177 above its crease).
    let mut doc = under_a_roof(0.25);
    let before = doc.model().mesh.world_positions();
    let err = fold_bottom_strip(&mut doc, 0.25).expect_err("passes through the roof");
    assert!(err.to_string().contains("would pass through paper"), "{err}");
    assert_eq!(doc.model().mesh.world_positions(), before, "a refused fold moves nothing");
}

/// The roof of [`under_a_roof`] with a crease across it at sheet y = 0.75 (world y = 0.5 - 0.25 cos 45°).
fn roof_with_a_strip() -> (Document, Option<[[f64; 2]; 2]>) {
    let mut doc = under_a_roof(0.2);
    let y = 0.5 - 0.25 * std::f64::consts::FRAC_1_SQRT_2;
    doc.apply(Op::crease([-0.1, y], [1.1, y], Layers::Top)).expect("crease the roof");
    (doc, Some([[0.0, y], [1.0, y]]))
}

#[test]
fn a_flap_lands_on_a_leaning_layer_one_thickness_up_its_upper_side() {
    // The roof's top strip (sheet y > 0.75) folded back onto the roof's visible side: it lands in the roof's
    // tilted plane and is lifted one thickness along that plane's upper side, not along z.
    let (mut doc, axis) = roof_with_a_strip();
    doc.apply(Op::Fold { at: [0.5, 0.2], angle: 180.0, axis, layers: Layers::Top, unfold: false })
        .expect("onto the roof");
    let (strip, roof) = (face_at(&doc, [0.5, 0.9]), face_at(&doc, [0.5, 0.6]));
    let offsets = doc.layer_offsets();
    let lift = offsets[strip.index()] - offsets[roof.index()];
    let up = DVec3::new(0.0, 1.0, 1.0).normalize(); // the roof's normal, turned toward +z
    assert!((lift - up * doc.thickness()).length() < 1e-12, "lifted along the roof's upper side: {lift}");
    let mesh = &doc.model().mesh;
    let tip = world_at(&doc, [1.0, 1.0]);
    assert!((tip - DVec3::new(1.0, 0.5, 0.0)).length() < 1e-9, "the strip's corner lands on the roof's hinge: {tip}");
    assert!(isometry_error(mesh) < 1e-6 * mesh.size());
}

#[test]
fn a_flap_turned_under_a_leaning_layer_through_the_table_is_refused() {
    // The other way the strip would swing under the roof, and its crease is only 0.177 above the table: 0.25
    // wide, it would pass through the bottom half.
    let (mut doc, axis) = roof_with_a_strip();
    let err = doc
        .apply(Op::Fold { at: [0.5, 0.2], angle: -180.0, axis, layers: Layers::Top, unfold: false })
        .expect_err("through the table");
    assert!(err.to_string().contains("pass through"), "{err}");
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

#[test]
fn a_flap_folded_back_and_forth_many_times_never_crosses_another() {
    let mut doc = letter_fold();
    let axis = Some([[0.0, 1.0 / 3.0], [0.75, 1.0 / 3.0]]);
    for round in 0..10 {
        // Unfold the top flap (the bottom third) up and back, then fold it down again.
        let up = Op::Fold { at: [0.375, 0.5], angle: 180.0, axis, layers: Layers::Top, unfold: false };
        doc.apply(up).unwrap_or_else(|e| panic!("round {round}: unfold: {e}"));
        let down = Op::Fold { at: [0.375, 0.1], angle: 180.0, axis, layers: Layers::Top, unfold: false };
        doc.apply(down).unwrap_or_else(|e| panic!("round {round}: fold back: {e}"));
        let offsets = doc.layer_offsets();
        let z = |s| lifted_z(&doc, &offsets, face_at(&doc, s));
        let t = doc.thickness();
        assert!(
            (z([0.3, 0.5]), z([0.3, 0.9]), z([0.3, 0.1])) == (0.0, t, 2.0 * t) || {
                let (a, b, c) = (z([0.3, 0.5]), z([0.3, 0.9]), z([0.3, 0.1]));
                a.abs() < 1e-12 && (b - t).abs() < 1e-12 && (c - 2.0 * t).abs() < 1e-12
            }
        );
    }
}

mod random {
    use super::*;
    use kamiori_core::crosses;
    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;

    fn point() -> impl Strategy<Value = [f64; 2]> {
        (-0.1f64..1.1, -0.1f64..1.1).prop_map(|(x, y)| [x, y])
    }

    fn op() -> impl Strategy<Value = Op> {
        let angle = prop_oneof![Just(180.0), Just(-180.0), Just(90.0), -179.0f64..179.0];
        let layers = prop_oneof![Just(Layers::All), Just(Layers::Top)];
        prop_oneof![
            2 => (point(), point()).prop_map(|(from, to)| crease(from, to)),
            3 => (point(), angle, layers).prop_map(|(at, angle, layers)| Op::Fold { at, angle, axis: None, layers, unfold: false }),
            1 => Just(Op::TurnOver { axis: kamiori_core::TurnAxis::Vertical }),
        ]
    }

    /// 48 cases from a fixed seed, as in properties.rs.
    fn config() -> ProptestConfig {
        ProptestConfig { cases: 48, rng_seed: RngSeed::Fixed(0x6c61_7965), ..ProptestConfig::default() }
    }

    /// Checks that every `faceOrders` entry agrees with the lifted layers, and that no two faces that share no
    /// vertex cross each other.
    fn check(doc: &Document) -> Result<(), TestCaseError> {
        let mesh = &doc.model().mesh;
        let positions = mesh.world_positions();
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let offsets = doc.layer_offsets();
        for [f, g, s] in kamiori_core::layers::face_orders(mesh, &positions, &stacks) {
            let (f, g) = (FaceId::from_index(f as usize), FaceId::from_index(g as usize));
            let n = mesh.face_normal(g);
            let g0 = mesh.vertex(mesh.face(g).vertices[0]).world + offsets[g.index()];
            for v in &mesh.face(f).vertices {
                let d = (mesh.vertex(*v).world + offsets[f.index()] - g0).dot(n);
                prop_assert!(d * s as f64 > 0.0, "vertex {v:?} of face {f:?} lies on the wrong side of {g:?}: {d}");
            }
        }
        let eps = 1e-7 * mesh.size();
        for f in mesh.face_ids() {
            for g in mesh.face_ids().filter(|g| g.index() > f.index()) {
                let shares = mesh.face(f).vertices.iter().any(|v| mesh.face(g).vertices.contains(v));
                prop_assert!(shares || !crosses(&mesh.face_world(f), &mesh.face_world(g), eps), "{f:?} crosses {g:?}");
            }
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(config())]

        #[test]
        fn random_folds_keep_every_layer_on_its_side(ops in prop::collection::vec(op(), 1..12)) {
            let mut doc = Document::new(kamiori_core::PaperSpec::default()).expect("square");
            for op in ops {
                if doc.apply(op).is_ok() {
                    check(&doc)?;
                }
            }
        }
    }
}

#[test]
fn a_furuta_fold_keeps_a_flap_lying_on_the_touched_face_on_its_side() {
    // In the 2006 mode only the touched face is turned; the rest follows by springs. A strip folded onto the
    // touched face lags behind it: without contact during the spring motion (the driven turns included) the turning
    // face passes up through it and it ends on the far side, 0.11 off. With it, it stays on the face's upper side,
    // lying on it as in the default mode.
    let mut doc = Document::new(kamiori_core::PaperSpec::default()).expect("square");
    doc.set_solver(kamiori_core::SolverMode::Furuta2006);
    let strip = Op::Fold {
        at: [0.5, 0.9],
        angle: 180.0,
        axis: Some([[0.0, 0.8], [1.0, 0.8]]),
        layers: Layers::Top,
        unfold: false,
    };
    for op in [crease([-0.1, 0.5], [1.1, 0.5]), crease([-0.1, 0.8], [1.1, 0.8]), strip] {
        doc.apply(op).expect("setup");
    }
    let axis = Some([[0.0, 0.5], [1.0, 0.5]]);
    doc.apply(Op::Fold { at: [0.5, 0.55], angle: 90.0, axis, layers: Layers::Top, unfold: false }).expect("fold");
    let mesh = &doc.model().mesh;
    let touched = face_at(&doc, [0.5, 0.65]);
    let (n, corner) = (mesh.face_normal(touched), mesh.vertex(mesh.face(touched).vertices[0]).world);
    for (_, v) in mesh.vertices().filter(|(_, v)| v.sheet.y > 1.0 - 1e-9) {
        // The strip lay on the touched face's front (+z, its normal) and turned with it.
        assert!(n.dot(v.world - corner) > -1e-6, "the strip's free corner went through the touched face: {}", v.world);
    }
}

#[test]
fn half_the_sheet_dragged_down_onto_a_standing_strip_stops_on_it() {
    // The bottom strip stands up 0.1 tall at y = 0.1; the middle is pinned and the top half pulled over and down
    // toward the table. Nothing lies near anything else when the drag begins: contact must start once the paper
    // comes near, or the top half ends with the strip poking through it.
    let mut doc =
        square_with(&[crease([-0.1, 0.5], [1.1, 0.5]), crease([-0.1, 0.1], [1.1, 0.1]), fold([0.5, 0.05], 90.0)]);
    doc.apply(Op::Pin { at: [0.46, 0.16] }).expect("pin");
    let report = doc.apply(Op::Drag { at: [0.9, 0.85], to: [0.45, 0.4, 0.02] }).expect("drag");
    assert!(report.drag_shortfall.expect("shortfall") > 0.1, "the strip holds the top half up");
    let mesh = &doc.model().mesh;
    let (top, strip) = (face_at(&doc, [0.5, 0.75]), face_at(&doc, [0.5, 0.05]));
    let eps = 1e-7 * mesh.size();
    assert!(!kamiori_core::contact::crosses(&mesh.face_world(top), &mesh.face_world(strip), eps), "through the strip");
    let (n, hinge) = (mesh.face_normal(top), world_at(&doc, [0.0, 0.5]));
    for corner in [[0.0, 0.0], [1.0, 0.0]] {
        // The strip's top corners stay on the side of the top half they began on: its front, which now faces down.
        assert!(n.dot(world_at(&doc, corner) - hinge) >= -1e-9, "the strip's corner {corner:?} came through");
    }
}
