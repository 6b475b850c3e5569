//! Unit tests of the flat-state layer solver on small hand-made cases.

use glam::DVec2;

use super::*;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

#[test]
fn valley_fold_puts_the_fronts_face_to_face() {
    let sheet = [v(0.0, 0.0), v(0.5, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.5, 1.0), v(0.0, 1.0)];
    let faces = vec![vec![0, 1, 4, 5], vec![1, 2, 3, 4]];
    let edges =
        [([0, 1], 'B'), ([1, 2], 'B'), ([2, 3], 'B'), ([3, 4], 'B'), ([4, 5], 'B'), ([5, 0], 'B'), ([1, 4], 'V')];
    let (folded, flipped) = fold_flat(&sheet, &faces, &edges, 0).expect("folds");
    assert_eq!(flipped, vec![false, true]);
    let input = FlatInput::from_crease_pattern(folded, faces, flipped, &edges).expect("input");
    assert_eq!(overlapping_pairs(&input), vec![(0, 1)]);
    let solution = solve(&input, &SolveOptions::default()).expect("solves");
    assert_eq!(solution.states, 1);
    assert_eq!(solution.order.above(1, 0), Some(true));
    assert_eq!(solution.order.face_orders(&input), vec![[0, 1, 1]]);
    check(&input, &solution.order).expect("valid");
    let flipped_order = LayerOrder::from_pairs([(0, 1, true)]);
    assert!(check(&input, &flipped_order).is_err());
}

/// A strip [0, 3] × [0, 1] creased at x = 1 and x = 2, folded from its middle third.
fn strip_of_three(left: char, right: char) -> FlatInput {
    let sheet =
        [v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(3.0, 0.0), v(3.0, 1.0), v(2.0, 1.0), v(1.0, 1.0), v(0.0, 1.0)];
    let faces = vec![vec![0, 1, 6, 7], vec![1, 2, 5, 6], vec![2, 3, 4, 5]];
    let mut edges: Vec<([usize; 2], char)> = (0..8).map(|i| ([i, (i + 1) % 8], 'B')).collect();
    edges.push(([1, 6], left));
    edges.push(([2, 5], right));
    let (folded, flipped) = fold_flat(&sheet, &faces, &edges, 1).expect("folds");
    FlatInput::from_crease_pattern(folded, faces, flipped, &edges).expect("input")
}

#[test]
fn letter_fold_has_two_states_and_prefer_picks_the_top_flap() {
    let input = strip_of_three('V', 'V');
    assert_eq!(overlapping_pairs(&input), vec![(0, 1), (0, 2), (1, 2)]);
    let right_on_top = |f: usize, g: usize| ((f, g) == (0, 2)).then_some(false);
    let options = SolveOptions { prefer: &right_on_top, ..SolveOptions::default() };
    let solution = solve(&input, &options).expect("solves");
    assert_eq!((solution.states, solution.components), (2, 1));
    assert_eq!(solution.order.above(2, 0), Some(true));
    assert_eq!(solution.order.heights(3), Some(vec![1, 0, 2]));
    check(&input, &solution.order).expect("valid");
    let fixed = [(0, 2, true)];
    let left_on_top = solve(&input, &SolveOptions { fixed: &fixed, ..SolveOptions::default() }).expect("solves");
    assert_eq!((left_on_top.states, left_on_top.order.above(0, 2)), (1, Some(true)));
    check(&input, &left_on_top.order).expect("valid");
}

#[test]
fn zig_zag_has_one_state_three_layers_deep() {
    let input = strip_of_three('V', 'M');
    let solution = solve(&input, &SolveOptions::default()).expect("solves");
    assert_eq!((solution.states, solution.components), (1, 0));
    // Middle third front up; the left flap valley folds onto it, the right one mountain folds under it.
    assert_eq!(solution.order.heights(3), Some(vec![2, 1, 0]));
    check(&input, &solution.order).expect("valid");
    for (f, g, a) in solution.order.pairs() {
        let flipped = LayerOrder::from_pairs(
            solution.order.pairs().map(|(x, y, b)| (x, y, if (x, y) == (f, g) { !a } else { b })),
        );
        assert!(check(&input, &flipped).is_err(), "pair {f}, {g} flipped passed");
    }
}

#[test]
fn fixing_a_pair_against_the_creases_names_the_faces() {
    let input = strip_of_three('V', 'M');
    let fixed = [(0, 2, false)];
    let error = solve(&input, &SolveOptions { fixed: &fixed, ..SolveOptions::default() }).expect_err("contradiction");
    assert!(error.faces.contains(&0) && error.faces.contains(&2), "{error}");
    assert!(!error.to_string().contains('\n'));
}

/// A square twist on an 8 × 8 sheet: a central square (4,3) (5,4) (4,5) (3,4) with two axis-parallel pleat lines
/// from each corner, all four sides of the square mountains.
/// A crease pattern: sheet positions, faces, (ends, assignment) edges.
type Pattern = (Vec<DVec2>, Vec<Vec<usize>>, Vec<([usize; 2], char)>);

fn square_twist() -> Pattern {
    let sheet = vec![
        v(0.0, 0.0),
        v(4.0, 0.0),
        v(5.0, 0.0),
        v(8.0, 0.0),
        v(8.0, 4.0),
        v(8.0, 5.0),
        v(8.0, 8.0),
        v(4.0, 8.0),
        v(3.0, 8.0),
        v(0.0, 8.0),
        v(0.0, 4.0),
        v(0.0, 3.0), // border: 0..12
        v(4.0, 3.0),
        v(5.0, 4.0),
        v(4.0, 5.0),
        v(3.0, 4.0), // the square: 12 A, 13 B, 14 C, 15 D
    ];
    let faces = vec![
        vec![0, 1, 12, 11],
        vec![1, 2, 13, 12],
        vec![2, 3, 4, 13],
        vec![13, 4, 5, 14],
        vec![14, 5, 6, 7],
        vec![15, 14, 7, 8],
        vec![10, 15, 8, 9],
        vec![11, 12, 15, 10],
        vec![12, 13, 14, 15],
    ];
    let mut edges: Vec<([usize; 2], char)> = (0..12).map(|i| ([i, (i + 1) % 12], 'B')).collect();
    edges.extend([
        ([12, 13], 'M'),
        ([13, 14], 'M'),
        ([14, 15], 'M'),
        ([15, 12], 'M'),
        ([12, 1], 'M'),
        ([12, 11], 'V'),
        ([13, 2], 'V'),
        ([13, 4], 'M'),
        ([14, 5], 'V'),
        ([14, 7], 'M'),
        ([15, 8], 'V'),
        ([15, 10], 'M'),
    ]);
    (sheet, faces, edges)
}

#[test]
fn square_twist_is_cyclic_yet_valid_in_every_cell() {
    let (sheet, faces, edges) = square_twist();
    let (folded, flipped) = fold_flat(&sheet, &faces, &edges, 8).expect("a square twist folds flat");
    let input = FlatInput::from_crease_pattern(folded, faces, flipped, &edges).expect("input");
    let solution = solve(&input, &SolveOptions::default()).expect("solves");
    assert_eq!(solution.states, 1);
    assert_eq!(solution.order.heights(9), None, "no global stack: the four flaps overlap in a cycle");
    check(&input, &solution.order).expect("valid per cell");
}

#[test]
fn a_vertex_that_breaks_kawasaki_is_named() {
    // A single crease from the middle of the bottom edge to an off-centre point of the top: both halves flat,
    // plus a second crease that cannot fold with it.
    let sheet = [v(0.0, 0.0), v(0.5, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.6, 1.0), v(0.0, 1.0), v(0.5, 0.5)];
    let faces = vec![vec![0, 1, 6, 4, 5], vec![1, 2, 3, 4, 6]];
    let edges = [
        ([0, 1], 'B'),
        ([1, 2], 'B'),
        ([2, 3], 'B'),
        ([3, 4], 'B'),
        ([4, 5], 'B'),
        ([5, 0], 'B'),
        ([1, 6], 'V'),
        ([6, 4], 'V'),
    ];
    let error = fold_flat(&sheet, &faces, &edges, 0).expect_err("a bent crease does not fold flat");
    assert!(error.reason.contains("vertex"), "{error}");
}

#[test]
fn bad_input_is_refused_with_one_line_not_a_panic() {
    let good = strip_of_three('V', 'M');
    let mut concave = good.clone();
    concave.vertices[6] = v(1.9, 0.5);
    let mut out_of_range = good.clone();
    out_of_range.faces[0][0] = 99;
    let mut nan = good.clone();
    nan.vertices[0] = v(f64::NAN, 0.0);
    let mut no_edges = good.clone();
    no_edges.edges.clear();
    let mut short_flips = good.clone();
    short_flips.flipped.pop();
    for (what, input) in
        [("concave", concave), ("index", out_of_range), ("nan", nan), ("edges", no_edges), ("flips", short_flips)]
    {
        let error = solve(&input, &SolveOptions::default()).expect_err(what);
        assert!(!error.to_string().contains('\n'), "{what}: {error}");
        assert!(check(&input, &LayerOrder::default()).is_err() || what == "concave", "{what}");
    }
    assert!(fold_flat(&[v(0.0, 0.0)], &[vec![0, 1, 2]], &[], 0).is_err());
    assert!(fold_flat(&[v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)], &[vec![0, 1, 2]], &[([0, 1], 'X')], 0).is_err());
}

#[test]
fn three_sheets_stacked_in_a_cycle_over_one_region_are_refused() {
    // Three loose unit squares, each shifted a little: all three share a region.
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    let mut edges = Vec::new();
    for (k, shift) in [v(0.0, 0.0), v(0.3, 0.1), v(0.1, 0.3)].into_iter().enumerate() {
        let base = vertices.len();
        vertices.extend([v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)].map(|p| p + shift));
        faces.push((base..base + 4).collect::<Vec<_>>());
        for i in 0..4 {
            edges.push(FlatEdge {
                ends: [base + i, base + (i + 1) % 4],
                faces: [Some(k), None],
                folded: false,
                assignment: None,
            });
        }
    }
    let input = FlatInput { vertices, faces, flipped: vec![false; 3], edges };
    let solution = solve(&input, &SolveOptions::default()).expect("loose sheets stack");
    assert_eq!(solution.states, 6, "three loose sheets over one region: 3! stackings");
    let cycle = LayerOrder::from_pairs([(0, 1, true), (1, 2, true), (2, 0, true)]);
    let error = check(&input, &cycle).expect_err("a cycle over a shared region");
    assert_eq!(error.faces, vec![0, 1, 2]);
    assert!(
        solve(&input, &SolveOptions { fixed: &[(0, 1, true), (1, 2, true), (2, 0, true)], ..SolveOptions::default() })
            .is_err()
    );
}
