//! Faces grouped by the plane they lie in, so that a vertex can be cleared of a whole stack with one plane
//! distance instead of one per layer.
//!
//! The groups are found again with the near pairs (faces whose planes agree to a fine grid share a group); every
//! step then measures how far each group's faces have come from its first face's plane (the *slack*). A point
//! whose distance to that plane, give or take the slack, rules out every face of the group (in the plane then and
//! now, or clear of it on one side by more than the thickness) skips the group whole. Nothing depends on the
//! grouping being good: a group whose faces drift apart only grows its slack until its points are tested face by
//! face, exactly as without groups.

use glam::DVec3;

use super::faces::Plane;
use crate::geometry::tolerance::{NORMAL_GRID, OFFSET_GRID};

/// A group's plane at one time: its first face's (oriented as that face), and how far its faces are from it.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct GroupPlane {
    plane: Plane,
    /// The largest difference between a member's oriented normal and this one's (`|·|₁`, which bounds the length).
    normal_slack: f64,
    /// The largest difference between a member's oriented offset and this one's (sheet units).
    offset_slack: f64,
}

impl GroupPlane {
    /// The distance of `p` from the plane, and a bound on how much any member's (oriented) distance differs from it
    /// (`|p|₁` bounds `|p|` without a square root).
    fn distance(&self, p: DVec3) -> (f64, f64) {
        (self.plane.distance(p), self.normal_slack * p.abs().element_sum() + self.offset_slack)
    }
}

/// Where a point lies against every face of a group, then and now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Clear {
    /// Within the stack tolerance of every face's plane at the start of the step and now.
    InPlane,
    /// On one side of every face (±1 along the group's first face) by more than the tolerance at the start, and by
    /// at least the thickness now.
    Beside(i8),
    /// Neither: the faces must be tested one by one.
    No,
}

/// The plane groups of a contact's faces.
#[derive(Clone, Debug, Default)]
pub(super) struct PlaneGroups {
    /// Per face: its group.
    pub(super) of: Vec<u32>,
    /// Per face: +1 when its normal points as its group's first face's does, else -1.
    sign: Vec<f64>,
    /// Per group: its first face.
    first: Vec<u32>,
    /// Per group: its plane at the start of the step and now.
    start: Vec<GroupPlane>,
    now: Vec<GroupPlane>,
    /// Per group: whether one of its faces moved in the step.
    pub(super) moved: Vec<bool>,
    /// Per group: how often its slack grew in this step (a point's answer before that is stale).
    widened: Vec<u32>,
    /// The steps measured so far (answers from earlier steps are stale).
    steps: u32,
    /// Per vertex: its last answer, with the group, the step and the group's `widened` it was given for (a vertex's
    /// answer serves every edge of it).
    answers: Vec<Answer>,
}

/// A vertex's last [`Clear`], and what it was given for.
#[derive(Clone, Copy, Debug)]
struct Answer {
    group: u32,
    step: u32,
    widened: u32,
    clear: Clear,
}

impl PlaneGroups {
    /// Groups the faces by their `planes`; `coplanar` is the stack tolerance (sheet units).
    pub(super) fn regroup(&mut self, planes: &[Plane], coplanar: f64) {
        let key = |p: &Plane| {
            // Oriented as `upper_side` would: the first clearly non-zero component positive.
            let s = [p.normal.z, p.normal.y, p.normal.x].into_iter().find(|c| c.abs() > NORMAL_GRID).unwrap_or(1.0);
            let s = if s < 0.0 { -1.0 } else { 1.0 };
            let q = |x: f64, grid: f64| (x * s / grid).round() as i64;
            let n = p.normal;
            ([q(n.x, NORMAL_GRID), q(n.y, NORMAL_GRID), q(n.z, NORMAL_GRID), q(p.offset, OFFSET_GRID * coplanar)], s)
        };
        let keys: Vec<([i64; 4], f64)> = planes.iter().map(key).collect();
        let mut order: Vec<u32> = (0..planes.len() as u32).collect();
        order.sort_by_key(|&f| (keys[f as usize].0, f));
        self.of.resize(planes.len(), 0);
        self.sign.resize(planes.len(), 1.0);
        self.first.clear();
        for (k, &f) in order.iter().enumerate() {
            let f = f as usize;
            if k == 0 || keys[order[k - 1] as usize].0 != keys[f].0 {
                self.first.push(f as u32);
            }
            self.of[f] = (self.first.len() - 1) as u32;
            // A face without area has no side: its own group's key is all zeros, sign +1.
            self.sign[f] = keys[f].1 * keys[self.first[self.of[f] as usize] as usize].1;
        }
    }

    /// Measures every group's plane and slack from the faces' `planes` now and at the start of the step; `moved`
    /// says which faces moved.
    pub(super) fn refit(&mut self, start: &[Plane], now: &[Plane], moved: &[bool]) {
        let groups = self.first.len();
        let lead =
            |planes: &[Plane], g: usize| GroupPlane { plane: planes[self.first[g] as usize], ..Default::default() };
        self.start = (0..groups).map(|g| lead(start, g)).collect();
        self.now = (0..groups).map(|g| lead(now, g)).collect();
        self.moved.clear();
        self.moved.resize(groups, false);
        self.widened.clear();
        self.widened.resize(groups, 0);
        self.steps = self.steps.wrapping_add(1);
        for f in 0..self.of.len() {
            let (g, s) = (self.of[f] as usize, self.sign[f]);
            self.moved[g] |= moved[f];
            for (group, plane) in [(&mut self.start[g], start[f]), (&mut self.now[g], now[f])] {
                group.normal_slack =
                    group.normal_slack.max((plane.normal * s - group.plane.normal).abs().element_sum());
                group.offset_slack = group.offset_slack.max((plane.offset * s - group.plane.offset).abs());
            }
        }
    }

    /// After a face was put back mid-pass: its group's slack grows to hold its new plane.
    pub(super) fn widen(&mut self, f: usize, now: Plane) {
        let (g, s) = (self.of[f] as usize, self.sign[f]);
        let group = &mut self.now[g];
        group.normal_slack = group.normal_slack.max((now.normal * s - group.plane.normal).abs().element_sum());
        group.offset_slack = group.offset_slack.max((now.offset * s - group.plane.offset).abs());
        self.moved[g] = true;
        self.widened[g] += 1;
    }

    /// [`PlaneGroups::clear`] for vertex `v` (at `p0` when the step began, at `p` now), remembered until the step
    /// ends, the group's slack grows or the vertex is moved ([`PlaneGroups::forget`]).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn clear_vertex(
        &mut self,
        v: usize,
        g: usize,
        p: DVec3,
        p0: DVec3,
        coplanar: f64,
        thickness: f64,
    ) -> Clear {
        if self.answers.len() <= v {
            self.answers.resize(v + 1, Answer { group: u32::MAX, step: 0, widened: 0, clear: Clear::No });
        }
        let a = self.answers[v];
        if a.group == g as u32 && a.step == self.steps && a.widened == self.widened[g] {
            return a.clear;
        }
        let clear = self.clear(g, p, p0, coplanar, thickness);
        self.answers[v] = Answer { group: g as u32, step: self.steps, widened: self.widened[g], clear };
        clear
    }

    /// Vertex `v` was moved: its remembered answer is stale.
    pub(super) fn forget(&mut self, v: usize) {
        if let Some(a) = self.answers.get_mut(v) {
            a.group = u32::MAX;
        }
    }

    /// Where a point, at `p0` when the step began and at `p` now, lies against every face of group `g`.
    pub(super) fn clear(&self, g: usize, p: DVec3, p0: DVec3, coplanar: f64, thickness: f64) -> Clear {
        let ((d, e), (d0, e0)) = (self.now[g].distance(p), self.start[g].distance(p0));
        classify((d, e), (d0, e0), coplanar, thickness)
    }
}

/// Where a point lies against a plane: at distance `d` now and `d0` at the start of the step, each give or take its
/// slack. [`Clear::InPlane`] and [`Clear::Beside`] are the cases in which no face within the slack can push it.
pub(super) fn classify((d, e): (f64, f64), (d0, e0): (f64, f64), coplanar: f64, thickness: f64) -> Clear {
    if d.abs() + e <= coplanar && d0.abs() + e0 <= coplanar {
        Clear::InPlane
    } else if d0.abs() > e0 + coplanar && d * d0 > 0.0 && d.abs() - e >= thickness {
        Clear::Beside(if d > 0.0 { 1 } else { -1 })
    } else {
        Clear::No
    }
}
