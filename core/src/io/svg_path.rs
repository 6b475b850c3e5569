//! SVG attribute grammars a crease pattern needs: number lists (`points`), path data (`d`) and `transform` lists.
//!
//! Path data reads every command of SVG 1.1 but arcs: `M L H V Z` in both absolute and relative forms, and the
//! Bézier curves `C S Q T` (and relative forms), each flattened into [`CURVE_PIECES`] straight pieces (Origami
//! Simulator ignores curves; a curved crease has to become lines to fold with rigid faces). An arc (`A`) is
//! refused.

use glam::{DAffine2, DVec2};

/// Straight pieces per Bézier curve of path data.
pub const CURVE_PIECES: usize = 8;

/// The numbers of an SVG list (`points`, a transform's arguments, path data), separated by white space and
/// commas, where a sign or a second `.` also starts a new number (`1.5.5-2` is 1.5, 0.5, -2).
pub fn numbers(text: &str) -> Result<Vec<f64>, String> {
    let mut scan = Scanner { text: text.as_bytes(), pos: 0 };
    let mut out = Vec::new();
    while scan.skip_separators() {
        out.push(scan.number().ok_or_else(|| format!("`{}` is not a list of numbers", shorten(text)))?);
    }
    Ok(out)
}

/// The points of a `polyline` or `polygon` (`x,y x,y ...`); an odd count of numbers is refused.
pub fn points(text: &str) -> Result<Vec<DVec2>, String> {
    let nums = numbers(text)?;
    if nums.len() % 2 != 0 {
        return Err(format!("`points` has an odd count of numbers ({})", nums.len()));
    }
    Ok(nums.chunks_exact(2).map(|p| DVec2::new(p[0], p[1])).collect())
}

/// The straight segments of path data, in the path's own coordinates.
pub fn path_segments(d: &str) -> Result<Vec<[DVec2; 2]>, String> {
    let mut scan = Scanner { text: d.as_bytes(), pos: 0 };
    let mut pen = PathPen::default();
    let mut command: Option<u8> = None;
    while scan.skip_separators() {
        let c = scan.text[scan.pos];
        if c.is_ascii_alphabetic() {
            scan.pos += 1;
            command = Some(c);
            if c == b'z' || c == b'Z' {
                pen.close();
                command = None;
            }
            continue;
        }
        let Some(cmd) = command else {
            return Err(format!("path data `{}` has numbers before a command", shorten(d)));
        };
        let arity = match cmd.to_ascii_uppercase() {
            b'M' | b'L' | b'T' => 2,
            b'H' | b'V' => 1,
            b'C' => 6,
            b'S' | b'Q' => 4,
            b'A' => return Err("path data with arcs (`A`) is not read: turn arcs into lines".into()),
            _ => return Err(format!("path data has an unknown command `{}`", cmd as char)),
        };
        let mut args = [0.0; 6];
        for slot in args.iter_mut().take(arity) {
            scan.skip_separators();
            *slot = scan.number().ok_or_else(|| format!("path data `{}`: a number is missing", shorten(d)))?;
        }
        pen.command(cmd, &args[..arity]);
        // After a moveto, further pairs are implicit linetos (SVG 1.1, 8.3.2).
        command = match cmd {
            b'M' => Some(b'L'),
            b'm' => Some(b'l'),
            c => Some(c),
        };
    }
    Ok(pen.segments)
}

/// The pen of path data: where it is, where its subpath started, the last control point, what it drew.
#[derive(Default)]
struct PathPen {
    at: DVec2,
    start: DVec2,
    /// The second control point of the last curve command (for `S` and `T`), and whether it was cubic.
    last_control: Option<(DVec2, bool)>,
    segments: Vec<[DVec2; 2]>,
}

impl PathPen {
    fn command(&mut self, cmd: u8, a: &[f64]) {
        let relative = cmd.is_ascii_lowercase();
        let origin = if relative { self.at } else { DVec2::ZERO };
        let pt = |i: usize| origin + DVec2::new(a[i], a[i + 1]);
        let mut control = None;
        match cmd.to_ascii_uppercase() {
            b'M' => {
                self.at = pt(0);
                self.start = self.at;
            }
            b'L' => self.line_to(pt(0)),
            b'H' => self.line_to(DVec2::new(if relative { self.at.x + a[0] } else { a[0] }, self.at.y)),
            b'V' => self.line_to(DVec2::new(self.at.x, if relative { self.at.y + a[0] } else { a[0] })),
            b'C' => control = Some(self.cubic(pt(0), pt(2), pt(4))),
            b'S' => control = Some(self.cubic(self.reflected(true), pt(0), pt(2))),
            b'Q' => control = Some(self.quadratic(pt(0), pt(2))),
            b'T' => control = Some(self.quadratic(self.reflected(false), pt(0))),
            _ => {}
        }
        self.last_control = control;
    }

    fn line_to(&mut self, to: DVec2) {
        self.segments.push([self.at, to]);
        self.at = to;
    }

    fn close(&mut self) {
        if self.at != self.start {
            self.segments.push([self.at, self.start]);
        }
        self.at = self.start;
        self.last_control = None;
    }

    /// The first control point of a smooth curve: the last one mirrored through the pen, if it was of that kind.
    fn reflected(&self, cubic: bool) -> DVec2 {
        match self.last_control {
            Some((c, was_cubic)) if was_cubic == cubic => 2.0 * self.at - c,
            _ => self.at,
        }
    }

    fn cubic(&mut self, c1: DVec2, c2: DVec2, to: DVec2) -> (DVec2, bool) {
        let p0 = self.at;
        self.flatten(|t| {
            let s = 1.0 - t;
            p0 * (s * s * s) + c1 * (3.0 * s * s * t) + c2 * (3.0 * s * t * t) + to * (t * t * t)
        });
        (c2, true)
    }

    fn quadratic(&mut self, c: DVec2, to: DVec2) -> (DVec2, bool) {
        let p0 = self.at;
        self.flatten(|t| {
            let s = 1.0 - t;
            p0 * (s * s) + c * (2.0 * s * t) + to * (t * t)
        });
        (c, false)
    }

    fn flatten(&mut self, curve: impl Fn(f64) -> DVec2) {
        for k in 1..=CURVE_PIECES {
            self.line_to(curve(k as f64 / CURVE_PIECES as f64));
        }
    }
}

/// A `transform` attribute as one affine map (the list's rightmost transform applies first, as SVG says):
/// `matrix(a b c d e f)`, `translate(x [y])`, `scale(x [y])`, `rotate(deg [cx cy])`, `skewX(deg)`, `skewY(deg)`.
pub fn transform(text: &str) -> Result<DAffine2, String> {
    let mut total = DAffine2::IDENTITY;
    let mut rest = text.trim();
    while !rest.is_empty() {
        let open = rest.find('(').ok_or_else(|| format!("transform `{}` is not read", shorten(text)))?;
        let close = rest
            .find(')')
            .filter(|&c| c > open)
            .ok_or_else(|| format!("transform `{}` is not closed", shorten(text)))?;
        let name = rest[..open].trim();
        let args = numbers(&rest[open + 1..close])?;
        total *= one_transform(name, &args)
            .ok_or_else(|| format!("transform `{name}({})` is not read", shorten(&rest[open + 1..close])))?;
        rest = rest[close + 1..].trim_start_matches(|c: char| c.is_whitespace() || c == ',');
    }
    Ok(total)
}

fn one_transform(name: &str, a: &[f64]) -> Option<DAffine2> {
    let radians = |deg: f64| deg.to_radians();
    Some(match (name, a) {
        ("matrix", [a, b, c, d, e, f]) => DAffine2::from_cols_array(&[*a, *b, *c, *d, *e, *f]),
        ("translate", [x]) => DAffine2::from_translation(DVec2::new(*x, 0.0)),
        ("translate", [x, y]) => DAffine2::from_translation(DVec2::new(*x, *y)),
        ("scale", [s]) => DAffine2::from_scale(DVec2::splat(*s)),
        ("scale", [x, y]) => DAffine2::from_scale(DVec2::new(*x, *y)),
        ("rotate", [deg]) => DAffine2::from_angle(radians(*deg)),
        ("rotate", [deg, cx, cy]) => {
            let c = DVec2::new(*cx, *cy);
            DAffine2::from_translation(c) * DAffine2::from_angle(radians(*deg)) * DAffine2::from_translation(-c)
        }
        ("skewX", [deg]) => DAffine2::from_cols_array(&[1.0, 0.0, radians(*deg).tan(), 1.0, 0.0, 0.0]),
        ("skewY", [deg]) => DAffine2::from_cols_array(&[1.0, radians(*deg).tan(), 0.0, 1.0, 0.0, 0.0]),
        _ => return None,
    })
}

/// At most 40 characters of an attribute, for a message.
fn shorten(text: &str) -> String {
    let t = text.trim();
    match t.char_indices().nth(40) {
        Some((k, _)) => format!("{}...", &t[..k]),
        None => t.to_string(),
    }
}

/// A cursor over SVG number syntax.
struct Scanner<'a> {
    text: &'a [u8],
    pos: usize,
}

impl Scanner<'_> {
    /// Skips white space and commas; whether anything is left.
    fn skip_separators(&mut self) -> bool {
        while self.pos < self.text.len() && (self.text[self.pos].is_ascii_whitespace() || self.text[self.pos] == b',') {
            self.pos += 1;
        }
        self.pos < self.text.len()
    }

    /// One number (`-1.5e3`, `.5`, `+2`), or `None` where none starts.
    fn number(&mut self) -> Option<f64> {
        let t = self.text;
        let start = self.pos;
        let mut i = start;
        if i < t.len() && (t[i] == b'+' || t[i] == b'-') {
            i += 1;
        }
        let digits = |i: &mut usize| {
            let from = *i;
            while *i < t.len() && t[*i].is_ascii_digit() {
                *i += 1;
            }
            *i > from
        };
        let mut any = digits(&mut i);
        if i < t.len() && t[i] == b'.' {
            i += 1;
            any |= digits(&mut i);
        }
        if !any {
            return None;
        }
        if i < t.len() && (t[i] == b'e' || t[i] == b'E') {
            let mut j = i + 1;
            if j < t.len() && (t[j] == b'+' || t[j] == b'-') {
                j += 1;
            }
            if digits(&mut j) {
                i = j;
            }
        }
        self.pos = i;
        std::str::from_utf8(&t[start..i]).ok()?.parse().ok().filter(|x: &f64| x.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    #[test]
    fn numbers_split_at_signs_and_second_points() {
        assert_eq!(numbers("1.5.5-2,3e1 -.25E-1").expect("reads"), [1.5, 0.5, -2.0, 30.0, -0.025]);
        assert!(numbers("1 x 2").is_err());
        assert!(points("0,0 1").is_err());
        assert_eq!(points(" 0,0 1,2 ").expect("reads"), [p(0.0, 0.0), p(1.0, 2.0)]);
    }

    #[test]
    fn absolute_and_relative_lines_and_close() {
        let segs = path_segments("M10 10 H20 V20 h-10 z m5,5 l1,0 1,1 L0,0 v-1").expect("reads");
        assert_eq!(
            segs,
            [
                [p(10.0, 10.0), p(20.0, 10.0)],
                [p(20.0, 10.0), p(20.0, 20.0)],
                [p(20.0, 20.0), p(10.0, 20.0)],
                [p(10.0, 20.0), p(10.0, 10.0)],
                [p(15.0, 15.0), p(16.0, 15.0)],
                [p(16.0, 15.0), p(17.0, 16.0)],
                [p(17.0, 16.0), p(0.0, 0.0)],
                [p(0.0, 0.0), p(0.0, -1.0)],
            ]
        );
        // A relative moveto first is absolute; implicit pairs after a moveto are linetos.
        assert_eq!(path_segments("m1 1 2 0").expect("reads"), [[p(1.0, 1.0), p(3.0, 1.0)]]);
    }

    #[test]
    fn curves_are_flattened_and_arcs_refused() {
        let segs = path_segments("M0,0 C0,1 1,1 1,0 s1,-1 1,0 Q2.5,1 3,0 T4,0").expect("reads");
        assert_eq!(segs.len(), 4 * CURVE_PIECES);
        assert_eq!(segs[CURVE_PIECES - 1][1], p(1.0, 0.0));
        assert_eq!(segs[2 * CURVE_PIECES - 1][1], p(2.0, 0.0));
        assert_eq!(segs[4 * CURVE_PIECES - 1][1], p(4.0, 0.0));
        // The cubic's middle is at (0.5, 0.75).
        assert!(segs[CURVE_PIECES / 2 - 1][1].distance(p(0.5, 0.75)) < 1e-12);
        // The smooth cubic's first control point mirrors (1, 1) through (1, 0): it dips below.
        assert!(segs[CURVE_PIECES][1].y < 0.0);
        let err = path_segments("M0 0 A1 1 0 0 1 2 0").expect_err("refused");
        assert!(err.contains("arcs"), "{err}");
        assert!(path_segments("0 0 L1 1").is_err());
        assert!(path_segments("M0 0 L1").is_err());
    }

    #[test]
    fn transform_lists_apply_right_to_left() {
        let t = transform("translate(10, 0) scale(2)").expect("reads");
        assert_eq!(t.transform_point2(p(1.0, 1.0)), p(12.0, 2.0));
        let r = transform("rotate(90 1 1)").expect("reads");
        assert!(r.transform_point2(p(2.0, 1.0)).distance(p(1.0, 2.0)) < 1e-12);
        let m = transform("matrix(1 0 0 -1 0 5)").expect("reads");
        assert_eq!(m.transform_point2(p(1.0, 1.0)), p(1.0, 4.0));
        let k = transform("skewX(45)").expect("reads");
        assert!(k.transform_point2(p(0.0, 1.0)).distance(p(1.0, 1.0)) < 1e-12);
        assert_eq!(transform("scale(2 3)").expect("reads").transform_point2(p(1.0, 1.0)), p(2.0, 3.0));
        assert!(transform("spin(3)").is_err());
        assert!(transform("translate(1 2").is_err());
        assert!(transform("matrix(1 2)").is_err());
    }
}
