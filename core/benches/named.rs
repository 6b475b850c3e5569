//! Named folds (script version 2) on flat models: one fold's whole cost (flap, creases, motion, the layer solve and
//! its check) on the bird base and on the crane so far (issue 11's target: 5 ms on a crane-sized model), and
//! folding a square in half through all layers n times (`layers: all`); and the crane's tail reverse fold played as
//! 15 frames of motion.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kamiori_core::{Document, FlapLayers, Op, PaperSpec, Script};

fn sample(name: &str) -> Document {
    let path = format!("{}/../assets/scripts/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("sample");
    Document::from_script(&Script::parse(&text).expect("parses")).expect("replays")
}

/// The square folded in half `n` times through all layers, alternating the direction.
fn halved(n: usize) -> Document {
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    let (mut w, mut h) = (1.0f64, 1.0f64);
    for i in 0..n {
        let op = if i % 2 == 0 {
            w /= 2.0;
            Op::Valley { from: [w, 0.0], to: [w, h], at: [w * 1.5, h / 2.0], layers: FlapLayers::ALL }
        } else {
            h /= 2.0;
            Op::Valley { from: [0.0, h], to: [w, h], at: [w / 2.0, h * 1.5], layers: FlapLayers::ALL }
        };
        doc.apply(op).expect("folds");
    }
    doc
}

fn named(c: &mut Criterion) {
    let mut group = c.benchmark_group("named");
    group.sample_size(10);
    // The crane's first narrowing fold, made on the bird base turned legs down (62 faces after it).
    let crane = sample("crane-neck-and-tail.json");
    let narrowing = crane.steps().iter().find(|s| s.title.starts_with("Valley fold the lower edges")).expect("step");
    let mut before = sample("bird-base.json");
    before.apply(Op::RotateModel { degrees: 45.0 }).expect("turns");
    let op = narrowing.ops[0].clone();
    let faces = before.model().mesh.face_count();
    group.bench_with_input(BenchmarkId::new("valley on the bird base", faces), &op, |b, op| {
        b.iter(|| black_box(before.clone()).apply(op.clone()).expect("folds"))
    });
    // The tail's reverse fold on the crane after the neck's (the last step of the sample).
    let mut script = crane.script().clone();
    let last = script.steps.pop().expect("a last step");
    let neck = Document::from_script(&script).expect("replays");
    let faces = neck.model().mesh.face_count();
    group.bench_with_input(BenchmarkId::new("reverse on the crane", faces), &last.ops[0], |b, op| {
        b.iter(|| black_box(neck.clone()).apply(op.clone()).expect("folds"))
    });
    // The same reverse fold played as an animation (`named::fold_frames`, as the timeline and `kamiori animate`
    // play it): 15 frames, so a frame's solver time is this over 15 (issue 12's target: 2 ms a frame).
    let mut tail = neck.clone();
    tail.apply(last.ops[0].clone()).expect("folds");
    let (from, to) = (neck.model().mesh.clone(), tail.model().mesh.clone());
    group.bench_function(BenchmarkId::new("15 frames of the reverse on the crane", faces), |b| {
        b.iter(|| black_box(kamiori_core::named::fold_frames(&from, &to, 15)).expect("frames"))
    });
    // The frog base's first petal: the kite in front of the squashed preliminary base, a flap of two halves each
    // folded in half (its line crosses the kite; 16 layers there).
    let frog = sample("frog-base.json");
    let mut script = frog.script().clone();
    let petal_step = script.steps.iter().position(|s| s.title.starts_with("Petal fold the kite")).expect("step");
    let petal = script.steps[petal_step].ops[0].clone();
    script.steps.truncate(petal_step);
    let squashed = Document::from_script(&script).expect("replays");
    let faces = squashed.model().mesh.face_count();
    group.bench_with_input(BenchmarkId::new("petal of the frog base's kite", faces), &petal, |b, op| {
        b.iter(|| black_box(squashed.clone()).apply(op.clone()).expect("folds"))
    });
    for n in [4usize, 6, 8, 9] {
        let doc = halved(n - 1);
        let (w, h) = if n % 2 == 1 {
            (0.5f64.powi((n / 2) as i32), 0.5f64.powi((n / 2) as i32))
        } else {
            (0.5f64.powi((n / 2) as i32), 0.5f64.powi((n / 2 - 1) as i32))
        };
        let op = if (n - 1) % 2 == 0 {
            Op::Valley { from: [w / 2.0, 0.0], to: [w / 2.0, h], at: [w * 0.75, h / 2.0], layers: FlapLayers::ALL }
        } else {
            Op::Valley { from: [0.0, h / 2.0], to: [w, h / 2.0], at: [w / 2.0, h * 0.75], layers: FlapLayers::ALL }
        };
        let layers = 1usize << (n - 1);
        group.bench_with_input(BenchmarkId::new("in half through all layers", layers), &op, |b, op| {
            b.iter(|| black_box(doc.clone()).apply(op.clone()).expect("folds"))
        });
    }
    group.finish();
}

criterion_group!(benches, named);
criterion_main!(benches);
