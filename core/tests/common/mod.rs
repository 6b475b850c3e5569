//! Helpers shared by the core's integration tests.
#![allow(dead_code)]

use glam::{DVec2, DVec3};
use kamiori_core::{Document, EdgeKind, Mesh, Op, PaperSpec, Script, to_fold};

/// Replays a script given as JSON text, panicking with the error if it fails.
pub fn replay(json: &str) -> Document {
    let script = Script::parse(json).unwrap_or_else(|e| panic!("script does not parse: {e}"));
    Document::from_script(&script).unwrap_or_else(|e| panic!("script does not replay: {e}"))
}

/// A unit square document with these ops applied, one step each.
pub fn square_with(ops: &[Op]) -> Document {
    let mut doc = Document::new(PaperSpec::default()).expect("unit square");
    for (i, op) in ops.iter().enumerate() {
        doc.begin_step(&format!("step {}", i + 1));
        doc.apply(op.clone()).unwrap_or_else(|e| panic!("op {} ({}) failed: {e}", i + 1, op.name()));
    }
    doc
}

pub fn crease(from: [f64; 2], to: [f64; 2]) -> Op {
    Op::crease(from, to, kamiori_core::Layers::All)
}

pub fn fold(at: [f64; 2], angle: f64) -> Op {
    Op::Fold { at, angle, axis: None, layers: kamiori_core::Layers::Top, unfold: false }
}

/// World position of the vertex at a sheet point.
pub fn world_at(doc: &Document, sheet: [f64; 2]) -> DVec3 {
    let p = DVec2::from(sheet);
    doc.model()
        .mesh
        .vertices()
        .find(|(_, v)| (v.sheet - p).length() < 1e-9)
        .map(|(_, v)| v.world)
        .unwrap_or_else(|| panic!("no vertex at sheet {sheet:?}"))
}

/// The largest difference between an edge's (or face diagonal's) 3D length and its sheet length.
pub fn isometry_error(mesh: &Mesh) -> f64 {
    mesh.rigidity_error()
}

/// The largest distance of a face's vertex from the face's plane.
pub fn planarity_error(mesh: &Mesh) -> f64 {
    let mut worst = 0.0f64;
    for (f, face) in mesh.faces() {
        let n = mesh.face_normal(f);
        let p0 = mesh.vertex(face.vertices[0]).world;
        for v in &face.vertices {
            worst = worst.max((mesh.vertex(*v).world - p0).dot(n).abs());
        }
    }
    worst
}

/// Assignment letters of the final crease pattern, per edge.
pub fn assignments(doc: &Document) -> Vec<char> {
    let fold = to_fold(doc);
    fold["edges_assignment"]
        .as_array()
        .expect("assignments")
        .iter()
        .map(|a| a.as_str().and_then(|s| s.chars().next()).expect("letter"))
        .collect()
}

/// Count of each crease assignment among crease edges (M, V, F).
pub fn crease_counts(doc: &Document) -> (usize, usize, usize) {
    let letters = assignments(doc);
    let mesh = &doc.model().mesh;
    let creases: Vec<char> =
        mesh.edges().filter(|(_, e)| e.kind == EdgeKind::Crease).map(|(id, _)| letters[id.index()]).collect();
    let count = |c| creases.iter().filter(|&&x| x == c).count();
    (count('M'), count('V'), count('F'))
}

/// Checks Maekawa (|M - V| = 2) and Kawasaki (alternate sector angles sum to 180°) at every interior vertex of a
/// flat-folded crease pattern that has folded creases around it. Returns the number of vertices checked.
pub fn check_flat_foldability(doc: &Document) -> usize {
    let letters = assignments(doc);
    let mesh = &doc.model().mesh;
    let mut checked = 0;
    for (vid, vertex) in mesh.vertices() {
        let around: Vec<(f64, char)> = mesh
            .edges()
            .filter(|(_, e)| e.ends.contains(&vid))
            .map(|(id, e)| {
                let other = if e.ends[0] == vid { e.ends[1] } else { e.ends[0] };
                let d = mesh.vertex(other).sheet - vertex.sheet;
                (d.y.atan2(d.x), letters[id.index()])
            })
            .collect();
        if around.iter().any(|(_, c)| *c == 'B') || !around.iter().any(|(_, c)| *c == 'M' || *c == 'V') {
            continue;
        }
        let folded: Vec<(f64, char)> = {
            let mut f: Vec<_> = around.into_iter().filter(|(_, c)| *c == 'M' || *c == 'V').collect();
            f.sort_by(|a, b| a.0.total_cmp(&b.0));
            f
        };
        let m = folded.iter().filter(|(_, c)| *c == 'M').count() as i64;
        let v = folded.len() as i64 - m;
        assert_eq!((m - v).abs(), 2, "Maekawa fails at sheet {:?}: {m} M, {v} V", vertex.sheet);
        let n = folded.len();
        let sectors: Vec<f64> = (0..n)
            .map(|i| {
                let next = if i + 1 < n { folded[i + 1].0 } else { folded[0].0 + std::f64::consts::TAU };
                next - folded[i].0
            })
            .collect();
        let alternate: f64 = sectors.iter().step_by(2).sum();
        assert!(
            (alternate.to_degrees() - 180.0).abs() < 1e-6,
            "Kawasaki fails at sheet {:?}: {sectors:?}",
            vertex.sheet
        );
        checked += 1;
    }
    checked
}
