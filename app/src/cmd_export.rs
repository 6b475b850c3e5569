//! `kamiori export`: the paper in 3D, as OBJ (with its `.mtl`), binary STL or glTF binary (`.glb`, the folding
//! animated), by the output's extension. Shared with the app's Export window.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use kamiori_core::{Document, Frames, Surface, to_glb, to_obj, to_stl};

use crate::cli::{ExportArgs, Failure, load_document};

/// The 3D formats `kamiori export` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format3d {
    Obj,
    Stl,
    Glb,
}

impl Format3d {
    /// The format an output path names by its extension.
    pub fn of(path: &Path) -> Result<Format3d, String> {
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("obj") => Ok(Format3d::Obj),
            Some("stl") => Ok(Format3d::Stl),
            Some("glb") => Ok(Format3d::Glb),
            _ => Err(format!("{}: the output must end in .obj, .stl or .glb", path.display())),
        }
    }
}

/// `kamiori export INPUT -o OUT.obj|OUT.stl|OUT.glb [--step N]`.
pub fn run(args: &ExportArgs) -> Result<(), Failure> {
    let format = Format3d::of(&args.output).map_err(Failure::BadInput)?;
    let doc = load_document(&args.input)?;
    if let Some(n) = args.step {
        let count = doc.steps().len();
        if n == 0 || n > count {
            let range = if count == 0 { "it has no steps".to_string() } else { format!("steps run from 1 to {count}") };
            return Err(Failure::BadInput(format!("{}: there is no step {n} ({range})", args.input.display())));
        }
    }
    for (path, bytes) in export_files(&doc, format, args.step, &args.output) {
        std::fs::write(&path, bytes)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", path.display())))?;
    }
    Ok(())
}

/// The files an export to `output` writes: OBJ and its `.mtl` beside it (same name), or the one STL or `.glb`.
/// OBJ and STL hold the model at the end of step `step` (from 1; default the last), `.glb` the steps up to it.
/// Layers lie the document's thickness apart, as the renderer draws them.
pub fn export_files(doc: &Document, format: Format3d, step: Option<usize>, output: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let model = match step {
        Some(n) if n >= 1 && n < doc.steps().len() => doc.model_after_step(n - 1),
        _ => Cow::Borrowed(doc.model()),
    };
    let surface = || Surface::of_model(&model, doc.thickness());
    match format {
        Format3d::Obj => {
            let mtl_path = output.with_extension("mtl");
            let mtl_name = mtl_path.file_name().map_or("paper.mtl".into(), |n| n.to_string_lossy().into_owned());
            let files = to_obj(&surface(), doc.paper(), &mtl_name);
            vec![(output.to_path_buf(), files.obj.into_bytes()), (mtl_path, files.mtl.into_bytes())]
        }
        Format3d::Stl => vec![(output.to_path_buf(), to_stl(&surface()))],
        Format3d::Glb => {
            let frames = Frames::of(doc, step);
            vec![(output.to_path_buf(), to_glb(&frames, doc.paper().front, doc.paper().back))]
        }
    }
}
