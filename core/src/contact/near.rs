//! The near pairs of the contact passes, kept between solver steps: for every vertex (and, for the edge pass,
//! every edge) the faces (not its own) whose boxes lie within reach of it, found with the BVH once and reused while
//! nothing has moved far. Each item's faces come in segments, one per plane group ([`super::groups`]), so a pass
//! can clear a whole stack at once.
//!
//! ## Why a list built at some positions stays valid
//! The list is built at positions `B` with every item's path box of that step (it holds `B`) and every face's box
//! (already grown by the thickness, holding the face at the start of the step and now) grown by `skin / 2`: a pair is
//! listed when those grown boxes meet, so the step that builds it finds every pair whose boxes meet. Later, while
//! every vertex (at the start of the step and now) lies within `skin / 2` of its `B` on every axis, an item's path
//! box lies inside its grown box and a face's box inside its grown box, so every pair whose boxes meet now (the pairs
//! a pass must test) is listed. [`NearPairs::covers`] checks that bound each step; past it the list is rebuilt.

use glam::DVec3;

use super::bvh::{Aabb, Bvh};

/// The faces of one plane group near an item: entries `start..end`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Segment {
    pub(super) group: u32,
    pub(super) start: u32,
    pub(super) end: u32,
}

impl Segment {
    pub(super) fn entries(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// Per item (vertex or edge), the faces within reach, grouped by plane, in the BVH's visiting order within a group.
#[derive(Clone, Debug, Default)]
pub(super) struct NearPairs {
    /// Where each vertex was when the list was built (world space).
    built_at: Vec<DVec3>,
    /// Per item, the start of its run in `segments`; one entry more than there are items.
    item_start: Vec<u32>,
    segments: Vec<Segment>,
    /// The faces of every segment.
    faces: Vec<u32>,
    /// How far (sheet units, per axis) vertices may move in all from `built_at` before the list is rebuilt: twice
    /// the growth of the boxes it was built with.
    skin: f64,
    /// The faces found for one item, before they are grouped.
    found: Vec<u32>,
    /// Per face: the item (plus one) it was last marked as its own for; and one item's own faces.
    own_mark: Vec<u32>,
    own: Vec<u32>,
}

impl NearPairs {
    /// An empty list that the first [`NearPairs::covers`] asks to build; `skin` in sheet units.
    pub(super) fn new(skin: f64) -> Self {
        Self { skin, ..Self::default() }
    }

    /// The skin (sheet units).
    pub(super) fn skin(&self) -> f64 {
        self.skin
    }

    /// Whether every vertex, now and at the start of the step, lies within half the skin of where the list was
    /// built (so the list holds every pair a pass must test).
    pub(super) fn covers(&self, positions: &[DVec3], start: &[DVec3]) -> bool {
        let reach = 0.5 * self.skin;
        self.built_at.len() == positions.len()
            && positions
                .iter()
                .zip(start)
                .zip(&self.built_at)
                .all(|((&p, &p0), &b)| (p - b).abs().max_element() <= reach && (p0 - b).abs().max_element() <= reach)
    }

    /// Rebuilds at `positions`: for every item, the faces whose boxes (grown by half the skin; as `bvh` clusters
    /// them) meet its path over the step (`paths`, one per item, grown alike), less its own faces (`own` lists them),
    /// grouped by `group_of`. The path, not only where it is: the step that rebuilds must find the faces a long move
    /// went through. An edge's path holds its ends' paths, so while its ends stay within half the skin of
    /// `positions` its path stays within its grown box: [`NearPairs::covers`] holds for edges too.
    pub(super) fn rebuild(
        &mut self,
        positions: &[DVec3],
        paths: impl Iterator<Item = Aabb>,
        bvh: &Bvh,
        group_of: &[u32],
        own: impl Fn(usize, &mut Vec<u32>),
    ) {
        let grow = DVec3::splat(self.skin);
        self.built_at.clear();
        self.built_at.extend_from_slice(positions);
        self.item_start.clear();
        self.segments.clear();
        self.own_mark.clear(); // marks from an earlier build would match this build's items
        self.faces.clear();
        let mut found = std::mem::take(&mut self.found);
        for (item, path) in paths.enumerate() {
            self.item_start.push(self.segments.len() as u32);
            let query = Aabb { min: path.min - grow, max: path.max + grow };
            found.clear();
            // A cluster's faces lie over one another: its box stands for theirs (a few more pairs, far fewer tests).
            let mut own_faces = std::mem::take(&mut self.own);
            own_faces.clear();
            own(item, &mut own_faces);
            let mark = item as u32 + 1;
            self.own_mark.resize(group_of.len(), 0);
            own_faces.iter().for_each(|&f| self.own_mark[f as usize] = mark);
            self.own = own_faces;
            let own_mark = &self.own_mark;
            bvh.query(&query, |f| {
                if own_mark[f] != mark {
                    found.push(f as u32);
                }
            });
            // One segment per group, by group (most items meet one); in the BVH's order within one.
            if found.iter().any(|&f| group_of[f as usize] != group_of[found[0] as usize]) {
                found.sort_by_key(|&f| group_of[f as usize]);
            }
            for run in found.chunk_by(|&f, &g| group_of[f as usize] == group_of[g as usize]) {
                let start = self.faces.len() as u32;
                self.faces.extend_from_slice(run);
                self.segments.push(Segment { group: group_of[run[0] as usize], start, end: self.faces.len() as u32 });
            }
        }
        self.item_start.push(self.segments.len() as u32);
        self.found = found;
    }

    /// The segments of item `v` (a vertex, or an edge).
    pub(super) fn segments(&self, v: usize) -> &[Segment] {
        &self.segments[self.item_start[v] as usize..self.item_start[v + 1] as usize]
    }

    pub(super) fn face(&self, entry: usize) -> usize {
        self.faces[entry] as usize
    }

    /// Entries in all (for tests and benches: how many pairs a step may test).
    pub(super) fn len(&self) -> usize {
        self.faces.len()
    }

    /// Segments in all (for benches: how many group tests a step makes at most).
    pub(super) fn segment_count(&self) -> usize {
        self.segments.len()
    }
}
