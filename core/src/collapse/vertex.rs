//! The local flat-foldability of every interior vertex of a crease pattern: an even number of folded creases,
//! Maekawa (|M − V| = 2) and Kawasaki (the alternate angles sum to π).

use std::f64::consts::PI;

use glam::DVec2;

use super::pattern::Pattern;
use crate::geometry::tolerance::KAWASAKI_EPS_RAD;

/// Why a vertex cannot fold flat.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexFailure {
    pub vertex: usize,
    /// Its sheet point.
    pub at: DVec2,
    /// One line: which rule fails and by how much.
    pub reason: String,
}

impl std::fmt::Display for VertexFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "vertex {} at ({:.4}, {:.4}) cannot fold flat: {}", self.vertex, self.at.x, self.at.y, self.reason)
    }
}

/// Every interior vertex (off the border) that breaks a rule, by vertex index.
pub fn vertex_failures(pattern: &Pattern) -> Vec<VertexFailure> {
    let n = pattern.sheet.len();
    let mut on_border = vec![false; n];
    let mut folded: Vec<Vec<(f64, char)>> = vec![Vec::new(); n];
    for &([a, b], c) in &pattern.edges {
        match c {
            'B' => {
                on_border[a] = true;
                on_border[b] = true;
            }
            'M' | 'V' | 'U' => {
                let (pa, pb) = (pattern.sheet[a], pattern.sheet[b]);
                folded[a].push(((pb - pa).to_angle(), c));
                folded[b].push(((pa - pb).to_angle(), c));
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    for v in 0..n {
        if on_border[v] || folded[v].is_empty() {
            continue;
        }
        if let Some(reason) = rule_broken(&mut folded[v]) {
            out.push(VertexFailure { vertex: v, at: pattern.sheet[v], reason });
        }
    }
    out
}

/// The rule one vertex's folded creases (direction, letter) break, if any.
fn rule_broken(creases: &mut [(f64, char)]) -> Option<String> {
    let degree = creases.len();
    if degree % 2 == 1 {
        return Some(format!("it has {degree} folded creases, an odd number"));
    }
    let m = creases.iter().filter(|(_, c)| *c == 'M').count() as i64;
    let v = creases.iter().filter(|(_, c)| *c == 'V').count() as i64;
    let unassigned = creases.iter().any(|(_, c)| *c == 'U');
    if !unassigned && (m - v).abs() != 2 {
        return Some(format!("Maekawa: {m} mountains and {v} valleys differ by {}, not 2", (m - v).abs()));
    }
    creases.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut alternate = 0.0;
    for i in 0..degree {
        let next = if i + 1 < degree { creases[i + 1].0 } else { creases[0].0 + 2.0 * PI };
        let sector = next - creases[i].0;
        alternate += if i % 2 == 0 { sector } else { -sector };
    }
    (alternate.abs() > KAWASAKI_EPS_RAD)
        .then(|| format!("Kawasaki: the alternate angles differ by {:.4}°, not 0", alternate.abs().to_degrees()))
}
