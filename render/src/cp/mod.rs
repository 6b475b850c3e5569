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
