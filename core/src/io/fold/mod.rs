//! FOLD files (FOLD 1.2 out, any FOLD 1.0 to 1.2 in): Kamiori's own, with the fold script under
//! [`SCRIPT_KEY`], and any other tool's crease pattern or folded form, read as a crease pattern.

mod read;
mod write;

use serde_json::Value;

pub use write::{SCRIPT_KEY, to_fold};

use super::crease_pattern::CreasePattern;
use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish};
use crate::mesh::Assignment;

/// The fold angle of a flat fold, in degrees.
const FLAT_FOLD_DEG: f64 = 180.0;

/// Reads any FOLD object that [`CreasePattern::from_fold_json`] draws (a folded form is unfolded first).
pub fn import_fold(value: &Value) -> Result<Imported, ImportError> {
    import_fold_frame(value, None)
}

/// [`import_fold`] of one frame (0 the key frame, n `file_frames[n - 1]`, see
/// [`CreasePattern::from_fold_frame`]), or of the frame [`CreasePattern::from_fold_json`] picks.
pub fn import_fold_frame(value: &Value, frame: Option<usize>) -> Result<Imported, ImportError> {
    let pattern = match frame {
        Some(f) => CreasePattern::from_fold_frame(value, f),
        None => CreasePattern::from_fold_json(value),
    }
    .map_err(ImportError::Fold)?;
    let mut parsed = Parsed { hull_when_open: true, ..Parsed::default() };
    let mut joins = 0;
    for (i, line) in pattern.lines.iter().enumerate() {
        let assignment = match line.assignment {
            Assignment::Join => {
                joins += 1;
                continue;
            }
            Assignment::Cut => Assignment::Border,
            a => a,
        };
        let angle_deg = line
            .fold_angle_deg
            .filter(|a| matches!(assignment, Assignment::Mountain | Assignment::Valley) && a.abs() < FLAT_FOLD_DEG);
        parsed.lines.push(RawLine { a: line.a, b: line.b, assignment, at: Origin::Edge(i), angle_deg });
    }
    if joins > 0 {
        parsed.notes.push(format!("{joins} join edge(s) (J) were left out"));
    }
    Ok(Imported { folded: pattern.folded, ..finish(parsed, YAxis::Up)? })
}
