//! A bounding-volume hierarchy over the faces' axis-aligned boxes (world space), built again (or refitted) whenever
//! the near pairs are found again.
//!
//! Faces whose boxes agree to a grid (the layers of a stack lie over one another: a 16-layer stack has sixteen
//! faces in every cell) share one *cluster* and one box, the union of theirs: the tree is built over clusters, so a
//! query walks a tree as small as one layer's and hands out a cell's faces together. A query visits every face of a
//! cluster whose box meets it (a superset of the faces whose own boxes do, which callers test anyway).

use glam::DVec3;

/// Faces per leaf.
const LEAF_FACES: usize = 4;

/// An axis-aligned box in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb { min: DVec3::MAX, max: DVec3::MIN };

    /// The box around some points, grown by `margin` on every side.
    pub fn around(points: impl Iterator<Item = DVec3>, margin: f64) -> Self {
        let b = points.fold(Self::EMPTY, |b, p| Aabb { min: b.min.min(p), max: b.max.max(p) });
        Aabb { min: b.min - DVec3::splat(margin), max: b.max + DVec3::splat(margin) }
    }

    pub fn union(self, o: Self) -> Self {
        Aabb { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    pub fn meets(&self, o: &Self) -> bool {
        self.min.cmple(o.max).all() && o.min.cmple(self.max).all()
    }
}

/// A node: a box and either two children or a run of faces.
#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// For a leaf, the first index into `order`; for an inner node, the second child (the first follows it).
    first: u32,
    /// Faces in a leaf; 0 for an inner node.
    count: u32,
}

/// The hierarchy. Children come after their parent in `nodes`, so a reverse sweep refits bottom-up.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Clusters, in leaf order (a leaf is a run of them).
    order: Vec<u32>,
    /// Per cluster: its box, and the start of its run in `faces`; one start more than there are clusters.
    cluster_boxes: Vec<Aabb>,
    cluster_start: Vec<u32>,
    faces: Vec<u32>,
    /// Per face: its cluster.
    face_cluster: Vec<u32>,
}

impl Bvh {
    /// Builds over `boxes` (one per face) by median splits along the widest spread of their centres, with faces whose
    /// boxes agree to `grid` (a length; 0 puts every face in a cluster of its own) clustered.
    pub fn build(boxes: &[Aabb], grid: f64) -> Self {
        let key = |f: u32| {
            let b = boxes[f as usize];
            let q = |x: f64| if grid > 0.0 { (x / grid).round() as i64 } else { i64::from(f) };
            [q(b.min.x), q(b.min.y), q(b.min.z), q(b.max.x), q(b.max.y), q(b.max.z)]
        };
        let mut faces: Vec<u32> = (0..boxes.len() as u32).collect();
        faces.sort_by_cached_key(|&f| (key(f), f));
        let mut cluster_start = Vec::new();
        for (k, &f) in faces.iter().enumerate() {
            if k == 0 || key(faces[k - 1]) != key(f) {
                cluster_start.push(k as u32);
            }
        }
        cluster_start.push(faces.len() as u32);
        let clusters = cluster_start.len() - 1;
        let mut face_cluster = vec![0u32; boxes.len()];
        for (c, run) in cluster_start.windows(2).enumerate() {
            faces[run[0] as usize..run[1] as usize].iter().for_each(|&f| face_cluster[f as usize] = c as u32);
        }
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * clusters / LEAF_FACES + 1),
            order: (0..clusters as u32).collect(),
            cluster_boxes: Vec::with_capacity(clusters),
            cluster_start,
            faces,
            face_cluster,
        };
        bvh.fit_clusters(boxes);
        if clusters > 0 {
            let cluster_boxes = std::mem::take(&mut bvh.cluster_boxes);
            bvh.split(&cluster_boxes, 0, clusters);
            bvh.cluster_boxes = cluster_boxes;
        }
        bvh
    }

    /// Every cluster's box from its faces' `boxes`.
    fn fit_clusters(&mut self, boxes: &[Aabb]) {
        self.cluster_boxes.clear();
        for run in self.cluster_start.windows(2) {
            let faces = &self.faces[run[0] as usize..run[1] as usize];
            self.cluster_boxes.push(faces.iter().fold(Aabb::EMPTY, |b, &f| b.union(boxes[f as usize])));
        }
    }

    fn split(&mut self, boxes: &[Aabb], lo: usize, hi: usize) -> usize {
        let id = self.nodes.len();
        let bounds = self.order[lo..hi].iter().fold(Aabb::EMPTY, |b, &f| b.union(boxes[f as usize]));
        self.nodes.push(Node { bounds, first: lo as u32, count: (hi - lo) as u32 });
        if hi - lo <= LEAF_FACES {
            return id;
        }
        let centre = |f: u32| (boxes[f as usize].min + boxes[f as usize].max) * 0.5;
        let spread =
            self.order[lo..hi].iter().fold(Aabb::EMPTY, |b, &f| b.union(Aabb { min: centre(f), max: centre(f) }));
        let extent = spread.max - spread.min;
        let axis = if extent.x >= extent.y && extent.x >= extent.z {
            0
        } else if extent.y >= extent.z {
            1
        } else {
            2
        };
        let mid = (lo + hi) / 2;
        self.order[lo..hi].select_nth_unstable_by(mid - lo, |&a, &b| centre(a)[axis].total_cmp(&centre(b)[axis]));
        self.split(boxes, lo, mid);
        let second = self.split(boxes, mid, hi);
        self.nodes[id].first = second as u32;
        self.nodes[id].count = 0;
        id
    }

    /// Refits every box to new face boxes (same faces, same clusters, same tree).
    pub fn refit(&mut self, boxes: &[Aabb]) {
        self.fit_clusters(boxes);
        for i in (0..self.nodes.len()).rev() {
            let n = self.nodes[i];
            self.nodes[i].bounds = if n.count > 0 {
                let run = &self.order[n.first as usize..(n.first + n.count) as usize];
                run.iter().fold(Aabb::EMPTY, |b, &c| b.union(self.cluster_boxes[c as usize]))
            } else {
                self.nodes[i + 1].bounds.union(self.nodes[n.first as usize].bounds)
            };
        }
    }

    /// Calls `visit` with every face of every cluster whose box meets `query`.
    pub fn query(&self, query: &Aabb, mut visit: impl FnMut(usize)) {
        self.query_clusters(query, |c| self.faces[self.cluster_faces(c)].iter().for_each(|&f| visit(f as usize)));
    }

    /// The cluster of face `f`.
    pub fn cluster_of(&self, f: usize) -> usize {
        self.face_cluster[f] as usize
    }

    /// The box of cluster `c` (the union of its faces' boxes as last built or refitted).
    pub fn cluster_box(&self, c: usize) -> Aabb {
        self.cluster_boxes[c]
    }

    /// How many clusters there are.
    pub fn cluster_count(&self) -> usize {
        self.cluster_boxes.len()
    }

    /// Where cluster `c`'s faces lie in [`Bvh::cluster_face`]'s numbering.
    pub fn cluster_faces(&self, c: usize) -> std::ops::Range<usize> {
        self.cluster_start[c] as usize..self.cluster_start[c + 1] as usize
    }

    /// The `k`th face of all clusters' runs (see [`Bvh::cluster_faces`]).
    pub fn cluster_face(&self, k: usize) -> usize {
        self.faces[k] as usize
    }

    /// Calls `visit` with every cluster whose box meets `query`.
    pub fn query_clusters(&self, query: &Aabb, mut visit: impl FnMut(usize)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let id = stack[top];
            let n = self.nodes[id as usize];
            if !n.bounds.meets(query) {
                continue;
            }
            if n.count > 0 {
                for &c in &self.order[n.first as usize..(n.first + n.count) as usize] {
                    if self.cluster_boxes[c as usize].meets(query) {
                        visit(c as usize);
                    }
                }
            } else if top + 2 <= stack.len() {
                // Median splits keep the depth near log2(clusters / LEAF_FACES): 64 entries never run out.
                stack[top] = id + 1;
                stack[top + 1] = n.first;
                top += 2;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn query_finds_exactly_the_boxes_that_meet() {
        let boxes: Vec<Aabb> = (0..50)
            .map(|i| {
                let p = DVec3::new(i as f64, (i % 7) as f64, 0.0);
                Aabb { min: p, max: p + DVec3::splat(0.5) }
            })
            .collect();
        let q = Aabb { min: DVec3::new(10.2, -1.0, -1.0), max: DVec3::new(13.1, 10.0, 1.0) };
        let expected: Vec<usize> = (0..50).filter(|&i| boxes[i].meets(&q)).collect();
        // Stacked twice over (faces 50.. lie on 0..): clustered, a query hands out both copies of each box.
        let stacked: Vec<Aabb> = boxes.iter().chain(&boxes).copied().collect();
        for (boxes, grid) in [(&boxes, 0.0), (&stacked, 1e-9)] {
            let mut bvh = Bvh::build(boxes, grid);
            bvh.refit(boxes);
            let mut found = Vec::new();
            bvh.query(&q, |f| found.push(f % 50));
            found.sort_unstable();
            let twice: Vec<usize> = expected.iter().flat_map(|&f| vec![f; boxes.len() / 50]).collect();
            assert_eq!(found, twice);
        }
    }
}
