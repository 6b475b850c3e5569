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

/// One step: a title and the ops it made.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScriptStep {
    pub title: String,
    pub ops: Vec<Op>,
}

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
    if let Some(key) = obj.keys().find(|k| *k != "title" && *k != "ops") {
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
    Ok(ScriptStep { title, ops })
}

/// Serde's message for a bad op, led by the op's name when it has one.
fn describe_op_error(op: &Value, error: serde_json::Error) -> String {
    match op.get("op").and_then(Value::as_str) {
        Some(name) => format!("`{name}`: {error}"),
        None => format!("{error}"),
    }
}
