//! Solving the constraints: seeds, unit propagation with a trail, components by union-find, and a depth-first
//! search per component that tries the preferred value first and counts the states.

use super::arrangement::Arrangement;
use super::constraints::{Entry, System, tables};
use super::{LayerError, LayerOrder, Solution, SolveOptions};

/// Why a pair holds its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reason {
    /// An M/V crease (its edge).
    Crease(u32),
    /// The caller's `fixed` list.
    Fixed,
    /// A guess of the search.
    Guess,
    /// Implied by a constraint.
    Constraint(u32),
}

/// The assignment being built, with its trail for undoing.
struct State<'a> {
    system: &'a System,
    pair_faces: &'a [(usize, usize)],
    values: Vec<u8>,
    reasons: Vec<Reason>,
    trail: Vec<u32>,
    queue: Vec<u32>,
    /// The faces of the first conflict met since this was last cleared.
    conflict: Option<Vec<usize>>,
}

impl<'a> State<'a> {
    fn new(system: &'a System, pair_faces: &'a [(usize, usize)]) -> Self {
        let n = pair_faces.len();
        Self {
            system,
            pair_faces,
            values: vec![0; n],
            reasons: vec![Reason::Guess; n],
            trail: Vec::new(),
            queue: Vec::new(),
            conflict: None,
        }
    }

    /// Sets pair p to v (1: its lower face above, 2: below); false when it already holds the other value.
    fn assign(&mut self, p: usize, v: u8, reason: Reason) -> bool {
        match self.values[p] {
            0 => {
                self.values[p] = v;
                self.reasons[p] = reason;
                self.trail.push(p as u32);
                self.queue.push(p as u32);
                true
            }
            w => w == v,
        }
    }

    /// The state index of constraint c in its table (digit j = slot j's value in the constraint's orientation).
    #[inline]
    fn state_of(&self, c: usize) -> usize {
        let mut index = 0;
        let mut scale = 1;
        for &d in self.system.slots(c) {
            let v = self.values[(d >> 1) as usize];
            let v = if d & 1 == 1 && v != 0 { 3 - v } else { v };
            index += v as usize * scale;
            scale *= 3;
        }
        index
    }

    /// Unit propagation over the queue; false on a conflict (the queue is then empty).
    fn propagate(&mut self) -> bool {
        let t = tables();
        let system = self.system;
        while let Some(p) = self.queue.pop() {
            for &c in system.constraints_of(p as usize) {
                let c = c as usize;
                let table = &t[system.kinds[c] as usize];
                match table.entries[self.state_of(c)] {
                    Entry::Open | Entry::Satisfied => {}
                    Entry::Conflict => {
                        self.note_conflict(c);
                        self.queue.clear();
                        return false;
                    }
                    Entry::Implied(start, end) => {
                        for &(slot, val) in &table.implied[start as usize..end as usize] {
                            let d = system.slots(c)[slot as usize];
                            let v = if d & 1 == 1 { 3 - val } else { val };
                            if !self.assign((d >> 1) as usize, v, Reason::Constraint(c as u32)) {
                                self.note_conflict(c);
                                self.queue.clear();
                                return false;
                            }
                        }
                    }
                }
            }
        }
        true
    }

    /// Remembers the faces of a conflict: the constraint's own and those of whatever set its pairs.
    fn note_conflict(&mut self, c: usize) {
        if self.conflict.is_some() {
            return;
        }
        let system = self.system;
        let kind = system.kinds[c];
        let mut faces: Vec<usize> = system.faces[c][..kind.arity()].iter().map(|&f| f as usize).collect();
        for &d in system.slots(c) {
            let p = (d >> 1) as usize;
            if self.values[p] == 0 {
                continue;
            }
            match self.reasons[p] {
                Reason::Constraint(d) => {
                    let d = d as usize;
                    faces.extend(system.faces[d][..system.kinds[d].arity()].iter().map(|&f| f as usize));
                }
                _ => faces.extend([self.pair_faces[p].0, self.pair_faces[p].1]),
            }
        }
        faces.sort_unstable();
        faces.dedup();
        self.conflict = Some(faces);
    }

    fn undo(&mut self, mark: usize) {
        while self.trail.len() > mark {
            if let Some(p) = self.trail.pop() {
                self.values[p as usize] = 0;
            }
        }
    }

    /// Counts the states of one component (up to `max`), returning the count and the first state's values; with
    /// `all`, every state found is kept there too.
    fn search(
        &mut self,
        comp: &[usize],
        preferred: &[u8],
        max: usize,
        mut all: Option<&mut Vec<Vec<u8>>>,
    ) -> (usize, Option<Vec<u8>>) {
        struct Frame {
            at: usize,
            tried: u8,
            mark: usize,
        }
        let base = self.trail.len();
        let mut first: Option<Vec<u8>> = None;
        let mut count = 0usize;
        let mut stack: Vec<Frame> = Vec::new();
        let mut cursor = 0;
        'descend: loop {
            while cursor < comp.len() && self.values[comp[cursor]] != 0 {
                cursor += 1;
            }
            if cursor == comp.len() {
                count += 1;
                if first.is_none() || all.is_some() {
                    let values: Vec<u8> = comp.iter().map(|&p| self.values[p]).collect();
                    if let Some(all) = all.as_deref_mut() {
                        all.push(values.clone());
                    }
                    if first.is_none() {
                        first = Some(values);
                    }
                }
                if count >= max {
                    break;
                }
            } else {
                stack.push(Frame { at: cursor, tried: 0, mark: self.trail.len() });
            }
            // Try the next value of the deepest open choice.
            loop {
                let Some(top) = stack.last_mut() else { break 'descend };
                let (at, tried, mark) = (top.at, top.tried, top.mark);
                if tried == 2 {
                    stack.pop();
                    continue;
                }
                top.tried += 1;
                self.undo(mark);
                let p = comp[at];
                let v = if tried == 0 { preferred[at] } else { 3 - preferred[at] };
                if self.assign(p, v, Reason::Guess) && self.propagate() {
                    cursor = at + 1;
                    continue 'descend;
                }
            }
        }
        self.undo(base);
        self.queue.clear();
        (count, first)
    }
}

/// Every state of each component (the first is the preferred one), with the pairs of each component.
pub(crate) struct ComponentStates {
    pub pairs: Vec<Vec<usize>>,
    pub states: Vec<Vec<Vec<u8>>>,
}

/// Seeds, propagation, components and search over a built system; with `keep_all`, every state of each component
/// found while counting is kept.
pub(crate) fn solve_system(
    arrangement: &Arrangement,
    system: &System,
    options: &SolveOptions,
    keep_all: bool,
) -> Result<(Solution, Option<ComponentStates>), LayerError> {
    let pairs = &arrangement.pairs;
    let mut state = State::new(system, pairs);
    for &(p, v, e) in &system.seeds {
        if !state.assign(p, v, Reason::Crease(e as u32)) {
            let (f, g) = pairs[p];
            return Err(LayerError::new(vec![f, g], format!("creases disagree on the order of faces {f} and {g}")));
        }
    }
    for &(f, g, f_above) in options.fixed {
        let Some((p, rev)) = arrangement.pair_index.get(f, g) else {
            return Err(LayerError::new(vec![f, g], format!("faces {f} and {g} do not overlap, so cannot be fixed")));
        };
        let v = if f_above != rev { 1 } else { 2 };
        if !state.assign(p, v, Reason::Fixed) {
            return Err(LayerError::new(
                vec![f, g],
                format!("the order fixed for faces {f} and {g} contradicts a crease"),
            ));
        }
    }
    if !state.propagate() {
        let faces = state.conflict.take().unwrap_or_default();
        return Err(LayerError::new(faces, "no layer order: the creases and fixed pairs conflict"));
    }
    let components = components(&state, pairs.len());
    let max = options.max_states.max(1);
    let mut states = 1usize;
    let mut component_states = Vec::with_capacity(components.len());
    let mut kept: Vec<Vec<Vec<u8>>> = Vec::new();
    for comp in &components {
        let preferred: Vec<u8> = comp
            .iter()
            .map(|&p| {
                let (f, g) = pairs[p];
                if (options.prefer)(f, g).unwrap_or(true) { 1 } else { 2 }
            })
            .collect();
        state.conflict = None;
        let mut all = keep_all.then(Vec::new);
        let (count, first) = state.search(comp, &preferred, max, all.as_mut());
        if let Some(all) = all {
            kept.push(all);
        }
        let Some(first) = first else {
            let faces =
                state.conflict.take().unwrap_or_else(|| comp.iter().flat_map(|&p| [pairs[p].0, pairs[p].1]).collect());
            return Err(LayerError::new(faces, "no layer order: no stacking satisfies these faces"));
        };
        for (&p, v) in comp.iter().zip(first) {
            state.values[p] = v;
        }
        component_states.push(count);
        states = states.saturating_mul(count).min(max);
    }
    let order = LayerOrder { pairs: pairs.clone(), above: state.values.iter().map(|&v| v == 1).collect() };
    let solution = Solution { order, states, components: components.len(), component_states };
    Ok((solution, keep_all.then_some(ComponentStates { pairs: components, states: kept })))
}

/// The unknown pairs after propagation, grouped by the constraints that still bind them.
fn components(state: &State, n_pairs: usize) -> Vec<Vec<usize>> {
    let t = tables();
    let system = state.system;
    let mut parent: Vec<usize> = (0..n_pairs).collect();
    for c in 0..system.kinds.len() {
        let table = &t[system.kinds[c] as usize];
        if table.entries[state.state_of(c)] != Entry::Open {
            continue;
        }
        let mut root: Option<usize> = None;
        for &d in system.slots(c) {
            let p = (d >> 1) as usize;
            if state.values[p] != 0 {
                continue;
            }
            let r = find(&mut parent, p);
            match root {
                None => root = Some(r),
                Some(r0) if r0 != r => parent[r] = r0,
                _ => {}
            }
        }
    }
    let mut index = vec![usize::MAX; n_pairs];
    let mut out: Vec<Vec<usize>> = Vec::new();
    for p in 0..n_pairs {
        if state.values[p] != 0 {
            continue;
        }
        let r = find(&mut parent, p);
        if index[r] == usize::MAX {
            index[r] = out.len();
            out.push(Vec::new());
        }
        out[index[r]].push(p);
    }
    out
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}
