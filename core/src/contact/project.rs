//! The contact projection of both solvers: every step, an edge that came to cross another is put back
//! ([`super::edges`]), then a vertex that came within the paper's thickness of a face it lies over (or passed
//! through it) is put back on the side it was on.
//!
//! ## Who moves
//! Sides are read *relative*: a vertex's distance at the start of the step is taken against the face as it lay at
//! the start of the step, so a face that moves onto a vertex that stays still is caught as surely as a vertex that
//! moves into a face. The side that moved is the one put back: a vertex that moved (and is free) is pushed along the
//! face's normal; a vertex that stayed (or is held by a pin) pushes the face's free corners back instead, and when
//! those are held too (the face a fold drives) the vertex gives way after all.
//!
//! ## What a step costs
//! A step refits the boxes and planes of the faces that moved (those at the start of the step are the last pass's
//! when the step starts where it left off, as in a settle), then tests each vertex and edge against the faces listed
//! near it ([`super::near`]: built with the BVH, rebuilt only once something has moved more than half
//! [`CONTACT_SKIN`]). Three things keep that cheap without testing less than every pair whose boxes meet:
//! - a vertex and a face that both stayed still keep their distance: such pairs are skipped (a settled stack costs
//!   nothing at all);
//! - the faces near a vertex come grouped by plane ([`super::groups`]): one plane distance clears a vertex of a whole
//!   stack when it lies in the stack's plane (then and now) or clear of it by the thickness;
//! - a pair left over is first judged by its two plane distances alone; the box and outline tests run only for the
//!   rare pair that came too close or crossed.
//!
//! Testing only the layer just above and below a vertex (and relying on the order being transitive) is *not*
//! done: it holds only where the neighbour layer covers the vertex and the rest of the layer, and a small layer
//! between two large ones (a flap tucked on a corner) would let a vertex beside it pass through the far layer.

use glam::DVec3;

use super::bvh::{Aabb, Bvh};
use super::faces::{Plane, box_and_plane, face_edges, face_runs, vertex_face_runs};
use super::groups::{Clear, PlaneGroups};
use super::near::{MIXED, NearPairs, Segment};
use super::sides::StackedSides;
use crate::geometry::tolerance::{CONTACT_SKIN, STACK_EPS};
use crate::mesh::Mesh;

/// A face put back off a still vertex gets at most this many pushes (see [`Contact::push_face_back`]).
const FACE_PUSH_ROUNDS: usize = 4;

/// The contact state of one mesh topology: faces, the BVH, the near pairs and the side every stacked vertex keeps.
#[derive(Clone, Debug)]
pub struct Contact {
    face_start: Vec<u32>,
    face_verts: Vec<u32>,
    /// Every edge of a face once, as its two vertices (for the edge pass).
    pub(super) edges: Vec<[u32; 2]>,
    /// Per vertex, the faces it is a corner of: runs in `vertex_faces`.
    vertex_faces_start: Vec<u32>,
    vertex_faces: Vec<u32>,
    pub(super) sides: StackedSides,
    pub(super) thickness: f64,
    pub(super) coplanar: f64,
    /// Per face: its box over the step (at its start and now) grown by the thickness; its plane now and at the start
    /// of the step; whether a corner moved in the step.
    pub(super) boxes: Vec<Aabb>,
    pub(super) planes: Vec<Plane>,
    pub(super) start_planes: Vec<Plane>,
    pub(super) face_moved: Vec<bool>,
    /// Per face: its box (not grown) now and at the start of the step.
    bounds: Vec<Aabb>,
    start_bounds: Vec<Aabb>,
    /// The positions the last pass left (a solver's next step starts from them: their planes are kept).
    last: Vec<DVec3>,
    pub(super) groups: PlaneGroups,
    /// Over the faces' boxes; built again only when the near pairs are found again.
    pub(super) bvh: Bvh,
    /// Per cluster of the BVH: the plane group of all its faces, or [`MIXED`].
    pub(super) cluster_group: Vec<u32>,
    pub(super) near: NearPairs,
    /// The near pairs of the edges (entries by index into `edges`), found with the vertices'.
    pub(super) edge_near: NearPairs,
}

impl Contact {
    /// The contact of `mesh` as it lies now, keeping faces `thickness` (sheet units) apart. `None` when no two faces
    /// that are not neighbours lie near each other (a sheet with nothing stacked or folded over: no cost per step;
    /// ask again once something has moved [`crate::geometry::tolerance::CONTACT_IDLE_REACH`]).
    pub fn new(mesh: &Mesh, thickness: f64) -> Option<Self> {
        Self::new_at(mesh, mesh.world_positions(), thickness)
    }

    /// [`Contact::new`] with `mesh`'s vertices at `positions` (world space) instead of where the mesh has them.
    pub fn new_at(mesh: &Mesh, positions: Vec<DVec3>, thickness: f64) -> Option<Self> {
        let (face_start, face_verts) = face_runs(mesh);
        let (vertex_faces_start, vertex_faces) = vertex_face_runs(&face_start, &face_verts, positions.len());
        let edges = face_edges(&face_start, &face_verts);
        let skin = CONTACT_SKIN * mesh.size();
        let mut contact = Contact {
            face_start,
            face_verts,
            edges,
            vertex_faces_start,
            vertex_faces,
            sides: StackedSides::default(),
            thickness,
            coplanar: STACK_EPS * mesh.size(),
            boxes: Vec::new(),
            planes: Vec::new(),
            start_planes: Vec::new(),
            face_moved: Vec::new(),
            bounds: Vec::new(),
            start_bounds: Vec::new(),
            last: positions.clone(),
            groups: PlaneGroups::default(),
            bvh: Bvh::default(),
            cluster_group: Vec::new(),
            near: NearPairs::new(skin),
            edge_near: NearPairs::new(skin),
        };
        contact.refit(&positions, &positions);
        contact.bvh = Bvh::build(&contact.boxes, contact.coplanar);
        if !contact.has_near_pairs(&positions) {
            return None;
        }
        // The costly part (finding every stack's layers), only for paper that has something near.
        contact.sides = StackedSides::new(mesh, &positions);
        Some(contact)
    }

    pub(super) fn face(&self, f: usize) -> &[u32] {
        &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize]
    }

    pub(super) fn is_corner(&self, v: usize, f: usize) -> bool {
        self.face(f).contains(&(v as u32))
    }

    /// Face boxes (over the step, grown by the thickness), planes now and at `start`, and which faces moved. When
    /// `start` is where the last pass left the vertices (as in a settle), the planes and boxes at the start are that
    /// pass's, and only the faces that moved are measured.
    pub(super) fn refit(&mut self, positions: &[DVec3], start: &[DVec3]) {
        let faces = self.face_start.len() - 1;
        let known = self.bounds.len() == faces && self.last == start;
        if known {
            std::mem::swap(&mut self.planes, &mut self.start_planes);
            std::mem::swap(&mut self.bounds, &mut self.start_bounds);
        } else {
            self.start_planes.clear();
            self.start_bounds.clear();
        }
        self.boxes.clear();
        self.face_moved.clear();
        self.planes.resize(faces, Plane::default());
        self.bounds.resize(faces, Aabb::EMPTY);
        let margin = DVec3::splat(self.thickness);
        for f in 0..faces {
            let verts = &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize];
            let moved = verts.iter().any(|&v| positions[v as usize] != start[v as usize]);
            if !known {
                let (bounds, plane) = box_and_plane(verts, start);
                self.start_bounds.push(bounds);
                self.start_planes.push(plane);
            }
            (self.bounds[f], self.planes[f]) =
                if moved { box_and_plane(verts, positions) } else { (self.start_bounds[f], self.start_planes[f]) };
            let both = self.bounds[f].union(self.start_bounds[f]);
            self.boxes.push(Aabb { min: both.min - margin, max: both.max + margin });
            self.face_moved.push(moved);
        }
        if self.groups.of.len() != faces {
            self.groups.regroup(&self.planes, self.coplanar);
        }
        self.groups.refit(&self.start_planes, &self.planes, &self.face_moved);
    }

    /// Whether any vertex lies within half the skin of the box of a face it is not a corner of. When none does, no
    /// contact can arise until something has moved a quarter of the skin ([`CONTACT_IDLE_REACH`]).
    fn has_near_pairs(&self, positions: &[DVec3]) -> bool {
        let reach = DVec3::splat(0.5 * self.near.skin());
        positions.iter().enumerate().any(|(v, &p)| {
            let query = Aabb { min: p - reach, max: p + reach };
            let mut near = false;
            self.bvh.query(&query, |f| near |= self.boxes[f].meets(&query) && !self.is_corner(v, f));
            near
        })
    }

    /// How many (vertex, cluster of faces) pairs the near list holds now.
    pub fn near_pair_count(&self) -> usize {
        self.near.len()
    }

    /// How many (edge, cluster of faces) pairs the edge pass's near list holds now (each face stands for its edges).
    pub fn near_edge_pair_count(&self) -> usize {
        self.edge_near.len()
    }

    /// How many plane groups the near lists of vertices and edges hold in all (what a step in a still stack tests).
    pub fn near_segment_count(&self) -> usize {
        self.near.segment_count() + self.edge_near.segment_count()
    }

    /// One contact pass after a solver step: refits to `positions` (`start`: the positions when the step began;
    /// `fixed` vertices do not move), then puts back every edge that came to cross another and every vertex that came
    /// within the thickness of a face it lies over or crossed it (see the module docs for who moves). Returns how
    /// many pairs were put back. Allocates nothing unless the near pairs are found again.
    pub fn project(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        if !self.prepare(positions, start) {
            return 0;
        }
        // Edges first: the vertex pass, last, leaves every vertex on its side of every face at the end of the step.
        let pushed = self.edge_pass(positions, start, fixed) + self.vertex_pass(positions, start, fixed);
        self.last.clear();
        self.last.extend_from_slice(positions);
        pushed
    }

    /// [`Contact::project`] without the edge pass (for tests and benchmarks that measure the passes apart).
    pub fn project_vertices(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        if !self.prepare(positions, start) {
            return 0;
        }
        let pushed = self.vertex_pass(positions, start, fixed);
        self.last.clear();
        self.last.extend_from_slice(positions);
        pushed
    }

    /// Refits and, when something moved past the skin, finds the near pairs again; false when nothing moved.
    fn prepare(&mut self, positions: &[DVec3], start: &[DVec3]) -> bool {
        if positions == start {
            return false; // nothing moved: every distance is as it was
        }
        self.refit(positions, start);
        if !self.near.covers(positions, start) {
            self.rebuild_near(positions, start);
        }
        true
    }

    /// Finds the plane groups and the near pairs of vertices and edges again (one grouping serves both lists).
    fn rebuild_near(&mut self, positions: &[DVec3], start: &[DVec3]) {
        // Built again rather than refitted: the clusters follow the layers as they are now.
        self.bvh = Bvh::build(&self.boxes, self.coplanar);
        self.groups.regroup(&self.planes, self.coplanar);
        self.groups.refit(&self.start_planes, &self.planes, &self.face_moved);
        self.cluster_group = (0..self.bvh.cluster_count())
            .map(|c| {
                let mut groups = self.bvh.cluster_faces(c).map(|k| self.groups.of[self.bvh.cluster_face(k)]);
                let first = groups.next().unwrap_or(MIXED);
                if groups.all(|g| g == first) { first } else { MIXED }
            })
            .collect();
        let (mut near, mut edge_near) = (std::mem::take(&mut self.near), std::mem::take(&mut self.edge_near));
        let paths = positions.iter().zip(start).map(|(&p, &p0)| Aabb { min: p.min(p0), max: p.max(p0) });
        near.rebuild(positions, paths, &self.bvh, &self.cluster_group);
        let edge_paths = self
            .edges
            .iter()
            .map(|e| Aabb::around(e.iter().flat_map(|&v| [positions[v as usize], start[v as usize]]), 0.0));
        edge_near.rebuild(positions, edge_paths, &self.bvh, &self.cluster_group);
        (self.near, self.edge_near) = (near, edge_near);
    }

    fn vertex_pass(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        let mut pushed = 0;
        for v in 0..positions.len() {
            let moved = positions[v] != start[v];
            for k in 0..self.near.segments(v).len() {
                let segment = self.near.segments(v)[k];
                // Both still: nothing changed between them. Clear of the whole group: no face of it can push.
                if self.segment_clear(&segment, v, moved, positions[v], start[v]) {
                    continue;
                }
                for entry in segment.entries() {
                    for i in self.bvh.cluster_faces(self.near.cluster(entry)) {
                        let f = self.bvh.cluster_face(i);
                        if (moved || self.face_moved[f]) && !self.is_corner(v, f) {
                            pushed += self.vertex_face(v, f, positions, start, fixed);
                        }
                    }
                }
            }
        }
        pushed
    }

    /// Whether vertex `v` (moved or not, at `p0` when the step began and at `p` now) needs no test against any face
    /// of `segment`: it and they all stayed still, or it lies clear of their whole group.
    fn segment_clear(&mut self, segment: &Segment, v: usize, moved: bool, p: DVec3, p0: DVec3) -> bool {
        let g = segment.group as usize;
        segment.group != MIXED
            && (!moved && !self.groups.moved[g]
                || self.groups.clear_vertex(v, g, p, p0, self.coplanar, self.thickness) != Clear::No)
    }

    /// Tests vertex `v` against face `f` and puts it back on its side if it came too close or crossed: returns 1 if
    /// it did.
    fn vertex_face(&mut self, v: usize, f: usize, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        let (p, p0) = (positions[v], start[v]);
        let n = self.planes[f].normal;
        let (d, d0) = (self.planes[f].distance(p), self.start_planes[f].distance(p0));
        let Some((side, clearance)) = self.keep(d, d0, || self.sides.get(v, f)) else { return 0 };
        let depth = clearance - side * d;
        if depth <= self.coplanar
            || !(Aabb { min: p.min(p0), max: p.max(p0) }).meets(&self.boxes[f])
            || !self.lies_over(f, p, n, positions)
        {
            return 0;
        }
        // The vertex stayed (or is held): the face came onto it and goes back, unless it is held too (a face driven
        // by a fold), and then the vertex gives way.
        let corners: Vec<usize> = self.face(f).iter().map(|&c| c as usize).filter(|&c| !fixed[c]).collect();
        if !fixed[v] && (p != p0 || corners.is_empty()) {
            positions[v] += n * (side * depth);
            self.moved_vertex(v, positions);
            return 1;
        }
        self.push_face_back(f, &corners, p, side, clearance, depth, positions);
        1
    }

    /// Moves the free `corners` of face `f` along its normal until `p` lies `clearance` on side `side` of it again
    /// (`depth` short now). With some corners held the face turns rather than slides, and the point of it over `p`
    /// moves less than the corners do: each round pushes by what is left over what the last round achieved.
    #[allow(clippy::too_many_arguments)]
    fn push_face_back(
        &mut self,
        f: usize,
        corners: &[usize],
        p: DVec3,
        side: f64,
        clearance: f64,
        mut depth: f64,
        positions: &mut [DVec3],
    ) {
        let mut push = depth;
        for _ in 0..FACE_PUSH_ROUNDS {
            let n = self.planes[f].normal;
            for &c in corners {
                positions[c] -= n * (side * push);
                self.moved_vertex(c, positions);
            }
            let left = clearance - side * self.planes[f].distance(p);
            let achieved = (depth - left) / push;
            if left <= self.coplanar || achieved <= 0.0 {
                return;
            }
            // At most ten times what is left: a contact next to a held hinge would ask for a long swing.
            (push, depth) = ((left / achieved).min(10.0 * left), left);
        }
    }

    /// The side (±1 along the face's normal) a vertex at plane distance `d` (`d0` when the step began) must keep,
    /// and how far clear of the plane; `None` when it keeps none (still in the plane of its stack, or in it beside
    /// the face: `stacked_side`, the side the layer order gives, read only then, is 0).
    fn keep(&self, d: f64, d0: f64, stacked_side: impl Fn() -> f64) -> Option<(f64, f64)> {
        if d0.abs() > self.coplanar {
            return Some((d0.signum(), self.thickness.min(d0.abs())));
        }
        if d.abs() <= self.coplanar {
            return None;
        }
        let side = stacked_side();
        (side != 0.0).then_some((side, 0.0))
    }

    /// After vertex `v` was put back: the planes and boxes of its faces follow it, and their groups' slack.
    pub(super) fn moved_vertex(&mut self, v: usize, positions: &[DVec3]) {
        self.groups.forget(v);
        let run = self.vertex_faces_start[v] as usize..self.vertex_faces_start[v + 1] as usize;
        for k in run {
            let f = self.vertex_faces[k] as usize;
            let verts = &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize];
            let (bounds, plane) = box_and_plane(verts, positions);
            (self.bounds[f], self.planes[f]) = (bounds, plane);
            let p = positions[v];
            let grown = Aabb { min: p - DVec3::splat(self.thickness), max: p + DVec3::splat(self.thickness) };
            self.boxes[f] = self.boxes[f].union(grown);
            self.face_moved[f] = true;
            self.groups.widen(f, plane);
        }
    }

    /// Whether `p`'s foot on the plane of face `f` (normal `n`) lies inside the face, or within a thickness of it.
    pub(super) fn lies_over(&self, f: usize, p: DVec3, n: DVec3, positions: &[DVec3]) -> bool {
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

    fn folded_strip() -> Mesh {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        doc.apply(Op::crease([-0.1, 0.75], [1.1, 0.75], crate::Layers::All)).expect("crease");
        assert!(Contact::new(&doc.model().mesh, 0.001).is_none());
        doc.apply(Op::Fold { at: [0.5, 0.9], angle: 180.0, axis: None, layers: crate::Layers::Top, unfold: false })
            .expect("fold");
        doc.model().mesh.clone()
    }

    fn vertex_at(positions: &[DVec3], p: DVec3) -> usize {
        (0..positions.len()).find(|&v| (positions[v] - p).length() < 1e-9).expect("a vertex there")
    }

    #[test]
    fn a_folded_strip_has_contact_and_a_flat_sheet_has_none() {
        let mesh = folded_strip();
        let mut contact = Contact::new(&mesh, 0.001).expect("stacked");
        let start = mesh.world_positions();
        let mut moved = start.clone();
        let corner = vertex_at(&moved, DVec3::new(1.0, 0.5, 0.0));
        moved[corner].z = -0.1;
        let fixed = vec![false; moved.len()];
        assert_eq!(contact.project_vertices(&mut moved, &start, &fixed), 1);
        assert!(moved[corner].z.abs() < 1e-12, "{}", moved[corner]);
    }

    #[test]
    fn a_face_moved_onto_a_still_vertex_goes_back_and_the_vertex_stays() {
        // The folded strip's free corners (on the sheet's plane, from above) stay; the sheet under them is lifted
        // through them. Read against the sheet as it lies now, the corners would seem not to have moved at all.
        let mesh = folded_strip();
        let mut contact = Contact::new(&mesh, 0.001).expect("stacked");
        let start = mesh.world_positions();
        let flap: Vec<usize> =
            mesh.vertices().filter(|(_, v)| v.sheet.y > 0.75 + 1e-9).map(|(v, _)| v.index()).collect();
        let mut moved = start.clone();
        for (v, p) in moved.iter_mut().enumerate() {
            if !flap.contains(&v) && p.y < 0.75 - 1e-9 {
                p.z += 0.01; // the sheet below y = 0.75 rises a hundredth
            }
        }
        let fixed = vec![false; moved.len()];
        assert!(contact.project_vertices(&mut moved, &start, &fixed) > 0, "the sheet came up through the strip");
        for &v in &flap {
            assert_eq!(moved[v], start[v], "the still flap is not what moves");
        }
        // The sheet's face under the corners: back under them (its plane through them or below).
        let sheet = mesh.face_ids().find(|&f| mesh.face_sheet(f).iter().all(|p| p.y < 0.75 + 1e-9)).expect("sheet");
        let verts: Vec<u32> = mesh.face(sheet).vertices.iter().map(|v| v.raw()).collect();
        let (_, plane) = box_and_plane(&verts, &moved);
        for p in [DVec3::new(0.0, 0.5, 0.0), DVec3::new(1.0, 0.5, 0.0)] {
            assert!(plane.distance(p) * plane.normal.z >= -1e-12, "the sheet still lies over the corner {p}");
        }
        assert!(moved.iter().any(|p| p.z < -1e-6), "the sheet went back (down at its crease)");
    }

    /// The vertex pass done the long way: every vertex against every face whose box meets its path box, in turn. The
    /// reference the near pairs and their group skips must agree with; `listed` (the near list the pass used) gives
    /// only the order to test them in, and must hold every face found.
    fn project_by_bvh(
        c: &mut Contact,
        positions: &mut [DVec3],
        start: &[DVec3],
        fixed: &[bool],
        listed: &NearPairs,
        bvh: &Bvh,
    ) -> usize {
        c.refit(positions, start);
        let mut pushed = 0;
        for v in 0..positions.len() {
            let (p, p0) = (positions[v], start[v]);
            let path = Aabb { min: p.min(p0), max: p.max(p0) };
            let mut hits: Vec<usize> =
                (0..c.boxes.len()).filter(|&f| c.boxes[f].meets(&path) && !c.is_corner(v, f)).collect();
            let order: Vec<usize> = listed
                .segments(v)
                .iter()
                .flat_map(|s| s.entries())
                .flat_map(|e| bvh.cluster_faces(listed.cluster(e)).map(|k| bvh.cluster_face(k)))
                .collect();
            let rank = |f: usize| order.iter().position(|&g| g == f).unwrap_or_else(|| panic!("({v}, {f}) not listed"));
            hits.sort_by_key(|&f| rank(f));
            for f in hits {
                if p != p0 || c.face_moved[f] {
                    pushed += c.vertex_face(v, f, positions, start, fixed);
                }
            }
        }
        pushed
    }

    /// A unit sheet creased 4×4 and folded in half twice: four layers of four faces each.
    fn four_layers() -> Mesh {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for t in [0.25, 0.5, 0.75] {
            doc.apply(Op::crease([t, -0.1], [t, 1.1], crate::Layers::All)).expect("crease");
            doc.apply(Op::crease([-0.1, t], [1.1, t], crate::Layers::All)).expect("crease");
        }
        for (at, axis) in [([0.5, 0.9], [[0.0, 0.5], [1.0, 0.5]]), ([0.9, 0.25], [[0.5, 0.0], [0.5, 0.5]])] {
            let op = Op::Fold { at, angle: 180.0, axis: Some(axis), layers: crate::Layers::All, unfold: false };
            doc.apply(op).expect("fold");
        }
        doc.model().mesh.clone()
    }

    #[test]
    fn near_pairs_push_exactly_as_testing_every_face_in_reach_does() {
        let mesh = four_layers();
        let mut near = Contact::new(&mesh, 0.001).expect("stacked");
        let mut every = near.clone();
        let mut start = mesh.world_positions();
        let fixed: Vec<bool> = (0..start.len()).map(|v| v % 7 == 0).collect();
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut random = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let (mut total, mut skipped) = (0, 0);
        for step in 0..300 {
            // Small steps most of the time, now and then one past the skin (the pairs are found again); every
            // third step moves a few vertices only, out of the plane (some faces move onto still vertices), the
            // others slide a layer's worth of vertices in the plane (whole groups are skipped).
            let scale = if step % 25 == 24 { 0.02 } else { 0.002 };
            let mut moved = start.clone();
            for (v, p) in moved.iter_mut().enumerate() {
                if step % 3 == 0 && v % 5 == step % 5 {
                    *p += DVec3::new(random(), random(), random()) * scale;
                } else if step % 3 != 0 && v % 2 == step % 2 {
                    *p += DVec3::new(random(), random(), 0.0) * scale;
                }
            }
            let mut reference = moved.clone();
            let pushed = near.project_vertices(&mut moved, &start, &fixed);
            let (listed, bvh) = (near.near.clone(), near.bvh.clone());
            let reference_pushed = project_by_bvh(&mut every, &mut reference, &start, &fixed, &listed, &bvh);
            assert_eq!(pushed, reference_pushed, "step {step}");
            for (p, q) in moved.iter().zip(&reference) {
                assert!((*p - *q).length() < 1e-12, "step {step}: {p} against {q}");
            }
            let faces = |v: usize| {
                let entries = near.near.segments(v).iter().flat_map(|s| s.entries());
                entries.map(|e| near.bvh.cluster_faces(near.near.cluster(e)).len()).sum::<usize>()
            };
            skipped += (0..moved.len()).filter(|&v| near.near.segments(v).len() < faces(v)).count();
            total += pushed;
            start = moved;
        }
        assert!(total > 100, "the random steps should push often: {total}");
        assert!(skipped > 0, "segments should hold more than one face");
    }
}
