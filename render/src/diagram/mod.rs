//! Instruction diagrams: for every recorded step, the model as it stands before the step drawn flat in line art
//! (front and back colours as fills, outline and visible folded edges, existing creases thin, hidden edges left
//! out), with the Yoshizawa–Randlett symbols of what the step does.
//!
//! The pipeline: [`diagram_steps`] replays a document's script op by op and turns each op into [`Symbol`]s
//! (plain data in world (x, y) of the top view: fold lines, where the moving point starts and lands) ->
//! [`Drawing`] (plain data: 2D shapes in drawing units, y down, grouped per symbol) -> [`render_png`] (tiny-skia),
//! [`drawing_svg`] (SVG) and, for whole sheets, [`sheet`] (numbered steps laid out on pages) with [`pdf`].
//!
//! ```
//! use kamiori_core::{Document, Script};
//! use kamiori_render::diagram::{Symbol, diagram_steps, render_png};
//!
//! let script = Script::parse(r#"{ "format": "kamiori-script", "version": 1, "paper": {}, "steps": [
//!     { "title": "Fold in half", "ops": [ { "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
//!                                          { "op": "fold", "at": [0.5, 0.9], "angle": 180 } ] } ] }"#)?;
//! let diagrams = diagram_steps(&Document::from_script(&script)?)?;
//! assert!(matches!(diagrams.steps[0].symbols[0], Symbol::ValleyFold { .. }));
//! let png = render_png(&diagrams.steps[0].drawing, 400)?;
//! assert!(png.starts_with(b"\x89PNG"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## SVG classes
//! Every symbol is one `<g class="symbol KIND">` group in the SVG (KIND from [`SymbolKind::class`], e.g.
//! `valley-fold`, `mountain-fold`, `fold-unfold`, `turn-over`, `repeat-behind`), the paper is `<g class="paper">`,
//! and every pen note on the step is a `<g class="note ink">` (a filled path) or `<g class="note text">` (a
//! `<text>`), so another program can check what a step shows.

mod draw;
mod notes;
pub mod pdf;
mod png;
mod scene;
pub mod sheet;
mod steps;
mod svg;
mod symbol;
mod view_choice;

use glam::DVec2;
use kamiori_core::Color;
use thiserror::Error;

pub use draw::{DRAWING_SIDE, symbol_shapes};
pub use notes::{NOTE_INK, NoteKind, note_points, note_shapes};
pub use png::{render_pixmap, render_png};
pub use scene::{View, ViewFrame, model_drawing, paper_shapes, step_drawing};
pub use steps::{DiagramStep, Diagrams, diagram_steps, diagram_steps_with_progress, fold_motion, symbols_for_ops};
pub use svg::{drawing_svg, sheet_svg};
pub use symbol::{Motion, Segment, Symbol, SymbolKind};

/// One element of a path, in drawing units (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathEl {
    MoveTo(DVec2),
    LineTo(DVec2),
    CubicTo(DVec2, DVec2, DVec2),
    Close,
}

/// How a path's outline is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Pen {
    /// Width in drawing units.
    pub width: f64,
    pub color: Color,
    /// On and off lengths, alternating, in drawing units; empty for a solid line.
    pub dash: Vec<f64>,
    /// Round caps and joins (solid lines, dots); butt caps and mitre joins otherwise.
    pub round: bool,
}

/// What a shape belongs to: the paper, or one symbol (each symbol's shapes are one SVG group).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Paper,
    /// The symbol with this kind; `index` tells consecutive symbols of one kind apart.
    Symbol {
        kind: SymbolKind,
        index: usize,
    },
    /// A pen note written on the step; `index` is its place in the step's notes.
    Note {
        kind: NoteKind,
        index: usize,
    },
}

/// A filled and/or stroked path.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    pub path: Vec<PathEl>,
    pub fill: Option<Color>,
    pub stroke: Option<Pen>,
    pub group: Group,
}

/// Where a text's anchor point lies on it, horizontally (its baseline holds the anchor).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
}

/// A line of text (vector outputs only: the PNG of a step leaves texts out, text notes included).
#[derive(Clone, Debug, PartialEq)]
pub struct Text {
    pub at: DVec2,
    /// Font size in drawing units.
    pub size: f64,
    pub text: String,
    pub anchor: Anchor,
    pub bold: bool,
    pub group: Group,
}

/// A picture as plain data: shapes drawn in order (later on top), in a box of `size` drawing units, y down.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawing {
    pub size: DVec2,
    pub shapes: Vec<Shape>,
    pub texts: Vec<Text>,
}

impl Drawing {
    /// The symbol kinds this drawing shows, in order, once each.
    pub fn symbol_kinds(&self) -> Vec<SymbolKind> {
        let mut kinds = Vec::new();
        for shape in &self.shapes {
            if let Group::Symbol { kind, .. } = shape.group
                && !kinds.contains(&kind)
            {
                kinds.push(kind);
            }
        }
        kinds
    }
}

/// What can go wrong making diagrams.
#[derive(Debug, Error)]
pub enum DiagramError {
    /// The document's script does not replay (it did once, so this is a bug or a changed engine).
    #[error("step {step}, op {op} (`{name}`) does not replay: {message}")]
    Replay { step: usize, op: usize, name: &'static str, message: String },
    /// The paper of the script could not be made.
    #[error("the paper cannot be made: {0}")]
    Paper(String),
    /// The picture size is outside what can be drawn.
    #[error("image size {size_px} px is outside {min}..={max} px", min = MIN_SIZE_PX, max = MAX_SIZE_PX)]
    BadSize { size_px: u32 },
    /// The caller's progress callback asked to stop.
    #[error("cancelled")]
    Cancelled,
    /// The PNG could not be encoded.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

/// The smallest picture side accepted, in pixels.
pub const MIN_SIZE_PX: u32 = 16;
/// The largest picture side accepted, in pixels.
pub const MAX_SIZE_PX: u32 = 8192;
