//! Crease-pattern images (tiny-skia PNG, SVG).
