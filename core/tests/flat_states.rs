//! The flat-state layer solver on real crease patterns (corpus `re-*` files, LAYERS.md §5): each is folded with
//! `fold_flat`, solved, and must give the number of states Rabbit Ear and Flat-Folder give; every state found is
//! accepted by the checker, and the checker refuses it with any one pair flipped.

mod flat_cp;

use std::path::Path;

use flat_cp::{Cp, corpus_file, flat_input, read_cp};
use kamiori_core::flat::{Checker, LayerOrder, SolveOptions, check, enumerate, solve};

/// The corpus models of LAYERS.md §5: (file, faces, overlapping pairs, states).
const MODELS: [(&str, usize, usize, usize); 8] = [
    ("re-bird-base-3d-cp.fold", 16, 120, 1),
    ("re-randlett-flapping-bird.fold", 26, 125, 1),
    ("re-crane.fold", 59, 838, 3),
    ("re-crane-cp.fold", 59, 838, 3),
    ("re-crane-step.fold", 44, 546, 25),
    ("re-kraft-bird-base.fold", 328, 5848, 144),
    ("re-square-twist.fold", 9, 28, 1),
    ("re-layers-zipper.fold", 25, 300, 1716),
];

/// The model's crease pattern as LAYERS.md §5 folds it: the 3D bird base has all four central half-diagonals
/// valley (a partly folded state); flat, one of them is a mountain.
fn model_cp(name: &str, path: &Path) -> Cp {
    let mut cp = read_cp(path);
    if name == "re-bird-base-3d-cp.fold" {
        cp.edges[0].1 = 'M';
    }
    cp
}

#[test]
fn corpus_models_have_the_state_counts_of_rabbit_ear_and_flat_folder() {
    for (name, faces, pairs, states) in MODELS {
        let Some(path) = corpus_file(name) else {
            eprintln!("skipped {name}: ../shared/corpus is not beside this checkout");
            continue;
        };
        let input = flat_input(&model_cp(name, &path));
        let solution = solve(&input, &SolveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(input.faces.len(), faces, "{name} faces");
        assert_eq!(solution.order.len(), pairs, "{name} pairs");
        assert_eq!(solution.states, states, "{name} states {:?}", solution.component_states);
        check(&input, &solution.order).unwrap_or_else(|e| panic!("{name}: the checker refuses the solution: {e}"));
    }
}

#[test]
fn the_3d_bird_base_assignment_does_not_fold_flat() {
    let Some(path) = corpus_file("re-bird-base-3d-cp.fold") else {
        eprintln!("skipped: ../shared/corpus is not beside this checkout");
        return;
    };
    let input = flat_input(&read_cp(&path));
    let error = solve(&input, &SolveOptions::default()).expect_err("four valleys at the centre cannot lie flat");
    assert!(!error.faces.is_empty(), "the conflict names its faces: {error}");
}

/// Flipping one pair of a solution: the checker accepts it exactly when the solver, with every pair fixed,
/// accepts it too (with one state, never).
#[test]
fn the_checker_and_the_solver_agree_on_orders_with_one_pair_flipped() {
    for (name, _, _, states) in MODELS {
        let Some(path) = corpus_file(name) else { continue };
        let input = flat_input(&model_cp(name, &path));
        let solution = solve(&input, &SolveOptions::default()).expect("solves");
        let checker = Checker::new(&input).expect("geometry");
        let pairs: Vec<(usize, usize, bool)> = solution.order.pairs().collect();
        let step = (pairs.len() / 40).max(1);
        for k in (0..pairs.len()).step_by(step) {
            let flipped: Vec<(usize, usize, bool)> =
                pairs.iter().enumerate().map(|(i, &(f, g, a))| (f, g, if i == k { !a } else { a })).collect();
            let order = LayerOrder::from_pairs(flipped.iter().copied());
            let checked = checker.check(&order);
            let fixed = solve(&input, &SolveOptions { fixed: &flipped, ..SolveOptions::default() });
            assert_eq!(checked.is_ok(), fixed.is_ok(), "{name} pair {:?}: checker {checked:?}", pairs[k]);
            if states == 1 {
                assert!(checked.is_err(), "{name}: a unique order with pair {:?} flipped passed", pairs[k]);
            }
        }
    }
}

/// LAYERS.md §5: the checker runs on every state, and the states are distinct.
#[test]
fn every_state_of_the_corpus_models_passes_the_checker() {
    for (name, _, _, states) in MODELS {
        let Some(path) = corpus_file(name) else { continue };
        let input = flat_input(&model_cp(name, &path));
        let all = enumerate(&input, &SolveOptions::default(), 10_000).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(all.len(), states, "{name}");
        let first = solve(&input, &SolveOptions::default()).expect("solves").order;
        assert_eq!(all[0], first, "{name}: the first state is solve's");
        let checker = Checker::new(&input).expect("geometry");
        for (i, order) in all.iter().enumerate() {
            checker.check(order).unwrap_or_else(|e| panic!("{name} state {i}: {e}"));
        }
        let mut keys: Vec<Vec<bool>> = all.iter().map(|o| o.pairs().map(|(_, _, a)| a).collect()).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), states, "{name}: states repeat");
    }
}
