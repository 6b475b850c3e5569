//! The petal fold: the top layer's corner K nearest `at` swings up over the line P from `from` to `to` (points on
//! the layer's two edges), and the layer's sides fold in behind it along K–`from` and K–`to` (k1, k2).
//!
//! The top layer is creased along P, k1 and k2: its middle part (the petal) turns over P; each side turns over its
//! k line and then over P with the petal, lying over it; the layers joined to a side on its far side of the k line (the inner
//! flaps of a preliminary base) fold over the k line with it. The lines are flat-foldable only where each side,
//! turned over its k line, lands its edge on P (the bird base's `from` lies at (2 − √2) of the way from the flap's
//! side corner to its top); otherwise a vertex would have to be in two places and the fold is refused.
//!
//! A flap folded in half along a k line (the frog base: each squashed kite's half is joined along the centre line
//! to the half of another kite under it, the two making one sheet corner's petal) has no side beyond that line: the
//! layer joined across it is the petal's other half, creased on the same lines, its petal part turning with the top
//! one's (the two stay joined along the middle) and its side beyond the other k line turning as the top one's does.
//! There a layer joined to a side along its edge e (the squashed kite's upper layer, along the squash crease) stays
//! joined to it, flat, when it turns by R_P R_k R_e: a mirror across the line through `from` at the angle P − k + e.
//! Where that line is k (as on one layer's flat-foldable lines above) it is the fold over k; elsewhere the layer is
//! cut along it and its part joined to the side turns, the rest staying (the frog base: the kite's upper layer is
//! creased from `from` to the edge midpoint, and the squash crease between turns flat). On one layer the rule above
//! stands: lines that are not flat-foldable are refused. The petal's halves are joined along the
//! line their upper parts are, so its layers nest between those parts: the layer solver finds how.

use glam::DVec2;

use crate::geometry::closed_crossing;
use crate::geometry::tolerance::{SAME_DIRECTION_EPS, SEGMENT_PARAMETER_SLACK, WELD_EPS};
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
    petal_of(mesh, pins, at, from, to, true, step)
}

/// [`petal`]; `halves`: whether a line that leaves the top layer may fold a flap of two halves.
fn petal_of(
    mesh: &mut Mesh,
    pins: &[DVec2],
    at: DVec2,
    from: DVec2,
    to: DVec2,
    halves: bool,
    step: usize,
) -> Result<(), NamedFoldError> {
    let eps = WELD_EPS * mesh.size();
    let size = mesh.size();
    let view = FlatView::read(mesh)?;
    let top = faces_under(mesh, at).first().map(|h| h.face).ok_or(NamedFoldError::NothingUnder(at.x, at.y))?;
    let layer = flat_region(mesh, &view.flipped, top);
    let outline = boundary_edges(mesh, &layer);
    let on_outline = |p: DVec2| outline.iter().any(|&(a, b)| crate::geometry::segment_distance(p, a, b) <= eps);
    let corner = nearest_corner(&outline, at, eps).ok_or_else(|| not_a_petal("the flap has no corner"))?;
    if halves && on_outline(from) != on_outline(to) {
        let (near, far) = if on_outline(from) { (from, to) } else { (to, from) };
        return petal_in_halves(mesh, pins, at, near, far, corner, &outline, step);
    }
    if !on_outline(from) || !on_outline(to) {
        return Err(not_a_petal("`from` and `to` must lie on the edges of the flap under `at`"));
    }
    let p_line =
        FoldLine::new(from, to, size)?.facing(corner).map_err(|_| not_a_petal("its corner lies on the line"))?;
    let k1 =
        FoldLine::new(corner, from, size)?.facing(to).map_err(|_| not_a_petal("the line runs through the corner"))?;
    let k2 =
        FoldLine::new(corner, to, size)?.facing(from).map_err(|_| not_a_petal("the line runs through the corner"))?;
    // A k line that runs along a folded edge of the layer (a flap folded in half along its middle: the frog base's
    // squashed kites) has no side beyond it; the layer joined across that edge is the petal's other half and folds
    // with it, its own side beyond the other k line.
    let mut mirror: Vec<FaceId> = Vec::new();
    let mut mirrored = [false; 2];
    for (i, k) in [&k1, &k2].into_iter().enumerate() {
        let across = mirror_across(mesh, &view.flipped, &layer, k, &p_line);
        if !across.is_empty() {
            mirrored[i] = true;
            mirror.extend(across.into_iter().filter(|f| !layer.contains(f)));
        }
    }
    mirror.sort_unstable();
    mirror.dedup();
    // Crease the layer (and its other half) on the three lines.
    let (mut top, mut under) = (layer.clone(), mirror);
    for line in [&p_line, &k1, &k2] {
        top = cut_region(mesh, &top, line, step);
        under = cut_region(mesh, &under, line, step);
    }
    let faces: Vec<FaceId> = top.iter().chain(&under).copied().collect();
    let inside = |mesh: &Mesh, f: FaceId, line: &FoldLine| face_side(mesh, line, f) > 0;
    let side1: Vec<FaceId> = faces.iter().copied().filter(|&f| face_side(mesh, &k1, f) < 0).collect();
    let side2: Vec<FaceId> = faces.iter().copied().filter(|&f| face_side(mesh, &k2, f) < 0).collect();
    let petal: Vec<FaceId> = faces
        .iter()
        .copied()
        .filter(|&f| inside(mesh, f, &p_line) && inside(mesh, f, &k1) && inside(mesh, f, &k2))
        .collect();
    if petal.is_empty() || side1.is_empty() && !mirrored[0] || side2.is_empty() && !mirrored[1] {
        return Err(not_a_petal("the lines do not cut a petal and two sides out of the flap"));
    }
    // The layers joined to each side across its outline fold with it.
    let (rp, r1, r2) = (Iso2::reflect(&p_line), Iso2::reflect(&k1), Iso2::reflect(&k2));
    let mut behind_groups: Vec<(Vec<FaceId>, Iso2)> = Vec::new();
    let mut claimed: Vec<FaceId> = faces.clone();
    for (side, k, rk, end) in [(&side1, &k1, r1, from), (&side2, &k2, r2, to)] {
        // One layer: what is joined to a side folds over its k line (and lines that are not flat-foldable are
        // refused below); a flap folded in half: over the line that keeps it joined.
        let found = if under.is_empty() {
            let members = behind_k(mesh, k, side, step);
            if members.is_empty() { Vec::new() } else { vec![(members, rk)] }
        } else {
            behind(mesh, &p_line, k, rk, side, &claimed, end, step)?
        };
        for (members, motion) in found {
            claimed.extend(members.iter().copied());
            behind_groups.push((members, motion));
        }
    }
    let before = FlatView::read(mesh)?;
    // One layer's sides and the layers behind them each move as one piece. A flap folded in half moves its petal as
    // one (its halves joined along the middle), but each half's side and what is behind it fold on their own half's
    // hinges: their order among themselves is left to the solver.
    let (kept, reversed) =
        if under.is_empty() { (Within::Kept, Within::Reversed) } else { (Within::Free, Within::Free) };
    let mut groups: Vec<(Vec<FaceId>, Iso2, Within)> = vec![
        (petal.clone(), rp, Within::Reversed),
        (side1.clone(), rp.after(r1), kept),
        (side2.clone(), rp.after(r2), kept),
    ];
    groups.extend(behind_groups.into_iter().map(|(members, m)| (members, m, reversed)));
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
    // One layer: the petal swings up onto the rest and the sides lie over it, their raw edges meeting on its middle
    // line; the layers joined to them lie over the rest of their own layers. A flap folded in half has its petal's
    // halves joined along the line its upper parts are joined along, so the petal's layers nest between those
    // parts: then the hinges are only preferred and the solver finds the nesting.
    let mut fixed: Vec<(FaceId, FaceId, bool)> = Vec::new();
    if under.is_empty() {
        fixed.extend(adjacent_pairs(mesh, &petal, &rest).into_iter().map(|(a, b)| (a, b, true)));
        for side in [&side1, &side2] {
            fixed.extend(adjacent_pairs(mesh, side, &petal).into_iter().map(|(a, b)| (a, b, true)));
        }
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

/// A petal across a flap whose two halves are separate layers meeting on a line from the corner (a squashed kite of
/// the frog base: each half is joined along the centre line to a layer under it, not to the other half): the line
/// from `near` (on the outline of the top layer under `at`) to `far` leaves that layer where it crosses the middle
/// line, at M; each half is petal folded on its own, from its end of the line to M (the half under `at` first, then
/// the other, picked just inside its corner), in one op.
#[allow(clippy::too_many_arguments)]
fn petal_in_halves(
    mesh: &mut Mesh,
    pins: &[DVec2],
    at: DVec2,
    near: DVec2,
    far: DVec2,
    corner: DVec2,
    outline: &[(DVec2, DVec2)],
    step: usize,
) -> Result<(), NamedFoldError> {
    let eps = WELD_EPS * mesh.size();
    // Where the line leaves the layer: the outline crossing nearest `near` (other than at it), on an edge whose
    // line runs through the corner.
    let middle = outline
        .iter()
        .filter(|&&(a, b)| {
            let (d, e) = ((b - a).normalize_or_zero(), corner - a);
            d != DVec2::ZERO && d.perp_dot(e).abs() <= eps
        })
        .filter_map(|&(a, b)| closed_crossing(near, far, a, b, SEGMENT_PARAMETER_SLACK))
        .filter(|&m| (m - near).length() > eps)
        .min_by(|m, n| (*m - near).length().total_cmp(&(*n - near).length()))
        .ok_or_else(|| not_a_petal("`from` and `to` must lie on the edges of the flap under `at`"))?;
    petal_of(mesh, pins, at, near, middle, false, step)?;
    // The other half, picked near its corner inside the petal it will fold.
    let inside = corner + (far - corner) * 0.1 + (middle - corner) * 0.1;
    petal_of(mesh, pins, inside, far, middle, false, step)
}

/// The layers joined to `layer` across its folded edges that lie on `k`, on the corner's side of the petal line
/// `p` (the other half of a flap folded in half along `k`), as whole flat regions; empty when the layer reaches
/// past `k` (then `k` cuts a side off it) or nothing is joined there.
fn mirror_across(mesh: &Mesh, flipped: &[bool], layer: &[FaceId], k: &FoldLine, p: &FoldLine) -> Vec<FaceId> {
    let beyond =
        layer.iter().any(|&f| mesh.face(f).vertices.iter().any(|&v| k.side(mesh.vertex(v).world.truncate()) < -k.eps));
    if beyond {
        return Vec::new();
    }
    let mut in_layer = vec![false; mesh.face_count()];
    layer.iter().for_each(|f| in_layer[f.index()] = true);
    let sides = mesh.edge_faces();
    let mut seeds = Vec::new();
    for (e, edge) in mesh.edges() {
        let [a, b] = edge.ends.map(|v| mesh.vertex(v).world.truncate());
        let on_k = k.side(a).abs() <= k.eps && k.side(b).abs() <= k.eps;
        let corner_side = p.side(a) > p.eps || p.side(b) > p.eps;
        if let (Some(l), Some(r), true, true) = (sides[e.index()].left, sides[e.index()].right, on_k, corner_side) {
            match (in_layer[l.index()], in_layer[r.index()]) {
                (true, false) => seeds.push(r),
                (false, true) => seeds.push(l),
                _ => {}
            }
        }
    }
    let mut out: Vec<FaceId> = Vec::new();
    for seed in seeds {
        if !out.contains(&seed) {
            out.extend(flat_region(mesh, flipped, seed).into_iter().filter(|f| !in_layer[f.index()]));
            out.sort_unstable();
            out.dedup();
        }
    }
    out
}

/// The layers joined to a side across its outline, each with its motion. A side turns by `R_p R_k`; a layer joined
/// to it along an edge on line `e` (through the point `from` where `p` and `k` meet) stays joined to it, flat, when
/// it turns by `R_p R_k R_e`, a mirror across the line through `from` at the angle p − k + e. Where that line is
/// `k` itself (the side, turned, lands its edge on `p`, as on the bird base) the layers joined beyond `k` fold over
/// `k` ([`behind_k`]); otherwise the faces joined to the side beyond that line, cut along it, turn with it (the
/// frog base's kite: its upper layer, creased from `from` to the edge midpoint). For flaps folded in half only.
#[allow(clippy::too_many_arguments)]
fn behind(
    mesh: &mut Mesh,
    p: &FoldLine,
    k: &FoldLine,
    rk: Iso2,
    side: &[FaceId],
    claimed: &[FaceId],
    from: DVec2,
    step: usize,
) -> Result<Vec<(Vec<FaceId>, Iso2)>, NamedFoldError> {
    if side.is_empty() {
        return Ok(Vec::new());
    }
    let mut is_claimed = vec![false; mesh.face_count()];
    claimed.iter().for_each(|f| is_claimed[f.index()] = true);
    let mut in_side = vec![false; mesh.face_count()];
    side.iter().for_each(|f| in_side[f.index()] = true);
    // The edges joining the side to other layers, with the face across each.
    let sides = mesh.edge_faces();
    let mut joints: Vec<(DVec2, DVec2, FaceId)> = Vec::new();
    for (e, edge) in mesh.edges() {
        if let (Some(l), Some(r)) = (sides[e.index()].left, sides[e.index()].right) {
            let across = match (in_side[l.index()], in_side[r.index()]) {
                (true, false) => r,
                (false, true) => l,
                _ => continue,
            };
            if !is_claimed[across.index()] {
                let [a, b] = edge.ends.map(|v| mesh.vertex(v).world.truncate());
                joints.push((a, b, across));
            }
        }
    }
    let rp = Iso2::reflect(p);
    let mut out: Vec<(Vec<FaceId>, Iso2)> = Vec::new();
    let mut by_k = false;
    let mut lines: Vec<(FoldLine, Iso2, Vec<FaceId>)> = Vec::new();
    for (a, b, across) in joints {
        let e = FoldLine::new(a, b, mesh.size())?;
        let motion = rp.after(rk).after(Iso2::reflect(&e));
        let Some(axis) = mirror_axis(&motion, from, k.eps) else {
            return Err(not_a_petal("a layer joined to its side cannot stay joined to it as it folds"));
        };
        if axis.dir.perp_dot(k.dir).abs() <= SAME_DIRECTION_EPS {
            by_k = true;
            continue;
        }
        let far = if (a - from).length() > (b - from).length() { a } else { b };
        let axis =
            axis.facing(far).map_err(|_| not_a_petal("a layer joined to its side meets it at the petal line"))?;
        match lines.iter_mut().find(|(l, _, _)| {
            l.dir.perp_dot(axis.dir).abs() <= SAME_DIRECTION_EPS && l.side(axis.origin).abs() <= l.eps
        }) {
            Some((_, _, seeds)) => seeds.push(across),
            None => lines.push((axis, motion, vec![across])),
        }
    }
    if by_k {
        let members = behind_k(mesh, k, side, step);
        if !members.is_empty() {
            out.push((members, rk));
        }
    }
    for (axis, motion, seeds) in lines {
        let flooded = flood_within(mesh, &axis, &seeds, claimed);
        let pieces = cut_region(mesh, &flooded, &axis, step);
        let members: Vec<FaceId> = pieces.into_iter().filter(|&f| face_side(mesh, &axis, f) > 0).collect();
        if !members.is_empty() {
            out.push((members, motion));
        }
    }
    Ok(out)
}

/// The line a motion mirrors across, through `through` (a fixed point of it); `None` when it is no mirror there.
fn mirror_axis(motion: &Iso2, through: DVec2, eps: f64) -> Option<FoldLine> {
    if (motion.apply(through) - through).length() > eps {
        return None;
    }
    // A mirror fixes its axis: any point plus its image lies on it (unless the point is on the axis already).
    let probe = through + DVec2::new(0.6, 0.8);
    let mid = (probe + motion.apply(probe)) * 0.5;
    let dir = if (mid - through).length() > SAME_DIRECTION_EPS { mid - through } else { probe - through };
    let image = motion.apply(through + dir.normalize());
    if (image - (through + dir.normalize())).length() > SAME_DIRECTION_EPS {
        return None; // a rotation, not a mirror
    }
    Some(FoldLine { origin: through, dir: dir.normalize(), eps })
}

/// Faces reached from `seeds` through edges with a part on the positive side of `line`, never entering `claimed`.
fn flood_within(mesh: &Mesh, line: &FoldLine, seeds: &[FaceId], claimed: &[FaceId]) -> Vec<FaceId> {
    let mut blocked = vec![false; mesh.face_count()];
    claimed.iter().for_each(|f| blocked[f.index()] = true);
    let sides = mesh.edge_faces();
    let mut neighbours: Vec<Vec<FaceId>> = vec![Vec::new(); mesh.face_count()];
    for (e, edge) in mesh.edges() {
        let reaches = edge.ends.iter().any(|&v| line.side(mesh.vertex(v).world.truncate()) > line.eps);
        if let (Some(l), Some(r), true) = (sides[e.index()].left, sides[e.index()].right, reaches) {
            neighbours[l.index()].push(r);
            neighbours[r.index()].push(l);
        }
    }
    let mut seen = vec![false; mesh.face_count()];
    let mut stack: Vec<FaceId> = seeds.iter().copied().filter(|f| !blocked[f.index()]).collect();
    while let Some(f) = stack.pop() {
        if std::mem::replace(&mut seen[f.index()], true) {
            continue;
        }
        stack.extend(neighbours[f.index()].iter().copied().filter(|g| !seen[g.index()] && !blocked[g.index()]));
    }
    mesh.face_ids().filter(|f| seen[f.index()]).collect()
}

/// The faces joined to `side` beyond the k line (its negative side), cut along it, without `side` itself.
fn behind_k(mesh: &mut Mesh, k: &FoldLine, side: &[FaceId], step: usize) -> Vec<FaceId> {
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
