//! FOLD 1.2 output (DESIGN.md section 5), and opening a document from any file we read: fold scripts, Kamiori's own
//! FOLD files, and crease patterns of other tools (through [`crate::import`]).

use serde_json::{Value, json};

use crate::document::Document;
use crate::error::{FoldFormatError, ScriptError};
use crate::import::{self, Format};
pub use crate::mesh::{EdgeFold, edge_folds, pattern_folds, positions_in, stacks_in};
use crate::script::{SCRIPT_FORMAT, Script};

/// The FOLD key a Kamiori file keeps its fold script under.
pub const SCRIPT_KEY: &str = "kamiori:script";

/// The document as FOLD 1.2 JSON: the final crease pattern as key frame, one folded frame per step.
pub fn to_fold(doc: &Document) -> Value {
    let mesh = &doc.model().mesh;
    let final_folds = pattern_folds(mesh);
    let frames: Vec<Value> = doc
        .steps()
        .iter()
        .enumerate()
        .map(|(s, step)| {
            let then = &doc.model_after_step(s).mesh;
            let positions = positions_in(mesh, then);
            let frame_stacks = stacks_in(mesh, then);
            let folds = edge_folds(mesh, &positions, &frame_stacks, Some(s));
            let orders = crate::layers::face_orders(mesh, &positions, &frame_stacks);
            json!({
                "frame_title": step.title,
                "frame_classes": ["foldedForm"],
                "frame_attributes": ["3D"],
                "frame_parent": 0,
                "frame_inherit": true,
                "vertices_coords": positions.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
                "edges_assignment": folds.iter().map(|f| f.assignment.letter().to_string()).collect::<Vec<_>>(),
                "edges_foldAngle": folds.iter().map(|f| f.angle_deg).collect::<Vec<_>>(),
                "faceOrders": orders,
            })
        })
        .collect();
    json!({
        "file_spec": 1.2,
        "file_creator": "kamiori",
        "file_classes": ["diagrams"],
        "frame_classes": ["creasePattern"],
        "frame_attributes": ["2D"],
        "vertices_coords": mesh.vertices().map(|(_, v)| [v.sheet.x, v.sheet.y]).collect::<Vec<_>>(),
        "edges_vertices": mesh.edges().map(|(_, e)| [e.ends[0].0, e.ends[1].0]).collect::<Vec<_>>(),
        "edges_assignment": final_folds.iter().map(|f| f.assignment.letter().to_string()).collect::<Vec<_>>(),
        "edges_foldAngle": final_folds.iter().map(|f| f.angle_deg).collect::<Vec<_>>(),
        "faces_vertices": mesh.faces().map(|(_, f)| f.vertices.iter().map(|v| v.0).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "file_frames": frames,
        SCRIPT_KEY: serde_json::to_value(doc.script()).unwrap_or(Value::Null),
    })
}

/// Opens a document from a file's text, telling the format by content ([`import::sniff`]): JSON is a fold script,
/// a FOLD file Kamiori wrote (its script is replayed) or any other FOLD crease pattern; XML is ORIPA's `.opx`;
/// anything else is tried as a `.cp`. Crease patterns open as a flat sheet that carries their creases.
pub fn read_document(text: &str) -> Result<Document, FoldFormatError> {
    read_document_with_notes(text).map(|(doc, _)| doc)
}

/// [`read_document`], with the notes of a crease-pattern import (what was left out, how the outline was found).
pub fn read_document_with_notes(text: &str) -> Result<(Document, Vec<String>), FoldFormatError> {
    let imported = match import::sniff(text) {
        Format::Json => {
            let value: Value = serde_json::from_str(text).map_err(|e| FoldFormatError::Json(e.to_string()))?;
            if value.get("format").and_then(Value::as_str) == Some(SCRIPT_FORMAT) {
                return Ok((Document::from_script(&Script::from_value(&value)?)?, Vec::new()));
            }
            if let Some(embedded) = value.get(SCRIPT_KEY) {
                return Ok((Document::from_script(&Script::from_value(embedded)?)?, Vec::new()));
            }
            import::import_fold(&value)?
        }
        Format::Opx => import::import_opx(text)?,
        Format::Cp => import::import_cp(text)?,
    };
    Ok((Document::new(imported.paper)?, imported.notes))
}

/// Whether a parsed JSON value is a fold script or a FOLD file Kamiori wrote (rather than a foreign FOLD file).
pub fn is_kamiori_json(value: &Value) -> bool {
    value.get("format").and_then(Value::as_str) == Some(SCRIPT_FORMAT) || value.get(SCRIPT_KEY).is_some()
}

impl From<crate::error::PaperError> for FoldFormatError {
    fn from(e: crate::error::PaperError) -> Self {
        FoldFormatError::Script(ScriptError::Paper(e))
    }
}
