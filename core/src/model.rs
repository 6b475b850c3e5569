//! The state an operation changes: the mesh, the pins and the solver's velocities; and how each op changes it.

use std::collections::BTreeSet;

use glam::{DVec2, DVec3};
use thiserror::Error;

use crate::collapse::{CollapseError, collapse};
use crate::contact::{Contact, check_sweep};
use crate::crease::{CreaseError, cut};
use crate::fold::{FoldError, FoldPlan, Rotation, flips, landing, plan_fold, rotate};
use crate::geometry::axioms::{AxiomError, FoldLine, axiom_fold, axiom_folds};
use crate::geometry::in_convex;
use crate::geometry::tolerance::{AXIOM_EPS, DRAG_REACHED, DRAG_RIGID, FOLDED_ONTO_COS, PIN_PICK_RADIUS, WELD_EPS};
use crate::layers::{Stacking, restack, stacking};
use crate::limits::{self, MAX_FACES, MAX_SETTLE_STEPS, TooLarge};
use crate::mesh::pick::{Hit, pick_top};
use crate::mesh::{FaceId, Mesh, MeshError, VertexId};
use crate::named::{NamedFold, NamedFoldError, fold_named};
use crate::op::{Op, TurnAxis};
use crate::solver::kinematic::{self, KinematicParams, PointGoal};
use crate::solver::{DragTarget, SolverError, SolverMode, SolverParams, settle, settle_in};

/// A finger holding the paper: the material point under it and the face around it keep their place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pin {
    /// The held material point, in sheet space.
    pub sheet: DVec2,
    /// Where it is, in world space.
    pub world: DVec3,
}

/// The paper as it is now.
#[derive(Clone, Debug)]
pub struct Model {
    pub mesh: Mesh,
    pub pins: Vec<Pin>,
    /// Per-vertex velocities of the `furuta2006` solver (zero for the default solver).
    pub velocities: Vec<DVec3>,
}

/// What a successful operation has to say (a drag that fell short, a settle that ran out of steps).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OpReport {
    pub notes: Vec<String>,
    /// For a drag: how far the material point stayed from its target.
    pub drag_shortfall: Option<f64>,
    /// For a collapse: how many flat states its pattern has (where the layer solver ran).
    pub flat_states: Option<usize>,
}

/// A drag whose result is not rigid to [`DRAG_RIGID`] is retried with a nearer goal at most this many times (each
/// halving the way).
const DRAG_BISECTIONS: usize = 6;
/// A pull with the default solver takes at most this many kinematic steps (one frame's budget).
pub const PULL_STEPS: usize = 30;
/// The `furuta2006` fold drives the touched face in increments of this many degrees ...
const FURUTA_INCREMENT_DEG: f64 = 2.0;
/// ... with this many solver steps after each.
const FURUTA_STEPS_PER_INCREMENT: usize = 20;

/// Settings an operation runs under.
#[derive(Clone, Copy, Debug)]
pub struct OpContext<'a> {
    pub mode: SolverMode,
    pub params: &'a SolverParams,
    /// The step (0-based) new creases are recorded in.
    pub step: usize,
    /// The paper's thickness (sheet units): how far apart stacked layers lie for contact.
    pub thickness: f64,
}

impl Model {
    /// The flat sheet.
    pub fn new(mesh: Mesh) -> Self {
        let velocities = vec![DVec3::ZERO; mesh.vertex_count()];
        Self { mesh, pins: Vec::new(), velocities }
    }

    /// The layers of the paper as it lies now (see [`crate::layers`]).
    pub fn stacking(&self) -> Stacking {
        let stacks: Vec<i64> = self.mesh.faces().map(|(_, f)| f.stack).collect();
        stacking(&self.mesh, &self.mesh.world_positions(), &stacks)
    }

    /// Faces held by pins (every face whose sheet outline contains a pinned point).
    pub fn pinned_faces(&self) -> BTreeSet<FaceId> {
        let eps = WELD_EPS * self.mesh.size();
        let mut held = BTreeSet::new();
        for pin in &self.pins {
            held.extend(self.mesh.face_ids().filter(|&f| in_convex(&self.mesh.face_sheet(f), pin.sheet, eps)));
        }
        held
    }

    /// Per vertex: whether a pin holds it.
    pub fn held_vertices(&self) -> Vec<bool> {
        let mut held = vec![false; self.mesh.vertex_count()];
        for f in self.pinned_faces() {
            for v in &self.mesh.face(f).vertices {
                held[v.index()] = true;
            }
        }
        held
    }

    /// Applies one op. On error the model may be half-changed: callers apply to a copy (see `Document::apply`).
    pub fn apply(&mut self, op: &Op, cx: OpContext) -> Result<OpReport, OpError> {
        let report = match *op {
            Op::Crease { layers, .. } => {
                let [from, to] = self.crease_stroke(op)?;
                cut(&mut self.mesh, from, to, layers, cx.step)?;
                OpReport::default()
            }
            Op::Fold { at, angle, axis, layers, unfold } => {
                let axis = axis.map(|[a, b]| [DVec2::from(a), DVec2::from(b)]);
                let plan = plan_fold(&self.mesh, finite2(at, "`at`")?, axis, layers, &self.pinned_faces())?;
                if !angle.is_finite() {
                    return Err(FoldError::BadAngle.into());
                }
                let angle = limits::clamp_fold_angle(angle);
                if unfold {
                    // Folded and returned: the paper must have been able to make the fold.
                    check_sweep(&self.mesh, &plan, angle.to_radians())?;
                } else {
                    self.fold(&plan, angle.to_radians(), cx)?;
                }
                OpReport::default()
            }
            Op::TurnOver { axis } => {
                self.turn_over(axis);
                OpReport::default()
            }
            Op::RotateModel { degrees } => {
                if !degrees.is_finite() {
                    return Err(OpError::NotFinite("`degrees`"));
                }
                self.rotate_in_view(degrees.to_radians());
                OpReport::default()
            }
            Op::Pin { at } => self.pin(finite2(at, "`at`")?)?,
            Op::Unpin { at } => self.unpin(finite2(at, "`at`")?)?,
            Op::UnpinAll => {
                self.pins.clear();
                OpReport::default()
            }
            Op::Drag { at, to } => self.drag(finite2(at, "`at`")?, finite3(to)?, cx)?,
            Op::Settle { steps } => {
                let steps = steps.unwrap_or(cx.params.max_settle_steps);
                limits::check("settle steps", steps, MAX_SETTLE_STEPS)?;
                self.settle(steps, cx)?
            }
            Op::Collapse { percent, state } => {
                let done = collapse(&mut self.mesh, percent, state, cx.params)?;
                self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
                OpReport { notes: done.notes, flat_states: done.states, ..OpReport::default() }
            }
            _ => {
                let fold = named_fold(op)?;
                let pins: Vec<DVec2> = self.pins.iter().map(|p| p.sheet).collect();
                fold_named(&mut self.mesh, &pins, &fold, cx.step)?;
                self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
                OpReport::default()
            }
        };
        // Checked after the op (which splits each face at most once): the next op starts from a bounded mesh.
        limits::check("faces", self.mesh.face_count(), MAX_FACES)?;
        self.velocities.resize(self.mesh.vertex_count(), DVec3::ZERO);
        self.refresh_pins();
        Ok(report)
    }

    /// The stroke a crease op cuts along: its `from`-`to`, or its axiom's line, running past the paper's edges.
    pub fn crease_stroke(&self, op: &Op) -> Result<[DVec2; 2], OpError> {
        let Op::Crease { from, to, axiom, points, lines, solution, .. } = op else {
            return Err(OpError::CreaseFields("only a crease has a stroke"));
        };
        match (axiom, from, to) {
            (None, Some(from), Some(to)) if points.is_empty() && lines.is_empty() && solution.is_none() => {
                Ok([DVec2::from(*from), DVec2::from(*to)])
            }
            (None, Some(_), Some(_)) => Err(OpError::CreaseFields("`points`, `lines` and `solution` need an `axiom`")),
            (None, _, _) => Err(OpError::CreaseFields("a crease needs `from` and `to`, or an `axiom`")),
            (Some(_), None, None) => {
                let points: Vec<DVec2> = points.iter().map(|&p| DVec2::from(p)).collect();
                let lines: Vec<[DVec2; 2]> = lines.iter().map(|&[a, b]| [DVec2::from(a), DVec2::from(b)]).collect();
                let eps = AXIOM_EPS * self.mesh.size();
                let line = axiom_fold(*axiom.as_ref().unwrap_or(&0), &points, &lines, solution.unwrap_or(0), eps)?;
                Ok(self.across_paper(&line))
            }
            (Some(_), _, _) => {
                Err(OpError::CreaseFields("a crease with an `axiom` takes `points` and `lines`, not `from` and `to`"))
            }
        }
    }

    /// Every line axiom `axiom` gives for these world points and lines, in `geometry::axioms`' order.
    pub fn axiom_lines(&self, axiom: u64, points: &[DVec2], lines: &[[DVec2; 2]]) -> Result<Vec<FoldLine>, OpError> {
        Ok(axiom_folds(axiom, points, lines, AXIOM_EPS * self.mesh.size())?)
    }

    /// A stroke along `line` (top view) that runs past the paper's edges on both sides.
    pub fn across_paper(&self, line: &FoldLine) -> [DVec2; 2] {
        let positions: Vec<DVec2> = self.mesh.world_positions().iter().map(|p| p.truncate()).collect();
        let low = positions.iter().fold(DVec2::INFINITY, |m, p| m.min(*p));
        let high = positions.iter().fold(DVec2::NEG_INFINITY, |m, p| m.max(*p));
        let (centre, reach) = if positions.is_empty() {
            (DVec2::ZERO, self.mesh.size())
        } else {
            ((low + high) * 0.5, (high - low).length() + self.mesh.size())
        };
        let foot = line.point + line.dir * (centre - line.point).dot(line.dir);
        [foot - line.dir * reach, foot + line.dir * reach]
    }

    fn fold(&mut self, plan: &FoldPlan, angle_rad: f64, cx: OpContext) -> Result<(), OpError> {
        check_sweep(&self.mesh, plan, angle_rad)?;
        let before = self.mesh.clone();
        match cx.mode {
            SolverMode::Default => rotate(&mut self.mesh, plan, angle_rad),
            SolverMode::Furuta2006 => self.fold_by_springs(plan, angle_rad, cx)?,
        }
        let landing = landing(&before, &self.mesh, plan, angle_rad);
        restack(&mut self.mesh, &landing);
        Ok(())
    }

    /// The paper's way: only the touched face is driven, in small turns; springs carry the rest along.
    fn fold_by_springs(&mut self, plan: &FoldPlan, angle_rad: f64, cx: OpContext) -> Result<(), OpError> {
        let touched: Vec<usize> = self.mesh.face(plan.touched.face).vertices.iter().map(|v| v.index()).collect();
        let positions = self.mesh.world_positions();
        let start: Vec<DVec3> = touched.iter().map(|&v| positions[v]).collect();
        let mut fixed = self.held_vertices();
        for &v in &touched {
            fixed[v] = true;
        }
        let increments = (angle_rad.abs().to_degrees() / FURUTA_INCREMENT_DEG).ceil().max(1.0) as usize;
        // One contact state for the whole turn: the sides it reads as the fold begins hold through it (a follower
        // lying on the touched face stays on its side however the springs bend it on the way).
        let mut contact = None;
        for k in 1..=increments {
            let rotation = Rotation::about(plan.axis_dir, angle_rad * k as f64 / increments as f64);
            let before = self.mesh.world_positions();
            let mut after = before.clone();
            for (&v, &p) in touched.iter().zip(&start) {
                after[v] = plan.axis_origin + rotation.apply(p - plan.axis_origin);
            }
            if contact.is_none() {
                contact = cx.params.contact_thickness.and_then(|t| Contact::new(&self.mesh, t));
            }
            // The driven turn is a step of the spring motion too: paper it comes onto (a follower lagging on the
            // touched face) gives way, as in the solver's own steps, instead of being passed through.
            if let Some(c) = contact.as_mut() {
                c.project(&mut after, &before, &fixed);
            }
            self.mesh.set_world_positions(&after);
            let steps = FURUTA_STEPS_PER_INCREMENT;
            settle_in(&mut self.mesh, &mut self.velocities, cx.mode, cx.params, &fixed, None, steps, &mut contact)?;
        }
        // The hand lets go of a paper at rest: springs only carry internal forces after that, so the sheet
        // cannot drift away with momentum the driven face gave it (relative damping never stops a drift).
        self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
        let held = self.held_vertices();
        settle(&mut self.mesh, &mut self.velocities, cx.mode, cx.params, &held, None, cx.params.max_settle_steps)?;
        Ok(())
    }

    fn turn_over(&mut self, axis: TurnAxis) {
        let centre = self.centre();
        let positions: Vec<DVec3> = self
            .mesh
            .world_positions()
            .into_iter()
            .map(|p| match axis {
                TurnAxis::Vertical => DVec3::new(2.0 * centre.x - p.x, p.y, 2.0 * centre.z - p.z),
                TurnAxis::Horizontal => DVec3::new(p.x, 2.0 * centre.y - p.y, 2.0 * centre.z - p.z),
            })
            .collect();
        let flip: fn(DVec3) -> DVec3 = match axis {
            TurnAxis::Vertical => |n: DVec3| DVec3::new(-n.x, n.y, -n.z),
            TurnAxis::Horizontal => |n: DVec3| DVec3::new(n.x, -n.y, -n.z),
        };
        // A plane that now faces the other way reads its layers in reverse; an upright one along the turn's axis
        // does not.
        let flipped: Vec<bool> = self.mesh.face_ids().map(|f| flips(self.mesh.face_normal(f), flip)).collect();
        self.mesh.set_world_positions(&positions);
        for f in self.mesh.face_ids() {
            if flipped[f.index()] {
                let s = self.mesh.face(f).stack;
                self.mesh.set_stack(f, -s);
            }
        }
        self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
    }

    fn rotate_in_view(&mut self, angle_rad: f64) {
        let centre = self.centre();
        let rotation = Rotation::about(DVec3::Z, angle_rad);
        let positions: Vec<DVec3> =
            self.mesh.world_positions().into_iter().map(|p| centre + rotation.apply(p - centre)).collect();
        self.mesh.set_world_positions(&positions);
    }

    /// Centre of the model's world bounding box.
    pub fn centre(&self) -> DVec3 {
        let (lo, hi) =
            self.mesh.vertices().fold((DVec3::MAX, DVec3::MIN), |(lo, hi), (_, v)| (lo.min(v.world), hi.max(v.world)));
        (lo + hi) / 2.0
    }

    fn pin(&mut self, at: DVec2) -> Result<OpReport, OpError> {
        let hit = pick_top(&self.mesh, at).ok_or(OpError::NothingUnder(at.x, at.y))?;
        self.pins.push(Pin { sheet: hit.sheet, world: hit.world });
        Ok(OpReport::default())
    }

    fn unpin(&mut self, at: DVec2) -> Result<OpReport, OpError> {
        let radius = PIN_PICK_RADIUS * self.mesh.size();
        let nearest = (0..self.pins.len())
            .map(|i| (i, (self.pins[i].world.truncate() - at).length()))
            .filter(|&(_, d)| d <= radius)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let (i, _) = nearest.ok_or(OpError::NoPinThere(at.x, at.y))?;
        self.pins.remove(i);
        Ok(OpReport::default())
    }

    fn drag(&mut self, at: DVec2, to: DVec3, cx: OpContext) -> Result<OpReport, OpError> {
        let hit = pick_top(&self.mesh, at).ok_or(OpError::NothingUnder(at.x, at.y))?;
        let target = DragTarget::new(&self.mesh, hit.face, hit.sheet, to).ok_or(OpError::NothingUnder(at.x, at.y))?;
        let held = self.held_vertices();
        if self.pins.is_empty() {
            // Nothing holds the paper: it goes along as a whole, exactly.
            let shift = to - hit.world;
            let moved: Vec<DVec3> = self.mesh.world_positions().into_iter().map(|p| p + shift).collect();
            self.mesh.set_world_positions(&moved);
            return Ok(OpReport {
                drag_shortfall: Some((target.current(&moved) - to).length()),
                ..OpReport::default()
            });
        }
        // The rigid solve knows no contact: paper already folded onto paper goes by the contact solver's way.
        if cx.mode == SolverMode::Default && !folded_onto_itself(&self.mesh) {
            // The mechanism's way: rigid faces turning on their creases, at most one frame's budget of steps.
            let fixed: Vec<bool> = {
                let pinned = self.pinned_faces();
                self.mesh.face_ids().map(|f| pinned.contains(&f)).collect()
            };
            let goal = PointGoal { face: hit.face.index(), sheet: hit.sheet, goal: to };
            let before = self.mesh.clone();
            let outcome = kinematic::pull(&mut self.mesh, &fixed, goal, PULL_STEPS, &KinematicParams::default());
            self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
            if faces_cross(&self.mesh) {
                // Where it pushed paper through paper, the contact solver's way decides instead.
                self.mesh = before;
                return self.drag_with_contact(hit, target, to, &held, cx);
            }
            let mut report = OpReport { drag_shortfall: Some(outcome.shortfall), ..OpReport::default() };
            if outcome.shortfall > DRAG_REACHED * self.mesh.size() {
                report.notes.push(format!(
                    "the pull went as far as the paper allows: the point stayed {:.6} from the target ({} solver steps)",
                    outcome.shortfall, outcome.steps
                ));
            }
            return Ok(report);
        }
        self.drag_with_contact(hit, target, to, &held, cx)
    }

    /// The drag by the solver with contact: pull, and where the paper cannot end rigid, pull toward a point half as
    /// far, and so on.
    fn drag_with_contact(
        &mut self,
        hit: Hit,
        target: DragTarget,
        to: DVec3,
        held: &[bool],
        cx: OpContext,
    ) -> Result<OpReport, OpError> {
        let held = held.to_vec();
        // Pull; if the paper cannot end rigid (the pull fought a mechanism near a flat, singular state), try
        // again toward a point half as far, and so on: the drag goes only as far as the paper allows.
        let mut goal = to;
        for _ in 0..=DRAG_BISECTIONS {
            let mut trial = self.clone();
            trial.pull(DragTarget { target: goal, ..target }, &held, cx)?;
            if cx.mode == SolverMode::Furuta2006 || trial.mesh.rigidity_error() <= DRAG_RIGID * self.mesh.size() {
                *self = trial;
                break;
            }
            goal = hit.world.lerp(goal, 0.5);
        }
        let shortfall = (target.current(&self.mesh.world_positions()) - to).length();
        let mut report = OpReport { drag_shortfall: Some(shortfall), ..OpReport::default() };
        if shortfall > DRAG_REACHED * self.mesh.size() {
            report.notes.push(format!(
                "the paper could not reach the target without stretching; it stayed {shortfall:.6} from it"
            ));
        }
        Ok(report)
    }

    /// Pulls the target's point toward its goal until still, then lets go and lets the faces settle rigid.
    fn pull(&mut self, target: DragTarget, held: &[bool], cx: OpContext) -> Result<(), OpError> {
        let max = cx.params.max_settle_steps;
        settle(&mut self.mesh, &mut self.velocities, cx.mode, cx.params, held, Some(target), max)?;
        // Crease memory would only pull toward the not-quite-rigid shape the pull left, so it is off for this.
        self.velocities.iter_mut().for_each(|v| *v = DVec3::ZERO);
        let mut let_go = *cx.params;
        let_go.rigid.crease_memory = 0.0;
        settle(&mut self.mesh, &mut self.velocities, cx.mode, &let_go, held, None, max)?;
        Ok(())
    }

    fn settle(&mut self, steps: usize, cx: OpContext) -> Result<OpReport, OpError> {
        let held = self.held_vertices();
        let result = settle(&mut self.mesh, &mut self.velocities, cx.mode, cx.params, &held, None, steps)?;
        let mut report = OpReport::default();
        if !result.settled && steps >= cx.params.max_settle_steps {
            report.notes.push(format!("the solver was still moving after {} steps", result.steps));
        }
        Ok(report)
    }

    /// Moves each pin's world point with its face.
    fn refresh_pins(&mut self) {
        let eps = WELD_EPS * self.mesh.size();
        for pin in &mut self.pins {
            let face = self.mesh.face_ids().find(|&f| in_convex(&self.mesh.face_sheet(f), pin.sheet, eps));
            if let Some(map) = face.and_then(|f| self.mesh.face_map(f)) {
                pin.world = map.world_of(pin.sheet);
            }
        }
    }
}

/// The named fold an op of version 2 asks for, its points checked to be finite.
fn named_fold(op: &Op) -> Result<NamedFold, OpError> {
    let line = |from: [f64; 2], to: [f64; 2]| -> Result<[DVec2; 2], OpError> {
        Ok([finite2(from, "`from`")?, finite2(to, "`to`")?])
    };
    let at = |p: [f64; 2]| finite2(p, "`at`");
    Ok(match *op {
        Op::Valley { from, to, at: a, layers } => {
            NamedFold::Valley { line: line(from, to)?, at: at(a)?, layers, mountain: false }
        }
        Op::Mountain { from, to, at: a, layers } => {
            NamedFold::Valley { line: line(from, to)?, at: at(a)?, layers, mountain: true }
        }
        Op::Reverse { from, to, at: a, kind } => NamedFold::Reverse { line: line(from, to)?, at: at(a)?, kind },
        Op::Squash { at: a, from, to } => {
            let [from, to] = line(from, to)?;
            NamedFold::Squash { at: at(a)?, from, to }
        }
        Op::Petal { at: a, from, to } => {
            let [from, to] = line(from, to)?;
            NamedFold::Petal { at: at(a)?, from, to }
        }
        Op::Sink { from, to, at: a, kind } => NamedFold::Sink { line: line(from, to)?, at: at(a)?, kind },
        Op::RabbitEar { at: a, corner, toward } => NamedFold::RabbitEar {
            at: at(a)?,
            corner: finite2(corner, "`corner`")?,
            toward: finite2(toward, "`toward`")?,
        },
        Op::Crimp { from, to, at: a, width, kind } => {
            NamedFold::Crimp { line: line(from, to)?, at: at(a)?, width, kind }
        }
        Op::Pleat { from, to, at: a, width } => NamedFold::Pleat { line: line(from, to)?, at: at(a)?, width },
        _ => return Err(OpError::NotFinite("a named fold's points")),
    })
}

fn finite2(p: [f64; 2], what: &'static str) -> Result<DVec2, OpError> {
    let v = DVec2::from(p);
    if v.is_finite() { Ok(v) } else { Err(OpError::NotFinite(what)) }
}

fn finite3(p: [f64; 3]) -> Result<DVec3, OpError> {
    let v = DVec3::from(p);
    if v.is_finite() { Ok(v) } else { Err(OpError::NotFinite("`to`")) }
}

/// Why an operation could not be applied. The document is unchanged.
#[derive(Debug, Error, PartialEq)]
pub enum OpError {
    #[error(transparent)]
    Crease(#[from] CreaseError),
    #[error(transparent)]
    Fold(#[from] FoldError),
    #[error(transparent)]
    Solver(#[from] SolverError),
    #[error("there is no paper under ({0:.4}, {1:.4})")]
    NothingUnder(f64, f64),
    #[error("there is no pin near ({0:.4}, {1:.4})")]
    NoPinThere(f64, f64),
    #[error("{0} must be finite numbers")]
    NotFinite(&'static str),
    #[error("the operation broke the mesh ({0}); it was undone")]
    Mesh(#[from] MeshError),
    #[error(transparent)]
    Named(#[from] NamedFoldError),
    #[error(transparent)]
    Collapse(#[from] CollapseError),
    #[error(transparent)]
    TooLarge(#[from] TooLarge),
    #[error(transparent)]
    Axiom(#[from] AxiomError),
    #[error("{0}")]
    CreaseFields(&'static str),
}

/// Whether two faces of the mesh pass through each other (faces sharing a vertex are not tested).
fn faces_cross(mesh: &Mesh) -> bool {
    let eps = crate::geometry::tolerance::WELD_EPS * mesh.size();
    let polygons: Vec<(Vec<DVec3>, Vec<VertexId>)> = mesh
        .faces()
        .map(|(_, f)| (f.vertices.iter().map(|&v| mesh.vertex(v).world).collect(), f.vertices.clone()))
        .collect();
    polygons.iter().enumerate().any(|(i, (p, pv))| {
        polygons[i + 1..].iter().any(|(q, qv)| !pv.iter().any(|v| qv.contains(v)) && crate::contact::crosses(p, q, eps))
    })
}

/// Whether some crease has its two faces folded (nearly) flat onto each other: paper lying on paper.
fn folded_onto_itself(mesh: &Mesh) -> bool {
    let sides = mesh.edge_faces();
    mesh.edges().any(|(e, _)| {
        let s = sides[e.index()];
        matches!((s.left, s.right), (Some(l), Some(r)) if mesh.face_normal(l).dot(mesh.face_normal(r)) < FOLDED_ONTO_COS)
    })
}
