//! Origami Simulator's SVG crease patterns: every `line`, `path`, `polyline`, `polygon` and `rect`, with the
//! transforms of it and its groups, becomes lines whose stroke colour is the assignment.
//!
//! Conventions (Origami Simulator's `js/pattern.js`): black border, red mountain, blue valley, green cut, yellow
//! facet (FOLD `F`), magenta unassigned hinge (`U`); a mountain's or valley's `opacity` times `stroke-opacity` is
//! its fold angle over 180° (mountain negative). Dashes are ignored, as Origami Simulator ignores them (it sets
//! `stroke-dasharray: none`): a dashed red line is a mountain. Elements of another colour or with no stroke, and
//! `circle`, `ellipse`, `text`, `use` and `image`, are left out and counted in the notes. Nothing under `defs`,
//! `symbol`, `clipPath`, `mask`, `marker` or `pattern`, or with `display: none`, is read. y points down the
//! screen, so it is mirrored as for `.cp` files.

use std::collections::BTreeMap;

use glam::{DAffine2, DVec2};
use roxmltree::{Document, Node, ParsingOptions};

use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish_welding};
use super::svg_path::{path_segments, points, transform};
use super::svg_style::{Style, StyleSheet, assignment_of_stroke};
use crate::geometry::tolerance::SVG_WELD_EPS;
use crate::mesh::Assignment;

/// A half turn, in degrees: the fold angle of a fully opaque mountain (negative) or valley.
const HALF_TURN_DEG: f64 = 180.0;

/// Parses XML text; a DTD (Illustrator and Inkscape write one) is allowed.
pub(super) fn parse_xml(text: &str) -> Result<Document<'_>, ImportError> {
    let options = ParsingOptions { allow_dtd: true, ..ParsingOptions::default() };
    Document::parse_with_options(text, options).map_err(|e| ImportError::Xml(e.to_string()))
}

/// Reads an SVG crease pattern (Origami Simulator's conventions, see the module doc).
pub fn import_svg(text: &str) -> Result<Imported, ImportError> {
    let doc = parse_xml(text)?;
    finish_welding(parse(&doc)?, YAxis::Down, SVG_WELD_EPS)
}

/// The lines of a parsed SVG document.
pub(super) fn parse(doc: &Document) -> Result<Parsed, ImportError> {
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        let name = root.tag_name().name();
        return Err(ImportError::Unrecognised(format!("XML whose root is <{name}>, not an SVG or ORIPA .opx file")));
    }
    let mut sheet = StyleSheet::default();
    for node in root.descendants().filter(|n| n.has_tag_name("style")) {
        node.children().filter_map(|c| c.text()).for_each(|css| sheet.add(css));
    }
    let mut reader = Reader { doc, sheet, parsed: Parsed::default(), left_out: BTreeMap::new() };
    reader.visit(root, &Style::default(), DAffine2::IDENTITY)?;
    let Reader { mut parsed, left_out, .. } = reader;
    for (what, count) in left_out {
        parsed.notes.push(format!("{count} {what} left out"));
    }
    if parsed.lines.is_empty() {
        let told = if parsed.notes.is_empty() { String::new() } else { format!(" ({})", parsed.notes.join("; ")) };
        return Err(ImportError::Svg(format!(
            "no line has a crease-pattern stroke colour (black, red, blue, green, yellow, magenta){told}"
        )));
    }
    Ok(parsed)
}

/// Elements whose content is not drawn where it stands.
const NOT_DRAWN: [&str; 8] = ["defs", "symbol", "clipPath", "mask", "marker", "pattern", "metadata", "style"];
/// Drawn elements that are not lines.
const NOT_LINES: [&str; 6] = ["circle", "ellipse", "text", "use", "image", "foreignObject"];

struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    sheet: StyleSheet,
    parsed: Parsed,
    /// Counts of what was left out, by a description that reads "N {what} left out".
    left_out: BTreeMap<String, usize>,
}

impl Reader<'_, '_> {
    fn visit(&mut self, node: Node, inherited: &Style, to_root: DAffine2) -> Result<(), ImportError> {
        let at = Origin::Line(self.doc.text_pos_at(node.range().start).row as usize);
        let name = node.tag_name().name();
        let style = self.style_of(node, name).or(inherited);
        if style.display.as_deref() == Some("none") {
            return Ok(());
        }
        let to_root = match node.attribute("transform") {
            Some(t) => to_root * transform(t).map_err(|what| ImportError::BadLine { at, what })?,
            None => to_root,
        };
        if NOT_LINES.contains(&name) {
            *self.left_out.entry(format!("<{name}> element(s) (not lines) were")).or_default() += 1;
            return Ok(());
        }
        if let Some(segments) = shape_segments(node, name).map_err(|what| ImportError::BadLine { at, what })? {
            self.add(&segments, &style, to_root, at);
            return Ok(());
        }
        for child in node.children().filter(Node::is_element) {
            if !NOT_DRAWN.contains(&child.tag_name().name()) {
                self.visit(child, &style.inherited(), to_root)?;
            }
        }
        Ok(())
    }

    /// An element's own style: its `style` attribute over the sheet's rules over its presentation attributes.
    fn style_of(&self, node: Node, name: &str) -> Style {
        let mut own = Style::default();
        if let Some(decls) = node.attribute("style") {
            own.set_all(decls);
        }
        let mut presentation = Style::default();
        for attr in ["stroke", "opacity", "stroke-opacity", "display"] {
            if let Some(v) = node.attribute(attr) {
                presentation.set(attr, v);
            }
        }
        let mut style = own;
        if !self.sheet.is_empty() {
            style = style.or(&self.sheet.style_of(name, node.attribute("class").unwrap_or("")));
        }
        style.or(&presentation)
    }

    fn add(&mut self, segments: &[[DVec2; 2]], style: &Style, to_root: DAffine2, at: Origin) {
        let stroke = style.stroke.as_deref().unwrap_or("none").trim();
        let Some(assignment) = assignment_of_stroke(stroke) else {
            let what = if stroke == "none" {
                "element(s) without a stroke colour were".to_string()
            } else {
                format!("element(s) with stroke {} (not a crease-pattern colour) were", stroke.to_ascii_lowercase())
            };
            *self.left_out.entry(what).or_default() += 1;
            return;
        };
        let angle_deg = fold_angle(assignment, style.alpha());
        // A cut is a border line inside the sheet (left out there, as the other formats' cuts are).
        let assignment = if assignment == Assignment::Cut { Assignment::Border } else { assignment };
        for &[a, b] in segments {
            let (a, b) = (to_root.transform_point2(a), to_root.transform_point2(b));
            self.parsed.lines.push(RawLine { a, b, assignment, at, angle_deg });
        }
    }
}

/// The fold angle, in degrees, that a mountain's or valley's opacity gives (−180·α for a mountain, +180·α for
/// a valley); `None` when fully opaque (a flat fold) and for every other assignment.
pub(super) fn fold_angle(assignment: Assignment, alpha: f64) -> Option<f64> {
    let sign = match assignment {
        Assignment::Mountain => -1.0,
        Assignment::Valley => 1.0,
        _ => return None,
    };
    (alpha < 1.0).then_some(sign * HALF_TURN_DEG * alpha)
}

/// The straight segments of a shape element in its own coordinates; `None` when it is not a shape.
fn shape_segments(node: Node, name: &str) -> Result<Option<Vec<[DVec2; 2]>>, String> {
    let number = |attr: &str| -> Result<f64, String> {
        match node.attribute(attr) {
            None => Ok(0.0),
            Some(v) => length(v).ok_or_else(|| format!("<{name}> `{attr}` is `{v}`, not a number")),
        }
    };
    let ring = |pts: Vec<DVec2>, closed: bool| -> Vec<[DVec2; 2]> {
        let n = pts.len();
        let count = if closed && n > 2 { n } else { n.saturating_sub(1) };
        (0..count).map(|i| [pts[i], pts[(i + 1) % n]]).collect()
    };
    Ok(Some(match name {
        "line" => vec![[DVec2::new(number("x1")?, number("y1")?), DVec2::new(number("x2")?, number("y2")?)]],
        "path" => path_segments(node.attribute("d").unwrap_or(""))?,
        "polyline" => ring(points(node.attribute("points").unwrap_or(""))?, false),
        "polygon" => ring(points(node.attribute("points").unwrap_or(""))?, true),
        "rect" => {
            let (x, y, w, h) = (number("x")?, number("y")?, number("width")?, number("height")?);
            let corners = [DVec2::new(x, y), DVec2::new(x + w, y), DVec2::new(x + w, y + h), DVec2::new(x, y + h)];
            ring(corners.to_vec(), true)
        }
        _ => return Ok(None),
    }))
}

/// A length attribute: a number, optionally with `px` (other units are not scaled: the sheet is normalised).
fn length(text: &str) -> Option<f64> {
    let t = text.trim();
    let t = t.strip_suffix("px").unwrap_or(t).trim();
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn svg(body: &str) -> String {
        format!(
            "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">\n{body}\n</svg>"
        )
    }

    fn lines(body: &str) -> Parsed {
        let text = svg(body);
        let doc = parse_xml(&text).expect("xml");
        parse(&doc).unwrap_or_else(|e| panic!("reads: {e}"))
    }

    fn ends(p: &Parsed) -> Vec<[[f64; 2]; 2]> {
        p.lines.iter().map(|l| [l.a.to_array(), l.b.to_array()]).collect()
    }

    #[test]
    fn every_element_kind_gives_its_segments() {
        let p = lines(
            r##"<line x1="0" y1="0" x2="10" y2="0" stroke="#000"/>
               <polyline points="0,0 1,1 2,0" stroke="red"/>
               <polygon points="0,0 1,0 1,1" stroke="blue"/>
               <rect x="1" y="2" width="3" height="4" stroke="black"/>
               <path d="M0 0 L5 5" stroke="yellow"/>"##,
        );
        let kinds: String = p.lines.iter().map(|l| l.assignment.letter()).collect();
        assert_eq!(kinds, "BMMVVVBBBBF");
        assert_eq!(ends(&p)[5], [[1.0, 1.0], [0.0, 0.0]], "the polygon closes");
        assert_eq!(
            ends(&p)[6..10],
            [[[1., 2.], [4., 2.]], [[4., 2.], [4., 6.]], [[4., 6.], [1., 6.]], [[1., 6.], [1., 2.]]]
        );
        assert_eq!(p.lines[0].at, Origin::Line(3));
        assert_eq!(p.lines[10].at, Origin::Line(7));
    }

    #[test]
    fn opacity_is_the_fold_angle() {
        let p = lines(
            r##"<line x1="0" y1="0" x2="1" y2="0" stroke="red" opacity="0.5"/>
               <line x1="0" y1="0" x2="1" y2="0" style="stroke:#0000ff;stroke-opacity:0.25"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="blue" opacity="0.5" stroke-opacity="0.5"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="blue"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="black" opacity="0.3"/>"##,
        );
        let angles: Vec<Option<f64>> = p.lines.iter().map(|l| l.angle_deg).collect();
        assert_eq!(angles, [Some(-90.0), Some(45.0), Some(45.0), None, None]);
        assert_eq!(fold_angle(Assignment::Valley, 0.0), Some(0.0));
        assert_eq!(fold_angle(Assignment::Flat, 0.5), None);
    }

    #[test]
    fn transforms_of_the_element_and_its_groups_compose() {
        let p = lines(
            r##"<g transform="translate(10 0)"><g transform="scale(2)">
                 <line x1="1" y1="1" x2="2" y2="1" stroke="red" transform="rotate(90)"/>
               </g></g>"##,
        );
        let [a, b] = [p.lines[0].a, p.lines[0].b];
        assert!(a.distance(DVec2::new(8.0, 2.0)) < 1e-12 && b.distance(DVec2::new(8.0, 4.0)) < 1e-12, "{a} {b}");
    }

    #[test]
    fn styles_cascade_and_inherit() {
        let p = lines(
            r##"<style>.m { stroke: #FF0000 } line { stroke: blue }</style>
               <line class="m" x1="0" y1="0" x2="1" y2="0"/>
               <line x1="0" y1="0" x2="1" y2="0"/>
               <line class="m" style="stroke: black" x1="0" y1="0" x2="1" y2="0"/>
               <g stroke="#f0f"><path d="M0 0 H1"/></g>
               <g stroke="red" opacity="0.5"><path d="M0 0 H1"/></g>
               <path d="M0 0 H1" stroke="green" stroke-dasharray="2 1"/>"##,
        );
        let kinds: String = p.lines.iter().map(|l| l.assignment.letter()).collect();
        assert_eq!(kinds, "MVBUMB", "a green cut is a border line");
        assert_eq!(p.lines[4].angle_deg, None, "a group's opacity is not the element's");
    }

    #[test]
    fn what_is_not_read_is_counted() {
        let p = lines(
            r##"<defs><line x1="0" y1="0" x2="1" y2="0" stroke="red"/></defs>
               <circle cx="1" cy="1" r="1" stroke="red"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="#231F20"/>
               <line x1="0" y1="0" x2="1" y2="0"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="red" display="none"/>
               <line x1="0" y1="0" x2="1" y2="0" stroke="red"/>"##,
        );
        assert_eq!(p.lines.len(), 1);
        assert_eq!(
            p.notes,
            [
                "1 <circle> element(s) (not lines) were left out",
                "1 element(s) with stroke #231f20 (not a crease-pattern colour) were left out",
                "1 element(s) without a stroke colour were left out",
            ]
        );
    }

    #[test]
    fn bad_svg_is_refused_with_one_line() {
        let refuse = |body: &str| {
            let text = svg(body);
            let e = parse_xml(&text).and_then(|d| parse(&d)).expect_err("refused").to_string();
            assert!(!e.contains('\n'), "{e}");
            e
        };
        assert!(refuse(r##"<line x1="a" stroke="red"/>"##).starts_with("line 3: <line> `x1` is `a`"));
        assert!(refuse(r##"<path d="M0 0 A 1 1 0 0 1 2 2" stroke="red"/>"##).contains("arcs"));
        assert!(refuse(r##"<g transform="spin(1)"><line stroke="red"/></g>"##).contains("spin"));
        assert!(refuse(r##"<line x1="0" x2="1" stroke="#123"/>"##).starts_with("SVG: no line has a crease-pattern"));
        assert!(refuse("<line").starts_with("XML:"));
        let e = parse_xml("<java><object/></java>").and_then(|d| parse(&d)).expect_err("refused");
        assert!(matches!(e, ImportError::Unrecognised(_)));
    }
}
