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

fn bird_base() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/corpus-mit/oe-birdbase.cp")
}

/// Pixels of a PNG that are mostly red (mountains) and mostly blue (valleys).
fn red_and_blue(path: &Path) -> (usize, usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).expect("png written")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let channels = info.color_type.samples();
    let pixels = buf[..info.buffer_size()].chunks(channels);
    let (mut red, mut blue) = (0, 0);
    for p in pixels {
        let (r, g, b) = (p[0], p[1], p[2]);
        red += usize::from(r > 200 && g < 80 && b < 80);
        blue += usize::from(b > 200 && r < 80 && g < 80);
    }
    (red, blue)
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
fn cp_draws_an_oriedita_crease_pattern_with_its_mountains_and_valleys() {
    let out_path = scratch("birdbase.png");
    let out =
        kamiori(&["cp", bird_base().to_str().expect("utf8"), "-o", out_path.to_str().expect("utf8"), "--size", "256"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (red, blue) = red_and_blue(&out_path);
    assert!(red > 500 && blue > 200, "mountains red and valleys blue: {red} red, {blue} blue pixels");
    let svg_path = scratch("birdbase.svg");
    let out = kamiori(&["cp", bird_base().to_str().expect("utf8"), "-o", svg_path.to_str().expect("utf8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(&svg_path).expect("svg written");
    assert_eq!(svg.matches("#ff0000").count(), 12, "12 mountain pieces");
    assert_eq!(svg.matches("#0000ff").count(), 6, "6 valley pieces");
}

#[test]
fn fold_opens_a_crease_pattern_as_a_pre_creased_sheet() {
    let out_path = scratch("birdbase.fold");
    let out = kamiori(&["fold", bird_base().to_str().expect("utf8"), "-o", out_path.to_str().expect("utf8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).expect("written")).expect("json");
    let letters: String =
        json["edges_assignment"].as_array().expect("list").iter().filter_map(|a| a.as_str()).collect();
    assert_eq!((letters.matches('B').count(), letters.matches('M').count(), letters.matches('V').count()), (8, 12, 6));
    assert_eq!(json["kamiori:script"]["paper"]["shape"], "polygon");
    assert_eq!(json["kamiori:script"]["paper"]["creases"].as_array().map(Vec::len), Some(18));
}

#[test]
fn a_garbage_crease_pattern_exits_2_with_one_line() {
    for (name, text, expected) in [
        ("garbage.cp", "this is not a crease pattern\n", "not a fold script, a FOLD file or a crease pattern"),
        ("broken.cp", "1 0 0 1 0\n2 0 0 1 oops\n", "line 2"),
        ("open.cp", "1 0 0 1 0\n1 1 0 1 1\n", "does not close a sheet"),
        ("broken.opx", "<?xml version=\"1.0\"?><java class=\"java.beans.XMLDecoder\"><object", "not closed"),
    ] {
        let path = write(name, text);
        let out = kamiori(&["cp", path.to_str().expect("utf8"), "-o", scratch("x.png").to_str().expect("utf8")]);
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
