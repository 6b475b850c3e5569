//! Each named fold as creases, motions and a layer order (see the module docs of [`crate::named`]).

use std::collections::BTreeSet;

use glam::DVec2;

use crate::geometry::in_convex;
use crate::geometry::tolerance::WELD_EPS;
use crate::mesh::Mesh;
use crate::mesh::{FaceId, VertexId};
use crate::named::flap::{CutFlap, cut_flap, flood, seeds, vertex_side};
use crate::named::flat_view::FlatView;
use crate::named::line::FoldLine;
use crate::named::order::{OrderRequest, Within, relayer};
use crate::named::{FlapLayers, NamedFoldError, ReverseKind, SinkKind};

/// A named fold with its points in the top view (world x, y).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NamedFold {
    /// Valley (toward the viewer) or mountain (behind) fold of the flap on `at`'s side of the line.
    Valley { line: [DVec2; 2], at: DVec2, layers: FlapLayers, mountain: bool },
    /// The flap's part beyond the line turns back between (inside) or round (outside) its own layers.
    Reverse { line: [DVec2; 2], at: DVec2, kind: ReverseKind },
    /// A pocket's spine from `from` is lifted and pressed flat onto the ray from `from` through `to`.
    Squash { at: DVec2, from: DVec2, to: DVec2 },
    /// The corner nearest `at` swings up over the line from `from` to `to`, its sides folding in behind.
    Petal { at: DVec2, from: DVec2, to: DVec2 },
    /// The point on `at`'s side of the line is pushed in.
    Sink { line: [DVec2; 2], at: DVec2, kind: SinkKind },
    /// Two parallel folds `width` apart: valley on the line, mountain beyond it (a zig-zag).
    Pleat { line: [DVec2; 2], at: DVec2, width: f64 },
    /// Two reverse folds `width` apart: the flap's part beyond the line turns in and back out.
    Crimp { line: [DVec2; 2], at: DVec2, width: f64, kind: ReverseKind },
    /// A triangular flap's two sides meeting at `corner` fold onto each other along their bisectors and the new
    /// point lies flat toward `toward`.
    RabbitEar { at: DVec2, corner: DVec2, toward: DVec2 },
}

/// Makes a named fold on a flat mesh. `pins` are the sheet points held down. Creases made are recorded in `step`.
/// On error the mesh may be half-changed: callers fold a copy.
pub fn fold_named(mesh: &mut Mesh, pins: &[DVec2], fold: &NamedFold, step: usize) -> Result<(), NamedFoldError> {
    FlatView::read(mesh)?;
    match *fold {
        NamedFold::Valley { line, at, layers, mountain } => {
            valley(mesh, pins, line, at, Pick::Layers(layers), mountain, step).map(|_| ())
        }
        NamedFold::Reverse { line, at, kind } => {
            reverse(mesh, pins, line, at, kind, Pick::Layers(FlapLayers::FLAP), step).map(|_| ())
        }
        NamedFold::Pleat { line, at, width } => pleat(mesh, pins, line, at, width, step),
        NamedFold::Crimp { line, at, width, kind } => crimp(mesh, pins, line, at, width, kind, step),
        NamedFold::Squash { at, from, to } => crate::named::squash::squash(mesh, pins, at, from, to, step),
        NamedFold::Petal { at, from, to } => crate::named::petal::petal(mesh, pins, at, from, to, step),
        NamedFold::Sink { line, at, kind } => sink(mesh, pins, line, at, kind, step),
        NamedFold::RabbitEar { at, corner, toward } => {
            crate::named::rabbit_ear::rabbit_ear(mesh, pins, at, corner, toward, step)
        }
    }
}

/// A flap cut along its line, with the order as it was and the faces that move.
struct Prepared {
    line: FoldLine,
    cut: CutFlap,
    before: FlatView,
    moved: Vec<bool>,
}

/// Where a fold's flap starts from.
#[derive(Clone, Debug)]
enum Pick {
    /// As the script says: the flap under `at`, the top n layers, or all.
    Layers(FlapLayers),
    /// These faces (the part of an earlier fold of the same op that the second line cuts again).
    Faces(Vec<FaceId>),
}

/// Picks the flap on `at`'s side of the line, cuts it there and checks that no pin holds it.
fn prepare(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    pick: Pick,
    step: usize,
) -> Result<Prepared, NamedFoldError> {
    if !at.is_finite() {
        return Err(NamedFoldError::BadNumber("at"));
    }
    let line = FoldLine::new(line[0], line[1], mesh.size())?.facing(at)?;
    let seeds = match pick {
        Pick::Layers(layers) => seeds(mesh, &line, at, layers)?,
        Pick::Faces(faces) => faces
            .into_iter()
            .filter(|&f| mesh.face(f).vertices.iter().any(|&v| vertex_side(mesh, &line, v) > 0))
            .collect(),
    };
    let flooded = flood(mesh, &line, &seeds);
    let cut = cut_flap(mesh, &line, &flooded, step)?;
    let before = FlatView::read(mesh)?;
    let mut moved = vec![false; mesh.face_count()];
    cut.moving.iter().for_each(|f| moved[f.index()] = true);
    let eps = WELD_EPS * mesh.size();
    if cut.moving.iter().any(|&f| pins.iter().any(|&p| in_convex(&mesh.face_sheet(f), p, eps))) {
        return Err(NamedFoldError::MovesPinned);
    }
    Ok(Prepared { line, cut, before, moved })
}

/// One group (0) of the faces that moved.
fn groups_of(moved: &[bool]) -> Vec<Option<usize>> {
    moved.iter().map(|&m| m.then_some(0)).collect()
}

/// Mirrors the moving faces' vertices across the line.
fn reflect_moving(mesh: &mut Mesh, line: &FoldLine, moved: &[bool]) {
    let mut seen = vec![false; mesh.vertex_count()];
    let moving: Vec<VertexId> = mesh
        .faces()
        .filter(|(f, _)| moved[f.index()])
        .flat_map(|(_, face)| face.vertices.clone())
        .filter(|v| !std::mem::replace(&mut seen[v.index()], true))
        .collect();
    for v in moving {
        if vertex_side(mesh, line, v) != 0 {
            let p = mesh.vertex(v).world;
            mesh.set_world(v, line.reflect(p));
        }
    }
}

fn valley(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    pick: Pick,
    mountain: bool,
    step: usize,
) -> Result<Vec<FaceId>, NamedFoldError> {
    let p = prepare(mesh, pins, line, at, pick, step)?;
    reflect_moving(mesh, &p.line, &p.moved);
    let up = !mountain;
    let fixed = p.cut.hinges.iter().map(|&(m, r)| (m, r, up)).collect();
    let moved = &p.moved;
    let prefer = |f: FaceId, g: FaceId| if moved[f.index()] && !moved[g.index()] { up } else { !up };
    let group = groups_of(moved);
    let within = [Within::Reversed];
    relayer(mesh, &OrderRequest { before: &p.before, group: &group, within: &within, fixed, prefer: &prefer })?;
    Ok(p.cut.moving)
}

/// The layers a fold's hinges lie in: for each hinge's staying face, how many hinge faces lie above and below it
/// along the same stretch of the line.
fn hinge_layers(mesh: &Mesh, line: &FoldLine, before: &FlatView, hinges: &[(FaceId, FaceId)]) -> Vec<(usize, usize)> {
    let span = |f: FaceId| {
        let along: Vec<f64> = mesh
            .face(f)
            .vertices
            .iter()
            .filter(|&&v| vertex_side(mesh, line, v) == 0)
            .map(|&v| (mesh.vertex(v).world.truncate() - line.origin).dot(line.dir))
            .collect();
        let lo = along.iter().copied().fold(f64::MAX, f64::min);
        let hi = along.iter().copied().fold(f64::MIN, f64::max);
        (lo, hi)
    };
    let staying: Vec<FaceId> = hinges.iter().map(|h| h.1).collect::<BTreeSet<_>>().into_iter().collect();
    let spans: Vec<(f64, f64)> = staying.iter().map(|&f| span(f)).collect();
    hinges
        .iter()
        .map(|&(_, r)| {
            let i = staying.iter().position(|&s| s == r).unwrap_or(0);
            let (lo, hi) = spans[i];
            let mut counts = (0, 0);
            for (j, &s) in staying.iter().enumerate() {
                let (a, b) = spans[j];
                if s == r || a.max(lo) >= b.min(hi) - line.eps {
                    continue;
                }
                match before.is_above(s, r) {
                    Some(true) => counts.0 += 1,
                    Some(false) => counts.1 += 1,
                    None => {}
                }
            }
            counts
        })
        .collect()
}

/// A sink: every layer on `at`'s side of the line turns back over it, into the middle of the layers that stay.
/// Open: as an inside reverse fold through all of them (each layer's point goes in, the point turns inside out).
/// Closed: the point goes in as one block, its layers' order turned over with it (they stay wrapped).
fn sink(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    kind: SinkKind,
    step: usize,
) -> Result<(), NamedFoldError> {
    let nest = match kind {
        SinkKind::Open => Nest::InsideOut,
        SinkKind::Closed => Nest::Block,
    };
    reverse_nested(mesh, pins, line, at, ReverseKind::Inside, Pick::Layers(FlapLayers::ALL), nest, step).map(|_| ())
}

/// How the layers of a point turned back into a flap nest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Nest {
    /// Each half of the flap's layers turns inside out (reverse folds, open sinks).
    InsideOut,
    /// The point's layers keep their wrapping, turned over as one block (closed sinks).
    Block,
}

fn reverse(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    kind: ReverseKind,
    pick: Pick,
    step: usize,
) -> Result<Vec<FaceId>, NamedFoldError> {
    reverse_nested(mesh, pins, line, at, kind, pick, Nest::InsideOut, step)
}

#[allow(clippy::too_many_arguments)]
fn reverse_nested(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    kind: ReverseKind,
    pick: Pick,
    nest: Nest,
    step: usize,
) -> Result<Vec<FaceId>, NamedFoldError> {
    let pick_is_all = matches!(pick, Pick::Layers(FlapLayers::Named(crate::named::NamedLayers::All)));
    let p = prepare(mesh, pins, line, at, pick, step)?;
    let layers = hinge_layers(mesh, &p.line, &p.before, &p.cut.hinges);
    if layers.iter().all(|&(a, b)| a + b == 0) {
        return Err(NamedFoldError::NotThisFold(
            "a reverse fold needs a flap of two or more layers joined along a folded edge that the line crosses".into(),
        ));
    }
    reflect_moving(mesh, &p.line, &p.moved);
    // Inside: each layer's tip turns toward the flap's middle; outside: away from it.
    let inward = |(above, below): (usize, usize)| below >= above;
    let fixed: Vec<(FaceId, FaceId, bool)> = p
        .cut
        .hinges
        .iter()
        .zip(&layers)
        .map(|(&(m, r), &l)| (m, r, if kind == ReverseKind::Inside { !inward(l) } else { inward(l) }))
        .collect();
    let moved = &p.moved;
    let before = &p.before;
    // A tip face against paper that stayed goes where its own hinge layer went relative to that paper.
    let partner: Vec<Option<FaceId>> = {
        let mut v = vec![None; mesh.face_count()];
        p.cut.hinges.iter().for_each(|&(m, r)| v[m.index()] = Some(r));
        v
    };
    // Which half of the flap (upper: more of its layers below) each tip face's hinge layer is in.
    let mut upper: Vec<Option<bool>> = vec![None; mesh.face_count()];
    for (&(m, _), &(above, below)) in p.cut.hinges.iter().zip(&layers) {
        upper[m.index()] = Some(below >= above);
    }
    let hinge_value: std::collections::BTreeMap<(FaceId, FaceId), bool> =
        fixed.iter().map(|&(m, r, v)| ((m, r), v)).collect();
    // A sink's points meet many layers at once: its hinges are only preferred, the solver finds how they nest.
    let fixed = if pick_is_all { Vec::new() } else { fixed };
    let prefer = |f: FaceId, g: FaceId| {
        if let Some(&v) = hinge_value.get(&(f, g)) {
            return v;
        }
        if let Some(&v) = hinge_value.get(&(g, f)) {
            return !v;
        }
        if moved[f.index()] && moved[g.index()] {
            // The tip's layers nest inside out within each half of the flap; the halves keep their order.
            let was = before.is_above(f, g).unwrap_or(true);
            return match (upper[f.index()], upper[g.index()]) {
                (Some(a), Some(b)) if a == b => !was,
                _ => was,
            };
        }
        let (m, r, flip) = if moved[f.index()] { (f, g, false) } else { (g, f, true) };
        let side = partner[m.index()].and_then(|h| before.is_above(h, r)).unwrap_or(true);
        side != flip
    };
    let group = groups_of(moved);
    let within = [if nest == Nest::Block { Within::Reversed } else { Within::Free }];
    let request = OrderRequest { before, group: &group, within: &within, fixed, prefer: &prefer };
    match relayer(mesh, &request) {
        // A flap of many layers (a narrowed, already reversed neck) may not let every hinge of an inside reverse
        // turn the way the halves say once the tip turns out past the flap's outline: then the hinges are only
        // preferred and the solver finds how the tip's layers nest between the flap's. (An outside reverse is
        // not retried: wrapped round the flap or refused.)
        Err(NamedFoldError::NoLayerOrder(_)) if kind == ReverseKind::Inside && !request.fixed.is_empty() => {
            relayer(mesh, &OrderRequest { fixed: Vec::new(), ..request })?
        }
        // An outside reverse wraps the turned point round the flap: where the flap reaches past the point's turned
        // folded edge (a line leaning back toward the tip) no order exists, and the reason says what to change.
        Err(NamedFoldError::NoLayerOrder(why)) if kind == ReverseKind::Outside => {
            return Err(NamedFoldError::NotThisFold(format!(
                "the outside reverse fold cannot lie flat: the turned point must wrap round the flap, and the flap \
                 reaches past the point's turned folded edge (lean the line away from the tip) ({why})"
            )));
        }
        other => other?,
    }
    Ok(p.cut.moving)
}

/// The line parallel to `line` at `width` toward `at` (in the top view).
fn offset_line(line: [DVec2; 2], at: DVec2, width: f64) -> Result<[DVec2; 2], NamedFoldError> {
    if !width.is_finite() || width <= 0.0 {
        return Err(NamedFoldError::BadNumber("width"));
    }
    let dir = (line[1] - line[0]).normalize_or_zero();
    if dir == DVec2::ZERO {
        return Err(NamedFoldError::BadLine);
    }
    let mut normal = dir.perp();
    if normal.dot(at - line[0]) < 0.0 {
        normal = -normal;
    }
    Ok([line[0] + normal * width, line[1] + normal * width])
}

fn pleat(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    width: f64,
    step: usize,
) -> Result<(), NamedFoldError> {
    let second = offset_line(line, at, width)?;
    let first = FoldLine::new(line[0], line[1], mesh.size())?;
    // The valley brings everything beyond the first line over; the second line and `at` land mirrored.
    let moved = valley(mesh, pins, line, at, Pick::Layers(FlapLayers::FLAP), false, step)?;
    let mirrored = [second[0], second[1]].map(|p| first.reflect(p.extend(0.0)).truncate());
    let at_mirrored = first.reflect(at.extend(0.0)).truncate();
    // The far part turns back toward where it came from (a zig-zag): a valley fold of the top flap beyond the
    // mirrored second line, which is a mountain on the paper's front as diagrams draw it.
    valley(mesh, pins, mirrored, at_mirrored, Pick::Faces(moved), false, step).map(|_| ())
}

fn crimp(
    mesh: &mut Mesh,
    pins: &[DVec2],
    line: [DVec2; 2],
    at: DVec2,
    width: f64,
    kind: ReverseKind,
    step: usize,
) -> Result<(), NamedFoldError> {
    let second = offset_line(line, at, width)?;
    let first = FoldLine::new(line[0], line[1], mesh.size())?;
    let moved = reverse(mesh, pins, line, at, kind, Pick::Layers(FlapLayers::FLAP), step)?;
    let mirrored = [second[0], second[1]].map(|p| first.reflect(p.extend(0.0)).truncate());
    let at_mirrored = first.reflect(at.extend(0.0)).truncate();
    // The far part turns back between the middle part's own layers, for both crimps: then each layer zig-zags
    // (base, middle, far part stacked in that order), inside the flap for an inside crimp, round it for an
    // outside one. (An outside second reverse would wrap the far part round the middle's layers and through the
    // first fold's hinge: no flat state.)
    reverse(mesh, pins, mirrored, at_mirrored, ReverseKind::Inside, Pick::Faces(moved), step).map(|_| ())
}
