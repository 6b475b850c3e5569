//! The document's history as one log: every change (an op, a step begun or renamed, the solver chosen) is an
//! [`Entry`], entries are grouped into undo entries (one gesture = one group), and the model is kept only as a
//! checkpoint every [`CHECKPOINT_OPS`] ops, replayed from for undo, redo and past steps. The log holds what the
//! fold script holds (nothing twice); checkpoints cost one model per [`CHECKPOINT_OPS`] ops.

use crate::script::{Note, StepView};
use crate::{Model, Op, SolverMode};

/// A checkpoint of the model is kept after a group that brings this many ops since the last one: undo, redo
/// and viewing a step replay at most about this many ops (plus the ops of one group).
pub const CHECKPOINT_OPS: usize = 16;

/// One change, as a caller asks for it (see [`super::Document::update`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Change {
    /// An op, applied to the last step (starting "Step 1" when there is none).
    Op(Op),
    /// A new step; the ops that follow belong to it.
    BeginStep(String),
    /// Step `index` (from 0) gets a new title.
    RenameStep { index: usize, title: String },
    /// The solver for the ops that follow (recorded in the script).
    SetSolver(SolverMode),
    /// A note (pen ink or text) added to step `index` (from 0).
    AddNote { index: usize, note: Note },
    /// Step `index` (from 0) is seen from `view` (none: the default).
    SetStepView { index: usize, view: Option<StepView> },
}

/// One change as the log keeps it: with what undoing it needs.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Entry {
    BeginStep {
        title: String,
    },
    RenameStep {
        index: usize,
        old: String,
        new: String,
    },
    SetSolver {
        old: Option<SolverMode>,
        new: SolverMode,
    },
    AddNote {
        index: usize,
        note: Note,
    },
    SetStepView {
        index: usize,
        old: Option<StepView>,
        new: Option<StepView>,
    },
    /// An op, in step `step` (from 0).
    Op {
        step: usize,
        op: Op,
    },
}

impl Entry {
    pub(super) fn change(&self) -> Change {
        match self {
            Entry::BeginStep { title } => Change::BeginStep(title.clone()),
            Entry::RenameStep { index, new, .. } => Change::RenameStep { index: *index, title: new.clone() },
            Entry::SetSolver { new, .. } => Change::SetSolver(*new),
            Entry::Op { op, .. } => Change::Op(op.clone()),
            Entry::AddNote { index, note } => Change::AddNote { index: *index, note: note.clone() },
            Entry::SetStepView { index, new, .. } => Change::SetStepView { index: *index, view: *new },
        }
    }

    pub(super) fn is_op(&self) -> bool {
        matches!(self, Entry::Op { .. })
    }
}

/// The model after the first `entry` entries of the log, and the solver then.
#[derive(Clone, Debug)]
pub(super) struct Checkpoint {
    pub entry: usize,
    pub model: Model,
    pub solver: Option<SolverMode>,
}

/// The log, its groups, how many groups are applied (the rest can be redone), and the checkpoints.
#[derive(Clone, Debug)]
pub(super) struct History {
    entries: Vec<Entry>,
    /// Where each group ends in `entries` (exclusive), in order.
    group_ends: Vec<usize>,
    /// Groups applied; those after can be redone.
    applied: usize,
    /// Undo stops after this many groups (see [`super::Document::mark_undo_floor`]).
    floor: usize,
    /// By `entry`, ascending; the first is the start (entry 0).
    checkpoints: Vec<Checkpoint>,
}

/// What the history holds, for the bench and the README.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HistoryStats {
    /// Changes in the log (redoable ones included).
    pub entries: usize,
    /// Undo entries (gestures).
    pub groups: usize,
    pub checkpoints: usize,
    /// The checkpoints' models, estimated from their element counts (see [`model_bytes`]).
    pub checkpoint_bytes: usize,
    /// The current model, estimated likewise (what one snapshot costs).
    pub model_bytes: usize,
}

impl History {
    /// An empty history starting from `model` with the solver `solver`.
    pub fn new(model: Model, solver: Option<SolverMode>) -> Self {
        Self {
            entries: Vec::new(),
            group_ends: Vec::new(),
            applied: 0,
            floor: 0,
            checkpoints: vec![Checkpoint { entry: 0, model, solver }],
        }
    }

    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// Entries applied now.
    pub fn applied_end(&self) -> usize {
        self.applied.checked_sub(1).map_or(0, |g| self.group_ends[g])
    }

    /// The entry range of group `g`.
    fn range(&self, g: usize) -> (usize, usize) {
        let start = g.checked_sub(1).map_or(0, |p| self.group_ends[p]);
        (start, self.group_ends[g])
    }

    /// The last applied group's entry range.
    pub fn last_applied(&self) -> Option<(usize, usize)> {
        self.can_undo().then(|| self.range(self.applied - 1))
    }

    /// The next redoable group's entry range.
    pub fn next_redo(&self) -> Option<(usize, usize)> {
        (self.applied < self.group_ends.len()).then(|| self.range(self.applied))
    }

    pub fn can_undo(&self) -> bool {
        self.applied > self.floor
    }

    /// Undo stops at the groups applied now.
    pub fn mark_floor(&mut self) {
        self.floor = self.applied;
    }

    pub fn can_redo(&self) -> bool {
        self.applied < self.group_ends.len()
    }

    pub fn undone(&mut self) {
        self.applied = self.applied.saturating_sub(1);
    }

    pub fn redone(&mut self) {
        self.applied = (self.applied + 1).min(self.group_ends.len());
    }

    /// The checkpoint to replay from for the state after `entry` entries.
    pub fn checkpoint_before(&self, entry: usize) -> &Checkpoint {
        let i = self.checkpoints.partition_point(|c| c.entry <= entry);
        &self.checkpoints[i.saturating_sub(1)]
    }

    /// Appends a group after the applied ones (what could be redone is dropped), with `model` and `solver` the
    /// state after it; keeps a checkpoint when enough ops have gone by since the last one.
    pub fn push(&mut self, group: Vec<Entry>, model: &Model, solver: Option<SolverMode>) {
        let end = self.applied_end();
        self.entries.truncate(end);
        self.group_ends.truncate(self.applied);
        self.checkpoints.retain(|c| c.entry <= end);
        self.entries.extend(group);
        let new_end = self.entries.len();
        self.group_ends.push(new_end);
        self.applied += 1;
        let since = self.checkpoint_before(new_end).entry;
        let ops = self.entries[since..new_end].iter().filter(|e| e.is_op()).count();
        if ops >= CHECKPOINT_OPS {
            self.checkpoints.push(Checkpoint { entry: new_end, model: model.clone(), solver });
        }
    }

    pub fn stats(&self, model: &Model) -> HistoryStats {
        HistoryStats {
            model_bytes: model_bytes(model),
            entries: self.entries.len(),
            groups: self.group_ends.len(),
            checkpoints: self.checkpoints.len(),
            checkpoint_bytes: self.checkpoints.iter().map(|c| model_bytes(&c.model)).sum(),
        }
    }
}

/// About how many bytes a model takes: its elements' sizes (a face's vertex list, the edge lookup's entries
/// included), not the allocator's spare capacity.
pub fn model_bytes(model: &Model) -> usize {
    use std::mem::size_of;
    let mesh = &model.mesh;
    let face_lists: usize = mesh.faces().map(|(_, f)| f.vertices.len() * size_of::<crate::VertexId>()).sum();
    // The edge lookup: a key of two vertex ids, an edge id, and hashbrown's control byte per entry.
    let lookup_entry = 2 * size_of::<crate::VertexId>() + size_of::<crate::EdgeId>() + 1;
    size_of::<Model>()
        + mesh.vertex_count() * size_of::<crate::Vertex>()
        + mesh.edge_count() * (size_of::<crate::Edge>() + lookup_entry)
        + mesh.face_count() * size_of::<crate::Face>()
        + face_lists
        + std::mem::size_of_val(mesh.outline())
        + model.pins.len() * size_of::<crate::Pin>()
        + model.velocities.len() * size_of::<glam::DVec3>()
}
