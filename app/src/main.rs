//! `kamiori`: the tablet app and the command line in one binary (the app itself is the `kamiori_app` library,
//! which the browser build in `app/web` shares).

use std::path::{Path, PathBuf};

use clap::Parser;
use kamiori_app::cli::{self, Cli, Command, Failure};
use kamiori_app::{cmd_cp, cmd_diagrams, cmd_render, demo, platform, window};
use kamiori_core::{Document, PaperSpec, Script};

fn main() {
    give_mesa_a_runtime_dir();
    let args = Cli::parse();
    let result = match &args.command {
        Some(Command::Fold { script, output }) => cli::run_fold(script, output),
        Some(Command::Cp(a)) => cmd_cp::run(a),
        Some(Command::Render(a)) => cmd_render::run(a),
        Some(Command::Diagrams(a)) => cmd_diagrams::run(a),
        Some(Command::Animate(a)) => animate(a),
        Some(Command::Open { file }) => {
            cli::load_document(file).and_then(|doc| run_window(window::Launch::Document(Box::new(doc))))
        }
        None => match &args.demo {
            Some(script) => demo_launch(script, args.screenshot.clone()).and_then(run_window),
            None => Document::new(PaperSpec::default())
                .map_err(|e| Failure::Internal(e.to_string()))
                .and_then(|doc| run_window(window::Launch::Document(Box::new(doc)))),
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
    window::run(launch).map_err(Failure::Internal)
}

/// Built for wasm32 this binary has no window: the browser build opens it from the page (`app/web`).
#[cfg(target_arch = "wasm32")]
fn run_window(_launch: window::Launch) -> Result<(), Failure> {
    Err(Failure::Internal("the window opens in the browser build (app/web), not in this binary".into()))
}

/// `--demo SCRIPT`: the script must parse and its paper must make a sheet before any window opens.
fn demo_launch(script: &Path, screenshot: Option<PathBuf>) -> Result<window::Launch, Failure> {
    let bad = |e: String| Failure::BadInput(format!("{}: {e}", script.display()));
    let text = platform::read_text(script).map_err(Failure::BadInput)?;
    let parsed = Script::parse(&text).map_err(|e| bad(e.to_string()))?;
    let player = demo::DemoPlayer::new(parsed).map_err(bad)?;
    Ok(window::Launch::Demo { player: Box::new(player), screenshot })
}
