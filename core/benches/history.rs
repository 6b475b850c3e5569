//! One history: what a committed gesture costs as the history grows. A 32×32 crease grid (1,024 faces) takes
//! 500 gestures, each a step of its own with a small fold of the last column of faces (up, then back down, so
//! the model keeps its size). Time per commit (one transaction: begin, step, op, commit) is measured at the
//! start and after the 500 steps, over 16 commits (one checkpoint among them, as in use): with that fold, and
//! with a quarter turn of the model (an op that costs next to nothing, so the history's own cost shows); undo
//! of the last 16 gestures after a checkpoint likewise (the first undo takes the model kept from the commit, the
//! others replay up to 15 ops from a checkpoint). The memory
//! the history holds (its checkpoints, counted from their element sizes) is printed before and after.

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use kamiori_core::{Document, Layers, Op, PaperSpec};

/// Grid cells per side: 32 × 32 = 1,024 faces.
const N: usize = 32;
/// Gestures committed between the "start" and the "after" figures.
const STEPS: usize = 500;
/// Commits (and undos) per measured iteration: one checkpoint falls among them.
const BATCH: usize = Document::CHECKPOINT_OPS;

fn grid() -> Document {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    for i in 1..N {
        let t = i as f64 / N as f64;
        doc.apply(Op::crease([t, -0.1], [t, 1.1], Layers::All)).expect("vertical");
        doc.apply(Op::crease([-0.1, t], [1.1, t], Layers::All)).expect("horizontal");
    }
    doc.mark_undo_floor();
    doc
}

/// A gesture maker: the `k`-th gesture into a document.
type Gesture = fn(&mut Document, usize);

/// The `k`-th fold gesture: the last column of faces folded up 20 degrees on even `k`, back down on odd.
fn gesture(doc: &mut Document, k: usize) {
    let x = (N - 1) as f64 / N as f64;
    let angle = if k.is_multiple_of(2) { 20.0 } else { -20.0 };
    let axis = Some([[x, 0.0], [x, 1.0]]);
    one_op(doc, k, Op::Fold { at: [0.995, 0.5], angle, axis, layers: Layers::All, unfold: false });
}

/// A gesture of a quarter turn: next to nothing for the op itself.
fn turn(doc: &mut Document, k: usize) {
    one_op(doc, k, Op::RotateModel { degrees: 90.0 });
}

fn one_op(doc: &mut Document, k: usize, op: Op) {
    doc.begin();
    doc.begin_step(&format!("Step {}", k + 1));
    doc.apply(op).expect("applies");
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
        let kinds: [(&str, Gesture); 2] = [("fold", gesture), ("turn", turn)];
        for (kind, make) in kinds {
            group.bench_function(format!("commit_{kind}_x{BATCH}/{name}"), |b| {
                b.iter_batched(
                    || doc.clone(),
                    |mut d| {
                        for k in 0..BATCH {
                            make(&mut d, k);
                        }
                        black_box(d)
                    },
                    BatchSize::LargeInput,
                )
            });
        }
        group.bench_function(format!("undo_x{BATCH}/{name}"), |b| {
            b.iter_batched(
                || {
                    // Up to a checkpoint, then 16 gestures: the undos replay alike wherever the history stands.
                    let mut d = doc.clone();
                    let ops: usize = d.steps().iter().map(|s| s.ops.len()).sum();
                    let pad = (BATCH - ops % BATCH) % BATCH;
                    for k in 0..pad + BATCH {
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
