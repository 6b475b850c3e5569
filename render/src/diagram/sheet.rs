//! Sheets of instructions: a first page with the model's name and the finished model, then the numbered steps
//! with their titles, two across, on A4 pages ([`pages`]) or down one long sheet ([`long_sheet`]). Units are PDF
//! points (1/72 in), y down.

use glam::DVec2;

use super::{Anchor, DiagramStep, Diagrams, Drawing, Group, Text};

/// A4 in points.
pub const A4: DVec2 = DVec2::new(595.28, 841.89);
const MARGIN: f64 = 42.0;
const COLUMNS: usize = 2;
const ROWS: usize = 3;
const GAP: f64 = 18.0;
const NAME_SIZE: f64 = 26.0;
const NUMBER_SIZE: f64 = 16.0;
const TITLE_SIZE: f64 = 10.0;
const TITLE_LEADING: f64 = 12.5;
/// Helvetica's mean advance, in ems: enough to wrap titles and centre names.
const MEAN_ADVANCE_EM: f64 = 0.53;

/// A drawing placed on a page: its top left corner and its scale (page units per drawing unit).
#[derive(Clone, Debug)]
pub struct Placed {
    pub drawing: Drawing,
    pub at: DVec2,
    pub scale: f64,
}

/// One page: its size, the drawings on it and its texts (page units, y down).
#[derive(Clone, Debug, Default)]
pub struct Page {
    pub size: DVec2,
    pub drawings: Vec<Placed>,
    pub texts: Vec<Text>,
}

/// The instructions on A4 pages: the title page, then six steps a page.
pub fn pages(name: &str, diagrams: &Diagrams) -> Vec<Page> {
    let mut out = vec![title_page(name, diagrams, A4.x, A4.y)];
    let cell = cell_size(A4.x);
    let cell_h = (A4.y - 2.0 * MARGIN - (ROWS - 1) as f64 * GAP) / ROWS as f64;
    let shown: Vec<&DiagramStep> = diagrams.shown().collect();
    for chunk in shown.chunks(COLUMNS * ROWS) {
        let mut page = Page { size: A4, ..Page::default() };
        for (k, step) in chunk.iter().enumerate() {
            let (col, row) = (k % COLUMNS, k / COLUMNS);
            let at = DVec2::new(MARGIN + col as f64 * (cell.x + GAP), MARGIN + row as f64 * (cell_h + GAP));
            place_step(&mut page, at, DVec2::new(cell.x, cell_h), step.number, &step.title, &step.drawing);
        }
        out.push(page);
    }
    out
}

/// The instructions on one long sheet (A4's width): the name and finished model, then the steps row by row.
pub fn long_sheet(name: &str, diagrams: &Diagrams) -> Page {
    let width = A4.x;
    let mut page = title_page(name, diagrams, width, f64::INFINITY);
    let cell = cell_size(width);
    let cell_h = cell.x + header_height(3);
    let top = page.size.y + GAP;
    for (k, step) in diagrams.shown().enumerate() {
        let (col, row) = (k % COLUMNS, k / COLUMNS);
        let at = DVec2::new(MARGIN + col as f64 * (cell.x + GAP), top + row as f64 * (cell_h + GAP));
        place_step(&mut page, at, DVec2::new(cell.x, cell_h), step.number, &step.title, &step.drawing);
    }
    let rows = diagrams.shown().count().div_ceil(COLUMNS);
    page.size.y = top + rows as f64 * (cell_h + GAP) + MARGIN - GAP;
    page
}

fn cell_size(width: f64) -> DVec2 {
    DVec2::splat((width - 2.0 * MARGIN - (COLUMNS - 1) as f64 * GAP) / COLUMNS as f64)
}

fn header_height(lines: usize) -> f64 {
    NUMBER_SIZE.max(lines as f64 * TITLE_LEADING) + 6.0
}

/// The model's name, a line on the steps, and the finished model as large as fits; a long sheet (`height`
/// infinite) ends just below the picture.
fn title_page(name: &str, diagrams: &Diagrams, width: f64, height: f64) -> Page {
    let mut page = Page { size: DVec2::new(width, height), ..Page::default() };
    let centre = width / 2.0;
    page.texts.push(text(DVec2::new(centre, MARGIN + NAME_SIZE), NAME_SIZE, name, Anchor::Middle, true));
    let count = diagrams.shown().count();
    let line = format!("{count} step{}", if count == 1 { "" } else { "s" });
    page.texts.push(text(DVec2::new(centre, MARGIN + NAME_SIZE + 20.0), 11.0, &line, Anchor::Middle, false));
    let top = MARGIN + NAME_SIZE + 40.0;
    let room = if height.is_finite() { (height - top - MARGIN).min(width - 2.0 * MARGIN) } else { width * 0.6 };
    let scale = room / diagrams.finished.size.max_element().max(1e-9);
    page.drawings.push(Placed { drawing: diagrams.finished.clone(), at: DVec2::new(centre - room / 2.0, top), scale });
    if !height.is_finite() {
        page.size.y = top + room;
    }
    page
}

/// A step in its cell: the number, the title wrapped beside it, the drawing below, centred.
fn place_step(page: &mut Page, at: DVec2, cell: DVec2, number: usize, title: &str, drawing: &Drawing) {
    let number_text = number.to_string();
    page.texts.push(text(at + DVec2::new(0.0, NUMBER_SIZE), NUMBER_SIZE, &number_text, Anchor::Start, true));
    let indent = advance(&number_text, NUMBER_SIZE) + 8.0;
    let lines = wrap(title, TITLE_SIZE, cell.x - indent, 3);
    for (k, l) in lines.iter().enumerate() {
        let y = at.y + NUMBER_SIZE - 3.0 + k as f64 * TITLE_LEADING;
        page.texts.push(text(DVec2::new(at.x + indent, y), TITLE_SIZE, l, Anchor::Start, false));
    }
    let header = header_height(lines.len());
    let side = (cell.y - header).min(cell.x).max(1.0);
    let scale = side / drawing.size.max_element().max(1e-9);
    page.drawings.push(Placed {
        drawing: drawing.clone(),
        at: DVec2::new(at.x + (cell.x - side) / 2.0, at.y + header),
        scale,
    });
}

fn text(at: DVec2, size: f64, s: &str, anchor: Anchor, bold: bool) -> Text {
    Text { at, size, text: s.to_string(), anchor, bold, group: Group::Paper }
}

/// About how wide `s` is in Helvetica at `size`.
pub fn advance(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * size * MEAN_ADVANCE_EM
}

/// Words into lines no wider than `width` (about), at most `max_lines` (the last one ends in an ellipsis when cut).
fn wrap(s: &str, size: f64, width: f64, max_lines: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in s.split_whitespace() {
        let candidate = if line.is_empty() { word.to_string() } else { format!("{line} {word}") };
        if advance(&candidate, size) > width && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
            line = word.to_string();
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    if lines.len() > max_lines {
        lines.truncate(max_lines);
        if let Some(last) = lines.last_mut() {
            last.push('…');
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn titles_wrap_at_words_and_are_cut_with_an_ellipsis() {
        let lines = wrap("Fold the bottom edge to the diagonal and unfold", 10.0, 100.0, 3);
        assert!(lines.len() >= 2 && lines.iter().all(|l| advance(l, 10.0) <= 100.0 || !l.contains(' ')));
        let cut = wrap(&"word ".repeat(60), 10.0, 60.0, 2);
        assert_eq!(cut.len(), 2);
        assert!(cut[1].ends_with('…'));
        assert!(wrap("", 10.0, 50.0, 3).is_empty());
    }
}
