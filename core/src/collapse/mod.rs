//! Collapse (DESIGN.md section 3b): every crease the sheet came with a planned assignment for (M, V or U) folds
//! together toward it (M −180°, V +180°, or its planned angle); at 100 % the model lies flat with its layer order
//! solved, below 100 % it is the 3D state on the way. A pattern that plans some crease short of flat (a folded
//! form's angles, an Origami Simulator line's opacity) ends at 100 % in that 3D state, with no layer order.
//!
//! - [`pattern`] reads the mesh as a crease pattern (and refuses hand-drawn creases that are folded now).
//! - [`vertex`] checks every interior vertex (even degree, Maekawa, Kawasaki), to say where a pattern fails.
//! - [`flat_state`] places the pattern flat ([`crate::flat::fold_flat`]), counts and picks its layer orders.
//! - [`motion`] places the faces at a percent: a spanning tree of the faces turns each crease by that share of its
//!   fold angle, and the rigid solver ([`crate::solver`], with contact) closes the loops the tree left open.
//!
//! The collapse always starts from the sheet: one face (the root, nearest the sheet's centre) stays where it is,
//! so collapses at 30 % then 70 % give what 70 % alone gives.

mod flat_state;
mod motion;
mod pattern;
mod vertex;

use glam::DVec3;
use thiserror::Error;

pub use flat_state::FlatState;
pub use motion::{Frame, Tree, place_vertices};
pub use pattern::Pattern;
pub use vertex::{VertexFailure, vertex_failures};

use crate::geometry::tolerance::COLLAPSE_RIGID;
use crate::mesh::Mesh;
use crate::solver::{SolverMode, SolverParams, settle};

/// Rigid-solver steps that close the loops of a state on the way (the slider's budget: about ten milliseconds on a
/// tessellation of 2,601 faces).
pub const CLOSE_STEPS: usize = 8;

/// How far a pattern that cannot lie flat folds, in percent: short of flat, where its faces would have to meet
/// along a crease that does not close.
pub const UNFLAT_PERCENT: f64 = 90.0;

/// Why a collapse could not be made. The document is unchanged.
#[derive(Debug, Error, PartialEq)]
pub enum CollapseError {
    #[error("`percent` must be a number from 0 to 100 (got {0})")]
    BadPercent(f64),
    #[error("nothing to collapse: the sheet carries no planned mountain, valley or unassigned crease")]
    NothingPlanned,
    #[error("edge {0} is a folded crease without a planned assignment: collapse folds a crease pattern from flat")]
    FoldedWithoutPlan(usize),
    #[error("the crease pattern does not fold flat: {0}")]
    NotFlatFoldable(String),
    #[error("the crease pattern has no layer order: {0}")]
    NoLayerOrder(String),
    #[error("there is no flat state {state}: the pattern has {states} (numbered from 0)")]
    NoSuchState { state: usize, states: usize },
    #[error("the face nearest the sheet's centre has no area")]
    DegenerateRoot,
}

/// What a collapse did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Collapsed {
    /// The percent reached (less than asked when the pattern cannot fold flat and its faces would not stay rigid).
    pub percent: f64,
    /// How many flat states the layer solver found (at 100 %, or where U creases needed the flat state).
    pub states: Option<usize>,
    /// Where and why the pattern fails, and anything else worth saying.
    pub notes: Vec<String>,
}

/// The face whose sheet centre is nearest the centre of the sheet's bounding box (ties to the lower index).
pub fn root_face(pattern: &Pattern) -> usize {
    let (lo, hi) = crate::geometry::bounds(pattern.sheet.iter().copied());
    let centre = (lo + hi) / 2.0;
    let dist = |f: &Vec<usize>| {
        let c = f.iter().map(|&v| pattern.sheet[v]).sum::<glam::DVec2>() / f.len() as f64;
        c.distance_squared(centre)
    };
    (0..pattern.faces.len()).min_by(|&a, &b| dist(&pattern.faces[a]).total_cmp(&dist(&pattern.faces[b]))).unwrap_or(0)
}

/// Collapses the mesh to `percent` (0–100) of its planned pattern, in flat state `state` (from 0) at 100 %. A
/// pattern that cannot lie flat (a vertex breaks Maekawa or Kawasaki, or no layer order exists) folds to at most
/// [`UNFLAT_PERCENT`] and says where it fails in the notes (the vertex, or the faces of the conflict).
pub fn collapse(
    mesh: &mut Mesh,
    percent: f64,
    state: usize,
    params: &SolverParams,
) -> Result<Collapsed, CollapseError> {
    if !percent.is_finite() || !(0.0..=100.0).contains(&percent) {
        return Err(CollapseError::BadPercent(percent));
    }
    let pattern = Pattern::read(mesh)?;
    let root = root_face(&pattern);
    let root_frame = Frame::of_face(mesh, root).ok_or(CollapseError::DegenerateRoot)?;
    let mut notes: Vec<String> = Vec::new();
    // A pattern that plans creases short of flat (a 3D folded form, partial fold angles) ends in that 3D state:
    // no flat state, so neither the flat-foldability checks nor the layer solver apply.
    let short_of_flat = pattern.folds_short_of_flat();
    let failures = if short_of_flat { Vec::new() } else { vertex_failures(&pattern) };
    notes.extend(failures.iter().map(ToString::to_string));
    if short_of_flat && pattern.has_unassigned() {
        notes.push("its unassigned (U) creases stay flat: some creases are planned short of flat".into());
    }
    let mut flat = None;
    let mut failed = !failures.is_empty();
    if failures.is_empty() && !short_of_flat && (percent >= 100.0 || pattern.has_unassigned()) {
        match flat_state::solve_flat(&pattern, root) {
            Ok(f) => flat = Some(f),
            Err(e) => {
                notes.push(e.to_string());
                failed = true;
            }
        }
    }
    let states = flat.as_ref().map(|f| f.solution.states);
    let order = flat.as_ref().map(|f| f.order(state)).transpose()?;
    if let (Some(flat), Some(order), false) = (&flat, &order, percent < 100.0) {
        notes.extend(flat.write(mesh, root_frame, order));
        return Ok(Collapsed { percent, states, notes });
    }
    // The fold angle of every edge at 100 %: U creases as the flat state orders them (flat without one).
    let mut full: Vec<f64> = pattern.target.iter().map(|t| t.unwrap_or(0.0)).collect();
    if let (Some(flat), Some(order)) = (&flat, &order) {
        for (e, valley) in flat.unassigned_valleys(&pattern, order).into_iter().enumerate() {
            if let Some(v) = valley {
                full[e] = if v { std::f64::consts::PI } else { -std::f64::consts::PI };
            }
        }
    }
    let tree = Tree::build(&pattern, root);
    let percent = if failed { percent.min(UNFLAT_PERCENT) } else { percent };
    let strain = fold_on_the_way(mesh, &pattern, &tree, root_frame, &full, percent / 100.0, params);
    if failed {
        notes.push(format!("the paper folded to {percent:.0} % of the way: it cannot lie flat"));
    }
    if strain > COLLAPSE_RIGID * mesh.size() {
        notes.push(format!(
            "not rigidly foldable this way: with every crease at {percent:.0} % of its angle the faces are strained \
             by up to {:.2} % of the sheet",
            100.0 * strain / mesh.size()
        ));
    }
    Ok(Collapsed { percent, states, notes })
}

/// Places the mesh at `share` (0–1) of the fold angles `full`, closes the loops with the rigid solver, and returns
/// how far the faces stay from their sheet shapes.
fn fold_on_the_way(
    mesh: &mut Mesh,
    pattern: &Pattern,
    tree: &Tree,
    root_frame: Frame,
    full: &[f64],
    share: f64,
    params: &SolverParams,
) -> f64 {
    let angles: Vec<f64> = full.iter().map(|a| a * share).collect();
    let frames = tree.frames(pattern, root_frame, &angles);
    let (positions, spread) = place_vertices(pattern, &frames);
    mesh.set_world_positions(&positions);
    // Loops that close to rounding are left as they are (the solver would only disturb an exact state).
    if spread > COLLAPSE_RIGID * mesh.size() {
        let mut held = vec![false; mesh.vertex_count()];
        for &v in &pattern.faces[tree.root] {
            held[v] = true;
        }
        let mut velocities = vec![DVec3::ZERO; mesh.vertex_count()];
        // Pure shape matching: no crease memory (it would keep the torn shape) and no contact (too slow for a
        // slider frame; the flat state's layers keep stacked faces apart).
        let mut close = *params;
        close.rigid.crease_memory = 0.0;
        close.contact_thickness = None;
        let _ = settle(mesh, &mut velocities, SolverMode::Default, &close, &held, None, CLOSE_STEPS);
    }
    mesh.rigidity_error()
}

/// The number of flat states of the mesh's planned pattern (what the app's state stepper steps through).
pub fn flat_state_count(mesh: &Mesh) -> Result<usize, CollapseError> {
    let pattern = Pattern::read(mesh)?;
    if let Some(f) = vertex_failures(&pattern).first() {
        return Err(CollapseError::NotFlatFoldable(f.to_string()));
    }
    Ok(flat_state::solve_flat(&pattern, root_face(&pattern))?.solution.states)
}
