//! Placing a crease pattern flat: a walk over the faces from a root, reflecting across every folded crease.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use glam::{DMat2, DVec2};

use super::{FlatEdge, FlatInput, LayerError, Mv};

/// Two placements of one vertex farther apart than this fraction of the shortest sheet edge mean the crease
/// pattern does not fold flat there (Kawasaki fails). A quarter of the arrangement's snapping distance: closer
/// placements (patterns drawn to a few digits) snap to one point.
pub const PLACE_FRACTION: f64 = super::SNAP_FRACTION / 4.0;

/// What crossing an edge does to a face's placement.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Crossing {
    Reflect,
    Keep,
    Closed,
}

fn crossing(assignment: char) -> Option<Crossing> {
    match assignment.to_ascii_uppercase() {
        'M' | 'V' | 'U' => Some(Crossing::Reflect),
        'F' | 'B' => Some(Crossing::Keep),
        'C' => Some(Crossing::Closed),
        _ => None,
    }
}

/// The sides of every face, by their sorted vertex pair: (face, position of the side in the face).
fn face_sides(faces: &[Vec<usize>]) -> HashMap<(usize, usize), Vec<usize>> {
    let mut sides: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (f, face) in faces.iter().enumerate() {
        for (i, &a) in face.iter().enumerate() {
            let b = face[(i + 1) % face.len()];
            sides.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    sides
}

/// Places every face of a crease pattern flat by a walk from face `root` (kept where it is, front up), reflecting
/// across M, V and U edges (longest first, fewest steps first) and keeping F/B placements. Returns each vertex's
/// folded position and each face's `flipped` (back up) from the parity of its reflections. A vertex whose
/// placements disagree (the pattern is not flat-foldable there: Kawasaki) is an error naming it.
pub fn fold_flat(
    sheet: &[DVec2],
    faces: &[Vec<usize>],
    edges: &[([usize; 2], char)],
    root: usize,
) -> Result<(Vec<DVec2>, Vec<bool>), LayerError> {
    if root >= faces.len() {
        return Err(LayerError::new(vec![], format!("root face {root} is past the {} faces", faces.len())));
    }
    for (f, face) in faces.iter().enumerate() {
        if face.len() < 3 || face.iter().any(|&v| v >= sheet.len()) {
            return Err(LayerError::new(vec![f], format!("face {f} has fewer than three vertices or a bad index")));
        }
    }
    let mut kinds: HashMap<(usize, usize), Crossing> = HashMap::with_capacity(edges.len());
    let mut min_len = f64::INFINITY;
    for (e, &([a, b], c)) in edges.iter().enumerate() {
        let kind = crossing(c).ok_or_else(|| LayerError::new(vec![], format!("edge {e} has assignment {c:?}")))?;
        if a >= sheet.len() || b >= sheet.len() || a == b {
            return Err(LayerError::new(vec![], format!("edge {e} has ends {a}, {b} (of {} vertices)", sheet.len())));
        }
        kinds.insert((a.min(b), a.max(b)), kind);
        min_len = min_len.min(sheet[a].distance(sheet[b]));
    }
    let tolerance = min_len * PLACE_FRACTION;
    let sides = face_sides(faces);

    let mut placement: Vec<Option<(DMat2, DVec2, bool)>> = vec![None; faces.len()];
    let mut folded: Vec<Option<(DVec2, usize)>> = vec![None; sheet.len()];
    // Walk: (steps from the root, longest edge first) -> (face, placement).
    let mut heap: BinaryHeap<(Reverse<usize>, u64, usize, usize)> = BinaryHeap::new();
    let mut pending: Vec<(DMat2, DVec2, bool)> = vec![(DMat2::IDENTITY, DVec2::ZERO, false)];
    heap.push((Reverse(0), u64::MAX, root, 0));
    while let Some((Reverse(depth), _, f, k)) = heap.pop() {
        if placement[f].is_some() {
            continue;
        }
        let (m, t, flip) = pending[k];
        placement[f] = Some((m, t, flip));
        for &v in &faces[f] {
            let p = m * sheet[v] + t;
            match folded[v] {
                None => folded[v] = Some((p, f)),
                Some((q, g)) if q.distance(p) > tolerance => {
                    return Err(LayerError::new(
                        vec![f, g],
                        format!(
                            "vertex {v} does not fold flat: faces {g} and {f} place it {:.3e} apart (Kawasaki)",
                            q.distance(p)
                        ),
                    ));
                }
                Some(_) => {}
            }
        }
        let face = &faces[f];
        for (i, &a) in face.iter().enumerate() {
            let b = face[(i + 1) % face.len()];
            let key = (a.min(b), a.max(b));
            let kind = kinds.get(&key).copied().unwrap_or(Crossing::Keep);
            if kind == Crossing::Closed {
                continue;
            }
            for &g in sides.get(&key).into_iter().flatten() {
                if g == f || placement[g].is_some() {
                    continue;
                }
                let next = match kind {
                    Crossing::Reflect => {
                        let (pa, pb) = (m * sheet[a] + t, m * sheet[b] + t);
                        let r = reflection((pb - pa).normalize_or_zero());
                        (r * m, r * (t - pa) + pa, !flip)
                    }
                    _ => (m, t, flip),
                };
                pending.push(next);
                let len = sheet[a].distance(sheet[b]);
                heap.push((Reverse(depth + 1), len.to_bits(), g, pending.len() - 1));
            }
        }
    }
    if let Some(f) = placement.iter().position(Option::is_none) {
        return Err(LayerError::new(vec![f], format!("face {f} is not joined to root face {root}")));
    }
    let vertices = folded.iter().enumerate().map(|(v, p)| p.map_or(sheet[v], |(p, _)| p)).collect();
    let flipped = placement.iter().map(|p| p.is_some_and(|(_, _, flip)| flip)).collect();
    Ok((vertices, flipped))
}

/// The reflection across a line through the origin with unit direction u.
fn reflection(u: DVec2) -> DMat2 {
    DMat2::from_cols(
        DVec2::new(2.0 * u.x * u.x - 1.0, 2.0 * u.x * u.y),
        DVec2::new(2.0 * u.x * u.y, 2.0 * u.y * u.y - 1.0),
    )
}

impl FlatInput {
    /// A flat state from a crease pattern's faces and (ends, assignment) edges, with folded positions and flips
    /// from [`fold_flat`]: M/V creases are folded with their assignment, U folded and free, F/B flat, C cut (two
    /// border edges).
    pub fn from_crease_pattern(
        vertices: Vec<DVec2>,
        faces: Vec<Vec<usize>>,
        flipped: Vec<bool>,
        edges: &[([usize; 2], char)],
    ) -> Result<Self, LayerError> {
        let sides = face_sides(&faces);
        let mut out = Vec::with_capacity(edges.len());
        for (e, &([a, b], c)) in edges.iter().enumerate() {
            let on: &[usize] = sides.get(&(a.min(b), a.max(b))).map_or(&[], Vec::as_slice);
            if on.len() > 2 {
                return Err(LayerError::new(on.to_vec(), format!("edge {e} borders {} faces", on.len())));
            }
            let pair = [on.first().copied(), on.get(1).copied()];
            let (folded, assignment) = match c.to_ascii_uppercase() {
                'M' => (true, Some(Mv::Mountain)),
                'V' => (true, Some(Mv::Valley)),
                'U' => (true, None),
                'F' | 'B' | 'C' => (false, None),
                _ => return Err(LayerError::new(vec![], format!("edge {e} has assignment {c:?}"))),
            };
            let folded = folded && pair[1].is_some();
            if c.eq_ignore_ascii_case(&'C') && pair[1].is_some() {
                out.push(FlatEdge { ends: [a, b], faces: [pair[0], None], folded: false, assignment: None });
                out.push(FlatEdge { ends: [a, b], faces: [pair[1], None], folded: false, assignment: None });
            } else {
                out.push(FlatEdge { ends: [a, b], faces: pair, folded, assignment });
            }
        }
        Ok(Self { vertices, faces, flipped, edges: out })
    }
}
