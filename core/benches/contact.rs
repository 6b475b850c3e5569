//! Contact cost per solver step: the projection ([`Contact::project`]: refit the BVH, test every vertex against the
//! faces it may meet) on stacks of 2 to 16 layers of about 300 faces, and on a 16-layer stack of growing meshes.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kamiori_core::contact::Contact;
use kamiori_core::{Document, Layers, Mesh, Op, PaperSpec};

/// A unit sheet creased into an n×n grid, then folded in half `folds` times (alternating axes): 2^folds layers.
fn stacked(n: usize, folds: usize) -> Mesh {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for i in 1..n {
        let t = i as f64 / n as f64;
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

fn bench_mesh(c: &mut Criterion, group: &str, name: String, mesh: &Mesh) {
    let Some(mut contact) = Contact::new(mesh, 1e-3) else { return };
    let start = mesh.world_positions();
    let fixed = vec![false; start.len()];
    let mut group = c.benchmark_group(group);
    group.throughput(Throughput::Elements(mesh.face_count() as u64));
    group.bench_function(BenchmarkId::from_parameter(name), |b| {
        let mut positions = start.clone();
        b.iter(|| black_box(contact.project(&mut positions, &start, &fixed)))
    });
    group.finish();
}

fn contact_steps(c: &mut Criterion) {
    // A 16×16 grid, ~256 faces before the folds cut any: 2, 4, 8, 16 layers.
    for folds in 1..=4 {
        let mesh = stacked(16, folds);
        bench_mesh(c, "contact_step_by_layers", label(&mesh), &mesh);
    }
    // 16 layers: growing meshes (grid lines at every fold line, so every fold is made).
    for n in [8, 16, 20, 32] {
        let mesh = stacked(n, 4);
        bench_mesh(c, "contact_step_by_faces", label(&mesh), &mesh);
    }
}

criterion_group!(benches, contact_steps);
criterion_main!(benches);
