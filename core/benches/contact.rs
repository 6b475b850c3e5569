//! Contact cost per solver step: the projection ([`Contact::project`]: refit the faces, test the vertices that moved
//! against the faces near them) on stacks of 2 to 16 layers of 289 faces, and on a 16-layer stack of growing meshes.
//!
//! Each is measured four ways: `moving`, every vertex moved in the step (a small in-plane shift, back and forth, so
//! nothing is pushed and the near pairs are not rebuilt: the cost of a step in the middle of a settle); `dragging`,
//! as `moving` plus the edge pass that runs while a point is dragged ([`Contact::project_edges`]); `rebuilding`,
//! every vertex moved by a skin ([`kamiori_core::contact::CONTACT_SKIN`]) so that every step finds the near pairs
//! again (the worst case, as in a settle that moves far each step); and `settled`, nothing moved (the cost once a
//! stack has come to rest).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kamiori_core::contact::Contact;
use kamiori_core::{Document, Layers, Mesh, Op, PaperSpec};

/// A unit sheet creased into an n×n grid (plus lines at `extra`, both ways), then folded in half `folds` times
/// (alternating axes): 2^folds layers. The folds need crease lines at 1/2 and 1/4: n a multiple of 4.
fn stacked(n: usize, extra: &[f64], folds: usize) -> Mesh {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for t in (1..n).map(|i| i as f64 / n as f64).chain(extra.iter().copied()) {
        doc.apply(Op::Crease { from: [t, -0.1], to: [t, 1.1], layers: Layers::All }).expect("vertical");
        doc.apply(Op::Crease { from: [-0.1, t], to: [1.1, t], layers: Layers::All }).expect("horizontal");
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

/// The in-plane shift (sheet units) of the `moving` case: far below the near pairs' skin, far above rounding.
const SHIFT: f64 = 1e-6;

fn bench_mesh(c: &mut Criterion, group: &str, name: String, mesh: &Mesh) {
    let Some(mut contact) = Contact::new(mesh, 1e-3) else { return };
    let start = mesh.world_positions();
    let fixed = vec![false; start.len()];
    let mut positions = start.clone();
    positions.iter_mut().for_each(|p| p.x += SHIFT);
    // A first step that moves builds the near pairs.
    contact.project(&mut positions, &start, &fixed);
    contact.project_edges(&mut positions, &start, &fixed);
    let (pairs, edge_pairs) = (contact.near_pair_count(), contact.near_edge_pair_count());
    eprintln!("{group}/{name}: {} vertices, {pairs} near pairs, {edge_pairs} near edge pairs", start.len());
    let mut group = c.benchmark_group(group);
    group.throughput(Throughput::Elements(mesh.face_count() as u64));
    group.bench_function(BenchmarkId::new("moving", &name), |b| {
        let (mut from, mut to) = (start.clone(), start.clone());
        let mut sign = 1.0;
        b.iter(|| {
            // Every vertex moves by SHIFT in the stack's plane (z = 0), alternately forth and back.
            std::mem::swap(&mut from, &mut to);
            sign = -sign;
            to.iter_mut().zip(&start).for_each(|(p, s)| p.x = s.x + sign * SHIFT);
            black_box(contact.project(&mut to, &from, &fixed))
        })
    });
    group.bench_function(BenchmarkId::new("dragging", &name), |b| {
        // As `moving`, with the edge pass a drag adds.
        let (mut from, mut to) = (start.clone(), start.clone());
        let mut sign = 1.0;
        b.iter(|| {
            std::mem::swap(&mut from, &mut to);
            sign = -sign;
            to.iter_mut().zip(&start).for_each(|(p, s)| p.x = s.x + sign * SHIFT);
            black_box(contact.project(&mut to, &from, &fixed) + contact.project_edges(&mut to, &from, &fixed))
        })
    });
    group.bench_function(BenchmarkId::new("rebuilding", &name), |b| {
        // Every vertex moves by a skin each step: every step finds the near pairs again (the worst case).
        let (mut from, mut to) = (start.clone(), start.clone());
        let mut sign = 1.0;
        let jump = kamiori_core::contact::CONTACT_SKIN * mesh.size();
        b.iter(|| {
            std::mem::swap(&mut from, &mut to);
            sign = -sign;
            to.iter_mut().zip(&start).for_each(|(p, s)| p.x = s.x + sign * jump);
            black_box(contact.project(&mut to, &from, &fixed))
        })
    });
    group.bench_function(BenchmarkId::new("settled", &name), |b| {
        let mut positions = start.clone();
        b.iter(|| black_box(contact.project(&mut positions, &start, &fixed)))
    });
    group.finish();
}

fn contact_steps(c: &mut Criterion) {
    // A 16×16 grid with one more line each way at 1/32: 17×17 = 289 faces; 2, 4, 8, 16 layers.
    for folds in 1..=4 {
        let mesh = stacked(16, &[1.0 / 32.0], folds);
        bench_mesh(c, "contact_step_by_layers", label(&mesh), &mesh);
    }
    // 16 layers: growing meshes (grid lines at every fold line, so every fold is made).
    for n in [8, 16, 20, 32] {
        let mesh = stacked(n, &[], 4);
        bench_mesh(c, "contact_step_by_faces", label(&mesh), &mesh);
    }
}

criterion_group!(benches, contact_steps);
criterion_main!(benches);
