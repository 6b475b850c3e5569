//! Wavefront OBJ out: the paper's two sides as the materials `front` and `back` (in a `.mtl` beside it, with the
//! paper's colours), texture coordinates = sheet coordinates (u, v), one normal per face and side.
//!
//! Corners that are one vertex of the mesh drawn at one place (within [`WELD_EPS`] of the sheet's size) are one
//! `v` (faces on one layer stay joined; a crease between layers is two rows of `v`), and the back side reuses the
//! front's `v` and `vt`.

use std::collections::HashMap;
use std::fmt::Write;

use super::surface::Surface;
use crate::geometry::tolerance::WELD_EPS;
use crate::paper::{Color, PaperSpec};

/// The two texts of an OBJ export.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjFiles {
    pub obj: String,
    /// The materials, named by the OBJ's `mtllib`.
    pub mtl: String,
}

/// The names of the two sides' materials.
pub const FRONT_MATERIAL: &str = "front";
pub const BACK_MATERIAL: &str = "back";

/// The surface as OBJ, its `mtllib` naming `mtl_name` (the file written beside it, e.g. `crane.mtl`).
pub fn to_obj(surface: &Surface, paper: &PaperSpec, mtl_name: &str) -> ObjFiles {
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut uvs: Vec<[f64; 2]> = Vec::new();
    let mut normals: Vec<[f64; 3]> = Vec::new();
    let (mut vt_of, mut vn_of) = (HashMap::new(), HashMap::new());
    // Per mesh vertex, the places it is drawn at and their `v`.
    let mut drawn: HashMap<_, Vec<(glam::DVec3, usize)>> = HashMap::new();
    let weld = WELD_EPS * surface.size;
    // Per corner: its v, vt, front vn and back vn (OBJ indices, from 1).
    let mut refs: Vec<[usize; 4]> = Vec::with_capacity(surface.corners.len());
    for c in &surface.corners {
        let places = drawn.entry(c.vertex).or_default();
        let v = match places.iter().find(|(p, _)| p.distance(c.position) <= weld) {
            Some(&(_, v)) => v,
            None => {
                positions.push(c.position.to_array());
                places.push((c.position, positions.len()));
                positions.len()
            }
        };
        let vt = *vt_of.entry(c.vertex).or_insert_with(|| {
            uvs.push(c.sheet.to_array());
            uvs.len()
        });
        let mut normal = |n: [f64; 3]| {
            *vn_of.entry(n.map(f64::to_bits)).or_insert_with(|| {
                normals.push(n);
                normals.len()
            })
        };
        let (front, back) = (normal(c.normal.to_array()), normal((-c.normal).to_array()));
        refs.push([v, vt, front, back]);
    }
    let mut obj = String::new();
    let _ = writeln!(obj, "# Kamiori: the paper's front and back (materials `{FRONT_MATERIAL}`, `{BACK_MATERIAL}`)");
    let _ = writeln!(obj, "# {} triangles a side; vt = sheet coordinates", surface.triangles.len());
    let _ = writeln!(obj, "mtllib {mtl_name}\no paper");
    for [x, y, z] in &positions {
        let _ = writeln!(obj, "v {x} {y} {z}");
    }
    for [u, v] in &uvs {
        let _ = writeln!(obj, "vt {u} {v}");
    }
    for [x, y, z] in &normals {
        let _ = writeln!(obj, "vn {x} {y} {z}");
    }
    let corner = |i: u32, side: usize| {
        let r = refs[i as usize];
        format!("{}/{}/{}", r[0], r[1], r[2 + side])
    };
    for (side, (material, triangles)) in
        [(FRONT_MATERIAL, surface.triangles.clone()), (BACK_MATERIAL, surface.back_triangles().collect::<Vec<_>>())]
            .into_iter()
            .enumerate()
    {
        let _ = writeln!(obj, "usemtl {material}");
        for [a, b, c] in triangles {
            let _ = writeln!(obj, "f {} {} {}", corner(a, side), corner(b, side), corner(c, side));
        }
    }
    let mut mtl = String::from("# Kamiori: the paper's two sides\n");
    for (name, color) in [(FRONT_MATERIAL, paper.front), (BACK_MATERIAL, paper.back)] {
        let [r, g, b] = unit_rgb(color);
        let _ = writeln!(mtl, "newmtl {name}\nKa 0 0 0\nKd {r:.4} {g:.4} {b:.4}\nKs 0 0 0\nd 1\nillum 1");
    }
    ObjFiles { obj, mtl }
}

/// The colour's sRGB channels as 0–1.
fn unit_rgb(color: Color) -> [f64; 3] {
    color.0.map(|c| f64::from(c) / 255.0)
}
