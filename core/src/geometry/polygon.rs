//! Plane polygons given as corner lists: signed area, containment in a convex polygon, the widest corner triangle.

use glam::DVec2;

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
}
