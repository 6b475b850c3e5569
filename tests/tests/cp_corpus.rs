//! Every FOLD file of the shared corpus (../shared/corpus/fold, see its MANIFEST.md) becomes a crease pattern and
//! draws, as PNG and SVG; crease patterns keep their coordinates, folded forms unfold isometrically.
//!
//! Refused: none. The five 3D folded forms (fold-box, fold-simple, fold-squaretwist, os-BoxPleatPyramid,
//! re-pleats-angle-3d) and the flat-folded fold-diagonal-folded carry `faces_vertices`, so they are unfolded
//! into their sheets; a folded form without faces is refused (`folded_form_without_faces_is_refused`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use kamiori_core::{Assignment, CreasePattern, CreasePatternError, read_document, to_fold};
use kamiori_render::cp::{CpOptions, CpStyle, render_pixmap, render_svg};
use serde_json::Value;

/// Lengths agree to this fraction of the model's size between a folded form and its unfolding.
const ISOMETRY_EPS: f64 = 1e-5;

/// The files whose key frame is a folded form, unfolded rather than drawn as they stand.
const FOLDED_FORMS: [&str; 6] = [
    "fold-box.fold",
    "fold-diagonal-folded.fold",
    "fold-simple.fold",
    "fold-squaretwist.fold",
    "os-BoxPleatPyramid.fold",
    "re-pleats-angle-3d.fold",
];

/// The shared corpus (all 20 FOLD files) when this checkout has it beside it, else the MIT files copied into
/// tests/fixtures/corpus-mit (a clean clone elsewhere). Tests that need a GPL file say so and pass over it there.
fn corpus_dir() -> PathBuf {
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold");
    if shared.is_dir() { shared } else { Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/corpus-mit") }
}

/// Whether the whole shared corpus is here (not only the MIT copies).
fn have_shared_corpus() -> bool {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold").is_dir()
}

fn corpus_files() -> Vec<PathBuf> {
    let dir = corpus_dir();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("the corpus should be at {}: {e}", dir.display()))
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fold"))
        .collect();
    files.sort();
    files
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).expect("corpus file reads");
    serde_json::from_str(&text).expect("corpus file is JSON")
}

fn name(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// The file's own count of each assignment letter in its key frame.
fn file_counts(json: &Value) -> BTreeMap<char, usize> {
    let mut counts = BTreeMap::new();
    for a in json["edges_assignment"].as_array().into_iter().flatten() {
        let letter = a.as_str().and_then(|s| s.chars().next()).unwrap_or('?');
        *counts.entry(letter.to_ascii_uppercase()).or_default() += 1;
    }
    counts
}

fn pattern_counts(cp: &CreasePattern) -> BTreeMap<char, usize> {
    let mut counts = BTreeMap::new();
    for line in &cp.lines {
        *counts.entry(line.assignment.letter()).or_default() += 1;
    }
    counts
}

fn key_coords(json: &Value) -> Vec<[f64; 3]> {
    let coords = json["vertices_coords"].as_array().expect("coords");
    coords
        .iter()
        .map(|c| {
            let n: Vec<f64> = c.as_array().expect("point").iter().filter_map(Value::as_f64).collect();
            [n[0], n[1], n.get(2).copied().unwrap_or(0.0)]
        })
        .collect()
}

fn key_edges(json: &Value) -> Vec<[usize; 2]> {
    let edges = json["edges_vertices"].as_array().expect("edges");
    edges
        .iter()
        .map(|e| {
            let i = |k: usize| e[k].as_u64().expect("index") as usize;
            [i(0), i(1)]
        })
        .collect()
}

#[test]
fn corpus_is_there() {
    if have_shared_corpus() {
        assert_eq!(corpus_files().len(), 20, "MANIFEST.md lists 20 FOLD files");
    } else {
        eprintln!("../shared/corpus is not beside this checkout: testing the 8 MIT files in tests/fixtures only");
        assert_eq!(corpus_files().len(), 8, "tests/fixtures/corpus-mit holds the 8 MIT FOLD files");
    }
}

#[test]
fn every_corpus_fold_file_draws_as_png_and_svg() {
    let opts = CpOptions { size_px: 128, ..CpOptions::default() };
    for path in corpus_files() {
        let json = read_json(&path);
        let cp = CreasePattern::from_fold_json(&json).unwrap_or_else(|e| panic!("{}: {e}", name(&path)));
        assert_eq!(cp.lines.len(), key_edges(&json).len(), "{}", name(&path));
        assert_eq!(pattern_counts(&cp), file_counts(&json), "{}", name(&path));
        for style in [CpStyle::Colors, CpStyle::Diagram] {
            let opts = CpOptions { style, ..opts };
            let pixmap = render_pixmap(&cp, &opts).unwrap_or_else(|e| panic!("{}: {e}", name(&path)));
            let ink = pixmap.pixels().iter().filter(|p| p.red() < 128 || p.blue() < 128).count();
            assert!(ink > 100, "{}: nothing drawn", name(&path));
            let svg = render_svg(&cp, &opts).unwrap_or_else(|e| panic!("{}: {e}", name(&path)));
            let drawn = cp.lines.iter().filter(|l| l.assignment != Assignment::Join).count();
            assert_eq!(svg.matches("<line ").count(), drawn, "{}", name(&path));
        }
    }
}

#[test]
fn crease_patterns_keep_their_coordinates() {
    for path in corpus_files() {
        if FOLDED_FORMS.contains(&name(&path).as_str()) {
            continue;
        }
        let json = read_json(&path);
        let cp = CreasePattern::from_fold_json(&json).expect("draws");
        let coords = key_coords(&json);
        for (line, [a, b]) in cp.lines.iter().zip(key_edges(&json)) {
            assert_eq!([line.a.x, line.a.y], [coords[a][0], coords[a][1]], "{}", name(&path));
            assert_eq!([line.b.x, line.b.y], [coords[b][0], coords[b][1]], "{}", name(&path));
        }
    }
}

#[test]
fn folded_forms_unfold_keeping_every_edge_length() {
    for file in FOLDED_FORMS {
        let path = corpus_dir().join(file);
        if !path.exists() {
            eprintln!("skipped: {file} is only in ../shared/corpus");
            continue;
        }
        let json = read_json(&path);
        let cp = CreasePattern::from_fold_json(&json).expect("unfolds");
        let coords = key_coords(&json);
        let size = cp.bounds().expect("bounds").size();
        for (line, [a, b]) in cp.lines.iter().zip(key_edges(&json)) {
            let folded = coords[a].iter().zip(&coords[b]).map(|(p, q)| (p - q) * (p - q)).sum::<f64>().sqrt();
            let flat = line.a.distance(line.b);
            assert!(
                (folded - flat).abs() <= ISOMETRY_EPS * size,
                "{file}: edge {a}-{b} is {folded} folded and {flat} unfolded"
            );
        }
    }
}

#[test]
fn flat_folded_diagonal_unfolds_to_its_crease_pattern() {
    // fold-convert wrote the answer beside the folded form, as `vertices_flatUnfoldCoords`.
    let json = read_json(&corpus_dir().join("fold-diagonal-folded.fold"));
    let cp = CreasePattern::from_fold_json(&json).expect("unfolds");
    let unfolded = json["vertices_flatUnfoldCoords"].as_array().expect("answer");
    for (line, [a, b]) in cp.lines.iter().zip(key_edges(&json)) {
        for (got, v) in [(line.a, a), (line.b, b)] {
            let want = glam::DVec2::new(unfolded[v][0].as_f64().expect("x"), unfolded[v][1].as_f64().expect("y"));
            assert!(got.distance(want) < 1e-12, "vertex {v}: {got} vs {want}");
        }
    }
}

#[test]
fn unfolded_square_sheets_come_out_axis_aligned() {
    for file in ["fold-squaretwist.fold", "os-BoxPleatPyramid.fold"] {
        let json = read_json(&corpus_dir().join(file));
        let cp = CreasePattern::from_fold_json(&json).expect("unfolds");
        let b = cp.bounds().expect("bounds");
        let e = b.extent();
        assert!((e.x - e.y).abs() < ISOMETRY_EPS * e.x, "{file}: {e}");
        assert!(b.min.length() < 1e-9, "{file}: lower left at {}", b.min);
    }
}

#[test]
fn folded_form_without_faces_is_refused() {
    let mut json = read_json(&corpus_dir().join("fold-box.fold"));
    json.as_object_mut().expect("object").remove("faces_vertices");
    let err = CreasePattern::from_fold_json(&json).expect_err("refused");
    assert_eq!(err, CreasePatternError::FoldedWithoutFaces { what: "3D folded form" });
}

#[test]
fn key_frame_is_drawn_not_the_folded_frames() {
    // re-blintz-frames (GPL, in the shared corpus only) has a crease-pattern key frame and 32 folded frames.
    if !have_shared_corpus() {
        eprintln!("skipped: re-blintz-frames.fold is only in ../shared/corpus");
        return;
    }
    let json = read_json(&corpus_dir().join("re-blintz-frames.fold"));
    let cp = CreasePattern::from_fold_json(&json).expect("draws");
    let b = cp.bounds().expect("bounds");
    assert_eq!((b.min, b.max), (glam::DVec2::ZERO, glam::DVec2::ONE));
}

#[test]
fn kamiori_scripts_in_assets_draw() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).expect("assets/scripts").flatten() {
        let path = entry.path();
        let text = std::fs::read_to_string(&path).expect("reads");
        let doc = read_document(&text).unwrap_or_else(|e| panic!("{}: {e}", name(&path)));
        for s in 0..doc.steps().len() {
            let cp = CreasePattern::from_mesh(&doc.model_after_step(s).mesh);
            assert!(cp.count(Assignment::Border) >= 3, "{} step {}", name(&path), s + 1);
            render_pixmap(&cp, &CpOptions { size_px: 64, ..CpOptions::default() }).expect("draws");
        }
        seen += 1;
    }
    assert!(seen > 0, "no scripts in {}", dir.display());
}

#[test]
fn kamiori_fold_output_reads_back_as_the_same_pattern() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/fold-in-quarters.json");
    let doc = read_document(&std::fs::read_to_string(&path).expect("reads")).expect("replays");
    let from_mesh = CreasePattern::from_mesh(&doc.model().mesh);
    let from_fold = CreasePattern::from_fold_json(&to_fold(&doc)).expect("draws");
    assert_eq!(from_fold.lines.len(), from_mesh.lines.len());
    for (f, m) in from_fold.lines.iter().zip(&from_mesh.lines) {
        assert_eq!((f.a, f.b, f.assignment), (m.a, m.b, m.assignment));
    }
}
