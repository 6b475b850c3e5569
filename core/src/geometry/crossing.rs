//! Whether two plane segments touch (cross, or meet at a point or along a piece).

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
