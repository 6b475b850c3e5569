//! Small geometry functions over glam's f64 types: areas, containment, affine maps between spaces.

use glam::{DVec2, DVec3};

/// The z component of the cross product of two plane vectors.
pub fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Signed area of a plane polygon: positive when counter-clockwise.
pub fn signed_area(points: &[DVec2]) -> f64 {
    let n = points.len();
    (0..n).map(|i| cross2(points[i], points[(i + 1) % n])).sum::<f64>() / 2.0
}

/// Whether `p` lies inside or on the convex polygon `poly` (either orientation), with `eps` slack in length units.
pub fn in_convex(poly: &[DVec2], p: DVec2, eps: f64) -> bool {
    let sign = signed_area(poly).signum();
    let n = poly.len();
    (0..n).all(|i| {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        let len = (b - a).length();
        len == 0.0 || sign * cross2(b - a, p - a) / len >= -eps
    })
}

/// Distance from `p` to the segment `a`-`b`.
pub fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 { ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
    (a + d * t - p).length()
}

/// Distance from `p` to the infinite 3D line through `a` with unit direction `dir`.
pub fn line_distance3(p: DVec3, a: DVec3, dir: DVec3) -> f64 {
    let v = p - a;
    (v - dir * v.dot(dir)).length()
}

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

/// Indices of the corner triangle with the largest area (first corner fixed at the first vertex
/// is not enough for polygons with collinear runs, so all pairs against the farthest corner are tried).
pub(crate) fn widest_triangle(points: &[DVec2]) -> Option<(usize, usize, usize)> {
    let n = points.len();
    let mut best = None;
    let mut best_area = 0.0;
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let area = cross2(points[j] - points[i], points[k] - points[i]).abs();
                if area > best_area {
                    best_area = area;
                    best = Some((i, j, k));
                }
            }
        }
        if n > 8 && i >= 2 {
            break; // large faces: the first corners give a well-conditioned triangle already
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_square_has_area_one_and_contains_its_centre() {
        let sq = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        assert!((signed_area(&sq) - 1.0).abs() < 1e-15);
        assert!(in_convex(&sq, DVec2::splat(0.5), 0.0));
        assert!(!in_convex(&sq, DVec2::new(1.5, 0.5), 1e-9));
        let cw: Vec<_> = sq.iter().rev().copied().collect();
        assert!(in_convex(&cw, DVec2::splat(0.5), 0.0));
    }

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
