//! The real `kamiori` window under Xvfb: `--demo SCRIPT --screenshot OUT.png` plays a script and saves the
//! window's last frame; the picture must show the paper on the table in the canvas and the egui panels beside it.
//!
//! Needs `xvfb-run` (`apt-get install -y --no-install-recommends xvfb xauth mesa-vulkan-drivers libvulkan1`);
//! without it the test says so and passes. It builds the binary itself (`cargo build -p kamiori-app`, a no-op
//! when it is fresh) and finds it under `CARGO_TARGET_DIR` or the workspace's `target/`.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use kamiori_render::gpu::{RgbaImage, load_png};

/// The demo must finish and save within this long (debug build, software renderer).
const RUN_LIMIT: Duration = Duration::from_secs(180);
/// A channel of lit paper may differ this much from the paper's colour (lighting, antialiasing).
const PAPER_TOLERANCE: i32 = 40;
/// Flat colours (table, panels) are drawn exactly but for antialiased edges.
const FLAT_TOLERANCE: i32 = 6;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from(".."))
}

fn kamiori_binary() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "-p", "kamiori-app", "--quiet"])
        .current_dir(workspace())
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build -p kamiori-app failed");
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| workspace().join("target"));
    let target = if target.is_absolute() { target } else { workspace().join(target) };
    let bin = target.join("debug").join("kamiori");
    assert!(bin.exists(), "no binary at {}", bin.display());
    bin
}

fn have_xvfb() -> bool {
    Command::new("sh").args(["-c", "command -v xvfb-run"]).stdout(Stdio::null()).status().is_ok_and(|s| s.success())
}

/// Runs the demo of `script` under Xvfb and returns the screenshot.
fn screenshot(bin: &Path, script: &Path, name: &str) -> RgbaImage {
    let dir = std::env::temp_dir().join(format!("kamiori-app-window-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let xdg = dir.join("xdg");
    std::fs::create_dir_all(&xdg).expect("xdg dir");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&xdg, std::fs::Permissions::from_mode(0o700)).expect("chmod");
    }
    let out = dir.join("shot.png");
    let mut child = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(bin)
        .arg("--demo")
        .arg(script)
        .arg("--screenshot")
        .arg(&out)
        .env("XDG_RUNTIME_DIR", &xdg)
        .current_dir(workspace())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("xvfb-run starts");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > RUN_LIMIT {
            let _ = child.kill();
            panic!("the demo did not finish within {RUN_LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr.take() {
        use std::io::Read;
        let _ = e.read_to_string(&mut stderr);
    }
    assert!(status.success(), "kamiori --demo failed ({status}): {stderr}");
    load_png(&out).unwrap_or_else(|e| panic!("{e}; stderr: {stderr}"))
}

fn near(p: [u8; 4], c: [u8; 3], tolerance: i32) -> bool {
    (0..3).all(|i| (i32::from(p[i]) - i32::from(c[i])).abs() <= tolerance)
}

/// The share of pixels in the box [x0, x1) x [y0, y1) (fractions of the picture) near colour `c`.
fn share(img: &RgbaImage, [x0, x1, y0, y1]: [f64; 4], c: [u8; 3]) -> f64 {
    let tolerance = if c == TABLE || c == PANEL { FLAT_TOLERANCE } else { PAPER_TOLERANCE };
    let (w, h) = (f64::from(img.width), f64::from(img.height));
    let (mut hits, mut all) = (0usize, 0usize);
    for y in (y0 * h) as u32..(y1 * h) as u32 {
        for x in (x0 * w) as u32..(x1 * w) as u32 {
            all += 1;
            if img.pixel(x, y).is_some_and(|p| near(p, c, tolerance)) {
                hits += 1;
            }
        }
    }
    hits as f64 / all.max(1) as f64
}

const FRONT: [u8; 3] = [0xc8, 0x10, 0x2e];
const BACK: [u8; 3] = [0xf4, 0xf1, 0xea];
const TABLE: [u8; 3] = kamiori_render::gpu::TABLE_COLOR;
/// egui's dark panel fill.
const PANEL: [u8; 3] = [0x1b, 0x1b, 0x1b];
/// The canvas, between the side panels (fractions of the window).
const CANVAS: [f64; 4] = [0.2, 0.8, 0.02, 0.98];

fn assert_panels(img: &RgbaImage) {
    for (side, region) in [("left", [0.0, 0.15, 0.0, 1.0]), ("right", [0.85, 1.0, 0.0, 1.0])] {
        let s = share(img, region, PANEL);
        assert!(s > 0.3, "the {side} panel shows egui's panel colour: {s:.3}");
        assert!(share(img, region, TABLE) < 0.05, "the {side} panel is not table");
    }
}

#[test]
fn the_demo_screenshot_shows_the_folded_paper_and_the_panels() {
    if !have_xvfb() {
        eprintln!("skipped: xvfb-run is not installed");
        return;
    }
    let bin = kamiori_binary();
    let img = screenshot(&bin, &workspace().join("assets/scripts/fold-in-half.json"), "half");
    assert!(img.width >= 800 && img.height >= 600, "{}x{}", img.width, img.height);
    // Folded in half toward the viewer: the top view shows the back of the flap on the lower half, the table above.
    let back = share(&img, CANVAS, BACK);
    assert!(back > 0.25, "the paper's back shows in the canvas: {back:.3}");
    assert!(share(&img, [0.3, 0.7, 0.1, 0.35], TABLE) > 0.9, "the folded-away half leaves table above");
    assert_panels(&img);

    // A flap folded 135 degrees leaves the front of the lower half in view beside the back of the flap.
    let dir = std::env::temp_dir().join(format!("kamiori-app-window-script-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let script = dir.join("open-fold.json");
    std::fs::write(
        &script,
        r##"{ "format": "kamiori-script", "version": 1,
          "paper": { "shape": "square", "front": "#c8102e", "back": "#f4f1ea" },
          "steps": [ { "title": "Fold most of the way", "ops": [
            { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
            { "op": "fold", "at": [0.5, 0.9], "angle": 135 } ] } ] }"##,
    )
    .expect("script written");
    let img = screenshot(&bin, &script, "open");
    let (front, back) = (share(&img, CANVAS, FRONT), share(&img, CANVAS, BACK));
    assert!(front > 0.03 && back > 0.03, "both sides show: front {front:.3}, back {back:.3}");
    assert_panels(&img);
}

/// An X server of our own (so the test can kill the app itself, not a wrapper), gone when dropped.
struct Xvfb {
    child: std::process::Child,
    display: String,
}

impl Xvfb {
    /// None when `Xvfb` is not installed.
    fn start() -> Option<Self> {
        use std::io::BufRead;
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", "1280x800x24", "-nolisten", "tcp"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .ok()?;
        let mut line = String::new();
        let out = child.stdout.take()?;
        std::io::BufReader::new(out).read_line(&mut line).ok()?;
        let number = line.trim();
        if number.is_empty() {
            let _ = child.kill();
            return None;
        }
        Some(Self { display: format!(":{number}"), child })
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts `kamiori open FILE --input-script INPUT` on the display, with its own data and runtime folders.
fn start_app(bin: &Path, x: &Xvfb, dir: &Path, file: &Path, input: &Path) -> std::process::Child {
    let xdg = dir.join("runtime");
    std::fs::create_dir_all(&xdg).expect("runtime dir");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&xdg, std::fs::Permissions::from_mode(0o700)).expect("chmod");
    }
    Command::new(bin)
        .arg("open")
        .arg(file)
        .arg("--input-script")
        .arg(input)
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_RUNTIME_DIR", &xdg)
        .env("XDG_DATA_HOME", dir.join("data"))
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("kamiori starts")
}

fn stderr_of(child: &mut std::process::Child) -> String {
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr.take() {
        use std::io::Read;
        let _ = e.read_to_string(&mut stderr);
    }
    stderr
}

/// A pointer drag as input-script actions: down at `from`, `n` moves to `to`, then up unless `lift` is false.
fn drag_actions(kind: &str, from: [f64; 2], to: [f64; 2], n: usize, lift: bool) -> Vec<String> {
    let at = |t: f64| [from[0] + (to[0] - from[0]) * t, from[1] + (to[1] - from[1]) * t];
    let act = |phase: &str, p: [f64; 2]| {
        format!(r#"{{ "pointer": "{phase}", "kind": "{kind}", "id": 1, "at": [{}, {}] }}"#, p[0], p[1])
    };
    let mut out = vec![act("down", from)];
    out.extend((1..=n).map(|i| act("move", at(i as f64 / n as f64))));
    if lift {
        out.push(act("up", to));
    }
    out
}

#[test]
fn killed_mid_gesture_the_app_restores_every_committed_step_on_restart() {
    let Some(x) = Xvfb::start() else {
        eprintln!("skipped: Xvfb is not installed");
        return;
    };
    let bin = kamiori_binary();
    let dir = std::env::temp_dir().join(format!("kamiori-app-autosave-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("sheet.json");
    let original = r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" },
        "steps": [ { "title": "Crease", "ops": [ { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] } ] } ] }"#;
    std::fs::write(&file, original).expect("sheet written");
    let (committed, mid) = (dir.join("committed.json"), dir.join("mid-gesture"));

    // A finger folds the sheet in half, the pen creases the folded sheet: two committed steps. Then a finger
    // starts a fold and holds still, and the test kills the app.
    // The window settles first (its size, the panels' layout) so the view does not reframe during a gesture.
    let mut actions = vec![r#"{ "wait": 40 }"#.to_string()];
    actions.extend(drag_actions("finger", [0.5, 0.9], [0.5, 0.1], 12, true));
    actions.push(r#"{ "wait": 3 }"#.into());
    actions.extend(drag_actions("pen", [0.5, -0.03], [0.5, 0.53], 12, true));
    actions.push(r#"{ "wait": 3 }"#.into());
    actions.push(format!(r#"{{ "write_script": {:?} }}"#, committed.display().to_string()));
    actions.extend(drag_actions("finger", [0.25, 0.45], [0.25, 0.1], 8, false));
    actions.push(format!(r#"{{ "write_script": {:?} }}"#, mid.display().to_string()));
    actions.push(r#"{ "wait": 100000 }"#.into());
    let input = dir.join("fold.json");
    std::fs::write(&input, format!(r#"{{ "actions": [ {} ] }}"#, actions.join(", "))).expect("input written");

    let mut app = start_app(&bin, &x, &dir, &file, &input);
    let start = Instant::now();
    while !mid.exists() {
        if let Some(status) = app.try_wait().expect("wait") {
            panic!("kamiori exited early ({status}): {}", stderr_of(&mut app));
        }
        if start.elapsed() > RUN_LIMIT {
            let _ = app.kill();
            let _ = app.wait();
            panic!("the scripted input did not get to the held gesture within {RUN_LIMIT:?}: {}", stderr_of(&mut app));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    app.kill().expect("SIGKILL"); // std's kill is SIGKILL on unix: no chance to save anything
    let _ = app.wait();
    let first_stderr = stderr_of(&mut app);

    let committed_json = std::fs::read_to_string(&committed).expect("the committed script was written");
    let steps: serde_json::Value = serde_json::from_str(&committed_json).expect("JSON");
    let steps = steps["steps"].as_array().expect("steps").clone();
    let ops: Vec<&str> =
        steps.iter().flat_map(|s| s["ops"].as_array().into_iter().flatten()).filter_map(|o| o["op"].as_str()).collect();
    assert_eq!(ops, ["crease", "fold", "crease"], "both gestures committed: {committed_json}; {first_stderr}");
    assert_eq!(steps.len(), 2, "{committed_json}");
    let autosave = dir.join(".sheet.json.kamiori-autosave.json");
    assert!(autosave.exists(), "the autosave lies beside the file");
    assert_eq!(std::fs::read_to_string(&file).expect("file"), original, "the file itself is untouched");

    // The restart offers the autosave; restoring brings back exactly the committed steps.
    let restored = dir.join("restored.json");
    let answer = format!(
        r#"{{ "actions": [ {{ "wait": 10 }}, {{ "recover": "restore" }}, {{ "wait": 3 }},
            {{ "write_script": {:?} }}, {{ "quit": true }} ] }}"#,
        restored.display().to_string()
    );
    let input = dir.join("restore.json");
    std::fs::write(&input, answer).expect("input written");
    let mut app = start_app(&bin, &x, &dir, &file, &input);
    let start = Instant::now();
    let status = loop {
        if let Some(status) = app.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > RUN_LIMIT {
            let _ = app.kill();
            panic!("the restart did not finish within {RUN_LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let stderr = stderr_of(&mut app);
    assert!(status.success(), "kamiori failed ({status}): {stderr}");
    let restored_json = std::fs::read_to_string(&restored).expect("the restored script was written");
    assert_eq!(restored_json, committed_json, "every committed step came back, and nothing else: {stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}
