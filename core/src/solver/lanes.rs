//! The spring forces of the `furuta2006` step as structure-of-arrays lanes: faces with the same number of corners
//! side by side, [`LANES`] at a time, each spring of the corner-count's pattern computed for all of them at once.
//!
//! Per group of faces the data is laid out for streaming: per chunk of [`LANES`] faces, the lanes' vertices corner
//! by corner, their rest lengths spring by spring, and where their forces go. The arithmetic is the scalar step's,
//! operation for operation (no fused multiply-adds, the same order), so the lanes give the scalar step's forces to
//! the last bit; the caller sums them into the vertices in the scalar order.
//!
//! The lane code is plain Rust over `[f64; LANES]` that the compiler turns into vector instructions: SSE2 (two
//! lanes per instruction) on any x86-64, AVX (four) where the CPU has it, found at run time; elsewhere (the
//! browser's wasm) whatever the target has.

use glam::DVec3;

use super::furuta::Spring;

/// Faces stepped side by side.
pub(super) const LANES: usize = 4;

type Lanes = [f64; LANES];

/// The spring constants the lanes need.
#[derive(Clone, Copy, Debug)]
pub(super) struct LaneParams {
    pub(super) k: f64,
    pub(super) damping: f64,
}

/// The faces of one corner count, [`LANES`] to a chunk (the last chunk padded with copies of its first face,
/// whose forces go to a padding slot).
#[derive(Clone, Debug)]
struct Group {
    corners: usize,
    /// The springs of a face of this many corners, as local corner pairs (every pair, in the scalar step's order).
    pairs: Vec<[u8; 2]>,
    /// Per chunk and corner, the lanes' vertices.
    verts: Vec<[u32; LANES]>,
    /// Per chunk and spring, the lanes' rest lengths and k times them.
    rest: Vec<Lanes>,
    k_rest: Vec<Lanes>,
    /// Per chunk, where each lane's corner forces start in the output.
    out: Vec<[u32; LANES]>,
}

/// Every face of at most `MAX_CORNERS` corners, grouped by corner count.
#[derive(Clone, Debug)]
pub(super) struct SpringLanes {
    groups: Vec<Group>,
    /// Whether the CPU runs AVX (checked once, when built; tests turn it off to run the portable build).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    pub(super) avx: bool,
}

/// The most corners a face in the lanes may have (the solver steps larger faces spring by spring).
const MAX_CORNERS: usize = 8;

impl SpringLanes {
    /// From the faces as (first corner's index in the output, its vertices, its springs); faces with more than
    /// `max_corners` corners are left out. `padding` is the output index of [`MAX_CORNERS`] spare slots.
    pub(super) fn new<'a>(
        faces: impl Iterator<Item = (u32, &'a [u32], &'a [Spring])>,
        max_corners: usize,
        padding: u32,
    ) -> Self {
        let max_corners = max_corners.min(MAX_CORNERS);
        let mut groups: Vec<Group> = (0..=max_corners)
            .map(|n| Group {
                corners: n,
                pairs: (0..n).flat_map(|a| (a + 1..n).map(move |b| [a as u8, b as u8])).collect(),
                verts: Vec::new(),
                rest: Vec::new(),
                k_rest: Vec::new(),
                out: Vec::new(),
            })
            .collect();
        // Per group, the chunk being filled and how many lanes it has.
        let mut filled = vec![0usize; max_corners + 1];
        for (first, corners, springs) in faces {
            let n = corners.len();
            if n > max_corners || n < 2 {
                continue;
            }
            let g = &mut groups[n];
            debug_assert!(springs.iter().zip(&g.pairs).all(|(s, p)| [s.a as u8, s.b as u8] == *p));
            let lane = filled[n];
            if lane == 0 {
                g.verts.extend((0..n).map(|k| [corners[k]; LANES]));
                g.rest.extend(springs.iter().map(|s| [s.rest; LANES]));
                g.k_rest.extend(springs.iter().map(|s| [s.k_rest; LANES]));
                g.out.push([padding; LANES]);
            }
            let chunk = g.out.len() - 1;
            for k in 0..n {
                g.verts[chunk * n + k][lane] = corners[k];
            }
            let np = g.pairs.len();
            for (s, spring) in springs.iter().enumerate() {
                g.rest[chunk * np + s][lane] = spring.rest;
                g.k_rest[chunk * np + s][lane] = spring.k_rest;
            }
            g.out[chunk][lane] = first;
            filled[n] = (lane + 1) % LANES;
        }
        groups.retain(|g| !g.out.is_empty() && !g.pairs.is_empty());
        Self { groups, avx: wide_lanes_available() }
    }

    /// Every face's spring forces on its corners, written to `out` at the face's corner slots (equation (1), the
    /// sum over its springs in the scalar order); returns the largest spring strain.
    pub(super) fn face_forces(
        &self,
        positions: &[DVec3],
        velocities: &[DVec3],
        p: LaneParams,
        out: &mut [DVec3],
    ) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is true only when the CPU reported AVX at run time (`wide_lanes_available`).
            #[allow(unsafe_code)]
            return unsafe { all_faces_avx(&self.groups, positions, velocities, p, out) };
        }
        all_faces(&self.groups, positions, velocities, p, out)
    }
}

/// Whether this CPU runs the four-wide (AVX) build of the lanes.
fn wide_lanes_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// [`all_faces`] compiled for AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn all_faces_avx(groups: &[Group], positions: &[DVec3], velocities: &[DVec3], p: LaneParams, out: &mut [DVec3]) -> f64 {
    all_faces(groups, positions, velocities, p, out)
}

#[inline(always)]
fn all_faces(groups: &[Group], positions: &[DVec3], velocities: &[DVec3], p: LaneParams, out: &mut [DVec3]) -> f64 {
    let mut residual = [0.0f64; LANES];
    for g in groups {
        for chunk in 0..g.out.len() {
            let r = chunk_forces(g, chunk, positions, velocities, p, out);
            for l in 0..LANES {
                residual[l] = residual[l].max(r[l]);
            }
        }
    }
    residual.into_iter().fold(0.0, f64::max)
}

/// Three coordinates of [`LANES`] points.
type LaneVec = [Lanes; 3];

/// The springs of one chunk of faces: their corners' forces written out, the lanes' largest strains returned.
#[inline(always)]
fn chunk_forces(
    g: &Group,
    chunk: usize,
    positions: &[DVec3],
    velocities: &[DVec3],
    p: LaneParams,
    out: &mut [DVec3],
) -> Lanes {
    let n = g.corners;
    let verts = &g.verts[chunk * n..][..n];
    let (mut x, mut v) = ([[[0.0; LANES]; 3]; MAX_CORNERS], [[[0.0; LANES]; 3]; MAX_CORNERS]);
    let mut f: [LaneVec; MAX_CORNERS] = [[[0.0; LANES]; 3]; MAX_CORNERS];
    for (k, lanes) in verts.iter().enumerate() {
        for l in 0..LANES {
            let (q, w) = (positions[lanes[l] as usize], velocities[lanes[l] as usize]);
            (x[k][0][l], x[k][1][l], x[k][2][l]) = (q.x, q.y, q.z);
            (v[k][0][l], v[k][1][l], v[k][2][l]) = (w.x, w.y, w.z);
        }
    }
    let np = g.pairs.len();
    let (rest, k_rest) = (&g.rest[chunk * np..][..np], &g.k_rest[chunk * np..][..np]);
    let mut residual = [0.0f64; LANES];
    for ((&[a, b], rest), k_rest) in g.pairs.iter().zip(rest).zip(k_rest) {
        let (a, b) = (a as usize % MAX_CORNERS, b as usize % MAX_CORNERS);
        let mut force = [[0.0f64; LANES]; 3];
        for l in 0..LANES {
            // spring_force in furuta.rs, lane by lane: the same operations in the same order.
            let (rx, ry, rz) = (x[b][0][l] - x[a][0][l], x[b][1][l] - x[a][1][l], x[b][2][l] - x[a][2][l]);
            let (dx, dy, dz) = (v[b][0][l] - v[a][0][l], v[b][1][l] - v[a][1][l], v[b][2][l] - v[a][2][l]);
            let len = (rx * rx + ry * ry + rz * rz).sqrt();
            let stretch = if len > 0.0 { p.k - k_rest[l] / len } else { 0.0 };
            force[0][l] = rx * stretch + dx * p.damping;
            force[1][l] = ry * stretch + dy * p.damping;
            force[2][l] = rz * stretch + dz * p.damping;
            residual[l] = residual[l].max((len - rest[l]).abs());
        }
        for d in 0..3 {
            for l in 0..LANES {
                f[a][d][l] += force[d][l];
            }
        }
        for d in 0..3 {
            for l in 0..LANES {
                f[b][d][l] -= force[d][l];
            }
        }
    }
    for l in 0..LANES {
        let first = g.out[chunk][l] as usize;
        for (k, fk) in f.iter().enumerate().take(n) {
            out[first + k] = DVec3::new(fk[0][l], fk[1][l], fk[2][l]);
        }
    }
    residual
}
