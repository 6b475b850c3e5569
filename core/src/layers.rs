//! Which faces lie on which: the layers of stacks of coplanar faces, their heights, their offsets by the paper's
//! thickness, FOLD `faceOrders`, and how a fold restacks them.
//!
//! ## The order: a rank per face, read only between faces that overlap
//! The order is kept as [`crate::Face::stack`]: among faces that lie in one plane and overlap, the higher stack
//! lies farther along the plane's *upper side* ([`upper_side`]: the normal turned toward +z, for an upright plane
//! toward +y, then +x). Only pairs of coplanar overlapping faces ever read it, so the rank is an order on those
//! pairs, not a height: a face's height is computed locally ([`Stacking::layer`], the longest chain of overlapping
//! faces under it), so a flap landing on one layer sits one thickness up even where the same plane has a
//! sixteen-layer stack elsewhere.
//!
//! A rank is enough for the op set of version 1: a crease gives both halves of a face its rank; a turn-over or a
//! view rotation moves everything rigidly (ranks of planes that now face the other way are negated); a fold moves
//! one flap rigidly, reverses the ranks of its faces whose planes now face the other way, and inserts the flap as
//! one block just above the highest face it landed on from above (or just below the lowest it landed on from below),
//! see [`restack`]; drags and settles never reorder (contact keeps every face on its side). Each step keeps
//! the relation a restriction of one total order, so no cyclic order can arise and none needs to be stored;
//! ops that tuck a flap *between* layers (reverse folds, sinks) would need pairwise orders and are not in version 1.
//!
//! ## Thickness
//! The mesh keeps zero thickness (exact positions for the crease pattern and the isometry). Each face's drawn and
//! contact position is derived: its world positions moved by `up * layer * thickness` ([`Stacking::offsets`]).

use glam::{DVec2, DVec3};

use crate::geometry::tolerance::{COPLANAR_NORMAL_EPS, OVERLAP_AREA_EPS, STACK_EPS, UPRIGHT_EPS};
use crate::geometry::{bounds, cross2, polygon_normal, signed_area};
use crate::mesh::{FaceId, Mesh};

/// The normal turned toward +z (for an upright plane: toward +y, then +x), so coincident faces facing either way
/// agree on which side of their plane is up.
pub fn upper_side(normal: DVec3) -> DVec3 {
    let key = [normal.z, normal.y, normal.x].into_iter().find(|c| c.abs() > UPRIGHT_EPS).unwrap_or(1.0);
    if key < 0.0 { -normal } else { normal }
}

/// The layers of every stack of a mesh placed at some world positions.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stacking {
    /// Per face: the upper side of its plane (unit, world space); zero for a face without area.
    pub up: Vec<DVec3>,
    /// Per face: how many layers lie under it along `up` where it lies (0 = on nothing).
    pub layer: Vec<u32>,
    /// Every pair of coplanar faces that overlap with area, as (lower, upper) along their `up`.
    pub pairs: Vec<(FaceId, FaceId)>,
}

impl Stacking {
    /// Per face, the offset (world space, sheet units) that lifts it to its layer: `up * layer * thickness`.
    pub fn offsets(&self, thickness: f64) -> Vec<DVec3> {
        self.up.iter().zip(&self.layer).map(|(&up, &l)| up * (l as f64 * thickness)).collect()
    }
}

/// The stacks of `mesh` with its vertices at `positions` (world space), ordered by `stacks` (per face).
pub fn stacking(mesh: &Mesh, positions: &[DVec3], stacks: &[i64]) -> Stacking {
    let size = mesh.size();
    let planes: Vec<Option<PlaneFace>> = mesh
        .faces()
        .map(|(_, face)| PlaneFace::new(face.vertices.iter().map(|v| positions[v.index()]).collect(), size))
        .collect();
    let below = |f: usize, g: usize| (stacks[f], g) < (stacks[g], f); // ties: the lower id on top, as picks do
    let mut pairs = Vec::new();
    for group in coplanar_groups(&planes, size) {
        let outlines: Vec<Outline> =
            group.iter().filter_map(|&f| planes[f].as_ref().map(|p| p.outline(&planes[group[0]]))).collect();
        for a in 0..group.len() {
            for b in a + 1..group.len() {
                if outlines[a].overlaps(&outlines[b], size) {
                    let (f, g) = (group[a], group[b]);
                    let pair = if below(f, g) { (f, g) } else { (g, f) };
                    pairs.push((FaceId::from_index(pair.0), FaceId::from_index(pair.1)));
                }
            }
        }
    }
    let layer = layer_heights(mesh.face_count(), &pairs, stacks);
    let up = planes.iter().map(|p| p.as_ref().map_or(DVec3::ZERO, |p| p.up)).collect();
    Stacking { up, layer, pairs }
}

/// Per face, the longest chain of overlapping faces under it: faces are visited from the lowest rank up.
fn layer_heights(faces: usize, pairs: &[(FaceId, FaceId)], stacks: &[i64]) -> Vec<u32> {
    let mut under: Vec<Vec<usize>> = vec![Vec::new(); faces];
    for &(lo, hi) in pairs {
        under[hi.index()].push(lo.index());
    }
    let mut order: Vec<usize> = (0..faces).collect();
    order.sort_by_key(|&f| (stacks[f], std::cmp::Reverse(f)));
    let mut layer = vec![0u32; faces];
    for f in order {
        layer[f] = under[f].iter().map(|&g| layer[g] + 1).max().unwrap_or(0);
    }
    layer
}

/// `[f, g, s]` for every pair of overlapping coplanar faces: s = +1 when f lies on g's normal side.
/// `positions` are the world positions of `mesh`'s vertices, `stacks` the faces' stack ranks.
pub fn face_orders(mesh: &Mesh, positions: &[DVec3], stacks: &[i64]) -> Vec<[i64; 3]> {
    let stacking = stacking(mesh, positions, stacks);
    let normal =
        |f: FaceId| polygon_normal(&mesh.face(f).vertices.iter().map(|v| positions[v.index()]).collect::<Vec<_>>());
    let mut orders = Vec::with_capacity(2 * stacking.pairs.len());
    for &(lo, hi) in &stacking.pairs {
        let up = stacking.up[lo.index()];
        // The upper face lies on the lower one's normal side exactly when the lower one's front faces up.
        let side = |front_up: bool| if front_up { 1 } else { -1 };
        orders.push([hi.index() as i64, lo.index() as i64, side(normal(lo).dot(up) > 0.0)]);
        orders.push([lo.index() as i64, hi.index() as i64, side(normal(hi).dot(up) < 0.0)]);
    }
    orders.sort_unstable();
    orders
}

/// How a fold restacks: which flap faces now see their plane from the other side, and the faces the flap landed on.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Landing {
    /// The faces that turned.
    pub flap: Vec<FaceId>,
    /// Per flap face: its plane's upper side now points the other way (its layers read in reverse).
    pub flipped: Vec<bool>,
    /// Faces that stayed and now lie in one plane with a flap face, overlapping it: true when the flap came down
    /// onto them from their upper side.
    pub landed_on: Vec<(FaceId, bool)>,
    /// Where the flap goes when it landed on nothing: on top (true) or underneath.
    pub toward_viewer: bool,
}

/// Restacks after a fold: the flap's flipped faces reverse their order, and the flap goes in as one block just above
/// the highest face it landed on from above (else just below the lowest it landed on from below; else on top or
/// underneath everything). Faces that stayed keep their order.
pub fn restack(mesh: &mut Mesh, landing: &Landing) {
    if landing.flap.is_empty() {
        return;
    }
    let mut in_flap = vec![false; mesh.face_count()];
    landing.flap.iter().for_each(|f| in_flap[f.index()] = true);
    let stacks: Vec<i64> = mesh.faces().map(|(_, face)| face.stack).collect();
    let stack = |f: FaceId| stacks[f.index()];
    let keys: Vec<i64> =
        landing.flap.iter().zip(&landing.flipped).map(|(&f, &fl)| if fl { -stack(f) } else { stack(f) }).collect();
    let mut distinct = keys.clone();
    distinct.sort_unstable();
    distinct.dedup();
    let rest: Vec<i64> = mesh.face_ids().filter(|f| !in_flap[f.index()]).map(stack).collect();
    let above = landing.landed_on.iter().filter(|l| l.1).map(|l| stack(l.0)).max();
    let below = landing.landed_on.iter().filter(|l| !l.1).map(|l| stack(l.0)).min();
    let threshold = match (above, below) {
        (Some(l), _) => l,
        (None, Some(u)) => u - 1,
        (None, None) if landing.toward_viewer => rest.iter().copied().max().unwrap_or(0),
        (None, None) => rest.iter().copied().min().unwrap_or(0) - 1,
    };
    let room = distinct.len() as i64;
    for f in mesh.face_ids() {
        if !in_flap[f.index()] && stack(f) > threshold {
            mesh.set_stack(f, stack(f) + room);
        }
    }
    for (&f, key) in landing.flap.iter().zip(&keys) {
        let rank = distinct.binary_search(key).unwrap_or(0) as i64;
        mesh.set_stack(f, threshold + 1 + rank);
    }
}

/// A face with area: the upper side of its plane, the plane's offset along it, and its world corners.
struct PlaneFace {
    up: DVec3,
    offset: f64,
    world: Vec<DVec3>,
}

impl PlaneFace {
    fn new(world: Vec<DVec3>, size: f64) -> Option<Self> {
        let normal = polygon_normal(&world);
        if normal == DVec3::ZERO {
            return None;
        }
        let up = upper_side(normal);
        let centre = world.iter().copied().sum::<DVec3>() / world.len() as f64;
        if world.iter().any(|p| (*p - centre).dot(up).abs() > STACK_EPS * size) {
            return None; // not planar enough to stack (a face bent mid-solve)
        }
        Some(Self { up, offset: up.dot(centre), world })
    }

    fn coplanar(&self, other: &Self, size: f64) -> bool {
        (self.up - other.up).length() <= COPLANAR_NORMAL_EPS && (self.offset - other.offset).abs() <= STACK_EPS * size
    }

    /// The outline in the plane frame of `frame` (so every face of a group shares one frame), counter-clockwise.
    fn outline(&self, frame: &Option<PlaneFace>) -> Outline {
        let up = frame.as_ref().map_or(self.up, |p| p.up);
        let e1 = if up.z.abs() < 0.9 { up.cross(DVec3::Z) } else { up.cross(DVec3::X) }.normalize();
        let e2 = up.cross(e1);
        let mut points: Vec<DVec2> = self.world.iter().map(|p| DVec2::new(p.dot(e1), p.dot(e2))).collect();
        if signed_area(&points) < 0.0 {
            points.reverse();
        }
        let (min, max) = bounds(points.iter().copied());
        Outline { points, min, max }
    }
}

/// Indices of the faces with area, grouped by the plane they lie in.
fn coplanar_groups(planes: &[Option<PlaneFace>], size: f64) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, plane) in planes.iter().enumerate() {
        let Some(p) = plane else { continue };
        match groups.iter_mut().find(|g| planes[g[0]].as_ref().is_some_and(|q| q.coplanar(p, size))) {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    groups
}

/// A face's outline in its plane's frame, counter-clockwise, with its bounding box.
struct Outline {
    points: Vec<DVec2>,
    min: DVec2,
    max: DVec2,
}

impl Outline {
    fn overlaps(&self, other: &Self, size: f64) -> bool {
        self.min.cmplt(other.max).all()
            && other.min.cmplt(self.max).all()
            && overlap_area(&self.points, &other.points) > OVERLAP_AREA_EPS * size * size
    }
}

/// Area of the intersection of two counter-clockwise convex polygons (Sutherland–Hodgman clipping).
pub fn overlap_area(a: &[DVec2], b: &[DVec2]) -> f64 {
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

    #[test]
    fn heights_are_local_a_face_on_one_layer_sits_one_up() {
        // 0 and 1 overlap; 2 overlaps only 3, which is high in rank but lies on nothing.
        let pairs = [(0, 1), (3, 2)].map(|(a, b)| (FaceId::from_index(a), FaceId::from_index(b)));
        assert_eq!(layer_heights(4, &pairs, &[0, 5, 9, 7]), vec![0, 1, 1, 0]);
    }

    #[test]
    fn upright_planes_agree_on_their_upper_side() {
        assert_eq!(upper_side(DVec3::new(0.0, -1.0, 0.0)), DVec3::Y);
        assert_eq!(upper_side(DVec3::new(0.0, 0.0, -1.0)), DVec3::Z);
        assert_eq!(upper_side(DVec3::new(-1.0, 0.0, 0.0)), DVec3::X);
    }
}
