//! Rigid motions of the top-view plane (reflections, rotations and their compositions) and how they move faces:
//! every vertex must land in one place whichever face it is moved with, or the paper would tear.

use glam::{DMat2, DVec2};

use crate::mesh::Mesh;
use crate::mesh::{FaceId, VertexId};
use crate::named::NamedFoldError;
use crate::named::line::FoldLine;

/// A rigid motion of the plane: p -> m p + t, with m orthogonal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iso2 {
    m: DMat2,
    t: DVec2,
}

impl Iso2 {
    pub const IDENTITY: Iso2 = Iso2 { m: DMat2::IDENTITY, t: DVec2::ZERO };

    /// The mirror across a line.
    pub fn reflect(line: &FoldLine) -> Self {
        let d = line.dir;
        let m = DMat2::from_cols(
            DVec2::new(2.0 * d.x * d.x - 1.0, 2.0 * d.x * d.y),
            DVec2::new(2.0 * d.x * d.y, 2.0 * d.y * d.y - 1.0),
        );
        Self { m, t: line.origin - m * line.origin }
    }

    /// `self` after `first`.
    pub fn after(self, first: Iso2) -> Self {
        Self { m: self.m * first.m, t: self.m * first.t + self.t }
    }

    pub fn apply(&self, p: DVec2) -> DVec2 {
        self.m * p + self.t
    }
}

/// Moves every face by its motion (`None`: it stays). Refused when a vertex would land in two places.
pub fn move_faces(mesh: &mut Mesh, motion: &[Option<Iso2>], eps: f64) -> Result<(), NamedFoldError> {
    let mut landing: Vec<Option<DVec2>> = vec![None; mesh.vertex_count()];
    for (f, face) in mesh.faces() {
        let m = motion[f.index()].unwrap_or(Iso2::IDENTITY);
        for &v in &face.vertices {
            let p = m.apply(mesh.vertex(v).world.truncate());
            match landing[v.index()] {
                Some(q) if (q - p).length() > eps => return Err(NamedFoldError::WouldTear),
                Some(_) => {}
                None => landing[v.index()] = Some(p),
            }
        }
    }
    for (i, p) in landing.into_iter().enumerate() {
        if let Some(p) = p {
            let v = VertexId::from_index(i);
            let z = mesh.vertex(v).world.z;
            mesh.set_world(v, p.extend(z));
        }
    }
    Ok(())
}

/// The faces joined to `seed` through flat edges (both sides facing the same way): one layer's stretch of paper.
pub fn flat_region(mesh: &Mesh, flipped: &[bool], seed: FaceId) -> Vec<FaceId> {
    let sides = mesh.edge_faces();
    let mut neighbours: Vec<Vec<FaceId>> = vec![Vec::new(); mesh.face_count()];
    for (e, _) in mesh.edges() {
        if let (Some(l), Some(r)) = (sides[e.index()].left, sides[e.index()].right)
            && flipped[l.index()] == flipped[r.index()]
        {
            neighbours[l.index()].push(r);
            neighbours[r.index()].push(l);
        }
    }
    let mut seen = vec![false; mesh.face_count()];
    let mut stack = vec![seed];
    while let Some(f) = stack.pop() {
        if std::mem::replace(&mut seen[f.index()], true) {
            continue;
        }
        stack.extend(neighbours[f.index()].iter().copied().filter(|g| !seen[g.index()]));
    }
    mesh.face_ids().filter(|f| seen[f.index()]).collect()
}

/// Which side of a line a face lies on: +1 / -1 when all its corners are on that side or on the line, 0 when it
/// has corners on both sides (or none off the line).
pub fn face_side(mesh: &Mesh, line: &FoldLine, f: FaceId) -> i8 {
    let mut side = 0i8;
    for &v in &mesh.face(f).vertices {
        let s = line.side(mesh.vertex(v).world.truncate());
        let here = if s > line.eps {
            1
        } else if s < -line.eps {
            -1
        } else {
            0
        };
        if here != 0 {
            if side != 0 && side != here {
                return 0;
            }
            side = here;
        }
    }
    side
}

/// Cuts `faces` along the whole line (creases made in `step`) and returns them with the new pieces.
pub fn cut_region(mesh: &mut Mesh, faces: &[FaceId], line: &FoldLine, step: usize) -> Vec<FaceId> {
    let first_new = mesh.face_count();
    crate::crease::split_faces_along(mesh, faces, line.origin, line.origin + line.dir, step);
    faces.iter().copied().chain((first_new..mesh.face_count()).map(FaceId::from_index)).collect()
}

/// Pairs of faces of `a` and `b` that share an edge.
pub fn adjacent_pairs(mesh: &Mesh, a: &[FaceId], b: &[FaceId]) -> Vec<(FaceId, FaceId)> {
    let mut in_a = vec![false; mesh.face_count()];
    let mut in_b = vec![false; mesh.face_count()];
    a.iter().for_each(|f| in_a[f.index()] = true);
    b.iter().for_each(|f| in_b[f.index()] = true);
    let sides = mesh.edge_faces();
    let mut out = Vec::new();
    for s in sides {
        if let (Some(l), Some(r)) = (s.left, s.right) {
            if in_a[l.index()] && in_b[r.index()] {
                out.push((l, r));
            } else if in_a[r.index()] && in_b[l.index()] {
                out.push((r, l));
            }
        }
    }
    out
}
