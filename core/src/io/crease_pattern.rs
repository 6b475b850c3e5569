//! Crease patterns as plain 2D data, from a Kamiori mesh or (see [`crate::io::fold`]) from any FOLD crease pattern.
//!
//! A [`CreasePattern`] is a list of segments in sheet space (u, v; v up), each with its FOLD assignment. It is
//! what the 2D exporters draw; it knows nothing about pictures.

use glam::DVec2;
use thiserror::Error;

use crate::geometry::UnfoldError;
use crate::limits::TooLarge;
use crate::mesh::{Assignment, Mesh, pattern_folds};

/// One segment of a crease pattern, in sheet space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CreaseLine {
    pub a: DVec2,
    pub b: DVec2,
    pub assignment: Assignment,
    /// The fold angle in degrees (valley positive, ±180 flat-folded) where the source says it.
    pub fold_angle_deg: Option<f64>,
}

/// The axis-aligned box around a crease pattern, in sheet space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SheetBounds {
    pub min: DVec2,
    pub max: DVec2,
}

impl SheetBounds {
    /// Width and height, in sheet units.
    pub fn extent(&self) -> DVec2 {
        self.max - self.min
    }
    /// The larger of width and height, in sheet units.
    pub fn size(&self) -> f64 {
        self.extent().max_element()
    }
}

/// A crease pattern: segments in sheet space with their assignments. Plain data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CreasePattern {
    pub lines: Vec<CreaseLine>,
    /// Unfolded from a 3D folded form: every crease's fold angle is the one it has there, so collapsing the
    /// pattern to 100 % gives that form back (a FOLD `foldedForm` opens folded).
    pub folded: bool,
}

/// Why a FOLD object could not be turned into a crease pattern. Messages name the FOLD key and index at fault.
#[derive(Debug, Error, PartialEq)]
pub enum CreasePatternError {
    #[error("not a FOLD object (the top level is not a JSON object)")]
    NotAnObject,
    #[error("it has no `{key}`")]
    Missing { key: &'static str },
    #[error("`{key}` is not a list")]
    NotAList { key: &'static str },
    #[error("`{key}[{index}]` {what}")]
    BadEntry { key: &'static str, index: usize, what: String },
    #[error("`{key}` has {len} entries for {edges} edges")]
    LengthMismatch { key: &'static str, len: usize, edges: usize },
    #[error("it has no frame {frame}: its frames are 0 (the key frame) to {} (`file_frames`)", count - 1)]
    NoFrame { frame: usize, count: usize },
    #[error("it has no edges to draw")]
    NoEdges,
    #[error("its edges have no extent (every vertex is at one point)")]
    NoExtent,
    #[error(
        "it is a {what} with no `faces_vertices`, so it cannot be unfolded into a crease pattern (a crease pattern needs 2D `vertices_coords`)"
    )]
    FoldedWithoutFaces { what: &'static str },
    #[error("it is a folded form that cannot be unfolded into a crease pattern: {0}")]
    Unfold(#[from] UnfoldError),
    #[error(transparent)]
    TooLarge(#[from] TooLarge),
}

impl CreasePattern {
    /// The crease pattern of a Kamiori mesh in its current state: every edge at its sheet points, assigned from
    /// the mesh's world positions and face stack order as [`pattern_folds`] does (an unfolded crease is `F`, or
    /// its planned M / V / U when the sheet came with it).
    pub fn from_mesh(mesh: &Mesh) -> Self {
        let folds = pattern_folds(mesh);
        let lines = mesh
            .edges()
            .zip(folds)
            .map(|((_, edge), fold)| {
                let assignment = fold.assignment;
                CreaseLine {
                    a: mesh.vertex(edge.ends[0]).sheet,
                    b: mesh.vertex(edge.ends[1]).sheet,
                    assignment,
                    fold_angle_deg: matches!(assignment, Assignment::Mountain | Assignment::Valley)
                        .then_some(fold.angle_deg),
                }
            })
            .collect();
        Self { lines, folded: false }
    }

    /// The box around every line's ends; `None` without lines or with a non-finite point.
    pub fn bounds(&self) -> Option<SheetBounds> {
        let mut points = self.lines.iter().flat_map(|l| [l.a, l.b]);
        let first = points.next()?;
        let (min, max) = points.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p)));
        (min.is_finite() && max.is_finite()).then_some(SheetBounds { min, max })
    }

    /// How many lines have this assignment.
    pub fn count(&self, assignment: Assignment) -> usize {
        self.lines.iter().filter(|l| l.assignment == assignment).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Assignment;
    use crate::{Document, Script};
    use serde_json::json;

    fn doc(steps: &str) -> Document {
        let text = format!(
            r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }}, "steps": {steps} }}"#
        );
        let script = Script::parse(&text).expect("test script parses");
        Document::from_script(&script).expect("test script replays")
    }

    #[test]
    fn flat_sheet_is_four_border_lines() {
        let cp = CreasePattern::from_mesh(&doc("[]").model().mesh);
        assert_eq!(cp.lines.len(), 4);
        assert_eq!(cp.count(Assignment::Border), 4);
        let b = cp.bounds().expect("bounds");
        assert_eq!((b.min, b.max), (DVec2::ZERO, DVec2::ONE));
    }

    #[test]
    fn valley_fold_in_half_gives_one_valley_at_v_half() {
        let d = doc(r#"[ { "title": "half", "ops": [
                { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] },
                { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ]"#);
        let cp = CreasePattern::from_mesh(&d.model().mesh);
        let valleys: Vec<_> = cp.lines.iter().filter(|l| l.assignment == Assignment::Valley).collect();
        assert_eq!(valleys.len(), 1);
        assert!((valleys[0].a.y - 0.5).abs() < 1e-12 && (valleys[0].b.y - 0.5).abs() < 1e-12);
        assert_eq!(valleys[0].fold_angle_deg, Some(180.0));
        assert_eq!(cp.count(Assignment::Border), 6);
    }

    #[test]
    fn crease_without_fold_is_flat() {
        let d = doc(r#"[ { "title": "mark", "ops": [ { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] } ] } ]"#);
        let cp = CreasePattern::from_mesh(&d.model().mesh);
        assert_eq!(cp.count(Assignment::Flat), 1);
        assert_eq!(cp.lines.iter().find(|l| l.assignment == Assignment::Flat).and_then(|l| l.fold_angle_deg), None);
    }

    #[test]
    fn bounds_of_nothing_is_none() {
        assert_eq!(CreasePattern::default().bounds(), None);
    }

    #[test]
    fn fold_json_simple_square_with_one_mountain() {
        let cp = CreasePattern::from_fold_json(&json!({
            "vertices_coords": [[0, 0], [2, 0], [2, 1], [0, 1]],
            "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
            "edges_assignment": ["B", "B", "B", "B", "m"],
        }))
        .expect("draws");
        assert_eq!(cp.count(Assignment::Border), 4);
        assert_eq!(cp.count(Assignment::Mountain), 1);
        let b = cp.bounds().expect("bounds");
        assert_eq!(b.extent(), DVec2::new(2.0, 1.0));
        assert_eq!(b.size(), 2.0);
    }
}
