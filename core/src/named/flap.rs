//! The faces a named fold moves: the flap under `at` on its side of the line (or the top n layers, or all), cut
//! along the line, checked for tearing.

use crate::crease::split_faces_along;
use crate::mesh::Mesh;
use crate::mesh::pick::faces_under;
use crate::mesh::{EdgeId, FaceId, VertexId};
use crate::named::line::FoldLine;
use crate::named::{FlapLayers, NamedFoldError, NamedLayers};
use glam::DVec2;

/// What a cut along a fold line left: the faces on `at`'s side that move, and the new creases.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CutFlap {
    /// The faces that move (all on the line's positive side).
    pub moving: Vec<FaceId>,
    /// Creases the cut made.
    pub new_creases: Vec<EdgeId>,
    /// Pairs (moving face, staying face) joined by an edge on the line: the fold's hinges.
    pub hinges: Vec<(FaceId, FaceId)>,
}

/// Which side of the line a vertex lies on: +1 the positive side, -1 the other, 0 on it.
pub fn vertex_side(mesh: &Mesh, line: &FoldLine, v: VertexId) -> i8 {
    let s = line.side(mesh.vertex(v).world.truncate());
    if s > line.eps {
        1
    } else if s < -line.eps {
        -1
    } else {
        0
    }
}

/// The faces the fold starts from: the topmost under `at`, the top n, or every face reaching the positive side.
pub fn seeds(mesh: &Mesh, line: &FoldLine, at: DVec2, layers: FlapLayers) -> Result<Vec<FaceId>, NamedFoldError> {
    let under = faces_under(mesh, at);
    if under.is_empty() {
        return Err(NamedFoldError::NothingUnder(at.x, at.y));
    }
    Ok(match layers {
        FlapLayers::Named(NamedLayers::Flap) => vec![under[0].face],
        FlapLayers::Count(0) => return Err(NamedFoldError::ZeroLayers),
        FlapLayers::Count(n) => under.iter().take(n as usize).map(|h| h.face).collect(),
        FlapLayers::Named(NamedLayers::All) => {
            mesh.face_ids().filter(|&f| mesh.face(f).vertices.iter().any(|&v| vertex_side(mesh, line, v) > 0)).collect()
        }
    })
}

/// Faces reached from the seeds through edges that have a part on the positive side of the line (so never across
/// it): the seeds with every layer joined to them on that side.
pub fn flood(mesh: &Mesh, line: &FoldLine, seeds: &[FaceId]) -> Vec<FaceId> {
    let sides = mesh.edge_faces();
    let mut neighbours: Vec<Vec<FaceId>> = vec![Vec::new(); mesh.face_count()];
    for (e, edge) in mesh.edges() {
        let s = sides[e.index()];
        let reaches = edge.ends.iter().any(|&v| vertex_side(mesh, line, v) > 0);
        if let (Some(l), Some(r), true) = (s.left, s.right, reaches) {
            neighbours[l.index()].push(r);
            neighbours[r.index()].push(l);
        }
    }
    let mut seen = vec![false; mesh.face_count()];
    let mut stack: Vec<FaceId> = seeds.to_vec();
    while let Some(f) = stack.pop() {
        if std::mem::replace(&mut seen[f.index()], true) {
            continue;
        }
        stack.extend(neighbours[f.index()].iter().copied().filter(|g| !seen[g.index()]));
    }
    mesh.face_ids().filter(|f| seen[f.index()]).collect()
}

/// Cuts the flooded faces along the line (made in `step`) and collects the pieces on the positive side; refused
/// when they are joined to staying paper off the line (a tear) or when nothing of them hinges on the line.
pub fn cut_flap(mesh: &mut Mesh, line: &FoldLine, flooded: &[FaceId], step: usize) -> Result<CutFlap, NamedFoldError> {
    let first_new = mesh.face_count();
    let (from, to) = (line.origin, line.origin + line.dir);
    let new_creases = split_faces_along(mesh, flooded, from, to, step);
    let candidates = flooded.iter().copied().chain((first_new..mesh.face_count()).map(FaceId::from_index));
    let positive = |mesh: &Mesh, f: FaceId| {
        let sides: Vec<i8> = mesh.face(f).vertices.iter().map(|&v| vertex_side(mesh, line, v)).collect();
        sides.iter().any(|&s| s > 0) && sides.iter().all(|&s| s >= 0)
    };
    let mut moving: Vec<FaceId> = candidates.filter(|&f| positive(mesh, f)).collect();
    moving.sort_unstable();
    moving.dedup();
    let hinges = hinges(mesh, line, &moving)?;
    if hinges.is_empty() {
        return Err(NamedFoldError::LineMissesFlap);
    }
    Ok(CutFlap { moving, new_creases, hinges })
}

/// The (moving, staying) face pairs across edges on the line; refused when a moving face shares an edge or a
/// corner off the line with a face that stays.
fn hinges(mesh: &Mesh, line: &FoldLine, moving: &[FaceId]) -> Result<Vec<(FaceId, FaceId)>, NamedFoldError> {
    let mut is_moving = vec![false; mesh.face_count()];
    moving.iter().for_each(|f| is_moving[f.index()] = true);
    let mut moves = vec![false; mesh.vertex_count()];
    for &f in moving {
        for &v in &mesh.face(f).vertices {
            moves[v.index()] = vertex_side(mesh, line, v) != 0;
        }
    }
    for (f, face) in mesh.faces() {
        if !is_moving[f.index()] && face.vertices.iter().any(|v| moves[v.index()]) {
            return Err(NamedFoldError::WouldTear);
        }
    }
    let sides = mesh.edge_faces();
    let mut out = Vec::new();
    for (e, _) in mesh.edges() {
        if let (Some(l), Some(r)) = (sides[e.index()].left, sides[e.index()].right)
            && is_moving[l.index()] != is_moving[r.index()]
        {
            out.push(if is_moving[l.index()] { (l, r) } else { (r, l) });
        }
    }
    Ok(out)
}
