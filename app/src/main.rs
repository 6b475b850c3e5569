//! `kamiori`: the tablet app and the command line in one binary (the app itself is the `kamiori_app` library,
//! which the browser build in `app/web` shares).

use std::path::{Path, PathBuf};

use clap::Parser;
use kamiori_app::cli::{self, Cli, Command, Failure};
use kamiori_app::input_script::InputScript;
use kamiori_app::{cmd_cp, cmd_diagrams, cmd_export, cmd_render, demo, platform, window};
use kamiori_core::{Document, PaperSpec, Script};

fn main() {
    give_mesa_a_runtime_dir();
    let args = Cli::parse();
    let result = match &args.command {
        Some(Command::Fold { script, output, frame }) => cli::run_fold(script, output, *frame),
        Some(Command::Cp(a)) => cmd_cp::run(a),
        Some(Command::Render(a)) => cmd_render::run(a),
        Some(Command::Diagrams(a)) => cmd_diagrams::run(a),
        Some(Command::Export(a)) => cmd_export::run(a),
        Some(Command::Animate(a)) => animate(a),
        Some(Command::Open { file, frame }) => input_script(args.input_script.as_deref()).and_then(|input| {
            let doc = cli::load_document_at_frame(file, *frame)?;
            // The autosave goes beside the file: name it as it is wherever the app's folder goes.
            let file = std::path::absolute(file).unwrap_or_else(|_| file.clone());
            run_window(window::Launch::Document { doc: Box::new(doc), file: Some(file), input })
        }),
        None => match &args.demo {
            Some(script) => demo_launch(script, args.screenshot.clone()).and_then(run_window),
            None => input_script(args.input_script.as_deref()).and_then(|input| {
                let doc = Document::new(PaperSpec::default()).map_err(|e| Failure::Internal(e.to_string()))?;
                run_window(window::Launch::Document { doc: Box::new(doc), file: None, input })
            }),
        },
    };
    if let Err(failure) = result {
        eprintln!("kamiori: {}", failure.message());
        std::process::exit(failure.exit_code());
    }
}

/// Mesa's Vulkan device-select layer complains on every start when `XDG_RUNTIME_DIR` is unset (headless machines,
/// CI): give it a private one, as a login session would.
#[allow(unsafe_code)]
fn give_mesa_a_runtime_dir() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return;
    }
    let dir = std::env::temp_dir().join("kamiori-runtime");
    if std::fs::create_dir_all(&dir).is_ok() && make_private(&dir) {
        // SAFETY: called first thing in `main`, before any thread exists, so nothing reads the environment
        // concurrently.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
    }
}

#[cfg(unix)]
fn make_private(dir: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o700)).is_ok()
}

#[cfg(not(unix))]
fn make_private(_dir: &Path) -> bool {
    false
}

#[cfg(not(target_arch = "wasm32"))]
fn animate(args: &cli::AnimateArgs) -> Result<(), Failure> {
    kamiori_app::cmd_animate::run(args)
}

#[cfg(target_arch = "wasm32")]
fn animate(_args: &cli::AnimateArgs) -> Result<(), Failure> {
    Err(Failure::Internal("animations are exported by the desktop binary".into()))
}

#[cfg(not(target_arch = "wasm32"))]
fn run_window(launch: window::Launch) -> Result<(), Failure> {
    window::run(launch, None).map_err(Failure::Internal)
}

/// Built for wasm32 this binary has no window: the browser build opens it from the page (`app/web`).
#[cfg(target_arch = "wasm32")]
fn run_window(_launch: window::Launch) -> Result<(), Failure> {
    Err(Failure::Internal("the window opens in the browser build (app/web), not in this binary".into()))
}

/// `--input-script FILE` (tests): read before any window opens.
fn input_script(path: Option<&Path>) -> Result<Option<Box<InputScript>>, Failure> {
    let Some(path) = path else { return Ok(None) };
    let text = platform::read_text(path).map_err(Failure::BadInput)?;
    let script = InputScript::parse(&text).map_err(|e| Failure::BadInput(format!("{}: {e}", path.display())))?;
    Ok(Some(Box::new(script)))
}

/// `--demo SCRIPT`: the script must parse and its paper must make a sheet before any window opens.
fn demo_launch(script: &Path, screenshot: Option<PathBuf>) -> Result<window::Launch, Failure> {
    let bad = |e: String| Failure::BadInput(format!("{}: {e}", script.display()));
    let text = platform::read_text(script).map_err(Failure::BadInput)?;
    let parsed = Script::parse(&text).map_err(|e| bad(e.to_string()))?;
    let player = demo::DemoPlayer::new(parsed).map_err(bad)?;
    Ok(window::Launch::Demo { player: Box::new(player), screenshot })
}
