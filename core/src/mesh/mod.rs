//! Floor 2: the folded sheet as a mesh: vertices with a sheet point and a world position, edges with their
//! assignment, convex faces; its invariants, picks, and what every edge is now.

mod assignment;
mod edge_folds;
pub mod ids;
pub mod pick;
mod validate;

use std::collections::HashMap;

use glam::{DVec2, DVec3};

pub use assignment::{Assignment, PlannedLine};
pub use edge_folds::{EdgeFold, edge_folds, pattern_folds, positions_in, stacks_in};
pub use ids::{EdgeId, Edges, FaceId, Faces, Id, IdVec, VertexId, Vertices};
pub use validate::MeshError;

use crate::geometry::arrangement::{PlanarSheet, SheetEdgeKind};
use crate::geometry::{FaceMap, bounds, convex_pieces, newell, signed_area};

/// A material point of the paper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Where the point is on the unfolded sheet; never changes.
    pub sheet: DVec2,
    /// Where the point is now, in world space.
    pub world: DVec3,
}

/// What an edge is on the sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EdgeKind {
    /// On the sheet's outline; one face.
    Border,
    /// Made by a crease stroke; two faces; may fold.
    Crease,
    /// Splits a non-convex sheet into convex faces; two faces; never folds.
    Facet,
}

/// An edge between two vertices, shared by the faces on either side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub ends: [VertexId; 2],
    pub kind: EdgeKind,
    /// The step (0-based) whose crease made this edge; `None` for border and facet edges, and for the creases
    /// the sheet came with (`paper.creases`), which exist before step 1.
    pub born_step: Option<usize>,
    /// For a crease the sheet came with: what the crease pattern means it to become (M, V, F or U). Crease
    /// patterns show it while the crease is still flat. `None` for every other edge.
    pub planned: Option<Assignment>,
    /// For a planned crease the pattern folds short of flat: its fold angle (degrees, valley positive; an
    /// imported `edges_foldAngle`, an SVG line's opacity). `None` for a flat fold and for every other edge.
    pub planned_angle_deg: Option<f64>,
}

/// A convex face, its vertices counter-clockwise in sheet space (its normal is the front side).
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    pub vertices: Vec<VertexId>,
    /// Stack hint: among faces lying in the same place, the higher value is nearer the viewer.
    /// A stand-in for the layer order of the contact work; folds and turns keep it as paper would.
    pub stack: i64,
}

/// The two faces beside an edge; `left` walks the edge from `ends[0]` to `ends[1]` counter-clockwise.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EdgeFaces {
    pub left: Option<FaceId>,
    pub right: Option<FaceId>,
}

/// The mesh of a sheet. Elements are only ever added, so ids stay valid.
#[derive(Clone, Debug)]
pub struct Mesh {
    vertices: Vertices<Vertex>,
    edges: Edges<Edge>,
    faces: Faces<Face>,
    edge_by_ends: HashMap<(VertexId, VertexId), EdgeId>,
    outline: Vec<DVec2>,
    size: f64,
}

impl Mesh {
    /// The flat sheet lying in z = 0 with (x, y) = (u, v): one face, or convex pieces for a non-convex outline.
    /// `outline` must be simple and counter-clockwise (see [`crate::PaperSpec::outline`]).
    pub fn from_outline(outline: &[DVec2]) -> Self {
        let (min, max) = bounds(outline.iter().copied());
        let mut mesh = Self {
            vertices: outline.iter().map(|&p| Vertex { sheet: p, world: p.extend(0.0) }).collect(),
            edges: Edges::new(),
            faces: Faces::new(),
            edge_by_ends: HashMap::new(),
            outline: outline.to_vec(),
            size: (max - min).max_element(),
        };
        let n = outline.len();
        for i in 0..n {
            mesh.add_edge(VertexId::from_index(i), VertexId::from_index((i + 1) % n), EdgeKind::Border, None);
        }
        for piece in convex_pieces(outline) {
            let ids: Vec<VertexId> = piece.iter().map(|&i| VertexId::from_index(i)).collect();
            for k in 0..ids.len() {
                let (a, b) = (ids[k], ids[(k + 1) % ids.len()]);
                if mesh.edge_between(a, b).is_none() {
                    mesh.add_edge(a, b, EdgeKind::Facet, None);
                }
            }
            mesh.faces.push(Face { vertices: ids, stack: 0 });
        }
        mesh
    }

    /// The flat sheet of a planarised crease pattern (see [`crate::PaperSpec::mesh`]): its border, its creases
    /// (kind `Crease`, no `born_step`, with their planned assignment), facet edges and convex faces as given.
    pub(crate) fn from_planar(outline: &[DVec2], sheet: &PlanarSheet<PlannedLine>) -> Self {
        let (min, max) = bounds(outline.iter().copied());
        let mut mesh = Self {
            vertices: sheet.points.iter().map(|&p| Vertex { sheet: p, world: p.extend(0.0) }).collect(),
            edges: Edges::new(),
            faces: Faces::new(),
            edge_by_ends: HashMap::new(),
            outline: outline.to_vec(),
            size: (max - min).max_element(),
        };
        for e in &sheet.edges {
            let [a, b] = e.ends.map(VertexId::from_index);
            let id = match e.kind {
                SheetEdgeKind::Border => mesh.add_edge(a, b, EdgeKind::Border, None),
                SheetEdgeKind::Facet => mesh.add_edge(a, b, EdgeKind::Facet, None),
                SheetEdgeKind::Crease(_) => mesh.add_edge(a, b, EdgeKind::Crease, None),
            };
            if let SheetEdgeKind::Crease(planned) = e.kind {
                mesh.edges[id].planned = Some(planned.assignment);
                mesh.edges[id].planned_angle_deg = planned.angle_deg;
            }
        }
        for face in &sheet.faces {
            mesh.faces.push(Face { vertices: face.iter().map(|&v| VertexId::from_index(v)).collect(), stack: 0 });
        }
        mesh
    }

    /// The sheet's extent (largest side of its bounding box), the unit of every relative tolerance.
    pub fn size(&self) -> f64 {
        self.size
    }
    /// The sheet outline, counter-clockwise.
    pub fn outline(&self) -> &[DVec2] {
        &self.outline
    }
    pub fn vertex_count(&self) -> usize {
        self.vertices.len()
    }
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }
    pub fn vertex(&self, id: VertexId) -> &Vertex {
        &self.vertices[id]
    }
    pub fn edge(&self, id: EdgeId) -> &Edge {
        &self.edges[id]
    }
    pub fn face(&self, id: FaceId) -> &Face {
        &self.faces[id]
    }
    pub fn vertices(&self) -> impl Iterator<Item = (VertexId, &Vertex)> {
        self.vertices.iter()
    }
    pub fn edges(&self) -> impl Iterator<Item = (EdgeId, &Edge)> {
        self.edges.iter()
    }
    pub fn faces(&self) -> impl Iterator<Item = (FaceId, &Face)> {
        self.faces.iter()
    }
    pub fn face_ids(&self) -> impl Iterator<Item = FaceId> + use<> {
        self.faces.ids()
    }

    /// The edge joining two vertices, in either order.
    pub fn edge_between(&self, a: VertexId, b: VertexId) -> Option<EdgeId> {
        self.edge_by_ends.get(&ordered(a, b)).copied()
    }

    /// World positions of every vertex, indexed by vertex id (the solvers' working copy).
    pub fn world_positions(&self) -> Vec<DVec3> {
        self.vertices.values().map(|v| v.world).collect()
    }

    /// Writes back world positions taken with [`Mesh::world_positions`].
    pub fn set_world_positions(&mut self, positions: &[DVec3]) {
        for (v, &p) in self.vertices.values_mut().zip(positions) {
            v.world = p;
        }
    }

    pub fn set_world(&mut self, id: VertexId, world: DVec3) {
        self.vertices[id].world = world;
    }

    pub fn set_stack(&mut self, id: FaceId, stack: i64) {
        self.faces[id].stack = stack;
    }

    /// A face's corners in sheet space.
    pub fn face_sheet(&self, id: FaceId) -> Vec<DVec2> {
        self.faces[id].vertices.iter().map(|v| self.vertex(*v).sheet).collect()
    }

    /// A face's corners in world space.
    pub fn face_world(&self, id: FaceId) -> Vec<DVec3> {
        self.faces[id].vertices.iter().map(|v| self.vertex(*v).world).collect()
    }

    /// The face's sheet-to-world map, `None` for a face without area.
    pub fn face_map(&self, id: FaceId) -> Option<FaceMap> {
        FaceMap::new(&self.face_sheet(id), &self.face_world(id))
    }

    /// The unit normal of the face's front side in world space (Newell's method), zero for a degenerate face.
    pub fn face_normal(&self, id: FaceId) -> DVec3 {
        newell(self.faces[id].vertices.iter().map(|v| self.vertex(*v).world)).normalize_or_zero()
    }

    /// The face's sheet area.
    pub fn face_area(&self, id: FaceId) -> f64 {
        signed_area(&self.face_sheet(id))
    }

    /// For every edge, the faces on either side.
    pub fn edge_faces(&self) -> Vec<EdgeFaces> {
        let mut sides = vec![EdgeFaces::default(); self.edges.len()];
        for (fid, face) in self.faces() {
            let n = face.vertices.len();
            for k in 0..n {
                let (a, b) = (face.vertices[k], face.vertices[(k + 1) % n]);
                if let Some(e) = self.edge_between(a, b) {
                    let side = &mut sides[e.index()];
                    if self.edges[e].ends[0] == a {
                        side.left = Some(fid);
                    } else {
                        side.right = Some(fid);
                    }
                }
            }
        }
        sides
    }

    /// Adds an edge and returns its id.
    pub(crate) fn add_edge(&mut self, a: VertexId, b: VertexId, kind: EdgeKind, born_step: Option<usize>) -> EdgeId {
        let id = self.edges.push(Edge { ends: [a, b], kind, born_step, planned: None, planned_angle_deg: None });
        self.edge_by_ends.insert(ordered(a, b), id);
        id
    }

    /// Puts a new vertex on `edge` at parameter `t` from `ends[0]`, splitting the edge in two (both halves keep its
    /// kind, step and plan) and inserting the vertex into every face that uses the edge, so no T-junction appears.
    pub(crate) fn split_edge(&mut self, edge: EdgeId, t: f64) -> VertexId {
        let Edge { ends: [a, b], kind, born_step, planned, planned_angle_deg } = self.edges[edge];
        let (va, vb) = (self.vertices[a], self.vertices[b]);
        let m = self.vertices.push(Vertex { sheet: va.sheet.lerp(vb.sheet, t), world: va.world.lerp(vb.world, t) });
        self.edge_by_ends.remove(&ordered(a, b));
        self.edges[edge].ends = [a, m];
        self.edge_by_ends.insert(ordered(a, m), edge);
        let half = self.add_edge(m, b, kind, born_step);
        self.edges[half].planned = planned;
        self.edges[half].planned_angle_deg = planned_angle_deg;
        for face in self.faces.values_mut() {
            let n = face.vertices.len();
            if let Some(k) = (0..n).find(|&k| {
                let (p, q) = (face.vertices[k], face.vertices[(k + 1) % n]);
                (p == a && q == b) || (p == b && q == a)
            }) {
                face.vertices.insert(k + 1, m);
            }
        }
        m
    }

    /// Splits a face along the chord between its corners at positions `i` and `j` (not adjacent), adding a crease
    /// edge made in `born_step`. The part from `i` to `j` keeps the face's id; the rest becomes a new face.
    pub(crate) fn split_face(&mut self, face: FaceId, i: usize, j: usize, born_step: usize) -> FaceId {
        let (i, j) = (i.min(j), i.max(j));
        let old = &self.faces[face];
        let stack = old.stack;
        let first: Vec<VertexId> = old.vertices[i..=j].to_vec();
        let mut second: Vec<VertexId> = old.vertices[j..].to_vec();
        second.extend_from_slice(&old.vertices[..=i]);
        let (a, b) = (old.vertices[i], old.vertices[j]);
        self.faces[face].vertices = first;
        let new_id = self.faces.push(Face { vertices: second, stack });
        self.add_edge(a, b, EdgeKind::Crease, Some(born_step));
        new_id
    }
}

fn ordered(a: VertexId, b: VertexId) -> (VertexId, VertexId) {
    if a <= b { (a, b) } else { (b, a) }
}
