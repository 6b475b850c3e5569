//! The 2006 paper's solver: springs between every pair of a face's vertices, integrated by explicit Euler.
//!
//! F_i = Σ_j { k (1 - L_ij/|r_ij|) r_ij + D v_ij } - m g,  v(t+Δt) = v(t) + d F/m Δt,  r(t+Δt) = r(t) + v(t) Δt,
//! with r_ij = r_j - r_i, v_ij = v_j - v_i and L_ij the sheet distance.

use glam::DVec3;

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

/// One spring between two vertices of a face.
#[derive(Clone, Copy, Debug)]
struct Spring {
    i: u32,
    j: u32,
    rest: f64,
    /// k times the rest length, kept to save a multiplication per spring and step.
    k_rest: f64,
}

/// The spring system of one mesh topology.
pub struct FurutaSolver {
    springs: Vec<Spring>,
    forces: Vec<DVec3>,
    /// Scratch: each spring's force on its first vertex this step.
    spring_forces: Vec<DVec3>,
    params: FurutaParams,
}

impl FurutaSolver {
    /// A spring for every pair of vertices of every face, at its sheet length.
    pub fn new(mesh: &Mesh, params: FurutaParams) -> Self {
        let mut springs = Vec::new();
        for (_, face) in mesh.faces() {
            let v = &face.vertices;
            for a in 0..v.len() {
                for b in a + 1..v.len() {
                    let rest = (mesh.vertex(v[a]).sheet - mesh.vertex(v[b]).sheet).length();
                    springs.push(Spring { i: v[a].0, j: v[b].0, rest, k_rest: params.k * rest });
                }
            }
        }
        Self { springs, forces: vec![DVec3::ZERO; mesh.vertex_count()], spring_forces: Vec::new(), params }
    }

    pub fn spring_count(&self) -> usize {
        self.springs.len()
    }

    /// One explicit Euler step of equations (1)-(3). Held vertices keep their place and have no velocity.
    pub fn step(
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
        let (k, damping) = (p.k, p.damping);
        // Two passes: the spring forces first (independent of each other, so the square roots and divisions
        // pipeline), then their sums per vertex.
        self.spring_forces.clear();
        let mut residual = 0.0f64;
        self.spring_forces.extend(self.springs.iter().map(|s| {
            let (i, j) = (s.i as usize, s.j as usize);
            let r = positions[j] - positions[i];
            let len = r.length();
            residual = residual.max((len - s.rest).abs());
            // k (1 - L/|r|) r + D v_ij; coincident vertices have no direction and pull nothing.
            let stretch = if len > 0.0 { k - s.k_rest / len } else { 0.0 };
            r * stretch + (velocities[j] - velocities[i]) * damping
        }));
        for (s, f) in self.springs.iter().zip(&self.spring_forces) {
            self.forces[s.i as usize] += *f;
            self.forces[s.j as usize] -= *f;
        }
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
