//! `kamiori diagrams`: instruction diagrams of a recorded folding (PDF pages, one long SVG, or a PNG per step).

use std::path::{Path, PathBuf};

use kamiori_core::Document;
use kamiori_render::diagram::{DiagramError, Diagrams, diagram_steps, pdf, render_png, sheet, sheet_svg};

use crate::cli::{DiagramsArgs, Failure, load_document};

/// Where the diagrams go.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Target {
    Pdf,
    Svg,
    /// A PNG per step (`step-01.png` ...) and `finished.png`.
    Dir,
}

pub fn run(args: &DiagramsArgs) -> Result<(), Failure> {
    let target = output_target(&args.output)?;
    let doc = load_document(&args.input)?;
    let diagrams = diagrams_of(&doc, &args.input)?;
    let name = args.title.clone().unwrap_or_else(|| model_name(&args.input));
    let cannot_write =
        |path: &Path, e: std::io::Error| Failure::BadInput(format!("{}: cannot write: {e}", path.display()));
    match target {
        Target::Pdf => {
            let bytes = pdf::pages_pdf(&name, &sheet::pages(&name, &diagrams));
            std::fs::write(&args.output, bytes).map_err(|e| cannot_write(&args.output, e))
        }
        Target::Svg => {
            let text = sheet_svg(&sheet::long_sheet(&name, &diagrams));
            std::fs::write(&args.output, text).map_err(|e| cannot_write(&args.output, e))
        }
        Target::Dir => {
            std::fs::create_dir_all(&args.output).map_err(|e| cannot_write(&args.output, e))?;
            for (path, png) in step_pngs(&diagrams, &args.output, args.size)? {
                std::fs::write(&path, png).map_err(|e| cannot_write(&path, e))?;
            }
            Ok(())
        }
    }
}

/// The diagrams of a document that records steps; a document without steps is bad input.
pub fn diagrams_of(doc: &Document, input: &Path) -> Result<Diagrams, Failure> {
    if doc.steps().is_empty() {
        return Err(Failure::BadInput(format!(
            "{}: it records no steps (diagrams show a fold script's or Kamiori FOLD file's steps)",
            input.display()
        )));
    }
    diagram_steps(doc).map_err(|e| Failure::Internal(format!("{}: {e}", input.display())))
}

/// `step-01.png` ... (two digits at least, more for long sequences) and `finished.png`, encoded.
fn step_pngs(diagrams: &Diagrams, dir: &Path, size: u32) -> Result<Vec<(PathBuf, Vec<u8>)>, Failure> {
    let digits = diagrams.steps.len().to_string().len().max(2);
    let png = |d| {
        render_png(d, size).map_err(|e| match e {
            DiagramError::BadSize { .. } => Failure::BadInput(format!("--size: {e}")),
            other => Failure::Internal(other.to_string()),
        })
    };
    let mut out = Vec::with_capacity(diagrams.steps.len() + 1);
    for step in diagrams.shown() {
        out.push((dir.join(format!("step-{:0digits$}.png", step.number)), png(&step.drawing)?));
    }
    out.push((dir.join("finished.png"), png(&diagrams.finished)?));
    Ok(out)
}

fn output_target(output: &Path) -> Result<Target, Failure> {
    let text = output.to_string_lossy();
    if text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) || output.is_dir() {
        return Ok(Target::Dir);
    }
    let ext = output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("pdf") => Ok(Target::Pdf),
        Some("svg") => Ok(Target::Svg),
        None => Ok(Target::Dir),
        Some(_) => Err(Failure::BadInput(format!(
            "{}: the output must end in .pdf or .svg, or be a directory",
            output.display()
        ))),
    }
}

/// The model's name from the input's file name: `crane.json` -> `crane`, `paper-crane.fold` -> `paper crane`.
pub fn model_name(input: &Path) -> String {
    let stem = input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let name = stem.replace(['-', '_'], " ");
    let mut chars = name.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => "Kamiori".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_output_names_the_target() {
        assert_eq!(output_target(Path::new("a.PDF")).ok(), Some(Target::Pdf));
        assert_eq!(output_target(Path::new("a.svg")).ok(), Some(Target::Svg));
        assert_eq!(output_target(Path::new("steps/")).ok(), Some(Target::Dir));
        assert_eq!(output_target(Path::new("steps")).ok(), Some(Target::Dir));
        assert!(matches!(output_target(Path::new("a.png")), Err(Failure::BadInput(_))));
    }

    #[test]
    fn model_names_come_from_the_file_name() {
        assert_eq!(model_name(Path::new("/x/paper-crane.json")), "Paper crane");
        assert_eq!(model_name(Path::new("kite.fold")), "Kite");
    }
}
