//! The symbols of a step as plain data (world (x, y) of the top view): the Yoshizawa–Randlett vocabulary, one
//! variant per kind of step, whatever op made it. [`super::symbols_for_ops`] derives them from version-1 ops; the
//! named folds of version 2 map onto their variants directly.

use glam::DVec2;
use kamiori_core::TurnAxis;

/// A line segment in world (x, y).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub a: DVec2,
    pub b: DVec2,
}

impl Segment {
    pub fn new(a: DVec2, b: DVec2) -> Self {
        Self { a, b }
    }
    pub fn length(&self) -> f64 {
        self.a.distance(self.b)
    }
    /// Whether `other` lies on this segment's line, to `eps`.
    pub fn collinear(&self, other: &Segment, eps: f64) -> bool {
        let dir = (self.b - self.a).normalize_or_zero();
        let off = |p: DVec2| (p - self.a).perp_dot(dir).abs();
        dir != DVec2::ZERO && off(other.a) <= eps && off(other.b) <= eps
    }
}

/// Where the moving point of a fold starts and where it lands (world (x, y)): the arrow runs from one to the other.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    pub from: DVec2,
    pub to: DVec2,
}

/// What a step shows, drawn in the Yoshizawa–Randlett convention.
#[derive(Clone, Debug, PartialEq)]
pub enum Symbol {
    /// A crease made without folding (a v1 `crease` with no fold on its line): the line, dashed as a valley.
    Crease { line: Segment },
    /// Valley line (dashed) and a curved arrow with a full head.
    ValleyFold { line: Segment, motion: Motion },
    /// Mountain line (dash-dot-dot) and a curved arrow with a hollow head.
    MountainFold { line: Segment, motion: Motion },
    /// Fold and unfold: the line (valley or mountain) and an arrow that goes and comes back (a head at both ends).
    FoldUnfold { line: Segment, mountain: bool, motion: Motion },
    /// Inside reverse fold: mountain line, a push arrow at `push`, the flap's way in.
    InsideReverse { line: Segment, push: DVec2, motion: Motion },
    /// Outside reverse fold: valley line, the flap wrapping round (hollow-headed arrow).
    OutsideReverse { line: Segment, motion: Motion },
    /// Squash fold: the valley line, a push arrow on the spine, the flap's way.
    Squash { line: Segment, push: DVec2, motion: Motion },
    /// Petal fold: the valley line the corner lifts over, the sides' creases (mountain), the lifting arrow.
    Petal { line: Segment, sides: Vec<Segment>, motion: Motion },
    /// Sink: mountain line and a push arrow at the point that goes in (`open` or closed).
    Sink { line: Segment, push: DVec2, open: bool },
    /// Rabbit ear: valley lines, a mountain line, the arrow of the ear.
    RabbitEar { valleys: Vec<Segment>, mountain: Option<Segment>, motion: Motion },
    /// Crimp: a mountain and a valley line, the arrow.
    Crimp { mountain: Segment, valley: Segment, motion: Motion },
    /// Pleat: a mountain and a valley line, a zig-zag arrow.
    Pleat { mountain: Segment, valley: Segment, motion: Motion },
    /// Turn the model over (the looping arrow).
    TurnOver { axis: TurnAxis },
    /// Turn the model in the view plane (the circle arrow and the angle).
    Rotate { degrees: f64 },
    /// A finger holds the paper here (circle and dot).
    Pin { at: DVec2 },
    /// Pull the paper from here to there (straight arrow).
    Pull { from: DVec2, to: DVec2 },
    /// Repeat (the arrow with a tick per time) `times` times; `behind`: on the other side.
    Repeat { motion: Motion, times: u32, behind: bool },
}

impl Symbol {
    /// The symbol as a reader sees it from below: a fold toward the top is a fold away from them (valley and
    /// mountain swap, in crimps and pleats too) and a turn in the view plane goes the other way. Its points stay
    /// world (x, y): the view's frame mirrors them.
    pub fn seen_from_below(&self) -> Symbol {
        match self.clone() {
            Self::ValleyFold { line, motion } => Self::MountainFold { line, motion },
            Self::MountainFold { line, motion } => Self::ValleyFold { line, motion },
            Self::FoldUnfold { line, mountain, motion } => Self::FoldUnfold { line, mountain: !mountain, motion },
            Self::Crimp { mountain, valley, motion } => Self::Crimp { mountain: valley, valley: mountain, motion },
            Self::Pleat { mountain, valley, motion } => Self::Pleat { mountain: valley, valley: mountain, motion },
            Self::Rotate { degrees } => Self::Rotate { degrees: -degrees },
            other => other,
        }
    }
}

/// The kind of a symbol: the SVG class of its group, and what tests check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SymbolKind {
    Crease,
    ValleyFold,
    MountainFold,
    FoldUnfold,
    InsideReverse,
    OutsideReverse,
    Squash,
    Petal,
    Sink,
    RabbitEar,
    Crimp,
    Pleat,
    TurnOver,
    Rotate,
    Pin,
    Pull,
    Repeat,
    /// Repeat on the other side (a step after a turn over that does what the step before it did).
    RepeatBehind,
}

impl SymbolKind {
    /// The SVG class of the symbol's group.
    pub fn class(self) -> &'static str {
        match self {
            Self::Crease => "crease",
            Self::ValleyFold => "valley-fold",
            Self::MountainFold => "mountain-fold",
            Self::FoldUnfold => "fold-unfold",
            Self::InsideReverse => "inside-reverse",
            Self::OutsideReverse => "outside-reverse",
            Self::Squash => "squash",
            Self::Petal => "petal",
            Self::Sink => "sink",
            Self::RabbitEar => "rabbit-ear",
            Self::Crimp => "crimp",
            Self::Pleat => "pleat",
            Self::TurnOver => "turn-over",
            Self::Rotate => "rotate",
            Self::Pin => "pin",
            Self::Pull => "pull",
            Self::Repeat => "repeat",
            Self::RepeatBehind => "repeat-behind",
        }
    }
}

impl Symbol {
    pub fn kind(&self) -> SymbolKind {
        match self {
            Self::Crease { .. } => SymbolKind::Crease,
            Self::ValleyFold { .. } => SymbolKind::ValleyFold,
            Self::MountainFold { .. } => SymbolKind::MountainFold,
            Self::FoldUnfold { .. } => SymbolKind::FoldUnfold,
            Self::InsideReverse { .. } => SymbolKind::InsideReverse,
            Self::OutsideReverse { .. } => SymbolKind::OutsideReverse,
            Self::Squash { .. } => SymbolKind::Squash,
            Self::Petal { .. } => SymbolKind::Petal,
            Self::Sink { .. } => SymbolKind::Sink,
            Self::RabbitEar { .. } => SymbolKind::RabbitEar,
            Self::Crimp { .. } => SymbolKind::Crimp,
            Self::Pleat { .. } => SymbolKind::Pleat,
            Self::TurnOver { .. } => SymbolKind::TurnOver,
            Self::Rotate { .. } => SymbolKind::Rotate,
            Self::Pin { .. } => SymbolKind::Pin,
            Self::Pull { .. } => SymbolKind::Pull,
            Self::Repeat { behind: false, .. } => SymbolKind::Repeat,
            Self::Repeat { behind: true, .. } => SymbolKind::RepeatBehind,
        }
    }

    /// The world points the symbol is drawn at (the step's view is framed to hold them).
    pub fn anchor_points(&self) -> Vec<DVec2> {
        let seg = |s: &Segment| [s.a, s.b];
        let mo = |m: &Motion| [m.from, m.to];
        match self {
            Self::Crease { line } => seg(line).to_vec(),
            Self::ValleyFold { line, motion }
            | Self::MountainFold { line, motion }
            | Self::FoldUnfold { line, motion, .. }
            | Self::OutsideReverse { line, motion } => [seg(line), mo(motion)].concat(),
            Self::InsideReverse { line, push, motion } | Self::Squash { line, push, motion } => {
                [seg(line).as_slice(), &mo(motion), &[*push]].concat()
            }
            Self::Petal { line, sides, motion } => {
                let mut p = [seg(line), mo(motion)].concat();
                p.extend(sides.iter().flat_map(seg));
                p
            }
            Self::Sink { line, push, .. } => [seg(line).as_slice(), &[*push]].concat(),
            Self::RabbitEar { valleys, mountain, motion } => {
                let mut p: Vec<DVec2> = valleys.iter().flat_map(seg).collect();
                p.extend(mountain.iter().flat_map(seg));
                p.extend(mo(motion));
                p
            }
            Self::Crimp { mountain, valley, motion } | Self::Pleat { mountain, valley, motion } => {
                [seg(mountain), seg(valley), mo(motion)].concat()
            }
            Self::TurnOver { .. } | Self::Rotate { .. } => Vec::new(),
            Self::Pin { at } => vec![*at],
            Self::Pull { from, to } => vec![*from, *to],
            Self::Repeat { motion, .. } => mo(motion).to_vec(),
        }
    }
}
