//! Splitting a simple polygon into convex pieces: ear-clipping triangulation, then Hertel–Mehlhorn merging; where
//! rounding stalls the ear clipping (slivers, lines that nearly meet at one point), triangles by the most convex ear.

use glam::DVec2;

use super::lines::cross2;
use super::polygon::in_convex;

/// Splits a counter-clockwise simple polygon into convex pieces (indices into `poly`, each counter-clockwise):
/// ear-clipping triangulation, then Hertel–Mehlhorn merging of triangles across diagonals while convex.
pub fn convex_pieces(poly: &[DVec2]) -> Vec<Vec<usize>> {
    convex_pieces_within(poly, 0.0)
}

/// [`convex_pieces`], where a corner turning right by less than `min_turn` (a cross product of its sides, length
/// squared) still counts as convex; when ear clipping leaves a piece that is not convex even so, the polygon is
/// cut into triangles by the most convex ear instead, which always come out.
pub fn convex_pieces_within(poly: &[DVec2], min_turn: f64) -> Vec<Vec<usize>> {
    let pieces = clip_and_merge(poly);
    if pieces.iter().all(|p| is_convex(poly, p, min_turn)) { pieces } else { largest_ears(poly) }
}

/// Ear clipping (the first ear each time), then Hertel–Mehlhorn merging.
fn clip_and_merge(poly: &[DVec2]) -> Vec<Vec<usize>> {
    if is_convex(poly, &(0..poly.len()).collect::<Vec<_>>(), 0.0) {
        return vec![(0..poly.len()).collect()];
    }
    let mut pieces = ear_clip(poly);
    let mut merged = true;
    while merged {
        merged = false;
        'search: for a in 0..pieces.len() {
            for b in a + 1..pieces.len() {
                if let Some(joined) = join_across_shared_side(&pieces[a], &pieces[b])
                    && is_convex(poly, &joined, 0.0)
                {
                    pieces[a] = joined;
                    pieces.remove(b);
                    merged = true;
                    break 'search;
                }
            }
        }
    }
    pieces
}

/// Whether the piece (indices into `poly`) turns left, goes straight or turns right by less than `min_turn` (a
/// cross product) at every corner.
fn is_convex(poly: &[DVec2], piece: &[usize], min_turn: f64) -> bool {
    let n = piece.len();
    (0..n).all(|i| {
        let (a, b, c) = (poly[piece[i]], poly[piece[(i + 1) % n]], poly[piece[(i + 2) % n]]);
        cross2(b - a, c - b) >= -min_turn
    })
}

fn ear_clip(poly: &[DVec2]) -> Vec<Vec<usize>> {
    let mut ring: Vec<usize> = (0..poly.len()).collect();
    let mut triangles = Vec::new();
    while ring.len() > 3 {
        let n = ring.len();
        let ear = (0..n).find(|&i| {
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            cross2(poly[b] - poly[a], poly[c] - poly[b]) > 0.0
                && ring
                    .iter()
                    .all(|&p| p == a || p == b || p == c || !in_convex(&[poly[a], poly[b], poly[c]], poly[p], 0.0))
        });
        let Some(i) = ear else { break };
        triangles.push(vec![ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]]);
        ring.remove(i);
    }
    triangles.push(ring);
    triangles
}

/// Triangulates a counter-clockwise polygon by cutting off, each time, the most convex ear: a convex corner whose
/// triangle holds no other corner (first counting corners on its sides, then only those strictly inside), or the
/// most convex corner when rounding leaves none.
fn largest_ears(poly: &[DVec2]) -> Vec<Vec<usize>> {
    let mut ring: Vec<usize> = (0..poly.len()).collect();
    let mut triangles = Vec::new();
    while ring.len() > 3 {
        let n = ring.len();
        let corner = |i: usize| [ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]];
        let turn = |i: usize| {
            let [a, b, c] = corner(i);
            cross2(poly[b] - poly[a], poly[c] - poly[b])
        };
        let empty = |i: usize, sides_count: bool| {
            let t = corner(i);
            let side = |k: usize, p: DVec2| cross2(poly[t[(k + 1) % 3]] - poly[t[k]], p - poly[t[k]]);
            let inside = |p: DVec2| (0..3).all(|k| if sides_count { side(k, p) >= 0.0 } else { side(k, p) > 0.0 });
            ring.iter().all(|&p| t.contains(&p) || !inside(poly[p]))
        };
        let by_turn = |x: &usize, y: &usize| turn(*x).total_cmp(&turn(*y));
        let ear = |sides_count: bool| (0..n).filter(|&i| turn(i) > 0.0 && empty(i, sides_count)).max_by(by_turn);
        let Some(i) = ear(true).or_else(|| ear(false)).or_else(|| (0..n).max_by(by_turn)) else { break };
        triangles.push(corner(i).to_vec());
        ring.remove(i);
    }
    triangles.push(ring);
    triangles
}

/// Joins two counter-clockwise pieces that share one side (traversed in opposite directions).
fn join_across_shared_side(a: &[usize], b: &[usize]) -> Option<Vec<usize>> {
    let (na, nb) = (a.len(), b.len());
    for i in 0..na {
        let (p, q) = (a[i], a[(i + 1) % na]);
        if let Some(j) = (0..nb).find(|&j| b[j] == q && b[(j + 1) % nb] == p) {
            // a up to p, then b's vertices after p around to q (exclusive), then a from q on.
            let mut joined: Vec<usize> = (0..na).map(|k| a[(i + 1 + k) % na]).collect(); // starts at q, ends at p
            joined.extend((2..nb).map(|k| b[(j + k) % nb]));
            return Some(joined);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::signed_area;

    #[test]
    fn l_shape_splits_into_two_convex_pieces_covering_it() {
        let poly = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]].map(DVec2::from);
        let pieces = convex_pieces(&poly);
        assert_eq!(pieces.len(), 2);
        let area: f64 = pieces.iter().map(|p| signed_area(&p.iter().map(|&i| poly[i]).collect::<Vec<_>>())).sum();
        assert!((area - 3.0).abs() < 1e-12);
        assert!(pieces.iter().all(|p| is_convex(&poly, p, 0.0)));
    }
}
