//! The mesh invariants, checked in tests and debug builds after every operation.

use thiserror::Error;

use super::ids::EdgeId;
use super::{EdgeKind, Mesh};
use crate::geometry::tolerance::{AREA_EPS, CONVEX_EPS, WELD_EPS};
use crate::geometry::{cross2, segment_distance, signed_area};

/// A broken mesh invariant, found by [`Mesh::validate`].
#[derive(Debug, Error, PartialEq)]
pub enum MeshError {
    #[error("face {0} has fewer than three corners")]
    TooFewCorners(u32),
    #[error("face {0} is not convex and counter-clockwise in sheet space")]
    NotConvex(u32),
    #[error("side {1}-{2} of face {0} is not an edge of the mesh")]
    MissingEdge(u32, u32, u32),
    #[error("edge {0} is used by {1} faces on one side")]
    EdgeOveruse(u32, usize),
    #[error("edge {0} is a {1} but has {2} faces")]
    EdgeFaceCount(u32, &'static str, usize),
    #[error("border edge {0} does not lie on the sheet outline (a T-junction or a hole)")]
    BorderOffOutline(u32),
    #[error("face areas add up to {0}, the sheet has {1}")]
    AreaMismatch(f64, f64),
    #[error("vertex {0} has a position that is not finite")]
    NotFinite(u32),
}

impl Mesh {
    /// Checks that faces are convex and counter-clockwise, every face side is an edge, edges conform (a border edge
    /// has one face and lies on the outline, an interior edge has one face on each side, so no T-junction), positions
    /// are finite, and the sheet areas of the faces add up to the sheet.
    pub fn validate(&self) -> Result<(), MeshError> {
        for (id, v) in self.vertices() {
            if !v.world.is_finite() || !v.sheet.is_finite() {
                return Err(MeshError::NotFinite(id.raw()));
            }
        }
        let size2 = self.size() * self.size();
        let mut counts = vec![[0usize; 2]; self.edge_count()];
        for (fid, face) in self.faces() {
            let n = face.vertices.len();
            if n < 3 {
                return Err(MeshError::TooFewCorners(fid.raw()));
            }
            let pts = self.face_sheet(fid);
            let convex = (0..n)
                .all(|i| cross2(pts[(i + 1) % n] - pts[i], pts[(i + 2) % n] - pts[(i + 1) % n]) >= -CONVEX_EPS * size2);
            if !convex || signed_area(&pts) <= 0.0 {
                return Err(MeshError::NotConvex(fid.raw()));
            }
            for k in 0..n {
                let (a, b) = (face.vertices[k], face.vertices[(k + 1) % n]);
                let e = self.edge_between(a, b).ok_or(MeshError::MissingEdge(fid.raw(), a.raw(), b.raw()))?;
                let side = usize::from(self.edge(e).ends[0] != a);
                counts[e.index()][side] += 1;
            }
        }
        for (i, [left, right]) in counts.iter().copied().enumerate() {
            self.check_edge_use(EdgeId::from_index(i), left, right)?;
        }
        let total: f64 = self.face_ids().map(|f| self.face_area(f)).sum();
        let sheet = signed_area(self.outline());
        if (total - sheet).abs() > AREA_EPS * sheet {
            return Err(MeshError::AreaMismatch(total, sheet));
        }
        Ok(())
    }

    /// The largest difference between the world and sheet distance of two corners of one face: zero when every
    /// face is rigid (the isometry the default solver keeps).
    pub fn rigidity_error(&self) -> f64 {
        let mut worst = 0.0f64;
        for (_, face) in self.faces() {
            let v = &face.vertices;
            for a in 0..v.len() {
                for b in a + 1..v.len() {
                    let (p, q) = (self.vertex(v[a]), self.vertex(v[b]));
                    worst = worst.max(((p.world - q.world).length() - (p.sheet - q.sheet).length()).abs());
                }
            }
        }
        worst
    }

    fn check_edge_use(&self, id: EdgeId, left: usize, right: usize) -> Result<(), MeshError> {
        if left > 1 || right > 1 {
            return Err(MeshError::EdgeOveruse(id.raw(), left.max(right)));
        }
        let edge = self.edge(id);
        let used = left + right;
        match edge.kind {
            EdgeKind::Border => {
                if used != 1 {
                    return Err(MeshError::EdgeFaceCount(id.raw(), "border", used));
                }
                let outline = self.outline();
                let n = outline.len();
                let on_outline =
                    |p| (0..n).any(|i| segment_distance(p, outline[i], outline[(i + 1) % n]) <= WELD_EPS * self.size());
                let [a, b] = edge.ends.map(|v| self.vertex(v).sheet);
                if !on_outline(a) || !on_outline(b) || !on_outline((a + b) / 2.0) {
                    return Err(MeshError::BorderOffOutline(id.raw()));
                }
            }
            EdgeKind::Crease | EdgeKind::Facet => {
                if used != 2 {
                    let kind = if edge.kind == EdgeKind::Crease { "crease" } else { "facet" };
                    return Err(MeshError::EdgeFaceCount(id.raw(), kind, used));
                }
            }
        }
        Ok(())
    }
}
