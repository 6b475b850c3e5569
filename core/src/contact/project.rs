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
    /// Per vertex: its anchor box, the path (start and end) of the step its pairs were last found in
    /// ([`super::near`]); per face: a box holding its corners' anchor boxes, grown by the thickness (the BVH is
    /// fitted to them; between rebuilds they only grow).
    anchors: Vec<Aabb>,
    face_anchors: Vec<Aabb>,
    /// Scratch of [`Contact::requery_near`]: per vertex, whether it left its anchor box's reach; per face, whether
    /// a corner did; per cluster, whether its box grew; per vertex and per edge, whether it is asked again.
    escaped: Vec<bool>,
    face_escaped: Vec<bool>,
    cluster_grown: Vec<bool>,
    vertices_again: Vec<bool>,
    edges_again: Vec<bool>,
    /// Requeries since the pairs were last all found again, and the entries the lists held then.
    requeries: u32,
    fresh_entries: usize,
}

/// After this many requeries in a row the pairs are all found again: the clusters and plane groups follow the
/// layers as they lie then (a requery keeps both, which stays correct but tests more as layers drift apart).
const REQUERIES_BEFORE_REBUILD: u32 = 32;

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
            anchors: Vec::new(),
            face_anchors: Vec::new(),
            escaped: Vec::new(),
            face_escaped: Vec::new(),
            cluster_grown: Vec::new(),
            vertices_again: Vec::new(),
            edges_again: Vec::new(),
            requeries: 0,
            fresh_entries: 0,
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

    /// Refits and, when something moved past the skin, finds the near pairs again (all of them, or those that can
    /// have changed); false when nothing moved.
    fn prepare(&mut self, positions: &[DVec3], start: &[DVec3]) -> bool {
        if positions == start {
            return false; // nothing moved: every distance is as it was
        }
        self.refit(positions, start);
        let escaped = self.mark_escaped(positions, start);
        if escaped == 0 {
            return true;
        }
        // Built again too: lists that requeries left holding more unused entries than used ones, or a quarter more
        // entries than when they were last built (clusters whose faces drifted apart: every pass tests more).
        let entries = self.near.len() + self.edge_near.len();
        let stale = self.requeries >= REQUERIES_BEFORE_REBUILD
            || self.near.stored() + self.edge_near.stored() > 2 * entries
            || 4 * entries > 5 * self.fresh_entries;
        if self.anchors.len() != positions.len() || 2 * escaped > positions.len() || stale {
            self.rebuild_near(positions, start);
        } else {
            self.requery_near(positions, start);
        }
        true
    }

    /// Marks the vertices that (now or at the start of the step) lie more than half the skin past their anchor box,
    /// and counts them; every vertex when there are no anchors yet.
    fn mark_escaped(&mut self, positions: &[DVec3], start: &[DVec3]) -> usize {
        if self.anchors.len() != positions.len() {
            return positions.len();
        }
        let reach = DVec3::splat(0.5 * self.near.skin());
        let within = |p: DVec3, a: &Aabb| p.cmpge(a.min - reach).all() && p.cmple(a.max + reach).all();
        self.escaped.clear();
        self.escaped.extend(
            positions.iter().zip(start).zip(&self.anchors).map(|((&p, &p0), a)| !(within(p, a) && within(p0, a))),
        );
        self.escaped.iter().filter(|&&e| e).count()
    }

    /// Finds the plane groups, the clusters and the near pairs of vertices and edges again, every vertex anchored
    /// at its path over this step (one grouping serves both lists).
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
        self.anchors.clear();
        self.anchors.extend(positions.iter().zip(start).map(|(&p, &p0)| Aabb { min: p.min(p0), max: p.max(p0) }));
        // A face's box over the step is its corners' paths' box, grown by the thickness: its anchor box.
        self.face_anchors.clone_from(&self.boxes);
        let anchors = &self.anchors;
        self.near.rebuild(anchors.iter().copied(), &self.bvh, &self.cluster_group);
        let edge_anchors = self.edges.iter().map(|&[a, b]| anchors[a as usize].union(anchors[b as usize]));
        self.edge_near.rebuild(edge_anchors, &self.bvh, &self.cluster_group);
        self.requeries = 0;
        self.fresh_entries = self.near.len() + self.edge_near.len();
    }

    /// Finds the near pairs again where they can have changed, after [`Contact::mark_escaped`] found some vertices
    /// past their reach: those vertices get their path over this step as anchor box, their faces' anchor boxes grow
    /// to hold their corners' (between rebuilds they only grow) and the BVH's boxes follow (same tree, same
    /// clusters, same plane groups). Asked again are the items of those vertices and every item whose reach meets
    /// a cluster whose box grew and that it does not list: while the boxes only grow, an item whose reach met a
    /// cluster's box before lists it already.
    fn requery_near(&mut self, positions: &[DVec3], start: &[DVec3]) {
        for (v, _) in self.escaped.iter().enumerate().filter(|(_, e)| **e) {
            let (p, p0) = (positions[v], start[v]);
            self.anchors[v] = Aabb { min: p.min(p0), max: p.max(p0) };
        }
        let faces = self.face_anchors.len();
        self.face_escaped.clear();
        self.face_escaped.resize(faces, false);
        for v in (0..self.escaped.len()).filter(|&v| self.escaped[v]) {
            let run = self.vertex_faces_start[v] as usize..self.vertex_faces_start[v + 1] as usize;
            self.vertex_faces[run].iter().for_each(|&f| self.face_escaped[f as usize] = true);
        }
        let margin = DVec3::splat(self.thickness);
        self.cluster_grown.clear();
        self.cluster_grown.resize(self.bvh.cluster_count(), false);
        let mut grown = false;
        for f in (0..faces).filter(|&f| self.face_escaped[f]) {
            let corners = self.face(f).iter().fold(Aabb::EMPTY, |b, &v| b.union(self.anchors[v as usize]));
            let anchor = self.face_anchors[f].union(Aabb { min: corners.min - margin, max: corners.max + margin });
            if anchor != self.face_anchors[f] {
                self.face_anchors[f] = anchor;
                // Marked for now where the face grew; kept below where the cluster's box grew with it.
                self.cluster_grown[self.bvh.cluster_of(f)] = true;
                grown = true;
            }
        }
        let mut reach = Aabb::EMPTY;
        if grown {
            let before: Vec<(usize, Aabb)> = (0..self.cluster_grown.len())
                .filter(|&c| self.cluster_grown[c])
                .map(|c| (c, self.bvh.cluster_box(c)))
                .collect();
            self.bvh.refit(&self.face_anchors);
            for (c, was) in before {
                let now = self.bvh.cluster_box(c);
                self.cluster_grown[c] = now != was;
                if now != was {
                    reach = reach.union(now);
                }
            }
        }
        // Only an item whose reach meets a grown cluster's box can have missed one.
        let skin = DVec3::splat(self.near.skin());
        let reach = Aabb { min: reach.min - skin, max: reach.max + skin };
        let anchors = &self.anchors;
        let mut vertices_again = std::mem::take(&mut self.vertices_again);
        vertices_again.clone_from(&self.escaped);
        self.near.mark_missing(&mut vertices_again, |v| anchors[v], &reach, &self.bvh, &self.cluster_grown);
        let edge_anchor = |k: usize| {
            let [a, b] = self.edges[k];
            anchors[a as usize].union(anchors[b as usize])
        };
        let mut edges_again = std::mem::take(&mut self.edges_again);
        edges_again.clear();
        edges_again.extend(self.edges.iter().map(|&[a, b]| self.escaped[a as usize] || self.escaped[b as usize]));
        self.edge_near.mark_missing(&mut edges_again, edge_anchor, &reach, &self.bvh, &self.cluster_grown);
        let again = vertices_again.iter().chain(&edges_again).filter(|&&a| a).count();
        (self.vertices_again, self.edges_again) = (vertices_again, edges_again);
        if 2 * again > self.vertices_again.len() + self.edges_again.len() {
            // Most items asked again: as costly as finding everything again, which also clusters anew.
            return self.rebuild_near(positions, start);
        }
        let (vertices_again, edges_again) = (&self.vertices_again, &self.edges_again);
        let (mut near, mut edge_near) = (std::mem::take(&mut self.near), std::mem::take(&mut self.edge_near));
        near.requery(vertices_again, |v| self.anchors[v], &self.bvh, &self.cluster_group);
        edge_near.requery(edges_again, edge_anchor, &self.bvh, &self.cluster_group);
        (self.near, self.edge_near) = (near, edge_near);
        self.requeries += 1;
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
        let (mut total, mut skipped, mut requeried, mut requeries_before) = (0, 0, 0, 0);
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
            if step % 50 == 10 {
                // One corner swung far: its faces come over vertices that listed none of their clusters.
                let v = (step / 50 * 11 + 3) % moved.len();
                moved[v] += DVec3::new(0.15, 0.1, 0.002);
            }
            let mut reference = moved.clone();
            let pushed = near.project_vertices(&mut moved, &start, &fixed);
            let (listed, bvh) = (near.near.clone(), near.bvh.clone());
            requeried += usize::from(near.requeries > requeries_before);
            requeries_before = near.requeries;
            // Every edge lists every face whose box meets its path (the edge pass's reference is the same).
            for (k, &[a, b]) in near.edges.iter().enumerate() {
                let ends = [a as usize, b as usize];
                let path = Aabb::around(ends.iter().flat_map(|&v| [moved[v], start[v]]), 0.0);
                for f in (0..near.boxes.len()).filter(|&f| near.boxes[f].meets(&path)) {
                    assert!(near.edge_near.lists(k, near.bvh.cluster_of(f)), "step {step}: edge {k}, face {f}");
                }
            }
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
        assert!(requeried > 5, "steps past the skin that move a few vertices only should ask again: {requeried}");
    }

    /// Every vertex and edge lists every face whose box over the step (grown by the thickness) meets its path over
    /// the step: the pairs a pass must test. Positions as the step handed them in (a pass's own pushes are the
    /// next step's to check).
    fn assert_lists_every_meeting_pair(c: &Contact, positions: &[DVec3], start: &[DVec3], step: usize) {
        let path =
            |ends: &[u32]| Aabb::around(ends.iter().flat_map(|&v| [positions[v as usize], start[v as usize]]), 0.0);
        let faces = c.face_start.len() - 1;
        let boxes: Vec<Aabb> = (0..faces)
            .map(|f| {
                let b = path(c.face(f));
                Aabb { min: b.min - DVec3::splat(c.thickness), max: b.max + DVec3::splat(c.thickness) }
            })
            .collect();
        for v in 0..positions.len() {
            let path = path(&[v as u32]);
            for f in (0..faces).filter(|&f| boxes[f].meets(&path)) {
                assert!(c.near.lists(v, c.bvh.cluster_of(f)), "step {step}: vertex {v} misses face {f}");
            }
        }
        for (k, ends) in c.edges.iter().enumerate() {
            let path = path(ends);
            for f in (0..faces).filter(|&f| boxes[f].meets(&path)) {
                assert!(c.edge_near.lists(k, c.bvh.cluster_of(f)), "step {step}: edge {k} misses face {f}");
            }
        }
    }

    #[test]
    fn pairs_asked_again_for_what_moved_hold_every_pair_that_meets() {
        // An 8×8 grid folded in half: two layers of 32 faces, so a flap can slide over cells it listed nothing of.
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for t in (1..8).map(|i| i as f64 / 8.0) {
            doc.apply(Op::crease([t, -0.1], [t, 1.1], crate::Layers::All)).expect("crease");
            doc.apply(Op::crease([-0.1, t], [1.1, t], crate::Layers::All)).expect("crease");
        }
        let op = Op::Fold {
            at: [0.5, 0.9],
            angle: 180.0,
            axis: Some([[0.0, 0.5], [1.0, 0.5]]),
            layers: crate::Layers::All,
            unfold: false,
        };
        doc.apply(op).expect("fold");
        let mesh = doc.model().mesh.clone();
        let mut c = Contact::new(&mesh, 0.001).expect("stacked");
        let mut start = mesh.world_positions();
        let fixed = vec![false; start.len()];
        // The upper layer's own vertices: those of the sheet's half that turned over (the fold line's stay below).
        let top: Vec<usize> = mesh.vertices().filter(|(_, p)| p.sheet.y > 0.5 + 1e-9).map(|(v, _)| v.index()).collect();
        let (mut requeried, mut before) = (0, 0);
        for step in 0..120 {
            let mut moved = start.clone();
            match step % 4 {
                // One corner swung far over its neighbours' cells.
                0 => moved[(step * 7 + 5) % start.len()] += DVec3::new(0.2, 0.15, 0.003),
                // A row of the upper layer slides a skin and more.
                1 => top.iter().filter(|&&v| v % 3 == step % 3).for_each(|&v| moved[v].x += 0.013),
                // Everything creeps (no pairs found again).
                2 => moved.iter_mut().for_each(|p| p.y += 1e-4),
                _ => top.iter().step_by(5).for_each(|&v| moved[v] += DVec3::new(-0.03, 0.02, 0.0)),
            }
            let handed = moved.clone();
            c.project(&mut moved, &start, &fixed);
            assert_lists_every_meeting_pair(&c, &handed, &start, step);
            requeried += usize::from(c.requeries > before);
            before = c.requeries;
            start = moved;
        }
        assert!(requeried > 40, "most steps past the skin should ask again, not build anew: {requeried}");
    }
}
