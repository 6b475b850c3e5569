//! The rabbit ear: a triangular flap ABC (the face under `at`, with every layer lying within it) is creased along
//! the bisectors of its three corners, which meet at its incentre I, and along ID, the perpendicular from I to the
//! side BC opposite the ear's corner A (D is where the inscribed circle touches BC). The two sides at A fold onto
//! BC along the bisectors from B and C, the corner between them stands up as a point, folded in half along AI, and
//! is pressed flat along BC toward `toward`: A lands on BC at |AB| from B (or |AC| from C), past D on `toward`'s
//! side. Kawasaki holds at I for any triangle (the angles AIB + DIC = 180°), so every triangle can be rabbit-eared.
//!
//! With the sector BID staying (the ear points toward C): ABI turns over BI, DIC turns over ID, and AIC turns over
//! IC and then over ID; with CID staying the same with B and C swapped.

use glam::DVec2;

use crate::geometry::cross2;
use crate::geometry::in_convex;
use crate::geometry::tolerance::WELD_EPS;
use crate::mesh::FaceId;
use crate::mesh::Mesh;
use crate::mesh::pick::faces_under;
use crate::named::NamedFoldError;
use crate::named::flat_view::FlatView;
use crate::named::line::FoldLine;
use crate::named::motion::{Iso2, cut_region, move_faces};
use crate::named::order::{OrderRequest, Within, relayer};
use crate::named::squash::check_pins;

fn not_a_triangle(why: &str) -> NamedFoldError {
    NamedFoldError::NotThisFold(format!("a rabbit ear needs a triangular flap under `at`: {why}"))
}

/// Rabbit-ears the triangular flap under `at` at its corner nearest `corner`, the new point laid toward `toward`.
pub fn rabbit_ear(
    mesh: &mut Mesh,
    pins: &[DVec2],
    at: DVec2,
    corner: DVec2,
    toward: DVec2,
    step: usize,
) -> Result<(), NamedFoldError> {
    if !(at.is_finite() && corner.is_finite() && toward.is_finite()) {
        return Err(NamedFoldError::BadNumber("at, corner and toward"));
    }
    let eps = WELD_EPS * mesh.size();
    let size = mesh.size();
    FlatView::read(mesh)?;
    let top = faces_under(mesh, at).first().map(|h| h.face).ok_or(NamedFoldError::NothingUnder(at.x, at.y))?;
    let outline: Vec<DVec2> = mesh.face(top).vertices.iter().map(|&v| mesh.vertex(v).world.truncate()).collect();
    let corners = corners_of(&outline, eps);
    let [p, q, r] = match corners.as_slice() {
        &[p, q, r] => [p, q, r],
        _ => return Err(not_a_triangle(&format!("the face under it has {} corners", corners.len()))),
    };
    // A: the ear's corner; B, C the others, so that A, B, C run counter-clockwise.
    let mut tri = [p, q, r];
    let ai = (0..3).min_by(|&i, &j| (tri[i] - corner).length().total_cmp(&(tri[j] - corner).length())).unwrap_or(0);
    tri.rotate_left(ai);
    let [a, mut b, mut c] = tri;
    if cross2(b - a, c - a) < 0.0 {
        std::mem::swap(&mut b, &mut c);
    }
    let (la, lb, lc) = ((c - b).length(), (c - a).length(), (b - a).length());
    let incentre = (a * la + b * lb + c * lc) / (la + lb + lc);
    let bc = (c - b).normalize();
    let d = b + bc * (incentre - b).dot(bc);
    // The ear points toward C (from D) when `toward` lies on C's side: then the sector at B stays.
    let toward_c = (toward - d).dot(bc) >= 0.0;
    // The flap: every face lying within the triangle (the layers of the flap under `at`).
    let triangle = [a, b, c];
    let flap: Vec<FaceId> = mesh
        .face_ids()
        .filter(|&f| mesh.face(f).vertices.iter().all(|&v| in_convex(&triangle, mesh.vertex(v).world.truncate(), eps)))
        .collect();
    let line = |from: DVec2, to: DVec2| FoldLine::new(from, to, size);
    let (ia, ib, ic, id) = (line(incentre, a)?, line(incentre, b)?, line(incentre, c)?, line(incentre, d)?);
    let mut faces = flap;
    for l in [&ia, &ib, &ic, &id] {
        faces = cut_region(mesh, &faces, l, step);
    }
    // Around I counter-clockwise: A, B, D, C; each face by the sector its centre lies in.
    let rays = [a, b, d, c].map(|p| p - incentre);
    let sector_of = |f: FaceId| {
        let vs = &mesh.face(f).vertices;
        let centre = vs.iter().map(|&v| mesh.vertex(v).world.truncate()).sum::<DVec2>() / vs.len() as f64 - incentre;
        (0..4).find(|&k| cross2(rays[k], centre) >= 0.0 && cross2(centre, rays[(k + 1) % 4]) >= 0.0).unwrap_or(0)
    };
    // Sectors: 0 = AIB, 1 = BID, 2 = DIC, 3 = CIA.
    let (r_ib, r_ic, r_id) = (Iso2::reflect(&ib), Iso2::reflect(&ic), Iso2::reflect(&id));
    let motions: [Option<(Iso2, Within)>; 4] = if toward_c {
        [Some((r_ib, Within::Reversed)), None, Some((r_id, Within::Reversed)), Some((r_id.after(r_ic), Within::Kept))]
    } else {
        [Some((r_id.after(r_ib), Within::Kept)), Some((r_id, Within::Reversed)), None, Some((r_ic, Within::Reversed))]
    };
    let mut motion = vec![None; mesh.face_count()];
    let mut group = vec![None; mesh.face_count()];
    let mut moved = Vec::new();
    for &f in &faces {
        let k = sector_of(f);
        if let Some((m, _)) = motions[k] {
            motion[f.index()] = Some(m);
            group[f.index()] = Some(k);
            moved.push(f);
        }
    }
    check_pins(mesh, pins, &moved, eps)?;
    let before = FlatView::read(mesh)?;
    move_faces(mesh, &motion, eps)?;
    let within: Vec<Within> = motions.iter().map(|m| m.map_or(Within::Kept, |(_, w)| w)).collect();
    // The sides fold up toward the viewer over what stays; the ear's outer half lies on top.
    let rank = |f: FaceId| match group[f.index()] {
        None => 0,
        Some(k) if motions[k].is_some_and(|(_, w)| w == Within::Kept) => 2,
        Some(_) => 1,
    };
    let prefer = |f: FaceId, g: FaceId| rank(f) >= rank(g);
    relayer(mesh, &OrderRequest { before: &before, group: &group, within: &within, fixed: Vec::new(), prefer: &prefer })
}

/// A polygon's corners: its points without those that lie on the line through their neighbours.
fn corners_of(poly: &[DVec2], eps: f64) -> Vec<DVec2> {
    let n = poly.len();
    (0..n)
        .filter(|&i| {
            let (prev, here, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            let base = (next - prev).length();
            base > eps && cross2(here - prev, next - prev).abs() / base > eps
        })
        .map(|i| poly[i])
        .collect()
}
