//! Snapping a stroke's ends: near vertices, edge midpoints and equal divisions, points on edges, and along the
//! bisectors of the corner angles at the stroke's start. Distances are measured on the screen, in pixels.

use glam::{DVec2, DVec3};
use kamiori_core::{Mesh, VertexId};

use crate::view::ScreenView;

/// A stroke end within this many screen pixels of a snap target goes there (half a 44 px touch target).
pub const SNAP_RADIUS_PX: f64 = 22.0;

/// The equal divisions of an edge that strokes snap to, besides its midpoint.
const DIVISIONS: [(u32, u32); 4] = [(1, 3), (2, 3), (1, 4), (3, 4)];

/// What a stroke end snapped to, best first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum SnapKind {
    Vertex,
    /// Where the bisector from the stroke's start crosses an edge.
    BisectorOnEdge,
    Midpoint,
    /// `num / den` of the way along an edge.
    Division {
        num: u32,
        den: u32,
    },
    /// On the line of a corner's bisector from the stroke's start.
    Bisector,
    /// The nearest point of an edge.
    OnEdge,
    /// Nothing near: where the pointer is.
    Free,
}

/// A snapped stroke end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapped {
    pub world: DVec3,
    pub kind: SnapKind,
    /// The vertex it snapped to, if it did.
    pub vertex: Option<VertexId>,
}

impl Snapped {
    /// A free point.
    pub fn free(world: DVec3) -> Self {
        Self { world, kind: SnapKind::Free, vertex: None }
    }
}

/// Snaps a stroke's start (or any lone point): vertices, midpoints, divisions, points on edges.
pub fn snap_start(mesh: &Mesh, view: &dyn ScreenView, screen_px: DVec2, raw: DVec3) -> Snapped {
    nearest_point(mesh, view, screen_px, &[])
        .or_else(|| nearest_on_edge(mesh, view, screen_px))
        .unwrap_or(Snapped::free(raw))
}

/// Snaps a stroke's end given its start: as [`snap_start`], plus the bisectors of the corners at the start vertex
/// (the line itself, and where it crosses edges).
pub fn snap_end(mesh: &Mesh, view: &dyn ScreenView, start: &Snapped, screen_px: DVec2, raw: DVec3) -> Snapped {
    let bisectors = start.vertex.map(|v| corner_bisectors(mesh, v)).unwrap_or_default();
    let crossings: Vec<Snapped> = bisectors
        .iter()
        .flat_map(|&d| bisector_crossings(mesh, start.world, d))
        .map(|world| Snapped { world, kind: SnapKind::BisectorOnEdge, vertex: None })
        .collect();
    nearest_point(mesh, view, screen_px, &crossings)
        .or_else(|| nearest_on_bisector(view, start.world, &bisectors, screen_px, raw))
        .or_else(|| nearest_on_edge(mesh, view, screen_px))
        .unwrap_or(Snapped::free(raw))
}

/// The best point target within the radius: the best kind first, then the nearest.
fn nearest_point(mesh: &Mesh, view: &dyn ScreenView, screen_px: DVec2, extra: &[Snapped]) -> Option<Snapped> {
    let mut best: Option<(Snapped, f64)> = None;
    let mut consider = |s: Snapped| {
        let d = (view.project(s.world) - screen_px).length();
        if d > SNAP_RADIUS_PX {
            return;
        }
        let better = match &best {
            None => true,
            Some((b, bd)) => (s.kind, d) < (b.kind, *bd),
        };
        if better {
            best = Some((s, d));
        }
    };
    for (id, v) in mesh.vertices() {
        consider(Snapped { world: v.world, kind: SnapKind::Vertex, vertex: Some(id) });
    }
    for (_, e) in mesh.edges() {
        let [a, b] = e.ends.map(|v| mesh.vertex(v).world);
        consider(Snapped { world: a.lerp(b, 0.5), kind: SnapKind::Midpoint, vertex: None });
        for (num, den) in DIVISIONS {
            let t = f64::from(num) / f64::from(den);
            consider(Snapped { world: a.lerp(b, t), kind: SnapKind::Division { num, den }, vertex: None });
        }
    }
    extra.iter().copied().for_each(&mut consider);
    best.map(|(s, _)| s)
}

/// The nearest point of any edge, measured on the screen, within the radius.
fn nearest_on_edge(mesh: &Mesh, view: &dyn ScreenView, screen_px: DVec2) -> Option<Snapped> {
    let mut best: Option<(DVec3, f64)> = None;
    for (_, e) in mesh.edges() {
        let [a, b] = e.ends.map(|v| mesh.vertex(v).world);
        let (pa, pb) = (view.project(a), view.project(b));
        let d = pb - pa;
        let t =
            if d.length_squared() > 0.0 { ((screen_px - pa).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
        let dist = (pa + d * t - screen_px).length();
        if dist <= SNAP_RADIUS_PX && best.is_none_or(|(_, bd)| dist < bd) {
            // Screen-space t is exact for orthographic views and close for perspective ones.
            best = Some((a.lerp(b, t), dist));
        }
    }
    best.map(|(world, _)| Snapped { world, kind: SnapKind::OnEdge, vertex: None })
}

/// The pointer's foot on the nearest bisector line from `start` (world x, y), if the pointer is within the radius.
fn nearest_on_bisector(
    view: &dyn ScreenView,
    start: DVec3,
    bisectors: &[DVec2],
    screen_px: DVec2,
    raw: DVec3,
) -> Option<Snapped> {
    let rel = raw.truncate() - start.truncate();
    bisectors
        .iter()
        .filter_map(|&d| {
            let s = rel.dot(d);
            if s <= 0.0 {
                return None;
            }
            let foot = (start.truncate() + d * s).extend(raw.z);
            let dist = (view.project(foot) - screen_px).length();
            (dist <= SNAP_RADIUS_PX).then_some((foot, dist))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(world, _)| Snapped { world, kind: SnapKind::Bisector, vertex: None })
}

/// Unit top-view directions that halve the corner angles at `v`, one per face that has `v` as a corner.
pub fn corner_bisectors(mesh: &Mesh, v: VertexId) -> Vec<DVec2> {
    let at = mesh.vertex(v).world.truncate();
    let mut out: Vec<DVec2> = Vec::new();
    for (_, face) in mesh.faces() {
        let n = face.vertices.len();
        let Some(k) = face.vertices.iter().position(|&x| x == v) else { continue };
        let prev = mesh.vertex(face.vertices[(k + n - 1) % n]).world.truncate() - at;
        let next = mesh.vertex(face.vertices[(k + 1) % n]).world.truncate() - at;
        let (Some(p), Some(q)) = (prev.try_normalize(), next.try_normalize()) else { continue };
        // A straight corner (a vertex on a side) has no useful bisector: it would be the perpendicular, which the
        // faces on either side already give as the bisectors of their own corners when they are not straight.
        let Some(d) = (p + q).try_normalize() else { continue };
        if !out.iter().any(|o| o.dot(d) > 1.0 - 1e-9) {
            out.push(d);
        }
    }
    out
}

/// Where the ray from `start` along the top-view direction `dir` crosses edges (beyond the start).
fn bisector_crossings(mesh: &Mesh, start: DVec3, dir: DVec2) -> Vec<DVec3> {
    let o = start.truncate();
    let tiny = 1e-9 * mesh.size();
    mesh.edges()
        .filter_map(|(_, e)| {
            let [a, b] = e.ends.map(|v| mesh.vertex(v).world);
            let (a2, b2) = (a.truncate() - o, b.truncate() - o);
            let side = b2 - a2;
            let denom = cross(dir, side);
            if denom.abs() <= tiny * side.length() {
                return None;
            }
            let s = cross(a2, side) / denom; // distance along dir
            let t = cross(a2, dir) / denom; // parameter along the edge
            (s > tiny && (0.0..=1.0).contains(&t)).then(|| a.lerp(b, t))
        })
        .collect()
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::view::TopView;
    use kamiori_core::{Document, PaperSpec};

    fn view() -> TopView {
        TopView { px_per_unit: 400.0, origin_px: DVec2::new(100.0, 500.0) }
    }
    fn sheet() -> Document {
        Document::new(PaperSpec::default()).expect("square")
    }
    fn at(v: &TopView, x: f64, y: f64) -> DVec2 {
        v.project(DVec3::new(x, y, 0.0))
    }

    #[test]
    fn a_point_near_a_side_midpoint_snaps_to_it() {
        let (v, doc) = (view(), sheet());
        let px = at(&v, 0.5, 0.0) + DVec2::new(6.0, -5.0);
        let s = snap_start(&doc.model().mesh, &v, px, DVec3::ZERO);
        assert_eq!(s.kind, SnapKind::Midpoint);
        assert!((s.world - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn vertices_beat_divisions_and_thirds_are_found() {
        let (v, doc) = (view(), sheet());
        let s = snap_start(&doc.model().mesh, &v, at(&v, 0.01, 0.0), DVec3::ZERO);
        assert_eq!(s.kind, SnapKind::Vertex);
        let s = snap_start(&doc.model().mesh, &v, at(&v, 1.0, 0.34), DVec3::ZERO);
        assert_eq!(s.kind, SnapKind::Division { num: 1, den: 3 });
    }

    #[test]
    fn far_from_everything_is_free_and_near_a_side_is_on_it() {
        let (v, doc) = (view(), sheet());
        let raw = DVec3::new(0.4, 0.4, 0.0);
        assert_eq!(snap_start(&doc.model().mesh, &v, at(&v, 0.4, 0.4), raw).kind, SnapKind::Free);
        let s = snap_start(&doc.model().mesh, &v, at(&v, 0.6, 0.02), raw);
        assert_eq!(s.kind, SnapKind::OnEdge);
        assert!((s.world - DVec3::new(0.6, 0.0, 0.0)).length() < 1e-9);
    }

    #[test]
    fn the_end_follows_the_corner_bisector_to_the_far_corner() {
        let (v, doc) = (view(), sheet());
        let mesh = &doc.model().mesh;
        let start = snap_start(mesh, &v, at(&v, 0.0, 0.0), DVec3::ZERO);
        assert_eq!(start.kind, SnapKind::Vertex);
        let raw = DVec3::new(0.52, 0.5, 0.0);
        let end = snap_end(mesh, &v, &start, at(&v, 0.52, 0.5), raw);
        assert_eq!(end.kind, SnapKind::Bisector);
        assert!((end.world.x - end.world.y).abs() < 1e-12, "on the diagonal: {end:?}");
    }
}
