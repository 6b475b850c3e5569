//! The planar arrangement of crease-pattern segments: split at crossings and T-junctions, weld vertices, drop
//! duplicates, prune dangling ends, then faces by half-edge traversal, split into convex pieces for the mesh.

use std::collections::HashMap;

use glam::DVec2;

use super::convex::convex_pieces_within;
use super::crossing::proper_crossing;
use super::lines::{cross2, segment_distance};
use super::polygon::{bounds, signed_area};
use super::tolerance::{CONVEX_EPS, IMPORT_WELD_EPS, STRAIGHT_TURN_EPS};
use crate::limits::{self, MAX_ARRANGEMENT_PIECES, TooLarge};

/// What a segment is, as far as the arrangement cares: the outline's own kind, and which of two coincident
/// pieces stays. The mesh's `Assignment` is one; the arrangement carries the kind through untouched.
pub trait LineKind: Copy + PartialEq + std::fmt::Debug {
    /// The kind of the outline's segments (and of border lines).
    const BORDER: Self;
    /// Of two coincident pieces, the one of lower rank stays.
    fn rank(self) -> u8;
}

/// A segment of the input, with the index of what it came from (a file's line, a FOLD edge, a `creases` entry).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment<K> {
    pub a: DVec2,
    pub b: DVec2,
    pub assignment: K,
    pub source: usize,
}

/// An edge of the arrangement between two of its points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraphEdge<K> {
    pub ends: [usize; 2],
    pub assignment: K,
    pub source: usize,
}

/// Points and edges that meet only at their ends (no crossing, no T-junction, no duplicate).
#[derive(Clone, Debug, PartialEq)]
pub struct Graph<K> {
    pub points: Vec<DVec2>,
    pub edges: Vec<GraphEdge<K>>,
}

/// What the arrangement left out, for the notes of an import.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dropped {
    /// Segments shorter than the weld distance.
    pub zero_length: usize,
    /// Pieces that lay on another piece (the border, or a stronger assignment, wins).
    pub duplicates: usize,
    /// Pieces outside the sheet's outline.
    pub outside: usize,
    /// Pieces that ended inside a face (trees hanging off the rest, or lying loose).
    pub dangling: usize,
    /// Closed loops of creases that touch neither the border nor any crease joined to it.
    pub islands: usize,
}

/// Why segments make no sheet. `source` names the input segment at fault.
#[derive(Clone, Debug, PartialEq)]
pub enum ArrangeError {
    /// A closed loop inside a face joined to the rest by one line: the face would have a hole.
    FaceWithHole { source: usize },
    /// The border lines close no region.
    OpenBorder { source: Option<usize> },
    /// Lines meet so nearly at one point, or so nearly along one line, that a face comes out without area.
    Degenerate { source: Option<usize> },
    /// The lines cross so often that the pieces would pass [`MAX_ARRANGEMENT_PIECES`].
    TooLarge(TooLarge),
}

/// The sheet as the mesh needs it: points, border / crease / facet edges, convex counter-clockwise faces.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarSheet<K> {
    pub points: Vec<DVec2>,
    /// Ends, and the crease's planned assignment (`None` for border and facet edges), and whether it is a facet.
    pub edges: Vec<SheetEdge<K>>,
    pub faces: Vec<Vec<usize>>,
    pub dropped: Dropped,
}

impl<K> Default for PlanarSheet<K> {
    fn default() -> Self {
        Self { points: Vec::new(), edges: Vec::new(), faces: Vec::new(), dropped: Dropped::default() }
    }
}

/// One edge of a [`PlanarSheet`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SheetEdge<K> {
    pub ends: [usize; 2],
    pub kind: SheetEdgeKind<K>,
}

/// What a [`SheetEdge`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SheetEdgeKind<K> {
    Border,
    /// A crease with its planned assignment (M, V, F or U).
    Crease(K),
    /// A split of a non-convex face; never folds.
    Facet,
}

/// The sheet bounded by `outline` (counter-clockwise, sheet units) with `creases` on it: creases are split where
/// they cross, pieces outside the outline, dangling or loose are dropped (and counted), faces are found and split
/// into convex pieces.
pub fn build_sheet<K: LineKind>(
    outline: &[DVec2],
    creases: &[Segment<K>],
    weld: f64,
) -> Result<PlanarSheet<K>, ArrangeError> {
    let n = outline.len();
    let mut segments: Vec<Segment<K>> = (0..n)
        .map(|i| Segment { a: outline[i], b: outline[(i + 1) % n], assignment: K::BORDER, source: usize::MAX })
        .collect();
    segments.extend_from_slice(creases);
    let (mut graph, mut dropped) = arrange(&segments, weld)?;
    dropped.outside = graph.retain_edges(|g, e| inside_or_on(outline, g.midpoint(e), weld));
    dropped.dangling = graph.prune_dangling().0;
    dropped.islands = graph.drop_islands();
    let (cycles, outside): (Vec<Cycle>, Vec<Cycle>) = graph
        .face_cycles()
        .into_iter()
        .filter(|c| signed_area(&graph.corners(&c.vertices)) > 0.0)
        .partition(|c| !lies_outside(&graph, outline, c, weld));
    // A sliver between the border and a crease piece just outside it (within the weld distance, so kept): the
    // face goes, and the pieces only it used.
    let used: Option<std::collections::HashSet<usize>> =
        (!outside.is_empty()).then(|| cycles.iter().flat_map(|c| c.edges.iter().copied()).collect());
    if let Some(used) = &used {
        dropped.outside += graph.edges.len() - used.len();
    }
    let mut sheet = PlanarSheet { dropped, ..PlanarSheet::default() };
    let mut faces = Vec::new();
    for cycle in cycles {
        if let Some(e) = cycle.repeated_edge() {
            return Err(ArrangeError::FaceWithHole { source: graph.edges[e].source });
        }
        // A walk that passes a vertex twice is pinched there: counter-clockwise lobes are faces of their own,
        // a clockwise one is a hole hanging from that vertex.
        for lobe in cycle.lobes() {
            if signed_area(&graph.corners(&lobe.vertices)) <= 0.0 {
                return Err(ArrangeError::FaceWithHole { source: graph.edges[lobe.edges[0]].source });
            }
            faces.push(lobe.vertices);
        }
    }
    if faces.is_empty() {
        return Err(ArrangeError::OpenBorder { source: None });
    }
    sheet.points = graph.points.clone();
    sheet.edges = graph
        .edges
        .iter()
        .enumerate()
        .filter(|(i, _)| used.as_ref().is_none_or(|u| u.contains(i)))
        .map(|(_, e)| SheetEdge {
            ends: e.ends,
            kind: if e.assignment == K::BORDER { SheetEdgeKind::Border } else { SheetEdgeKind::Crease(e.assignment) },
        })
        .collect();
    for face in faces {
        let pieces = convex_split(&sheet.points, &face, weld);
        for piece in &pieces {
            for k in 0..piece.len() {
                let (a, b) = (piece[k], piece[(k + 1) % piece.len()]);
                if !is_side(&face, a, b) && !sheet.edges.iter().any(|e| same_ends(e.ends, a, b)) {
                    sheet.edges.push(SheetEdge { ends: [a, b], kind: SheetEdgeKind::Facet });
                }
            }
        }
        if let Some(bad) = pieces.iter().find(|p| !is_convex_face(&sheet.points, p, weld / IMPORT_WELD_EPS)) {
            let source = graph.edges.iter().find(|e| bad.contains(&e.ends[0]) && bad.contains(&e.ends[1]));
            return Err(ArrangeError::Degenerate { source: source.map(|e| e.source) });
        }
        sheet.faces.extend(pieces);
    }
    sheet.compact();
    Ok(sheet)
}

/// Whether a face (a counter-clockwise cycle: its inside on the left of each edge) lies outside the outline: it
/// walks a piece of the outline's border against the outline's own direction, so the border has it on its
/// outer side. Exact for a face of any width (no point is tested against the outline).
fn lies_outside<K: LineKind>(graph: &Graph<K>, outline: &[DVec2], cycle: &Cycle, weld: f64) -> bool {
    let n = cycle.vertices.len();
    (0..n).any(|k| {
        let edge = &graph.edges[cycle.edges[k]];
        if edge.assignment != K::BORDER {
            return false;
        }
        let (u, v) = (graph.points[cycle.vertices[k]], graph.points[cycle.vertices[(k + 1) % n]]);
        // The outline side it lies along (a border line inside the sheet, a slit, lies along none).
        let side = (0..outline.len())
            .map(|i| (outline[i], outline[(i + 1) % outline.len()]))
            .find(|&(a, b)| segment_distance(u, a, b) <= weld && segment_distance(v, a, b) <= weld);
        side.is_some_and(|(a, b)| (v - u).dot(b - a) < 0.0)
    })
}

/// Whether a face is convex and counter-clockwise as the mesh's validation wants it, on a sheet of `size`.
fn is_convex_face(points: &[DVec2], face: &[usize], size: f64) -> bool {
    let n = face.len();
    let pts: Vec<DVec2> = face.iter().map(|&v| points[v]).collect();
    n >= 3
        && signed_area(&pts) > 0.0
        && (0..n).all(|i| {
            let (a, b, c) = (pts[i], pts[(i + 1) % n], pts[(i + 2) % n]);
            cross2(b - a, c - b) >= -CONVEX_EPS * size * size
        })
}

/// The outer boundary of the region that border segments enclose, counter-clockwise, or why there is none.
pub fn border_outline<K: LineKind>(borders: &[Segment<K>], weld: f64) -> Result<Vec<DVec2>, ArrangeError> {
    let (mut graph, _) = arrange(borders, weld)?;
    let (_, first_dangling) = graph.prune_dangling();
    let cycles = graph.face_cycles();
    let outer = cycles
        .iter()
        .map(|c| (c, signed_area(&graph.corners(&c.vertices))))
        .filter(|(_, area)| *area < 0.0)
        .min_by(|x, y| x.1.total_cmp(&y.1));
    let Some((cycle, _)) = outer else {
        return Err(ArrangeError::OpenBorder { source: first_dangling.or(borders.first().map(|s| s.source)) });
    };
    // Regions joined at a point or by a line: the largest is the sheet (the rest is off its outline).
    let largest = cycle
        .clone()
        .lobes()
        .into_iter()
        .map(|lobe| graph.corners(&lobe.vertices))
        .min_by(|a, b| signed_area(a).total_cmp(&signed_area(b)));
    let mut ring = largest.unwrap_or_default();
    ring.reverse();
    Ok(ring)
}

/// Splits every segment where others cross or touch it, welds points closer than `weld`, and keeps one edge of
/// each set of coincident pieces (border first, then M/V, U, F). Zero-length pieces and duplicates are counted.
/// More than [`MAX_ARRANGEMENT_PIECES`] pieces is refused as soon as the count passes it.
pub fn arrange<K: LineKind>(segments: &[Segment<K>], weld: f64) -> Result<(Graph<K>, Dropped), ArrangeError> {
    let mut dropped = Dropped::default();
    let segs: Vec<Segment<K>> = segments
        .iter()
        .copied()
        .filter(|s| {
            let keep = s.a.distance(s.b) > weld;
            dropped.zero_length += usize::from(!keep);
            keep
        })
        .collect();
    let grid = SegmentGrid::new(&segs, weld);
    let mut welder = Welder::new(weld);
    let mut pieces: Vec<GraphEdge<K>> = Vec::new();
    let mut stamp = vec![usize::MAX; segs.len()];
    for (i, s) in segs.iter().enumerate() {
        let d = s.b - s.a;
        let len2 = d.length_squared();
        let mut cuts: Vec<(f64, DVec2)> = vec![(0.0, s.a), (1.0, s.b)];
        for j in grid.near(i, &segs, &mut stamp) {
            let o = segs[j];
            for p in [o.a, o.b] {
                if segment_distance(p, s.a, s.b) <= weld {
                    cuts.push(((p - s.a).dot(d) / len2, p));
                }
            }
            if let Some(x) = proper_crossing(s.a, s.b, o.a, o.b, weld) {
                cuts.push(x);
            }
        }
        limits::check(
            "crease pieces (lines split where they cross)",
            pieces.len() + cuts.len(),
            MAX_ARRANGEMENT_PIECES,
        )
        .map_err(ArrangeError::TooLarge)?;
        cuts.sort_by(|x, y| x.0.total_cmp(&y.0));
        let ids: Vec<usize> = cuts.iter().map(|&(_, p)| welder.id(p)).collect();
        for w in ids.windows(2) {
            if w[0] != w[1] {
                pieces.push(GraphEdge { ends: [w[0], w[1]], assignment: s.assignment, source: s.source });
            }
        }
    }
    let mut graph = Graph { points: welder.points, edges: Vec::new() };
    graph.split_at_touching_points(&mut pieces, weld);
    let mut by_ends: HashMap<(usize, usize), usize> = HashMap::new();
    for piece in pieces {
        let key = (piece.ends[0].min(piece.ends[1]), piece.ends[0].max(piece.ends[1]));
        match by_ends.get(&key) {
            Some(&k) => {
                dropped.duplicates += 1;
                if piece.assignment.rank() < graph.edges[k].assignment.rank() {
                    graph.edges[k] = piece;
                }
            }
            None => {
                by_ends.insert(key, graph.edges.len());
                graph.edges.push(piece);
            }
        }
    }
    Ok((graph, dropped))
}

fn same_ends(ends: [usize; 2], a: usize, b: usize) -> bool {
    (ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)
}

fn is_side(face: &[usize], a: usize, b: usize) -> bool {
    let n = face.len();
    (0..n).any(|k| same_ends([face[k], face[(k + 1) % n]], a, b))
}

/// Whether `p` is inside the polygon or within `eps` of its boundary.
fn inside_or_on(poly: &[DVec2], p: DVec2, eps: f64) -> bool {
    let n = poly.len();
    if (0..n).any(|i| segment_distance(p, poly[i], poly[(i + 1) % n]) <= eps) {
        return true;
    }
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// Splits a face (a simple polygon, counter-clockwise) into convex pieces with [`convex_pieces_within`]. Straight corners
/// (where a crease meets the other side of an edge) are left out of the split and put back on the pieces' sides.
fn convex_split(points: &[DVec2], face: &[usize], weld: f64) -> Vec<Vec<usize>> {
    let n = face.len();
    let size2 = {
        let (lo, hi) = bounds(face.iter().map(|&v| points[v]));
        (hi - lo).max_element().max(weld).powi(2)
    };
    let turn = |k: usize| {
        let (a, b, c) = (points[face[(k + n - 1) % n]], points[face[k]], points[face[(k + 1) % n]]);
        cross2(b - a, c - b)
    };
    if (0..n).all(|k| turn(k) >= -STRAIGHT_TURN_EPS * size2) {
        return vec![face.to_vec()];
    }
    let corners: Vec<usize> = (0..n).filter(|&k| turn(k).abs() > STRAIGHT_TURN_EPS * size2).collect();
    let ring: Vec<DVec2> = corners.iter().map(|&k| points[face[k]]).collect();
    let m = corners.len();
    let pieces = convex_pieces_within(&ring, STRAIGHT_TURN_EPS * size2);
    pieces
        .into_iter()
        .map(|piece| {
            let mut out = Vec::new();
            for k in 0..piece.len() {
                let (i, j) = (piece[k], piece[(k + 1) % piece.len()]);
                out.push(face[corners[i]]);
                if (i + 1) % m == j {
                    // A side of the face: its straight corners go back in, in order.
                    let mut c = (corners[i] + 1) % n;
                    while c != corners[j] {
                        out.push(face[c]);
                        c = (c + 1) % n;
                    }
                }
            }
            out
        })
        .collect()
}

/// A closed walk of half-edges: the vertices in order and the edge each step took.
#[derive(Clone, Debug)]
pub struct Cycle {
    pub vertices: Vec<usize>,
    pub edges: Vec<usize>,
}

impl Cycle {
    /// An edge walked twice (once each way): the cycle goes around a hole's bridge.
    fn repeated_edge(&self) -> Option<usize> {
        let mut seen = std::collections::HashSet::new();
        self.edges.iter().copied().find(|&e| !seen.insert(e))
    }

    /// The walk cut at every vertex it passes twice into simple loops (one, for a walk that passes none twice).
    fn lobes(self) -> Vec<Cycle> {
        let mut lobes = Vec::new();
        let mut stack = Cycle { vertices: Vec::new(), edges: Vec::new() };
        for (v, e) in self.vertices.into_iter().zip(self.edges) {
            if let Some(k) = stack.vertices.iter().position(|&u| u == v) {
                lobes.push(Cycle { vertices: stack.vertices.split_off(k), edges: stack.edges.split_off(k) });
            }
            stack.vertices.push(v);
            stack.edges.push(e);
        }
        lobes.push(stack);
        lobes
    }
}

impl<K: LineKind> Graph<K> {
    fn midpoint(&self, e: &GraphEdge<K>) -> DVec2 {
        (self.points[e.ends[0]] + self.points[e.ends[1]]) / 2.0
    }

    fn corners(&self, vertices: &[usize]) -> Vec<DVec2> {
        vertices.iter().map(|&v| self.points[v]).collect()
    }

    /// Keeps the edges for which `keep` holds; returns how many went.
    fn retain_edges(&mut self, keep: impl Fn(&Graph<K>, &GraphEdge<K>) -> bool) -> usize {
        let before = self.edges.len();
        let kept: Vec<GraphEdge<K>> = self.edges.iter().copied().filter(|e| keep(self, e)).collect();
        self.edges = kept;
        before - self.edges.len()
    }

    /// Removes edges with an end no other edge uses, until there are none; returns how many went and the source
    /// of the first.
    fn prune_dangling(&mut self) -> (usize, Option<usize>) {
        let mut degree = vec![0usize; self.points.len()];
        for e in &self.edges {
            degree[e.ends[0]] += 1;
            degree[e.ends[1]] += 1;
        }
        let mut alive = vec![true; self.edges.len()];
        let mut incident: Vec<Vec<usize>> = vec![Vec::new(); self.points.len()];
        for (i, e) in self.edges.iter().enumerate() {
            incident[e.ends[0]].push(i);
            incident[e.ends[1]].push(i);
        }
        let mut queue: Vec<usize> = (0..self.points.len()).filter(|&v| degree[v] == 1).collect();
        let (mut count, mut first) = (0, None);
        while let Some(v) = queue.pop() {
            let Some(&e) = incident[v].iter().find(|&&e| alive[e]) else { continue };
            alive[e] = false;
            count += 1;
            first = first.or(Some(self.edges[e].source));
            for end in self.edges[e].ends {
                degree[end] -= 1;
                if degree[end] == 1 {
                    queue.push(end);
                }
            }
        }
        let mut k = 0;
        self.edges.retain(|_| {
            k += 1;
            alive[k - 1]
        });
        (count, first)
    }

    /// Removes connected parts that have no border edge; returns how many edges went.
    fn drop_islands(&mut self) -> usize {
        let mut parent: Vec<usize> = (0..self.points.len()).collect();
        fn find(parent: &mut [usize], mut v: usize) -> usize {
            while parent[v] != v {
                parent[v] = parent[parent[v]];
                v = parent[v];
            }
            v
        }
        for e in &self.edges {
            let (a, b) = (find(&mut parent, e.ends[0]), find(&mut parent, e.ends[1]));
            parent[a] = b;
        }
        let mut bordered = vec![false; self.points.len()];
        for e in &self.edges {
            if e.assignment == K::BORDER {
                let r = find(&mut parent, e.ends[0]);
                bordered[r] = true;
            }
        }
        let roots: Vec<usize> = self.edges.iter().map(|e| find(&mut parent, e.ends[0])).collect();
        let before = self.edges.len();
        let mut k = 0;
        self.edges.retain(|_| {
            k += 1;
            bordered[roots[k - 1]]
        });
        before - self.edges.len()
    }

    /// Every face boundary: at each vertex the walk turns to the next edge clockwise from the one it came along, so
    /// bounded faces come out counter-clockwise and each part's outer boundary clockwise.
    pub fn face_cycles(&self) -> Vec<Cycle> {
        let mut out_edges: Vec<Vec<(f64, usize)>> = vec![Vec::new(); self.points.len()];
        for (i, e) in self.edges.iter().enumerate() {
            let [a, b] = e.ends;
            let d = self.points[b] - self.points[a];
            out_edges[a].push((d.y.atan2(d.x), 2 * i));
            out_edges[b].push(((-d.y).atan2(-d.x), 2 * i + 1));
        }
        let mut position = vec![(0usize, 0usize); 2 * self.edges.len()];
        for (v, list) in out_edges.iter_mut().enumerate() {
            list.sort_by(|x, y| x.0.total_cmp(&y.0));
            for (k, &(_, h)) in list.iter().enumerate() {
                position[h] = (v, k);
            }
        }
        let head = |h: usize| {
            let e = self.edges[h / 2].ends;
            if h.is_multiple_of(2) { e[1] } else { e[0] }
        };
        let mut used = vec![false; 2 * self.edges.len()];
        let mut cycles = Vec::new();
        for start in 0..used.len() {
            if used[start] {
                continue;
            }
            let mut cycle = Cycle { vertices: Vec::new(), edges: Vec::new() };
            let mut h = start;
            while !used[h] {
                used[h] = true;
                let tail = self.edges[h / 2].ends[h % 2];
                cycle.vertices.push(tail);
                cycle.edges.push(h / 2);
                let twin = h ^ 1;
                let (v, k) = position[twin];
                debug_assert_eq!(v, head(h));
                let list = &out_edges[v];
                h = list[(k + list.len() - 1) % list.len()].1;
            }
            cycles.push(cycle);
        }
        cycles
    }

    /// Splits pieces at welded points that lie on them but are not their ends (a crossing that welded onto a
    /// point of a third segment), so no T-junction is left.
    fn split_at_touching_points(&self, pieces: &mut Vec<GraphEdge<K>>, weld: f64) {
        let boxes: Vec<Segment<K>> = pieces
            .iter()
            .map(|p| Segment {
                a: self.points[p.ends[0]],
                b: self.points[p.ends[1]],
                assignment: p.assignment,
                source: p.source,
            })
            .collect();
        let grid = PointGrid::new(&self.points, weld.max(f64::MIN_POSITIVE) * 64.0);
        let mut out = Vec::with_capacity(pieces.len());
        for (piece, seg) in pieces.iter().zip(&boxes) {
            let d = seg.b - seg.a;
            let mut on: Vec<(f64, usize)> = grid
                .in_box(seg.a.min(seg.b) - DVec2::splat(weld), seg.a.max(seg.b) + DVec2::splat(weld))
                .filter(|&v| !piece.ends.contains(&v) && segment_distance(self.points[v], seg.a, seg.b) <= weld)
                .map(|v| ((self.points[v] - seg.a).dot(d) / d.length_squared(), v))
                .filter(|&(t, _)| t > 0.0 && t < 1.0)
                .collect();
            if on.is_empty() {
                out.push(*piece);
                continue;
            }
            on.sort_by(|x, y| x.0.total_cmp(&y.0));
            let mut chain = vec![piece.ends[0]];
            chain.extend(on.iter().map(|&(_, v)| v));
            chain.push(piece.ends[1]);
            for w in chain.windows(2) {
                out.push(GraphEdge { ends: [w[0], w[1]], ..*piece });
            }
        }
        *pieces = out;
    }
}

impl<K: LineKind> PlanarSheet<K> {
    /// Drops points no edge uses and renumbers the rest in order.
    fn compact(&mut self) {
        let mut new_index = vec![usize::MAX; self.points.len()];
        let mut points = Vec::new();
        for e in &self.edges {
            for &v in &e.ends {
                if new_index[v] == usize::MAX {
                    new_index[v] = points.len();
                    points.push(self.points[v]);
                }
            }
        }
        for e in &mut self.edges {
            e.ends = e.ends.map(|v| new_index[v]);
        }
        for f in &mut self.faces {
            f.iter_mut().for_each(|v| *v = new_index[*v]);
        }
        self.points = points;
    }
}

/// Welds points into vertex ids: a point within the weld distance of an earlier one takes its id.
struct Welder {
    points: Vec<DVec2>,
    cells: HashMap<(i64, i64), Vec<usize>>,
    weld: f64,
    cell: f64,
}

impl Welder {
    fn new(weld: f64) -> Self {
        let weld = weld.max(f64::MIN_POSITIVE);
        Self { points: Vec::new(), cells: HashMap::new(), weld, cell: weld * 4.0 }
    }

    fn key(&self, p: DVec2) -> (i64, i64) {
        ((p.x / self.cell).floor() as i64, (p.y / self.cell).floor() as i64)
    }

    fn id(&mut self, p: DVec2) -> usize {
        let (cx, cy) = self.key(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(list) = self.cells.get(&(cx.saturating_add(dx), cy.saturating_add(dy)))
                    && let Some(&v) = list.iter().find(|&&v| self.points[v].distance(p) <= self.weld)
                {
                    return v;
                }
            }
        }
        let id = self.points.len();
        self.points.push(p);
        self.cells.entry((cx, cy)).or_default().push(id);
        id
    }
}

/// A uniform grid over the segments' box: each cell lists the segments whose box (grown by the weld) meets it.
struct SegmentGrid {
    origin: DVec2,
    cell: f64,
    side: usize,
    cells: Vec<Vec<usize>>,
    spans: Vec<[usize; 4]>,
}

impl SegmentGrid {
    fn new<K>(segs: &[Segment<K>], weld: f64) -> Self {
        let (lo, hi) = bounds(segs.iter().flat_map(|s| [s.a, s.b]));
        let side = ((segs.len() as f64).sqrt().ceil() as usize).clamp(1, 128);
        let extent = if segs.is_empty() { 1.0 } else { (hi - lo).max_element().max(weld) + 2.0 * weld };
        let origin = if segs.is_empty() { DVec2::ZERO } else { lo - DVec2::splat(weld) };
        let cell = extent / side as f64;
        let mut grid = Self { origin, cell, side, cells: vec![Vec::new(); side * side], spans: Vec::new() };
        for (i, s) in segs.iter().enumerate() {
            let span = grid.span(s.a.min(s.b) - DVec2::splat(weld), s.a.max(s.b) + DVec2::splat(weld));
            for x in span[0]..=span[2] {
                for y in span[1]..=span[3] {
                    grid.cells[y * side + x].push(i);
                }
            }
            grid.spans.push(span);
        }
        grid
    }

    fn span(&self, lo: DVec2, hi: DVec2) -> [usize; 4] {
        let at = |v: f64| (((v / self.cell).floor().max(0.0)) as usize).min(self.side - 1);
        let (a, b) = (lo - self.origin, hi - self.origin);
        [at(a.x), at(a.y), at(b.x), at(b.y)]
    }

    /// The other segments that share a cell with segment `i` (each once; `stamp` is scratch space).
    fn near<K>(&self, i: usize, segs: &[Segment<K>], stamp: &mut [usize]) -> Vec<usize> {
        let span = self.spans[i];
        let mut out = Vec::new();
        for x in span[0]..=span[2] {
            for y in span[1]..=span[3] {
                for &j in &self.cells[y * self.side + x] {
                    if j != i && stamp[j] != i {
                        stamp[j] = i;
                        out.push(j);
                    }
                }
            }
        }
        debug_assert!(out.iter().all(|&j| j < segs.len()));
        out.sort_unstable();
        out
    }
}

/// Points bucketed in square cells at several sizes (each 8 times the last), for box queries: a query uses the
/// finest level on which its box spans few cells, so a short piece among crowded points and a long one across the
/// sheet both look at few points (one cell size for both made an import with one far-off vertex quadratic).
struct PointGrid {
    levels: Vec<GridLevel>,
}

/// One cell size of a [`PointGrid`].
struct GridLevel {
    cell: f64,
    cells: HashMap<(i64, i64), Vec<usize>>,
}

impl PointGrid {
    /// Cells a query may span on the level it uses (beyond this it goes a level coarser).
    const QUERY_CELLS: i64 = 64;
    /// Each level's cell is this many times the one below.
    const LEVEL_RATIO: f64 = 8.0;

    fn new(points: &[DVec2], cell: f64) -> Self {
        let extent = points.iter().fold(0.0f64, |m, p| m.max(p.abs().max_element()));
        let mut cell = cell.max(extent / (1u64 << 40) as f64).max(f64::MIN_POSITIVE);
        let mut levels = Vec::new();
        loop {
            let mut cells: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
            for (i, p) in points.iter().enumerate() {
                cells.entry(Self::key(*p, cell)).or_default().push(i);
            }
            let coarse = cell >= extent / 16.0 || cells.len() <= 1;
            levels.push(GridLevel { cell, cells });
            if coarse || !cell.is_finite() {
                break;
            }
            cell *= Self::LEVEL_RATIO;
        }
        Self { levels }
    }

    fn key(p: DVec2, cell: f64) -> (i64, i64) {
        ((p.x / cell).floor() as i64, (p.y / cell).floor() as i64)
    }

    /// The points in the box from `lo` to `hi` (and some near it).
    fn in_box(&self, lo: DVec2, hi: DVec2) -> impl Iterator<Item = usize> + '_ {
        let span = |level: &GridLevel| {
            let ((x0, y0), (x1, y1)) = (Self::key(lo, level.cell), Self::key(hi, level.cell));
            let count = x1.saturating_sub(x0).saturating_add(1).saturating_mul(y1.saturating_sub(y0).saturating_add(1));
            (x0, y0, x1, y1, count)
        };
        let last = self.levels.len() - 1;
        let level = self.levels.iter().find(|l| span(l).4 <= Self::QUERY_CELLS).unwrap_or(&self.levels[last]);
        let (x0, y0, x1, y1, count) = span(level);
        // A box of fewer cells than the level holds looks its cells up; a larger one scans the occupied cells.
        // Neither copies the points out.
        let look_up = count <= level.cells.len() as i64;
        let by_cell = look_up.then(|| {
            (x0..=x1).flat_map(move |x| (y0..=y1).map(move |y| (x, y))).filter_map(|k| level.cells.get(&k)).flatten()
        });
        let by_scan = (!look_up).then(|| {
            level
                .cells
                .iter()
                .filter(move |((x, y), _)| (x0..=x1).contains(x) && (y0..=y1).contains(y))
                .flat_map(|(_, v)| v.iter())
        });
        by_cell.into_iter().flatten().chain(by_scan.into_iter().flatten()).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_grid_query_among_crowded_points_looks_at_few_even_with_one_point_far_off() {
        // 1,000 points in a square of side 1e-6 and one point a unit away: the weld-sized query near one of the
        // crowded points must not be handed all of them (one cell size for all queries handed it every point).
        let mut points: Vec<DVec2> =
            (0..1000).map(|i| DVec2::new((i % 40) as f64 * 2.5e-8, (i / 40) as f64 * 4e-8)).collect();
        points.push(DVec2::new(1.0, 0.0));
        let grid = PointGrid::new(&points, 1e-9 * 64.0);
        let near: Vec<usize> = grid.in_box(points[0] - DVec2::splat(1e-9), points[0] + DVec2::splat(1e-9)).collect();
        assert!(near.contains(&0));
        assert!(near.len() < 50, "{} candidates", near.len());
        // A box over everything still finds everything, the far point too.
        let all: Vec<usize> = grid.in_box(DVec2::splat(-1.0), DVec2::splat(2.0)).collect();
        assert_eq!(all.len(), points.len());
    }
}
