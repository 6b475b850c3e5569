//! Crease patterns as SVG: one `<line>` per crease, coloured so Origami Simulator can import the file.
//!
//! Origami Simulator reads only direct children of `<svg>` and their own `stroke` and `opacity` attributes
//! (opacity = |fold angle| / 180 for mountains and valleys), so there are no groups and no shared styles. Sheet
//! coordinates are written flipped, v' = min.v + max.v - v, because SVG's y points down.

use std::fmt::Write;

use kamiori_core::{Assignment, CreaseLine, CreasePattern};

use super::layout::Layout;
use super::style::{CpStyle, DRAW_ORDER, line_style, svg_color};
use super::{CpOptions, CpRenderError};

/// Significant digits of the coordinates written (relative to the pattern's size).
const SIGNIFICANT_DIGITS: i32 = 9;
/// An opacity this close to 1 is left out (a fully folded crease).
const OPACITY_EPS: f64 = 1e-4;

/// The crease pattern as an SVG document (UTF-8 text). Its `viewBox` is in sheet units; `width` and `height`
/// are the PNG's pixel size for the same options. `J` lines are left out.
pub fn render_svg(cp: &CreasePattern, opts: &CpOptions) -> Result<String, CpRenderError> {
    let layout = Layout::new(cp, opts)?;
    let num = Num::for_size(layout.bounds.size());
    let top_left = layout.flipped_top_left();
    let mut out = String::new();
    // Writing to a String cannot fail; the results are ignored.
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{}" height="{}" viewBox="{} {} {} {}"{}>"#,
        layout.width_px,
        layout.height_px,
        num.fmt(top_left.x),
        num.fmt(top_left.y),
        num.fmt(f64::from(layout.width_px) / layout.scale),
        num.fmt(f64::from(layout.height_px) / layout.scale),
        if opts.transparent { "" } else { r#" style="background-color:#ffffff""# },
    );
    let _ = writeln!(
        out,
        "<!-- Kamiori crease pattern. Strokes: black border, red mountain, blue valley, yellow flat/facet, \
         magenta unassigned, green cut (Origami Simulator's colours). -->"
    );
    for assignment in DRAW_ORDER {
        for line in cp.lines.iter().filter(|l| l.assignment == assignment) {
            write_line(&mut out, line, &layout, opts.style, &num);
        }
    }
    out.push_str("</svg>\n");
    Ok(out)
}

fn write_line(out: &mut String, line: &CreaseLine, layout: &Layout, style: CpStyle, num: &Num) {
    let (Some(look), Some(color)) = (line_style(style, line.assignment), svg_color(line.assignment)) else {
        return;
    };
    let flip = |v: f64| layout.bounds.min.y + layout.bounds.max.y - v;
    let unit = f64::from(layout.crease_width_px()) / layout.scale;
    let _ = write!(
        out,
        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{color}" stroke-width="{}""#,
        num.fmt(line.a.x),
        num.fmt(flip(line.a.y)),
        num.fmt(line.b.x),
        num.fmt(flip(line.b.y)),
        num.fmt(f64::from(look.width) * unit),
    );
    if let Some(opacity) = opacity(line).filter(|_| style == CpStyle::Colors) {
        let _ = write!(out, r#" opacity="{}""#, Num { decimals: 4 }.fmt(opacity));
    }
    let pattern = look.dash.pattern();
    if pattern.is_empty() {
        out.push_str(r#" stroke-linecap="round""#);
    } else {
        let dashes: Vec<String> = pattern.iter().map(|&l| num.fmt(f64::from(l) * unit)).collect();
        let _ = write!(out, r#" stroke-dasharray="{}""#, dashes.join(" "));
    }
    out.push_str("/>\n");
}

/// Origami Simulator's opacity for a fold with a known angle that is not full: |angle| / 180.
fn opacity(line: &CreaseLine) -> Option<f64> {
    if !matches!(line.assignment, Assignment::Mountain | Assignment::Valley) {
        return None;
    }
    let o = (line.fold_angle_deg?.abs() / 180.0).clamp(0.0, 1.0);
    (o < 1.0 - OPACITY_EPS).then_some(o)
}

/// Number formatting with a fixed count of decimals, trailing zeros trimmed.
struct Num {
    decimals: usize,
}

impl Num {
    fn for_size(size: f64) -> Self {
        let magnitude = size.abs().log10().ceil() as i32;
        Self { decimals: (SIGNIFICANT_DIGITS - magnitude).clamp(0, 15) as usize }
    }

    fn fmt(&self, x: f64) -> String {
        let s = format!("{:.*}", self.decimals, x);
        let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { &s };
        if s == "-0" { "0".into() } else { s.into() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_never_negative_zero() {
        let n = Num::for_size(1.0);
        assert_eq!(n.fmt(0.5), "0.5");
        assert_eq!(n.fmt(1.0), "1");
        assert_eq!(n.fmt(-0.0000000001), "0");
        assert_eq!(n.fmt(1.0 / 3.0), "0.333333333");
        assert_eq!(Num::for_size(400.0).fmt(-200.0), "-200");
    }
}
