//! Pen annotations on a step's drawing: ink strokes as filled outlines whose width follows the pen's pressure,
//! text notes as lines of text; each in a group of its own kind (`note ink`, `note text` in the SVG).

use glam::DVec2;
use kamiori_core::{Color, Note};

use super::scene::ViewFrame;
use super::{Anchor, Group, PathEl, Shape, Text};

/// The colour of pen ink and note text (a blue pen, apart from the black line art).
pub const NOTE_INK: Color = Color([0x1f, 0x4f, 0xb4]);
/// The size of a text note, in drawing units.
const NOTE_TEXT_SIZE: f64 = 12.0;
/// The thinnest ink drawn, in drawing units (a very light touch still shows).
const MIN_INK_WIDTH: f64 = 0.5;
/// Segments a dot of ink (a one-point stroke) is drawn with.
const DOT_SEGMENTS: usize = 12;

/// The kind of a note: the SVG class of its group.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NoteKind {
    Ink,
    Text,
}

impl NoteKind {
    /// The SVG class of the note's group (after `note`).
    pub fn class(self) -> &'static str {
        match self {
            Self::Ink => "ink",
            Self::Text => "text",
        }
    }
}

/// The world points of the notes (the step's view is framed to hold them).
pub fn note_points(notes: &[Note]) -> Vec<DVec2> {
    notes
        .iter()
        .flat_map(|n| match n {
            Note::Ink { ink } => ink.iter().map(|p| DVec2::new(p[0], p[1])).collect::<Vec<_>>(),
            Note::Text { at, .. } => vec![DVec2::from(*at)],
        })
        .collect()
}

/// The shapes and texts of `notes` in the drawing framed by `frame`.
pub fn note_shapes(notes: &[Note], frame: &ViewFrame) -> (Vec<Shape>, Vec<Text>) {
    let (mut shapes, mut texts) = (Vec::new(), Vec::new());
    for (index, note) in notes.iter().enumerate() {
        match note {
            Note::Ink { ink } => {
                let points: Vec<(DVec2, f64)> = ink
                    .iter()
                    .map(|p| (frame.to_drawing(DVec2::new(p[0], p[1])), (p[2] * frame.scale()).max(MIN_INK_WIDTH)))
                    .collect();
                let group = Group::Note { kind: NoteKind::Ink, index };
                shapes.push(Shape { path: stroke_outline(&points), fill: Some(NOTE_INK), stroke: None, group });
            }
            Note::Text { text, at } => texts.push(Text {
                at: frame.to_drawing(DVec2::from(*at)),
                size: NOTE_TEXT_SIZE,
                text: text.clone(),
                anchor: Anchor::Start,
                bold: false,
                group: Group::Note { kind: NoteKind::Text, index },
            }),
        }
    }
    (shapes, texts)
}

/// The outline of a stroke through `points` (drawing point, width): the left side forward, the right side back;
/// a single point is a dot.
fn stroke_outline(points: &[(DVec2, f64)]) -> Vec<PathEl> {
    let mut points: Vec<(DVec2, f64)> = points.to_vec();
    points.dedup_by(|a, b| a.0 == b.0);
    if points.len() == 1 {
        let (c, w) = points[0];
        let ring: Vec<DVec2> = (0..DOT_SEGMENTS)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / DOT_SEGMENTS as f64;
                c + DVec2::new(a.cos(), a.sin()) * w / 2.0
            })
            .collect();
        return super::scene::polygon(&ring);
    }
    let n = points.len();
    let normal = |k: usize| {
        let (a, b) = (points[k.saturating_sub(1)].0, points[(k + 1).min(n - 1)].0);
        (b - a).perp().normalize_or_zero()
    };
    let left = (0..n).map(|k| points[k].0 + normal(k) * points[k].1 / 2.0);
    let right = (0..n).rev().map(|k| points[k].0 - normal(k) * points[k].1 / 2.0);
    super::scene::polygon(&left.chain(right).collect::<Vec<_>>())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::View;

    #[test]
    fn ink_follows_the_pressure_and_a_text_note_is_a_text_of_its_group() {
        let frame = ViewFrame::fit([DVec2::ZERO, DVec2::ONE], View::Top);
        let notes = [
            Note::Ink { ink: vec![[0.2, 0.5, 0.01], [0.8, 0.5, 0.04]] },
            Note::Text { text: "here".into(), at: [0.5, 0.5] },
        ];
        let (shapes, texts) = note_shapes(&notes, &frame);
        assert_eq!(shapes.len(), 1);
        assert_eq!(shapes[0].group, Group::Note { kind: NoteKind::Ink, index: 0 });
        // Thin at the start, four times as wide at the end.
        let ys: Vec<f64> = shapes[0]
            .path
            .iter()
            .filter_map(|e| match e {
                PathEl::MoveTo(p) | PathEl::LineTo(p) => Some(p.y),
                _ => None,
            })
            .collect();
        let (start, end) = ((ys[0] - ys[3]).abs(), (ys[1] - ys[2]).abs());
        assert!((end / start - 4.0).abs() < 1e-6, "{start} {end}");
        assert_eq!(texts.len(), 1);
        assert_eq!(texts[0].text, "here");
        assert_eq!(texts[0].group, Group::Note { kind: NoteKind::Text, index: 1 });
    }
}
