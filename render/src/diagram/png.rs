//! Drawings rasterised with tiny-skia (antialiased, deterministic on the CPU) and encoded as PNG.

use tiny_skia::{FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform};

use super::{DiagramError, Drawing, MAX_SIZE_PX, MIN_SIZE_PX, PathEl, Pen, Shape};

/// Draws `drawing` on white into a picture whose longer side is `size_px` (texts are left out).
pub fn render_pixmap(drawing: &Drawing, size_px: u32) -> Result<Pixmap, DiagramError> {
    if !(MIN_SIZE_PX..=MAX_SIZE_PX).contains(&size_px) {
        return Err(DiagramError::BadSize { size_px });
    }
    let longer = drawing.size.max_element().max(1e-9);
    let scale = f64::from(size_px) / longer;
    let w = ((drawing.size.x * scale).round() as u32).max(1);
    let h = ((drawing.size.y * scale).round() as u32).max(1);
    let mut pixmap = Pixmap::new(w, h).ok_or(DiagramError::BadSize { size_px })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    let transform = Transform::from_scale(scale as f32, scale as f32);
    for shape in &drawing.shapes {
        draw_shape(&mut pixmap, shape, transform, scale as f32);
    }
    Ok(pixmap)
}

/// [`render_pixmap`] encoded as an 8-bit RGB PNG.
pub fn render_png(drawing: &Drawing, size_px: u32) -> Result<Vec<u8>, DiagramError> {
    let pixmap = render_pixmap(drawing, size_px)?;
    crate::png::encode_pixmap(pixmap, true, crate::png::Compression::Balanced)
        .map_err(|e| DiagramError::Encode(e.to_string()))
}

fn draw_shape(pixmap: &mut Pixmap, shape: &Shape, transform: Transform, scale: f32) {
    let Some(path) = build_path(&shape.path) else {
        return;
    };
    if let Some(fill) = shape.fill {
        let mut paint = Paint::default();
        let [r, g, b] = fill.0;
        paint.set_color_rgba8(r, g, b, 0xff);
        paint.anti_alias = true;
        pixmap.fill_path(&path, &paint, FillRule::Winding, transform, None);
    }
    if let Some(pen) = &shape.stroke {
        let mut paint = Paint::default();
        let [r, g, b] = pen.color.0;
        paint.set_color_rgba8(r, g, b, 0xff);
        paint.anti_alias = true;
        // Hairlines stay visible however small the picture.
        let min_width = 0.7 / scale;
        let stroke = stroke_of(pen, min_width);
        pixmap.stroke_path(&path, &paint, &stroke, transform, None);
    }
}

fn stroke_of(pen: &Pen, min_width: f32) -> Stroke {
    Stroke {
        width: (pen.width as f32).max(min_width),
        line_cap: if pen.round { LineCap::Round } else { LineCap::Butt },
        line_join: if pen.round { LineJoin::Round } else { LineJoin::Miter },
        dash: if pen.dash.is_empty() {
            None
        } else {
            StrokeDash::new(pen.dash.iter().map(|&d| d as f32).collect(), 0.0)
        },
        ..Stroke::default()
    }
}

fn build_path(els: &[PathEl]) -> Option<tiny_skia::Path> {
    let mut pb = PathBuilder::new();
    let f = |p: glam::DVec2| (p.x as f32, p.y as f32);
    for el in els {
        match *el {
            PathEl::MoveTo(p) => {
                let (x, y) = f(p);
                pb.move_to(x, y);
            }
            PathEl::LineTo(p) => {
                let (x, y) = f(p);
                pb.line_to(x, y);
            }
            PathEl::CubicTo(a, b, c) => {
                let ((ax, ay), (bx, by), (cx, cy)) = (f(a), f(b), f(c));
                pb.cubic_to(ax, ay, bx, by, cx, cy);
            }
            PathEl::Close => pb.close(),
        }
    }
    pb.finish()
}
