//! The spring forces of the `furuta2006` step as structure-of-arrays lanes: faces with the same number of corners
//! side by side, [`LANES`] at a time, each spring of the corner-count's pattern computed for all of them at once.
//!
//! Per group of faces the data is laid out for streaming: per chunk of [`LANES`] faces, the lanes' vertices corner
//! by corner, their rest lengths spring by spring, and where their forces go. The arithmetic is the scalar step's,
//! operation for operation (no fused multiply-adds, the same order), so the lanes give the scalar step's forces to
//! the last bit; the caller sums them into the vertices in the scalar order.
//!
//! The lanes are AVX intrinsics (four f64 lanes), used where the CPU has AVX (found at run time); elsewhere (an
//! x86-64 without AVX, the browser's wasm) the solver steps spring by spring, the scalar reference.

use glam::DVec3;

use super::furuta::Spring;

/// Faces stepped side by side.
pub(super) const LANES: usize = 4;

/// One f64 per lane.
type Lanes = [f64; LANES];

/// The spring constants the lanes need.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(super) struct LaneParams {
    pub(super) k: f64,
    pub(super) damping: f64,
}

/// The faces of one corner count, [`LANES`] to a chunk (the last chunk padded with copies of its first face,
/// whose forces go to a padding slot).
#[derive(Clone, Debug)]
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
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
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    groups: Vec<Group>,
    /// Whether the CPU runs AVX (checked once, when built).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    avx: bool,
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
            for (k, &corner) in corners.iter().enumerate().take(n) {
                g.verts[chunk * n + k][lane] = corner;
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

    /// Whether [`SpringLanes::face_forces`] can run here (the CPU has AVX); otherwise the solver steps spring by spring.
    #[cfg(test)]
    pub(super) fn available(&self) -> bool {
        self.avx
    }

    /// Every face's spring forces on its corners, written to `out` at the face's corner slots (equation (1), the
    /// sum over its springs in the scalar order); returns the largest spring strain. Only where
    /// [`SpringLanes::available`]; `None` elsewhere.
    pub(super) fn face_forces(
        &self,
        positions: &[DVec3],
        velocities: &[DVec3],
        p: LaneParams,
        out: &mut [DVec3],
    ) -> Option<f64> {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is true only when the CPU reported AVX at run time (`wide_lanes_available`).
            #[allow(unsafe_code)]
            return Some(unsafe { avx::all_faces(&self.groups, positions, velocities, p, out) });
        }
        let _ = (positions, velocities, p, out);
        None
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

/// The lanes in AVX intrinsics (safe to call inside functions compiled for AVX).
#[cfg(target_arch = "x86_64")]
mod avx {
    use std::arch::x86_64::{
        __m256d, _CMP_GT_OQ, _mm256_add_pd, _mm256_and_pd, _mm256_andnot_pd, _mm256_cmp_pd, _mm256_div_pd,
        _mm256_max_pd, _mm256_mul_pd, _mm256_set_pd, _mm256_set1_pd, _mm256_setzero_pd, _mm256_sqrt_pd, _mm256_sub_pd,
    };

    use glam::DVec3;

    use super::{Group, LANES, LaneParams, MAX_CORNERS};

    /// Every group's chunks; the largest strain.
    #[target_feature(enable = "avx")]
    pub(super) fn all_faces(
        groups: &[Group],
        positions: &[DVec3],
        velocities: &[DVec3],
        p: LaneParams,
        out: &mut [DVec3],
    ) -> f64 {
        let mut residual = _mm256_setzero_pd();
        for g in groups {
            for chunk in 0..g.out.len() {
                residual = chunk_forces(g, chunk, positions, velocities, p, out, residual);
            }
        }
        let lanes: [f64; LANES] = bytemuck::cast(residual);
        lanes.into_iter().fold(0.0, f64::max)
    }

    /// The springs of one chunk of faces: their corners' forces written out; `residual` raised to their strains.
    #[target_feature(enable = "avx")]
    #[inline]
    fn chunk_forces(
        g: &Group,
        chunk: usize,
        positions: &[DVec3],
        velocities: &[DVec3],
        p: LaneParams,
        out: &mut [DVec3],
        mut residual: __m256d,
    ) -> __m256d {
        let n = g.corners;
        let verts = &g.verts[chunk * n..][..n];
        let zero = _mm256_setzero_pd();
        let (mut x, mut v, mut f) = ([[zero; 3]; MAX_CORNERS], [[zero; 3]; MAX_CORNERS], [[zero; 3]; MAX_CORNERS]);
        for (k, lanes) in verts.iter().enumerate() {
            let q = lanes.map(|c| positions[c as usize]);
            let w = lanes.map(|c| velocities[c as usize]);
            // _mm256_set_pd takes the lanes high to low.
            x[k] = [
                _mm256_set_pd(q[3].x, q[2].x, q[1].x, q[0].x),
                _mm256_set_pd(q[3].y, q[2].y, q[1].y, q[0].y),
                _mm256_set_pd(q[3].z, q[2].z, q[1].z, q[0].z),
            ];
            v[k] = [
                _mm256_set_pd(w[3].x, w[2].x, w[1].x, w[0].x),
                _mm256_set_pd(w[3].y, w[2].y, w[1].y, w[0].y),
                _mm256_set_pd(w[3].z, w[2].z, w[1].z, w[0].z),
            ];
        }
        let (k, damping, sign) = (_mm256_set1_pd(p.k), _mm256_set1_pd(p.damping), _mm256_set1_pd(-0.0));
        let np = g.pairs.len();
        let (rest, k_rest) = (&g.rest[chunk * np..][..np], &g.k_rest[chunk * np..][..np]);
        for ((&[a, b], rest), k_rest) in g.pairs.iter().zip(rest).zip(k_rest) {
            let (a, b) = (a as usize % MAX_CORNERS, b as usize % MAX_CORNERS);
            let (rest, k_rest): (__m256d, __m256d) = (bytemuck::cast(*rest), bytemuck::cast(*k_rest));
            // spring_force in furuta.rs, four lanes at once: the same operations in the same order.
            let r = [0, 1, 2].map(|d| _mm256_sub_pd(x[b][d], x[a][d]));
            let dv = [0, 1, 2].map(|d| _mm256_sub_pd(v[b][d], v[a][d]));
            let square = _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(r[0], r[0]), _mm256_mul_pd(r[1], r[1])),
                _mm256_mul_pd(r[2], r[2]),
            );
            let len = _mm256_sqrt_pd(square);
            // k - kL/|r| where |r| > 0, else 0 (the mask's false lanes are +0).
            let stretch =
                _mm256_and_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(len, zero), _mm256_sub_pd(k, _mm256_div_pd(k_rest, len)));
            // max(strain, residual) keeps the residual where the strain is NaN, as f64::max does.
            let strain = _mm256_andnot_pd(sign, _mm256_sub_pd(len, rest));
            residual = _mm256_max_pd(strain, residual);
            for d in 0..3 {
                let force = _mm256_add_pd(_mm256_mul_pd(r[d], stretch), _mm256_mul_pd(dv[d], damping));
                f[a][d] = _mm256_add_pd(f[a][d], force);
                f[b][d] = _mm256_sub_pd(f[b][d], force);
            }
        }
        for (k, fk) in f.iter().enumerate().take(n) {
            let [fx, fy, fz]: [[f64; LANES]; 3] = fk.map(bytemuck::cast);
            for (l, &first) in g.out[chunk].iter().enumerate() {
                out[first as usize + k] = DVec3::new(fx[l], fy[l], fz[l]);
            }
        }
        residual
    }
}
