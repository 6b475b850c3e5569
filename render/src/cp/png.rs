//! Crease patterns drawn with tiny-skia: antialiased strokes, one path per assignment.

use kamiori_core::{Assignment, CreasePattern};
use tiny_skia::{Color, LineCap, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform};

use super::layout::{Layout, MIN_CREASE_WIDTH_PX};
use super::style::{DRAW_ORDER, Dash, LineStyle, line_style};
use super::{CpOptions, CpRenderError};

/// Lines shorter than this in the picture are not drawn, in pixels.
const MIN_LINE_LENGTH_PX: f64 = 1e-6;

/// Draws the crease pattern into a new picture (premultiplied RGBA; see [`Layout`] for its size).
pub fn render_pixmap(cp: &CreasePattern, opts: &CpOptions) -> Result<Pixmap, CpRenderError> {
    let layout = Layout::new(cp, opts)?;
    let mut pixmap =
        Pixmap::new(layout.width_px, layout.height_px).ok_or(CpRenderError::BadSize { size_px: opts.size_px })?;
    if !opts.transparent {
        pixmap.fill(Color::WHITE);
    }
    for assignment in DRAW_ORDER {
        if let Some(style) = line_style(opts.style, assignment) {
            stroke_lines(&mut pixmap, cp, assignment, style, &layout);
        }
    }
    Ok(pixmap)
}

/// Draws the crease pattern and encodes it as PNG: 8-bit RGB on white, RGBA when transparent.
pub fn render_png(cp: &CreasePattern, opts: &CpOptions) -> Result<Vec<u8>, CpRenderError> {
    crate::png::encode_pixmap(render_pixmap(cp, opts)?, !opts.transparent, PNG_COMPRESSION)
        .map_err(|e| CpRenderError::Encode(e.to_string()))
}

/// PNG compression level. `Balanced` (zlib) takes about 85 ms at 2048 px and writes files 2.5 times smaller than
/// `Fast` (fdeflate, about 20 ms): a crease-pattern file is kept and shared more often than it is rewritten.
const PNG_COMPRESSION: crate::png::Compression = crate::png::Compression::Balanced;

/// Strokes every line of one assignment as one path, so dashes restart at each line's first end.
fn stroke_lines(pixmap: &mut Pixmap, cp: &CreasePattern, assignment: Assignment, style: LineStyle, layout: &Layout) {
    let mut path = PathBuilder::new();
    for line in cp.lines.iter().filter(|l| l.assignment == assignment) {
        let (a, b) = (layout.to_px(line.a), layout.to_px(line.b));
        if a.distance(b) >= MIN_LINE_LENGTH_PX {
            path.move_to(a.x as f32, a.y as f32);
            path.line_to(b.x as f32, b.y as f32);
        }
    }
    let Some(path) = path.finish() else {
        return;
    };
    let mut paint = Paint::default();
    let [r, g, b] = style.rgb;
    paint.set_color_rgba8(r, g, b, 0xff);
    paint.anti_alias = true;
    let unit = layout.crease_width_px();
    let stroke = Stroke {
        width: (style.width * unit).max(MIN_CREASE_WIDTH_PX),
        line_cap: if style.dash == Dash::Solid { LineCap::Round } else { LineCap::Butt },
        dash: StrokeDash::new(style.dash.pattern().iter().map(|l| l * unit).collect(), 0.0),
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}
