//! The demo player (`kamiori --demo SCRIPT`): plays a fold script step by step, each fold turning over
//! [`FOLD_ANIM_S`] (the core's plan, rotated on a copy of the model), every other op after a short pause.
//! Time comes in as an argument: the player reads no clock.

use kamiori_core::{Document, FoldPlan, Model, Op, Script, plan_fold, rotate};

/// How long one fold takes on screen, in seconds.
pub const FOLD_ANIM_S: f64 = 0.5;
/// The pause after each op, in seconds.
pub const OP_PAUSE_S: f64 = 0.25;

/// A fold being shown.
#[derive(Clone, Debug)]
struct Anim {
    plan: FoldPlan,
    angle_rad: f64,
    start_s: f64,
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
}

impl DemoPlayer {
    /// A player at the start of `script`: the flat sheet, with the script's paper, solver and thickness.
    pub fn new(script: Script) -> Result<Self, String> {
        let mut blank = script.clone();
        blank.steps.clear();
        let doc = Document::from_script(&blank).map_err(|e| e.to_string())?;
        Ok(Self { script, doc, step: 0, op: 0, anim: None, wait_until_s: 0.0, done_at_s: None, error: None })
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
                if now_s - anim.start_s < FOLD_ANIM_S {
                    return;
                }
                self.anim = None;
                self.apply_next(now_s);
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
            match self.fold_plan(&op) {
                Some((plan, angle_rad)) => self.anim = Some(Anim { plan, angle_rad, start_s: now_s }),
                None => self.apply_next(now_s),
            }
        }
    }

    /// The model to draw at `now_s`: mid-fold, the flap turned part of the way.
    pub fn display_model(&self, now_s: f64) -> Model {
        let mut model = self.doc.model().clone();
        if let Some(a) = &self.anim {
            let t = ((now_s - a.start_s) / FOLD_ANIM_S).clamp(0.0, 1.0);
            rotate(&mut model.mesh, &a.plan, a.angle_rad * smoothstep(t));
        }
        model
    }

    /// The axis of the fold being shown, in world space.
    pub fn axis(&self) -> Option<[glam::DVec3; 2]> {
        let a = self.anim.as_ref()?;
        let mesh = &self.doc.model().mesh;
        Some(mesh.edge(a.plan.axis_edge).ends.map(|v| mesh.vertex(v).world))
    }

    fn next_op(&self) -> Option<&Op> {
        self.script.steps.get(self.step)?.ops.get(self.op)
    }

    /// A fold worth animating: its plan and angle. Others (and folds the core would refuse) apply at once.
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
        self.op += 1;
        while self.step < self.script.steps.len() && self.op >= self.script.steps[self.step].ops.len() {
            self.step += 1;
            self.op = 0;
        }
        self.wait_until_s = now_s + OP_PAUSE_S;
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
