//! Binary STL out: the paper's front and back triangles (each face fanned, the back wound the other way), every
//! triangle with its side's normal. STL has no colours or texture coordinates; positions are 32-bit floats.

use super::surface::Surface;

/// Bytes of the header STL starts with (free text).
const HEADER_BYTES: usize = 80;
/// Bytes of one triangle: normal, three corners (12 floats), and a 16-bit attribute count.
const TRIANGLE_BYTES: usize = 50;

/// The surface as binary STL.
pub fn to_stl(surface: &Surface) -> Vec<u8> {
    let count = 2 * surface.triangles.len();
    let mut out = Vec::with_capacity(HEADER_BYTES + 4 + count * TRIANGLE_BYTES);
    out.extend_from_slice(b"Kamiori: the paper's front and back triangles");
    out.resize(HEADER_BYTES, b' ');
    out.extend_from_slice(&(count as u32).to_le_bytes());
    let sides = [(1.0, surface.triangles.clone()), (-1.0, surface.back_triangles().collect::<Vec<_>>())];
    for (sign, triangles) in sides {
        for tri in triangles {
            let normal = surface.corners[tri[0] as usize].normal * sign;
            let floats = std::iter::once(normal).chain(tri.iter().map(|&i| surface.corners[i as usize].position));
            for p in floats {
                for x in p.as_vec3().to_array() {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
            out.extend_from_slice(&0u16.to_le_bytes());
        }
    }
    out
}
