//! The layer order a named fold leaves: pairs that did not move keep their order, the fold's own hinges get the
//! order its kind says, and the rest follow the kind's preference where the paper allows it.

use std::collections::{BTreeMap, BTreeSet};

use crate::flat::{FlatEdge, FlatInput, LayerOrder, SolveOptions, check, overlapping_pairs, solve};
use crate::mesh::FaceId;
use crate::mesh::Mesh;
use crate::named::NamedFoldError;
use crate::named::flat_view::{FlatView, key};

/// How the faces that moved keep their order among themselves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Within {
    /// One rigid flip of them all: every pair's world order reverses (a valley or mountain fold).
    Reversed,
    /// Each pair keeps its world order (a motion that does not turn the paper over).
    Kept,
    /// Nothing is fixed: the kind's preference and the solver decide (reverse folds nest the layers they tuck).
    Free,
}

/// What a fold asks of the layer order after its faces have moved.
pub struct OrderRequest<'a> {
    /// The order before the fold, read on the cut mesh where it lay.
    pub before: &'a FlatView,
    /// Per face: the group of faces it moved with (one rigid motion each), `None` for faces that stayed.
    pub group: &'a [Option<usize>],
    /// Per group: how its faces keep their order among themselves.
    pub within: &'a [Within],
    /// Pairs `(f, g, f_above_g)` the fold's kind decides (its hinges).
    pub fixed: Vec<(FaceId, FaceId, bool)>,
    /// The value to try first for a pair no rule fixes: whether the first face should lie above the second.
    pub prefer: &'a dyn Fn(FaceId, FaceId) -> bool,
}

/// Finds the order for the mesh's new positions, checks it, and writes it as the faces' stack ranks.
///
/// Every overlapping pair is given the value its rule fixes, or else the one the fold prefers. When that order
/// passes the checker and stacks without a cycle it is taken as it is: it is the state the layer solver
/// ([`crate::flat`]) would reach first, since the solver tries each free pair's preferred value first and, with a
/// valid state along that path, never has to back up. So a fold through all layers of a tall stack (every pair fixed or preferred, n³ transitivity
/// triples for the solver) costs the checker's O(n²) clipping and an O(n³/64) bit-row cycle test. Only when the
/// checker refuses it (a flap tucked into a pocket), or a group's order within is free (a reverse fold's nesting),
/// does the solver search.
pub fn relayer(mesh: &mut Mesh, request: &OrderRequest) -> Result<(), NamedFoldError> {
    let input = flat_input(mesh);
    let fixed_by_kind: BTreeMap<(FaceId, FaceId), bool> =
        request.fixed.iter().map(|&(f, g, up)| (key(f, g), if f < g { up } else { !up })).collect();
    let pairs = overlapping_pairs(&input);
    let mut fixed: Vec<(usize, usize, bool)> = Vec::new();
    // Every pair's value: the fixed one, else the preferred one (the order the shortcut tries).
    let mut guess: Vec<(usize, usize, bool)> = Vec::with_capacity(pairs.len());
    for &(a, b) in &pairs {
        let (f, g) = (FaceId::from_index(a), FaceId::from_index(b));
        let groups = (request.group[a], request.group[b]);
        let before = request.before.is_above(f, g);
        let value = match (fixed_by_kind.get(&key(f, g)), groups, before) {
            (Some(&v), _, _) => Some(if f < g { v } else { !v }),
            (None, (None, None), Some(v)) => Some(v),
            (None, (Some(x), Some(y)), Some(v)) if x == y => match request.within.get(x) {
                Some(Within::Reversed) => Some(!v),
                Some(Within::Free) => None,
                _ => Some(v),
            },
            _ => None,
        };
        if let Some(v) = value {
            fixed.push((a, b, v));
        }
        guess.push((a, b, value.unwrap_or_else(|| (request.prefer)(f, g))));
    }
    let prefer = |a: usize, b: usize| Some((request.prefer)(FaceId::from_index(a), FaceId::from_index(b)));
    let options = SolveOptions { fixed: &fixed, prefer: &prefer, max_states: 1 };
    // A group free within (a reverse fold's tucked layers) leaves the nesting to the search: the preferred order
    // is seldom valid there, and trying it would cost a check.
    let determined = !request.within.contains(&Within::Free);
    let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
    // The preferred order must also stack without a cycle anywhere: the checker looks for cycles only over a
    // region three faces share, and a sliver it lets pass can still close one (fuzzing found such a fold).
    let shortcut = if determined { checked(&input, LayerOrder::from_pairs(guess)) } else { None };
    let shortcut = shortcut.and_then(|order| ranks_of(&order, &stacks).map(|ranks| (order, ranks)));
    let ranks = match shortcut {
        Some((order, ranks)) => {
            // Debug builds (every test, and fuzzing) hold the shortcut to its claim: where the solver finds a
            // state, it is this one. (The solver may also call a sliver-thin overlap a conflict where the checker
            // and Rabbit Ear accept the order, as fuzzing found: then the checked order stands.)
            #[cfg(debug_assertions)]
            {
                let solved = solve(&input, &options).map(|s| s.order);
                debug_assert!(
                    !matches!(&solved, Ok(s) if s != &order),
                    "the preferred order is not the solver's: {solved:?}"
                );
            }
            #[cfg(not(debug_assertions))]
            let _ = order;
            ranks
        }
        None => {
            let solution = solve(&input, &options).map_err(|e| NamedFoldError::NoLayerOrder(e.to_string()))?;
            check(&input, &solution.order).map_err(|e| NamedFoldError::NoLayerOrder(e.to_string()))?;
            ranks_of(&solution.order, &stacks).ok_or_else(|| {
                NamedFoldError::NoLayerOrder("the layers lie in a cycle, which this version cannot keep".into())
            })?
        }
    };
    for f in mesh.face_ids() {
        mesh.set_stack(f, ranks[f.index()]);
    }
    Ok(())
}

/// A stack rank per face that agrees with `order` (see [`ranks_from_pairs`]); `None` when its pairs make a cycle.
fn ranks_of(order: &LayerOrder, stacks: &[i64]) -> Option<Vec<i64>> {
    let above: BTreeMap<(FaceId, FaceId), bool> =
        order.pairs().map(|(f, g, up)| ((FaceId::from_index(f), FaceId::from_index(g)), up)).collect();
    ranks_from_pairs(stacks.len(), &above, stacks)
}

/// `order` when the checker accepts it; `None` when it does not (the solver must search) or the input cannot be
/// checked.
fn checked(input: &FlatInput, order: LayerOrder) -> Option<LayerOrder> {
    check(input, &order).ok().map(|()| order)
}

/// The mesh as the layer solver reads it: top-view positions, faces, which faces are flipped, and every edge
/// (folded where its two faces face opposite ways), with no assignment fixed.
pub fn flat_input(mesh: &Mesh) -> FlatInput {
    let sides = mesh.edge_faces();
    let flipped: Vec<bool> = mesh.face_ids().map(|f| mesh.face_normal(f).z < 0.0).collect();
    let edges = mesh
        .edges()
        .map(|(e, edge)| {
            let s = sides[e.index()];
            let faces = [s.left.map(FaceId::index), s.right.map(FaceId::index)];
            let folded = matches!(faces, [Some(a), Some(b)] if flipped[a] != flipped[b]);
            FlatEdge { ends: edge.ends.map(|v| v.index()), faces, folded, assignment: None }
        })
        .collect();
    FlatInput {
        vertices: mesh.vertices().map(|(_, v)| v.world.truncate()).collect(),
        faces: mesh.faces().map(|(_, f)| f.vertices.iter().map(|v| v.index()).collect()).collect(),
        flipped,
        edges,
    }
}

/// A rank per face (higher = nearer the viewer) that agrees with every pair of `above`, or `None` when the pairs
/// contain a cycle. Ties go by the old rank, then by id, so faces no pair orders keep their place.
pub fn ranks_from_pairs(faces: usize, above: &BTreeMap<(FaceId, FaceId), bool>, old: &[i64]) -> Option<Vec<i64>> {
    // Edges lower -> upper; Kahn's algorithm from the bottom, lowest old rank first.
    let mut ups: Vec<Vec<usize>> = vec![Vec::new(); faces];
    let mut below_count = vec![0usize; faces];
    for (&(f, g), &f_above) in above {
        let (lo, hi) = if f_above { (g.index(), f.index()) } else { (f.index(), g.index()) };
        ups[lo].push(hi);
        below_count[hi] += 1;
    }
    let mut ready: BTreeSet<(i64, usize)> = (0..faces).filter(|&f| below_count[f] == 0).map(|f| (old[f], f)).collect();
    let mut rank = vec![0i64; faces];
    let mut next = 0i64;
    while let Some(&(r, f)) = ready.iter().next() {
        ready.remove(&(r, f));
        rank[f] = next;
        next += 1;
        for &h in &ups[f] {
            below_count[h] -= 1;
            if below_count[h] == 0 {
                ready.insert((old[h], h));
            }
        }
    }
    (next as usize == faces).then_some(rank)
}
