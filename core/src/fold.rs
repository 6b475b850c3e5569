//! Folding: the touched face, the axis chosen as the 2006 paper does, what moves, and the rotation.

use std::collections::BTreeSet;

use glam::{DVec2, DVec3};
use thiserror::Error;

use crate::crease::Layers;
use crate::geometry::tolerance::{APPROACH_ANGLE, APPROACH_EPS, AXIS_EPS, QUARTER_TURN_EPS};
use crate::geometry::{cross2, line_distance3, segment_distance};
use crate::layers::{Landing, stacking, upper_side};
use crate::mesh::pick::{Hit, faces_under};
use crate::mesh::{EdgeId, EdgeKind, FaceId, Mesh, VertexId};

/// Why a fold was refused.
#[derive(Debug, Error, PartialEq)]
pub enum FoldError {
    #[error("there is no paper under ({0:.4}, {1:.4})")]
    NothingUnder(f64, f64),
    #[error("the touched face has no crease to fold about")]
    NoCrease,
    #[error("no crease of the paper under the touch lies on the named axis")]
    AxisNotACrease,
    #[error("the axis does not divide the paper: folding about it would tear the sheet")]
    WouldTear,
    #[error("the fold would move pinned paper; unpin it first")]
    MovesPinned,
    #[error("the fold angle must be a finite number of degrees")]
    BadAngle,
    #[error(
        "the top flap is joined to the layers under it beyond the axis: it cannot turn alone without tearing them; \
         crease those layers along the axis too, or fold with `layers: all`"
    )]
    FlapBound,
    #[error(
        "paper lies on the flap on the side it would turn to: the flap would pass through it; turn the other way, \
         or fold those layers with it (`layers: all`)"
    )]
    LayerInTheWay,
    #[error(
        "at {0:.1}° of the turn the flap would pass through paper that does not move with it; fold less far, or move \
         that paper first"
    )]
    PassesThrough(f64),
}

/// A fold ready to run: the axis, the faces that turn and the direction that is "toward the viewer".
#[derive(Clone, Debug, PartialEq)]
pub struct FoldPlan {
    /// The face under the touch, turning rigidly.
    pub touched: Hit,
    /// The crease edge chosen as the axis.
    pub axis_edge: EdgeId,
    /// A point of the axis line, in world space.
    pub axis_origin: DVec3,
    /// Unit axis direction, oriented so a positive angle (right-handed) turns the flap toward the viewer (+z).
    pub axis_dir: DVec3,
    /// Faces that turn with the touched face: those reached from it without crossing the axis line.
    pub moving: Vec<FaceId>,
    /// Their vertices off the axis (the ones that actually move).
    pub moving_vertices: Vec<VertexId>,
}

/// Plans a fold at `at` (world x, y): picks the touched face, chooses the axis (or takes the crease on `axis`),
/// and collects what moves. `pinned` faces may not move. When the paper's rule picks a crease that cannot be a
/// hinge (a crease that ends inside the paper, as crease patterns opened from other tools have: folding about it
/// would tear), the next crease in the rule's order that can is taken; when none can, the rule's choice is refused.
pub fn plan_fold(
    mesh: &Mesh,
    at: DVec2,
    axis: Option<[DVec2; 2]>,
    layers: Layers,
    pinned: &BTreeSet<FaceId>,
) -> Result<FoldPlan, FoldError> {
    let under = faces_under(mesh, at);
    let touched = *under.first().ok_or(FoldError::NothingUnder(at.x, at.y))?;
    let candidates = match axis {
        Some(line) => vec![named_axis(mesh, touched.face, line)?],
        None => axis_candidates(mesh, &touched)?,
    };
    let mut first_error = None;
    for axis_edge in candidates {
        match plan_about(mesh, &under, axis_edge, layers, pinned) {
            Err(e @ (FoldError::WouldTear | FoldError::FlapBound)) => {
                first_error.get_or_insert(e);
            }
            result => return result,
        }
    }
    Err(first_error.unwrap_or(FoldError::NoCrease))
}

/// The fold of the topmost face of `under` about `axis_edge`.
fn plan_about(
    mesh: &Mesh,
    under: &[Hit],
    axis_edge: EdgeId,
    layers: Layers,
    pinned: &BTreeSet<FaceId>,
) -> Result<FoldPlan, FoldError> {
    let touched = under[0];
    let [a, b] = mesh.edge(axis_edge).ends.map(|v| mesh.vertex(v).world);
    let axis_origin = a;
    let axis_dir = (b - a).normalize();
    let on_axis = |v: VertexId| line_distance3(mesh.vertex(v).world, axis_origin, axis_dir) <= AXIS_EPS * mesh.size();
    let mut seeds = vec![touched.face];
    if layers == Layers::All {
        let touches_axis = |f: FaceId| mesh.face(f).vertices.iter().filter(|&&v| on_axis(v)).count() >= 2;
        seeds.extend(under.iter().map(|h| h.face).filter(|&f| f != touched.face && touches_axis(f)));
    }
    let moving = flood_without_crossing(mesh, &seeds, &on_axis);
    // A top flap that reached, through a closed fold, layers the axis does not divide would have to tear them.
    let tear = if layers == Layers::Top && moving.len() > 1 { FoldError::FlapBound } else { FoldError::WouldTear };
    if wraps_around_axis(mesh, &moving, &on_axis)
        || moving.iter().any(|&f| straddles_axis(mesh, f, axis_origin, axis_dir))
    {
        return Err(tear);
    }
    let moving_vertices = moving_off_axis(mesh, &moving, &on_axis)?;
    if moving.iter().any(|f| pinned.contains(f)) {
        return Err(FoldError::MovesPinned);
    }
    let axis_dir = orient_toward_viewer(mesh, &touched, axis_edge, axis_origin, axis_dir);
    Ok(FoldPlan { touched, axis_edge, axis_origin, axis_dir, moving, moving_vertices })
}

/// The paper's rule: the plane through the face centre and the touch, perpendicular to the face, crosses some of
/// its creases; the crossed crease farthest from the touch is the axis ("hold the door far from the hinge").
/// The face is rigid, so the rule is applied in sheet space. When the line crosses no crease (or the touch is the
/// centre), the crease farthest from the touch is taken. Returned in the rule's order of preference: its choice,
/// then the other crossed creases farthest first, then the rest farthest first.
fn axis_candidates(mesh: &Mesh, touched: &Hit) -> Result<Vec<EdgeId>, FoldError> {
    let face = mesh.face(touched.face);
    let sheet = mesh.face_sheet(touched.face);
    let n = sheet.len();
    let centre = sheet.iter().copied().sum::<DVec2>() / n as f64;
    let p = touched.sheet;
    let creases: Vec<(EdgeId, DVec2, DVec2)> = (0..n)
        .filter_map(|k| {
            let e = mesh.edge_between(face.vertices[k], face.vertices[(k + 1) % n])?;
            (mesh.edge(e).kind == EdgeKind::Crease).then_some((e, sheet[k], sheet[(k + 1) % n]))
        })
        .collect();
    if creases.is_empty() {
        return Err(FoldError::NoCrease);
    }
    let dir = p - centre;
    let mut crossed: Vec<(EdgeId, f64)> = if dir.length() > AXIS_EPS * mesh.size() {
        creases
            .iter()
            .filter_map(|&(e, a, b)| line_meets_segment(centre, dir, a, b).map(|x| (e, (x - p).length())))
            .collect()
    } else {
        Vec::new()
    };
    let mut rest: Vec<(EdgeId, f64)> = creases
        .iter()
        .filter(|(e, _, _)| !crossed.iter().any(|(c, _)| c == e))
        .map(|&(e, a, b)| (e, segment_distance(p, a, b)))
        .collect();
    // The rule's choice (of equally far ones, the last in the face's order), then the others farthest first.
    let farthest = |list: &[(EdgeId, f64)]| list.iter().copied().max_by(|x, y| x.1.total_cmp(&y.1));
    let choice = farthest(&crossed).or_else(|| farthest(&rest)).map(|(e, _)| e).ok_or(FoldError::NoCrease)?;
    crossed.sort_by(|x, y| y.1.total_cmp(&x.1));
    rest.sort_by(|x, y| y.1.total_cmp(&x.1));
    let others = crossed.into_iter().chain(rest).map(|(e, _)| e).filter(|&e| e != choice);
    Ok(std::iter::once(choice).chain(others).collect())
}

fn line_meets_segment(o: DVec2, dir: DVec2, a: DVec2, b: DVec2) -> Option<DVec2> {
    let (da, db) = (cross2(dir, a - o), cross2(dir, b - o));
    if (da > 0.0 && db > 0.0) || (da < 0.0 && db < 0.0) || da == db {
        return None;
    }
    Some(a.lerp(b, da / (da - db)))
}

/// The crease on the named top-view line: one of the touched face's if it has one, else the topmost such crease.
fn named_axis(mesh: &Mesh, touched: FaceId, line: [DVec2; 2]) -> Result<EdgeId, FoldError> {
    let dir = (line[1] - line[0]).normalize_or_zero();
    if dir == DVec2::ZERO {
        return Err(FoldError::AxisNotACrease);
    }
    let tol = AXIS_EPS * mesh.size() * 10.0;
    let on_line = |v: VertexId| cross2(dir, mesh.vertex(v).world.truncate() - line[0]).abs() <= tol;
    let is_axis_crease = |e: EdgeId| {
        let edge = mesh.edge(e);
        edge.kind == EdgeKind::Crease && edge.ends.iter().all(|&v| on_line(v))
    };
    let face = &mesh.face(touched).vertices;
    let own = (0..face.len())
        .filter_map(|k| mesh.edge_between(face[k], face[(k + 1) % face.len()]))
        .find(|&e| is_axis_crease(e));
    let highest = || {
        mesh.edges()
            .map(|(e, _)| e)
            .filter(|&e| is_axis_crease(e))
            .max_by(|&x, &y| edge_height(mesh, x).total_cmp(&edge_height(mesh, y)))
    };
    own.or_else(highest).ok_or(FoldError::AxisNotACrease)
}

fn edge_height(mesh: &Mesh, e: EdgeId) -> f64 {
    mesh.edge(e).ends.iter().map(|&v| mesh.vertex(v).world.z).sum()
}

/// Faces reachable from the seeds through shared edges that do not lie on the axis.
fn flood_without_crossing(mesh: &Mesh, seeds: &[FaceId], on_axis: &dyn Fn(VertexId) -> bool) -> Vec<FaceId> {
    let sides = mesh.edge_faces();
    let mut neighbours: Vec<Vec<FaceId>> = vec![Vec::new(); mesh.face_count()];
    for (e, edge) in mesh.edges() {
        let s = sides[e.index()];
        if let (Some(l), Some(r)) = (s.left, s.right)
            && !(on_axis(edge.ends[0]) && on_axis(edge.ends[1]))
        {
            neighbours[l.index()].push(r);
            neighbours[r.index()].push(l);
        }
    }
    let mut seen = vec![false; mesh.face_count()];
    let mut stack: Vec<FaceId> = seeds.to_vec();
    while let Some(f) = stack.pop() {
        if std::mem::replace(&mut seen[f.index()], true) {
            continue;
        }
        stack.extend(neighbours[f.index()].iter().copied().filter(|g| !seen[g.index()]));
    }
    mesh.face_ids().filter(|f| seen[f.index()]).collect()
}

/// Whether a face lies in a plane with the axis line and has corners on both sides of it: turning it about the
/// axis would tear it, since paper only bends along creases.
fn straddles_axis(mesh: &Mesh, face: FaceId, origin: DVec3, dir: DVec3) -> bool {
    let n = mesh.face_normal(face);
    let eps = AXIS_EPS * mesh.size();
    let pts = mesh.face_world(face);
    if n == DVec3::ZERO || n.dot(dir).abs() > AXIS_EPS || n.dot(pts[0] - origin).abs() > eps {
        return false;
    }
    let side = |p: DVec3| dir.cross(p - origin).dot(n);
    pts.iter().any(|&p| side(p) > eps) && pts.iter().any(|&p| side(p) < -eps)
}

/// Whether the moving faces reach both sides of an axis edge (around its end): the axis does not divide them.
fn wraps_around_axis(mesh: &Mesh, moving: &[FaceId], on_axis: &dyn Fn(VertexId) -> bool) -> bool {
    let mut is_moving = vec![false; mesh.face_count()];
    for &f in moving {
        is_moving[f.index()] = true;
    }
    let sides = mesh.edge_faces();
    mesh.edges().any(|(e, edge)| {
        let s = sides[e.index()];
        on_axis(edge.ends[0])
            && on_axis(edge.ends[1])
            && s.left.is_some_and(|f| is_moving[f.index()])
            && s.right.is_some_and(|f| is_moving[f.index()])
    })
}

/// The moving faces' vertices that leave the axis; refused when one of them is shared with paper that stays.
fn moving_off_axis(
    mesh: &Mesh,
    moving: &[FaceId],
    on_axis: &dyn Fn(VertexId) -> bool,
) -> Result<Vec<VertexId>, FoldError> {
    let mut moves = vec![false; mesh.vertex_count()];
    for &f in moving {
        for &v in &mesh.face(f).vertices {
            moves[v.index()] = !on_axis(v);
        }
    }
    let mut is_moving_face = vec![false; mesh.face_count()];
    for &f in moving {
        is_moving_face[f.index()] = true;
    }
    for (f, face) in mesh.faces() {
        if !is_moving_face[f.index()] && face.vertices.iter().any(|v| moves[v.index()]) {
            return Err(FoldError::WouldTear);
        }
    }
    Ok((0..moves.len()).filter(|&i| moves[i]).map(VertexId::from_index).collect())
}

/// Flips the axis so a positive right-handed turn lifts the touched face toward the viewer (+z). For a face
/// seen edge-on, positive is the valley direction of the touched face instead.
fn orient_toward_viewer(mesh: &Mesh, touched: &Hit, axis_edge: EdgeId, origin: DVec3, dir: DVec3) -> DVec3 {
    let world = mesh.face_world(touched.face);
    let centre = world.iter().copied().sum::<DVec3>() / world.len() as f64;
    let lift = dir.cross(centre - origin).z;
    if lift.abs() > AXIS_EPS * mesh.size() {
        return if lift > 0.0 { dir } else { -dir };
    }
    // Valley direction: about the edge as the touched face walks it counter-clockwise.
    let face = &mesh.face(touched.face).vertices;
    let [a, _] = mesh.edge(axis_edge).ends;
    let k = face.iter().position(|&v| v == a).unwrap_or(0);
    let walks_forward = mesh.edge_between(a, face[(k + 1) % face.len()]) == Some(axis_edge);
    if walks_forward { dir } else { -dir }
}

/// Turns the plan's moving vertices about the axis by `angle_rad` (exact at multiples of 90°).
pub fn rotate(mesh: &mut Mesh, plan: &FoldPlan, angle_rad: f64) {
    let rotation = Rotation::about(plan.axis_dir, angle_rad);
    for &v in &plan.moving_vertices {
        let p = mesh.vertex(v).world;
        mesh.set_world(v, plan.axis_origin + rotation.apply(p - plan.axis_origin));
    }
}

/// Whether a face with world normal `normal` sees its plane from the other side after the rotation `turn`: its
/// plane's upper side ([`upper_side`]) now points against where the turn carried the old one, so the order of the
/// layers in that plane reads in reverse.
pub fn flips(normal: DVec3, turn: impl Fn(DVec3) -> DVec3) -> bool {
    normal != DVec3::ZERO && upper_side(turn(normal)).dot(turn(upper_side(normal))) < 0.0
}

/// How the fold of `plan` by `angle_rad` restacks: `before` and `after` are the mesh before and after the turn.
/// A flap face that now lies in one plane with a face that stayed, overlapping it, came down onto it from the side
/// its centre lies on when the fold is turned back by [`APPROACH_ANGLE`].
pub fn landing(before: &Mesh, after: &Mesh, plan: &FoldPlan, angle_rad: f64) -> Landing {
    let turn = Rotation::about(plan.axis_dir, angle_rad);
    let flipped = plan.moving.iter().map(|&f| flips(before.face_normal(f), |v| turn.apply(v))).collect();
    let mut in_flap = vec![false; after.face_count()];
    plan.moving.iter().for_each(|f| in_flap[f.index()] = true);
    let stacks: Vec<i64> = after.faces().map(|(_, f)| f.stack).collect();
    let stacked = stacking(after, &after.world_positions(), &stacks);
    let back = Rotation::about(plan.axis_dir, -APPROACH_ANGLE * angle_rad.signum());
    let toward_viewer = angle_rad > 0.0;
    let landed_on = stacked
        .pairs
        .iter()
        .filter(|(a, b)| in_flap[a.index()] != in_flap[b.index()])
        .map(|&(a, b)| {
            let (flap, stayed) = if in_flap[a.index()] { (a, b) } else { (b, a) };
            let centre = face_centre(after, flap);
            let earlier = plan.axis_origin + back.apply(centre - plan.axis_origin);
            let side = stacked.up[stayed.index()].dot(earlier - centre);
            let from_above = if side.abs() <= APPROACH_EPS * after.size() { toward_viewer } else { side > 0.0 };
            (stayed, from_above)
        })
        .collect();
    Landing { flap: plan.moving.clone(), flipped, landed_on, toward_viewer }
}

fn face_centre(mesh: &Mesh, face: FaceId) -> DVec3 {
    let pts = mesh.face_world(face);
    pts.iter().copied().sum::<DVec3>() / pts.len() as f64
}

/// A rotation about a unit axis (Rodrigues), with exact sine and cosine at multiples of a quarter turn so that a
/// 180° fold lands exactly flat.
#[derive(Clone, Copy, Debug)]
pub struct Rotation {
    axis: DVec3,
    sin: f64,
    cos: f64,
}

impl Rotation {
    pub fn about(axis: DVec3, angle_rad: f64) -> Self {
        let quarters = angle_rad / std::f64::consts::FRAC_PI_2;
        let (sin, cos) = if (quarters - quarters.round()).abs() < QUARTER_TURN_EPS {
            match (quarters.round() as i64).rem_euclid(4) {
                0 => (0.0, 1.0),
                1 => (1.0, 0.0),
                2 => (0.0, -1.0),
                _ => (-1.0, 0.0),
            }
        } else {
            angle_rad.sin_cos()
        };
        Self { axis, sin, cos }
    }

    pub fn apply(&self, v: DVec3) -> DVec3 {
        let k = self.axis;
        v * self.cos + k.cross(v) * self.sin + k * k.dot(v) * (1.0 - self.cos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_quarter_turns_flip_a_plane_once_like_one_half_turn() {
        let quarter = Rotation::about(DVec3::X, std::f64::consts::FRAC_PI_2);
        let half = Rotation::about(DVec3::X, std::f64::consts::PI);
        assert!(flips(DVec3::Z, |v| half.apply(v)));
        let first = flips(DVec3::Z, |v| quarter.apply(v));
        let second = flips(quarter.apply(DVec3::Z), |v| quarter.apply(v));
        assert!(first != second, "exactly one of the two quarter turns flips the plane");
    }
}
