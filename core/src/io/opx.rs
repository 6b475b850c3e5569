//! ORIPA `.opx` files: java.beans XMLEncoder output, an `oripa.DataSet` whose `lines` array holds
//! `oripa.OriLineProxy` objects with `type`, `x0`, `y0`, `x1`, `y1` properties.
//!
//! XMLEncoder leaves out a property that has its default value, so a missing one is 0 (a missing `type` is an
//! auxiliary line). The XML is read with `roxmltree`, as SVG is ([`super::svg`]).

use glam::DVec2;
use roxmltree::{Document, Node};

use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish, oripa_line_type};
use super::svg::parse_xml;

/// The class of one crease-pattern line in an .opx file.
const LINE_CLASS: &str = "oripa.OriLineProxy";
/// The properties of a line, in the order `line_of` takes them.
const PROPERTIES: [&str; 5] = ["type", "x0", "y0", "x1", "y1"];

/// Whether a parsed XML document is java.beans XMLEncoder output (an .opx file).
pub(super) fn is_opx(doc: &Document) -> bool {
    let root = doc.root_element();
    root.has_tag_name("java") && root.attribute("class").is_some_and(|c| c.contains("XMLDecoder"))
        || doc.descendants().any(|n| n.attribute("class") == Some(LINE_CLASS))
}

/// Reads the lines of a parsed .opx file.
pub(super) fn parse(doc: &Document) -> Result<Parsed, ImportError> {
    if !is_opx(doc) {
        return Err(ImportError::Unrecognised("XML, but not an ORIPA .opx file (no java.beans.XMLDecoder)".into()));
    }
    let mut parsed = Parsed::default();
    let mut aux = 0usize;
    let is_line = |n: &Node| n.has_tag_name("object") && n.attribute("class") == Some(LINE_CLASS);
    for object in doc.descendants().filter(is_line) {
        let at = Origin::Line(doc.text_pos_at(object.range().start).row as usize);
        let mut values = [0.0; 5];
        for void in object.children().filter(|n| n.has_tag_name("void")) {
            let Some(k) = void.attribute("property").and_then(|p| PROPERTIES.iter().position(|&q| q == p)) else {
                continue;
            };
            let Some(text) = void.children().find(Node::is_element).and_then(|v| v.text()) else { continue };
            values[k] = text.trim().parse().map_err(|_| {
                let line = doc.text_pos_at(void.range().start).row;
                ImportError::Opx(format!("line {line}: `{}` of {} is not a number", text.trim(), PROPERTIES[k]))
            })?;
        }
        let [kind, x0, y0, x1, y1] = values;
        match line_of(at, kind, DVec2::new(x0, y0), DVec2::new(x1, y1))? {
            Some(l) => parsed.lines.push(l),
            None => aux += 1,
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
    Ok(Some(RawLine { a, b, assignment, at, angle_deg: None }))
}

/// Reads an ORIPA `.opx` file.
pub fn import_opx(text: &str) -> Result<Imported, ImportError> {
    finish(parse(&parse_xml(text)?)?, YAxis::Down)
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

    fn read(text: &str) -> Result<Parsed, ImportError> {
        parse(&parse_xml(text)?)
    }

    #[test]
    fn missing_properties_are_zero_and_a_missing_type_is_aux() {
        let body = proxy(&[("type", "int", "2"), ("x0", "double", "-1.5"), ("y1", "double", "3")])
            + &proxy(&[("x0", "double", "1"), ("x1", "double", "2")]);
        let p = read(&opx(&body)).expect("reads");
        assert_eq!(p.lines.len(), 1);
        let l = p.lines[0];
        assert_eq!((l.a, l.b, l.assignment), (DVec2::new(-1.5, 0.0), DVec2::new(0.0, 3.0), Assignment::Mountain));
        assert_eq!(l.at, Origin::Line(5));
        assert_eq!(p.notes.len(), 1);
    }

    #[test]
    fn bad_numbers_and_broken_xml_name_the_line() {
        let err = read(&opx(&proxy(&[("type", "int", "2"), ("x0", "double", "abc")]))).expect_err("refused");
        assert!(err.to_string().starts_with("line 7: `abc` of x0"), "{err}");
        let err = read(&opx("<void index=\"0\"><object class=\"oripa.OriLineProxy\"")).expect_err("refused");
        assert_eq!(err.to_string(), "XML: invalid name token at 6:3", "roxmltree's message, with where");
        let err = read(&opx(&proxy(&[("type", "int", "9")]))).expect_err("refused");
        assert!(err.to_string().contains("type 9"), "{err}");
    }

    #[test]
    fn other_xml_is_not_an_opx_file() {
        let err = read("<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>").expect_err("refused");
        assert!(matches!(err, ImportError::Unrecognised(_)));
    }
}
