//! The side the layer order puts a vertex on, for each face of its stack that it is not a corner of: read when the
//! near pairs are found again, so kept as sorted runs per vertex (a binary search in a few dozen entries) rather
//! than a hash table over every pair.

use glam::DVec3;

use crate::layers::stacking;
use crate::mesh::{FaceId, Mesh};

/// Per vertex, the faces of its stacks and the side (±1, along that face's normal) the order puts it on.
#[derive(Clone, Debug, Default)]
pub(super) struct StackedSides {
    /// Per vertex, the start of its run; one entry more than there are vertices.
    start: Vec<u32>,
    /// The faces of every run, sorted within it.
    faces: Vec<u32>,
    sides: Vec<f64>,
}

impl StackedSides {
    /// The sides of `mesh` at `positions`: for every pair of overlapping faces in one plane, each corner of the upper
    /// one lies above the lower one and each corner of the lower one below the upper one.
    pub(super) fn new(mesh: &Mesh, positions: &[DVec3]) -> Self {
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let layers = stacking(mesh, positions, &stacks);
        let mut triples: Vec<(u32, u32, f64)> = Vec::new();
        for &(lo, hi) in &layers.pairs {
            let up = layers.up[lo.index()];
            let side = |f: FaceId, above: bool| if (mesh.face_normal(f).dot(up) > 0.0) == above { 1.0 } else { -1.0 };
            triples.extend(mesh.face(hi).vertices.iter().map(|v| (v.raw(), lo.raw(), side(lo, true))));
            triples.extend(mesh.face(lo).vertices.iter().map(|v| (v.raw(), hi.raw(), side(hi, false))));
        }
        triples.sort_by_key(|&(v, f, _)| (v, f));
        triples.dedup_by_key(|&mut (v, f, _)| (v, f));
        let mut start = vec![0u32; positions.len() + 1];
        triples.iter().for_each(|&(v, _, _)| start[v as usize + 1] += 1);
        for v in 0..positions.len() {
            start[v + 1] += start[v];
        }
        Self { start, faces: triples.iter().map(|t| t.1).collect(), sides: triples.iter().map(|t| t.2).collect() }
    }

    /// The side the order puts vertex `v` on along face `f`'s normal; 0 when they do not lie in one stack.
    pub(super) fn get(&self, v: usize, f: usize) -> f64 {
        let run = self.start[v] as usize..self.start[v + 1] as usize;
        let faces = &self.faces[run.clone()];
        faces.binary_search(&(f as u32)).map_or(0.0, |k| self.sides[run.start + k])
    }
}
