//! Creasing by drawing: the plane of a stroke splits the faces under it, in every layer or the topmost only.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::geometry::tolerance::{MIN_STROKE, PLANE_EPS, WELD_EPS};
use crate::mesh::pick::pick_top;
use crate::mesh::{EdgeId, FaceId, Mesh, VertexId};

/// Why a crease stroke was refused.
#[derive(Debug, Error, PartialEq)]
pub enum CreaseError {
    #[error("the stroke has zero length")]
    ZeroLength,
    #[error("the stroke from ({0:.4}, {1:.4}) to ({2:.4}, {3:.4}) crosses no paper")]
    MissesPaper(f64, f64, f64, f64),
    #[error("stroke points must be finite numbers")]
    NotFinite,
}

/// Which stacked layers an operation reaches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Layers {
    /// Every layer under the stroke or touch.
    All,
    /// The topmost layer only.
    Top,
}

/// What a crease did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CutReport {
    /// Faces that were split (each gained one new face).
    pub split_faces: Vec<FaceId>,
    /// The crease edges the cut made.
    pub new_creases: Vec<EdgeId>,
}

/// The vertical plane through a stroke in the default top view.
#[derive(Clone, Copy, Debug)]
pub struct StrokePlane {
    origin: DVec2,
    dir: DVec2,
    length: f64,
}

impl StrokePlane {
    /// The plane of a stroke, refused when the stroke has no direction.
    pub fn new(from: DVec2, to: DVec2, sheet_size: f64) -> Result<Self, CreaseError> {
        if !from.is_finite() || !to.is_finite() {
            return Err(CreaseError::NotFinite);
        }
        let length = (to - from).length();
        if length <= MIN_STROKE * sheet_size {
            return Err(CreaseError::ZeroLength);
        }
        Ok(Self { origin: from, dir: (to - from) / length, length })
    }

    /// Signed distance of a world point from the plane (positive on the stroke's left in the top view).
    pub fn distance(&self, p: DVec3) -> f64 {
        crate::geometry::cross2(self.dir, p.truncate() - self.origin)
    }

    /// Position of a world point's projection along the stroke, 0 at its start, `length` at its end.
    pub fn along(&self, p: DVec3) -> f64 {
        self.dir.dot(p.truncate() - self.origin)
    }
}

/// Cuts the faces under the stroke `from`-`to` (world x, y in the top view), recording new creases as made in
/// `step`. A face is cut all the way across: creases run from side to side of a face.
pub fn cut(mesh: &mut Mesh, from: DVec2, to: DVec2, layers: Layers, step: usize) -> Result<CutReport, CreaseError> {
    let plane = StrokePlane::new(from, to, mesh.size())?;
    let chords = faces_under_stroke(mesh, &plane);
    if chords.is_empty() && !stroke_meets_paper(mesh, &plane) {
        return Err(CreaseError::MissesPaper(from.x, from.y, to.x, to.y));
    }
    let targets: Vec<FaceId> = match layers {
        Layers::All => chords.iter().map(|c| c.face).collect(),
        Layers::Top => chords
            .iter()
            .filter(|c| pick_top(mesh, c.midpoint).map(|h| h.face) == Some(c.face))
            .map(|c| c.face)
            .collect(),
    };
    let mut report = CutReport::default();
    for face in targets {
        if let Some((_new_face, crease)) = split_face_by_plane(mesh, face, &plane, step) {
            report.split_faces.push(face);
            report.new_creases.push(crease);
        }
    }
    Ok(report)
}

/// Splits each of `faces` along the whole line through `from` and `to` (top view), recording the creases as made
/// in `step`; faces the line does not cross are left as they are. Returns the new crease edges.
pub(crate) fn split_faces_along(mesh: &mut Mesh, faces: &[FaceId], from: DVec2, to: DVec2, step: usize) -> Vec<EdgeId> {
    let Ok(plane) = StrokePlane::new(from, to, mesh.size()) else {
        return Vec::new();
    };
    faces.iter().filter_map(|&f| split_face_by_plane(mesh, f, &plane, step).map(|(_, crease)| crease)).collect()
}

/// A face that the stroke's plane crosses within the stroke, and the top-view middle of that crossing.
struct Chord {
    face: FaceId,
    midpoint: DVec2,
}

fn faces_under_stroke(mesh: &Mesh, plane: &StrokePlane) -> Vec<Chord> {
    let eps = PLANE_EPS * mesh.size();
    let mut chords = Vec::new();
    for face in mesh.face_ids() {
        let pts = mesh.face_world(face);
        let d: Vec<f64> = pts.iter().map(|&p| plane.distance(p)).collect();
        if !(d.iter().any(|&x| x > eps) && d.iter().any(|&x| x < -eps)) {
            continue;
        }
        let crossings = plane_crossings(&pts, &d, eps);
        let (lo, hi) = crossings.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
            let s = plane.along(*p);
            (lo.min(s), hi.max(s))
        });
        let weld = WELD_EPS * mesh.size();
        let (from, to) = (lo.max(0.0), hi.min(plane.length));
        // A face seen edge-on (standing up) meets the plane in a chord that looks like a point from above: it is
        // under the stroke when that point is (strictly: a stroke that ends at a standing flap does not cut it).
        let edge_on = hi - lo <= weld && lo > weld && hi < plane.length - weld;
        if to - from > weld || edge_on {
            let mid = plane.origin + plane.dir * ((from + to) / 2.0);
            chords.push(Chord { face, midpoint: mid });
        }
    }
    chords
}

/// Whether the stroke passes over any paper at all (it may lie along existing creases and cut nothing).
fn stroke_meets_paper(mesh: &Mesh, plane: &StrokePlane) -> bool {
    let samples = 64;
    (0..=samples).any(|i| {
        let xy = plane.origin + plane.dir * (plane.length * i as f64 / samples as f64);
        pick_top(mesh, xy).is_some()
    })
}

/// World points where a face's outline meets the plane (vertices on it, and edge crossings).
fn plane_crossings(pts: &[DVec3], d: &[f64], eps: f64) -> Vec<DVec3> {
    let n = pts.len();
    let mut out = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        if d[i].abs() <= eps {
            out.push(pts[i]);
        } else if d[j].abs() > eps && (d[i] > 0.0) != (d[j] > 0.0) {
            out.push(pts[i].lerp(pts[j], d[i] / (d[i] - d[j])));
        }
    }
    out
}

/// Splits one face along the plane; `None` when the plane only runs along its sides.
fn split_face_by_plane(mesh: &mut Mesh, face: FaceId, plane: &StrokePlane, step: usize) -> Option<(FaceId, EdgeId)> {
    let eps = PLANE_EPS * mesh.size();
    let weld = WELD_EPS * mesh.size();
    let verts = mesh.face(face).vertices.clone();
    let d: Vec<f64> = verts.iter().map(|&v| plane.distance(mesh.vertex(v).world)).collect();
    let n = verts.len();
    // The chord's ends: corners on the plane, corners within the weld distance of a crossing, new edge points.
    let mut chord: Vec<VertexId> = (0..n).filter(|&i| d[i].abs() <= eps).map(|i| verts[i]).collect();
    let mut to_split = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        if d[i].abs() <= eps || d[j].abs() <= eps || (d[i] > 0.0) == (d[j] > 0.0) {
            continue;
        }
        let (a, b) = (verts[i], verts[j]);
        let t = d[i] / (d[i] - d[j]);
        let length = (mesh.vertex(b).world - mesh.vertex(a).world).length();
        if t * length <= weld {
            chord.push(a);
        } else if (1.0 - t) * length <= weld {
            chord.push(b);
        } else {
            to_split.push((a, b, t));
        }
    }
    for (a, b, t) in to_split {
        let edge = mesh.edge_between(a, b)?;
        let t_from_first = if mesh.edge(edge).ends[0] == a { t } else { 1.0 - t };
        chord.push(mesh.split_edge(edge, t_from_first));
    }
    let (p, q) = extreme_pair(mesh, &chord, plane)?;
    let verts = &mesh.face(face).vertices;
    let n = verts.len();
    let i = verts.iter().position(|&v| v == p)?;
    let j = verts.iter().position(|&v| v == q)?;
    if (i + 1) % n == j || (j + 1) % n == i {
        return None; // the plane runs along a side: creasing where a crease already is adds nothing
    }
    let new_face = mesh.split_face(face, i, j, step);
    let crease = mesh.edge_between(p, q)?;
    Some((new_face, crease))
}

/// The two chord points farthest apart along the stroke (a convex face has exactly two, up to rounding).
fn extreme_pair(mesh: &Mesh, chord: &[VertexId], plane: &StrokePlane) -> Option<(VertexId, VertexId)> {
    let along = |v: VertexId| plane.along(mesh.vertex(v).world);
    let lo = chord.iter().copied().min_by(|&a, &b| along(a).total_cmp(&along(b)))?;
    let hi = chord.iter().copied().max_by(|&a, &b| along(a).total_cmp(&along(b)))?;
    (lo != hi).then_some((lo, hi))
}
