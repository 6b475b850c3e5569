//! The crease pattern a collapse folds, read off the mesh: sheet points, faces, every edge with its FOLD letter,
//! and the fold angle each planned crease goes to.

use std::f64::consts::PI;

use glam::DVec2;

use super::CollapseError;
use crate::geometry::tolerance::FLAT_ANGLE_EPS_DEG;
use crate::mesh::{Assignment, EdgeKind, Mesh, edge_folds};

/// A mesh read as a crease pattern in sheet space.
#[derive(Clone, Debug)]
pub struct Pattern {
    /// Every vertex's sheet point, by vertex index.
    pub sheet: Vec<DVec2>,
    /// Faces (vertex indices), counter-clockwise in sheet space, by face index.
    pub faces: Vec<Vec<usize>>,
    /// Every edge: its ends and FOLD letter (B border; M, V, U planned creases; F facets, flat and unplanned
    /// creases), by edge index.
    pub edges: Vec<([usize; 2], char)>,
    /// Per edge: the signed fold angle it goes to at 100 % (valley positive, radians: ±π, or the planned angle of
    /// a crease the pattern folds short of flat); `None` for an edge that stays flat, and for a U crease (its sign
    /// is the layer solver's to find).
    pub target: Vec<Option<f64>>,
}

impl Pattern {
    /// Reads the mesh. Refused when no crease carries a planned M, V or U, or when a crease that has no plan
    /// (drawn by hand) is folded now: a collapse folds the sheet's planned pattern from flat.
    pub fn read(mesh: &Mesh) -> Result<Self, CollapseError> {
        let stacks: Vec<i64> = mesh.faces().map(|(_, f)| f.stack).collect();
        let now = edge_folds(mesh, &mesh.world_positions(), &stacks, None);
        let mut edges = Vec::with_capacity(mesh.edge_count());
        let mut target = Vec::with_capacity(mesh.edge_count());
        let mut planned = 0;
        for ((e, edge), fold) in mesh.edges().zip(&now) {
            let ends = edge.ends.map(|v| v.index());
            let letter = match (edge.kind, edge.planned) {
                (EdgeKind::Border, _) => 'B',
                (EdgeKind::Facet, _) => 'F',
                (EdgeKind::Crease, Some(Assignment::Mountain)) => 'M',
                (EdgeKind::Crease, Some(Assignment::Valley)) => 'V',
                (EdgeKind::Crease, Some(Assignment::Unassigned)) => 'U',
                (EdgeKind::Crease, _) => 'F',
            };
            if letter == 'F' && edge.kind == EdgeKind::Crease && fold.assignment != Assignment::Flat {
                return Err(CollapseError::FoldedWithoutPlan(e.index()));
            }
            planned += usize::from(matches!(letter, 'M' | 'V' | 'U'));
            // A planned angle short of flat keeps its own size, with the sign of the letter.
            let size = edge.planned_angle_deg.map_or(PI, |a| a.abs().to_radians().min(PI));
            target.push(match letter {
                'M' => Some(-size),
                'V' => Some(size),
                _ => None,
            });
            edges.push((ends, letter));
        }
        if planned == 0 {
            return Err(CollapseError::NothingPlanned);
        }
        Ok(Self {
            sheet: mesh.vertices().map(|(_, v)| v.sheet).collect(),
            faces: mesh.faces().map(|(_, f)| f.vertices.iter().map(|v| v.index()).collect()).collect(),
            edges,
            target,
        })
    }

    /// Whether some planned crease goes short of flat: then 100 % is a 3D state, not a flat one.
    pub fn folds_short_of_flat(&self) -> bool {
        self.target.iter().flatten().any(|a| a.abs() < PI - FLAT_ANGLE_EPS_DEG.to_radians())
    }

    /// Whether any planned crease is U (its direction comes from the flat state's layer order).
    pub fn has_unassigned(&self) -> bool {
        self.edges.iter().any(|(_, c)| *c == 'U')
    }
}
