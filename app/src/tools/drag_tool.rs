//! The drag tool: grab the paper under the pointer and pull that point; pins (the document's and a second
//! finger's) hold, creases give way, faces stay rigid. The pointer moves the grabbed point
//! on the pointer's ray (see [`pulled_to`]); while pulling, the preview shows the paper as the pull would leave it
//! (the same `Op::Drag` run on a copy, fingers' pins included), and lifting commits that `Op::Drag`, which goes
//! only as far as the paper allows.

use glam::{DVec2, DVec3};
use kamiori_core::{Model, Op};

use super::{CommitKind, Preview, ToolCommand, ToolContext, xy};
use crate::input::gesture::TAP_SLOP_PX;
use crate::input::{PointerId, ToolGesture, ToolPhase};
use crate::view::{cast, ray_plane};

/// The drag tool's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum DragTool {
    #[default]
    Idle,
    /// Holding the material point that was under `start_px`, now pulled toward `target`.
    Pulling { pointer: PointerId, start_px: DVec2, grab: DVec3, target: DVec3 },
}

impl DragTool {
    /// One gesture event in, the next state and the commands out.
    pub fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        match (self, g.phase) {
            (DragTool::Idle, ToolPhase::Begin) => grab(g, cx),
            (DragTool::Pulling { pointer, start_px, grab, .. }, ToolPhase::Move) if pointer == g.pointer => {
                let target = pulled_to(grab, g.pos_px, cx).unwrap_or(grab);
                let preview = pull_preview(grab, target, pulled_model(cx, grab, target));
                (DragTool::Pulling { pointer, start_px, grab, target }, vec![preview])
            }
            (DragTool::Pulling { pointer, start_px, grab, target }, ToolPhase::End { .. }) if pointer == g.pointer => {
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
            let state =
                DragTool::Pulling { pointer: g.pointer, start_px: g.pos_px, grab: hit.world, target: hit.world };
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

/// The paper as pulling `grab` to `target` would leave it: the fingers' pins, then the drag, on a copy of the
/// model. `None` when the pull cannot be made (the preview then shows the paper unmoved; lifting says why).
fn pulled_model(cx: &ToolContext, grab: DVec3, target: DVec3) -> Option<Model> {
    let mut copy = cx.model.clone();
    for pin in cx.held {
        copy.apply(&Op::Pin { at: xy(pin.world) }, cx.ops).ok()?;
    }
    copy.apply(&Op::Drag { at: xy(grab), to: target.to_array() }, cx.ops).ok()?;
    Some(copy)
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
    use crate::tools::HeldPin;
    use crate::view::{ScreenView, TopView};
    use kamiori_core::model::OpContext;
    use kamiori_core::{Document, Layers, PaperSpec};

    fn context<'a>(doc: &'a Document, view: &'a TopView, held: &'a [HeldPin]) -> ToolContext<'a> {
        let ops = OpContext { mode: doc.solver(), params: doc.params(), step: 0, thickness: doc.thickness() };
        ToolContext { model: doc.model(), view, layers: Layers::All, held, unfold: false, ops }
    }

    fn preview_model(out: &[ToolCommand]) -> Option<&Model> {
        out.iter().find_map(|c| match c {
            ToolCommand::Preview(p) => p.model.as_ref(),
            _ => None,
        })
    }

    #[test]
    fn the_pull_previews_what_lifting_commits_with_the_fingers_pins() {
        // A sheet creased in half, held by a finger on the bottom half; the top half is pulled up toward the viewer.
        let mut doc = Document::new(PaperSpec::default()).expect("sheet");
        doc.apply(Op::Crease { from: [0.0, 0.5], to: [1.0, 0.5], layers: Layers::All }).expect("crease");
        let view = TopView { px_per_unit: 400.0, origin_px: DVec2::new(0.0, 400.0) };
        let held = [HeldPin { world: DVec3::new(0.5, 0.2, 0.0) }];
        let cx = context(&doc, &view, &held);
        let (tool, _) = DragTool::Idle.handle(&gesture(ToolPhase::Begin, view.project(DVec3::new(0.5, 0.9, 0.0))), &cx);
        let (tool, out) = tool.handle(&gesture(ToolPhase::Move, view.project(DVec3::new(0.5, 0.8, 0.0))), &cx);
        let DragTool::Pulling { grab, target, .. } = tool else { panic!("still pulling") };
        let live = preview_model(&out).expect("the pull shows the paper moving");
        assert!(live.mesh.vertices().any(|(_, v)| v.world.z > 0.05), "the top half lifts while pulled");
        assert!(live.mesh.vertices().filter(|(_, v)| v.sheet.y < 0.49).all(|(_, v)| v.world.z.abs() < 1e-9));
        // Lifting commits the same pull: replayed on the document it gives the positions the preview showed.
        let mut committed = doc.model().clone();
        committed.apply(&Op::Pin { at: [0.5, 0.2] }, cx.ops).expect("pin");
        committed.apply(&Op::Drag { at: xy(grab), to: target.to_array() }, cx.ops).expect("drag");
        assert_eq!(committed.mesh.world_positions(), live.mesh.world_positions());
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
        assert_eq!(cancelled, DragTool::Idle);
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
