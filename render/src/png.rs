//! PNG encoding, once for the crate: the 3D renderer's RGBA pictures and tiny-skia's pixmaps (crease patterns,
//! diagrams) all go through [`encode`].

use tiny_skia::Pixmap;

pub use ::png::{Compression, EncodingError};

/// The pixels of a picture to encode, 8 bits a channel, rows top to bottom without padding.
#[derive(Clone, Copy, Debug)]
pub enum Pixels<'a> {
    Rgb(&'a [u8]),
    Rgba(&'a [u8]),
}

/// Encodes a `width` × `height` picture as PNG in memory. `srgb` marks the colours as sRGB (the 3D renderer's
/// pictures say so; the 2D drawings never did, and their bytes stay as they were).
pub fn encode(
    width: u32,
    height: u32,
    pixels: Pixels<'_>,
    compression: Compression,
    srgb: bool,
) -> Result<Vec<u8>, EncodingError> {
    let (color, data) = match pixels {
        Pixels::Rgb(data) => (::png::ColorType::Rgb, data),
        Pixels::Rgba(data) => (::png::ColorType::Rgba, data),
    };
    let mut out = Vec::new();
    let mut encoder = ::png::Encoder::new(&mut out, width, height);
    encoder.set_color(color);
    encoder.set_depth(::png::BitDepth::Eight);
    encoder.set_compression(compression);
    if srgb {
        encoder.set_source_srgb(::png::SrgbRenderingIntent::Perceptual);
    }
    let mut writer = encoder.write_header()?;
    writer.write_image_data(data)?;
    writer.finish()?;
    Ok(out)
}

/// A tiny-skia picture as PNG: an `opaque` one (every alpha 255, so premultiplied is straight colour) as RGB
/// without demultiplying, else as demultiplied RGBA.
pub fn encode_pixmap(pixmap: Pixmap, opaque: bool, compression: Compression) -> Result<Vec<u8>, EncodingError> {
    let (width, height) = (pixmap.width(), pixmap.height());
    if opaque {
        // A plain loop: iterator adapters over every pixel cost most of the time in unoptimised builds.
        let data = pixmap.data();
        let mut rgb = Vec::with_capacity(data.len() / 4 * 3);
        for p in data.chunks_exact(4) {
            rgb.extend_from_slice(&p[..3]);
        }
        encode(width, height, Pixels::Rgb(&rgb), compression, false)
    } else {
        encode(width, height, Pixels::Rgba(&pixmap.take_demultiplied()), compression, false)
    }
}
