//! The default solver: quasi-static projection onto rigid planar faces, soft crease memory, pins and a drag.

use glam::{DMat3, DQuat, DVec2, DVec3};

use super::{DragTarget, StepStats};
use crate::geometry::tolerance::{POLAR_SINGULAR_EPS, ROTATION_CONVERGED_RAD, ROTATION_DENOM_EPS};
use crate::mesh::{EdgeKind, Mesh};

/// Tunables of the default solver (dimensionless blend factors per step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidParams {
    /// How strongly a crease returns to its remembered angle each step, 0..=1. Soft, so a drag bends creases.
    pub crease_memory: f64,
    /// How strongly a dragged point is pulled to its target each step, 0..=1. Gentle, so the faces between the
    /// pull and the pins stay rigid while the creases give way.
    pub drag_pull: f64,
    /// While a point is dragged, creases re-learn their angle every this many steps: they resist the pull but
    /// give way to it in the end, as paper does, so the drag goes as far as the paper allows.
    pub memory_refresh_steps: usize,
    /// Face sweeps per step while a point is dragged.
    pub drag_sweeps: usize,
    /// Mass given to held vertices in the shape matching, relative to free ones (keeps faces through pins).
    pub held_mass: f64,
}

impl Default for RigidParams {
    fn default() -> Self {
        Self { crease_memory: 0.02, drag_pull: 0.1, memory_refresh_steps: 32, drag_sweeps: 4, held_mass: 1e9 }
    }
}

/// A face's vertices and its sheet shape.
#[derive(Clone, Debug)]
struct FaceShape {
    start: u32,
    len: u32,
}

/// Four vertices across a crease (the two ends, the farthest corner of each side) and their remembered shape.
#[derive(Clone, Debug)]
struct Hinge {
    verts: [usize; 4],
    rest: [DVec3; 4],
    rotation: DQuat,
    /// `rotation` as a matrix, kept so each step builds it once (after the update) instead of twice.
    matrix: DMat3,
    stiffness: f64,
}

impl Hinge {
    /// Takes the current shape of the four vertices as the one to keep.
    fn remember(&mut self, positions: &[DVec3]) {
        let world = self.verts.map(|v| positions[v]);
        let centre = world.iter().copied().sum::<DVec3>() / 4.0;
        self.rest = world.map(|p| p - centre);
        self.rotation = DQuat::IDENTITY;
        self.matrix = DMat3::from_quat(DQuat::IDENTITY);
    }

    /// One warm-started rotation-extraction step (one is enough: the projection itself iterates) toward the best rotation of the moment matrix `a`.
    #[inline]
    fn turn_toward(&mut self, a: &DMat3) {
        if let Some(q) = extract_rotation_from(a, self.rotation, &self.matrix) {
            self.rotation = q;
            self.matrix = DMat3::from_quat(q);
        }
    }
}

/// The default solver for one mesh topology. Build it anew after a cut.
pub struct RigidSolver {
    faces: Vec<FaceShape>,
    face_verts: Vec<usize>,
    /// Each face's sheet corners relative to its centre.
    face_sheet: Vec<DVec2>,
    hinges: Vec<Hinge>,
    params: RigidParams,
    /// Steps taken, for the memory refresh.
    steps: usize,
}

impl RigidSolver {
    /// Takes the face shapes from the sheet and the crease memory from the mesh's current world positions.
    pub fn new(mesh: &Mesh, params: RigidParams) -> Self {
        let mut faces = Vec::with_capacity(mesh.face_count());
        let (mut face_verts, mut face_sheet) = (Vec::new(), Vec::new());
        for (_, face) in mesh.faces() {
            faces.push(FaceShape { start: face_verts.len() as u32, len: face.vertices.len() as u32 });
            // Sheet corners relative to the face's centre: shape matching ignores where the rest shape sits,
            // and centred offsets spare the step a pass.
            let centre =
                face.vertices.iter().map(|&v| mesh.vertex(v).sheet).sum::<DVec2>() / face.vertices.len() as f64;
            for &v in &face.vertices {
                face_verts.push(v.index());
                face_sheet.push(mesh.vertex(v).sheet - centre);
            }
        }
        let hinges = build_hinges(mesh, params.crease_memory);
        Self { faces, face_verts, face_sheet, hinges, params, steps: 0 }
    }

    /// Number of crease-memory constraints (for benchmarks and reports).
    pub fn hinge_count(&self) -> usize {
        self.hinges.len()
    }

    /// One projection pass: drag, crease memory, then faces (last, so each step ends as rigid as it can).
    pub fn step(&mut self, positions: &mut [DVec3], fixed: &[bool], drag: Option<&DragTarget>) -> StepStats {
        self.steps += 1;
        if let Some(d) = drag {
            if self.steps.is_multiple_of(self.params.memory_refresh_steps.max(1)) {
                for hinge in &mut self.hinges {
                    hinge.remember(positions);
                }
            }
            pull_toward(positions, fixed, d, self.params.drag_pull);
        }
        let held = self.params.held_mass;
        for hinge in &mut self.hinges {
            match_hinge(positions, fixed, hinge, held);
        }
        // While pulled, the faces get several sweeps per pull so the paper stays rigid and only creases give.
        let sweeps = if drag.is_some() { self.params.drag_sweeps.max(1) } else { 1 };
        let mut residual = 0.0f64;
        for sweep in 0..sweeps {
            for face in &self.faces {
                let range = face.start as usize..(face.start + face.len) as usize;
                let r = match_face(positions, fixed, &self.face_verts[range.clone()], &self.face_sheet[range], held);
                if sweep == 0 {
                    residual = residual.max(r);
                }
            }
        }
        // The faces' largest correction stands for the step's motion (whatever the hinges or the pull move, the
        // faces must follow): it vanishes once the paper is still. Drags judge stillness over windows instead.
        StepStats { max_move: residual, residual }
    }
}

/// A crease-memory hinge for every interior edge; facet edges are held firmly (they never fold).
fn build_hinges(mesh: &Mesh, crease_memory: f64) -> Vec<Hinge> {
    let sides = mesh.edge_faces();
    let positions = mesh.world_positions();
    let mut hinges = Vec::new();
    for (e, edge) in mesh.edges() {
        let s = sides[e.index()];
        let (Some(l), Some(r)) = (s.left, s.right) else {
            continue;
        };
        let [a, b] = edge.ends;
        let (pa, pb) = (mesh.vertex(a).sheet, mesh.vertex(b).sheet);
        let wing = |f| {
            mesh.face(f).vertices.iter().copied().filter(|&v| v != a && v != b).max_by(|&x, &y| {
                let dx = crate::geometry::segment_distance(mesh.vertex(x).sheet, pa, pb);
                let dy = crate::geometry::segment_distance(mesh.vertex(y).sheet, pa, pb);
                dx.total_cmp(&dy)
            })
        };
        let (Some(c), Some(d)) = (wing(l), wing(r)) else {
            continue;
        };
        let verts = [a.index(), b.index(), c.index(), d.index()];
        let stiffness = if edge.kind == EdgeKind::Facet { 1.0 } else { crease_memory };
        if stiffness <= 0.0 {
            continue;
        }
        let (rest, rotation, matrix) = ([DVec3::ZERO; 4], DQuat::IDENTITY, DMat3::IDENTITY);
        let mut hinge = Hinge { verts, rest, rotation, matrix, stiffness };
        hinge.remember(&positions);
        hinges.push(hinge);
    }
    hinges
}

fn pull_toward(positions: &mut [DVec3], fixed: &[bool], drag: &DragTarget, pull: f64) {
    let error = drag.target - drag.current(positions);
    let denom: f64 = (0..3).filter(|&c| !fixed[drag.corners[c]]).map(|c| drag.weights[c] * drag.weights[c]).sum();
    if denom <= 0.0 {
        return;
    }
    for c in 0..3 {
        let v = drag.corners[c];
        if !fixed[v] {
            positions[v] += error * (pull * drag.weights[c] / denom);
        }
    }
}

/// Moves a face's free vertices onto the rigid placement of its sheet shape that best fits them
/// (mass-weighted, held vertices heavy). Returns the largest distance a vertex was from that placement.
fn match_face(positions: &mut [DVec3], fixed: &[bool], verts: &[usize], sheet: &[DVec2], held: f64) -> f64 {
    if !verts.iter().any(|&v| fixed[v]) {
        return match_free_face(positions, verts, sheet);
    }
    let mass = |v: usize| if fixed[v] { held } else { 1.0 };
    let (mut total, mut c, mut q0) = (0.0, DVec3::ZERO, DVec2::ZERO);
    for (&v, &s) in verts.iter().zip(sheet) {
        let m = mass(v);
        total += m;
        c += positions[v] * m;
        q0 += s * m;
    }
    let (c, q0) = (c / total, q0 / total);
    // A = sum m (x - c) (q - q0)^T, a 3x2 matrix kept as its two columns.
    let (mut au, mut av) = (DVec3::ZERO, DVec3::ZERO);
    for (&v, &s) in verts.iter().zip(sheet) {
        let (x, q) = ((positions[v] - c) * mass(v), s - q0);
        au += x * q.x;
        av += x * q.y;
    }
    let Some([ru, rv]) = closest_orthonormal_pair(au, av) else {
        return 0.0;
    };
    let mut residual = 0.0f64;
    for (&v, &s) in verts.iter().zip(sheet) {
        let q = s - q0;
        let goal = c + ru * q.x + rv * q.y;
        residual = residual.max((goal - positions[v]).length_squared());
        if !fixed[v] {
            positions[v] = goal;
        }
    }
    residual.sqrt()
}

/// [`match_face`] for a face with no held vertex (the common case): unit masses, one pass to fit.
/// `offsets` are the face's sheet corners relative to its centre.
fn match_free_face(positions: &mut [DVec3], verts: &[usize], offsets: &[DVec2]) -> f64 {
    let n = verts.len() as f64;
    let (mut c, mut au, mut av) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
    for (&v, &q) in verts.iter().zip(offsets) {
        // With the sheet offsets q centred, sum (x - c) q^T = sum x q^T: no second pass for the centre.
        let x = positions[v];
        c += x;
        au += x * q.x;
        av += x * q.y;
    }
    let c = c / n;
    let Some([ru, rv]) = closest_orthonormal_pair(au, av) else {
        return 0.0;
    };
    let mut residual = 0.0f64;
    for (&v, &q) in verts.iter().zip(offsets) {
        let goal = c + ru * q.x + rv * q.y;
        residual = residual.max((goal - positions[v]).length_squared());
        positions[v] = goal;
    }
    residual.sqrt()
}

/// The orthonormal pair nearest to the columns (u, v): the polar factor A (AᵀA)^(-1/2), in closed form for 2x2.
pub(super) fn closest_orthonormal_pair(u: DVec3, v: DVec3) -> Option<[DVec3; 2]> {
    let (a, b, d) = (u.dot(u), u.dot(v), v.dot(v));
    let det = a * d - b * b;
    if det.is_nan() || det <= POLAR_SINGULAR_EPS * (a + d) * (a + d) {
        return None;
    }
    let s = det.sqrt();
    let t = (a + d + 2.0 * s).sqrt();
    // sqrt(S) = (S + s I) / t; its inverse:
    let (p, q, r) = ((a + s) / t, b / t, (d + s) / t);
    let inv_det = 1.0 / (p * r - q * q);
    let (ip, iq, ir) = (r * inv_det, -q * inv_det, p * inv_det);
    Some([u * ip + v * iq, u * iq + v * ir])
}

/// Pulls a hinge's four vertices toward the rigid placement of their remembered shape, by its stiffness.
fn match_hinge(positions: &mut [DVec3], fixed: &[bool], hinge: &mut Hinge, held: f64) {
    if !hinge.verts.iter().any(|&v| fixed[v]) {
        return match_free_hinge(positions, hinge);
    }
    let mass = |v: usize| if fixed[v] { held } else { 1.0 };
    let (mut total, mut c, mut r0) = (0.0, DVec3::ZERO, DVec3::ZERO);
    for (k, &v) in hinge.verts.iter().enumerate() {
        let m = mass(v);
        total += m;
        c += positions[v] * m;
        r0 += hinge.rest[k] * m;
    }
    let (c, r0) = (c / total, r0 / total);
    let mut a = DMat3::ZERO;
    for (k, &v) in hinge.verts.iter().enumerate() {
        let x = (positions[v] - c) * mass(v);
        let q = hinge.rest[k] - r0;
        a += DMat3::from_cols(x * q.x, x * q.y, x * q.z);
    }
    hinge.turn_toward(&a);
    let r = hinge.matrix;
    for (k, &v) in hinge.verts.iter().enumerate() {
        if !fixed[v] {
            positions[v] += (c + r * (hinge.rest[k] - r0) - positions[v]) * hinge.stiffness;
        }
    }
}

/// [`match_hinge`] with no held vertex: the remembered shape is centred, so sum (x - c) q^T = sum x q^T.
fn match_free_hinge(positions: &mut [DVec3], hinge: &mut Hinge) {
    let x = hinge.verts.map(|v| positions[v]);
    let c = (x[0] + x[1] + x[2] + x[3]) * 0.25;
    let mut a = DMat3::ZERO;
    for (xk, q) in x.iter().zip(&hinge.rest) {
        a.x_axis += *xk * q.x;
        a.y_axis += *xk * q.y;
        a.z_axis += *xk * q.z;
    }
    hinge.turn_toward(&a);
    let r = hinge.matrix;
    for ((&v, xk), q) in hinge.verts.iter().zip(&x).zip(&hinge.rest) {
        positions[v] = *xk + (c + r * *q - *xk) * hinge.stiffness;
    }
}

/// Müller et al. 2016, "A Robust Method to Extract the Rotational Part of Deformations", warm-started.
#[cfg(test)]
fn extract_rotation(a: &DMat3, mut q: DQuat, iterations: usize) -> DQuat {
    for _ in 0..iterations {
        match extract_rotation_from(a, q, &DMat3::from_quat(q)) {
            Some(next) => q = next,
            None => break,
        }
    }
    q
}

/// One iteration of [`extract_rotation`] from `q` (whose matrix is `r`); `None` once it has converged.
#[inline]
fn extract_rotation_from(a: &DMat3, q: DQuat, r: &DMat3) -> Option<DQuat> {
    {
        let omega = r.x_axis.cross(a.x_axis) + r.y_axis.cross(a.y_axis) + r.z_axis.cross(a.z_axis);
        let denom =
            (r.x_axis.dot(a.x_axis) + r.y_axis.dot(a.y_axis) + r.z_axis.dot(a.z_axis)).abs() + ROTATION_DENOM_EPS;
        // Converged when |omega| / denom is below the threshold: asked without the division and the square root
        // first (most hinges of a still sheet stop here).
        if omega.length_squared() < (ROTATION_CONVERGED_RAD * denom) * (ROTATION_CONVERGED_RAD * denom) {
            return None;
        }
        let omega = omega / denom;
        let w = omega.length();
        if w < ROTATION_CONVERGED_RAD {
            return None;
        }
        // Turn by omega; the half-angle quaternion to first order is exact enough inside the iteration and needs no
        // trigonometry (the step is clamped so a large first turn cannot overshoot).
        let half = omega * (0.5 * (1.0f64).min(1.0 / w));
        Some((DQuat::from_xyzw(half.x, half.y, half.z, 1.0) * q).normalize())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_pair_of_a_rotated_frame_is_that_frame() {
        let (u, v) = (DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 0.0, 3.0));
        let [a, b] = closest_orthonormal_pair(u, v).expect("full rank");
        assert!((a - DVec3::Y).length() < 1e-12 && (b - DVec3::Z).length() < 1e-12);
    }

    #[test]
    fn rotation_extraction_recovers_a_quarter_turn() {
        let target = DQuat::from_rotation_z(1.0);
        let q = extract_rotation(&DMat3::from_quat(target), DQuat::IDENTITY, 30);
        assert!(q.angle_between(target) < 1e-9);
    }
}
