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
fn axiom_creases_fold_through_the_command_line_and_a_missing_solution_exits_2() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/axiom-creases.json");
    let out_path = scratch("axioms.fold");
    let out = kamiori(&["fold", utf8(&script), "-o", utf8(&out_path)]);
    assert_ok(&out);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).expect("written")).expect("json");
    assert_eq!(json["file_frames"].as_array().map(Vec::len), Some(4), "one frame per step");
    // The key frame holds the axiom creases: the diagonal, x = 0.5, y = 0.5 (folded: V) and axiom 5's line.
    let assignments = json["edges_assignment"].as_array().expect("assignments");
    assert!(assignments.iter().any(|a| a == "V"), "the last step folds along its axiom crease");
    let svg = scratch("axioms.svg");
    assert_ok(&kamiori(&["diagrams", utf8(&script), "-o", utf8(&svg)]));
    assert!(std::fs::metadata(&svg).expect("diagrams written").len() > 0);
    let bad = write(
        "no-solution.json",
        r#"{ "format": "kamiori-script", "version": 2, "steps": [ { "title": "a", "ops": [ { "op": "crease", "axiom": 5, "points": [[0, 0], [0.1, 0]], "lines": [[[0, 0.5], [1, 0.5]]] } ] } ] }"#,
    );
    let out = kamiori(&["fold", utf8(&bad), "-o", utf8(&scratch("x.fold"))]);
    assert_bad_input(&out, &bad, "axiom 5 has no solution");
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
        ("broken.opx", "<?xml version=\"1.0\"?><java class=\"java.beans.XMLDecoder\"><object", "never closed"),
    ] {
        let path = write(name, text);
        let out = kamiori(&["cp", path.to_str().expect("utf8"), "-o", scratch("x.png").to_str().expect("utf8")]);
        assert_bad_input(&out, &path, expected);
    }
}

#[test]
fn every_command_has_help() {
    for args in [
        vec!["--help"],
        vec!["fold", "--help"],
        vec!["cp", "--help"],
        vec!["render", "--help"],
        vec!["open", "--help"],
        vec!["diagrams", "--help"],
        vec!["animate", "--help"],
        vec!["export", "--help"],
    ] {
        let out = kamiori(&args);
        assert!(out.status.success(), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"), "{args:?}");
    }
}

#[test]
fn a_missing_argument_is_a_usage_error() {
    assert_eq!(kamiori(&["fold"]).status.code(), Some(2));
}

fn kite() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/kite.json")
}

fn utf8(p: &Path) -> &str {
    p.to_str().expect("utf8")
}

fn assert_ok(out: &Output) {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn diagrams_write_a_pdf_an_svg_and_a_directory_of_pngs() {
    let pdf = scratch("kite.pdf");
    assert_ok(&kamiori(&["diagrams", utf8(&kite()), "-o", utf8(&pdf)]));
    let bytes = std::fs::read(&pdf).expect("pdf written");
    assert!(bytes.starts_with(b"%PDF-") && bytes.windows(5).any(|w| w == b"%%EOF"));
    assert!(String::from_utf8_lossy(&bytes).contains("/Count 2"), "title page + one page of 5 steps");

    let svg = scratch("kite.svg");
    assert_ok(&kamiori(&["diagrams", utf8(&kite()), "-o", utf8(&svg), "--title", "A kite"]));
    let text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(text.contains(">A kite</text>") && text.contains(">Lift the tip</text>"));
    assert_eq!(text.matches(r#"<g class="symbol fold-unfold">"#).count(), 1);
    assert_eq!(text.matches(r#"<g class="symbol valley-fold">"#).count(), 4);

    let dir = scratch("kite-steps");
    let _ = std::fs::remove_dir_all(&dir);
    assert_ok(&kamiori(&["diagrams", utf8(&kite()), "-o", &format!("{}/", dir.display()), "--size", "200"]));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("dir written")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["finished.png", "step-01.png", "step-02.png", "step-03.png", "step-04.png", "step-05.png"]);
    let decoder =
        png::Decoder::new(std::io::BufReader::new(std::fs::File::open(dir.join("step-01.png")).expect("png")));
    let info = decoder.read_info().expect("decodes");
    assert_eq!((info.info().width, info.info().height), (200, 200));
}

#[test]
fn diagrams_and_animate_refuse_bad_input_with_exit_2() {
    let garbage = write("garbage-d.json", "{ nope");
    let out = kamiori(&["diagrams", utf8(&garbage), "-o", utf8(&scratch("g.pdf"))]);
    assert_bad_input(&out, &garbage, "not JSON");
    let empty = write("empty.json", r#"{ "format": "kamiori-script", "version": 1, "steps": [] }"#);
    let out = kamiori(&["diagrams", utf8(&empty), "-o", utf8(&scratch("e.pdf"))]);
    assert_bad_input(&out, &empty, "records no steps");
    let bad_ext = scratch("d.docx");
    assert_bad_input(&kamiori(&["diagrams", utf8(&kite()), "-o", utf8(&bad_ext)]), &bad_ext, ".pdf or .svg");
    let out = kamiori(&["animate", utf8(&garbage), "-o", utf8(&scratch("g.gif"))]);
    assert_bad_input(&out, &garbage, "not JSON");
    let out = kamiori(&["animate", utf8(&empty), "-o", utf8(&scratch("e.gif"))]);
    assert_bad_input(&out, &empty, "records no steps");
    let mp4 = scratch("a.mp4");
    assert_bad_input(&kamiori(&["animate", utf8(&kite()), "-o", utf8(&mp4)]), &mp4, ".gif or .apng");
    let out = kamiori(&["animate", utf8(&kite()), "-o", utf8(&scratch("f.gif")), "--fps", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!scratch("f.gif").exists() && !scratch("f.gif.part").exists());
}

/// The frames of a GIF: (width, height) and each frame's RGBA pixels.
fn gif_frames(path: &Path) -> (u16, u16, Vec<Vec<u8>>) {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(std::fs::File::open(path).expect("gif written")).expect("gif header");
    let (w, h) = (decoder.width(), decoder.height());
    let mut frames = Vec::new();
    while let Some(frame) = decoder.read_next_frame().expect("gif frame") {
        frames.push(frame.buffer.to_vec());
    }
    (w, h, frames)
}

fn png_rgba(path: &Path) -> Vec<u8> {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).expect("png")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("frame");
    buf.truncate(info.buffer_size());
    buf
}

fn mean_difference(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| f64::from(x.abs_diff(*y))).sum::<f64>() / a.len() as f64
}

#[test]
fn animate_writes_a_gif_and_an_apng_with_a_frame_per_moment_ending_as_render_does() {
    // 5 steps of 3 frames each, and the flat sheet first.
    let gif_path = scratch("kite.gif");
    let args = ["--size", "96x80", "--fps", "6", "--step-seconds", "0.5", "--view", "top"];
    assert_ok(&kamiori(&[&["animate", utf8(&kite()), "-o", utf8(&gif_path)][..], &args].concat()));
    let (w, h, frames) = gif_frames(&gif_path);
    assert_eq!((w, h, frames.len()), (96, 80, 16));
    assert!(!scratch("kite.gif.part").exists());

    let apng = scratch("kite.apng");
    assert_ok(&kamiori(&[&["animate", utf8(&kite()), "-o", utf8(&apng)][..], &args].concat()));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&apng).expect("apng")));
    let mut reader = decoder.read_info().expect("apng header");
    let control = reader.info().animation_control().expect("animated");
    assert_eq!(control.num_frames, 16);
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let mut last = Vec::new();
    let mut first = Vec::new();
    for k in 0..16 {
        let info = reader.next_frame(&mut buf).expect("apng frame");
        if k == 0 {
            first = buf[..info.buffer_size()].to_vec();
        }
        last = buf[..info.buffer_size()].to_vec();
    }

    // The last frame is `kamiori render` of the finished model; the first, of the flat sheet.
    let rendered = scratch("kite-final.png");
    assert_ok(&kamiori(&["render", utf8(&kite()), "-o", utf8(&rendered), "--size", "96x80", "--view", "top"]));
    let final_png = png_rgba(&rendered);
    assert_eq!(last, final_png, "the APNG ends on the render of the last step");
    assert!(mean_difference(frames.last().expect("frames"), &final_png) < 3.0, "the GIF too, to its palette");
    let flat = write(
        "kite-paper.json",
        r##"{ "format": "kamiori-script", "version": 1,
              "paper": { "shape": "square", "size": 1.0, "front": "#1f6fb2", "back": "#f4f1ea" }, "steps": [] }"##,
    );
    let flat_png = scratch("kite-flat.png");
    assert_ok(&kamiori(&["render", utf8(&flat), "-o", utf8(&flat_png), "--size", "96x80", "--view", "top"]));
    assert_eq!(first, png_rgba(&flat_png), "the APNG starts on the flat sheet");
    assert!(mean_difference(&frames[0], &png_rgba(&flat_png)) < 3.0);
}

/// The last frame of an APNG.
fn last_apng_frame(path: &Path) -> Vec<u8> {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).expect("apng")));
    let mut reader = decoder.read_info().expect("apng header");
    let frames = reader.info().animation_control().expect("animated").num_frames;
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let mut last = Vec::new();
    for _ in 0..frames {
        let info = reader.next_frame(&mut buf).expect("apng frame");
        last = buf[..info.buffer_size()].to_vec();
    }
    last
}

#[test]
fn animate_shows_each_step_from_its_own_view_unless_view_is_given() {
    // A creased sheet whose step says it is seen from below (the back colour), as its diagram is drawn.
    let script = write(
        "crease-from-below.json",
        r##"{ "format": "kamiori-script", "version": 2,
              "paper": { "shape": "square", "front": "#1f6fb2", "back": "#f4f1ea" },
              "steps": [ { "title": "Crease in half", "view": "bottom",
                           "ops": [ { "op": "crease", "from": [0, 0.5], "to": [1, 0.5] } ] } ] }"##,
    );
    let render = |view: &str| {
        let png = scratch(&format!("half-{view}.png"));
        assert_ok(&kamiori(&["render", utf8(&script), "-o", utf8(&png), "--size", "64x64", "--view", view]));
        png_rgba(&png)
    };
    let (bottom, top) = (render("bottom"), render("top"));
    assert!(bottom != top, "the two views differ");
    let animate = |name: &str, extra: &[&str]| {
        let out = scratch(name);
        let args = [&["animate", utf8(&script), "-o", utf8(&out), "--size", "64x64", "--fps", "4"][..], extra].concat();
        assert_ok(&kamiori(&args));
        last_apng_frame(&out)
    };
    assert!(animate("own-view.apng", &[]) == bottom, "the step's own view");
    assert!(animate("given-view.apng", &["--view", "top"]) == top, "--view wins");
    let out = kamiori(&["animate", utf8(&script), "-o", utf8(&scratch("x.apng")), "--view", "side"]);
    assert_eq!(out.status.code(), Some(2), "an unknown view is bad input");
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_an_animation_and_removes_the_partial_file() {
    let out_path = scratch("long.gif");
    let part = scratch("long.gif.part");
    let child = Command::new(env!("CARGO_BIN_EXE_kamiori"))
        .args([
            "animate",
            utf8(&kite()),
            "-o",
            utf8(&out_path),
            "--size",
            "64x64",
            "--fps",
            "50",
            "--step-seconds",
            "60",
        ])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("starts");
    // Wait for the first frames to be written (the partial file appears once the renderer is up).
    let start = std::time::Instant::now();
    while !part.exists() && start.elapsed() < std::time::Duration::from_secs(120) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(part.exists(), "the animation started writing");
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().expect("kill runs");
    assert!(killed.success());
    let out = child.wait_with_output().expect("ends");
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cancelled"));
    assert!(!part.exists() && !out_path.exists(), "nothing is left behind");
}

/// Where poppler is installed (`apt-get install poppler-utils`), the PDF opens in `pdftoppm`: one picture a page,
/// each with ink on it.
#[test]
fn the_diagrams_pdf_opens_in_pdftoppm_page_by_page() {
    let have = Command::new("sh").args(["-c", "command -v pdftoppm"]).output().is_ok_and(|o| o.status.success());
    if !have {
        eprintln!("skipped: no pdftoppm here");
        return;
    }
    let pdf = scratch("kite-poppler.pdf");
    assert_ok(&kamiori(&["diagrams", utf8(&kite()), "-o", utf8(&pdf)]));
    let prefix = scratch("kite-page");
    let out = Command::new("pdftoppm").args(["-r", "30", "-png", utf8(&pdf), utf8(&prefix)]).output().expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for page in 1..=2 {
        let path = PathBuf::from(format!("{}-{page}.png", prefix.display()));
        let rgba = png_rgba(&path);
        let dark = rgba.chunks(3).filter(|p| p.iter().all(|&c| c < 100)).count();
        assert!(dark > 50, "page {page} shows the model's lines ({dark} dark pixels)");
    }
    assert!(!PathBuf::from(format!("{}-3.png", prefix.display())).exists(), "two pages");
}

/// The collapse sample (Oriedita's bird base, MIT) replays headless: FOLD with the layer order of the flat
/// state, and a picture.
#[test]
fn collapse_sample_folds_and_renders() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/collapse-bird-base.json");
    let fold = scratch("collapse.fold");
    assert_ok(&kamiori(&["fold", utf8(&script), "-o", utf8(&fold)]));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fold).expect("written")).expect("json");
    let frames = json["file_frames"].as_array().expect("frames");
    assert_eq!(frames.len(), 2);
    assert!(frames[1]["faceOrders"].as_array().is_some_and(|o| !o.is_empty()), "the flat frame has its layer order");
    let png = scratch("collapse.png");
    assert_ok(&kamiori(&["render", utf8(&script), "-o", utf8(&png), "--size", "64x64", "--view", "iso"]));
    assert!(png.exists());
}

/// A crease pattern opened from a corpus file, then collapsed by a script: the script carries the imported sheet.
#[test]
fn a_corpus_crease_pattern_collapses_from_a_script() {
    let imported = kamiori_core::import_cp(&std::fs::read_to_string(bird_base()).expect("corpus")).expect("imports");
    let mut script = kamiori_core::Script::new(imported.paper);
    script.version = 2;
    script
        .steps
        .push(kamiori_core::ScriptStep::new("Collapse", vec![kamiori_core::Op::Collapse { percent: 100.0, state: 0 }]));
    let path = write("imported-collapse.json", &script.to_json());
    let fold = scratch("imported-collapse.fold");
    let out = kamiori(&["fold", utf8(&path), "-o", utf8(&fold)]);
    assert_ok(&out);
    assert!(
        out.stderr.is_empty(),
        "a flat-foldable pattern has nothing to say: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Four mountains through the centre cannot lie flat: the fold goes as far as it can and `note:` lines say which
/// vertex fails; a flat state that does not exist is the error line.
#[test]
fn a_pattern_that_cannot_fold_flat_says_where_on_the_command_line() {
    let script = r#"{ "format": "kamiori-script", "version": 2,
      "paper": { "shape": "square", "creases": [
        { "from": [0.5, 0.0], "to": [0.5, 1.0], "assignment": "M" },
        { "from": [0.0, 0.5], "to": [1.0, 0.5], "assignment": "M" } ] },
      "steps": [ { "title": "Collapse", "ops": [ { "op": "collapse" } ] } ] }"#;
    let path = write("maekawa.json", script);
    let out = kamiori(&["fold", utf8(&path), "-o", utf8(&scratch("maekawa.fold"))]);
    assert_ok(&out);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.lines().any(|l| l.starts_with("note:") && l.contains("Maekawa") && l.contains("(0.5000, 0.5000)")),
        "{stderr}"
    );
    let bad = write(
        "no-state.json",
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts/collapse-bird-base.json"),
        )
        .expect("sample")
        .replace(r#"{ "op": "collapse" }"#, r#"{ "op": "collapse", "state": 7 }"#),
    );
    assert_bad_input(
        &kamiori(&["fold", utf8(&bad), "-o", utf8(&scratch("no-state.fold"))]),
        &bad,
        "there is no flat state 7",
    );
}

fn origami_simulator(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/origami-simulator").join(file)
}

#[test]
fn an_origami_simulator_svg_draws_folds_and_renders() {
    let crane = origami_simulator("traditionalCrane.svg");
    let png_path = scratch("crane-cp.png");
    let out = kamiori(&["cp", utf8(&crane), "-o", utf8(&png_path), "--size", "256"]);
    assert_ok(&out);
    let (red, blue) = red_and_blue(&png_path);
    assert!(red > 100 && blue > 100, "mountains and valleys drawn: {red} red, {blue} blue");
    let fold_path = scratch("crane.fold");
    assert_ok(&kamiori(&["fold", utf8(&crane), "-o", utf8(&fold_path)]));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fold_path).expect("written")).expect("json");
    let creases = &json["kamiori:script"]["paper"]["creases"];
    let letters: String =
        creases.as_array().expect("creases").iter().filter_map(|c| c["assignment"].as_str()).collect();
    assert!(letters.contains('M') && letters.contains('V') && letters.contains('F'), "{letters}");
    let render_path = scratch("crane-3d.png");
    let out = kamiori(&["render", utf8(&crane), "-o", utf8(&render_path), "--size", "64x64"]);
    // The offscreen renderer needs a GPU adapter; where there is none it is an internal failure (1), not bad input.
    assert_ne!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn frame_picks_a_fold_frame_and_is_refused_where_there_is_none() {
    // A crease-pattern key frame and one folded frame with faces; frame 1 unfolds to the same square.
    let fold = write(
        "frames.fold",
        r#"{ "vertices_coords": [[0,0],[1,0],[1,1],[0,1]], "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
             "edges_assignment": ["B","B","B","B","V"], "faces_vertices": [[0,1,2],[0,2,3]],
             "file_frames": [ { "frame_classes": ["foldedForm"], "frame_parent": 0, "frame_inherit": true,
                                "vertices_coords": [[0,0],[1,0],[1,1],[1,0]] } ] }"#,
    );
    let out_path = scratch("frame1.fold");
    assert_ok(&kamiori(&["fold", utf8(&fold), "-o", utf8(&out_path), "--frame", "1"]));
    let png_path = scratch("frame1.png");
    assert_ok(&kamiori(&["cp", utf8(&fold), "-o", utf8(&png_path), "--frame", "1", "--size", "64"]));
    let out = kamiori(&["cp", utf8(&fold), "-o", utf8(&png_path), "--frame", "2"]);
    assert_bad_input(&out, &fold, "no frame 2: its frames are 0 (the key frame) to 1");
    let out = kamiori(&["fold", utf8(&sample()), "-o", utf8(&out_path), "--frame", "1"]);
    assert_bad_input(&out, &sample(), "only a FOLD file of another tool has frames");
}

#[test]
fn invalid_fold_files_exit_2_with_one_line() {
    let cases = [
        (
            "mismatch.fold",
            r#"{ "vertices_coords": [[0,0],[1,0],[1,1]], "edges_vertices": [[0,1],[1,2],[2,0]], "edges_assignment": ["B","B"] }"#,
            "`edges_assignment` has 2 entries for 3 edges",
        ),
        (
            "missing-vertex.fold",
            r#"{ "vertices_coords": [[0,0],[1,0],[1,1]], "edges_vertices": [[0,1],[1,2],[2,0]], "faces_vertices": [[0,1,5]] }"#,
            "`faces_vertices[0]` names vertex 5, but there are 3 vertices",
        ),
    ];
    for (name, text, expected) in cases {
        let path = write(name, text);
        let png_path = scratch("invalid.png");
        assert_bad_input(&kamiori(&["cp", utf8(&path), "-o", utf8(&png_path)]), &path, expected);
        let out_path = scratch("invalid-out.fold");
        assert_bad_input(&kamiori(&["fold", utf8(&path), "-o", utf8(&out_path)]), &path, expected);
    }
}

/// The JSON chunk of a `.glb` (after the 12-byte header and the chunk's 8-byte header).
fn glb_json(bytes: &[u8]) -> serde_json::Value {
    assert_eq!(&bytes[..4], b"glTF");
    let length = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
    serde_json::from_slice(&bytes[20..20 + length]).expect("the JSON chunk parses")
}

#[test]
fn export_writes_obj_with_its_mtl_stl_and_an_animated_glb() {
    let obj = scratch("kite.obj");
    assert_ok(&kamiori(&["export", utf8(&kite()), "-o", utf8(&obj)]));
    let text = std::fs::read_to_string(&obj).expect("obj written");
    assert!(text.contains("mtllib kite.mtl") && text.contains("usemtl front") && text.contains("usemtl back"));
    let mtl = std::fs::read_to_string(scratch("kite.mtl")).expect("the .mtl beside it");
    assert!(mtl.contains("newmtl front") && mtl.contains("newmtl back"));
    let stl = scratch("kite.stl");
    assert_ok(&kamiori(&["export", utf8(&kite()), "-o", utf8(&stl)]));
    let bytes = std::fs::read(&stl).expect("stl written");
    let triangles = u32::from_le_bytes(bytes[80..84].try_into().expect("count")) as usize;
    assert!(triangles > 0 && bytes.len() == 84 + 50 * triangles, "binary STL of {triangles} triangles");
    let glb = scratch("kite.glb");
    assert_ok(&kamiori(&["export", utf8(&kite()), "-o", utf8(&glb)]));
    let json = glb_json(&std::fs::read(&glb).expect("glb written"));
    let steps = 5;
    assert_eq!(json["meshes"][0]["primitives"][0]["targets"].as_array().map(Vec::len), Some(steps));
    let input = json["animations"][0]["samplers"][0]["input"].as_u64().expect("times") as usize;
    assert_eq!(json["accessors"][input]["count"], steps + 1, "a keyframe per step and the flat sheet");
    // --step 2: the first two steps; an OBJ of the model then.
    assert_ok(&kamiori(&["export", utf8(&kite()), "-o", utf8(&glb), "--step", "2"]));
    let json = glb_json(&std::fs::read(&glb).expect("glb written"));
    assert_eq!(json["meshes"][0]["primitives"][0]["targets"].as_array().map(Vec::len), Some(2));
    let early = scratch("kite-2.obj");
    assert_ok(&kamiori(&["export", utf8(&kite()), "-o", utf8(&early), "--step", "2"]));
    assert_ne!(std::fs::read_to_string(&early).expect("written"), text, "step 2 is not the last step");
}

#[test]
fn export_refuses_a_bad_format_step_or_obj_with_one_line() {
    let out = kamiori(&["export", utf8(&kite()), "-o", utf8(&scratch("kite.ply"))]);
    assert_bad_input(&out, &scratch("kite.ply"), "must end in .obj, .stl or .glb");
    let out = kamiori(&["export", utf8(&kite()), "-o", utf8(&scratch("kite.glb")), "--step", "9"]);
    assert_bad_input(&out, &kite(), "there is no step 9 (steps run from 1 to 5)");
    let bad = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n");
    let out = kamiori(&["export", utf8(&bad), "-o", utf8(&scratch("bad.glb"))]);
    assert_bad_input(&out, &bad, "an OBJ mesh, but it does not read as OBJ");
}

#[test]
fn a_folded_obj_mesh_opens_as_its_crease_pattern() {
    // A square in two triangulated halves, the top half valley folded up by 90° about y = 0.5.
    let obj = write(
        "folded.obj",
        "v 0 0 0\nv 1 0 0\nv 1 0.5 0\nv 0 0.5 0\nv 1 0.5 0.5\nv 0 0.5 0.5\n\
         vt 0 0\nvt 1 0\nvt 1 0.5\nvt 0 0.5\nvt 1 1\nvt 0 1\n\
         f 1/1 2/2 3/3\nf 1/1 3/3 4/4\nf 4/4 3/3 5/5\nf 4/4 5/5 6/6\n",
    );
    let fold = scratch("folded.fold");
    assert_ok(&kamiori(&["fold", utf8(&obj), "-o", utf8(&fold)]));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fold).expect("written")).expect("FOLD is JSON");
    let assignments: Vec<&str> =
        json["edges_assignment"].as_array().expect("edges").iter().filter_map(|a| a.as_str()).collect();
    assert_eq!(assignments.iter().filter(|a| **a == "B").count(), 6);
    assert_eq!(json["faces_vertices"].as_array().map(Vec::len), Some(2), "the triangles merged into two faces");
    let glb = scratch("folded.glb");
    assert_ok(&kamiori(&["export", utf8(&obj), "-o", utf8(&glb)]));
}
