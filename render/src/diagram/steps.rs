//! From a document to diagram steps: its script replayed op by op on a working document; each op's symbols found
//! by comparing the model before and after it (a fold-and-unfold is folded on the side and undone to see where
//! its flap lands).

use glam::{DVec2, DVec3};
use kamiori_core::{Document, EdgeKind, Model, Op, Script, ScriptStep, StepView, TurnAxis, positions_in};

use super::scene::{View, model_drawing, step_drawing};
use super::view_choice::chosen_view;
use super::{DiagramError, Drawing, Motion, Segment, Symbol};

/// A vertex that moved less than this (times the sheet size) stayed (on a fold's hinge).
const STAYED: f64 = 1e-6;
/// The moving point: the far vertices of the flap within this fraction of the farthest one's distance from the
/// hinge, averaged (one corner, or the middle of a far edge).
const FAR_FRACTION: f64 = 0.02;
/// Two lines within this (times the sheet size) of each other are one line.
const SAME_LINE: f64 = 1e-6;
/// Two ops' coordinates within this (times the sheet size) are the same point (a step repeated behind).
const SAME_POINT: f64 = 1e-6;
/// The repeat-behind arrow: this long (times the model's size), beside the repeated step's first symbol.
const REPEAT_ARROW: f64 = 0.18;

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
    /// Set on a "turn over" step and the step after it when that step repeats, behind, the step before the turn
    /// over (its index from 0 in `Diagrams::steps`): that step shows the repeat-behind symbol, sheets leave these
    /// two out.
    pub repeated_in: Option<usize>,
}

/// Every step's diagram and a picture of the finished model.
#[derive(Clone, Debug)]
pub struct Diagrams {
    pub steps: Vec<DiagramStep>,
    pub finished: Drawing,
    /// The side each recorded step is seen from (its own view, else the one chosen: `view_choice`), one per step.
    pub sides: Vec<View>,
}

impl Diagrams {
    /// The steps a sheet shows: all but those drawn as a repeat behind.
    pub fn shown(&self) -> impl Iterator<Item = &DiagramStep> {
        self.steps.iter().filter(|s| s.repeated_in.is_none())
    }
}

/// Diagram steps of a document's recorded steps. The script is replayed (it replayed once already, so a failure
/// here is an internal error).
pub fn diagram_steps(doc: &Document) -> Result<Diagrams, DiagramError> {
    diagram_steps_with_progress(doc, &mut |_, _| true)
}

/// [`diagram_steps`], calling `progress(steps done, steps)` before each step and once at the end; it returning
/// false stops with [`DiagramError::Cancelled`] (a long export's progress bar and cancel button).
pub fn diagram_steps_with_progress(
    doc: &Document,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Diagrams, DiagramError> {
    let script = doc.script();
    let mut work = empty_like(script)?;
    work.set_params(*doc.params());
    let (paper, thickness) = (script.paper.clone(), work.thickness());
    let mut steps = Vec::with_capacity(script.steps.len());
    // The side each step is seen from (its own view, else chosen: `view_choice`).
    let mut views: Vec<View> = Vec::with_capacity(script.steps.len());
    for (s, step) in script.steps.iter().enumerate() {
        if !progress(s, script.steps.len()) {
            return Err(DiagramError::Cancelled);
        }
        let before = work.model().clone();
        work.begin_step(&step.title);
        let symbols = symbols_for_ops(&mut work, &step.ops).map_err(|(o, message)| DiagramError::Replay {
            step: s + 1,
            op: o + 1,
            name: step.ops[o].name(),
            message,
        })?;
        let previous = views.last().copied().unwrap_or_default();
        let view = match step.view {
            Some(view) => drawing_view(view),
            None => chosen_view(&before, work.model(), thickness, previous).unwrap_or(previous),
        };
        views.push(view);
        let drawing = step_drawing(&before, &paper, thickness, &symbols, &step.notes, view);
        steps.push(DiagramStep {
            number: s + 1,
            title: step.title.clone(),
            symbols,
            model: before,
            drawing,
            repeated_in: None,
        });
    }
    mark_turns_of_view(&script.steps, &mut steps, &views, &paper, thickness);
    mark_repeats_behind(&script.steps, &mut steps, &views, &paper, thickness);
    if !progress(script.steps.len(), script.steps.len()) {
        return Err(DiagramError::Cancelled);
    }
    let finished = model_drawing(work.model(), &paper, thickness, &[], View::Top);
    Ok(Diagrams { steps, finished, sides: views })
}

/// The diagram view of a step's view: an iso step is drawn from the top (diagrams are flat).
fn drawing_view(view: StepView) -> View {
    match view {
        StepView::Bottom => View::Bottom,
        _ => View::Top,
    }
}

/// A step seen from another side than the step before it: the reader turns the paper over between them, so the
/// step before gets the turn-over symbol (about the vertical axis: a bottom view is drawn mirrored in x) unless it
/// has one.
fn mark_turns_of_view(
    script: &[ScriptStep],
    steps: &mut [DiagramStep],
    views: &[View],
    paper: &kamiori_core::PaperSpec,
    thickness: f64,
) {
    for k in 1..steps.len() {
        let host = &mut steps[k - 1];
        if views[k] != views[k - 1] && !host.symbols.iter().any(|s| matches!(s, Symbol::TurnOver { .. })) {
            host.symbols.push(Symbol::TurnOver { axis: TurnAxis::Vertical });
            host.drawing =
                step_drawing(&host.model, paper, thickness, &host.symbols, &script[k - 1].notes, views[k - 1]);
        }
    }
}

/// Finds steps k that repeat step k - 2 behind (step k - 1 only turns the model over; step k's ops are step
/// k - 2's, or their mirror image across the turn's axis): step k - 2 gets the repeat-behind symbol, steps k - 1
/// and k are marked as drawn in it, and the shown steps are numbered again from 1.
fn mark_repeats_behind(
    script: &[ScriptStep],
    steps: &mut [DiagramStep],
    views: &[View],
    paper: &kamiori_core::PaperSpec,
    thickness: f64,
) {
    let mut k = 2;
    while k < script.len() {
        let turns = !script[k - 1].ops.is_empty() && script[k - 1].ops.iter().all(|o| matches!(o, Op::TurnOver { .. }));
        let model = &steps[k].model;
        let size = model.mesh.size();
        let axis_x = model.centre().x;
        if turns
            && steps[k - 2].repeated_in.is_none()
            && !script[k].ops.is_empty()
            && repeats(&script[k - 2].ops, &script[k].ops, axis_x, SAME_POINT * size)
        {
            let anchor = steps[k - 2].symbols.iter().flat_map(|s| s.anchor_points()).last();
            let from = anchor.unwrap_or_else(|| model.centre().truncate());
            let extent = model_extent(&steps[k - 2].model);
            let motion = Motion { from, to: from + DVec2::new(REPEAT_ARROW * extent, -REPEAT_ARROW * extent) };
            let host = &mut steps[k - 2];
            host.symbols.push(Symbol::Repeat { motion, times: 1, behind: true });
            host.drawing =
                step_drawing(&host.model, paper, thickness, &host.symbols, &script[k - 2].notes, views[k - 2]);
            steps[k - 1].repeated_in = Some(k - 2);
            steps[k].repeated_in = Some(k - 2);
            k += 3;
        } else {
            k += 1;
        }
    }
    let mut number = 0;
    for s in 0..steps.len() {
        steps[s].number = match steps[s].repeated_in {
            None => {
                number += 1;
                number
            }
            Some(host) => steps[host].number,
        };
    }
}

/// The longer side of the model's bounding box in (x, y).
fn model_extent(model: &Model) -> f64 {
    let (lo, hi) = model
        .mesh
        .vertices()
        .map(|(_, v)| v.world.truncate())
        .fold((DVec2::MAX, DVec2::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)));
    (hi - lo).max_element().max(0.0)
}

/// Whether `again` is `first` (same ops, the same coordinates) or its mirror image across the vertical line
/// x = `axis_x` (what a turn over about that line makes of a fold on the other side), to `eps`.
fn repeats(first: &[Op], again: &[Op], axis_x: f64, eps: f64) -> bool {
    let as_json = |ops: &[Op]| serde_json::to_value(ops).ok();
    let (Some(a), Some(b)) = (as_json(first), as_json(again)) else { return false };
    same_json(&a, &b, None, eps) || same_json(&a, &b, Some(axis_x), eps)
}

/// Compares two ops' JSON: numbers to `eps`; with `mirror_x`, every point ([x, y] or [x, y, z]) of `a` mirrored
/// across x = `mirror_x` first.
fn same_json(a: &serde_json::Value, b: &serde_json::Value, mirror_x: Option<f64>, eps: f64) -> bool {
    use serde_json::Value;
    match (a, b) {
        (Value::Array(pa), Value::Array(pb)) if pa.len() == pb.len() && is_point(pa) && is_point(pb) => {
            pa.iter().zip(pb).enumerate().all(|(i, (x, y))| {
                let (x, y) = (x.as_f64().unwrap_or(f64::NAN), y.as_f64().unwrap_or(f64::NAN));
                let x = match mirror_x {
                    Some(m) if i == 0 => 2.0 * m - x,
                    _ => x,
                };
                (x - y).abs() <= eps
            })
        }
        (Value::Array(pa), Value::Array(pb)) => {
            pa.len() == pb.len() && pa.iter().zip(pb).all(|(x, y)| same_json(x, y, mirror_x, eps))
        }
        (Value::Object(oa), Value::Object(ob)) => {
            oa.len() == ob.len() && oa.iter().all(|(k, v)| ob.get(k).is_some_and(|w| same_json(v, w, mirror_x, eps)))
        }
        (Value::Number(x), Value::Number(y)) => {
            (x.as_f64().unwrap_or(f64::NAN) - y.as_f64().unwrap_or(f64::NAN)).abs() <= eps
        }
        _ => a == b,
    }
}

fn is_point(values: &[serde_json::Value]) -> bool {
    (2..=3).contains(&values.len()) && values.iter().all(serde_json::Value::is_number)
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
                // A named fold makes its own creases: their vertices were where the faces they cut lay.
                let mesh_before = work.model().mesh.clone();
                work.apply(op.clone()).map_err(fail)?;
                let before = positions_in(&work.model().mesh, &mesh_before);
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

    #[test]
    fn a_step_seen_from_below_draws_its_valley_as_a_mountain_and_the_step_before_says_turn_over() {
        let text = r#"{ "format": "kamiori-script", "version": 2, "paper": { "shape": "square" },
            "steps": [
              { "title": "crease", "ops": [ { "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] } ] },
              { "title": "fold from below", "view": "bottom",
                "ops": [ { "op": "valley", "from": [0.5, 0.0], "to": [0.5, 1.0], "at": [0.8, 0.7] } ] },
              { "title": "again", "ops": [ { "op": "valley", "from": [0.0, 0.8], "to": [0.2, 1.0], "at": [0.05, 0.95] } ] }
            ] }"#;
        let script = Script::parse(text).expect("script parses");
        let d = diagram_steps(&Document::from_script(&script).expect("replays")).expect("diagrams");
        use super::super::SymbolKind;
        assert_eq!(d.steps[0].drawing.symbol_kinds(), vec![SymbolKind::Crease, SymbolKind::TurnOver]);
        // Folded toward the top, seen from below: away from the reader.
        assert!(
            matches!(d.steps[1].symbols.as_slice(), [Symbol::ValleyFold { .. }, Symbol::TurnOver { .. }]),
            "data stay as seen from the top"
        );
        assert_eq!(d.steps[1].drawing.symbol_kinds(), vec![SymbolKind::MountainFold, SymbolKind::TurnOver]);
        // The third step sets no view; it folds a corner of the layer the second step folded over, on top and
        // hidden from below: it is seen from the top again, so the second step ends with a turn over too.
        assert_eq!(d.steps[2].drawing.symbol_kinds(), vec![SymbolKind::ValleyFold]);
    }

    #[test]
    fn named_folds_on_lines_not_yet_creased_show_their_symbols() {
        // Each fold of this sample makes its own crease (the hinge's vertices are new): the symbols must still come.
        let script = Script::parse(include_str!("../../../assets/scripts/kite-reverse-folds.json")).expect("parses");
        let d = diagram_steps(&Document::from_script(&script).expect("replays")).expect("diagrams");
        use super::super::SymbolKind::*;
        let kinds: Vec<_> = d.steps.iter().map(|s| s.drawing.symbol_kinds()).collect();
        assert_eq!(
            kinds,
            vec![vec![Crease], vec![ValleyFold], vec![ValleyFold], vec![InsideReverse], vec![OutsideReverse]]
        );
    }
}
