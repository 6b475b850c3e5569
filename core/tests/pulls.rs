//! Pulls against pins move the paper along its creases (the kinematic solve): the hinge reaches its target, a pull
//! against a crease grid ends at the nearest state it can reach within one frame's budget of steps.

mod common;

use common::*;
use glam::{DVec2, DVec3};
use kamiori_core::{Document, Layers, Op, PULL_STEPS, PaperSpec};

#[test]
fn a_pinned_hinge_pull_reaches_its_target_and_the_pinned_half_stays() {
    let mut doc = square_with(&[crease([0.0, 0.0], [1.0, 1.0]), Op::Pin { at: [0.8, 0.2] }]);
    doc.begin_step("pull");
    let report = doc.apply(Op::Drag { at: [0.1, 0.9], to: [0.5, 0.5, 0.566] }).expect("pull");
    let shortfall = report.drag_shortfall.expect("a pull reports its shortfall");
    // The target is 0.566 above the hinge's foot, the point 0.8/√2 = 0.5657 from the hinge: nearly exactly there.
    assert!(shortfall < 1e-3, "the point reaches its target: {shortfall}");
    let point = point_at(&doc, [0.1, 0.9]);
    assert!((point - DVec3::new(0.5, 0.5, 0.566)).length() < 1e-3, "the point is at {point}");
    for corner in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]] {
        assert!((world_at(&doc, corner) - DVec2::from(corner).extend(0.0)).length() < 1e-9, "pinned half stays");
    }
    assert!(isometry_error(&doc.model().mesh) < 1e-9);
}

#[test]
fn an_unreachable_hinge_pull_says_how_far_it_got() {
    let mut doc = square_with(&[crease([0.0, 0.0], [1.0, 1.0]), Op::Pin { at: [0.8, 0.2] }]);
    doc.begin_step("pull");
    let report = doc.apply(Op::Drag { at: [0.1, 0.9], to: [0.5, 0.5, 2.0] }).expect("pull");
    let shortfall = report.drag_shortfall.expect("shortfall");
    let best = 2.0 - 0.8 / 2f64.sqrt();
    assert!(
        shortfall >= best - 1e-9 && shortfall < best + 2e-3,
        "the nearest reachable point stands straight up: {shortfall} vs {best}"
    );
    assert!(report.notes.iter().any(|n| n.contains("as far as the paper allows")), "{:?}", report.notes);
}

/// Where a sheet point of the paper is now (on any face holding it).
fn point_at(doc: &Document, sheet: [f64; 2]) -> DVec3 {
    let mesh = &doc.model().mesh;
    let p = DVec2::from(sheet);
    let face = mesh
        .face_ids()
        .find(|&f| kamiori_core::geometry::in_convex(&mesh.face_sheet(f), p, 1e-9))
        .expect("on the sheet");
    mesh.face_map(face).expect("face with area").world_of(p)
}

/// A unit sheet creased into an n×n grid of square faces.
fn grid(n: usize) -> Document {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for i in 1..n {
        let t = i as f64 / n as f64;
        doc.apply(Op::crease([t, -0.1], [t, 1.1], Layers::All)).expect("vertical");
        doc.apply(Op::crease([-0.1, t], [1.1, t], Layers::All)).expect("horizontal");
    }
    doc
}

/// Pinned at (0.2, 0.2), the corner (0.95, 0.95) pulled to (0.9, 0.9, 0.2). The grid folds only along whole lines
/// (its vertices are flat, degree 4, at right angles): the nearest reachable states turn the corner about lines
/// x = c (or y = c), keeping its y (or x) at 0.95, so the best shortfall is 0.05. Returns the shortfall after
/// checking what every pull must keep: one frame's budget of steps, rigid faces, the pinned face still, a note.
fn pull_against_a_pin(n: usize) -> f64 {
    let mut doc = grid(n);
    doc.apply(Op::Pin { at: [0.2, 0.2] }).expect("pin");
    doc.begin_step("pull");
    let pinned_before = point_at(&doc, [0.2, 0.2]);
    let report = doc.apply(Op::Drag { at: [0.95, 0.95], to: [0.9, 0.9, 0.2] }).expect("pull");
    let shortfall = report.drag_shortfall.expect("shortfall");
    assert!(shortfall > 0.05 - 1e-6, "{n}×{n}: no state is nearer than 0.05 without stretching: {shortfall}");
    assert!(report.notes.iter().any(|n| n.contains("solver steps")), "says how far it got: {:?}", report.notes);
    let steps: usize = report.notes[0]
        .split('(')
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .expect("the note counts the steps");
    assert!(steps <= PULL_STEPS, "within one frame's budget of steps: {steps}");
    assert!(isometry_error(&doc.model().mesh) < 1e-6, "faces stay rigid: {}", isometry_error(&doc.model().mesh));
    assert!((point_at(&doc, [0.2, 0.2]) - pinned_before).length() < 1e-9, "the pinned face stays");
    shortfall
}

#[test]
fn a_pull_against_a_pin_on_an_8_by_8_grid_ends_within_budget_rigid_and_says_how_far_it_got() {
    pull_against_a_pin(8);
}

#[test]
fn a_pull_against_a_pin_on_a_16_by_16_grid_ends_within_budget_rigid_and_says_how_far_it_got() {
    pull_against_a_pin(16);
}

#[test]
fn a_pull_against_a_pin_on_crease_grids_ends_at_the_nearest_reachable_state() {
    for n in [8, 16] {
        let shortfall = pull_against_a_pin(n);
        eprintln!("{n}×{n}: the corner ends {shortfall:.4} from its goal");
        assert!(shortfall < 0.05 + 0.03, "{n}×{n}: ends near the nearest reachable state (0.05 off): {shortfall}");
    }
}
