//! Which faces lie on which: FOLD `faceOrders` for faces that share a plane and overlap, from the stack hints.
//!
//! The stack hint (see [`crate::Face::stack`]) orders faces that lie in the same place; this turns it into the
//! FOLD spec's pairwise form. Only layers lying flat in the view (normals along ±z) are ordered: the hint says
//! nothing about stacks standing up.

use glam::{DVec2, DVec3};

use crate::geom::{cross2, signed_area};
use crate::mesh::Mesh;
use crate::tolerance::STACK_EPS;

/// Overlaps smaller than this (times the sheet area) are faces touching along an edge, not layers.
const OVERLAP_AREA_EPS: f64 = 1e-9;

/// `[f, g, s]` for every pair of overlapping coplanar flat faces: s = +1 when f lies on g's normal side.
/// `positions` are the world positions of `mesh`'s vertices, `stacks` the faces' stack hints.
pub fn face_orders(mesh: &Mesh, positions: &[DVec3], stacks: &[i64]) -> Vec<[i64; 3]> {
    let size = mesh.size();
    let flat: Vec<Option<FlatFace>> = mesh
        .faces()
        .map(|(_, face)| FlatFace::new(face.vertices.iter().map(|v| positions[v.index()]).collect(), size))
        .collect();
    let mut orders = Vec::new();
    for f in 0..flat.len() {
        let Some(a) = &flat[f] else { continue };
        for g in f + 1..flat.len() {
            let Some(b) = &flat[g] else { continue };
            if stacks[f] == stacks[g] || (a.z - b.z).abs() > STACK_EPS * size || !a.bounds_meet(b) {
                continue;
            }
            if overlap_area(&a.outline, &b.outline) <= OVERLAP_AREA_EPS * size * size {
                continue;
            }
            // f above g (nearer the viewer) lies on g's normal side exactly when g's front faces the viewer.
            let f_above = stacks[f] > stacks[g];
            let s = |above: bool, up: bool| if above == up { 1 } else { -1 };
            orders.push([f as i64, g as i64, s(f_above, b.front_up)]);
            orders.push([g as i64, f as i64, s(!f_above, a.front_up)]);
        }
    }
    orders
}

/// A face lying flat: its height, whether its front faces +z, and its top-view outline (counter-clockwise).
struct FlatFace {
    z: f64,
    front_up: bool,
    outline: Vec<DVec2>,
    min: DVec2,
    max: DVec2,
}

impl FlatFace {
    fn new(world: Vec<DVec3>, size: f64) -> Option<Self> {
        let z = world[0].z;
        if world.iter().any(|p| (p.z - z).abs() > STACK_EPS * size) {
            return None;
        }
        let mut outline: Vec<DVec2> = world.iter().map(|p| p.truncate()).collect();
        let area = signed_area(&outline);
        if area.abs() <= OVERLAP_AREA_EPS * size * size {
            return None;
        }
        if area < 0.0 {
            outline.reverse();
        }
        let (min, max) = outline.iter().fold((DVec2::MAX, DVec2::MIN), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        Some(Self { z, front_up: area > 0.0, outline, min, max })
    }

    fn bounds_meet(&self, other: &Self) -> bool {
        self.min.cmplt(other.max).all() && other.min.cmplt(self.max).all()
    }
}

/// Area of the intersection of two counter-clockwise convex polygons (Sutherland–Hodgman clipping).
fn overlap_area(a: &[DVec2], b: &[DVec2]) -> f64 {
    let mut clipped = a.to_vec();
    for i in 0..b.len() {
        let (p, q) = (b[i], b[(i + 1) % b.len()]);
        let inside = |x: DVec2| cross2(q - p, x - p) >= 0.0;
        let input = std::mem::take(&mut clipped);
        for j in 0..input.len() {
            let (s, e) = (input[j], input[(j + 1) % input.len()]);
            let (si, ei) = (inside(s), inside(e));
            if si {
                clipped.push(s);
            }
            if si != ei {
                let (ds, de) = (cross2(q - p, s - p), cross2(q - p, e - p));
                clipped.push(s.lerp(e, ds / (ds - de)));
            }
        }
        if clipped.len() < 3 {
            return 0.0;
        }
    }
    signed_area(&clipped).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overlap_of_two_offset_unit_squares_is_a_quarter() {
        let sq = |o: DVec2| vec![o, o + DVec2::X, o + DVec2::ONE, o + DVec2::Y];
        assert!((overlap_area(&sq(DVec2::ZERO), &sq(DVec2::splat(0.5))) - 0.25).abs() < 1e-12);
        assert_eq!(overlap_area(&sq(DVec2::ZERO), &sq(DVec2::new(1.0, 0.0))), 0.0);
    }
}
