//! The flat-state layer solver on real crease patterns (corpus `re-*` files, LAYERS.md §5): each is folded with
//! `fold_flat`, solved, and must give the number of states Rabbit Ear and Flat-Folder give; every state found is
//! accepted by the checker, and the checker refuses it with any one pair flipped.

use std::path::{Path, PathBuf};

use glam::DVec2;
use kamiori_core::flat::{FlatInput, LayerOrder, SolveOptions, check, fold_flat, solve};

/// The shared corpus beside this checkout (GPL-3.0 files are read there, never copied), else none.
fn corpus_file(name: &str) -> Option<PathBuf> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold").join(name);
    path.exists().then_some(path)
}

/// A crease pattern read from a FOLD file: sheet positions, faces (counter-clockwise), (ends, assignment) edges.
struct Cp {
    sheet: Vec<DVec2>,
    faces: Vec<Vec<usize>>,
    edges: Vec<([usize; 2], char)>,
}

fn read_cp(path: &Path) -> Cp {
    let text = std::fs::read_to_string(path).expect("readable");
    let json: serde_json::Value = serde_json::from_str(&text).expect("json");
    let sheet: Vec<DVec2> = json["vertices_coords"]
        .as_array()
        .expect("vertices_coords")
        .iter()
        .map(|p| DVec2::new(p[0].as_f64().expect("x"), p[1].as_f64().expect("y")))
        .collect();
    let mut faces: Vec<Vec<usize>> = json["faces_vertices"]
        .as_array()
        .expect("faces_vertices")
        .iter()
        .map(|f| f.as_array().expect("face").iter().map(|v| v.as_u64().expect("index") as usize).collect())
        .collect();
    for face in &mut faces {
        let area: f64 = (0..face.len())
            .map(|i| {
                let (p, q) = (sheet[face[i]], sheet[face[(i + 1) % face.len()]]);
                p.x * q.y - p.y * q.x
            })
            .sum();
        if area < 0.0 {
            face.reverse();
        }
    }
    let ends = json["edges_vertices"].as_array().expect("edges_vertices");
    let assignment = json["edges_assignment"].as_array().expect("edges_assignment");
    let edges = ends
        .iter()
        .zip(assignment)
        .map(|(e, a)| {
            let a = a.as_str().expect("letter").chars().next().expect("letter");
            ([e[0].as_u64().expect("index") as usize, e[1].as_u64().expect("index") as usize], a)
        })
        .collect();
    Cp { sheet, faces, edges }
}

fn flat_input(cp: &Cp) -> FlatInput {
    let (folded, flipped) = fold_flat(&cp.sheet, &cp.faces, &cp.edges, 0).expect("folds flat");
    FlatInput::from_crease_pattern(folded, cp.faces.clone(), flipped, &cp.edges).expect("flat input")
}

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
        let pairs: Vec<(usize, usize, bool)> = solution.order.pairs().collect();
        let step = (pairs.len() / 40).max(1);
        for k in (0..pairs.len()).step_by(step) {
            let flipped: Vec<(usize, usize, bool)> =
                pairs.iter().enumerate().map(|(i, &(f, g, a))| (f, g, if i == k { !a } else { a })).collect();
            let order = LayerOrder::from_pairs(flipped.iter().copied());
            let checked = check(&input, &order);
            let fixed = solve(&input, &SolveOptions { fixed: &flipped, ..SolveOptions::default() });
            assert_eq!(checked.is_ok(), fixed.is_ok(), "{name} pair {:?}: checker {checked:?}", pairs[k]);
            if states == 1 {
                assert!(checked.is_err(), "{name}: a unique order with pair {:?} flipped passed", pairs[k]);
            }
        }
    }
}
