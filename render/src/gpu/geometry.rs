//! The scene and overlays as GPU vertex data (f32, `bytemuck` layouts matching the shaders).

use bytemuck::{Pod, Zeroable};
use glam::{DVec3, Vec3};
use kamiori_core::FaceId;

use super::overlays::{Circle, Overlays};
use super::scene::{LineKind, Scene};
use super::style::{self, Rgba8};

/// A corner of a paper triangle (`paper.wgsl`, `VertexIn`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct PaperVertex {
    pub position: [f32; 3],
    /// Front normal.
    pub normal: [f32; 3],
    /// Layer rank in its plane.
    pub layer: f32,
    /// +1 when `normal` is the plane's upper side, -1 otherwise.
    pub up_sign: f32,
}

/// One screen-space-wide segment (`lines.wgsl`, `LineIn`), drawn as an instanced quad.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct LineInstance {
    pub p0: [f32; 3],
    pub width_px: f32,
    pub p1: [f32; 3],
    /// Dash period in pixels; 0 for a solid line.
    pub dash_px: f32,
    /// Linear RGB, straight alpha.
    pub color: [f32; 4],
    /// Upper side of the plane the line lies on (model edges; unused by overlays).
    pub up: [f32; 3],
    pub layer_min: f32,
    pub layer_max: f32,
}

/// A round marker (`points.wgsl`, `PointIn`), drawn as an instanced quad.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct PointInstance {
    pub centre: [f32; 3],
    pub radius_px: f32,
    pub fill: [f32; 4],
    pub rim: [f32; 4],
}

/// Every face as a triangle fan (faces are convex), then the bends round folds between layers (not lifted:
/// their corners already lie on the layers they join).
pub(crate) fn paper_vertices(scene: &Scene) -> Vec<PaperVertex> {
    let faces = scene.faces.iter().flat_map(|f| fan(&f.corners, f.normal, f.layer, f.up_sign));
    faces.chain(scene.bends.iter().flat_map(|b| fan(&b.corners, b.normal, 0, 1.0))).collect()
}

/// The triangles of one face, for its highlight; empty when the scene has no such face.
pub(crate) fn highlight_vertices(scene: &Scene, face: Option<FaceId>) -> Vec<PaperVertex> {
    face.and_then(|id| scene.face(id)).map_or_else(Vec::new, |f| fan(&f.corners, f.normal, f.layer, f.up_sign))
}

fn fan(corners: &[Vec3], normal: Vec3, layer: u32, up_sign: f32) -> Vec<PaperVertex> {
    let vertex =
        |p: Vec3| PaperVertex { position: p.to_array(), normal: normal.to_array(), layer: layer as f32, up_sign };
    (1..corners.len().saturating_sub(1)).flat_map(|i| [corners[0], corners[i], corners[i + 1]]).map(vertex).collect()
}

/// Outline and creases, styled by kind.
pub(crate) fn model_lines(scene: &Scene) -> Vec<LineInstance> {
    scene
        .edges
        .iter()
        .map(|e| {
            let (color, width) = match e.kind {
                LineKind::Border => (style::BORDER_COLOR, style::BORDER_WIDTH_PX),
                LineKind::FoldedCrease => (style::FOLDED_CREASE_COLOR, style::FOLDED_CREASE_WIDTH_PX),
                LineKind::FlatCrease => (style::FLAT_CREASE_COLOR, style::FLAT_CREASE_WIDTH_PX),
            };
            LineInstance {
                up: e.up.to_array(),
                layer_min: e.layers[0] as f32,
                layer_max: e.layers[1] as f32,
                ..line(e.ends[0], e.ends[1], color, width, 0.0)
            }
        })
        .collect()
}

/// The stroke, cut preview, axis and rotation circle, each over its light halo (drawn first: overlay lines are
/// drawn in order, without depth).
pub(crate) fn overlay_lines(overlays: &Overlays) -> Vec<LineInstance> {
    let world = |p: DVec3| p.as_vec3();
    let mut lines: Vec<LineInstance> = overlays
        .cut_preview
        .iter()
        .map(|[a, b]| line(world(*a), world(*b), style::CUT_PREVIEW_COLOR, style::LINE_WIDTH_PX, style::CUT_DASH_PX))
        .collect();
    if let Some(circle) = overlays.rotation_circle {
        let points = circle_polyline(&circle, style::CIRCLE_SEGMENTS);
        lines.extend(
            points.windows(2).map(|w| line(world(w[0]), world(w[1]), style::CIRCLE_COLOR, style::LINE_WIDTH_PX, 0.0)),
        );
    }
    if let Some([a, b]) = overlays.axis {
        lines.push(line(world(a), world(b), style::AXIS_COLOR, style::AXIS_WIDTH_PX, 0.0));
    }
    if let Some([a, b]) = overlays.stroke {
        lines.push(line(world(a), world(b), style::STROKE_COLOR, style::STROKE_WIDTH_PX, 0.0));
    }
    let halo = |l: &LineInstance| LineInstance {
        width_px: l.width_px + style::HALO_EXTRA_PX,
        color: style::linear(style::HALO_COLOR),
        ..*l
    };
    let mut drawn: Vec<LineInstance> = lines.iter().map(halo).collect();
    drawn.extend(lines);
    drawn
}

/// Snap markers, then pins over them.
pub(crate) fn overlay_points(overlays: &Overlays) -> Vec<PointInstance> {
    let marker = |p: &DVec3, radius_px: f32, fill: Rgba8| PointInstance {
        centre: p.as_vec3().to_array(),
        radius_px,
        fill: style::linear(fill),
        rim: style::linear(style::MARKER_RIM),
    };
    let snaps = overlays.snap_markers.iter().map(|p| marker(p, style::SNAP_RADIUS_PX, style::SNAP_FILL));
    let pins = overlays.pins.iter().map(|p| marker(p, style::PIN_RADIUS_PX, style::PIN_FILL));
    snaps.chain(pins).collect()
}

fn line(a: Vec3, b: Vec3, color: Rgba8, width_px: f32, dash_px: f32) -> LineInstance {
    LineInstance {
        p0: a.to_array(),
        width_px,
        p1: b.to_array(),
        dash_px,
        color: style::linear(color),
        up: [0.0, 0.0, 1.0],
        layer_min: 0.0,
        layer_max: 0.0,
    }
}

/// `segments + 1` points around the circle, the last equal to the first; none for a degenerate circle.
pub(crate) fn circle_polyline(circle: &Circle, segments: usize) -> Vec<DVec3> {
    let axis = circle.normal.normalize_or_zero();
    if axis == DVec3::ZERO || !circle.radius.is_finite() || circle.radius <= 0.0 || segments < 3 {
        return Vec::new();
    }
    let u = axis.any_orthonormal_vector();
    let v = axis.cross(u);
    (0..=segments)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / segments as f64;
            circle.centre + (u * t.cos() + v * t.sin()) * circle.radius
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_polyline_closes_on_the_circle_in_its_plane() {
        let circle = Circle { centre: DVec3::new(1.0, 2.0, 3.0), normal: DVec3::new(0.0, 0.0, 2.0), radius: 0.5 };
        let points = circle_polyline(&circle, 12);
        assert_eq!(points.len(), 13);
        assert!(points[0].abs_diff_eq(points[12], 1e-12));
        for p in points {
            assert!(((p - circle.centre).length() - 0.5).abs() < 1e-12);
            assert!((p.z - 3.0).abs() < 1e-12);
        }
    }

    #[test]
    fn degenerate_circle_draws_nothing() {
        let circle = Circle { centre: DVec3::ZERO, normal: DVec3::ZERO, radius: 1.0 };
        assert!(circle_polyline(&circle, 12).is_empty());
    }

    #[test]
    fn a_quad_face_fans_into_two_triangles() {
        let corners = [Vec3::ZERO, Vec3::X, Vec3::ONE, Vec3::Y];
        let tris = fan(&corners, Vec3::Z, 3, 1.0);
        assert_eq!(tris.len(), 6);
        assert!(tris.iter().all(|v| v.layer == 3.0));
    }
}
