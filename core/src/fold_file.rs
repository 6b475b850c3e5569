//! FOLD 1.2 output (DESIGN.md section 5) and the reader for Kamiori's own FOLD files.

use glam::DVec3;
use serde_json::{Value, json};

use crate::document::Document;
use crate::error::{FoldFormatError, ScriptError};
use crate::geom::{FaceMap, in_convex};
use crate::mesh::{EdgeKind, Mesh};
use crate::script::{SCRIPT_FORMAT, Script};
use crate::tolerance::{FLAT_ANGLE_EPS_DEG, WELD_EPS};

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
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let final_folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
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

/// Reads a fold script or a FOLD file Kamiori wrote (by replaying the script it carries) into a document.
pub fn read_document(text: &str) -> Result<Document, FoldFormatError> {
    let value: Value = serde_json::from_str(text).map_err(|e| FoldFormatError::Json(e.to_string()))?;
    let script = if value.get("format").and_then(Value::as_str) == Some(SCRIPT_FORMAT) {
        Script::from_value(&value)?
    } else {
        let embedded = value.get(SCRIPT_KEY).ok_or(FoldFormatError::NotOurs)?;
        Script::from_value(embedded)?
    };
    Document::from_script(&script).map_err(FoldFormatError::Script)
}

impl From<crate::error::PaperError> for FoldFormatError {
    fn from(e: crate::error::PaperError) -> Self {
        FoldFormatError::Script(ScriptError::Paper(e))
    }
}
