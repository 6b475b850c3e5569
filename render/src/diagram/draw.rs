//! Symbols as shapes, in the Yoshizawa–Randlett convention: valley lines dashed, mountain lines dash-dot-dot,
//! curved arrows from where the moving point starts to where it lands (a full head for a valley fold, a hollow one
//! for a mountain fold, both ends for fold-and-unfold), push arrows with a notched tail, the looping turn-over
//! arrow, the rotation circle, pins (circle and dot) and pulls (straight arrows).

use std::f64::consts::PI;

use glam::DVec2;
use kamiori_core::{Color, TurnAxis};

use super::scene::{ViewFrame, polygon};
use super::{Anchor, Group, Motion, PathEl, Pen, Segment, Shape, Symbol, Text};

/// A step's drawing is a square this many units wide (the PNG's scale and the sheets' cells follow from it).
pub const DRAWING_SIDE: f64 = 400.0;
/// The colour of lines and symbols.
pub const INK: Color = Color([0x1a, 0x1a, 0x1a]);
const PAPER_WHITE: Color = Color([0xff, 0xff, 0xff]);

/// Fold lines (valley, mountain), in drawing units.
const FOLD_LINE_WIDTH: f64 = 1.3;
const VALLEY_DASH: [f64; 2] = [7.0, 4.0];
const MOUNTAIN_DASH: [f64; 6] = [9.0, 2.6, 1.3, 2.6, 1.3, 2.6];
/// Fold lines run this far past the paper they cross.
const LINE_OVERHANG: f64 = 7.0;
/// Arrows.
const ARROW_WIDTH: f64 = 1.5;
/// The white edge round arrows, so they read over any paper.
const HALO_WIDTH: f64 = 1.5;
const HEAD_LENGTH: f64 = 11.0;
const HEAD_HALF_WIDTH: f64 = 4.8;
/// An arrow's curve leaves its chord by this fraction of the chord's length (at the control points).
const ARC_BULGE: f64 = 0.3;
/// Chords shorter than this (drawing units) get no arrow.
const MIN_ARROW: f64 = 4.0;
/// Turn-over and rotate symbols sit in the drawing's top right corner, this big.
const CORNER_SYMBOL_RADIUS: f64 = 13.0;
const PIN_RADIUS: f64 = 6.0;
const PIN_DOT: f64 = 2.0;

/// The world points where the arrows of `symbol` bulge farthest off their chords (framing holds them).
pub(crate) fn bulge_points(symbol: &Symbol, centre: DVec2) -> Vec<DVec2> {
    motions(symbol)
        .into_iter()
        .map(|m| {
            let [from, c1, c2, to] = arc_world(&m, centre);
            (from + 3.0 * c1 + 3.0 * c2 + to) / 8.0
        })
        .collect()
}

fn motions(symbol: &Symbol) -> Vec<Motion> {
    match symbol {
        Symbol::ValleyFold { motion, .. }
        | Symbol::MountainFold { motion, .. }
        | Symbol::FoldUnfold { motion, .. }
        | Symbol::InsideReverse { motion, .. }
        | Symbol::OutsideReverse { motion, .. }
        | Symbol::Squash { motion, .. }
        | Symbol::Petal { motion, .. }
        | Symbol::RabbitEar { motion, .. }
        | Symbol::Crimp { motion, .. } => vec![*motion],
        _ => Vec::new(),
    }
}

/// The cubic of a curved arrow in world (x, y): it bulges away from the model's centre (to the chord's left when
/// the chord runs through it).
fn arc_world(m: &Motion, centre: DVec2) -> [DVec2; 4] {
    let d = m.to - m.from;
    let mut n = d.perp().normalize_or_zero();
    if n.dot((m.from + m.to) / 2.0 - centre) < -1e-9 * d.length() {
        n = -n;
    }
    let k = ARC_BULGE * d.length();
    [m.from, m.from + d * 0.15 + n * k, m.to - d * 0.15 + n * k, m.to]
}

/// The shapes (and texts) of `symbols` in the drawing framed by `frame`; `centre` is the model's centre in world
/// (x, y) (arrows bulge away from it).
pub fn symbol_shapes(symbols: &[Symbol], frame: &ViewFrame, centre: DVec2) -> (Vec<Shape>, Vec<Text>) {
    let mut out = Out { shapes: Vec::new(), texts: Vec::new(), group: Group::Paper };
    // Lines first, arrows over them, so no line crosses an arrow's head.
    for (index, symbol) in symbols.iter().enumerate() {
        out.group = Group::Symbol { kind: symbol.kind(), index };
        lines_of(symbol, frame, &mut out);
    }
    for (index, symbol) in symbols.iter().enumerate() {
        out.group = Group::Symbol { kind: symbol.kind(), index };
        marks_of(symbol, frame, centre, &mut out);
    }
    (out.shapes, out.texts)
}

struct Out {
    shapes: Vec<Shape>,
    texts: Vec<Text>,
    group: Group,
}

impl Out {
    fn stroke(&mut self, path: Vec<PathEl>, pen: Pen) {
        self.shapes.push(Shape { path, fill: None, stroke: Some(pen), group: self.group });
    }
    fn fill(&mut self, path: Vec<PathEl>, fill: Color, pen: Option<Pen>) {
        self.shapes.push(Shape { path, fill: Some(fill), stroke: pen, group: self.group });
    }
}

#[derive(Clone, Copy, PartialEq)]
enum LineStyle {
    Valley,
    Mountain,
}

fn fold_line(seg: &Segment, style: LineStyle, frame: &ViewFrame, out: &mut Out) {
    let (a, b) = (frame.to_drawing(seg.a), frame.to_drawing(seg.b));
    let dir = (b - a).normalize_or_zero();
    if dir == DVec2::ZERO {
        return;
    }
    let (a, b) = (a - dir * LINE_OVERHANG, b + dir * LINE_OVERHANG);
    let dash = match style {
        LineStyle::Valley => VALLEY_DASH.to_vec(),
        LineStyle::Mountain => MOUNTAIN_DASH.to_vec(),
    };
    out.stroke(
        vec![PathEl::MoveTo(a), PathEl::LineTo(b)],
        Pen { width: FOLD_LINE_WIDTH, color: INK, dash, round: false },
    );
}

fn lines_of(symbol: &Symbol, frame: &ViewFrame, out: &mut Out) {
    use LineStyle::{Mountain, Valley};
    match symbol {
        Symbol::Crease { line } | Symbol::ValleyFold { line, .. } | Symbol::OutsideReverse { line, .. } => {
            fold_line(line, Valley, frame, out)
        }
        Symbol::Squash { line, .. } => fold_line(line, Valley, frame, out),
        Symbol::MountainFold { line, .. } | Symbol::InsideReverse { line, .. } | Symbol::Sink { line, .. } => {
            fold_line(line, Mountain, frame, out)
        }
        Symbol::FoldUnfold { line, mountain, .. } => {
            fold_line(line, if *mountain { Mountain } else { Valley }, frame, out)
        }
        Symbol::Petal { line, sides, .. } => {
            fold_line(line, Valley, frame, out);
            sides.iter().for_each(|s| fold_line(s, Mountain, frame, out));
        }
        Symbol::RabbitEar { valleys, mountain, .. } => {
            valleys.iter().for_each(|s| fold_line(s, Valley, frame, out));
            mountain.iter().for_each(|s| fold_line(s, Mountain, frame, out));
        }
        Symbol::Crimp { mountain, valley, .. } | Symbol::Pleat { mountain, valley, .. } => {
            fold_line(mountain, Mountain, frame, out);
            fold_line(valley, Valley, frame, out);
        }
        Symbol::TurnOver { .. }
        | Symbol::Rotate { .. }
        | Symbol::Pin { .. }
        | Symbol::Pull { .. }
        | Symbol::Repeat { .. } => {}
    }
}

/// The head an arrow ends in.
#[derive(Clone, Copy, PartialEq)]
enum Head {
    /// Filled (valley folds, pulls).
    Full,
    /// Outlined, white inside (mountain folds, the return of fold-and-unfold).
    Hollow,
}

fn marks_of(symbol: &Symbol, frame: &ViewFrame, centre: DVec2, out: &mut Out) {
    let curved = |m: &Motion, end: Head, start: Option<Head>, out: &mut Out| {
        let w = arc_world(m, centre).map(|p| frame.to_drawing(p));
        curved_arrow(w, end, start, out)
    };
    match symbol {
        Symbol::Crease { .. } | Symbol::Sink { .. } => {}
        Symbol::ValleyFold { motion, .. }
        | Symbol::Petal { motion, .. }
        | Symbol::RabbitEar { motion, .. }
        | Symbol::Crimp { motion, .. } => curved(motion, Head::Full, None, out),
        Symbol::MountainFold { motion, .. } | Symbol::OutsideReverse { motion, .. } => {
            curved(motion, Head::Hollow, None, out)
        }
        Symbol::FoldUnfold { motion, .. } => curved(motion, Head::Full, Some(Head::Hollow), out),
        Symbol::InsideReverse { push, motion, .. } | Symbol::Squash { push, motion, .. } => {
            curved(motion, Head::Full, None, out);
            push_arrow(frame.to_drawing(*push), false, out);
        }
        Symbol::Pleat { motion, .. } => {
            let (a, b) = (frame.to_drawing(motion.from), frame.to_drawing(motion.to));
            let n = (b - a).perp().normalize_or_zero() * 9.0;
            let pts = [a, a.lerp(b, 0.4) + n, a.lerp(b, 0.6) - n, b];
            straight_arrow(&pts, Head::Full, Vec::new(), out);
        }
        Symbol::TurnOver { axis } => turn_over(*axis, out),
        Symbol::Rotate { degrees } => rotate(*degrees, out),
        Symbol::Pin { at } => {
            let c = frame.to_drawing(*at);
            let rim = Pen { width: 1.3, color: INK, dash: Vec::new(), round: true };
            out.fill(circle(c, PIN_RADIUS), PAPER_WHITE, Some(rim));
            out.fill(circle(c, PIN_DOT), INK, None);
        }
        Symbol::Pull { from, to } => {
            straight_arrow(&[frame.to_drawing(*from), frame.to_drawing(*to)], Head::Full, Vec::new(), out)
        }
        Symbol::Repeat { motion, times, behind } => {
            let (a, b) = (frame.to_drawing(motion.from), frame.to_drawing(motion.to));
            let dash = if *behind { MOUNTAIN_DASH.to_vec() } else { Vec::new() };
            straight_arrow(&[a, b], Head::Full, dash, out);
            let dir = (b - a).normalize_or_zero();
            let n = dir.perp() * 5.0;
            let mid = a.lerp(b, 0.45);
            for k in 0..(*times).clamp(1, 8) {
                let p = mid + dir * (4.0 * k as f64);
                out.stroke(
                    vec![PathEl::MoveTo(p - n - dir * 2.0), PathEl::LineTo(p + n + dir * 2.0)],
                    ink(ARROW_WIDTH),
                );
            }
        }
    }
    if let Symbol::Sink { push, open, .. } = symbol {
        push_arrow(frame.to_drawing(*push), !*open, out);
    }
}

fn ink(width: f64) -> Pen {
    Pen { width, color: INK, dash: Vec::new(), round: true }
}

fn halo(width: f64) -> Pen {
    Pen { width: width + HALO_WIDTH, color: PAPER_WHITE, dash: Vec::new(), round: true }
}

/// A curved arrow (a cubic in drawing units), with a head at its end and maybe one at its start.
fn curved_arrow([a, c1, c2, b]: [DVec2; 4], end: Head, start: Option<Head>, out: &mut Out) {
    if a.distance(b) < MIN_ARROW {
        return;
    }
    let end_dir = (b - c2).normalize_or_zero();
    let start_dir = (a - c1).normalize_or_zero();
    // The line stops inside the heads so its end never shows past a tip.
    let inset = HEAD_LENGTH * 0.7;
    let (b2, c2b) = (b - end_dir * inset, c2 - end_dir * inset);
    let (a2, c1b) = match start {
        Some(_) => (a - start_dir * inset, c1 - start_dir * inset),
        None => (a, c1),
    };
    let path = vec![PathEl::MoveTo(a2), PathEl::CubicTo(c1b, c2b, b2)];
    out.stroke(path.clone(), halo(ARROW_WIDTH));
    out.stroke(path, Pen { round: false, ..ink(ARROW_WIDTH) });
    head(b, end_dir, end, out);
    if let Some(h) = start {
        head(a, start_dir, h, out);
    }
}

/// A polyline arrow (pulls, pleats, repeats) with a head at its last point.
fn straight_arrow(pts: &[DVec2], end: Head, dash: Vec<f64>, out: &mut Out) {
    let (Some(&b), Some(&before)) = (pts.last(), pts.len().checked_sub(2).and_then(|i| pts.get(i))) else {
        return;
    };
    if pts[0].distance(b) < MIN_ARROW {
        return;
    }
    let dir = (b - before).normalize_or_zero();
    let mut path: Vec<PathEl> = Vec::with_capacity(pts.len());
    for (k, &p) in pts.iter().enumerate() {
        let p = if k + 1 == pts.len() { p - dir * HEAD_LENGTH * 0.7 } else { p };
        path.push(if k == 0 { PathEl::MoveTo(p) } else { PathEl::LineTo(p) });
    }
    out.stroke(path.clone(), halo(ARROW_WIDTH));
    out.stroke(path, Pen { dash, round: false, ..ink(ARROW_WIDTH) });
    head(b, dir, end, out);
}

/// An arrow head with its tip at `tip`, pointing along `dir`.
fn head(tip: DVec2, dir: DVec2, kind: Head, out: &mut Out) {
    if dir == DVec2::ZERO {
        return;
    }
    let base = tip - dir * HEAD_LENGTH;
    let side = dir.perp() * HEAD_HALF_WIDTH;
    let pts = [tip, base + side, base + dir * (HEAD_LENGTH * 0.2), base - side];
    let pts = if kind == Head::Full { pts.to_vec() } else { vec![tip, base + side, base - side] };
    let rim = Pen { width: 1.1, color: INK, dash: Vec::new(), round: false };
    match kind {
        Head::Full => out.fill(polygon(&pts), INK, Some(rim)),
        Head::Hollow => out.fill(polygon(&pts), PAPER_WHITE, Some(rim)),
    }
}

/// The push arrow: a thick outlined arrow with a notched tail, its tip at `tip`, coming from the upper left.
fn push_arrow(tip: DVec2, filled: bool, out: &mut Out) {
    let dir = DVec2::new(1.0, 1.0).normalize();
    let n = dir.perp();
    let local = [
        (0.0, 0.0),
        (-14.0, 9.0),
        (-14.0, 4.0),
        (-34.0, 4.0),
        (-29.0, 0.0),
        (-34.0, -4.0),
        (-14.0, -4.0),
        (-14.0, -9.0),
    ];
    let pts: Vec<DVec2> = local.iter().map(|&(x, y)| tip + dir * x + n * y).collect();
    out.fill(polygon(&pts), if filled { INK } else { PAPER_WHITE }, Some(ink(1.3)));
}

/// The looping arrow of a turn-over (a prolate cycloid: in from the lower left, a loop, out to the lower right),
/// in the drawing's top right corner; turned a quarter for a horizontal axis.
fn turn_over(axis: TurnAxis, out: &mut Out) {
    let c = DVec2::new(super::DRAWING_SIDE - 36.0, 32.0);
    let r = CORNER_SYMBOL_RADIUS;
    let quarter = axis == TurnAxis::Horizontal;
    let at = |u: f64| {
        let p = DVec2::new(0.6 * u - u.sin(), -u.cos()) * r;
        c + if quarter { DVec2::new(-p.y, p.x) } else { p }
    };
    let span = 0.92 * PI;
    let pts: Vec<DVec2> = (0..=48).map(|k| at(-span + 2.0 * span * k as f64 / 48.0)).collect();
    straight_arrow(&pts, Head::Full, Vec::new(), out);
}

/// The rotate symbol: a circle arrow the way the model turns (counter-clockwise for positive degrees) and the angle.
fn rotate(degrees: f64, out: &mut Out) {
    let c = DVec2::new(super::DRAWING_SIDE - 34.0, 30.0);
    let r = CORNER_SYMBOL_RADIUS;
    let sign = if degrees >= 0.0 { 1.0 } else { -1.0 };
    // Counter-clockwise on the page is clockwise in drawing units (y down).
    let pts: Vec<DVec2> =
        (0..=40).map(|k| c + DVec2::from_angle(-sign * (0.6 * PI + 1.55 * PI * k as f64 / 40.0)) * r).collect();
    straight_arrow(&pts, Head::Full, Vec::new(), out);
    out.texts.push(Text {
        at: c + DVec2::new(0.0, r + 14.0),
        size: 11.0,
        text: format!("{}°", format_degrees(degrees)),
        anchor: Anchor::Middle,
        bold: false,
        group: out.group,
    });
}

fn format_degrees(d: f64) -> String {
    let s = format!("{d:.1}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A circle as four cubics.
pub(crate) fn circle(c: DVec2, r: f64) -> Vec<PathEl> {
    const K: f64 = 0.552_284_749_831;
    let (x, y) = (DVec2::X * r, DVec2::Y * r);
    vec![
        PathEl::MoveTo(c + x),
        PathEl::CubicTo(c + x + y * K, c + y + x * K, c + y),
        PathEl::CubicTo(c + y - x * K, c - x + y * K, c - x),
        PathEl::CubicTo(c - x - y * K, c - y - x * K, c - y),
        PathEl::CubicTo(c - y + x * K, c + x - y * K, c + x),
        PathEl::Close,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::View;

    fn frame() -> ViewFrame {
        ViewFrame::fit([DVec2::ZERO, DVec2::ONE], View::Top)
    }

    fn all_symbols() -> Vec<Symbol> {
        let line = Segment::new(DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5));
        let motion = Motion { from: DVec2::new(0.5, 1.0), to: DVec2::new(0.5, 0.0) };
        let push = DVec2::new(0.3, 0.3);
        vec![
            Symbol::Crease { line },
            Symbol::ValleyFold { line, motion },
            Symbol::MountainFold { line, motion },
            Symbol::FoldUnfold { line, mountain: false, motion },
            Symbol::InsideReverse { line, push, motion },
            Symbol::OutsideReverse { line, motion },
            Symbol::Squash { line, push, motion },
            Symbol::Petal { line, sides: vec![line], motion },
            Symbol::Sink { line, push, open: true },
            Symbol::RabbitEar { valleys: vec![line, line], mountain: Some(line), motion },
            Symbol::Crimp { mountain: line, valley: line, motion },
            Symbol::Pleat { mountain: line, valley: line, motion },
            Symbol::TurnOver { axis: TurnAxis::Vertical },
            Symbol::Rotate { degrees: 90.0 },
            Symbol::Pin { at: push },
            Symbol::Pull { from: push, to: DVec2::ONE },
            Symbol::Repeat { motion, times: 2, behind: true },
        ]
    }

    #[test]
    fn every_symbol_draws_in_its_own_group() {
        let symbols = all_symbols();
        let (shapes, texts) = symbol_shapes(&symbols, &frame(), DVec2::splat(0.5));
        for (index, s) in symbols.iter().enumerate() {
            let group = Group::Symbol { kind: s.kind(), index };
            assert!(shapes.iter().any(|sh| sh.group == group), "{:?} draws nothing", s.kind());
        }
        assert_eq!(texts.len(), 1, "the rotate symbol says its angle");
        assert!(texts[0].text.starts_with("90"));
    }

    #[test]
    fn the_arrow_bulges_away_from_the_centre_and_keeps_its_ends() {
        let m = Motion { from: DVec2::new(1.0, 0.0), to: DVec2::new(0.7, 0.7) };
        let [a, c1, _, b] = arc_world(&m, DVec2::splat(0.5));
        assert_eq!((a, b), (m.from, m.to));
        assert!((c1 - DVec2::splat(0.5)).length() > ((a + b) / 2.0 - DVec2::splat(0.5)).length());
    }
}
