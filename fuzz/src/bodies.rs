//! The bodies of Kamiori's fuzz targets, shared by the `cargo fuzz` targets (fuzz/fuzz_targets/) and the stable
//! smoke test that runs them over the seed corpus and deterministic mutations (core/tests/fuzz_smoke.rs, which
//! includes this file by path). Each body takes any bytes and must return without panicking; what it checks
//! beyond that is said at each.

use kamiori_core::{
    CreasePattern, Document, Layers, Op, Script, TurnAxis, import_cp, import_fold, import_opx, import_svg,
    read_document,
};

/// Every target: its name (as `cargo fuzz run NAME` and tools/fuzz.sh take it), its body, and the seed folders
/// (relative to the repository root) whose files seed it, with the file endings it takes from them.
pub const TARGETS: &[Target] = &[
    Target {
        name: "script",
        body: script,
        seeds: &[
            ("assets/scripts", "json"),
            ("tests/fixtures/v2-scripts", "json"),
            ("fuzz/regressions/script", "json"),
        ],
    },
    Target { name: "fold", body: fold, seeds: &[("../shared/corpus/fold", "fold"), ("fuzz/regressions/fold", "fold")] },
    // fuzz/regressions/TARGET holds inputs a fuzz run once found failing (kept as seeds, so CI replays them).
    Target { name: "cp", body: cp, seeds: &[("../shared/corpus/cp", "cp"), ("fuzz/regressions/cp", "cp")] },
    Target { name: "opx", body: opx, seeds: &[("../shared/corpus/cp", "opx"), ("fuzz/regressions/opx", "opx")] },
    Target {
        name: "svg",
        body: svg,
        seeds: &[("../shared/corpus/svg", "svg"), ("tests/fixtures/origami-simulator", "svg")],
    },
    Target { name: "ops", body: ops, seeds: &[] },
];

/// One fuzz target.
pub struct Target {
    pub name: &'static str,
    pub body: fn(&[u8]),
    pub seeds: &'static [(&'static str, &'static str)],
}

/// A fold script: parsed, replayed, and its replayed model's mesh valid.
pub fn script(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(script) = Script::parse(text) else { return };
    if let Ok(doc) = Document::from_script(&script) {
        assert_valid(&doc);
        // What a document writes, it reads back.
        let again = Script::parse(&doc.script().to_json()).expect("a replayed script reads back");
        assert_eq!(again.steps.len(), script.steps.len());
    }
}

/// Any FOLD file: as a crease pattern, as an import, and opened as a document.
pub fn fold(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(value) = serde_json::from_str::<serde_json::Value>(text) else { return };
    let _ = CreasePattern::from_fold_json(&value);
    if let Ok(imported) = import_fold(&value) {
        let _ = Document::new(imported.paper);
    }
    open(text);
}

/// ORIPA / Oriedita `.cp`.
pub fn cp(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(imported) = import_cp(text) {
        let _ = Document::new(imported.paper);
    }
}

/// ORIPA `.opx`.
pub fn opx(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(imported) = import_opx(text) {
        let _ = Document::new(imported.paper);
    }
    open(text);
}

/// An Origami Simulator SVG crease pattern (also read by `open`).
pub fn svg(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(imported) = import_svg(text) {
        let _ = Document::new(imported.paper);
    }
}

/// A sequence of ops (with undo and redo) on a square sheet, read from the bytes 5 at a time: a kind and four
/// coordinates. The mesh stays valid after every op that succeeds, and after every undo and redo.
pub fn ops(data: &[u8]) {
    let Ok(mut doc) = Document::new(Default::default()) else { return };
    for chunk in data.chunks_exact(5).take(24) {
        let c = |i: usize| f64::from(chunk[i]) / 200.0 - 0.1;
        let (p, q) = ([c(1), c(2)], [c(3), c(4)]);
        let op = match chunk[0] % 12 {
            0 | 1 => Op::crease(p, q, if chunk[0] & 16 == 0 { Layers::All } else { Layers::Top }),
            2 | 3 => Op::Fold {
                at: p,
                angle: (f64::from(chunk[3]) - 128.0) * 1.5,
                axis: None,
                layers: Layers::Top,
                unfold: chunk[4] & 1 == 1,
            },
            4 => Op::TurnOver { axis: if chunk[1] & 1 == 0 { TurnAxis::Vertical } else { TurnAxis::Horizontal } },
            5 => Op::RotateModel { degrees: f64::from(chunk[1]) * 3.0 },
            6 => Op::Pin { at: p },
            7 => Op::Unpin { at: p },
            8 => Op::Valley { from: p, to: q, at: [c(2), c(1)], layers: Default::default() },
            9 => Op::Mountain { from: p, to: q, at: [c(2), c(1)], layers: Default::default() },
            10 => {
                doc.undo();
                assert_valid(&doc);
                continue;
            }
            _ => {
                let _ = doc.redo();
                assert_valid(&doc);
                continue;
            }
        };
        if doc.apply(op).is_ok() {
            assert_valid(&doc);
        }
    }
}

/// Opening any text as a document (the format told by content) never panics.
fn open(text: &str) {
    if let Ok(doc) = read_document(text) {
        assert_valid(&doc);
    }
}

fn assert_valid(doc: &Document) {
    if let Err(e) = doc.model().mesh.validate() {
        panic!("the mesh broke: {e}");
    }
}
