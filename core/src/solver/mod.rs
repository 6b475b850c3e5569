//! The solvers that move the paper between and during operations, behind one interface.
//!
//! - [`SolverMode::Furuta2006`]: the 2006 paper's model, equations (1)-(3) exactly: springs between every pair of a
//!   face's vertices, explicit Euler. The reference its claims are checked against; faces may flex and unfolded
//!   creases flop, as the paper's do.
//! - [`SolverMode::Default`]: quasi-static position-based projection. Every face is matched to its sheet shape
//!   (rigid and planar), every crease remembers the angle it had when the operation began (soft, so a drag can
//!   bend creases and nothing else), pinned faces do not move, and a dragged point is pulled to its target.
//!   Folds themselves are exact rigid rotations (see [`crate::fold`]), so the solver only settles after them.
//! - [`kinematic`]: rigid faces joined at creases, moved by Gauss-Newton steps over all their placements at once:
//!   pinned pulls and the motion of named folds.

mod furuta;
pub mod hinge_turn;
pub mod kinematic;
mod lanes;
mod rigid;

pub use furuta::{FurutaParams, FurutaSolver};
pub use rigid::{RigidParams, RigidSolver};

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::contact::Contact;
use crate::geometry::tolerance::CONTACT_IDLE_REACH;
use crate::geometry::widest_triangle;
use crate::mesh::{FaceId, Mesh};

/// A solver run that went wrong and was rolled back.
#[derive(Debug, Error, PartialEq)]
pub enum SolverError {
    #[error("the solver diverged (NaN or blow-up after {0} iterations); the paper was put back as it was")]
    Diverged(usize),
}

/// Which solver runs a document.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolverMode {
    /// Rigid planar faces, crease memory, pins and drag targets (position-based projection).
    #[default]
    Default,
    /// The 2006 paper's all-pairs springs with explicit Euler.
    #[serde(rename = "furuta2006")]
    Furuta2006,
}

/// Every tunable of both solvers, with the settle criterion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverParams {
    pub furuta: FurutaParams,
    pub rigid: RigidParams,
    /// Settled when no vertex moves more than this per step (times the sheet size) ...
    pub settle_velocity: f64,
    /// ... and no face is further than this from its sheet shape (times the sheet size).
    pub settle_residual: f64,
    /// While a point is dragged, still means moving less than this per step (times the sheet size).
    pub drag_settle_velocity: f64,
    /// A settle gives up after this many steps (and says so).
    pub max_settle_steps: usize,
    /// A position farther than this (times the sheet size) from the origin counts as a blow-up.
    pub blowup_distance: f64,
    /// Contact between faces that are not neighbours, keeping them this far apart (sheet units): the document
    /// sets it to the paper's thickness for every op. `None` lets faces pass through each other (the 2006 model).
    pub contact_thickness: Option<f64>,
}

impl Default for SolverParams {
    fn default() -> Self {
        Self {
            furuta: FurutaParams::default(),
            rigid: RigidParams::default(),
            settle_velocity: 1e-12,
            settle_residual: 1e-10,
            drag_settle_velocity: 1e-10,
            max_settle_steps: 20_000,
            blowup_distance: 1e3,
            contact_thickness: None,
        }
    }
}

/// What one solver step did, for the settle criterion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Largest distance a vertex moved in the step.
    pub max_move: f64,
    /// Largest distance between a face's vertex and where the face's sheet shape puts it (or spring strain).
    pub residual: f64,
}

/// A material point pulled toward a world target: three face corners and their barycentric weights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragTarget {
    pub corners: [usize; 3],
    pub weights: [f64; 3],
    pub target: DVec3,
}

impl DragTarget {
    /// The target for the material point `sheet` of `face`; `None` for a face without area.
    pub fn new(mesh: &Mesh, face: FaceId, sheet: DVec2, target: DVec3) -> Option<Self> {
        let verts = &mesh.face(face).vertices;
        let pts = mesh.face_sheet(face);
        let (i, j, k) = widest_triangle(&pts)?;
        let (e1, e2, d) = (pts[j] - pts[i], pts[k] - pts[i], sheet - pts[i]);
        let det = crate::geometry::cross2(e1, e2);
        let (a, b) = (crate::geometry::cross2(d, e2) / det, crate::geometry::cross2(e1, d) / det);
        Some(Self {
            corners: [verts[i].index(), verts[j].index(), verts[k].index()],
            weights: [1.0 - a - b, a, b],
            target,
        })
    }

    /// Where the material point is now.
    pub fn current(&self, positions: &[DVec3]) -> DVec3 {
        (0..3).map(|c| positions[self.corners[c]] * self.weights[c]).sum()
    }
}

/// A drag is judged still over windows of this many steps.
const DRAG_WINDOW_STEPS: usize = 64;

/// The solver a settle runs, built for the mesh's current topology.
enum Stepper {
    Rigid(RigidSolver),
    Furuta(FurutaSolver),
}

/// How a settle ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleReport {
    pub steps: usize,
    pub settled: bool,
    pub last: StepStats,
}

/// Runs a solver until it is still or `max_steps` have run, on a working copy; writes back only a good result.
/// `fixed[v]` holds vertex v in place; `drag` pulls a material point. A NaN or blow-up leaves the mesh as it was.
pub fn settle(
    mesh: &mut Mesh,
    velocities: &mut Vec<DVec3>,
    mode: SolverMode,
    params: &SolverParams,
    fixed: &[bool],
    drag: Option<DragTarget>,
    max_steps: usize,
) -> Result<SettleReport, SolverError> {
    // Contact runs after each step of either solver; a mesh with nothing near anything else has none (no cost).
    let mut contact = params.contact_thickness.and_then(|t| Contact::new(mesh, t));
    settle_in(mesh, velocities, mode, params, fixed, drag, max_steps, &mut contact)
}

/// [`settle`] with a contact state the caller keeps between settles of one motion (the sides it read when the motion
/// began hold through it: the `furuta2006` fold settles after every increment of its driven face).
#[allow(clippy::too_many_arguments)]
pub(crate) fn settle_in(
    mesh: &mut Mesh,
    velocities: &mut Vec<DVec3>,
    mode: SolverMode,
    params: &SolverParams,
    fixed: &[bool],
    drag: Option<DragTarget>,
    max_steps: usize,
    contact: &mut Option<Contact>,
) -> Result<SettleReport, SolverError> {
    let mut positions = mesh.world_positions();
    let mut vel = velocities.clone();
    vel.resize(positions.len(), DVec3::ZERO);
    let size = mesh.size();
    let mut stepper = match mode {
        SolverMode::Default => Stepper::Rigid(RigidSolver::new(mesh, params.rigid)),
        SolverMode::Furuta2006 => Stepper::Furuta(FurutaSolver::new(mesh, params.furuta)),
    };
    let mut report = SettleReport { steps: 0, settled: false, last: StepStats::default() };
    let mut window_start = positions.clone();
    let mut step_start = Vec::new();
    // Where nothing was found near anything else: until something moves away from there, contact cannot arise.
    let mut idle_at = (contact.is_none() && params.contact_thickness.is_some()).then(|| positions.clone());
    while report.steps < max_steps {
        if let (Some(t), Some(at)) = (params.contact_thickness, idle_at.as_mut())
            && positions.iter().zip(at.iter()).any(|(p, q)| (*p - *q).abs().max_element() > CONTACT_IDLE_REACH * size)
        {
            *contact = Contact::new_at(mesh, positions.clone(), t);
            if contact.is_some() {
                idle_at = None;
            } else {
                at.clone_from(&positions);
            }
        }
        if contact.is_some() {
            step_start.clone_from(&positions);
        }
        report.last = match &mut stepper {
            Stepper::Rigid(solver) => solver.step(&mut positions, fixed, drag.as_ref()),
            Stepper::Furuta(solver) => solver.step(&mut positions, &mut vel, fixed, drag.as_ref()),
        };
        if let Some(c) = contact.as_mut() {
            // Vertices against faces, then edges against edges (a flap's edge swung across a layer's corner).
            c.project(&mut positions, &step_start, fixed);
        }
        report.steps += 1;
        if !report.last.max_move.is_finite()
            || positions.iter().any(|p| !p.is_finite() || p.length() > params.blowup_distance * size)
        {
            return Err(SolverError::Diverged(report.steps));
        }
        // A drag toward an unreachable target never loses its residual: it is still once nothing moves over a
        // whole window of steps (single steps can be tiny while creases slowly give way).
        let still = match drag {
            Some(_) if !report.steps.is_multiple_of(DRAG_WINDOW_STEPS) => false,
            Some(_) => {
                let moved = positions.iter().zip(&window_start).fold(0.0f64, |m, (p, q)| m.max((*p - *q).length()));
                window_start.copy_from_slice(&positions);
                moved <= params.drag_settle_velocity * size * DRAG_WINDOW_STEPS as f64
            }
            None => {
                report.last.max_move <= params.settle_velocity * size
                    && report.last.residual <= params.settle_residual * size
            }
        };
        if still {
            report.settled = true;
            break;
        }
    }
    mesh.set_world_positions(&positions);
    *velocities = vel;
    Ok(report)
}
