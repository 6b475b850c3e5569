//! The layer-order checker. It shares no code with the arrangement or the constraints: it clips the folded
//! polygons itself and states each rule directly over the order (LAYERS.md §5).

use glam::DVec2;

use super::{FlatInput, LayerError, LayerOrder, Mv};

/// Collinearity and "crossing with positive length", as a fraction of the shortest folded edge.
const CHECK_LINE_FRACTION: f64 = 1.0 / 1024.0;
/// An overlap smaller than this fraction of the squared shortest edge is no overlap: an order naming the pair is
/// wrong. One larger than a strip as wide as the line tolerance along the longest edge must be ordered; between
/// the two (slivers of a pattern drawn to a few digits) an order may name the pair or not.
const CHECK_AREA_FRACTION: f64 = crate::geometry::tolerance::FLAT_CHECK_AREA_FRACTION;

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

fn signed_area(poly: &[DVec2]) -> f64 {
    (0..poly.len()).map(|i| cross(poly[i], poly[(i + 1) % poly.len()])).sum::<f64>() * 0.5
}

/// Sutherland–Hodgman: the part of convex polygon `subject` inside convex counter-clockwise `clip`.
fn clip(subject: &[DVec2], clip: &[DVec2]) -> Vec<DVec2> {
    let mut out = subject.to_vec();
    for i in 0..clip.len() {
        if out.is_empty() {
            break;
        }
        let (a, b) = (clip[i], clip[(i + 1) % clip.len()]);
        let inside = |p: DVec2| cross(b - a, p - a) >= 0.0;
        let input = std::mem::take(&mut out);
        for j in 0..input.len() {
            let (p, q) = (input[j], input[(j + 1) % input.len()]);
            let (ip, iq) = (inside(p), inside(q));
            if ip {
                out.push(p);
            }
            if ip != iq {
                let (dp, dq) = (cross(b - a, p - a), cross(b - a, q - a));
                out.push(p + (q - p) * (dp / (dp - dq)));
            }
        }
    }
    out
}

struct Geometry {
    polygons: Vec<Vec<DVec2>>,
    centroids: Vec<DVec2>,
    boxes: Vec<(DVec2, DVec2)>,
    line_tol: f64,
    area_lo: f64,
    area_hi: f64,
}

impl Geometry {
    fn new(input: &FlatInput) -> Result<Self, LayerError> {
        let min_len = input
            .edges
            .iter()
            .map(|e| {
                let [a, b] = e.ends;
                match (input.vertices.get(a), input.vertices.get(b)) {
                    (Some(p), Some(q)) => p.distance(*q),
                    _ => f64::NAN,
                }
            })
            .fold(f64::INFINITY, f64::min);
        if !(min_len.is_finite() && min_len > 0.0) {
            return Err(LayerError::new(vec![], "the flat state has no edges, or an edge without length"));
        }
        let mut polygons = Vec::with_capacity(input.faces.len());
        for (f, face) in input.faces.iter().enumerate() {
            let mut poly: Vec<DVec2> = Vec::with_capacity(face.len());
            for &v in face {
                let p =
                    input.vertices.get(v).copied().ok_or_else(|| {
                        LayerError::new(vec![f], format!("face {f} names vertex {v}, past the vertices"))
                    })?;
                poly.push(p);
            }
            if signed_area(&poly) < 0.0 {
                poly.reverse();
            }
            polygons.push(poly);
        }
        let centroids = polygons.iter().map(|p| p.iter().sum::<DVec2>() / p.len().max(1) as f64).collect();
        let boxes = polygons
            .iter()
            .map(|p| p.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), q| (lo.min(*q), hi.max(*q))))
            .collect();
        let max_len = input
            .edges
            .iter()
            .map(|e| input.vertices[e.ends[0]].distance(input.vertices[e.ends[1]]))
            .fold(0.0, f64::max);
        let line_tol = min_len * CHECK_LINE_FRACTION;
        Ok(Self {
            polygons,
            centroids,
            boxes,
            line_tol,
            area_lo: min_len * min_len * CHECK_AREA_FRACTION,
            area_hi: line_tol * max_len,
        })
    }

    fn boxes_meet(&self, f: usize, g: usize) -> bool {
        let ((a0, a1), (b0, b1)) = (self.boxes[f], self.boxes[g]);
        a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y
    }

    fn boxes_meet_segment(&self, f: usize, p: DVec2, q: DVec2) -> bool {
        let (a0, a1) = self.boxes[f];
        let (b0, b1) = (p.min(q), p.max(q));
        a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y
    }

    fn overlap_area(&self, f: usize, g: usize) -> f64 {
        if !self.boxes_meet(f, g) {
            return 0.0;
        }
        signed_area(&clip(&self.polygons[f], &self.polygons[g]))
    }

    /// Which side of the line p -> q face f lies on.
    fn side(&self, p: DVec2, q: DVec2, f: usize) -> bool {
        cross(q - p, self.centroids[f] - p) > 0.0
    }

    /// Whether face c's interior holds a piece of segment p-q of positive length deeper than the line tolerance
    /// (not along one of c's sides, nor a sliver beside one).
    fn crosses(&self, c: usize, p: DVec2, q: DVec2) -> bool {
        let poly = &self.polygons[c];
        let d = q - p;
        let len = d.length();
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let n = (b - a).normalize_or_zero();
            // Signed distances of the segment's ends inside side a-b, less the tolerance: the face shrunk by it.
            let (sp, sq) = (cross(n, p - a) - self.line_tol, cross(n, q - a) - self.line_tol);
            if sp < 0.0 && sq < 0.0 {
                return false;
            }
            if (sp < 0.0) != (sq < 0.0) {
                let t = sp / (sp - sq);
                if sp < 0.0 { t0 = t0.max(t) } else { t1 = t1.min(t) }
            }
        }
        (t1 - t0) * len > self.line_tol
    }
}

/// Checks a layer order against a flat state: every overlapping pair ordered and no other; M/V creases agree;
/// no cycle of three faces over one region; per pair of collinear edges, tacos nest like parentheses, no paper
/// lies inside a taco it would have to cross, and crossing tortillas keep their order.
pub fn check(input: &FlatInput, order: &LayerOrder) -> Result<(), LayerError> {
    Checker::new(input)?.check(order)
}

/// What two collinear interior edges, or an edge and a face crossing it, require of an order.
#[derive(Clone, Copy, Debug)]
enum Rule {
    /// Faces (a, b) and (c, d) of two edges, each with the side of the first edge's line it lies on.
    Edges([usize; 4], [bool; 4]),
    /// Face c crosses the edge between a and b: it may not lie between them.
    Crossing(usize, usize, usize),
}

/// The geometry of a flat state worked out once, to check any number of its layer orders ([`check`] is
/// `Checker::new(input)?.check(order)`).
pub struct Checker<'a> {
    input: &'a FlatInput,
    geo: Geometry,
    /// Pairs f < g overlapping clearly (they must be ordered), per face both ways.
    overlapping: Vec<Vec<usize>>,
    /// Pairs f < g overlapping at all (they may be ordered), sorted.
    touching: Vec<(usize, usize)>,
    rules: Vec<Rule>,
}

impl<'a> Checker<'a> {
    /// Clips every pair of folded faces and finds every pair of collinear edges and every edge a face crosses.
    pub fn new(input: &'a FlatInput) -> Result<Self, LayerError> {
        let geo = Geometry::new(input)?;
        let n = input.faces.len();
        let mut overlapping = vec![Vec::new(); n];
        let mut touching = Vec::new();
        for f in 0..n {
            for g in f + 1..n {
                let area = geo.overlap_area(f, g);
                if area > geo.area_lo {
                    touching.push((f, g));
                }
                if area > geo.area_hi {
                    overlapping[f].push(g);
                    overlapping[g].push(f);
                }
            }
        }
        let rules = edge_rules(input, &geo);
        Ok(Self { input, geo, overlapping, touching, rules })
    }

    /// Checks one layer order of the state.
    pub fn check(&self, order: &LayerOrder) -> Result<(), LayerError> {
        let n = self.input.faces.len();
        for (f, g, _) in order.pairs() {
            if f >= n || g >= n {
                return Err(LayerError::new(vec![], format!("the order names faces {f}, {g} of only {n}")));
            }
            if self.touching.binary_search(&(f, g)).is_err() {
                return Err(LayerError::new(
                    vec![f, g],
                    format!("the order stacks faces {f} and {g}, which do not overlap"),
                ));
            }
        }
        for (f, list) in self.overlapping.iter().enumerate() {
            if let Some(&g) = list.iter().find(|&&g| g > f && order.above(f, g).is_none()) {
                return Err(missing(f, g));
            }
        }
        check_creases(self.input, order)?;
        check_cycles(&self.geo, n, order, &self.overlapping)?;
        for rule in &self.rules {
            match *rule {
                Rule::Edges(faces, sides) => check_edge_pair(order, faces, sides)?,
                Rule::Crossing(a, b, c) => {
                    if between(order, a, b, c) == Some(true) {
                        return Err(LayerError::new(
                            vec![a, b, c],
                            format!("face {c} crosses the edge between faces {a} and {b} but lies between them"),
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}

fn missing(f: usize, g: usize) -> LayerError {
    LayerError::new(vec![f, g], format!("faces {f} and {g} overlap but the order does not say which is above"))
}

fn check_creases(input: &FlatInput, order: &LayerOrder) -> Result<(), LayerError> {
    for (e, edge) in input.edges.iter().enumerate() {
        let (Some(mv), [Some(f), Some(g)], true) = (edge.assignment, edge.faces, edge.folded) else { continue };
        let flipped_f = input.flipped.get(f).copied().unwrap_or(false);
        // Valley: the fronts face each other, so the face whose back is up lies on top.
        let want = if mv == Mv::Valley { flipped_f } else { !flipped_f };
        match order.above(f, g) {
            None => return Err(missing(f, g)),
            Some(a) if a != want => {
                return Err(LayerError::new(
                    vec![f, g],
                    format!("crease {e} is a {mv:?} but its faces {f} and {g} stack the other way"),
                ));
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// A set of faces as bits.
struct Bits {
    words: usize,
    rows: Vec<u64>,
}

impl Bits {
    fn new(n: usize) -> Self {
        let words = n.div_ceil(64);
        Self { words, rows: vec![0; n * words] }
    }

    fn set(&mut self, f: usize, g: usize) {
        self.rows[f * self.words + g / 64] |= 1 << (g % 64);
    }

    fn row(&self, f: usize) -> &[u64] {
        &self.rows[f * self.words..(f + 1) * self.words]
    }
}

/// No three faces over a common region of positive area stack in a cycle. For each f above g, the faces h with
/// g above h above f that overlap both come from bit rows; only those are clipped.
fn check_cycles(geo: &Geometry, n: usize, order: &LayerOrder, overlapping: &[Vec<usize>]) -> Result<(), LayerError> {
    let mut near = Bits::new(n);
    for (f, list) in overlapping.iter().enumerate() {
        for &g in list {
            near.set(f, g);
        }
    }
    // above.row(f): faces above f; below.row(f): faces below f.
    let (mut above, mut below) = (Bits::new(n), Bits::new(n));
    for (f, g, f_above) in order.pairs() {
        let (hi, lo) = if f_above { (f, g) } else { (g, f) };
        above.set(lo, hi);
        below.set(hi, lo);
    }
    for (f, list) in overlapping.iter().enumerate() {
        for &g in list {
            // f above g, then g above h and h above f.
            if order.above(f, g) != Some(true) {
                continue;
            }
            let rows = (near.row(f), near.row(g), below.row(g), above.row(f));
            for w in 0..near.words {
                let mut bits = rows.0[w] & rows.1[w] & rows.2[w] & rows.3[w];
                while bits != 0 {
                    let h = w * 64 + bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    let common = clip(&clip(&geo.polygons[f], &geo.polygons[g]), &geo.polygons[h]);
                    if signed_area(&common) > geo.area_hi {
                        let mut faces = [f, g, h];
                        faces.sort_unstable();
                        let [a, b, c] = faces;
                        return Err(LayerError::new(
                            faces.to_vec(),
                            format!("faces {a}, {b} and {c} stack in a cycle over a region they share"),
                        ));
                    }
                }
            }
        }
    }
    Ok(())
}

/// An interior edge in folded space: its faces and the side of the edge's own line each lies on.
struct FoldedEdge {
    p: DVec2,
    q: DVec2,
    faces: [usize; 2],
    sides: [bool; 2],
}

fn folded_edges(input: &FlatInput, geo: &Geometry) -> Vec<FoldedEdge> {
    input
        .edges
        .iter()
        .filter_map(|e| {
            let [Some(a), Some(b)] = e.faces else { return None };
            let (p, q) = (input.vertices[e.ends[0]], input.vertices[e.ends[1]]);
            Some(FoldedEdge { p, q, faces: [a, b], sides: [geo.side(p, q, a), geo.side(p, q, b)] })
        })
        .collect()
}

/// Whether x lies between a and b in the order; `None` when a pair is not ordered. Every pair that must be ordered
/// was checked before the rules: one left out overlaps by a sliver (within the tolerance band), and the rule does
/// not hold over a sliver.
fn between(order: &LayerOrder, a: usize, b: usize, x: usize) -> Option<bool> {
    Some(order.above(a, x)? != order.above(b, x)?)
}

/// Every pair of interior edges overlapping along one line with positive length, and every face crossing an
/// interior edge.
fn edge_rules(input: &FlatInput, geo: &Geometry) -> Vec<Rule> {
    let edges = folded_edges(input, geo);
    let tol = geo.line_tol;
    let mut rules = Vec::new();
    for (i, e) in edges.iter().enumerate() {
        let d = e.q - e.p;
        let len = d.length();
        let u = d / len;
        let (lo, hi) = (e.p.min(e.q) - DVec2::splat(tol), e.p.max(e.q) + DVec2::splat(tol));
        for o in &edges[i + 1..] {
            let (olo, ohi) = (o.p.min(o.q), o.p.max(o.q));
            if olo.x > hi.x || olo.y > hi.y || ohi.x < lo.x || ohi.y < lo.y {
                continue;
            }
            if cross(u, o.p - e.p).abs() > tol || cross(u, o.q - e.p).abs() > tol {
                continue;
            }
            let (s0, s1) = ((o.p - e.p).dot(u), (o.q - e.p).dot(u));
            if s0.max(s1).min(len) - s0.min(s1).max(0.0) <= tol {
                continue;
            }
            // o's faces, by side of e's line.
            let o_sides = [geo.side(e.p, e.q, o.faces[0]), geo.side(e.p, e.q, o.faces[1])];
            let [a, b] = e.faces;
            let [c, dd] = o.faces;
            rules.push(Rule::Edges([a, b, c, dd], [e.sides[0], e.sides[1], o_sides[0], o_sides[1]]));
        }
        for c in 0..input.faces.len() {
            if c != e.faces[0] && c != e.faces[1] && geo.boxes_meet_segment(c, e.p, e.q) && geo.crosses(c, e.p, e.q) {
                rules.push(Rule::Crossing(e.faces[0], e.faces[1], c));
            }
        }
    }
    rules
}

fn check_edge_pair(
    order: &LayerOrder,
    [a, b, c, d]: [usize; 4],
    [sa, sb, sc, sd]: [bool; 4],
) -> Result<(), LayerError> {
    let faces = vec![a, b, c, d];
    if a == c || a == d || b == c || b == d {
        return Ok(());
    }
    match (sa == sb, sc == sd) {
        (true, true) => {
            let (Some(c_in), Some(d_in)) = (between(order, a, b, c), between(order, a, b, d)) else { return Ok(()) };
            if sa == sc && c_in != d_in {
                return Err(LayerError::new(faces, "two folds on one line interleave"));
            }
        }
        (true, false) | (false, true) => {
            let ((a, b, s), (c, sc, d)) = if sa == sb { ((a, b, sa), (c, sc, d)) } else { ((c, d, sc), (a, sa, b)) };
            let x = if sc == s { c } else { d };
            if between(order, a, b, x) == Some(true) {
                return Err(LayerError::new(
                    faces,
                    format!("face {x} runs across a fold's line but lies inside the fold"),
                ));
            }
        }
        (false, false) => {
            // a and the one of c, d on a's side; b and the other.
            let (near, far) = if sc == sa { (c, d) } else { (d, c) };
            let (Some(one), Some(other)) = (order.above(a, near), order.above(b, far)) else { return Ok(()) };
            if one != other {
                return Err(LayerError::new(faces, "two sheets crossing one line swap their order there"));
            }
        }
    }
    Ok(())
}
