//! The command line (DESIGN.md section 4): parsing, and the headless subcommands.

use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};
use kamiori_core::{Document, fold_file};

/// Kamiori: fold virtual paper, record the steps, export crease patterns, models and pictures.
#[derive(Debug, Parser)]
#[command(name = "kamiori", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Play a fold script in the window, step by step, animated.
    #[arg(long, value_name = "SCRIPT")]
    pub demo: Option<PathBuf>,
    /// With --demo: save the window's last frame to this PNG and exit.
    #[arg(long, value_name = "OUT.png", requires = "demo")]
    pub screenshot: Option<PathBuf>,
    /// For tests: play timed pointer input from this file in the window (see `input_script`).
    #[arg(long, value_name = "INPUT.json", hide = true, global = true)]
    pub input_script: Option<PathBuf>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open a fold script, a FOLD file or a crease pattern (.cp, .opx, Origami Simulator .svg) in the app.
    Open {
        file: PathBuf,
        /// For a FOLD file with `file_frames`: open frame N (0 the key frame, N `file_frames[N-1]`); default the key
        /// frame when it is a crease pattern, else the first crease-pattern frame, else the key frame unfolded.
        #[arg(long, value_name = "N")]
        frame: Option<usize>,
    },
    /// Replay a fold script headless and write FOLD (a crease pattern, .cp, .opx, .svg or FOLD, opens as a
    /// pre-creased sheet).
    Fold {
        script: PathBuf,
        #[arg(short, long, value_name = "OUT.fold")]
        output: PathBuf,
        /// For a FOLD file with `file_frames`: open frame N (0 the key frame, N `file_frames[N-1]`); default the key
        /// frame when it is a crease pattern, else the first crease-pattern frame, else the key frame unfolded.
        #[arg(long, value_name = "N")]
        frame: Option<usize>,
    },
    /// Draw a crease pattern (PNG or SVG, by the output's extension).
    Cp(CpArgs),
    /// Draw the folded paper in 3D (wgpu, offscreen) to a PNG.
    Render(RenderArgs),
    /// Instruction diagrams, one numbered step per recorded step: a PDF, one long SVG, or a PNG per step into a
    /// directory.
    Diagrams(DiagramsArgs),
    /// The folding as an animation (GIF or APNG), drawn by the 3D renderer (wgpu, offscreen).
    Animate(AnimateArgs),
    /// The paper in 3D: OBJ (with a .mtl of the two sides' colours), binary STL, or glTF binary (.glb) with the
    /// folding animated, one morph target per step.
    Export(ExportArgs),
}

/// Arguments of `kamiori export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// A fold script, a Kamiori FOLD file, or a crease pattern (.cp, .opx, FOLD, OBJ) as a flat pre-creased sheet.
    pub input: PathBuf,
    /// OUT.obj (and OUT.mtl beside it), OUT.stl or OUT.glb.
    #[arg(short, long, value_name = "OUT.obj|OUT.stl|OUT.glb")]
    pub output: PathBuf,
    /// OBJ / STL: the model at the end of step N (from 1); .glb: the steps up to N. Default: all of them.
    #[arg(long)]
    pub step: Option<usize>,
}

/// Arguments of `kamiori diagrams`.
#[derive(Debug, clap::Args)]
pub struct DiagramsArgs {
    /// A fold script or a Kamiori FOLD file (its recorded steps).
    pub input: PathBuf,
    /// OUT.pdf (A4 pages), OUT.svg (one long sheet) or DIR/ (step-01.png ... and finished.png).
    #[arg(short, long, value_name = "OUT.pdf|OUT.svg|DIR/")]
    pub output: PathBuf,
    /// The model's name on the first page; default the input's file name without its extension.
    #[arg(long)]
    pub title: Option<String>,
    /// Side of each PNG in pixels (DIR/ only).
    #[arg(long, default_value_t = 800)]
    pub size: u32,
}

/// Arguments of `kamiori animate`.
#[derive(Debug, clap::Args)]
pub struct AnimateArgs {
    /// A fold script or a Kamiori FOLD file (its recorded steps).
    pub input: PathBuf,
    #[arg(short, long, value_name = "OUT.gif|OUT.apng")]
    pub output: PathBuf,
    /// Frame size, WIDTHxHEIGHT.
    #[arg(long, default_value = "600x600")]
    pub size: String,
    /// Frames per second.
    #[arg(long, default_value_t = 15)]
    pub fps: u32,
    /// Seconds each step's folds take.
    #[arg(long, default_value_t = 1.0)]
    pub step_seconds: f64,
    /// `top`, `bottom`, `iso` or `iso-below`, for every frame; without it each step is seen from its own `view` (as
    /// its diagram is), and where it sets none in iso from the side its diagram is seen from (`iso-below` for below).
    #[arg(long)]
    pub view: Option<String>,
}

/// Arguments of `kamiori cp`.
#[derive(Debug, clap::Args)]
pub struct CpArgs {
    /// A fold script, a Kamiori FOLD file, any FOLD file, an ORIPA / Oriedita .cp or .opx, or an Origami
    /// Simulator .svg.
    pub input: PathBuf,
    /// For a FOLD file with `file_frames`: open frame N (0 the key frame, N `file_frames[N-1]`); default the key
    /// frame when it is a crease pattern, else the first crease-pattern frame, else the key frame unfolded.
    #[arg(long, value_name = "N")]
    pub frame: Option<usize>,

    #[arg(short, long, value_name = "OUT.png|OUT.svg")]
    pub output: PathBuf,
    /// Image side in pixels (PNG).
    #[arg(long, default_value_t = 1024)]
    pub size: u32,
    /// The crease pattern as it was at the end of step N (from 1); default the final one.
    #[arg(long)]
    pub step: Option<usize>,
    /// `colors` (ORIPA / Origami Simulator) or `diagram` (Yoshizawa-Randlett lines).
    #[arg(long, default_value = "colors")]
    pub style: String,
    /// Transparent background instead of white.
    #[arg(long)]
    pub transparent: bool,
}

/// Arguments of `kamiori render`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// A fold script, a Kamiori FOLD file, or a crease pattern (.cp, .opx, .svg, FOLD) as a flat pre-creased
    /// sheet.
    pub input: PathBuf,
    /// For a FOLD file with `file_frames`: open frame N (0 the key frame, N `file_frames[N-1]`); default the key
    /// frame when it is a crease pattern, else the first crease-pattern frame, else the key frame unfolded.
    #[arg(long, value_name = "N")]
    pub frame: Option<usize>,

    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
    /// The model as it was at the end of step N (from 1); default the final state.
    #[arg(long)]
    pub step: Option<usize>,
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "1024x1024")]
    pub size: String,
    /// `top`, `bottom`, `iso` or `iso-below` (iso of the paper turned over).
    #[arg(long, default_value = "top")]
    pub view: String,
}

/// A failed command: bad input (exit 2) or an internal failure (exit 1), with the one line to print.
#[derive(Debug)]
pub enum Failure {
    BadInput(String),
    Internal(String),
    /// Stopped by the user (Ctrl-C); exit 130, as shells report an interrupt.
    Cancelled(String),
}

impl Failure {
    pub fn exit_code(&self) -> i32 {
        match self {
            Failure::BadInput(_) => 2,
            Failure::Internal(_) => 1,
            Failure::Cancelled(_) => 130,
        }
    }
    pub fn message(&self) -> &str {
        match self {
            Failure::BadInput(m) | Failure::Internal(m) | Failure::Cancelled(m) => m,
        }
    }
}

/// Reads a fold script, a Kamiori FOLD file or a crease pattern (.cp, .opx, .svg, foreign FOLD) into a document;
/// what a crease-pattern import left out is said on stderr as `note:` lines.
pub fn load_document(path: &Path) -> Result<Document, Failure> {
    load_document_at_frame(path, None)
}

/// [`load_document`] of one frame of a foreign FOLD file (`--frame`).
pub fn load_document_at_frame(path: &Path, frame: Option<usize>) -> Result<Document, Failure> {
    let text = crate::platform::read_text(path).map_err(Failure::BadInput)?;
    document_from_text(path, &text, frame)
}

/// [`load_document_at_frame`] for text already read.
pub fn document_from_text(path: &Path, text: &str, frame: Option<usize>) -> Result<Document, Failure> {
    let (doc, notes) = fold_file::read_document_at_frame(text, frame)
        .map_err(|e| Failure::BadInput(format!("{}: {e}", path.display())))?;
    for note in notes {
        eprintln!("note: {}: {note}", path.display());
    }
    Ok(doc)
}

/// `kamiori fold SCRIPT -o OUT.fold [--frame N]`.
pub fn run_fold(script: &Path, output: &Path, frame: Option<usize>) -> Result<(), Failure> {
    let doc = load_document_at_frame(script, frame)?;
    let json = serde_json::to_string_pretty(&fold_file::to_fold(&doc)).map_err(|e| Failure::Internal(e.to_string()))?;
    std::fs::write(output, json + "\n").map_err(|e| Failure::BadInput(format!("{}: {e}", output.display())))
}
