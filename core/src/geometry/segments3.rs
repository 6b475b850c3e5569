//! Two segments in space (world space, sheet units): which side of each other they lie on, where their lines come
//! closest, and whether they crossed between two times.
//!
//! The side is the sign of `s = n · (c - a)` with `n` the unit normal of both directions, `(b - a) × (d - c)`: the
//! gap between the two lines along their common perpendicular. Two segments that pass through each other change
//! that sign at a moment when the closest points of their lines lie inside both segments.

use glam::DVec3;

use super::tolerance::PARALLEL_SINE;

/// The unit common normal of segments `a`-`b` and `c`-`d` (`(b - a) × (d - c)`, normalised); `None` when the sine
/// of their angle is at most `min_sine` (parallel, for [`PARALLEL_SINE`]).
pub fn common_normal(a: DVec3, b: DVec3, c: DVec3, d: DVec3, min_sine: f64) -> Option<DVec3> {
    let (u, w) = (b - a, d - c);
    let n = u.cross(w);
    (n.length() > min_sine * u.length() * w.length()).then(|| n.normalize())
}

/// The parameters (`t` along `a`→`b`, `r` along `c`→`d`) of the closest points of the two segments' lines; `None`
/// when they are parallel.
pub fn closest_params(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Option<(f64, f64)> {
    let (u, w, between) = (b - a, d - c, a - c);
    let (uu, uw, ww) = (u.dot(u), u.dot(w), w.dot(w));
    let den = uu * ww - uw * uw;
    if den <= PARALLEL_SINE * PARALLEL_SINE * uu * ww {
        return None;
    }
    let (ub, wb) = (u.dot(between), w.dot(between));
    Some(((uw * wb - ww * ub) / den, (uu * wb - uw * ub) / den))
}

/// Whether the closest points of the lines of `a`-`b` and `c`-`d` lie inside both segments, at least `margin` (a
/// length) from every end: a meeting at an end is a vertex touching an edge, which the vertex tests judge.
pub fn meet_inside(a: DVec3, b: DVec3, c: DVec3, d: DVec3, margin: f64) -> bool {
    let Some((t, r)) = closest_params(a, b, c, d) else { return false };
    let (mt, mr) = (margin / (b - a).length(), margin / (d - c).length());
    (mt..=1.0 - mt).contains(&t) && (mr..=1.0 - mr).contains(&r)
}

/// Whether segment `a`-`b` passed through segment `c`-`d` between two times (`then` and `now`, each the four ends
/// in that order, moving straight between them): their side changed by more than `eps` either way, and where it
/// changed (linearly interpolated) their lines met inside both segments.
pub fn crossed(then: [DVec3; 4], now: [DVec3; 4], eps: f64) -> bool {
    let Some(n) = common_normal(now[0], now[1], now[2], now[3], PARALLEL_SINE) else { return false };
    let (s0, s1) = (n.dot(then[2] - then[0]), n.dot(now[2] - now[0]));
    if !(s0 > eps && s1 < -eps || s0 < -eps && s1 > eps) {
        return false;
    }
    let tau = s0 / (s0 - s1);
    let at = |k: usize| then[k].lerp(now[k], tau);
    meet_inside(at(0), at(1), at(2), at(3), eps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_swept_through_another_crossed_it_and_one_swept_past_its_end_did_not() {
        let (c, d) = (DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, 1.0, 0.0));
        let bar = |z: f64, y: f64| [DVec3::new(-1.0, y, z), DVec3::new(1.0, y, z), c, d];
        assert!(crossed(bar(0.1, 0.0), bar(-0.1, 0.0), 1e-9), "down through the middle");
        assert!(!crossed(bar(0.1, 0.0), bar(0.05, 0.0), 1e-9), "came nearer, stayed above");
        assert!(!crossed(bar(0.1, 1.5), bar(-0.1, 1.5), 1e-9), "down beyond the end of c-d");
    }

    #[test]
    fn closest_params_of_crossing_lines_are_where_they_cross() {
        let (t, r) = closest_params(
            DVec3::ZERO,
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(1.0, -1.0, 2.0),
            DVec3::new(1.0, 3.0, 2.0),
        )
        .expect("not parallel");
        assert!((t - 0.25).abs() < 1e-12 && (r - 0.25).abs() < 1e-12, "{t} {r}");
        assert!(closest_params(DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Y + DVec3::X).is_none());
    }
}
