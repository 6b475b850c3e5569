//! The error enums of the core's boundaries. Each message says what was wrong and where.

use thiserror::Error;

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
}

/// Why a crease stroke was refused.
#[derive(Debug, Error, PartialEq)]
pub enum CreaseError {
    #[error("the stroke has zero length")]
    ZeroLength,
    #[error("the stroke from ({0:.4}, {1:.4}) to ({2:.4}, {3:.4}) crosses no paper")]
    MissesPaper(f64, f64, f64, f64),
    #[error("stroke points must be finite numbers")]
    NotFinite,
}

/// Why a fold was refused.
#[derive(Debug, Error, PartialEq)]
pub enum FoldError {
    #[error("there is no paper under ({0:.4}, {1:.4})")]
    NothingUnder(f64, f64),
    #[error("the touched face has no crease to fold about")]
    NoCrease,
    #[error("no crease of the paper under the touch lies on the named axis")]
    AxisNotACrease,
    #[error("the axis does not divide the paper: folding about it would tear the sheet")]
    WouldTear,
    #[error("the fold would move pinned paper; unpin it first")]
    MovesPinned,
    #[error("the fold angle must be a finite number of degrees")]
    BadAngle,
    #[error(
        "the top flap is joined to the layers under it beyond the axis: it cannot turn alone without tearing them; \
         crease those layers along the axis too, or fold with `layers: all`"
    )]
    FlapBound,
    #[error(
        "paper lies on the flap on the side it would turn to: the flap would pass through it; turn the other way, \
         or fold those layers with it (`layers: all`)"
    )]
    LayerInTheWay,
    #[error(
        "at {0:.1}° of the turn the flap would pass through paper that does not move with it; fold less far, or move \
         that paper first"
    )]
    PassesThrough(f64),
}

/// A broken mesh invariant, found by [`crate::Mesh::validate`].
#[derive(Debug, Error, PartialEq)]
pub enum MeshError {
    #[error("face {0} has fewer than three corners")]
    TooFewCorners(u32),
    #[error("face {0} is not convex and counter-clockwise in sheet space")]
    NotConvex(u32),
    #[error("side {1}-{2} of face {0} is not an edge of the mesh")]
    MissingEdge(u32, u32, u32),
    #[error("edge {0} is used by {1} faces on one side")]
    EdgeOveruse(u32, usize),
    #[error("edge {0} is a {1} but has {2} faces")]
    EdgeFaceCount(u32, &'static str, usize),
    #[error("border edge {0} does not lie on the sheet outline (a T-junction or a hole)")]
    BorderOffOutline(u32),
    #[error("face areas add up to {0}, the sheet has {1}")]
    AreaMismatch(f64, f64),
    #[error("vertex {0} has a position that is not finite")]
    NotFinite(u32),
}

/// A solver run that went wrong and was rolled back.
#[derive(Debug, Error, PartialEq)]
pub enum SolverError {
    #[error("the solver diverged (NaN or blow-up after {0} iterations); the paper was put back as it was")]
    Diverged(usize),
}

/// Why an operation could not be applied. The document is unchanged.
#[derive(Debug, Error, PartialEq)]
pub enum OpError {
    #[error(transparent)]
    Crease(#[from] CreaseError),
    #[error(transparent)]
    Fold(#[from] FoldError),
    #[error(transparent)]
    Solver(#[from] SolverError),
    #[error("there is no paper under ({0:.4}, {1:.4})")]
    NothingUnder(f64, f64),
    #[error("there is no pin near ({0:.4}, {1:.4})")]
    NoPinThere(f64, f64),
    #[error("{0} must be finite numbers")]
    NotFinite(&'static str),
    #[error("the operation broke the mesh ({0}); it was undone")]
    Mesh(#[from] MeshError),
    #[error(transparent)]
    Named(#[from] crate::named::NamedFoldError),
}

/// Why a fold script could not be read or replayed.
#[derive(Debug, Error)]
pub enum ScriptError {
    #[error("not JSON: {0}")]
    Json(String),
    #[error("`format` must be \"kamiori-script\"")]
    Format,
    #[error("version {0} is not supported (this build reads versions 1 and 2)")]
    Version(u64),
    #[error("{0}")]
    Field(String),
    #[error("paper: {0}")]
    Paper(#[from] PaperError),
    #[error("step {step} op {op}: {message}")]
    BadOp { step: usize, op: usize, message: String },
    #[error("step {step} op {op} ({name}): {source}")]
    Failed { step: usize, op: usize, name: &'static str, source: OpError },
}

/// Why a FOLD file could not be read.
#[derive(Debug, Error)]
pub enum FoldFormatError {
    #[error("not JSON: {0}")]
    Json(String),
    #[error("its `kamiori:script`: {0}")]
    Script(#[from] ScriptError),
    #[error(transparent)]
    Import(#[from] ImportError),
}

/// Where in a crease-pattern file a line came from: its text line (.cp, .opx), or its FOLD edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A line of the file's text, from 1.
    Line(usize),
    /// `edges_vertices[i]` of a FOLD file, from 0.
    Edge(usize),
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Origin::Line(n) => write!(f, "line {n}"),
            Origin::Edge(i) => write!(f, "`edges_vertices[{i}]`"),
        }
    }
}

/// Why a crease pattern (.cp, .opx, a FOLD crease pattern without `kamiori:script`) could not become a sheet.
#[derive(Debug, Error, PartialEq)]
pub enum ImportError {
    #[error("not a fold script, a FOLD file or a crease pattern (.cp, .opx): {0}")]
    Unrecognised(String),
    #[error("{at}: {what}")]
    BadLine { at: Origin, what: String },
    #[error("{0}")]
    Opx(String),
    #[error("a FOLD file without `kamiori:script` opens as a crease pattern, and this one cannot be read as one: {0}")]
    Fold(crate::crease_pattern::CreasePatternError),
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
}
