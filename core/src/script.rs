//! Fold scripts: the recorded history as JSON (DESIGN.md section 3), read with errors that name step and op.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use thiserror::Error;

use crate::limits::{self, MAX_SCRIPT_OPS, TooLarge};
use crate::model::OpError;
use crate::op::Op;
use crate::paper::{PaperError, PaperSpec};
use crate::solver::SolverMode;

/// Why a fold script could not be read or replayed.
#[derive(Debug, Error)]
pub enum ScriptError {
    #[error("not JSON: {0}")]
    Json(String),
    #[error("`format` must be \"kamiori-script\"")]
    Format,
    #[error("version {0} is not supported (this build reads versions 1 and 2)")]
    Version(u64),
    #[error("{0}")]
    Field(String),
    #[error("paper: {0}")]
    Paper(#[from] PaperError),
    #[error("step {step} op {op}: {message}")]
    BadOp { step: usize, op: usize, message: String },
    #[error("step {step} op {op} ({name}): {source}")]
    Failed { step: usize, op: usize, name: &'static str, source: OpError },
    #[error(transparent)]
    TooLarge(#[from] TooLarge),
}

/// The `format` every fold script carries.
pub const SCRIPT_FORMAT: &str = "kamiori-script";
/// The newest script version this build reads and writes (version 2 adds the named folds of DESIGN.md
/// section 3b). A script keeps the version it was read with; a document moves to version 2 when a named fold is
/// added to it.
pub const SCRIPT_VERSION: u64 = 2;

/// A whole fold script.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Script {
    pub format: String,
    pub version: u64,
    pub paper: PaperSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<SolverMode>,
    /// Paper thickness in sheet units (DESIGN.md section 2); layers keep it apart once contact lands.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    pub steps: Vec<ScriptStep>,
}

/// One step: a title, the ops it made, and (version 2) the notes written on it and the side it is seen from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScriptStep {
    pub title: String,
    pub ops: Vec<Op>,
    /// Pen ink and text notes on the step (version 2); left out of the JSON when there are none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<Note>,
    /// The side the step is seen from in diagrams and animations (version 2); left out when not set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view: Option<StepView>,
}

impl ScriptStep {
    /// A step with a title and ops, no notes and no view of its own.
    pub fn new(title: impl Into<String>, ops: Vec<Op>) -> Self {
        Self { title: title.into(), ops, notes: Vec::new(), view: None }
    }
}

/// A note written on a step, in world (x, y) of the top view (the fold script's coordinates).
///
/// JSON: `{"ink": [[x, y, width], ...]}` (a pen stroke, `width` in sheet units, from the pen's pressure) or
/// `{"text": "...", "at": [x, y]}` (a text note; `at` is its baseline start).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Note {
    Ink { ink: Vec<[f64; 3]> },
    Text { text: String, at: [f64; 2] },
}

impl Note {
    /// The JSON keys a note may have: one set per kind.
    const INK_KEYS: [&str; 1] = ["ink"];
    const TEXT_KEYS: [&str; 2] = ["text", "at"];

    /// Reads a note, checking its keys and numbers (finite points, widths above zero, at least one point).
    pub fn from_value(value: &Value) -> Result<Self, String> {
        let obj =
            value.as_object().ok_or("a note is an object: {\"ink\": [...]} or {\"text\": ..., \"at\": [x, y]}")?;
        let keys: Vec<&str> = obj.keys().map(String::as_str).collect();
        let is = |kind: &[&str]| keys.iter().all(|k| kind.contains(k)) && keys.len() == kind.len();
        if !is(&Self::INK_KEYS) && !is(&Self::TEXT_KEYS) {
            return Err(format!("a note has `ink`, or `text` and `at` (found {})", keys.join(", ")));
        }
        let note = Note::deserialize(value).map_err(|e| format!("note: {e}"))?;
        match &note {
            Note::Ink { ink } => {
                if ink.is_empty() {
                    return Err("an ink note needs at least one point".into());
                }
                if ink.iter().any(|p| !p.iter().all(|x| x.is_finite()) || p[2] <= 0.0) {
                    return Err("ink points are [x, y, width] with finite numbers and a width above 0".into());
                }
            }
            Note::Text { at, .. } => {
                if !at.iter().all(|x| x.is_finite()) {
                    return Err("a text note's `at` must be two finite numbers".into());
                }
            }
        }
        Ok(note)
    }
}

/// The side a step is seen from (JSON `"top"`, `"bottom"`, `"iso"`): diagrams draw top or bottom (an iso step
/// is drawn from the top, flat), animations turn the camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StepView {
    Top,
    Bottom,
    Iso,
}

impl StepView {
    /// The view's name in scripts and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Top => "top",
            Self::Bottom => "bottom",
            Self::Iso => "iso",
        }
    }
}

/// The script version that brings notes and step views.
pub const NOTES_VERSION: u64 = 2;

const STEP_KEYS: [&str; 4] = ["title", "ops", "notes", "view"];
const TOP_LEVEL_KEYS: [&str; 6] = ["format", "version", "paper", "solver", "thickness", "steps"];

impl Script {
    /// An empty script for a sheet.
    pub fn new(paper: PaperSpec) -> Self {
        Self { format: SCRIPT_FORMAT.into(), version: 1, paper, solver: None, thickness: None, steps: Vec::new() }
    }

    /// Reads a script from JSON text. Step and op numbers in errors count from 1.
    pub fn parse(text: &str) -> Result<Self, ScriptError> {
        let value: Value = serde_json::from_str(text).map_err(|e| ScriptError::Json(e.to_string()))?;
        Self::from_value(&value)
    }

    /// Reads a script from parsed JSON.
    pub fn from_value(value: &Value) -> Result<Self, ScriptError> {
        let obj = value.as_object().ok_or_else(|| ScriptError::Field("a fold script is a JSON object".into()))?;
        if obj.get("format").and_then(Value::as_str) != Some(SCRIPT_FORMAT) {
            return Err(ScriptError::Format);
        }
        let version = match obj.get("version").and_then(Value::as_u64) {
            Some(v @ 1..=SCRIPT_VERSION) => v,
            Some(v) => return Err(ScriptError::Version(v)),
            None => {
                return Err(ScriptError::Field("`version` must be a whole number".into()));
            }
        };
        if let Some(key) = obj.keys().find(|k| !TOP_LEVEL_KEYS.contains(&k.as_str())) {
            return Err(ScriptError::Field(format!("unknown key `{key}`")));
        }
        let paper = match obj.get("paper") {
            None => PaperSpec::default(),
            Some(p) => PaperSpec::deserialize(p).map_err(|e| ScriptError::Field(format!("paper: {e}")))?,
        };
        paper.outline()?;
        let solver = match obj.get("solver") {
            None => None,
            Some(s) => Some(SolverMode::deserialize(s).map_err(|e| ScriptError::Field(format!("solver: {e}")))?),
        };
        let thickness = match obj.get("thickness") {
            None => None,
            Some(t) => match t.as_f64() {
                Some(t) if t.is_finite() && t > 0.0 => Some(t),
                _ => {
                    return Err(ScriptError::Field("`thickness` must be a positive number".into()));
                }
            },
        };
        let steps = obj.get("steps").ok_or_else(|| ScriptError::Field("missing `steps`".into()))?;
        let steps = steps.as_array().ok_or_else(|| ScriptError::Field("`steps` must be an array".into()))?;
        limits::check("script steps", steps.len(), MAX_SCRIPT_OPS)?;
        let ops = steps.iter().filter_map(|s| s.get("ops").and_then(Value::as_array)).map(Vec::len).sum();
        limits::check("script ops", ops, MAX_SCRIPT_OPS)?;
        let steps: Vec<ScriptStep> =
            steps.iter().enumerate().map(|(i, s)| parse_step(i + 1, s)).collect::<Result<_, _>>()?;
        for (s, step) in steps.iter().enumerate() {
            if let Some((o, op)) = step.ops.iter().enumerate().find(|(_, op)| op.version() > version) {
                return Err(ScriptError::BadOp {
                    step: s + 1,
                    op: o + 1,
                    message: format!(
                        "`{}` needs \"version\": {} (this script says {version})",
                        op.name(),
                        op.version()
                    ),
                });
            }
            if version < NOTES_VERSION && (!step.notes.is_empty() || step.view.is_some()) {
                return Err(ScriptError::BadOp {
                    step: s + 1,
                    op: 0,
                    message: format!(
                        "`notes` and `view` need \"version\": {NOTES_VERSION} (this script says {version})"
                    ),
                });
            }
        }
        Ok(Self { format: SCRIPT_FORMAT.into(), version, paper, solver, thickness, steps })
    }

    /// The script as pretty JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

fn parse_step(number: usize, value: &Value) -> Result<ScriptStep, ScriptError> {
    let bad = |op: usize, message: String| ScriptError::BadOp { step: number, op, message };
    let obj = value.as_object().ok_or_else(|| bad(0, "a step is an object with `title` and `ops`".into()))?;
    if let Some(key) = obj.keys().find(|k| !STEP_KEYS.contains(&k.as_str())) {
        return Err(bad(0, format!("unknown key `{key}` in the step")));
    }
    let title = match obj.get("title") {
        None => format!("Step {number}"),
        Some(Value::String(t)) => t.clone(),
        Some(_) => return Err(bad(0, "`title` must be a string".into())),
    };
    let ops = obj.get("ops").and_then(Value::as_array).ok_or_else(|| bad(0, "missing `ops` array".into()))?;
    let ops = ops
        .iter()
        .enumerate()
        .map(|(i, op)| Op::deserialize(op).map_err(|e| bad(i + 1, describe_op_error(op, e))))
        .collect::<Result<_, _>>()?;
    let notes = match obj.get("notes") {
        None => Vec::new(),
        Some(Value::Array(notes)) => notes
            .iter()
            .enumerate()
            .map(|(i, n)| Note::from_value(n).map_err(|m| bad(0, format!("note {}: {m}", i + 1))))
            .collect::<Result<_, _>>()?,
        Some(_) => return Err(bad(0, "`notes` must be an array".into())),
    };
    let view = match obj.get("view") {
        None => None,
        Some(v) => {
            Some(StepView::deserialize(v).map_err(|_| bad(0, "`view` is \"top\", \"bottom\" or \"iso\"".into()))?)
        }
    };
    Ok(ScriptStep { title, ops, notes, view })
}

/// Serde's message for a bad op, led by the op's name when it has one.
fn describe_op_error(op: &Value, error: serde_json::Error) -> String {
    match op.get("op").and_then(Value::as_str) {
        Some(name) => format!("`{name}`: {error}"),
        None => format!("{error}"),
    }
}
