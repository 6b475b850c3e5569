//! Huzita–Justin axioms 1–7: each against lines computed by hand (every solution of 5 and 6, in the stated order),
//! the cases with no solution or infinitely many, and axiom creases in scripts: recorded as version 2, folded along
//! like any crease.

mod common;

use common::replay;
use glam::DVec2;
use kamiori_core::{AxiomError, Document, FoldLine, Layers, Op, OpError, PaperSpec, Script, axiom_folds};

const EPS: f64 = 1e-9;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn l(a: (f64, f64), b: (f64, f64)) -> [DVec2; 2] {
    [v(a.0, a.1), v(b.0, b.1)]
}

fn folds(axiom: u64, points: &[DVec2], lines: &[[DVec2; 2]]) -> Vec<FoldLine> {
    axiom_folds(axiom, points, lines, EPS).unwrap_or_else(|e| panic!("axiom {axiom}: {e}"))
}

/// The fold line is the line through `a` and `b`.
fn is_line(found: &FoldLine, a: DVec2, b: DVec2) -> bool {
    let dir = (b - a).normalize();
    found.dir.perp_dot(dir).abs() < 1e-9 && found.distance(a) < 1e-9
}

fn assert_lines(found: &[FoldLine], expected: &[(DVec2, DVec2)]) {
    assert_eq!(found.len(), expected.len(), "solutions: {found:?}");
    for (i, (f, (a, b))) in found.iter().zip(expected).enumerate() {
        assert!(is_line(f, *a, *b), "solution {i} is {f:?}, expected the line through {a} and {b}");
    }
}

#[test]
fn axiom_1_is_the_line_through_both_points() {
    assert_lines(&folds(1, &[v(0.0, 0.0), v(1.0, 1.0)], &[]), &[(v(0.0, 0.0), v(1.0, 1.0))]);
    assert_eq!(axiom_folds(1, &[v(0.3, 0.3), v(0.3, 0.3)], &[], EPS), Err(AxiomError::Infinite(1)));
}

#[test]
fn axiom_2_is_the_perpendicular_bisector() {
    assert_lines(&folds(2, &[v(0.0, 0.0), v(1.0, 0.0)], &[]), &[(v(0.5, 0.0), v(0.5, 1.0))]);
    // (0, 0) onto (1, 1): the other diagonal x + y = 1.
    assert_lines(&folds(2, &[v(0.0, 0.0), v(1.0, 1.0)], &[]), &[(v(1.0, 0.0), v(0.0, 1.0))]);
    assert_eq!(axiom_folds(2, &[v(0.3, 0.3), v(0.3, 0.3)], &[], EPS), Err(AxiomError::Infinite(2)));
}

#[test]
fn axiom_3_bisects_the_angle_or_halves_the_gap() {
    // The x and y axes: y = x (45°) then y = -x (135°).
    let crossing = folds(3, &[], &[l((0.0, 0.0), (1.0, 0.0)), l((0.0, 0.0), (0.0, 1.0))]);
    assert_lines(&crossing, &[(v(0.0, 0.0), v(1.0, 1.0)), (v(0.0, 0.0), v(-1.0, 1.0))]);
    // y = 0 and y = 2x - 1 (meeting at (0.5, 0)): bisector directions (1, 0) ± (1, 2)/√5.
    let s5 = 5.0_f64.sqrt();
    let slanted = folds(3, &[], &[l((0.0, 0.0), (1.0, 0.0)), l((0.5, 0.0), (1.0, 1.0))]);
    let (d1, d2) = (v(1.0, 0.0) + v(1.0, 2.0) / s5, v(1.0, 0.0) - v(1.0, 2.0) / s5);
    assert_lines(&slanted, &[(v(0.5, 0.0), v(0.5, 0.0) + d1), (v(0.5, 0.0), v(0.5, 0.0) + d2)]);
    // Parallel: y = 0 and y = 1 give y = 0.5 only.
    let parallel = folds(3, &[], &[l((0.0, 0.0), (1.0, 0.0)), l((1.0, 1.0), (0.0, 1.0))]);
    assert_lines(&parallel, &[(v(0.0, 0.5), v(1.0, 0.5))]);
    let same = axiom_folds(3, &[], &[l((0.0, 0.0), (1.0, 0.0)), l((2.0, 0.0), (3.0, 0.0))], EPS);
    assert_eq!(same, Err(AxiomError::Infinite(3)));
}

#[test]
fn axiom_4_is_the_perpendicular_through_the_point() {
    assert_lines(&folds(4, &[v(0.3, 0.4)], &[l((0.0, 0.0), (1.0, 0.0))]), &[(v(0.3, 0.0), v(0.3, 1.0))]);
    // Perpendicular to y = x through (1, 0): x + y = 1.
    assert_lines(&folds(4, &[v(1.0, 0.0)], &[l((0.0, 0.0), (1.0, 1.0))]), &[(v(1.0, 0.0), v(0.0, 1.0))]);
}

#[test]
fn axiom_5_has_two_one_or_no_solutions() {
    let (p1, p2) = (v(0.0, 0.0), v(1.0, 0.0));
    // p2 lands on y = 0.5 at (±√3/2, 0.5), 30° and 150° round p1: folds at 15° and 75° through p1.
    let two = folds(5, &[p1, p2], &[l((0.0, 0.5), (1.0, 0.5))]);
    let at = |deg: f64| v(deg.to_radians().cos(), deg.to_radians().sin());
    assert_lines(&two, &[(p1, at(15.0)), (p1, at(75.0))]);
    for f in &two {
        assert!((f.reflect(p2).y - 0.5).abs() < 1e-12, "p2 lands on l1");
    }
    // y = 1 touches the circle at (0, 1): one fold, at 45°.
    assert_lines(&folds(5, &[p1, p2], &[l((0.0, 1.0), (1.0, 1.0))]), &[(p1, at(45.0))]);
    // y = 2 is out of reach.
    assert_eq!(axiom_folds(5, &[p1, p2], &[l((0.0, 2.0), (1.0, 2.0))], EPS), Err(AxiomError::NoSolution(5)));
    // p2 already on l1 (the x axis): the line through p1 and p2 keeps it there, and (−1, 0) is the other landing.
    let on = folds(5, &[p1, p2], &[l((0.0, 0.0), (1.0, 0.0))]);
    assert_lines(&on, &[(p1, p2), (p1, v(0.0, 1.0))]);
}

/// The cubic case: p1 = (0, 1) onto y = −1 (tangents of y = x²/4: y = m x − m²) and p2 = (4, 0) onto x = 2 (tangents
/// of x = y²/4 + 3: y = x/n + n − 3/n with m = 1/n), so m³ − 3m² + 1 = 0, or with m = 1 + x, x³ − 3x − 1 = 0:
/// x = 2 cos(20°), 2 cos(140°), 2 cos(260°).
#[test]
fn axiom_6_finds_all_three_common_tangents() {
    let found = folds(6, &[v(0.0, 1.0), v(4.0, 0.0)], &[l((0.0, -1.0), (1.0, -1.0)), l((2.0, 0.0), (2.0, 1.0))]);
    let mut slopes: Vec<f64> = [20.0_f64, 140.0, 260.0].iter().map(|d| 1.0 + 2.0 * d.to_radians().cos()).collect();
    // Sorted by the direction's angle in [0°, 180°): positive slopes first (smaller first), then negative.
    slopes.sort_by(|a, b| {
        a.atan().rem_euclid(std::f64::consts::PI).total_cmp(&b.atan().rem_euclid(std::f64::consts::PI))
    });
    let expected: Vec<(DVec2, DVec2)> = slopes.iter().map(|&m| (v(0.0, -m * m), v(1.0, m - m * m))).collect();
    assert_lines(&found, &expected);
}

#[test]
fn axiom_6_with_two_solutions_one_and_none() {
    // (0, 1) onto y = 0 and (1, 0) onto x = 0: y = x and y = −x (swapping the points, or sending them round).
    let two = folds(6, &[v(0.0, 1.0), v(1.0, 0.0)], &[l((0.0, 0.0), (1.0, 0.0)), l((0.0, 0.0), (0.0, 1.0))]);
    assert_lines(&two, &[(v(0.0, 0.0), v(1.0, 1.0)), (v(0.0, 0.0), v(-1.0, 1.0))]);
    // Parallel directrices (the cubic is a quadratic): y = x²/4 and y = x²/8 share only the tangent y = 0.
    let one = folds(6, &[v(0.0, 1.0), v(0.0, 2.0)], &[l((0.0, -1.0), (1.0, -1.0)), l((0.0, -2.0), (1.0, -2.0))]);
    assert_lines(&one, &[(v(0.0, 0.0), v(1.0, 0.0))]);
    // y = x²/4 and y = x²/4 + 1: tangents of one slope lie 1 apart, so none is common.
    let none =
        axiom_folds(6, &[v(0.0, 1.0), v(0.0, 2.0)], &[l((0.0, -1.0), (1.0, -1.0)), l((0.0, 0.0), (1.0, 0.0))], EPS);
    assert_eq!(none, Err(AxiomError::NoSolution(6)));
}

#[test]
fn axiom_6_degenerate_cases() {
    // p1 on l1: p1 = (0, 0) on the x axis, p2 = (1, 0) onto x = 0.5. Among the folds are those through p1 that take
    // p2 onto x = 0.5 (axiom 5: at ±30°); every fold found must solve the axiom.
    let p1 = v(0.0, 0.0);
    let p2 = v(1.0, 0.0);
    let found = folds(6, &[p1, p2], &[l((0.0, 0.0), (1.0, 0.0)), l((0.5, 0.0), (0.5, 1.0))]);
    let at = |deg: f64| v(deg.to_radians().cos(), deg.to_radians().sin());
    for f in &found {
        assert!(f.reflect(p1).y.abs() < 1e-9 && (f.reflect(p2).x - 0.5).abs() < 1e-9, "{f:?} does not solve it");
    }
    assert!(found.iter().any(|f| is_line(f, p1, at(30.0))), "{found:?}");
    assert!(found.iter().any(|f| is_line(f, p1, at(-30.0))), "{found:?}");
    // Both points on parallel lines: every fold perpendicular to them works.
    let infinite =
        axiom_folds(6, &[v(0.0, 0.0), v(0.0, 1.0)], &[l((0.0, 0.0), (1.0, 0.0)), l((0.0, 1.0), (1.0, 1.0))], EPS);
    assert_eq!(infinite, Err(AxiomError::Infinite(6)));
    // One point onto one line twice over: every tangent of the parabola.
    let same =
        axiom_folds(6, &[v(0.0, 1.0), v(0.0, 1.0)], &[l((0.0, 0.0), (1.0, 0.0)), l((0.0, 0.0), (1.0, 0.0))], EPS);
    assert_eq!(same, Err(AxiomError::Infinite(6)));
    // Far from the origin and large: the same three tangents as the cubic case, scaled by 100 and moved.
    let shift = v(250.0, -70.0);
    let s = |p: DVec2| p * 100.0 + shift;
    let big = folds(
        6,
        &[s(v(0.0, 1.0)), s(v(4.0, 0.0))],
        &[[s(v(0.0, -1.0)), s(v(1.0, -1.0))], [s(v(2.0, 0.0)), s(v(2.0, 1.0))]],
    );
    assert_eq!(big.len(), 3, "{big:?}");
}

#[test]
fn axiom_7_is_perpendicular_to_l2_and_lands_p1_on_l1() {
    // p1 = (0.2, 0.3) onto the x axis, perpendicular to x = 0.5: y = 0.15.
    let flat = folds(7, &[v(0.2, 0.3)], &[l((0.0, 0.0), (1.0, 0.0)), l((0.5, 0.0), (0.5, 1.0))]);
    assert_lines(&flat, &[(v(0.0, 0.15), v(1.0, 0.15))]);
    // p1 = (0, 0) onto x + y = 1, perpendicular to y = x: p1 moves to (0.5, 0.5), the fold is x + y = 0.5.
    let slanted = folds(7, &[v(0.0, 0.0)], &[l((1.0, 0.0), (0.0, 1.0)), l((0.0, 0.0), (1.0, 1.0))]);
    assert_lines(&slanted, &[(v(0.5, 0.0), v(0.0, 0.5))]);
    // l2 parallel to l1: p1 moves along l1's direction and never reaches it.
    let none = axiom_folds(7, &[v(0.2, 0.3)], &[l((0.0, 0.0), (1.0, 0.0)), l((0.0, 0.5), (1.0, 0.5))], EPS);
    assert_eq!(none, Err(AxiomError::NoSolution(7)));
}

#[test]
fn bad_inputs_are_refused() {
    assert_eq!(axiom_folds(8, &[], &[], EPS), Err(AxiomError::Unknown(8)));
    assert_eq!(axiom_folds(0, &[], &[], EPS), Err(AxiomError::Unknown(0)));
    let wrong = axiom_folds(5, &[v(0.0, 0.0)], &[], EPS).expect_err("too few");
    assert_eq!(wrong.to_string(), "axiom 5 takes 2 point(s) and 1 line(s) (got 1 and 0)");
    let flat = axiom_folds(4, &[v(0.0, 0.0)], &[l((0.5, 0.5), (0.5, 0.5))], EPS);
    assert_eq!(flat, Err(AxiomError::NoDirection(1)));
    assert_eq!(axiom_folds(1, &[v(f64::NAN, 0.0), v(1.0, 0.0)], &[], EPS), Err(AxiomError::NotFinite));
}

fn script(ops: &str) -> String {
    format!(
        r#"{{ "format": "kamiori-script", "version": 2, "paper": {{ "shape": "square", "size": 1.0 }},
            "steps": [ {{ "title": "Axioms", "ops": [ {ops} ] }} ] }}"#
    )
}

/// Sheet points on the line through `a` and `b` that are vertices of creases.
fn crease_on_line(doc: &Document, a: DVec2, b: DVec2) -> bool {
    let mesh = &doc.model().mesh;
    let dir = (b - a).normalize();
    mesh.edges().any(|(_, e)| {
        e.kind == kamiori_core::EdgeKind::Crease
            && e.ends.iter().all(|&end| (mesh.vertex(end).world.truncate() - a).perp_dot(dir).abs() < 1e-9)
    })
}

#[test]
fn an_axiom_crease_folds_like_any_other() {
    // Axiom 3 sends the bottom edge onto the left: solution 0 is the diagonal y = x. Then valley along it.
    let doc = replay(&script(
        r#"{ "op": "crease", "axiom": 3, "lines": [[[0, 0], [1, 0]], [[0, 0], [0, 1]]] },
           { "op": "valley", "from": [0, 0], "to": [1, 1], "at": [0.8, 0.2] }"#,
    ));
    assert!(crease_on_line(&doc, v(0.0, 0.0), v(1.0, 1.0)));
    // The corner (1, 0) lies on (0, 1) now, flat.
    let corner = common::world_at(&doc, [1.0, 0.0]);
    assert!((corner.truncate() - v(0.0, 1.0)).length() < 1e-9, "{corner}");
    // Folding by touch along the axiom crease: axiom 2 (0, 0) onto (1, 0) creases x = 0.5; fold the right half over.
    let doc = replay(&script(
        r#"{ "op": "crease", "axiom": 2, "points": [[0, 0], [1, 0]] },
           { "op": "fold", "at": [0.9, 0.5], "angle": 180 }"#,
    ));
    let corner = common::world_at(&doc, [1.0, 1.0]);
    assert!((corner.truncate() - v(0.0, 1.0)).length() < 1e-9, "{corner}");
}

#[test]
fn the_solution_field_picks_one_and_a_missing_one_is_an_error() {
    // Axiom 5 through the corner (0, 0), taking (1, 0) onto y = 0.5: solution 0 at 15°, solution 1 at 75°.
    let ops = |solution: usize| {
        format!(
            r#"{{ "op": "crease", "axiom": 5, "points": [[0, 0], [1, 0]], "lines": [[[0, 0.5], [1, 0.5]]], "solution": {solution} }}"#
        )
    };
    let at = |deg: f64| v(deg.to_radians().cos(), deg.to_radians().sin());
    assert!(crease_on_line(&replay(&script(&ops(0))), v(0.0, 0.0), at(15.0)));
    assert!(crease_on_line(&replay(&script(&ops(1))), v(0.0, 0.0), at(75.0)));
    let parsed = Script::parse(&script(&ops(2))).expect("parses");
    let err = Document::from_script(&parsed).expect_err("there is no third solution").to_string();
    assert!(err.contains("axiom 5 has 2 solution(s) here (0 to 1), not solution 2"), "{err}");
    let none = Script::parse(&script(
        r#"{ "op": "crease", "axiom": 5, "points": [[0, 0], [0.1, 0]], "lines": [[[0, 0.5], [1, 0.5]]] }"#,
    ))
    .expect("parses");
    let err = Document::from_script(&none).expect_err("no solution").to_string();
    assert!(err.contains("axiom 5 has no solution for these points and lines"), "{err}");
    assert!(!err.contains('\n'), "one line: {err}");
}

#[test]
fn axiom_creases_are_version_2_and_round_trip() {
    let op = Op::axiom_crease(4, vec![[0.25, 0.5]], vec![[[0.0, 0.0], [1.0, 0.0]]], 0, Layers::All);
    assert_eq!(op.version(), 2);
    assert_eq!(Op::crease([0.0, 0.0], [1.0, 1.0], Layers::All).version(), 1);
    let v1 = r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square", "size": 1.0 },
        "steps": [ { "title": "A", "ops": [ { "op": "crease", "axiom": 1, "points": [[0, 0], [1, 1]] } ] } ] }"#;
    let err = Script::parse(v1).expect_err("axioms need version 2").to_string();
    assert!(err.contains("needs \"version\": 2"), "{err}");
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    doc.begin_step("Axiom 4");
    doc.apply(op.clone()).expect("applies");
    assert!(crease_on_line(&doc, v(0.25, 0.0), v(0.25, 1.0)));
    let text = doc.script().to_json();
    assert!(!text.contains("\"from\""), "an axiom crease records its axiom, not a stroke: {text}");
    let again = Document::from_script(&Script::parse(&text).expect("parses")).expect("replays");
    assert_eq!(again.steps()[0].ops, [op]);
    // A crease with neither a stroke nor an axiom, or with both, is refused in one line.
    let mut doc = Document::new(PaperSpec::default()).expect("square");
    let bare = Op::Crease {
        from: None,
        to: None,
        layers: Layers::All,
        axiom: None,
        points: vec![],
        lines: vec![],
        solution: None,
    };
    assert_eq!(doc.apply(bare), Err(OpError::CreaseFields("a crease needs `from` and `to`, or an `axiom`")));
    let both = Op::Crease {
        from: Some([0.0, 0.0]),
        to: Some([1.0, 1.0]),
        layers: Layers::All,
        axiom: Some(1),
        points: vec![],
        lines: vec![],
        solution: None,
    };
    assert!(doc.apply(both).is_err());
}

#[test]
fn the_sample_script_creases_each_axiom_line_and_folds_along_the_last() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/axiom-creases.json"))
        .expect("the sample");
    let doc = replay(&text);
    // Axiom 3: y = x; axiom 2: x = 0.5; axiom 5 through (0.5, 0) taking (1, 0) onto y = x (at (0.5, 0.5)): solution 0
    // is y = x − 0.5 (45°; x = 0.5, the other landing at (0, 0), comes at 90°); axiom 7: y = 0.5.
    let mesh = &doc.model().mesh;
    let sheet_crease_on = |a: DVec2, b: DVec2| {
        let dir = (b - a).normalize();
        mesh.edges().any(|(_, e)| {
            e.kind == kamiori_core::EdgeKind::Crease
                && e.ends.iter().all(|&end| (mesh.vertex(end).sheet - a).perp_dot(dir).abs() < 1e-9)
        })
    };
    for (a, b) in
        [(v(0.0, 0.0), v(1.0, 1.0)), (v(0.5, 0.0), v(0.5, 1.0)), (v(0.5, 0.0), v(1.0, 0.5)), (v(0.0, 0.5), v(1.0, 0.5))]
    {
        assert!(sheet_crease_on(a, b), "a crease along {a}-{b}");
    }
    // The top edge came down onto the bottom.
    let corner = common::world_at(&doc, [0.0, 1.0]);
    assert!((corner.truncate() - v(0.0, 0.0)).length() < 1e-9, "{corner}");
    assert_eq!(doc.script().version, 2);
}
