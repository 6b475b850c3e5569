//! The sheet a document starts from: its shape in sheet space, its two colours, and its split into convex faces.

use glam::DVec2;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use thiserror::Error;

use crate::geometry::arrangement::{self, ArrangeError, Segment};
use crate::geometry::tolerance::{IMPORT_WELD_EPS, OUTLINE_AREA_EPS, OUTLINE_STRAIGHT_EPS};
use crate::geometry::{bounds, cross2, segments_touch, signed_area};
use crate::limits::{self, MAX_CREASE_LINES, MAX_OUTLINE_POINTS, TooLarge};
use crate::mesh::{Assignment, Mesh, PlannedLine};

/// Why a `paper` spec describes no sheet.
#[derive(Debug, Error, PartialEq)]
pub enum PaperError {
    #[error("paper size {0} must be a positive finite number")]
    BadSize(f64),
    #[error("paper shape `{0}` needs `size` as {1}")]
    SizeKind(&'static str, &'static str),
    #[error("paper shape `polygon` needs `points`")]
    MissingPoints,
    #[error("paper points must be finite numbers")]
    NotFinite,
    #[error("the paper polygon has no area (fewer than 3 distinct corners, or all on a line)")]
    NoArea,
    #[error("the paper polygon is not simple: its sides {0} and {1} touch")]
    SelfIntersecting(usize, usize),
    #[error("paper creases[{0}]: its points must be finite numbers")]
    CreaseNotFinite(usize),
    #[error(
        "paper creases[{0}]: it closes a loop inside a face that joins the rest at one point or by one line (a face with a hole)"
    )]
    CreaseFaceWithHole(usize),
    #[error("paper creases: the sheet has no face")]
    NoFace,
    #[error("paper creases: lines meet so nearly at one point or along one line that a face has no area")]
    CreasesDegenerate,
    #[error("paper: {0}")]
    TooLarge(#[from] TooLarge),
    #[error(
        "paper creases: they do not make a sheet that holds together ({0}); a crease that ends a hair from the border, just outside it, can do this"
    )]
    SheetBroken(crate::mesh::MeshError),
}

/// The `paper` object of a fold script.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperSpec {
    /// Square (default), rectangle or polygon.
    #[serde(default)]
    pub shape: PaperShape,
    /// Side of a square, or [width, height] of a rectangle, in sheet units. Default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<PaperSize>,
    /// Corners of a `polygon` sheet, in sheet space (either orientation, simple).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<[f64; 2]>>,
    /// Colour of the front (the side facing +z before any turn).
    #[serde(default = "Color::default_front")]
    pub front: Color,
    /// Colour of the back.
    #[serde(default = "Color::default_back")]
    pub back: Color,
    /// Creases the sheet comes with (an imported crease pattern), in sheet space, each with its planned
    /// assignment. Lines that cross are split where they meet; pieces outside the sheet or dangling are dropped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub creases: Option<Vec<PlannedCrease>>,
}

/// One entry of `paper.creases`: `{ "from": [u, v], "to": [u, v], "assignment": "M" | "V" | "F" | "U" }`, and
/// `"angle"` where the pattern folds it short of flat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannedCrease {
    pub from: [f64; 2],
    pub to: [f64; 2],
    pub assignment: PlannedFold,
    /// The planned fold angle in degrees (valley positive) where the pattern gives one short of ±180 (an
    /// Origami Simulator SVG line's opacity, a FOLD `edges_foldAngle`); absent for a flat fold.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
}

/// What a crease of the sheet is meant to become.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlannedFold {
    #[serde(rename = "M")]
    Mountain,
    #[serde(rename = "V")]
    Valley,
    /// A crease that exists and stays flat.
    #[serde(rename = "F")]
    Flat,
    /// A crease whose direction the pattern does not say.
    #[serde(rename = "U")]
    Unassigned,
}

impl From<PlannedFold> for Assignment {
    fn from(p: PlannedFold) -> Self {
        match p {
            PlannedFold::Mountain => Assignment::Mountain,
            PlannedFold::Valley => Assignment::Valley,
            PlannedFold::Flat => Assignment::Flat,
            PlannedFold::Unassigned => Assignment::Unassigned,
        }
    }
}

impl TryFrom<Assignment> for PlannedFold {
    type Error = Assignment;
    fn try_from(a: Assignment) -> Result<Self, Assignment> {
        match a {
            Assignment::Mountain => Ok(PlannedFold::Mountain),
            Assignment::Valley => Ok(PlannedFold::Valley),
            Assignment::Flat => Ok(PlannedFold::Flat),
            Assignment::Unassigned => Ok(PlannedFold::Unassigned),
            other => Err(other),
        }
    }
}

impl Default for PaperSpec {
    fn default() -> Self {
        Self {
            shape: PaperShape::Square,
            size: None,
            points: None,
            front: Color::default_front(),
            back: Color::default_back(),
            creases: None,
        }
    }
}

/// The outline kinds of DESIGN.md section 3.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperShape {
    #[default]
    Square,
    Rect,
    Polygon,
}

/// `size`: one number (square side) or two (rectangle width and height).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PaperSize {
    Side(f64),
    Dims([f64; 2]),
}

/// An sRGB colour, written `#rrggbb` in files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color(pub [u8; 3]);

impl Color {
    fn default_front() -> Self {
        Self([0xc8, 0x10, 0x2e])
    }
    fn default_back() -> Self {
        Self([0xf4, 0xf1, 0xea])
    }
    /// Parses `#rrggbb`.
    pub fn parse(text: &str) -> Option<Self> {
        let hex = text.strip_prefix('#')?;
        if hex.len() != 6 || !hex.is_ascii() {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        Some(Self([byte(0)?, byte(2)?, byte(4)?]))
    }
    /// The `#rrggbb` form.
    pub fn to_hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0[0], self.0[1], self.0[2])
    }
}

impl Serialize for Color {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_hex())
    }
}

impl<'de> Deserialize<'de> for Color {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Color::parse(&text).ok_or_else(|| serde::de::Error::custom(format!("colour `{text}` is not #rrggbb")))
    }
}

impl PaperSpec {
    /// The sheet outline, counter-clockwise in sheet space, or why the spec describes no paper.
    pub fn outline(&self) -> Result<Vec<DVec2>, PaperError> {
        let finite_positive = |x: f64| x.is_finite() && x > 0.0;
        match self.shape {
            PaperShape::Square => {
                let side = match self.size {
                    None => 1.0,
                    Some(PaperSize::Side(s)) => s,
                    Some(PaperSize::Dims(_)) => {
                        return Err(PaperError::SizeKind("square", "one number"));
                    }
                };
                if !finite_positive(side) {
                    return Err(PaperError::BadSize(side));
                }
                Ok(rectangle(side, side))
            }
            PaperShape::Rect => {
                let [w, h] = match self.size {
                    Some(PaperSize::Dims(d)) => d,
                    _ => return Err(PaperError::SizeKind("rect", "[width, height]")),
                };
                if !finite_positive(w) || !finite_positive(h) {
                    return Err(PaperError::BadSize(if finite_positive(w) { h } else { w }));
                }
                Ok(rectangle(w, h))
            }
            PaperShape::Polygon => {
                let points = self.points.as_ref().ok_or(PaperError::MissingPoints)?;
                simple_polygon(points)
            }
        }
    }
}

impl PaperSpec {
    /// The flat sheet this spec describes: its outline, with `creases` planarised on it (see
    /// [`crate::geometry::arrangement::build_sheet`]) when it has any.
    pub fn mesh(&self) -> Result<Mesh, PaperError> {
        let outline = self.outline()?;
        let Some(creases) = &self.creases else {
            return Ok(Mesh::from_outline(&outline));
        };
        limits::check("paper creases", creases.len(), MAX_CREASE_LINES)?;
        let mut segments = Vec::with_capacity(creases.len());
        for (i, c) in creases.iter().enumerate() {
            let (a, b) = (DVec2::from(c.from), DVec2::from(c.to));
            if !a.is_finite() || !b.is_finite() {
                return Err(PaperError::CreaseNotFinite(i));
            }
            let planned = PlannedLine { assignment: c.assignment.into(), angle_deg: c.angle };
            segments.push(Segment { a, b, assignment: planned, source: i });
        }
        let (min, max) = bounds(outline.iter().copied());
        let weld = IMPORT_WELD_EPS * (max - min).max_element();
        // The border keeps the polygon's straight corners (where an imported border line ended) as vertices.
        let mut ring: Vec<DVec2> = match (&self.points, self.shape) {
            (Some(points), PaperShape::Polygon) => points.iter().map(|&p| DVec2::from(p)).collect(),
            _ => outline.clone(),
        };
        ring.dedup_by(|a, b| a.distance(*b) <= weld);
        if ring.len() > 1 && ring[0].distance(ring[ring.len() - 1]) <= weld {
            ring.pop();
        }
        if signed_area(&ring) < 0.0 {
            ring.reverse();
        }
        match arrangement::build_sheet(&ring, &segments, weld) {
            Ok(sheet) => {
                // The arrangement's faces are checked once more as a mesh: a sliver the welding left outside the
                // outline is refused here rather than handed on as a broken document.
                let mesh = Mesh::from_planar(&outline, &sheet);
                mesh.validate().map_err(PaperError::SheetBroken)?;
                Ok(mesh)
            }
            Err(ArrangeError::FaceWithHole { source }) => Err(PaperError::CreaseFaceWithHole(source)),
            Err(ArrangeError::OpenBorder { .. }) => Err(PaperError::NoFace),
            Err(ArrangeError::Degenerate { .. }) => Err(PaperError::CreasesDegenerate),
            Err(ArrangeError::TooLarge(e)) => Err(PaperError::TooLarge(e)),
        }
    }
}

fn rectangle(w: f64, h: f64) -> Vec<DVec2> {
    vec![DVec2::ZERO, DVec2::new(w, 0.0), DVec2::new(w, h), DVec2::new(0.0, h)]
}

/// Checks a polygon is simple with area, drops collinear corners and orients it counter-clockwise.
fn simple_polygon(points: &[[f64; 2]]) -> Result<Vec<DVec2>, PaperError> {
    limits::check("polygon points", points.len(), MAX_OUTLINE_POINTS)?;
    if points.iter().flatten().any(|c| !c.is_finite()) {
        return Err(PaperError::NotFinite);
    }
    let mut poly: Vec<DVec2> = points.iter().map(|&p| DVec2::from(p)).collect();
    poly.dedup_by(|a, b| (*a - *b).length() == 0.0);
    if poly.len() > 1 && poly[0] == poly[poly.len() - 1] {
        poly.pop();
    }
    let extent = poly.iter().fold(0.0f64, |m, p| m.max(p.abs().max_element())).max(f64::MIN_POSITIVE);
    let mut i = 0;
    while poly.len() >= 3 && i < poly.len() {
        let n = poly.len();
        let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        if cross2(b - a, c - b).abs() <= OUTLINE_STRAIGHT_EPS * extent * extent && (b - a).dot(c - b) >= 0.0 {
            poly.remove(i);
        } else {
            i += 1;
        }
    }
    if poly.len() < 3 || signed_area(&poly).abs() <= OUTLINE_AREA_EPS * extent * extent {
        return Err(PaperError::NoArea);
    }
    if let Some((i, j)) = first_crossing(&poly) {
        return Err(PaperError::SelfIntersecting(i, j));
    }
    if signed_area(&poly) < 0.0 {
        poly.reverse();
    }
    Ok(poly)
}

/// The first pair of non-adjacent outline sides that touch, if any.
fn first_crossing(poly: &[DVec2]) -> Option<(usize, usize)> {
    let n = poly.len();
    for i in 0..n {
        for j in i + 1..n {
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue;
            }
            if segments_touch(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]) {
                return Some((i, j));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clockwise_polygon_is_reoriented_and_bowtie_refused() {
        let cw = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]];
        let spec = PaperSpec { shape: PaperShape::Polygon, points: Some(cw.to_vec()), ..PaperSpec::default() };
        assert!(signed_area(&spec.outline().expect("square")) > 0.0);
        let bowtie = [[0.0, 0.0], [2.0, 1.0], [2.0, 0.0], [0.0, 2.0]];
        let spec = PaperSpec { points: Some(bowtie.to_vec()), ..spec };
        assert!(matches!(spec.outline(), Err(PaperError::SelfIntersecting(..))));
    }

    #[test]
    fn colours_parse_and_print() {
        assert_eq!(Color::parse("#c8102e"), Some(Color([200, 16, 46])));
        assert_eq!(Color([1, 2, 255]).to_hex(), "#0102ff");
        assert_eq!(Color::parse("red"), None);
    }
}
