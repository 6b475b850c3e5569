//! How things look: colours (sRGB, with alpha), line widths and marker sizes (logical pixels).

/// An sRGB colour with straight alpha, 0-255.
pub type Rgba8 = [u8; 4];

/// Line width of the sheet's outline.
pub const BORDER_WIDTH_PX: f32 = 1.6;
/// Line width of a folded (mountain or valley) crease.
pub const FOLDED_CREASE_WIDTH_PX: f32 = 1.4;
/// Line width of a flat crease.
pub const FLAT_CREASE_WIDTH_PX: f32 = 1.0;
/// The usual width of overlay lines (the cut preview, the rotation circle).
pub const LINE_WIDTH_PX: f32 = 2.0;
/// The stroke being drawn and the chosen axis stand out more.
pub const STROKE_WIDTH_PX: f32 = 3.0;
pub const AXIS_WIDTH_PX: f32 = 3.5;
/// Dash period of the cut preview (dash and gap together).
pub const CUT_DASH_PX: f32 = 10.0;
/// Radius of a snap marker and of a pin.
pub const SNAP_RADIUS_PX: f32 = 5.0;
pub const PIN_RADIUS_PX: f32 = 8.0;
/// Width of the dark rim around markers and pins.
pub const MARKER_RIM_PX: f32 = 1.5;
/// The rotation circle is drawn as a polyline of this many segments.
pub const CIRCLE_SEGMENTS: usize = 96;

/// The ink of the outline and of folded creases.
pub const BORDER_COLOR: Rgba8 = [0x1e, 0x19, 0x16, 0xe6];
pub const FOLDED_CREASE_COLOR: Rgba8 = [0x24, 0x1e, 0x1a, 0xc0];
/// Flat creases: a faint trace.
pub const FLAT_CREASE_COLOR: Rgba8 = [0x24, 0x1e, 0x1a, 0x40];
pub const STROKE_COLOR: Rgba8 = [0x1f, 0x6f, 0xeb, 0xff];
pub const CUT_PREVIEW_COLOR: Rgba8 = [0x1f, 0x6f, 0xeb, 0xc8];
pub const AXIS_COLOR: Rgba8 = [0xff, 0x8c, 0x00, 0xff];
pub const CIRCLE_COLOR: Rgba8 = [0x1a, 0xb2, 0x5a, 0xe0];
pub const SNAP_FILL: Rgba8 = [0xff, 0xd6, 0x1f, 0xff];
pub const PIN_FILL: Rgba8 = [0x2f, 0x5b, 0xe6, 0xff];
pub const MARKER_RIM: Rgba8 = [0x14, 0x14, 0x14, 0xff];
/// Every overlay line is drawn over a light halo this much wider than itself, so it shows on paper of any
/// colour (the stroke's blue on a blue sheet was all but invisible).
pub const HALO_EXTRA_PX: f32 = 3.0;
pub const HALO_COLOR: Rgba8 = [0xff, 0xff, 0xff, 0xc0];
/// The touched face is tinted with this (alpha = strength).
pub const HIGHLIGHT_COLOR: Rgba8 = [0xff, 0xd2, 0x3c, 0x66];

/// Light: the fraction that reaches every surface, and the fraction that depends on its angle to the light.
pub const AMBIENT: f32 = 0.32;
pub const DIFFUSE: f32 = 0.68;
/// Where the light comes from in view space (x right, y up, z toward the viewer): above left of the viewer.
pub const LIGHT_FROM_VIEW: [f32; 3] = [-0.3, 0.45, 1.0];

/// An sRGB channel (0-255) as linear light (0-1).
pub fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// An sRGB colour with alpha as linear RGB with straight alpha.
pub fn linear(c: Rgba8) -> [f32; 4] {
    [srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2]), f32::from(c[3]) / 255.0]
}

/// An opaque sRGB colour as linear RGBA.
pub fn linear_rgb(c: [u8; 3]) -> [f32; 4] {
    linear([c[0], c[1], c[2], 0xff])
}
