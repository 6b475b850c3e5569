//! Two plane segments: whether they touch (exactly), and where they cross inside both (with a tolerance).

use glam::DVec2;

use super::lines::cross2;

/// Whether the segments `a`-`b` and `c`-`d` share a point: they cross, one ends on the other, or they overlap.
/// Exact (no tolerance): collinear overlap is tested with exact zero cross products.
pub fn segments_touch(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (d1, d2) = (cross2(b - a, c - a), cross2(b - a, d - a));
    let (d3, d4) = (cross2(d - c, a - c), cross2(d - c, b - c));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    let on = |p: DVec2, q: DVec2, r: DVec2| {
        cross2(q - p, r - p) == 0.0
            && r.x >= p.x.min(q.x)
            && r.x <= p.x.max(q.x)
            && r.y >= p.y.min(q.y)
            && r.y <= p.y.max(q.y)
    };
    on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b)
}

/// Where the segments `a`-`b` and `c`-`d` cross at a point inside both: each one's ends lie farther than `eps` (a
/// length) from the other's line, on opposite sides (an end nearer than that is a T-junction or a shared end, for
/// an end-on-segment test to find; this also keeps two nearly collinear segments that share an end from "crossing"
/// at a rounding-noise point). Returns the crossing's parameter along `a`-`b` and the point.
pub fn proper_crossing(a: DVec2, b: DVec2, c: DVec2, d: DVec2, eps: f64) -> Option<(f64, DVec2)> {
    let (u, w) = (b - a, d - c);
    let (lu, lw) = (u.length(), w.length());
    let (ca, da) = (cross2(u, c - a) / lu, cross2(u, d - a) / lu);
    let (ac, bc) = (cross2(w, a - c) / lw, cross2(w, b - c) / lw);
    let apart = |x: f64, y: f64| x.abs() > eps && y.abs() > eps && (x > 0.0) != (y > 0.0);
    if !apart(ca, da) || !apart(ac, bc) {
        return None;
    }
    let t = ac / (ac - bc);
    Some((t, a + u * t))
}

/// Where the segments `a`-`b` and `c`-`d` meet, ends included: a crossing whose parameter along each lies within
/// `slack` (a fraction of its length) of `0..=1`, so a line through an end still meets (unlike
/// [`proper_crossing`]); `None` for parallel segments.
pub fn closed_crossing(a: DVec2, b: DVec2, c: DVec2, d: DVec2, slack: f64) -> Option<DVec2> {
    let (r, s) = (b - a, d - c);
    let denom = cross2(r, s);
    if denom.abs() <= f64::EPSILON * r.length() * s.length() {
        return None;
    }
    let (t, u) = (cross2(c - a, s) / denom, cross2(c - a, r) / denom);
    let within = |x: f64| (-slack..=1.0 + slack).contains(&x);
    (within(t) && within(u)).then(|| a + r * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_x_crosses_inside_and_a_t_junction_does_not_cross_but_touches() {
        let (a, b) = (DVec2::ZERO, DVec2::new(2.0, 0.0));
        let (t, p) = proper_crossing(a, b, DVec2::new(1.0, -1.0), DVec2::new(1.0, 1.0), 1e-9).expect("crosses");
        assert!((t - 0.5).abs() < 1e-15 && (p - DVec2::new(1.0, 0.0)).length() < 1e-15);
        let (c, d) = (DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0));
        assert_eq!(proper_crossing(a, b, c, d, 1e-9), None);
        assert!(segments_touch(a, b, c, d));
        assert!(!segments_touch(a, b, DVec2::new(3.0, -1.0), DVec2::new(3.0, 1.0)));
        // Ends included: the T-junction meets, a segment short of the line does not, parallels never.
        assert_eq!(closed_crossing(a, b, c, d, 1e-9), Some(DVec2::new(1.0, 0.0)));
        assert_eq!(closed_crossing(a, b, DVec2::new(1.0, 0.5), d, 1e-9), None);
        assert_eq!(closed_crossing(a, b, DVec2::new(0.0, 1.0), DVec2::new(2.0, 1.0), 1e-9), None);
    }
}
