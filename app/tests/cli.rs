//! The command line as a user runs it: exit status 0 / 2 / 1 and one clear line on stderr.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn kamiori(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kamiori")).args(args).output().expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kamiori-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn write(name: &str, text: &str) -> PathBuf {
    let path = scratch(name);
    std::fs::write(&path, text).expect("write");
    path
}

fn sample() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/fold-in-half.json")
}

fn assert_bad_input(out: &Output, file: &Path, expected: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "one line: {stderr}");
    assert!(stderr.contains(&file.display().to_string()), "names the file: {stderr}");
    assert!(stderr.contains(expected), "`{stderr}` should say `{expected}`");
}

#[test]
fn fold_writes_a_fold_file_that_reopens() {
    let out_path = scratch("half.fold");
    let out = kamiori(&["fold", sample().to_str().expect("utf8"), "-o", out_path.to_str().expect("utf8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&out_path).expect("written");
    let json: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(json["file_creator"], "kamiori");
    assert_eq!(json["file_frames"].as_array().map(Vec::len), Some(1));
    assert_eq!(json["file_frames"][0]["frame_title"], "Valley fold in half");
    // The FOLD file is a valid input again, and gives the same bytes.
    let again = scratch("again.fold");
    let out = kamiori(&["fold", out_path.to_str().expect("utf8"), "-o", again.to_str().expect("utf8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(&again).expect("written"), text);
}

#[test]
fn bad_scripts_exit_2_with_one_line_naming_file_step_and_op() {
    let cases = [
        ("missing.json", None, "No such file"),
        ("garbage.json", Some("{ nope"), "not JSON"),
        ("version.json", Some(r#"{ "format": "kamiori-script", "version": 9, "steps": [] }"#), "version 9"),
        (
            "badop.json",
            Some(
                r#"{ "format": "kamiori-script", "version": 1, "steps": [ { "title": "a", "ops": [ { "op": "fold", "at": [0.5, 0.5], "angle": 90 } ] } ] }"#,
            ),
            "step 1 op 1 (fold)",
        ),
        (
            "stroke.json",
            Some(
                r#"{ "format": "kamiori-script", "version": 1, "steps": [ { "title": "a", "ops": [ { "op": "crease", "from": [3, 3], "to": [4, 4] } ] } ] }"#,
            ),
            "crosses no paper",
        ),
        ("foreign.fold", Some(r#"{ "file_spec": 1.1, "vertices_coords": [[0,0]] }"#), "kamiori:script"),
    ];
    for (name, text, expected) in cases {
        let path = match text {
            Some(t) => write(name, t),
            None => scratch(name),
        };
        let out = kamiori(&["fold", path.to_str().expect("utf8"), "-o", scratch("x.fold").to_str().expect("utf8")]);
        assert_bad_input(&out, &path, expected);
    }
}

#[test]
fn every_command_has_help() {
    for args in
        [vec!["--help"], vec!["fold", "--help"], vec!["cp", "--help"], vec!["render", "--help"], vec!["open", "--help"]]
    {
        let out = kamiori(&args);
        assert!(out.status.success(), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"), "{args:?}");
    }
}

#[test]
fn a_missing_argument_is_a_usage_error() {
    assert_eq!(kamiori(&["fold"]).status.code(), Some(2));
}
