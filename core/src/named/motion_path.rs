//! A named fold in motion: the path between the flat state before the fold and the flat state after it, through
//! 3D, faces rigid. The creases the fold makes and uses turn together: each joint's fold angle goes linearly from
//! where it was (0, or ±π by the layer order) to where the fold leaves it, and the kinematic solve
//! ([`crate::solver::kinematic`]) keeps the faces joined (loop closure) as near those angles as paper allows, each
//! frame warm-started from the last. The faces that do not move stay still.

use glam::{DVec2, DVec3};

use crate::geometry::in_convex;
use crate::geometry::tolerance::{FLAT_TURN_EPS, KINEMATIC_CLOSED, WELD_EPS};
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
            start_angles.iter().zip(&end_angles).map(|(a, b)| Some((a + (b - a) * t, params.angle_weight))).collect();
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
        out.push(positions.clone());
    }
    Some(out)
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
