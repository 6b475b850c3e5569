//! Named folds on a flat model (DESIGN.md section 3b): valley and mountain folds of a flap, reverse folds,
//! crimps, pleats, rabbit ears, squashes, petal folds and sinks. Each one creases the layers it names along its
//! lines, moves faces to their new flat places (reflections across the lines), and finds the layer order the fold
//! leaves, keeping the order of what did not move; it is refused, leaving the mesh as it was, when the model is not
//! flat, the flap cannot be found, the line does not cross it, it would tear, or no layer order is valid.
//!
//! The pieces: [`flat_view`] reads a flat model (which side of each face is up, which face lies on which),
//! [`line`] is a fold line in the top view, [`flap`] picks and cuts the faces a fold moves, [`order`] finds the layer
//! order after a fold, and [`kinds`] composes them into each named fold.

mod error;
mod flap;
pub mod flat_view;
mod kinds;
pub mod line;
mod motion;
pub mod motion_path;
mod order;
mod petal;
mod rabbit_ear;
mod squash;

use serde::{Deserialize, Serialize};

pub use error::NamedFoldError;
pub use kinds::{NamedFold, fold_named};
pub use motion_path::fold_frames;
pub use order::{flat_input, ranks_from_pairs};

/// Which layers a valley or mountain fold moves (DESIGN.md section 3b).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum FlapLayers {
    /// `"flap"` or `"all"`.
    Named(NamedLayers),
    /// The top n layers under `at`, with everything joined to them on `at`'s side.
    Count(u32),
}

/// The named choices of [`FlapLayers`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NamedLayers {
    /// The topmost paper under `at` with every layer joined to it on `at`'s side.
    Flap,
    /// Every layer on `at`'s side of the line.
    All,
}

impl Default for FlapLayers {
    fn default() -> Self {
        FlapLayers::Named(NamedLayers::Flap)
    }
}

impl FlapLayers {
    pub const FLAP: FlapLayers = FlapLayers::Named(NamedLayers::Flap);
    pub const ALL: FlapLayers = FlapLayers::Named(NamedLayers::All);
}

/// Where a reverse fold (or a crimp) tucks the flap's tip.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReverseKind {
    /// Between the flap's own layers.
    #[default]
    Inside,
    /// Wrapped round the outside of them.
    Outside,
}

/// How a sink pushes the point in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SinkKind {
    /// The point's layers turn inside out along the line.
    #[default]
    Open,
    /// The point goes in as one block, its layers kept wrapped.
    Closed,
}
