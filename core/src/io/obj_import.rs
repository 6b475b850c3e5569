//! OBJ in (read with `tobj`): a triangulated paper mesh, such as Origami Simulator's OBJ export, as a crease
//! pattern. Neighbouring triangles that lie in one plane (within [`MESH_FLAT_ANGLE_RAD`]) are one face; the edge
//! between two that do not is a crease, a valley where the paper bends toward its front, a mountain where it bends
//! behind, with the angle it is folded by. The mesh's free edges are the sheet's outline.
//!
//! The sheet is the texture coordinates where the file has them (Origami Simulator writes the flat pattern there,
//! and so does Kamiori's OBJ export): a vertex is a sheet point, so paper drawn apart in 3D (layers lifted by the
//! thickness) is still one sheet. Without them the mesh is unfolded from its 3D positions. A triangle's front is
//! the side its corners turn counter-clockwise (OBJ's convention); texture coordinates laid out the other way round
//! are mirrored. Triangles that repeat another's corners (the back of a double-sided export) are left out.
//! The creases come out as planned M / V ([`Imported`]) and, with their fold angles, as [`MeshCrease`]s.

use std::collections::HashMap;

use glam::{DVec2, DVec3};

use super::import::{ImportError, Imported, Origin, Parsed, RawLine, YAxis, finish};
use crate::geometry::tolerance::{FACE_AREA_EPS, MESH_FLAT_ANGLE_RAD, MESH_FOLD_SIDE_EPS};
use crate::geometry::{bounds, bounds3, signed_area, unfold};
use crate::mesh::Assignment;

/// A crease found between two triangles, in the normalised sheet (longer side 1, from (0, 0)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshCrease {
    pub from: DVec2,
    pub to: DVec2,
    /// Valley, mountain, or unassigned (folded flat with nothing to tell which way).
    pub assignment: Assignment,
    /// FOLD's sign: valley positive, mountain negative; ±180 is flat-folded.
    pub angle_deg: f64,
}

/// An OBJ read as a crease pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjImport {
    pub imported: Imported,
    /// Every crease edge of the mesh (before lines along one another are joined), with its fold angle.
    pub creases: Vec<MeshCrease>,
}

/// One triangle: its vertices (sheet points) and its corners in 3D.
struct Triangle {
    vertices: [usize; 3],
    corners: [DVec3; 3],
    /// Its number in the file's faces as `tobj` triangulated them, from 1.
    number: usize,
}

/// Reads an OBJ's triangles into a crease pattern.
pub fn import_obj(text: &str) -> Result<ObjImport, ImportError> {
    let obj = |what: String| ImportError::Obj(what);
    let options = tobj::LoadOptions { single_index: true, triangulate: true, ignore_points: true, ignore_lines: true };
    // Materials live in other files, and core reads none: they are not needed.
    let (models, _materials) =
        tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| obj(format!("it does not read as OBJ: {e}")))?;
    let mut notes = Vec::new();
    let with_uv = models.iter().filter(|m| !m.mesh.indices.is_empty()).map(|m| !m.mesh.texcoords.is_empty());
    let with_uv: Vec<bool> = with_uv.collect();
    if with_uv.is_empty() {
        return Err(obj("it has no faces".into()));
    }
    let uv = with_uv.iter().all(|&u| u);
    if !uv && with_uv.iter().any(|&u| u) {
        return Err(obj("some of its objects have texture coordinates and some do not".into()));
    }
    // Vertices: one per texture point (a sheet point), or per position without texture coordinates.
    let mut key_of: HashMap<[u32; 3], usize> = HashMap::new();
    let (mut sheet, mut coords): (Vec<DVec2>, Vec<DVec3>) = (Vec::new(), Vec::new());
    let mut triangles = Vec::new();
    let (mut degenerate, mut repeated) = (0usize, 0usize);
    let mut seen: HashMap<[usize; 3], ()> = HashMap::new();
    for model in &models {
        let m = &model.mesh;
        let position = |i: usize| {
            DVec3::new(m.positions[3 * i].into(), m.positions[3 * i + 1].into(), m.positions[3 * i + 2].into())
        };
        let texcoord = |i: usize| DVec2::new(m.texcoords[2 * i].into(), m.texcoords[2 * i + 1].into());
        for tri in m.indices.chunks_exact(3) {
            let number = triangles.len() + degenerate + repeated + 1;
            let mut vertices = [0usize; 3];
            let mut corners = [DVec3::ZERO; 3];
            for (k, &i) in tri.iter().enumerate() {
                let i = i as usize;
                corners[k] = position(i);
                let key = if uv {
                    let t = texcoord(i);
                    [t.x as f32, t.y as f32, 0.0].map(f32::to_bits)
                } else {
                    corners[k].as_vec3().to_array().map(f32::to_bits)
                };
                vertices[k] = *key_of.entry(key).or_insert_with(|| {
                    sheet.push(if uv { texcoord(i) } else { DVec2::ZERO });
                    coords.push(corners[k]);
                    sheet.len() - 1
                });
            }
            if vertices[0] == vertices[1] || vertices[1] == vertices[2] || vertices[0] == vertices[2] {
                degenerate += 1;
                continue;
            }
            let mut sorted = vertices;
            sorted.sort_unstable();
            if seen.insert(sorted, ()).is_some() {
                repeated += 1;
                continue;
            }
            triangles.push(Triangle { vertices, corners, number });
        }
    }
    if !coords.iter().all(|p| p.is_finite()) || !sheet.iter().all(|p| p.is_finite()) {
        return Err(obj("a coordinate is not a finite number".into()));
    }
    if degenerate > 0 {
        notes.push(format!("{degenerate} triangle(s) with a repeated corner were left out"));
    }
    if repeated > 0 {
        notes.push(format!("{repeated} triangle(s) repeating another's corners (a back side) were left out"));
    }
    if triangles.is_empty() {
        return Err(obj("it has no faces with area".into()));
    }
    // Every edge, with the triangles beside it (each with the corner the edge starts at in its winding).
    let mut beside: HashMap<(usize, usize), Vec<(usize, usize)>> = HashMap::new();
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri.vertices[k], tri.vertices[(k + 1) % 3]);
            beside.entry((a.min(b), a.max(b))).or_default().push((t, k));
        }
    }
    let mut edges: Vec<_> = beside.into_iter().collect();
    edges.sort_unstable_by_key(|(ends, _)| *ends);
    if let Some((_, sides)) = edges.iter().find(|(_, sides)| sides.len() > 2) {
        let numbers: Vec<String> = sides.iter().map(|(t, _)| triangles[*t].number.to_string()).collect();
        return Err(obj(format!("it is not one sheet of paper: triangles {} share one edge", numbers.join(", "))));
    }
    let (lo3, hi3) = bounds3(coords.iter().copied());
    let size3 = (hi3 - lo3).max_element();
    if uv {
        orient(&mut sheet, &triangles, &mut notes)?;
    } else {
        notes.push("the file has no texture coordinates: the sheet is unfolded from its 3D positions".into());
        let faces: Vec<Vec<usize>> = triangles.iter().map(|t| t.vertices.to_vec()).collect();
        let placed = unfold(&coords, &faces).map_err(|e| obj(format!("its mesh does not unfold into a sheet: {e}")))?;
        sheet = placed.into_iter().map(|p| p.unwrap_or(DVec2::ZERO)).collect();
    }
    let (lo, hi) = bounds(sheet.iter().copied());
    let size = (hi - lo).max_element();
    // Not `size <= 0.0`: a NaN size (a NaN coordinate) has no area either.
    if size.is_nan() || size <= 0.0 {
        return Err(ImportError::NoArea);
    }
    let sheet: Vec<DVec2> = sheet.iter().map(|&p| (p - lo) / size).collect();
    let normals: Vec<DVec3> = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.corners;
            let n = (b - a).cross(c - a);
            if n.length() <= FACE_AREA_EPS * size3 * size3 {
                Err(obj(format!("triangle {} has no area in 3D", t.number)))
            } else {
                Ok(n.normalize())
            }
        })
        .collect::<Result<_, _>>()?;
    let (mut lines, mut creases, mut unknown) = (Vec::new(), Vec::new(), 0usize);
    for ((a, b), sides) in edges {
        let line = |assignment, t: usize| RawLine {
            a: sheet[a],
            b: sheet[b],
            assignment,
            angle_deg: None,
            at: Origin::Triangle(triangles[t].number),
        };
        match sides[..] {
            [(t, _)] => lines.push(line(Assignment::Border, t)),
            [(s, _), (t, k)] => {
                let angle = fold_angle(&triangles[s], normals[s], &triangles[t], k, normals[t], size3);
                let Some(angle) = angle.filter(|a| a.abs() >= MESH_FLAT_ANGLE_RAD) else {
                    if angle.is_none() {
                        unknown += 1;
                        lines.push(line(Assignment::Unassigned, t));
                        creases.push(MeshCrease {
                            from: sheet[a],
                            to: sheet[b],
                            assignment: Assignment::Unassigned,
                            angle_deg: 180.0,
                        });
                    }
                    continue;
                };
                let assignment = if angle > 0.0 { Assignment::Valley } else { Assignment::Mountain };
                lines.push(line(assignment, t));
                creases.push(MeshCrease { from: sheet[a], to: sheet[b], assignment, angle_deg: angle.to_degrees() });
            }
            _ => {}
        }
    }
    if unknown > 0 {
        notes.push(format!(
            "{unknown} crease(s) folded flat with nothing to tell mountain from valley came in unassigned"
        ));
    }
    let imported = finish(Parsed { lines, notes, hull_when_open: false }, YAxis::Up)?;
    Ok(ObjImport { imported, creases })
}

/// The texture coordinates as a sheet seen from its front: every triangle counter-clockwise (mirrored when all
/// run the other way round); triangles running both ways mean the texture folds over itself.
fn orient(sheet: &mut [DVec2], triangles: &[Triangle], notes: &mut Vec<String>) -> Result<(), ImportError> {
    let (lo, hi) = bounds(sheet.iter().copied());
    let size = (hi - lo).max_element();
    let area = |t: &Triangle| signed_area(&t.vertices.map(|v| sheet[v]));
    let mut first_way: [Option<usize>; 2] = [None, None];
    for t in triangles {
        let a = area(t);
        if a.is_nan() || a.abs() <= FACE_AREA_EPS * size * size {
            return Err(ImportError::Obj(format!("triangle {} has no area in its texture coordinates", t.number)));
        }
        first_way[usize::from(a < 0.0)].get_or_insert(t.number);
    }
    match first_way {
        [Some(p), Some(n)] => Err(ImportError::Obj(format!(
            "its texture coordinates are not one flat sheet: triangles {p} and {n} run opposite ways round"
        ))),
        [None, Some(_)] => {
            for p in sheet.iter_mut() {
                p.y = -p.y;
            }
            notes.push("the texture coordinates run clockwise: the sheet is mirrored so its front is up".into());
            Ok(())
        }
        _ => Ok(()),
    }
}

/// The angle (radians, FOLD's sign) triangle `b` is folded by from `a` about their shared edge, which `b`'s
/// winding starts at its corner `k`; `None` for a flat fold whose direction nothing tells.
fn fold_angle(a: &Triangle, na: DVec3, b: &Triangle, k: usize, nb: DVec3, size: f64) -> Option<f64> {
    let along = (b.corners[(k + 1) % 3] - b.corners[k]).normalize_or_zero();
    let sin = na.cross(nb).dot(along);
    let cos = na.dot(nb);
    let angle = sin.atan2(cos);
    if sin.abs() > MESH_FLAT_ANGLE_RAD.sin() || cos > 0.0 {
        return Some(angle);
    }
    // Folded flat: the side of a's plane that b lies on (lifted by a thickness) tells.
    let far = b.corners[(k + 2) % 3];
    let height = (far - a.corners[0]).dot(na);
    if height.abs() <= MESH_FOLD_SIDE_EPS * size { None } else { Some(std::f64::consts::PI.copysign(height)) }
}
