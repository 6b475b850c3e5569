//! Crease patterns from other tools (ORIPA / Oriedita `.cp` and `.opx`, any FOLD crease pattern) as a flat sheet
//! that already carries their creases, each remembering its planned mountain or valley.
//!
//! The file's lines become a [`PaperSpec`] (`shape: polygon` with the outline, and `creases`), so the fold script
//! of an imported pattern replays it (DESIGN.md section 3). On the way:
//! - **Orientation.** ORIPA, Oriedita and Rabbit Ear draw a .cp / .opx with y pointing down the screen (Java2D and
//!   SVG axes); Kamiori's v points up, so y is mirrored and the sheet looks as it does there. FOLD coordinates are
//!   kept as they are, as Kamiori's own FOLD files and `kamiori cp` keep them.
//! - **Normalising.** The outline's bounding box is moved to start at (0, 0) and scaled so its longer side is 1.
//! - **Outline.** The outer boundary of the border lines (type 1, FOLD `B` / `C`); without any, the convex hull
//!   of all lines (the notes say so). Border lines inside the sheet (cuts) are left out: a sheet has no cuts.
//! - **Planarising** ([`arrangement`]): split at crossings and T-junctions, weld at [`IMPORT_WELD_EPS`], drop
//!   duplicates, pieces outside the outline, dangling ends and loose loops, each counted in the notes.

use glam::DVec2;
use thiserror::Error;

use super::crease_pattern::CreasePatternError;
use crate::geometry::arrangement::{self, ArrangeError, Dropped, Segment, SheetEdgeKind};
use crate::geometry::tolerance::IMPORT_WELD_EPS;
use crate::geometry::{bounds, cross2, segment_distance};
use crate::limits::{self, MAX_CREASE_LINES, TooLarge};
use crate::mesh::{Assignment, PlannedLine};
use crate::paper::{PaperError, PaperShape, PaperSpec, PlannedCrease};

/// One line of a crease-pattern file, in the file's own coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RawLine {
    pub a: DVec2,
    pub b: DVec2,
    pub assignment: Assignment,
    pub at: Origin,
    /// The fold angle in degrees (valley positive) where the file gives one short of flat (an SVG line's
    /// opacity, a FOLD edge's `edges_foldAngle`); `None` for a flat fold or none given.
    pub angle_deg: Option<f64>,
}

/// ORIPA's line types, shared by `.cp` and `.opx`: `Some(None)` for 0 (an auxiliary line, left out), the
/// assignment of 1 (border or cut), 2 (mountain), 3 (valley) and 4 (unassigned); `None` for any other number.
pub(super) fn oripa_line_type(kind: i64) -> Option<Option<Assignment>> {
    match kind {
        0 => Some(None),
        1 => Some(Some(Assignment::Border)),
        2 => Some(Some(Assignment::Mountain)),
        3 => Some(Some(Assignment::Valley)),
        4 => Some(Some(Assignment::Unassigned)),
        _ => None,
    }
}

/// The lines a parser read, and what it left out.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Parsed {
    pub(super) lines: Vec<RawLine>,
    pub(super) notes: Vec<String>,
    /// Take the convex hull for the sheet when the border lines do not close (a FOLD file whose outline has a
    /// side assigned M or V, as some of Rabbit Ear's test files have), rather than refuse.
    pub(super) hull_when_open: bool,
}

/// A crease pattern turned into paper: the spec that builds the pre-creased sheet, and notes on what was left out.
#[derive(Clone, Debug, PartialEq)]
pub struct Imported {
    pub paper: PaperSpec,
    pub notes: Vec<String>,
    /// The sheet of a 3D folded form whose creases plan the angles they are folded to there: it opens folded
    /// (a first step collapses it to 100 %).
    pub folded: bool,
}

/// Which way the file's y axis points on its own tool's screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum YAxis {
    Up,
    Down,
}

/// Normalises the lines, finds the outline and planarises the creases on it, welding at [`IMPORT_WELD_EPS`].
pub(super) fn finish(parsed: Parsed, y: YAxis) -> Result<Imported, ImportError> {
    finish_welding(parsed, y, IMPORT_WELD_EPS)
}

/// [`finish`], welding points closer than `weld` (a fraction of the sheet's size).
pub(super) fn finish_welding(parsed: Parsed, y: YAxis, weld: f64) -> Result<Imported, ImportError> {
    let Parsed { lines, mut notes, hull_when_open } = parsed;
    if lines.is_empty() {
        return Err(ImportError::NoLines);
    }
    limits::check("crease lines", lines.len(), MAX_CREASE_LINES)?;
    let is_border = |l: &RawLine| l.assignment == Assignment::Border;
    let framing: Vec<&RawLine> = if lines.iter().any(is_border) {
        lines.iter().filter(|l| is_border(l)).collect()
    } else {
        lines.iter().collect()
    };
    let (lo, hi) = bounds(framing.iter().flat_map(|l| [l.a, l.b]));
    let size = (hi - lo).max_element();
    if !size.is_finite() || size <= 0.0 {
        return Err(if lines.iter().all(|l| l.a == l.b) { ImportError::AllZeroLength } else { ImportError::NoArea });
    }
    let to_sheet = |p: DVec2| match y {
        YAxis::Up => (p - lo) / size,
        YAxis::Down => DVec2::new(p.x - lo.x, hi.y - p.y) / size,
    };
    let lines: Vec<RawLine> = lines.iter().map(|l| RawLine { a: to_sheet(l.a), b: to_sheet(l.b), ..*l }).collect();
    let long: Vec<usize> = (0..lines.len()).filter(|&i| lines[i].a.distance(lines[i].b) > weld).collect();
    if long.is_empty() {
        return Err(ImportError::AllZeroLength);
    }
    let segment = |i: usize| Segment { a: lines[i].a, b: lines[i].b, assignment: planned_line(&lines[i]), source: i };
    let borders: Vec<Segment<PlannedLine>> =
        long.iter().copied().filter(|&i| is_border(&lines[i])).map(segment).collect();
    let outline = if borders.is_empty() {
        notes.push("the file has no border lines: the sheet is the convex hull of its lines".into());
        convex_hull(long.iter().flat_map(|&i| [lines[i].a, lines[i].b]).collect())
    } else {
        match arrangement::border_outline(&borders, weld) {
            Ok(outline) => outline,
            Err(ArrangeError::OpenBorder { .. }) if hull_when_open => {
                notes.push("the border lines do not close a sheet: the sheet is the convex hull of its lines".into());
                convex_hull(long.iter().flat_map(|&i| [lines[i].a, lines[i].b]).collect())
            }
            Err(e) => return Err(arrange_error(e, &lines)),
        }
    };
    // Border lines off the outline widened the first box: fit the outline itself to (0, 0)-(1, 1).
    let (lo, hi) = bounds(outline.iter().copied());
    let size = (hi - lo).max_element();
    if !size.is_finite() || size <= 0.0 {
        return Err(ImportError::NoArea);
    }
    let refit = |p: DVec2| (p - lo) / size;
    let outline: Vec<DVec2> = outline.into_iter().map(refit).collect();
    let lines: Vec<RawLine> = lines.iter().map(|l| RawLine { a: refit(l.a), b: refit(l.b), ..*l }).collect();
    let segment = |i: usize| Segment { a: lines[i].a, b: lines[i].b, assignment: planned_line(&lines[i]), source: i };
    let borders: Vec<Segment<PlannedLine>> = borders.iter().map(|s| segment(s.source)).collect();
    let spec = PaperSpec {
        shape: PaperShape::Polygon,
        points: Some(outline.iter().map(|p| p.to_array()).collect()),
        ..PaperSpec::default()
    };
    // Validated (simple, with area); the border keeps `ring`'s straight corners, where border lines ended.
    let ring = outline;
    let outline = spec.outline().map_err(|e| match e {
        PaperError::NoArea => ImportError::NoArea,
        e => ImportError::Outline(e),
    })?;
    let cuts = borders.iter().filter(|s| !on_outline(&outline, s, weld)).count();
    if cuts > 0 {
        notes.push(format!("{cuts} border or cut line(s) off the sheet's outline were left out (a sheet has no cuts)"));
    }
    let creases: Vec<Segment<PlannedLine>> =
        long.iter().copied().filter(|&i| !is_border(&lines[i])).map(segment).collect();
    let sheet = arrangement::build_sheet(&ring, &creases, weld).map_err(|e| arrange_error(e, &lines))?;
    let dropped = Dropped { zero_length: lines.len() - long.len(), ..sheet.dropped };
    notes.extend(dropped_notes(&dropped));
    let planned = sheet
        .edges
        .iter()
        .filter_map(|e| match e.kind {
            SheetEdgeKind::Crease(line) => {
                let [p, q] = e.ends.map(|v| sheet.points[v].to_array());
                let assignment = line.assignment.try_into().ok()?;
                Some(PlannedCrease { from: p, to: q, assignment, angle: line.angle_deg })
            }
            _ => None,
        })
        .collect();
    // The sheet's own border (with the points where creases meet it, as welded) is the outline, so that the
    // creases end exactly on it when the paper is built again from this spec.
    let welded = border_ring(&sheet).map(|ring| PaperSpec { points: Some(ring), ..spec.clone() });
    let spec = welded.filter(|s| s.outline().is_ok()).unwrap_or(spec);
    Ok(Imported { paper: fit_to_unit(PaperSpec { creases: Some(planned), ..spec }), notes, folded: false })
}

/// Moves and scales a polygon sheet and its creases so the outline's box starts at (0, 0) with a longer side of 1
/// (welding may have moved the border by up to the weld distance since the first fit).
fn fit_to_unit(mut spec: PaperSpec) -> PaperSpec {
    let Some(points) = &spec.points else { return spec };
    let (lo, hi) = bounds(points.iter().map(|&p| DVec2::from(p)));
    let size = (hi - lo).max_element();
    if !size.is_finite() || size <= 0.0 {
        return spec;
    }
    let fit = |p: [f64; 2]| ((DVec2::from(p) - lo) / size).to_array();
    spec.points = spec.points.map(|ps| ps.into_iter().map(fit).collect());
    if let Some(creases) = &mut spec.creases {
        for c in creases.iter_mut() {
            (c.from, c.to) = (fit(c.from), fit(c.to));
        }
    }
    spec
}

/// The points of a sheet's border edges in order around it, or `None` unless they make one loop.
fn border_ring<K>(sheet: &arrangement::PlanarSheet<K>) -> Option<Vec<[f64; 2]>> {
    let borders: Vec<[usize; 2]> =
        sheet.edges.iter().filter(|e| matches!(e.kind, SheetEdgeKind::Border)).map(|e| e.ends).collect();
    let mut next: std::collections::HashMap<usize, Vec<usize>> = std::collections::HashMap::new();
    for &[a, b] in &borders {
        next.entry(a).or_default().push(b);
        next.entry(b).or_default().push(a);
    }
    if borders.len() < 3 || next.values().any(|n| n.len() != 2) {
        return None;
    }
    let start = borders[0][0];
    let (mut prev, mut at) = (start, borders[0][1]);
    let mut ring = vec![start];
    while at != start {
        ring.push(at);
        let n = &next[&at];
        let step = if n[0] == prev { n[1] } else { n[0] };
        (prev, at) = (at, step);
        if ring.len() > borders.len() {
            return None;
        }
    }
    (ring.len() == borders.len()).then(|| ring.iter().map(|&v| sheet.points[v].to_array()).collect())
}

fn arrange_error(e: ArrangeError, lines: &[RawLine]) -> ImportError {
    let at = |source: usize| lines.get(source).map(|l| l.at);
    match e {
        ArrangeError::FaceWithHole { source } => match at(source) {
            Some(at) => ImportError::FaceWithHole { at },
            None => ImportError::BorderNotClosed,
        },
        ArrangeError::OpenBorder { source } => match source.and_then(at) {
            Some(at) => ImportError::OpenBorder { at },
            None => ImportError::BorderNotClosed,
        },
        ArrangeError::Degenerate { source } => ImportError::Degenerate { near: source.and_then(at) },
        ArrangeError::TooLarge(e) => ImportError::TooLarge(e),
    }
}

/// Whether a border segment lies along the outline (both ends and its middle within `eps` of it).
fn on_outline(outline: &[DVec2], s: &Segment<PlannedLine>, eps: f64) -> bool {
    let n = outline.len();
    let near = |p: DVec2| (0..n).any(|i| segment_distance(p, outline[i], outline[(i + 1) % n]) <= eps);
    near(s.a) && near(s.b) && near((s.a + s.b) / 2.0)
}

fn dropped_notes(d: &Dropped) -> Vec<String> {
    let mut notes = Vec::new();
    let mut say = |count: usize, what: &str| {
        if count > 0 {
            notes.push(format!("{count} {what}"));
        }
    };
    say(d.zero_length, "line(s) of zero length were left out");
    say(d.duplicates, "piece(s) lying on another line were merged into it");
    say(d.outside, "crease piece(s) outside the sheet were left out");
    say(d.dangling, "dangling crease piece(s) ending inside a face were left out");
    say(d.islands, "crease piece(s) in loops joined to nothing were left out");
    notes
}

/// The convex hull of points, counter-clockwise (Andrew's monotone chain).
fn convex_hull(mut points: Vec<DVec2>) -> Vec<DVec2> {
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let mut hull: Vec<DVec2> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> =
            if pass == 0 { Box::new(points.iter()) } else { Box::new(points.iter().rev()) };
        for &p in iter {
            while hull.len() >= start + 2
                && cross2(hull[hull.len() - 1] - hull[hull.len() - 2], p - hull[hull.len() - 1]) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// What the arrangement carries for a line of the file: its assignment and fold angle.
fn planned_line(line: &RawLine) -> PlannedLine {
    PlannedLine { assignment: line.assignment, angle_deg: line.angle_deg }
}

/// Where in a crease-pattern file a line came from: its text line (.cp, .opx), or its FOLD edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A line of the file's text, from 1.
    Line(usize),
    /// `edges_vertices[i]` of a FOLD file, from 0.
    Edge(usize),
    /// A triangle of an OBJ (its faces as triangulated, in file order), from 1.
    Triangle(usize),
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Origin::Line(n) => write!(f, "line {n}"),
            Origin::Edge(i) => write!(f, "`edges_vertices[{i}]`"),
            Origin::Triangle(n) => write!(f, "triangle {n}"),
        }
    }
}

/// Why a crease pattern (.cp, .opx, a FOLD crease pattern without `kamiori:script`) could not become a sheet.
#[derive(Debug, Error, PartialEq)]
pub enum ImportError {
    #[error("not a fold script, a FOLD file or a crease pattern (.cp, .opx, .svg): {0}")]
    Unrecognised(String),
    /// The text starts like XML (an .svg or .opx) but is not well formed.
    #[error("XML: {0}")]
    Xml(String),
    #[error("SVG: {0}")]
    Svg(String),
    #[error("{at}: {what}")]
    BadLine { at: Origin, what: String },
    #[error("{0}")]
    Opx(String),
    /// A Wavefront OBJ that is not one triangulated sheet.
    #[error("an OBJ mesh, but {0}")]
    Obj(String),
    #[error("a FOLD file without `kamiori:script` opens as a crease pattern, and this one cannot be read as one: {0}")]
    Fold(CreasePatternError),
    #[error("it has no crease-pattern lines (only auxiliary ones, or none)")]
    NoLines,
    #[error("every line has zero length")]
    AllZeroLength,
    #[error("its lines span no area (they all lie on one line)")]
    NoArea,
    #[error("{at}: the border does not close a sheet: this border line ends in the open")]
    OpenBorder { at: Origin },
    #[error("the border lines do not close a sheet")]
    BorderNotClosed,
    #[error(
        "{at}: this line closes a loop inside a face that joins the rest at one point or by one line (a face with a hole)"
    )]
    FaceWithHole { at: Origin },
    #[error("its outline is not a sheet: {0}")]
    Outline(PaperError),
    #[error(
        "{}lines meet so nearly at one point or along one line that a face has no area; \
         move them apart or join them in the drawing tool",
        near.map(|at| format!("{at}: ")).unwrap_or_default()
    )]
    Degenerate { near: Option<Origin> },
    #[error(transparent)]
    TooLarge(#[from] TooLarge),
}
