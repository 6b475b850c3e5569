//! The kinematic solve: paper as a linkage of rigid faces joined at their creases, moved by Gauss-Newton steps
//! over every free face's rigid placement at once (a global rigid solve). Each step minimises, linearised about
//! the placements it starts from:
//! - the gap between the two placements of each joint's ends (weight 1: the paper must not tear),
//! - each fold angle's distance from its target, where one is set (facet edges keep their angle, always),
//! - a dragged point's distance from its goal,
//! - and a damping term (how far each face moves), which keeps steps short near the flat, singular states.
//!
//! Faces are exact isometries of their sheet shapes by construction (a placement is a rotation and a
//! translation); [`Linkage::positions`] averages the placements of each vertex, which only differ by the joint
//! gaps. The normal equations are block-sparse (a 6×6 block per face and per joint) and solved by conjugate
//! gradients with a block-Jacobi preconditioner.

use glam::{DMat3, DQuat, DVec2, DVec3};

use crate::geometry::tolerance::{KINEMATIC_CG_TOLERANCE, KINEMATIC_CLOSED, KINEMATIC_STILL, KINEMATIC_TORN};
use crate::mesh::{EdgeKind, Mesh};
use crate::solver::hinge_turn::{best_hinge_turn, goal_point};
use crate::solver::rigid::closest_orthonormal_pair;

/// Steps that find no nearer whole state before a pull started from a hinge turn ends at the nearest one.
const STALLED_STEPS: usize = 4;

/// The most a face point may move in one step (times the sheet size).
const KINEMATIC_TRUST: f64 = 0.2;
/// A dragged point is pulled toward its goal as if the goal were at most this far (times the sheet size).
const KINEMATIC_REACH: f64 = 0.1;
/// Weight of a fold angle held where it is, or pressed flat, while a pull chooses a branch or closes its joints.
const KINEMATIC_HOLD_WEIGHT: f64 = 1.0;
/// How much the flattening weights differ between joints (breaks ties between mirror-image branches).
const KINEMATIC_TIE_BREAK: f64 = 0.05;
/// After choosing a branch, creases turned less than this fraction of the most turned are held flat.
const KINEMATIC_PRESSED: f64 = 0.1;
/// ... softly (this times the drag's weight): lines parallel to the chosen ones may still give way.
const KINEMATIC_PRESSED_WEIGHT: f64 = 0.1;

/// Tunables of the kinematic solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicParams {
    /// Weight of a fold angle's distance from its target (radians, against joint gaps in sheet units).
    pub angle_weight: f64,
    /// Weight of a dragged point's distance from its goal.
    pub drag_weight: f64,
    /// Damping of each step (Levenberg-Marquardt), per face.
    pub damping: f64,
    /// Conjugate-gradient iterations per step at most.
    pub cg_iterations: usize,
}

impl Default for KinematicParams {
    fn default() -> Self {
        Self { angle_weight: 0.01, drag_weight: 0.01, damping: 0.000_001, cg_iterations: 200 }
    }
}

/// A face's rigid placement: world = `rot` (sheet u, v, 0) + `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub rot: DQuat,
    pub t: DVec3,
}

impl Placement {
    pub fn world_of(&self, sheet: DVec2) -> DVec3 {
        self.rot * sheet.extend(0.0) + self.t
    }

    /// The rigid placement that best fits a face's world corners (`None` for a face without area).
    pub fn fit(sheet: &[DVec2], world: &[DVec3]) -> Option<Self> {
        let n = sheet.len() as f64;
        let cs = sheet.iter().copied().sum::<DVec2>() / n;
        let cw = world.iter().copied().sum::<DVec3>() / n;
        let (mut au, mut av) = (DVec3::ZERO, DVec3::ZERO);
        for (s, w) in sheet.iter().zip(world) {
            let (q, x) = (*s - cs, *w - cw);
            au += x * q.x;
            av += x * q.y;
        }
        let [u, v] = closest_orthonormal_pair(au, av)?;
        let rot = DQuat::from_mat3(&DMat3::from_cols(u, v, u.cross(v))).normalize();
        Some(Self { rot, t: cw - rot * cs.extend(0.0) })
    }
}

/// An edge shared by two faces: its sheet ends, its sheet direction and the sheet direction into `g`.
#[derive(Clone, Copy, Debug)]
pub struct Joint {
    pub f: usize,
    pub g: usize,
    pub ends: [DVec2; 2],
    axis: DVec3,
    into_g: DVec3,
    /// A facet edge (never folds): its angle is held.
    pub facet: bool,
}

/// A material point pulled toward a world goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointGoal {
    pub face: usize,
    pub sheet: DVec2,
    pub goal: DVec3,
}

/// A mesh seen as rigid faces joined at edges, with each face's placement and each joint's fold angle.
#[derive(Clone, Debug)]
pub struct Linkage {
    face_verts: Vec<Vec<usize>>,
    face_sheet: Vec<Vec<DVec2>>,
    pub joints: Vec<Joint>,
    pub placements: Vec<Placement>,
    /// Fold angle per joint (radians, continuous along a motion: not wrapped to ±π).
    pub angles: Vec<f64>,
    /// Faces that do not move.
    pub fixed: Vec<bool>,
    vertex_count: usize,
    size: f64,
}

/// 6×6 blocks, row-major.
type Block = [f64; 36];
type Vec6 = [f64; 6];

impl Linkage {
    /// The linkage of a mesh as it lies now; `fixed` faces never move. Angles are read from the placements
    /// (a flat-folded joint reads ±π by chance: set [`Linkage::angles`] where the sign matters).
    pub fn new(mesh: &Mesh, fixed: &[bool]) -> Self {
        let mut face_verts = Vec::with_capacity(mesh.face_count());
        let mut face_sheet = Vec::with_capacity(mesh.face_count());
        let mut placements = Vec::with_capacity(mesh.face_count());
        for (f, face) in mesh.faces() {
            face_verts.push(face.vertices.iter().map(|v| v.index()).collect());
            let sheet = mesh.face_sheet(f);
            let world = mesh.face_world(f);
            placements
                .push(Placement::fit(&sheet, &world).unwrap_or(Placement { rot: DQuat::IDENTITY, t: DVec3::ZERO }));
            face_sheet.push(sheet);
        }
        let sides = mesh.edge_faces();
        let mut joints = Vec::new();
        for (e, edge) in mesh.edges() {
            let (Some(l), Some(r)) = (sides[e.index()].left, sides[e.index()].right) else {
                continue;
            };
            let ends = edge.ends.map(|v| mesh.vertex(v).sheet);
            let axis = (ends[1] - ends[0]).normalize_or_zero().extend(0.0);
            let centre_g = face_sheet[r.index()].iter().copied().sum::<DVec2>() / face_sheet[r.index()].len() as f64;
            let side = DVec3::Z.cross(axis);
            let into_g = if side.truncate().dot(centre_g - ends[0]) >= 0.0 { side } else { -side };
            joints.push(Joint { f: l.index(), g: r.index(), ends, axis, into_g, facet: edge.kind == EdgeKind::Facet });
        }
        let mut linkage = Self {
            face_verts,
            face_sheet,
            joints,
            placements,
            angles: Vec::new(),
            fixed: fixed.to_vec(),
            vertex_count: mesh.vertex_count(),
            size: mesh.size(),
        };
        linkage.fixed.resize(mesh.face_count(), false);
        linkage.angles = (0..linkage.joints.len()).map(|j| linkage.angles_now(j)).collect();
        linkage
    }

    /// The fold angle of joint `j` as the placements have it, in (-π, π].
    pub fn angles_now(&self, j: usize) -> f64 {
        let joint = &self.joints[j];
        let q = self.placements[joint.f].rot.inverse() * self.placements[joint.g].rot;
        let b = q * joint.into_g;
        b.dot(joint.axis.cross(joint.into_g)).atan2(b.dot(joint.into_g))
    }

    /// +1 when a positive turn of joint `j` lifts its second face toward the first face's front, else -1.
    pub fn front_turn(&self, j: usize) -> f64 {
        let joint = &self.joints[j];
        joint.axis.cross(joint.into_g).z.signum()
    }

    /// Re-reads the angles after a step, each kept continuous with its last value.
    fn update_angles(&mut self) {
        for j in 0..self.joints.len() {
            let now = self.angles_now(j);
            let last = self.angles[j];
            let turn = std::f64::consts::TAU;
            self.angles[j] = last + (now - last + std::f64::consts::PI).rem_euclid(turn) - std::f64::consts::PI;
        }
    }

    /// The world point of a face's sheet point.
    pub fn world_of(&self, face: usize, sheet: DVec2) -> DVec3 {
        self.placements[face].world_of(sheet)
    }

    /// World positions of the vertices: the mean of each vertex's face placements.
    pub fn positions(&self, out: &mut [DVec3]) {
        let mut count = vec![0u32; self.vertex_count];
        out.iter_mut().for_each(|p| *p = DVec3::ZERO);
        for (f, verts) in self.face_verts.iter().enumerate() {
            for (&v, &s) in verts.iter().zip(&self.face_sheet[f]) {
                out[v] += self.placements[f].world_of(s);
                count[v] += 1;
            }
        }
        for (p, &c) in out.iter_mut().zip(&count) {
            if c > 0 {
                *p /= f64::from(c);
            }
        }
        // A held face's corners are where it holds them.
        for (f, verts) in self.face_verts.iter().enumerate().filter(|&(f, _)| self.fixed[f]) {
            for (&v, &s) in verts.iter().zip(&self.face_sheet[f]) {
                out[v] = self.placements[f].world_of(s);
            }
        }
    }

    pub fn vertex_count(&self) -> usize {
        self.vertex_count
    }

    /// The largest distance between the two placements of a joint's end (zero: the paper is whole).
    pub fn joint_gap(&self) -> f64 {
        self.joints
            .iter()
            .flat_map(|j| j.ends.map(|e| (self.world_of(j.f, e) - self.world_of(j.g, e)).length()))
            .fold(0.0, f64::max)
    }

    /// One Gauss-Newton step toward `targets` (per joint: the fold angle wanted and its weight, or `None` for a
    /// free crease)
    /// and `goal`. Returns the largest distance a face point moved.
    pub fn step(&mut self, targets: &[Option<(f64, f64)>], goal: Option<&PointGoal>, params: &KinematicParams) -> f64 {
        let n = self.placements.len();
        let mut diag: Vec<Block> = vec![[0.0; 36]; n];
        let mut off: Vec<Block> = vec![[0.0; 36]; self.joints.len()];
        let mut grad: Vec<Vec6> = vec![[0.0; 6]; n];
        let centre: Vec<DVec3> = (0..n)
            .map(|f| {
                let s = &self.face_sheet[f];
                self.world_of(f, s.iter().copied().sum::<DVec2>() / s.len().max(1) as f64)
            })
            .collect();
        let size2 = self.size * self.size;
        for (j, joint) in self.joints.iter().enumerate() {
            let (free_f, free_g) = (!self.fixed[joint.f], !self.fixed[joint.g]);
            for &e in &joint.ends {
                let (pf, pg) = (self.world_of(joint.f, e), self.world_of(joint.g, e));
                let r = pf - pg;
                let jf = point_jacobian(pf - centre[joint.f], 1.0);
                let jg = point_jacobian(pg - centre[joint.g], -1.0);
                accumulate3(&mut diag, &mut off[j], &mut grad, (joint.f, free_f, &jf), (joint.g, free_g, &jg), r, 1.0);
            }
            let target = if joint.facet { Some((self.angles[j], 1.0)) } else { targets.get(j).copied().flatten() };
            if let Some((target, weight)) = target {
                // d(angle) = A . (omega_g - omega_f), A the joint's world axis.
                let a = self.placements[joint.f].rot * joint.axis;
                let jf = [-a.x, -a.y, -a.z, 0.0, 0.0, 0.0];
                let jg = [a.x, a.y, a.z, 0.0, 0.0, 0.0];
                let w = weight * size2;
                let r = self.angles[j] - target;
                accumulate1(&mut diag, &mut off[j], &mut grad, (joint.f, free_f, &jf), (joint.g, free_g, &jg), r, w);
            }
        }
        if let Some(goal) = goal.filter(|g| !self.fixed[g.face]) {
            let p = self.world_of(goal.face, goal.sheet);
            let jf = point_jacobian(p - centre[goal.face], 1.0);
            let mut none = [0.0; 36];
            let dummy = [[0.0; 6]; 3];
            // The goal seen from the point no farther than a reach: the same stationary points, but Gauss-Newton
            // converges toward a far, unreachable goal instead of swinging about the nearest state.
            let r = (p - goal.goal).clamp_length_max(KINEMATIC_REACH * self.size);
            accumulate3(
                &mut diag,
                &mut none,
                &mut grad,
                (goal.face, true, &jf),
                (goal.face, false, &dummy),
                r,
                params.drag_weight,
            );
        }
        for (f, block) in diag.iter_mut().enumerate() {
            for k in 0..6 {
                let scale = if k < 3 { size2 } else { 1.0 };
                block[k * 7] += params.damping * scale + if self.fixed[f] { 1.0 } else { 0.0 };
            }
        }
        let rhs: Vec<Vec6> = grad.iter().map(|g| g.map(|x| -x)).collect();
        let delta = self.conjugate_gradients(&diag, &off, &rhs, params.cg_iterations);
        // A trust region: no face point moves more than a fraction of the sheet in one step (linearised
        // rotations are only good for small turns).
        let largest = (0..n)
            .filter(|&f| !self.fixed[f])
            .map(|f| {
                DVec3::new(delta[f][3], delta[f][4], delta[f][5]).length()
                    + self.size * DVec3::new(delta[f][0], delta[f][1], delta[f][2]).length()
            })
            .fold(0.0, f64::max);
        let scale = if largest > KINEMATIC_TRUST * self.size { KINEMATIC_TRUST * self.size / largest } else { 1.0 };
        let mut moved = 0.0f64;
        for f in 0..n {
            if self.fixed[f] {
                continue;
            }
            let d = delta[f].map(|x| x * scale);
            let (omega, tau) = (DVec3::new(d[0], d[1], d[2]), DVec3::new(d[3], d[4], d[5]));
            let turn = DQuat::from_scaled_axis(omega);
            let p = self.placements[f];
            let rot = (turn * p.rot).normalize();
            let t = centre[f] + tau + turn * (p.t - centre[f]);
            moved = moved.max(tau.length() + omega.length() * self.size);
            self.placements[f] = Placement { rot, t };
        }
        self.update_angles();
        moved
    }

    /// Solves the block system by preconditioned conjugate gradients.
    fn conjugate_gradients(&self, diag: &[Block], off: &[Block], rhs: &[Vec6], iterations: usize) -> Vec<Vec6> {
        let n = diag.len();
        let inv: Vec<Block> = diag.iter().map(invert6).collect();
        let apply = |x: &[Vec6], y: &mut [Vec6]| {
            for f in 0..n {
                y[f] = mul6(&diag[f], &x[f]);
            }
            for (j, joint) in self.joints.iter().enumerate() {
                let a = mul6(&off[j], &x[joint.g]);
                let b = mul6t(&off[j], &x[joint.f]);
                add6(&mut y[joint.f], &a);
                add6(&mut y[joint.g], &b);
            }
        };
        let mut x: Vec<Vec6> = vec![[0.0; 6]; n];
        let mut r: Vec<Vec6> = rhs.to_vec();
        let mut z: Vec<Vec6> = r.iter().zip(&inv).map(|(r, m)| mul6(m, r)).collect();
        let mut p = z.clone();
        let mut ap: Vec<Vec6> = vec![[0.0; 6]; n];
        let mut rz = dot(&r, &z);
        let start = dot(&r, &r).sqrt();
        if start == 0.0 {
            return x;
        }
        for _ in 0..iterations {
            apply(&p, &mut ap);
            let pap = dot(&p, &ap);
            if pap <= 0.0 || !pap.is_finite() {
                break;
            }
            let alpha = rz / pap;
            for f in 0..n {
                for k in 0..6 {
                    x[f][k] += alpha * p[f][k];
                    r[f][k] -= alpha * ap[f][k];
                }
            }
            if dot(&r, &r).sqrt() <= KINEMATIC_CG_TOLERANCE * start {
                break;
            }
            for f in 0..n {
                z[f] = mul6(&inv[f], &r[f]);
            }
            let rz_next = dot(&r, &z);
            let beta = rz_next / rz;
            rz = rz_next;
            for f in 0..n {
                for k in 0..6 {
                    p[f][k] = z[f][k] + beta * p[f][k];
                }
            }
        }
        x
    }
}

/// The Jacobian of a face point at offset `d` from the face's centre with respect to (omega, tau), times `sign`:
/// d(point) = tau + omega × d.
fn point_jacobian(d: DVec3, sign: f64) -> [[f64; 6]; 3] {
    // omega × d = -[d]x omega.
    [
        [0.0, d.z * sign, -d.y * sign, sign, 0.0, 0.0],
        [-d.z * sign, 0.0, d.x * sign, 0.0, sign, 0.0],
        [d.y * sign, -d.x * sign, 0.0, 0.0, 0.0, sign],
    ]
}

type Side<'a, const R: usize> = (usize, bool, &'a [[f64; 6]; R]);

/// Adds a weighted 3-vector residual `r` with Jacobians for faces f and g to the normal equations.
fn accumulate3(
    diag: &mut [Block],
    off: &mut Block,
    grad: &mut [Vec6],
    (f, free_f, jf): Side<3>,
    (g, free_g, jg): Side<3>,
    r: DVec3,
    w: f64,
) {
    let r = [r.x, r.y, r.z];
    accumulate(diag, off, grad, (f, free_f, jf), (g, free_g, jg), &r, w);
}

/// [`accumulate3`] for a scalar residual.
fn accumulate1(
    diag: &mut [Block],
    off: &mut Block,
    grad: &mut [Vec6],
    (f, free_f, jf): (usize, bool, &[f64; 6]),
    (g, free_g, jg): (usize, bool, &[f64; 6]),
    r: f64,
    w: f64,
) {
    accumulate(diag, off, grad, (f, free_f, &[*jf]), (g, free_g, &[*jg]), &[r], w);
}

fn accumulate<const R: usize>(
    diag: &mut [Block],
    off: &mut Block,
    grad: &mut [Vec6],
    (f, free_f, jf): Side<R>,
    (g, free_g, jg): Side<R>,
    r: &[f64; R],
    w: f64,
) {
    let ata = |a: &[[f64; 6]; R], b: &[[f64; 6]; R], out: &mut Block| {
        for i in 0..6 {
            for k in 0..6 {
                let mut s = 0.0;
                for row in 0..R {
                    s += a[row][i] * b[row][k];
                }
                out[i * 6 + k] += w * s;
            }
        }
    };
    if free_f {
        ata(jf, jf, &mut diag[f]);
        for i in 0..6 {
            grad[f][i] += w * (0..R).map(|row| jf[row][i] * r[row]).sum::<f64>();
        }
    }
    if free_g {
        ata(jg, jg, &mut diag[g]);
        for i in 0..6 {
            grad[g][i] += w * (0..R).map(|row| jg[row][i] * r[row]).sum::<f64>();
        }
    }
    if free_f && free_g {
        ata(jf, jg, off);
    }
}

fn mul6(m: &Block, x: &Vec6) -> Vec6 {
    let mut y = [0.0; 6];
    for i in 0..6 {
        y[i] = (0..6).map(|k| m[i * 6 + k] * x[k]).sum();
    }
    y
}

fn mul6t(m: &Block, x: &Vec6) -> Vec6 {
    let mut y = [0.0; 6];
    for i in 0..6 {
        y[i] = (0..6).map(|k| m[k * 6 + i] * x[k]).sum();
    }
    y
}

fn add6(y: &mut Vec6, a: &Vec6) {
    for k in 0..6 {
        y[k] += a[k];
    }
}

fn dot(a: &[Vec6], b: &[Vec6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (0..6).map(|k| x[k] * y[k]).sum::<f64>()).sum()
}

/// The inverse of a symmetric positive-definite 6×6 block (Cholesky); a zero block where it is singular.
fn invert6(m: &Block) -> Block {
    let mut l = [0.0; 36];
    for i in 0..6 {
        for k in 0..=i {
            let s: f64 = m[i * 6 + k] - (0..k).map(|j| l[i * 6 + j] * l[k * 6 + j]).sum::<f64>();
            if i == k {
                if s <= 0.0 {
                    return [0.0; 36];
                }
                l[i * 6 + i] = s.sqrt();
            } else {
                l[i * 6 + k] = s / l[k * 6 + k];
            }
        }
    }
    let mut inv = [0.0; 36];
    for c in 0..6 {
        // Solve L y = e_c, then Lᵀ x = y.
        let mut y = [0.0; 6];
        for i in 0..6 {
            let e = if i == c { 1.0 } else { 0.0 };
            y[i] = (e - (0..i).map(|j| l[i * 6 + j] * y[j]).sum::<f64>()) / l[i * 6 + i];
        }
        let mut x = [0.0; 6];
        for i in (0..6).rev() {
            x[i] = (y[i] - (i + 1..6).map(|j| l[j * 6 + i] * x[j]).sum::<f64>()) / l[i * 6 + i];
        }
        for i in 0..6 {
            inv[i * 6 + c] = x[i];
        }
    }
    inv
}

/// How a kinematic pull ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PullOutcome {
    /// Gauss-Newton steps taken (the pull's, then the closing ones).
    pub steps: usize,
    /// How far the dragged point stayed from its goal.
    pub shortfall: f64,
    /// The largest joint gap left (the paper's tear, ideally zero).
    pub gap: f64,
}

/// Pulls `goal`'s point toward its goal over the mechanism of `mesh` (creases free, facets held, `fixed` faces
/// still) for at most `max_steps` steps in all, then writes the faces' placements back to the mesh. The paper ends
/// at the nearest state it can reach (locally), never stretched.
///
/// A pull from a flat state can bend creases that cross each other a little at once (a crease grid pulled along
/// its diagonal bends both lines): rigid paper allows that only to first order. So the pull runs in four phases:
/// pull; choose a branch (creases turned less than the most turned are pressed flat, harder the flatter they are,
/// so of two nearly equal lines one wins); pull again on that branch; close the joints.
pub fn pull(
    mesh: &mut Mesh,
    fixed: &[bool],
    goal: PointGoal,
    max_steps: usize,
    params: &KinematicParams,
) -> PullOutcome {
    let still = KINEMATIC_STILL * mesh.size();
    // First the best turn about one straight line of creases, where it brings the point nearer (a pull from a flat
    // crease grid cannot find it by itself: see `hinge_turn`).
    let mut turned = false;
    if let (Some(turn), Some(now)) = (best_hinge_turn(mesh, fixed, &goal), goal_point(mesh, &goal))
        && turn.shortfall < (now - goal.goal).length() - still
    {
        turn.apply(mesh);
        turned = true;
    }
    let mut linkage = Linkage::new(mesh, fixed);
    let free = vec![None; linkage.joints.len()];
    let closed = KINEMATIC_CLOSED * mesh.size();
    let shortfall = |l: &Linkage| (l.world_of(goal.face, goal.sheet) - goal.goal).length();
    // The nearest whole (untorn) state met on the way: where the pull ends if the last one does not close.
    let mut best = (shortfall(&linkage), linkage.placements.clone(), linkage.angles.clone());
    let keep = |l: &Linkage, best: &mut (f64, Vec<Placement>, Vec<f64>)| {
        let s = shortfall(l);
        if s < best.0 && l.joint_gap() <= closed {
            *best = (s, l.placements.clone(), l.angles.clone());
        }
    };
    let mut steps = 0;
    let budget = |share: f64| ((max_steps as f64 * share).round() as usize).max(1);
    let pull_for = |l: &mut Linkage, targets: &[Option<(f64, f64)>], n: usize, steps: &mut usize, best: &mut _| {
        for _ in 0..n.min(max_steps.saturating_sub(*steps)) {
            *steps += 1;
            let moved = l.step(targets, Some(&goal), params);
            keep(l, best);
            if moved <= still {
                break;
            }
        }
    };
    // Pull while the paper stays whole; half the budget in, a torn pull chooses a branch. Started from a hinge
    // turn, a pull that finds no nearer whole state in a few steps has arrived: the turn was the nearest.
    let reserve = budget(0.15);
    let mut stalled = 0;
    while steps + reserve < max_steps {
        steps += 1;
        let nearest = best.0;
        let moved = linkage.step(&free, Some(&goal), params);
        keep(&linkage, &mut best);
        stalled = if best.0 > nearest - still { stalled + 1 } else { 0 };
        if turned && stalled >= STALLED_STEPS {
            linkage.placements = best.1.clone();
            linkage.angles = best.2.clone();
            break;
        }
        if moved <= still || (steps >= budget(0.5) && linkage.joint_gap() > KINEMATIC_TORN * linkage.size) {
            break;
        }
    }
    if linkage.joint_gap() > KINEMATIC_TORN * linkage.size {
        let n = budget(0.15).min(max_steps.saturating_sub(steps));
        let pressed = choose_branch(&mut linkage, n, &mut steps, params);
        let s = shortfall(&linkage);
        if s < best.0 && linkage.joint_gap() <= closed {
            best = (s, linkage.placements.clone(), linkage.angles.clone());
        }
        pull_for(&mut linkage, &pressed, budget(0.2), &mut steps, &mut best);
    }
    while steps < max_steps && linkage.joint_gap() > still {
        let firm: Vec<Option<(f64, f64)>> = linkage.angles.iter().map(|&a| Some((a, KINEMATIC_HOLD_WEIGHT))).collect();
        steps += 1;
        linkage.step(&firm, None, params);
    }
    if linkage.joint_gap() > closed || shortfall(&linkage) > best.0 {
        linkage.placements = best.1;
        linkage.angles = best.2;
    }
    let mut positions = mesh.world_positions();
    linkage.positions(&mut positions);
    if positions.iter().all(|p| p.is_finite()) {
        mesh.set_world_positions(&positions);
    }
    PullOutcome { steps, shortfall: shortfall(&linkage), gap: linkage.joint_gap() }
}

/// Presses the creases turned less than the most turned one flat, each the harder the flatter it is (re-weighted
/// every step, so a crease that starts to give way gives way all the way), keeping the most turned as they are.
/// Returns the branch: the creases pressed flat held there, the others free.
fn choose_branch(
    linkage: &mut Linkage,
    n: usize,
    steps: &mut usize,
    params: &KinematicParams,
) -> Vec<Option<(f64, f64)>> {
    let most = linkage.angles.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    if most <= 0.0 {
        return vec![None; linkage.joints.len()];
    }
    for _ in 0..n {
        let targets: Vec<Option<(f64, f64)>> = linkage
            .angles
            .iter()
            .enumerate()
            .map(|(j, &a)| {
                let turned = (a.abs() / most).min(1.0);
                // A tie-breaker that differs from joint to joint, so a symmetric pull still picks one branch.
                let tie = 1.0 + KINEMATIC_TIE_BREAK * ((j * 7919) % 101) as f64 / 101.0;
                Some((0.0, KINEMATIC_HOLD_WEIGHT * tie * (1.0 - turned).powi(4)))
            })
            .collect();
        *steps += 1;
        linkage.step(&targets, None, params);
    }
    let most = linkage.angles.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let weight = params.drag_weight * KINEMATIC_PRESSED_WEIGHT;
    linkage.angles.iter().map(|&a| (a.abs() < KINEMATIC_PRESSED * most).then_some((0.0, weight))).collect()
}
