//! The faces as contact reads them: corner runs over flat arrays, the edges once each, and each face's plane.

use glam::DVec3;

use super::bvh::Aabb;
use crate::geometry::newell;
use crate::mesh::Mesh;

/// A face's plane: `normal · x = offset` (world space; the normal unit, or zero for a face without area).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Plane {
    pub(super) normal: DVec3,
    /// The normal dotted with the face's first corner (sheet units).
    pub(super) offset: f64,
}

impl Plane {
    /// Signed distance (sheet units) of `p` from the plane along its normal.
    pub(super) fn distance(&self, p: DVec3) -> f64 {
        self.normal.dot(p) - self.offset
    }
}

/// The box and the plane (normal by Newell; zero without area) of a face with corners `verts`.
pub(super) fn box_and_plane(verts: &[u32], positions: &[DVec3]) -> (Aabb, Plane) {
    let corners = verts.iter().map(|&v| positions[v as usize]);
    let bounds = corners.clone().fold(Aabb::EMPTY, |b, p| Aabb { min: b.min.min(p), max: b.max.max(p) });
    let normal = newell(corners).normalize_or_zero();
    let offset = verts.first().map_or(0.0, |&a| normal.dot(positions[a as usize]));
    (bounds, Plane { normal, offset })
}

/// Every edge of a face once, as its two vertices, the lower index first.
pub(super) fn face_edges(face_start: &[u32], face_verts: &[u32]) -> Vec<[u32; 2]> {
    let mut edges: Vec<[u32; 2]> = face_start
        .windows(2)
        .flat_map(|run| {
            let verts = &face_verts[run[0] as usize..run[1] as usize];
            (0..verts.len()).map(move |i| {
                let (a, b) = (verts[i], verts[(i + 1) % verts.len()]);
                [a.min(b), a.max(b)]
            })
        })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// Every face's corners as runs: `(run starts, one more than faces; corner vertex indices)`.
pub(super) fn face_runs(mesh: &Mesh) -> (Vec<u32>, Vec<u32>) {
    let mut face_start = Vec::with_capacity(mesh.face_count() + 1);
    let mut face_verts = Vec::new();
    for (_, face) in mesh.faces() {
        face_start.push(face_verts.len() as u32);
        face_verts.extend(face.vertices.iter().map(|v| v.raw()));
    }
    face_start.push(face_verts.len() as u32);
    (face_start, face_verts)
}

/// Per vertex, the faces it is a corner of, as runs: `(run starts, one more than vertices; faces)`.
pub(super) fn vertex_face_runs(face_start: &[u32], face_verts: &[u32], vertices: usize) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; vertices + 1];
    face_verts.iter().for_each(|&v| start[v as usize + 1] += 1);
    for v in 0..vertices {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut faces = vec![0u32; face_verts.len()];
    for f in 0..face_start.len().saturating_sub(1) {
        for &v in &face_verts[face_start[f] as usize..face_start[f + 1] as usize] {
            faces[fill[v as usize] as usize] = f as u32;
            fill[v as usize] += 1;
        }
    }
    (start, faces)
}
