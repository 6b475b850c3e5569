//! Flat-folded states: placing a crease pattern flat ([`fold_flat`]), its layer orders ([`solve`]) and an
//! independent checker ([`check`]), after Flat-Folder (Akitaya, Demaine, Ku) and Rabbit Ear (LAYERS.md §2–§3).
//!
//! The recipe of [`solve`]:
//! 1. [`arrangement`]: one arrangement of every folded edge with one tolerance taken from the shortest edge:
//!    points, segments (each with the crease-pattern edges lying on it) and cells (each with the faces covering it);
//!    two faces overlap iff they share a cell of positive area.
//! 2. [`constraints`]: taco-taco, taco-tortilla and tortilla-tortilla constraints from the segments and the
//!    edges, transitivity triples from the cells (deduplicated, minus the implied ones), each a lookup table over
//!    the partial assignments of its pairs.
//! 3. [`search`]: the M/V creases and the caller's `fixed` pairs as seeds, unit propagation with a trail,
//!    components by union-find, a depth-first search per component trying the caller's preference first, and the
//!    number of states counted per component (their product).
//!
//! Orders are in world terms: `above(f, g)` means f lies nearer +z than g where they overlap. [`check`] shares no
//! code with steps 1–2: it clips the folded polygons itself.
//!
//! ```
//! use glam::DVec2;
//! use kamiori_core::flat::{FlatInput, SolveOptions, fold_flat, solve, check};
//!
//! // A unit square folded in half along x = 0.5 with a valley: the right half lands on the left one.
//! let sheet = [DVec2::new(0.0, 0.0), DVec2::new(0.5, 0.0), DVec2::new(1.0, 0.0),
//!              DVec2::new(1.0, 1.0), DVec2::new(0.5, 1.0), DVec2::new(0.0, 1.0)];
//! let faces = vec![vec![0, 1, 4, 5], vec![1, 2, 3, 4]];
//! let edges = [([0, 1], 'B'), ([1, 2], 'B'), ([2, 3], 'B'), ([3, 4], 'B'), ([4, 5], 'B'), ([5, 0], 'B'),
//!              ([1, 4], 'V')];
//! let (folded, flipped) = fold_flat(&sheet, &faces, &edges, 0).unwrap();
//! let input = FlatInput::from_crease_pattern(folded, faces, flipped, &edges).unwrap();
//! let solution = solve(&input, &SolveOptions::default()).unwrap();
//! assert_eq!(solution.states, 1);
//! // Valley: the fronts face each other, so the flipped right half lies on top.
//! assert_eq!(solution.order.above(1, 0), Some(true));
//! assert!(check(&input, &solution.order).is_ok());
//! ```

pub mod arrangement;
mod check;
pub mod constraints;
mod place;
pub mod search;
#[cfg(test)]
mod tests;

use std::fmt;

use glam::DVec2;

pub use check::{Checker, check};
pub use place::fold_flat;

/// How far a folded point may be from another and still be the same point, as a fraction of the shortest folded
/// edge. One tolerance for the whole arrangement (LAYERS.md §3 pitfalls): never decide overlap twice. Patterns
/// drawn to seven digits (Flat-Folder's examples) need more than 1/4096; 1/256 merges real features of some.
pub const SNAP_FRACTION: f64 = 1.0 / 1024.0;

/// Below this fraction of the squared shortest edge a cell has no area. Snapping already removes the slivers that
/// imprecise coordinates make (a point near a segment splits it), so this only drops degenerate cells.
pub const AREA_FRACTION: f64 = crate::geometry::tolerance::FLAT_AREA_FRACTION;

/// A crease-pattern edge of a flat-folded state.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatEdge {
    /// Its two vertices (indices into [`FlatInput::vertices`]).
    pub ends: [usize; 2],
    /// The faces on either side; one `None` on the border.
    pub faces: [Option<usize>; 2],
    /// The two faces lie reflected onto each other across it (a crease at ±180°); false: flat (0°: F, U left
    /// flat, facet lines) or the border.
    pub folded: bool,
    /// `Some` when the crease's direction is known relative to the sheet's front (valley: the fronts face each
    /// other); `None`: free, the solver decides (read it off the result with [`LayerOrder::above`]).
    pub assignment: Option<Mv>,
}

/// Mountain or valley, relative to the sheet's front.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mv {
    /// The fronts of the two faces face each other.
    Valley,
    /// The backs of the two faces face each other.
    Mountain,
}

/// A flat-folded crease pattern without its layer order.
#[derive(Clone, Debug, Default)]
pub struct FlatInput {
    /// The folded 2D position of every crease-pattern vertex.
    pub vertices: Vec<DVec2>,
    /// Crease-pattern faces (vertex indices), convex, counter-clockwise in sheet space.
    pub faces: Vec<Vec<usize>>,
    /// Per face: its back faces +z (its folded polygon runs clockwise). From reflection parity, not from areas.
    pub flipped: Vec<bool>,
    /// Every crease-pattern edge, border included.
    pub edges: Vec<FlatEdge>,
}

/// Why a flat state or layer order is impossible, naming the faces of the conflict.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LayerError {
    /// The faces involved (sorted, without repeats); may be empty for input that names no face.
    pub faces: Vec<usize>,
    /// One line saying what is wrong.
    pub reason: String,
}

impl LayerError {
    pub(crate) fn new(mut faces: Vec<usize>, reason: impl Into<String>) -> Self {
        faces.sort_unstable();
        faces.dedup();
        Self { faces, reason: reason.into() }
    }
}

impl fmt::Display for LayerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.faces.is_empty() {
            write!(f, "{}", self.reason)
        } else {
            let names: Vec<String> = self.faces.iter().map(usize::to_string).collect();
            write!(f, "{} (faces {})", self.reason, names.join(", "))
        }
    }
}

impl std::error::Error for LayerError {}

/// A complete layer order: for every overlapping pair f < g, whether f lies above g along +z.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LayerOrder {
    /// Sorted pairs (f, g) with f < g.
    pairs: Vec<(usize, usize)>,
    /// `above[i]`: the first face of `pairs[i]` lies above the second.
    above: Vec<bool>,
}

impl LayerOrder {
    /// An order from (f, g, f above g) triples in any order and orientation; a later repeat of a pair wins.
    pub fn from_pairs(entries: impl IntoIterator<Item = (usize, usize, bool)>) -> Self {
        let mut all: Vec<(usize, usize, bool)> = entries
            .into_iter()
            .filter(|(f, g, _)| f != g)
            .map(|(f, g, a)| if f < g { (f, g, a) } else { (g, f, !a) })
            .collect();
        // Stable: among repeats the last one given comes last.
        all.sort_by_key(|&(f, g, _)| (f, g));
        let mut pairs: Vec<(usize, usize)> = Vec::with_capacity(all.len());
        let mut above = Vec::with_capacity(all.len());
        for (f, g, a) in all {
            if pairs.last() == Some(&(f, g)) {
                if let Some(last) = above.last_mut() {
                    *last = a;
                }
            } else {
                pairs.push((f, g));
                above.push(a);
            }
        }
        Self { pairs, above }
    }

    /// Whether f lies above g; `None` when the pair is not in the order (the faces do not overlap, or f = g).
    pub fn above(&self, f: usize, g: usize) -> Option<bool> {
        let (a, b, flip) = if f < g { (f, g, false) } else { (g, f, true) };
        let i = self.pairs.binary_search(&(a, b)).ok()?;
        Some(self.above[i] != flip)
    }

    /// Every pair (f, g, f above g) with f < g, sorted.
    pub fn pairs(&self) -> impl Iterator<Item = (usize, usize, bool)> + '_ {
        self.pairs.iter().zip(&self.above).map(|(&(f, g), &a)| (f, g, a))
    }

    /// The number of ordered pairs.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// No pair is ordered.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// FOLD `faceOrders` [f, g, s] (LAYERS.md §1): s = +1 when f lies on the side g's normal points to, so
    /// above(f, g) = s·up(g).
    pub fn face_orders(&self, input: &FlatInput) -> Vec<[i64; 3]> {
        self.pairs()
            .map(|(f, g, a)| {
                let up_g = if input.flipped.get(g).copied().unwrap_or(false) { -1 } else { 1 };
                let s = if a { up_g } else { -up_g };
                [f as i64, g as i64, s]
            })
            .collect()
    }

    /// The order read back from FOLD `faceOrders` (entries naming faces outside `input` are skipped).
    pub fn from_face_orders(input: &FlatInput, orders: &[[i64; 3]]) -> Self {
        let n = input.faces.len() as i64;
        Self::from_pairs(orders.iter().filter(|o| (0..n).contains(&o[0]) && (0..n).contains(&o[1])).map(|o| {
            let g = o[1] as usize;
            let up_g = if input.flipped.get(g).copied().unwrap_or(false) { -1 } else { 1 };
            (o[0] as usize, g, o[2] * up_g > 0)
        }))
    }

    /// A rank per face (0 at the bottom, higher nearer +z) consistent with every pair, when the relation is
    /// acyclic; `None` when it has a cycle (a square twist: valid per cell, yet no global stack).
    pub fn heights(&self, n_faces: usize) -> Option<Vec<usize>> {
        // Kahn from the bottom: an arc g -> f when f lies above g.
        let mut below_count = vec![0usize; n_faces];
        let mut up_arcs: Vec<Vec<usize>> = vec![Vec::new(); n_faces];
        for (f, g, a) in self.pairs() {
            if f >= n_faces || g >= n_faces {
                return None;
            }
            let (lower, upper) = if a { (g, f) } else { (f, g) };
            up_arcs[lower].push(upper);
            below_count[upper] += 1;
        }
        let mut ready: Vec<usize> = (0..n_faces).filter(|&f| below_count[f] == 0).rev().collect();
        let mut rank = vec![0usize; n_faces];
        let mut next = 0;
        while let Some(f) = ready.pop() {
            rank[f] = next;
            next += 1;
            for &u in &up_arcs[f] {
                below_count[u] -= 1;
                if below_count[u] == 0 {
                    ready.push(u);
                }
            }
        }
        (next == n_faces).then_some(rank)
    }
}

/// How [`solve`] searches.
#[derive(Clone, Copy)]
pub struct SolveOptions<'a> {
    /// (f, g, f above g) that must hold, as well as the M/V creases.
    pub fixed: &'a [(usize, usize, bool)],
    /// The value tried first for a free pair (f < g, `Some(f above g)`); `None`: f above g is tried first.
    pub prefer: &'a dyn Fn(usize, usize) -> Option<bool>,
    /// Stop counting states past this (at least 1: the first state is always found).
    pub max_states: usize,
}

fn no_preference(_: usize, _: usize) -> Option<bool> {
    None
}

impl Default for SolveOptions<'_> {
    fn default() -> Self {
        Self { fixed: &[], prefer: &no_preference, max_states: 1_000_000 }
    }
}

/// The first layer order found (the closest to `prefer`) and how many there are.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The first state found.
    pub order: LayerOrder,
    /// The number of valid orders, exact up to `max_states` (then `max_states`).
    pub states: usize,
    /// The number of independent components of pairs the seeds left free.
    pub components: usize,
    /// The states of each component (each exact up to `max_states`).
    pub component_states: Vec<usize>,
}

/// Every pair f < g of faces that overlap (share a cell of positive area), sorted.
pub fn overlapping_pairs(input: &FlatInput) -> Vec<(usize, usize)> {
    match arrangement::Arrangement::build(input) {
        Ok(a) => a.pairs,
        Err(_) => Vec::new(),
    }
}

/// All layer orders of a flat-folded state: the first (closest to `options.prefer`), and their number.
pub fn solve(input: &FlatInput, options: &SolveOptions) -> Result<Solution, LayerError> {
    validate_input(input)?;
    let arrangement = arrangement::Arrangement::build(input)?;
    let system = constraints::System::build(input, &arrangement)?;
    Ok(search::solve_system(&arrangement, &system, options, false)?.0)
}

/// Up to `limit` layer orders of a flat-folded state, the first being [`solve`]'s; the others combine the states
/// of the independent components (the last component varying fastest).
pub fn enumerate(input: &FlatInput, options: &SolveOptions, limit: usize) -> Result<Vec<LayerOrder>, LayerError> {
    validate_input(input)?;
    let arrangement = arrangement::Arrangement::build(input)?;
    let system = constraints::System::build(input, &arrangement)?;
    let options = SolveOptions { max_states: limit.max(1), ..*options };
    let (solution, kept) = search::solve_system(&arrangement, &system, &options, true)?;
    let Some(kept) = kept else { return Ok(vec![solution.order]) };
    let mut out = Vec::new();
    let mut choice = vec![0usize; kept.states.len()];
    'all: while out.len() < limit.max(1) {
        let mut order = solution.order.clone();
        for (c, comp) in kept.pairs.iter().enumerate() {
            for (&p, &v) in comp.iter().zip(&kept.states[c][choice[c]]) {
                order.above[p] = v == 1;
            }
        }
        out.push(order);
        // The next combination, the last component fastest.
        for c in (0..choice.len()).rev() {
            choice[c] += 1;
            if choice[c] < kept.states[c].len() {
                continue 'all;
            }
            choice[c] = 0;
        }
        break;
    }
    Ok(out)
}

/// Whether a polygon (either orientation) is convex with positive area, allowing a corner to bend the wrong way
/// by up to `tolerance` (a point along a side, drawn a little off it).
fn is_convex(poly: &[DVec2], tolerance: f64) -> bool {
    let n = poly.len();
    let twice_area: f64 = (0..n).map(|i| poly[i].perp_dot(poly[(i + 1) % n])).sum();
    if twice_area.abs() <= f64::EPSILON * poly.iter().map(|p| p.length_squared()).fold(1.0, f64::max) {
        return false;
    }
    let sign = twice_area.signum();
    (0..n).all(|i| {
        let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        // b's distance from the line a-c, negative when it bends the wrong way.
        let ac = c - a;
        let len = ac.length();
        len > 0.0 && sign * ac.perp_dot(a - b) / len >= -tolerance
    })
}

/// Refuses input whose indices are out of range, faces with fewer than three vertices or not convex when folded,
/// or non-finite points.
pub(crate) fn validate_input(input: &FlatInput) -> Result<(), LayerError> {
    let nv = input.vertices.len();
    let nf = input.faces.len();
    if let Some(v) = input.vertices.iter().position(|p| !p.is_finite()) {
        return Err(LayerError::new(vec![], format!("vertex {v} has a position that is not a finite number")));
    }
    if input.flipped.len() != nf {
        return Err(LayerError::new(vec![], format!("{} faces but {} flipped flags", nf, input.flipped.len())));
    }
    let snap = input
        .edges
        .iter()
        .filter(|e| e.ends.iter().all(|&v| v < nv))
        .map(|e| input.vertices[e.ends[0]].distance(input.vertices[e.ends[1]]))
        .fold(f64::INFINITY, f64::min)
        * SNAP_FRACTION;
    for (f, face) in input.faces.iter().enumerate() {
        if face.len() < 3 {
            return Err(LayerError::new(vec![f], format!("face {f} has fewer than three vertices")));
        }
        if let Some(&v) = face.iter().find(|&&v| v >= nv) {
            return Err(LayerError::new(vec![f], format!("face {f} names vertex {v}, past the {nv} vertices")));
        }
        if !is_convex(face.iter().map(|&v| input.vertices[v]).collect::<Vec<_>>().as_slice(), snap) {
            return Err(LayerError::new(vec![f], format!("face {f} is not convex, or has no area, when folded")));
        }
    }
    for (e, edge) in input.edges.iter().enumerate() {
        if edge.ends.iter().any(|&v| v >= nv) || edge.ends[0] == edge.ends[1] {
            return Err(LayerError::new(vec![], format!("edge {e} has ends {:?} (of {nv} vertices)", edge.ends)));
        }
        if let Some(f) = edge.faces.iter().flatten().find(|&&f| f >= nf) {
            return Err(LayerError::new(vec![], format!("edge {e} names face {f}, past the {nf} faces")));
        }
        if edge.faces[0].is_some() && edge.faces[0] == edge.faces[1] {
            return Err(LayerError::new(vec![], format!("edge {e} has the same face on both sides")));
        }
    }
    Ok(())
}
