//! Tools: each is a state machine `match (state, gesture)` that returns its next state and the commands to run
//! (STYLE.md, after Graphite). A tool never changes the document itself: it previews, and on lift it asks for
//! ops to be committed as one undo step. A cancelled gesture commits nothing.

pub mod axiom_tool;
pub mod crease_tool;
pub mod drag_tool;
pub mod fold_tool;
pub mod named_tool;
pub mod pin_tool;
pub mod snap;

use glam::{DVec2, DVec3};
use kamiori_core::{FaceId, Layers, Model, Op, OpContext};

use crate::input::ToolGesture;
use crate::view::ScreenView;

pub use axiom_tool::AxiomTool;
pub use crease_tool::CreaseTool;
pub use drag_tool::DragTool;
pub use fold_tool::FoldTool;
pub use named_tool::{NamedChoice, NamedKind, NamedTool};
pub use pin_tool::PinTool;

/// The tools of the canvas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToolKind {
    Crease,
    Fold,
    Pin,
    /// Pull the paper by a point (`Op::Drag`).
    Drag,
    /// Crease on a Huzita–Justin axiom's line (the pen's, while chosen).
    Axiom,
    /// A fold diagrams name (valley, reverse, squash, petal, sink...), from the palette (the pen's, while chosen).
    Named,
}

impl ToolKind {
    pub fn label(self) -> &'static str {
        match self {
            ToolKind::Crease => "Crease",
            ToolKind::Fold => "Fold",
            ToolKind::Pin => "Pin",
            ToolKind::Drag => "Pull",
            ToolKind::Axiom => "Axiom",
            ToolKind::Named => "Named fold",
        }
    }
}

/// A temporary pin: a finger holding the paper during another gesture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldPin {
    /// The material point under the finger, in world space (what is drawn).
    pub world: DVec3,
}

/// What a tool may look at.
pub struct ToolContext<'a> {
    pub model: &'a Model,
    pub view: &'a dyn ScreenView,
    /// The layers a stroke cuts and a fold turns.
    pub layers: Layers,
    /// Fingers holding the paper right now.
    pub held: &'a [HeldPin],
    /// Folds return flat after folding (a precrease: `unfold: true`).
    pub unfold: bool,
    /// The Huzita–Justin axiom the axiom tool works (1–7).
    pub axiom: u8,
    /// The named fold (and pleat width) the named-fold tool makes.
    pub named: NamedChoice,
    /// The document's solver settings, for previews that run an op on a copy (the pull).
    pub ops: OpContext<'a>,
}

/// A tool of the canvas: a state machine that takes one increment of a tool gesture and gives its next state and
/// what it asks of the app. The app drives every tool through this one method ([`drive`]).
pub trait Tool: Default + Sized {
    fn handle(self, g: &ToolGesture, cx: &ToolContext) -> (Self, Vec<ToolCommand>);
}

/// Runs one gesture increment through the tool in `slot`, leaving its next state there.
pub fn drive<T: Tool>(slot: &mut T, g: &ToolGesture, cx: &ToolContext) -> Vec<ToolCommand> {
    let (next, out) = std::mem::take(slot).handle(g, cx);
    *slot = next;
    out
}

/// A circle drawn in 3D (the fold's rotation guide).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideCircle {
    pub centre: DVec3,
    pub normal: DVec3,
    pub radius: f64,
}

/// What a gesture in progress shows, in world space.
#[derive(Clone, Debug, Default)]
pub struct Preview {
    pub stroke: Option<[DVec3; 2]>,
    /// The creases the stroke would make, face by face.
    pub cut_preview: Vec<[DVec3; 2]>,
    pub snap_markers: Vec<DVec3>,
    pub highlight_face: Option<FaceId>,
    pub axis: Option<[DVec3; 2]>,
    pub rotation_circle: Option<GuideCircle>,
    /// The paper as the gesture would leave it (a fold in progress); `None` shows the document's.
    pub model: Option<Model>,
}

/// What kind of step a commit makes (how the history groups it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CommitKind {
    /// Creases gather into the next fold's step.
    Crease,
    /// A fold closes the step it joins.
    Fold,
    /// Its own step, with the fingers' pins recorded around it like a fold's.
    Pull,
    /// Its own step.
    Other,
}

/// A tool's request to the app.
#[derive(Clone, Debug)]
pub enum ToolCommand {
    /// Show this preview (replacing the previous one).
    Preview(Box<Preview>),
    /// Apply these ops as one undo step.
    Commit { ops: Vec<Op>, title: String, kind: CommitKind },
    /// Tell the user something (why a fold cannot be made, ...).
    Message(String),
    /// Play the step just made on the canvas (a named fold moving from one flat state to the next), then show
    /// the paper as it is now.
    PlayLastStep,
    /// Tilt the view by `angle_rad` so that the view direction leans along the world direction `toward`
    /// (the 2006 paper's nudge when the rotation plane is seen edge-on).
    NudgeView { toward: DVec3, angle_rad: f64 },
}

/// World (x, y) of a world point, as ops take it.
pub fn xy(p: DVec3) -> [f64; 2] {
    [p.x, p.y]
}

/// Distance in pixels from `screen_px` to the screen image of the segment `a`-`b`.
pub fn screen_distance_to_segment(view: &dyn ScreenView, a: DVec3, b: DVec3, screen_px: DVec2) -> f64 {
    let (pa, pb) = (view.project(a), view.project(b));
    let d = pb - pa;
    let t = if d.length_squared() > 0.0 { ((screen_px - pa).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
    (pa + d * t - screen_px).length()
}
