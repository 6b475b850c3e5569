//! The 2006 paper's solver: springs between every pair of a face's vertices, integrated by explicit Euler.
//!
//! F_i = Σ_j { k (1 - L_ij/|r_ij|) r_ij + D v_ij } - m g,  v(t+Δt) = v(t) + d F/m Δt,  r(t+Δt) = r(t) + v(t) Δt,
//! with r_ij = r_j - r_i, v_ij = v_j - v_i and L_ij the sheet distance.

use glam::DVec3;

use super::lanes::{LaneParams, SpringLanes};
use super::{DragTarget, StepStats};
use crate::mesh::Mesh;

/// The paper's parameters. Units: sheet lengths, one time unit per step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FurutaParams {
    /// Spring constant k.
    pub k: f64,
    /// Damping D on relative velocity. Explicit Euler is stable only while it exceeds k (per mode).
    pub damping: f64,
    /// Vertex mass m.
    pub mass: f64,
    /// Gravity g along -z. The paper's term; 0 by default because the model has no table to rest on.
    pub gravity: f64,
    /// Time coefficient d (the paper's 0.2).
    pub time_coeff: f64,
    /// Time step Δt (the paper's 1).
    pub dt: f64,
    /// Spring constant pulling a dragged point to its target.
    pub drag_k: f64,
}

impl Default for FurutaParams {
    fn default() -> Self {
        Self { k: 0.1, damping: 0.2, mass: 1.0, gravity: 0.0, time_coeff: 0.2, dt: 1.0, drag_k: 0.05 }
    }
}

/// One spring between two corners of a face (local corner indices).
#[derive(Clone, Copy, Debug)]
pub(super) struct Spring {
    pub(super) a: u16,
    pub(super) b: u16,
    pub(super) rest: f64,
    /// k times the rest length, kept to save a multiplication per spring and step.
    pub(super) k_rest: f64,
}

/// A face's corners and springs, as ranges into the solver's flat arrays.
#[derive(Clone, Copy, Debug)]
struct FaceSprings {
    first_corner: u32,
    corners: u32,
    first_spring: u32,
    springs: u32,
}

/// Faces with at most this many corners are stepped from a local copy of their corners (the common case).
const LOCAL_CORNERS: usize = 8;

/// The spring system of one mesh topology, stored face by face so a face's corners are read once per step.
pub struct FurutaSolver {
    faces: Vec<FaceSprings>,
    corners: Vec<u32>,
    springs: Vec<Spring>,
    forces: Vec<DVec3>,
    params: FurutaParams,
    /// The same springs as structure-of-arrays lanes, faces of one corner count side by side ([`super::lanes`]).
    lanes: SpringLanes,
    /// Per face corner (as `corners`), the force its face's springs put on it; the padding lanes' slots after them.
    face_forces: Vec<DVec3>,
}

impl FurutaSolver {
    /// A spring for every pair of vertices of every face, at its sheet length.
    pub fn new(mesh: &Mesh, params: FurutaParams) -> Self {
        let (mut faces, mut corners, mut springs) = (Vec::new(), Vec::new(), Vec::new());
        for (_, face) in mesh.faces() {
            let v = &face.vertices;
            faces.push(FaceSprings {
                first_corner: corners.len() as u32,
                corners: v.len() as u32,
                first_spring: springs.len() as u32,
                springs: (v.len() * (v.len() - 1) / 2) as u32,
            });
            corners.extend(v.iter().map(|id| id.raw()));
            for a in 0..v.len() {
                for b in a + 1..v.len() {
                    let rest = (mesh.vertex(v[a]).sheet - mesh.vertex(v[b]).sheet).length();
                    springs.push(Spring { a: a as u16, b: b as u16, rest, k_rest: params.k * rest });
                }
            }
        }
        let lanes = SpringLanes::new(
            faces.iter().map(|f| {
                let range = f.first_spring as usize..(f.first_spring + f.springs) as usize;
                (f.first_corner, &corners[f.first_corner as usize..][..f.corners as usize], &springs[range])
            }),
            LOCAL_CORNERS,
            corners.len() as u32,
        );
        let face_forces = vec![DVec3::ZERO; corners.len() + LOCAL_CORNERS];
        Self { faces, corners, springs, forces: vec![DVec3::ZERO; mesh.vertex_count()], params, lanes, face_forces }
    }

    pub fn spring_count(&self) -> usize {
        self.springs.len()
    }

    /// One explicit Euler step of equations (1)-(3). Held vertices keep their place and have no velocity.
    ///
    /// Where the CPU has AVX the springs run as structure-of-arrays lanes ([`super::lanes`], 4 faces at a time),
    /// the forces summed in the order [`FurutaSolver::step_scalar`] sums them, so both give the same result;
    /// elsewhere this is [`FurutaSolver::step_scalar`].
    pub fn step(
        &mut self,
        positions: &mut [DVec3],
        velocities: &mut [DVec3],
        fixed: &[bool],
        drag: Option<&DragTarget>,
    ) -> StepStats {
        let p = self.params;
        let weight = DVec3::new(0.0, 0.0, -p.mass * p.gravity);
        let stiffness = LaneParams { k: p.k, damping: p.damping };
        let Some(mut residual) = self.lanes.face_forces(positions, velocities, stiffness, &mut self.face_forces) else {
            return self.step_scalar(positions, velocities, fixed, drag);
        };
        self.forces.clear();
        self.forces.resize(positions.len(), weight);
        // Into the vertices face by face, in the scalar step's order (large faces summed straight in, in turn).
        for face in &self.faces {
            let range = face.first_corner as usize..(face.first_corner + face.corners) as usize;
            if range.len() > LOCAL_CORNERS {
                let springs = &self.springs[face.first_spring as usize..(face.first_spring + face.springs) as usize];
                let corners = &self.corners[range];
                residual =
                    residual.max(accumulate_global(springs, corners, positions, velocities, &mut self.forces, p));
                continue;
            }
            for (&c, f) in self.corners[range.clone()].iter().zip(&self.face_forces[range]) {
                self.forces[c as usize] += *f;
            }
        }
        self.integrate(positions, velocities, fixed, drag, residual)
    }

    /// [`FurutaSolver::step`] spring by spring in plain scalar code: the reference the lanes are tested against.
    pub fn step_scalar(
        &mut self,
        positions: &mut [DVec3],
        velocities: &mut [DVec3],
        fixed: &[bool],
        drag: Option<&DragTarget>,
    ) -> StepStats {
        let p = self.params;
        let weight = DVec3::new(0.0, 0.0, -p.mass * p.gravity);
        self.forces.clear();
        self.forces.resize(positions.len(), weight);
        let mut residual = 0.0f64;
        let (mut x, mut v, mut f) =
            ([DVec3::ZERO; LOCAL_CORNERS], [DVec3::ZERO; LOCAL_CORNERS], [DVec3::ZERO; LOCAL_CORNERS]);
        for face in &self.faces {
            let corners = &self.corners[face.first_corner as usize..(face.first_corner + face.corners) as usize];
            let springs = &self.springs[face.first_spring as usize..(face.first_spring + face.springs) as usize];
            if corners.len() > LOCAL_CORNERS {
                residual =
                    residual.max(accumulate_global(springs, corners, positions, velocities, &mut self.forces, p));
                continue;
            }
            for (k, &c) in corners.iter().enumerate() {
                x[k] = positions[c as usize];
                v[k] = velocities[c as usize];
                f[k] = DVec3::ZERO;
            }
            for s in springs {
                let (a, b) = (s.a as usize, s.b as usize);
                let (force, strain) = spring_force(x[b] - x[a], v[b] - v[a], s, p);
                residual = residual.max(strain);
                f[a] += force;
                f[b] -= force;
            }
            for (k, &c) in corners.iter().enumerate() {
                self.forces[c as usize] += f[k];
            }
        }
        self.integrate(positions, velocities, fixed, drag, residual)
    }

    /// The drag's pull, then equations (2) and (3) for every vertex from the summed forces.
    fn integrate(
        &mut self,
        positions: &mut [DVec3],
        velocities: &mut [DVec3],
        fixed: &[bool],
        drag: Option<&DragTarget>,
        residual: f64,
    ) -> StepStats {
        let p = self.params;
        if let Some(d) = drag {
            let pull = (d.target - d.current(positions)) * p.drag_k;
            for c in 0..3 {
                self.forces[d.corners[c]] += pull * d.weights[c];
            }
        }
        let mut max_move = 0.0f64;
        let gain = p.time_coeff * p.dt / p.mass;
        for ((x, v), (f, &held)) in positions.iter_mut().zip(velocities.iter_mut()).zip(self.forces.iter().zip(fixed)) {
            if held {
                *v = DVec3::ZERO;
                continue;
            }
            let moved = *v * p.dt;
            *x += moved;
            *v += *f * gain;
            max_move = max_move.max(moved.length_squared());
        }
        StepStats { max_move: max_move.sqrt(), residual }
    }
}

/// Equation (1) for one spring: k (1 - L/|r|) r + D v_ij, and the spring's strain ||r| - L|. Coincident ends have no
/// direction and pull nothing.
#[inline]
fn spring_force(r: DVec3, dv: DVec3, s: &Spring, p: FurutaParams) -> (DVec3, f64) {
    let len = r.length();
    let stretch = if len > 0.0 { p.k - s.k_rest / len } else { 0.0 };
    (r * stretch + dv * p.damping, (len - s.rest).abs())
}

/// The springs of a face too large for the local copy, summed straight into the global forces.
fn accumulate_global(
    springs: &[Spring],
    corners: &[u32],
    positions: &[DVec3],
    velocities: &[DVec3],
    forces: &mut [DVec3],
    p: FurutaParams,
) -> f64 {
    let mut residual = 0.0f64;
    for s in springs {
        let (i, j) = (corners[s.a as usize] as usize, corners[s.b as usize] as usize);
        let (force, strain) = spring_force(positions[j] - positions[i], velocities[j] - velocities[i], s, p);
        residual = residual.max(strain);
        forces[i] += force;
        forces[j] -= force;
    }
    residual
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Document, Layers, Op, PaperSpec};

    /// A square sheet creased along `lines` random lines (triangles, quads and larger faces), flat in the plane.
    fn random_sheet(lines: usize, random: &mut impl FnMut() -> f64) -> Mesh {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for _ in 0..lines {
            let (from, to) = ([random() * 0.8 + 0.1, -0.1], [random() * 0.8 + 0.1, 1.1]);
            let (from, to) = if random() < 0.5 { (from, to) } else { ([from[1], from[0]], [to[1], to[0]]) };
            // A crease that the sheet refuses (too close to another) is skipped: any sheet will do.
            let _ = doc.apply(Op::crease(from, to, Layers::All));
        }
        doc.model().mesh.clone()
    }

    /// The lanes (AVX, where the CPU has it) against the scalar reference, over random sheets with random positions,
    /// velocities, held vertices and a drag, 40 steps each. The tolerance is zero: the lanes do the scalar step's
    /// operations in its order, so every position and velocity agrees to the last bit.
    #[test]
    fn the_spring_lanes_step_as_the_scalar_reference_does() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut random = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut sizes = std::collections::BTreeSet::new();
        for sheet in 0..12 {
            let mesh = random_sheet(1 + sheet % 7, &mut random);
            sizes.extend(mesh.faces().map(|(_, f)| f.vertices.len()));
            let mut positions = mesh.world_positions();
            for p in &mut positions {
                *p += DVec3::new(random(), random(), random()) * 0.05;
            }
            let velocities: Vec<DVec3> =
                (0..positions.len()).map(|_| DVec3::new(random(), random(), random()) * 0.01).collect();
            let fixed: Vec<bool> = (0..positions.len()).map(|_| random() < 0.1).collect();
            let face = mesh.face_ids().next().expect("a face");
            let drag = DragTarget::new(&mesh, face, mesh.face_sheet(face)[0], DVec3::new(0.2, 0.3, 0.4));
            let mut lanes = FurutaSolver::new(&mesh, FurutaParams { gravity: 0.01, ..FurutaParams::default() });
            let mut scalar = FurutaSolver::new(&mesh, lanes.params);
            let (mut x, mut v) = (positions.clone(), velocities.clone());
            let (mut xs, mut vs) = (positions.clone(), velocities.clone());
            for step in 0..40 {
                let a = lanes.step(&mut x, &mut v, &fixed, drag.as_ref());
                let b = scalar.step_scalar(&mut xs, &mut vs, &fixed, drag.as_ref());
                assert_eq!(a, b, "sheet {sheet}, step {step}");
                assert_eq!((&x, &v), (&xs, &vs), "sheet {sheet}, step {step}");
            }
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            assert!(FurutaSolver::new(&random_sheet(2, &mut random), FurutaParams::default()).lanes.available());
        }
        assert!(sizes.len() >= 2 && sizes.contains(&3) && sizes.contains(&4), "the sheets should mix faces: {sizes:?}");
    }
}
