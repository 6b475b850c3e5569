//! A fold line in the default top view and the side of it a point lies on.

use glam::{DVec2, DVec3};

use crate::geometry::cross2;
use crate::geometry::tolerance::WELD_EPS;
use crate::named::NamedFoldError;

/// An infinite line through two top-view points, with a tolerance for "on the line" in world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldLine {
    pub origin: DVec2,
    /// Unit direction.
    pub dir: DVec2,
    /// Points this close to the line (world units) lie on it.
    pub eps: f64,
}

impl FoldLine {
    /// The line through `from` and `to`; `size` is the sheet size the tolerance scales with.
    pub fn new(from: DVec2, to: DVec2, size: f64) -> Result<Self, NamedFoldError> {
        let eps = WELD_EPS * size;
        if !from.is_finite() || !to.is_finite() || (to - from).length() <= eps {
            return Err(NamedFoldError::BadLine);
        }
        Ok(Self { origin: from, dir: (to - from).normalize(), eps })
    }

    /// Signed distance (positive on the left of from → to).
    pub fn side(&self, p: DVec2) -> f64 {
        cross2(self.dir, p - self.origin)
    }

    /// The mirror image of a world point across the vertical plane through the line (z kept).
    pub fn reflect(&self, p: DVec3) -> DVec3 {
        let q = p.truncate() - self.origin;
        let along = self.dir * q.dot(self.dir);
        let r = self.origin + along * 2.0 - q;
        DVec3::new(r.x, r.y, p.z)
    }

    /// The same line, oriented so that `at` lies on its positive side; refused when `at` is on it.
    pub fn facing(self, at: DVec2) -> Result<Self, NamedFoldError> {
        let s = self.side(at);
        if s.abs() <= self.eps {
            return Err(NamedFoldError::AtOnLine(at.x, at.y));
        }
        Ok(if s > 0.0 { self } else { Self { dir: -self.dir, ..self } })
    }

    /// The point of the line nearest `p`.
    pub fn project(&self, p: DVec2) -> DVec2 {
        self.origin + self.dir * (p - self.origin).dot(self.dir)
    }
}
