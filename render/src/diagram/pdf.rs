//! Sheets as PDF (pdf-writer): every drawing as vector paths, texts in the standard Helvetica (no font embedded,
//! WinAnsi encoding), content streams deflated.

use pdf_writer::types::{LineCapStyle, LineJoinStyle};
use pdf_writer::{Content, Filter, Finish, Name, Pdf, Rect, Ref, Str, TextStr};

use super::sheet::Page;
use super::{Anchor, Drawing, PathEl, Shape, Text};

const REGULAR: Name<'static> = Name(b"F1");
const BOLD: Name<'static> = Name(b"F2");

/// The pages as a PDF document titled `title`.
pub fn pages_pdf(title: &str, pages: &[Page]) -> Vec<u8> {
    let mut pdf = Pdf::new();
    let mut next = 1;
    let mut alloc = || {
        let r = Ref::new(next);
        next += 1;
        r
    };
    let (catalog, tree, regular, bold, info) = (alloc(), alloc(), alloc(), alloc(), alloc());
    let ids: Vec<(Ref, Ref)> = pages.iter().map(|_| (alloc(), alloc())).collect();
    pdf.catalog(catalog).pages(tree);
    pdf.pages(tree).kids(ids.iter().map(|p| p.0)).count(ids.len() as i32);
    pdf.document_info(info).title(TextStr(title)).creator(TextStr("kamiori"));
    pdf.type1_font(regular).base_font(Name(b"Helvetica")).encoding_predefined(Name(b"WinAnsiEncoding"));
    pdf.type1_font(bold).base_font(Name(b"Helvetica-Bold")).encoding_predefined(Name(b"WinAnsiEncoding"));
    for (page, &(page_id, content_id)) in pages.iter().zip(&ids) {
        let mut p = pdf.page(page_id);
        p.media_box(Rect::new(0.0, 0.0, page.size.x as f32, page.size.y as f32));
        p.parent(tree);
        p.contents(content_id);
        p.resources().fonts().pair(REGULAR, regular).pair(BOLD, bold);
        p.finish();
        let raw = page_content(page).finish();
        let packed = miniz_oxide::deflate::compress_to_vec_zlib(&raw, 6);
        pdf.stream(content_id, &packed).filter(Filter::FlateDecode);
    }
    pdf.finish()
}

fn page_content(page: &Page) -> Content {
    let mut c = Content::new();
    let h = page.size.y as f32;
    for placed in &page.drawings {
        let s = placed.scale as f32;
        c.save_state();
        // Drawing units (y down) to PDF points (y up).
        c.transform([s, 0.0, 0.0, -s, placed.at.x as f32, h - placed.at.y as f32]);
        draw(&mut c, &placed.drawing);
        c.restore_state();
        for t in &placed.drawing.texts {
            let at = placed.at + t.at * placed.scale;
            text(&mut c, &Text { at, size: t.size * placed.scale, ..t.clone() }, h);
        }
    }
    for t in &page.texts {
        text(&mut c, t, h);
    }
    c
}

fn draw(c: &mut Content, drawing: &Drawing) {
    for shape in &drawing.shapes {
        path(c, shape);
        match (&shape.fill, &shape.stroke) {
            (None, None) => {
                c.end_path();
            }
            (Some(fill), stroke) => {
                set_fill(c, fill.0);
                if let Some(pen) = stroke {
                    set_pen(c, pen);
                    c.fill_nonzero_and_stroke();
                } else {
                    c.fill_nonzero();
                }
            }
            (None, Some(pen)) => {
                set_pen(c, pen);
                c.stroke();
            }
        }
    }
}

fn path(c: &mut Content, shape: &Shape) {
    for el in &shape.path {
        match *el {
            PathEl::MoveTo(p) => {
                c.move_to(p.x as f32, p.y as f32);
            }
            PathEl::LineTo(p) => {
                c.line_to(p.x as f32, p.y as f32);
            }
            PathEl::CubicTo(a, b, p) => {
                c.cubic_to(a.x as f32, a.y as f32, b.x as f32, b.y as f32, p.x as f32, p.y as f32);
            }
            PathEl::Close => {
                c.close_path();
            }
        }
    }
}

fn rgb(c: [u8; 3]) -> [f32; 3] {
    c.map(|v| f32::from(v) / 255.0)
}

fn set_fill(c: &mut Content, color: [u8; 3]) {
    let [r, g, b] = rgb(color);
    c.set_fill_rgb(r, g, b);
}

fn set_pen(c: &mut Content, pen: &super::Pen) {
    let [r, g, b] = rgb(pen.color.0);
    c.set_stroke_rgb(r, g, b);
    c.set_line_width(pen.width as f32);
    if pen.round {
        c.set_line_cap(LineCapStyle::RoundCap);
        c.set_line_join(LineJoinStyle::RoundJoin);
    } else {
        c.set_line_cap(LineCapStyle::ButtCap);
        c.set_line_join(LineJoinStyle::MiterJoin);
    }
    c.set_dash_pattern(pen.dash.iter().map(|&d| d as f32), 0.0);
}

fn text(c: &mut Content, t: &Text, page_height: f32) {
    let bytes = win_ansi(&t.text);
    let x = match t.anchor {
        Anchor::Start => t.at.x,
        Anchor::Middle => t.at.x - super::sheet::advance(&t.text, t.size) / 2.0,
    };
    c.set_fill_rgb(0.1, 0.1, 0.1);
    c.begin_text();
    c.set_font(if t.bold { BOLD } else { REGULAR }, t.size as f32);
    c.next_line(x as f32, page_height - t.at.y as f32);
    c.show(Str(&bytes));
    c.end_text();
}

/// Text in WinAnsi (the standard fonts' encoding): Latin-1 as is, a few common marks mapped, the rest `?`.
fn win_ansi(s: &str) -> Vec<u8> {
    s.chars()
        .map(|ch| match ch {
            '\u{20}'..='\u{7e}' | '\u{a0}'..='\u{ff}' => ch as u32 as u8,
            '–' => 0x96,
            '—' => 0x97,
            '‘' => 0x91,
            '’' => 0x92,
            '“' => 0x93,
            '”' => 0x94,
            '…' => 0x85,
            '•' => 0x95,
            _ => b'?',
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_goes_to_win_ansi() {
        assert_eq!(win_ansi("Fold – 90°…"), b"Fold \x96 90\xb0\x85".to_vec());
        assert_eq!(win_ansi("折"), b"?".to_vec());
    }
}
