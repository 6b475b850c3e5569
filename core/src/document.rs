//! The document: the paper, the solver choice, the model, and the history that made it (undo, redo, the fold
//! script).
//!
//! One history: every change is an entry of one log ([`history`]): ops, steps begun and renamed, the solver
//! chosen. A transaction ([`Document::begin`], [`Document::update`], [`Document::commit`], [`Document::abort`])
//! makes one gesture one undo entry; a change made outside one is its own entry (a step begun outside one joins
//! the op that follows it). The model is kept as it is now and as a checkpoint every
//! [`history::CHECKPOINT_OPS`] ops: undo, redo and a past step's model replay from the nearest checkpoint, so a
//! committed gesture costs the same however long the history is.

mod history;

use std::borrow::Cow;

pub use history::{CHECKPOINT_OPS, Change, HistoryStats, model_bytes};
use history::{Entry, History};

use crate::model::{Model, OpContext, OpError, OpReport};
use crate::op::Op;
use crate::paper::{PaperError, PaperSpec};
use crate::script::{NOTES_VERSION, Note, Script, ScriptError, ScriptStep, StepView};
use crate::solver::{SolverMode, SolverParams};

/// Default paper thickness, in sheet sizes (DESIGN.md section 2).
pub const DEFAULT_THICKNESS: f64 = 0.001;

/// The title of the step an op starts when there is none.
const FIRST_STEP_TITLE: &str = "Step 1";

/// Changes not yet in the history: a gesture's (explicit), or a step begun outside a transaction, waiting for
/// its first op (implicit).
#[derive(Clone, Debug)]
struct Pending {
    entries: Vec<Entry>,
    /// The model before the first op of the transaction (taken, not copied: each op is applied on a copy).
    base: Option<Model>,
    explicit: bool,
}

/// The model after the first `entry` entries of the log, kept from the last commit, undo or redo (where it came
/// for free) so that the next undo or redo need not replay.
#[derive(Clone, Debug)]
struct Nearby {
    entry: usize,
    model: Model,
}

/// A folding session: the model and the history that replays to it.
#[derive(Clone, Debug)]
pub struct Document {
    script: Script,
    params: SolverParams,
    model: Model,
    history: History,
    pending: Option<Pending>,
    nearby: Option<Nearby>,
}

impl Document {
    /// A checkpoint of the model is kept every this many ops (see [`CHECKPOINT_OPS`]).
    pub const CHECKPOINT_OPS: usize = CHECKPOINT_OPS;

    /// A flat sheet (carrying the spec's `creases`, if any) with no history.
    pub fn new(paper: PaperSpec) -> Result<Self, PaperError> {
        let model = Model::new(paper.mesh()?);
        Ok(Self {
            script: Script::new(paper),
            params: SolverParams::default(),
            history: History::new(model.clone(), None),
            model,
            pending: None,
            nearby: None,
        })
    }

    /// Replays a script. The error names the step and op (from 1) that failed.
    pub fn from_script(script: &Script) -> Result<Self, ScriptError> {
        Self::from_script_with_notes(script).map(|(doc, _)| doc)
    }

    /// [`Self::from_script`], with what the ops had to say (a collapse that cannot lie flat says where), each
    /// as `step S, op O (name): note`.
    pub fn from_script_with_notes(script: &Script) -> Result<(Self, Vec<String>), ScriptError> {
        let mut notes = Vec::new();
        let mut doc = Self::new(script.paper.clone())?;
        doc.script.version = script.version;
        doc.script.solver = script.solver;
        doc.script.thickness = script.thickness;
        doc.history = History::new(doc.model.clone(), script.solver);
        for (s, step) in script.steps.iter().enumerate() {
            doc.begin_step(&step.title);
            for (o, op) in step.ops.iter().enumerate() {
                let report = doc.apply(op.clone()).map_err(|source| ScriptError::Failed {
                    step: s + 1,
                    op: o + 1,
                    name: op.name(),
                    source,
                })?;
                notes.extend(report.notes.iter().map(|n| format!("step {}, op {} ({}): {n}", s + 1, o + 1, op.name())));
            }
            if step.view.is_some() {
                doc.set_step_view(s, step.view);
            }
            for note in &step.notes {
                doc.add_note(s, note.clone());
            }
        }
        doc.flush_implicit();
        Ok((doc, notes))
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
    /// Switches solver for the ops that follow (recorded in the script; an entry of the history).
    pub fn set_solver(&mut self, mode: SolverMode) {
        if self.script.solver == Some(mode) {
            return;
        }
        self.change_alone(Change::SetSolver(mode));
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

    /// Starts a new step; the ops applied next belong to it. Outside a transaction it joins the next op's undo
    /// entry.
    pub fn begin_step(&mut self, title: &str) {
        if !self.in_transaction() {
            self.flush_implicit();
            self.pending = Some(Pending { entries: Vec::new(), base: None, explicit: false });
        }
        self.forward_script(Entry::BeginStep { title: title.to_string() });
    }

    /// Renames step `index` (from 0); an index past the steps changes nothing.
    pub fn rename_step(&mut self, index: usize, title: &str) {
        match self.script.steps.get(index) {
            Some(step) if step.title != title => {}
            _ => return,
        }
        if self.in_transaction() {
            self.forward_change(&Change::RenameStep { index, title: title.to_string() }).ok();
        } else {
            self.change_alone(Change::RenameStep { index, title: title.to_string() });
        }
    }

    /// Adds a note (pen ink or text) to step `index` (from 0): one undo entry (one pen stroke, one text note); the
    /// script becomes version 2. An index past the steps changes nothing.
    pub fn add_note(&mut self, index: usize, note: Note) {
        if index >= self.script.steps.len() {
            return;
        }
        let change = Change::AddNote { index, note };
        if self.in_transaction() {
            self.forward_change(&change).ok();
        } else {
            self.change_alone(change);
        }
    }

    /// Sets the side step `index` (from 0) is seen from (`None`: the default); an index past the steps or the
    /// view it has already changes nothing.
    pub fn set_step_view(&mut self, index: usize, view: Option<StepView>) {
        match self.script.steps.get(index) {
            Some(step) if step.view != view => {}
            _ => return,
        }
        let change = Change::SetStepView { index, view };
        if self.in_transaction() {
            self.forward_change(&change).ok();
        } else {
            self.change_alone(change);
        }
    }

    /// Applies an op to the current step (starting "Step 1" if there is none). Validated on a copy: on error the
    /// document is exactly as it was. Outside a transaction the op is its own undo entry; it clears the redo list.
    pub fn apply(&mut self, op: Op) -> Result<OpReport, OpError> {
        let alone = !self.in_transaction();
        if alone && self.pending.is_none() {
            self.pending = Some(Pending { entries: Vec::new(), base: None, explicit: false });
        }
        let result = self.apply_op(op);
        if alone {
            if result.is_ok() {
                self.commit_pending();
            } else if self.pending.as_ref().is_some_and(|p| p.entries.is_empty()) {
                self.pending = None;
            }
        }
        result
    }

    /// Starts a transaction: the changes until [`Self::commit`] are one undo entry, or none after
    /// [`Self::abort`]. A transaction already open goes on.
    pub fn begin(&mut self) {
        if self.in_transaction() {
            return;
        }
        self.flush_implicit();
        self.pending = Some(Pending { entries: Vec::new(), base: None, explicit: true });
    }

    /// Whether a transaction is open.
    pub fn in_transaction(&self) -> bool {
        self.pending.as_ref().is_some_and(|p| p.explicit)
    }

    /// Replaces the open transaction's changes with `changes` (a gesture's preview as the pointer moves): the
    /// model goes back to where the transaction began and the changes apply to it; nothing reaches the history.
    /// Opens a transaction if none is. On error the transaction's changes are as they were.
    pub fn update(&mut self, changes: &[Change]) -> Result<(), OpError> {
        self.begin();
        let previous: Vec<Change> = self.pending_entries().iter().map(Entry::change).collect();
        self.rollback_pending();
        if let Err(e) = self.forward_changes(changes) {
            self.rollback_pending();
            // These applied before, to the same model: they apply again.
            let _ = self.forward_changes(&previous);
            return Err(e);
        }
        Ok(())
    }

    /// Ends the transaction: its changes become one undo entry (none when it made none). Returns whether it
    /// made one.
    pub fn commit(&mut self) -> bool {
        if !self.in_transaction() {
            return false;
        }
        self.commit_pending()
    }

    /// Ends the transaction, taking its changes back.
    pub fn abort(&mut self) {
        if self.in_transaction() {
            self.rollback_pending();
            self.pending = None;
        }
    }

    pub fn can_undo(&self) -> bool {
        self.history.can_undo() || !self.pending_entries().is_empty()
    }

    pub fn can_redo(&self) -> bool {
        self.history.can_redo() && self.pending.as_ref().is_none_or(|p| p.entries.is_empty())
    }

    /// Undoes the last undo entry (an open transaction is aborted first, and counts). Returns false when there
    /// is nothing to undo.
    pub fn undo(&mut self) -> bool {
        if self.in_transaction() {
            let had = !self.pending_entries().is_empty();
            self.abort();
            if had {
                return true;
            }
        }
        self.flush_implicit();
        let Some((start, end)) = self.history.last_applied() else {
            return false;
        };
        let entries: Vec<Entry> = self.history.entries()[start..end].to_vec();
        // A group of titles and solver choices leaves the model as it is; else the model before it is at hand
        // (kept from the commit) or replayed from the nearest checkpoint.
        if entries.iter().any(Entry::is_op) {
            let model = match self.nearby.take() {
                Some(n) if n.entry == start => n.model,
                _ => match self.replay_to(start) {
                    Ok(m) => m,
                    Err(_) => return false,
                },
            };
            let after = std::mem::replace(&mut self.model, model);
            self.nearby = Some(Nearby { entry: end, model: after });
        }
        for e in entries.iter().rev() {
            self.backward_script(e);
        }
        self.history.undone();
        true
    }

    /// Redoes the last undone entry. Returns false when there is nothing to redo.
    pub fn redo(&mut self) -> Result<bool, OpError> {
        self.abort();
        self.flush_implicit();
        let Some((start, end)) = self.history.next_redo() else {
            return Ok(false);
        };
        let entries: Vec<Entry> = self.history.entries()[start..end].to_vec();
        let has_ops = entries.iter().any(Entry::is_op);
        // The model after the group is at hand when the last undo took it back; else its ops apply again, on a
        // copy. A group of titles and solver choices needs no model.
        let mut model = None;
        let mut replaying = false;
        if has_ops {
            match self.nearby.take() {
                Some(n) if n.entry == end => model = Some(n.model),
                other => {
                    self.nearby = other;
                    model = Some(self.model.clone());
                    replaying = true;
                }
            }
        }
        let mut solver = self.script.solver;
        let mut done = 0;
        let result = (|| {
            for e in &entries {
                match e {
                    Entry::Op { step, op } if replaying => {
                        if let Some(m) = model.as_mut() {
                            self.apply_to(m, op, *step, solver)?;
                        }
                    }
                    Entry::SetSolver { new, .. } => solver = Some(*new),
                    _ => {}
                }
                self.forward_script_only(e);
                done += 1;
            }
            Ok(())
        })();
        if let Err(e) = result {
            for entry in entries[..done].iter().rev() {
                self.backward_script(entry);
            }
            return Err(e);
        }
        if let Some(model) = model {
            let before = std::mem::replace(&mut self.model, model);
            self.nearby = Some(Nearby { entry: start, model: before });
        }
        self.history.redone();
        Ok(true)
    }

    /// The model as it was at the end of step `index` (from 0); the current model for the last step (and past
    /// it). Replayed from the nearest checkpoint.
    pub fn model_after_step(&self, index: usize) -> Cow<'_, Model> {
        let end = self.history.applied_end();
        let later =
            self.history.entries()[..end].iter().position(|e| matches!(e, Entry::Op { step, .. } if *step > index));
        let Some(at) = later else { return Cow::Borrowed(&self.model) };
        // The log replayed before: it replays again. Should it not, the current model is the best there is.
        self.replay_to(at).map_or(Cow::Borrowed(&self.model), Cow::Owned)
    }

    /// Undo stops at the state as it is now (an opened file's own steps stay; they still replay for
    /// [`Self::model_after_step`]). Redo is unchanged.
    pub fn mark_undo_floor(&mut self) {
        self.abort();
        self.flush_implicit();
        self.history.mark_floor();
    }

    /// What the history holds (entries, undo entries, checkpoints and their size).
    pub fn history_stats(&self) -> HistoryStats {
        self.history.stats(&self.model)
    }

    // ---- The machinery ----

    fn pending_entries(&self) -> &[Entry] {
        self.pending.as_ref().map_or(&[], |p| &p.entries)
    }

    /// A change that is its own undo entry.
    fn change_alone(&mut self, change: Change) {
        self.flush_implicit();
        self.pending = Some(Pending { entries: Vec::new(), base: None, explicit: false });
        if self.forward_change(&change).is_ok() {
            self.commit_pending();
        } else {
            self.pending = None;
        }
    }

    /// A step begun outside a transaction becomes an undo entry of its own when anything but an op follows it.
    fn flush_implicit(&mut self) {
        if self.pending.as_ref().is_some_and(|p| !p.explicit) {
            self.commit_pending();
        }
    }

    /// The pending changes become one group of the history (none when empty). Returns whether one was made.
    fn commit_pending(&mut self) -> bool {
        let Some(p) = self.pending.take() else { return false };
        if p.entries.is_empty() {
            return false;
        }
        let start = self.history.applied_end();
        self.history.push(p.entries, &self.model, self.script.solver);
        // The model before the group came for free (taken by its first op): the next undo needs no replay. One
        // kept from before stays good while the log up to it is unchanged.
        match p.base {
            Some(model) => self.nearby = Some(Nearby { entry: start, model }),
            None => {
                if self.nearby.as_ref().is_some_and(|n| n.entry > start) {
                    self.nearby = None;
                }
            }
        }
        true
    }

    /// Takes the pending changes back (the pending set stays open, empty).
    fn rollback_pending(&mut self) {
        let Some(p) = self.pending.as_mut() else { return };
        let entries = std::mem::take(&mut p.entries);
        let base = p.base.take();
        for e in entries.iter().rev() {
            self.backward_script(e);
        }
        if let Some(base) = base {
            self.model = base;
        }
    }

    fn forward_changes(&mut self, changes: &[Change]) -> Result<(), OpError> {
        changes.iter().try_for_each(|c| self.forward_change(c))
    }

    /// Applies one change into the pending set (which must be open).
    fn forward_change(&mut self, change: &Change) -> Result<(), OpError> {
        match change {
            Change::Op(op) => self.apply_op(op.clone()).map(|_| ()),
            Change::BeginStep(title) => {
                self.forward_script(Entry::BeginStep { title: title.clone() });
                Ok(())
            }
            Change::RenameStep { index, title } => {
                // A step that is not there has no title to change: nothing to record.
                if let Some(old) = self.script.steps.get(*index).map(|s| s.title.clone()) {
                    self.forward_script(Entry::RenameStep { index: *index, old, new: title.clone() });
                }
                Ok(())
            }
            Change::SetSolver(mode) => {
                self.forward_script(Entry::SetSolver { old: self.script.solver, new: *mode });
                Ok(())
            }
            Change::AddNote { index, note } => {
                if *index < self.script.steps.len() {
                    self.forward_script(Entry::AddNote { index: *index, note: note.clone() });
                }
                Ok(())
            }
            Change::SetStepView { index, view } => {
                if let Some(old) = self.script.steps.get(*index).map(|s| s.view) {
                    self.forward_script(Entry::SetStepView { index: *index, old, new: *view });
                }
                Ok(())
            }
        }
    }

    /// Applies an op into the pending set (which must be open), starting "Step 1" when there is no step.
    fn apply_op(&mut self, op: Op) -> Result<OpReport, OpError> {
        let first_step = self.script.steps.is_empty();
        if first_step {
            self.forward_script(Entry::BeginStep { title: FIRST_STEP_TITLE.into() });
        }
        let step = self.script.steps.len() - 1;
        let mut next = self.model.clone();
        match self.apply_to(&mut next, &op, step, self.script.solver) {
            Ok(report) => {
                let before = std::mem::replace(&mut self.model, next);
                if let Some(p) = self.pending.as_mut()
                    && p.base.is_none()
                {
                    p.base = Some(before);
                }
                self.forward_script(Entry::Op { step, op });
                Ok(report)
            }
            Err(e) => {
                if first_step && let Some(p) = self.pending.as_mut() {
                    p.entries.pop();
                    self.script.steps.pop();
                }
                Err(e)
            }
        }
    }

    /// Applies an op to `model` as the document would in step `step` under `solver`.
    fn apply_to(
        &self,
        model: &mut Model,
        op: &Op,
        step: usize,
        solver: Option<SolverMode>,
    ) -> Result<OpReport, OpError> {
        let thickness = self.thickness();
        let params = SolverParams { contact_thickness: Some(thickness), ..self.params };
        let cx = OpContext { mode: solver.unwrap_or_default(), params: &params, step, thickness };
        let report = model.apply(op, cx)?;
        if cfg!(debug_assertions) {
            model.mesh.validate()?;
        }
        Ok(report)
    }

    /// The model after the first `end` entries of the log: the nearest checkpoint, and the ops after it.
    fn replay_to(&self, end: usize) -> Result<Model, OpError> {
        let cp = self.history.checkpoint_before(end);
        let mut model = cp.model.clone();
        let mut solver = cp.solver;
        for e in &self.history.entries()[cp.entry..end] {
            match e {
                Entry::Op { step, op } => {
                    self.apply_to(&mut model, op, *step, solver)?;
                }
                Entry::SetSolver { new, .. } => solver = Some(*new),
                _ => {}
            }
        }
        Ok(model)
    }

    /// Records an entry in the pending set and makes it in the script.
    fn forward_script(&mut self, entry: Entry) {
        self.forward_script_only(&entry);
        if let Some(p) = self.pending.as_mut() {
            p.entries.push(entry);
        }
    }

    /// Makes an entry's change in the script.
    fn forward_script_only(&mut self, entry: &Entry) {
        let steps = &mut self.script.steps;
        match entry {
            Entry::BeginStep { title } => steps.push(ScriptStep::new(title.clone(), Vec::new())),
            Entry::AddNote { index, note } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.notes.push(note.clone());
                }
                // Notes need script version 2; a version 1 script without notes keeps its bytes.
                self.script.version = self.script.version.max(NOTES_VERSION);
            }
            Entry::SetStepView { index, new, .. } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.view = *new;
                }
                self.script.version = self.script.version.max(NOTES_VERSION);
            }
            Entry::RenameStep { index, new, .. } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.title.clone_from(new);
                }
            }
            Entry::SetSolver { new, .. } => self.script.solver = Some(*new),
            Entry::Op { step, op } => {
                if let Some(s) = steps.get_mut(*step) {
                    s.ops.push(op.clone());
                }
                // A named fold needs script version 2 (DESIGN.md section 3b); version 1 stays version 1.
                self.script.version = self.script.version.max(op.version());
            }
        }
    }

    /// Takes an entry's change back out of the script.
    fn backward_script(&mut self, entry: &Entry) {
        let steps = &mut self.script.steps;
        match entry {
            Entry::BeginStep { .. } => {
                steps.pop();
            }
            Entry::RenameStep { index, old, .. } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.title.clone_from(old);
                }
            }
            Entry::SetSolver { old, .. } => self.script.solver = *old,
            Entry::AddNote { index, .. } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.notes.pop();
                }
            }
            Entry::SetStepView { index, old, .. } => {
                if let Some(s) = steps.get_mut(*index) {
                    s.view = *old;
                }
            }
            Entry::Op { step, .. } => {
                if let Some(s) = steps.get_mut(*step) {
                    s.ops.pop();
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Layers, PaperSpec};

    fn crease(from: [f64; 2], to: [f64; 2]) -> Op {
        Op::crease(from, to, Layers::All)
    }

    fn fold(at: [f64; 2], angle: f64) -> Op {
        Op::Fold { at, angle, axis: None, layers: Layers::All, unfold: false }
    }

    fn sheet() -> Document {
        Document::new(PaperSpec::default()).expect("square")
    }

    /// What must come back exactly: the script and where every vertex is.
    fn state(doc: &Document) -> (String, Vec<glam::DVec3>) {
        (doc.script().to_json(), doc.model().mesh.world_positions())
    }

    #[test]
    fn a_transaction_is_one_undo_entry_and_abort_leaves_nothing() {
        let mut doc = sheet();
        let blank = state(&doc);
        doc.begin();
        doc.begin_step("Valley fold");
        doc.apply(crease([0.0, 0.5], [1.0, 0.5])).expect("crease");
        doc.apply(fold([0.5, 0.9], 180.0)).expect("fold");
        assert!(doc.commit());
        let folded = state(&doc);
        assert_eq!(doc.history_stats().groups, 1);
        assert!(doc.undo());
        assert_eq!(state(&doc), blank, "one undo takes the whole gesture back");
        assert!(doc.redo().expect("redo"));
        assert_eq!(state(&doc), folded);

        doc.begin();
        doc.rename_step(0, "Fold in half");
        doc.apply(crease([0.5, 0.0], [0.5, 1.0])).expect("crease");
        doc.abort();
        assert_eq!(state(&doc), folded, "abort takes the ops and the title back");
        assert!(!doc.commit(), "no transaction is open");
        assert_eq!(doc.history_stats().groups, 1);
    }

    #[test]
    fn update_replaces_the_pending_changes_and_a_failed_update_keeps_them() {
        let mut doc = sheet();
        let blank = state(&doc);
        doc.update(&[Change::BeginStep("Crease".into()), Change::Op(crease([0.0, 0.3], [1.0, 0.3]))]).expect("first");
        doc.update(&[Change::BeginStep("Crease".into()), Change::Op(crease([0.0, 0.6], [1.0, 0.6]))]).expect("second");
        assert_eq!(doc.steps().len(), 1);
        assert_eq!(doc.steps()[0].ops, [crease([0.0, 0.6], [1.0, 0.6])], "only the latest preview is pending");
        let pending = state(&doc);
        assert!(doc.update(&[Change::Op(fold([5.0, 5.0], 90.0))]).is_err(), "nothing under (5, 5)");
        assert_eq!(state(&doc), pending, "a failed update leaves the pending changes as they were");
        assert!(doc.commit());
        assert!(doc.undo());
        assert_eq!(state(&doc), blank);
        assert!(!doc.undo());
    }

    #[test]
    fn titles_and_the_solver_are_entries_of_the_one_history() {
        let mut doc = sheet();
        doc.begin_step("Crease");
        doc.apply(crease([0.0, 0.5], [1.0, 0.5])).expect("crease");
        assert_eq!(doc.history_stats().groups, 1, "a step begun alone joins its first op");
        doc.rename_step(0, "Half");
        doc.set_solver(SolverMode::Furuta2006);
        assert_eq!(doc.history_stats().groups, 3);
        assert_eq!(doc.script().solver, Some(SolverMode::Furuta2006));
        assert!(doc.undo());
        assert_eq!(doc.script().solver, None, "the solver choice is undone");
        assert!(doc.undo());
        assert_eq!(doc.steps()[0].title, "Crease", "the title is undone");
        assert!(doc.redo().expect("redo"));
        assert!(doc.redo().expect("redo"));
        assert_eq!((doc.steps()[0].title.as_str(), doc.solver()), ("Half", SolverMode::Furuta2006));
        doc.rename_step(7, "Nowhere");
        assert_eq!(doc.history_stats().groups, 3, "a step that is not there is not renamed");
    }

    #[test]
    fn a_failed_op_changes_nothing_and_keeps_the_redo_list() {
        let mut doc = sheet();
        doc.apply(crease([0.0, 0.5], [1.0, 0.5])).expect("crease");
        assert!(doc.undo());
        let before = state(&doc);
        assert!(doc.apply(fold([5.0, 5.0], 90.0)).is_err());
        assert_eq!(state(&doc), before, "no empty step is left behind");
        assert!(doc.can_redo());
    }

    #[test]
    fn undo_redo_and_past_steps_replay_from_checkpoints_to_the_same_models() {
        let mut doc = sheet();
        let mut states = vec![state(&doc)];
        let n = 3 * CHECKPOINT_OPS + 5;
        for i in 0..n {
            let t = (i + 1) as f64 / (n + 1) as f64;
            doc.begin_step(&format!("step {}", i + 1));
            let op = if i % 2 == 0 { crease([t, -0.1], [t, 1.1]) } else { crease([-0.1, t], [1.1, t]) };
            doc.apply(op).expect("crease");
            states.push(state(&doc));
        }
        let stats = doc.history_stats();
        assert_eq!(stats.checkpoints, 1 + n / CHECKPOINT_OPS, "{stats:?}");
        for (i, s) in states.iter().enumerate().skip(1) {
            assert_eq!(doc.model_after_step(i - 1).mesh.world_positions(), s.1, "step {i}");
            let edges = doc.model_after_step(i - 1).mesh.edge_count();
            let replayed = Document::from_script(&Script::parse(&s.0).expect("parses")).expect("replays");
            assert_eq!(edges, replayed.model().mesh.edge_count(), "step {i}");
        }
        for s in states.iter().rev().skip(1) {
            assert!(doc.undo());
            assert_eq!(&state(&doc), s);
        }
        assert!(!doc.undo());
        for s in states.iter().skip(1) {
            assert!(doc.redo().expect("redo"));
            assert_eq!(&state(&doc), s);
        }
        // Back a few steps and on with something new: the redo list and the checkpoints past it go.
        for _ in 0..20 {
            assert!(doc.undo());
        }
        doc.apply(fold([0.95, 0.5], 90.0)).expect("fold");
        assert!(!doc.can_redo());
        assert!(doc.history_stats().checkpoints <= 1 + (n - 20 + 1) / CHECKPOINT_OPS);
        assert!(doc.undo());
        assert_eq!(state(&doc), states[n - 20]);
    }

    #[test]
    fn undo_and_redo_in_any_order_come_back_to_the_same_states() {
        let mut doc = sheet();
        let mut states = vec![state(&doc)];
        for (i, op) in [crease([0.0, 0.5], [1.0, 0.5]), fold([0.5, 0.9], 90.0), crease([0.5, 0.0], [0.5, 0.4])]
            .into_iter()
            .enumerate()
        {
            doc.apply(op).expect("applies");
            states.push(state(&doc));
            doc.rename_step(0, &format!("title {i}"));
            states.push(state(&doc));
        }
        let mut at = states.len() - 1;
        for go_back in [true, true, false, true, true, true, false, false, true, false, false, false] {
            if go_back {
                assert!(doc.undo());
                at -= 1;
            } else {
                assert!(doc.redo().expect("redo"));
                at += 1;
            }
            assert_eq!(state(&doc), states[at], "at {at}");
        }
    }

    #[test]
    fn a_version_1_script_replays_and_saves_to_the_same_bytes() {
        let text = r#"{ "format": "kamiori-script", "version": 1, "paper": { "shape": "square" },
            "solver": "furuta2006", "thickness": 0.002,
            "steps": [ { "title": "Crease", "ops": [ { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] } ] },
                       { "title": "Nothing yet", "ops": [] },
                       { "title": "Fold", "ops": [ { "op": "fold", "at": [0.5, 0.9], "angle": 90 } ] } ] }"#;
        let script = Script::parse(text).expect("parses");
        let doc = Document::from_script(&script).expect("replays");
        assert_eq!(doc.script().to_json(), script.to_json());
        assert_eq!(doc.steps().len(), 3);
    }

    #[test]
    fn notes_are_undo_entries_make_version_2_and_round_trip_through_the_script() {
        let mut doc = sheet();
        doc.begin_step("Fold in half");
        doc.apply(crease([0.0, 0.5], [1.0, 0.5])).expect("creases");
        assert_eq!(doc.script().version, 1);
        assert!(!doc.script().to_json().contains("notes"));
        let ink = Note::Ink { ink: vec![[0.1, 0.2, 0.004], [0.3, 0.25, 0.006]] };
        let text = Note::Text { text: "Crease firmly".into(), at: [0.5, 0.6] };
        doc.add_note(0, ink.clone());
        doc.add_note(0, text.clone());
        doc.add_note(9, text.clone());
        doc.set_step_view(0, Some(StepView::Bottom));
        assert_eq!(doc.script().version, 2);
        assert_eq!(doc.steps()[0].notes, vec![ink.clone(), text.clone()]);
        let json = doc.script().to_json();
        assert!(json.contains(r#""text": "Crease firmly""#) && json.contains(r#""view": "bottom""#), "{json}");
        let reread = Document::from_script(&Script::parse(&json).expect("parses")).expect("replays");
        assert_eq!(reread.script().to_json(), json);
        // One undo entry per note: the view, then the text, then the ink go back.
        assert!(doc.undo());
        assert_eq!(doc.steps()[0].view, None);
        assert!(doc.undo());
        assert_eq!(doc.steps()[0].notes, vec![ink.clone()]);
        assert!(doc.undo());
        assert!(doc.steps()[0].notes.is_empty());
        doc.redo().expect("redoes");
        assert_eq!(doc.steps()[0].notes, vec![ink]);
    }

    #[test]
    fn bad_notes_and_views_are_refused_with_the_step_named() {
        let with = |version: u64, step: &str| {
            let text = format!(
                r#"{{ "format": "kamiori-script", "version": {version}, "paper": {{}}, "steps": [ {{ "title": "A", "ops": [] }}, {step} ] }}"#
            );
            Script::parse(&text).map(|_| ()).map_err(|e| e.to_string())
        };
        assert!(
            with(
                2,
                r#"{ "ops": [], "notes": [ { "ink": [[0, 0, 0.01]] }, { "text": "x", "at": [0, 1] } ], "view": "iso" }"#
            )
            .is_ok()
        );
        let refused = [
            (1, r#"{ "ops": [], "notes": [ { "text": "x", "at": [0, 1] } ] }"#, "need \"version\": 2"),
            (2, r#"{ "ops": [], "notes": [ { "ink": [] } ] }"#, "at least one point"),
            (2, r#"{ "ops": [], "notes": [ { "ink": [[0, 0, 0]] } ] }"#, "width above 0"),
            (2, r#"{ "ops": [], "notes": [ { "text": "x" } ] }"#, "`text` and `at`"),
            (2, r#"{ "ops": [], "notes": {} }"#, "must be an array"),
            (2, r#"{ "ops": [], "view": "left" }"#, "`view` is"),
        ];
        for (version, step, message) in refused {
            let e = with(version, step).expect_err(step);
            assert!(e.starts_with("step 2") && e.contains(message), "{step}: {e}");
        }
    }
}
