//! `kamiori`: the tablet app and the command line in one binary.

mod cli;
mod cmd_cp;
mod cmd_render;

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
