//! A named fold in motion: the path between the flat state before the fold and the flat state after it, through
//! 3D, faces rigid. The creases the fold makes and uses turn together: each joint's fold angle goes linearly from
//! where it was (0, or ±π by the layer order) to where the fold leaves it (in three phases where a crease folded
//! flat turns over, as a reverse fold's spine does: see [`Schedule`]), and the kinematic solve
//! ([`crate::solver::kinematic`]) keeps the faces joined (loop closure) as near those angles as paper allows, each
//! frame warm-started from the last. The faces that do not move stay still (in three phases one of them anchors
//! the path and the others are held by their angles, as the flap's layers part).

use glam::{DVec2, DVec3};

use crate::contact::crosses;
use crate::geometry::tolerance::{FLAT_TURN_EPS, KINEMATIC_CLOSED, MOTION_CROSSING_EPS, WELD_EPS};
use crate::geometry::{bounds3, in_convex};
use crate::mesh::{FaceId, Mesh};
use crate::named::flat_view::FlatView;
use crate::solver::kinematic::{KinematicParams, Linkage, Placement};

/// Kinematic steps per frame toward the frame's angles.
const STEPS_PER_FRAME: usize = 3;
/// Steps per frame that close the joints, at most.
const CLOSING_STEPS_PER_FRAME: usize = 8;

/// The world positions of `after`'s vertices at `frames` moments of the fold from `before` (the same sheet before
/// the fold: `after` may have more faces, cut from `before`'s), the last frame exactly `after`. `None` when the
/// two are not flat states of one sheet.
pub fn fold_frames(before: &Mesh, after: &Mesh, frames: usize) -> Option<Vec<Vec<DVec3>>> {
    let (view_before, view_after) = (FlatView::read(before).ok()?, FlatView::read(after).ok()?);
    let eps = WELD_EPS * after.size();
    // Each face of `after` lay inside one face of `before`.
    let origin: Vec<FaceId> = after
        .face_ids()
        .map(|f| {
            let sheet = after.face_sheet(f);
            let centre = sheet.iter().copied().sum::<DVec2>() / sheet.len() as f64;
            before.face_ids().find(|&g| in_convex(&before.face_sheet(g), centre, eps))
        })
        .collect::<Option<_>>()?;
    let start: Vec<Placement> = after
        .face_ids()
        .map(|f| {
            let map = before.face_map(origin[f.index()])?;
            let sheet = after.face_sheet(f);
            let world: Vec<DVec3> = sheet.iter().map(|&s| map.world_of(s)).collect();
            Placement::fit(&sheet, &world)
        })
        .collect::<Option<_>>()?;
    let mut linkage = Linkage::new(after, &[]);
    let end = linkage.placements.clone();
    // Faces that end where they began hold still (at least one does, or the first face anchors the path).
    let mut fixed: Vec<bool> = start.iter().zip(&end).map(|(a, b)| same_place(a, b, after, eps)).collect();
    if !fixed.iter().any(|&f| f) {
        fixed[0] = true;
    }
    let end_angles = signed_angles(&linkage, &view_after, &|f| FaceId::from_index(f));
    linkage.placements = start;
    linkage.fixed = fixed;
    let start_angles = signed_angles(&linkage, &view_before, &|f| origin[f]);
    linkage.angles = start_angles.clone();
    let phased = Schedule::new(&linkage, &start_angles, &end_angles, eps);
    if phased.in_phases() {
        // The flap opens: its layers part, so only one face anchors the path (the other still faces are held by
        // their angles). Where opening it flat would push paper through other paper (a flap held between other
        // layers, as the crane's neck is), the fold goes the linear way instead, which hardly leaves the flat.
        let mut opening = linkage.clone();
        let anchor = opening.fixed.iter().position(|&f| f).unwrap_or(0);
        opening.fixed = (0..opening.fixed.len()).map(|f| f == anchor).collect();
        if let Some(frames) = play(opening, &phased, after, frames, true) {
            return Some(frames);
        }
    }
    play(linkage, &Schedule::linear(&start_angles, &end_angles), after, frames, false)
}

/// The frames of the linkage (at the fold's start) driven by `schedule`, the last one exactly `after`; `None`
/// as soon as a frame has two faces crossing, when `uncrossed` asks for that check.
fn play(
    mut linkage: Linkage,
    schedule: &Schedule,
    after: &Mesh,
    frames: usize,
    uncrossed: bool,
) -> Option<Vec<Vec<DVec3>>> {
    let params = KinematicParams::default();
    let mut out = Vec::with_capacity(frames);
    let mut positions = after.world_positions();
    let free = vec![None; linkage.joints.len()];
    let closed = KINEMATIC_CLOSED * after.size();
    for k in 1..=frames.max(1) {
        if k == frames.max(1) {
            out.push(after.world_positions());
            break;
        }
        let t = k as f64 / frames as f64;
        let targets: Vec<Option<(f64, f64)>> =
            (0..linkage.joints.len()).map(|j| Some((schedule.angle(j, t), params.angle_weight))).collect();
        for _ in 0..STEPS_PER_FRAME {
            linkage.step(&targets, None, &params);
        }
        // Then close the joints the angles could not keep closed (the loops round the fold's vertices).
        for _ in 0..CLOSING_STEPS_PER_FRAME {
            if linkage.joint_gap() <= closed {
                break;
            }
            linkage.step(&free, None, &params);
        }
        linkage.positions(&mut positions);
        if uncrossed && frame_crosses(after, &positions) {
            return None;
        }
        out.push(positions.clone());
    }
    Some(out)
}

/// Whether two faces of `mesh` placed at `frame` cross each other.
fn frame_crosses(mesh: &Mesh, frame: &[DVec3]) -> bool {
    let eps = MOTION_CROSSING_EPS * mesh.size();
    let corners: Vec<Vec<DVec3>> =
        mesh.faces().map(|(_, f)| f.vertices.iter().map(|v| frame[v.index()]).collect()).collect();
    let boxes: Vec<(DVec3, DVec3)> = corners.iter().map(|c| bounds3(c.iter().copied())).collect();
    (0..corners.len()).any(|i| {
        (i + 1..corners.len()).any(|j| {
            let ((lo_a, hi_a), (lo_b, hi_b)) = (boxes[i], boxes[j]);
            lo_a.cmple(hi_b + eps).all() && lo_b.cmple(hi_a + eps).all() && crosses(&corners[i], &corners[j], eps)
        })
    })
}

/// How each joint's angle goes from the start of the fold to its end. Mostly linearly, all together. But where a
/// crease folded flat turns over to fold flat the other way (a reverse fold's spine past its hinges: inside out),
/// its vertex has two straight crease lines (the spine and the reverse line), and such a vertex folds rigidly along
/// one line at a time only. Then the fold goes in three phases, as one would precrease it: the spine opens flat
/// (with the flat creases that meet it there), the other creases turn, and the spine folds again, the other way
/// where it turns over.
struct Schedule {
    start: Vec<f64>,
    end: Vec<f64>,
    /// Per joint: opens flat in the first phase and folds again in the last.
    opens: Vec<bool>,
}

impl Schedule {
    /// Every joint linearly from `start` to `end`, all together.
    fn linear(start: &[f64], end: &[f64]) -> Self {
        Self { start: start.to_vec(), end: end.to_vec(), opens: vec![false; start.len()] }
    }

    fn new(linkage: &Linkage, start: &[f64], end: &[f64], eps: f64) -> Self {
        let pi = std::f64::consts::PI - FLAT_TURN_EPS;
        let flat_folded = |j: usize| !linkage.joints[j].facet && start[j].abs() >= pi && end[j].abs() >= pi;
        let turns_over = |j: usize| flat_folded(j) && start[j] * end[j] < 0.0;
        let over: Vec<[DVec2; 2]> =
            (0..linkage.joints.len()).filter(|&j| turns_over(j)).map(|j| linkage.joints[j].ends).collect();
        let meets_over =
            |j: usize| linkage.joints[j].ends.iter().any(|p| over.iter().flatten().any(|q| p.distance(*q) <= eps));
        let opens = (0..linkage.joints.len()).map(|j| turns_over(j) || (flat_folded(j) && meets_over(j))).collect();
        Self { start: start.to_vec(), end: end.to_vec(), opens }
    }

    fn in_phases(&self) -> bool {
        self.opens.iter().any(|&o| o)
    }

    /// Joint `j`'s angle at `t` (0 to 1) of the fold.
    fn angle(&self, j: usize, t: f64) -> f64 {
        let (a, b) = (self.start[j], self.end[j]);
        if !self.in_phases() {
            return a + (b - a) * t;
        }
        let phase = (3.0 * t).clamp(0.0, 3.0);
        match (self.opens[j], phase) {
            (true, p) if p <= 1.0 => a * (1.0 - p),
            (true, p) if p <= 2.0 => 0.0,
            (true, p) => b * (p - 2.0),
            (false, p) if p <= 1.0 => a,
            (false, p) if p <= 2.0 => a + (b - a) * (p - 1.0),
            (false, _) => b,
        }
    }
}

/// Whether a face has the same placement at both ends.
fn same_place(a: &Placement, b: &Placement, mesh: &Mesh, eps: f64) -> bool {
    let s = mesh.size();
    [DVec2::ZERO, DVec2::X * s, DVec2::Y * s].iter().all(|&p| (a.world_of(p) - b.world_of(p)).length() <= eps)
}

/// Each joint's fold angle in a flat state: 0, or ±π with the sign the layer order gives (positive when the
/// second face lies on the first's front side, the joint's turn then being a valley seen from that front).
/// `face_in_view` maps a linkage face to the face of the view's mesh it lies in.
fn signed_angles(linkage: &Linkage, view: &FlatView, face_in_view: &dyn Fn(usize) -> FaceId) -> Vec<f64> {
    linkage
        .joints
        .iter()
        .enumerate()
        .map(|(j, joint)| {
            let a = linkage.angles_now(j);
            if a.abs() < std::f64::consts::PI - FLAT_TURN_EPS {
                return a;
            }
            let (f, g) = (face_in_view(joint.f), face_in_view(joint.g));
            let g_above = view.is_above(g, f).unwrap_or(a > 0.0);
            let on_front = g_above != view.flipped[f.index()];
            let front_turn = linkage.front_turn(j);
            std::f64::consts::PI * if on_front == (front_turn > 0.0) { 1.0 } else { -1.0 }
        })
        .collect()
}
