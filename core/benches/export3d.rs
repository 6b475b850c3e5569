//! Writing the crane sample (assets/scripts/crane-neck-and-tail.json: the bird base narrowed, neck and tail
//! reverse folded) in 3D: OBJ, STL, and the animated `.glb` (whose frames replay every step's model from the
//! history); and reading that OBJ back as a crease pattern.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kamiori_core::{Document, Frames, Script, Surface, import_obj, to_glb, to_obj, to_stl};

fn crane() -> Document {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/crane-neck-and-tail.json");
    let script = Script::parse(&std::fs::read_to_string(path).expect("crane reads")).expect("crane parses");
    Document::from_script(&script).expect("crane replays")
}

fn export(c: &mut Criterion) {
    let doc = crane();
    let (paper, t) = (doc.paper(), doc.thickness());
    let mut group = c.benchmark_group("export3d_crane");
    group.bench_function("obj", |b| b.iter(|| to_obj(&Surface::of_model(black_box(doc.model()), t), paper, "c.mtl")));
    group.bench_function("stl", |b| b.iter(|| to_stl(&Surface::of_model(black_box(doc.model()), t))));
    group.bench_function("glb_frames", |b| b.iter(|| Frames::of(black_box(&doc), None)));
    let frames = Frames::of(&doc, None);
    group.bench_function("glb_write", |b| b.iter(|| to_glb(black_box(&frames), paper.front, paper.back)));
    let obj = to_obj(&Surface::of_model(doc.model(), t), paper, "c.mtl").obj;
    group.bench_function("obj_import", |b| b.iter(|| import_obj(black_box(&obj)).expect("imports")));
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = export
}
criterion_main!(benches);
