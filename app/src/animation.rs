//! The folding in motion: the model at any moment of a recorded folding, for `kamiori animate` and the app's
//! timeline.
//!
//! A step's moving ops share its time equally; each moves in increments of itself: a fold is replayed with a
//! fraction of its angle (a fold-and-unfold goes to its angle and back), a view rotation with a fraction of its
//! degrees, a turn-over turns the paper rigidly about its axis (from the state before it for the first half, back
//! from the state after it for the second, so the layers read right throughout), a pull slides every vertex from
//! where it was toward where the pull left it. Creases, pins and settles happen at once. The moment is computed on
//! a working document positioned at the step's start and put back with undo, so nothing is copied per frame but
//! the model shown.

use kamiori_core::{Document, Model, Op, PaperSpec, Script, TurnAxis};

/// The frames of an animation: the flat state, then `per_step` moments of each step, its end included.
pub fn frame_times(steps: usize, per_step: usize) -> Vec<(usize, f64)> {
    let per_step = per_step.max(1);
    let mut times = vec![(0, 0.0)];
    for s in 0..steps {
        times.extend((1..=per_step).map(|k| (s, k as f64 / per_step as f64)));
    }
    times
}

/// Computes models partway through a document's steps.
pub struct Animator {
    script: Script,
    params: kamiori_core::SolverParams,
    work: Document,
    /// The number of steps `work` has replayed: it stands at the start of this step.
    at_step: usize,
}

impl Animator {
    /// An animator for `doc`'s recorded steps.
    pub fn new(doc: &Document) -> Result<Self, String> {
        let script = doc.script().clone();
        let params = *doc.params();
        let work = empty_like(&script, params)?;
        Ok(Self { script, params, work, at_step: 0 })
    }

    pub fn step_count(&self) -> usize {
        self.script.steps.len()
    }
    pub fn paper(&self) -> &PaperSpec {
        &self.script.paper
    }
    pub fn thickness(&self) -> f64 {
        self.work.thickness()
    }
    /// The titles of the steps.
    pub fn titles(&self) -> impl Iterator<Item = &str> {
        self.script.steps.iter().map(|s| s.title.as_str())
    }

    /// The model partway through step `step` (from 0): `t` = 0 just before it, 1 at its end. Steps past the last
    /// give the final model.
    pub fn model_at(&mut self, step: usize, t: f64) -> Result<Model, String> {
        let step = step.min(self.step_count());
        self.seek(step)?;
        let Some(ops) = self.script.steps.get(step).map(|s| s.ops.clone()) else {
            return Ok(self.work.model().clone());
        };
        let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
        if t <= 0.0 {
            return Ok(self.work.model().clone());
        }
        let moving: Vec<usize> = (0..ops.len()).filter(|&i| moves(&ops[i])).collect();
        let mut applied = 0;
        let result = if t >= 1.0 || moving.is_empty() {
            self.apply_all(&ops, &mut applied).map(|()| self.work.model().clone())
        } else {
            let position = t * moving.len() as f64;
            let j = (position.floor() as usize).min(moving.len() - 1);
            let u = position - j as f64;
            let op = moving[j];
            self.apply_all(&ops[..op], &mut applied).and_then(|()| self.partial(&ops[op], u, &mut applied))
        };
        for _ in 0..applied {
            self.work.undo();
        }
        result
    }

    /// Puts the working document at the start of `step`, replaying forward (or from the start to go back).
    fn seek(&mut self, step: usize) -> Result<(), String> {
        if step < self.at_step {
            self.work = empty_like(&self.script, self.params)?;
            self.at_step = 0;
        }
        while self.at_step < step {
            let s = &self.script.steps[self.at_step];
            self.work.begin_step(&s.title);
            for (o, op) in s.ops.iter().enumerate() {
                self.work.apply(op.clone()).map_err(|e| format!("step {}, op {}: {e}", self.at_step + 1, o + 1))?;
            }
            self.at_step += 1;
        }
        Ok(())
    }

    /// Applies `op` in the step being shown (begun on the first op, so undoing every op takes it away again).
    fn apply(&mut self, op: Op, applied: &mut usize) -> Result<(), String> {
        if self.work.steps().len() == self.at_step {
            let title = self.script.steps.get(self.at_step).map_or("Step", |s| s.title.as_str()).to_string();
            self.work.begin_step(&title);
        }
        self.work.apply(op).map_err(|e| e.to_string())?;
        *applied += 1;
        Ok(())
    }

    fn apply_all(&mut self, ops: &[Op], applied: &mut usize) -> Result<(), String> {
        ops.iter().try_for_each(|op| self.apply(op.clone(), applied))
    }

    /// The model `u` (0..1) of the way through one moving op; an increment the paper refuses shows the state
    /// before the op.
    fn partial(&mut self, op: &Op, u: f64, applied: &mut usize) -> Result<Model, String> {
        match *op {
            Op::Fold { at, angle, axis, layers, unfold } => {
                let f = if unfold { 1.0 - (2.0 * u - 1.0).abs() } else { u };
                let part = Op::Fold { at, angle: angle * f, axis, layers, unfold: false };
                if f > 0.0 {
                    let _ = self.apply(part, applied);
                }
                Ok(self.work.model().clone())
            }
            Op::RotateModel { degrees } => {
                let _ = self.apply(Op::RotateModel { degrees: degrees * u }, applied);
                Ok(self.work.model().clone())
            }
            Op::TurnOver { axis } => {
                if u <= 0.5 {
                    Ok(turned(self.work.model(), axis, u))
                } else {
                    self.apply(op.clone(), applied)?;
                    Ok(turned(self.work.model(), axis, u - 1.0))
                }
            }
            Op::Drag { .. } => {
                let before = self.work.model().mesh.world_positions();
                self.apply(op.clone(), applied)?;
                let mut model = self.work.model().clone();
                let after = model.mesh.world_positions();
                let lerped: Vec<_> = before.iter().zip(&after).map(|(a, b)| a.lerp(*b, u)).collect();
                if lerped.len() == after.len() {
                    model.mesh.set_world_positions(&lerped);
                }
                Ok(model)
            }
            _ if is_named(op) => {
                // A named fold moves along its creases from the flat state before it to the one after it.
                let before = self.work.model().mesh.clone();
                self.apply(op.clone(), applied)?;
                let mut model = self.work.model().clone();
                if let Some(frames) = kamiori_core::named::fold_frames(&before, &model.mesh, NAMED_FRAMES) {
                    let k = ((u * frames.len() as f64).ceil() as usize).clamp(1, frames.len());
                    model.mesh.set_world_positions(&frames[k - 1]);
                }
                Ok(model)
            }
            _ => {
                self.apply(op.clone(), applied)?;
                Ok(self.work.model().clone())
            }
        }
    }
}

/// Frames of a named fold's motion (each shown frame is the nearest of them).
const NAMED_FRAMES: usize = 24;

/// Whether an op is a named fold (script version 2; an axiom's crease is a crease).
pub(crate) fn is_named(op: &Op) -> bool {
    !matches!(op, Op::Crease { .. }) && op.version() >= 2
}

/// Whether an op takes time in an animation.
fn moves(op: &Op) -> bool {
    matches!(op, Op::Fold { .. } | Op::TurnOver { .. } | Op::RotateModel { .. } | Op::Drag { .. }) || is_named(op)
}

/// `model` turned rigidly `u` of a half turn about the turn-over axis through its centre (negative: back).
fn turned(model: &Model, axis: TurnAxis, u: f64) -> Model {
    let c = model.centre();
    let (s, co) = (-std::f64::consts::PI * u).sin_cos();
    let positions: Vec<_> = model
        .mesh
        .world_positions()
        .into_iter()
        .map(|p| {
            let d = p - c;
            let r = match axis {
                TurnAxis::Vertical => glam::DVec3::new(d.x * co + d.z * s, d.y, -d.x * s + d.z * co),
                TurnAxis::Horizontal => glam::DVec3::new(d.x, d.y * co - d.z * s, d.y * s + d.z * co),
            };
            c + r
        })
        .collect();
    let mut out = model.clone();
    out.mesh.set_world_positions(&positions);
    out
}

fn empty_like(script: &Script, params: kamiori_core::SolverParams) -> Result<Document, String> {
    let mut empty = script.clone();
    empty.steps.clear();
    let mut doc = Document::from_script(&empty).map_err(|e| e.to_string())?;
    doc.set_params(params);
    Ok(doc)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(ops: &str) -> Document {
        let text = format!(
            r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }}, "steps": [
                {{ "title": "one", "ops": [ {{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }}, {ops} ] }},
                {{ "title": "two", "ops": [ {{ "op": "turn_over" }} ] }} ] }}"#
        );
        Document::from_script(&Script::parse(&text).expect("parses")).expect("replays")
    }

    fn corner(model: &Model) -> glam::DVec3 {
        model
            .mesh
            .vertices()
            .find(|(_, v)| v.sheet == glam::DVec2::new(0.0, 1.0))
            .map(|(_, v)| v.world)
            .expect("corner")
    }

    #[test]
    fn frames_are_the_start_then_each_step_in_increments() {
        assert_eq!(frame_times(2, 2), vec![(0, 0.0), (0, 0.5), (0, 1.0), (1, 0.5), (1, 1.0)]);
        assert_eq!(frame_times(0, 5).len(), 1);
    }

    #[test]
    fn a_fold_halfway_stands_up_and_the_ends_match_the_steps() {
        let d = doc(r#"{ "op": "fold", "at": [0.5, 0.9], "angle": 180 }"#);
        let mut a = Animator::new(&d).expect("animator");
        let half = corner(&a.model_at(0, 0.5).expect("half"));
        assert!((half - glam::DVec3::new(0.0, 0.5, 0.5)).length() < 1e-9, "{half}");
        let end = a.model_at(0, 1.0).expect("end");
        assert_eq!(end.mesh.world_positions(), d.model_after_step(0).mesh.world_positions());
        // Going back replays from the start; the last moment is the document's model.
        assert_eq!(corner(&a.model_at(0, 0.0).expect("start")), glam::DVec3::new(0.0, 1.0, 0.0));
        let last = a.model_at(1, 1.0).expect("last");
        assert_eq!(last.mesh.world_positions(), d.model().mesh.world_positions());
        assert_eq!(a.model_at(7, 0.3).expect("past").mesh.world_positions(), d.model().mesh.world_positions());
    }

    #[test]
    fn fold_and_unfold_goes_there_and_back_and_a_turn_over_turns_through_upright() {
        let d = doc(r#"{ "op": "fold", "at": [0.5, 0.9], "angle": 180, "unfold": true }"#);
        let mut a = Animator::new(&d).expect("animator");
        assert!((corner(&a.model_at(0, 0.5).expect("mid")) - glam::DVec3::new(0.0, 0.0, 0.0)).length() < 1e-9);
        assert!((corner(&a.model_at(0, 1.0).expect("end")) - glam::DVec3::new(0.0, 1.0, 0.0)).length() < 1e-9);
        let upright = a.model_at(1, 0.5).expect("turning");
        let xs: Vec<f64> = upright.mesh.vertices().map(|(_, v)| v.world.x).collect();
        assert!(xs.iter().all(|x| (x - 0.5).abs() < 1e-9), "edge-on at the half turn: {xs:?}");
    }
}
