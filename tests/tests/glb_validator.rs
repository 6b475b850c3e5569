//! The `.glb` files `kamiori export` writes, checked by Khronos's glTF validator (npm gltf-validator, the
//! specification's reference checker that viewers are built against; tests/gltf-validator/check.mjs): the folding
//! of several samples, flat to the last step, has no error and no warning, one animation, morph targets and both
//! sides' materials; a file cut short is caught. Skipped (with a note) until `npm ci` has run in
//! tests/gltf-validator; tools/test.sh runs it after installing the package.

use std::path::Path;
use std::process::Command;

use kamiori_core::{Document, Frames, Script, to_glb};

fn validator() -> Option<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("gltf-validator");
    let node = Command::new("node").arg("--version").output().is_ok_and(|o| o.status.success());
    (node && dir.join("node_modules/gltf-validator/package.json").exists()).then(|| dir.join("check.mjs"))
}

#[test]
fn the_glb_files_we_write_pass_the_khronos_validator() {
    let Some(check) = validator() else {
        eprintln!("skipped: gltf-validator is not installed (run `npm ci` in tests/gltf-validator) or node is missing");
        return;
    };
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("glb-validator");
    std::fs::create_dir_all(&out).expect("tmp dir");
    let mut files = Vec::new();
    for name in ["fold-in-half", "kite", "bird-base", "crane", "frog-base", "collapse-bird-base"] {
        let path = format!("{}/../assets/scripts/{name}.json", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).expect("sample");
        let doc = Document::from_script(&Script::parse(&text).expect("parses")).expect("replays");
        let bytes = to_glb(&Frames::of(&doc, None), doc.paper().front, doc.paper().back);
        let file = out.join(format!("{name}.glb"));
        std::fs::write(&file, &bytes).expect("written");
        files.push(file);
    }
    // A control: the crane cut short must fail.
    let whole = std::fs::read(&files[3]).expect("crane");
    let short = out.join("crane-cut-short.glb");
    std::fs::write(&short, &whole[..whole.len() / 2]).expect("written");
    let output = Command::new("node").arg(&check).args(&files).arg(&short).output().expect("node runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let results: Vec<serde_json::Value> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("RESULT "))
        .map(|l| serde_json::from_str(l).expect("result json"))
        .collect();
    assert_eq!(results.len(), files.len() + 1, "stderr: {}", String::from_utf8_lossy(&output.stderr));
    for r in &results[..files.len()] {
        eprintln!("{r}");
        assert_eq!((r["errors"].as_u64(), r["warnings"].as_u64()), (Some(0), Some(0)), "{r}");
        assert_eq!(r["animations"].as_u64(), Some(1), "{r}");
        assert_eq!(r["morphTargets"].as_bool(), Some(true), "{r}");
        assert_eq!(r["materials"].as_u64(), Some(2), "{r}");
    }
    assert!(
        results[files.len()]["errors"].as_u64().unwrap_or(0) > 0,
        "the cut-short file passed: {}",
        results[files.len()]
    );
    assert!(!output.status.success(), "the checker's exit status says nothing failed");
}
