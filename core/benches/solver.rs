//! Solver and creasing speed: one step of each solver mode on N×N crease grids and on a crane-sized model (the
//! `furuta2006` step also in its scalar reference),
//! one crease cut through the crane-sized model, and a whole pinned pull (what the app's live pull preview runs
//! on every pointer move).

use std::hint::black_box;

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec2, DVec3};
use kamiori_core::solver::kinematic::{KinematicParams, Linkage, PointGoal};
use kamiori_core::solver::{FurutaParams, FurutaSolver, RigidParams, RigidSolver};
use kamiori_core::{Document, Layers, Mesh, Op, PaperSpec};
use kamiori_core::{OpContext, cut};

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

/// About 300 faces in several layers: a 16×16 grid with both diagonals, folded in half twice.
fn crane_sized() -> Document {
    let mut doc = grid(16);
    doc.apply(Op::crease([0.0, 0.0], [1.0, 1.0], Layers::All)).expect("diagonal");
    doc.apply(Op::crease([0.0, 1.0], [1.0, 0.0], Layers::All)).expect("diagonal");
    let axis = Some([[0.0, 0.5], [1.0, 0.5]]);
    doc.apply(Op::Fold { at: [0.3, 0.95], angle: 180.0, axis, layers: Layers::All, unfold: false }).expect("fold");
    let axis = Some([[0.5, 0.0], [0.5, 1.0]]);
    doc.apply(Op::Fold { at: [0.95, 0.3], angle: 150.0, axis, layers: Layers::All, unfold: false }).expect("fold");
    doc
}

fn models() -> Vec<(String, Mesh)> {
    let mut out: Vec<(String, Mesh)> =
        [10, 32, 100].iter().map(|&n| (format!("grid{}", n * n), grid(n).model().mesh.clone())).collect();
    let crane = crane_sized().model().mesh.clone();
    out.push((format!("crane{}", crane.face_count()), crane));
    out
}

fn solver_steps(c: &mut Criterion) {
    let models = models();
    let mut group = c.benchmark_group("default_step");
    for (name, mesh) in &models {
        let mut positions = mesh.world_positions();
        let fixed = vec![false; positions.len()];
        let mut solver = RigidSolver::new(mesh, RigidParams::default());
        group.throughput(Throughput::Elements(mesh.face_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(solver.step(&mut positions, &fixed, None)))
        });
    }
    group.finish();
    // The same step without crease memory: what the faces alone cost (the hinges are the rest).
    let mut group = c.benchmark_group("default_step_faces_only");
    for (name, mesh) in &models {
        let mut positions = mesh.world_positions();
        let fixed = vec![false; positions.len()];
        let mut solver = RigidSolver::new(mesh, RigidParams { crease_memory: 0.0, ..RigidParams::default() });
        group.throughput(Throughput::Elements(mesh.face_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(solver.step(&mut positions, &fixed, None)))
        });
    }
    group.finish();
    let mut group = c.benchmark_group("furuta_step");
    for (name, mesh) in &models {
        let mut positions = mesh.world_positions();
        let mut velocities = vec![DVec3::ZERO; positions.len()];
        let fixed = vec![false; positions.len()];
        let mut solver = FurutaSolver::new(mesh, FurutaParams::default());
        group.throughput(Throughput::Elements(solver.spring_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(solver.step(&mut positions, &mut velocities, &fixed, None)))
        });
    }
    group.finish();
    // The scalar reference the lanes are tested against (what `furuta_step` cost before the lanes).
    let mut group = c.benchmark_group("furuta_step_scalar");
    for (name, mesh) in &models {
        let mut positions = mesh.world_positions();
        let mut velocities = vec![DVec3::ZERO; positions.len()];
        let fixed = vec![false; positions.len()];
        let mut solver = FurutaSolver::new(mesh, FurutaParams::default());
        group.throughput(Throughput::Elements(solver.spring_count() as u64));
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(solver.step_scalar(&mut positions, &mut velocities, &fixed, None)))
        });
    }
    group.finish();
}

fn crease_cut(c: &mut Criterion) {
    let crane = crane_sized().model().mesh.clone();
    c.bench_function(&format!("crease_cut/crane{}", crane.face_count()), |b| {
        b.iter_batched(
            || crane.clone(),
            |mut mesh| black_box(cut(&mut mesh, DVec2::new(-0.1, 0.23), DVec2::new(1.1, 0.61), Layers::All, 9)),
            BatchSize::SmallInput,
        )
    });
}

/// A whole `Op::Drag` on a creased grid held by a pin: the far corner lifted a fifth of the sheet.
fn pinned_pull(c: &mut Criterion) {
    let mut group = c.benchmark_group("pinned_pull");
    for n in [4, 8, 16] {
        let mut doc = grid(n);
        doc.apply(Op::Pin { at: [0.2, 0.2] }).expect("pin");
        let model = doc.model().clone();
        let cx = OpContext { mode: doc.solver(), params: doc.params(), step: 1, thickness: doc.thickness() };
        let pull = Op::Drag { at: [0.95, 0.95], to: [0.9, 0.9, 0.2] };
        group.bench_function(BenchmarkId::from_parameter(format!("grid{}", n * n)), |b| {
            b.iter_batched(|| model.clone(), |mut m| black_box(m.apply(&pull, cx)), BatchSize::SmallInput)
        });
    }
    group.finish();
}

/// One kinematic pull step (Gauss-Newton over every face's placement) on a pinned crease grid, the corner pulled
/// as in `pinned_pull`: what each of a pull's at most `PULL_STEPS` steps costs.
fn kinematic_pull_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("kinematic_pull_step");
    for n in [8, 16] {
        let doc = grid(n);
        let mesh = doc.model().mesh.clone();
        let pin = DVec2::new(0.2, 0.2);
        let fixed: Vec<bool> =
            mesh.face_ids().map(|f| kamiori_core::geometry::in_convex(&mesh.face_sheet(f), pin, 1e-9)).collect();
        let corner = DVec2::new(0.95, 0.95);
        let face = mesh.face_ids().find(|&f| kamiori_core::geometry::in_convex(&mesh.face_sheet(f), corner, 1e-9));
        let goal =
            PointGoal { face: face.expect("corner face").index(), sheet: corner, goal: DVec3::new(0.9, 0.9, 0.2) };
        let targets = vec![None; Linkage::new(&mesh, &fixed).joints.len()];
        let params = KinematicParams::default();
        group.bench_function(BenchmarkId::from_parameter(format!("grid{}", n * n)), |b| {
            b.iter_batched(
                || Linkage::new(&mesh, &fixed),
                |mut l| black_box(l.step(&targets, Some(&goal), &params)),
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, solver_steps, crease_cut, pinned_pull, kinematic_pull_step);
criterion_main!(benches);
