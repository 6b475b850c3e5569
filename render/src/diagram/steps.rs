//! From a document to diagram steps: its script replayed op by op on a working document; each op's symbols found
//! by comparing the model before and after it (a fold-and-unfold is folded on the side and undone to see where
//! its flap lands).

use glam::{DVec2, DVec3};
use kamiori_core::{Document, EdgeKind, Model, Op, Script};

use super::scene::{View, model_drawing};
use super::{DiagramError, Drawing, Motion, Segment, Symbol};

/// A vertex that moved less than this (times the sheet size) stayed (on a fold's hinge).
const STAYED: f64 = 1e-6;
/// The moving point: the far vertices of the flap within this fraction of the farthest one's distance from the
/// hinge, averaged (one corner, or the middle of a far edge).
const FAR_FRACTION: f64 = 0.02;
/// Two lines within this (times the sheet size) of each other are one line.
const SAME_LINE: f64 = 1e-6;

/// One step of the instructions: its number (from 1), its title, what it shows, and its picture (the model as it
/// stood before the step, with the symbols).
#[derive(Clone, Debug)]
pub struct DiagramStep {
    pub number: usize,
    pub title: String,
    pub symbols: Vec<Symbol>,
    /// The model before the step.
    pub model: Model,
    pub drawing: Drawing,
}

/// Every step's diagram and a picture of the finished model.
#[derive(Clone, Debug)]
pub struct Diagrams {
    pub steps: Vec<DiagramStep>,
    pub finished: Drawing,
}

/// Diagram steps of a document's recorded steps. The script is replayed (it replayed once already, so a failure
/// here is an internal error).
pub fn diagram_steps(doc: &Document) -> Result<Diagrams, DiagramError> {
    let script = doc.script();
    let mut work = empty_like(script)?;
    work.set_params(*doc.params());
    let (paper, thickness) = (script.paper.clone(), work.thickness());
    let mut steps = Vec::with_capacity(script.steps.len());
    for (s, step) in script.steps.iter().enumerate() {
        let before = work.model().clone();
        work.begin_step(&step.title);
        let symbols = symbols_for_ops(&mut work, &step.ops).map_err(|(o, message)| DiagramError::Replay {
            step: s + 1,
            op: o + 1,
            name: step.ops[o].name(),
            message,
        })?;
        let drawing = model_drawing(&before, &paper, thickness, &symbols, View::Top);
        steps.push(DiagramStep { number: s + 1, title: step.title.clone(), symbols, model: before, drawing });
    }
    let finished = model_drawing(work.model(), &paper, thickness, &[], View::Top);
    Ok(Diagrams { steps, finished })
}

/// A document with the script's paper, solver and thickness and no steps.
fn empty_like(script: &Script) -> Result<Document, DiagramError> {
    let mut empty = script.clone();
    empty.steps.clear();
    Document::from_script(&empty).map_err(|e| DiagramError::Paper(e.to_string()))
}

/// Applies `ops` to `work` (in its current step) and returns the symbols they make; on failure, the index of the
/// op that failed and why. A crease whose line a later fold of the same ops folds along shows as that fold only.
pub fn symbols_for_ops(work: &mut Document, ops: &[Op]) -> Result<Vec<Symbol>, (usize, String)> {
    let mut symbols: Vec<Symbol> = Vec::new();
    for (o, op) in ops.iter().enumerate() {
        let fail = |e: kamiori_core::OpError| (o, e.to_string());
        let size = work.model().mesh.size();
        match op {
            Op::Crease { .. } => {
                let edges_before = work.model().mesh.edge_count();
                let [from, to] = work.model().crease_stroke(op).map_err(fail)?;
                work.apply(op.clone()).map_err(fail)?;
                let line = new_crease_line(work.model(), edges_before, from, to);
                symbols.extend(line.map(|line| Symbol::Crease { line }));
            }
            Op::Fold { at, angle, axis, layers, unfold } => {
                let before = work.model().mesh.world_positions();
                let after = if *unfold {
                    // Fold on the side to see the landing, then undo it and record the op as it is.
                    let folded = Op::Fold { at: *at, angle: *angle, axis: *axis, layers: *layers, unfold: false };
                    let (steps, title) = (work.steps().len(), work.steps().last().map(|s| s.title.clone()));
                    work.apply(folded).map_err(fail)?;
                    let after = work.model().mesh.world_positions();
                    work.undo();
                    if work.steps().len() < steps {
                        work.begin_step(title.as_deref().unwrap_or("Step"));
                    }
                    work.apply(op.clone()).map_err(fail)?;
                    after
                } else {
                    work.apply(op.clone()).map_err(fail)?;
                    work.model().mesh.world_positions()
                };
                let Some((line, motion)) = fold_motion(work.model(), &before, &after, size) else {
                    continue;
                };
                symbols.retain(|s| !matches!(s, Symbol::Crease { line: c } if line.collinear(c, SAME_LINE * size)));
                let mountain = *angle < 0.0;
                symbols.push(match (*unfold, mountain) {
                    (true, _) => Symbol::FoldUnfold { line, mountain, motion },
                    (false, false) => Symbol::ValleyFold { line, motion },
                    (false, true) => Symbol::MountainFold { line, motion },
                });
            }
            Op::TurnOver { axis } => {
                work.apply(op.clone()).map_err(fail)?;
                symbols.push(Symbol::TurnOver { axis: *axis });
            }
            Op::RotateModel { degrees } => {
                work.apply(op.clone()).map_err(fail)?;
                symbols.push(Symbol::Rotate { degrees: *degrees });
            }
            Op::Pin { at } => {
                work.apply(op.clone()).map_err(fail)?;
                symbols.push(Symbol::Pin { at: DVec2::from(*at) });
            }
            Op::Drag { at, to } => {
                work.apply(op.clone()).map_err(fail)?;
                symbols.push(Symbol::Pull { from: DVec2::from(*at), to: DVec3::from(*to).truncate() });
            }
            Op::Unpin { .. } | Op::UnpinAll | Op::Settle { .. } => {
                work.apply(op.clone()).map_err(fail)?;
            }
            _ => {
                let before = work.model().mesh.world_positions();
                work.apply(op.clone()).map_err(fail)?;
                let after = work.model().mesh.world_positions();
                if let Some((line, motion)) = fold_motion(work.model(), &before, &after, size) {
                    symbols.retain(|s| !matches!(s, Symbol::Crease { line: c } if line.collinear(c, SAME_LINE * size)));
                    symbols.push(named_symbol(op, line, motion));
                }
            }
        }
    }
    Ok(symbols)
}

/// The symbol of a named fold (script version 2), given its hinge line and moving point.
fn named_symbol(op: &Op, line: Segment, motion: Motion) -> Symbol {
    let second = |from: [f64; 2], to: [f64; 2], at: [f64; 2], width: f64| {
        let (a, b, at) = (DVec2::from(from), DVec2::from(to), DVec2::from(at));
        let mut n = (b - a).normalize_or_zero().perp();
        if n.dot(at - a) < 0.0 {
            n = -n;
        }
        Segment::new(a + n * width, b + n * width)
    };
    match *op {
        Op::Mountain { .. } => Symbol::MountainFold { line, motion },
        Op::Reverse { at, kind: kamiori_core::ReverseKind::Inside, .. } => {
            Symbol::InsideReverse { line, push: DVec2::from(at), motion }
        }
        Op::Reverse { .. } => Symbol::OutsideReverse { line, motion },
        Op::Squash { at, .. } => Symbol::Squash { line, push: DVec2::from(at), motion },
        Op::Petal { .. } => Symbol::Petal { line, sides: Vec::new(), motion },
        Op::Sink { at, kind, .. } => {
            Symbol::Sink { line, push: DVec2::from(at), open: kind == kamiori_core::SinkKind::Open }
        }
        Op::RabbitEar { .. } => Symbol::RabbitEar { valleys: vec![line], mountain: None, motion },
        Op::Crimp { from, to, at, width, .. } => {
            Symbol::Crimp { valley: line, mountain: second(from, to, at, width), motion }
        }
        Op::Pleat { from, to, at, width } => {
            Symbol::Pleat { valley: line, mountain: second(from, to, at, width), motion }
        }
        _ => Symbol::ValleyFold { line, motion },
    }
}

/// The extent of the creases a stroke just made (edges from index `edges_before` on), along the stroke.
fn new_crease_line(model: &Model, edges_before: usize, from: DVec2, to: DVec2) -> Option<Segment> {
    let mesh = &model.mesh;
    let dir = (to - from).normalize_or_zero();
    // New creases on the stroke's line (a stroke also splits the creases it crosses: those halves are not it).
    let on_line = |p: DVec2| (p - from).perp_dot(dir).abs() <= SAME_LINE * mesh.size();
    let ends: Vec<DVec2> = mesh
        .edges()
        .skip(edges_before)
        .filter(|(_, e)| e.kind == EdgeKind::Crease)
        .map(|(_, e)| e.ends.map(|v| mesh.vertex(v).world.truncate()))
        .filter(|ends| ends.iter().all(|&p| on_line(p)))
        .flatten()
        .collect();
    extent_along(&ends, from, dir)
}

/// The two points of `pts` farthest apart along `dir` (through `origin`), as a segment.
fn extent_along(pts: &[DVec2], origin: DVec2, dir: DVec2) -> Option<Segment> {
    if dir == DVec2::ZERO || pts.is_empty() {
        return None;
    }
    let t = |p: &DVec2| (*p - origin).dot(dir);
    let lo = pts.iter().min_by(|a, b| t(a).total_cmp(&t(b)))?;
    let hi = pts.iter().max_by(|a, b| t(a).total_cmp(&t(b)))?;
    (lo.distance(*hi) > 0.0).then(|| Segment::new(*lo, *hi))
}

/// A fold's line and arrow from the positions before and after it (world, per vertex of `model`'s mesh, which is
/// the mesh after the fold: vertices are only ever added, so ids agree): the hinge is where the moved faces'
/// vertices that stayed lie; the moving point is the far edge of the flap (the flap's vertices farthest from the
/// hinge, averaged: a rigid turn keeps an average of points an average), from where it was to where it landed.
///
/// Any op that turns a flap about a line gives its symbol this way: a named fold (`valley`, `mountain`, `reverse`,
/// `squash`, `petal`, ...) is applied, then `fold_motion(work.model(), &before, &after, size)` gives the `line` and
/// `motion` of its [`Symbol`] variant (`push` is its `at`).
pub fn fold_motion(model: &Model, before: &[DVec3], after: &[DVec3], size: f64) -> Option<(Segment, Motion)> {
    let mesh = &model.mesh;
    let n = before.len().min(after.len());
    let moved: Vec<bool> = (0..n).map(|i| before[i].distance(after[i]) > STAYED * size).collect();
    let mut hinge = Vec::new();
    let mut flap = Vec::new();
    for (_, face) in mesh.faces() {
        let ids: Vec<usize> = face.vertices.iter().map(|v| v.index()).filter(|&i| i < n).collect();
        if !ids.iter().any(|&i| moved[i]) {
            continue;
        }
        for i in ids {
            if moved[i] { flap.push(i) } else { hinge.push(before[i].truncate()) }
        }
    }
    flap.sort_unstable();
    flap.dedup();
    let origin = *hinge.first()?;
    let far_hinge = hinge.iter().copied().max_by(|a, b| a.distance(origin).total_cmp(&b.distance(origin)))?;
    let dir = (far_hinge - origin).normalize_or_zero();
    let line = extent_along(&hinge, origin, dir)?;
    let distance = |i: usize| (before[i].truncate() - origin).perp_dot(dir).abs();
    let far = flap.iter().map(|&i| distance(i)).fold(0.0, f64::max);
    if far <= 0.0 {
        return None;
    }
    let picked: Vec<usize> = flap.into_iter().filter(|&i| distance(i) >= far * (1.0 - FAR_FRACTION)).collect();
    let mean = |p: &[DVec3]| picked.iter().map(|&i| p[i].truncate()).sum::<DVec2>() / picked.len() as f64;
    Some((line, Motion { from: mean(before), to: mean(after) }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamiori_core::TurnAxis;

    fn steps_of(ops: &str) -> Diagrams {
        let text = format!(
            r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }},
                 "steps": [ {{ "title": "one", "ops": [ {ops} ] }} ] }}"#
        );
        let script = Script::parse(&text).expect("script parses");
        diagram_steps(&Document::from_script(&script).expect("replays")).expect("diagrams")
    }

    fn near(a: DVec2, b: DVec2) -> bool {
        a.distance(b) < 1e-9
    }

    const HALF: &str = r#"{ "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] }"#;

    #[test]
    fn a_valley_fold_gives_its_line_and_an_arrow_from_the_far_edge_to_where_it_lands() {
        let d = steps_of(&format!(r#"{HALF}, {{ "op": "fold", "at": [0.5, 0.9], "angle": 180 }}"#));
        let [Symbol::ValleyFold { line, motion }] = d.steps[0].symbols.as_slice() else {
            panic!("{:?}", d.steps[0].symbols)
        };
        assert!(line.collinear(&Segment::new(DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5)), 1e-9));
        assert!((line.length() - 1.0).abs() < 1e-9);
        assert!(near(motion.from, DVec2::new(0.5, 1.0)), "{motion:?}");
        assert!(near(motion.to, DVec2::new(0.5, 0.0)), "{motion:?}");
    }

    #[test]
    fn a_mountain_fold_gives_the_mountain_symbol() {
        let d = steps_of(&format!(r#"{HALF}, {{ "op": "fold", "at": [0.5, 0.9], "angle": -180 }}"#));
        let [Symbol::MountainFold { motion, .. }] = d.steps[0].symbols.as_slice() else {
            panic!("{:?}", d.steps[0].symbols)
        };
        assert!(near(motion.from, DVec2::new(0.5, 1.0)) && near(motion.to, DVec2::new(0.5, 0.0)), "{motion:?}");
    }

    #[test]
    fn fold_and_unfold_shows_where_the_flap_would_land_and_leaves_the_paper_flat() {
        let d = steps_of(&format!(r#"{HALF}, {{ "op": "fold", "at": [0.2, 0.1], "angle": 180, "unfold": true }}"#));
        let [Symbol::FoldUnfold { mountain: false, motion, .. }] = d.steps[0].symbols.as_slice() else {
            panic!("{:?}", d.steps[0].symbols)
        };
        assert!(near(motion.from, DVec2::new(0.5, 0.0)) && near(motion.to, DVec2::new(0.5, 1.0)), "{motion:?}");
    }

    #[test]
    fn a_partial_fold_lands_where_the_turn_takes_the_far_edge() {
        // 90 degrees toward the viewer: the top edge stands over the crease.
        let d = steps_of(&format!(r#"{HALF}, {{ "op": "fold", "at": [0.5, 0.9], "angle": 90 }}"#));
        let [Symbol::ValleyFold { motion, .. }] = d.steps[0].symbols.as_slice() else { panic!() };
        assert!(near(motion.to, DVec2::new(0.5, 0.5)), "{motion:?}");
    }

    #[test]
    fn a_crease_alone_shows_its_line_across_the_paper() {
        let d = steps_of(HALF);
        let [Symbol::Crease { line }] = d.steps[0].symbols.as_slice() else { panic!() };
        assert!((line.length() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn turn_over_rotate_pin_and_pull_give_their_symbols() {
        let d = steps_of(
            r#"{ "op": "turn_over", "axis": "horizontal" }, { "op": "rotate_model", "degrees": 45 },
               { "op": "pin", "at": [0.5, 0.5] }, { "op": "unpin_all" },
               { "op": "drag", "at": [0.2, 0.2], "to": [0.3, 0.4, 0.0] }, { "op": "settle", "steps": 1 }"#,
        );
        let s = &d.steps[0].symbols;
        assert_eq!(s.len(), 4, "{s:?}");
        assert_eq!(s[0], Symbol::TurnOver { axis: TurnAxis::Horizontal });
        assert_eq!(s[1], Symbol::Rotate { degrees: 45.0 });
        assert_eq!(s[2], Symbol::Pin { at: DVec2::new(0.5, 0.5) });
        assert_eq!(s[3], Symbol::Pull { from: DVec2::new(0.2, 0.2), to: DVec2::new(0.3, 0.4) });
    }

    #[test]
    fn each_step_draws_the_model_before_it_and_the_last_drawing_the_finished_model() {
        let d = steps_of(&format!(r#"{HALF}, {{ "op": "fold", "at": [0.5, 0.9], "angle": 180 }}"#));
        assert_eq!(d.steps[0].model.mesh.face_count(), 1, "before the step: the flat sheet");
        assert_eq!(d.steps[0].drawing.symbol_kinds(), vec![super::super::SymbolKind::ValleyFold]);
        assert!(d.finished.symbol_kinds().is_empty());
    }
}
