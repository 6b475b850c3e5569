//! The drag tool: grab the paper under the pointer and pull that point; pins (the document's and a second
//! finger's) hold, creases give way, faces stay rigid. The pointer moves the grabbed point
//! on the pointer's ray (see [`pulled_to`]). While pulling, the paper follows live: a copy of the model (the
//! fingers' pins added) is pulled toward the pointer by a few solver steps per move, warm from the last move, so
//! the cost per move stays bounded however stiff the pull. Lifting commits `Op::Drag`, which runs the pull to the
//! end on the document and goes only as far as the paper allows.

use glam::{DVec2, DVec3};
use kamiori_core::{DragTarget, Model, Op, SolverParams, pick_top, settle};

use super::{CommitKind, Preview, Tool, ToolCommand, ToolContext, xy};
use crate::input::gesture::TAP_SLOP_PX;
use crate::input::{PointerId, ToolGesture, ToolPhase};
use crate::view::{cast, ray_plane};

/// Solver steps the live preview runs per pointer move.
pub const LIVE_STEPS_PER_MOVE: usize = 60;

/// The drag tool's state.
#[derive(Clone, Debug, Default)]
pub enum DragTool {
    #[default]
    Idle,
    /// Holding the material point that was under `start_px`, now pulled toward `target`; `live` is the paper as
    /// the preview shows it (`None` until the first move, or when nothing can be pulled there).
    Pulling { pointer: PointerId, start_px: DVec2, grab: DVec3, target: DVec3, live: Option<Box<Model>> },
}

impl Tool for DragTool {
    /// One gesture event in, the next state and the commands out.
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        match (self, g.phase) {
            (DragTool::Idle, ToolPhase::Begin) => grab(g, cx),
            (DragTool::Pulling { pointer, start_px, grab, live, .. }, ToolPhase::Move) if pointer == g.pointer => {
                let target = pulled_to(grab, g.pos_px, cx).unwrap_or(grab);
                let live = follow(cx, live, grab, target);
                let preview = pull_preview(grab, target, live.as_deref().cloned());
                (DragTool::Pulling { pointer, start_px, grab, target, live }, vec![preview])
            }
            (DragTool::Pulling { pointer, start_px, grab, target, .. }, ToolPhase::End { .. })
                if pointer == g.pointer =>
            {
                let clear = ToolCommand::Preview(Box::default());
                if (g.pos_px - start_px).length() <= TAP_SLOP_PX {
                    return (DragTool::Idle, vec![clear]);
                }
                let op = Op::Drag { at: xy(grab), to: target.to_array() };
                (
                    DragTool::Idle,
                    vec![clear, ToolCommand::Commit { ops: vec![op], title: "Pull".into(), kind: CommitKind::Pull }],
                )
            }
            (DragTool::Pulling { .. }, ToolPhase::Cancel) => {
                (DragTool::Idle, vec![ToolCommand::Preview(Box::default())])
            }
            (state, _) => (state, Vec::new()),
        }
    }
}

fn grab(g: &ToolGesture, cx: &ToolContext) -> (DragTool, Vec<ToolCommand>) {
    match cast(&cx.model.mesh, cx.view, g.pos_px).filter(|h| h.face.is_some()) {
        Some(hit) => {
            let state = DragTool::Pulling {
                pointer: g.pointer,
                start_px: g.pos_px,
                grab: hit.world,
                target: hit.world,
                live: None,
            };
            (state, vec![pull_preview(hit.world, hit.world, None)])
        }
        None => (DragTool::Idle, vec![ToolCommand::Message("Touch the paper to pull it.".into())]),
    }
}

/// Where the pointer puts the grabbed point. Held paper swings about its pins as a hand feels it: the point stays
/// as far from the nearest pin as it is now, on the pointer's ray, on the side toward the viewer (so a pull on a
/// flat sheet seen from the top lifts it). Free paper moves in the plane through the point facing the viewer.
fn pulled_to(grab: DVec3, screen_px: DVec2, cx: &ToolContext) -> Option<DVec3> {
    let (origin, dir) = cx.view.ray(screen_px);
    let pins = cx.model.pins.iter().map(|p| p.world).chain(cx.held.iter().map(|h| h.world));
    let nearest = pins.min_by(|a, b| (*a - grab).length().total_cmp(&(*b - grab).length()));
    match nearest {
        Some(pin) => Some(ray_sphere_or_nearest(origin, dir, pin, (grab - pin).length())),
        None => ray_plane(origin, dir, grab, -dir),
    }
}

/// The first point where the ray meets the sphere, or the ray's point nearest to the sphere when it misses.
fn ray_sphere_or_nearest(origin: DVec3, dir: DVec3, centre: DVec3, radius: f64) -> DVec3 {
    let to_centre = centre - origin;
    let along = to_centre.dot(dir);
    let closest = origin + dir * along;
    let miss2 = (closest - centre).length_squared();
    let r2 = radius * radius;
    if miss2 <= r2 { closest - dir * (r2 - miss2).sqrt() } else { closest }
}

/// The live paper one move on: `live` (or, at the first move, the model with the fingers' pins added) with the
/// material point under `grab` pulled toward `target` by [`LIVE_STEPS_PER_MOVE`] solver steps, contact on. Free
/// paper moves exactly, as the op moves it. `None` when there is nothing to pull there or the solver fails (the
/// preview then shows the document's paper; lifting says why).
fn follow(cx: &ToolContext, live: Option<Box<Model>>, grab: DVec3, target: DVec3) -> Option<Box<Model>> {
    if cx.model.pins.is_empty() && cx.held.is_empty() {
        let mut moved = Box::new(cx.model.clone());
        moved.apply(&Op::Drag { at: xy(grab), to: target.to_array() }, cx.ops).ok()?;
        return Some(moved);
    }
    let mut model = match live {
        Some(model) => model,
        None => {
            let mut copy = Box::new(cx.model.clone());
            for pin in cx.held {
                copy.apply(&Op::Pin { at: xy(pin.world) }, cx.ops).ok()?;
            }
            copy
        }
    };
    // The material point the op will pull: the topmost under the grab, on the document's paper.
    let hit = pick_top(&cx.model.mesh, grab.truncate())?;
    let pull = DragTarget::new(&model.mesh, hit.face, hit.sheet, target)?;
    let params = SolverParams { contact_thickness: Some(cx.ops.thickness), ..*cx.ops.params };
    let held = model.held_vertices();
    let Model { mesh, velocities, .. } = &mut *model;
    settle(mesh, velocities, cx.ops.mode, &params, &held, Some(pull), LIVE_STEPS_PER_MOVE).ok()?;
    Some(model)
}

fn pull_preview(grab: DVec3, target: DVec3, model: Option<Model>) -> ToolCommand {
    ToolCommand::Preview(Box::new(Preview {
        stroke: Some([grab, target]),
        snap_markers: vec![target],
        model,
        ..Preview::default()
    }))
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_pull_on_pinned_paper_seen_from_above_lifts_it() {
        let target =
            super::ray_sphere_or_nearest(DVec3::new(0.5, 0.6, 10.0), DVec3::NEG_Z, DVec3::new(0.5, 0.25, 0.0), 0.5);
        assert!((target - DVec3::new(0.5, 0.6, (0.25f64 - 0.35 * 0.35).sqrt())).length() < 1e-12, "{target}");
    }

    use super::*;
    use crate::input::PointerKind;
    use crate::tools::{HeldPin, NamedChoice, NamedKind};
    use crate::view::{ScreenView, TopView};
    use kamiori_core::{Document, Layers, OpContext, PaperSpec};

    fn context<'a>(doc: &'a Document, view: &'a TopView, held: &'a [HeldPin]) -> ToolContext<'a> {
        let ops = OpContext { mode: doc.solver(), params: doc.params(), step: 0, thickness: doc.thickness() };
        let named = NamedChoice { kind: NamedKind::Valley, width: 0.1 };
        ToolContext { model: doc.model(), view, layers: Layers::All, held, unfold: false, axiom: 1, named, ops }
    }

    fn preview_model(out: &[ToolCommand]) -> Option<&Model> {
        out.iter().find_map(|c| match c {
            ToolCommand::Preview(p) => p.model.as_ref(),
            _ => None,
        })
    }

    #[test]
    fn pinned_paper_follows_the_pull_live_and_the_commit_finishes_it() {
        // A sheet creased in half, held by a finger on the bottom half; the top half is pulled up toward the viewer.
        let mut doc = Document::new(PaperSpec::default()).expect("sheet");
        doc.apply(Op::crease([0.0, 0.5], [1.0, 0.5], Layers::All)).expect("crease");
        let view = TopView { px_per_unit: 400.0, origin_px: DVec2::new(0.0, 400.0) };
        let held = [HeldPin { world: DVec3::new(0.5, 0.2, 0.0) }];
        let cx = context(&doc, &view, &held);
        let (mut tool, _) =
            DragTool::Idle.handle(&gesture(ToolPhase::Begin, view.project(DVec3::new(0.5, 0.9, 0.0))), &cx);
        let mut lifts = Vec::new();
        for _ in 0..6 {
            let out;
            (tool, out) = tool.handle(&gesture(ToolPhase::Move, view.project(DVec3::new(0.5, 0.8, 0.0))), &cx);
            let live = preview_model(&out).expect("the pull shows the paper moving");
            assert!(live.mesh.vertices().filter(|(_, v)| v.sheet.y < 0.49).all(|(_, v)| v.world.z.abs() < 1e-9));
            lifts.push(live.mesh.vertices().map(|(_, v)| v.world.z).fold(0.0, f64::max));
        }
        assert!(lifts[0] > 0.01, "the top half lifts at the first move: {lifts:?}");
        assert!(lifts.windows(2).all(|w| w[1] >= w[0] - 1e-9), "and keeps rising toward the pointer: {lifts:?}");
        let DragTool::Pulling { grab, target, .. } = tool.clone() else { panic!("still pulling") };
        // Lifting commits the whole pull, which ends where the live paper was heading.
        let (_, out) =
            tool.handle(&gesture(ToolPhase::End { tap: false }, view.project(DVec3::new(0.5, 0.8, 0.0))), &cx);
        assert!(out.iter().any(|c| matches!(c, ToolCommand::Commit { ops, .. }
            if matches!(ops[..], [Op::Drag { at, to }] if at == xy(grab) && to == target.to_array()))));
        let mut committed = doc.model().clone();
        committed.apply(&Op::Pin { at: [0.5, 0.2] }, cx.ops).expect("pin");
        committed.apply(&Op::Drag { at: xy(grab), to: target.to_array() }, cx.ops).expect("drag");
        let end_lift = committed.mesh.vertices().map(|(_, v)| v.world.z).fold(0.0, f64::max);
        assert!((end_lift - lifts[5]).abs() < 0.05 * end_lift, "live {:?} vs committed {end_lift}", lifts[5]);
    }

    fn gesture(phase: ToolPhase, pos_px: DVec2) -> ToolGesture {
        ToolGesture { phase, pointer: PointerId(1), kind: PointerKind::Finger, pos_px, pressure: 1.0, time_s: 0.0 }
    }

    #[test]
    fn a_pull_across_the_screen_commits_one_drag_and_a_cancel_nothing() {
        let doc = Document::new(PaperSpec::default()).expect("sheet");
        let view = TopView { px_per_unit: 400.0, origin_px: DVec2::new(0.0, 400.0) };
        let cx = context(&doc, &view, &[]);
        let start = view.project(DVec3::new(0.5, 0.5, 0.0));
        let (tool, _) = DragTool::Idle.handle(&gesture(ToolPhase::Begin, start), &cx);
        let to = view.project(DVec3::new(0.7, 0.6, 0.0));
        let (tool, _) = tool.handle(&gesture(ToolPhase::Move, to), &cx);
        let (cancelled, out) = tool.clone().handle(&gesture(ToolPhase::Cancel, to), &cx);
        assert!(matches!(cancelled, DragTool::Idle));
        assert!(!out.iter().any(|c| matches!(c, ToolCommand::Commit { .. })));
        let (_, out) = tool.handle(&gesture(ToolPhase::End { tap: false }, to), &cx);
        let ops: Vec<&Op> = out
            .iter()
            .filter_map(|c| match c {
                ToolCommand::Commit { ops, .. } => Some(ops),
                _ => None,
            })
            .flatten()
            .collect();
        let [Op::Drag { at, to }] = ops.as_slice() else { panic!("one drag: {ops:?}") };
        assert!((DVec2::from(*at) - DVec2::splat(0.5)).length() < 1e-6);
        assert!((DVec3::from(*to) - DVec3::new(0.7, 0.6, 0.0)).length() < 1e-6);
    }
}
