//! Crease-pattern images: PNG through tiny-skia and SVG, in two line styles.
//!
//! The picture shows sheet space with v up (sheet (0, 0) is at the bottom left, never mirrored), the pattern
//! centred with a margin, line widths in proportion to the image size.
//!
//! ```
//! use kamiori_core::crease_pattern::CreasePattern;
//! use kamiori_render::cp::{CpOptions, render_png, render_svg};
//!
//! let cp = CreasePattern::from_fold_json(&serde_json::json!({
//!     "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
//!     "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
//!     "edges_assignment": ["B", "B", "B", "B", "V"] })).unwrap();
//! let opts = CpOptions { size_px: 256, ..CpOptions::default() };
//! assert!(render_png(&cp, &opts).unwrap().starts_with(b"\x89PNG"));
//! assert_eq!(render_svg(&cp, &opts).unwrap().matches("<line").count(), 5);
//! ```

mod layout;
mod png;
mod style;
mod svg;

use thiserror::Error;

pub use layout::Layout;
pub use png::{render_pixmap, render_png};
pub use style::{CpStyle, DRAW_ORDER, Dash, LineStyle, ParseStyleError, line_style, svg_color};
pub use svg::render_svg;
/// The picture type of [`render_pixmap`] and its pixel, re-exported so callers need no tiny-skia of their own.
pub use tiny_skia::{Pixmap, PremultipliedColorU8};

/// The smallest image side accepted, in pixels.
pub const MIN_SIZE_PX: u32 = 16;
/// The largest image side accepted, in pixels (8192² RGBA is 256 MiB).
pub const MAX_SIZE_PX: u32 = 8192;

/// How to draw a crease pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CpOptions {
    /// The image's longer side in pixels (the shorter follows the pattern's aspect); also sets SVG's size.
    pub size_px: u32,
    pub style: CpStyle,
    /// Leave the background transparent (alpha 0) instead of white.
    pub transparent: bool,
}

impl Default for CpOptions {
    fn default() -> Self {
        Self { size_px: 1024, style: CpStyle::Colors, transparent: false }
    }
}

/// Why a crease pattern could not be drawn.
#[derive(Debug, Error, PartialEq)]
pub enum CpRenderError {
    #[error("the crease pattern has nothing to draw (no lines, or every line at one point)")]
    Empty,
    #[error("image size {size_px} px is outside {MIN_SIZE_PX}..={MAX_SIZE_PX} px")]
    BadSize { size_px: u32 },
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;
    use kamiori_core::{Assignment, CreaseLine, CreasePattern};

    fn pattern(a: DVec2, b: DVec2) -> CreasePattern {
        CreasePattern {
            lines: vec![CreaseLine { a, b, assignment: Assignment::Valley, fold_angle_deg: None }],
            folded: false,
        }
    }

    #[test]
    fn extreme_and_degenerate_patterns_are_drawn_or_refused_without_panic() {
        let opts = CpOptions { size_px: 64, ..CpOptions::default() };
        let huge = pattern(DVec2::splat(-1e308), DVec2::splat(1e308));
        let _ = render_png(&huge, &opts);
        let _ = render_svg(&huge, &opts);
        let point = pattern(DVec2::ONE, DVec2::ONE);
        assert_eq!(render_png(&point, &opts), Err(CpRenderError::Empty));
        assert_eq!(render_svg(&CreasePattern::default(), &opts), Err(CpRenderError::Empty));
        let flat = pattern(DVec2::ZERO, DVec2::X);
        let p = render_pixmap(&flat, &opts).expect("a horizontal line draws");
        assert_eq!(p.width(), 64);
    }

    #[test]
    fn sizes_outside_the_range_are_refused() {
        let cp = pattern(DVec2::ZERO, DVec2::ONE);
        for size_px in [0, MIN_SIZE_PX - 1, MAX_SIZE_PX + 1] {
            let opts = CpOptions { size_px, ..CpOptions::default() };
            assert_eq!(render_png(&cp, &opts), Err(CpRenderError::BadSize { size_px }));
        }
    }
}
