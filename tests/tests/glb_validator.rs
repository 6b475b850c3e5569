//! The `.glb` files `kamiori export` writes, checked by Khronos's glTF validator (npm gltf-validator, the
//! specification's reference checker that viewers are built against; tests/gltf-validator/check.mjs): the folding
//! of several samples, flat to the last step, has no error and no warning, one animation, morph targets and both
//! sides' materials; a file cut short is caught. Skipped (with a note) until `npm ci` has run in
//! tests/gltf-validator; tools/test.sh runs it after installing the package.

use std::path::Path;

use kamiori_core::{Document, Frames, Script, to_glb};

#[test]
fn the_glb_files_we_write_pass_the_khronos_validator() {
    let check = match kamiori_tests::node_checker("gltf-validator", "gltf-validator", "check.mjs") {
        Ok(check) => check,
        Err(why) => return eprintln!("skipped: {why}"),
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
    files.push(short);
    let (results, passed) = kamiori_tests::run_checker(&check, &files);
    let files = &files[..files.len() - 1];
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
    assert!(!passed, "the checker's exit status says nothing failed");
}
