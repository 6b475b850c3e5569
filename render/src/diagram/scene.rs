//! The paper of a diagram step: faces as flat fills in front and back colours, drawn bottom to top in the model's
//! layer order, each with its own edges (outline and folded edges in line art, flat creases thin), so what a face
//! covers is hidden and a face's edges show where nothing lies on them.

use glam::{DVec2, DVec3};
use kamiori_core::{Color, EdgeKind, Model, Note, PaperSpec};

use super::draw::{DRAWING_SIDE, INK};
use super::{Drawing, Group, PathEl, Pen, Shape, Symbol, note_points, note_shapes, symbol_shapes};

/// Outline and folded edges, in drawing units.
pub const OUTLINE_WIDTH: f64 = 1.5;
/// Existing (flat) creases: thin.
pub const CREASE_WIDTH: f64 = 0.55;
const CREASE_COLOR: Color = Color([0x2a, 0x26, 0x24]);
/// Two faces beside an edge whose normals differ by more than this are folded there (degrees).
const FOLDED_EDGE_DEG: f64 = 1.0;
/// The margin round the framed content, as a fraction of the drawing's side.
const MARGIN_FRACTION: f64 = 0.1;
/// The margin when a corner symbol (turn over, rotate) is drawn.
const CORNER_MARGIN_FRACTION: f64 = 0.16;

/// Which side the step is seen from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum View {
    /// Looking down -z (the default view; fold scripts' coordinates).
    #[default]
    Top,
    /// From below (x mirrored, the back layers on top).
    Bottom,
}

/// Where world (x, y) lands in a drawing: a square of [`DRAWING_SIDE`] units holding a world box with a margin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewFrame {
    pub view: View,
    centre: DVec2,
    scale: f64,
}

impl ViewFrame {
    /// The frame that holds the world points `points` (world (x, y)), centred, with a margin.
    pub fn fit(points: impl IntoIterator<Item = DVec2>, view: View) -> Self {
        Self::fit_with_margin(points, view, MARGIN_FRACTION)
    }

    /// [`ViewFrame::fit`] with a margin of `margin` times the drawing's side on each side.
    pub fn fit_with_margin(points: impl IntoIterator<Item = DVec2>, view: View, margin: f64) -> Self {
        let (lo, hi) = points
            .into_iter()
            .filter(|p| p.is_finite())
            .fold((DVec2::MAX, DVec2::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)));
        let (lo, hi) = if lo.cmple(hi).all() { (lo, hi) } else { (DVec2::ZERO, DVec2::ONE) };
        let extent = (hi - lo).max_element().max(1e-9);
        let scale = DRAWING_SIDE * (1.0 - 2.0 * margin.clamp(0.0, 0.45)) / extent;
        Self { view, centre: (lo + hi) / 2.0, scale }
    }

    /// The drawing point of a world (x, y).
    pub fn to_drawing(&self, world: DVec2) -> DVec2 {
        let d = (world - self.centre) * self.scale;
        let x = if self.view == View::Bottom { -d.x } else { d.x };
        DVec2::new(DRAWING_SIDE / 2.0 + x, DRAWING_SIDE / 2.0 - d.y)
    }

    /// Drawing units per world unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }
}

/// The paper of `model` as shapes: faces bottom to top (as seen from `frame.view`), each filled with the colour
/// of the side it shows and stroked along its outline and folded edges, then its flat creases thin.
pub fn paper_shapes(model: &Model, paper: &PaperSpec, thickness: f64, frame: &ViewFrame) -> Vec<Shape> {
    let mesh = &model.mesh;
    let positions = mesh.world_positions();
    let toward = if frame.view == View::Bottom { -1.0 } else { 1.0 };
    let normals: Vec<DVec3> = mesh.face_ids().map(|f| mesh.face_normal(f)).collect();
    let order = draw_order(model, thickness, frame.view);
    let sides = mesh.edge_faces();
    let folded_cos = FOLDED_EDGE_DEG.to_radians().cos();
    let outline_pen = Pen { width: OUTLINE_WIDTH, color: INK, dash: Vec::new(), round: true };
    let crease_pen = Pen { width: CREASE_WIDTH, color: CREASE_COLOR, dash: Vec::new(), round: true };
    let mut shapes = Vec::with_capacity(3 * order.len());
    for &i in &order {
        let face = mesh.face(kamiori_core::FaceId::from_index(i));
        let pts: Vec<DVec2> = face.vertices.iter().map(|v| frame.to_drawing(positions[v.index()].truncate())).collect();
        if pts.len() < 3 {
            continue;
        }
        let front_shows = normals[i].z * toward >= 0.0;
        let fill = if front_shows { paper.front } else { paper.back };
        // The fill's own thin stroke closes the hairline seams antialiasing leaves between neighbouring faces.
        let seam = Pen { width: 0.6, color: fill, dash: Vec::new(), round: true };
        shapes.push(Shape { path: polygon(&pts), fill: Some(fill), stroke: Some(seam), group: Group::Paper });
        let (mut lines, mut creases) = (Vec::new(), Vec::new());
        let n = face.vertices.len();
        for k in 0..n {
            let (a, b) = (face.vertices[k], face.vertices[(k + 1) % n]);
            let Some(e) = mesh.edge_between(a, b) else { continue };
            let segment = [pts[k], pts[(k + 1) % n]];
            match mesh.edge(e).kind {
                EdgeKind::Border => lines.push(segment),
                EdgeKind::Facet => {}
                EdgeKind::Crease => {
                    let s = sides[e.index()];
                    let folded = match (s.left, s.right) {
                        (Some(l), Some(r)) => normals[l.index()].dot(normals[r.index()]) < folded_cos,
                        _ => true,
                    };
                    if folded { lines.push(segment) } else { creases.push(segment) }
                }
            }
        }
        if !creases.is_empty() {
            shapes.push(Shape {
                path: segments(&creases),
                fill: None,
                stroke: Some(crease_pen.clone()),
                group: Group::Paper,
            });
        }
        if !lines.is_empty() {
            shapes.push(Shape {
                path: segments(&lines),
                fill: None,
                stroke: Some(outline_pen.clone()),
                group: Group::Paper,
            });
        }
    }
    shapes
}

/// The indices of `model`'s faces from the farthest to the nearest as seen from `view`: by the mean height of each
/// face lifted to its layer (`thickness` apart), ties by stack rank. A diagram paints them in this order.
pub(crate) fn draw_order(model: &Model, thickness: f64, view: View) -> Vec<usize> {
    let mesh = &model.mesh;
    let positions = mesh.world_positions();
    let thickness = if thickness.is_finite() { thickness.max(0.0) } else { 0.0 };
    let offsets = model.stacking().offsets(thickness);
    let toward = if view == View::Bottom { -1.0 } else { 1.0 };
    let mut order: Vec<(f64, i64, usize)> = mesh
        .faces()
        .map(|(id, face)| {
            let i = id.index();
            let z = face.vertices.iter().map(|v| positions[v.index()].z + offsets[i].z).sum::<f64>()
                / face.vertices.len().max(1) as f64;
            (toward * z, (toward as i64) * face.stack, i)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(b.2.cmp(&a.2)));
    order.into_iter().map(|(_, _, i)| i).collect()
}

/// A drawing of `model` with `symbols`, framed to the model's bounding box and the symbols' points.
pub fn model_drawing(model: &Model, paper: &PaperSpec, thickness: f64, symbols: &[Symbol], view: View) -> Drawing {
    step_drawing(model, paper, thickness, symbols, &[], view)
}

/// [`model_drawing`] with the step's pen notes over it (framed to hold them too). `symbols` are as seen from the
/// top; from the bottom they are drawn as a reader there sees them ([`Symbol::seen_from_below`]).
pub fn step_drawing(
    model: &Model,
    paper: &PaperSpec,
    thickness: f64,
    symbols: &[Symbol],
    notes: &[Note],
    view: View,
) -> Drawing {
    let mut points: Vec<DVec2> = model.mesh.vertices().map(|(_, v)| v.world.truncate()).collect();
    points.extend(symbols.iter().flat_map(Symbol::anchor_points));
    points.extend(note_points(notes));
    let centre = model_centre(model);
    // Arrows bulge off their chord: hold the bulge too.
    for s in symbols {
        points.extend(super::draw::bulge_points(s, centre));
    }
    // The turn-over and rotate symbols sit in the top right corner: leave them room.
    let corner = symbols.iter().any(|s| matches!(s, Symbol::TurnOver { .. } | Symbol::Rotate { .. }));
    let frame = ViewFrame::fit_with_margin(points, view, if corner { CORNER_MARGIN_FRACTION } else { MARGIN_FRACTION });
    let mut shapes = paper_shapes(model, paper, thickness, &frame);
    let seen: Vec<Symbol> = match view {
        View::Top => symbols.to_vec(),
        View::Bottom => symbols.iter().map(Symbol::seen_from_below).collect(),
    };
    let (symbol_shapes, texts) = symbol_shapes(&seen, &frame, centre);
    shapes.extend(symbol_shapes);
    let (ink, note_texts) = note_shapes(notes, &frame);
    shapes.extend(ink);
    let mut texts = texts;
    texts.extend(note_texts);
    Drawing { size: DVec2::splat(DRAWING_SIDE), shapes, texts }
}

/// The centre of the model's bounding box in world (x, y).
pub fn model_centre(model: &Model) -> DVec2 {
    model.centre().truncate()
}

pub(crate) fn polygon(pts: &[DVec2]) -> Vec<PathEl> {
    let mut path = Vec::with_capacity(pts.len() + 1);
    for (k, &p) in pts.iter().enumerate() {
        path.push(if k == 0 { PathEl::MoveTo(p) } else { PathEl::LineTo(p) });
    }
    path.push(PathEl::Close);
    path
}

fn segments(segs: &[[DVec2; 2]]) -> Vec<PathEl> {
    segs.iter().flat_map(|[a, b]| [PathEl::MoveTo(*a), PathEl::LineTo(*b)]).collect()
}
