//! One history: what a committed gesture costs as the history grows. A 32×32 crease grid (1,024 faces) takes
//! 500 gestures, each a step of its own with a small fold of the last column of faces (up, then back down, so
//! the model keeps its size). Time per commit (one transaction: begin, step, fold, commit) is measured at the
//! start and after the 500 steps, over 16 commits (one checkpoint among them, as in use), and undo likewise;
//! the memory the history holds (its checkpoints, counted from their element sizes) is printed before and after.

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use kamiori_core::{Document, Layers, Op, PaperSpec};

/// Grid cells per side: 32 × 32 = 1,024 faces.
const N: usize = 32;
/// Gestures committed before the "after" figures.
const STEPS: usize = 500;
/// Commits (and undos) per measured iteration: one checkpoint falls among them.
const BATCH: usize = Document::CHECKPOINT_OPS;

fn grid() -> Document {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for i in 1..N {
        let t = i as f64 / N as f64;
        doc.apply(Op::Crease { from: [t, -0.1], to: [t, 1.1], layers: Layers::All }).expect("vertical");
        doc.apply(Op::Crease { from: [-0.1, t], to: [1.1, t], layers: Layers::All }).expect("horizontal");
    }
    doc.mark_undo_floor();
    doc
}

/// The `k`-th gesture: the last column of faces folded up 20 degrees on even `k`, back down on odd.
fn gesture(doc: &mut Document, k: usize) {
    let x = (N - 1) as f64 / N as f64;
    let angle = if k.is_multiple_of(2) { 20.0 } else { -20.0 };
    doc.begin();
    doc.begin_step(&format!("Step {}", k + 1));
    doc.apply(Op::Fold {
        at: [0.995, 0.5],
        angle,
        axis: Some([[x, 0.0], [x, 1.0]]),
        layers: Layers::All,
        unfold: false,
    })
    .expect("fold");
    doc.commit();
}

fn report(name: &str, doc: &Document) {
    let s = doc.history_stats();
    let model = s.model_bytes;
    let ops: usize = doc.steps().iter().map(|st| st.ops.len()).sum();
    eprintln!(
        "history {name}: {} faces, {} steps, {ops} ops, {} undo entries, {} checkpoints holding {:.1} KiB \
         (one model: {:.1} KiB; a snapshot per op would hold {:.1} MiB)",
        doc.model().mesh.face_count(),
        doc.steps().len(),
        s.groups,
        s.checkpoints,
        s.checkpoint_bytes as f64 / 1024.0,
        model as f64 / 1024.0,
        (ops * model) as f64 / (1024.0 * 1024.0),
    );
}

fn bench(c: &mut Criterion) {
    let start = grid();
    let mut after = start.clone();
    for k in 0..STEPS {
        gesture(&mut after, k);
    }
    report("at the start", &start);
    report(&format!("after {STEPS} steps"), &after);
    let mut group = c.benchmark_group("history");
    group.sample_size(10);
    for (name, doc) in [("start", &start), ("after_500_steps", &after)] {
        group.bench_function(format!("commit_x{BATCH}/{name}"), |b| {
            b.iter_batched(
                || doc.clone(),
                |mut d| {
                    for k in 0..BATCH {
                        gesture(&mut d, k);
                    }
                    black_box(d)
                },
                BatchSize::LargeInput,
            )
        });
        group.bench_function(format!("undo_x{BATCH}/{name}"), |b| {
            b.iter_batched(
                || {
                    let mut d = doc.clone();
                    for k in 0..BATCH {
                        gesture(&mut d, k);
                    }
                    d
                },
                |mut d| {
                    for _ in 0..BATCH {
                        assert!(d.undo());
                    }
                    black_box(d)
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
