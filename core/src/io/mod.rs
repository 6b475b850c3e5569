//! Floor 6: file formats, text in and text out. Opening a document from any text we read, told apart by content ([`sniff`]): fold scripts,
//! FOLD files (Kamiori's own and other tools'), ORIPA / Oriedita `.cp` and `.opx` crease patterns, Origami
//! Simulator `.svg` crease patterns; writing FOLD; crease patterns as plain 2D lines for the exporters; the paper
//! in 3D as OBJ, STL and glTF binary ([`surface`], [`obj`], [`stl`], [`glb`]), and triangulated paper meshes
//! (OBJ) in ([`obj_import`]).

pub mod cp;
pub mod crease_pattern;
pub mod fold;
pub mod glb;
pub mod import;
pub mod obj;
pub mod obj_import;
pub mod opx;
pub mod stl;
pub mod surface;
pub mod svg;
pub mod svg_path;
pub mod svg_style;

use serde_json::Value;
use thiserror::Error;

pub use cp::import_cp;
pub use crease_pattern::{CreaseLine, CreasePattern, CreasePatternError, SheetBounds};
pub use fold::{SCRIPT_KEY, import_fold, import_fold_frame, to_fold};
pub use glb::{Frames, to_glb};
pub use import::{ImportError, Imported, Origin, RawLine};
pub use obj::{ObjFiles, to_obj};
pub use obj_import::{MeshCrease, ObjImport, import_obj};
pub use opx::import_opx;
pub use stl::to_stl;
pub use surface::Surface;
pub use svg::import_svg;

use crate::document::Document;
use crate::geometry::tolerance::{COLLAPSE_RIGID, SVG_WELD_EPS};
use crate::limits::{self, MAX_FILE_BYTES, TooLarge};
use crate::op::Op;
use crate::paper::PaperError;
use crate::script::{SCRIPT_FORMAT, Script, ScriptError};

/// Why a FOLD file could not be read.
#[derive(Debug, Error)]
pub enum FoldFormatError {
    #[error("not JSON: {0}")]
    Json(String),
    /// The fold script a Kamiori FOLD file carries under `kamiori:script`.
    #[error("its `kamiori:script`: {0}")]
    Script(#[from] ScriptError),
    /// A plain fold script (its errors need no "kamiori:script" prefix: the file is the script).
    #[error("{0}")]
    FoldScript(ScriptError),
    #[error(transparent)]
    Import(#[from] ImportError),
    #[error("the file is {0}")]
    TooLarge(TooLarge),
    /// The sheet a crease pattern (FOLD of another tool, .cp, .opx, SVG, OBJ) imports to cannot be made.
    #[error("its sheet: {0}")]
    Sheet(PaperError),
    /// A frame was asked of something that is not a foreign FOLD file.
    #[error("frame {frame}: only a FOLD file of another tool has frames to choose from (this is {what})")]
    NoFrames { frame: usize, what: &'static str },
}

/// The kinds of text a document opens from, told apart by content.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// JSON: a fold script, a Kamiori FOLD file, or a foreign FOLD crease pattern.
    Json,
    /// XML: an SVG crease pattern (Origami Simulator's colours) or ORIPA's `.opx`, told apart by the root.
    Xml,
    /// Wavefront OBJ: a triangulated paper mesh.
    Obj,
    /// Anything else is tried as lines of `type x1 y1 x2 y2` (`.cp`).
    Cp,
}

/// Tells the format by the first character that is not white space (or a byte-order mark): `{` or `[` is JSON,
/// `<` is XML (.svg or .opx); a text whose first line that is not a `#` comment starts with an OBJ statement (`v`,
/// `vt`, `f`, `o`, `mtllib`, ...) is OBJ; anything else is read as `.cp`.
pub fn sniff(text: &str) -> Format {
    let text = text.trim_start_matches(['\u{feff}', ' ', '\t', '\r', '\n']);
    match text.chars().next() {
        Some('{' | '[') => return Format::Json,
        Some('<') => return Format::Xml,
        _ => {}
    }
    let first = text.lines().map(str::trim).find(|l| !l.is_empty() && !l.starts_with('#'));
    let keyword = first.and_then(|l| l.split_whitespace().next()).unwrap_or_default();
    let obj = ["v", "vt", "vn", "vp", "f", "o", "g", "s", "l", "p", "usemtl", "mtllib"];
    if obj.contains(&keyword) || (first.is_none() && text.starts_with('#')) { Format::Obj } else { Format::Cp }
}

/// Opens a document from a file's text, telling the format by content ([`sniff`]): JSON is a fold script,
/// a FOLD file Kamiori wrote (its script is replayed) or any other FOLD crease pattern; XML is ORIPA's `.opx`
/// or an SVG crease pattern;
/// anything else is tried as a `.cp`. Crease patterns open as a flat sheet that carries their creases.
pub fn read_document(text: &str) -> Result<Document, FoldFormatError> {
    read_document_with_notes(text).map(|(doc, _)| doc)
}

/// [`read_document`], with the notes of a crease-pattern import (what was left out, how the outline was found).
pub fn read_document_with_notes(text: &str) -> Result<(Document, Vec<String>), FoldFormatError> {
    read_document_at_frame(text, None)
}

/// [`read_document_with_notes`] of one frame of a foreign FOLD file (0 the key frame, n `file_frames[n - 1]`;
/// `None`: the frame [`CreasePattern::from_fold_json`] picks). A frame of anything else is refused.
pub fn read_document_at_frame(text: &str, frame: Option<usize>) -> Result<(Document, Vec<String>), FoldFormatError> {
    limits::check("bytes", text.len(), MAX_FILE_BYTES).map_err(FoldFormatError::TooLarge)?;
    let no_frames = |what| frame.map_or(Ok(()), |frame| Err(FoldFormatError::NoFrames { frame, what }));
    let imported = match sniff(text) {
        Format::Json => {
            let value: Value = serde_json::from_str(text).map_err(|e| FoldFormatError::Json(e.to_string()))?;
            if value.get("format").and_then(Value::as_str) == Some(SCRIPT_FORMAT) {
                no_frames("a fold script")?;
                let replayed = Script::from_value(&value).and_then(|script| Document::from_script_with_notes(&script));
                return replayed.map_err(FoldFormatError::FoldScript);
            }
            if let Some(embedded) = value.get(SCRIPT_KEY) {
                no_frames("a Kamiori FOLD file: use its steps")?;
                return Ok((Document::from_script(&Script::from_value(embedded)?)?, Vec::new()));
            }
            fold::import_fold_frame(&value, frame)?
        }
        Format::Xml => {
            no_frames("XML, an .svg or .opx crease pattern")?;
            import_xml(text)?
        }
        Format::Cp => {
            no_frames("a .cp crease pattern")?;
            cp::import_cp(text)?
        }
        Format::Obj => {
            no_frames("an OBJ mesh")?;
            obj_import::import_obj(text)?.imported
        }
    };
    let mut doc = Document::new(imported.paper).map_err(FoldFormatError::Sheet)?;
    let mut notes = imported.notes;
    if imported.folded {
        open_folded(&mut doc, &mut notes);
    }
    Ok((doc, notes))
}

/// The title of the step that folds a 3D folded form's sheet back into the form.
pub const FOLDED_FORM_STEP: &str = "Folded as in the file";

/// Folds the sheet of a 3D folded form into the form: a first step that collapses its creases to 100 % (each to
/// the angle it had in the file). Where that cannot be made with rigid faces (a form whose faces bend) the sheet
/// stays flat, its creases still planned to the file's angles, and a note says why.
fn open_folded(doc: &mut Document, notes: &mut Vec<String>) {
    let mut folded = doc.clone();
    folded.begin_step(FOLDED_FORM_STEP);
    match folded.apply(Op::Collapse { percent: 100.0, state: 0 }) {
        Ok(report) => {
            let mesh = &folded.model().mesh;
            let strain = mesh.rigidity_error() / mesh.size().max(f64::MIN_POSITIVE);
            if strain <= COLLAPSE_RIGID {
                notes.extend(report.notes);
                *doc = folded;
            } else {
                notes.push(format!(
                    "it opens flat: its folded form bends its faces (folding every crease to the file's angle \
                     strains them by up to {:.2} % of the sheet); a collapse folds toward those angles",
                    100.0 * strain
                ));
            }
        }
        Err(e) => notes.push(format!("it opens flat: its folded form could not be made again ({e})")),
    }
}

/// An XML crease pattern: ORIPA's `.opx` (java.beans XML), else an SVG.
pub fn import_xml(text: &str) -> Result<Imported, ImportError> {
    let doc = svg::parse_xml(text.trim_start_matches('\u{feff}'))?;
    if opx::is_opx(&doc) {
        import::finish(opx::parse(&doc)?, import::YAxis::Down)
    } else {
        import::finish_welding(svg::parse(&doc)?, import::YAxis::Down, SVG_WELD_EPS)
    }
}

/// Whether a parsed JSON value is a fold script or a FOLD file Kamiori wrote (rather than a foreign FOLD file).
pub fn is_kamiori_json(value: &Value) -> bool {
    value.get("format").and_then(Value::as_str) == Some(SCRIPT_FORMAT) || value.get(SCRIPT_KEY).is_some()
}

impl From<PaperError> for FoldFormatError {
    fn from(e: PaperError) -> Self {
        FoldFormatError::Script(ScriptError::Paper(e))
    }
}

#[cfg(test)]
mod tests;
