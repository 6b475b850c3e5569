//! An independent check of the layer orders we write: each model is folded and solved here, written as a FOLD
//! file (2D folded `vertices_coords`, edges, assignments, faces, our first state as `faceOrders`, our number of
//! states), and tests/rabbit-ear/check.mjs has Rabbit Ear's layer solver (npm rabbit-ear 0.9.32) count the states
//! and confirm ours is one of them. Skipped (saying so) when `node` or the package (`npm ci` in tests/rabbit-ear)
//! is missing.

mod flat_cp;

use std::path::{Path, PathBuf};
use std::process::Command;

use kamiori_core::flat::{FlatInput, SolveOptions, solve};
use serde_json::json;

fn checker_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/rabbit-ear")
}

/// The models: the Rabbit Ear corpus files that are there, and Flat-Folder fixtures.
fn models() -> Vec<(String, FlatInput)> {
    let mut out = Vec::new();
    let corpus = [
        "re-bird-base-3d-cp.fold",
        "re-randlett-flapping-bird.fold",
        "re-crane-cp.fold",
        "re-crane-step.fold",
        "re-square-twist.fold",
        "re-layers-zipper.fold",
        "re-kraft-bird-base.fold",
    ];
    for name in corpus {
        if let Some(path) = flat_cp::corpus_file(name) {
            let mut cp = flat_cp::read_cp(&path);
            if name == "re-bird-base-3d-cp.fold" {
                cp.edges[0].1 = 'M';
            }
            out.push((name.to_string(), flat_cp::flat_input(&cp)));
        }
    }
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/flat-folder");
    for name in
        ["001_traditional_Sailboat", "002_traditional_Kabuto", "004_traditional_Crane", "045_traditionaloripa_Pig"]
    {
        let path = fixtures.join(format!("{name}.fold"));
        if path.exists() {
            out.push((name.to_string(), flat_cp::flat_input(&flat_cp::read_cp(&path))));
        }
    }
    out
}

fn write_fold(path: &Path, input: &FlatInput, face_orders: &[[i64; 3]], states: usize, expect_member: bool) {
    let assignment = |e: &kamiori_core::flat::FlatEdge| match (e.folded, e.assignment, e.faces[1]) {
        (_, _, None) => "B",
        (true, Some(kamiori_core::flat::Mv::Mountain), _) => "M",
        (true, Some(kamiori_core::flat::Mv::Valley), _) => "V",
        (true, None, _) => "U",
        (false, _, _) => "F",
    };
    let fold = json!({
        "file_spec": 1.2,
        "file_creator": "kamiori-core tests/flat_rabbit_ear.rs",
        "frame_classes": ["foldedForm"],
        "vertices_coords": input.vertices.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
        "edges_vertices": input.edges.iter().map(|e| e.ends).collect::<Vec<_>>(),
        "edges_assignment": input.edges.iter().map(assignment).collect::<Vec<_>>(),
        "faces_vertices": input.faces,
        "faceOrders": face_orders,
        "kamiori:faces_flipped": input.flipped,
        "kamiori:states": states,
        "kamiori:expect_member": expect_member,
    });
    std::fs::write(path, serde_json::to_string(&fold).expect("json")).expect("writes");
}

#[test]
fn rabbit_ear_counts_our_states_and_accepts_our_orders() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("flat-rabbit-ear");
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let mut files = Vec::new();
    for (name, input) in models() {
        let solution = solve(&input, &SolveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let path = dir.join(format!("{}.fold", name.trim_end_matches(".fold")));
        let orders = solution.order.face_orders(&input);
        write_fold(&path, &input, &orders, solution.states, true);
        files.push(path);
        // A control: a unique state with one pair flipped is no state, so the check can fail.
        if solution.states == 1 && !orders.is_empty() {
            let mut wrong = orders.clone();
            let k = wrong.len() / 2;
            wrong[k][2] = -wrong[k][2];
            let path = dir.join(format!("{}-one-pair-flipped.fold", name.trim_end_matches(".fold")));
            write_fold(&path, &input, &wrong, solution.states, false);
            files.push(path);
        }
    }
    // The flat states our named folds leave (the sample scripts), with the order the fold wrote as the faces'
    // stack ranks: Rabbit Ear must find that order among the states of the same folded sheet. (The crane's neck and
    // tail sample is left out: Rabbit Ear 0.9.32 runs past a minute on it, reporting invalid partial states; so is
    // the frog base, past fifteen minutes on this sheet. Both are checked from their FOLD output, frame by frame, in
    // tests/tests/fold_output.rs.)
    for name in ["preliminary-base", "waterbomb-base", "bird-base", "kite-reverse-folds", "squashed-preliminary-base"] {
        let script = std::fs::read_to_string(format!("{}/../assets/scripts/{name}.json", env!("CARGO_MANIFEST_DIR")))
            .expect("sample");
        let doc = kamiori_core::Document::from_script(&kamiori_core::Script::parse(&script).expect("parses"))
            .expect("replays");
        let mesh = &doc.model().mesh;
        let input = kamiori_core::named::flat_input(mesh);
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let order = kamiori_core::flat::LayerOrder::from_pairs(
            kamiori_core::flat::overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, stacks[f] > stacks[g])),
        );
        kamiori_core::flat::check(&input, &order).unwrap_or_else(|e| panic!("{name}: {e}"));
        let solution = solve(&input, &SolveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let path = dir.join(format!("named-{name}.fold"));
        write_fold(&path, &input, &order.face_orders(&input), solution.states, true);
        files.push(path);
    }
    // The flat states collapse leaves (corpus crease patterns collapsed to 100 %), read off the mesh as the named
    // folds' are: Rabbit Ear must find the stack-rank order among the states of that folded sheet.
    // (The collapsed crane is left out: Rabbit Ear 0.9.32 runs past a minute on the mesh collapse leaves.)
    for name in ["re-randlett-flapping-bird.fold"] {
        let Some(path) = flat_cp::corpus_file(name) else { continue };
        let (mut doc, _) = kamiori_core::read_document_with_notes(&std::fs::read_to_string(path).expect("reads"))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        doc.apply(kamiori_core::Op::Collapse { percent: 100.0, state: 0 }).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mesh = &doc.model().mesh;
        let input = kamiori_core::named::flat_input(mesh);
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let order = kamiori_core::flat::LayerOrder::from_pairs(
            kamiori_core::flat::overlapping_pairs(&input).into_iter().map(|(f, g)| (f, g, stacks[f] > stacks[g])),
        );
        kamiori_core::flat::check(&input, &order).unwrap_or_else(|e| panic!("{name}: {e}"));
        let solution = solve(&input, &SolveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let path = dir.join(format!("collapsed-{}.fold", name.trim_end_matches(".fold")));
        write_fold(&path, &input, &order.face_orders(&input), solution.states, true);
        files.push(path);
    }
    let installed = checker_dir().join("node_modules/rabbit-ear/package.json").exists();
    let node = Command::new("node").arg("--version").output().is_ok_and(|o| o.status.success());
    if !installed || !node {
        eprintln!(
            "skipped: {} (run `npm ci` in tests/rabbit-ear); wrote {} files to {}",
            if node { "rabbit-ear is not installed" } else { "node is not on PATH" },
            files.len(),
            dir.display()
        );
        return;
    }
    let output = Command::new("node").arg(checker_dir().join("check.mjs")).args(&files).output().expect("node runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let results: Vec<serde_json::Value> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("RESULT "))
        .map(|l| serde_json::from_str(l).expect("result json"))
        .collect();
    for r in &results {
        eprintln!("{r}");
    }
    assert_eq!(results.len(), files.len(), "one result per file; stderr: {}", String::from_utf8_lossy(&output.stderr));
    for r in &results {
        assert!(r["error"].is_null(), "{r}");
        assert_eq!(r["ours"], r["theirs"], "state counts differ: {r}");
        assert_eq!(r["member"], r["expect"], "our order is not one of Rabbit Ear's states (or a control is): {r}");
    }
    assert!(output.status.success());
}
