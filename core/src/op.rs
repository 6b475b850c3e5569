//! Operations: the only way to change a document, and the words of fold scripts (DESIGN.md section 3).

use serde::{Deserialize, Serialize};

use crate::crease::Layers;

/// One operation of a fold script. Points are world (x, y) in the default top view; angles in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case", deny_unknown_fields)]
pub enum Op {
    /// The plane through the stroke (containing the view direction) cuts the faces under it.
    Crease {
        from: [f64; 2],
        to: [f64; 2],
        #[serde(default = "layers_all", skip_serializing_if = "is_all")]
        layers: Layers,
    },
    /// Touch the topmost face under `at` and turn it about a crease by `angle` (positive toward the viewer).
    Fold {
        at: [f64; 2],
        angle: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        axis: Option<[[f64; 2]; 2]>,
        #[serde(default = "layers_top", skip_serializing_if = "is_top")]
        layers: Layers,
        #[serde(default, skip_serializing_if = "is_false")]
        unfold: bool,
    },
    /// Flip the whole model about a screen axis through its centre.
    TurnOver {
        #[serde(default)]
        axis: TurnAxis,
    },
    /// Turn the model in the view plane about its centre.
    RotateModel { degrees: f64 },
    /// Hold the paper under `at` in place.
    Pin { at: [f64; 2] },
    /// Release the pin nearest `at`.
    Unpin { at: [f64; 2] },
    /// Release every pin.
    UnpinAll,
    /// Move the material point under `at` toward the world point `to`; pins hold and the rest follows.
    Drag { at: [f64; 2], to: [f64; 3] },
    /// Run the solver until still, or for `steps` steps.
    Settle {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        steps: Option<usize>,
    },
}

/// The screen axis a turn-over flips about.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TurnAxis {
    /// Left and right swap (like turning a page).
    #[default]
    Vertical,
    /// Top and bottom swap.
    Horizontal,
}

impl Op {
    /// The op's name as scripts spell it.
    pub fn name(&self) -> &'static str {
        match self {
            Op::Crease { .. } => "crease",
            Op::Fold { .. } => "fold",
            Op::TurnOver { .. } => "turn_over",
            Op::RotateModel { .. } => "rotate_model",
            Op::Pin { .. } => "pin",
            Op::Unpin { .. } => "unpin",
            Op::UnpinAll => "unpin_all",
            Op::Drag { .. } => "drag",
            Op::Settle { .. } => "settle",
        }
    }
}

fn layers_all() -> Layers {
    Layers::All
}
fn layers_top() -> Layers {
    Layers::Top
}
fn is_all(l: &Layers) -> bool {
    *l == Layers::All
}
fn is_top(l: &Layers) -> bool {
    *l == Layers::Top
}
fn is_false(b: &bool) -> bool {
    !*b
}
