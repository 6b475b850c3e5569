//! The sweep of a kinematic fold: a flap may not lift into the layers on it, nor pass through paper on its way.
//!
//! A fold in the default mode is an exact rotation, so instead of pushing vertices out (as the projection does)
//! the whole turn is checked before it is made, and refused if it would pass through paper: a refusal is
//! repeatable in scripts, where a clamped fold would silently do less than was asked. Two things are checked:
//! - **lift-off**: a flap face and a face that stays lie in one stack; the flap may not start moving toward it
//!   (the order puts that face on the side the flap turns to: the flap would pass through it at once);
//! - **the turn**: at every [`SWEEP_STEP_RAD`] of the turn (strictly between its start and its end, where flaps
//!   rest flat on their stacks) no flap face may cross a face that stays and shares no vertex with it; and between
//!   one sample and the next (the flap's corners taken to move straight), no corner of the flap may pass through a
//!   face that stays, no corner of a face that stays may pass through a flap face, and no edge of either through an
//!   edge of the other. The second catches what falls between samples: a small face standing in the way, which the
//!   flap sweeps past in less than a sample.

use glam::DVec3;

use super::bvh::{Aabb, Bvh};
use crate::fold::{FoldError, FoldPlan, Rotation};
use crate::geometry::polygon_normal;
use crate::geometry::segments3::crossed;
use crate::geometry::tolerance::{APPROACH_ANGLE, APPROACH_EPS, STACK_EPS};
use crate::layers::stacking;
use crate::mesh::{FaceId, Mesh};

/// The turn is checked at this angular increment (radians): fine enough that a flap cannot step over a face.
pub const SWEEP_STEP_RAD: f64 = 1.0 * std::f64::consts::PI / 180.0;

/// Checks that the fold of `plan` by `angle_rad` neither lifts a flap into its own stack nor passes through paper.
pub fn check_sweep(mesh: &Mesh, plan: &FoldPlan, angle_rad: f64) -> Result<(), FoldError> {
    let mut in_flap = vec![false; mesh.face_count()];
    plan.moving.iter().for_each(|f| in_flap[f.index()] = true);
    lift_off(mesh, plan, angle_rad, &in_flap)?;
    turn(mesh, plan, angle_rad, &in_flap)
}

fn lift_off(mesh: &Mesh, plan: &FoldPlan, angle_rad: f64, in_flap: &[bool]) -> Result<(), FoldError> {
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    let layers = stacking(mesh, &mesh.world_positions(), &stacks);
    let ahead = Rotation::about(plan.axis_dir, APPROACH_ANGLE * angle_rad.signum());
    for &(lo, hi) in &layers.pairs {
        if in_flap[lo.index()] == in_flap[hi.index()] {
            continue;
        }
        let flap = if in_flap[lo.index()] { lo } else { hi };
        let centre = centre(mesh, flap);
        let moved = plan.axis_origin + ahead.apply(centre - plan.axis_origin);
        let rise = layers.up[lo.index()].dot(moved - centre);
        let into = if flap == lo { rise > APPROACH_EPS * mesh.size() } else { rise < -APPROACH_EPS * mesh.size() };
        if into {
            return Err(FoldError::LayerInTheWay);
        }
    }
    Ok(())
}

fn turn(mesh: &Mesh, plan: &FoldPlan, angle_rad: f64, in_flap: &[bool]) -> Result<(), FoldError> {
    let stayed: Vec<FaceId> = mesh.face_ids().filter(|f| !in_flap[f.index()]).collect();
    let boxes: Vec<Aabb> = stayed.iter().map(|&f| Aabb::around(mesh.face_world(f).into_iter(), 0.0)).collect();
    let bvh = Bvh::build(&boxes, 0.0);
    let steps = (angle_rad.abs() / SWEEP_STEP_RAD).ceil().max(1.0) as usize;
    let eps = STACK_EPS * mesh.size();
    let mut positions = mesh.world_positions();
    let mut previous = positions.clone();
    for k in 1..=steps {
        let angle = angle_rad * k as f64 / steps as f64;
        let rotation = Rotation::about(plan.axis_dir, angle);
        for &v in &plan.moving_vertices {
            positions[v.index()] = plan.axis_origin + rotation.apply(mesh.vertex(v).world - plan.axis_origin);
        }
        for &m in &plan.moving {
            let corners: Vec<DVec3> = mesh.face(m).vertices.iter().map(|v| positions[v.index()]).collect();
            let before: Vec<DVec3> = mesh.face(m).vertices.iter().map(|v| previous[v.index()]).collect();
            let (mut hit, swept) = (false, Aabb::around(corners.iter().chain(&before).copied(), eps));
            bvh.query(&swept, |i| {
                let s = stayed[i];
                if hit || !boxes[i].meets(&swept) {
                    return;
                }
                let shares = mesh.face(s).vertices.iter().any(|v| mesh.face(m).vertices.contains(v));
                let still = mesh.face_world(s);
                hit =
                    !shares && (k < steps && crosses(&corners, &still, eps) || passes(&before, &corners, &still, eps));
            });
            if hit {
                return Err(FoldError::PassesThrough(angle.to_degrees()));
            }
        }
        previous.copy_from_slice(&positions);
    }
    Ok(())
}

/// Whether a face moving straight from corners `before` to `after` passes through the still face `still` (convex
/// polygons, world space) between the two: a point of the outline of either (its corners, and points along its
/// edges, which catch an edge that sweeps through a face while its ends ride the face's outline) through the other,
/// or an edge through an edge. Nothing passes when one face lies wholly on one side of the other then and now.
fn passes(before: &[DVec3], after: &[DVec3], still: &[DVec3], eps: f64) -> bool {
    // Each face's plane once, not once per outline point.
    let (still_plane, before_plane, after_plane) = (Plane::of(still), Plane::of(before), Plane::of(after));
    if one_side(still, &[before_plane, after_plane], eps) || one_side(&[before, after].concat(), &[still_plane], eps) {
        return false;
    }
    let (n, m) = (after.len(), still.len());
    let along = |face: &[DVec3], i: usize, u: f64| face[i].lerp(face[(i + 1) % face.len()], u);
    let moving_through_still = (0..n).any(|i| {
        OUTLINE_POINTS.iter().any(|&u| {
            point_passes(along(before, i, u), along(after, i, u), (still, still_plane), (still, still_plane), eps)
        })
    });
    let still_through_moving = (0..m).any(|i| {
        OUTLINE_POINTS.iter().any(|&u| {
            point_passes(along(still, i, u), along(still, i, u), (before, before_plane), (after, after_plane), eps)
        })
    });
    let edges = (0..n).any(|i| {
        let (a0, b0, a1, b1) = (before[i], before[(i + 1) % n], after[i], after[(i + 1) % n]);
        (0..m).any(|j| {
            let (c, d) = (still[j], still[(j + 1) % m]);
            crossed([a0, b0, c, d], [a1, b1, c, d], eps)
        })
    });
    moving_through_still || still_through_moving || edges
}

/// Where along each edge (from its first corner) the sweep tests a point of a face's outline: its corner, and three
/// points along it.
const OUTLINE_POINTS: [f64; 4] = [0.0, 0.25, 0.5, 0.75];

/// Whether every corner of `face` lies more than `eps` on one and the same side of each of the `planes` (of the
/// same face at two times, say).
fn one_side(face: &[DVec3], planes: &[Plane], eps: f64) -> bool {
    let mut sign = 0.0;
    planes.iter().all(|plane| {
        plane.normal != DVec3::ZERO
            && face.iter().all(|&p| {
                let d = plane.offset(p);
                if sign == 0.0 {
                    sign = d.signum();
                }
                d * sign > eps
            })
    })
}

/// A polygon's plane: its (Newell) normal and its first corner.
#[derive(Clone, Copy)]
struct Plane {
    normal: DVec3,
    origin: DVec3,
}

impl Plane {
    fn of(face: &[DVec3]) -> Self {
        Self { normal: polygon_normal(face), origin: face[0] }
    }

    /// How far `p` lies along the normal.
    fn offset(&self, p: DVec3) -> f64 {
        self.normal.dot(p - self.origin)
    }
}

/// Whether a point moving straight from `p0` to `p1` passes through the plane of the polygon (at `face0` then,
/// `face1` now, corners moving straight; each with its plane) by more than `eps` either way, at a moment when it
/// lies inside it.
fn point_passes(
    p0: DVec3,
    p1: DVec3,
    (face0, plane0): (&[DVec3], Plane),
    (face1, plane1): (&[DVec3], Plane),
    eps: f64,
) -> bool {
    let (d0, d1) = (plane0.offset(p0), plane1.offset(p1));
    if !(d0 > eps && d1 < -eps || d0 < -eps && d1 > eps) {
        return false;
    }
    let tau = d0 / (d0 - d1);
    let face: Vec<DVec3> = face0.iter().zip(face1).map(|(&a, &b)| a.lerp(b, tau)).collect();
    inside(&face, p0.lerp(p1, tau), eps)
}

/// Whether `p` (near the plane of the convex polygon `face`) lies inside it, more than `eps` from its outline.
fn inside(face: &[DVec3], p: DVec3, eps: f64) -> bool {
    let n = polygon_normal(face);
    let k = face.len();
    n != DVec3::ZERO
        && (0..k).all(|i| {
            let (a, b) = (face[i], face[(i + 1) % k]);
            (b - a).cross(p - a).dot(n) > eps * (b - a).length()
        })
}

fn centre(mesh: &Mesh, face: FaceId) -> DVec3 {
    let pts = mesh.face_world(face);
    pts.iter().copied().sum::<DVec3>() / pts.len() as f64
}

/// Whether two convex polygons (world corners) cross each other: each has corners more than `eps` on both
/// sides of the other's plane, and their cuts along the line where the planes meet overlap by more than `eps`.
pub fn crosses(p: &[DVec3], q: &[DVec3], eps: f64) -> bool {
    let (np, nq) = (polygon_normal(p), polygon_normal(q));
    let line = np.cross(nq);
    if line.length() <= STACK_EPS {
        return false; // parallel: stacked or apart, never crossing
    }
    let line = line.normalize();
    let (Some(a), Some(b)) = (cut(p, nq, q[0], line, eps), cut(q, np, p[0], line, eps)) else {
        return false;
    };
    a.1.min(b.1) - a.0.max(b.0) > eps
}

/// Where polygon `p` meets the plane through `origin` with normal `n`, as an interval along `line`; `None` unless
/// it has corners more than `eps` on both sides.
fn cut(p: &[DVec3], n: DVec3, origin: DVec3, line: DVec3, eps: f64) -> Option<(f64, f64)> {
    let d: Vec<f64> = p.iter().map(|&x| n.dot(x - origin)).collect();
    if !(d.iter().any(|&x| x > eps) && d.iter().any(|&x| x < -eps)) {
        return None;
    }
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let k = p.len();
    for i in 0..k {
        let j = (i + 1) % k;
        let point = if d[i].abs() <= eps {
            Some(p[i])
        } else if (d[i] > 0.0) != (d[j] > 0.0) && d[j].abs() > eps {
            Some(p[i].lerp(p[j], d[i] / (d[i] - d[j])))
        } else {
            None
        };
        if let Some(x) = point {
            lo = lo.min(line.dot(x));
            hi = hi.max(line.dot(x));
        }
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_through_another_crosses_it_and_one_beside_it_does_not() {
        let flat = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
        ];
        let upright = |x: f64| {
            [
                DVec3::new(x, 0.5, -0.5),
                DVec3::new(x, 0.5, 0.5),
                DVec3::new(x + 0.1, 0.5, 0.5),
                DVec3::new(x + 0.1, 0.5, -0.5),
            ]
        };
        assert!(crosses(&flat, &upright(0.4), 1e-9));
        assert!(!crosses(&flat, &upright(2.0), 1e-9));
        let resting = [
            DVec3::new(0.5, 0.5, 0.0),
            DVec3::new(0.5, 0.5, 1.0),
            DVec3::new(0.6, 0.5, 1.0),
            DVec3::new(0.6, 0.5, 0.0),
        ];
        assert!(!crosses(&flat, &resting, 1e-9), "standing on it is touching, not crossing");
    }
}
