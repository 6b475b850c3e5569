//! The 3D state on the way: every face placed by a walk over a spanning tree of the faces, each crease of the
//! tree turned by its share of its fold angle, each vertex at the mean of the places its faces give it. Where the
//! tree's loops do not close (a pattern that is not rigidly foldable with every crease at the same share), the
//! rigid solver then settles the faces back to their sheet shapes.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use glam::{DMat3, DVec2, DVec3};

use super::pattern::Pattern;
use crate::mesh::{FaceId, Mesh};

/// A face's rigid placement: world = `rotation` · (u, v, 0) + `shift`.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub rotation: DMat3,
    pub shift: DVec3,
}

impl Frame {
    pub fn apply(&self, sheet: DVec2) -> DVec3 {
        self.rotation * sheet.extend(0.0) + self.shift
    }

    /// The placement of a face as the mesh has it now (orthonormalised), `None` for a face without area.
    pub fn of_face(mesh: &Mesh, face: usize) -> Option<Self> {
        let map = mesh.face_map(FaceId::from_index(face))?;
        let origin = map.world_of(DVec2::ZERO);
        let x = (map.world_of(DVec2::X) - origin).normalize_or_zero();
        let y0 = map.world_of(DVec2::Y) - origin;
        let y = (y0 - x * x.dot(y0)).normalize_or_zero();
        if x == DVec3::ZERO || y == DVec3::ZERO {
            return None;
        }
        Some(Self { rotation: DMat3::from_cols(x, y, x.cross(y)), shift: origin })
    }
}

/// One crossing of the walk: `child` is reached from `parent` over the edge `edge`, whose ends `a` → `b` run
/// counter-clockwise round `parent` (so `child` lies on its right).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Crossing {
    child: usize,
    parent: usize,
    a: usize,
    b: usize,
    edge: usize,
}

/// A spanning tree of the faces over their shared edges, in walk order (a parent before its children).
#[derive(Clone, Debug)]
pub struct Tree {
    pub root: usize,
    crossings: Vec<Crossing>,
}

impl Tree {
    /// The walk from `root`, fewest crossings first and the longest edge first among equals (as the flat
    /// placement walks). Faces not joined to the root are left out (they keep the root's frame).
    pub fn build(pattern: &Pattern, root: usize) -> Self {
        let edge_of: HashMap<(usize, usize), usize> =
            pattern.edges.iter().enumerate().map(|(e, &([a, b], _))| ((a.min(b), a.max(b)), e)).collect();
        // Each face's sides by edge (looked up once), and the faces beside each edge (two at most in a pattern).
        let face_edges: Vec<Vec<Option<usize>>> = pattern
            .faces
            .iter()
            .map(|face| {
                (0..face.len())
                    .map(|i| {
                        let (a, b) = (face[i], face[(i + 1) % face.len()]);
                        edge_of.get(&(a.min(b), a.max(b))).copied()
                    })
                    .collect()
            })
            .collect();
        let mut sides = vec![[usize::MAX; 2]; pattern.edges.len()];
        for (f, edges) in face_edges.iter().enumerate() {
            for &e in edges.iter().flatten() {
                let side = &mut sides[e];
                if side[0] == usize::MAX { side[0] = f } else { side[1] = f }
            }
        }
        let mut reached = vec![false; pattern.faces.len()];
        let mut crossings = Vec::with_capacity(pattern.faces.len());
        let mut heap: BinaryHeap<(Reverse<usize>, u64, usize, Option<Crossing>)> = BinaryHeap::new();
        heap.push((Reverse(0), u64::MAX, root, None));
        while let Some((Reverse(depth), _, f, via)) = heap.pop() {
            if reached[f] {
                continue;
            }
            reached[f] = true;
            crossings.extend(via);
            let face = &pattern.faces[f];
            for (i, &a) in face.iter().enumerate() {
                let b = face[(i + 1) % face.len()];
                let Some(e) = face_edges[f][i] else { continue };
                for &g in &sides[e] {
                    if g != usize::MAX && g != f && !reached[g] {
                        let len = pattern.sheet[a].distance(pattern.sheet[b]);
                        let crossing = Crossing { child: g, parent: f, a, b, edge: e };
                        heap.push((Reverse(depth + 1), len.to_bits(), g, Some(crossing)));
                    }
                }
            }
        }
        Self { root, crossings }
    }

    /// Every face's frame with the root at `root_frame` and each tree edge turned by `angle[edge]` (signed,
    /// valley positive, radians).
    pub fn frames(&self, pattern: &Pattern, root_frame: Frame, angle: &[f64]) -> Vec<Frame> {
        let mut frames = vec![root_frame; pattern.faces.len()];
        for c in &self.crossings {
            let parent = frames[c.parent];
            let (wa, wb) = (parent.apply(pattern.sheet[c.a]), parent.apply(pattern.sheet[c.b]));
            let axis = (wb - wa).normalize_or_zero();
            // A positive turn about a→b takes the right-hand side (the child) below the parent's front: a valley
            // lifts it, so it turns by minus the fold angle.
            let turn = DMat3::from_axis_angle(axis, -angle[c.edge]);
            frames[c.child] = Frame { rotation: turn * parent.rotation, shift: turn * (parent.shift - wa) + wa };
        }
        frames
    }
}

/// Each vertex at the mean of the places its faces' frames give it, and the largest distance between two of
/// those places (zero where every loop closes).
pub fn place_vertices(pattern: &Pattern, frames: &[Frame]) -> (Vec<DVec3>, f64) {
    let n = pattern.sheet.len();
    let mut sum = vec![DVec3::ZERO; n];
    let mut first: Vec<Option<DVec3>> = vec![None; n];
    let mut count = vec![0u32; n];
    let mut spread = 0.0f64;
    for (f, face) in pattern.faces.iter().enumerate() {
        for &v in face {
            let p = frames[f].apply(pattern.sheet[v]);
            sum[v] += p;
            count[v] += 1;
            match first[v] {
                None => first[v] = Some(p),
                Some(q) => spread = spread.max(q.distance(p)),
            }
        }
    }
    let positions = (0..n)
        .map(|v| if count[v] > 0 { sum[v] / f64::from(count[v]) } else { pattern.sheet[v].extend(0.0) })
        .collect();
    (positions, spread)
}
