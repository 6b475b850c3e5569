//! glTF 2.0 binary (`.glb`) out: the folding as a morph-target animation that plays in any glTF viewer.
//!
//! One mesh with two primitives, the paper's front and back (materials in the paper's colours, one-sided, so a
//! viewer shows each side's colour from its side), over the faces of the last step's mesh ([`Surface`]). Its base
//! shape is the flat sheet; **morph target k is the paper at the end of step k** (k from 1; positions and normals,
//! lifted to their layers by the paper's thickness as the renderer draws them), as a difference from the base, as
//! glTF stores targets. The one animation, `folding`, has a keyframe at 0 s (all weights 0: the flat sheet) and one
//! at k × [`STEP_SECONDS`] (weight k is 1, the others 0), interpolated linearly, so each step's folds play in turn.
//! Without the animation a viewer shows the mesh's default weights: the last step. A vertex made by a later step
//! lies on its face in earlier ones (as FOLD frames place it).
//!
//! Kamiori's world is z up; glTF's is y up: the node turns the model (x, y, z) to (x, z, −y), so the sheet lies on
//! the viewer's ground, front up. TEXCOORD_0 is the sheet point (u, 1 − v) (glTF's texture origin is the top left).

use glam::{DVec3, Vec3};
use serde_json::{Value, json};

use super::surface::Surface;
use crate::document::Document;
use crate::mesh::{positions_in, stacks_in};
use crate::paper::Color;

/// Seconds each step takes in the animation.
pub const STEP_SECONDS: f32 = 1.0;

/// The paper at the end of each step, on the faces of the last one's mesh: what the `.glb` holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Frames {
    /// The flat sheet (the base shape).
    pub flat: Surface,
    /// Per step (from the first): the paper at its end.
    pub steps: Vec<Surface>,
    /// The steps' titles (the morph targets' names).
    pub titles: Vec<String>,
}

impl Frames {
    /// The first `steps` steps of the document (all of them for `None`), each `thickness` apart as the document
    /// sets it.
    pub fn of(doc: &Document, steps: Option<usize>) -> Frames {
        let count = steps.unwrap_or(doc.steps().len()).min(doc.steps().len());
        let last = if count == 0 { std::borrow::Cow::Borrowed(doc.model()) } else { doc.model_after_step(count - 1) };
        let mesh = &last.mesh;
        let thickness = doc.thickness();
        let flat_positions: Vec<DVec3> = mesh.vertices().map(|(_, v)| v.sheet.extend(0.0)).collect();
        let flat = Surface::new(mesh, &flat_positions, &vec![0; mesh.face_count()], thickness);
        let steps = (0..count)
            .map(|s| {
                let then = doc.model_after_step(s);
                Surface::new(mesh, &positions_in(mesh, &then.mesh), &stacks_in(mesh, &then.mesh), thickness)
            })
            .collect();
        let titles = doc.steps()[..count].iter().map(|s| s.title.clone()).collect();
        Frames { flat, steps, titles }
    }
}

/// The frames as a `.glb`, in the paper's colours `front` and `back`.
pub fn to_glb(frames: &Frames, front: Color, back: Color) -> Vec<u8> {
    let mut bin = Bin::default();
    let base = &frames.flat;
    let positions = |s: &Surface| s.corners.iter().map(|c| c.position.as_vec3()).collect::<Vec<Vec3>>();
    let normals = |s: &Surface, sign: f32| s.corners.iter().map(|c| c.normal.as_vec3() * sign).collect::<Vec<Vec3>>();
    let base_positions = positions(base);
    let position = bin.vec3s(&base_positions, Some(ARRAY_BUFFER));
    let uv: Vec<[f32; 2]> = base.corners.iter().map(|c| [c.sheet.x as f32, 1.0 - c.sheet.y as f32]).collect();
    let texcoord = bin.vec2s(&uv);
    let front_indices: Vec<u32> = base.triangles.iter().flatten().copied().collect();
    let back_indices: Vec<u32> = base.back_triangles().flatten().collect();
    // Both sides move alike: their targets share the position differences.
    let moves: Vec<usize> = frames
        .steps
        .iter()
        .map(|step| {
            let d: Vec<Vec3> = positions(step).iter().zip(&base_positions).map(|(p, b)| *p - *b).collect();
            bin.vec3s(&d, Some(ARRAY_BUFFER))
        })
        .collect();
    let sides = [(1.0, front_indices), (-1.0, back_indices)];
    let mut primitives = Vec::new();
    for (material, (sign, indices)) in sides.into_iter().enumerate() {
        let base_normals = normals(base, sign);
        let normal = bin.vec3s(&base_normals, Some(ARRAY_BUFFER));
        let indices = bin.indices(&indices);
        let targets: Vec<Value> = frames
            .steps
            .iter()
            .zip(&moves)
            .map(|(step, &moved)| {
                let turned: Vec<Vec3> = normals(step, sign).iter().zip(&base_normals).map(|(n, b)| *n - *b).collect();
                json!({ "POSITION": moved, "NORMAL": bin.vec3s(&turned, Some(ARRAY_BUFFER)) })
            })
            .collect();
        let mut primitive = json!({
            "attributes": { "POSITION": position, "NORMAL": normal, "TEXCOORD_0": texcoord },
            "indices": indices,
            "material": material,
            "mode": TRIANGLES,
        });
        if !targets.is_empty() {
            primitive["targets"] = Value::Array(targets);
        }
        primitives.push(primitive);
    }
    let count = frames.steps.len();
    let mut mesh = json!({ "name": "paper", "primitives": primitives });
    let mut gltf = json!({
        "asset": { "version": "2.0", "generator": "kamiori" },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        // z up (Kamiori) to y up (glTF): a quarter turn about x.
        "nodes": [{ "mesh": 0, "name": "paper", "rotation": [-std::f32::consts::FRAC_1_SQRT_2, 0.0, 0.0, std::f32::consts::FRAC_1_SQRT_2] }],
        "materials": [material("front", front), material("back", back)],
    });
    if count > 0 {
        let mut weights = vec![0.0f32; count];
        weights[count - 1] = 1.0;
        mesh["weights"] = json!(weights);
        mesh["extras"] = json!({ "targetNames": frames.titles });
        let times: Vec<f32> = (0..=count).map(|k| k as f32 * STEP_SECONDS).collect();
        let keyed: Vec<f32> =
            (0..=count).flat_map(|k| (1..=count).map(move |t| if t == k { 1.0 } else { 0.0 })).collect();
        let input = bin.scalars(&times);
        let output = bin.scalars(&keyed);
        gltf["animations"] = json!([{
            "name": "folding",
            "samplers": [{ "input": input, "output": output, "interpolation": "LINEAR" }],
            "channels": [{ "sampler": 0, "target": { "node": 0, "path": "weights" } }],
        }]);
    }
    gltf["meshes"] = json!([mesh]);
    gltf["accessors"] = Value::Array(bin.accessors);
    gltf["bufferViews"] = Value::Array(bin.views);
    gltf["buffers"] = json!([{ "byteLength": bin.bytes.len() }]);
    glb_container(&gltf.to_string(), bin.bytes)
}

const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const TRIANGLES: u32 = 4;
const GLB_MAGIC: u32 = 0x4654_6C67;
const GLB_VERSION: u32 = 2;
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// The binary chunk being filled, with its buffer views and accessors.
#[derive(Default)]
struct Bin {
    bytes: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Bin {
    fn view(&mut self, floats_or_ints: impl IntoIterator<Item = [u8; 4]>, target: Option<u32>) -> usize {
        let offset = self.bytes.len();
        self.bytes.extend(floats_or_ints.into_iter().flatten());
        let mut view = json!({ "buffer": 0, "byteOffset": offset, "byteLength": self.bytes.len() - offset });
        if let Some(t) = target {
            view["target"] = json!(t);
        }
        self.views.push(view);
        self.views.len() - 1
    }
    fn accessor(&mut self, accessor: Value) -> usize {
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }
    fn vec3s(&mut self, data: &[Vec3], target: Option<u32>) -> usize {
        let view = self.view(data.iter().flat_map(|p| p.to_array()).map(f32::to_le_bytes), target);
        let (lo, hi) = data.iter().fold((Vec3::MAX, Vec3::MIN), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let (lo, hi) = if data.is_empty() { (Vec3::ZERO, Vec3::ZERO) } else { (lo, hi) };
        self.accessor(json!({ "bufferView": view, "componentType": FLOAT, "count": data.len(), "type": "VEC3",
            "min": lo.to_array(), "max": hi.to_array() }))
    }
    fn vec2s(&mut self, data: &[[f32; 2]]) -> usize {
        let view = self.view(data.iter().flatten().map(|x| x.to_le_bytes()), Some(ARRAY_BUFFER));
        self.accessor(json!({ "bufferView": view, "componentType": FLOAT, "count": data.len(), "type": "VEC2" }))
    }
    fn scalars(&mut self, data: &[f32]) -> usize {
        let view = self.view(data.iter().map(|x| x.to_le_bytes()), None);
        let lo = data.iter().copied().fold(f32::MAX, f32::min);
        let hi = data.iter().copied().fold(f32::MIN, f32::max);
        self.accessor(json!({ "bufferView": view, "componentType": FLOAT, "count": data.len(), "type": "SCALAR",
            "min": [lo], "max": [hi] }))
    }
    fn indices(&mut self, data: &[u32]) -> usize {
        let view = self.view(data.iter().map(|i| i.to_le_bytes()), Some(ELEMENT_ARRAY_BUFFER));
        self.accessor(
            json!({ "bufferView": view, "componentType": UNSIGNED_INT, "count": data.len(), "type": "SCALAR" }),
        )
    }
}

fn material(name: &str, color: Color) -> Value {
    let [r, g, b] = color.0.map(|c| srgb_to_linear(f32::from(c) / 255.0));
    json!({ "name": name, "doubleSided": false,
        "pbrMetallicRoughness": { "baseColorFactor": [r, g, b, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.9 } })
}

/// glTF colour factors are linear; the paper's colours are sRGB.
fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// The GLB container: a 12-byte header, the JSON chunk (padded with spaces) and the binary chunk (padded with
/// zeros), each to a multiple of 4 bytes.
fn glb_container(json: &str, mut bin: Vec<u8>) -> Vec<u8> {
    let mut json = json.as_bytes().to_vec();
    json.resize(json.len().next_multiple_of(4), b' ');
    bin.resize(bin.len().next_multiple_of(4), 0);
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    for word in [GLB_MAGIC, GLB_VERSION, total as u32, json.len() as u32, CHUNK_JSON] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    out.extend_from_slice(&json);
    for word in [bin.len() as u32, CHUNK_BIN] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    out.extend_from_slice(&bin);
    out
}
