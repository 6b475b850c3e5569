//! The app's state apart from its windowing and GPU resources: the document (whose one history holds every
//! gesture as one transaction), the camera, the tools. Pointer input goes in (`handle`), ops come out to the document (`commit`), and the
//! frame reads what to draw (`display_model`, `overlays`). No OS, no clock: times come with the events.

use std::borrow::Cow;

use glam::{DVec2, DVec3};
use kamiori_core::document::Change;
use kamiori_core::{Document, Layers, Model, Op, OpContext, PaperSpec, SolverMode};
use kamiori_render::gpu::{Circle, Overlays};

use crate::autosave::Recovery;
use crate::camera_control::{NamedView, ViewCamera};
use crate::input::{
    CameraGesture, CanvasInput, Gesture, GestureRecognizer, PinGesture, PointerId, PointerKind, ToolGesture, ToolPhase,
};
use crate::tools::crease_tool::CREASE_STEP_TITLE;
use crate::tools::{
    self, AxiomTool, CommitKind, CreaseTool, DragTool, FoldTool, HeldPin, NamedChoice, NamedKind, NamedTool, PinTool,
    Preview, ToolCommand, ToolContext, ToolKind, xy,
};
use crate::view::cast;

/// Choices the user makes in the panels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The tool of a finger alone and of the mouse.
    pub active: ToolKind,
    /// The layers a stroke cuts and a fold turns.
    pub layers: Layers,
    /// Pins made by a second finger stay after it lifts.
    pub pins_stay: bool,
    /// Tilt the view when a fold's rotation plane is seen edge-on (restored on lift).
    pub nudge_view: bool,
    /// Folds return flat after folding: fold-and-unfold, to precrease.
    pub unfold: bool,
    /// The Huzita–Justin axiom (1 to 7) the axiom tool makes.
    pub axiom: u8,
    /// The fold the named-fold tool makes.
    pub named: NamedKind,
    /// A pleat's or crimp's width (sheet units).
    pub pleat_width: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            active: ToolKind::Fold,
            layers: Layers::All,
            pins_stay: false,
            nudge_view: true,
            unfold: false,
            axiom: 1,
            named: NamedKind::Valley,
            pleat_width: 0.1,
        }
    }
}

/// A message for the user, and when it came.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub text: String,
    pub time_s: f64,
}

/// The tools' states.
#[derive(Clone, Debug, Default)]
struct Tools {
    crease: CreaseTool,
    fold: FoldTool,
    pin: PinTool,
    drag: DragTool,
    axiom: AxiomTool,
    named: NamedTool,
}

impl Tools {
    /// One increment of a tool gesture through the tool of `kind`.
    fn drive(&mut self, kind: ToolKind, g: &ToolGesture, cx: &ToolContext) -> Vec<ToolCommand> {
        match kind {
            ToolKind::Crease => tools::drive(&mut self.crease, g, cx),
            ToolKind::Fold => tools::drive(&mut self.fold, g, cx),
            ToolKind::Pin => tools::drive(&mut self.pin, g, cx),
            ToolKind::Drag => tools::drive(&mut self.drag, g, cx),
            ToolKind::Axiom => tools::drive(&mut self.axiom, g, cx),
            ToolKind::Named => tools::drive(&mut self.named, g, cx),
        }
    }
}

/// A file offered beside the document, to open with a tap (in the browser: the file a link names, when a
/// reload has kept the stored work instead).
#[derive(Clone, Debug)]
pub struct FileOffer {
    pub name: String,
    pub doc: Box<Document>,
}

/// A finger holding the paper now.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Held {
    pointer: PointerId,
    pin: HeldPin,
    /// Made into a document pin (with "pins stay").
    stays: bool,
}

/// Everything the canvas knows.
pub struct AppState {
    doc: Document,
    pub view: ViewCamera,
    pub settings: Settings,
    recognizer: GestureRecognizer,
    tools: Tools,
    /// The tool the tool gesture in progress drives.
    gesture_tool: Option<ToolKind>,
    pen_seen: bool,
    preview: Preview,
    held: Vec<Held>,
    camera_before_gesture: Option<(ViewCamera, Option<NamedView>)>,
    /// The named view the camera keeps the model framed in after every change of the document; `None` once the
    /// user has moved the camera (until a view button frames it again).
    pub auto_frame: Option<NamedView>,
    /// The document changed since the model was last framed.
    refit_pending: bool,
    camera_before_nudge: Option<ViewCamera>,
    pub message: Option<Message>,
    /// Showing the model as it was after this step (from 0) instead of now; the tools rest meanwhile.
    pub viewing_step: Option<usize>,
    /// A named fold was just made: the timeline plays its step once and returns to now (the UI takes it).
    pub play_last_step: bool,
    /// Whether the tools' last commit was made (a step to play), or refused.
    last_commit_made: bool,
    /// The timeline's model (a moment of `viewing_step`), drawn instead of the step's end while it plays.
    pub playback: Option<std::sync::Arc<Model>>,
    /// Bumped whenever what is drawn may have changed (the frame rebuilds its scene when it differs).
    pub revision: u64,
    /// Bumped whenever the document changes (a committed gesture, undo, redo, a title, the solver): the
    /// autosave is written when it differs.
    doc_revision: u64,
    /// The file the document was opened from or saved to (where its autosave goes beside).
    pub file: Option<std::path::PathBuf>,
    /// Unsaved work found at the start, offered to the user; the tools rest until it is restored or discarded.
    pub recovery: Option<Recovery>,
    /// A file offered beside the document (see [`FileOffer`]).
    pub offer: Option<FileOffer>,
    last_time_s: f64,
    /// The fold slider (collapse of the sheet's planned creases).
    pub collapse: CollapseSlider,
    /// Annotate mode (pen ink and text notes on the step, see [`crate::annotate`]).
    pub annotate: crate::annotate::Annotate,
    /// A long export while it runs: diagrams or an animation (see [`crate::export_job`]).
    pub export: Option<crate::export_job::ExportJob>,
}

/// The fold slider's state: where it stands, whether a drag is open (one transaction), and the flat states.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CollapseSlider {
    /// 0–100.
    pub percent: f64,
    pub dragging: bool,
    /// The flat state shown at 100 % (from 0).
    pub state: usize,
    /// How many flat states the pattern has, once known (at 100 %).
    pub states: Option<usize>,
}

/// The title of the step a collapse makes.
pub const COLLAPSE_STEP_TITLE: &str = "Collapse";

impl AppState {
    /// The app on a document; undo stops at the document as it comes (an opened file's steps stay).
    pub fn new(mut doc: Document, viewport_px: [u32; 2], free_px: [DVec2; 2]) -> Self {
        doc.mark_undo_floor();
        let (min, max) = sheet_box(&doc);
        Self {
            view: ViewCamera::new(min, max, viewport_px, free_px),
            doc,
            settings: Settings::default(),
            recognizer: GestureRecognizer::default(),
            tools: Tools::default(),
            gesture_tool: None,
            pen_seen: false,
            preview: Preview::default(),
            held: Vec::new(),
            camera_before_gesture: None,
            auto_frame: Some(NamedView::Top),
            refit_pending: false,
            camera_before_nudge: None,
            message: None,
            viewing_step: None,
            play_last_step: false,
            last_commit_made: false,
            playback: None,
            revision: 0,
            doc_revision: 0,
            file: None,
            recovery: None,
            offer: None,
            last_time_s: 0.0,
            collapse: CollapseSlider::default(),
            annotate: Default::default(),
            export: None,
        }
    }

    /// Whether the sheet carries planned creases (an imported crease pattern): the fold slider is shown then.
    pub fn has_planned_creases(&self) -> bool {
        self.doc.model().mesh.edges().any(|(_, e)| e.planned.is_some())
    }

    /// The fold slider moved to `percent`: the open drag's collapse is replaced (one transaction, live).
    pub fn collapse_to(&mut self, percent: f64) {
        if self.recovery.is_some() {
            self.say(RECOVERY_FIRST);
            return;
        }
        self.viewing_step = None;
        self.collapse.percent = percent.clamp(0.0, 100.0);
        self.collapse.dragging = true;
        let op = Op::Collapse { percent: self.collapse.percent, state: self.collapse.state };
        let changes = [Change::BeginStep(COLLAPSE_STEP_TITLE.into()), Change::Op(op)];
        match self.doc.update(&changes) {
            Ok(()) => self.touch(),
            Err(e) => self.say(capitalise(&e.to_string())),
        }
    }

    /// The fold slider let go: the drag becomes one undo step; at 100 % the flat states are counted, and what
    /// the collapse had to say (where a pattern fails) goes to the message bar.
    pub fn collapse_release(&mut self) {
        if !self.collapse.dragging {
            return;
        }
        self.collapse.dragging = false;
        if self.doc.commit() {
            self.doc_changed();
        }
        self.report_collapse();
    }

    /// Steps to flat state `state` (from 0): the last collapse step is replaced by one at 100 % in that state.
    pub fn collapse_state(&mut self, state: usize) {
        let last_is_collapse = self.doc.steps().last().is_some_and(|s| {
            s.title == COLLAPSE_STEP_TITLE && s.ops.len() == 1 && matches!(s.ops[0], Op::Collapse { .. })
        });
        if last_is_collapse && self.doc.can_undo() {
            self.doc.undo();
        }
        self.collapse.state = state;
        self.collapse.percent = 100.0;
        self.commit(vec![Op::Collapse { percent: 100.0, state }], COLLAPSE_STEP_TITLE, CommitKind::Other);
        self.report_collapse();
    }

    fn report_collapse(&mut self) {
        let mut mesh = self.doc.model().mesh.clone();
        match kamiori_core::collapse(&mut mesh, self.collapse.percent, self.collapse.state, self.doc.params()) {
            Ok(done) => {
                if done.states.is_some() {
                    self.collapse.states = done.states;
                }
                if !done.notes.is_empty() {
                    self.say(capitalise(&done.notes.join("; ")));
                } else if let (Some(n), true) = (done.states, self.collapse.percent >= 100.0) {
                    self.say(format!("Flat state {} of {n}", self.collapse.state + 1));
                }
            }
            Err(e) => self.say(capitalise(&e.to_string())),
        }
    }

    pub fn doc(&self) -> &Document {
        &self.doc
    }

    /// Changes whenever the document does.
    pub fn doc_revision(&self) -> u64 {
        self.doc_revision
    }

    fn doc_changed(&mut self) {
        self.doc_changed_keeping_view();
        self.refit_pending = true;
        if self.gesture_tool.is_none() {
            self.refit();
        }
    }

    fn doc_changed_keeping_view(&mut self) {
        self.doc_revision = self.doc_revision.wrapping_add(1);
        self.touch();
    }

    /// After a change of the document: frames the model again in the kept named view (unless the user has
    /// moved the camera since), so a folded model stays in the middle of the canvas at a size that fills it.
    fn refit(&mut self) {
        if std::mem::take(&mut self.refit_pending)
            && let Some(named) = self.auto_frame
        {
            self.frame(named);
        }
    }

    /// Replaces the document (new sheet, open): undo starts from it, tools and pins start over; the view is
    /// reframed.
    pub fn replace_document(&mut self, mut doc: Document) {
        doc.mark_undo_floor();
        self.collapse = CollapseSlider::default();
        self.doc = doc;
        self.tools = Tools::default();
        self.preview = Preview::default();
        self.held.clear();
        self.recognizer = GestureRecognizer::default();
        self.gesture_tool = None;
        self.viewing_step = None;
        self.playback = None;
        self.frame(NamedView::Top);
        self.doc_changed();
    }

    /// Follows a document played elsewhere (the demo): shown as it is, the view kept, nothing to undo.
    pub fn follow_document(&mut self, doc: &Document) {
        self.doc = doc.clone();
        self.doc.mark_undo_floor();
        self.preview = Preview::default();
        self.doc_changed_keeping_view();
    }

    /// Frames the model in a named view: the sheet's box while the paper lies as it started, else the folded
    /// model's box; the camera then keeps it framed in that view after each change (see [`Self::auto_frame`]).
    pub fn frame(&mut self, named: NamedView) {
        let (min, max) = sheet_box(&self.doc);
        match model_box(&self.doc) {
            Some((lo, hi)) if !same_box(lo, hi, min, max) => self.view.frame_box(named, lo, hi),
            _ => self.view.frame(named, min, max),
        }
        self.auto_frame = Some(named);
        self.touch();
    }

    /// Frames a world box (a demo's model and where its next op lands) in the kept named view, unless the user
    /// has moved the camera since; the sheet's own box is framed as [`Self::frame`] frames it.
    pub fn keep_framed(&mut self, lo: DVec3, hi: DVec3) {
        let Some(named) = self.auto_frame else { return };
        let (min, max) = sheet_box(&self.doc);
        if same_box(lo, hi, min, max) {
            self.view.frame(named, min, max);
        } else {
            self.view.frame_box(named, lo, hi);
        }
        self.touch();
    }

    /// The window or the panels changed size: keep the framing's kind, refit.
    pub fn resize(&mut self, viewport_px: [u32; 2], free_px: [DVec2; 2]) {
        if self.view.viewport_px == viewport_px && self.view.free_px == free_px {
            return;
        }
        self.view.viewport_px = viewport_px;
        self.view.free_px = free_px;
        self.frame(self.auto_frame.unwrap_or(NamedView::Top));
    }

    fn touch(&mut self) {
        self.revision = self.revision.wrapping_add(1);
    }

    /// Whether a gesture is under way (the frame keeps drawing).
    pub fn busy(&self) -> bool {
        !self.recognizer.is_idle()
    }

    /// One input event from the canvas.
    pub fn handle(&mut self, input: CanvasInput) {
        let gestures = match input {
            CanvasInput::Pointer(e) => {
                self.last_time_s = e.time_s;
                let (mesh, view) = (&self.doc.model().mesh, &self.view);
                let on_paper = |px: DVec2| cast(mesh, view, px).is_some_and(|h| h.face.is_some());
                self.recognizer.handle(&e, &on_paper)
            }
            CanvasInput::Wheel { pos_px, lines } => self.recognizer.wheel(pos_px, lines),
        };
        for g in gestures {
            self.gesture(g);
        }
    }

    fn gesture(&mut self, g: Gesture) {
        match g {
            Gesture::Tool(t) => self.tool_gesture(&t),
            Gesture::Pin(p) => self.pin_gesture(p),
            Gesture::Camera(c) => self.camera_gesture(c),
        }
        self.touch();
    }

    fn tool_gesture(&mut self, g: &ToolGesture) {
        if self.annotate.on && self.gesture_tool.is_none() {
            self.annotate_gesture(g);
            return;
        }
        if g.phase == ToolPhase::Begin {
            if let Some(step) = self.viewing_step {
                self.say(format!("Showing step {}: tap \"Now\" to go on folding.", step + 1));
                return;
            }
            if self.recovery.is_some() {
                self.say(RECOVERY_FIRST);
                return;
            }
            if g.kind == PointerKind::Pen {
                self.pen_seen = true;
            }
            self.gesture_tool = Some(self.tool_for(g.kind));
        }
        let Some(kind) = self.gesture_tool else { return };
        let commands = {
            let held: Vec<HeldPin> = self.held.iter().filter(|h| !h.stays).map(|h| h.pin).collect();
            let cx = ToolContext {
                model: self.doc.model(),
                view: &self.view,
                layers: self.settings.layers,
                held: &held,
                unfold: self.settings.unfold,
                axiom: self.settings.axiom,
                named: NamedChoice { kind: self.settings.named, width: self.settings.pleat_width },
                ops: OpContext {
                    mode: self.doc.solver(),
                    params: self.doc.params(),
                    step: self.doc.steps().len(),
                    thickness: self.doc.thickness(),
                },
            };
            self.tools.drive(kind, g, &cx)
        };
        for c in commands {
            self.run(c);
        }
        if matches!(g.phase, ToolPhase::End { .. } | ToolPhase::Cancel) {
            self.gesture_tool = None;
            if let Some(before) = self.camera_before_nudge.take() {
                self.view.camera = before.camera;
            }
            self.refit();
        }
    }

    /// In Annotate mode a tool gesture writes on the step viewed (else the last): a stroke or a note is one
    /// document change.
    fn annotate_gesture(&mut self, g: &ToolGesture) {
        let Some(last) = self.doc.steps().len().checked_sub(1) else {
            if g.phase == ToolPhase::Begin {
                self.say("Fold something first: notes are written on a step.");
            }
            return;
        };
        if let Some(note) = self.annotate.handle(g, &self.doc.model().mesh, &self.view) {
            self.doc.add_note(self.viewing_step.unwrap_or(last).min(last), note);
            self.doc_changed();
        }
    }

    /// The pen creases; a finger folds once a pen has been seen (else it uses the active tool, as the mouse).
    fn tool_for(&self, kind: PointerKind) -> ToolKind {
        match kind {
            PointerKind::Pen if matches!(self.settings.active, ToolKind::Axiom | ToolKind::Named) => {
                self.settings.active
            }
            PointerKind::Pen => ToolKind::Crease,
            PointerKind::Finger
                if self.pen_seen && matches!(self.settings.active, ToolKind::Crease | ToolKind::Axiom) =>
            {
                ToolKind::Fold
            }
            _ => self.settings.active,
        }
    }

    fn run(&mut self, command: ToolCommand) {
        match command {
            ToolCommand::Preview(p) => self.preview = *p,
            ToolCommand::Commit { ops, title, kind } => {
                self.last_commit_made = self.commit(ops, &title, kind);
            }
            ToolCommand::Message(text) => self.say(text),
            ToolCommand::PlayLastStep => self.play_last_step = self.last_commit_made,
            ToolCommand::NudgeView { toward, angle_rad } => {
                if self.settings.nudge_view && self.camera_before_nudge.is_none() {
                    self.camera_before_nudge = Some(self.view);
                    self.view.nudge(toward, angle_rad);
                }
            }
        }
    }

    fn pin_gesture(&mut self, p: PinGesture) {
        match p {
            PinGesture::Down { pointer, pos_px } => {
                let Some(hit) = cast(&self.doc.model().mesh, &self.view, pos_px).filter(|h| h.face.is_some()) else {
                    return;
                };
                let stays = self.settings.pins_stay
                    && self.commit(vec![Op::Pin { at: xy(hit.world) }], "Pin", CommitKind::Other);
                self.held.push(Held { pointer, pin: HeldPin { world: hit.world }, stays });
            }
            PinGesture::Up { pointer } | PinGesture::Cancel { pointer } => self.held.retain(|h| h.pointer != pointer),
        }
    }

    fn camera_gesture(&mut self, c: CameraGesture) {
        match c {
            CameraGesture::Begin => self.camera_before_gesture = Some((self.view, self.auto_frame)),
            CameraGesture::Move(mv) => {
                self.view.apply(&mv);
                self.auto_frame = None;
            }
            CameraGesture::End => self.camera_before_gesture = None,
            CameraGesture::Cancel => {
                if let Some((view, auto_frame)) = self.camera_before_gesture.take() {
                    self.view = view;
                    self.auto_frame = auto_frame;
                }
            }
        }
    }

    /// Tells the user something.
    pub fn say(&mut self, text: impl Into<String>) {
        self.message = Some(Message { text: text.into(), time_s: self.last_time_s });
    }

    /// Applies one gesture's ops as one undo step (one transaction of the document), all or nothing. A fold made
    /// while fingers hold the paper records their pins around it. Returns whether it was applied; on failure the
    /// message says why.
    pub fn commit(&mut self, ops: Vec<Op>, title: &str, kind: CommitKind) -> bool {
        let temporary: Vec<DVec3> = self.held.iter().filter(|h| !h.stays).map(|h| h.pin.world).collect();
        let wrap = matches!(kind, CommitKind::Fold | CommitKind::Pull) && !temporary.is_empty();
        let doc = &mut self.doc;
        doc.begin();
        place_step(doc, title, kind);
        let result = (|| {
            if wrap {
                for p in &temporary {
                    doc.apply(Op::Pin { at: xy(*p) })?;
                }
            }
            for op in ops {
                doc.apply(op)?;
            }
            if wrap {
                let n = doc.model().pins.len();
                let ours: Vec<[f64; 2]> = doc.model().pins[n - temporary.len()..].iter().map(|p| xy(p.world)).collect();
                for at in ours {
                    doc.apply(Op::Unpin { at })?;
                }
            }
            Ok::<(), kamiori_core::OpError>(())
        })();
        match result {
            Ok(()) => {
                self.doc.commit();
                self.doc_changed();
                true
            }
            Err(e) => {
                self.doc.abort();
                self.say(capitalise(&e.to_string()));
                false
            }
        }
    }

    pub fn can_undo(&self) -> bool {
        self.doc.can_undo()
    }
    pub fn can_redo(&self) -> bool {
        self.doc.can_redo()
    }

    /// Undoes the last gesture (all its ops, and the title it gave a step).
    pub fn undo(&mut self) {
        if self.doc.undo() {
            self.after_history_change();
        }
    }

    /// Redoes the last undone gesture.
    pub fn redo(&mut self) {
        match self.doc.redo() {
            Ok(true) => self.after_history_change(),
            Ok(false) => {}
            Err(e) => self.say(capitalise(&e.to_string())),
        }
    }

    fn after_history_change(&mut self) {
        self.tools = Tools::default();
        self.preview = Preview::default();
        if self.viewing_step.is_some_and(|s| s >= self.doc.steps().len()) {
            self.viewing_step = None;
        }
        self.doc_changed();
    }

    /// A whole-model op from a button (turn over, rotate): its own step.
    pub fn button_op(&mut self, op: Op, title: &str) {
        if self.recovery.is_some() {
            self.say(RECOVERY_FIRST);
            return;
        }
        if self.viewing_step.is_some() {
            self.viewing_step = None;
        }
        self.tools.fold = FoldTool::Idle;
        self.tools.axiom = AxiomTool::default();
        self.tools.named = NamedTool::Idle;
        self.preview = Preview::default();
        self.commit(vec![op], title, CommitKind::Other);
    }

    pub fn rename_step(&mut self, index: usize, title: &str) {
        self.doc.rename_step(index, title);
        self.doc_changed();
    }

    pub fn set_solver(&mut self, mode: SolverMode) {
        self.doc.set_solver(mode);
        self.doc_changed();
    }

    /// The model to draw: a past step's (replayed from the history's nearest checkpoint), the live preview's, or
    /// the document's.
    pub fn display_model(&self) -> Cow<'_, Model> {
        if let Some(step) = self.viewing_step {
            return match self.playback.as_deref() {
                Some(model) => Cow::Borrowed(model),
                None => self.doc.model_after_step(step),
            };
        }
        Cow::Borrowed(self.preview.model.as_ref().unwrap_or(self.doc.model()))
    }

    pub fn paper(&self) -> &PaperSpec {
        self.doc.paper()
    }

    /// What to draw over the paper.
    pub fn overlays(&self) -> Overlays {
        if self.viewing_step.is_some() {
            return Overlays::default();
        }
        let p = &self.preview;
        let mut pins: Vec<DVec3> = self.doc.model().pins.iter().map(|p| p.world).collect();
        pins.extend(self.held.iter().filter(|h| !h.stays).map(|h| h.pin.world));
        Overlays {
            stroke: p.stroke,
            cut_preview: p.cut_preview.clone(),
            snap_markers: p.snap_markers.clone(),
            highlight_face: p.highlight_face,
            axis: p.axis,
            rotation_circle: p.rotation_circle.map(|c| Circle { centre: c.centre, normal: c.normal, radius: c.radius }),
            pins,
        }
    }
}

/// Said when the user folds before answering the recovery question.
const RECOVERY_FIRST: &str = "Restore or discard the unsaved work first.";

/// Puts the next commit's ops in the right step: creases gather in a "Crease" step that the next fold joins and
/// names; anything else starts a step. Inside the gesture's transaction: undo takes the title back too.
fn place_step(doc: &mut Document, title: &str, kind: CommitKind) {
    let last = doc.steps().len().checked_sub(1);
    let open_crease_step = last.filter(|&i| {
        let step = &doc.steps()[i];
        step.title == CREASE_STEP_TITLE && step.ops.iter().all(|op| matches!(op, Op::Crease { .. }))
    });
    match (kind, open_crease_step) {
        (CommitKind::Crease, Some(_)) => {}
        (CommitKind::Fold, Some(i)) => doc.rename_step(i, title),
        _ => doc.begin_step(title),
    }
}

/// The unfolded sheet's bounding box (the framing of the named views).
pub fn sheet_box(doc: &Document) -> (DVec2, DVec2) {
    doc.model().mesh.outline().iter().fold((DVec2::MAX, DVec2::MIN), |(lo, hi), &p| (lo.min(p), hi.max(p)))
}

/// The box of the model's vertices in the world, or `None` for a model without vertices or not finite.
fn model_box(doc: &Document) -> Option<(DVec3, DVec3)> {
    world_box(doc.model())
}

/// The box of a model's vertices in the world, or `None` for a model without vertices or not finite.
pub fn world_box(model: &Model) -> Option<(DVec3, DVec3)> {
    points_box(model.mesh.vertices().map(|(_, v)| v.world))
}

/// The box round points in the world, or `None` for none or not finite.
pub fn points_box(points: impl IntoIterator<Item = DVec3>) -> Option<(DVec3, DVec3)> {
    let (lo, hi) = kamiori_core::geometry::bounds3(points);
    (lo.cmple(hi).all() && (hi - lo).is_finite()).then_some((lo, hi))
}

/// Whether a world box is the sheet's box on the table (the paper lies as it started, or just as wide).
fn same_box(lo: DVec3, hi: DVec3, min: DVec2, max: DVec2) -> bool {
    let eps = 1e-9 * (max - min).max_element().max(1.0);
    lo.truncate().abs_diff_eq(min, eps) && hi.truncate().abs_diff_eq(max, eps) && (hi.z - lo.z).abs() <= eps
}

fn capitalise(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect::<String>() + ".",
        None => String::new(),
    }
}
