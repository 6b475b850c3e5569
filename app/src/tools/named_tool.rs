//! The named-fold tool: the folds diagrams name (DESIGN.md section 3b) as one gesture each. The kind comes from
//! the palette; a stroke draws the fold's line (its ends snap, as a crease's do); then a touch on the flap picks
//! the part that moves, and while it is down the paper shows the fold made. Lifting makes it (one undo step) and
//! plays it on the canvas, the paper moving from one flat state to the next (the timeline's motion);
//! a fold the paper refuses says why and keeps the line, to touch another flap. A pen always draws a new line;
//! a finger or the mouse draws one when there is none. A touch off the paper drops the line.

use glam::DVec3;
use kamiori_core::{Model, Op, ReverseKind, SinkKind};

use super::crease_tool::MIN_STROKE_PX;
use super::snap::{Snapped, snap_end, snap_start};
use super::{CommitKind, Preview, Tool, ToolCommand, ToolContext, xy};
use crate::input::{PointerId, PointerKind, ToolGesture, ToolPhase};
use crate::view::cast;

/// The folds of the palette.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedKind {
    Valley,
    Mountain,
    ReverseInside,
    ReverseOutside,
    Squash,
    Petal,
    SinkOpen,
    SinkClosed,
    RabbitEar,
    Pleat,
    Crimp,
}

impl NamedKind {
    /// The palette, in the order of its icons (three to a row).
    pub const PALETTE: [NamedKind; 11] = [
        NamedKind::Valley,
        NamedKind::Mountain,
        NamedKind::ReverseInside,
        NamedKind::ReverseOutside,
        NamedKind::Squash,
        NamedKind::Petal,
        NamedKind::SinkOpen,
        NamedKind::SinkClosed,
        NamedKind::RabbitEar,
        NamedKind::Pleat,
        NamedKind::Crimp,
    ];

    /// The caption under the palette's icon (short: it shares a row with two others).
    pub fn caption(self) -> &'static str {
        match self {
            NamedKind::ReverseInside => "Inside rev.",
            NamedKind::ReverseOutside => "Outside rev.",
            NamedKind::SinkOpen => "Open sink",
            NamedKind::SinkClosed => "Closed sink",
            other => other.label(),
        }
    }

    /// The palette's label.
    pub fn label(self) -> &'static str {
        match self {
            NamedKind::Valley => "Valley",
            NamedKind::Mountain => "Mountain",
            NamedKind::ReverseInside => "Inside reverse",
            NamedKind::ReverseOutside => "Outside reverse",
            NamedKind::Squash => "Squash",
            NamedKind::Petal => "Petal",
            NamedKind::SinkOpen => "Open sink",
            NamedKind::SinkClosed => "Closed sink",
            NamedKind::RabbitEar => "Rabbit ear",
            NamedKind::Pleat => "Pleat",
            NamedKind::Crimp => "Crimp",
        }
    }

    /// The step's title in the history and the diagrams.
    pub fn title(self) -> &'static str {
        match self {
            NamedKind::Valley => "Valley fold",
            NamedKind::Mountain => "Mountain fold",
            NamedKind::ReverseInside => "Inside reverse fold",
            NamedKind::ReverseOutside => "Outside reverse fold",
            NamedKind::Squash => "Squash fold",
            NamedKind::Petal => "Petal fold",
            NamedKind::SinkOpen => "Open sink",
            NamedKind::SinkClosed => "Closed sink",
            NamedKind::RabbitEar => "Rabbit ear",
            NamedKind::Pleat => "Pleat",
            NamedKind::Crimp => "Crimp",
        }
    }

    /// What the stroke is, in words (the palette's hint).
    pub fn line_hint(self) -> &'static str {
        match self {
            NamedKind::Squash => "Draw from the spine's end that stays toward where the spine lands",
            NamedKind::Petal => "Draw the line the corner lifts over, from edge to edge of the flap",
            NamedKind::RabbitEar => "Draw from the flap's corner toward where the new point lies",
            NamedKind::Pleat | NamedKind::Crimp => "Draw the first line; the second lies the width away",
            _ => "Draw the fold's line",
        }
    }

    /// The op, from the stroke's ends, the flap touched and the pleat's width.
    pub fn op(self, from: [f64; 2], to: [f64; 2], at: [f64; 2], width: f64) -> Op {
        match self {
            NamedKind::Valley => Op::Valley { from, to, at, layers: Default::default() },
            NamedKind::Mountain => Op::Mountain { from, to, at, layers: Default::default() },
            NamedKind::ReverseInside => Op::Reverse { from, to, at, kind: ReverseKind::Inside },
            NamedKind::ReverseOutside => Op::Reverse { from, to, at, kind: ReverseKind::Outside },
            NamedKind::Squash => Op::Squash { at, from, to },
            NamedKind::Petal => Op::Petal { at, from, to },
            NamedKind::SinkOpen => Op::Sink { from, to, at, kind: SinkKind::Open },
            NamedKind::SinkClosed => Op::Sink { from, to, at, kind: SinkKind::Closed },
            NamedKind::RabbitEar => Op::RabbitEar { at, corner: from, toward: to },
            NamedKind::Pleat => Op::Pleat { from, to, at, width },
            NamedKind::Crimp => Op::Crimp { from, to, at, width, kind: ReverseKind::Inside },
        }
    }
}

/// The tool's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum NamedTool {
    #[default]
    Idle,
    /// A stroke drawing the line.
    Drawing { pointer: PointerId, start: Snapped, end: Snapped },
    /// The line is drawn; the next touch picks the flap.
    Line { from: DVec3, to: DVec3 },
    /// A touch on the flap, showing the fold made.
    Picking { pointer: PointerId, from: DVec3, to: DVec3, at: [f64; 2] },
}

/// What the tool folds with: the palette's kind and the pleat's width (sheet units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NamedChoice {
    pub kind: NamedKind,
    pub width: f64,
}

impl Tool for NamedTool {
    /// One gesture event in, the next state and the commands out.
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>) {
        let choice = cx.named;
        let mesh = &cx.model.mesh;
        match (self, g.phase) {
            (NamedTool::Idle, ToolPhase::Begin) => start_line(g, cx),
            (NamedTool::Line { .. }, ToolPhase::Begin) if g.kind == PointerKind::Pen => start_line(g, cx),
            (NamedTool::Line { from, to }, ToolPhase::Begin) => {
                let Some(hit) = cast(mesh, cx.view, g.pos_px).filter(|h| h.face.is_some()) else {
                    let out = vec![
                        ToolCommand::Preview(Box::default()),
                        ToolCommand::Message("Line dropped: draw a new one.".into()),
                    ];
                    return (NamedTool::Idle, out);
                };
                let at = xy(hit.world);
                let preview = fold_preview(cx, choice, from, to, hit.world);
                (NamedTool::Picking { pointer: g.pointer, from, to, at }, vec![preview])
            }
            (NamedTool::Drawing { pointer, start, end }, ToolPhase::Move) if pointer == g.pointer => {
                let end = cast(mesh, cx.view, g.pos_px)
                    .map(|h| snap_end(mesh, cx.view, &start, g.pos_px, h.world))
                    .unwrap_or(end);
                let preview = Preview { stroke: Some([start.world, end.world]), ..Preview::default() };
                (NamedTool::Drawing { pointer, start, end }, vec![ToolCommand::Preview(Box::new(preview))])
            }
            (NamedTool::Drawing { pointer, start, end }, ToolPhase::End { .. }) if pointer == g.pointer => {
                let length_px = (cx.view.project(end.world) - cx.view.project(start.world)).length();
                if length_px < MIN_STROKE_PX {
                    let hint = format!("{}: {}.", choice.kind.label(), choice.kind.line_hint());
                    return (NamedTool::Idle, vec![ToolCommand::Preview(Box::default()), ToolCommand::Message(hint)]);
                }
                let (from, to) = (start.world, end.world);
                let preview = Preview { stroke: Some([from, to]), ..Preview::default() };
                let prompt = format!("{}: now touch the flap that moves.", choice.kind.label());
                (
                    NamedTool::Line { from, to },
                    vec![ToolCommand::Preview(Box::new(preview)), ToolCommand::Message(prompt)],
                )
            }
            (NamedTool::Picking { pointer, from, to, at }, ToolPhase::Move) if pointer == g.pointer => {
                let Some(hit) = cast(mesh, cx.view, g.pos_px).filter(|h| h.face.is_some()) else {
                    return (NamedTool::Picking { pointer, from, to, at }, Vec::new());
                };
                let moved = xy(hit.world);
                if moved == at {
                    return (NamedTool::Picking { pointer, from, to, at }, Vec::new());
                }
                let preview = fold_preview(cx, choice, from, to, hit.world);
                (NamedTool::Picking { pointer, from, to, at: moved }, vec![preview])
            }
            (NamedTool::Picking { pointer, from, to, at }, ToolPhase::End { .. }) if pointer == g.pointer => {
                let op = choice.kind.op(xy(from), xy(to), at, choice.width);
                let line_only = Preview { stroke: Some([from, to]), ..Preview::default() };
                match made(cx, &op) {
                    Ok(_) => {
                        let commit = ToolCommand::Commit {
                            ops: vec![op],
                            title: choice.kind.title().into(),
                            kind: CommitKind::Fold,
                        };
                        let done = ToolCommand::Message(format!("{} made.", choice.kind.title()));
                        let play = ToolCommand::PlayLastStep;
                        (NamedTool::Idle, vec![ToolCommand::Preview(Box::default()), commit, done, play])
                    }
                    Err(reason) => {
                        let text = format!("{}: {reason} Touch another flap, or draw a new line.", choice.kind.label());
                        (
                            NamedTool::Line { from, to },
                            vec![ToolCommand::Preview(Box::new(line_only)), ToolCommand::Message(text)],
                        )
                    }
                }
            }
            (NamedTool::Picking { from, to, .. }, ToolPhase::Cancel) => {
                let line_only = Preview { stroke: Some([from, to]), ..Preview::default() };
                (NamedTool::Line { from, to }, vec![ToolCommand::Preview(Box::new(line_only))])
            }
            (NamedTool::Drawing { .. }, ToolPhase::Cancel) => {
                (NamedTool::Idle, vec![ToolCommand::Preview(Box::default())])
            }
            (state, _) => (state, Vec::new()),
        }
    }
}

fn start_line(g: &ToolGesture, cx: &ToolContext) -> (NamedTool, Vec<ToolCommand>) {
    let mesh = &cx.model.mesh;
    let Some(hit) = cast(mesh, cx.view, g.pos_px) else { return (NamedTool::Idle, Vec::new()) };
    let start = snap_start(mesh, cx.view, g.pos_px, hit.world);
    let preview = Preview { stroke: Some([start.world, start.world]), ..Preview::default() };
    (NamedTool::Drawing { pointer: g.pointer, start, end: start }, vec![ToolCommand::Preview(Box::new(preview))])
}

/// The paper after the op, on a copy, or the paper's reason to refuse it.
fn made(cx: &ToolContext, op: &Op) -> Result<Model, String> {
    let mut copy = cx.model.clone();
    copy.apply(op, cx.ops).map(|_| copy).map_err(|e| {
        let text = e.to_string();
        if text.ends_with('.') { text } else { format!("{text}.") }
    })
}

/// The preview while the flap is touched at `touch` (world): the fold made, or the line alone when the paper
/// refuses it, and the finger's point (where it touched the paper before the fold).
fn fold_preview(cx: &ToolContext, choice: NamedChoice, from: DVec3, to: DVec3, touch: DVec3) -> ToolCommand {
    let op = choice.kind.op(xy(from), xy(to), xy(touch), choice.width);
    let model = made(cx, &op).ok();
    let snap_markers = vec![touch];
    ToolCommand::Preview(Box::new(Preview { stroke: Some([from, to]), model, snap_markers, ..Preview::default() }))
}
