//! Floor 1, below geometry: how much a file or a script may ask of the program. Every input limit is named here, and
//! [`TooLarge`] is the one-line error that names the limit a file passed. README.md ("Input limits") lists them.
//!
//! The limits are far above what real work needs (the largest crease pattern of the corpus has a few hundred
//! lines; a long fold session a few hundred ops) and low enough that what they let in opens in seconds.

use thiserror::Error;

/// The most bytes of text a document opens from (a file is refused before it is read).
pub const MAX_FILE_BYTES: usize = 32 * 1024 * 1024;
/// The most corners of a `polygon` sheet.
pub const MAX_OUTLINE_POINTS: usize = 5_000;
/// The most lines of a crease pattern (a `.cp` / `.opx` / FOLD file's lines, a script's `paper.creases`).
pub const MAX_CREASE_LINES: usize = 20_000;
/// The most vertices a FOLD file's frame may list (twice the lines: every line with ends of its own).
pub const MAX_FOLD_VERTICES: usize = 2 * MAX_CREASE_LINES;
/// The most frames (`file_frames`) of a FOLD file.
pub const MAX_FOLD_FRAMES: usize = 1_000;
/// The most pieces crease lines may be split into where they cross (lines that all cross each other make
/// pieces by the square of their count).
pub const MAX_ARRANGEMENT_PIECES: usize = 200_000;
/// The most faces a model may have after any op (each crease can split every face it crosses).
pub const MAX_FACES: usize = 100_000;
/// The most steps of a fold script, and the most ops of all its steps together.
pub const MAX_SCRIPT_OPS: usize = 100_000;
/// The most solver steps one `settle` op may ask for (five times what a settle without `steps` runs at most).
pub const MAX_SETTLE_STEPS: usize = 100_000;
/// A fold angle beyond this many degrees either way is this many: more than a full turn means a full turn
/// (a turn about a crease sweeps degree by degree, so 1e300 degrees would never end).
pub const MAX_FOLD_ANGLE_DEG: f64 = 360.0;

/// Input that asks for more than a limit of this module allows.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("too large: {count} {what} (this build takes at most {limit})")]
pub struct TooLarge {
    /// What was counted, plural (`"crease lines"`).
    pub what: &'static str,
    /// How many the input has (or asks for).
    pub count: usize,
    /// The limit it passed.
    pub limit: usize,
}

/// `Err` when `count` passes `limit`.
pub fn check(what: &'static str, count: usize, limit: usize) -> Result<(), TooLarge> {
    if count > limit { Err(TooLarge { what, count, limit }) } else { Ok(()) }
}

/// A fold angle in degrees held to [`MAX_FOLD_ANGLE_DEG`] either way (NaN stays NaN, for the caller to refuse).
pub fn clamp_fold_angle(degrees: f64) -> f64 {
    degrees.clamp(-MAX_FOLD_ANGLE_DEG, MAX_FOLD_ANGLE_DEG)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_count_at_the_limit_passes_and_one_more_is_refused_with_the_numbers() {
        assert_eq!(check("crease lines", MAX_CREASE_LINES, MAX_CREASE_LINES), Ok(()));
        let e = check("crease lines", MAX_CREASE_LINES + 1, MAX_CREASE_LINES).unwrap_err();
        assert_eq!(e.to_string(), "too large: 20001 crease lines (this build takes at most 20000)");
    }

    #[test]
    fn fold_angles_past_a_full_turn_are_a_full_turn() {
        assert_eq!(clamp_fold_angle(1e300), 360.0);
        assert_eq!(clamp_fold_angle(-1e9), -360.0);
        assert_eq!(clamp_fold_angle(-90.0), -90.0);
        assert!(clamp_fold_angle(f64::NAN).is_nan());
    }
}
