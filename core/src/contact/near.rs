//! The near pairs of the contact passes, kept between solver steps: for every vertex (and, for the edge pass,
//! every edge) the BVH's clusters of faces ([`super::bvh`]: a stack's layers over one cell) whose boxes lie within
//! reach of it, found with the BVH once and reused while nothing has moved far. A pass takes every face of a listed
//! cluster but the item's own. Each item's clusters come in segments, one per plane group ([`super::groups`]), so a
//! pass can clear a whole stack at once.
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

/// The group of a cluster whose faces lie in more than one plane group.
pub(super) const MIXED: u32 = u32::MAX;

/// The clusters of one plane group near an item: entries `start..end`. [`MIXED`] for clusters whose faces lie in
/// different groups (never cleared at once).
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

/// Per item (vertex or edge), the clusters within reach, grouped by plane, in the BVH's visiting order within a group.
#[derive(Clone, Debug, Default)]
pub(super) struct NearPairs {
    /// Where each vertex was when the list was built (world space).
    built_at: Vec<DVec3>,
    /// Per item, the start of its run in `segments`; one entry more than there are items.
    item_start: Vec<u32>,
    segments: Vec<Segment>,
    /// The clusters of every segment.
    clusters: Vec<u32>,
    /// How far (sheet units, per axis) vertices may move in all from `built_at` before the list is rebuilt: twice
    /// the growth of the boxes it was built with.
    skin: f64,
    /// The clusters found for one item, before they are grouped.
    found: Vec<u32>,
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

    /// Rebuilds at `positions`: for every item, the clusters of `bvh` whose boxes (grown by half the skin) meet its
    /// path over the step (`paths`, one per item, grown alike), grouped by `cluster_group`. The path, not only where
    /// it is: the step that rebuilds must find the faces a long move went through. An edge's path holds its ends'
    /// paths, so while its ends stay within half the skin of `positions` its path stays within its grown box:
    /// [`NearPairs::covers`] holds for edges too.
    pub(super) fn rebuild(
        &mut self,
        positions: &[DVec3],
        paths: impl Iterator<Item = Aabb>,
        bvh: &Bvh,
        cluster_group: &[u32],
    ) {
        let grow = DVec3::splat(self.skin);
        self.built_at.clear();
        self.built_at.extend_from_slice(positions);
        self.item_start.clear();
        self.segments.clear();
        self.clusters.clear();
        let mut found = std::mem::take(&mut self.found);
        for path in paths {
            self.item_start.push(self.segments.len() as u32);
            let query = Aabb { min: path.min - grow, max: path.max + grow };
            found.clear();
            bvh.query_clusters(&query, |c| found.push(c as u32));
            // One segment per group, by group (most items meet one); in the BVH's order within one.
            let group = |c: u32| cluster_group[c as usize];
            if found.iter().any(|&c| group(c) != group(found[0])) {
                found.sort_by_key(|&c| group(c));
            }
            for run in found.chunk_by(|&c, &d| group(c) == group(d)) {
                let start = self.clusters.len() as u32;
                self.clusters.extend_from_slice(run);
                self.segments.push(Segment { group: group(run[0]), start, end: self.clusters.len() as u32 });
            }
        }
        self.item_start.push(self.segments.len() as u32);
        self.found = found;
    }

    /// The segments of item `v` (a vertex, or an edge).
    pub(super) fn segments(&self, v: usize) -> &[Segment] {
        &self.segments[self.item_start[v] as usize..self.item_start[v + 1] as usize]
    }

    /// The cluster of an entry.
    pub(super) fn cluster(&self, entry: usize) -> usize {
        self.clusters[entry] as usize
    }

    /// Entries in all (for tests and benches: how many (item, cluster) pairs a step may test).
    pub(super) fn len(&self) -> usize {
        self.clusters.len()
    }

    /// Segments in all (for benches: how many group tests a step makes at most).
    pub(super) fn segment_count(&self) -> usize {
        self.segments.len()
    }
}
