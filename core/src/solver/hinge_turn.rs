//! The pull's warm start: the best turn of the pulled part about one straight line of creases.
//!
//! From a flat state the Gauss-Newton pull cannot leave a crease grid: at its flat vertices every crease may turn to
//! first order, but only whole straight lines may to second order, so the linearised steps tear the paper and the
//! pull falls back to where it started. A turn about one line is a rigid motion of the linkage whatever its state,
//! when the line cuts the paper in two (the part that holds the pins, and the part pulled) and the two parts touch
//! only along it. [`best_hinge_turn`] tries every such line of creases and finds the angle that brings the pulled
//! point nearest its goal; the pull starts from the best one when that is nearer than where the paper lies.

use glam::{DQuat, DVec3};

use crate::geometry::tolerance::WELD_EPS;
use crate::mesh::{EdgeKind, Mesh};
use crate::solver::kinematic::{Placement, PointGoal};

/// A turn of some faces about a line in space.
#[derive(Clone, Debug, PartialEq)]
pub struct HingeTurn {
    /// The faces that turn (by face index).
    pub moving: Vec<bool>,
    /// A point of the line and its unit direction.
    pub origin: DVec3,
    pub dir: DVec3,
    /// The angle about `dir` (radians, right-handed).
    pub angle: f64,
    /// How far the pulled point ends from its goal.
    pub shortfall: f64,
}

impl HingeTurn {
    /// Turns the moving faces' vertices (those on the line stay where they are).
    pub fn apply(&self, mesh: &mut Mesh) {
        let turn = DQuat::from_axis_angle(self.dir, self.angle);
        let mut moves = vec![false; mesh.vertex_count()];
        for (f, face) in mesh.faces() {
            if self.moving[f.index()] {
                face.vertices.iter().for_each(|v| moves[v.index()] = true);
            }
        }
        let mut positions = mesh.world_positions();
        for (p, _) in positions.iter_mut().zip(&moves).filter(|(_, m)| **m) {
            *p = self.origin + turn * (*p - self.origin);
        }
        mesh.set_world_positions(&positions);
    }
}

/// Where the pulled material point lies now.
pub fn goal_point(mesh: &Mesh, goal: &PointGoal) -> Option<DVec3> {
    let face = crate::mesh::FaceId::from_index(goal.face);
    if goal.face >= mesh.face_count() {
        return None;
    }
    let world: Vec<DVec3> = mesh.face(face).vertices.iter().map(|&v| mesh.vertex(v).world).collect();
    Placement::fit(&mesh.face_sheet(face), &world).map(|p| p.world_of(goal.sheet))
}

/// The best turn about one straight line of creases that separates the pulled face from every fixed face, or
/// `None` when no line does (or none moves the point at all).
pub fn best_hinge_turn(mesh: &Mesh, fixed: &[bool], goal: &PointGoal) -> Option<HingeTurn> {
    let point = goal_point(mesh, goal)?;
    let eps = WELD_EPS * mesh.size();
    let lines = crease_lines(mesh, eps);
    if lines.is_empty() {
        return None;
    }
    let neighbours = face_neighbours(mesh);
    let mut is_cut = vec![false; mesh.edge_count()];
    let mut best: Option<HingeTurn> = None;
    for line in lines {
        line.edges.iter().for_each(|&e| is_cut[e] = true);
        let moving = cut_off(&neighbours, &is_cut, goal.face);
        line.edges.iter().for_each(|&e| is_cut[e] = false);
        let Some(moving) = moving else { continue };
        if moving.iter().zip(fixed).any(|(m, f)| *m && *f) || !touches_only_on(mesh, &moving, &line, eps) {
            continue;
        }
        let Some((angle, shortfall)) = nearest_turn(point, goal.goal, line.origin, line.dir) else { continue };
        if best.as_ref().is_none_or(|b| shortfall < b.shortfall) {
            best = Some(HingeTurn { moving, origin: line.origin, dir: line.dir, angle, shortfall });
        }
    }
    best
}

/// A straight line in space and the crease edges that lie on it.
struct CreaseLine {
    origin: DVec3,
    dir: DVec3,
    edges: Vec<usize>,
}

impl CreaseLine {
    fn distance(&self, p: DVec3) -> f64 {
        let q = p - self.origin;
        (q - self.dir * q.dot(self.dir)).length()
    }
}

/// Beyond this many straight lines of creases the warm start is not tried: each line costs a walk over the faces,
/// and every move of a pull in the app runs it (an imported crease pattern of thousands of lines at every angle
/// would make each move slow); crease grids and bases have a few dozen.
const MAX_HINGE_LINES: usize = 256;

/// The crease edges gathered by the world line they lie on (none when there are more than [`MAX_HINGE_LINES`]).
fn crease_lines(mesh: &Mesh, eps: f64) -> Vec<CreaseLine> {
    let mut lines: Vec<CreaseLine> = Vec::new();
    for (e, edge) in mesh.edges() {
        if edge.kind != EdgeKind::Crease {
            continue;
        }
        let [a, b] = edge.ends.map(|v| mesh.vertex(v).world);
        let Some(dir) = (b - a).try_normalize() else { continue };
        match lines.iter().position(|l| l.distance(a) <= eps && l.distance(b) <= eps) {
            Some(k) => lines[k].edges.push(e.index()),
            None if lines.len() == MAX_HINGE_LINES => return Vec::new(),
            None => lines.push(CreaseLine { origin: a, dir, edges: vec![e.index()] }),
        }
    }
    lines
}

/// Each face's neighbours across its edges, with the edge between them.
fn face_neighbours(mesh: &Mesh) -> Vec<Vec<(usize, usize)>> {
    let mut neighbours: Vec<Vec<(usize, usize)>> = vec![Vec::new(); mesh.face_count()];
    for (e, side) in mesh.edge_faces().iter().enumerate() {
        if let (Some(l), Some(r)) = (side.left, side.right) {
            neighbours[l.index()].push((r.index(), e));
            neighbours[r.index()].push((l.index(), e));
        }
    }
    neighbours
}

/// The faces reached from `start` without crossing a cut edge, or `None` when that is every face.
fn cut_off(neighbours: &[Vec<(usize, usize)>], is_cut: &[bool], start: usize) -> Option<Vec<bool>> {
    let mut seen = vec![false; neighbours.len()];
    let mut stack = vec![start];
    while let Some(f) = stack.pop() {
        if !std::mem::replace(&mut seen[f], true) {
            stack.extend(neighbours[f].iter().filter(|&&(g, e)| !is_cut[e] && !seen[g]).map(|&(g, _)| g));
        }
    }
    (!seen.iter().all(|&s| s)).then_some(seen)
}

/// Whether every vertex the moving faces share with faces that stay lies on the line (so the turn tears nothing).
fn touches_only_on(mesh: &Mesh, moving: &[bool], line: &CreaseLine, eps: f64) -> bool {
    let mut on = [vec![false; mesh.vertex_count()], vec![false; mesh.vertex_count()]];
    for (f, face) in mesh.faces() {
        let side = usize::from(moving[f.index()]);
        face.vertices.iter().for_each(|v| on[side][v.index()] = true);
    }
    mesh.vertices().all(|(v, vertex)| !(on[0][v.index()] && on[1][v.index()]) || line.distance(vertex.world) <= eps)
}

/// The angle about the line through `origin` along `dir` that brings `point` nearest `goal`, and that distance
/// (`None` for a point on the line, which no turn moves).
fn nearest_turn(point: DVec3, goal: DVec3, origin: DVec3, dir: DVec3) -> Option<(f64, f64)> {
    let centre = origin + dir * (point - origin).dot(dir);
    let arm = point - centre;
    let radius = arm.length();
    let toward = goal - dir * (goal - centre).dot(dir) - centre;
    let u = arm.try_normalize()?;
    let w = toward.try_normalize().unwrap_or(u);
    let angle = dir.dot(u.cross(w)).atan2(u.dot(w));
    let landed = centre + w * radius;
    Some((angle, landed.distance(goal)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_turn_of_a_point_about_the_x_axis_lands_it_on_its_circle_toward_the_goal() {
        // (1, 1, 0) about the x axis is a circle of radius 1 in x = 1; the goal (1, 0, 2) is reached at +90°.
        let (angle, shortfall) =
            nearest_turn(DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, 0.0, 2.0), DVec3::ZERO, DVec3::X).expect("turns");
        assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{angle}");
        assert!((shortfall - 1.0).abs() < 1e-12, "{shortfall}");
        assert!(nearest_turn(DVec3::new(2.0, 0.0, 0.0), DVec3::ONE, DVec3::ZERO, DVec3::X).is_none());
    }

    /// A square creased with `n` vertical lines.
    fn striped(n: usize) -> Mesh {
        let creases = (1..=n)
            .map(|i| {
                let x = i as f64 / (n + 1) as f64;
                crate::paper::PlannedCrease {
                    from: [x, 0.0],
                    to: [x, 1.0],
                    assignment: crate::paper::PlannedFold::Valley,
                    angle: None,
                }
            })
            .collect();
        crate::paper::PaperSpec { creases: Some(creases), ..Default::default() }.mesh().expect("creased square")
    }

    #[test]
    fn the_best_turn_lifts_the_far_strip_about_the_line_nearest_the_goal_and_many_lines_are_not_tried() {
        // Pin the left edge's face, pull the right edge's point (0.95, 0.5) up to (0.9, 0.5, 0.3). Turned about
        // x = c the point keeps its distance 0.95 - c from the line, and the goal lies hypot(0.9 - c, 0.3) from
        // it: of the lines at 0.2, 0.4, 0.6 and 0.8, the one at 0.2 comes nearest (0.0116 against 0.033, 0.068,
        // 0.166), turning everything right of it.
        let mesh = striped(4);
        let face_at = |x: f64| {
            mesh.face_ids()
                .find(|&f| crate::geometry::in_convex(&mesh.face_sheet(f), glam::DVec2::new(x, 0.5), 1e-12))
                .expect("a face")
        };
        let mut fixed = vec![false; mesh.face_count()];
        fixed[face_at(0.1).index()] = true;
        let goal = PointGoal {
            face: face_at(0.95).index(),
            sheet: glam::DVec2::new(0.95, 0.5),
            goal: DVec3::new(0.9, 0.5, 0.3),
        };
        let turn = best_hinge_turn(&mesh, &fixed, &goal).expect("a line cuts the pulled strip off");
        assert!((turn.origin.x - 0.2).abs() < 1e-9, "{:?}", turn.origin);
        let reach = (0.7f64.hypot(0.3) - 0.75).abs();
        assert!((turn.shortfall - reach).abs() < 1e-9, "{} vs {reach}", turn.shortfall);
        assert!(turn.moving[face_at(0.3).index()] && turn.moving[face_at(0.9).index()]);
        assert!(!turn.moving[face_at(0.1).index()]);
        // The turn leaves the point where the shortfall says, the pinned face where it was.
        let mut turned = mesh.clone();
        turn.apply(&mut turned);
        let landed = goal_point(&turned, &goal).expect("the point");
        assert!((landed.distance(goal.goal) - reach).abs() < 1e-9, "{landed}");
        let pinned = turned.face(face_at(0.1)).vertices.iter().all(|&v| turned.vertex(v).world.z.abs() < 1e-12);
        assert!(pinned, "the pinned face stays");
        // Past the limit of lines the warm start is not tried at all.
        let many = striped(MAX_HINGE_LINES + 1);
        let goal = PointGoal { face: 0, sheet: many.face_sheet(crate::mesh::FaceId::from_index(0))[0], goal: DVec3::Z };
        assert!(best_hinge_turn(&many, &vec![false; many.face_count()], &goal).is_none());
    }
}
