//! `kamiori`: the tablet app and the command line in one binary.
//!
//! The app's pipeline, one module per arrow: `input::pointer` (winit events -> `PointerEvent`) ->
//! `input::gesture` (`GestureRecognizer` -> `Gesture`) -> `tools` (a gesture -> preview and ops) ->
//! `app_state` (ops -> `Document::apply`, one gesture = one undo step) -> `window` (the scene and the egui
//! panels, drawn with wgpu). Platform things (files, clock, the event loop's start) live in `platform`.

mod app_state;
mod camera_control;
mod cli;
mod cmd_cp;
mod cmd_render;
mod input;
#[cfg(test)]
mod scripted_tests;
mod tools;
mod view;

use clap::Parser;
use cli::{Cli, Command, Failure};

fn main() {
    let args = Cli::parse();
    let result = match &args.command {
        Some(Command::Fold { script, output }) => cli::run_fold(script, output),
        Some(Command::Cp(a)) => cmd_cp::run(a),
        Some(Command::Render(a)) => cmd_render::run(a),
        Some(Command::Open { file }) => cli::load_document(file).and_then(|_| app_missing()),
        None => app_missing(),
    };
    if let Err(failure) = result {
        eprintln!("kamiori: {}", failure.message());
        std::process::exit(failure.exit_code());
    }
}

fn app_missing() -> Result<(), Failure> {
    Err(Failure::Internal("the window app is not built yet".into()))
}
