//! ORIPA / Oriedita `.cp` files: one line per segment, `type x1 y1 x2 y2`.
//!
//! Types: 0 auxiliary (dropped), 1 border or cut, 2 mountain, 3 valley, 4 unassigned (ORIPA). Oriedita's reader
//! takes any other type as a flat crease (`F`); so does this one, and says how many it saw.

use glam::DVec2;

use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish, oripa_line_type};
use crate::mesh::Assignment;

const SHAPE: &str = "`type x1 y1 x2 y2`";

/// Reads the lines of a `.cp` file. The first line that is not a segment names the file as something else.
pub(super) fn parse(text: &str) -> Result<Parsed, ImportError> {
    let mut parsed = Parsed::default();
    let (mut aux, mut other) = (0usize, 0usize);
    for (i, line) in text.lines().enumerate() {
        let at = Origin::Line(i + 1);
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let Some((kind, coords)) = fields(line) else {
            let what = format!("{at} is `{}`, not {SHAPE}", shorten(line));
            return Err(if parsed.lines.is_empty() && aux == 0 {
                ImportError::Unrecognised(what)
            } else {
                ImportError::BadLine { at, what: format!("`{}` is not {SHAPE}", shorten(line)) }
            });
        };
        if coords.iter().any(|c| !c.is_finite()) {
            return Err(ImportError::BadLine { at, what: "a coordinate is not a finite number".into() });
        }
        let assignment = match oripa_line_type(kind) {
            Some(None) => {
                aux += 1;
                continue;
            }
            Some(Some(a)) => a,
            None if kind > 4 => {
                other += 1;
                Assignment::Flat
            }
            None => {
                let k = kind;
                let what = format!("type {k} is not a line type (0 aux, 1 border, 2 mountain, 3 valley, 4 unassigned)");
                return Err(ImportError::BadLine { at, what });
            }
        };
        let (a, b) = (DVec2::new(coords[0], coords[1]), DVec2::new(coords[2], coords[3]));
        parsed.lines.push(RawLine { a, b, assignment, at, angle_deg: None });
    }
    if aux > 0 {
        parsed.notes.push(format!("{aux} auxiliary line(s) (type 0) were left out"));
    }
    if other > 0 {
        parsed.notes.push(format!("{other} line(s) of types above 4 were read as flat creases (F), as Oriedita does"));
    }
    Ok(parsed)
}

/// The type and the four coordinates of a line, if it has that shape.
fn fields(line: &str) -> Option<(i64, [f64; 4])> {
    let mut tokens = line.split_whitespace();
    let kind: i64 = tokens.next()?.parse().ok()?;
    let mut coords = [0.0; 4];
    for c in &mut coords {
        *c = tokens.next()?.parse().ok()?;
    }
    tokens.next().is_none().then_some((kind, coords))
}

/// At most 40 characters of a line, for messages.
pub(super) fn shorten(line: &str) -> String {
    let mut s: String = line.chars().take(40).collect();
    if line.chars().count() > 40 {
        s.push('…');
    }
    s
}

/// Reads a `.cp` file.
pub fn import_cp(text: &str) -> Result<Imported, ImportError> {
    finish(parse(text)?, YAxis::Down)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_map_to_assignments_and_aux_lines_go() {
        let p =
            parse("1 0 0 1 0\n2 0 0 1 1\n\n3 0 1 1 0\n0 0 0 0.5 0.5\n4 0 0.5 1 0.5\n7 0.5 0 0.5 1\n").expect("reads");
        let letters: String = p.lines.iter().map(|l| l.assignment.letter()).collect();
        assert_eq!(letters, "BMVUF");
        assert_eq!(p.lines[2].at, Origin::Line(4));
        assert_eq!(p.notes.len(), 2, "{:?}", p.notes);
    }

    #[test]
    fn garbage_first_line_is_not_a_crease_pattern() {
        let err = parse("hello world\n").expect_err("refused");
        assert!(matches!(err, ImportError::Unrecognised(_)), "{err}");
        assert!(err.to_string().contains("line 1 is `hello world`"), "{err}");
    }

    #[test]
    fn bad_later_line_names_its_number() {
        let err = parse("1 0 0 1 0\n2 0 0 1\n").expect_err("refused");
        assert_eq!(err.to_string(), "line 2: `2 0 0 1` is not `type x1 y1 x2 y2`");
        let err = parse("1 0 0 1 0\n2 0 NaN 1 1\n").expect_err("refused");
        assert_eq!(err.to_string(), "line 2: a coordinate is not a finite number");
        let err = parse("1 0 0 1 0\n-2 0 0 1 1\n").expect_err("refused");
        assert!(err.to_string().starts_with("line 2: type -2"), "{err}");
    }
}
