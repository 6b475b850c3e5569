//! What the renderer draws, as plain data: the faces and edges of a model in f32 world space, with layer ranks.
//!
//! ## Layers and thickness
//! The core's mesh has zero thickness, so a folded flap lies exactly on the paper under it. Each face's **layer**
//! is the core's ([`kamiori_core::layers::stacking`]): how many layers lie under it where it lies, along its
//! plane's upper side (0 = on nothing). The scene lifts every face by `layer * thickness` along that side (the
//! document's paper thickness, [`kamiori_core::layers::Stacking::offsets`]), so a stack shows its layers apart,
//! and joins the two copies of a folded crease whose faces lie on different layers with a **bend**: the strip of
//! paper that wraps round the fold, showing the colour of the fold's outside. On top of that the shader nudges a
//! face's depth toward the camera by `layer * layer_gap` when the camera sees the plane's upper side and away
//! from it when it sees the underside, so layers never z-fight even at zero thickness; only the depth moves.

use glam::{DVec2, DVec3, Vec3};
use kamiori_core::{Assignment, Color, EdgeFold, EdgeKind, FaceId, Mesh, Model, PaperSpec, edge_folds, layers};

/// Depth gap between adjacent layers of one plane, in sheet sizes. Large enough for a 32-bit depth buffer to
/// resolve at any framing the camera allows; small against any real separation of the paper.
pub const LAYER_GAP: f64 = 2e-4;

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

/// The strip of paper round a folded crease whose two faces lie on different layers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneBend {
    /// Corners in world space, counter-clockwise seen from the paper's front side of the strip.
    pub corners: [Vec3; 4],
    /// Unit normal of that front side.
    pub normal: Vec3,
}

/// A model ready to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub faces: Vec<SceneFace>,
    pub edges: Vec<SceneEdge>,
    pub bends: Vec<SceneBend>,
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

impl Scene {
    /// Takes the model's faces, edges, assignments and layers, and the paper's colours; stacked faces lie
    /// `thickness` (sheet units, the document's setting) apart.
    pub fn from_model(model: &Model, paper: &PaperSpec, thickness: f64) -> Scene {
        let mesh = &model.mesh;
        let (sheet_min, sheet_max) = bounds2(mesh.outline());
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let positions = mesh.world_positions();
        let stacking = layers::stacking(mesh, &positions, &stacks);
        let thickness = if thickness.is_finite() { thickness.max(0.0) } else { 0.0 };
        let offsets = stacking.offsets(thickness);
        let faces = mesh
            .faces()
            .map(|(id, face)| {
                let normal = mesh.face_normal(id);
                let up = stacking.up[id.index()];
                let up_sign = if up == DVec3::ZERO || up.dot(normal) >= 0.0 { 1.0 } else { -1.0 };
                let lift = offsets[id.index()];
                SceneFace {
                    id,
                    corners: face.vertices.iter().map(|v| (mesh.vertex(*v).world + lift).as_vec3()).collect(),
                    normal: normal.as_vec3(),
                    up_sign,
                    stack: face.stack,
                    layer: stacking.layer[id.index()],
                }
            })
            .collect();
        let folds = edge_folds(mesh, &positions, &stacks, None);
        let (edges, bends) = scene_edges(mesh, &folds, &stacking, &offsets);
        Scene {
            faces,
            edges,
            bends,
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

/// The border and crease edges with their kinds, each drawn where its face lies (a crease between faces on
/// different layers twice, once per face, with a bend between); facet edges (splits of a non-convex sheet) are
/// not drawn.
fn scene_edges(
    mesh: &Mesh,
    folds: &[EdgeFold],
    stacking: &layers::Stacking,
    offsets: &[DVec3],
) -> (Vec<SceneEdge>, Vec<SceneBend>) {
    let sides = mesh.edge_faces();
    let (mut edges, mut bends) = (Vec::new(), Vec::new());
    for (id, edge) in mesh.edges() {
        let kind = match (edge.kind, folds[id.index()].assignment) {
            (EdgeKind::Facet, _) => continue,
            (EdgeKind::Border, _) => LineKind::Border,
            (EdgeKind::Crease, Assignment::Mountain | Assignment::Valley) => LineKind::FoldedCrease,
            (EdgeKind::Crease, _) => LineKind::FlatCrease,
        };
        let ends = edge.ends.map(|v| mesh.vertex(v).world);
        let beside: Vec<usize> =
            [sides[id.index()].left, sides[id.index()].right].into_iter().flatten().map(FaceId::index).collect();
        let up = beside.iter().map(|&f| stacking.up[f]).find(|u| *u != DVec3::ZERO).unwrap_or(DVec3::Z);
        let at = |lift: DVec3, layers: [u32; 2]| SceneEdge {
            ends: ends.map(|p| (p + lift).as_vec3()),
            kind,
            up: up.as_vec3(),
            layers,
        };
        match beside[..] {
            [l, r] if offsets[l] != offsets[r] => {
                edges.push(at(offsets[l], [stacking.layer[l]; 2]));
                edges.push(at(offsets[r], [stacking.layer[r]; 2]));
                bends.extend(bend(mesh, ends, [l, r], offsets));
            }
            _ => {
                let ranks = beside.iter().map(|&f| stacking.layer[f]);
                let layers = [ranks.clone().min().unwrap_or(0), ranks.max().unwrap_or(0)];
                edges.push(at(beside.first().map_or(DVec3::ZERO, |&f| offsets[f]), layers));
            }
        }
    }
    (edges, bends)
}

/// Facets of a bend: a half cylinder round the crease.
const BEND_SEGMENTS: usize = 8;

/// The paper round a crease `ends` between faces `l` and `r` lying on different layers: a half cylinder joining
/// the two lifted copies of the crease and bulging outward by half their distance, so the edges of inner layers
/// that end at the crease stay inside it. Paper wraps round a fold with the side that faces the other face
/// inside, so the outside shows the other side. Nothing when the copies coincide.
fn bend(mesh: &Mesh, ends: [DVec3; 2], [l, r]: [usize; 2], offsets: &[DVec3]) -> Vec<SceneBend> {
    let [a, b] = ends;
    let along = (b - a).normalize_or_zero();
    let (from, to) = (offsets[l], offsets[r]);
    let radius = (to - from).length() / 2.0;
    let across = along.cross(to - from).normalize_or_zero();
    if across == DVec3::ZERO || radius == 0.0 {
        return Vec::new();
    }
    let centroid = |f: usize| {
        let vs = &mesh.face(FaceId::from_index(f)).vertices;
        vs.iter().map(|v| mesh.vertex(*v).world).sum::<DVec3>() / vs.len() as f64
    };
    // Outward: away from the faces, which lie on the crease's inner side.
    let outward = if across.dot(centroid(l) - a) > 0.0 { -across } else { across };
    // Lifted, so that of two faces lying flat on each other the upper one is on the lower one's upper side.
    let inward = centroid(r) + offsets[r] - (a + offsets[l]);
    let front_inside = mesh.face_normal(FaceId::from_index(l)).dot(inward) > 0.0;
    let centre = (from + to) / 2.0;
    let start = (from - centre) / radius;
    let radial = |phi: f64| start * phi.cos() + outward * phi.sin();
    let step = std::f64::consts::PI / BEND_SEGMENTS as f64;
    (0..BEND_SEGMENTS)
        .map(|i| {
            let (p0, p1) = (centre + radial(i as f64 * step) * radius, centre + radial((i + 1) as f64 * step) * radius);
            let out = radial((i as f64 + 0.5) * step);
            let normal = if front_inside { -out } else { out };
            let quad = [a + p0, b + p0, b + p1, a + p1];
            let ccw = (quad[1] - quad[0]).cross(quad[2] - quad[0]).dot(normal) > 0.0;
            let corners = if ccw { quad } else { [quad[3], quad[2], quad[1], quad[0]] };
            SceneBend { corners: corners.map(|p| p.as_vec3()), normal: normal.as_vec3() }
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
        Scene::from_model(doc.model(), doc.paper(), doc.thickness())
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
        let creases: Vec<_> = scene.edges.iter().filter(|e| e.kind == LineKind::FoldedCrease).collect();
        assert_eq!(creases.iter().map(|e| e.layers).collect::<Vec<_>>(), [[0, 0], [1, 1]]);
    }

    #[test]
    fn stacked_layers_lie_a_thickness_apart_with_a_bend_round_each_fold() {
        // Letter fold: top third down, then bottom third up over it.
        let scene = scene_of(
            r#"{ "op": "crease", "from": [0, 0.6667], "to": [1, 0.6667] },
               { "op": "crease", "from": [0, 0.3333], "to": [1, 0.3333] },
               { "op": "fold", "at": [0.5, 0.9], "angle": 180, "axis": [[0, 0.6667], [1, 0.6667]] },
               { "op": "fold", "at": [0.5, 0.1], "angle": 180, "axis": [[0, 0.3333], [1, 0.3333]] }"#,
        );
        let t = 0.001;
        let mut heights: Vec<(u32, f32)> =
            scene.faces.iter().map(|f| (f.layer, f.corners.iter().map(|c| c.z).sum::<f32>() / 4.0)).collect();
        heights.sort_by_key(|h| h.0);
        assert_eq!(heights.iter().map(|h| h.0).collect::<Vec<_>>(), [0, 1, 2]);
        for (layer, z) in heights {
            assert!((z - layer as f32 * t).abs() < 1e-6, "layer {layer} at z {z}");
        }
        assert_eq!(scene.bends.len(), 2 * BEND_SEGMENTS);
        for round in scene.bends.chunks(BEND_SEGMENTS) {
            let zs: Vec<f32> = round.iter().flat_map(|b| b.corners.iter().map(|c| c.z)).collect();
            let span = zs.iter().cloned().fold(f32::MIN, f32::max) - zs.iter().cloned().fold(f32::MAX, f32::min);
            assert!((span - t).abs() < 1e-6 || (span - 2.0 * t).abs() < 1e-6, "bend spans {span}");
            // Half a cylinder: it bulges out of the crease by half the span, and no further.
            let ys: Vec<f32> = round.iter().flat_map(|b| b.corners.iter().map(|c| c.y)).collect();
            let bulge = ys.iter().cloned().fold(f32::MIN, f32::max) - ys.iter().cloned().fold(f32::MAX, f32::min);
            assert!((bulge - span / 2.0).abs() < 1e-6, "bulge {bulge} for span {span}");
        }
        let folded = scene.edges.iter().filter(|e| e.kind == LineKind::FoldedCrease).count();
        assert_eq!(folded, 4, "each folded crease drawn on both of its layers");
    }

    #[test]
    fn a_valley_fold_shows_the_back_round_its_bend_and_a_mountain_the_front() {
        // Valley: the flap comes over the front, so the front is inside; the strip's front normal points in.
        let valley = scene_of(HALF);
        // The middle facet faces straight out of the crease at y = 0.5 (+y, away from the halves below it).
        let middle = |scene: &Scene| scene.bends[BEND_SEGMENTS / 2];
        let bend = middle(&valley);
        assert!(bend.corners.iter().all(|c| c.y >= 0.5 - 1e-6), "bulges outward: {:?}", bend.corners);
        assert!(bend.normal.y < -0.9, "valley: front inside, normal {:?}", bend.normal);
        let mountain = scene_of(
            r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
               { "op": "fold", "at": [0.5, 0.9], "angle": -180 }"#,
        );
        assert!(middle(&mountain).normal.y > 0.9, "mountain: front outside");
    }

    #[test]
    fn zero_thickness_keeps_layers_together_without_bends() {
        let script = Script::parse(&format!(
            r#"{{ "format": "kamiori-script", "version": 1, "paper": {{}}, "steps": [ {{ "title": "t", "ops": [{HALF}] }} ] }}"#
        ))
        .expect("script parses");
        let doc = Document::from_script(&script).expect("script replays");
        let scene = Scene::from_model(doc.model(), doc.paper(), 0.0);
        assert!(scene.bends.is_empty());
        assert!(scene.faces.iter().all(|f| f.corners.iter().all(|c| c.z.abs() < 1e-7)));
        assert_eq!(scene.edges.iter().filter(|e| e.kind == LineKind::FoldedCrease).count(), 1);
    }
}
