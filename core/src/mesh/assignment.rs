//! What an edge of the mesh is or is meant to become, with the FOLD `edges_assignment` letters.

use crate::geometry::arrangement::LineKind;

/// What a crease-pattern line is, with the FOLD `edges_assignment` letters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Assignment {
    /// `B`: the sheet's outline.
    Border,
    /// `M`: a mountain fold.
    Mountain,
    /// `V`: a valley fold.
    Valley,
    /// `F`: a flat crease or a facet (triangulation) line: it exists but does not fold.
    Flat,
    /// `U`: a crease whose direction is not known.
    Unassigned,
    /// `C`: a cut.
    Cut,
    /// `J`: a join (an edge that is not a crease yet); exporters usually skip it.
    Join,
}

impl Assignment {
    /// Every assignment, in FOLD's order of letters.
    pub const ALL: [Assignment; 7] =
        [Self::Border, Self::Mountain, Self::Valley, Self::Flat, Self::Unassigned, Self::Cut, Self::Join];

    /// The FOLD letter (upper case).
    pub fn letter(self) -> char {
        match self {
            Self::Border => 'B',
            Self::Mountain => 'M',
            Self::Valley => 'V',
            Self::Flat => 'F',
            Self::Unassigned => 'U',
            Self::Cut => 'C',
            Self::Join => 'J',
        }
    }

    /// The assignment of a FOLD letter, in either case; `None` for any other character.
    pub fn from_letter(letter: char) -> Option<Self> {
        let upper = letter.to_ascii_uppercase();
        Self::ALL.into_iter().find(|a| a.letter() == upper)
    }
}

/// A crease line as a crease pattern plans it: its assignment and, where the pattern folds it short of flat, its
/// fold angle (degrees, valley positive). What the arrangement carries for each line of a sheet's creases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannedLine {
    pub assignment: Assignment,
    pub angle_deg: Option<f64>,
}

impl LineKind for PlannedLine {
    const BORDER: Self = Self { assignment: Assignment::Border, angle_deg: None };
    fn rank(self) -> u8 {
        self.assignment.rank()
    }
}

impl LineKind for Assignment {
    const BORDER: Self = Self::Border;
    /// Where lines coincide the border wins, then a mountain or valley, then an unassigned crease, then a flat one.
    fn rank(self) -> u8 {
        match self {
            Self::Border | Self::Cut => 0,
            Self::Mountain | Self::Valley => 1,
            Self::Unassigned => 2,
            Self::Flat | Self::Join => 3,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_round_trip_in_either_case() {
        for a in Assignment::ALL {
            assert_eq!(Assignment::from_letter(a.letter()), Some(a));
            assert_eq!(Assignment::from_letter(a.letter().to_ascii_lowercase()), Some(a));
        }
        assert_eq!(Assignment::from_letter('X'), None);
    }
}
