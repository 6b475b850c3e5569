//! The flat-state layer solver (`flat::solve`: arrangement, constraints, propagation, search and counting) on the
//! traditional crane (Flat-Folder's `004_traditional_Crane.fold`: 72 faces, 892 pairs, 5 states; Rabbit Ear's
//! `crane-cp.fold`: 59 faces, 838 pairs, 3 states) and the Kraft bird base (328 faces, 5848 pairs, 144 states);
//! targets 2 ms and 50 ms (issue 11). The Rabbit Ear files are read from ../shared/corpus when it is there.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kamiori_core::flat::{SolveOptions, arrangement::Arrangement, constraints::System, solve};

#[path = "../tests/flat_cp/mod.rs"]
mod flat_cp;

fn flat_layers(c: &mut Criterion) {
    let mut group = c.benchmark_group("flat_layers");
    let crane = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures/flat-folder/004_traditional_Crane.fold");
    for name in ["004_traditional_Crane.fold", "re-crane-cp.fold", "re-kraft-bird-base.fold", "re-layers-zipper.fold"] {
        let path =
            if name.starts_with("004") { crane.exists().then(|| crane.clone()) } else { flat_cp::corpus_file(name) };
        let Some(path) = path else {
            eprintln!("skipped: {name} is only in ../shared/corpus");
            continue;
        };
        let input = flat_cp::flat_input(&flat_cp::read_cp(&path));
        let stem = name.trim_end_matches(".fold");
        let faces = input.faces.len();
        group.bench_with_input(BenchmarkId::new(format!("{stem}/solve"), faces), &input, |b, input| {
            b.iter(|| solve(black_box(input), &SolveOptions::default()).expect("solves"))
        });
        group.bench_with_input(BenchmarkId::new(format!("{stem}/arrangement"), faces), &input, |b, input| {
            b.iter(|| Arrangement::build(black_box(input)).expect("arranges"))
        });
        let arrangement = Arrangement::build(&input).expect("arranges");
        group.bench_with_input(BenchmarkId::new(format!("{stem}/constraints"), faces), &input, |b, input| {
            b.iter(|| System::build(black_box(input), &arrangement).expect("constrains"))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = flat_layers
}
criterion_main!(benches);
