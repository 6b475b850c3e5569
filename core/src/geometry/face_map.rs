//! The affine map between a planar polygon's sheet points and its world points.

use glam::{DVec2, DVec3};

use super::lines::cross2;
use super::polygon::widest_triangle;

/// The affine map that carries a face's sheet points to its world points (exact for a rigid, planar face).
#[derive(Clone, Copy, Debug)]
pub struct FaceMap {
    sheet_origin: DVec2,
    sheet_inv: [DVec2; 2],
    world_origin: DVec3,
    world_axes: [DVec3; 2],
}

impl FaceMap {
    /// Builds the map from the face's corners, using the three that span the largest sheet triangle.
    /// Returns `None` for a face without area.
    pub fn new(sheet: &[DVec2], world: &[DVec3]) -> Option<Self> {
        let (i, j, k) = widest_triangle(sheet)?;
        let (e1, e2) = (sheet[j] - sheet[i], sheet[k] - sheet[i]);
        let det = cross2(e1, e2);
        if det.abs() <= f64::MIN_POSITIVE {
            return None;
        }
        // Rows of the inverse of the 2x2 matrix [e1 e2].
        let sheet_inv = [DVec2::new(e2.y, -e2.x) / det, DVec2::new(-e1.y, e1.x) / det];
        Some(Self {
            sheet_origin: sheet[i],
            sheet_inv,
            world_origin: world[i],
            world_axes: [world[j] - world[i], world[k] - world[i]],
        })
    }

    /// The world point of a sheet point of this face.
    pub fn world_of(&self, sheet: DVec2) -> DVec3 {
        let d = sheet - self.sheet_origin;
        let (a, b) = (self.sheet_inv[0].dot(d), self.sheet_inv[1].dot(d));
        self.world_origin + self.world_axes[0] * a + self.world_axes[1] * b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_map_reproduces_corners_and_is_affine() {
        let sheet = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        let world = sheet.map(|p| DVec3::new(p.x, 0.0, p.y)); // the square stood up
        let map = FaceMap::new(&sheet, &world).expect("square has area");
        for (s, w) in sheet.iter().zip(world) {
            assert!((map.world_of(*s) - w).length() < 1e-12);
        }
        assert!((map.world_of(DVec2::new(0.25, 0.5)) - DVec3::new(0.25, 0.0, 0.5)).length() < 1e-12);
    }
}
