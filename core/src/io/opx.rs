//! ORIPA `.opx` files: java.beans XMLEncoder output, an `oripa.DataSet` whose `lines` array holds
//! `oripa.OriLineProxy` objects with `type`, `x0`, `y0`, `x1`, `y1` properties.
//!
//! XMLEncoder leaves out a property that has its default value, so a missing one is 0 (a missing `type` is an
//! auxiliary line). A small scanner reads it: the files use only elements, attributes, text, comments and the
//! `<?xml ?>` declaration, and a dependency for that would be more code than this.

use glam::DVec2;

use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish, oripa_line_type};

/// The class of one crease-pattern line in an .opx file.
const LINE_CLASS: &str = "oripa.OriLineProxy";

/// One piece of XML: a start tag (with its `class` or `property` attribute), an end tag, or text.
#[derive(Debug, PartialEq)]
enum Token<'a> {
    Start { name: &'a str, class: Option<&'a str>, property: Option<&'a str>, empty: bool },
    End { name: &'a str },
    Text(&'a str),
}

/// Reads the lines of an .opx file.
pub(super) fn parse(text: &str) -> Result<Parsed, ImportError> {
    if !text.contains("java.beans.XMLDecoder") && !text.contains(LINE_CLASS) {
        return Err(ImportError::Unrecognised("XML, but not an ORIPA .opx file (no java.beans.XMLDecoder)".into()));
    }
    let mut parsed = Parsed::default();
    let mut aux = 0usize;
    let mut current: Option<(Origin, [f64; 5], usize)> = None; // where it starts, type x0 y0 x1 y1, depth
    let mut depth = 0usize;
    let mut property: Option<&str> = None;
    for (line, token) in Tokens::new(text) {
        let token = token.map_err(|what| ImportError::Opx(format!("line {line}: {what}")))?;
        match token {
            Token::Start { name, class, property: p, empty } => {
                if name == "object" && class == Some(LINE_CLASS) && current.is_none() {
                    current = Some((Origin::Line(line), [0.0; 5], depth));
                }
                if name == "void" && current.is_some() {
                    property = p;
                }
                if !empty {
                    depth += 1;
                }
            }
            Token::End { name } => {
                depth = depth.saturating_sub(1);
                if name == "void" {
                    property = None;
                }
                if name == "object" && current.is_some_and(|c| c.2 == depth) {
                    let Some((at, [kind, x0, y0, x1, y1], _)) = current.take() else { continue };
                    match line_of(at, kind, DVec2::new(x0, y0), DVec2::new(x1, y1))? {
                        Some(l) => parsed.lines.push(l),
                        None => aux += 1,
                    }
                }
            }
            Token::Text(value) => {
                let slot = ["type", "x0", "y0", "x1", "y1"].iter().position(|&n| Some(n) == property);
                if let (Some(c), Some(k)) = (current.as_mut(), slot) {
                    c.1[k] = value.trim().parse().map_err(|_| {
                        ImportError::Opx(format!(
                            "line {line}: `{}` of {} is not a number",
                            value.trim(),
                            ["type", "x0", "y0", "x1", "y1"][k]
                        ))
                    })?;
                }
            }
        }
    }
    if aux > 0 {
        parsed.notes.push(format!("{aux} auxiliary line(s) (type 0) were left out"));
    }
    Ok(parsed)
}

fn line_of(at: Origin, kind: f64, a: DVec2, b: DVec2) -> Result<Option<RawLine>, ImportError> {
    if !a.is_finite() || !b.is_finite() {
        return Err(ImportError::BadLine { at, what: "a coordinate is not a finite number".into() });
    }
    let whole = (kind.fract() == 0.0 && kind.abs() <= 4.0).then_some(kind as i64);
    let assignment = match whole.and_then(oripa_line_type) {
        Some(None) => return Ok(None),
        Some(Some(a)) => a,
        None => {
            let k = kind;
            let what = format!("type {k} is not an ORIPA line type (0 aux, 1 cut, 2 mountain, 3 valley, 4 unassigned)");
            return Err(ImportError::BadLine { at, what });
        }
    };
    Ok(Some(RawLine { a, b, assignment, at }))
}

/// The XML tokens of a text with the line each starts on.
struct Tokens<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
}

impl<'a> Tokens<'a> {
    fn new(text: &'a str) -> Self {
        Self { text, pos: 0, line: 1 }
    }

    fn advance(&mut self, to: usize) {
        self.line += self.text[self.pos..to].matches('\n').count();
        self.pos = to;
    }

    /// Skips past `end` (a comment's or declaration's close); an error when it never comes.
    fn skip_past(&mut self, end: &str, what: &str) -> Result<(), String> {
        match self.text[self.pos..].find(end) {
            Some(k) => {
                self.advance(self.pos + k + end.len());
                Ok(())
            }
            None => Err(format!("{what} is not closed")),
        }
    }
}

impl<'a> Iterator for Tokens<'a> {
    type Item = (usize, Result<Token<'a>, String>);

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            let rest = &self.text[self.pos..];
            if rest.is_empty() {
                return None;
            }
            let line = self.line;
            if !rest.starts_with('<') {
                let end = rest.find('<').map_or(self.text.len(), |k| self.pos + k);
                let start = self.pos;
                self.advance(end);
                let text = &self.text[start..end];
                if text.trim().is_empty() {
                    continue;
                }
                return Some((line, Ok(Token::Text(text))));
            }
            let skipped = if rest.starts_with("<!--") {
                Some(self.skip_past("-->", "a comment"))
            } else if rest.starts_with("<?") || rest.starts_with("<!") {
                Some(self.skip_past(">", "a declaration"))
            } else {
                None
            };
            match skipped {
                Some(Ok(())) => continue,
                Some(Err(e)) => {
                    self.pos = self.text.len();
                    return Some((line, Err(e)));
                }
                None => {}
            }
            let close = rest[1..].find(['<', '>']).map(|k| k + 1).filter(|&k| rest.as_bytes()[k] == b'>');
            let Some(close) = close else {
                self.pos = self.text.len();
                return Some((line, Err("a tag is not closed".into())));
            };
            let start = self.pos;
            self.advance(start + close + 1);
            return Some((line, tag(&self.text[start + 1..start + close])));
        }
    }
}

/// A tag's inside (between `<` and `>`) as a token.
fn tag(inner: &str) -> Result<Token<'_>, String> {
    if let Some(name) = inner.strip_prefix('/') {
        return Ok(Token::End { name: name.trim() });
    }
    let empty = inner.ends_with('/');
    let inner = inner.strip_suffix('/').unwrap_or(inner);
    let name = inner.split_whitespace().next().ok_or("an empty tag")?;
    Ok(Token::Start { name, class: attribute(inner, "class"), property: attribute(inner, "property"), empty })
}

/// The value of `name="..."` in a tag.
fn attribute<'a>(inner: &'a str, name: &str) -> Option<&'a str> {
    let mut search = inner;
    while let Some(k) = search.find(name) {
        let after = &search[k + name.len()..];
        let before_ok = k == 0 || search.as_bytes()[k - 1].is_ascii_whitespace();
        if before_ok && let Some(value) = after.trim_start().strip_prefix('=') {
            let value = value.trim_start();
            let quote = value.chars().next()?;
            if quote == '"' || quote == '\'' {
                let body = &value[1..];
                return body.find(quote).map(|end| &body[..end]);
            }
        }
        search = after;
    }
    None
}

/// Reads an ORIPA `.opx` file.
pub fn import_opx(text: &str) -> Result<Imported, ImportError> {
    finish(parse(text)?, YAxis::Down)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Assignment;

    fn opx(body: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<java version="21" class="java.beans.XMLDecoder">
 <object class="oripa.DataSet" id="DataSet0">
  <array class="oripa.OriLineProxy" length="2">
{body}
  </array>
 </object>
</java>"#
        )
    }

    fn proxy(props: &[(&str, &str, &str)]) -> String {
        let mut s = String::from("<void index=\"0\"><object class=\"oripa.OriLineProxy\">\n");
        for (name, kind, value) in props {
            s += &format!("<void property=\"{name}\"><{kind}>{value}</{kind}></void>\n");
        }
        s + "</object></void>\n"
    }

    #[test]
    fn missing_properties_are_zero_and_a_missing_type_is_aux() {
        let body = proxy(&[("type", "int", "2"), ("x0", "double", "-1.5"), ("y1", "double", "3")])
            + &proxy(&[("x0", "double", "1"), ("x1", "double", "2")]);
        let p = parse(&opx(&body)).expect("reads");
        assert_eq!(p.lines.len(), 1);
        let l = p.lines[0];
        assert_eq!((l.a, l.b, l.assignment), (DVec2::new(-1.5, 0.0), DVec2::new(0.0, 3.0), Assignment::Mountain));
        assert_eq!(l.at, Origin::Line(5));
        assert_eq!(p.notes.len(), 1);
    }

    #[test]
    fn bad_numbers_and_broken_xml_name_the_line() {
        let err = parse(&opx(&proxy(&[("type", "int", "2"), ("x0", "double", "abc")]))).expect_err("refused");
        assert!(err.to_string().starts_with("line 7: `abc` of x0"), "{err}");
        let err = parse(&opx("<void index=\"0\"><object class=\"oripa.OriLineProxy\"")).expect_err("refused");
        assert!(err.to_string().contains("not closed"), "{err}");
        let err = parse(&opx(&proxy(&[("type", "int", "9")]))).expect_err("refused");
        assert!(err.to_string().contains("type 9"), "{err}");
    }

    #[test]
    fn other_xml_is_not_an_opx_file() {
        let err = parse("<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>").expect_err("refused");
        assert!(matches!(err, ImportError::Unrecognised(_)));
    }
}
