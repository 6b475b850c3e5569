//! The demo player (`kamiori --demo SCRIPT`): plays a fold script step by step, each fold turning over
//! [`FOLD_ANIM_S`] (the core's plan, rotated on a copy of the model), each named fold (squash, petal, reverse,
//! sink, ...) moving along its creases from the flat state before it to the one after over [`NAMED_ANIM_S`]
//! (`named::fold_frames`, as `kamiori animate` plays it), every other op after a short pause.
//! Time comes in as an argument: the player reads no clock.

use glam::DVec3;
use kamiori_core::{Document, FoldPlan, Model, Op, Script, plan_fold, rotate};

use crate::animation::is_named;
use crate::app_state::{points_box, world_box};

/// How long one fold takes on screen, in seconds.
pub const FOLD_ANIM_S: f64 = 0.5;
/// How long one named fold takes on screen, in seconds (its paper moves in several places at once).
pub const NAMED_ANIM_S: f64 = 1.2;
/// The pause after each op, in seconds.
pub const OP_PAUSE_S: f64 = 0.25;
/// Frames of a named fold's motion (each shown moment takes the nearest).
const NAMED_FRAMES: usize = 24;

/// A fold being shown.
#[derive(Clone, Debug)]
struct Anim {
    motion: Motion,
    start_s: f64,
}

/// How a fold being shown moves.
#[derive(Clone, Debug)]
enum Motion {
    /// A fold: its flap turns about its axis.
    Turn { plan: FoldPlan, angle_rad: f64 },
    /// A named fold: the document once it has landed (applied once, when the motion is found), and its
    /// vertices' positions frame by frame on the way there.
    Frames { after: Box<Document>, frames: Vec<Vec<DVec3>> },
}

impl Motion {
    /// The box round where the motion from `model` takes the paper: its frames (a turn at a few angles) and
    /// where it lands.
    fn end_box(&self, model: &Model) -> Option<(DVec3, DVec3)> {
        match self {
            Motion::Turn { plan, angle_rad } => [0.25, 0.5, 0.75, 1.0].iter().fold(None, |b, &f| {
                let mut turned = model.clone();
                rotate(&mut turned.mesh, plan, angle_rad * f);
                union(b, world_box(&turned))
            }),
            Motion::Frames { after, frames } => {
                frames.iter().fold(world_box(after.model()), |b, frame| union(b, points_box(frame.iter().copied())))
            }
        }
    }

    fn duration_s(&self) -> f64 {
        match self {
            Motion::Turn { .. } => FOLD_ANIM_S,
            Motion::Frames { .. } => NAMED_ANIM_S,
        }
    }
}

/// Where the player is in the script.
#[derive(Clone, Debug)]
pub struct DemoPlayer {
    script: Script,
    doc: Document,
    step: usize,
    op: usize,
    anim: Option<Anim>,
    wait_until_s: f64,
    done_at_s: Option<f64>,
    error: Option<String>,
    /// The world box to frame: the model and where the op being shown lands.
    framing: Option<(DVec3, DVec3)>,
}

impl DemoPlayer {
    /// A player at the start of `script`: the flat sheet, with the script's paper, solver and thickness.
    pub fn new(script: Script) -> Result<Self, String> {
        let mut blank = script.clone();
        blank.steps.clear();
        let doc = Document::from_script(&blank).map_err(|e| e.to_string())?;
        let framing = world_box(doc.model());
        Ok(Self { script, doc, step: 0, op: 0, anim: None, wait_until_s: 0.0, done_at_s: None, error: None, framing })
    }

    /// The document as played so far.
    pub fn doc(&self) -> &Document {
        &self.doc
    }

    /// How far the play has gone: ops applied (and steps begun), for noticing change.
    pub fn progress(&self) -> (usize, usize, bool) {
        (self.doc.steps().len(), self.doc.steps().iter().map(|s| s.ops.len()).sum(), self.error.is_some())
    }

    /// When the last op finished, once it has.
    pub fn done_at_s(&self) -> Option<f64> {
        self.done_at_s
    }

    /// Why the script stopped early, if it did.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The title of the step being played (from 1), for the caption.
    pub fn caption(&self) -> Option<String> {
        let i = self.doc.steps().len().checked_sub(1)?;
        Some(format!("Step {} of {}: {}", i + 1, self.script.steps.len(), self.doc.steps()[i].title))
    }

    /// Moves the play on to time `now_s`.
    pub fn advance(&mut self, now_s: f64) {
        loop {
            if let Some(anim) = &self.anim {
                if now_s - anim.start_s < anim.motion.duration_s() {
                    return;
                }
                // A named fold's document has it applied already; a turn's fold is applied now.
                match self.anim.take().map(|a| a.motion) {
                    Some(Motion::Frames { after, .. }) => {
                        self.doc = *after;
                        self.next_cursor(now_s);
                    }
                    _ => self.apply_next(now_s),
                }
                continue;
            }
            if now_s < self.wait_until_s || self.done_at_s.is_some() {
                return;
            }
            let Some(op) = self.next_op().cloned() else {
                self.done_at_s = Some(now_s);
                return;
            };
            if self.op == 0 {
                self.doc.begin_step(&self.script.steps[self.step].title);
            }
            match self.motion(&op) {
                Some(motion) => {
                    self.framing = union(world_box(self.doc.model()), motion.end_box(self.doc.model()));
                    self.anim = Some(Anim { motion, start_s: now_s });
                }
                None => {
                    self.apply_next(now_s);
                    self.framing = world_box(self.doc.model());
                }
            }
        }
    }

    /// The world box the view frames: the model, and where the op being shown lands, so the paper stays in view
    /// as it moves. It changes when an op starts (or lands at once), not during a motion.
    pub fn view_box(&self) -> Option<(DVec3, DVec3)> {
        self.framing
    }

    /// The model to draw at `now_s`: mid-fold, the flap turned part of the way (or a named fold's paper part of
    /// the way along its creases).
    pub fn display_model(&self, now_s: f64) -> Model {
        let Some(a) = &self.anim else { return self.doc.model().clone() };
        let t = ((now_s - a.start_s) / a.motion.duration_s()).clamp(0.0, 1.0);
        match &a.motion {
            Motion::Turn { plan, angle_rad } => {
                let mut model = self.doc.model().clone();
                rotate(&mut model.mesh, plan, angle_rad * smoothstep(t));
                model
            }
            Motion::Frames { .. } if t <= 0.0 => self.doc.model().clone(),
            Motion::Frames { after, frames } => {
                let mut model = after.model().clone();
                let k = ((smoothstep(t) * frames.len() as f64).ceil() as usize).clamp(1, frames.len());
                model.mesh.set_world_positions(&frames[k - 1]);
                model
            }
        }
    }

    /// The axis of the fold being shown, in world space (a named fold has several; none is drawn).
    pub fn axis(&self) -> Option<[glam::DVec3; 2]> {
        let Motion::Turn { plan, .. } = &self.anim.as_ref()?.motion else { return None };
        let mesh = &self.doc.model().mesh;
        Some(mesh.edge(plan.axis_edge).ends.map(|v| mesh.vertex(v).world))
    }

    fn next_op(&self) -> Option<&Op> {
        self.script.steps.get(self.step)?.ops.get(self.op)
    }

    /// How an op worth animating moves: a fold's plan and angle, a named fold's frames. Others (and ops the
    /// core would refuse, or a named fold whose motion cannot be found) apply at once.
    fn motion(&self, op: &Op) -> Option<Motion> {
        if is_named(op) {
            let mut after = self.doc.clone();
            after.apply(op.clone()).ok()?;
            let frames = kamiori_core::named::fold_frames(&self.doc.model().mesh, &after.model().mesh, NAMED_FRAMES)?;
            return (!frames.is_empty()).then(|| Motion::Frames { after: Box::new(after), frames });
        }
        let (plan, angle_rad) = self.fold_plan(op)?;
        Some(Motion::Turn { plan, angle_rad })
    }

    /// A fold worth animating: its plan and angle.
    fn fold_plan(&self, op: &Op) -> Option<(FoldPlan, f64)> {
        let Op::Fold { at, angle, axis, layers, unfold: false } = op else { return None };
        let model = self.doc.model();
        let axis = axis.map(|[a, b]| [a.into(), b.into()]);
        let plan = plan_fold(&model.mesh, (*at).into(), axis, *layers, &model.pinned_faces()).ok()?;
        angle.is_finite().then(|| (plan, angle.to_radians()))
    }

    /// Applies the op under the cursor for real and moves the cursor on.
    fn apply_next(&mut self, now_s: f64) {
        let Some(op) = self.next_op().cloned() else { return };
        if let Err(e) = self.doc.apply(op.clone()) {
            self.error = Some(format!("step {}, op {} ({}): {e}", self.step + 1, self.op + 1, op.name()));
            self.done_at_s = Some(now_s);
            return;
        }
        self.next_cursor(now_s);
    }

    /// Moves the cursor past the op just applied (and past steps with no ops left), then pauses.
    fn next_cursor(&mut self, now_s: f64) {
        self.op += 1;
        while self.step < self.script.steps.len() && self.op >= self.script.steps[self.step].ops.len() {
            self.step += 1;
            self.op = 0;
        }
        self.wait_until_s = now_s + OP_PAUSE_S;
    }
}

/// The box round two boxes (either alone where the other is missing).
fn union(a: Option<(DVec3, DVec3)>, b: Option<(DVec3, DVec3)>) -> Option<(DVec3, DVec3)> {
    match (a, b) {
        (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
        (a, b) => a.or(b),
    }
}

fn smoothstep(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn fold_in_half() -> Script {
        Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" },
                "steps": [ { "title": "Valley fold in half", "ops": [
                    { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
                    { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#,
        )
        .expect("parses")
    }

    fn corner_z(model: &Model) -> f64 {
        model.mesh.vertices().find(|(_, v)| v.sheet == DVec2::new(0.0, 1.0)).map(|(_, v)| v.world.z).unwrap_or(f64::NAN)
    }

    #[test]
    fn the_fold_turns_over_half_a_second_after_a_pause_then_the_demo_ends() {
        let mut p = DemoPlayer::new(fold_in_half()).expect("player");
        p.advance(0.0);
        assert_eq!(p.doc().steps()[0].ops.len(), 1, "the crease goes in at once");
        p.advance(0.2);
        assert!(corner_z(&p.display_model(0.2)).abs() < 1e-12, "pausing after the crease");
        p.advance(0.3);
        let mid = 0.3 + FOLD_ANIM_S / 2.0;
        p.advance(mid);
        assert!((corner_z(&p.display_model(mid)) - 0.5).abs() < 1e-9, "half way the flap stands upright");
        assert_eq!(p.doc().steps()[0].ops.len(), 1, "the fold is not applied until it has turned");
        p.advance(0.3 + FOLD_ANIM_S);
        assert_eq!(p.doc().steps()[0].ops.len(), 2);
        assert!(p.done_at_s().is_none());
        p.advance(0.3 + FOLD_ANIM_S + OP_PAUSE_S);
        assert!(p.done_at_s().is_some());
        assert!(p.error().is_none());
        assert_eq!(p.caption().as_deref(), Some("Step 1 of 1: Valley fold in half"));
    }

    #[test]
    fn a_named_fold_moves_along_its_creases_instead_of_jumping() {
        // The bird base's second step is a named valley fold in half (version 2): half way through its motion
        // the flap stands up off the table, and the op lands only once it has moved.
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/bird-base.json"))
            .expect("the sample");
        let mut p = DemoPlayer::new(Script::parse(&text).expect("parses")).expect("player");
        let mut now = 0.0;
        while !matches!(p.anim.as_ref().map(|a| &a.motion), Some(Motion::Frames { .. })) {
            assert!(now < 10.0 && p.error().is_none(), "the named fold never started: {:?}", p.error());
            now += 0.05;
            p.advance(now);
        }
        let start = p.anim.as_ref().map_or(now, |a| a.start_s);
        assert_eq!(p.doc().steps().len(), 2);
        assert!(p.doc().steps()[1].ops.is_empty(), "the named fold is not applied while it moves");
        let height = |m: &Model| m.mesh.vertices().map(|(_, v)| v.world.z.abs()).fold(0.0, f64::max);
        assert!(height(&p.display_model(start)) < 0.05, "it starts flat");
        let mid = start + NAMED_ANIM_S / 2.0;
        p.advance(mid);
        assert!(height(&p.display_model(mid)) > 0.2, "half way the flap stands up: {}", height(&p.display_model(mid)));
        p.advance(start + NAMED_ANIM_S);
        assert_eq!(p.doc().steps()[1].ops.len(), 1, "then it lands");
        assert!(height(&p.display_model(start + NAMED_ANIM_S)) < 0.05, "flat again");
    }

    #[test]
    fn the_view_box_holds_the_paper_where_it_is_and_where_the_op_takes_it() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scripts/bird-base.json"))
            .expect("the sample");
        let mut p = DemoPlayer::new(Script::parse(&text).expect("parses")).expect("player");
        let width = |b: Option<(DVec3, DVec3)>| b.map_or(f64::NAN, |(lo, hi)| (hi - lo).truncate().max_element());
        assert!((width(p.view_box()) - 1.0).abs() < 1e-9, "the sheet at first");
        let mut now = 0.0;
        while p.done_at_s().is_none() {
            now += 0.05;
            p.advance(now);
            if let Some(a) = &p.anim {
                let (lo, hi) = p.view_box().expect("a box");
                let t = (now - a.start_s + 0.02).min(a.motion.duration_s());
                for (_, v) in p.display_model(a.start_s + t).mesh.vertices() {
                    let inside =
                        v.world.cmpge(lo - DVec3::splat(1e-9)).all() && v.world.cmple(hi + DVec3::splat(1e-9)).all();
                    assert!(inside, "{:?} outside the view box {lo:?}..{hi:?} at {now}", v.world);
                }
            }
            assert!(now < 60.0, "the demo ends");
        }
        assert!(width(p.view_box()) < 0.8, "the bird base is smaller than the sheet: {}", width(p.view_box()));
    }

    #[test]
    fn a_broken_script_stops_with_the_step_and_op_named() {
        let script = Script::parse(
            r#"{ "format": "kamiori-script", "version": 1, "paper": {},
                "steps": [ { "title": "Nothing", "ops": [ { "op": "fold", "at": [5.0, 5.0], "angle": 90 } ] } ] }"#,
        )
        .expect("parses");
        let mut p = DemoPlayer::new(script).expect("player");
        p.advance(0.0);
        assert!(p.error().is_some_and(|e| e.starts_with("step 1, op 1 (fold)")), "{:?}", p.error());
        assert!(p.done_at_s().is_some());
    }
}
