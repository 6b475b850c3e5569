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

/// Four vertices across a crease (the two ends, the farthest corner of each side) and their remembered shape,
/// kept turned by the best rotation found so far: the shape matching needs the remembered shape only as it is
/// turned, so neither the rest shape nor the rotation is kept beside it (a turn is applied to it instead).
#[derive(Clone, Debug)]
struct Hinge {
    verts: [u32; 4],
    /// The remembered shape, centred, turned by the rotation that best fits the vertices so far.
    turned: [DVec3; 4],
    stiffness: f64,
}

impl Hinge {
    /// Takes the current shape of the four vertices as the one to keep.
    fn remember(&mut self, positions: &[DVec3]) {
        let world = self.verts.map(|v| positions[v as usize]);
        let centre = world.iter().copied().sum::<DVec3>() / 4.0;
        self.turned = world.map(|p| p - centre);
    }

    /// Turns the remembered shape by `turn` (a step of [`rotation_step`]; rare once the paper is still).
    #[inline(never)]
    fn turn(&mut self, turn: DQuat) {
        let turn = DMat3::from_quat(turn);
        self.turned = self.turned.map(|q| turn * q);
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
        // Stepped colour by colour: faces (and hinges) of one colour share no vertex, so the projection of one
        // does not wait on the one before it (the sweep is still Gauss-Seidel, and still in a fixed order).
        let vertex_count = mesh.vertex_count();
        let order =
            colour_order(faces.iter().map(|f| &face_verts[f.start as usize..(f.start + f.len) as usize]), vertex_count);
        let faces = order.into_iter().map(|i| faces[i].clone()).collect();
        let hinges = build_hinges(mesh, params.crease_memory);
        let hinge_verts: Vec<[usize; 4]> = hinges.iter().map(|h| h.verts.map(|v| v as usize)).collect();
        let order = colour_order(hinge_verts.iter().map(|v| &v[..]), vertex_count);
        let hinges = order.into_iter().map(|i| hinges[i].clone()).collect();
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

/// The items (each a set of vertices) ordered colour by colour, by a greedy colouring in which no two items of a
/// colour share a vertex (the 64th colour takes whatever is left); within a colour, in their own order.
fn colour_order<'a>(items: impl Iterator<Item = &'a [usize]>, vertex_count: usize) -> Vec<usize> {
    const LAST_COLOUR: u32 = u64::BITS - 1;
    let mut used = vec![0u64; vertex_count];
    let mut coloured: Vec<(u32, usize)> = items
        .enumerate()
        .map(|(i, verts)| {
            let taken = verts.iter().fold(0u64, |m, &v| m | used[v]);
            let colour = taken.trailing_ones().min(LAST_COLOUR);
            for &v in verts {
                used[v] |= 1 << colour;
            }
            (colour, i)
        })
        .collect();
    coloured.sort_unstable();
    coloured.into_iter().map(|(_, i)| i).collect()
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
        let verts = [a, b, c, d].map(|v| v.raw());
        let stiffness = if edge.kind == EdgeKind::Facet { 1.0 } else { crease_memory };
        if stiffness <= 0.0 {
            continue;
        }
        let mut hinge = Hinge { verts, turned: [DVec3::ZERO; 4], stiffness };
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
    // sqrt(S) = (S + s I) / t, and det(S + s I) = 2 det + s (a + d) = s t², so its inverse is
    // t (S + s I)⁻¹ = [[d + s, -b], [-b, a + s]] / (s t): one division.
    let k = 1.0 / (s * t);
    let (ip, iq, ir) = ((d + s) * k, -b * k, (a + s) * k);
    Some([u * ip + v * iq, u * iq + v * ir])
}

/// Pulls a hinge's four vertices toward the rigid placement of their remembered shape, by its stiffness.
fn match_hinge(positions: &mut [DVec3], fixed: &[bool], hinge: &mut Hinge, held: f64) {
    let verts = hinge.verts.map(|v| v as usize);
    if !verts.iter().any(|&v| fixed[v]) {
        return match_free_hinge(positions, hinge);
    }
    let mass = verts.map(|v| if fixed[v] { held } else { 1.0 });
    let total: f64 = mass.iter().sum();
    let weighted = |p: [DVec3; 4]| (0..4).map(|k| p[k] * mass[k]).sum::<DVec3>() / total;
    let x = verts.map(|v| positions[v]);
    let (c, r0) = (weighted(x), weighted(hinge.turned));
    let moment = std::array::from_fn(|k| (x[k] - c) * mass[k]);
    if let Some(turn) = rotation_step(&moment, &hinge.turned.map(|q| q - r0)) {
        hinge.turn(turn);
    }
    let r0 = weighted(hinge.turned);
    for (k, &v) in verts.iter().enumerate() {
        if !fixed[v] {
            positions[v] += (c + hinge.turned[k] - r0 - positions[v]) * hinge.stiffness;
        }
    }
}

/// [`match_hinge`] with no held vertex: the remembered shape is centred, so the vertices need no centring for the
/// rotation.
fn match_free_hinge(positions: &mut [DVec3], hinge: &mut Hinge) {
    let verts = hinge.verts.map(|v| v as usize);
    let x = verts.map(|v| positions[v]);
    let c = (x[0] + x[1] + x[2] + x[3]) * 0.25;
    if let Some(turn) = rotation_step(&x, &hinge.turned) {
        hinge.turn(turn);
    }
    for ((&v, xk), q) in verts.iter().zip(&x).zip(&hinge.turned) {
        positions[v] = *xk + (c + *q - *xk) * hinge.stiffness;
    }
}

/// One step of Müller et al. 2016, "A Robust Method to Extract the Rotational Part of Deformations", from the
/// rotation found so far: the turn that brings the shape (as turned so far, `shape`) nearer to the points `x`
/// (both weighted and centred alike). With A = Σ x_k q_kᵀ and R the rotation so far, the method's
/// ω = Σ_i r_i × a_i / |Σ_i r_i · a_i| is Σ_k (R q_k) × x_k / |Σ_k (R q_k) · x_k|, so the turned shape is all it
/// needs. `None` once converged.
#[inline(always)]
fn rotation_step(x: &[DVec3; 4], shape: &[DVec3; 4]) -> Option<DQuat> {
    let (mut omega, mut dot) = (DVec3::ZERO, 0.0);
    for (q, p) in shape.iter().zip(x) {
        omega += q.cross(*p);
        dot += q.dot(*p);
    }
    let denom = dot.abs() + ROTATION_DENOM_EPS;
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
    Some(DQuat::from_xyzw(half.x, half.y, half.z, 1.0).normalize())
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
    fn rotation_steps_recover_a_turn_of_the_points() {
        // Points turned by 1 rad about z (and a little about x) from a remembered shape: the steps turn the shape
        // onto them.
        let shape = [
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 1.0, 0.2),
            DVec3::new(-1.0, 0.0, 0.0),
            DVec3::new(0.0, -1.0, -0.2),
        ];
        let target = DQuat::from_rotation_z(1.0) * DQuat::from_rotation_x(0.3);
        let x = shape.map(|q| target * q);
        let mut turned = shape;
        for _ in 0..40 {
            match rotation_step(&x, &turned) {
                Some(turn) => turned = turned.map(|q| turn * q),
                None => break,
            }
        }
        for (t, p) in turned.iter().zip(&x) {
            assert!((*t - *p).length() < 1e-9, "{t} vs {p}");
        }
        assert!(rotation_step(&x, &turned).is_none(), "converged");
    }
}
