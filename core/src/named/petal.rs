//! The petal fold: the top layer's corner K nearest `at` swings up over the line P from `from` to `to` (points on
//! the layer's two edges), and the layer's sides fold in behind it along K–`from` and K–`to` (k1, k2).
//!
//! The top layer is creased along P, k1 and k2: its middle part (the petal) turns over P; each side turns over its
//! k line and then over P with the petal, lying over it; the layers joined to a side on its far side of the k line (the inner
//! flaps of a preliminary base) fold over the k line with it. The lines are flat-foldable only where each side,
//! turned over its k line, lands its edge on P (the bird base's `from` lies at (2 − √2) of the way from the flap's
//! side corner to its top); otherwise a vertex would have to be in two places and the fold is refused.

use glam::DVec2;

use crate::geometry::tolerance::WELD_EPS;
use crate::mesh::FaceId;
use crate::mesh::Mesh;
use crate::mesh::pick::faces_under;
use crate::named::NamedFoldError;
use crate::named::flap::flood;
use crate::named::flat_view::FlatView;
use crate::named::line::FoldLine;
use crate::named::motion::{Iso2, adjacent_pairs, cut_region, face_side, flat_region, move_faces};
use crate::named::order::{OrderRequest, Within, relayer};
use crate::named::squash::check_pins;

fn not_a_petal(why: &str) -> NamedFoldError {
    NamedFoldError::NotThisFold(format!("the petal fold cannot be made: {why}"))
}

/// Petal-folds the flap under `at` over the line from `from` to `to`.
pub fn petal(
    mesh: &mut Mesh,
    pins: &[DVec2],
    at: DVec2,
    from: DVec2,
    to: DVec2,
    step: usize,
) -> Result<(), NamedFoldError> {
    let eps = WELD_EPS * mesh.size();
    let size = mesh.size();
    let view = FlatView::read(mesh)?;
    let top = faces_under(mesh, at).first().map(|h| h.face).ok_or(NamedFoldError::NothingUnder(at.x, at.y))?;
    let layer = flat_region(mesh, &view.flipped, top);
    let outline = boundary_edges(mesh, &layer);
    let on_outline = |p: DVec2| outline.iter().any(|&(a, b)| crate::geometry::segment_distance(p, a, b) <= eps);
    if !on_outline(from) || !on_outline(to) {
        return Err(not_a_petal("`from` and `to` must lie on the edges of the flap under `at`"));
    }
    let corner = nearest_corner(&outline, at, eps).ok_or_else(|| not_a_petal("the flap has no corner"))?;
    let p_line =
        FoldLine::new(from, to, size)?.facing(corner).map_err(|_| not_a_petal("its corner lies on the line"))?;
    let k1 =
        FoldLine::new(corner, from, size)?.facing(to).map_err(|_| not_a_petal("the line runs through the corner"))?;
    let k2 =
        FoldLine::new(corner, to, size)?.facing(from).map_err(|_| not_a_petal("the line runs through the corner"))?;
    // Crease the top layer on the three lines.
    let mut faces = layer.clone();
    for line in [&p_line, &k1, &k2] {
        faces = cut_region(mesh, &faces, line, step);
    }
    let inside = |mesh: &Mesh, f: FaceId, line: &FoldLine| face_side(mesh, line, f) > 0;
    let side1: Vec<FaceId> = faces.iter().copied().filter(|&f| face_side(mesh, &k1, f) < 0).collect();
    let side2: Vec<FaceId> = faces.iter().copied().filter(|&f| face_side(mesh, &k2, f) < 0).collect();
    let petal: Vec<FaceId> = faces
        .iter()
        .copied()
        .filter(|&f| inside(mesh, f, &p_line) && inside(mesh, f, &k1) && inside(mesh, f, &k2))
        .collect();
    if petal.is_empty() || side1.is_empty() || side2.is_empty() {
        return Err(not_a_petal("the lines do not cut a petal and two sides out of the flap"));
    }
    // The layers each side is joined to beyond its k line fold over it too.
    let behind1 = behind(mesh, &k1, &side1, step);
    let behind2 = behind(mesh, &k2, &side2, step);
    let before = FlatView::read(mesh)?;
    let (rp, r1, r2) = (Iso2::reflect(&p_line), Iso2::reflect(&k1), Iso2::reflect(&k2));
    let groups: [(&[FaceId], Iso2, Within); 5] = [
        (&petal, rp, Within::Reversed),
        (&side1, rp.after(r1), Within::Kept),
        (&side2, rp.after(r2), Within::Kept),
        (&behind1, r1, Within::Reversed),
        (&behind2, r2, Within::Reversed),
    ];
    let mut motion = vec![None; mesh.face_count()];
    let mut group = vec![None; mesh.face_count()];
    for (g, (members, m, _)) in groups.iter().enumerate() {
        for &f in members.iter() {
            motion[f.index()] = Some(*m);
            group[f.index()] = Some(g);
        }
    }
    let moved: Vec<FaceId> = groups.iter().flat_map(|(m, _, _)| m.iter().copied()).collect();
    check_pins(mesh, pins, &moved, eps)?;
    move_faces(mesh, &motion, eps).map_err(|_| {
        not_a_petal(
            "its lines are not flat-foldable (a side turned over its crease does not land its edge on the line)",
        )
    })?;
    let rest: Vec<FaceId> = mesh.face_ids().filter(|f| group[f.index()].is_none()).collect();
    let mut fixed: Vec<(FaceId, FaceId, bool)> =
        adjacent_pairs(mesh, &petal, &rest).into_iter().map(|(a, b)| (a, b, true)).collect();
    // The sides lie over the petal, their raw edges meeting on its middle line; the layers joined to them lie over
    // the rest of their own layers.
    for side in [&side1, &side2] {
        fixed.extend(adjacent_pairs(mesh, side, &petal).into_iter().map(|(a, b)| (a, b, true)));
    }
    let rank = |f: FaceId| match group[f.index()] {
        Some(1) | Some(2) => 4,
        Some(0) => 3,
        Some(_) => 2,
        None => 1,
    };
    let prefer = |f: FaceId, g: FaceId| rank(f) >= rank(g);
    let within: Vec<Within> = groups.iter().map(|g| g.2).collect();
    relayer(mesh, &OrderRequest { before: &before, group: &group, within: &within, fixed, prefer: &prefer })
}

/// The faces joined to `side` beyond the k line (its negative side), cut along it, without `side` itself.
fn behind(mesh: &mut Mesh, k: &FoldLine, side: &[FaceId], step: usize) -> Vec<FaceId> {
    let outward = FoldLine { dir: -k.dir, ..*k };
    let flooded = flood(mesh, &outward, side);
    let extra: Vec<FaceId> = flooded.iter().copied().filter(|f| !side.contains(f)).collect();
    if extra.is_empty() {
        return Vec::new();
    }
    let pieces = cut_region(mesh, &extra, &outward, step);
    pieces.into_iter().filter(|&f| face_side(mesh, &outward, f) > 0).collect()
}

/// The outline of a set of faces, as world segments (edges with one side in the set).
fn boundary_edges(mesh: &Mesh, faces: &[FaceId]) -> Vec<(DVec2, DVec2)> {
    let mut inside = vec![false; mesh.face_count()];
    faces.iter().for_each(|f| inside[f.index()] = true);
    let sides = mesh.edge_faces();
    mesh.edges()
        .filter(|(e, _)| {
            let s = sides[e.index()];
            let l = s.left.is_some_and(|f| inside[f.index()]);
            let r = s.right.is_some_and(|f| inside[f.index()]);
            l != r
        })
        .map(|(_, edge)| {
            let [a, b] = edge.ends.map(|v| mesh.vertex(v).world.truncate());
            (a, b)
        })
        .collect()
}

/// The outline's corner (an end of two outline segments that do not run on in one line) nearest `at`.
fn nearest_corner(outline: &[(DVec2, DVec2)], at: DVec2, eps: f64) -> Option<DVec2> {
    let ends: Vec<DVec2> = outline.iter().flat_map(|&(a, b)| [a, b]).collect();
    ends.iter()
        .copied()
        .filter(|&p| {
            let dirs: Vec<DVec2> = outline
                .iter()
                .filter_map(|&(a, b)| {
                    if (a - p).length() <= eps {
                        Some((b - a).normalize_or_zero())
                    } else if (b - p).length() <= eps {
                        Some((a - b).normalize_or_zero())
                    } else {
                        None
                    }
                })
                .collect();
            dirs.len() >= 2
                && dirs.iter().any(|d| {
                    dirs.iter().all(|e| d.dot(*e) > -1.0 + crate::geometry::tolerance::SAME_DIRECTION_EPS || d == e)
                })
        })
        .min_by(|a, b| (*a - at).length().total_cmp(&(*b - at).length()))
}
