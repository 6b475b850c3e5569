//! One offscreen 1024x1024 frame (MSAA 4x, read back) of a model of about 300 faces: a 17x17 grid of creases with
//! three strips folded over or up. On machines without a GPU this measures lavapipe.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kamiori_core::{Document, Script};
use kamiori_render::gpu::{Camera, Offscreen, Overlays, Scene};

/// Cells per side of the crease grid.
const GRID: usize = 17;
const FRAME_PX: [u32; 2] = [1024, 1024];

/// The grid's creases, then the right strip folded over, the top strip over both layers, the left strip up.
fn grid_script() -> String {
    let n = GRID as f64;
    let mut creases = Vec::new();
    for k in 1..GRID {
        let t = k as f64 / n;
        creases.push(format!(r#"{{ "op": "crease", "from": [{t}, 0], "to": [{t}, 1] }}"#));
        creases.push(format!(r#"{{ "op": "crease", "from": [0, {t}], "to": [1, {t}] }}"#));
    }
    let (near, far) = (3.0 / n, 14.0 / n);
    format!(
        r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }}, "steps": [
            {{ "title": "grid", "ops": [{}] }},
            {{ "title": "folds", "ops": [
                {{ "op": "fold", "at": [0.97, 0.5], "angle": 180, "axis": [[{far}, 0], [{far}, 1]] }},
                {{ "op": "fold", "at": [0.5, 0.97], "angle": 180, "axis": [[0, {far}], [1, {far}]], "layers": "all" }},
                {{ "op": "fold", "at": [0.05, 0.5], "angle": 120, "axis": [[{near}, 0], [{near}, 1]], "layers": "all" }}
            ] }} ] }}"#,
        creases.join(",")
    )
}

fn grid_document() -> Document {
    let script = Script::parse(&grid_script()).unwrap_or_else(|e| panic!("the bench script does not parse: {e}"));
    Document::from_script(&script).unwrap_or_else(|e| panic!("the bench script fails: {e}"))
}

fn frame(c: &mut Criterion) {
    let doc = grid_document();
    let scene = Scene::from_model(doc.model(), doc.paper(), doc.thickness());
    let mut offscreen = Offscreen::new().unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{} faces, {} edges, on {}", scene.faces.len(), scene.edges.len(), offscreen.adapter_name());
    let overlays = Overlays::default();
    for view in Camera::VIEW_NAMES {
        let camera = Camera::named(view, scene.sheet_min, scene.sheet_max).unwrap_or_else(|| panic!("{view}"));
        c.bench_function(&format!("frame_1024_{view}"), |b| {
            b.iter(|| offscreen.render(black_box(&scene), &overlays, &camera, FRAME_PX).map(|i| i.pixels.len()))
        });
    }
    c.bench_function("scene_from_model", |b| {
        b.iter(|| Scene::from_model(black_box(doc.model()), doc.paper(), doc.thickness()))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = frame
}
criterion_main!(benches);
