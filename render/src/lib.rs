//! # kamiori-render
//!
//! Kamiori's pictures: [`gpu`] draws the folded paper in 3D with wgpu (a window surface or offscreen), [`cp`]
//! draws crease patterns in 2D with tiny-skia (PNG) and as SVG.

pub mod cp;
pub mod diagram;
pub mod gpu;
pub mod png;
