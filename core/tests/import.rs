//! Crease patterns of other tools open as pre-creased sheets: every .cp / .opx of the corpus (../shared/corpus/cp,
//! or the MIT copies in tests/fixtures/corpus-mit), and foreign FOLD crease patterns. Counts are checked against
//! the corpus MANIFEST.md (planarised V/E/F and assignments); the sheets validate, fold, and reopen from their
//! saved script unchanged.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use glam::DVec2;
use kamiori_core::{
    Assignment, CreasePattern, Document, EdgeKind, Layers, Op, edge_folds, read_document, read_document_with_notes,
};

/// The shared corpus beside this checkout, else the MIT files copied into the project's fixtures.
fn corpus() -> (PathBuf, bool) {
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus");
    if shared.join("cp").is_dir() {
        (shared, true)
    } else {
        (Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/corpus-mit"), false)
    }
}

/// Where a corpus file named in MANIFEST.md (`cp/x.cp`, `fold/x.fold`) lies: the fixtures keep them flat.
fn corpus_path(entry: &str) -> PathBuf {
    let (dir, shared) = corpus();
    if shared { dir.join(entry) } else { dir.join(Path::new(entry).file_name().expect("file name")) }
}

/// One MANIFEST.md row: the file and its counts.
#[derive(Debug)]
struct Row {
    file: String,
    vef: [usize; 3],
    assignments: BTreeMap<char, usize>,
}

fn manifest() -> Vec<Row> {
    let (dir, _) = corpus();
    let text = std::fs::read_to_string(dir.join("MANIFEST.md")).expect("MANIFEST.md");
    text.lines()
        .filter(|l| l.starts_with("| cp/") || l.starts_with("| fold/") || l.starts_with("| svg/"))
        .map(|l| {
            let cols: Vec<&str> = l.split('|').map(str::trim).collect();
            let vef: Vec<usize> = cols[7].split('/').map(|n| n.parse().expect("count")).collect();
            let assignments = cols[8]
                .split_whitespace()
                .map(|w| (w.chars().next().expect("letter"), w[1..].parse().expect("count")))
                .collect();
            Row { file: cols[1].to_string(), vef: [vef[0], vef[1], vef[2]], assignments }
        })
        .collect()
}

fn cp_rows() -> Vec<Row> {
    let rows: Vec<Row> = manifest().into_iter().filter(|r| r.file.starts_with("cp/")).collect();
    rows.into_iter().filter(|r| corpus_path(&r.file).exists()).collect()
}

fn open(entry: &str) -> Document {
    let text = std::fs::read_to_string(corpus_path(entry)).expect("reads");
    read_document(&text).unwrap_or_else(|e| panic!("{entry}: {e}"))
}

/// Vertices, edges and faces of the planarised pattern: facet edges (convex splits) are not the pattern's, and
/// each adds one face.
fn pattern_counts(doc: &Document) -> [usize; 3] {
    let mesh = &doc.model().mesh;
    let facets = mesh.edges().filter(|(_, e)| e.kind == EdgeKind::Facet).count();
    [mesh.vertex_count(), mesh.edge_count() - facets, mesh.face_count() - facets]
}

fn assignment_counts(doc: &Document) -> BTreeMap<char, usize> {
    let mut counts = BTreeMap::new();
    let mesh = &doc.model().mesh;
    for (line, (_, edge)) in CreasePattern::from_mesh(mesh).lines.iter().zip(mesh.edges()) {
        if edge.kind != EdgeKind::Facet {
            *counts.entry(line.assignment.letter()).or_default() += 1;
        }
    }
    counts
}

/// Interior vertices checked for Maekawa's |M - V| = 2 (planned assignments), or the first that fails.
fn maekawa(doc: &Document) -> Result<usize, String> {
    let mesh = &doc.model().mesh;
    let mut checked = 0;
    for (id, _) in mesh.vertices() {
        let around: Vec<_> = mesh.edges().filter(|(_, e)| e.ends.contains(&id)).map(|(_, e)| *e).collect();
        if around.iter().any(|e| e.kind == EdgeKind::Border) {
            continue;
        }
        let count = |a| around.iter().filter(|e| e.planned == Some(a)).count() as i64;
        let (m, v) = (count(Assignment::Mountain), count(Assignment::Valley));
        if (m - v).abs() != 2 {
            return Err(format!("vertex {} at {}: {m} M, {v} V", id.index(), mesh.vertex(id).sheet));
        }
        checked += 1;
    }
    Ok(checked)
}

#[test]
fn the_corpus_crease_patterns_are_there() {
    let (_, shared) = corpus();
    let expected = if shared { 7 } else { 2 };
    assert_eq!(cp_rows().len(), expected, "MANIFEST.md's cp/ rows with their files (shared corpus: {shared})");
}

#[test]
fn every_corpus_crease_pattern_opens_with_the_manifest_counts() {
    for row in cp_rows() {
        let text = std::fs::read_to_string(corpus_path(&row.file)).expect("reads");
        let (doc, notes) = read_document_with_notes(&text).unwrap_or_else(|e| panic!("{}: {e}", row.file));
        assert_eq!(pattern_counts(&doc), row.vef, "{}: V/E/F (notes: {notes:?})", row.file);
        assert_eq!(assignment_counts(&doc), row.assignments, "{}", row.file);
        let mesh = &doc.model().mesh;
        mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", row.file));
        let area: f64 = mesh.face_ids().map(|f| mesh.face_area(f)).sum();
        assert!((area - 1.0).abs() < 1e-9, "{}: a square sheet of side 1 has area 1, faces add up to {area}", row.file);
        let b = CreasePattern::from_mesh(mesh).bounds().expect("bounds");
        assert!(b.min.length() < 1e-12 && (b.size() - 1.0).abs() < 1e-12, "{}: normalised, {b:?}", row.file);
    }
}

#[test]
fn maekawa_holds_at_the_interior_vertices_of_the_flat_foldable_bases() {
    let bases = [
        "cp/oe-birdbase.cp",
        "cp/re-bird-base.cp",
        "cp/re-bird-base.opx",
        "cp/re-square-fish.cp",
        "cp/oripa-crane_base_mitani.opx",
    ];
    for entry in bases {
        if !corpus_path(entry).exists() {
            eprintln!("skipped: {entry} is only in ../shared/corpus");
            continue;
        }
        let checked = maekawa(&open(entry)).unwrap_or_else(|e| panic!("{entry}: {e}"));
        assert!(checked >= 1, "{entry}: no interior vertex");
    }
}

#[test]
fn the_bird_base_cp_and_opx_open_as_the_same_sheet() {
    if !corpus_path("cp/re-bird-base.opx").exists() {
        eprintln!("skipped: the Rabbit Ear bird base is only in ../shared/corpus");
        return;
    }
    let lines = |doc: &Document| {
        let mut l: Vec<_> = CreasePattern::from_mesh(&doc.model().mesh)
            .lines
            .iter()
            .map(|l| {
                let (a, b) = if (l.a.x, l.a.y) < (l.b.x, l.b.y) { (l.a, l.b) } else { (l.b, l.a) };
                let r = |p: DVec2| [(p.x * 1e9).round() as i64, (p.y * 1e9).round() as i64];
                (r(a), r(b), l.assignment)
            })
            .collect();
        l.sort();
        l
    };
    assert_eq!(lines(&open("cp/re-bird-base.cp")), lines(&open("cp/re-bird-base.opx")));
}

#[test]
fn imported_sheets_reopen_from_their_saved_script_identically() {
    for row in cp_rows() {
        let doc = open(&row.file);
        let text = doc.script().to_json();
        let again = read_document(&text).unwrap_or_else(|e| panic!("{}: reopening: {e}", row.file));
        let (m, n) = (&doc.model().mesh, &again.model().mesh);
        assert_eq!(pattern_counts(&again), pattern_counts(&doc), "{}", row.file);
        for ((_, a), (_, b)) in m.vertices().zip(n.vertices()) {
            assert!(a.sheet.distance(b.sheet) < 1e-12, "{}: {} vs {}", row.file, a.sheet, b.sheet);
        }
        let edges =
            |mesh: &kamiori_core::Mesh| mesh.edges().map(|(_, e)| (e.ends, e.kind, e.planned)).collect::<Vec<_>>();
        assert_eq!(edges(m), edges(n), "{}", row.file);
        let faces = |mesh: &kamiori_core::Mesh| mesh.faces().map(|(_, f)| f.vertices.clone()).collect::<Vec<_>>();
        assert_eq!(faces(m), faces(n), "{}", row.file);
        // The script itself agrees to the last bits (serde_json's number parsing may differ in the last ulp).
        let creases = |d: &Document| d.paper().creases.clone().expect("creases");
        for (a, b) in creases(&doc).iter().zip(creases(&again)) {
            let gap = DVec2::from(a.from).distance(DVec2::from(b.from)) + DVec2::from(a.to).distance(DVec2::from(b.to));
            assert!(gap < 1e-15 && a.assignment == b.assignment, "{}: {a:?} vs {b:?}", row.file);
        }
    }
}

#[test]
fn the_imported_bird_base_folds_along_its_valley_diagonal() {
    let mut doc = open("cp/oe-birdbase.cp");
    // The file's valley diagonal runs from its (200, -200) to (-200, 200), y down: sheet (1, 1) to (0, 0).
    let diagonal = CreasePattern::from_mesh(&doc.model().mesh)
        .lines
        .iter()
        .filter(|l| l.assignment == Assignment::Valley && (l.a.x - l.a.y).abs() < 1e-9 && (l.b.x - l.b.y).abs() < 1e-9)
        .count();
    assert_eq!(diagonal, 2, "the valley diagonal, in two pieces at the centre");
    let fold = Op::Fold {
        at: [0.1, 0.6],
        angle: 180.0,
        axis: Some([[0.0, 0.0], [1.0, 1.0]]),
        layers: Layers::Top,
        unfold: false,
    };
    doc.begin_step("Valley fold on the diagonal");
    doc.apply(fold).unwrap_or_else(|e| panic!("folds: {e}"));
    let mesh = &doc.model().mesh;
    mesh.validate().expect("valid");
    let corner = mesh.vertices().find(|(_, v)| v.sheet.distance(DVec2::new(0.0, 1.0)) < 1e-9).expect("corner").1;
    assert!((corner.world - glam::DVec3::new(1.0, 0.0, 0.0)).length() < 1e-6, "corner at {}", corner.world);
    let cp = CreasePattern::from_mesh(mesh);
    // Folded: the diagonal is a valley by its faces; the still-flat creases keep their planned M / V.
    assert_eq!(cp.count(Assignment::Valley), 6);
    assert_eq!(cp.count(Assignment::Mountain), 12);
    assert!(mesh.rigidity_error() < 1e-9);
    // The script of the folded sheet replays to the same state.
    let again = read_document(&doc.script().to_json()).expect("replays");
    assert!(again.model().mesh.world_positions().iter().zip(mesh.world_positions()).all(|(a, b)| a.distance(b) < 1e-9));
}

#[test]
fn the_automatic_axis_and_undo_work_on_an_imported_sheet() {
    let mut doc = open("cp/oe-birdbase.cp");
    let before = doc.model().mesh.world_positions();
    // The top-left corner triangle: the rule's axis there is a crease that ends inside the paper, which cannot be
    // a hinge alone (folding about it would tear); the next crease in the rule's order that runs across the paper
    // is taken instead (this fold was refused before that fallback).
    let corner = Op::Fold { at: [0.4, 0.97], angle: 90.0, axis: None, layers: Layers::Top, unfold: false };
    let mut trial = doc.clone();
    trial.apply(corner).unwrap_or_else(|e| panic!("the fold falls back to a crease that can hinge: {e}"));
    let mesh = &trial.model().mesh;
    mesh.validate().expect("valid");
    assert!(mesh.rigidity_error() < 1e-9);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    let hinge: Vec<[DVec2; 2]> = mesh
        .edges()
        .filter(|(id, _)| (folds[id.index()].angle_deg.abs() - 90.0).abs() < 1e-6)
        .map(|(_, e)| e.ends.map(|v| mesh.vertex(v).sheet))
        .collect();
    assert!(!hinge.is_empty(), "a crease turned 90 degrees");
    // The hinge is one straight line from border to border of the sheet.
    let (a, b) = (hinge[0][0], hinge[0][1]);
    let off_line = |p: DVec2| ((b - a).perp_dot(p - a) / (b - a).length()).abs();
    assert!(hinge.iter().flatten().all(|&p| off_line(p) < 1e-9), "{hinge:?}");
    let on_border =
        |p: DVec2| p.x.abs() < 1e-9 || p.y.abs() < 1e-9 || (p.x - 1.0).abs() < 1e-9 || (p.y - 1.0).abs() < 1e-9;
    assert_eq!(hinge.iter().flatten().filter(|&&p| on_border(p)).count(), 2, "{hinge:?}");
    assert_eq!(doc.model().mesh.world_positions(), before);
    // The face between the valley diagonal, the mountain from (0, 0) and the mountain v = 0.5, touched near the
    // latter: the line from its centre through the touch crosses the diagonal farthest away, so that is the axis.
    let fold = Op::Fold { at: [0.3, 0.45], angle: 180.0, axis: None, layers: Layers::Top, unfold: false };
    doc.apply(fold).unwrap_or_else(|e| panic!("folds with the automatic axis: {e}"));
    let mesh = &doc.model().mesh;
    mesh.validate().expect("valid");
    let corner = mesh.vertices().find(|(_, v)| v.sheet.distance(DVec2::new(0.0, 1.0)) < 1e-9).expect("corner").1;
    assert!((corner.world - glam::DVec3::new(1.0, 0.0, 0.0)).length() < 1e-6, "corner at {}", corner.world);
    assert!(doc.undo());
    assert_eq!(doc.model().mesh.world_positions(), before);
}

#[test]
fn foreign_fold_crease_patterns_open_through_the_importer() {
    for row in manifest()
        .into_iter()
        .filter(|r| ["fold/fold-diagonal-cp.fold", "fold/re-crane-cp.fold"].contains(&r.file.as_str()))
    {
        if !corpus_path(&row.file).exists() {
            eprintln!("skipped: {} is only in ../shared/corpus", row.file);
            continue;
        }
        let doc = open(&row.file);
        assert_eq!(pattern_counts(&doc), row.vef, "{}", row.file);
        assert_eq!(assignment_counts(&doc), row.assignments, "{}", row.file);
        doc.model().mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", row.file));
    }
}

#[test]
fn key_frame_of_an_imported_sheet_shows_the_planned_folds() {
    let doc = open("cp/oe-square.cp");
    let fold = kamiori_core::to_fold(&doc);
    let letters: String =
        fold["edges_assignment"].as_array().expect("list").iter().filter_map(|a| a.as_str()).collect();
    assert_eq!(letters.matches('M').count(), 1);
    assert_eq!(letters.matches('V').count(), 1);
    let angles: Vec<f64> =
        fold["edges_foldAngle"].as_array().expect("list").iter().filter_map(|a| a.as_f64()).collect();
    assert!(angles.contains(&-180.0) && angles.contains(&180.0), "{angles:?}");
}

#[test]
fn garbage_and_broken_patterns_are_refused_with_one_line() {
    let cases = [
        ("hello\n", "not a fold script, a FOLD file or a crease pattern"),
        ("1 0 0 1 0\n2 0 0 x 1\n", "line 2"),
        ("1 0 0 1 0\n1 1 0 1 1\n", "does not close a sheet"),
        ("<svg></svg>", "SVG: no line has a crease-pattern stroke colour"),
        ("<java class=\"java.beans.XMLDecoder\"><object", "XML: "),
        ("<root/>", "not an SVG or ORIPA .opx file"),
        (r#"{ "file_spec": 1.1, "vertices_coords": [[0,0]] }"#, "edges_vertices"),
    ];
    for (text, expected) in cases {
        let err = read_document(text).err().unwrap_or_else(|| panic!("{text:?} should be refused")).to_string();
        assert!(err.contains(expected), "{text:?}: `{err}` should say `{expected}`");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

fn svg_rows() -> Vec<Row> {
    manifest().into_iter().filter(|r| r.file.starts_with("svg/") && corpus_path(&r.file).exists()).collect()
}

/// Every SVG of the corpus opens; its sheet validates, is normalised, and has each kind of line the MANIFEST
/// lists (cuts excepted: a sheet has no cuts). The MANIFEST's counts come from a planariser that neither welds
/// near ends nor prunes dangling pieces, so they are printed beside ours, not compared.
#[test]
fn every_corpus_svg_opens_with_its_kinds_of_line() {
    let (_, shared) = corpus();
    assert_eq!(svg_rows().len(), if shared { 10 } else { 9 }, "MANIFEST.md's svg/ rows with their files");
    for row in svg_rows() {
        let text = std::fs::read_to_string(corpus_path(&row.file)).expect("reads");
        let (doc, notes) = read_document_with_notes(&text).unwrap_or_else(|e| panic!("{}: {e}", row.file));
        let mesh = &doc.model().mesh;
        mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", row.file));
        let b = CreasePattern::from_mesh(mesh).bounds().expect("bounds");
        assert!(b.min.length() < 1e-12 && (b.size() - 1.0).abs() < 1e-12, "{}: normalised, {b:?}", row.file);
        let ours = assignment_counts(&doc);
        for letter in row.assignments.keys().filter(|&&l| l != 'C') {
            assert!(ours.get(letter).is_some_and(|&n| n > 0), "{}: no {letter} lines in {ours:?}", row.file);
        }
        eprintln!(
            "{}: ours {:?} {ours:?}, MANIFEST {:?} {:?}; {notes:?}",
            row.file,
            pattern_counts(&doc),
            row.vef,
            row.assignments
        );
    }
}

/// Opacity is the fold angle: Lang's cardinal in Origami Simulator's library has creases at opacity 0.5 and 0.75.
#[test]
fn a_partly_opaque_svg_crease_keeps_its_fold_angle() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/origami-simulator/langCardinal.svg");
    let imported = kamiori_core::import_svg(&std::fs::read_to_string(path).expect("reads")).expect("imports");
    let creases = imported.paper.creases.expect("creases");
    let angles: Vec<f64> = creases.iter().filter_map(|c| c.angle).collect();
    assert!(angles.iter().any(|a| a.abs() == 90.0) && angles.iter().any(|a| a.abs() == 135.0), "{angles:?}");
    assert!(angles.iter().all(|a| a.abs() < 180.0), "{angles:?}");
}

/// Origami Simulator's whole library (its assets/ folder, 84 SVGs at the time of writing) when
/// `KAMIORI_OS_ASSETS` names a checkout of it; the MIT fixtures copied from it in tests/fixtures otherwise.
#[test]
fn origami_simulator_crease_patterns_open() {
    let dir = std::env::var_os("KAMIORI_OS_ASSETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/origami-simulator"));
    let mut files = Vec::new();
    let mut stack = vec![dir.clone()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())).flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "svg") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(!files.is_empty(), "no SVGs under {}", dir.display());
    let mut failed = Vec::new();
    for path in &files {
        let text = std::fs::read_to_string(path).expect("reads");
        match read_document_with_notes(&text) {
            Ok((doc, notes)) => {
                doc.model().mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                eprintln!("ok {}: {:?} {:?} {notes:?}", path.display(), pattern_counts(&doc), assignment_counts(&doc));
            }
            Err(e) => {
                assert_eq!(e.to_string().lines().count(), 1, "{e}");
                failed.push(format!("{}: {e}", path.display()));
            }
        }
    }
    // Known refusals of the whole library: kirigami and pop-ups with holes cut out of the sheet (a sheet has no
    // holes), and a curved pattern whose lines meet too nearly at one point.
    let known = ["comet.svg", "triPerfTess.svg", "castlePopup.svg", "housePopup.svg"];
    failed.retain(|f| !known.iter().any(|k| f.contains(&format!("/{k}:"))));
    assert!(failed.is_empty(), "{} of {} refused:\n{}", failed.len(), files.len(), failed.join("\n"));
}

/// Rabbit Ear's test FOLD files (its tests/files/fold, 90 at the time of writing) when `KAMIORI_RE_FOLDS` names
/// a folder of them (GPL-3.0: not copied here): each opens, or is refused in one line.
#[test]
fn rabbit_ear_fold_files_open() {
    let Some(dir) = std::env::var_os("KAMIORI_RE_FOLDS").map(PathBuf::from) else {
        eprintln!("skipped: KAMIORI_RE_FOLDS is not set");
        return;
    };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir).expect("folder").flatten().map(|e| e.path()).collect();
    paths.sort();
    for path in paths.iter().filter(|p| p.extension().is_some_and(|x| x == "fold")) {
        let text = std::fs::read_to_string(path).expect("reads");
        match read_document_with_notes(&text) {
            Ok((doc, notes)) => {
                doc.model().mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                eprintln!("ok {}: {:?} {notes:?}", name_of(path), pattern_counts(&doc));
            }
            Err(e) => {
                let e = e.to_string();
                assert_eq!(e.lines().count(), 1, "{e}");
                eprintln!("REFUSED {}: {e}", name_of(path));
            }
        }
    }
}

fn name_of(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// The world extent of the model, per axis.
fn extent(doc: &Document) -> glam::DVec3 {
    let mesh = &doc.model().mesh;
    let (lo, hi) = mesh
        .vertices()
        .fold((glam::DVec3::MAX, glam::DVec3::MIN), |(lo, hi), (_, v)| (lo.min(v.world), hi.max(v.world)));
    hi - lo
}

#[test]
fn a_3d_folded_form_opens_folded_as_in_the_file_and_its_slider_goes_back_to_flat() {
    // The unit square folded at 90 degrees along x = 0.5: the right half stands up on the left half's front.
    let form = r#"{ "file_spec": 1.1, "frame_classes": ["foldedForm"],
        "vertices_coords": [[0, 0, 0], [0.5, 0, 0], [0.5, 1, 0], [0, 1, 0], [0.5, 0, 0.5], [0.5, 1, 0.5]],
        "edges_vertices": [[0, 1], [1, 4], [4, 5], [5, 2], [2, 3], [3, 0], [1, 2]],
        "edges_assignment": ["B", "B", "B", "B", "B", "B", "V"],
        "faces_vertices": [[0, 1, 2, 3], [1, 4, 5, 2]] }"#;
    let (doc, notes) = read_document_with_notes(form).expect("opens");
    assert_eq!(doc.script().steps.len(), 1, "{notes:?}");
    assert_eq!(doc.script().steps[0].title, kamiori_core::FOLDED_FORM_STEP);
    assert!(matches!(doc.script().steps[0].ops.as_slice(), [Op::Collapse { .. }]));
    let mesh = &doc.model().mesh;
    mesh.validate().expect("valid");
    assert!(mesh.rigidity_error() < 1e-9);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    let crease: Vec<_> = mesh.edges().zip(&folds).filter(|((_, e), _)| e.kind == EdgeKind::Crease).collect();
    assert_eq!(crease.len(), 1);
    assert!((crease[0].1.angle_deg - 90.0).abs() < 1e-6, "folded 90 degrees as a valley: {:?}", crease[0].1);
    let size = extent(&doc);
    assert!((size.z - 0.5).abs() < 1e-9 && (size.x - 0.5).abs() < 1e-9, "the half stands up: {size}");
    // The saved script reopens to the same form; the slider (a collapse at a percent) goes part of the way.
    let reopened = Document::from_script(doc.script()).expect("replays");
    assert!((extent(&reopened) - size).length() < 1e-12);
    let mut half = reopened.clone();
    half.apply(Op::Collapse { percent: 50.0, state: 0 }).expect("half way");
    let z = extent(&half).z;
    assert!((z - 0.5 * std::f64::consts::FRAC_PI_4.sin()).abs() < 1e-6, "45 degrees half way: {z}");
}

#[test]
fn the_corpus_3d_folded_forms_open_folded_with_the_angles_of_the_file() {
    // re-pleats-angle-3d.fold gives its own edges_foldAngle: the angles measured on the form agree with them.
    let path = corpus_path("fold/re-pleats-angle-3d.fold");
    let Ok(text) = std::fs::read_to_string(&path) else { return };
    let (doc, notes) = read_document_with_notes(&text).expect("opens");
    assert_eq!(doc.script().steps.first().map(|s| s.title.as_str()), Some(kamiori_core::FOLDED_FORM_STEP), "{notes:?}");
    let mesh = &doc.model().mesh;
    assert!(mesh.rigidity_error() < 1e-6 * mesh.size(), "rigid: {}", mesh.rigidity_error());
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    let mut angles: Vec<i64> = mesh
        .edges()
        .zip(&folds)
        .filter(|((_, e), _)| matches!(e.planned, Some(Assignment::Mountain | Assignment::Valley)))
        .map(|(_, f)| f.angle_deg.round() as i64)
        .collect();
    // Folded flat, a crease's sign is the layers' (edge_folds reads it off the stack): compare the size there.
    let flat_as_size = |a: i64| if a.abs() == 180 { 180 } else { a };
    let file: serde_json::Value = serde_json::from_str(&text).expect("json");
    let mut planned: Vec<i64> = file["edges_foldAngle"]
        .as_array()
        .expect("angles")
        .iter()
        .zip(file["edges_assignment"].as_array().expect("assignments"))
        .filter(|(_, a)| matches!(a.as_str(), Some("M" | "V")))
        .map(|(v, _)| v.as_f64().expect("number").round() as i64)
        .collect();
    for list in [&mut angles, &mut planned] {
        list.iter_mut().for_each(|a| *a = flat_as_size(*a));
        list.sort_unstable();
    }
    assert_eq!(angles, planned);
}

#[test]
fn the_angles_measured_on_a_3d_form_are_the_ones_its_file_gives() {
    // re-pleats-angle-3d.fold gives edges_foldAngle: taken away, the angles measured on the form must be them.
    let Ok(text) = std::fs::read_to_string(corpus_path("fold/re-pleats-angle-3d.fold")) else { return };
    let file: serde_json::Value = serde_json::from_str(&text).expect("json");
    let mut bare = file.clone();
    bare.as_object_mut().expect("object").remove("edges_foldAngle");
    let measured = CreasePattern::from_fold_json(&bare).expect("draws");
    assert!(measured.folded);
    for (i, (line, given)) in measured.lines.iter().zip(file["edges_foldAngle"].as_array().expect("angles")).enumerate()
    {
        let given = given.as_f64().expect("number");
        let creased = matches!(file["edges_assignment"][i].as_str(), Some("M" | "V"));
        if given.abs() < 179.0 && creased {
            let got = line.fold_angle_deg.expect("measured");
            assert!((got - given).abs() < 1e-6, "edge {i}: measured {got}, the file says {given}");
        }
    }
}
