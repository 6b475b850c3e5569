//! Edges through edges: the vertex projection keeps vertices out of faces, but an edge can pass through another
//! while every vertex stays beside the faces it passes (a flap's edge swung across the corner of a layer: it crosses
//! the layer's edges first). This pass, run before the vertex pass in each step ([`Contact::project`]), tests every
//! pair of edges of faces that are not each other's (an edge against the edges of the faces listed near it) and puts
//! back a pair that came within the thickness or crossed.
//!
//! ## The test
//! Two segments a-b and c-d lie on the sides `s = n · (c - a)` of each other, `n` their unit common normal
//! ([`super::segments`]). At the start of the step `s0` (read along the same `n`) gives the side to keep, and the
//! thickness is kept too by a pair that began at least that far apart; two edges in one stack's plane keep the side
//! the layer order gives. A pair breaks it when `s` falls short, and only counts where the lines come closest inside
//! both segments (where they crossed, if they did; not within a thickness of an end, which is a vertex's business).
//!
//! ## Who moves
//! The edge that moved (an end moved) is pushed along `±n`, the other left alone; when both moved each goes half
//! way; when the one that moved is held (a face a fold drives), the other gives way. An edge's share goes to its free
//! ends weighted by where along it the two come closest (as position-based dynamics distributes a point
//! constraint), so a held end stays and the other swings (at most twice as far as the point must go).

use glam::DVec3;

use super::groups::{Clear, classify};
use super::near::MIXED;
use super::project::Contact;
use crate::geometry::segments3::{closest_params, common_normal};
use crate::geometry::tolerance::EDGE_ANGLE_SINE;

/// The common normal must lean at least this much (cosine) on a face's normal for a layer order on that face to
/// say on which side of the normal each edge lies.
const ORDER_LEAN: f64 = 0.5;

impl Contact {
    /// One edge pass (before the vertex pass of the same step): returns how many edge pairs were put back.
    pub(super) fn edge_pass(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        let mut pushed = 0;
        for k in 0..self.edges.len() {
            let ends = self.edges[k].map(|v| v as usize);
            let moved = ends.iter().any(|&v| positions[v] != start[v]);
            for s in 0..self.edge_near.segments(k).len() {
                let segment = self.edge_near.segments(k)[s];
                let g = segment.group as usize;
                if segment.group != MIXED {
                    if !moved && !self.groups.moved[g] {
                        continue;
                    }
                    let (coplanar, thickness) = (self.coplanar, self.thickness);
                    let [ca, cb] =
                        ends.map(|v| self.groups.clear_vertex(v, g, positions[v], start[v], coplanar, thickness));
                    if ca == cb && ca != Clear::No {
                        continue; // both ends in the group's plane, or both clear on one side: so is the whole edge
                    }
                }
                for entry in segment.entries() {
                    for i in self.bvh.cluster_faces(self.edge_near.cluster(entry)) {
                        let f = self.bvh.cluster_face(i);
                        let own = ends.iter().any(|&v| self.is_corner(v, f));
                        if !own && (moved || self.face_moved[f]) && !self.edge_clear_of(f, ends, positions, start) {
                            pushed += self.edge_face_edges(ends, f, positions, start, fixed);
                        }
                    }
                }
            }
        }
        pushed
    }

    /// Whether edge `ends` lies in face `f`'s plane then and now, or clear of it on one side: then it cannot meet the
    /// face's edges (which lie in that plane) out of it.
    fn edge_clear_of(&self, f: usize, ends: [usize; 2], positions: &[DVec3], start: &[DVec3]) -> bool {
        let [a, b] = ends.map(|v| {
            let (d, d0) = (self.planes[f].distance(positions[v]), self.start_planes[f].distance(start[v]));
            classify((d, 0.0), (d0, 0.0), self.coplanar, self.thickness)
        });
        a == b && a != Clear::No
    }

    /// Tests edge `ends` against each edge of face `f`; returns how many pairs were put back.
    fn edge_face_edges(
        &mut self,
        ends: [usize; 2],
        f: usize,
        positions: &mut [DVec3],
        start: &[DVec3],
        fixed: &[bool],
    ) -> usize {
        let mut pushed = 0;
        let k = self.face(f).len();
        for i in 0..k {
            let other = [self.face(f)[i] as usize, self.face(f)[(i + 1) % k] as usize];
            pushed += self.edge_edge(ends, other, f, positions, start, fixed);
        }
        pushed
    }

    /// Edge `e` against edge `g` of face `f`: puts the pair back on its side if it came within its clearance or
    /// crossed, where their lines come closest inside both. Returns 1 if it did.
    fn edge_edge(
        &mut self,
        e: [usize; 2],
        g: [usize; 2],
        f: usize,
        positions: &mut [DVec3],
        start: &[DVec3],
        fixed: &[bool],
    ) -> usize {
        let ([a, b], [c, d]) = (e.map(|v| positions[v]), g.map(|v| positions[v]));
        // Nearly parallel edges are left out: their common normal turns fast, and the vertex tests see their ends.
        let Some(n) = common_normal(a, b, c, d, EDGE_ANGLE_SINE) else { return 0 };
        let (s, s0) = (n.dot(c - a), n.dot(start[g[0]] - start[e[0]]));
        let Some((side, clearance)) = self.edge_side(s0, n, f, e, start) else { return 0 };
        let depth = clearance - side * s;
        if depth <= self.coplanar {
            return 0;
        }
        // Where they crossed, if they did; else where they are now.
        let tau = if s * s0 < 0.0 { s0 / (s0 - s) } else { 1.0 };
        let at = |v: usize| start[v].lerp(positions[v], tau);
        let margin = |p: DVec3, q: DVec3| self.thickness / (q - p).length();
        let Some((t, r)) = closest_params(at(e[0]), at(e[1]), at(g[0]), at(g[1])) else { return 0 };
        let (mt, mr) = (margin(a, b), margin(c, d));
        if !(mt..=1.0 - mt).contains(&t) || !(mr..=1.0 - mr).contains(&r) {
            return 0;
        }
        let free = |x: [usize; 2]| x.iter().any(|&v| !fixed[v]);
        let moved = |x: [usize; 2]| free(x) && x.iter().any(|&v| positions[v] != start[v]);
        let (e_share, g_share) = match (moved(e), moved(g)) {
            (true, true) => (0.5, 0.5),
            (true, false) => (1.0, 0.0),
            (false, true) => (0.0, 1.0),
            // What moved is held (a face a fold drives): the other gives way.
            (false, false) if free(e) => (1.0, 0.0),
            (false, false) if free(g) => (0.0, 1.0),
            (false, false) => return 0,
        };
        let push = n * (side * depth);
        self.push_segment(e, t, -push * e_share, positions, fixed);
        self.push_segment(g, r, push * g_share, positions, fixed);
        1
    }

    /// The side (±1 along `n`) edge `g` must keep from edge `e` and the clearance, from their gap `s0` at the start
    /// of the step: a pair that began a thickness apart or more keeps the thickness; one that began nearer keeps only
    /// its side (near a fold's hinge a flap's edges lie within a thickness of the layers' edges under it, and may come
    /// nearer as it closes); a pair that began in one stack's plane (`e` in face `f`'s plane) keeps the side the
    /// layer order gives. `None` when there is none to keep.
    fn edge_side(&self, s0: f64, n: DVec3, f: usize, e: [usize; 2], start: &[DVec3]) -> Option<(f64, f64)> {
        if s0.abs() >= self.thickness {
            return Some((s0.signum(), self.thickness));
        }
        if s0.abs() > self.coplanar {
            return Some((s0.signum(), 0.0));
        }
        let in_plane = e.iter().all(|&v| self.start_planes[f].distance(start[v]).abs() <= self.coplanar);
        let lean = n.dot(self.start_planes[f].normal);
        if !in_plane || lean.abs() < ORDER_LEAN {
            return None;
        }
        let [a, b] = e.map(|v| self.sides.get(v, f));
        let stacked = if a != 0.0 { a } else { b };
        // `e` lies on side `stacked` of the face's plane, so `g` (in that plane) lies the other way from `e`.
        (stacked != 0.0).then(|| (-stacked * lean.signum(), 0.0))
    }

    /// Moves the segment `ends` so that its point at `t` moves by `shift`: the free ends take it weighted by their
    /// share of that point (position-based dynamics with equal masses).
    fn push_segment(&mut self, ends: [usize; 2], t: f64, shift: DVec3, positions: &mut [DVec3], fixed: &[bool]) {
        if shift == DVec3::ZERO {
            return;
        }
        let weights = [1.0 - t, t];
        let norm: f64 = (0..2).filter(|&i| !fixed[ends[i]]).map(|i| weights[i] * weights[i]).sum();
        if norm <= 0.0 {
            return;
        }
        // A free end near a held one would have to go far to move the point: it goes at most twice the way.
        let norm =
            norm.max(0.5 * weights.iter().zip(ends).filter(|(_, v)| !fixed[*v]).map(|(w, _)| *w).fold(0.0, f64::max));
        for i in (0..2).filter(|&i| !fixed[ends[i]]) {
            positions[ends[i]] += shift * (weights[i] / norm);
            self.moved_vertex(ends[i], positions);
        }
    }
}
