//! FOLD 1.2 output (DESIGN.md section 5): the final crease pattern as key frame, a folded frame per step, and the
//! fold script under `kamiori:script`.

use serde_json::{Value, json};

use crate::document::Document;
use crate::mesh::{edge_folds, pattern_folds, positions_in, stacks_in};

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
        "edges_vertices": mesh.edges().map(|(_, e)| e.ends.map(|v| v.index())).collect::<Vec<_>>(),
        "edges_assignment": final_folds.iter().map(|f| f.assignment.letter().to_string()).collect::<Vec<_>>(),
        "edges_foldAngle": final_folds.iter().map(|f| f.angle_deg).collect::<Vec<_>>(),
        "faces_vertices": mesh.faces().map(|(_, f)| f.vertices.iter().map(|v| v.index()).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "file_frames": frames,
        SCRIPT_KEY: serde_json::to_value(doc.script()).unwrap_or(Value::Null),
    })
}
