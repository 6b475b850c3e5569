//! Why a named fold was refused.

use thiserror::Error;

/// Why a named fold could not be made. The document is unchanged.
#[derive(Debug, Error, PartialEq)]
pub enum NamedFoldError {
    #[error("the model is not flat: named folds need every face lying flat in the top view")]
    NotFlat,
    #[error("the fold line has no direction (its two points coincide) or is not finite")]
    BadLine,
    #[error("`at` ({0:.4}, {1:.4}) lies on the fold line: it must pick the side that folds")]
    AtOnLine(f64, f64),
    #[error("there is no paper under `at` ({0:.4}, {1:.4})")]
    NothingUnder(f64, f64),
    #[error("the line does not cross the flap under `at`: there is nothing on the far side to fold over")]
    LineMissesFlap,
    #[error("the flap is joined to paper that stays off the fold line: folding it alone would tear the paper")]
    WouldTear,
    #[error("the fold would move pinned paper; unpin it first")]
    MovesPinned,
    #[error("`layers` must be at least 1")]
    ZeroLayers,
    #[error("{0}")]
    NotThisFold(String),
    #[error("no layer order lets the paper lie flat after this fold ({0})")]
    NoLayerOrder(String),
    #[error("`{0}` must be a positive finite number")]
    BadNumber(&'static str),
}
