//! `kamiori cp`: crease-pattern images (PNG or SVG, by the output's extension).

use std::path::Path;

use kamiori_core::CreasePattern;
use kamiori_core::import::{self, sniff};
use kamiori_core::{Document, fold_file};
use kamiori_render::cp::{CpOptions, CpRenderError, CpStyle, render_png, render_svg};

use crate::cli::{CpArgs, Failure, document_from_text};

/// The picture formats `kamiori cp` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

pub fn run(args: &CpArgs) -> Result<(), Failure> {
    let format = output_format(&args.output)?;
    let style: CpStyle = args.style.parse().map_err(|e| Failure::BadInput(format!("--style: {e}")))?;
    let cp = load_crease_pattern(&args.input, args.step, args.frame)?;
    let opts = CpOptions { size_px: args.size, style, transparent: args.transparent };
    let bytes = match format {
        Format::Png => render_png(&cp, &opts),
        Format::Svg => render_svg(&cp, &opts).map(String::into_bytes),
    }
    .map_err(|e| render_failure(&args.input, e))?;
    std::fs::write(&args.output, bytes)
        .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", args.output.display())))
}

fn output_format(output: &Path) -> Result<Format, Failure> {
    let ext = output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(Failure::BadInput(format!("{}: the output must end in .png or .svg", output.display()))),
    }
}

fn render_failure(input: &Path, e: CpRenderError) -> Failure {
    match e {
        CpRenderError::Empty => Failure::BadInput(format!("{}: {e}", input.display())),
        CpRenderError::BadSize { .. } => Failure::BadInput(format!("--size: {e}")),
        CpRenderError::Encode(_) => Failure::Internal(e.to_string()),
    }
}

/// The crease pattern of a fold script, a Kamiori FOLD file (at `step`, from 1, when given), an ORIPA / Oriedita
/// .cp or .opx or an Origami Simulator .svg (opened as a sheet, so its creases show their planned M / V), or any
/// other FOLD file (drawn as it stands, folded forms unfolded; `frame` picks one of its frames).
fn load_crease_pattern(path: &Path, step: Option<usize>, frame: Option<usize>) -> Result<CreasePattern, Failure> {
    let bad = |what: String| Failure::BadInput(format!("{}: {what}", path.display()));
    let text = crate::platform::read_text(path).map_err(Failure::BadInput)?;
    if sniff(&text) == import::Format::Json {
        let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(format!("not JSON: {e}")))?;
        if !fold_file::is_kamiori_json(&value) {
            if let Some(n) = step {
                return Err(bad(format!(
                    "--step {n} needs a Kamiori fold script or FOLD file; this FOLD file records no steps"
                )));
            }
            let pattern = match frame {
                Some(f) => CreasePattern::from_fold_frame(&value, f),
                None => CreasePattern::from_fold_json(&value),
            };
            return pattern.map_err(|e| bad(e.to_string()));
        }
    }
    let doc = document_from_text(path, &text, frame)?;
    pattern_at_step(&doc, step).map_err(bad)
}

/// The document's crease pattern at the end of step `step` (from 1), or its final one.
fn pattern_at_step(doc: &Document, step: Option<usize>) -> Result<CreasePattern, String> {
    let Some(n) = step else {
        return Ok(CreasePattern::from_mesh(&doc.model().mesh));
    };
    let count = doc.steps().len();
    if n == 0 || n > count {
        return Err(format!("--step {n} is out of range: steps count from 1 and this script has {count}"));
    }
    Ok(CreasePattern::from_mesh(&doc.model_after_step(n - 1).mesh))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::{Assignment, Script};

    fn two_step_doc() -> Document {
        let script = Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" }, "steps": [
                { "title": "one", "ops": [ { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
                                           { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] },
                { "title": "two", "ops": [ { "op": "fold", "at": [0.5, 0.1], "angle": 180, "unfold": true } ] } ] }"#,
        )
        .expect("script parses");
        Document::from_script(&script).expect("script replays")
    }

    #[test]
    fn output_format_follows_the_extension() {
        assert_eq!(output_format(Path::new("a.PNG")).ok(), Some(Format::Png));
        assert_eq!(output_format(Path::new("a.svg")).ok(), Some(Format::Svg));
        assert!(matches!(output_format(Path::new("a.jpg")), Err(Failure::BadInput(_))));
    }

    #[test]
    fn step_out_of_range_is_refused() {
        let doc = two_step_doc();
        assert!(pattern_at_step(&doc, Some(0)).is_err());
        let err = pattern_at_step(&doc, Some(3)).expect_err("refused");
        assert!(err.contains("--step 3") && err.contains("has 2"), "{err}");
    }

    #[test]
    fn step_one_is_the_pattern_after_the_first_step() {
        let doc = two_step_doc();
        let first = pattern_at_step(&doc, Some(1)).expect("step 1");
        assert_eq!(first.count(Assignment::Valley), 1);
        assert!(pattern_at_step(&doc, Some(2)).is_ok());
        assert!(pattern_at_step(&doc, None).is_ok());
    }
}
