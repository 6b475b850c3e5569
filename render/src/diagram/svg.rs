//! Drawings and sheets as SVG: one `<g class="paper">` for the paper and one `<g class="symbol KIND">` per symbol.

use std::fmt::Write;

use glam::DVec2;

use super::sheet::Page;
use super::{Anchor, Drawing, Group, PathEl, Shape, Text};

/// A step's drawing as a standalone SVG document (drawing units as user units).
pub fn drawing_svg(drawing: &Drawing) -> String {
    let mut out = header(drawing.size);
    write_drawing(&mut out, drawing);
    out.push_str("</svg>\n");
    out
}

/// A sheet (see [`super::sheet::long_sheet`]) as one SVG document, in points.
pub fn sheet_svg(page: &Page) -> String {
    let mut out = header(page.size);
    out.push_str("<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
    for placed in &page.drawings {
        let _ = writeln!(
            out,
            r#"<g class="step" transform="translate({} {}) scale({})">"#,
            num(placed.at.x),
            num(placed.at.y),
            num(placed.scale)
        );
        write_drawing(&mut out, &placed.drawing);
        out.push_str("</g>\n");
    }
    for t in &page.texts {
        write_text(&mut out, t);
    }
    out.push_str("</svg>\n");
    out
}

fn header(size: DVec2) -> String {
    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#,
        w = num(size.x),
        h = num(size.y)
    );
    out
}

fn write_drawing(out: &mut String, drawing: &Drawing) {
    let mut open: Option<Group> = None;
    for shape in &drawing.shapes {
        if open != Some(shape.group) {
            if open.is_some() {
                out.push_str("</g>\n");
            }
            let _ = writeln!(out, r#"<g class="{}">"#, class(shape.group));
            open = Some(shape.group);
        }
        write_shape(out, shape);
    }
    if open.is_some() {
        out.push_str("</g>\n");
    }
    for t in &drawing.texts {
        let note = matches!(t.group, Group::Note { .. });
        if note {
            let _ = writeln!(out, r#"<g class="{}">"#, class(t.group));
        }
        write_text(out, t);
        if note {
            out.push_str("</g>\n");
        }
    }
}

fn class(group: Group) -> String {
    match group {
        Group::Paper => "paper".into(),
        Group::Symbol { kind, .. } => format!("symbol {}", kind.class()),
        Group::Note { kind, .. } => format!("note {}", kind.class()),
    }
}

fn write_shape(out: &mut String, shape: &Shape) {
    let mut d = String::new();
    for el in &shape.path {
        match *el {
            PathEl::MoveTo(p) => {
                let _ = write!(d, "M{} {}", num(p.x), num(p.y));
            }
            PathEl::LineTo(p) => {
                let _ = write!(d, "L{} {}", num(p.x), num(p.y));
            }
            PathEl::CubicTo(a, b, c) => {
                let _ = write!(d, "C{} {} {} {} {} {}", num(a.x), num(a.y), num(b.x), num(b.y), num(c.x), num(c.y));
            }
            PathEl::Close => d.push('Z'),
        }
    }
    let fill = shape.fill.map_or("none".to_string(), |c| c.to_hex());
    let _ = write!(out, r#"<path d="{d}" fill="{fill}""#);
    if let Some(pen) = &shape.stroke {
        let _ = write!(out, r#" stroke="{}" stroke-width="{}""#, pen.color.to_hex(), num(pen.width));
        if pen.round {
            out.push_str(r#" stroke-linecap="round" stroke-linejoin="round""#);
        }
        if !pen.dash.is_empty() {
            let dash: Vec<String> = pen.dash.iter().map(|&x| num(x)).collect();
            let _ = write!(out, r#" stroke-dasharray="{}""#, dash.join(" "));
        }
    }
    out.push_str("/>\n");
}

fn write_text(out: &mut String, t: &Text) {
    let anchor = match t.anchor {
        Anchor::Start => "start",
        Anchor::Middle => "middle",
    };
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-family="Helvetica, Arial, sans-serif" font-size="{}" text-anchor="{anchor}"{}>{}</text>"#,
        num(t.at.x),
        num(t.at.y),
        num(t.size),
        if t.bold { r#" font-weight="bold""# } else { "" },
        escape(&t.text)
    );
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Two decimals, trailing zeros trimmed, never `-0`.
fn num(x: f64) -> String {
    let s = format!("{x:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() { "0".into() } else { s.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(2.345), "2.35");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
