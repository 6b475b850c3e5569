//! Real roots of a polynomial of low degree, found robustly: the turning points (roots of the derivative) split the
//! line into monotone pieces, each piece with a change of sign holds one root (found by bisection), and a turning
//! point where the polynomial all but vanishes is a double root. Leading coefficients that are zero to rounding drop
//! the degree, so a cubic that degenerates to a quadratic or a line is solved as one.

use crate::geometry::tolerance::POLY_ROOT_EPS;

/// What the real roots of a polynomial are.
#[derive(Clone, Debug, PartialEq)]
pub enum Roots {
    /// These, ascending (each once).
    Some(Vec<f64>),
    /// The polynomial is zero everywhere.
    Everywhere,
}

/// The real roots of `coeffs[0] + coeffs[1] t + coeffs[2] t² + ...`.
pub fn real_roots(coeffs: &[f64]) -> Roots {
    let largest = coeffs.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return if largest == 0.0 { Roots::Everywhere } else { Roots::Some(Vec::new()) };
    }
    let mut poly: Vec<f64> = coeffs.iter().map(|c| c / largest).collect();
    while poly.last().is_some_and(|c| c.abs() < POLY_ROOT_EPS) {
        poly.pop();
    }
    Roots::Some(roots_of(&poly))
}

/// Roots of a polynomial whose leading coefficient is not zero.
fn roots_of(poly: &[f64]) -> Vec<f64> {
    match poly.len() {
        0 | 1 => return Vec::new(),
        2 => return vec![-poly[0] / poly[1]],
        _ => {}
    }
    let lead = poly[poly.len() - 1];
    // Cauchy's bound: every root lies within it.
    let bound = 1.0 + poly[..poly.len() - 1].iter().fold(0.0_f64, |m, c| m.max((c / lead).abs()));
    let derivative: Vec<f64> = poly.iter().enumerate().skip(1).map(|(i, c)| c * i as f64).collect();
    let turning: Vec<f64> = roots_of(&derivative).into_iter().filter(|t| t.abs() < bound).collect();
    let mut ends = vec![-bound];
    ends.extend(&turning);
    ends.push(bound);
    let mut roots = Vec::new();
    for pair in ends.windows(2) {
        if let Some(t) = bisect(poly, pair[0], pair[1]) {
            roots.push(t);
        }
    }
    for &t in &turning {
        if value(poly, t).abs() <= POLY_ROOT_EPS * size(poly, t) {
            roots.push(t);
        }
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup_by(|a, b| (*a - *b).abs() <= POLY_ROOT_EPS.sqrt() * (1.0 + a.abs().max(b.abs())));
    roots
}

/// The root in `[a, b]` of a polynomial monotone there, if its ends differ in sign.
fn bisect(poly: &[f64], mut a: f64, mut b: f64) -> Option<f64> {
    let (fa, fb) = (value(poly, a), value(poly, b));
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() {
        return None;
    }
    let rising = fb > 0.0;
    loop {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            return Some(mid);
        }
        let fm = value(poly, mid);
        if fm == 0.0 {
            return Some(mid);
        }
        if (fm > 0.0) == rising {
            b = mid;
        } else {
            a = mid;
        }
    }
}

fn value(poly: &[f64], t: f64) -> f64 {
    poly.iter().rev().fold(0.0, |acc, c| acc * t + c)
}

/// The sum of the terms' sizes at `t`: the scale a value at `t` is rounded at.
fn size(poly: &[f64], t: f64) -> f64 {
    poly.iter().rev().fold(0.0, |acc, c| acc * t.abs() + c.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn roots(coeffs: &[f64]) -> Vec<f64> {
        match real_roots(coeffs) {
            Roots::Some(r) => r,
            Roots::Everywhere => panic!("zero polynomial"),
        }
    }

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn three_simple_roots_of_a_cubic() {
        // (t + 2)(t - 1)(t - 3) = t³ - 2t² - 5t + 6
        let r = roots(&[6.0, -5.0, -2.0, 1.0]);
        assert!(close(&r, &[-2.0, 1.0, 3.0]), "{r:?}");
    }

    #[test]
    fn a_double_root_counts_once() {
        // (t - 1)²(t + 1) = t³ - t² - t + 1
        let r = roots(&[1.0, -1.0, -1.0, 1.0]);
        assert!(close(&r, &[-1.0, 1.0]), "{r:?}");
    }

    #[test]
    fn a_cubic_with_one_real_root() {
        // (t - 2)(t² + 1) = t³ - 2t² + t - 2
        let r = roots(&[-2.0, 1.0, -2.0, 1.0]);
        assert!(close(&r, &[2.0]), "{r:?}");
    }

    #[test]
    fn a_vanishing_lead_drops_the_degree() {
        // 0·t³ + t² - 4 (rounding noise in the lead)
        let r = roots(&[-4.0, 0.0, 1.0, 1e-17]);
        assert!(close(&r, &[-2.0, 2.0]), "{r:?}");
        assert!(roots(&[1.0, 0.0, 1.0]).is_empty(), "t² + 1 has no real root");
        assert!(close(&roots(&[3.0, 2.0]), &[-1.5]));
        assert!(roots(&[5.0]).is_empty());
        assert_eq!(real_roots(&[0.0, 0.0, 0.0, 0.0]), Roots::Everywhere);
    }

    #[test]
    fn a_triple_root() {
        // (t - 0.5)³
        let r = roots(&[-0.125, 0.75, -1.5, 1.0]);
        assert!(close(&r, &[0.5]) || r.iter().all(|t| (t - 0.5).abs() < 1e-5), "{r:?}");
        assert!(!r.is_empty());
    }
}
