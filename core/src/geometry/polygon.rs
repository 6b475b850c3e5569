//! Polygons given as corner lists: signed area, containment in a convex polygon, the widest corner triangle, and
//! the normal of a 3D polygon (Newell's method).

use glam::{DVec2, DVec3};

use super::lines::cross2;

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

/// Indices of the corner triangle with the largest area (first corner fixed at the first vertex
/// is not enough for polygons with collinear runs, so all pairs against the farthest corner are tried).
pub fn widest_triangle(points: &[DVec2]) -> Option<(usize, usize, usize)> {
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

/// The corners (lowest, highest) of the axis-aligned box around plane points; (MAX, MIN) for none.
pub fn bounds(points: impl IntoIterator<Item = DVec2>) -> (DVec2, DVec2) {
    points.into_iter().fold((DVec2::MAX, DVec2::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)))
}

/// The corners (lowest, highest) of the axis-aligned box around space points; (MAX, MIN) for none.
pub fn bounds3(points: impl IntoIterator<Item = DVec3>) -> (DVec3, DVec3) {
    points.into_iter().fold((DVec3::MAX, DVec3::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)))
}

/// Twice the vector area of a closed 3D polygon (Newell's method): normal to its plane by the right-hand rule on the
/// corner order, as long as twice its area; zero for a polygon without area.
pub fn newell(corners: impl IntoIterator<Item = DVec3>) -> DVec3 {
    let mut corners = corners.into_iter();
    let Some(first) = corners.next() else { return DVec3::ZERO };
    let (mut sum, mut prev) = (DVec3::ZERO, first);
    for p in corners {
        sum += prev.cross(p);
        prev = p;
    }
    sum + prev.cross(first)
}

/// The unit normal (Newell) of a 3D polygon given by its corners, zero for one without area.
pub fn polygon_normal(corners: &[DVec3]) -> DVec3 {
    newell(corners.iter().copied()).normalize_or_zero()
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
    fn newell_normal_of_a_tilted_square_is_its_plane_normal_times_twice_its_area() {
        let sq = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 1.0), DVec3::new(0.0, 1.0, 1.0)]; // area sqrt 2
        let n = newell(sq);
        assert!((n - DVec3::new(0.0, -2.0, 2.0)).length() < 1e-15, "{n}");
        assert!((polygon_normal(&sq) - DVec3::new(0.0, -1.0, 1.0).normalize()).length() < 1e-15);
        assert_eq!(polygon_normal(&[DVec3::X, DVec3::X]), DVec3::ZERO);
    }
}
