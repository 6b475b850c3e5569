//! Operations: the only way to change a document, and the words of fold scripts (DESIGN.md section 3).

use serde::{Deserialize, Serialize};

use crate::crease::Layers;
use crate::named::{FlapLayers, ReverseKind, SinkKind};

/// One operation of a fold script. Points are world (x, y) in the default top view; angles in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case", deny_unknown_fields)]
pub enum Op {
    /// The plane through the stroke (containing the view direction) cuts the faces under it. With `axiom` (version
    /// 2) the stroke is instead the line Huzita–Justin axiom 1–7 gives for `points` and `lines` (solution number
    /// `solution`, default 0, in `geometry::axioms`' order), across the whole paper.
    Crease {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<[f64; 2]>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        to: Option<[f64; 2]>,
        #[serde(default = "layers_all", skip_serializing_if = "is_all")]
        layers: Layers,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        axiom: Option<u64>,
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        points: Vec<[f64; 2]>,
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        lines: Vec<[[f64; 2]; 2]>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        solution: Option<usize>,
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
    // ---- Version 2: named folds on a flat model (DESIGN.md section 3b) ----
    /// Crease along the line and fold the flap on `at`'s side over it, toward the viewer.
    Valley {
        from: [f64; 2],
        to: [f64; 2],
        at: [f64; 2],
        #[serde(default, skip_serializing_if = "is_flap")]
        layers: FlapLayers,
    },
    /// As `valley`, behind.
    Mountain {
        from: [f64; 2],
        to: [f64; 2],
        at: [f64; 2],
        #[serde(default, skip_serializing_if = "is_flap")]
        layers: FlapLayers,
    },
    /// Reverse fold: the flap's part on `at`'s side turns back over the line, inside or outside its own layers.
    Reverse {
        from: [f64; 2],
        to: [f64; 2],
        at: [f64; 2],
        #[serde(default)]
        kind: ReverseKind,
    },
    /// Squash the pocket under `at`: its spine from `from` lands on the ray from `from` through `to`.
    Squash { at: [f64; 2], from: [f64; 2], to: [f64; 2] },
    /// Petal fold: the flap's corner nearest `at` swings up over the line `from`-`to`, its sides folding in.
    Petal { at: [f64; 2], from: [f64; 2], to: [f64; 2] },
    /// Sink the point on `at`'s side of the line into the model.
    Sink {
        from: [f64; 2],
        to: [f64; 2],
        at: [f64; 2],
        #[serde(default)]
        kind: SinkKind,
    },
    /// Rabbit ear: the triangular flap under `at` folds its two sides at `corner` together along their bisectors;
    /// the new point lies flat toward `toward`.
    RabbitEar { at: [f64; 2], corner: [f64; 2], toward: [f64; 2] },
    /// Crimp: two reverse folds `width` apart (the line, and its parallel toward `at`).
    Crimp {
        from: [f64; 2],
        to: [f64; 2],
        at: [f64; 2],
        width: f64,
        #[serde(default)]
        kind: ReverseKind,
    },
    /// Pleat: valley on the line, mountain on its parallel `width` toward `at` (a zig-zag).
    Pleat { from: [f64; 2], to: [f64; 2], at: [f64; 2], width: f64 },
    /// Every crease with a planned assignment folds together toward it: `percent` of the way (100: flat with
    /// its layers solved, in flat state `state`, numbered from 0).
    Collapse {
        #[serde(default = "full_percent")]
        percent: f64,
        #[serde(default, skip_serializing_if = "is_zero")]
        state: usize,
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
    /// A crease along the stroke `from`-`to` (version 1).
    pub fn crease(from: [f64; 2], to: [f64; 2], layers: Layers) -> Op {
        Op::Crease {
            from: Some(from),
            to: Some(to),
            layers,
            axiom: None,
            points: Vec::new(),
            lines: Vec::new(),
            solution: None,
        }
    }

    /// A crease on solution `solution` of Huzita–Justin axiom `axiom` for these points and lines (version 2).
    pub fn axiom_crease(
        axiom: u64,
        points: Vec<[f64; 2]>,
        lines: Vec<[[f64; 2]; 2]>,
        solution: usize,
        layers: Layers,
    ) -> Op {
        let solution = (solution > 0).then_some(solution);
        Op::Crease { from: None, to: None, layers, axiom: Some(axiom), points, lines, solution }
    }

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
            Op::Valley { .. } => "valley",
            Op::Mountain { .. } => "mountain",
            Op::Reverse { .. } => "reverse",
            Op::Squash { .. } => "squash",
            Op::Petal { .. } => "petal",
            Op::Sink { .. } => "sink",
            Op::RabbitEar { .. } => "rabbit_ear",
            Op::Crimp { .. } => "crimp",
            Op::Pleat { .. } => "pleat",
            Op::Collapse { .. } => "collapse",
        }
    }

    /// The first fold-script version that has this op.
    pub fn version(&self) -> u64 {
        match self {
            Op::Crease { axiom: Some(_), .. } => 2,
            Op::Crease { .. }
            | Op::Fold { .. }
            | Op::TurnOver { .. }
            | Op::RotateModel { .. }
            | Op::Pin { .. }
            | Op::Unpin { .. }
            | Op::UnpinAll
            | Op::Drag { .. }
            | Op::Settle { .. } => 1,
            _ => 2,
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
fn is_flap(l: &FlapLayers) -> bool {
    *l == FlapLayers::FLAP
}
fn full_percent() -> f64 {
    100.0
}
fn is_zero(n: &usize) -> bool {
    *n == 0
}
fn is_false(b: &bool) -> bool {
    !*b
}
