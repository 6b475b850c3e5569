//! The paper as the 3D exports write it (OBJ, STL, glTF): every face of the mesh at its world position, lifted to
//! its layer by the paper's thickness exactly as the renderer draws it ([`crate::layers::Stacking::offsets`]),
//! fanned into triangles (faces are convex), with its front normal and its corners' sheet points (the UVs).
//!
//! The two sides of the paper share their corners: the back is the front's triangles wound the other way, with
//! the normal turned round (what Origami Simulator writes for a double-sided export). The bends the renderer
//! draws round a fold between layers are not part of it (they are pictures, not paper); so a crease between two
//! faces on different layers leaves a gap of the layers' distance.

use glam::{DVec2, DVec3};

use crate::geometry::polygon_normal;
use crate::layers;
use crate::mesh::{Mesh, VertexId};
use crate::model::Model;

/// One corner of one face: which mesh vertex it is, where it is drawn, and its sheet point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    pub vertex: VertexId,
    /// World position, lifted to the face's layer.
    pub position: DVec3,
    /// The face's front normal (unit; +z for a face without area).
    pub normal: DVec3,
    pub sheet: DVec2,
}

/// The paper's faces as triangles over their corners.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Surface {
    /// The corners of every face in mesh order, each face's in its own order.
    pub corners: Vec<Corner>,
    /// The front side's triangles (counter-clockwise seen from the front) as indices into `corners`; the back's
    /// are the same wound the other way.
    pub triangles: Vec<[u32; 3]>,
    /// The sheet's size (its longer side), the unit of welding tolerances.
    pub size: f64,
}

impl Surface {
    /// The model as it is, its stacks `thickness` (sheet units) apart.
    pub fn of_model(model: &Model, thickness: f64) -> Surface {
        let mesh = &model.mesh;
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        Surface::new(mesh, &mesh.world_positions(), &stacks, thickness)
    }

    /// `mesh`'s faces with its vertices at `positions`, stacked by `stacks` (per face) `thickness` apart.
    pub fn new(mesh: &Mesh, positions: &[DVec3], stacks: &[i64], thickness: f64) -> Surface {
        let thickness = if thickness.is_finite() { thickness.max(0.0) } else { 0.0 };
        let offsets = layers::stacking(mesh, positions, stacks).offsets(thickness);
        let mut surface = Surface { size: mesh.size(), ..Surface::default() };
        for (id, face) in mesh.faces() {
            let world: Vec<DVec3> = face.vertices.iter().map(|v| positions[v.index()]).collect();
            let normal = polygon_normal(&world);
            let normal = if normal == DVec3::ZERO { DVec3::Z } else { normal };
            let first = surface.corners.len() as u32;
            for (&vertex, &p) in face.vertices.iter().zip(&world) {
                let sheet = mesh.vertex(vertex).sheet;
                surface.corners.push(Corner { vertex, position: p + offsets[id.index()], normal, sheet });
            }
            let n = face.vertices.len() as u32;
            surface.triangles.extend((1..n.saturating_sub(1)).map(|i| [first, first + i, first + i + 1]));
        }
        surface
    }

    /// The back side's triangles: the front's wound the other way.
    pub fn back_triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        self.triangles.iter().map(|&[a, b, c]| [a, c, b])
    }
}
