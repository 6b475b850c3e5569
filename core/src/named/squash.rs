//! The squash fold: a pocket (a top layer and the layer under it, joined along a folded edge, its spine) is opened
//! and pressed flat so that its spine lands on a new ray from the spine's end that stays.
//!
//! With O the spine's fixed end, u the spine's direction, h the pocket's hinge (the other folded edge of the top
//! layer at O, where the pocket joins the rest) and w the new direction (O to `to`), turning u onto w by θ:
//! - the layer under the top one stays; it is creased on the bisector c of u and w and its part on the spine's side
//!   turns over onto the rest of it (a reflection across c), carrying the spine onto w;
//! - the top layer (the outer one of the flap folded over its hinge) opens out across the hinge (a reflection
//!   across h) and is creased where that reflection puts the bisector c' of R_h(u) and w; its part on the spine's
//!   side turns on across c', so the spine lies on w there too and the two halves of the pocket meet flat along it.
//!
//! The hinge is the crease from O nearest the ray O→`to`; the spine is the folded edge from O joining the top layer
//! to the layer under it, on the flap's side of the hinge (the one farthest from that ray).
//! The symmetric squash (w along the hinge) is the one of the preliminary and waterbomb bases.

use glam::DVec2;

use crate::geometry::cross2;
use crate::geometry::tolerance::WELD_EPS;
use crate::mesh::FaceId;
use crate::mesh::pick::faces_under;
use crate::mesh::{EdgeKind, Mesh};
use crate::named::NamedFoldError;
use crate::named::flat_view::FlatView;
use crate::named::line::FoldLine;
use crate::named::motion::{Iso2, adjacent_pairs, cut_region, face_side, flat_region, move_faces};
use crate::named::order::{OrderRequest, Within, relayer};

/// Angles closer than this (radians) are one direction.
const SAME_DIRECTION: f64 = crate::geometry::tolerance::SAME_DIRECTION_EPS;

fn not_a_pocket(why: &str) -> NamedFoldError {
    NamedFoldError::NotThisFold(format!("the flap under `at` is not a pocket that can be squashed: {why}"))
}

/// Squashes the pocket under `at` so that its spine from `from` lands on the ray through `to`.
pub fn squash(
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
    if (to - from).length() <= eps {
        return Err(NamedFoldError::BadLine);
    }
    let w = (to - from).normalize();
    // The hinge: the crease from `from` nearest the ray toward `to` (the ray itself for a symmetric squash).
    let h = crease_rays(mesh, from, eps)
        .into_iter()
        .filter(|d| d.dot(w) > 0.0)
        .max_by(|a, b| a.dot(w).total_cmp(&b.dot(w)))
        .ok_or_else(|| not_a_pocket("no crease runs from `from` toward `to` for the flap to hinge on"))?;
    let hinge_line = FoldLine::new(from, from + h, size)?;
    let flap_side = face_side(mesh, &hinge_line, top);
    if flap_side == 0 {
        return Err(not_a_pocket("the hinge runs through the face under `at`"));
    }
    let on_flap_side = |mesh: &Mesh, f: FaceId| face_side(mesh, &hinge_line, f) == flap_side;
    let top_layer: Vec<FaceId> =
        flat_region(mesh, &view.flipped, top).into_iter().filter(|&f| on_flap_side(mesh, f)).collect();
    let rays: Vec<(DVec2, Vec<FaceId>)> = folded_rays(mesh, &view.flipped, &top_layer, from, eps)
        .into_iter()
        .filter(|(d, _)| d.dot(h) < 1.0 - SAME_DIRECTION)
        .collect();
    let angle_to_w = |d: DVec2| d.dot(w).clamp(-1.0, 1.0).acos();
    let (u, across) = rays
        .into_iter()
        .max_by(|a, b| angle_to_w(a.0).total_cmp(&angle_to_w(b.0)))
        .ok_or_else(|| not_a_pocket("its top layer is joined to no layer under it along a folded edge from `from`"))?;
    let theta = cross2(u, w).atan2(u.dot(w));
    if theta.abs() <= SAME_DIRECTION || (u + w).length() <= SAME_DIRECTION {
        return Err(not_a_pocket("its spine cannot turn onto the line from `from` through `to`"));
    }
    let lower_layer = {
        let mut all: Vec<FaceId> = across
            .iter()
            .flat_map(|&f| flat_region(mesh, &view.flipped, f))
            .filter(|&f| on_flap_side(mesh, f))
            .collect();
        all.sort_unstable();
        all.dedup();
        all
    };
    if lower_layer.is_empty() || lower_layer.iter().any(|f| top_layer.contains(f)) {
        return Err(not_a_pocket("its two layers are one stretch of paper"));
    }
    // The layer under the top one stays and folds its spine's part over along the bisector c of u and w; the top
    // layer opens out across the hinge and its spine's part turns on along c_top, the bisector of R_h(u) and w.
    let c = FoldLine::new(from, from + (u + w).normalize(), size)?;
    let reflect_h = Iso2::reflect(&hinge_line);
    let u_mirrored = reflect_h.apply(from + u) - from;
    if (u_mirrored + w).length() <= SAME_DIRECTION {
        return Err(not_a_pocket("its spine cannot turn onto the line from `from` through `to`"));
    }
    let c_top = FoldLine::new(from, from + (u_mirrored + w).normalize(), size)?;
    let c_top_old = FoldLine::new(from, reflect_h.apply(from + c_top.dir), size)?;
    let lower_faces = cut_region(mesh, &lower_layer, &c, step);
    let top_faces = cut_region(mesh, &top_layer, &c_top_old, step);
    let before = FlatView::read(mesh)?;
    let u_side = |line: &FoldLine| if line.side(from + u) > 0.0 { 1 } else { -1 };
    let (low_spine, low_rest): (Vec<FaceId>, Vec<FaceId>) =
        lower_faces.iter().partition(|&&f| face_side(mesh, &c, f) == u_side(&c));
    let (top_spine, top_rest): (Vec<FaceId>, Vec<FaceId>) =
        top_faces.iter().partition(|&&f| face_side(mesh, &c_top_old, f) == u_side(&c_top_old));
    let groups: [(&[FaceId], Iso2, Within); 3] = [
        (&low_spine, Iso2::reflect(&c), Within::Reversed),
        (&top_spine, Iso2::reflect(&c_top).after(reflect_h), Within::Kept),
        (&top_rest, reflect_h, Within::Reversed),
    ];
    let mut motion = vec![None; mesh.face_count()];
    let mut group = vec![None; mesh.face_count()];
    for (g, (faces, m, _)) in groups.iter().enumerate() {
        for &f in faces.iter() {
            motion[f.index()] = Some(*m);
            group[f.index()] = Some(g);
        }
    }
    let moved: Vec<FaceId> = groups.iter().flat_map(|(faces, _, _)| faces.iter().copied()).collect();
    check_pins(mesh, pins, &moved, eps)?;
    move_faces(mesh, &motion, eps)?;
    // Each half of the opened pocket lies over the rest of its own layer.
    let mut fixed: Vec<(FaceId, FaceId, bool)> =
        adjacent_pairs(mesh, &low_spine, &low_rest).into_iter().map(|(a, b)| (a, b, true)).collect();
    fixed.extend(adjacent_pairs(mesh, &top_spine, &top_rest).into_iter().map(|(a, b)| (a, b, true)));
    let rank = |f: FaceId| match group[f.index()] {
        Some(0) | Some(1) => 2,
        Some(_) => 1,
        None => 0,
    };
    let prefer = |f: FaceId, g: FaceId| rank(f) >= rank(g);
    let within: Vec<Within> = groups.iter().map(|g| g.2).collect();
    relayer(mesh, &OrderRequest { before: &before, group: &group, within: &within, fixed, prefer: &prefer })
}

/// The directions of the creases (and folded edges) that leave the point `at_point` of the top view.
fn crease_rays(mesh: &Mesh, at_point: DVec2, eps: f64) -> Vec<DVec2> {
    let mut rays: Vec<DVec2> = Vec::new();
    for (_, edge) in mesh.edges() {
        if edge.kind != EdgeKind::Crease {
            continue;
        }
        let [a, b] = edge.ends.map(|v| mesh.vertex(v).world.truncate());
        let far = if (a - at_point).length() <= eps {
            b
        } else if (b - at_point).length() <= eps {
            a
        } else {
            continue;
        };
        let dir = (far - at_point).normalize();
        if !rays.iter().any(|d| d.dot(dir) > 1.0 - SAME_DIRECTION) {
            rays.push(dir);
        }
    }
    rays
}

/// Refused when a pin holds a face that would move.
pub fn check_pins(mesh: &Mesh, pins: &[DVec2], moved: &[FaceId], eps: f64) -> Result<(), NamedFoldError> {
    let held = moved.iter().any(|&f| pins.iter().any(|&p| crate::geometry::in_convex(&mesh.face_sheet(f), p, eps)));
    if held { Err(NamedFoldError::MovesPinned) } else { Ok(()) }
}

/// The directions from `at_point` of the folded edges that bound `region` there, each with the faces across it.
fn folded_rays(
    mesh: &Mesh,
    flipped: &[bool],
    region: &[FaceId],
    at_point: DVec2,
    eps: f64,
) -> Vec<(DVec2, Vec<FaceId>)> {
    let mut inside = vec![false; mesh.face_count()];
    region.iter().for_each(|f| inside[f.index()] = true);
    let sides = mesh.edge_faces();
    let mut rays: Vec<(DVec2, Vec<FaceId>)> = Vec::new();
    for (e, edge) in mesh.edges() {
        let (Some(l), Some(r)) = (sides[e.index()].left, sides[e.index()].right) else { continue };
        if inside[l.index()] == inside[r.index()] || flipped[l.index()] == flipped[r.index()] {
            continue;
        }
        let across = if inside[l.index()] { r } else { l };
        let [a, b] = edge.ends.map(|v| mesh.vertex(v).world.truncate());
        let far = if (a - at_point).length() <= eps {
            b
        } else if (b - at_point).length() <= eps {
            a
        } else {
            continue;
        };
        let dir = (far - at_point).normalize();
        match rays.iter_mut().find(|(d, _)| d.dot(dir) > 1.0 - SAME_DIRECTION) {
            Some((_, faces)) => faces.push(across),
            None => rays.push((dir, vec![across])),
        }
    }
    rays
}
