//! What an SVG element's style says about a crease: its stroke colour as an assignment (Origami Simulator's
//! colours), its opacity, and where a style comes from (presentation attributes, `<style>` rules, `style=`).

use crate::mesh::Assignment;

/// The style properties a crease pattern reads.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Style {
    pub stroke: Option<String>,
    pub opacity: Option<String>,
    pub stroke_opacity: Option<String>,
    pub display: Option<String>,
}

impl Style {
    /// Sets one `name: value` declaration if it is one the importer reads.
    pub fn set(&mut self, name: &str, value: &str) {
        let value = value.trim().trim_end_matches("!important").trim().to_string();
        match name.trim() {
            "stroke" => self.stroke = Some(value),
            "opacity" => self.opacity = Some(value),
            "stroke-opacity" => self.stroke_opacity = Some(value),
            "display" => self.display = Some(value),
            _ => {}
        }
    }

    /// Sets every declaration of a `style` attribute or rule body (`a: b; c: d`).
    pub fn set_all(&mut self, declarations: &str) {
        for decl in declarations.split(';') {
            if let Some((name, value)) = decl.split_once(':') {
                self.set(name, value);
            }
        }
    }

    /// Fills what `self` does not set from `other`.
    pub fn or(mut self, other: &Style) -> Style {
        let pick = |mine: &mut Option<String>, theirs: &Option<String>| {
            if mine.is_none() {
                mine.clone_from(theirs);
            }
        };
        pick(&mut self.stroke, &other.stroke);
        pick(&mut self.opacity, &other.opacity);
        pick(&mut self.stroke_opacity, &other.stroke_opacity);
        pick(&mut self.display, &other.display);
        self
    }

    /// What a child inherits: `stroke` and `stroke-opacity` (SVG inherits them; `opacity` and `display` are not
    /// inherited, and Origami Simulator reads an element's own opacity only).
    pub fn inherited(&self) -> Style {
        Style { stroke: self.stroke.clone(), stroke_opacity: self.stroke_opacity.clone(), ..Style::default() }
    }

    /// `opacity` times `stroke-opacity`, each 1 when absent or unreadable, clamped to 0..=1.
    pub fn alpha(&self) -> f64 {
        let read = |v: &Option<String>| v.as_deref().and_then(alpha_value).unwrap_or(1.0);
        (read(&self.opacity) * read(&self.stroke_opacity)).clamp(0.0, 1.0)
    }
}

/// `0.5` or `50%`.
fn alpha_value(text: &str) -> Option<f64> {
    let t = text.trim();
    let v: f64 = match t.strip_suffix('%') {
        Some(p) => p.trim().parse::<f64>().ok()? / 100.0,
        None => t.parse().ok()?,
    };
    v.is_finite().then_some(v)
}

/// The assignment of a stroke colour, as Origami Simulator reads them: black border, red mountain, blue valley,
/// green cut, yellow facet (FOLD `F`), magenta unassigned hinge (`U`). Exact colours only (`#f00`, `#ff0000`,
/// `red`, `rgb(255,0,0)`, `rgb(100%,0%,0%)`, any case and spacing); `None` for any other.
pub fn assignment_of_stroke(stroke: &str) -> Option<Assignment> {
    Some(match rgb(stroke)? {
        [0, 0, 0] => Assignment::Border,
        [255, 0, 0] => Assignment::Mountain,
        [0, 0, 255] => Assignment::Valley,
        [0, 255, 0] => Assignment::Cut,
        [255, 255, 0] => Assignment::Flat,
        [255, 0, 255] => Assignment::Unassigned,
        _ => return None,
    })
}

/// A colour as red, green and blue bytes. Names are those Origami Simulator knows, with `green` as it reads it
/// (#00ff00, not CSS's #008000), plus `lime`, `fuchsia` and `cyan` (CSS names for the same colours).
fn rgb(text: &str) -> Option<[u8; 3]> {
    let t: String = text.chars().filter(|c| !c.is_whitespace()).collect::<String>().to_ascii_lowercase();
    if let Some(hex) = t.strip_prefix('#') {
        let digit = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
        let b = hex.as_bytes();
        return match b.len() {
            3 => Some([digit(b[0])? * 17, digit(b[1])? * 17, digit(b[2])? * 17]),
            6 => Some([
                digit(b[0])? * 16 + digit(b[1])?,
                digit(b[2])? * 16 + digit(b[3])?,
                digit(b[4])? * 16 + digit(b[5])?,
            ]),
            _ => None,
        };
    }
    if let Some(inner) = t.strip_prefix("rgb(").and_then(|r| r.strip_suffix(')')) {
        let parts: Vec<&str> = inner.split(',').collect();
        let [r, g, b] = parts[..] else { return None };
        let channel = |s: &str| -> Option<u8> {
            let v: f64 = match s.strip_suffix('%') {
                Some(p) => p.parse::<f64>().ok()? * 2.55,
                None => s.parse().ok()?,
            };
            (0.0..=255.0).contains(&v).then(|| v.round() as u8)
        };
        return Some([channel(r)?, channel(g)?, channel(b)?]);
    }
    Some(match t.as_str() {
        "black" => [0, 0, 0],
        "red" => [255, 0, 0],
        "blue" => [0, 0, 255],
        "green" | "lime" => [0, 255, 0],
        "yellow" => [255, 255, 0],
        "magenta" | "fuchsia" => [255, 0, 255],
        "cyan" | "aqua" => [0, 255, 255],
        "white" => [255, 255, 255],
        _ => return None,
    })
}

/// The rules of `<style>` sheets that a crease pattern needs: selectors `name`, `.class`, `name.class` and
/// comma lists of them, each with its declarations. Other selectors (ids, descendants, attributes) are passed
/// over.
#[derive(Clone, Debug, Default)]
pub struct StyleSheet {
    rules: Vec<(Selector, Style)>,
}

#[derive(Clone, Debug)]
struct Selector {
    element: Option<String>,
    class: Option<String>,
}

impl StyleSheet {
    /// Adds the rules of one sheet's text.
    pub fn add(&mut self, css: &str) {
        let css = strip_comments(css);
        let mut rest = css.as_str();
        while let Some(open) = rest.find('{') {
            let Some(close) = rest[open..].find('}').map(|k| open + k) else { break };
            let mut style = Style::default();
            style.set_all(&rest[open + 1..close]);
            for sel in rest[..open].split(',') {
                if let Some(selector) = parse_selector(sel.trim()) {
                    self.rules.push((selector, style.clone()));
                }
            }
            rest = &rest[close + 1..];
        }
    }

    /// The style the sheet gives an element: class rules over element rules, later rules over earlier ones.
    pub fn style_of(&self, element: &str, classes: &str) -> Style {
        let mut by_element = Style::default();
        let mut by_class = Style::default();
        for (sel, style) in self.rules.iter().rev() {
            if sel.element.as_deref().is_some_and(|e| e != element) {
                continue;
            }
            match &sel.class {
                Some(c) if classes.split_whitespace().any(|k| k == c) => by_class = by_class.or(style),
                Some(_) => {}
                None => by_element = by_element.or(style),
            }
        }
        by_class.or(&by_element)
    }

    pub fn is_empty(&self) -> bool {
        self.rules.is_empty()
    }
}

fn parse_selector(sel: &str) -> Option<Selector> {
    let ident = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_alphanumeric() || c == '-' || c == '_');
    let (element, class) = match sel.split_once('.') {
        Some((e, c)) => (e, Some(c)),
        None => (sel, None),
    };
    if !(element.is_empty() || ident(element)) || !class.is_none_or(ident) || (element.is_empty() && class.is_none()) {
        return None;
    }
    Some(Selector { element: (!element.is_empty()).then(|| element.to_string()), class: class.map(str::to_string) })
}

fn strip_comments(css: &str) -> String {
    let mut out = String::with_capacity(css.len());
    let mut rest = css;
    while let Some(k) = rest.find("/*") {
        out.push_str(&rest[..k]);
        rest = rest[k..].find("*/").map_or("", |e| &rest[k + e + 2..]);
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origami_simulator_colours() {
        for s in ["#000", "#000000", "black", "rgb(0, 0, 0)", " BLACK "] {
            assert_eq!(assignment_of_stroke(s), Some(Assignment::Border), "{s}");
        }
        for s in ["#f00", "#FF0000", "red", "rgb(255,0,0)", "rgb(100%, 0%, 0%)"] {
            assert_eq!(assignment_of_stroke(s), Some(Assignment::Mountain), "{s}");
        }
        assert_eq!(assignment_of_stroke("#00f"), Some(Assignment::Valley));
        assert_eq!(assignment_of_stroke("blue"), Some(Assignment::Valley));
        assert_eq!(assignment_of_stroke("green"), Some(Assignment::Cut));
        assert_eq!(assignment_of_stroke("#0f0"), Some(Assignment::Cut));
        assert_eq!(assignment_of_stroke("yellow"), Some(Assignment::Flat));
        assert_eq!(assignment_of_stroke("#ff0"), Some(Assignment::Flat));
        assert_eq!(assignment_of_stroke("#f0f"), Some(Assignment::Unassigned));
        for s in ["#231F20", "#008000", "none", "cyan", "#12", "rgb(1,2)", "url(#g)"] {
            assert_eq!(assignment_of_stroke(s), None, "{s}");
        }
    }

    #[test]
    fn opacity_multiplies_stroke_opacity() {
        let mut s = Style::default();
        assert_eq!(s.alpha(), 1.0);
        s.set_all("opacity: 0.5; stroke-opacity: 50%");
        assert_eq!(s.alpha(), 0.25);
        s.set("opacity", "junk");
        assert_eq!(s.alpha(), 0.5);
        s.set("stroke-opacity", "3");
        assert_eq!(s.alpha(), 1.0, "clamped");
    }

    #[test]
    fn sheet_rules_by_class_and_element() {
        let mut sheet = StyleSheet::default();
        sheet.add(".st0{fill:none;stroke:#FF0000;} /* note */ line { stroke: blue; opacity: 0.5 }\n .a, .b{stroke-opacity:0.2} #id{stroke:green} g line{stroke:green}");
        let s = sheet.style_of("line", "st0");
        assert_eq!(s.stroke.as_deref(), Some("#FF0000"));
        assert_eq!(s.opacity.as_deref(), Some("0.5"));
        assert_eq!(sheet.style_of("line", "").stroke.as_deref(), Some("blue"));
        assert_eq!(sheet.style_of("path", "x b").stroke_opacity.as_deref(), Some("0.2"));
        assert_eq!(sheet.style_of("path", "").stroke, None);
    }
}
