//! Ray picks from the default top view: which faces lie under a world (x, y) point, topmost first.

use glam::{DVec2, DVec3};

use super::Mesh;
use super::ids::FaceId;

use crate::geometry::tolerance::{EDGE_ON_AREA_EPS, STACK_EPS, WELD_EPS};
use crate::geometry::{FaceMap, in_convex, signed_area};

/// A face under a picked point, and the material point of the face that lies there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub face: FaceId,
    /// The material point, in sheet space.
    pub sheet: DVec2,
    /// The material point, in world space (its x, y are the picked point's).
    pub world: DVec3,
}

/// Every face whose top-view projection contains `xy`, topmost first (higher z, then higher stack hint).
/// Faces seen edge-on are skipped: a ray from above cannot land on them.
pub fn faces_under(mesh: &Mesh, xy: DVec2) -> Vec<Hit> {
    let size = mesh.size();
    let mut hits: Vec<(Hit, i64)> =
        mesh.face_ids().filter_map(|f| hit_face(mesh, f, xy).map(|h| (h, mesh.face(f).stack))).collect();
    hits.sort_by(|(a, sa), (b, sb)| {
        let dz = b.world.z - a.world.z;
        if dz.abs() > STACK_EPS * size { dz.total_cmp(&0.0) } else { sb.cmp(sa).then(a.face.cmp(&b.face)) }
    });
    hits.into_iter().map(|(h, _)| h).collect()
}

/// The topmost face under `xy`, if any.
pub fn pick_top(mesh: &Mesh, xy: DVec2) -> Option<Hit> {
    faces_under(mesh, xy).into_iter().next()
}

/// Where the vertical line through `xy` meets the face, if it does.
pub fn hit_face(mesh: &Mesh, face: FaceId, xy: DVec2) -> Option<Hit> {
    let world = mesh.face_world(face);
    let projected: Vec<DVec2> = world.iter().map(|p| p.truncate()).collect();
    let size = mesh.size();
    if signed_area(&projected).abs() <= EDGE_ON_AREA_EPS * size * size {
        return None;
    }
    if !in_convex(&projected, xy, WELD_EPS * size) {
        return None;
    }
    // The face's map from its projection to sheet space, through three well-spread corners.
    let sheet = mesh.face_sheet(face);
    let to_sheet = FaceMap::new(&projected, &sheet.iter().map(|p| p.extend(0.0)).collect::<Vec<_>>())?;
    let sheet_pt = to_sheet.world_of(xy).truncate();
    let to_world = FaceMap::new(&sheet, &world)?;
    let world_pt = to_world.world_of(sheet_pt);
    Some(Hit { face, sheet: sheet_pt, world: DVec3::new(xy.x, xy.y, world_pt.z) })
}
