//! The fold tool (a finger's by default), after the 2006 paper: touching a face highlights it with its
//! automatically chosen axis and the rotation circle; dragging turns it live, the angle following the pointer
//! projected onto the plane through the touch perpendicular to the axis; lifting makes the fold. A tap selects a
//! face; a tap on another crease of the selected face makes that crease its axis.

use std::collections::BTreeSet;
use std::f64::consts::PI;

use glam::{DVec2, DVec3};
use kamiori_core::{EdgeKind, FaceId, FoldPlan, Model, Op, pick_top, plan_fold, rotate};

use super::snap::SNAP_RADIUS_PX;
use super::{CommitKind, GuideCircle, Preview, Tool, ToolCommand, ToolContext, screen_distance_to_segment, xy};
use crate::input::gesture::TAP_SLOP_PX;
use crate::input::{PointerId, ToolGesture, ToolPhase};
use crate::view::{ScreenView, cast, ray_plane};

/// The rotation plane counts as seen edge-on when the view direction leans out of it by less than this (sine).
pub const EDGE_ON_SIN: f64 = 0.342; // 20 degrees
/// How far the view is tilted when the rotation plane is seen edge-on.
pub const NUDGE_DEG: f64 = 15.0;
/// Angles within this many degrees of ±180 become ±180 (flat).
pub const FLAT_SNAP_DEG: f64 = 15.0;
/// Angles within this many degrees of a multiple of [`ANGLE_STEP_DEG`] snap to it.
pub const STEP_SNAP_DEG: f64 = 3.0;
/// The angle grid of the snap.
pub const ANGLE_STEP_DEG: f64 = 15.0;
/// A fold of less than this (degrees) is no fold: lifting makes nothing.
pub const MIN_FOLD_DEG: f64 = 1.0;

/// Where a fold would be made: the top-view point touched, the named axis if any, and the core's plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Grip {
    pub at: DVec2,
    pub axis: Option<[[f64; 2]; 2]>,
    pub plan: FoldPlan,
}

/// The fold tool's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum FoldTool {
    #[default]
    Idle,
    /// A face chosen by a tap, shown with its axis until the next touch.
    Selected(Grip),
    /// A contact is down and has not moved yet.
    Pressed {
        pointer: PointerId,
        start_px: DVec2,
        grip: Option<Grip>,
        /// A crease of the selected face under the touch (world x, y ends): a tap makes it the axis.
        axis_tap: Option<[[f64; 2]; 2]>,
        before: Option<Grip>,
    },
    /// The face turns with the pointer.
    Rotating { pointer: PointerId, grip: Grip, angle_rad: f64, before: Option<Grip> },
}

impl Tool for FoldTool {
    /// One gesture event in, the next state and the commands out.
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        match (self, g.phase) {
            (FoldTool::Idle, ToolPhase::Begin) => press(None, g, cx),
            (FoldTool::Selected(sel), ToolPhase::Begin) => press(Some(sel), g, cx),
            (FoldTool::Pressed { pointer, start_px, grip, axis_tap, before }, ToolPhase::Move)
                if pointer == g.pointer =>
            {
                match grip {
                    Some(grip) if (g.pos_px - start_px).length() > TAP_SLOP_PX => {
                        start_rotating(pointer, grip, before, g, cx)
                    }
                    grip => (FoldTool::Pressed { pointer, start_px, grip, axis_tap, before }, Vec::new()),
                }
            }
            (FoldTool::Pressed { pointer, grip, axis_tap, before, .. }, ToolPhase::End { tap })
                if pointer == g.pointer =>
            {
                lift_without_turning(grip, axis_tap, before, tap, cx)
            }
            (FoldTool::Rotating { pointer, grip, angle_rad, before }, ToolPhase::Move) if pointer == g.pointer => {
                let angle_rad = pointer_angle(&grip.plan, cx.view, g.pos_px, angle_rad).unwrap_or(angle_rad);
                let commands = rotating_commands(&grip, angle_rad, cx);
                (FoldTool::Rotating { pointer, grip, angle_rad, before }, commands)
            }
            (FoldTool::Rotating { pointer, grip, angle_rad, .. }, ToolPhase::End { .. }) if pointer == g.pointer => {
                finish(grip, angle_rad, cx)
            }
            (FoldTool::Pressed { before, .. } | FoldTool::Rotating { before, .. }, ToolPhase::Cancel) => {
                restore(before, cx)
            }
            (state, _) => (state, Vec::new()),
        }
    }
}

/// Touch-down: the face under the pointer, its plan, and whether the touch is on another crease of the
/// selected face.
fn press(before: Option<Grip>, g: &ToolGesture, cx: &ToolContext) -> (FoldTool, Vec<ToolCommand>) {
    let mesh = &cx.model.mesh;
    let axis_tap = before.as_ref().and_then(|sel| crease_near(cx, sel, g.pos_px));
    let hit = cast(mesh, cx.view, g.pos_px).filter(|h| h.face.is_some());
    let mut commands = Vec::new();
    let grip = hit.and_then(|h| {
        let at = h.world.truncate();
        let same_face = |sel: &Grip| pick_top(mesh, at).map(|t| t.face) == Some(sel.plan.touched.face);
        let axis = before.as_ref().filter(|s| same_face(s)).and_then(|s| s.axis);
        match make_grip(cx, at, axis) {
            Ok(grip) => Some(grip),
            Err(message) => {
                if axis_tap.is_none() {
                    commands.push(ToolCommand::Message(message));
                }
                None
            }
        }
    });
    let preview = match (&grip, &before) {
        (Some(grip), _) => grip_preview(grip, 0.0, cx),
        (None, Some(sel)) if axis_tap.is_some() => grip_preview(sel, 0.0, cx),
        _ => Preview::default(),
    };
    commands.push(ToolCommand::Preview(Box::new(preview)));
    (FoldTool::Pressed { pointer: g.pointer, start_px: g.pos_px, grip, axis_tap, before }, commands)
}

fn start_rotating(
    pointer: PointerId,
    grip: Grip,
    before: Option<Grip>,
    g: &ToolGesture,
    cx: &ToolContext,
) -> (FoldTool, Vec<ToolCommand>) {
    let mut commands = Vec::new();
    let (_, view_dir) = cx.view.ray(g.pos_px);
    if view_dir.dot(grip.plan.axis_dir).abs() < EDGE_ON_SIN {
        commands.push(ToolCommand::NudgeView { toward: grip.plan.axis_dir, angle_rad: NUDGE_DEG.to_radians() });
    }
    let angle_rad = pointer_angle(&grip.plan, cx.view, g.pos_px, 0.0).unwrap_or(0.0);
    commands.extend(rotating_commands(&grip, angle_rad, cx));
    (FoldTool::Rotating { pointer, grip, angle_rad, before }, commands)
}

fn lift_without_turning(
    grip: Option<Grip>,
    axis_tap: Option<[[f64; 2]; 2]>,
    before: Option<Grip>,
    tap: bool,
    cx: &ToolContext,
) -> (FoldTool, Vec<ToolCommand>) {
    if let (true, Some(line), Some(sel)) = (tap, axis_tap, &before) {
        return match make_grip(cx, sel.at, Some(line)) {
            Ok(grip) => {
                let preview = grip_preview(&grip, 0.0, cx);
                (FoldTool::Selected(grip), vec![ToolCommand::Preview(Box::new(preview))])
            }
            Err(message) => {
                let preview = grip_preview(sel, 0.0, cx);
                (
                    FoldTool::Selected(sel.clone()),
                    vec![ToolCommand::Message(message), ToolCommand::Preview(Box::new(preview))],
                )
            }
        };
    }
    match grip {
        Some(grip) => {
            let preview = grip_preview(&grip, 0.0, cx);
            (FoldTool::Selected(grip), vec![ToolCommand::Preview(Box::new(preview))])
        }
        None => (FoldTool::Idle, vec![ToolCommand::Preview(Box::default())]),
    }
}

/// The lift after turning: the fold, at the snapped angle.
fn finish(grip: Grip, angle_rad: f64, cx: &ToolContext) -> (FoldTool, Vec<ToolCommand>) {
    let angle_deg = snap_angle_deg(angle_rad.to_degrees());
    if angle_deg.abs() < MIN_FOLD_DEG {
        let preview = grip_preview(&grip, 0.0, cx);
        return (FoldTool::Selected(grip), vec![ToolCommand::Preview(Box::new(preview))]);
    }
    if let Some(message) = blocked_by_pin(&grip, cx) {
        return (FoldTool::Idle, vec![ToolCommand::Preview(Box::default()), ToolCommand::Message(message)]);
    }
    let op = Op::Fold {
        at: xy(grip.plan.touched.world),
        angle: angle_deg,
        axis: grip.axis,
        layers: cx.layers,
        unfold: cx.unfold,
    };
    let commit = ToolCommand::Commit { ops: vec![op], title: fold_title(angle_deg), kind: CommitKind::Fold };
    (FoldTool::Idle, vec![ToolCommand::Preview(Box::default()), commit])
}

fn restore(before: Option<Grip>, cx: &ToolContext) -> (FoldTool, Vec<ToolCommand>) {
    match before {
        Some(sel) => {
            let preview = grip_preview(&sel, 0.0, cx);
            (FoldTool::Selected(sel), vec![ToolCommand::Preview(Box::new(preview))])
        }
        None => (FoldTool::Idle, vec![ToolCommand::Preview(Box::default())]),
    }
}

/// A step title for a fold by `angle_deg`.
pub fn fold_title(angle_deg: f64) -> String {
    let kind = if angle_deg > 0.0 { "Valley fold" } else { "Mountain fold" };
    if (angle_deg.abs() - 180.0).abs() < 1e-9 { kind.to_string() } else { format!("{kind} ({:.0}°)", angle_deg.abs()) }
}

/// Plans a fold at `at` with the pins (the document's and the fingers') holding their faces.
fn make_grip(cx: &ToolContext, at: DVec2, axis: Option<[[f64; 2]; 2]>) -> Result<Grip, String> {
    let mesh = &cx.model.mesh;
    let named = axis.map(|[a, b]| [DVec2::from(a), DVec2::from(b)]);
    let pinned = pinned_faces(cx);
    let plan = plan_fold(mesh, at, named, cx.layers, &pinned).map_err(|e| capitalise(&e.to_string()))?;
    Ok(Grip { at, axis, plan })
}

/// Faces held by the document's pins and by the fingers pinning now.
fn pinned_faces(cx: &ToolContext) -> BTreeSet<FaceId> {
    let mut held = cx.model.pinned_faces();
    held.extend(cx.held.iter().filter_map(|p| pick_top(&cx.model.mesh, p.world.truncate()).map(|h| h.face)));
    held
}

fn blocked_by_pin(grip: &Grip, cx: &ToolContext) -> Option<String> {
    let pinned = pinned_faces(cx);
    grip.plan.moving.iter().any(|f| pinned.contains(f)).then(|| "A pin holds the paper that would turn.".to_string())
}

/// A crease edge of the selected face (not its axis) within the snap radius of the touch, as a world x, y line.
fn crease_near(cx: &ToolContext, sel: &Grip, screen_px: DVec2) -> Option<[[f64; 2]; 2]> {
    let mesh = &cx.model.mesh;
    let face = &mesh.face(sel.plan.touched.face).vertices;
    let n = face.len();
    (0..n)
        .filter_map(|k| mesh.edge_between(face[k], face[(k + 1) % n]))
        .filter(|&e| e != sel.plan.axis_edge && mesh.edge(e).kind == EdgeKind::Crease)
        .map(|e| (e, mesh.edge(e).ends.map(|v| mesh.vertex(v).world)))
        .map(|(_, [a, b])| ([a, b], screen_distance_to_segment(cx.view, a, b, screen_px)))
        .filter(|(_, d)| *d <= SNAP_RADIUS_PX)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|([a, b], _)| [xy(a), xy(b)])
}

fn rotating_commands(grip: &Grip, angle_rad: f64, cx: &ToolContext) -> Vec<ToolCommand> {
    let mut commands = Vec::new();
    let angle = match blocked_by_pin(grip, cx) {
        Some(message) => {
            commands.push(ToolCommand::Message(message));
            0.0
        }
        None => snap_angle_deg(angle_rad.to_degrees()).to_radians(),
    };
    commands.push(ToolCommand::Preview(Box::new(grip_preview(grip, angle, cx))));
    commands
}

/// The face, its axis and rotation circle, and the paper turned by `angle_rad` (a rotated copy of the model).
fn grip_preview(grip: &Grip, angle_rad: f64, cx: &ToolContext) -> Preview {
    let plan = &grip.plan;
    let mesh = &cx.model.mesh;
    let axis = mesh.edge(plan.axis_edge).ends.map(|v| mesh.vertex(v).world);
    let (centre, radius) = circle_of(plan);
    let model = (angle_rad != 0.0).then(|| turned(cx.model, plan, angle_rad));
    let rotation = kamiori_core::fold::Rotation::about(plan.axis_dir, angle_rad);
    let grip_world = plan.axis_origin + rotation.apply(plan.touched.world - plan.axis_origin);
    Preview {
        highlight_face: Some(plan.touched.face),
        axis: Some(axis),
        rotation_circle: Some(GuideCircle { centre, normal: plan.axis_dir, radius }),
        snap_markers: vec![grip_world],
        model,
        ..Preview::default()
    }
}

/// The model with the plan's flap turned (the live preview; the document is untouched).
pub fn turned(model: &Model, plan: &FoldPlan, angle_rad: f64) -> Model {
    let mut copy = model.clone();
    rotate(&mut copy.mesh, plan, angle_rad);
    copy
}

/// The rotation circle: centred on the axis at the foot of the touch point, through the touch point.
fn circle_of(plan: &FoldPlan) -> (DVec3, f64) {
    let p = plan.touched.world;
    let foot = plan.axis_origin + plan.axis_dir * (p - plan.axis_origin).dot(plan.axis_dir);
    (foot, (p - foot).length())
}

/// The fold angle the pointer asks for, near `previous` (continuous through ±180, kept in [-180, 180] degrees).
///
/// When the rotation plane G (through the touch, perpendicular to the axis) is seen well, the pointer's ray meets
/// it and the angle is the turn from the touch point to that point about the axis. When G is seen edge-on (a top
/// view of flat paper), the ray meets the face's own plane instead and the angle is the one whose top-view image
/// the pointer is at: the touch point seen at distance d from the axis after turning by θ lies at d·cos θ, so
/// θ = acos(distance / d), toward the viewer.
pub fn pointer_angle(plan: &FoldPlan, view: &dyn ScreenView, screen_px: DVec2, previous: f64) -> Option<f64> {
    let (origin, dir) = view.ray(screen_px);
    let (centre, radius) = circle_of(plan);
    if radius <= f64::EPSILON {
        return None;
    }
    let a = plan.axis_dir;
    let r0 = plan.touched.world - centre;
    let angle = if dir.dot(a).abs() >= EDGE_ON_SIN {
        let q = ray_plane(origin, dir, plan.touched.world, a)?;
        let r1 = q - centre;
        a.dot(r0.cross(r1)).atan2(r0.dot(r1))
    } else {
        let normal = a.cross(r0).normalize_or_zero();
        let x = ray_plane(origin, dir, centre, normal)?;
        let d = (x - centre).dot(r0) / (radius * radius);
        d.clamp(-1.0, 1.0).acos()
    };
    let mut unwrapped = angle;
    while unwrapped - previous > PI {
        unwrapped -= 2.0 * PI;
    }
    while unwrapped - previous < -PI {
        unwrapped += 2.0 * PI;
    }
    Some(unwrapped.clamp(-PI, PI))
}

/// Snaps a fold angle: near ±180 to ±180, near a multiple of 15 to it.
pub fn snap_angle_deg(angle_deg: f64) -> f64 {
    if angle_deg.abs() >= 180.0 - FLAT_SNAP_DEG {
        return 180.0 * angle_deg.signum();
    }
    let grid = (angle_deg / ANGLE_STEP_DEG).round() * ANGLE_STEP_DEG;
    if (angle_deg - grid).abs() <= STEP_SNAP_DEG { grid } else { angle_deg }
}

fn capitalise(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect::<String>() + ".",
        None => String::new(),
    }
}
