//! The 3D exports read back by independent readers (tobj for OBJ, stl_io for STL, the gltf crate for `.glb`) with
//! the vertex counts and positions of the model as the renderer lifts it; and OBJ meshes imported as crease
//! patterns.

mod common;

use std::collections::BTreeSet;

use glam::{DVec3, Vec3};
use kamiori_core::{
    Assignment, Document, EdgeKind, Frames, ImportError, PlannedFold, Script, Surface, import_obj, read_document,
    to_glb, to_obj, to_stl,
};

/// The crane sample (bird base narrowed, neck and tail reverse folded), with its thickness set to `thickness`
/// (`None`: the document's default).
fn crane(thickness: Option<f64>) -> Document {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/crane-neck-and-tail.json");
    let mut value: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("crane reads")).expect("crane is JSON");
    if let Some(t) = thickness {
        value["thickness"] = serde_json::json!(t);
    }
    let script = Script::parse(&value.to_string()).expect("crane parses");
    Document::from_script(&script).expect("crane replays")
}

/// Every face corner of the model lifted to its layer (the renderer's formula: world + layer offset), as f32.
fn lifted_corners(doc: &Document) -> Vec<Vec3> {
    let mesh = &doc.model().mesh;
    let offsets = doc.layer_offsets();
    mesh.faces()
        .flat_map(|(id, face)| {
            let lift = offsets[id.index()];
            face.vertices.iter().map(move |v| (mesh.vertex(*v).world + lift).as_vec3()).collect::<Vec<_>>()
        })
        .collect()
}

fn key(p: Vec3) -> [i64; 3] {
    // Rounded to 1e-6 sheet sizes: f32 positions written as text and read back agree far closer than that.
    p.to_array().map(|x| (f64::from(x) * 1e6).round() as i64)
}

/// How many (mesh vertex, lifted place) pairs the model's faces have.
fn drawn_vertices(doc: &Document) -> usize {
    let mesh = &doc.model().mesh;
    let corners = mesh.faces().flat_map(|(_, f)| f.vertices.clone());
    corners.zip(lifted_corners(doc)).map(|(v, p)| (v.index(), key(p))).collect::<BTreeSet<_>>().len()
}

fn triangles_per_side(doc: &Document) -> usize {
    doc.model().mesh.faces().map(|(_, f)| f.vertices.len() - 2).sum()
}

#[test]
fn obj_reads_back_with_tobj_with_the_lifted_positions_two_materials_and_sheet_uvs() {
    let doc = crane(None);
    assert!(doc.thickness() > 0.0);
    let files = to_obj(&Surface::of_model(doc.model(), doc.thickness()), doc.paper(), "crane.mtl");
    let mtl = files.mtl.clone();
    let (models, materials) = tobj::load_obj_buf(&mut files.obj.as_bytes(), &tobj::LoadOptions::default(), |p| {
        assert_eq!(p.to_str(), Some("crane.mtl"));
        tobj::load_mtl_buf(&mut mtl.as_bytes())
    })
    .expect("tobj reads our OBJ");
    let materials = materials.expect("tobj reads our MTL");
    let names: Vec<&str> = materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["front", "back"]);
    let kd = materials[0].diffuse.expect("front has a colour");
    let front = doc.paper().front.0.map(|c| f32::from(c) / 255.0);
    assert!(kd.iter().zip(front).all(|(a, b)| (a - b).abs() < 1e-3), "front Kd {kd:?} vs {front:?}");
    assert_eq!(models.len(), 2, "one mesh per side");
    let expected: Vec<Vec3> = lifted_corners(&doc);
    let distinct: BTreeSet<[i64; 3]> = expected.iter().map(|&p| key(p)).collect();
    for (side, model) in models.iter().enumerate() {
        let mesh = &model.mesh;
        assert_eq!(mesh.material_id, Some(side));
        let positions: Vec<Vec3> = mesh.positions.chunks(3).map(|p| Vec3::new(p[0], p[1], p[2])).collect();
        let read: BTreeSet<[i64; 3]> = positions.iter().map(|&p| key(p)).collect();
        assert_eq!(read, distinct, "side {side}: the positions are the model's, lifted to their layers");
        // A vertex of the mesh drawn at one place is one `v` (two vertices of the paper may meet at one place).
        assert_eq!(positions.len(), drawn_vertices(&doc), "side {side}: one `v` per vertex and place");
        assert_eq!(mesh.indices.len(), 3 * triangles_per_side(&doc), "side {side}: every face fanned");
        let uvs: BTreeSet<[i64; 2]> =
            mesh.texcoords.chunks(2).map(|t| [t[0], t[1]].map(|x| (f64::from(x) * 1e6).round() as i64)).collect();
        let sheet: BTreeSet<[i64; 2]> =
            doc.model().mesh.vertices().map(|(_, v)| v.sheet.to_array().map(|x| (x * 1e6).round() as i64)).collect();
        assert_eq!(uvs, sheet, "UVs are the sheet points");
    }
    // The back is the front wound the other way: the same corners, each normal turned round.
    let (f, b) = (&models[0].mesh, &models[1].mesh);
    let normal = |m: &tobj::Mesh, i: usize| {
        let n = m.normal_indices[i] as usize * 3;
        Vec3::new(m.normals[n], m.normals[n + 1], m.normals[n + 2])
    };
    assert!((normal(f, 0) + normal(b, 0)).length() < 1e-6);
}

#[test]
fn stl_reads_back_with_stl_io_with_both_sides_at_the_lifted_positions() {
    let doc = crane(None);
    let bytes = to_stl(&Surface::of_model(doc.model(), doc.thickness()));
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(&bytes)).expect("stl_io reads our STL");
    assert_eq!(mesh.faces.len(), 2 * triangles_per_side(&doc), "front and back triangles");
    let expected: BTreeSet<[i64; 3]> = lifted_corners(&doc).into_iter().map(key).collect();
    let read: BTreeSet<[i64; 3]> = mesh.vertices.iter().map(|v| key(Vec3::new(v[0], v[1], v[2]))).collect();
    assert_eq!(read, expected);
    assert_eq!(mesh.vertices.len(), expected.len(), "stl_io's welded vertices are the distinct lifted corners");
    // Every triangle's normal agrees with its winding.
    for face in &mesh.faces {
        let [a, b, c] = face.vertices.map(|i| Vec3::from(<[f32; 3]>::from(mesh.vertices[i])));
        let n = Vec3::from(<[f32; 3]>::from(face.normal));
        assert!((b - a).cross(c - a).normalize().dot(n) > 0.999, "normal {n:?} against its winding");
    }
}

/// The `.glb` of a document, parsed by the gltf crate, with its binary chunk.
fn parse_glb(bytes: &[u8]) -> (gltf::Document, Vec<u8>) {
    let glb = gltf::Gltf::from_slice(bytes).expect("the gltf crate reads our .glb (and validates it)");
    let blob = glb.blob.clone().expect("a binary chunk");
    (glb.document, blob)
}

#[test]
fn glb_has_one_morph_target_and_keyframe_per_step_with_each_steps_positions() {
    // (Nearly) zero thickness: every vertex of a step sits where that step's model has it.
    let doc = crane(Some(1e-9));
    let steps = doc.steps().len();
    assert!(steps >= 5);
    let bytes = to_glb(&Frames::of(&doc, None), doc.paper().front, doc.paper().back);
    let (gltf, blob) = parse_glb(&bytes);
    let mesh = &doc.model().mesh;
    let corners: Vec<_> = mesh.faces().flat_map(|(_, f)| f.vertices.clone()).collect();
    let primitives: Vec<_> = gltf.meshes().next().expect("a mesh").primitives().collect();
    assert_eq!(primitives.len(), 2, "front and back");
    for primitive in &primitives {
        let reader = primitive.reader(|_| Some(&blob));
        let base: Vec<Vec3> = reader.read_positions().expect("positions").map(Vec3::from).collect();
        assert_eq!(base.len(), corners.len(), "one vertex per face corner");
        for (p, v) in base.iter().zip(&corners) {
            assert!((*p - mesh.vertex(*v).sheet.extend(0.0).as_vec3()).length() < 1e-6, "the base is the flat sheet");
        }
        let targets: Vec<Vec<Vec3>> = reader
            .read_morph_targets()
            .map(|(positions, _, _)| positions.expect("a target moves positions").map(Vec3::from).collect())
            .collect();
        assert_eq!(targets.len(), steps, "one morph target per step");
        for (s, moved) in targets.iter().enumerate() {
            let then = doc.model_after_step(s);
            let mut checked = 0;
            for ((b, d), v) in base.iter().zip(moved).zip(&corners) {
                // Vertices made in a later step lie on their face; those there at step s are where it put them.
                if v.index() < then.mesh.vertex_count() {
                    let want = then.mesh.vertex(*v).world.as_vec3();
                    assert!((*b + *d - want).length() < 1e-5, "step {}: {:?} vs {want:?}", s + 1, *b + *d);
                    checked += 1;
                }
            }
            assert!(checked > 0);
        }
    }
    let animation = gltf.animations().next().expect("an animation");
    let channel = animation.channels().next().expect("a channel");
    assert_eq!(channel.target().property(), gltf::animation::Property::MorphTargetWeights);
    let reader = channel.reader(|_| Some(&blob));
    let times: Vec<f32> = reader.read_inputs().expect("times").collect();
    assert_eq!(times, (0..=steps).map(|k| k as f32).collect::<Vec<_>>(), "a keyframe per step, one second each");
    let Some(gltf::animation::util::ReadOutputs::MorphTargetWeights(weights)) = reader.read_outputs() else {
        panic!("the channel animates weights")
    };
    let weights: Vec<f32> = weights.into_f32().collect();
    assert_eq!(weights.len(), (steps + 1) * steps);
    for (k, key) in weights.chunks(steps).enumerate() {
        let want: Vec<f32> = (1..=steps).map(|t| if t == k { 1.0 } else { 0.0 }).collect();
        assert_eq!(key, want, "keyframe {k} shows step {k} alone");
    }
}

#[test]
fn glb_last_target_is_the_model_lifted_by_its_thickness_as_the_renderer_draws_it() {
    let doc = crane(None);
    let bytes = to_glb(&Frames::of(&doc, None), doc.paper().front, doc.paper().back);
    let (gltf, blob) = parse_glb(&bytes);
    let primitive = gltf.meshes().next().expect("mesh").primitives().next().expect("front");
    let reader = primitive.reader(|_| Some(&blob));
    let base: Vec<Vec3> = reader.read_positions().expect("positions").map(Vec3::from).collect();
    let last: Vec<Vec3> =
        reader.read_morph_targets().last().and_then(|t| t.0).expect("targets").map(Vec3::from).collect();
    let want = lifted_corners(&doc);
    assert_eq!(base.len(), want.len());
    let lifted = want
        .iter()
        .zip(doc.model().mesh.faces().flat_map(|(_, f)| f.vertices.clone()))
        .any(|(w, v)| (f64::from(w.z) - doc.model().mesh.vertex(v).world.z).abs() > 0.5 * doc.thickness());
    assert!(lifted, "some layer lies a thickness up");
    for ((b, d), w) in base.iter().zip(&last).zip(&want) {
        assert!((*b + *d - *w).length() < 1e-5, "{:?} vs {w:?}", *b + *d);
    }
    // --step 2: two targets, on the second step's mesh.
    let two = to_glb(&Frames::of(&doc, Some(2)), doc.paper().front, doc.paper().back);
    let (gltf, _) = parse_glb(&two);
    let primitive = gltf.meshes().next().expect("mesh").primitives().next().expect("front");
    assert_eq!(primitive.morph_targets().count(), 2);
}

/// A unit square in two triangulated halves (y < 0.5 and y > 0.5), the top half turned about y = 0.5 by
/// `degrees` toward the front (valley) or behind (negative: mountain); with or without texture coordinates.
fn folded_square_obj(degrees: f64, with_uv: bool) -> String {
    let (s, c) = degrees.to_radians().sin_cos();
    let top = |x: f64| DVec3::new(x, 0.5 + 0.5 * c, 0.5 * s);
    let v = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 0.5, 0.0), DVec3::new(0.0, 0.5, 0.0), top(1.0), top(0.0)];
    let uv = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.0, 0.5], [1.0, 1.0], [0.0, 1.0]];
    let mut text = String::from("# a folded square\n");
    for p in v {
        text += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    if with_uv {
        for [a, b] in uv {
            text += &format!("vt {a} {b}\n");
        }
    }
    for f in [[1, 2, 3], [1, 3, 4], [4, 3, 5], [4, 5, 6]] {
        let corner = |i: usize| if with_uv { format!("{i}/{i}") } else { i.to_string() };
        text += &format!("f {} {} {}\n", corner(f[0]), corner(f[1]), corner(f[2]));
    }
    text
}

#[test]
fn a_triangulated_folded_square_imports_as_two_faces_and_one_crease_with_its_fold() {
    for (degrees, assignment, planned_as) in
        [(90.0, Assignment::Valley, PlannedFold::Valley), (-60.0, Assignment::Mountain, PlannedFold::Mountain)]
    {
        for with_uv in [true, false] {
            let text = folded_square_obj(degrees, with_uv);
            let import = import_obj(&text).unwrap_or_else(|e| panic!("{degrees}° imports: {e}"));
            assert_eq!(import.creases.len(), 1, "{degrees}°, uv {with_uv}: the diagonals merged, one crease");
            let crease = import.creases[0];
            assert_eq!(crease.assignment, assignment);
            assert!((crease.angle_deg - degrees).abs() < 1e-3, "angle {} for {degrees}", crease.angle_deg);
            let ends = [crease.from, crease.to].map(|p| p.to_array().map(|x| (x * 1e6).round() / 1e6));
            assert!(ends.iter().all(|p| p[1] == 0.5 || with_uv.eq(&false)), "along y = 0.5: {ends:?}");
            let doc = read_document(&text).expect("opens as a document");
            let mesh = &doc.model().mesh;
            assert_eq!(mesh.face_count(), 2, "coplanar triangles merged into faces");
            let creases: Vec<_> = mesh.edges().filter(|(_, e)| e.kind == EdgeKind::Crease).collect();
            assert_eq!(creases.len(), 1);
            let planned = doc.paper().creases.as_ref().expect("planned creases");
            assert_eq!(planned.len(), 1);
            assert_eq!(planned[0].assignment, planned_as);
        }
    }
}

#[test]
fn our_own_obj_export_imports_back_as_its_crease_pattern() {
    let doc = common::replay(
        r#"{ "format": "kamiori-script", "version": 1, "paper": {}, "steps": [ { "title": "half", "ops": [
            { "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
            { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#,
    );
    let files = to_obj(&Surface::of_model(doc.model(), doc.thickness()), doc.paper(), "half.mtl");
    let import = import_obj(&files.obj).expect("our OBJ imports");
    assert_eq!(import.creases.len(), 1);
    // Folded flat, the flap lifted a thickness onto the front: a valley by 180°.
    assert_eq!(import.creases[0].assignment, Assignment::Valley);
    assert!((import.creases[0].angle_deg - 180.0).abs() < 1e-6);
    assert!(import.imported.notes.iter().any(|n| n.contains("back side")), "{:?}", import.imported.notes);
}

#[test]
fn bad_obj_is_refused_with_one_line() {
    let cases = [
        ("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n", "does not read as OBJ"),
        ("v 0 0\nf 1 1 1\n", "does not read as OBJ"),
        ("# nothing\nv 0 0 0\n", "no faces"),
        ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no area"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", "share one edge"),
    ];
    for (text, want) in cases {
        let err = match read_document(text) {
            Ok(_) => panic!("{text:?} opened"),
            Err(e) => e.to_string(),
        };
        assert!(err.contains(want), "{text:?}: {err}");
        assert!(!err.contains('\n'), "one line: {err}");
        assert!(matches!(import_obj(text), Err(ImportError::Obj(_) | ImportError::NoArea)), "{text:?}");
    }
}
