//! The near pairs of the contact projection, kept between solver steps: for every vertex (and, for the edge pass,
//! every edge) the faces (not its own) whose boxes lie within reach of it, found with the BVH once and reused while nothing has moved far.
//!
//! ## Why a list built at some positions stays valid
//! The list is built at positions `B` with every vertex's path box of that step (it holds `B`) and every face's box
//! (already grown by the thickness) grown by `skin / 2`: a pair is listed when those grown boxes meet, so the
//! step that builds it finds every pair whose boxes meet. Later, while every vertex (at the
//! start of the step and now) lies within `skin / 2` of its `B` on every axis, a vertex's path box lies inside its
//! grown point box and a face's box inside its grown box, so every pair whose boxes meet now (the pairs the
//! projection must test) is listed. [`NearPairs::covers`] checks that bound each step; past it the list is rebuilt.

use glam::DVec3;

use super::bvh::{Aabb, Bvh};

/// Per vertex, the faces within reach, in the BVH's visiting order (the order the projection tests them in).
#[derive(Clone, Debug, Default)]
pub(super) struct NearPairs {
    /// Where each vertex was when the list was built (world space).
    built_at: Vec<DVec3>,
    /// Per vertex, the start of its run in `faces` and `sides`; one entry more than there are vertices.
    run_start: Vec<u32>,
    /// The faces of every run.
    faces: Vec<u32>,
    /// Per entry: the side (±1, along the face's normal) the layer order puts the vertex on when the vertex and
    /// the face lie in one stack; 0 when they do not (the vertex keeps the side it comes from).
    sides: Vec<f64>,
    /// How far (sheet units, per axis) vertices may move in all from `built_at` before the list is rebuilt: twice
    /// the growth of the boxes it was built with.
    skin: f64,
}

impl NearPairs {
    /// An empty list that the first [`NearPairs::covers`] asks to build; `skin` in sheet units.
    pub(super) fn new(skin: f64) -> Self {
        Self { skin, ..Self::default() }
    }

    /// Whether every vertex, now and at the start of the step, lies within half the skin of where the list was
    /// built (so the list holds every pair the projection must test).
    pub(super) fn covers(&self, positions: &[DVec3], start: &[DVec3]) -> bool {
        let reach = 0.5 * self.skin;
        self.built_at.len() == positions.len()
            && positions
                .iter()
                .zip(start)
                .zip(&self.built_at)
                .all(|((&p, &p0), &b)| (p - b).abs().max_element() <= reach && (p0 - b).abs().max_element() <= reach)
    }

    /// Rebuilds at `positions`: for every item (a vertex, or an edge), the faces whose `boxes` (grown by half the
    /// skin) meet its path over the step (`paths`, one per item, grown alike) and that `skip` does not rule out
    /// (its own faces); `side` gives each entry's side. The path, not only where it is: the step that rebuilds must
    /// find the faces a long move went through. An edge's path holds its ends' paths, so while its ends stay within
    /// half the skin of `positions` its path stays within its grown box: [`NearPairs::covers`] holds for edges too.
    pub(super) fn rebuild(
        &mut self,
        positions: &[DVec3],
        paths: impl Iterator<Item = Aabb>,
        bvh: &Bvh,
        boxes: &[Aabb],
        skip: impl Fn(usize, usize) -> bool,
        side: impl Fn(usize, usize) -> f64,
    ) {
        let grow = DVec3::splat(self.skin);
        self.built_at.clear();
        self.built_at.extend_from_slice(positions);
        self.run_start.clear();
        self.faces.clear();
        self.sides.clear();
        for (item, path) in paths.enumerate() {
            self.run_start.push(self.faces.len() as u32);
            let query = Aabb { min: path.min - grow, max: path.max + grow };
            bvh.query(&query, boxes, |f| {
                if !skip(item, f) {
                    self.faces.push(f as u32);
                    self.sides.push(side(item, f));
                }
            });
        }
        self.run_start.push(self.faces.len() as u32);
    }

    /// The listed entries of item `v` (a vertex, or an edge): indices into [`NearPairs::face`] and [`NearPairs::side`].
    pub(super) fn run(&self, v: usize) -> std::ops::Range<usize> {
        self.run_start[v] as usize..self.run_start[v + 1] as usize
    }

    /// The faces of some entries (a run or part of one).
    pub(super) fn faces(&self, entries: std::ops::Range<usize>) -> &[u32] {
        &self.faces[entries]
    }

    pub(super) fn face(&self, entry: usize) -> usize {
        self.faces[entry] as usize
    }

    pub(super) fn side(&self, entry: usize) -> f64 {
        self.sides[entry]
    }

    /// Entries in all (for tests and benches: how many pairs a step may test).
    pub(super) fn len(&self) -> usize {
        self.faces.len()
    }
}
