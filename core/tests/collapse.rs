//! Collapse (DESIGN.md 3b): every corpus crease pattern that folds flat collapses to a flat model whose layer
//! order passes the independent checker, with as many states as the flat solver counts on the file's own crease
//! pattern; half way the faces of a rigidly foldable pattern stay rigid and lie between flat and folded; a
//! pattern that cannot fold flat says which vertex fails and stops short of flat.

mod flat_cp;

use std::path::PathBuf;

use kamiori_core::flat::{LayerOrder, SolveOptions, check, overlapping_pairs, solve};
use kamiori_core::named::flat_input;
use kamiori_core::{
    Assignment, Document, Mesh, Op, OpError, PaperShape, PaperSpec, PlannedCrease, PlannedFold, edge_folds,
    read_document_with_notes,
};

fn corpus(rel: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus").join(rel);
    p.exists().then_some(p)
}

fn open(rel: &str) -> Option<Document> {
    let text = std::fs::read_to_string(corpus(rel)?).ok()?;
    Some(read_document_with_notes(&text).unwrap_or_else(|e| panic!("{rel}: {e}")).0)
}

/// The mesh's layer order as its stack ranks say it, checked by the independent checker.
fn check_stack(name: &str, mesh: &Mesh) {
    let input = flat_input(mesh);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let order =
        LayerOrder::from_pairs(overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, stacks[f] > stacks[g])));
    check(&input, &order).unwrap_or_else(|e| panic!("{name}: the collapsed order fails the check: {e}"));
}

fn is_flat(mesh: &Mesh) -> bool {
    let z: Vec<f64> = mesh.vertices().map(|(_, v)| v.world.z).collect();
    z.iter().all(|&a| (a - z[0]).abs() < 1e-9)
}

/// The flat-foldable corpus patterns (Kraft's bird base, the crane, bird bases, a fish base, Randlett's bird, the
/// crane step): flat, checked, and counted as the flat solver counts the file's own pattern.
#[test]
fn flat_foldable_corpus_patterns_collapse_flat_with_checked_orders_and_counts() {
    let files = [
        "fold/re-kraft-bird-base.fold",
        "fold/re-crane-cp.fold",
        "fold/re-randlett-flapping-bird.fold",
        "fold/re-crane-step.fold",
        "cp/re-bird-base.cp",
        "cp/oe-birdbase.cp",
        "cp/re-square-fish.cp",
        "cp/re-bird-base.opx",
        "cp/oripa-crane_base_mitani.opx",
    ];
    let mut seen = 0;
    for rel in files {
        let Some(mut doc) = open(rel) else { continue };
        seen += 1;
        let report = doc.apply(Op::Collapse { percent: 100.0, state: 0 }).unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert!(report.notes.is_empty(), "{rel}: {:?}", report.notes);
        let mesh = &doc.model().mesh;
        assert!(is_flat(mesh), "{rel}: not flat");
        assert!(mesh.rigidity_error() < 1e-9, "{rel}: faces stretched by {}", mesh.rigidity_error());
        check_stack(rel, mesh);
        let states = report.flat_states.expect("the layer solver ran");
        // Every planned M and V crease is now folded that way.
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let now = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
        for ((_, e), fold) in mesh.edges().zip(&now) {
            if matches!(e.planned, Some(Assignment::Mountain | Assignment::Valley)) {
                assert_eq!(Some(fold.assignment), e.planned, "{rel}: a crease folded the wrong way");
            }
        }
        // The count agrees with the flat solver on the file's own crease pattern (FOLD files, read raw).
        if let Some(name) = rel.strip_prefix("fold/") {
            let cp = flat_cp::read_cp(&flat_cp::corpus_file(name).expect("there"));
            let raw = solve(&flat_cp::flat_input(&cp), &SolveOptions::default()).expect("solves");
            assert_eq!(states, raw.states, "{rel}: states");
        }
    }
    if seen == 0 {
        eprintln!("skipped: no corpus at ../shared/corpus");
    }
}

/// Kraft's bird base has several flat states: each one asked for is a different checked order; one past the
/// last is refused.
#[test]
fn states_step_through_the_flat_states() {
    let Some(doc) = open("fold/re-kraft-bird-base.fold") else { return };
    let count = kamiori_core::flat_state_count(&doc.model().mesh).expect("flat-foldable");
    assert!(count > 1, "{count}");
    let mut orders = Vec::new();
    for state in [0, 1, count - 1] {
        let mut d = doc.clone();
        d.apply(Op::Collapse { percent: 100.0, state }).expect("collapses");
        check_stack("kraft", &d.model().mesh);
        orders.push(d.model().mesh.faces().map(|(_, f)| f.stack).collect::<Vec<_>>());
    }
    assert_ne!(orders[0], orders[1]);
    assert_ne!(orders[1], orders[2]);
    let mut d = doc.clone();
    let err = d.apply(Op::Collapse { percent: 100.0, state: count }).unwrap_err();
    assert!(matches!(err, OpError::Collapse(kamiori_core::CollapseError::NoSuchState { .. })), "{err}");
}

fn sheet(creases: &[([f64; 2], [f64; 2], PlannedFold)]) -> Document {
    let paper = PaperSpec {
        shape: PaperShape::Square,
        creases: Some(
            creases.iter().map(|&(from, to, assignment)| PlannedCrease { from, to, assignment, angle: None }).collect(),
        ),
        ..PaperSpec::default()
    };
    Document::new(paper).expect("sheet")
}

/// A pleat (three parallel creases) is rigidly foldable with every crease at the same share: half way every face
/// keeps its shape, every crease stands at ±90°, and the paper lies between flat and folded.
#[test]
fn half_way_a_pleat_is_rigid_and_between() {
    use PlannedFold::{Mountain, Valley};
    let mut doc = sheet(&[
        ([0.25, 0.0], [0.25, 1.0], Valley),
        ([0.5, 0.0], [0.5, 1.0], Mountain),
        ([0.75, 0.0], [0.75, 1.0], Valley),
    ]);
    doc.apply(Op::Collapse { percent: 50.0, state: 0 }).expect("collapses");
    let mesh = &doc.model().mesh;
    assert!(mesh.rigidity_error() < 1e-12, "{}", mesh.rigidity_error());
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    for ((_, e), fold) in mesh.edges().zip(edge_folds(mesh, &mesh.world_positions(), &stacks, None)) {
        match e.planned {
            Some(Assignment::Valley) => assert!((fold.angle_deg - 90.0).abs() < 1e-9, "{fold:?}"),
            Some(Assignment::Mountain) => assert!((fold.angle_deg + 90.0).abs() < 1e-9, "{fold:?}"),
            _ => {}
        }
    }
    let (lo, hi) =
        mesh.vertices().fold((f64::MAX, f64::MIN), |(lo, hi), (_, v)| (lo.min(v.world.x), hi.max(v.world.x)));
    // Flat it spans 1, folded a quarter: half way, in between.
    assert!(hi - lo < 0.99 && hi - lo > 0.26, "{}", hi - lo);
    // At 100 % it lies flat, a quarter wide, and back at 0 % it is the sheet again.
    doc.apply(Op::Collapse { percent: 100.0, state: 0 }).expect("collapses");
    assert!(is_flat(&doc.model().mesh));
    check_stack("pleat", &doc.model().mesh);
    doc.apply(Op::Collapse { percent: 0.0, state: 0 }).expect("unfolds");
    assert!(doc.model().mesh.vertices().all(|(_, v)| (v.world - v.sheet.extend(0.0)).length() < 1e-12));
}

/// Half way through the bird base every face is placed near its shape and the paper is off the table; where the
/// pattern is not rigidly foldable with every crease at the same share, the notes say how strained the faces are.
#[test]
fn half_way_the_bird_base_is_off_the_table() {
    let Some(mut doc) = open("cp/re-bird-base.cp") else { return };
    let report = doc.apply(Op::Collapse { percent: 50.0, state: 0 }).expect("collapses");
    let mesh = &doc.model().mesh;
    let lift = mesh.vertices().map(|(_, v)| v.world.z.abs()).fold(0.0, f64::max);
    assert!(lift > 0.05, "{lift}");
    let strained = report.notes.iter().any(|n| n.contains("strained"));
    assert_eq!(strained, mesh.rigidity_error() > 1e-4 * mesh.size(), "{:?}", report.notes);
}

/// Four mountains through one point break Maekawa: the collapse says which vertex and stops short of flat.
#[test]
fn a_pattern_that_cannot_fold_flat_names_the_vertex() {
    use PlannedFold::Mountain;
    let mut doc = sheet(&[([0.5, 0.0], [0.5, 1.0], Mountain), ([0.0, 0.5], [1.0, 0.5], Mountain)]);
    let report = doc.apply(Op::Collapse { percent: 100.0, state: 0 }).expect("folds as far as it can");
    let text = report.notes.join("\n");
    assert!(text.contains("(0.5000, 0.5000)") && text.contains("Maekawa"), "{text}");
    assert!(text.contains("90 %"), "{text}");
    assert!(!is_flat(&doc.model().mesh));
    // Kawasaki: a degree-4 vertex with sectors 100°, 80°, 90°, 90° (M M M V: Maekawa holds).
    let c = [0.5, 0.5];
    let ray = |deg: f64| {
        let r = deg.to_radians();
        let t = 0.5 / r.cos().abs().max(r.sin().abs());
        [0.5 + t * r.cos(), 0.5 + t * r.sin()]
    };
    use PlannedFold::Valley;
    let mut doc = sheet(&[
        (c, ray(0.0), Mountain),
        (c, ray(100.0), Mountain),
        (c, ray(180.0), Mountain),
        (c, ray(270.0), Valley),
    ]);
    let report = doc.apply(Op::Collapse { percent: 100.0, state: 0 }).expect("folds as far as it can");
    let text = report.notes.join("\n");
    assert!(text.contains("(0.5000, 0.5000)") && text.contains("Kawasaki"), "{text}");
}

#[test]
fn bad_requests_are_refused() {
    let mut doc = Document::new(PaperSpec::default()).expect("sheet");
    let err = doc.apply(Op::Collapse { percent: 100.0, state: 0 }).unwrap_err();
    assert!(err.to_string().contains("no planned"), "{err}");
    let mut doc = sheet(&[([0.5, 0.0], [0.5, 1.0], PlannedFold::Valley)]);
    for bad in [f64::NAN, -1.0, 101.0] {
        assert!(doc.apply(Op::Collapse { percent: bad, state: 0 }).is_err());
    }
}
