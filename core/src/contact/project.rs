//! The contact projection of the default solver: every step, a vertex that came within the paper's thickness of
//! a face it lies over (or passed through it) is pushed back out along that face's normal, to the side it was on.

use std::collections::HashMap;

use glam::DVec3;

use super::bvh::{Aabb, Bvh};
use crate::layers::{polygon_normal, stacking};
use crate::mesh::Mesh;
use crate::tolerance::STACK_EPS;

/// The contact state of one mesh topology: faces, the BVH, and the side every stacked vertex keeps.
#[derive(Clone, Debug)]
pub struct Contact {
    face_start: Vec<u32>,
    face_verts: Vec<u32>,
    /// For a vertex of a layer and a face of its stack that it is not a corner of: the side (±1, along that face's
    /// normal) the order puts it on.
    stacked_side: HashMap<(u32, u32), f64>,
    thickness: f64,
    coplanar: f64,
    boxes: Vec<Aabb>,
    normals: Vec<DVec3>,
    bvh: Bvh,
}

impl Contact {
    /// The contact of `mesh` as it lies now, keeping faces `thickness` (sheet units) apart. `None` when no two faces
    /// that are not neighbours lie near each other (a sheet with nothing stacked or folded over: no cost per step).
    pub fn new(mesh: &Mesh, thickness: f64) -> Option<Self> {
        let positions = mesh.world_positions();
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let layers = stacking(mesh, &positions, &stacks);
        let mut face_start = Vec::with_capacity(mesh.face_count() + 1);
        let mut face_verts = Vec::new();
        for (_, face) in mesh.faces() {
            face_start.push(face_verts.len() as u32);
            for v in &face.vertices {
                face_verts.push(v.0);
            }
        }
        face_start.push(face_verts.len() as u32);
        let mut stacked_side = HashMap::new();
        for &(lo, hi) in &layers.pairs {
            let up = layers.up[lo.index()];
            let side = |f: crate::FaceId, above: bool| {
                let n = mesh.face_normal(f);
                if (n.dot(up) > 0.0) == above { 1.0 } else { -1.0 }
            };
            for v in &mesh.face(hi).vertices {
                stacked_side.insert((v.0, lo.0), side(lo, true));
            }
            for v in &mesh.face(lo).vertices {
                stacked_side.insert((v.0, hi.0), side(hi, false));
            }
        }
        let mut contact = Contact {
            face_start,
            face_verts,
            stacked_side,
            thickness,
            coplanar: STACK_EPS * mesh.size(),
            boxes: Vec::new(),
            normals: Vec::new(),
            bvh: Bvh::default(),
        };
        contact.refit(&positions);
        contact.bvh = Bvh::build(&contact.boxes);
        contact.has_near_pairs(&positions).then_some(contact)
    }

    fn face(&self, f: usize) -> &[u32] {
        &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize]
    }

    fn is_corner(&self, v: usize, f: usize) -> bool {
        self.face(f).contains(&(v as u32))
    }

    /// Face boxes (grown by the thickness) and normals from the current positions, and the BVH refitted to them.
    fn refit(&mut self, positions: &[DVec3]) {
        let faces = self.face_start.len() - 1;
        self.boxes.clear();
        self.normals.clear();
        let mut corners = [DVec3::ZERO; 16];
        for f in 0..faces {
            let verts = self.face(f);
            let pts: Vec<DVec3>;
            let pts: &[DVec3] = if verts.len() <= corners.len() {
                for (k, &v) in verts.iter().enumerate() {
                    corners[k] = positions[v as usize];
                }
                &corners[..verts.len()]
            } else {
                pts = verts.iter().map(|&v| positions[v as usize]).collect();
                &pts
            };
            self.boxes.push(Aabb::around(pts.iter().copied(), self.thickness));
            self.normals.push(polygon_normal(pts));
        }
        self.bvh.refit(&self.boxes);
    }

    /// Whether any vertex lies in the box of a face it is not a corner of.
    fn has_near_pairs(&self, positions: &[DVec3]) -> bool {
        positions.iter().enumerate().any(|(v, &p)| {
            let mut near = false;
            self.bvh.query(&Aabb { min: p, max: p }, &self.boxes, |f| near |= !self.is_corner(v, f));
            near
        })
    }

    /// One contact pass: refits to `positions`, then pushes every free vertex that came within the thickness of a
    /// face it lies over (or crossed it since `start`, the positions at the start of the step) back to the side it
    /// was on. Returns how many vertices were pushed.
    pub fn project(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        self.refit(positions);
        let mut pushed = 0;
        let mut hits: Vec<usize> = Vec::with_capacity(32);
        for v in 0..positions.len() {
            if fixed[v] {
                continue;
            }
            hits.clear();
            // The vertex's path over the step: one that went right through a face is found too.
            let (p, p0) = (positions[v], start[v]);
            self.bvh.query(&Aabb { min: p.min(p0), max: p.max(p0) }, &self.boxes, |f| hits.push(f));
            for &f in &hits {
                if self.is_corner(v, f) {
                    continue;
                }
                if let Some(push) = self.push_out(f, v, positions[v], start[v], positions) {
                    positions[v] += push;
                    pushed += 1;
                }
            }
        }
        pushed
    }

    /// How far along face `f`'s normal vertex `v` at `p` (at `p0` when the step began) must move to be back on its
    /// side and clear of the face; `None` when it is clear or does not lie over the face.
    fn push_out(&self, f: usize, v: usize, p: DVec3, p0: DVec3, positions: &[DVec3]) -> Option<DVec3> {
        let n = self.normals[f];
        let a = positions[self.face(f)[0] as usize];
        let (d, d0) = (n.dot(p - a), n.dot(p0 - a));
        let (side, clearance) = if d0.abs() <= self.coplanar {
            if d.abs() <= self.coplanar {
                return None; // still in the plane of its stack (or beside the face)
            }
            // Stacked: the order says the side; a vertex on the plane beside the face has none.
            (*self.stacked_side.get(&(v as u32, f as u32))?, 0.0)
        } else {
            (d0.signum(), self.thickness.min(d0.abs()))
        };
        if side * d >= clearance - self.coplanar || !self.lies_over(f, p, n, positions) {
            return None;
        }
        Some(n * (side * (clearance - side * d)))
    }

    /// Whether `p`'s foot on the plane of face `f` (normal `n`) lies inside the face, or within a thickness of it.
    fn lies_over(&self, f: usize, p: DVec3, n: DVec3, positions: &[DVec3]) -> bool {
        let verts = self.face(f);
        let k = verts.len();
        (0..k).all(|i| {
            let (a, b) = (positions[verts[i] as usize], positions[verts[(i + 1) % k] as usize]);
            // Within a thickness of the outline counts: layers cut by one crease share their outlines exactly.
            (b - a).cross(p - a).dot(n) >= -self.thickness * (b - a).length()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Document, Op, PaperSpec};

    #[test]
    fn a_folded_strip_has_contact_and_a_flat_sheet_has_none() {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        doc.apply(Op::Crease { from: [-0.1, 0.75], to: [1.1, 0.75], layers: crate::Layers::All }).expect("crease");
        assert!(Contact::new(&doc.model().mesh, 0.001).is_none());
        doc.apply(Op::Fold { at: [0.5, 0.9], angle: 180.0, axis: None, layers: crate::Layers::Top, unfold: false })
            .expect("fold");
        let mut contact = Contact::new(&doc.model().mesh, 0.001).expect("stacked");
        let start = doc.model().mesh.world_positions();
        let mut moved = start.clone();
        let corner =
            (0..moved.len()).find(|&v| (moved[v] - DVec3::new(1.0, 0.5, 0.0)).length() < 1e-9).expect("corner");
        moved[corner].z = -0.1;
        let fixed = vec![false; moved.len()];
        assert_eq!(contact.project(&mut moved, &start, &fixed), 1);
        assert!(moved[corner].z.abs() < 1e-12, "{}", moved[corner]);
    }
}
