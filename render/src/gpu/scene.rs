//! What the renderer draws, as plain data: the faces and edges of a model in f32 world space, with layer ranks.
//!
//! ## Layers
//! The core's mesh has zero thickness, so a folded flap lies exactly on the paper under it. Each face's **layer**
//! is the core's ([`kamiori_core::layers::stacking`]): how many layers lie under it where it lies, along its
//! plane's upper side (0 = on nothing), the same index that lifts it by the paper's thickness. The shader nudges a face's
//! depth toward the camera by `layer * layer_gap` when the camera sees the plane's upper side (the side facing
//! +z) and away from it when it sees the underside, so the top view shows the top layer and the bottom view
//! the bottom one. Only the depth moves: nothing shifts on screen.

use glam::{DVec2, DVec3, Vec3};
use kamiori_core::fold_file::edge_folds;
use kamiori_core::{Color, EdgeKind, FaceId, Mesh, Model, PaperSpec};

/// Depth gap between adjacent layers of one plane, in sheet sizes. Large enough for a 32-bit depth buffer to
/// resolve at any framing the camera allows; small against any real separation of the paper.
pub const LAYER_GAP: f64 = 2e-4;
/// A normal's z below this counts as horizontal when choosing a plane's upper side.
const UPRIGHT_EPS: f64 = 1e-9;

/// How an edge is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineKind {
    /// The sheet's outline.
    Border,
    /// A crease folded mountain or valley (assignment M or V).
    FoldedCrease,
    /// A crease that exists but lies flat (assignment F): drawn faint.
    FlatCrease,
}

/// A convex face in world space.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFace {
    pub id: FaceId,
    /// Corners in world space, counter-clockwise seen from the front.
    pub corners: Vec<Vec3>,
    /// Unit normal of the front side, world space.
    pub normal: Vec3,
    /// +1 when `normal` points to the upper side of the face's plane (toward +z), -1 when it points below.
    pub up_sign: f32,
    /// The core's stack hint (higher = nearer the top-view viewer among coincident faces).
    pub stack: i64,
    /// How many layers lie under this face where it lies, along its plane's upper side (0 = on nothing).
    pub layer: u32,
}

/// An edge to outline, in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneEdge {
    pub ends: [Vec3; 2],
    pub kind: LineKind,
    /// Upper side of the plane of the faces beside it (see [`SceneFace::up_sign`]).
    pub up: Vec3,
    /// Lowest and highest layer of the faces beside it: the line is drawn just above the nearer one.
    pub layers: [u32; 2],
}

/// A model ready to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub faces: Vec<SceneFace>,
    pub edges: Vec<SceneEdge>,
    /// Colour of the front side (sRGB).
    pub front: Color,
    /// Colour of the back side (sRGB).
    pub back: Color,
    /// The unfolded sheet's bounding box in sheet space (the default framing).
    pub sheet_min: DVec2,
    pub sheet_max: DVec2,
    /// The sheet's size (largest side), the unit of [`LAYER_GAP`].
    pub sheet_size: f64,
}

/// The plane a face lies in, its normal turned to the upper side.
#[derive(Clone, Copy, Debug)]
struct Plane {
    up: DVec3,
}

impl Scene {
    /// Takes the model's faces, edges, assignments and layer ranks, and the paper's colours.
    pub fn from_model(model: &Model, paper: &PaperSpec) -> Scene {
        let mesh = &model.mesh;
        let (sheet_min, sheet_max) = bounds2(mesh.outline());
        let planes: Vec<Option<Plane>> = mesh.face_ids().map(|f| face_plane(mesh, f)).collect();
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let layers = kamiori_core::layers::stacking(mesh, &mesh.world_positions(), &stacks).layer;
        let faces = mesh
            .faces()
            .map(|(id, face)| {
                let normal = mesh.face_normal(id);
                let up_sign = planes[id.index()].map_or(1.0, |p| if p.up.dot(normal) >= 0.0 { 1.0 } else { -1.0 });
                SceneFace {
                    id,
                    corners: face.vertices.iter().map(|v| mesh.vertex(*v).world.as_vec3()).collect(),
                    normal: normal.as_vec3(),
                    up_sign,
                    stack: face.stack,
                    layer: layers[id.index()],
                }
            })
            .collect();
        Scene {
            faces,
            edges: scene_edges(mesh, &planes, &layers),
            front: paper.front,
            back: paper.back,
            sheet_min,
            sheet_max,
            sheet_size: mesh.size(),
        }
    }

    /// The face with this id, if the scene has it.
    pub fn face(&self, id: FaceId) -> Option<&SceneFace> {
        self.faces.get(id.index()).filter(|f| f.id == id).or_else(|| self.faces.iter().find(|f| f.id == id))
    }

    /// Bounding box of the folded model in world space; the sheet's box in z = 0 for an empty scene.
    pub fn world_bounds(&self) -> (Vec3, Vec3) {
        let corners = self.faces.iter().flat_map(|f| f.corners.iter().copied());
        let (lo, hi) = corners.fold((Vec3::MAX, Vec3::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)));
        if lo.cmple(hi).all() {
            (lo, hi)
        } else {
            (self.sheet_min.as_vec2().extend(0.0), self.sheet_max.as_vec2().extend(0.0))
        }
    }
}

fn bounds2(points: &[DVec2]) -> (DVec2, DVec2) {
    let (lo, hi) = points.iter().fold((DVec2::MAX, DVec2::MIN), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    if lo.cmple(hi).all() { (lo, hi) } else { (DVec2::ZERO, DVec2::ONE) }
}

/// The face's plane, `None` for a face without area.
fn face_plane(mesh: &Mesh, face: FaceId) -> Option<Plane> {
    let normal = mesh.face_normal(face);
    if normal == DVec3::ZERO {
        return None;
    }
    let up = upper_side(normal);
    Some(Plane { up })
}

/// The normal turned toward +z (for an upright plane: toward +y, then +x), so coincident faces facing either way
/// agree on which side of their plane is up.
fn upper_side(normal: DVec3) -> DVec3 {
    let key = [normal.z, normal.y, normal.x].into_iter().find(|c| c.abs() > UPRIGHT_EPS).unwrap_or(1.0);
    if key < 0.0 { -normal } else { normal }
}

/// The border and crease edges with their kinds; facet edges (splits of a non-convex sheet) are not drawn.
fn scene_edges(mesh: &Mesh, planes: &[Option<Plane>], layers: &[u32]) -> Vec<SceneEdge> {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let folds = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
    let sides = mesh.edge_faces();
    mesh.edges()
        .filter_map(|(id, edge)| {
            let kind = match (edge.kind, folds[id.index()].assignment) {
                (EdgeKind::Facet, _) => return None,
                (EdgeKind::Border, _) => LineKind::Border,
                (EdgeKind::Crease, 'M' | 'V') => LineKind::FoldedCrease,
                (EdgeKind::Crease, _) => LineKind::FlatCrease,
            };
            let beside: Vec<usize> =
                [sides[id.index()].left, sides[id.index()].right].into_iter().flatten().map(FaceId::index).collect();
            let up = beside.iter().find_map(|&f| planes[f]).map_or(DVec3::Z, |p| p.up);
            let ranks = beside.iter().map(|&f| layers[f]);
            let layers = [ranks.clone().min().unwrap_or(0), ranks.max().unwrap_or(0)];
            Some(SceneEdge { ends: edge.ends.map(|v| mesh.vertex(v).world.as_vec3()), kind, up: up.as_vec3(), layers })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::{Document, Script};

    fn scene_of(ops: &str) -> Scene {
        let text = format!(
            r#"{{ "format": "kamiori-script", "version": 1, "paper": {{}}, "steps": [ {{ "title": "t", "ops": [{ops}] }} ] }}"#
        );
        let script = Script::parse(&text).expect("script parses");
        let doc = Document::from_script(&script).expect("script replays");
        Scene::from_model(doc.model(), doc.paper())
    }

    const HALF: &str = r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
                          { "op": "fold", "at": [0.5, 0.9], "angle": 180 }"#;

    #[test]
    fn flat_sheet_is_one_front_up_face_on_layer_zero() {
        let scene = scene_of(r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }"#);
        assert_eq!(scene.faces.len(), 2);
        assert!(scene.faces.iter().all(|f| f.layer == 0 && f.up_sign == 1.0 && f.normal.z > 0.99));
        assert_eq!(scene.edges.iter().filter(|e| e.kind == LineKind::FlatCrease).count(), 1);
        assert_eq!(scene.edges.iter().filter(|e| e.kind == LineKind::Border).count(), 6);
    }

    #[test]
    fn folded_flap_lies_on_the_layer_above_and_faces_down() {
        let scene = scene_of(HALF);
        let flap = scene.faces.iter().find(|f| f.normal.z < 0.0).expect("a face turned over");
        let base = scene.faces.iter().find(|f| f.normal.z > 0.0).expect("a face still up");
        assert_eq!((flap.layer, base.layer), (1, 0));
        assert_eq!(flap.up_sign, -1.0);
        let crease = scene.edges.iter().find(|e| e.kind == LineKind::FoldedCrease).expect("a folded crease");
        assert_eq!(crease.layers, [0, 1]);
    }

    #[test]
    fn upright_planes_agree_on_their_upper_side() {
        assert_eq!(upper_side(DVec3::new(0.0, -1.0, 0.0)), DVec3::Y);
        assert_eq!(upper_side(DVec3::new(0.0, 0.0, -1.0)), DVec3::Z);
        assert_eq!(upper_side(DVec3::new(-1.0, 0.0, 0.0)), DVec3::X);
    }
}
