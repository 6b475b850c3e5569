//! Edges through edges, driven through ops: a dragged flap whose edge would pass through another layer's edge while
//! every vertex stays beside the faces it passes.

mod common;

use common::*;
use kamiori_core::{Document, Layers, Op, crosses};

/// Every pair of faces that share no vertex and cross each other.
fn crossings(doc: &Document) -> Vec<(usize, usize)> {
    let mesh = &doc.model().mesh;
    let eps = 1e-7 * mesh.size();
    let mut found = Vec::new();
    for f in mesh.face_ids() {
        for g in mesh.face_ids().filter(|g| g.index() > f.index()) {
            let shares = mesh.face(f).vertices.iter().any(|v| mesh.face(g).vertices.contains(v));
            if !shares && crosses(&mesh.face_world(f), &mesh.face_world(g), eps) {
                found.push((f.index(), g.index()));
            }
        }
    }
    found
}

/// A sheet creased at y = 0.5 and 0.75 with the top strip folded down onto the middle one: the strip's free edge
/// lies along the top edge of the lower half (y < 0.5), which shares no corner with it.
fn strip_beside_the_lower_half() -> Document {
    let axis = Some([[0.0, 0.75], [1.0, 0.75]]);
    square_with(&[
        crease([-0.1, 0.5], [1.1, 0.5]),
        crease([-0.1, 0.75], [1.1, 0.75]),
        Op::Fold { at: [0.5, 0.9], angle: 180.0, axis, layers: Layers::Top, unfold: false },
    ])
}

#[test]
fn a_strip_dragged_across_the_lower_half_keeps_its_edge_out_of_the_lower_halfs_edge() {
    // The lower half is pinned near its right corner; the strip is pulled down and left over the lower half, so
    // that the paper twists about the pin and the strip's free edge swings down past the lower half's top edge at a
    // slant. The vertex tests alone let the two pass through each other here (the drag ends with faces crossing);
    // the edge pass keeps them apart.
    let mut doc = strip_beside_the_lower_half();
    assert!(crossings(&doc).is_empty());
    doc.apply(Op::Pin { at: [0.8, 0.07] }).expect("pin");
    doc.apply(Op::Drag { at: [0.7, 0.58], to: [0.44, 0.34, 0.013] }).expect("drag");
    assert_eq!(crossings(&doc), vec![], "faces pass through each other after the drag");
    let mesh = &doc.model().mesh;
    assert!(isometry_error(mesh) < 1e-6 * mesh.size(), "rigid once settled: {}", isometry_error(mesh));
}
