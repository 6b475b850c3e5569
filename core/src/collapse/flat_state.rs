//! The collapse at 100 %: the pattern placed flat from the root face, its layer orders solved, the chosen one
//! written as the faces' stack ranks (as the named folds write theirs).

use std::collections::BTreeMap;

use glam::DVec2;

use super::CollapseError;
use super::motion::Frame;
use super::pattern::Pattern;
use crate::flat::{FlatInput, LayerOrder, Solution, SolveOptions, check, enumerate, fold_flat, solve};
use crate::mesh::{FaceId, Mesh};
use crate::named::ranks_from_pairs;

/// A flat-folded state of the pattern in the root face's frame, with its layer orders counted.
#[derive(Clone, Debug)]
pub struct FlatState {
    /// Each vertex's folded point, in the root face's sheet frame (the root stays where it is, front up).
    pub folded: Vec<DVec2>,
    pub input: FlatInput,
    pub solution: Solution,
}

/// Places the pattern flat and solves its layers. Refused, naming the vertex or the faces, when it does not fold
/// flat (Kawasaki) or has no layer order.
pub fn solve_flat(pattern: &Pattern, root: usize) -> Result<FlatState, CollapseError> {
    let (folded, flipped) = fold_flat(&pattern.sheet, &pattern.faces, &pattern.edges, root)
        .map_err(|e| CollapseError::NotFlatFoldable(e.to_string()))?;
    let input = FlatInput::from_crease_pattern(folded.clone(), pattern.faces.clone(), flipped, &pattern.edges)
        .map_err(|e| CollapseError::NotFlatFoldable(e.to_string()))?;
    let solution = solve(&input, &SolveOptions::default()).map_err(|e| CollapseError::NoLayerOrder(e.to_string()))?;
    Ok(FlatState { folded, input, solution })
}

impl FlatState {
    /// Layer order number `state` (from 0, in [`enumerate`]'s order), checked.
    pub fn order(&self, state: usize) -> Result<LayerOrder, CollapseError> {
        let order = if state == 0 {
            self.solution.order.clone()
        } else {
            let all = enumerate(&self.input, &SolveOptions::default(), state + 1)
                .map_err(|e| CollapseError::NoLayerOrder(e.to_string()))?;
            all.into_iter().nth(state).ok_or(CollapseError::NoSuchState { state, states: self.solution.states })?
        };
        check(&self.input, &order).map_err(|e| CollapseError::NoLayerOrder(e.to_string()))?;
        Ok(order)
    }

    /// Per edge of the pattern: whether a U crease ends up a valley in `order` (`None` for other edges).
    pub fn unassigned_valleys(&self, pattern: &Pattern, order: &LayerOrder) -> Vec<Option<bool>> {
        self.input
            .edges
            .iter()
            .zip(&pattern.edges)
            .map(|(e, (_, c))| match (c, e.faces) {
                ('U', [Some(f), Some(g)]) => {
                    // g lies on f's front side: above f while f's front is up, below it while f is flipped.
                    order.above(g, f).map(|g_above| g_above != self.input.flipped[f])
                }
                _ => None,
            })
            .collect()
    }

    /// Moves every vertex to its flat place (the root's frame carried to where the root lies) and writes the
    /// order as stack ranks. Returns a note when the order holds a cycle that ranks cannot keep.
    pub fn write(&self, mesh: &mut Mesh, root_frame: Frame, order: &LayerOrder) -> Option<String> {
        let positions: Vec<_> = self.folded.iter().map(|&p| root_frame.apply(p)).collect();
        mesh.set_world_positions(&positions);
        // The solver's "above" is along the root's front; a root lying back up reads the stack the other way.
        let up = root_frame.rotation.z_axis.z >= 0.0;
        let above: BTreeMap<(FaceId, FaceId), bool> =
            order.pairs().map(|(f, g, a)| ((FaceId::from_index(f), FaceId::from_index(g)), a == up)).collect();
        let old: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        match ranks_from_pairs(mesh.face_count(), &above, &old) {
            Some(ranks) => {
                for f in mesh.face_ids() {
                    mesh.set_stack(f, ranks[f.index()]);
                }
                None
            }
            None => {
                // A cyclic order (a square twist): each face ranked by how many faces it lies above.
                let mut count = vec![0i64; mesh.face_count()];
                for (&(f, g), &a) in &above {
                    count[if a { f.index() } else { g.index() }] += 1;
                }
                for f in mesh.face_ids() {
                    mesh.set_stack(f, count[f.index()]);
                }
                Some(
                    "the layer order is cyclic (valid where faces overlap, but no single stack); the stack \
                      shown only approximates it"
                        .into(),
                )
            }
        }
    }
}
