//! The near pairs of the contact passes, kept between solver steps: for every vertex (and, for the edge pass,
//! every edge) the BVH's clusters of faces ([`super::bvh`]: a stack's layers over one cell) whose boxes lie within
//! reach of it, found with the BVH once and reused while nothing has moved far. A pass takes every face of a listed
//! cluster but the item's own. Each item's clusters come in segments, one per plane group ([`super::groups`]), so a
//! pass can clear a whole stack at once.
//!
//! ## Why a list stays valid
//! Every vertex has an *anchor box*: its path over the step in which its pairs were last found (where it was at
//! the start of that step and at its end). An item's anchor box holds its vertices' (an edge's, both ends'); a
//! face's holds its corners', grown by the thickness, and the BVH's clusters are fitted to those (a face's may hold
//! more: between rebuilds it only grows). The list holds, for every item, every cluster whose box meets the item's
//! anchor box grown by the skin. While every vertex (at the start of the step and now) lies within half the skin of
//! its anchor box on every axis, an item's path box lies inside its anchor box grown by half the skin and a face's
//! box inside its anchor box grown alike, so every pair whose boxes meet now (the pairs a pass must test) is listed.
//! The contact ([`super::project`]) checks that bound each step; a vertex past it gets a new anchor box, and the
//! items whose pairs can have changed are asked again ([`NearPairs::requery`]): those of the vertex, and those near
//! a face of it that now come within reach of a cluster they do not list. When many moved, everything is found again
//! ([`NearPairs::rebuild`]).

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use glam::DVec3;

use super::bvh::{Aabb, Bvh};
use crate::geometry::tolerance::{CONTACT_QUERY_GRID, CONTACT_QUERY_HAIR};

/// Grid coordinates past this are not rounded (an i64 holds them, an f64 still tells them apart).
const LARGEST_GRID_COORDINATE: f64 = 1e15;

/// `query` rounded out to the grid, and its key. Queries are rounded out to a grid of [`CONTACT_QUERY_GRID`] of the
/// skin, so items whose boxes round alike (the corners of stacked layers, which lie on one another) share one BVH
/// query; a rounded box holds the exact one, so the list only grows: every pair the exact query finds is listed.
/// `None` when it is too far out to round (it is then asked as it is).
fn rounded_out(query: Aabb, grid: f64) -> Option<([i64; 6], Aabb)> {
    let (lo, hi) = (query.min / grid, query.max / grid);
    let fits = |v: DVec3| v.is_finite() && v.abs().max_element() < LARGEST_GRID_COORDINATE;
    if !(grid > 0.0 && fits(lo) && fits(hi)) {
        return None;
    }
    // Floor and ceiling by truncation (std's round through a libm call where SSE4.1 is not enabled).
    let floor = |t: f64| {
        let i = t as i64;
        if (i as f64) > t { i - 1 } else { i }
    };
    let ceil = |t: f64| {
        let i = t as i64;
        if (i as f64) < t { i + 1 } else { i }
    };
    let key = [floor(lo.x), floor(lo.y), floor(lo.z), ceil(hi.x), ceil(hi.y), ceil(hi.z)];
    let (lo, hi) = (
        DVec3::new(key[0] as f64, key[1] as f64, key[2] as f64),
        DVec3::new(key[3] as f64, key[4] as f64, key[5] as f64),
    );
    // A hair wider than the grid lines, so rounding in `lo * grid` cannot leave the exact box's edge outside.
    let hair = DVec3::splat(grid * CONTACT_QUERY_HAIR);
    Some((key, Aabb { min: lo * grid - hair, max: hi * grid + hair }))
}

/// A multiply-rotate hash (FxHash's) for grid keys: std's SipHash cost more than the queries it saved.
#[derive(Default)]
struct GridHasher(u64);

impl Hasher for GridHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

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
    /// Per item, the start of its run in `segments`; one entry more than there are items.
    item_start: Vec<u32>,
    segments: Vec<Segment>,
    /// The clusters of every segment. [`NearPairs::requery`] appends the runs of the items it asks again, and the
    /// runs they had before stay unused until the next [`NearPairs::rebuild`].
    clusters: Vec<u32>,
    /// How far (sheet units, per axis) an item's query reaches past its anchor box: the skin.
    skin: f64,
    /// The clusters found for one item, before they are grouped.
    found: Vec<u32>,
    /// The runs of the items, as [`NearPairs::requery`] builds them anew.
    spare_start: Vec<u32>,
    spare_segments: Vec<Segment>,
}

/// Per rounded query box, the run of segments found for it (stacked layers' corners share one).
type Asked = HashMap<[i64; 6], (u32, u32), BuildHasherDefault<GridHasher>>;

impl NearPairs {
    /// An empty list; `skin` in sheet units.
    pub(super) fn new(skin: f64) -> Self {
        Self { skin, ..Self::default() }
    }

    /// The skin (sheet units).
    pub(super) fn skin(&self) -> f64 {
        self.skin
    }

    /// Finds the pairs again for every item: the clusters of `bvh` whose boxes meet its anchor box (one per item,
    /// see [`super::project`]) grown by the skin, grouped by `cluster_group`.
    pub(super) fn rebuild(&mut self, anchors: impl Iterator<Item = Aabb>, bvh: &Bvh, cluster_group: &[u32]) {
        self.item_start.clear();
        self.segments.clear();
        self.clusters.clear();
        let mut asked = Asked::default();
        for anchor in anchors {
            self.item_start.push(self.segments.len() as u32);
            self.ask(anchor, bvh, cluster_group, &mut asked);
        }
        self.item_start.push(self.segments.len() as u32);
    }

    /// Finds the pairs again for the items `again` marks, at their `anchor` boxes (the others keep theirs); `bvh`
    /// has the same clusters as when the list was built.
    pub(super) fn requery(&mut self, again: &[bool], anchor: impl Fn(usize) -> Aabb, bvh: &Bvh, cluster_group: &[u32]) {
        let (mut item_start, mut segments) =
            (std::mem::take(&mut self.spare_start), std::mem::take(&mut self.spare_segments));
        std::mem::swap(&mut item_start, &mut self.item_start);
        std::mem::swap(&mut segments, &mut self.segments);
        self.item_start.clear();
        self.segments.clear();
        let mut asked = Asked::default();
        for (i, run) in item_start.windows(2).enumerate() {
            self.item_start.push(self.segments.len() as u32);
            if again[i] {
                self.ask(anchor(i), bvh, cluster_group, &mut asked);
            } else {
                self.segments.extend_from_slice(&segments[run[0] as usize..run[1] as usize]);
            }
        }
        self.item_start.push(self.segments.len() as u32);
        (self.spare_start, self.spare_segments) = (item_start, segments);
    }

    /// Appends the segments of one item whose anchor box is `anchor`, asking `bvh` unless an item before it asked
    /// the same rounded box.
    fn ask(&mut self, anchor: Aabb, bvh: &Bvh, cluster_group: &[u32], asked: &mut Asked) {
        let first = self.segments.len() as u32;
        let (key, query) = self.query_for(anchor);
        if let Some(&(start, end)) = key.as_ref().and_then(|k| asked.get(k)) {
            self.segments.extend_from_within(start as usize..end as usize);
            return;
        }
        let mut found = std::mem::take(&mut self.found);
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
        self.found = found;
        if let Some(k) = key {
            asked.insert(k, (first, self.segments.len() as u32));
        }
    }

    /// The BVH query of an item whose anchor box is `anchor`: the box grown by the skin, rounded out to the grid
    /// with its key (items whose keys agree may share one query), or as it is where it cannot be rounded.
    fn query_for(&self, anchor: Aabb) -> (Option<[i64; 6]>, Aabb) {
        let grow = DVec3::splat(self.skin);
        let exact = Aabb { min: anchor.min - grow, max: anchor.max + grow };
        match rounded_out(exact, CONTACT_QUERY_GRID * self.skin) {
            Some((key, rounded)) => (Some(key), rounded),
            None => (None, exact),
        }
    }

    /// Marks in `again` every item whose anchor box (`anchor`, grown by the skin) meets a cluster that `grown`
    /// marks and the item does not list. Only items whose anchor box meets `reach` (the marked clusters' box grown
    /// by the skin) are looked at, and items whose grown boxes round alike share one BVH query.
    pub(super) fn mark_missing(
        &self,
        again: &mut [bool],
        anchor: impl Fn(usize) -> Aabb,
        reach: &Aabb,
        bvh: &Bvh,
        grown: &[bool],
    ) {
        let mut asked: Asked = HashMap::default();
        let mut found: Vec<u32> = Vec::new();
        for (v, again) in again.iter_mut().enumerate() {
            let a = anchor(v);
            if *again || !a.meets(reach) {
                continue;
            }
            let (key, query) = self.query_for(a);
            let run = match key.as_ref().and_then(|k| asked.get(k)) {
                Some(&(start, end)) => start as usize..end as usize,
                None => {
                    let start = found.len();
                    bvh.query_clusters(&query, |c| {
                        if grown[c] {
                            found.push(c as u32);
                        }
                    });
                    if let Some(k) = key {
                        asked.insert(k, (start as u32, found.len() as u32));
                    }
                    start..found.len()
                }
            };
            *again = found[run].iter().any(|&c| !self.lists(v, c as usize));
        }
    }

    /// Whether item `v` lists cluster `c`.
    pub(super) fn lists(&self, v: usize, c: usize) -> bool {
        self.segments(v).iter().any(|s| self.clusters[s.entries()].contains(&(c as u32)))
    }

    /// How many cluster entries the list stores, the unused ones [`NearPairs::requery`] left included.
    pub(super) fn stored(&self) -> usize {
        self.clusters.len()
    }

    /// The segments of item `v` (a vertex, or an edge).
    pub(super) fn segments(&self, v: usize) -> &[Segment] {
        &self.segments[self.item_start[v] as usize..self.item_start[v + 1] as usize]
    }

    /// The cluster of an entry.
    pub(super) fn cluster(&self, entry: usize) -> usize {
        self.clusters[entry] as usize
    }

    /// Entries in all (for tests and benches: how many (item, cluster) pairs a step may test; items that share a
    /// query share its entries, counted for each).
    pub(super) fn len(&self) -> usize {
        self.segments.iter().map(|s| s.entries().len()).sum()
    }

    /// Segments in all (for benches: how many group tests a step makes at most).
    pub(super) fn segment_count(&self) -> usize {
        self.segments.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (no dependency for one test).
    fn numbers(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn shared_rounded_queries_list_every_cluster_an_exact_query_finds() {
        let mut next = numbers(0x9e37_79b9_7f4a_7c15);
        let boxes: Vec<Aabb> = (0..200)
            .map(|_| {
                let min = DVec3::new(next(), next(), 0.02 * next());
                Aabb { min, max: min + DVec3::new(0.05 * next(), 0.05 * next(), 0.001) }
            })
            .collect();
        let bvh = Bvh::build(&boxes, 0.0);
        let groups = vec![0u32; bvh.cluster_count()];
        // Items in stacks (the same place up to a hair) and alone.
        let mut positions: Vec<DVec3> = Vec::new();
        for _ in 0..60 {
            let p = DVec3::new(next(), next(), 0.02 * next());
            for k in 0..(1 + (next() * 4.0) as usize) {
                positions.push(p + DVec3::splat(1e-12 * k as f64));
            }
        }
        let skin = 0.01;
        let mut near = NearPairs::new(skin);
        let anchors = positions.iter().map(|&p| Aabb { min: p, max: p });
        near.rebuild(anchors, &bvh, &groups);
        for (v, &p) in positions.iter().enumerate() {
            let query = Aabb { min: p - DVec3::splat(skin), max: p + DVec3::splat(skin) };
            let mut exact = Vec::new();
            bvh.query_clusters(&query, |c| exact.push(c));
            let listed: Vec<usize> =
                near.segments(v).iter().flat_map(|s| s.entries()).map(|e| near.cluster(e)).collect();
            for c in exact {
                assert!(listed.contains(&c), "item {v} misses cluster {c}");
            }
        }
    }
}
