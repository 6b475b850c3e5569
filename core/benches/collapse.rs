//! Collapse (issue 13): the Kraft bird base (245 vertices, 328 faces, 144 flat states) from the flat sheet to
//! flat with its layers solved, target 1 s; one slider frame (collapse at 50 %) of Origami Simulator's
//! BoxPleatPyramid (5,304 edges, 2,601 faces), target 16 ms of solver time. Both time `kamiori_core::collapse` on
//! the imported sheet (the document's copy and history are left out). Files from ../shared/corpus, else the MIT
//! fixtures.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use kamiori_core::{Mesh, SolverParams, collapse, read_document};

fn sheet(name: &str) -> Option<Mesh> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let path = [root.join("../../shared/corpus/fold").join(name), root.join("../tests/fixtures/corpus-mit").join(name)]
        .into_iter()
        .find(|p| p.exists())?;
    let doc = read_document(&std::fs::read_to_string(path).ok()?).ok()?;
    Some(doc.model().mesh.clone())
}

fn collapse_bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("collapse");
    group.sample_size(10);
    let params = SolverParams { contact_thickness: Some(0.001), ..SolverParams::default() };
    match sheet("re-kraft-bird-base.fold") {
        Some(mesh) => group.bench_function("kraft-bird-base/100", |b| {
            b.iter(|| {
                let mut m = mesh.clone();
                collapse(black_box(&mut m), 100.0, 0, &params).expect("collapses")
            })
        }),
        None => {
            eprintln!("skipped: re-kraft-bird-base.fold is only in ../shared/corpus");
            &mut group
        }
    };
    if let Some(mesh) = sheet("os-BoxPleatPyramid.fold") {
        group.bench_function("box-pleat-pyramid/50", |b| {
            b.iter(|| {
                let mut m = mesh.clone();
                collapse(black_box(&mut m), 50.0, 0, &params).expect("collapses")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, collapse_bench);
criterion_main!(benches);
