//! A flat model read as a flat-folded state: the plane it lies in, which side of each face is up, and which of
//! two overlapping faces lies above the other.

use std::collections::BTreeMap;

use crate::geometry::tolerance::STACK_EPS;
use crate::layers::stacking;
use crate::mesh::FaceId;
use crate::mesh::Mesh;
use crate::named::NamedFoldError;

/// The flat state of a mesh whose faces all lie in one horizontal plane.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatView {
    /// The height (world z) of the plane the paper lies in.
    pub z: f64,
    /// Per face: whether its back faces the viewer (+z).
    pub flipped: Vec<bool>,
    /// For every pair of overlapping faces `(f, g)` with `f < g`: whether `f` lies above `g`.
    pub above: BTreeMap<(FaceId, FaceId), bool>,
}

impl FlatView {
    /// Reads the mesh; refused when some vertex lies off the plane of the others.
    pub fn read(mesh: &Mesh) -> Result<Self, NamedFoldError> {
        let positions = mesh.world_positions();
        let z = positions.first().map_or(0.0, |p| p.z);
        let eps = STACK_EPS * mesh.size();
        if positions.iter().any(|p| (p.z - z).abs() > eps) {
            return Err(NamedFoldError::NotFlat);
        }
        let flipped = mesh.face_ids().map(|f| mesh.face_normal(f).z < 0.0).collect();
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let mut above = BTreeMap::new();
        for (lower, upper) in stacking(mesh, &positions, &stacks).pairs {
            above.insert(key(lower, upper), upper < lower);
        }
        Ok(Self { z, flipped, above })
    }

    /// Whether `f` lies above `g`, for overlapping faces.
    pub fn is_above(&self, f: FaceId, g: FaceId) -> Option<bool> {
        let v = *self.above.get(&key(f, g))?;
        Some(if f < g { v } else { !v })
    }
}

/// The map key of a pair: the smaller id first.
pub fn key(f: FaceId, g: FaceId) -> (FaceId, FaceId) {
    if f < g { (f, g) } else { (g, f) }
}
