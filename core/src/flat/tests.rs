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
