//! Crease-pattern drawing speed: Kraft's bird base (572 edges, from the shared corpus) at 2048 px, drawn to a
//! picture in both styles, drawn and encoded as PNG, and written as SVG. Target: drawing within 50 ms.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use kamiori_core::CreasePattern;
use kamiori_render::cp::{CpOptions, CpStyle, render_pixmap, render_png, render_svg};

/// The image side of every case, in pixels.
const SIZE_PX: u32 = 2048;

fn kraft_bird_base() -> CreasePattern {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold/re-kraft-bird-base.fold");
    let text =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("the corpus should be at {}: {e}", path.display()));
    let json = serde_json::from_str(&text).expect("corpus file is JSON");
    CreasePattern::from_fold_json(&json).expect("the bird base draws")
}

fn bench(c: &mut Criterion) {
    let cp = kraft_bird_base();
    let colors = CpOptions { size_px: SIZE_PX, style: CpStyle::Colors, transparent: false };
    let diagram = CpOptions { style: CpStyle::Diagram, ..colors };
    let mut group = c.benchmark_group("cp_kraft_bird_base_2048px");
    group.sample_size(20);
    group.bench_function("draw_colors", |b| b.iter(|| render_pixmap(black_box(&cp), &colors).expect("draws")));
    group.bench_function("draw_diagram", |b| b.iter(|| render_pixmap(black_box(&cp), &diagram).expect("draws")));
    group.bench_function("draw_and_encode_png", |b| b.iter(|| render_png(black_box(&cp), &colors).expect("draws")));
    group.bench_function("svg", |b| b.iter(|| render_svg(black_box(&cp), &colors).expect("writes")));
    group.bench_function("parse_fold_json", |b| b.iter(kraft_bird_base));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
