//! The crease tool (the pen's by default): a stroke previews, live, the crease it makes across every face it
//! splits; its ends snap ([`super::snap`]); lifting makes the crease.
//!
//! Stroke ends are found by casting the pointer's ray onto the paper (or the table) and taking the hit's world
//! (x, y): the op's cutting plane is the vertical plane of the default top view through those points, so a
//! stroke drawn in an orbited view creases along the top-view projection of where it touched the paper.

use glam::DVec3;
use kamiori_core::{Model, Op, cut};

use super::snap::{SnapKind, Snapped, snap_end, snap_start};
use super::{CommitKind, Preview, Tool, ToolCommand, ToolContext, xy};
use crate::input::{PointerId, ToolGesture, ToolPhase};
use crate::view::cast;

/// Strokes shorter than this on the screen (pixels) are taps and make nothing.
pub const MIN_STROKE_PX: f64 = 8.0;

/// The crease tool's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum CreaseTool {
    #[default]
    Idle,
    Drawing {
        pointer: PointerId,
        start: Snapped,
        end: Snapped,
    },
}

impl Tool for CreaseTool {
    /// One gesture event in, the next state and the commands out.
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        match (self, g.phase) {
            (CreaseTool::Idle, ToolPhase::Begin) => {
                let mesh = &cx.model.mesh;
                let Some(hit) = cast(mesh, cx.view, g.pos_px) else { return (CreaseTool::Idle, Vec::new()) };
                let start = snap_start(mesh, cx.view, g.pos_px, hit.world);
                let next = CreaseTool::Drawing { pointer: g.pointer, start, end: start };
                let preview = preview(cx, &start, &start);
                (next, vec![ToolCommand::Preview(Box::new(preview))])
            }
            (CreaseTool::Drawing { pointer, start, end }, ToolPhase::Move) if pointer == g.pointer => {
                let mesh = &cx.model.mesh;
                let end = cast(mesh, cx.view, g.pos_px)
                    .map(|h| snap_end(mesh, cx.view, &start, g.pos_px, h.world))
                    .unwrap_or(end);
                let preview = preview(cx, &start, &end);
                (CreaseTool::Drawing { pointer, start, end }, vec![ToolCommand::Preview(Box::new(preview))])
            }
            (CreaseTool::Drawing { pointer, start, end }, ToolPhase::End { .. }) if pointer == g.pointer => {
                (CreaseTool::Idle, finish(cx, &start, &end))
            }
            (CreaseTool::Drawing { .. }, ToolPhase::Cancel) => {
                (CreaseTool::Idle, vec![ToolCommand::Preview(Box::default())])
            }
            (state, _) => (state, Vec::new()),
        }
    }
}

/// The lift: the crease the preview showed, or a word on why there is none.
fn finish(cx: &ToolContext, start: &Snapped, end: &Snapped) -> Vec<ToolCommand> {
    let mut out = vec![ToolCommand::Preview(Box::default())];
    let length_px = (cx.view.project(end.world) - cx.view.project(start.world)).length();
    if length_px < MIN_STROKE_PX {
        return out;
    }
    if planned_creases(cx.model, start.world, end.world, cx.layers).is_empty() {
        out.push(ToolCommand::Message("That stroke crosses no paper it could crease.".into()));
        return out;
    }
    let op = Op::crease(xy(start.world), xy(end.world), cx.layers);
    out.push(ToolCommand::Commit { ops: vec![op], title: CREASE_STEP_TITLE.into(), kind: CommitKind::Crease });
    out
}

/// The title of a step made of creases only.
pub const CREASE_STEP_TITLE: &str = "Crease";

fn preview(cx: &ToolContext, start: &Snapped, end: &Snapped) -> Preview {
    let snap_markers =
        [start, end].iter().filter(|s| s.kind != SnapKind::Free).map(|s| s.world).collect::<Vec<DVec3>>();
    let long_enough = (cx.view.project(end.world) - cx.view.project(start.world)).length() >= MIN_STROKE_PX;
    let cut_preview =
        if long_enough { planned_creases(cx.model, start.world, end.world, cx.layers) } else { Vec::new() };
    Preview { stroke: Some([start.world, end.world]), cut_preview, snap_markers, ..Preview::default() }
}

/// The crease edges (world ends) a stroke would make: the real cut, on a copy of the mesh.
pub fn planned_creases(model: &Model, from: DVec3, to: DVec3, layers: kamiori_core::Layers) -> Vec<[DVec3; 2]> {
    let mut mesh = model.mesh.clone();
    match cut(&mut mesh, from.truncate(), to.truncate(), layers, 0) {
        Ok(report) => report.new_creases.iter().map(|&e| mesh.edge(e).ends.map(|v| mesh.vertex(v).world)).collect(),
        Err(_) => Vec::new(),
    }
}
