//! Contact cost per solver step: the projection ([`Contact::project`]: refit the faces, test the vertices against
//! the faces near them and the edges against those faces' edges) on stacks of 2 to 16 layers of 289 faces, and on a
//! 16-layer stack of growing meshes.
//!
//! Each is measured four ways: `moving`, every vertex moved in the step (a small in-plane shift, back and forth, so
//! nothing is pushed and the near pairs are not rebuilt: the cost of a step in the middle of a settle or a drag);
//! `vertices`, the same with the vertex pass alone ([`Contact::project_vertices`]); `rebuilding`, every vertex jumped
//! past the skin ([`kamiori_core::contact::CONTACT_SKIN`]) so that every step finds all near pairs again (the worst
//! case, as in a settle that moves far each step); and `settled`, nothing moved (the cost once a stack has come to
//! rest).
//! Three more cases move only part of the stack: `top_jumping`, the vertices of the top layer alone jump past the
//! skin each step (their near pairs, and those of the still vertices their faces come near, are found again: the cost of
//! a step in a drag of the top flap), `top_dragging`, the top layer dragged back and forth over 8 skins (a drag
//! that sweeps new ground: its near pairs found again every other step, boxes grown), `top_sliding`, the same by a small shift (the still vertices under its faces
//! are tested against them), and `half_sliding`, every other vertex slides.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;
use kamiori_core::{Contact, Document, Layers, Mesh, Op, PaperSpec};

/// A unit sheet creased into an n×n grid (plus lines at `extra`, both ways), then folded in half `folds` times
/// (alternating axes): 2^folds layers. The folds need crease lines at 1/2 and 1/4: n a multiple of 4.
fn stacked(n: usize, extra: &[f64], folds: usize) -> Mesh {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for t in (1..n).map(|i| i as f64 / n as f64).chain(extra.iter().copied()) {
        doc.apply(Op::crease([t, -0.1], [t, 1.1], Layers::All)).expect("vertical");
        doc.apply(Op::crease([-0.1, t], [1.1, t], Layers::All)).expect("horizontal");
    }
    let (mut w, mut h) = (1.0, 1.0);
    for k in 0..folds {
        let (at, axis) = if k % 2 == 0 {
            h /= 2.0;
            ([w / 2.0, h * 1.9], [[0.0, h], [w, h]])
        } else {
            w /= 2.0;
            ([w * 1.9, h / 2.0], [[w, 0.0], [w, h]])
        };
        let op = Op::Fold { at, angle: 180.0, axis: Some(axis), layers: Layers::All, unfold: false };
        if let Err(e) = doc.apply(op) {
            eprintln!("fold {} of the {n}×{n} grid refused: {e}", k + 1);
            break;
        }
    }
    doc.model().mesh.clone()
}

/// "<layers>layers_<faces>faces", the layers counted from the mesh.
fn label(mesh: &Mesh) -> String {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let layers = kamiori_core::layers::stacking(mesh, &mesh.world_positions(), &stacks).layer.into_iter().max();
    format!("{}layers_{}faces", layers.unwrap_or(0) + 1, mesh.face_count())
}

/// The paper's thickness (sheet units), the default.
const THICKNESS: f64 = 1e-3;

/// The in-plane shift (sheet units) of the `moving` case: far below the near pairs' skin, far above rounding.
const SHIFT: f64 = 1e-6;

/// A case: from the start positions and the step's number, where every vertex goes.
type Motion<'a> = Box<dyn Fn(&[DVec3], u64, &mut [DVec3]) + 'a>;

/// Alternately forth and back: +1 on even steps, -1 on odd ones.
fn sign(step: u64) -> f64 {
    if step % 2 == 0 { 1.0 } else { -1.0 }
}

/// Where a jumping vertex is at a step: the corners of a triangle in the stack's plane with sides of 1.5 skins, in
/// turn, so each step lands more than half a skin past the box of the step before (the vertex's anchor box).
fn jumped(skin: f64, step: u64) -> DVec3 {
    let side = 1.5 * skin;
    [DVec3::ZERO, DVec3::new(side, 0.0, 0.0), DVec3::new(0.5 * side, 0.87 * side, 0.0)][(step % 3) as usize]
}

/// Where a dragged vertex is at a step (along x): back and forth over 8 skins, three quarters of a skin a step.
fn dragged(skin: f64, step: u64) -> f64 {
    let k = step % 22;
    0.75 * skin * (if k <= 11 { k } else { 22 - k }) as f64
}

fn bench_mesh(c: &mut Criterion, group: &str, name: String, mesh: &Mesh) {
    let Some(mut contact) = Contact::new(mesh, THICKNESS) else { return };
    let start = mesh.world_positions();
    let fixed = vec![false; start.len()];
    let mut positions = start.clone();
    positions.iter_mut().for_each(|p| p.x += SHIFT);
    // A first step that moves builds the near pairs.
    contact.project(&mut positions, &start, &fixed);
    let (pairs, edge_pairs, segments) =
        (contact.near_pair_count(), contact.near_edge_pair_count(), contact.near_segment_count());
    let top = top_layer(mesh);
    eprintln!(
        "{group}/{name}: {} vertices ({} of the top layer alone), near: {pairs} vertex-cluster, {edge_pairs} \
         edge-cluster, {segments} segments",
        start.len(),
        top.len()
    );
    let (top_jump, top_drag) = (top.clone(), top.clone());
    let skin = kamiori_core::contact::CONTACT_SKIN * mesh.size();
    let cases: Vec<(&str, bool, Motion)> = vec![
        // Every vertex moves by SHIFT in the stack's plane (z = 0), alternately forth and back.
        ("moving", true, Box::new(|s, k, to| to.iter_mut().zip(s).for_each(|(p, s)| p.x = s.x + sign(k) * SHIFT))),
        ("vertices", false, Box::new(|s, k, to| to.iter_mut().zip(s).for_each(|(p, s)| p.x = s.x + sign(k) * SHIFT))),
        // Every vertex jumps past the skin each step: every step finds all near pairs again (the worst case).
        (
            "rebuilding",
            true,
            Box::new(move |s, k, to| to.iter_mut().zip(s).for_each(|(p, s)| *p = *s + jumped(skin, k))),
        ),
        // The top layer jumps past the skin each step, the rest stays still: the near pairs of what moved (and of
        // what it came near) are found again, the rest kept.
        ("top_jumping", true, Box::new(move |s, k, to| top_jump.iter().for_each(|&v| to[v] = s[v] + jumped(skin, k)))),
        // The top layer is dragged back and forth over 8 skins, three quarters of one a step: its near pairs are
        // found again every other step or so, and the boxes it sweeps grow until the pairs are all found again.
        (
            "top_dragging",
            true,
            Box::new(move |s, k, to| top_drag.iter().for_each(|&v| to[v].x = s[v].x + dragged(skin, k))),
        ),
        // The top layer slides over the rest, which stays still.
        ("top_sliding", true, Box::new(|s, k, to| top.iter().for_each(|&v| to[v].x = s[v].x + sign(k) * SHIFT))),
        (
            "half_sliding",
            true,
            Box::new(|s, k, to| to.iter_mut().zip(s).step_by(2).for_each(|(p, s)| p.x = s.x + sign(k) * SHIFT)),
        ),
    ];
    let mut group = c.benchmark_group(group);
    group.throughput(Throughput::Elements(mesh.face_count() as u64));
    for (case, edges, motion) in &cases {
        group.bench_function(BenchmarkId::new(*case, &name), |b| {
            let (mut from, mut to) = (start.clone(), start.clone());
            let mut step = 0;
            motion(&start, step, &mut to);
            b.iter(|| {
                std::mem::swap(&mut from, &mut to);
                step += 1;
                to.copy_from_slice(&from);
                motion(&start, step, &mut to);
                let pushed = if *edges {
                    contact.project(&mut to, &from, &fixed)
                } else {
                    contact.project_vertices(&mut to, &from, &fixed)
                };
                black_box(pushed)
            })
        });
    }
    group.bench_function(BenchmarkId::new("settled", &name), |b| {
        let mut positions = start.clone();
        b.iter(|| black_box(contact.project(&mut positions, &start, &fixed)))
    });
    group.finish();
}

/// The vertices of the faces on top of the stack (the highest layer), off every lower face.
fn top_layer(mesh: &Mesh) -> Vec<usize> {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let layers = kamiori_core::layers::stacking(mesh, &mesh.world_positions(), &stacks).layer;
    let top = layers.iter().copied().max().unwrap_or(0);
    let mut verts: Vec<usize> = mesh
        .face_ids()
        .filter(|f| layers[f.index()] == top)
        .flat_map(|f| mesh.face(f).vertices.iter().map(|v| v.index()).collect::<Vec<_>>())
        .collect();
    let lower: Vec<usize> = mesh
        .face_ids()
        .filter(|f| layers[f.index()] < top)
        .flat_map(|f| mesh.face(f).vertices.iter().map(|v| v.index()).collect::<Vec<_>>())
        .collect();
    verts.retain(|v| !lower.contains(v));
    verts.sort_unstable();
    verts.dedup();
    verts
}

fn contact_steps(c: &mut Criterion) {
    // A 16×16 grid with one more line each way at 1/32: 17×17 = 289 faces; 2, 4, 8, 16 layers.
    for folds in 1..=4 {
        let mesh = stacked(16, &[1.0 / 32.0], folds);
        bench_mesh(c, "contact_step_by_layers", label(&mesh), &mesh);
    }
    // 16 layers: growing meshes (grid lines at every fold line, so every fold is made).
    for n in [8, 16, 20, 32, 100] {
        let mesh = stacked(n, &[], 4);
        bench_mesh(c, "contact_step_by_faces", label(&mesh), &mesh);
    }
}

criterion_group!(benches, contact_steps);
criterion_main!(benches);
