//! Unfolding a folded form (3D or flat-folded) back into its sheet, face by face across shared edges.
//!
//! Every face is laid flat in its own plane with its front (counter-clockwise side) up, then turned and moved
//! so that the edge it shares with an already placed neighbour lands on that neighbour's copy of the edge.
//! For an isometric folded form this reproduces the crease pattern up to a rigid motion.

use std::collections::{HashMap, VecDeque};

use glam::{DVec2, DVec3};
use thiserror::Error;

use super::polygon::{bounds3, newell};
use super::tolerance::{FACE_AREA_EPS, UNFOLD_GAP_EPS};

/// A unit normal with |x| at least this is nearly along world x; its face's u axis follows world y instead.
const NEARLY_ALONG_X: f64 = 0.9;

/// Why a folded form does not unfold.
#[derive(Debug, Error, PartialEq)]
pub enum UnfoldError {
    #[error("face {face} has no area")]
    DegenerateFace { face: usize },
    #[error("vertex {vertex} is on an edge but on no face")]
    VertexOnNoFace { vertex: usize },
    #[error("it is not one flat sheet: two faces place vertex {vertex} {gap:.2e} apart (times the model's size)")]
    NotDevelopable { vertex: usize, gap: f64 },
}

/// A face laid flat in its own plane: 2D coordinates of its vertices, counter-clockwise.
struct LocalFace {
    points: Vec<(usize, DVec2)>,
}

impl LocalFace {
    fn point(&self, v: usize) -> DVec2 {
        self.points.iter().find(|(w, _)| *w == v).map(|(_, p)| *p).unwrap_or(DVec2::ZERO)
    }
}

/// The sheet point of every vertex (`None` for a vertex on no face), given world positions and faces whose
/// indices are valid. Each connected group of faces is unfolded from its face most nearly facing +z, which keeps
/// its world (x, y) where its plane allows, so a flat, unfolded state comes back unchanged.
pub fn unfold(coords: &[DVec3], faces: &[Vec<usize>]) -> Result<Vec<Option<DVec2>>, UnfoldError> {
    let size = extent(coords);
    let normals = faces
        .iter()
        .enumerate()
        .map(|(f, face)| {
            let n = newell(face.iter().map(|&v| coords[v]));
            if n.length() <= FACE_AREA_EPS * size * size {
                return Err(UnfoldError::DegenerateFace { face: f });
            }
            Ok(n.normalize())
        })
        .collect::<Result<Vec<_>, _>>()?;
    let locals: Vec<LocalFace> = faces.iter().zip(&normals).map(|(face, &n)| lay_flat(coords, face, n)).collect();
    let neighbours = face_neighbours(faces);
    let mut placed: Vec<Option<DVec2>> = vec![None; coords.len()];
    let mut done = vec![false; faces.len()];
    let mut worst: Option<(usize, f64)> = None;
    while let Some(root) = next_root(&done, &normals) {
        for &(v, p) in &locals[root].points {
            placed[v].get_or_insert(p);
        }
        done[root] = true;
        let mut queue = VecDeque::from([root]);
        while let Some(f) = queue.pop_front() {
            for &(g, a, b) in &neighbours[f] {
                if done[g] {
                    continue;
                }
                let gap = place(&locals[g], a, b, &mut placed);
                if gap.is_some_and(|(_, d)| worst.is_none_or(|(_, w)| d > w)) {
                    worst = gap;
                }
                done[g] = true;
                queue.push_back(g);
            }
        }
    }
    match worst {
        Some((vertex, gap)) if gap > UNFOLD_GAP_EPS * size => {
            Err(UnfoldError::NotDevelopable { vertex, gap: gap / size })
        }
        _ => Ok(placed),
    }
}

/// The largest side of the box around the points (1 for a single point, so tolerances stay meaningful).
fn extent(coords: &[DVec3]) -> f64 {
    let (lo, hi) = bounds3(coords.iter().copied());
    let size = (hi - lo).max_element();
    if size > 0.0 { size } else { 1.0 }
}

/// The face in 2D coordinates of its plane: u along world x projected into the plane (world y if x is
/// nearly normal to it), w = n × u, measured from the world origin.
fn lay_flat(coords: &[DVec3], face: &[usize], n: DVec3) -> LocalFace {
    let along = |axis: DVec3| (axis - n * n.dot(axis)).normalize_or_zero();
    let u = if n.x.abs() < NEARLY_ALONG_X { along(DVec3::X) } else { along(DVec3::Y) };
    let w = n.cross(u);
    LocalFace { points: face.iter().map(|&v| (v, DVec2::new(coords[v].dot(u), coords[v].dot(w)))).collect() }
}

/// For every face, its neighbours across shared edges: (neighbour, shared vertex a, shared vertex b).
fn face_neighbours(faces: &[Vec<usize>]) -> Vec<Vec<(usize, usize, usize)>> {
    let mut by_edge: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (f, face) in faces.iter().enumerate() {
        for i in 0..face.len() {
            let (a, b) = (face[i], face[(i + 1) % face.len()]);
            by_edge.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    let mut neighbours = vec![Vec::new(); faces.len()];
    let mut edges: Vec<_> = by_edge.into_iter().collect();
    edges.sort_unstable();
    for ((a, b), sharing) in edges {
        for &f in &sharing {
            for &g in sharing.iter().filter(|&&g| g != f) {
                neighbours[f].push((g, a, b));
            }
        }
    }
    neighbours
}

/// The face not placed yet that most nearly faces +z (the lowest index among equals).
fn next_root(done: &[bool], normals: &[DVec3]) -> Option<usize> {
    (0..done.len()).filter(|&f| !done[f]).max_by(|&f, &g| normals[f].z.total_cmp(&normals[g].z).then(g.cmp(&f)))
}

/// Places a face so its copy of edge (a, b) lies on the placed one; returns the largest distance between a
/// vertex it places and where an earlier face put that vertex, with the vertex.
fn place(local: &LocalFace, a: usize, b: usize, placed: &mut [Option<DVec2>]) -> Option<(usize, f64)> {
    let (pa, pb) = (placed[a]?, placed[b]?);
    let (la, lb) = (local.point(a), local.point(b));
    let turn = DVec2::from_angle((pb - pa).to_angle() - (lb - la).to_angle());
    let mut worst: Option<(usize, f64)> = None;
    for &(v, p) in &local.points {
        let sheet = pa + turn.rotate(p - la);
        match placed[v] {
            Some(old) => {
                let d = old.distance(sheet);
                if worst.is_none_or(|(_, w)| d > w) {
                    worst = Some((v, d));
                }
            }
            None => placed[v] = Some(sheet),
        }
    }
    worst
}

/// The fold angle of every edge of a folded form (degrees, valley positive: the faces' fronts turn toward each
/// other), from its world positions `coords`, its faces and their sheet points `sheet` (which say which side of a
/// face is its front: the counter-clockwise one). `None` for an edge without two faces beside it.
pub fn fold_angles(coords: &[DVec3], faces: &[Vec<usize>], sheet: &[DVec2], edges: &[[usize; 2]]) -> Vec<Option<f64>> {
    let mut beside: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (f, face) in faces.iter().enumerate() {
        for k in 0..face.len() {
            let (a, b) = (face[k], face[(k + 1) % face.len()]);
            beside.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    let at = |v: usize| coords.get(v).copied().unwrap_or(DVec3::ZERO);
    let front = |f: usize| {
        let corners: Vec<DVec2> = faces[f].iter().map(|&v| sheet.get(v).copied().unwrap_or(DVec2::ZERO)).collect();
        let turn = super::polygon::signed_area(&corners).signum();
        (newell(faces[f].iter().map(|&v| at(v))) * turn).normalize_or_zero()
    };
    let centre = |f: usize| faces[f].iter().map(|&v| at(v)).sum::<DVec3>() / faces[f].len().max(1) as f64;
    edges
        .iter()
        .map(|&[a, b]| {
            let [f1, f2] = beside.get(&(a.min(b), a.max(b)))?.as_slice().try_into().ok()?;
            let (n1, n2) = (front(f1), front(f2));
            if n1 == DVec3::ZERO || n2 == DVec3::ZERO {
                return None;
            }
            let size = n1.cross(n2).length().atan2(n1.dot(n2)).to_degrees();
            // Each face rises on the other one's front side: a valley.
            let rises = n1.dot(centre(f2) - at(a)) + n2.dot(centre(f1) - at(a)) >= 0.0;
            Some(if rises { size } else { -size })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_folded_in_half_3d() -> (Vec<DVec3>, Vec<Vec<usize>>) {
        // The unit square creased at y = 0.5, its top half turned up to stand vertical.
        let coords = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 0.5, 0.0),
            DVec3::new(0.0, 0.5, 0.0),
            DVec3::new(1.0, 0.5, 0.5),
            DVec3::new(0.0, 0.5, 0.5),
        ];
        (coords, vec![vec![0, 1, 2, 3], vec![3, 2, 4, 5]])
    }

    #[test]
    fn right_angle_fold_unfolds_to_the_square() {
        let (coords, faces) = square_folded_in_half_3d();
        let sheet = unfold(&coords, &faces).expect("unfolds");
        let expect = [(0.0, 0.0), (1.0, 0.0), (1.0, 0.5), (0.0, 0.5), (1.0, 1.0), (0.0, 1.0)];
        for (got, (x, y)) in sheet.iter().zip(expect) {
            let got = got.expect("placed");
            assert!(got.distance(DVec2::new(x, y)) < 1e-12, "{got} vs ({x}, {y})");
        }
    }

    #[test]
    fn flat_fold_unfolds_the_flipped_face() {
        // fold-diagonal-folded.fold: the square folded on its diagonal, vertex 2 lying on vertex 0.
        let coords = vec![DVec3::ZERO, DVec3::X, DVec3::ZERO, DVec3::Y];
        let sheet = unfold(&coords, &[vec![0, 1, 3], vec![1, 2, 3]]).expect("unfolds");
        assert!(sheet[2].expect("placed").distance(DVec2::ONE) < 1e-12);
    }

    #[test]
    fn pyramid_is_not_one_flat_sheet() {
        // Four 60-degree corners meet at the apex: 240 degrees, not 360, so no flat sheet folds into it.
        let coords = vec![DVec3::Z, DVec3::X, DVec3::Y, -DVec3::X, -DVec3::Y];
        let faces = [vec![0, 1, 2], vec![0, 2, 3], vec![0, 3, 4], vec![0, 4, 1]];
        let err = unfold(&coords, &faces);
        assert!(matches!(err, Err(UnfoldError::NotDevelopable { .. })), "{err:?}");
    }

    #[test]
    fn zero_area_face_is_refused() {
        let coords = vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0];
        assert_eq!(unfold(&coords, &[vec![0, 1, 2]]), Err(UnfoldError::DegenerateFace { face: 0 }));
    }
}
