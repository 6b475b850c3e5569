//! How the canvas maps between screen pixels and world space, as the tools need it: projecting world points to
//! the screen (snapping is measured in pixels) and casting rays from the screen into the world.
//!
//! Screen space: physical pixels of the canvas, origin top left, y down. World space: the core's.

use glam::{DVec2, DVec3};
use kamiori_core::{FaceId, Mesh};

/// A view of the world from the screen.
pub trait ScreenView {
    /// The screen point of a world point, in pixels.
    fn project(&self, world: DVec3) -> DVec2;
    /// The ray through a screen point: origin and unit direction, in world space, pointing into the scene.
    fn ray(&self, screen_px: DVec2) -> (DVec3, DVec3);
}

/// Where a screen point lands: on a face of the paper, or on the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldHit {
    pub world: DVec3,
    /// The face hit, `None` on the table.
    pub face: Option<FaceId>,
}

/// Two hits this close along the ray (times the sheet size) are the same depth: the stack hint decides.
const RAY_TIE_EPS: f64 = 1e-7;
/// A ray this close to parallel with a plane (cosine) does not meet it.
const RAY_PARALLEL_EPS: f64 = 1e-9;

/// Casts the ray through `screen_px` onto the paper (the nearest face it meets), or else onto the table plane
/// z = 0. `None` when the ray misses both (a view looking away from the table).
pub fn cast(mesh: &Mesh, view: &dyn ScreenView, screen_px: DVec2) -> Option<WorldHit> {
    let (origin, dir) = view.ray(screen_px);
    if let Some((face, world)) = cast_on_paper(mesh, origin, dir) {
        return Some(WorldHit { world, face: Some(face) });
    }
    ray_plane(origin, dir, DVec3::ZERO, DVec3::Z).map(|world| WorldHit { world, face: None })
}

/// The nearest face the ray meets, and where.
pub fn cast_on_paper(mesh: &Mesh, origin: DVec3, dir: DVec3) -> Option<(FaceId, DVec3)> {
    let tie = RAY_TIE_EPS * mesh.size();
    let mut best: Option<(f64, i64, FaceId, DVec3)> = None;
    for (id, face) in mesh.faces() {
        let Some((t, p)) = ray_face(mesh, id, origin, dir) else { continue };
        let better = match best {
            None => true,
            Some((bt, bs, _, _)) => t < bt - tie || ((t - bt).abs() <= tie && face.stack > bs),
        };
        if better {
            best = Some((t, face.stack, id, p));
        }
    }
    best.map(|(_, _, f, p)| (f, p))
}

/// Where a ray meets a face: its distance along the ray and the point.
fn ray_face(mesh: &Mesh, face: FaceId, origin: DVec3, dir: DVec3) -> Option<(f64, DVec3)> {
    let pts = mesh.face_world(face);
    let normal = mesh.face_normal(face);
    if normal == DVec3::ZERO {
        return None;
    }
    let p = ray_plane(origin, dir, pts[0], normal)?;
    // Containment in the face's own plane: every side sees the point on the same side as the normal.
    let n = pts.len();
    let slack = RAY_TIE_EPS * mesh.size();
    let inside = (0..n).all(|i| {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        let side = b - a;
        let len = side.length();
        len == 0.0 || side.cross(p - a).dot(normal) / len >= -slack
    });
    inside.then(|| ((p - origin).dot(dir), p))
}

/// Where a ray meets the plane through `point` with `normal`, in front of the ray's origin.
pub fn ray_plane(origin: DVec3, dir: DVec3, point: DVec3, normal: DVec3) -> Option<DVec3> {
    let denom = dir.dot(normal);
    if denom.abs() <= RAY_PARALLEL_EPS {
        return None;
    }
    let t = (point - origin).dot(normal) / denom;
    (t >= 0.0).then(|| origin + dir * t)
}

#[cfg(test)]
/// A straight-down orthographic view: `px_per_unit` pixels per world unit, world (0, 0) at `origin_px`, y up in
/// the world and down on the screen. The default top view of DESIGN.md section 2, for tests and as a fallback.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopView {
    pub px_per_unit: f64,
    pub origin_px: DVec2,
}

/// Height above the table that top-view rays start from (world units).
#[cfg(test)]
const TOP_VIEW_EYE_HEIGHT: f64 = 100.0;

#[cfg(test)]
impl ScreenView for TopView {
    fn project(&self, world: DVec3) -> DVec2 {
        DVec2::new(self.origin_px.x + world.x * self.px_per_unit, self.origin_px.y - world.y * self.px_per_unit)
    }
    fn ray(&self, screen_px: DVec2) -> (DVec3, DVec3) {
        let x = (screen_px.x - self.origin_px.x) / self.px_per_unit;
        let y = (self.origin_px.y - screen_px.y) / self.px_per_unit;
        (DVec3::new(x, y, TOP_VIEW_EYE_HEIGHT), DVec3::NEG_Z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::{Document, PaperSpec};

    #[test]
    fn top_view_rays_land_where_points_project() {
        let view = TopView { px_per_unit: 400.0, origin_px: DVec2::new(100.0, 500.0) };
        let doc = Document::new(PaperSpec::default()).expect("square");
        let px = view.project(DVec3::new(0.25, 0.75, 0.0));
        assert_eq!(px, DVec2::new(200.0, 200.0));
        let hit = cast(&doc.model().mesh, &view, px).expect("hits");
        assert!(hit.face.is_some());
        assert!((hit.world - DVec3::new(0.25, 0.75, 0.0)).length() < 1e-12);
        let off = cast(&doc.model().mesh, &view, DVec2::new(50.0, 50.0)).expect("table");
        assert_eq!(off.face, None);
    }
}
