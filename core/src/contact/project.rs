//! The contact projection of the default solver: every step, a vertex that came within the paper's thickness of
//! a face it lies over (or passed through it) is pushed back out along that face's normal, to the side it was on.
//!
//! ## What a step costs
//! A step refits the face boxes, normals and planes, then tests each vertex that moved against the faces listed
//! near it ([`super::near`]: built with the BVH, rebuilt only once something has moved more than half
//! [`CONTACT_SKIN`]). Two things keep that cheap without testing less than every pair whose boxes meet:
//! - **a vertex that did not move in the step is never pushed**, whatever its faces did: its distance to a face's
//!   plane is the same at the start of the step and now (both are read against the face as it lies now), so it
//!   keeps its side and its clearance. Those vertices (the settled part of a stack) are skipped outright;
//! - a listed pair is first judged by its two plane distances alone (a few multiplications on flat arrays); the
//!   box and outline tests run only for the rare pair that came too close or crossed.
//!
//! Testing only the layer just above and below a vertex (and relying on the order being transitive) is *not*
//! done: it holds only where the neighbour layer covers the vertex and the rest of the layer, and a small layer
//! between two large ones (a flap tucked on a corner) would let a vertex beside it pass through the far layer.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use glam::DVec3;

use super::bvh::{Aabb, Bvh};
use super::near::NearPairs;
use crate::layers::stacking;
use crate::mesh::Mesh;
use crate::tolerance::STACK_EPS;

/// How far (times the sheet size, per axis) the vertices may move in all before the near pairs are found again.
/// Larger lists more pairs per step; smaller rebuilds more often (a rebuild costs about one unlisted step).
pub const CONTACT_SKIN: f64 = 0.01;

/// The contact state of one mesh topology: faces, the BVH, the near pairs and the side every stacked vertex keeps.
#[derive(Clone, Debug)]
pub struct Contact {
    face_start: Vec<u32>,
    face_verts: Vec<u32>,
    /// Every edge of a face once, as its two vertices (for [`Contact::project_edges`]).
    pub(super) edges: Vec<[u32; 2]>,
    /// Per vertex, the faces it is the first corner of (whose plane offsets move with it): runs in `first_of`.
    first_of_start: Vec<u32>,
    first_of: Vec<u32>,
    /// For a vertex of a layer and a face of its stack that it is not a corner of: the side (±1, along that face's
    /// normal) the order puts it on.
    stacked_side: SideMap,
    pub(super) thickness: f64,
    pub(super) coplanar: f64,
    /// Per face: its box grown by the thickness, and its plane.
    pub(super) boxes: Vec<Aabb>,
    pub(super) planes: Vec<Plane>,
    /// Over the faces' boxes; refitted only when the near pairs (or the edges' faces) are found again.
    pub(super) bvh: Bvh,
    near: NearPairs,
    /// The near pairs of the edges (entries by index into `edges`), built on the first drag step.
    pub(super) edge_near: NearPairs,
}

impl Contact {
    /// The contact of `mesh` as it lies now, keeping faces `thickness` (sheet units) apart. `None` when no two faces
    /// that are not neighbours lie near each other (a sheet with nothing stacked or folded over: no cost per step).
    pub fn new(mesh: &Mesh, thickness: f64) -> Option<Self> {
        let positions = mesh.world_positions();
        let (face_start, face_verts) = face_runs(mesh);
        let (first_of_start, first_of) = first_corner_runs(&face_start, &face_verts, positions.len());
        let edges = face_edges(&face_start, &face_verts);
        let mut contact = Contact {
            face_start,
            face_verts,
            edges,
            first_of_start,
            first_of,
            stacked_side: stacked_sides(mesh, &positions),
            thickness,
            coplanar: STACK_EPS * mesh.size(),
            boxes: Vec::new(),
            planes: Vec::new(),
            bvh: Bvh::default(),
            near: NearPairs::new(CONTACT_SKIN * mesh.size()),
            edge_near: NearPairs::new(CONTACT_SKIN * mesh.size()),
        };
        contact.refit(&positions);
        contact.bvh = Bvh::build(&contact.boxes);
        contact.has_near_pairs(&positions).then_some(contact)
    }

    pub(super) fn face(&self, f: usize) -> &[u32] {
        &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize]
    }

    pub(super) fn is_corner(&self, v: usize, f: usize) -> bool {
        self.face(f).contains(&(v as u32))
    }

    /// Face boxes (grown by the thickness) and planes from the current positions.
    pub(super) fn refit(&mut self, positions: &[DVec3]) {
        let faces = self.face_start.len() - 1;
        self.boxes.clear();
        self.planes.clear();
        let margin = DVec3::splat(self.thickness);
        for f in 0..faces {
            let verts = &self.face_verts[self.face_start[f] as usize..self.face_start[f + 1] as usize];
            let (bounds, n) = box_and_normal(verts, positions);
            self.boxes.push(Aabb { min: bounds.min - margin, max: bounds.max + margin });
            let offset = verts.first().map_or(0.0, |&a| n.dot(positions[a as usize]));
            self.planes.push(Plane { normal: n, offset });
        }
    }

    /// Whether any vertex lies in the box of a face it is not a corner of.
    fn has_near_pairs(&self, positions: &[DVec3]) -> bool {
        positions.iter().enumerate().any(|(v, &p)| {
            let mut near = false;
            self.bvh.query(&Aabb { min: p, max: p }, &self.boxes, |f| near |= !self.is_corner(v, f));
            near
        })
    }

    /// How many (vertex, face) pairs the near list holds now (the most a step tests).
    pub fn near_pair_count(&self) -> usize {
        self.near.len()
    }

    /// How many (edge, face) pairs the edge pass's near list holds now (the most a drag step's edge pass tests).
    pub fn near_edge_pair_count(&self) -> usize {
        self.edge_near.len()
    }

    /// One contact pass: refits to `positions`, then pushes every free vertex that came within the thickness of a
    /// face it lies over (or crossed it since `start`, the positions at the start of the step) back to the side it
    /// was on. Returns how many vertices were pushed. Allocates nothing unless the near pairs are rebuilt.
    pub fn project(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        // Unmoved, a vertex keeps its distance to every plane: nothing to push (see the module docs).
        let moved = |v: usize| !fixed[v] && positions[v] != start[v];
        if !(0..positions.len()).any(moved) {
            return 0;
        }
        self.refit(positions);
        if !self.near.covers(positions, start) {
            self.rebuild_near(positions, start);
        }
        let mut pushed = 0;
        for v in 0..positions.len() {
            if fixed[v] || positions[v] == start[v] {
                continue;
            }
            pushed += self.project_vertex(v, positions, start[v]);
        }
        pushed
    }

    fn rebuild_near(&mut self, positions: &[DVec3], start: &[DVec3]) {
        self.bvh.refit(&self.boxes);
        let mut near = std::mem::take(&mut self.near);
        let side = |v: usize, f: usize| self.stacked_side.get(&pair_key(v as u32, f as u32)).copied().unwrap_or(0.0);
        let paths = positions.iter().zip(start).map(|(&p, &p0)| Aabb { min: p.min(p0), max: p.max(p0) });
        near.rebuild(positions, paths, &self.bvh, &self.boxes, |v, f| self.is_corner(v, f), side);
        self.near = near;
    }

    /// Tests vertex `v` (at `p0` when the step began) against its near faces in turn, pushing it out of each it
    /// came too close to; returns how many pushes it took.
    fn project_vertex(&mut self, v: usize, positions: &mut [DVec3], p0: DVec3) -> usize {
        let path = Aabb { min: positions[v].min(p0), max: positions[v].max(p0) };
        let run = self.near.run(v);
        let mut pushed = 0;
        let mut next = run.start;
        while let Some(entry) = self.first_close(next..run.end, positions[v], p0) {
            next = entry + 1;
            let f = self.near.face(entry);
            let (p, n) = (positions[v], self.planes[f].normal);
            let (d, d0) = (self.planes[f].distance(p), self.planes[f].distance(p0));
            let Some((side, clearance)) = self.keep(d, d0, self.near.side(entry)) else { continue };
            if side * d >= clearance - self.coplanar
                || !path.meets(&self.boxes[f])
                || !self.lies_over(f, p, n, positions)
            {
                continue;
            }
            positions[v] += n * (side * (clearance - side * d));
            self.moved_corner(v, positions[v]);
            pushed += 1;
        }
        pushed
    }

    /// The first of `entries` whose face vertex at `p` (at `p0` when the step began) may have to be pushed from:
    /// it left the plane it was in, or came nearer than its clearance to the side it was on. The hot loop of a step:
    /// two plane distances per pair, nothing else.
    fn first_close(&self, entries: std::ops::Range<usize>, p: DVec3, p0: DVec3) -> Option<usize> {
        let (coplanar, thickness) = (self.coplanar, self.thickness);
        let faces = self.near.faces(entries.clone());
        let k = faces.iter().position(|&f| {
            let plane = &self.planes[f as usize];
            let (d, d0) = (plane.distance(p), plane.distance(p0));
            if d0.abs() <= coplanar { d.abs() > coplanar } else { d0.signum() * d < thickness.min(d0.abs()) - coplanar }
        })?;
        Some(entries.start + k)
    }

    /// The side (±1 along the face's normal) a vertex at plane distance `d` (`d0` when the step began) must keep,
    /// and how far clear of the plane; `None` when it keeps none (still in the plane of its stack, or stacked
    /// beside the face: `stacked_side` 0).
    fn keep(&self, d: f64, d0: f64, stacked_side: f64) -> Option<(f64, f64)> {
        if d0.abs() > self.coplanar {
            return Some((d0.signum(), self.thickness.min(d0.abs())));
        }
        (d.abs() > self.coplanar && stacked_side != 0.0).then_some((stacked_side, 0.0))
    }

    /// After a push of vertex `v` to `p`: the planes of the faces it is the first corner of move with it.
    pub(super) fn moved_corner(&mut self, v: usize, p: DVec3) {
        let run = self.first_of_start[v] as usize..self.first_of_start[v + 1] as usize;
        for &f in &self.first_of[run] {
            let plane = &mut self.planes[f as usize];
            plane.offset = plane.normal.dot(p);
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

/// A face's plane: `normal · x = offset` (world space; the normal unit, or zero for a face without area).
#[derive(Clone, Copy, Debug)]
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

/// The box and the unit normal (Newell, as [`crate::layers::polygon_normal`]; zero without area) of a face with corners `verts`.
fn box_and_normal(verts: &[u32], positions: &[DVec3]) -> (Aabb, DVec3) {
    let mut bounds = Aabb::EMPTY;
    let mut newell = DVec3::ZERO;
    let mut prev = verts.last().map_or(DVec3::ZERO, |&v| positions[v as usize]);
    for &v in verts {
        let p = positions[v as usize];
        bounds = Aabb { min: bounds.min.min(p), max: bounds.max.max(p) };
        newell += prev.cross(p);
        prev = p;
    }
    (bounds, newell.normalize_or_zero())
}

/// The stacked sides by [`pair_key`]: looked up once per near pair whenever the pairs are found again, so hashed
/// with one multiplication rather than SipHash (the keys are our own indices, not input an attacker picks).
type SideMap = HashMap<u64, f64, BuildHasherDefault<PairHasher>>;

/// A (vertex, face) pair as one key.
fn pair_key(v: u32, f: u32) -> u64 {
    (u64::from(v) << 32) | u64::from(f)
}

/// Fibonacci hashing of a `u64` key: spreads the key's bits into the high bits the table reads.
#[derive(Default)]
struct PairHasher(u64);

impl Hasher for PairHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.write_u64(u64::from(b)));
    }

    fn write_u64(&mut self, key: u64) {
        self.0 = (self.0 ^ key).wrapping_mul(0x9e37_79b9_7f4a_7c15).rotate_left(29);
    }
}

/// Every edge of a face once, as its two vertices, the lower index first.
fn face_edges(face_start: &[u32], face_verts: &[u32]) -> Vec<[u32; 2]> {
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
fn face_runs(mesh: &Mesh) -> (Vec<u32>, Vec<u32>) {
    let mut face_start = Vec::with_capacity(mesh.face_count() + 1);
    let mut face_verts = Vec::new();
    for (_, face) in mesh.faces() {
        face_start.push(face_verts.len() as u32);
        face_verts.extend(face.vertices.iter().map(|v| v.0));
    }
    face_start.push(face_verts.len() as u32);
    (face_start, face_verts)
}

/// Per vertex, the faces whose first corner it is, as runs: `(run starts, one more than vertices; faces)`.
fn first_corner_runs(face_start: &[u32], face_verts: &[u32], vertices: usize) -> (Vec<u32>, Vec<u32>) {
    let faces = face_start.len().saturating_sub(1);
    let first = |f: usize| (face_start[f] < face_start[f + 1]).then(|| face_verts[face_start[f] as usize] as usize);
    let mut start = vec![0u32; vertices + 1];
    (0..faces).filter_map(first).for_each(|v| start[v + 1] += 1);
    for v in 0..vertices {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut of = vec![0u32; faces];
    for f in 0..faces {
        if let Some(v) = first(f) {
            of[fill[v] as usize] = f as u32;
            fill[v] += 1;
        }
    }
    of.truncate(start[vertices] as usize);
    (start, of)
}

/// For every vertex of a layer and every face of its stack it is not a corner of, the side (±1, along that face's
/// normal) the order puts it on.
fn stacked_sides(mesh: &Mesh, positions: &[DVec3]) -> SideMap {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let layers = stacking(mesh, positions, &stacks);
    let mut sides = SideMap::default();
    for &(lo, hi) in &layers.pairs {
        let up = layers.up[lo.index()];
        let side = |f: crate::FaceId, above: bool| {
            let n = mesh.face_normal(f);
            if (n.dot(up) > 0.0) == above { 1.0 } else { -1.0 }
        };
        for v in &mesh.face(hi).vertices {
            sides.insert(pair_key(v.0, lo.0), side(lo, true));
        }
        for v in &mesh.face(lo).vertices {
            sides.insert(pair_key(v.0, hi.0), side(hi, false));
        }
    }
    sides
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

    /// The projection as it was before the near pairs: every moved or unmoved free vertex queried against the BVH
    /// with its path box, every hit tested. The reference the near pairs must agree with.
    fn project_by_bvh(c: &mut Contact, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        c.refit(positions);
        c.bvh.refit(&c.boxes);
        let mut pushed = 0;
        for v in (0..positions.len()).filter(|&v| !fixed[v]) {
            let (p, p0) = (positions[v], start[v]);
            let mut hits = Vec::new();
            c.bvh.query(&Aabb { min: p.min(p0), max: p.max(p0) }, &c.boxes, |f| hits.push(f));
            for f in hits.into_iter().filter(|&f| !c.is_corner(v, f)) {
                let (n, a) = (c.planes[f].normal, positions[c.face(f)[0] as usize]);
                let (p, side) = (positions[v], c.stacked_side.get(&pair_key(v as u32, f as u32)).copied());
                let (d, d0) = (n.dot(p - a), n.dot(p0 - a));
                let Some((side, clearance)) = c.keep(d, d0, side.unwrap_or(0.0)) else { continue };
                if side * d < clearance - c.coplanar && c.lies_over(f, p, n, positions) {
                    positions[v] += n * (side * (clearance - side * d));
                    pushed += 1;
                }
            }
        }
        pushed
    }

    /// A unit sheet creased 4×4 and folded in half twice: four layers of four faces each.
    fn four_layers() -> Mesh {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for t in [0.25, 0.5, 0.75] {
            doc.apply(Op::Crease { from: [t, -0.1], to: [t, 1.1], layers: crate::Layers::All }).expect("crease");
            doc.apply(Op::Crease { from: [-0.1, t], to: [1.1, t], layers: crate::Layers::All }).expect("crease");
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
        let mut total = 0;
        for step in 0..200 {
            // Small steps most of the time, now and then one past the skin (the pairs are found again).
            let scale = if step % 25 == 24 { 0.02 } else { 0.002 };
            let mut moved = start.clone();
            for (v, p) in moved.iter_mut().enumerate() {
                if v % 3 != step % 3 {
                    *p += DVec3::new(random(), random(), random()) * scale;
                }
            }
            let mut reference = moved.clone();
            let pushed = near.project(&mut moved, &start, &fixed);
            assert_eq!(pushed, project_by_bvh(&mut every, &mut reference, &start, &fixed), "step {step}");
            for (p, q) in moved.iter().zip(&reference) {
                assert!((*p - *q).length() < 1e-12, "step {step}: {p} against {q}");
            }
            total += pushed;
            start = moved;
        }
        assert!(total > 100, "the random steps should push often: {total}");
    }
}
