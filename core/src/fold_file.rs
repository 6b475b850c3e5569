//! FOLD 1.2 output (DESIGN.md section 5), and opening a document from any file we read: fold scripts, Kamiori's own
//! FOLD files, and crease patterns of other tools (through [`crate::import`]).

use glam::DVec3;
use serde_json::{Value, json};

use crate::crease_pattern::Assignment;
use crate::document::Document;
use crate::error::{FoldFormatError, ScriptError};
use crate::geometry::tolerance::{FLAT_ANGLE_EPS_DEG, WELD_EPS};
use crate::geometry::{FaceMap, in_convex};
use crate::import::{self, Format};
use crate::mesh::{EdgeKind, Mesh};
use crate::script::{SCRIPT_FORMAT, Script};

/// The FOLD key a Kamiori file keeps its fold script under.
pub const SCRIPT_KEY: &str = "kamiori:script";

/// A crease's assignment and signed fold angle in degrees (valley positive), or `J` for one not made yet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeFold {
    pub assignment: char,
    pub angle_deg: f64,
}

/// Assignment and fold angle of every edge of `mesh`, with its vertices placed at `positions` (world space).
/// Creases made after `step` (when given) are `J`. The angle is measured from the front: the faces' front sides
/// closing toward each other is a valley. A crease folded flat has faces in one plane and no sign there; the
/// faces' stack order (`stacks`, per face) tells which lies on the other's front side.
pub fn edge_folds(mesh: &Mesh, positions: &[DVec3], stacks: &[i64], step: Option<usize>) -> Vec<EdgeFold> {
    let sides = mesh.edge_faces();
    let normal = |f: crate::ids::FaceId| {
        let pts: Vec<DVec3> = mesh.face(f).vertices.iter().map(|v| positions[v.index()]).collect();
        let n = pts.len();
        (0..n).map(|i| pts[i].cross(pts[(i + 1) % n])).sum::<DVec3>().normalize_or_zero()
    };
    mesh.edges()
        .map(|(e, edge)| {
            if edge.born_step.zip(step).is_some_and(|(born, s)| born > s) {
                return EdgeFold { assignment: 'J', angle_deg: 0.0 };
            }
            let s = sides[e.index()];
            let (Some(l), Some(r)) = (s.left, s.right) else {
                return EdgeFold { assignment: 'B', angle_deg: 0.0 };
            };
            let (nl, nr) = (normal(l), normal(r));
            let dir = (positions[edge.ends[1].index()] - positions[edge.ends[0].index()]).normalize_or_zero();
            let mut angle_deg = (-nl.cross(nr).dot(dir)).atan2(nl.dot(nr)).to_degrees();
            if (angle_deg.abs() - 180.0).abs() < FLAT_ANGLE_EPS_DEG
                && nl.z.abs() > 0.5
                && stacks[l.index()] != stacks[r.index()]
            {
                // Flat: the right face is on the left face's front side exactly when it is nearer the viewer
                // while the left face's front faces the viewer (or farther while it faces away).
                let right_in_front = (stacks[r.index()] > stacks[l.index()]) == (nl.z > 0.0);
                angle_deg = if right_in_front { 180.0 } else { -180.0 };
            }
            let assignment = match edge.kind {
                EdgeKind::Border => 'B',
                EdgeKind::Facet => 'F',
                EdgeKind::Crease if angle_deg.abs() < FLAT_ANGLE_EPS_DEG => 'F',
                EdgeKind::Crease if angle_deg > 0.0 => 'V',
                EdgeKind::Crease => 'M',
            };
            let angle_deg = if assignment == 'F' { 0.0 } else { angle_deg };
            EdgeFold { assignment, angle_deg }
        })
        .collect()
}

/// The folds of the crease pattern of `mesh` as it is now: [`edge_folds`], except that a crease the sheet came
/// with that is still flat shows its planned assignment (M or V at ±180°, or U; F stays F).
pub fn pattern_folds(mesh: &Mesh) -> Vec<EdgeFold> {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let mut folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    for ((_, edge), fold) in mesh.edges().zip(&mut folds) {
        if let (Some(planned), 'F') = (edge.planned, fold.assignment) {
            let angle_deg = match planned {
                Assignment::Mountain => -180.0,
                Assignment::Valley => 180.0,
                _ => 0.0,
            };
            *fold = EdgeFold { assignment: planned.letter(), angle_deg };
        }
    }
    folds
}

/// Where every vertex of `final_mesh` was in `earlier`: its own position if it existed then, else the point of
/// the earlier face that held its sheet point (faces are rigid, so this is exact).
pub fn positions_in(final_mesh: &Mesh, earlier: &Mesh) -> Vec<DVec3> {
    let maps: Vec<Option<FaceMap>> = earlier.face_ids().map(|f| earlier.face_map(f)).collect();
    let sheets: Vec<_> = earlier.face_ids().map(|f| earlier.face_sheet(f)).collect();
    let eps = WELD_EPS * final_mesh.size();
    final_mesh
        .vertices()
        .map(|(id, v)| {
            if id.index() < earlier.vertex_count() {
                return earlier.vertex(id).world;
            }
            let face = (0..sheets.len()).find(|&f| maps[f].is_some() && in_convex(&sheets[f], v.sheet, eps));
            face.and_then(|f| maps[f]).map(|m| m.world_of(v.sheet)).unwrap_or(v.sheet.extend(0.0))
        })
        .collect()
}

/// The stack hint of every face of `final_mesh` as it was in `earlier` (taken from the earlier face that held it).
pub fn stacks_in(final_mesh: &Mesh, earlier: &Mesh) -> Vec<i64> {
    let sheets: Vec<_> = earlier.face_ids().map(|f| earlier.face_sheet(f)).collect();
    final_mesh
        .face_ids()
        .map(|f| {
            let pts = final_mesh.face_sheet(f);
            let centre = pts.iter().copied().sum::<glam::DVec2>() / pts.len() as f64;
            let holder = (0..sheets.len()).find(|&g| in_convex(&sheets[g], centre, 0.0));
            holder.map(|g| earlier.face(crate::ids::FaceId::from_index(g)).stack).unwrap_or(0)
        })
        .collect()
}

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
                "edges_assignment": folds.iter().map(|f| f.assignment.to_string()).collect::<Vec<_>>(),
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
        "edges_assignment": final_folds.iter().map(|f| f.assignment.to_string()).collect::<Vec<_>>(),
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
