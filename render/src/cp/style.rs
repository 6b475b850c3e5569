//! Line styles per assignment: the ORIPA / Origami Simulator colours, and Yoshizawa-Randlett dashes.

use std::str::FromStr;

use kamiori_core::Assignment;
use thiserror::Error;

/// `colors`: solid lines coloured by assignment. `diagram`: the same colours with Yoshizawa-Randlett line
/// patterns (valley dashed, mountain dash-dot-dot), so the picture still reads in black and white.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CpStyle {
    #[default]
    Colors,
    Diagram,
}

#[derive(Debug, Error, PartialEq)]
#[error("unknown crease-pattern style `{0}` (use `colors` or `diagram`)")]
pub struct ParseStyleError(pub String);

impl FromStr for CpStyle {
    type Err = ParseStyleError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "colors" | "colours" => Ok(Self::Colors),
            "diagram" => Ok(Self::Diagram),
            _ => Err(ParseStyleError(s.to_owned())),
        }
    }
}

/// A line pattern, in multiples of the crease width.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dash {
    Solid,
    /// Valley: long dashes.
    Dashed,
    /// Mountain: a dash and two dots.
    DashDotDot,
    /// Unassigned: dots.
    Dotted,
}

impl Dash {
    /// On and off lengths, alternating, starting with "on", in crease widths; empty for a solid line.
    pub fn pattern(self) -> &'static [f32] {
        match self {
            Self::Solid => &[],
            Self::Dashed => &[6.0, 3.0],
            Self::DashDotDot => &[7.0, 2.0, 1.0, 2.0, 1.0, 2.0],
            Self::Dotted => &[1.0, 2.0],
        }
    }
}

/// How one assignment's lines look.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStyle {
    /// sRGB colour.
    pub rgb: [u8; 3],
    /// Width in multiples of the crease width.
    pub width: f32,
    pub dash: Dash,
}

const BLACK: [u8; 3] = [0, 0, 0];
const RED: [u8; 3] = [0xff, 0, 0];
const BLUE: [u8; 3] = [0, 0, 0xff];
const LIGHT_GREY: [u8; 3] = [0xc0, 0xc0, 0xc0];
const MAGENTA: [u8; 3] = [0xff, 0, 0xff];
const GREEN: [u8; 3] = [0, 0xc0, 0];

/// Border lines are this many crease widths wide.
const BORDER_WIDTH: f32 = 2.0;
/// Flat and facet lines are thinner than folds.
const FLAT_WIDTH: f32 = 0.75;
/// Cuts are a little heavier than folds.
const CUT_WIDTH: f32 = 1.5;

/// The order lines are drawn in, bottom first: faint lines under folds, the border on top. `J` is not drawn.
pub const DRAW_ORDER: [Assignment; 6] = [
    Assignment::Flat,
    Assignment::Unassigned,
    Assignment::Cut,
    Assignment::Valley,
    Assignment::Mountain,
    Assignment::Border,
];

/// The look of an assignment's lines in a style; `None` for lines not drawn (`J`, joins, are not creases).
pub fn line_style(style: CpStyle, assignment: Assignment) -> Option<LineStyle> {
    let diagram = style == CpStyle::Diagram;
    let pick = |dash: Dash| if diagram { dash } else { Dash::Solid };
    let (rgb, width, dash) = match assignment {
        Assignment::Border => (BLACK, BORDER_WIDTH, Dash::Solid),
        Assignment::Mountain => (RED, 1.0, pick(Dash::DashDotDot)),
        Assignment::Valley => (BLUE, 1.0, pick(Dash::Dashed)),
        Assignment::Flat => (LIGHT_GREY, FLAT_WIDTH, Dash::Solid),
        Assignment::Unassigned => (MAGENTA, 1.0, pick(Dash::Dotted)),
        Assignment::Cut => (GREEN, CUT_WIDTH, Dash::Solid),
        Assignment::Join => return None,
    };
    Some(LineStyle { rgb, width, dash })
}

/// The SVG stroke colour Origami Simulator's importer reads for an assignment (its `typeForStroke`): black
/// border, red mountain, blue valley, green cut, yellow facet/triangulation (`F`), magenta undriven hinge (`U`).
/// `J` has no colour there (Rabbit Ear reads yellow as `J`; Kamiori does not write joins).
pub fn svg_color(assignment: Assignment) -> Option<&'static str> {
    Some(match assignment {
        Assignment::Border => "#000000",
        Assignment::Mountain => "#ff0000",
        Assignment::Valley => "#0000ff",
        Assignment::Cut => "#00ff00",
        Assignment::Flat => "#ffff00",
        Assignment::Unassigned => "#ff00ff",
        Assignment::Join => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn styles_parse_by_name() {
        assert_eq!("colors".parse(), Ok(CpStyle::Colors));
        assert_eq!("diagram".parse(), Ok(CpStyle::Diagram));
        assert!("fancy".parse::<CpStyle>().is_err());
    }

    #[test]
    fn every_drawn_assignment_has_a_style_and_an_svg_colour() {
        for a in DRAW_ORDER {
            assert!(line_style(CpStyle::Colors, a).is_some() && svg_color(a).is_some());
        }
        assert_eq!(line_style(CpStyle::Diagram, Assignment::Join), None);
    }

    #[test]
    fn dash_patterns_alternate_on_and_off() {
        for d in [Dash::Dashed, Dash::DashDotDot, Dash::Dotted] {
            assert!(d.pattern().len() % 2 == 0 && d.pattern().iter().all(|&l| l > 0.0));
        }
    }
}
