//! Where sheet space lands in the picture: scale, margin, centring, and the y flip (sheet v up, pixels down).

use glam::DVec2;
use kamiori_core::{CreasePattern, SheetBounds};

use super::{CpOptions, CpRenderError, MAX_SIZE_PX, MIN_SIZE_PX};

/// The margin on each side, as a fraction of the image's longer side.
pub const MARGIN_FRACTION: f64 = 0.04;
/// The width of an ordinary crease, as a fraction of the image's longer side (2.56 px at 1024 px).
pub const CREASE_WIDTH_FRACTION: f32 = 1.0 / 400.0;
/// No line is drawn thinner than this, in pixels (flat lines included): thinner antialiased lines go grey.
pub const MIN_CREASE_WIDTH_PX: f32 = 1.25;

/// The map from sheet space to image pixels (x right, y down, origin at the top-left corner).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    pub width_px: u32,
    pub height_px: u32,
    /// Pixels per sheet unit.
    pub scale: f64,
    /// The sheet box being drawn.
    pub bounds: SheetBounds,
    /// Where the box's lower-left corner `bounds.min` lands, in pixels.
    origin_px: DVec2,
}

impl Layout {
    /// Fits the pattern's box, with the margin, into an image whose longer side is `opts.size_px`.
    pub fn new(cp: &CreasePattern, opts: &CpOptions) -> Result<Self, CpRenderError> {
        if !(MIN_SIZE_PX..=MAX_SIZE_PX).contains(&opts.size_px) {
            return Err(CpRenderError::BadSize { size_px: opts.size_px });
        }
        let bounds = cp.bounds().filter(|b| b.size() > 0.0).ok_or(CpRenderError::Empty)?;
        let side = f64::from(opts.size_px);
        let margin = (MARGIN_FRACTION * side).round();
        let scale = (side - 2.0 * margin) / bounds.size();
        let drawn = bounds.extent() * scale;
        let fit = |len: f64| ((len + 2.0 * margin).round() as u32).clamp(1, opts.size_px);
        let (width_px, height_px) = (fit(drawn.x), fit(drawn.y));
        let origin_px = DVec2::new(
            (f64::from(width_px) - drawn.x) / 2.0,
            f64::from(height_px) - (f64::from(height_px) - drawn.y) / 2.0,
        );
        Ok(Self { width_px, height_px, scale, bounds, origin_px })
    }

    /// A sheet point in image pixels.
    pub fn to_px(&self, sheet: DVec2) -> DVec2 {
        let d = (sheet - self.bounds.min) * self.scale;
        DVec2::new(self.origin_px.x + d.x, self.origin_px.y - d.y)
    }

    /// The sheet point (after the y flip, v' = min.v + max.v - v, that SVG needs) at the image's top-left corner.
    pub fn flipped_top_left(&self) -> DVec2 {
        DVec2::new(self.bounds.min.x - self.origin_px.x / self.scale, self.bounds.max.y - self.origin_px.y / self.scale)
    }

    /// The width of an ordinary crease, in pixels.
    pub fn crease_width_px(&self) -> f32 {
        let side = self.width_px.max(self.height_px) as f32;
        (side * CREASE_WIDTH_FRACTION).max(MIN_CREASE_WIDTH_PX)
    }
}
