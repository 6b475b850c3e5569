//! Edges through faces during a drag: the vertex projection keeps vertices out of faces, but an edge can cut
//! across a face while both its ends stay beside it (a flap's edge swung across the corner of a layer). This pass,
//! run after [`Contact::project`] in each step of a drag, finds an edge that cuts through a face now and did not at
//! the start of the step, and pushes its ends along the face's normal until it is clear.
//!
//! As for vertices, the start of the step is read against the face as it lies now, so only edges with an end that
//! moved are tested; a face that moves onto a still edge is left to that face's own edges and vertices.
//! The faces near each edge are listed as for vertices ([`super::near`]); the pass costs about twice the vertex
//! projection (edges have longer boxes than points), which is why it runs only while dragging.

use glam::DVec3;

use super::bvh::Aabb;
use super::project::Contact;

impl Contact {
    /// One edge pass over `positions` (`start`: the positions when the step began; `fixed` vertices do not move):
    /// pushes the free ends of every moved edge that came to cut through a face it shares no corner with back to
    /// one side of it. Returns how many ends were pushed.
    pub fn project_edges(&mut self, positions: &mut [DVec3], start: &[DVec3], fixed: &[bool]) -> usize {
        let moved = |v: u32| positions[v as usize] != start[v as usize];
        if !self.edges.iter().any(|&[a, b]| moved(a) || moved(b)) {
            return 0;
        }
        self.refit(positions);
        if !self.edge_near.covers(positions, start) {
            self.rebuild_edge_near(positions, start);
        }
        let mut pushed = 0;
        for k in 0..self.edges.len() {
            let [a, b] = self.edges[k].map(|v| v as usize);
            let still = positions[a] == start[a] && positions[b] == start[b];
            if !(still || fixed[a] && fixed[b]) {
                pushed += self.project_edge(k, [a, b], positions, start, fixed);
            }
        }
        pushed
    }

    fn rebuild_edge_near(&mut self, positions: &[DVec3], start: &[DVec3]) {
        self.bvh.refit(&self.boxes);
        let mut near = std::mem::take(&mut self.edge_near);
        let paths = self
            .edges
            .iter()
            .map(|e| Aabb::around(e.iter().flat_map(|&v| [positions[v as usize], start[v as usize]]), 0.0));
        let own = |k: usize, f: usize| self.edges[k].iter().any(|&v| self.is_corner(v as usize, f));
        near.rebuild(positions, paths, &self.bvh, &self.boxes, own, |_, _| 0.0);
        self.edge_near = near;
    }

    /// Tests edge `k` (its `ends`) against the faces near it; returns how many of its ends were pushed.
    fn project_edge(
        &mut self,
        k: usize,
        ends: [usize; 2],
        positions: &mut [DVec3],
        start: &[DVec3],
        fixed: &[bool],
    ) -> usize {
        let run = self.edge_near.run(k);
        let (mut pushed, mut next) = (0, run.start);
        while let Some(entry) = self.first_straddled(next..run.end, ends.map(|v| positions[v])) {
            next = entry + 1;
            let f = self.edge_near.face(entry);
            if !self.cuts(f, ends.map(|v| positions[v]), positions) || self.cuts(f, ends.map(|v| start[v]), positions) {
                continue; // clear now, or through already when the step began (not this step's doing)
            }
            pushed += self.push_edge_out(f, ends, positions, start, fixed);
        }
        pushed
    }

    /// The first of `entries` whose face's plane has the segment `ends` more than the stack tolerance on either
    /// side: the hot loop of the pass (two plane distances per pair).
    fn first_straddled(&self, entries: std::ops::Range<usize>, ends: [DVec3; 2]) -> Option<usize> {
        let coplanar = self.coplanar;
        let k = self.edge_near.faces(entries.clone()).iter().position(|&f| {
            let plane = &self.planes[f as usize];
            let (d, e) = (plane.distance(ends[0]), plane.distance(ends[1]));
            (d > coplanar && e < -coplanar) || (d < -coplanar && e > coplanar)
        })?;
        Some(entries.start + k)
    }

    /// Whether the segment `ends` cuts through face `f`: its ends lie more than the stack tolerance on either side
    /// of the face's plane, and the point where it meets the plane lies inside the face.
    fn cuts(&self, f: usize, ends: [DVec3; 2], positions: &[DVec3]) -> bool {
        let plane = self.planes[f];
        let [d, e] = ends.map(|p| plane.distance(p));
        if plane.normal == DVec3::ZERO
            || d.abs() <= self.coplanar
            || e.abs() <= self.coplanar
            || d.signum() == e.signum()
        {
            return false;
        }
        let meet = ends[0].lerp(ends[1], d / (d - e));
        self.strictly_inside(f, meet, plane.normal, positions)
    }

    /// Whether `p` (in the plane of face `f`, normal `n`) lies inside the face, off its outline.
    fn strictly_inside(&self, f: usize, p: DVec3, n: DVec3, positions: &[DVec3]) -> bool {
        let verts = self.face(f);
        let k = verts.len();
        (0..k).all(|i| {
            let (a, b) = (positions[verts[i] as usize], positions[verts[(i + 1) % k] as usize]);
            (b - a).cross(p - a).dot(n) > 0.0
        })
    }

    /// Pushes the free ends of an edge that cuts face `f` to one side of its plane: the side both ends were on
    /// when the step began, else the side of the end now farther from the plane. An end that began on that side
    /// keeps its clearance then (at most the thickness); one that began elsewhere is left a thickness clear.
    fn push_edge_out(
        &mut self,
        f: usize,
        ends: [usize; 2],
        positions: &mut [DVec3],
        start: &[DVec3],
        fixed: &[bool],
    ) -> usize {
        let plane = self.planes[f];
        let [d0, e0] = ends.map(|v| plane.distance(start[v]));
        let [d, e] = ends.map(|v| plane.distance(positions[v]));
        let side = if d0.abs() > self.coplanar && e0.abs() > self.coplanar && d0.signum() == e0.signum() {
            d0.signum()
        } else if d.abs() >= e.abs() {
            d.signum()
        } else {
            e.signum()
        };
        let mut pushed = 0;
        for v in ends.into_iter().filter(|&v| !fixed[v]) {
            let (now, began) = (side * plane.distance(positions[v]), side * plane.distance(start[v]));
            let clearance = if began > self.coplanar { self.thickness.min(began) } else { self.thickness };
            if now < clearance - self.coplanar {
                positions[v] += plane.normal * (side * (clearance - now));
                self.moved_corner(v, positions[v]);
                pushed += 1;
            }
        }
        pushed
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use crate::contact::Contact;
    use crate::{Document, Layers, Mesh, Op, PaperSpec};

    /// A sheet creased at y = 0.5 and 0.75 with the top strip folded down onto the middle one: the lower half
    /// (y < 0.5) shares no corner with the folded strip, whose free edge lies along the lower half's top edge.
    fn strip_beside_the_lower_half() -> Mesh {
        let mut doc = Document::new(PaperSpec::default()).expect("square");
        for y in [0.5, 0.75] {
            doc.apply(Op::Crease { from: [-0.1, y], to: [1.1, y], layers: Layers::All }).expect("crease");
        }
        let axis = Some([[0.0, 0.75], [1.0, 0.75]]);
        doc.apply(Op::Fold { at: [0.5, 0.9], angle: 180.0, axis, layers: Layers::Top, unfold: false }).expect("fold");
        doc.model().mesh.clone()
    }

    /// Moves the strip's free corners (sheet y = 1) to `left` and `right` (world).
    fn move_free_corners(mesh: &Mesh, positions: &mut [DVec3], left: DVec3, right: DVec3) {
        for (v, vertex) in mesh.vertices() {
            if (vertex.sheet.y - 1.0).abs() < 1e-9 {
                positions[v.index()] = if vertex.sheet.x < 0.5 { left } else { right };
            }
        }
    }

    /// Whether the strip's free edge (its corners beyond the sheet's sides) meets the plane z = 0 inside the lower
    /// half, [0, 1] × [0, 0.5].
    fn free_edge_cuts_the_lower_half(positions: &[DVec3]) -> bool {
        let (Some(l), Some(r)) = (positions.iter().find(|p| p.x < -0.1), positions.iter().find(|p| p.x > 1.1)) else {
            return false;
        };
        if l.z.signum() == r.z.signum() {
            return false;
        }
        let meet = l.lerp(*r, l.z / (l.z - r.z));
        (0.0..=1.0).contains(&meet.x) && (0.0..=0.5).contains(&meet.y)
    }

    #[test]
    fn an_edge_swung_across_a_face_with_both_ends_beside_it_is_pushed_clear() {
        // The strip's free edge swings down across the lower half with its ends beyond the sheet's sides: no
        // vertex comes over the lower half, so only the edge pass sees it.
        let mesh = strip_beside_the_lower_half();
        let mut contact = Contact::new(&mesh, 0.001).expect("stacked");
        let start = mesh.world_positions();
        let mut positions = start.clone();
        move_free_corners(&mesh, &mut positions, DVec3::new(-0.2, 0.4, 0.08), DVec3::new(1.2, 0.4, -0.03));
        let fixed = vec![false; positions.len()];
        assert_eq!(contact.project(&mut positions, &start, &fixed), 0, "no vertex passed through a face");
        assert!(free_edge_cuts_the_lower_half(&positions), "the free edge cuts the lower half");
        assert_eq!(contact.project_edges(&mut positions, &start, &fixed), 1, "the lower end is lifted");
        assert!(!free_edge_cuts_the_lower_half(&positions));
        let right = positions.iter().find(|p| p.x > 1.1).expect("right corner");
        assert!((right.z - 0.001).abs() < 1e-12, "a thickness above the lower half's plane: {right}");
    }

    #[test]
    fn an_edge_that_stays_beside_a_face_is_left_alone() {
        let mesh = strip_beside_the_lower_half();
        let mut contact = Contact::new(&mesh, 0.001).expect("stacked");
        let start = mesh.world_positions();
        let mut positions = start.clone();
        // Both ends beyond the sheet's sides on either side of its plane, the edge passing beside it (y = -0.2).
        move_free_corners(&mesh, &mut positions, DVec3::new(-0.2, -0.2, 0.08), DVec3::new(1.2, -0.2, -0.03));
        let before = positions.clone();
        assert_eq!(contact.project_edges(&mut positions, &start, &vec![false; start.len()]), 0);
        assert_eq!(positions, before);
    }
}
