//! Points, vectors and lines over glam's f64 types: the plane cross product and distances to segments and lines.

use glam::{DVec2, DVec3};

/// The z component of the cross product of two plane vectors.
pub fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Distance from `p` to the segment `a`-`b`.
pub fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 { ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
    (a + d * t - p).length()
}

/// Distance from `p` to the infinite 3D line through `a` with unit direction `dir`.
pub fn line_distance3(p: DVec3, a: DVec3, dir: DVec3) -> f64 {
    let v = p - a;
    (v - dir * v.dot(dir)).length()
}
