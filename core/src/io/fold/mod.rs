//! FOLD files (FOLD 1.2 out, any FOLD 1.0 to 1.2 in): Kamiori's own, with the fold script under
//! [`SCRIPT_KEY`], and any other tool's crease pattern or folded form, read as a crease pattern.

mod read;
mod write;

use serde_json::Value;

pub use write::{SCRIPT_KEY, to_fold};

use super::crease_pattern::CreasePattern;
use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish};
use crate::mesh::Assignment;

/// Reads any FOLD object that [`CreasePattern::from_fold_json`] draws (a folded form is unfolded first).
pub fn import_fold(value: &Value) -> Result<Imported, ImportError> {
    let pattern = CreasePattern::from_fold_json(value).map_err(ImportError::Fold)?;
    let mut parsed = Parsed::default();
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
        parsed.lines.push(RawLine { a: line.a, b: line.b, assignment, at: Origin::Edge(i) });
    }
    if joins > 0 {
        parsed.notes.push(format!("{joins} join edge(s) (J) were left out"));
    }
    finish(parsed, YAxis::Up)
}
