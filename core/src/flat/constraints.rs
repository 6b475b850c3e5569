//! Layer constraints of a flat state (LAYERS.md §2) and their lookup tables (§3).
//!
//! A pair variable holds 0 (unknown), 1 (its lower-numbered face lies above) or 2 (below). A constraint names up to
//! six face pairs; its table maps every partial assignment of them (3^k states) to conflict, satisfied, open, or
//! the values it implies, so propagation is one lookup.

use std::sync::OnceLock;

use glam::DVec2;

use std::collections::HashSet;

use super::arrangement::{Arrangement, FaceTable};
use super::{FlatInput, LayerError, Mv};

/// The four kinds of constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Kind {
    /// Folded creases A-B and C-D on one segment, all four faces on one side: no interleaving.
    /// Pairs (A,B) (C,D) (C,B) (A,D) (A,C) (B,D).
    TacoTaco = 0,
    /// Faces A, B on one side of C (a crease over C, a crease beside C's tortilla, or an unfolded edge A-B
    /// across C): (A > C) = (B > C). Pairs (A,C) (B,C).
    TacoTortilla = 1,
    /// Unfolded edges A-B and C-D on one segment, A and C on one side: (A > C) = (B > D). Pairs (A,C) (B,D).
    TortillaTortilla = 2,
    /// A, B, C share a cell: no 3-cycle. Pairs (A,B) (B,C) (C,A).
    Transitivity = 3,
}

impl Kind {
    /// The face pairs of a constraint on `faces`, in table order.
    pub fn pairs(self, f: [usize; 4]) -> ([(usize, usize); 6], usize) {
        let [a, b, c, d] = f;
        let z = (0, 0);
        match self {
            Kind::TacoTaco => ([(a, b), (c, d), (c, b), (a, d), (a, c), (b, d)], 6),
            Kind::TacoTortilla => ([(a, c), (b, c), z, z, z, z], 2),
            Kind::TortillaTortilla => ([(a, c), (b, d), z, z, z, z], 2),
            Kind::Transitivity => ([(a, b), (b, c), (c, a), z, z, z], 3),
        }
    }

    /// The number of faces it names.
    pub fn arity(self) -> usize {
        match self {
            Kind::TacoTaco | Kind::TortillaTortilla => 4,
            Kind::TacoTortilla | Kind::Transitivity => 3,
        }
    }

    /// Whether a full assignment (bit j: the first face of pair j lies above) is allowed.
    pub fn valid(self, bits: u32) -> bool {
        let b = |j: u32| bits >> j & 1 == 1;
        match self {
            Kind::TacoTaco => taco_taco_valid().contains(&bits),
            Kind::TacoTortilla | Kind::TortillaTortilla => b(0) == b(1),
            Kind::Transitivity => !(b(0) == b(1) && b(1) == b(2)),
        }
    }
}

/// The 16 allowed assignments of a taco-taco: the stackings of A, B, C, D where C and D are both between A and
/// B or both outside.
fn taco_taco_valid() -> &'static Vec<u32> {
    static VALID: OnceLock<Vec<u32>> = OnceLock::new();
    VALID.get_or_init(|| {
        let mut valid = Vec::new();
        // Heights of A, B, C, D: every permutation of 0..4.
        for p in 0..256u32 {
            let h = [p & 3, p >> 2 & 3, p >> 4 & 3, p >> 6 & 3];
            let mut sorted = h;
            sorted.sort_unstable();
            if sorted != [0, 1, 2, 3] {
                continue;
            }
            let between = |x: u32| (h[0] > x) != (h[1] > x);
            if between(h[2]) != between(h[3]) {
                continue;
            }
            let pairs = [(0, 1), (2, 3), (2, 1), (0, 3), (0, 2), (1, 3)];
            let bits = pairs.iter().enumerate().fold(0, |acc, (j, &(x, y))| acc | (u32::from(h[x] > h[y]) << j));
            valid.push(bits);
        }
        valid.sort_unstable();
        valid
    })
}

/// What a partial assignment of a constraint's pairs means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Entry {
    /// No completion is allowed.
    Conflict,
    /// Some completions are allowed, some not, and no unknown is forced.
    Open,
    /// Every completion is allowed: the constraint says nothing more.
    Satisfied,
    /// These unknowns are forced: `implied[start..end]` as (slot, value).
    Implied(u16, u16),
}

/// One table per kind: an entry per base-3 state (digit j = pair j's value).
pub struct Table {
    pub slots: usize,
    pub entries: Vec<Entry>,
    pub implied: Vec<(u8, u8)>,
}

impl Table {
    fn build(kind: Kind) -> Self {
        let slots = kind.pairs([0, 1, 2, 3]).1;
        let states = 3usize.pow(slots as u32);
        let mut entries = Vec::with_capacity(states);
        let mut implied = Vec::new();
        for state in 0..states {
            let digits: Vec<u32> = (0..slots).map(|j| (state / 3usize.pow(j as u32) % 3) as u32).collect();
            // The allowed completions, as bit masks (bit j set: value 1).
            let unknown: Vec<usize> = (0..slots).filter(|&j| digits[j] == 0).collect();
            let fixed = (0..slots).fold(0u32, |acc, j| acc | (u32::from(digits[j] == 1) << j));
            let mut allowed = Vec::new();
            for m in 0..1u32 << unknown.len() {
                let bits = unknown.iter().enumerate().fold(fixed, |acc, (i, &j)| acc | ((m >> i & 1) << j));
                if kind.valid(bits) {
                    allowed.push(bits);
                }
            }
            let entry = if allowed.is_empty() {
                Entry::Conflict
            } else if allowed.len() == 1 << unknown.len() {
                Entry::Satisfied
            } else {
                let start = implied.len();
                for &j in &unknown {
                    let ones = allowed.iter().filter(|&&b| b >> j & 1 == 1).count();
                    if ones == allowed.len() {
                        implied.push((j as u8, 1));
                    } else if ones == 0 {
                        implied.push((j as u8, 2));
                    }
                }
                if implied.len() > start { Entry::Implied(start as u16, implied.len() as u16) } else { Entry::Open }
            };
            entries.push(entry);
        }
        Table { slots, entries, implied }
    }
}

/// The tables of the four kinds, built once.
pub fn tables() -> &'static [Table; 4] {
    static TABLES: OnceLock<[Table; 4]> = OnceLock::new();
    TABLES.get_or_init(|| {
        [Kind::TacoTaco, Kind::TacoTortilla, Kind::TortillaTortilla, Kind::Transitivity].map(Table::build)
    })
}

/// Every constraint of a flat state, indexed by pair.
#[derive(Clone, Debug, Default)]
pub struct System {
    pub kinds: Vec<Kind>,
    /// The faces each constraint names (unused places repeat the last).
    pub faces: Vec<[u32; 4]>,
    /// Constraint c's pair slots are `slot_data[slot_start[c]..slot_start[c + 1]]`, in table order, each
    /// `pair << 1 | reversed` (reversed: the constraint names the pair as (higher, lower) face).
    pub slot_start: Vec<u32>,
    pub slot_data: Vec<u32>,
    /// Constraints touching each pair: `by_pair[pair_start[p]..pair_start[p + 1]]`.
    pub pair_start: Vec<u32>,
    pub by_pair: Vec<u32>,
    /// Seeds: (pair, value, crease-pattern edge) from the M/V creases.
    pub seeds: Vec<(usize, u8, usize)>,
    /// Counts per kind, and the triples pruned as implied.
    pub counts: [usize; 4],
    pub pruned_triples: usize,
}

/// A constraint packed into one integer, so that sorting and removing repeats is cheap: kind, then four faces of
/// 24 bits each.
fn pack_constraint((kind, f): (Kind, [usize; 4])) -> u128 {
    f.iter().fold(kind as u128, |acc, &x| acc << 24 | x as u128)
}

fn unpack_constraint(key: u128) -> (Kind, [usize; 4]) {
    let face = |i: u32| (key >> (24 * (3 - i)) & 0xff_ffff) as usize;
    let kind = match key >> 96 {
        0 => Kind::TacoTaco,
        1 => Kind::TacoTortilla,
        2 => Kind::TortillaTortilla,
        _ => Kind::Transitivity,
    };
    (kind, [face(0), face(1), face(2), face(3)])
}

/// More faces than this do not fit the packed constraints.
pub const MAX_FACES: usize = 1 << 24;

/// A crease-pattern edge on a segment: a taco (both faces on one side) or a tortilla (left face, right face).
#[derive(Clone, Copy)]
enum Piece {
    Taco(usize, usize, i8),
    Tortilla(usize, usize),
}

impl System {
    /// Generates every constraint and seed of `input` over the overlaps of `arrangement`.
    pub fn build(input: &FlatInput, arrangement: &Arrangement) -> Result<Self, LayerError> {
        if input.faces.len() > MAX_FACES {
            return Err(LayerError::new(vec![], format!("{} faces are more than {MAX_FACES}", input.faces.len())));
        }
        let mut keys: Vec<u128> = Vec::new();
        edge_constraints(input, arrangement, &mut keys);
        keys.sort_unstable();
        keys.dedup();
        let mut raw: Vec<(Kind, [usize; 4])> = keys.into_iter().map(unpack_constraint).collect();
        let mut system = System::default();
        system.slot_start.push(0);
        // Only the constraints kept (every pair overlapping) may stand in for the triples they imply.
        raw.retain(|&(kind, faces)| system.push(arrangement, kind, faces));
        let (kept, pruned) = transitivity(arrangement, &raw, input.faces.len());
        system.pruned_triples = pruned;
        for [a, b, c] in kept {
            system.push(arrangement, Kind::Transitivity, [a, b, c, c]);
        }
        system.index_pairs(arrangement.pairs.len());
        system.seeds = seeds(input, arrangement)?;
        Ok(system)
    }

    /// Adds a constraint; false (and nothing added) when one of its pairs does not overlap.
    fn push(&mut self, arrangement: &Arrangement, kind: Kind, faces: [usize; 4]) -> bool {
        let (pairs, k) = kind.pairs(faces);
        let mut slots = [0u32; 6];
        for j in 0..k {
            let (f, g) = pairs[j];
            // A pair that does not overlap means the constraint came from a sliver: it constrains nothing real.
            let Some((p, rev)) = arrangement.pair_index.get(f, g) else { return false };
            slots[j] = (p as u32) << 1 | u32::from(rev);
        }
        self.kinds.push(kind);
        self.faces.push(faces.map(|f| f as u32));
        self.slot_data.extend_from_slice(&slots[..k]);
        self.slot_start.push(self.slot_data.len() as u32);
        self.counts[kind as usize] += 1;
        true
    }

    /// Constraint c's slots (`pair << 1 | reversed`).
    #[inline]
    pub fn slots(&self, c: usize) -> &[u32] {
        &self.slot_data[self.slot_start[c] as usize..self.slot_start[c + 1] as usize]
    }

    fn index_pairs(&mut self, n_pairs: usize) {
        let mut count = vec![0u32; n_pairs + 1];
        for &d in &self.slot_data {
            count[(d >> 1) as usize + 1] += 1;
        }
        for p in 0..n_pairs {
            count[p + 1] += count[p];
        }
        let mut fill = count.clone();
        self.by_pair = vec![0; count[n_pairs] as usize];
        for c in 0..self.kinds.len() {
            for i in self.slot_start[c]..self.slot_start[c + 1] {
                let p = (self.slot_data[i as usize] >> 1) as usize;
                self.by_pair[fill[p] as usize] = c as u32;
                fill[p] += 1;
            }
        }
        self.pair_start = count;
    }

    /// The constraints touching pair p.
    #[inline]
    pub fn constraints_of(&self, p: usize) -> &[u32] {
        &self.by_pair[self.pair_start[p] as usize..self.pair_start[p + 1] as usize]
    }
}

/// Canonical form of a constraint, so that repeats from several segments merge.
fn canonical(kind: Kind, f: [usize; 4]) -> (Kind, [usize; 4]) {
    let [a, b, c, d] = f;
    let sorted2 = |x: usize, y: usize| if x < y { (x, y) } else { (y, x) };
    match kind {
        Kind::TacoTaco => {
            let (p, q) = (sorted2(a, b), sorted2(c, d));
            let (p, q) = if p <= q { (p, q) } else { (q, p) };
            (kind, [p.0, p.1, q.0, q.1])
        }
        Kind::TacoTortilla => {
            let (x, y) = sorted2(a, b);
            (kind, [x, y, c, c])
        }
        Kind::TortillaTortilla => {
            // (A,C) with (B,D): swap the edges or the sides, the meaning stays.
            let variants = [[a, b, c, d], [c, d, a, b], [b, a, d, c], [d, c, b, a]];
            (kind, variants.into_iter().min().unwrap_or(f))
        }
        Kind::Transitivity => {
            let mut t = [a, b, c];
            t.sort_unstable();
            (kind, [t[0], t[1], t[2], t[2]])
        }
    }
}

/// Taco-taco, taco-tortilla and tortilla-tortilla from each segment: pairs of crease-pattern edges on it
/// (edge × edge), and edges with a face crossing the segment (edge × face).
fn edge_constraints(input: &FlatInput, arrangement: &Arrangement, out: &mut Vec<u128>) {
    // Each edge on the segment: its piece, and its own folded direction turned along the segment's.
    let mut pieces: Vec<(Piece, DVec2, f64)> = Vec::new();
    let mut crossing: Vec<usize> = Vec::new();
    for seg in &arrangement.segments {
        pieces.clear();
        let along = arrangement.points[seg.ends[1]] - arrangement.points[seg.ends[0]];
        for &e in &seg.edges {
            if let [Some(f), Some(g)] = input.edges[e].faces {
                let [v0, v1] = input.edges[e].ends.map(|v| input.vertices[v]);
                let d = if (v1 - v0).dot(along) >= 0.0 { v1 - v0 } else { v0 - v1 };
                // Sides from the edge's own line: a segment snapped short can point elsewhere.
                let side = |f: usize| if cross(d, arrangement.centroids[f] - v0) > 0.0 { 1i8 } else { -1 };
                let (sf, sg) = (side(f), side(g));
                let piece = if sf == sg {
                    Piece::Taco(f, g, sf)
                } else if sf > 0 {
                    Piece::Tortilla(f, g)
                } else {
                    Piece::Tortilla(g, f)
                };
                let len = d.length();
                pieces.push((piece, d / len, len));
            }
        }
        for (i, &(p, u, lu)) in pieces.iter().enumerate() {
            for &(q, w, lw) in &pieces[i + 1..] {
                // Two edges meet on one segment without lying on one line where snapping merged the ends of a
                // thin wedge between them: no line constraint joins them there.
                if cross(u, w).abs() * lu.min(lw) > 2.0 * arrangement.eps {
                    continue;
                }
                if let Some(c) = edge_pair(p, q) {
                    out.push(pack_constraint(canonical(c.0, c.1)));
                }
            }
        }
        // Faces covering both sides cross this segment.
        let [l, r] = seg.cells;
        crossing.clear();
        intersect(&arrangement.cells[l].faces, &arrangement.cells[r].faces, &mut crossing);
        for &c in &crossing {
            for &(p, _, _) in &pieces {
                let (a, b) = match p {
                    Piece::Taco(a, b, _) | Piece::Tortilla(a, b) => (a, b),
                };
                out.push(pack_constraint(canonical(Kind::TacoTortilla, [a, b, c, c])));
            }
        }
    }
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

fn edge_pair(p: Piece, q: Piece) -> Option<(Kind, [usize; 4])> {
    match (p, q) {
        (Piece::Taco(a, b, s), Piece::Taco(c, d, t)) => (s == t).then_some((Kind::TacoTaco, [a, b, c, d])),
        (Piece::Taco(a, b, s), Piece::Tortilla(l, r)) | (Piece::Tortilla(l, r), Piece::Taco(a, b, s)) => {
            let x = if s > 0 { l } else { r };
            Some((Kind::TacoTortilla, [a, b, x, x]))
        }
        (Piece::Tortilla(a, b), Piece::Tortilla(c, d)) => Some((Kind::TortillaTortilla, [a, b, c, d])),
    }
}

fn intersect(a: &[usize], b: &[usize], out: &mut Vec<usize>) {
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                out.push(a[i]);
                i += 1;
                j += 1;
            }
        }
    }
}

/// Every triple of faces sharing a cell of positive area, once each, minus those another constraint already keeps
/// acyclic ([`Pruning`]); returns the kept triples and the number pruned. Each cell contributes only the triples
/// holding a face its nearest positive ancestor (in the walk from the outside) lacks: the others are that
/// ancestor's. A bit per (pair, third face) drops repeats without sorting.
fn transitivity(arrangement: &Arrangement, raw: &[(Kind, [usize; 4])], n: usize) -> (Vec<[usize; 3]>, usize) {
    let pruning = Pruning::new(n, raw);
    let cells = &arrangement.cells;
    let ancestors = positive_ancestors(arrangement);
    let mut seen = Seen::new(arrangement.pairs.len(), n);
    let mut kept: Vec<[usize; 3]> = Vec::new();
    let mut pruned = 0;
    let mut fresh: Vec<bool> = Vec::new();
    let mut fresh_at: Vec<usize> = Vec::new();
    for (c, cell) in cells.iter().enumerate() {
        if !arrangement.has_area(c) || cell.faces.len() < 3 {
            continue;
        }
        let parent: &[usize] = ancestors[c].map_or(&[], |a| &cells[a].faces);
        let faces = &cell.faces;
        fresh.clear();
        fresh.extend(faces.iter().map(|f| parent.binary_search(f).is_err()));
        fresh_at.clear();
        fresh_at.extend((0..faces.len()).filter(|&i| fresh[i]));
        let Some(&last_fresh) = fresh_at.last() else { continue };
        for i in 0..faces.len() {
            for j in i + 1..faces.len() {
                if !fresh[i] && !fresh[j] && last_fresh <= j {
                    continue;
                }
                let (a, b) = (faces[i], faces[j]);
                let Some((p, _)) = arrangement.pair_index.get(a, b) else { continue };
                let (ab, ba) = (pruning.side_class.get(a, b), pruning.side_class.get(b, a));
                let mut visit = |k: usize| {
                    let c = faces[k];
                    if !seen.insert(p, c) {
                        return;
                    }
                    let same = |x: u32, y: u32| x != u32::MAX && x == y;
                    let implied = same(ab, pruning.side_class.get(a, c))
                        || same(ba, pruning.side_class.get(b, c))
                        || match pruning.side_class.row(c) {
                            Some(row) => same(row[a], row[b]),
                            None => pruning.same_side(c, a, b),
                        }
                        || pruning.in_taco.binary_search(&pack([a, b, c])).is_ok();
                    if implied {
                        pruned += 1;
                    } else {
                        kept.push([a, b, c]);
                    }
                };
                if fresh[i] || fresh[j] {
                    (j + 1..faces.len()).for_each(&mut visit);
                } else {
                    fresh_at.iter().filter(|&&k| k > j).for_each(|&k| visit(k));
                }
            }
        }
    }
    (kept, pruned)
}

/// Which (pair, third face) triples were met: a bit each while that stays under 64 MiB, else a hash set.
enum Seen {
    Bits { words: usize, bits: Vec<u64> },
    Hashed(HashSet<(usize, usize)>),
}

impl Seen {
    fn new(pairs: usize, faces: usize) -> Self {
        let words = faces.div_ceil(64);
        match pairs.checked_mul(words) {
            Some(total) if total <= 8 << 20 => Seen::Bits { words, bits: vec![0; total] },
            _ => Seen::Hashed(HashSet::new()),
        }
    }

    /// Marks (p, c); false when it was marked already.
    #[inline]
    fn insert(&mut self, p: usize, c: usize) -> bool {
        match self {
            Seen::Bits { words, bits } => {
                let (w, bit) = (p * *words + c / 64, 1u64 << (c % 64));
                let fresh = bits[w] & bit == 0;
                bits[w] |= bit;
                fresh
            }
            Seen::Hashed(set) => set.insert((p, c)),
        }
    }
}

/// For each cell, the nearest cell of positive area on its way from the outside (`None`: the outside itself).
fn positive_ancestors(arrangement: &Arrangement) -> Vec<Option<usize>> {
    let cells = &arrangement.cells;
    let n = cells.len();
    let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n];
    for seg in &arrangement.segments {
        let [l, r] = seg.cells;
        if l != r {
            neighbours[l].push(r);
            neighbours[r].push(l);
        }
    }
    let mut ancestor: Vec<Option<usize>> = vec![None; n];
    let mut seen = vec![false; n];
    let mut queue: Vec<usize> = (0..n).filter(|&c| cells[c].area < 0.0).collect();
    for &c in &queue {
        seen[c] = true;
    }
    let mut head = 0;
    while head < queue.len() {
        let c = queue[head];
        head += 1;
        let passed = if cells[c].area < 0.0 {
            None
        } else if arrangement.has_area(c) {
            Some(c)
        } else {
            ancestor[c]
        };
        for &d in &neighbours[c] {
            if !seen[d] {
                seen[d] = true;
                ancestor[d] = passed;
                queue.push(d);
            }
        }
    }
    ancestor
}

/// Which triples another constraint already keeps acyclic: all three inside one taco-taco, or two of them held on
/// one side of the third by a chain of taco-tortillas (Flat-Folder's reduction).
struct Pruning {
    /// `side_class(c, f)`: the class of faces held on one side of tortilla c that f belongs to.
    side_class: FaceTable,
    /// Sorted packed triples inside some taco-taco.
    in_taco: Vec<u64>,
}

fn pack(mut t: [usize; 3]) -> u64 {
    t.sort_unstable();
    (t[0] as u64) << 42 | (t[1] as u64) << 21 | t[2] as u64
}

impl Pruning {
    fn new(n: usize, raw: &[(Kind, [usize; 4])]) -> Self {
        let mut by_tortilla: Vec<(usize, usize, usize)> =
            raw.iter().filter(|(k, _)| *k == Kind::TacoTortilla).map(|(_, f)| (f[2], f[0], f[1])).collect();
        by_tortilla.sort_unstable();
        let mut side_class = FaceTable::new(n);
        let mut parent: Vec<usize> = (0..n).collect();
        let mut start = 0;
        while start < by_tortilla.len() {
            let c = by_tortilla[start].0;
            let mut end = start;
            while end < by_tortilla.len() && by_tortilla[end].0 == c {
                end += 1;
            }
            for &(_, x, y) in &by_tortilla[start..end] {
                let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
                parent[rx] = ry;
            }
            for &(_, x, y) in &by_tortilla[start..end] {
                let (cx, cy) = (find(&mut parent, x) as u32, find(&mut parent, y) as u32);
                side_class.set(c, x, cx);
                side_class.set(c, y, cy);
            }
            for &(_, x, y) in &by_tortilla[start..end] {
                parent[x] = x;
                parent[y] = y;
            }
            start = end;
        }
        let mut in_taco: Vec<u64> = raw
            .iter()
            .filter(|(k, _)| *k == Kind::TacoTaco)
            .flat_map(|(_, f)| (0..4).map(move |skip| pack([f[(skip + 1) % 4], f[(skip + 2) % 4], f[(skip + 3) % 4]])))
            .collect();
        in_taco.sort_unstable();
        in_taco.dedup();
        Self { side_class, in_taco }
    }

    fn same_side(&self, c: usize, a: usize, b: usize) -> bool {
        let (x, y) = (self.side_class.get(c, a), self.side_class.get(c, b));
        x != u32::MAX && x == y
    }
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

/// Each M/V crease fixes its pair: valley, the face whose front is up lies below.
fn seeds(input: &FlatInput, arrangement: &Arrangement) -> Result<Vec<(usize, u8, usize)>, LayerError> {
    let mut out = Vec::new();
    for (e, edge) in input.edges.iter().enumerate() {
        let (Some(mv), [Some(f), Some(g)], true) = (edge.assignment, edge.faces, edge.folded) else { continue };
        if input.flipped[f] == input.flipped[g] {
            return Err(LayerError::new(
                vec![f, g],
                format!("crease {e} is folded but faces {f} and {g} face the same way"),
            ));
        }
        let Some((p, rev)) = arrangement.pair_index.get(f, g) else {
            return Err(LayerError::new(vec![f, g], format!("the faces of crease {e} do not overlap when folded")));
        };
        let f_above = match mv {
            Mv::Valley => input.flipped[f],
            Mv::Mountain => !input.flipped[f],
        };
        // Value 1: the pair's lower-numbered face lies above.
        let low_above = f_above != rev;
        out.push((p, if low_above { 1 } else { 2 }, e));
    }
    Ok(out)
}
