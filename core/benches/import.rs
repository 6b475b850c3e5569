//! Opening crease patterns as pre-creased sheets: parse, planarise, build the mesh (`fold_file::read_document`).
//! The Kraft bird base (572 FOLD edges) is the largest real pattern in the shared corpus; the Oriedita bird base
//! is a small one; the box-pleated pyramid (5304 edges, an unfolded 3D form) is a stress case; Origami
//! Simulator's traditional crane and waterbomb tessellation are the corpus's largest SVGs (issue 13: <= 20 ms).

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kamiori_core::read_document;

/// The file in ../shared/corpus, else in the project's MIT fixtures; `None` when neither has it.
fn corpus_file(entry: &str) -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let name = Path::new(entry).file_name()?;
    [root.join("../../shared/corpus").join(entry), root.join("../tests/fixtures/corpus-mit").join(name)]
        .into_iter()
        .find(|p| p.is_file())
}

fn import(c: &mut Criterion) {
    let mut group = c.benchmark_group("import");
    let entries = [
        "fold/re-kraft-bird-base.fold",
        "cp/oe-birdbase.cp",
        "fold/os-BoxPleatPyramid.fold",
        // The largest corpus SVG by bytes (11 kB, 88 elements) and by planarised edges (524).
        "svg/os-traditionalCrane.svg",
        "svg/os-waterbomb.svg",
    ];
    for entry in entries {
        let Some(path) = corpus_file(entry) else {
            eprintln!("skipped: {entry} is only in ../shared/corpus");
            continue;
        };
        let text = std::fs::read_to_string(&path).expect("corpus file reads");
        let edges = read_document(&text).expect("imports").model().mesh.edge_count();
        let id = BenchmarkId::new(Path::new(entry).file_stem().and_then(|s| s.to_str()).unwrap_or(entry), edges);
        group.bench_with_input(id, &text, |b, text| b.iter(|| read_document(black_box(text)).expect("imports")));
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = import
}
criterion_main!(benches);
