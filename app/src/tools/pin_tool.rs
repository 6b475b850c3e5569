//! The pin tool (for one hand or a mouse): a tap on the paper puts a pin there that stays; a tap on a pin takes it
//! away. Fingers pin without it, while another finger folds (see [`crate::input::gesture`]).

use kamiori_core::Op;

use super::snap::SNAP_RADIUS_PX;
use super::{CommitKind, Tool, ToolCommand, ToolContext, xy};
use crate::input::{ToolGesture, ToolPhase};
use crate::view::cast;

/// The pin tool has no state of its own: it acts on taps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PinTool;

impl Tool for PinTool {
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        let ToolPhase::End { tap: true } = g.phase else { return (self, Vec::new()) };
        let near = cx
            .model
            .pins
            .iter()
            .map(|p| (p, (cx.view.project(p.world) - g.pos_px).length()))
            .filter(|(_, d)| *d <= SNAP_RADIUS_PX)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((pin, _)) = near {
            let op = Op::Unpin { at: xy(pin.world) };
            return (self, vec![ToolCommand::Commit { ops: vec![op], title: "Unpin".into(), kind: CommitKind::Other }]);
        }
        match cast(&cx.model.mesh, cx.view, g.pos_px).filter(|h| h.face.is_some()) {
            Some(hit) => {
                let op = Op::Pin { at: xy(hit.world) };
                (self, vec![ToolCommand::Commit { ops: vec![op], title: "Pin".into(), kind: CommitKind::Other }])
            }
            None => (self, vec![ToolCommand::Message("Tap the paper to pin it.".into())]),
        }
    }
}
