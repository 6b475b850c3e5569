//! What `kamiori fold` writes, checked from the FOLD file alone by an outside program, as a replayer of scripts
//! written to DESIGN.md section 3b would check it: every sample script and every script of
//! tests/fixtures/v2-scripts (bases, reverse folds on a kite, squashes, sinks, petals, rabbit ears, pleats, crimps,
//! axioms, valley and mountain folds through `flap`, `all` and n layers, written from the contract, not from the
//! samples) is folded and written as FOLD, and tests/rabbit-ear/check-output.mjs checks each file: isometry and
//! flat faces in every frame, Maekawa and Kawasaki at every folded vertex of the final crease pattern, and every
//! flat frame's `faceOrders` one of Rabbit Ear's layer states. The scripts under `refused/` ask for folds paper
//! does not allow: each must be refused with a reason naming its step and op, never a panic.
//!
//! The Rabbit Ear half is skipped (with a note) until `npm ci` has run in tests/rabbit-ear; tools/test.sh runs it
//! after installing the package.

use std::path::{Path, PathBuf};

use kamiori_core::{Document, Script, to_fold};

fn scripts_in(dir: &Path) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("entry").path())
        .filter(|p| p.extension().and_then(|e| e.to_str()) == Some("json"))
        .collect();
    paths.sort();
    paths
}

fn replay(path: &Path) -> Result<Document, String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let script = Script::parse(&text).map_err(|e| e.to_string())?;
    Document::from_script(&script).map_err(|e| e.to_string())
}

#[test]
fn folded_scripts_pass_an_outside_check_of_their_fold_output() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fixtures = root.join("fixtures/v2-scripts");
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fold-output");
    std::fs::create_dir_all(&out).expect("tmp dir");
    let mut files = Vec::new();
    for (prefix, dir) in [("sample", root.join("../assets/scripts")), ("v2", fixtures.clone())] {
        for path in scripts_in(&dir) {
            let doc = replay(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let name = path.file_stem().and_then(|s| s.to_str()).expect("name");
            let file = out.join(format!("{prefix}-{name}.fold"));
            std::fs::write(&file, serde_json::to_string(&to_fold(&doc)).expect("json")).expect("written");
            files.push(file);
        }
    }
    assert!(files.len() >= 40, "only {} scripts", files.len());
    for path in scripts_in(&fixtures.join("refused")) {
        let err = replay(&path).expect_err(&format!("{} must be refused", path.display()));
        assert!(
            err.contains("step ") && err.contains(" op "),
            "{}: the reason names no step and op: {err}",
            path.display()
        );
    }
    let checker = match kamiori_tests::node_checker("rabbit-ear", "rabbit-ear", "check-output.mjs") {
        Ok(checker) => checker,
        Err(why) => {
            eprintln!("skipped the outside check: {why}; wrote {} files to {}", files.len(), out.display());
            return;
        }
    };
    let (results, _) = kamiori_tests::run_checker(&checker, &files);
    let mut flat_frames = 0;
    for r in &results {
        let problems: Vec<&str> =
            r["problems"].as_array().expect("problems").iter().filter_map(|p| p.as_str()).collect();
        // The one known exception: a collapse to 50 % of the bird base, which is not rigidly foldable (kamiori says
        // so in a `note:`), so its half-way frame is strained; its flat frame is checked like every other.
        let strained_on_the_way = r["file"].as_str().is_some_and(|f| f.ends_with("sample-collapse-bird-base.fold"))
            && problems.iter().all(|p| p.starts_with("Collapse half way: an edge's length changes"));
        assert!(problems.is_empty() || strained_on_the_way, "{r}");
        flat_frames += r["flatFrames"].as_u64().unwrap_or(0);
    }
    eprintln!("{} files, {flat_frames} flat frames: every order one of Rabbit Ear's states", results.len());
}

/// The checker can fail: a layer order with one pair flipped, an edge stretched and a crease turned the other way
/// are each caught.
#[test]
fn the_outside_check_catches_a_wrong_order_a_stretched_edge_and_a_wrong_crease() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let checker = match kamiori_tests::node_checker("rabbit-ear", "rabbit-ear", "check-output.mjs") {
        Ok(checker) => checker,
        Err(why) => return eprintln!("skipped: {why}"),
    };
    let doc = replay(&root.join("../assets/scripts/bird-base.json")).expect("replays");
    let good = to_fold(&doc);
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fold-output-controls");
    std::fs::create_dir_all(&out).expect("tmp dir");
    let last = good["file_frames"].as_array().expect("frames").len() - 1;
    let mut flipped = good.clone();
    let orders = flipped["file_frames"][last]["faceOrders"].as_array_mut().expect("orders");
    let k = orders.len() / 2;
    orders[k][2] = serde_json::json!(-orders[k][2].as_i64().expect("sign"));
    let mut stretched = good.clone();
    let x = stretched["file_frames"][last]["vertices_coords"][5][0].as_f64().expect("x");
    stretched["file_frames"][last]["vertices_coords"][5][0] = serde_json::json!(x + 0.01);
    let mut turned = good.clone();
    let assignment = turned["file_frames"][last]["edges_assignment"].as_array_mut().expect("assignment");
    let m = assignment.iter().position(|a| a == "M").expect("a mountain");
    assignment[m] = serde_json::json!("V");
    for (name, fold, expect) in [
        ("good", &good, None),
        ("flipped", &flipped, Some("faceOrders is not one of")),
        ("stretched", &stretched, Some("an edge's length changes")),
        ("turned", &turned, Some("fails Maekawa")),
    ] {
        let file = out.join(format!("{name}.fold"));
        std::fs::write(&file, serde_json::to_string(fold).expect("json")).expect("written");
        let (results, passed) = kamiori_tests::run_checker(&checker, std::slice::from_ref(&file));
        let result = results[0].to_string();
        match expect {
            None => assert!(passed && result.contains("\"problems\":[]"), "{name}: {result}"),
            Some(problem) => assert!(!passed && result.contains(problem), "{name}: {result}"),
        }
    }
}
