//! The Huzita–Justin axioms: every fold line that brings given points and lines of the plane onto each other
//! (1: through p1 and p2; 2: p1 onto p2; 3: l1 onto l2; 4: through p1 perpendicular to l1; 5: through p1, p2 onto
//! l1; 6: p1 onto l1 and p2 onto l2; 7: p1 onto l1, perpendicular to l2). Solutions come in one fixed order: by the
//! angle of the line's direction in [0°, 180°) from +x, then by its signed distance from the origin along the
//! normal (−sin, cos) of that direction.

use glam::DVec2;
use thiserror::Error;

use crate::geometry::cross2;
use crate::geometry::roots::{Roots, real_roots};
use crate::geometry::tolerance::{AXIOM_EPS, AXIOM_PARALLEL_SINE};

/// An infinite fold line: a point on it and its unit direction, pointing into the half-turn [0°, 180°).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldLine {
    /// The point of the line nearest the origin.
    pub point: DVec2,
    pub dir: DVec2,
}

/// Why an axiom gives no fold line.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum AxiomError {
    #[error("`axiom` must be 1 to 7 (got {0})")]
    Unknown(u64),
    #[error("axiom {axiom} takes {points} point(s) and {lines} line(s) (got {got_points} and {got_lines})")]
    Inputs { axiom: u8, points: usize, lines: usize, got_points: usize, got_lines: usize },
    #[error("the axiom's points and lines must be finite numbers")]
    NotFinite,
    #[error("line {0} of the axiom has its two points in one place: it has no direction")]
    NoDirection(usize),
    #[error("axiom {0} has no solution for these points and lines")]
    NoSolution(u8),
    #[error("axiom {0} has infinitely many solutions for these points and lines")]
    Infinite(u8),
    #[error("axiom {axiom} has {count} solution(s) here (0 to {}), not solution {solution}", count - 1)]
    NoSuchSolution { axiom: u8, solution: usize, count: usize },
}

impl FoldLine {
    /// The line through `point` along `dir` (not zero), in its canonical form.
    pub fn new(point: DVec2, dir: DVec2) -> Self {
        let mut dir = dir.normalize();
        if dir.y < 0.0 || (dir.y == 0.0 && dir.x < 0.0) {
            dir = -dir;
        }
        if dir.y.abs() < AXIOM_PARALLEL_SINE {
            dir = DVec2::X;
        }
        Self { point: point - dir * point.dot(dir), dir }
    }

    /// The line through `a` and `b` (distinct).
    pub fn through(a: DVec2, b: DVec2) -> Self {
        Self::new(a, b - a)
    }

    /// The line that folds `a` onto `b` (distinct): their perpendicular bisector.
    pub fn bisector(a: DVec2, b: DVec2) -> Self {
        Self::new((a + b) * 0.5, (b - a).perp())
    }

    /// The direction's angle from +x, in [0, π).
    pub fn angle(&self) -> f64 {
        self.dir.y.atan2(self.dir.x)
    }

    /// Signed distance from the origin, along the normal `dir.perp()`.
    pub fn offset(&self) -> f64 {
        self.point.dot(self.dir.perp())
    }

    /// Where folding along the line takes `p`.
    pub fn reflect(&self, p: DVec2) -> DVec2 {
        let n = self.dir.perp();
        p - n * (2.0 * (p - self.point).dot(n))
    }

    /// Distance from `p` to the line.
    pub fn distance(&self, p: DVec2) -> f64 {
        (p - self.point).dot(self.dir.perp()).abs()
    }

    fn same(&self, other: &FoldLine, eps: f64) -> bool {
        cross2(self.dir, other.dir).abs() < AXIOM_PARALLEL_SINE && self.distance(other.point) < eps
    }
}

/// How many points and lines axiom `n` takes.
pub fn axiom_inputs(axiom: u8) -> Option<(usize, usize)> {
    Some(match axiom {
        1 | 2 => (2, 0),
        3 => (0, 2),
        4 => (1, 1),
        5 => (2, 1),
        6 => (2, 2),
        7 => (1, 2),
        _ => return None,
    })
}

/// Solution `solution` (in the module's order) of axiom `axiom`, lengths to tolerance `eps`.
pub fn axiom_fold(
    axiom: u64,
    points: &[DVec2],
    lines: &[[DVec2; 2]],
    solution: usize,
    eps: f64,
) -> Result<FoldLine, AxiomError> {
    let all = axiom_folds(axiom, points, lines, eps)?;
    let count = all.len();
    all.get(solution).copied().ok_or(AxiomError::NoSuchSolution { axiom: axiom as u8, solution, count })
}

/// Every fold line of axiom `axiom` for these points and lines (at least one), in the module's order; lengths to
/// tolerance `eps`.
pub fn axiom_folds(axiom: u64, points: &[DVec2], lines: &[[DVec2; 2]], eps: f64) -> Result<Vec<FoldLine>, AxiomError> {
    let n = u8::try_from(axiom).ok().filter(|n| axiom_inputs(*n).is_some()).ok_or(AxiomError::Unknown(axiom))?;
    let (want_points, want_lines) = axiom_inputs(n).unwrap_or_default();
    if points.len() != want_points || lines.len() != want_lines {
        return Err(AxiomError::Inputs {
            axiom: n,
            points: want_points,
            lines: want_lines,
            got_points: points.len(),
            got_lines: lines.len(),
        });
    }
    if !points.iter().chain(lines.iter().flatten()).all(|p| p.is_finite()) {
        return Err(AxiomError::NotFinite);
    }
    let mut ls = Vec::new();
    for (i, [a, b]) in lines.iter().enumerate() {
        if (*b - *a).length() < eps {
            return Err(AxiomError::NoDirection(i + 1));
        }
        ls.push(FoldLine::through(*a, *b));
    }
    let p = points;
    let found = match n {
        1 => axiom_1(p[0], p[1], eps),
        2 => axiom_2(p[0], p[1], eps),
        3 => axiom_3(ls[0], ls[1], eps),
        4 => Some(vec![FoldLine::new(p[0], ls[0].dir.perp())]),
        5 => axiom_5(p[0], p[1], ls[0], eps),
        6 => axiom_6(p[0], p[1], ls[0], ls[1], eps),
        _ => axiom_7(p[0], ls[0], ls[1], eps),
    };
    let mut found = found.ok_or(AxiomError::Infinite(n))?;
    if found.is_empty() {
        return Err(AxiomError::NoSolution(n));
    }
    found.sort_by(|a, b| a.angle().total_cmp(&b.angle()).then(a.offset().total_cmp(&b.offset())));
    let mut distinct: Vec<FoldLine> = Vec::new();
    for line in found {
        if !distinct.iter().any(|d| d.same(&line, eps)) {
            distinct.push(line);
        }
    }
    Ok(distinct)
}

// Each axiom: `None` for infinitely many solutions, else every solution (perhaps none, perhaps repeated).

fn axiom_1(p1: DVec2, p2: DVec2, eps: f64) -> Option<Vec<FoldLine>> {
    ((p2 - p1).length() >= eps).then(|| vec![FoldLine::through(p1, p2)])
}

fn axiom_2(p1: DVec2, p2: DVec2, eps: f64) -> Option<Vec<FoldLine>> {
    ((p2 - p1).length() >= eps).then(|| vec![FoldLine::bisector(p1, p2)])
}

fn axiom_3(l1: FoldLine, l2: FoldLine, eps: f64) -> Option<Vec<FoldLine>> {
    let sine = cross2(l1.dir, l2.dir);
    if sine.abs() < AXIOM_PARALLEL_SINE {
        let gap = l1.distance(l2.point);
        if gap < eps {
            return None;
        }
        let across = l2.point - l1.point;
        let foot = l1.point + l1.dir.perp() * across.dot(l1.dir.perp());
        return Some(vec![FoldLine::new((l1.point + foot) * 0.5, l1.dir)]);
    }
    // Where they cross: l1.point + s l1.dir lies on l2.
    let s = cross2(l2.point - l1.point, l2.dir) / sine;
    let meet = l1.point + l1.dir * s;
    Some(vec![FoldLine::new(meet, l1.dir + l2.dir), FoldLine::new(meet, l1.dir - l2.dir)])
}

/// Lines through `p1` that fold `p2` onto `l1`: `p2` lands where the circle about `p1` through `p2` meets `l1`.
fn axiom_5(p1: DVec2, p2: DVec2, l1: FoldLine, eps: f64) -> Option<Vec<FoldLine>> {
    let radius = (p2 - p1).length();
    if radius < eps {
        return if l1.distance(p1) < eps { None } else { Some(Vec::new()) };
    }
    let foot = l1.point + l1.dir * (p1 - l1.point).dot(l1.dir);
    let reach = (foot - p1).length();
    let landings = if (reach - radius).abs() < eps {
        vec![foot]
    } else if reach > radius {
        Vec::new()
    } else {
        let half = (radius * radius - reach * reach).sqrt();
        vec![foot - l1.dir * half, foot + l1.dir * half]
    };
    Some(
        landings
            .into_iter()
            .map(|q| if (q - p2).length() < eps { FoldLine::through(p1, p2) } else { FoldLine::bisector(p2, q) })
            .collect(),
    )
}

/// Lines that fold `p1` onto `l1` and `p2` onto `l2`: the common tangents of two parabolas, a cubic.
///
/// Where `p1` lands on `l1`, `q = p1 + h + t d` (`h` from `p1` to its foot on `l1`, `d` along `l1`), the fold is
/// the bisector of `p1` and `q`; `p2` folds onto `l2` where
/// `k |v|² − 2 (w·v) (v × d2) = 0` with `v = q − p1`, `w = p2 − p1 − v/2`, `k = (p2 − a2) × d2`: cubic in `t`.
/// A root with `q = p1` (when `p1` lies on `l1`) stands for the folds through `p1`, which axiom 5 finds.
fn axiom_6(p1: DVec2, p2: DVec2, l1: FoldLine, l2: FoldLine, eps: f64) -> Option<Vec<FoldLine>> {
    // Work in units of the problem's size, with p1 at the origin, so the cubic's coefficients are of one scale.
    let unit = [(p2 - p1).length(), l1.distance(p1), l2.distance(p2), l2.distance(p1), eps]
        .into_iter()
        .fold(0.0_f64, f64::max);
    let to_local = |p: DVec2| (p - p1) / unit;
    let (d1, d2) = (l1.dir, l2.dir);
    let a1 = to_local(l1.point);
    let h = a1 - d1 * a1.dot(d1);
    let pp = to_local(p2);
    let k = cross2(pp - to_local(l2.point), d2);
    let alpha = pp.dot(h) - 0.5 * h.length_squared();
    let beta = pp.dot(d1);
    let c12 = cross2(d1, d2);
    let ch = cross2(h, d2);
    let cubic =
        [k * h.length_squared() - 2.0 * alpha * ch, -2.0 * (alpha * c12 + beta * ch), k + ch - 2.0 * beta * c12, c12];
    let roots = match real_roots(&cubic) {
        Roots::Some(roots) => roots,
        Roots::Everywhere => return None,
    };
    let mut found = Vec::new();
    let local_eps = eps / unit;
    for t in roots {
        let v = h + d1 * t;
        if v.length() < local_eps {
            continue;
        }
        let q = p1 + v * unit;
        found.push(FoldLine::bisector(p1, q));
    }
    if l1.distance(p1) < eps {
        found.extend(axiom_5(p1, p2, l2, eps)?);
    }
    // Rounding grows with the problem's size, which may exceed the sheet's.
    let check = eps.max(AXIOM_EPS * unit);
    let landed = |line: &FoldLine| l1.distance(line.reflect(p1)) < check && l2.distance(line.reflect(p2)) < check;
    found.retain(landed);
    Some(found)
}

/// The line perpendicular to `l2` that folds `p1` onto `l1`: `p1` moves along `l2`'s direction.
fn axiom_7(p1: DVec2, l1: FoldLine, l2: FoldLine, eps: f64) -> Option<Vec<FoldLine>> {
    let sine = cross2(l2.dir, l1.dir);
    if sine.abs() < AXIOM_PARALLEL_SINE {
        return if l1.distance(p1) < eps { None } else { Some(Vec::new()) };
    }
    let s = -cross2(p1 - l1.point, l1.dir) / sine;
    let q = p1 + l2.dir * s;
    Some(vec![if s.abs() < eps { FoldLine::new(p1, l2.dir.perp()) } else { FoldLine::bisector(p1, q) }])
}
