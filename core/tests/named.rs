//! Named folds (script version 2): each op on layered models, with the flat state checked as paper allows it.

mod common;

use common::{check_flat_foldability, isometry_error, replay};
use kamiori_core::{Document, Op, Script, ScriptError, fold_file};

/// A version-2 script of these steps (each `(title, ops JSON)`).
fn script(steps: &[(&str, &str)]) -> String {
    let steps: Vec<String> =
        steps.iter().map(|(title, ops)| format!(r#"{{ "title": "{title}", "ops": [ {ops} ] }}"#)).collect();
    format!(
        r#"{{ "format": "kamiori-script", "version": 2, "paper": {{ "shape": "square" }}, "steps": [ {} ] }}"#,
        steps.join(",")
    )
}

/// Every vertex in z = 0, every edge its sheet length, Maekawa and Kawasaki at every folded vertex.
fn assert_flat_state(doc: &Document) {
    let mesh = &doc.model().mesh;
    assert!(mesh.vertices().all(|(_, v)| v.world.z.abs() < 1e-9), "the model lies flat");
    assert!(isometry_error(mesh) < 1e-9, "isometry error {}", isometry_error(mesh));
    mesh.validate().expect("valid mesh");
    check_flat_foldability(doc);
}

fn stacks(doc: &Document) -> usize {
    let stacking = doc.model().stacking();
    stacking.layer.iter().copied().max().unwrap_or(0) as usize + 1
}

const DIAGONAL: &str = r#"{ "op": "valley", "from": [0, 0], "to": [1, 1], "at": [0.2, 0.8], "layers": "all" }"#;
const HALF_AGAIN: &str = r#"{ "op": "valley", "from": [1, 0], "to": [0.5, 0.5], "at": [0.9, 0.5], "layers": "all" }"#;

#[test]
fn a_valley_fold_of_a_square_in_half_lands_on_top() {
    let doc = replay(&script(&[("Valley fold in half", DIAGONAL)]));
    assert_flat_state(&doc);
    let corner = common::world_at(&doc, [0.0, 1.0]);
    assert!((corner.truncate() - glam::DVec2::new(1.0, 0.0)).length() < 1e-12);
    assert_eq!(stacks(&doc), 2);
    // The folded half is the upper face at the touch.
    let top = kamiori_core::pick::pick_top(&doc.model().mesh, glam::DVec2::new(0.7, 0.2)).expect("paper");
    assert!(top.sheet.y > top.sheet.x, "the half that moved lies on top");
}

#[test]
fn a_mountain_fold_goes_behind() {
    let ops = r#"{ "op": "mountain", "from": [0, 0], "to": [1, 1], "at": [0.2, 0.8] }"#;
    let doc = replay(&script(&[("Mountain fold in half", ops)]));
    assert_flat_state(&doc);
    let top = kamiori_core::pick::pick_top(&doc.model().mesh, glam::DVec2::new(0.7, 0.2)).expect("paper");
    assert!(top.sheet.y < top.sheet.x, "the half that stayed lies on top");
    let (m, v, _) = common::crease_counts(&doc);
    assert_eq!((m, v), (1, 0));
}

#[test]
fn folding_in_half_twice_makes_four_layers() {
    let doc = replay(&script(&[("Fold in half", DIAGONAL), ("And again", HALF_AGAIN)]));
    assert_flat_state(&doc);
    assert_eq!(stacks(&doc), 4);
}

#[test]
fn the_flap_of_a_folded_triangle_folds_with_the_layer_it_is_joined_to() {
    // After the diagonal fold, both layers are joined along the diagonal; a fold of the corner near it takes both.
    let corner = r#"{ "op": "valley", "from": [0.3, 0.3], "to": [0.65, 0], "at": [0.2, 0.1] }"#;
    let doc = replay(&script(&[("Fold in half", DIAGONAL), ("Fold the corner", corner)]));
    assert_flat_state(&doc);
    let sheet_corner = common::world_at(&doc, [0.0, 0.0]);
    assert!(sheet_corner.truncate().length() > 0.1, "the bottom layer's corner moved too");
}

#[test]
fn an_inside_reverse_fold_tucks_the_point_between_the_layers() {
    // The triangle's sharp corner at (0, 0), two layers joined along the diagonal, turns in along x = 0.3.
    let reverse = r#"{ "op": "reverse", "from": [0.3, 0.0], "to": [0.3, 0.3], "at": [0.1, 0.05], "kind": "inside" }"#;
    let doc = replay(&script(&[("Fold in half", DIAGONAL), ("Reverse fold the point", reverse)]));
    assert_flat_state(&doc);
    let p = common::world_at(&doc, [0.0, 0.0]);
    assert!((p.truncate() - glam::DVec2::new(0.6, 0.0)).length() < 1e-9, "{p}");
    // Between the halves: at the point's new place the layers read top half, tip, tip, bottom half.
    let under = kamiori_core::pick::faces_under(&doc.model().mesh, glam::DVec2::new(0.45, 0.05));
    assert_eq!(under.len(), 4);
    let from_top_half = |h: &kamiori_core::pick::Hit| h.sheet.y > h.sheet.x;
    assert!(from_top_half(&under[0]) && !from_top_half(&under[3]), "the halves stay outside");
    let (m, v, _) = common::crease_counts(&doc);
    assert_eq!(m + v, 4, "the diagonal (cut in two by the line) and the reverse crease in both layers fold");
}

#[test]
fn a_version_1_script_may_not_use_named_folds() {
    let text = script(&[("Valley", DIAGONAL)]).replace(r#""version": 2"#, r#""version": 1"#);
    match Script::parse(&text) {
        Err(ScriptError::BadOp { step: 1, op: 1, message }) => assert!(message.contains("version"), "{message}"),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn a_refused_named_fold_leaves_the_document_as_it_was() {
    let mut doc = replay(&script(&[("Fold in half", DIAGONAL)]));
    let before = fold_file::to_fold(&doc).to_string();
    let cases = [
        // `at` on the line.
        Op::Valley { from: [0.0, 0.5], to: [1.0, 0.5], at: [0.5, 0.5], layers: Default::default() },
        // No paper under `at`.
        Op::Valley { from: [0.0, 0.5], to: [1.0, 0.5], at: [0.1, 0.9], layers: Default::default() },
        // The line misses the flap.
        Op::Valley { from: [2.0, 0.0], to: [2.0, 1.0], at: [0.5, 0.2], layers: Default::default() },
    ];
    for op in cases {
        let err = doc.apply(op.clone()).expect_err(&format!("{op:?} refused"));
        assert!(!err.to_string().is_empty());
        assert_eq!(fold_file::to_fold(&doc).to_string(), before, "{op:?} changed the document");
    }
    // A single layer cannot be reverse folded.
    let mut sheet = replay(&script(&[]));
    let op = Op::Reverse { from: [0.9, 0.0], to: [0.9, 1.0], at: [0.95, 0.5], kind: Default::default() };
    let err = sheet.apply(op).expect_err("a single layer is refused");
    assert!(err.to_string().contains("two or more layers"), "{err}");
}

#[test]
fn an_outside_reverse_fold_wraps_the_point_round_the_layers() {
    // The corner at (0, 0) turns up over the diagonal (the two layers' spine) along a line sloping down to the
    // right, so its layers go round the outside of the staying ones.
    let reverse =
        r#"{ "op": "reverse", "from": [0.3, 0.3], "to": [0.8196, 0.0], "at": [0.1, 0.02], "kind": "outside" }"#;
    let doc = replay(&script(&[("Fold in half", DIAGONAL), ("Outside reverse fold", reverse)]));
    assert_flat_state(&doc);
    let tip = common::world_at(&doc, [0.0, 0.0]);
    assert!(tip.y > tip.x, "the point swung over the diagonal: {tip}");
}

#[test]
fn an_outside_reverse_fold_that_would_pass_through_the_spine_is_refused() {
    // Turned back along x = 0.3 the point's spine would lie inside the staying layers: only inside works.
    let mut doc = replay(&script(&[("Fold in half", DIAGONAL)]));
    let before = fold_file::to_fold(&doc).to_string();
    let op =
        Op::Reverse { from: [0.3, 0.0], to: [0.3, 0.3], at: [0.1, 0.05], kind: kamiori_core::ReverseKind::Outside };
    let err = doc.apply(op).expect_err("refused");
    assert!(err.to_string().contains("outside reverse fold cannot lie flat"), "{err}");
    assert!(err.to_string().contains("lean the line away from the tip"), "{err}");
    assert_eq!(fold_file::to_fold(&doc).to_string(), before);
}

/// The sample scripts of the bases replay, and their final states are flat-foldable.
fn sample(name: &str) -> Document {
    let path = format!("{}/../assets/scripts/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    replay(&text)
}

#[test]
fn the_preliminary_base_folds_by_two_squashes() {
    let doc = sample("preliminary-base.json");
    assert_flat_state(&doc);
    let (m, v, f) = common::crease_counts(&doc);
    // Both midlines one way, one diagonal the other, the other diagonal flat (the front and back flaps' middles).
    assert_eq!((m.min(v), m.max(v), f), (2, 4, 2), "M {m} V {v} F {f}");
    assert_eq!(stacks(&doc), 4);
}

#[test]
fn the_waterbomb_base_folds_by_two_squashes() {
    let doc = sample("waterbomb-base.json");
    assert_flat_state(&doc);
    let (m, v, f) = common::crease_counts(&doc);
    assert_eq!((m.min(v), m.max(v), f), (2, 4, 2), "M {m} V {v} F {f}");
}

/// A folded crease of a crease pattern: its sheet segment and M or V.
type Line = (glam::DVec2, glam::DVec2, char);

/// The document's folded creases (M and V) as sheet segments.
fn folded_lines(doc: &Document) -> Vec<Line> {
    let letters = common::assignments(doc);
    let mesh = &doc.model().mesh;
    mesh.edges()
        .filter(|(id, _)| matches!(letters[id.index()], 'M' | 'V'))
        .map(|(id, e)| (mesh.vertex(e.ends[0]).sheet, mesh.vertex(e.ends[1]).sheet, letters[id.index()]))
        .collect()
}

/// Whether two sets of lines are the same creases with the same M/V: every midpoint of either lies on a line of the
/// other with its letter (so lines split at different vertices still agree).
fn same_creases(ours: &[Line], theirs: &[Line]) -> bool {
    let on = |p: glam::DVec2, letter: char, lines: &[Line]| {
        lines.iter().any(|&(a, b, l)| l == letter && common_distance(p, a, b) < 1e-6)
    };
    ours.iter().all(|&(a, b, l)| on((a + b) / 2.0, l, theirs))
        && theirs.iter().all(|&(a, b, l)| on((a + b) / 2.0, l, ours))
}

fn common_distance(p: glam::DVec2, a: glam::DVec2, b: glam::DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}

/// The eight symmetries of the unit square.
fn square_symmetries() -> Vec<fn(glam::DVec2) -> glam::DVec2> {
    use glam::DVec2 as V;
    vec![
        |p| p,
        |p| V::new(1.0 - p.x, p.y),
        |p| V::new(p.x, 1.0 - p.y),
        |p| V::new(1.0 - p.x, 1.0 - p.y),
        |p| V::new(p.y, p.x),
        |p| V::new(1.0 - p.y, p.x),
        |p| V::new(p.y, 1.0 - p.x),
        |p| V::new(1.0 - p.y, 1.0 - p.x),
    ]
}

/// Whether `ours` is `theirs` laid on the square some way round (the same M/V: not turned over).
fn same_pattern_up_to_placement(ours: &[Line], theirs: &[Line]) -> bool {
    square_symmetries().into_iter().any(|g| {
        let moved: Vec<Line> = theirs.iter().map(|&(a, b, l)| (g(a), g(b), l)).collect();
        same_creases(ours, &moved)
    })
}

/// The traditional bird base: one diagonal valley, the four half-midlines from the centre mountain, the eight lines
/// from the corners to the points (2 − √2)/2 from the centre on the midlines mountain, and the two petal hinges
/// (across the corners the other diagonal joins) valley; the other diagonal flat.
fn canonical_bird_base() -> Vec<Line> {
    use glam::DVec2 as V;
    let r = 1.0 - std::f64::consts::FRAC_1_SQRT_2; // 0.2929: centre to the points
    let c = V::new(0.5, 0.5);
    let [n, s, e, w] = [V::new(0.5, 0.5 + r), V::new(0.5, 0.5 - r), V::new(0.5 + r, 0.5), V::new(0.5 - r, 0.5)];
    let [c00, c10, c11, c01] = [V::new(0.0, 0.0), V::new(1.0, 0.0), V::new(1.0, 1.0), V::new(0.0, 1.0)];
    let mut lines = vec![(c, c01, 'V'), (c, c10, 'V')];
    lines.extend([n, s, e, w].map(|p| (c, p, 'M')));
    for (corner, a, b) in [(c00, s, w), (c10, s, e), (c11, n, e), (c01, n, w)] {
        lines.push((corner, a, 'M'));
        lines.push((corner, b, 'M'));
    }
    lines.push((w, s, 'V'));
    lines.push((e, n, 'V'));
    lines
}

#[test]
fn the_bird_base_is_folded_by_squashes_and_petal_folds_to_the_canonical_crease_pattern() {
    let doc = sample("bird-base.json");
    assert_flat_state(&doc);
    let ours = folded_lines(&doc);
    assert!(same_pattern_up_to_placement(&ours, &canonical_bird_base()), "{ours:?}");
    // The corpus's copy (Rabbit Ear's bird-base.cp, GPL: read from ../shared when it is there).
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/cp/re-bird-base.cp");
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!("skipped the corpus comparison: {} is not here", path.display());
        return;
    };
    let theirs: Vec<Line> = text
        .lines()
        .filter_map(|l| {
            let w: Vec<f64> = l.split_whitespace().filter_map(|t| t.parse().ok()).collect();
            let letter = match w.first().copied()? as i64 {
                2 => 'M',
                3 => 'V',
                _ => return None,
            };
            let p = |x: f64, y: f64| glam::DVec2::new((x + 200.0) / 400.0, (y + 200.0) / 400.0);
            Some((p(w[1], w[2]), p(w[3], w[4]), letter))
        })
        .collect();
    assert_eq!(theirs.len(), 16);
    assert!(same_pattern_up_to_placement(&ours, &theirs), "the corpus bird base differs: {ours:?}");
}

#[test]
fn the_crane_so_far_narrows_the_bird_base_and_reverse_folds_the_neck_and_tail() {
    let doc = sample("crane-neck-and-tail.json");
    assert_flat_state(&doc);
    // The two leg tips (sheet corners (1, 0) and (0, 1)) point up and out on either side of the body.
    let (neck, tail) = (common::world_at(&doc, [1.0, 0.0]), common::world_at(&doc, [0.0, 1.0]));
    let centre = common::world_at(&doc, [0.5, 0.5]);
    assert!(neck.y > centre.y && tail.y > centre.y, "{neck} {tail} {centre}");
    assert!((neck.x - centre.x) * (tail.x - centre.x) < 0.0, "one each side");
}

/// The frog base's first half: the preliminary base with each of its four flaps squashed, book folds between.
#[test]
fn the_squashed_preliminary_base_squashes_all_four_flaps_with_eight_layers_each_side() {
    let doc = sample("squashed-preliminary-base.json");
    assert_flat_state(&doc);
    assert_every_step_valid(&doc);
    // Sixteen rays from the centre: the eight squash creases one way; the four diagonals and the two midlines that
    // the book folds fold again the other way; the midlines of the two flaps squashed last flat.
    let (m, v, f) = common::crease_counts(&doc);
    assert_eq!((m.min(v), m.max(v), f), (6, 8, 2), "M {m} V {v} F {f}");
    // Every flap's folded edge lies on the centre line, half a side from the closed point.
    let centre = common::world_at(&doc, [0.5, 0.5]);
    let midpoints = [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]].map(|p| common::world_at(&doc, p));
    for p in midpoints {
        assert!(p.distance(midpoints[0]) < 1e-9 && (p.distance(centre) - 0.5).abs() < 1e-9, "{p} {centre}");
    }
    // Balanced as the frog base wants it: eight layers on each side of the centre line, a flat kite in front.
    let open = common::world_at(&doc, [0.0, 0.0]);
    let along = (open - centre).truncate().normalize();
    let across = glam::DVec2::new(-along.y, along.x);
    let mesh = &doc.model().mesh;
    for side in [-1.0, 1.0] {
        let p = centre.truncate() + along * 0.3 + across * (0.05 * side);
        let under = kamiori_core::mesh::pick::faces_under(mesh, p);
        assert_eq!(under.len(), 8, "layers at {p}");
    }
}

/// The frog base: the squashed preliminary base, then the kite in front and the kite behind petal folded; each
/// kite's halves are two sheet corners' flaps folded in half (two kites' halves stacked, joined along the centre
/// line), each folded as one petal.
#[test]
fn the_frog_base_petal_folds_each_corner_of_the_squashed_preliminary_base() {
    let doc = sample("frog-base.json");
    assert_flat_state(&doc);
    assert_every_step_valid(&doc);
    // Every corner swung up to the closed point; every edge midpoint stays half a side down the centre line.
    let centre = common::world_at(&doc, [0.5, 0.5]);
    for corner in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
        assert!(common::world_at(&doc, corner).distance(centre) < 1e-9, "corner {corner:?}");
    }
    for mid in [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]] {
        assert!((common::world_at(&doc, mid).distance(centre) - 0.5).abs() < 1e-9, "midpoint {mid:?}");
    }
    // Oriedita's frog-base molecule (corpus, MIT): from each corner and each edge midpoint to the points 0.383 of a
    // side from the centre on the squash creases, and from the centre to those points; each of its lines lies on
    // our folded creases, some way round the square.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold/oe-frog_base.fold");
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!("skipped the molecule comparison: {} is not here", path.display());
        return;
    };
    let fold: serde_json::Value = serde_json::from_str(&text).expect("json");
    let point = |v: &serde_json::Value| {
        glam::DVec2::new((v[0].as_f64().expect("x") + 200.0) / 400.0, (v[1].as_f64().expect("y") + 200.0) / 400.0)
    };
    let coords: Vec<glam::DVec2> = fold["vertices_coords"].as_array().expect("coords").iter().map(point).collect();
    let molecule: Vec<(glam::DVec2, glam::DVec2)> = fold["edges_vertices"]
        .as_array()
        .expect("edges")
        .iter()
        .map(|e| (coords[e[0].as_u64().expect("v") as usize], coords[e[1].as_u64().expect("v") as usize]))
        .collect();
    assert_eq!(molecule.len(), 24);
    let ours = folded_lines(&doc);
    let covered = |g: fn(glam::DVec2) -> glam::DVec2| {
        molecule.iter().all(|&(a, b)| {
            (1..10)
                .map(|i| g(a + (b - a) * (i as f64 / 10.0)))
                .all(|p| ours.iter().any(|&(c, d, _)| common_distance(p, c, d) < 1e-6))
        })
    };
    assert!(square_symmetries().into_iter().any(covered), "the molecule's lines are not all folded creases of ours");
}

#[test]
fn a_kite_folded_in_half_takes_an_inside_and_an_outside_reverse_fold() {
    let doc = sample("kite-reverse-folds.json");
    assert_flat_state(&doc);
}

/// A strip of two layers (a square folded in half, its fold along y = 0.5) crimped across at x = 0.6 and 0.7: the
/// layers at (0.55, 0.25) from the top, each named by the sheet half it is of (`A` the upper, folded down, `B`) and
/// its part (`base` x < 0.6, `mid` to 0.7, `tip` beyond).
fn crimped_strip(kind: &str) -> Vec<String> {
    let half = r#"{ "op": "valley", "from": [0, 0.5], "to": [1, 0.5], "at": [0.5, 0.8], "layers": "all" }"#;
    let crimp = format!(
        r#"{{ "op": "crimp", "from": [0.6, 0], "to": [0.6, 0.5], "at": [0.9, 0.25], "width": 0.1, "kind": "{kind}" }}"#
    );
    let doc = replay(&script(&[("Fold in half", half), ("Crimp", &crimp)]));
    assert_flat_state(&doc);
    let mesh = &doc.model().mesh;
    kamiori_core::mesh::pick::faces_under(mesh, glam::DVec2::new(0.55, 0.25))
        .iter()
        .map(|hit| {
            let sheet = mesh.face_sheet(hit.face);
            let c = sheet.iter().copied().sum::<glam::DVec2>() / sheet.len() as f64;
            let part = if c.x < 0.6 {
                "base"
            } else if c.x < 0.7 {
                "mid"
            } else {
                "tip"
            };
            format!("{}{part}", if c.y > 0.5 { "A" } else { "B" })
        })
        .collect()
}

#[test]
fn an_inside_crimp_zig_zags_each_layer_inside_the_flap_and_an_outside_one_round_it() {
    assert_eq!(crimped_strip("inside"), ["Abase", "Amid", "Atip", "Btip", "Bmid", "Bbase"]);
    assert_eq!(crimped_strip("outside"), ["Atip", "Amid", "Abase", "Bbase", "Bmid", "Btip"]);
}

/// The preliminary base with its closed point sunk along a line across its top.
fn sunk(kind: &str) -> Document {
    let path = format!("{}/../assets/scripts/preliminary-base.json", env!("CARGO_MANIFEST_DIR"));
    let mut script = Script::parse(&std::fs::read_to_string(path).expect("sample")).expect("parses");
    let op =
        format!(r#"{{ "op": "sink", "from": [0.5, 0.3], "to": [0.3, 0.5], "at": [0.45, 0.45], "kind": "{kind}" }}"#);
    let op: Op = serde_json::from_str(&op).expect("op");
    script.steps.push(kamiori_core::ScriptStep::new("Sink the top", vec![op]));
    Document::from_script(&script).unwrap_or_else(|e| panic!("{kind} sink: {e}"))
}

#[test]
fn an_open_sink_turns_the_preliminary_base_top_inside_out() {
    let doc = sunk("open");
    assert_flat_state(&doc);
    // The centre of the paper went in: nothing lies above the old tip any more.
    let centre = common::world_at(&doc, [0.5, 0.5]);
    assert!((centre.truncate() - glam::DVec2::new(0.3, 0.3)).length() < 1e-9, "{centre}");
}

#[test]
fn a_closed_sink_pushes_the_preliminary_base_top_in() {
    let doc = sunk("closed");
    assert_flat_state(&doc);
}

/// The layer order a flat mesh holds (its faces' stack ranks) passes the flat-state checker.
fn assert_layer_order_valid(mesh: &kamiori_core::Mesh, what: &str) {
    let input = kamiori_core::named::flat_input(mesh);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let order = kamiori_core::flat::LayerOrder::from_pairs(
        kamiori_core::flat::overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, stacks[f] > stacks[g])),
    );
    kamiori_core::flat::check(&input, &order).unwrap_or_else(|e| panic!("{what}: {e}"));
}

/// Every step leaves a flat, rigid model with a layer order the checker accepts.
fn assert_every_step_valid(doc: &Document) {
    for step in 0..doc.steps().len() {
        let model = doc.model_after_step(step);
        let mesh = &model.mesh;
        assert!(mesh.vertices().all(|(_, v)| v.world.z.abs() < 1e-9), "step {step} lies flat");
        assert!(isometry_error(mesh) < 1e-9, "step {step}: isometry error {}", isometry_error(mesh));
        assert_layer_order_valid(mesh, &format!("step {step}"));
    }
}

/// How much of `theirs` (by length) lies on a crease of `ours` with the same letter, for the best of the square's
/// eight placements of `theirs`.
fn share_on(theirs: &[Line], ours: &[Line]) -> f64 {
    let samples = 8;
    square_symmetries()
        .into_iter()
        .map(|g| {
            let (mut total, mut on) = (0.0, 0.0);
            for &(a, b, letter) in theirs {
                let length = (b - a).length();
                total += length;
                let hits = (0..samples)
                    .filter(|&k| {
                        let p = g(a + (b - a) * ((k as f64 + 0.5) / samples as f64));
                        ours.iter().any(|&(c, d, l)| l == letter && common_distance(p, c, d) < 1e-5)
                    })
                    .count();
                on += length * hits as f64 / samples as f64;
            }
            on / total
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_traditional_crane_folds_from_a_plain_square_with_named_folds() {
    let doc = sample("crane.json");
    assert_flat_state(&doc);
    assert_every_step_valid(&doc);
    // The neck and tail point up on either side of the body (the sheet's centre is the top of the body); the head
    // (the sheet corner at the neck's end) is turned down, below the tail's tip; both wings lie folded down.
    let world = |p: [f64; 2]| common::world_at(&doc, p);
    let (head, tail, centre) = (world([0.0, 1.0]), world([1.0, 0.0]), world([0.5, 0.5]));
    assert!(tail.y > centre.y, "the tail points up: {tail} {centre}");
    assert!(head.y < tail.y - 0.1, "the head is turned down: {head} {tail}");
    assert!((head.x - centre.x) * (tail.x - centre.x) < 0.0, "neck and tail on either side");
    let wing_tips = [world([0.0, 0.0]), world([1.0, 1.0])];
    assert!(wing_tips.iter().all(|w| w.y < centre.y), "the wings are folded down: {wing_tips:?}");
    // Against the traditional crane's crease pattern (corpus re-crane-cp.fold, from Rabbit Ear): the bird base and
    // the narrowing folds are the same creases; only the reverse folds (neck, tail, head) sit elsewhere.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold/re-crane-cp.fold");
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!("skipped the corpus comparison: {} is not here", path.display());
        return;
    };
    let fold: serde_json::Value = serde_json::from_str(&text).expect("the corpus crane is JSON");
    let coords: Vec<glam::DVec2> = fold["vertices_coords"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(|v| glam::DVec2::new(v[0].as_f64().unwrap_or(0.0), v[1].as_f64().unwrap_or(0.0)))
        .collect();
    let theirs: Vec<Line> = fold["edges_vertices"]
        .as_array()
        .expect("edges")
        .iter()
        .zip(fold["edges_assignment"].as_array().expect("assignments"))
        .filter_map(|(e, a)| {
            let letter = a.as_str()?.chars().next()?;
            let (i, j) = (e[0].as_u64()? as usize, e[1].as_u64()? as usize);
            matches!(letter, 'M' | 'V').then(|| (coords[i], coords[j], letter))
        })
        .collect();
    let share = share_on(&theirs, &folded_lines(&doc));
    eprintln!("{:.1} % of the traditional crane's crease length lies on our creases, M/V the same", share * 100.0);
    assert!(share > 0.8, "only {:.1} % of the traditional crane's creases are ours", share * 100.0);
}

#[test]
fn the_flapping_bird_folds_from_the_bird_base_with_reverse_folds_and_wings_down() {
    let doc = sample("flapping-bird.json");
    assert_flat_state(&doc);
    assert_every_step_valid(&doc);
    let world = |p: [f64; 2]| common::world_at(&doc, p);
    let (head, tail, centre) = (world([1.0, 0.0]), world([0.0, 1.0]), world([0.5, 0.5]));
    assert!(tail.y > centre.y, "the tail points up: {tail} {centre}");
    assert!(head.y < tail.y, "the head is turned down: {head} {tail}");
    assert!((head.x - centre.x) * (tail.x - centre.x) < 0.0, "neck and tail on either side");
    let wing_tips = [world([0.0, 0.0]), world([1.0, 1.0])];
    assert!(wing_tips.iter().all(|w| w.y < centre.y), "the wings are folded down: {wing_tips:?} {centre}");
}

#[test]
fn a_rabbit_ear_folds_a_triangle_of_two_layers_into_a_point_lying_flat() {
    for (toward, name) in [([1.0, 1.0], "toward (1, 1)"), ([0.0, 0.0], "toward (0, 0)")] {
        let mut doc = replay(&script(&[("Fold in half", DIAGONAL)]));
        let op = Op::RabbitEar { at: [0.7, 0.3], corner: [1.0, 0.0], toward };
        doc.apply(op).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_flat_state(&doc);
        assert_layer_order_valid(&doc.model().mesh, name);
        // The corner (1, 0) of the sheet lands on the hypotenuse from (0, 0) to (1, 1), |AB| = 1 from its end.
        let tip = common::world_at(&doc, [1.0, 0.0]);
        assert!((tip.x - tip.y).abs() < 1e-9, "{name}: the point lies on the diagonal: {tip}");
        let from_end = if toward[0] > 0.5 {
            tip.truncate().distance(glam::DVec2::ZERO)
        } else {
            tip.truncate().distance(glam::DVec2::ONE)
        };
        assert!((from_end - 1.0).abs() < 1e-9, "{name}: the point lies |AB| from the far end: {tip}");
        // Three bisectors and the perpendicular to the hypotenuse, through both layers.
        let (m, v, _) = common::crease_counts(&doc);
        assert!(m + v >= 8, "{name}: {m} mountains and {v} valleys");
    }
    // A square is no triangle.
    let mut sheet = replay(&script(&[]));
    let err =
        sheet.apply(Op::RabbitEar { at: [0.5, 0.5], corner: [1.0, 0.0], toward: [1.0, 1.0] }).expect_err("refused");
    assert!(err.to_string().contains("triangular"), "{err}");
}
