//! The named-fold palette's icons: each fold drawn as a diagram draws it (Yoshizawa–Randlett): a valley line dashed,
//! a mountain line dash-dot-dot, a valley arrow with a filled head, a mountain arrow with a hollow one, the push
//! arrow of reverse folds, squashes and sinks, and the paper's edges as thin outlines. Drawn with egui's painter in
//! a unit square (y down), so the icons scale with the button and follow the theme's text colour.

use std::cell::RefCell;

use egui::{Color32, Painter, Pos2, Rect, Shape, Stroke, Vec2};

use crate::tools::NamedKind;

/// The two line styles of creases to fold.
#[derive(Clone, Copy)]
enum Line {
    Valley,
    Mountain,
}

/// The heads of the arrows.
#[derive(Clone, Copy)]
enum Head {
    /// A valley fold's: filled.
    Filled,
    /// A mountain fold's: an outline.
    Hollow,
}

/// Draws over a unit square inside `rect`, collecting the shapes.
struct Pen {
    shapes: RefCell<Vec<Shape>>,
    rect: Rect,
    color: Color32,
}

impl Pen {
    fn add(&self, shape: Shape) {
        self.shapes.borrow_mut().push(shape);
    }

    fn p(&self, x: f32, y: f32) -> Pos2 {
        self.rect.min + Vec2::new(x * self.rect.width(), y * self.rect.height())
    }

    fn unit(&self) -> f32 {
        self.rect.width().min(self.rect.height())
    }

    fn stroke(&self, width: f32) -> Stroke {
        Stroke::new(width * self.unit() / 32.0, self.color)
    }

    /// The paper's edges: a thin closed outline.
    fn outline(&self, points: &[(f32, f32)]) {
        let points = points.iter().map(|&(x, y)| self.p(x, y)).collect();
        self.add(Shape::closed_line(points, self.stroke(1.2)));
    }

    /// A crease to fold, valley (dashed) or mountain (dash-dot-dot).
    fn crease(&self, line: Line, a: (f32, f32), b: (f32, f32)) {
        let path = [self.p(a.0, a.1), self.p(b.0, b.1)];
        let u = self.unit() / 32.0;
        let (dashes, gaps): (&[f32], &[f32]) = match line {
            Line::Valley => (&[3.0 * u], &[2.0 * u]),
            Line::Mountain => (&[4.0 * u, 0.8 * u, 0.8 * u], &[1.6 * u, 1.6 * u, 1.6 * u]),
        };
        self.shapes.borrow_mut().extend(Shape::dashed_line_with_offset(&path, self.stroke(1.6), dashes, gaps, 0.0));
    }

    /// A curved arrow from `a` to `b` bending through `c` (a quadratic Bézier's control point).
    fn arrow(&self, a: (f32, f32), c: (f32, f32), b: (f32, f32), head: Head) {
        let (a, c, b) = (self.p(a.0, a.1), self.p(c.0, c.1), self.p(b.0, b.1));
        let points: Vec<Pos2> = (0..=16)
            .map(|i| {
                let t = i as f32 / 16.0;
                let s = 1.0 - t;
                (a.to_vec2() * s * s + c.to_vec2() * 2.0 * s * t + b.to_vec2() * t * t).to_pos2()
            })
            .collect();
        self.add(Shape::line(points, self.stroke(1.4)));
        self.head(b, (b - c).normalized(), head);
    }

    /// An arrowhead at `tip` pointing along `dir`.
    fn head(&self, tip: Pos2, dir: Vec2, head: Head) {
        let len = 0.2 * self.unit();
        let side = Vec2::new(-dir.y, dir.x) * 0.45 * len;
        let back = tip - dir * len;
        let points = vec![tip, back + side, back - side];
        match head {
            Head::Filled => self.add(Shape::convex_polygon(points, self.color, Stroke::NONE)),
            Head::Hollow => self.add(Shape::closed_line(points, self.stroke(1.2))),
        };
    }

    /// A push arrow (reverse folds, squashes, sinks): a hollow arrow with a notched tail, pointing from `from` to
    /// `tip`; `filled` paints it solid (a closed sink).
    fn push(&self, from: (f32, f32), tip: (f32, f32), filled: bool) {
        let (a, b) = (self.p(from.0, from.1), self.p(tip.0, tip.1));
        let dir = (b - a).normalized();
        let n = Vec2::new(-dir.y, dir.x);
        let len = (b - a).length();
        let w = 0.09 * self.unit();
        let neck = b - dir * (0.45 * len);
        let notch = a + dir * (0.15 * len);
        let outline =
            vec![b, neck + n * 2.0 * w, neck + n * w, a + n * w, notch, a - n * w, neck - n * w, neck - n * 2.0 * w];
        if filled {
            // The head and the shaft as convex pieces (the whole outline is not convex).
            let head = vec![b, neck + n * 2.0 * w, neck - n * 2.0 * w];
            self.add(Shape::convex_polygon(head, self.color, Stroke::NONE));
            let shaft = vec![neck + n * w, a + n * w, notch, a - n * w, neck - n * w];
            self.add(Shape::convex_polygon(shaft, self.color, Stroke::NONE));
        }
        self.add(Shape::closed_line(outline, self.stroke(1.1)));
    }
}

/// Paints `kind`'s icon inside `rect` in `color`.
pub fn paint(painter: &Painter, rect: Rect, kind: NamedKind, color: Color32) {
    painter.extend(shapes(rect, kind, color));
}

/// The shapes of `kind`'s icon inside `rect`.
fn shapes(rect: Rect, kind: NamedKind, color: Color32) -> Vec<Shape> {
    let pen = Pen { shapes: RefCell::new(Vec::new()), rect, color };
    match kind {
        NamedKind::Valley | NamedKind::Mountain => {
            let (line, head) =
                if kind == NamedKind::Valley { (Line::Valley, Head::Filled) } else { (Line::Mountain, Head::Hollow) };
            pen.outline(&[(0.12, 0.12), (0.88, 0.12), (0.88, 0.88), (0.12, 0.88)]);
            pen.crease(line, (0.12, 0.5), (0.88, 0.5));
            pen.arrow((0.42, 0.78), (0.82, 0.5), (0.42, 0.22), head);
        }
        NamedKind::ReverseInside | NamedKind::ReverseOutside => {
            // A flap pointing up and right, its tip turned back at the line: inside between its layers (pushed
            // in at the spine), outside round them.
            pen.outline(&[(0.1, 0.92), (0.9, 0.08), (0.4, 0.92)]);
            if kind == NamedKind::ReverseInside {
                pen.crease(Line::Valley, (0.54, 0.38), (0.74, 0.48));
                pen.arrow((0.84, 0.16), (0.6, 0.08), (0.58, 0.5), Head::Filled);
                pen.push((1.0, 0.66), (0.76, 0.5), false);
            } else {
                pen.crease(Line::Mountain, (0.54, 0.38), (0.74, 0.48));
                pen.arrow((0.84, 0.16), (1.02, 0.46), (0.72, 0.64), Head::Hollow);
            }
        }
        NamedKind::Squash => {
            // A flap standing on its spine, pushed open from above and flattened.
            pen.outline(&[(0.14, 0.92), (0.5, 0.3), (0.86, 0.92)]);
            pen.crease(Line::Valley, (0.5, 0.3), (0.5, 0.92));
            pen.arrow((0.62, 0.55), (0.9, 0.45), (0.78, 0.78), Head::Filled);
            pen.push((0.5, 0.02), (0.5, 0.28), false);
        }
        NamedKind::Petal => {
            // A kite whose lower corner lifts over the line between its sides.
            pen.outline(&[(0.5, 0.06), (0.82, 0.5), (0.5, 0.94), (0.18, 0.5)]);
            pen.crease(Line::Valley, (0.25, 0.46), (0.75, 0.46));
            pen.crease(Line::Mountain, (0.5, 0.94), (0.27, 0.5));
            pen.crease(Line::Mountain, (0.5, 0.94), (0.73, 0.5));
            pen.arrow((0.5, 0.86), (0.98, 0.62), (0.55, 0.16), Head::Filled);
        }
        NamedKind::SinkOpen | NamedKind::SinkClosed => {
            // A point pushed into the model along the line.
            pen.outline(&[(0.12, 0.92), (0.5, 0.28), (0.88, 0.92)]);
            pen.crease(Line::Mountain, (0.3, 0.62), (0.7, 0.62));
            pen.push((0.5, 0.04), (0.5, 0.44), kind == NamedKind::SinkClosed);
        }
        NamedKind::RabbitEar => {
            // A triangle creased along its bisectors, its point laid to one side.
            let (a, b, c) = ((0.5, 0.12), (0.1, 0.88), (0.9, 0.88));
            let i = (0.5, 0.62);
            pen.outline(&[a, b, c]);
            for corner in [a, b, c] {
                pen.crease(Line::Valley, corner, i);
            }
            pen.crease(Line::Mountain, i, (0.5, 0.88));
            pen.arrow((0.54, 0.2), (0.95, 0.2), (0.8, 0.62), Head::Filled);
        }
        NamedKind::Pleat => {
            // A valley and a mountain side by side, and the paper's profile folded back and forth.
            pen.outline(&[(0.1, 0.1), (0.9, 0.1), (0.9, 0.62), (0.1, 0.62)]);
            pen.crease(Line::Valley, (0.4, 0.1), (0.4, 0.62));
            pen.crease(Line::Mountain, (0.62, 0.1), (0.62, 0.62));
            let profile = [(0.08, 0.76), (0.62, 0.76), (0.34, 0.84), (0.92, 0.84)].map(|(x, y)| pen.p(x, y));
            pen.add(Shape::line(profile.to_vec(), pen.stroke(1.6)));
        }
        NamedKind::Crimp => {
            // A folded flap bent down and on again at two lines close together (two reverse folds).
            let upper = [(0.06, 0.36), (0.44, 0.36), (0.6, 0.6), (0.94, 0.6)].map(|(x, y)| pen.p(x, y));
            let lower = [(0.06, 0.48), (0.38, 0.48), (0.54, 0.72), (0.94, 0.72)].map(|(x, y)| pen.p(x, y));
            pen.add(Shape::line(upper.to_vec(), pen.stroke(1.2)));
            pen.add(Shape::line(lower.to_vec(), pen.stroke(1.2)));
            pen.crease(Line::Mountain, (0.44, 0.3), (0.36, 0.54));
            pen.crease(Line::Valley, (0.62, 0.54), (0.52, 0.78));
            pen.push((0.3, 0.06), (0.42, 0.3), false);
        }
    }
    pen.shapes.into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_icon_lies_in_its_square_and_differs_from_the_others() {
        let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::splat(40.0));
        let mut seen: Vec<(NamedKind, String)> = Vec::new();
        for kind in NamedKind::PALETTE {
            let shapes = shapes(rect, kind, Color32::WHITE);
            assert!(shapes.len() >= 3, "{kind:?}: an outline, a line and an arrow at least");
            for shape in &shapes {
                // A stroke may stand out by half its width (and an arrowhead's point a little more).
                let bounds = shape.visual_bounding_rect();
                assert!(rect.expand(4.0).contains_rect(bounds), "{kind:?} leaves its square: {bounds:?}");
            }
            let drawn = format!("{shapes:?}");
            assert!(!seen.iter().any(|(_, other)| *other == drawn), "{kind:?} is drawn as another icon is");
            seen.push((kind, drawn));
        }
    }
}
