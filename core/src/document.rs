//! The document: the paper, the solver choice, the model, and the history of ops that made it (undo, redo,
//! the fold script).

use crate::model::{Model, OpContext, OpError, OpReport};
use crate::op::Op;
use crate::paper::{PaperError, PaperSpec};
use crate::script::{Script, ScriptError, ScriptStep};
use crate::solver::{SolverMode, SolverParams};

/// Default paper thickness, in sheet sizes (DESIGN.md section 2).
pub const DEFAULT_THICKNESS: f64 = 0.001;

/// An op that was applied, with the model as it was before (for undo).
#[derive(Clone, Debug)]
struct Applied {
    step: usize,
    before: Model,
}

/// An undone op, ready to redo.
#[derive(Clone, Debug)]
struct Undone {
    step: usize,
    title: String,
    op: Op,
}

/// A folding session: the model and the history that replays to it.
#[derive(Clone, Debug)]
pub struct Document {
    script: Script,
    params: SolverParams,
    applied: Vec<Applied>,
    undone: Vec<Undone>,
    model: Model,
}

impl Document {
    /// A flat sheet (carrying the spec's `creases`, if any) with no history.
    pub fn new(paper: PaperSpec) -> Result<Self, PaperError> {
        let model = Model::new(paper.mesh()?);
        Ok(Self {
            script: Script::new(paper),
            params: SolverParams::default(),
            applied: Vec::new(),
            undone: Vec::new(),
            model,
        })
    }

    /// Replays a script. The error names the step and op (from 1) that failed.
    pub fn from_script(script: &Script) -> Result<Self, ScriptError> {
        let mut doc = Self::new(script.paper.clone())?;
        doc.script.version = script.version;
        doc.script.solver = script.solver;
        doc.script.thickness = script.thickness;
        for (s, step) in script.steps.iter().enumerate() {
            doc.begin_step(&step.title);
            for (o, op) in step.ops.iter().enumerate() {
                doc.apply(op.clone()).map_err(|source| ScriptError::Failed {
                    step: s + 1,
                    op: o + 1,
                    name: op.name(),
                    source,
                })?;
            }
        }
        Ok(doc)
    }

    /// The model as it is now.
    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn paper(&self) -> &PaperSpec {
        &self.script.paper
    }
    pub fn solver(&self) -> SolverMode {
        self.script.solver.unwrap_or_default()
    }
    /// Switches solver for the ops that follow (recorded in the script).
    pub fn set_solver(&mut self, mode: SolverMode) {
        self.script.solver = Some(mode);
    }
    pub fn thickness(&self) -> f64 {
        self.script.thickness.unwrap_or(DEFAULT_THICKNESS * self.model.mesh.size())
    }
    /// Per face, the offset (world space, sheet units) that lifts it to its layer: the paper's thickness times the
    /// number of layers under it, along its plane's upper side (see [`crate::layers`]).
    pub fn layer_offsets(&self) -> Vec<glam::DVec3> {
        self.model.stacking().offsets(self.thickness())
    }
    pub fn params(&self) -> &SolverParams {
        &self.params
    }
    /// Replaces the solver tunables for the ops that follow (not part of the script: defaults replay it).
    pub fn set_params(&mut self, params: SolverParams) {
        self.params = params;
    }
    /// The steps so far, with their titles and ops.
    pub fn steps(&self) -> &[ScriptStep] {
        &self.script.steps
    }
    /// The history as a fold script that replays to this state.
    pub fn script(&self) -> &Script {
        &self.script
    }

    /// Starts a new step; the ops applied next belong to it.
    pub fn begin_step(&mut self, title: &str) {
        self.script.steps.push(ScriptStep { title: title.to_string(), ops: Vec::new() });
    }

    /// Renames step `index` (from 0).
    pub fn rename_step(&mut self, index: usize, title: &str) {
        if let Some(step) = self.script.steps.get_mut(index) {
            step.title = title.to_string();
        }
    }

    /// Applies an op to the current step (starting "Step 1" if there is none). Validated on a copy: on error the
    /// document is exactly as it was. Clears the redo list.
    pub fn apply(&mut self, op: Op) -> Result<OpReport, OpError> {
        let first_step = self.script.steps.is_empty();
        if first_step {
            self.begin_step("Step 1");
        }
        match self.apply_in(self.script.steps.len() - 1, op) {
            Ok(report) => {
                self.undone.clear();
                Ok(report)
            }
            Err(e) => {
                if first_step {
                    self.script.steps.pop();
                }
                Err(e)
            }
        }
    }

    fn apply_in(&mut self, step: usize, op: Op) -> Result<OpReport, OpError> {
        let mut next = self.model.clone();
        let params = SolverParams { contact_thickness: Some(self.thickness()), ..self.params };
        let cx = OpContext { mode: self.solver(), params: &params, step, thickness: self.thickness() };
        let report = next.apply(&op, cx)?;
        if cfg!(debug_assertions) {
            next.mesh.validate()?;
        }
        self.script.version = self.script.version.max(op.version());
        let before = std::mem::replace(&mut self.model, next);
        self.applied.push(Applied { step, before });
        self.script.steps[step].ops.push(op);
        Ok(report)
    }

    /// Undoes the last op; a step left without ops goes too. Returns false when there is nothing to undo.
    pub fn undo(&mut self) -> bool {
        let Some(last) = self.applied.pop() else {
            return false;
        };
        self.model = last.before;
        let step = &mut self.script.steps[last.step];
        let Some(op) = step.ops.pop() else {
            return false;
        };
        let title = step.title.clone();
        if step.ops.is_empty() && last.step + 1 == self.script.steps.len() {
            self.script.steps.pop();
        }
        self.undone.push(Undone { step: last.step, title, op });
        true
    }

    /// Redoes the last undone op. Returns false when there is nothing to redo.
    pub fn redo(&mut self) -> Result<bool, OpError> {
        let Some(u) = self.undone.pop() else {
            return Ok(false);
        };
        while self.script.steps.len() <= u.step {
            self.begin_step(&u.title);
        }
        match self.apply_in(u.step, u.op.clone()) {
            Ok(_) => Ok(true),
            Err(e) => {
                self.undone.push(u);
                Err(e)
            }
        }
    }

    /// The model as it was at the end of step `index` (from 0); the current model for the last step.
    pub fn model_after_step(&self, index: usize) -> &Model {
        self.applied.iter().find(|a| a.step > index).map(|a| &a.before).unwrap_or(&self.model)
    }
}
