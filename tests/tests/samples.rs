//! Every sample script in assets/ replays, writes FOLD, and that FOLD reopens to the same state.

use kamiori_core::{Document, Script, read_document, to_fold};

#[test]
fn every_sample_script_replays_and_round_trips_through_fold() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).expect("assets/scripts") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("json") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        let script = Script::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let doc = Document::from_script(&script).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        doc.model().mesh.validate().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(doc.model().mesh.rigidity_error() < 1e-9, "{}: faces stay rigid", path.display());
        let fold = serde_json::to_string(&to_fold(&doc)).expect("json");
        let reopened = read_document(&fold).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(reopened.model().mesh.world_positions(), doc.model().mesh.world_positions(), "{}", path.display());
        seen += 1;
    }
    assert!(seen >= 3, "found {seen} sample scripts");
}
