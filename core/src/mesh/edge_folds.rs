//! What every edge of a mesh is now: its assignment (M, V, F, B, or J for a crease not made yet) and signed fold
//! angle, from world positions and the faces' stack order; and where a later mesh's vertices and faces were in an
//! earlier one (for FOLD frames).

use glam::{DVec2, DVec3};

use super::assignment::Assignment;
use super::ids::FaceId;
use super::{EdgeKind, Mesh};
use crate::geometry::tolerance::{FLAT_ANGLE_EPS_DEG, WELD_EPS};
use crate::geometry::{FaceMap, in_convex, newell};

/// A crease's assignment and signed fold angle in degrees (valley positive), or `J` for one not made yet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeFold {
    pub assignment: Assignment,
    pub angle_deg: f64,
}

/// Assignment and fold angle of every edge of `mesh`, with its vertices placed at `positions` (world space).
/// Creases made after `step` (when given) are `J`. The angle is measured from the front: the faces' front sides
/// closing toward each other is a valley. A crease folded flat has faces in one plane and no sign there; the
/// faces' stack order (`stacks`, per face) tells which lies on the other's front side.
pub fn edge_folds(mesh: &Mesh, positions: &[DVec3], stacks: &[i64], step: Option<usize>) -> Vec<EdgeFold> {
    let sides = mesh.edge_faces();
    let normal = |f: FaceId| newell(mesh.face(f).vertices.iter().map(|v| positions[v.index()])).normalize_or_zero();
    mesh.edges()
        .map(|(e, edge)| {
            if edge.born_step.zip(step).is_some_and(|(born, s)| born > s) {
                return EdgeFold { assignment: Assignment::Join, angle_deg: 0.0 };
            }
            let s = sides[e.index()];
            let (Some(l), Some(r)) = (s.left, s.right) else {
                return EdgeFold { assignment: Assignment::Border, angle_deg: 0.0 };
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
                EdgeKind::Border => Assignment::Border,
                EdgeKind::Facet => Assignment::Flat,
                EdgeKind::Crease if angle_deg.abs() < FLAT_ANGLE_EPS_DEG => Assignment::Flat,
                EdgeKind::Crease if angle_deg > 0.0 => Assignment::Valley,
                EdgeKind::Crease => Assignment::Mountain,
            };
            let angle_deg = if assignment == Assignment::Flat { 0.0 } else { angle_deg };
            EdgeFold { assignment, angle_deg }
        })
        .collect()
}

/// The folds of the crease pattern of `mesh` as it is now: [`edge_folds`], except that a crease the sheet came
/// with that is still flat shows its planned assignment (M or V at its planned angle, else ±180°; U; F stays F).
pub fn pattern_folds(mesh: &Mesh) -> Vec<EdgeFold> {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let mut folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    for ((_, edge), fold) in mesh.edges().zip(&mut folds) {
        if let (Some(planned), Assignment::Flat) = (edge.planned, fold.assignment) {
            let angle_deg = match planned {
                Assignment::Mountain => edge.planned_angle_deg.unwrap_or(-180.0),
                Assignment::Valley => edge.planned_angle_deg.unwrap_or(180.0),
                _ => 0.0,
            };
            *fold = EdgeFold { assignment: planned, angle_deg };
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
            let centre = pts.iter().copied().sum::<DVec2>() / pts.len() as f64;
            let holder = (0..sheets.len()).find(|&g| in_convex(&sheets[g], centre, 0.0));
            holder.map(|g| earlier.face(FaceId::from_index(g)).stack).unwrap_or(0)
        })
        .collect()
}
