//! One arrangement of all folded edges: snapped points, segments carrying the crease-pattern edges that lie on
//! them, and cells carrying the faces that cover them (found by crossing segments from the outside, not by
//! point-in-polygon tests). Overlap is decided here once, with one tolerance.

use std::collections::HashMap;

use crate::geometry::tolerance::{FLAT_PARALLEL_EPS, FLAT_PARALLEL_SNAP};
use glam::DVec2;

use super::{AREA_FRACTION, FlatInput, LayerError, SNAP_FRACTION};

/// How many times the cut pieces are cut again (each round finds what the last one's snapping made cross).
const RESPLIT_ROUNDS: usize = 8;

/// A piece of folded edge between two arrangement points, with nothing crossing it.
#[derive(Clone, Debug)]
pub struct Segment {
    /// Its two points (indices into [`Arrangement::points`]), `ends[0] < ends[1]`.
    pub ends: [usize; 2],
    /// The crease-pattern edges lying along it, sorted.
    pub edges: Vec<usize>,
    /// The cells to its left and right, walking from `ends[0]` to `ends[1]`.
    pub cells: [usize; 2],
}

/// A region of the folded plane that no folded edge crosses.
#[derive(Clone, Debug)]
pub struct Cell {
    /// Its boundary points, counter-clockwise (clockwise for the outside).
    pub points: Vec<usize>,
    /// Signed area (negative for the unbounded outside).
    pub area: f64,
    /// The faces covering it, sorted.
    pub faces: Vec<usize>,
}

/// Above this many faces, tables over face pairs are hashed instead of dense (n² entries).
pub const DENSE_FACES: usize = 4096;

/// A u32 per face pair (f, g), dense up to [`DENSE_FACES`] faces, hashed beyond; `u32::MAX` when unset.
#[derive(Clone, Debug, Default)]
pub struct FaceTable {
    n: usize,
    dense: Vec<u32>,
    sparse: HashMap<u64, u32>,
}

impl FaceTable {
    pub fn new(n: usize) -> Self {
        let dense = if n <= DENSE_FACES { vec![u32::MAX; n * n] } else { Vec::new() };
        Self { n, dense, sparse: HashMap::new() }
    }

    #[inline]
    pub fn get(&self, f: usize, g: usize) -> u32 {
        if self.dense.is_empty() {
            self.sparse.get(&((f as u64) << 32 | g as u64)).copied().unwrap_or(u32::MAX)
        } else {
            self.dense[f * self.n + g]
        }
    }

    /// Row f (every g), when dense.
    #[inline]
    pub fn row(&self, f: usize) -> Option<&[u32]> {
        (!self.dense.is_empty()).then(|| &self.dense[f * self.n..(f + 1) * self.n])
    }

    #[inline]
    pub fn set(&mut self, f: usize, g: usize, value: u32) {
        if self.dense.is_empty() {
            self.sparse.insert((f as u64) << 32 | g as u64, value);
        } else {
            self.dense[f * self.n + g] = value;
        }
    }
}

/// Index of the overlapping pairs.
#[derive(Clone, Debug, Default)]
pub struct PairIndex {
    n: usize,
    index: FaceTable,
}

impl PairIndex {
    /// The index of pair {f, g} and whether (f, g) is reversed from its stored order (f > g).
    #[inline]
    pub fn get(&self, f: usize, g: usize) -> Option<(usize, bool)> {
        if f >= self.n || g >= self.n || f == g {
            return None;
        }
        let (a, b, rev) = if f < g { (f, g, false) } else { (g, f, true) };
        let i = self.index.get(a, b);
        (i != u32::MAX).then_some((i as usize, rev))
    }
}

/// The arrangement of a flat-folded state.
#[derive(Clone, Debug)]
pub struct Arrangement {
    /// The snapping distance (folded units): [`SNAP_FRACTION`] of the shortest folded edge.
    pub eps: f64,
    /// Below this a cell has no area (folded units squared).
    pub min_area: f64,
    pub points: Vec<DVec2>,
    pub segments: Vec<Segment>,
    pub cells: Vec<Cell>,
    /// Every pair f < g sharing a cell of positive area, sorted.
    pub pairs: Vec<(usize, usize)>,
    pub pair_index: PairIndex,
    /// The centroid of every face's folded polygon.
    pub centroids: Vec<DVec2>,
}

/// Points snapped to a grid of cell size eps, so that nearby points are found in O(1).
struct Snapper {
    eps: f64,
    grid: HashMap<(i64, i64), Vec<usize>>,
    points: Vec<DVec2>,
}

impl Snapper {
    fn key(&self, p: DVec2) -> (i64, i64) {
        ((p.x / self.eps).floor() as i64, (p.y / self.eps).floor() as i64)
    }

    fn find(&self, p: DVec2) -> Option<usize> {
        let (kx, ky) = self.key(p);
        let mut best: Option<(f64, usize)> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &i in self.grid.get(&(kx.saturating_add(dx), ky.saturating_add(dy))).into_iter().flatten() {
                    let d = self.points[i].distance(p);
                    if d < self.eps && best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, i));
                    }
                }
            }
        }
        best.map(|(_, i)| i)
    }

    fn add(&mut self, p: DVec2) -> usize {
        if let Some(i) = self.find(p) {
            return i;
        }
        let i = self.points.len();
        self.points.push(p);
        let k = self.key(p);
        self.grid.entry(k).or_default().push(i);
        i
    }
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

impl Arrangement {
    /// Builds the arrangement; refuses faces whose sides are not edges naming them, and zero-length edges.
    pub fn build(input: &FlatInput) -> Result<Self, LayerError> {
        check_face_edges(input)?;
        let min_len = input
            .edges
            .iter()
            .map(|e| input.vertices[e.ends[0]].distance(input.vertices[e.ends[1]]))
            .fold(f64::INFINITY, f64::min);
        if input.edges.is_empty() || !min_len.is_finite() {
            return Err(LayerError::new(vec![], "the flat state has no edges"));
        }
        if min_len <= f64::EPSILON * bounding_size(input) {
            let e = input
                .edges
                .iter()
                .position(|e| input.vertices[e.ends[0]].distance(input.vertices[e.ends[1]]) == min_len)
                .unwrap_or(0);
            let faces = input.edges[e].faces.iter().flatten().copied().collect();
            return Err(LayerError::new(faces, format!("edge {e} has no length when folded")));
        }
        let eps = min_len * SNAP_FRACTION;
        let min_area = min_len * min_len * AREA_FRACTION;
        let mut snapper = Snapper { eps, grid: HashMap::new(), points: Vec::new() };

        // Long segments: one per distinct pair of snapped points, with the CP edges on it.
        let mut long: Vec<([usize; 2], Vec<usize>)> = Vec::new();
        let mut long_index: HashMap<[usize; 2], usize> = HashMap::new();
        for (e, edge) in input.edges.iter().enumerate() {
            let a = snapper.add(input.vertices[edge.ends[0]]);
            let b = snapper.add(input.vertices[edge.ends[1]]);
            if a == b {
                return Err(LayerError::new(
                    edge.faces.iter().flatten().copied().collect(),
                    format!("edge {e} folds to a point"),
                ));
            }
            let key = [a.min(b), a.max(b)];
            let i = *long_index.entry(key).or_insert_with(|| {
                long.push((key, Vec::new()));
                long.len() - 1
            });
            long[i].1.push(e);
        }
        // Cutting moves a segment by up to the snapping distance, which can make it cross or touch another it
        // missed before (near-parallel creases): cut the pieces again until nothing more is found.
        let mut segments = sub_segments(&long, split_points(&mut snapper, &long));
        for _ in 0..RESPLIT_ROUNDS {
            let pieces: Vec<([usize; 2], Vec<usize>)> = segments.iter().map(|s| (s.ends, s.edges.clone())).collect();
            let splits = split_points(&mut snapper, &pieces);
            if splits.iter().all(Vec::is_empty) {
                break;
            }
            segments = sub_segments(&pieces, splits);
        }
        let points = snapper.points;
        let (cells, segments) = trace_cells(&points, segments)?;
        let cells = cover_cells(input, cells, &segments)?;
        let (pairs, pair_index) = overlap_pairs(input.faces.len(), &cells, min_area);
        let centroids =
            input.faces.iter().map(|f| f.iter().map(|&v| input.vertices[v]).sum::<DVec2>() / f.len() as f64).collect();
        Ok(Self { eps, min_area, points, segments, cells, pairs, pair_index, centroids })
    }

    /// The side of face f's centroid relative to segment s walked from `ends[0]` to `ends[1]`: +1 left, -1 right.
    pub fn side(&self, s: usize, f: usize) -> i8 {
        let [a, b] = self.segments[s].ends;
        let (p, q) = (self.points[a], self.points[b]);
        if cross(q - p, self.centroids[f] - p) > 0.0 { 1 } else { -1 }
    }

    /// Whether cell c has positive area (its faces overlap).
    pub fn has_area(&self, c: usize) -> bool {
        self.cells[c].area > self.min_area
    }
}

fn bounding_size(input: &FlatInput) -> f64 {
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for p in &input.vertices {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    (hi - lo).max_element().max(1.0)
}

/// Every side of every face must be an edge of `input.edges` naming that face.
fn check_face_edges(input: &FlatInput) -> Result<(), LayerError> {
    let mut by_ends: HashMap<(usize, usize), Vec<usize>> = HashMap::with_capacity(input.edges.len());
    for (e, edge) in input.edges.iter().enumerate() {
        let [a, b] = edge.ends;
        by_ends.entry((a.min(b), a.max(b))).or_default().push(e);
    }
    for (f, face) in input.faces.iter().enumerate() {
        for (i, &a) in face.iter().enumerate() {
            let b = face[(i + 1) % face.len()];
            let named = by_ends
                .get(&(a.min(b), a.max(b)))
                .is_some_and(|list| list.iter().any(|&e| input.edges[e].faces.contains(&Some(f))));
            if !named {
                return Err(LayerError::new(vec![f], format!("side {a}-{b} of face {f} is not an edge naming it")));
            }
        }
    }
    Ok(())
}

/// Where each long segment is cut: points of other segments lying on it and proper crossings, as
/// (parameter along it, point) lists.
fn split_points(snapper: &mut Snapper, long: &[([usize; 2], Vec<usize>)]) -> Vec<Vec<(f64, usize)>> {
    let eps = snapper.eps;
    let mut splits: Vec<Vec<(f64, usize)>> = vec![Vec::new(); long.len()];
    // Bounding boxes sorted by their left side: a sweep over x keeps the pair tests near-linear.
    let boxes: Vec<(DVec2, DVec2)> = long
        .iter()
        .map(|([a, b], _)| {
            let (p, q) = (snapper.points[*a], snapper.points[*b]);
            (p.min(q) - DVec2::splat(eps), p.max(q) + DVec2::splat(eps))
        })
        .collect();
    let mut order: Vec<usize> = (0..long.len()).collect();
    order.sort_by(|&i, &j| boxes[i].0.x.total_cmp(&boxes[j].0.x));
    let mut crossings: Vec<(usize, usize, DVec2, f64, f64)> = Vec::new();
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if boxes[j].0.x > boxes[i].1.x {
                break;
            }
            if boxes[j].0.y > boxes[i].1.y || boxes[j].1.y < boxes[i].0.y {
                continue;
            }
            let [a, b] = long[i].0;
            let [c, d] = long[j].0;
            let touched = on_segment(&snapper.points, eps, [a, b], c, &mut splits[i])
                | on_segment(&snapper.points, eps, [a, b], d, &mut splits[i])
                | on_segment(&snapper.points, eps, [c, d], a, &mut splits[j])
                | on_segment(&snapper.points, eps, [c, d], b, &mut splits[j]);
            if touched || a == c || a == d || b == c || b == d {
                continue;
            }
            if let Some((x, t, u)) = crossing(&snapper.points, eps, [a, b], [c, d]) {
                crossings.push((i, j, x, t, u));
            }
        }
    }
    for (i, j, x, t, u) in crossings {
        let p = snapper.add(x);
        splits[i].push((t, p));
        splits[j].push((u, p));
    }
    splits
}

/// Records point p as a cut of segment [a, b] when it lies on its interior (farther than eps from both ends).
fn on_segment(points: &[DVec2], eps: f64, [a, b]: [usize; 2], p: usize, out: &mut Vec<(f64, usize)>) -> bool {
    if p == a || p == b {
        return false;
    }
    let (pa, pb, pp) = (points[a], points[b], points[p]);
    let d = pb - pa;
    let len = d.length();
    let along = (pp - pa).dot(d) / len;
    if along <= eps || along >= len - eps || cross(d, pp - pa).abs() / len >= eps {
        return false;
    }
    out.push((along / len, p));
    true
}

/// The proper crossing of two segments, away from their ends, with its parameters along each.
fn crossing(points: &[DVec2], eps: f64, [a, b]: [usize; 2], [c, d]: [usize; 2]) -> Option<(DVec2, f64, f64)> {
    let (p, r) = (points[a], points[b] - points[a]);
    let (q, s) = (points[c], points[d] - points[c]);
    let denom = cross(r, s);
    let (lr, ls) = (r.length(), s.length());
    if denom.abs() <= eps * eps * FLAT_PARALLEL_SNAP || denom.abs() < FLAT_PARALLEL_EPS * lr * ls {
        return None;
    }
    let t = cross(q - p, s) / denom;
    let u = cross(q - p, r) / denom;
    // A crossing within eps of an end is kept too: the caller only gets here when neither segment's ends were
    // found on the other, which happens when the crossing lies near an end of each (two ends a little more than
    // eps apart). Snapped, the crossing joins the other segment to that end.
    if !(0.0..=1.0).contains(&t) || !(0.0..=1.0).contains(&u) {
        return None;
    }
    Some((p + r * t, t, u))
}

/// Cuts the long segments at their split points and merges the coincident pieces.
fn sub_segments(long: &[([usize; 2], Vec<usize>)], mut splits: Vec<Vec<(f64, usize)>>) -> Vec<Segment> {
    let mut index: HashMap<[usize; 2], usize> = HashMap::new();
    let mut segments: Vec<Segment> = Vec::new();
    for (i, ([a, b], edges)) in long.iter().enumerate() {
        let cuts = &mut splits[i];
        cuts.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut chain = vec![*a];
        for &(_, p) in cuts.iter() {
            if chain.last() != Some(&p) && p != *b {
                chain.push(p);
            }
        }
        chain.push(*b);
        for w in chain.windows(2) {
            if w[0] == w[1] {
                continue;
            }
            let key = [w[0].min(w[1]), w[0].max(w[1])];
            let s = *index.entry(key).or_insert_with(|| {
                segments.push(Segment { ends: key, edges: Vec::new(), cells: [usize::MAX; 2] });
                segments.len() - 1
            });
            segments[s].edges.extend_from_slice(edges);
        }
    }
    for s in &mut segments {
        s.edges.sort_unstable();
        s.edges.dedup();
    }
    segments
}

/// Walks the planar graph of the segments: every face of it is a cell (the one of negative area is outside).
fn trace_cells(points: &[DVec2], mut segments: Vec<Segment>) -> Result<(Vec<Cell>, Vec<Segment>), LayerError> {
    // Half-edge h = 2s walks ends[0] -> ends[1], 2s + 1 back.
    let head = |h: usize, segs: &[Segment]| segs[h / 2].ends[1 - h % 2];
    let tail = |h: usize, segs: &[Segment]| segs[h / 2].ends[h % 2];
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); points.len()];
    for h in 0..segments.len() * 2 {
        out[tail(h, &segments)].push(h);
    }
    let mut position = vec![0usize; segments.len() * 2];
    for list in out.iter_mut() {
        if let Some(&h0) = list.first() {
            let from = points[tail(h0, &segments)];
            list.sort_by(|&x, &y| {
                let dx = points[head(x, &segments)] - from;
                let dy = points[head(y, &segments)] - from;
                dx.y.atan2(dx.x).total_cmp(&dy.y.atan2(dy.x))
            });
        }
        for (k, &h) in list.iter().enumerate() {
            position[h] = k;
        }
    }
    let mut cell_of = vec![usize::MAX; segments.len() * 2];
    let mut cells: Vec<Cell> = Vec::new();
    for start in 0..segments.len() * 2 {
        if cell_of[start] != usize::MAX {
            continue;
        }
        let c = cells.len();
        let mut boundary = Vec::new();
        let mut area = 0.0;
        let mut h = start;
        loop {
            cell_of[h] = c;
            let (t, v) = (tail(h, &segments), head(h, &segments));
            boundary.push(t);
            area += cross(points[t], points[v]) * 0.5;
            // Next: at v, the outgoing half-edge just clockwise of the way back.
            let list = &out[v];
            let back = h ^ 1;
            let k = position[back];
            h = list[(k + list.len() - 1) % list.len()];
            if h == start {
                break;
            }
            if boundary.len() > segments.len() * 2 {
                return Err(LayerError::new(vec![], "the folded edges do not form a planar graph"));
            }
        }
        cells.push(Cell { points: boundary, area, faces: Vec::new() });
    }
    for (s, seg) in segments.iter_mut().enumerate() {
        seg.cells = [cell_of[2 * s], cell_of[2 * s + 1]];
    }
    Ok((cells, segments))
}

/// The faces covering each cell: the outside is covered by none, and crossing a segment toggles the faces of the
/// crease-pattern edges on it (a convex face lies on one side of each of its edges).
fn cover_cells(input: &FlatInput, mut cells: Vec<Cell>, segments: &[Segment]) -> Result<Vec<Cell>, LayerError> {
    let outside: Vec<usize> = (0..cells.len()).filter(|&c| cells[c].area < 0.0).collect();
    if outside.len() != 1 {
        return Err(LayerError::new(
            vec![],
            format!("the folded paper falls apart into {} separate pieces", outside.len()),
        ));
    }
    let mut cell_segments: Vec<Vec<usize>> = vec![Vec::new(); cells.len()];
    for (s, seg) in segments.iter().enumerate() {
        if seg.cells[0] != seg.cells[1] {
            cell_segments[seg.cells[0]].push(s);
            cell_segments[seg.cells[1]].push(s);
        }
    }
    let mut seen = vec![false; cells.len()];
    let mut queue = vec![outside[0]];
    seen[outside[0]] = true;
    let mut toggle: Vec<usize> = Vec::new();
    while let Some(c) = queue.pop() {
        for &s in &cell_segments[c] {
            let seg = &segments[s];
            let d = if seg.cells[0] == c { seg.cells[1] } else { seg.cells[0] };
            if seen[d] {
                continue;
            }
            seen[d] = true;
            toggle.clear();
            toggle.extend(seg.edges.iter().flat_map(|&e| input.edges[e].faces.iter().flatten().copied()));
            toggle.sort_unstable();
            let faces = symmetric_difference(&cells[c].faces, &toggle);
            cells[d].faces = faces;
            queue.push(d);
        }
    }
    Ok(cells)
}

/// `set` (sorted, distinct) with each member of `toggle` (sorted, repeats cancel in pairs) flipped.
fn symmetric_difference(set: &[usize], toggle: &[usize]) -> Vec<usize> {
    let mut odd: Vec<usize> = Vec::with_capacity(toggle.len());
    let mut i = 0;
    while i < toggle.len() {
        let mut j = i;
        while j < toggle.len() && toggle[j] == toggle[i] {
            j += 1;
        }
        if (j - i) % 2 == 1 {
            odd.push(toggle[i]);
        }
        i = j;
    }
    let mut out = Vec::with_capacity(set.len() + odd.len());
    let (mut a, mut b) = (0, 0);
    while a < set.len() || b < odd.len() {
        if b == odd.len() || (a < set.len() && set[a] < odd[b]) {
            out.push(set[a]);
            a += 1;
        } else if a == set.len() || odd[b] < set[a] {
            out.push(odd[b]);
            b += 1;
        } else {
            a += 1;
            b += 1;
        }
    }
    out
}

/// Every pair sharing a cell of positive area, sorted, and its dense index.
fn overlap_pairs(n: usize, cells: &[Cell], min_area: f64) -> (Vec<(usize, usize)>, PairIndex) {
    let mut index = FaceTable::new(n);
    let mut found: Vec<(usize, usize)> = Vec::new();
    for cell in cells.iter().filter(|c| c.area > min_area) {
        for (k, &f) in cell.faces.iter().enumerate() {
            for &g in &cell.faces[k + 1..] {
                if index.get(f, g) == u32::MAX {
                    index.set(f, g, 0);
                    found.push((f, g));
                }
            }
        }
    }
    found.sort_unstable();
    for (i, &(f, g)) in found.iter().enumerate() {
        index.set(f, g, i as u32);
    }
    (found, PairIndex { n, index })
}
