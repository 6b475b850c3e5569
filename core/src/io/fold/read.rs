//! Reading a crease pattern out of any FOLD object: choosing the frame, parsing its arrays, unfolding folded forms.

use glam::{DVec2, DVec3};
use serde_json::{Map, Value};

use crate::geometry::tolerance::{FLAT_ANGLE_EPS_DEG, FLAT_Z_EPS, FOLDED_FLAT_EPS_DEG};
use crate::geometry::{UnfoldError, bounds3, fold_angles, unfold};
use crate::io::crease_pattern::{CreaseLine, CreasePattern, CreasePatternError};
use crate::limits::{self, MAX_CREASE_LINES, MAX_FACES, MAX_FOLD_FRAMES, MAX_FOLD_VERTICES};
use crate::mesh::Assignment;

impl CreasePattern {
    /// The crease pattern of any FOLD object (spec 1.0 to 1.2).
    ///
    /// The drawn frame is the key frame when it is a crease pattern (2D `vertices_coords`, or 3D ones with z = 0
    /// everywhere, and not classed `foldedForm` only), else the first of `file_frames` that is one (inherited
    /// keys resolved through `frame_parent`). A folded form (3D, or classed `foldedForm`) with `faces_vertices`
    /// is unfolded face by face into its sheet, rotated so its longest border edge is axis-aligned. A missing
    /// `edges_assignment` makes every edge `U`, or `M`/`V` where `edges_foldAngle` gives a sign.
    pub fn from_fold_json(value: &serde_json::Value) -> Result<Self, CreasePatternError> {
        read(value)
    }

    /// The crease pattern of one frame of a FOLD object: 0 is the key frame, n is `file_frames[n - 1]`. A
    /// crease-pattern frame is drawn as it stands; a folded frame is unfolded through its `faces_vertices`.
    pub fn from_fold_frame(value: &serde_json::Value, frame: usize) -> Result<Self, CreasePatternError> {
        let frames = Frames::new(value.as_object().ok_or(CreasePatternError::NotAnObject)?)?;
        if frame >= frames.maps.len() {
            return Err(CreasePatternError::NoFrame { frame, count: frames.maps.len() });
        }
        if frames.maps[frame].is_none() {
            return Err(bad("file_frames", frame - 1, "is not a FOLD object"));
        }
        let data = parse_frame(&frames, frame)?;
        if !frames.is_folded_form(frame) && is_flat(&data.coords) {
            return build(&data, &flat_positions(&data.coords));
        }
        unfold_frame(&frames, frame, &data)
    }
}

/// The arrays of one frame that a crease pattern needs.
struct FrameData {
    coords: Vec<DVec3>,
    edges: Vec<[usize; 2]>,
    /// One per edge, `None` where the file gives no assignment.
    assignments: Vec<Option<Assignment>>,
    /// One per edge, in degrees, `None` where the file gives no angle.
    angles: Vec<Option<f64>>,
}

/// The key frame and `file_frames` of a FOLD object, frame 0 being the key frame.
struct Frames<'a> {
    maps: Vec<Option<&'a Map<String, Value>>>,
}

impl<'a> Frames<'a> {
    fn new(key: &'a Map<String, Value>) -> Result<Self, CreasePatternError> {
        let mut maps = vec![Some(key)];
        if let Some(list) = key.get("file_frames").and_then(Value::as_array) {
            // Following `frame_parent` is linear in the frames: their count is held so reading stays fast.
            limits::check("FOLD frames", list.len(), MAX_FOLD_FRAMES)?;
            maps.extend(list.iter().map(Value::as_object));
        }
        Ok(Self { maps })
    }

    /// A frame's value for `key`, following `frame_parent` while `frame_inherit` is true (FOLD 1.1 section 4).
    fn get(&self, frame: usize, key: &str) -> Option<&'a Value> {
        let mut f = frame;
        for _ in 0..self.maps.len() {
            let map = (*self.maps.get(f)?)?;
            if let Some(v) = map.get(key) {
                return Some(v);
            }
            if f == 0 || map.get("frame_inherit") != Some(&Value::Bool(true)) {
                return None;
            }
            f = map.get("frame_parent").and_then(index_of)?;
        }
        None
    }

    fn has_class(&self, frame: usize, class: &str) -> bool {
        self.get(frame, "frame_classes")
            .and_then(Value::as_array)
            .is_some_and(|c| c.iter().any(|v| v.as_str() == Some(class)))
    }

    /// Classed a folded form and not also a crease pattern.
    fn is_folded_form(&self, frame: usize) -> bool {
        self.has_class(frame, "foldedForm") && !self.has_class(frame, "creasePattern")
    }
}

/// See [`CreasePattern::from_fold_json`].
fn read(value: &Value) -> Result<CreasePattern, CreasePatternError> {
    let frames = Frames::new(value.as_object().ok_or(CreasePatternError::NotAnObject)?)?;
    let key = parse_frame(&frames, 0)?;
    if !frames.is_folded_form(0) && is_flat(&key.coords) {
        return build(&key, &flat_positions(&key.coords));
    }
    for f in 1..frames.maps.len() {
        if frames.has_class(f, "creasePattern") {
            let data = parse_frame(&frames, f)?;
            if is_flat(&data.coords) {
                return build(&data, &flat_positions(&data.coords));
            }
        }
    }
    unfold_frame(&frames, 0, &key)
}

/// A folded frame unfolded face by face into its sheet.
fn unfold_frame(frames: &Frames, frame: usize, key: &FrameData) -> Result<CreasePattern, CreasePatternError> {
    let what = if is_flat(&key.coords) { "flat-folded form" } else { "3D folded form" };
    let faces = match frames.get(frame, "faces_vertices") {
        Some(v) => parse_faces(v, key.coords.len())?,
        None => return Err(CreasePatternError::FoldedWithoutFaces { what }),
    };
    if faces.is_empty() {
        return Err(CreasePatternError::FoldedWithoutFaces { what });
    }
    let placed = unfold(&key.coords, &faces)?;
    let mut positions = Vec::with_capacity(placed.len());
    for (v, p) in placed.into_iter().enumerate() {
        match p {
            Some(p) => positions.push(p),
            None if key.edges.iter().any(|e| e.contains(&v)) => {
                return Err(UnfoldError::VertexOnNoFace { vertex: v }.into());
            }
            None => positions.push(DVec2::ZERO),
        }
    }
    align_to_axes(&mut positions, key);
    // A 3D form with creases folded (not a flat sheet lying in some plane, as Origami Simulator writes its
    // patterns): each crease the file gives no angle for plans the angle (and so the direction) it is folded to.
    let mut measured = fold_angles(&key.coords, &faces, &positions, &key.edges);
    // Where the file's own M/V mostly say the opposite of the angles measured, its faces wind the other way round
    // its front (FOLD's box example does): the sheet is turned over (mirrored) so that its M/V stand.
    let (agree, disagree) = key.assignments.iter().zip(&measured).fold((0, 0), |(yes, no), (a, m)| {
        let sign = match a {
            Some(Assignment::Valley) => 1.0,
            Some(Assignment::Mountain) => -1.0,
            _ => return (yes, no),
        };
        match m {
            Some(m) if m.abs() > FLAT_ANGLE_EPS_DEG && m.abs() < 180.0 - FOLDED_FLAT_EPS_DEG => {
                if m * sign > 0.0 {
                    (yes + 1, no)
                } else {
                    (yes, no + 1)
                }
            }
            _ => (yes, no),
        }
    });
    if disagree > agree {
        positions.iter_mut().for_each(|p| p.x = -p.x);
        measured.iter_mut().flatten().for_each(|m| *m = -*m);
    }
    let creased = |i: usize| {
        matches!(key.assignments[i], None | Some(Assignment::Mountain | Assignment::Valley | Assignment::Unassigned))
    };
    let folded_somewhere =
        measured.iter().enumerate().any(|(i, a)| creased(i) && a.is_some_and(|a| a.abs() > FLAT_ANGLE_EPS_DEG));
    if is_flat(&key.coords) || !folded_somewhere {
        return build(key, &positions);
    }
    let mut folded = FrameData {
        coords: key.coords.clone(),
        edges: key.edges.clone(),
        assignments: key.assignments.clone(),
        angles: key.angles.clone(),
    };
    for (i, angle) in measured.into_iter().enumerate() {
        match angle {
            // The file's own angle stands; folded flat, the file's assignment says which way.
            _ if !creased(i) || key.angles[i].is_some() => {}
            Some(angle) if angle.abs() >= 180.0 - FOLDED_FLAT_EPS_DEG => {}
            Some(angle) => {
                folded.angles[i] = Some(angle);
                if angle.abs() > FLAT_ANGLE_EPS_DEG {
                    folded.assignments[i] = Some(if angle > 0.0 { Assignment::Valley } else { Assignment::Mountain });
                }
            }
            None => {}
        }
    }
    Ok(CreasePattern { folded: true, ..build(&folded, &positions)? })
}

fn parse_frame(frames: &Frames, f: usize) -> Result<FrameData, CreasePatternError> {
    let required = |key: &'static str| frames.get(f, key).ok_or(CreasePatternError::Missing { key });
    let coords = parse_coords(required("vertices_coords")?)?;
    let faces = frames.get(f, "faces_vertices").map(|v| parse_faces(v, coords.len())).transpose()?;
    let (edges, from_faces) = match (frames.get(f, "edges_vertices"), &faces) {
        (Some(v), _) => (parse_edges(v, coords.len())?, false),
        (None, Some(faces)) => (edges_of_faces(faces), true),
        (None, None) => return Err(CreasePatternError::Missing { key: "edges_vertices" }),
    };
    if edges.is_empty() {
        return Err(CreasePatternError::NoEdges);
    }
    let n = edges.len();
    if from_faces {
        // Edges found from the faces: a side of one face is the border, the rest say nothing of their fold.
        let faces = faces.as_deref().unwrap_or_default();
        let assignments = edges.iter().map(|e| (sides_on(faces, *e) == 1).then_some(Assignment::Border)).collect();
        return Ok(FrameData { coords, edges, assignments, angles: vec![None; n] });
    }
    let assignments = match frames.get(f, "edges_assignment") {
        Some(v) => per_edge(v, "edges_assignment", n, parse_assignment)?,
        None => vec![None; n],
    };
    let angles = match frames.get(f, "edges_foldAngle") {
        Some(v) => per_edge(v, "edges_foldAngle", n, parse_angle)?,
        None => vec![None; n],
    };
    Ok(FrameData { coords, edges, assignments, angles })
}

/// The sides of the faces, each once (a FOLD file may give faces and no edges).
fn edges_of_faces(faces: &[Vec<usize>]) -> Vec<[usize; 2]> {
    let mut seen = std::collections::BTreeSet::new();
    let mut edges = Vec::new();
    for face in faces {
        for (k, &a) in face.iter().enumerate() {
            let b = face[(k + 1) % face.len()];
            if a != b && seen.insert((a.min(b), a.max(b))) {
                edges.push([a, b]);
            }
        }
    }
    edges
}

/// How many faces have `edge` as a side.
fn sides_on(faces: &[Vec<usize>], [a, b]: [usize; 2]) -> usize {
    let side = |f: &Vec<usize>| {
        (0..f.len()).any(|k| {
            let (p, q) = (f[k], f[(k + 1) % f.len()]);
            (p, q) == (a, b) || (p, q) == (b, a)
        })
    };
    faces.iter().filter(|f| side(f)).count()
}

fn list<'v>(value: &'v Value, key: &'static str) -> Result<&'v Vec<Value>, CreasePatternError> {
    value.as_array().ok_or(CreasePatternError::NotAList { key })
}

fn bad(key: &'static str, index: usize, what: impl Into<String>) -> CreasePatternError {
    CreasePatternError::BadEntry { key, index, what: what.into() }
}

/// A JSON number that is a whole, non-negative index (FOLD writers sometimes write `3.0`).
fn index_of(v: &Value) -> Option<usize> {
    v.as_u64()
        .or_else(|| v.as_f64().filter(|x| x.fract() == 0.0 && *x >= 0.0 && *x < u32::MAX as f64).map(|x| x as u64))
        .and_then(|i| usize::try_from(i).ok())
}

fn parse_coords(value: &Value) -> Result<Vec<DVec3>, CreasePatternError> {
    const KEY: &str = "vertices_coords";
    limits::check("FOLD vertices", list(value, KEY)?.len(), MAX_FOLD_VERTICES)?;
    let point = |v: &Value| -> Option<DVec3> {
        let nums: Vec<f64> = v.as_array()?.iter().map(Value::as_f64).collect::<Option<_>>()?;
        let p = match nums[..] {
            [x, y] => DVec3::new(x, y, 0.0),
            [x, y, z] => DVec3::new(x, y, z),
            _ => return None,
        };
        p.is_finite().then_some(p)
    };
    list(value, KEY)?
        .iter()
        .enumerate()
        .map(|(i, v)| point(v).ok_or_else(|| bad(KEY, i, "is not a list of 2 or 3 finite numbers")))
        .collect()
}

/// A list of vertex indices, each below `vertex_count`.
fn parse_indices(
    v: &Value,
    key: &'static str,
    i: usize,
    vertex_count: usize,
) -> Result<Vec<usize>, CreasePatternError> {
    let items = v.as_array().ok_or_else(|| bad(key, i, "is not a list of vertex indices"))?;
    items
        .iter()
        .map(|x| {
            let k = index_of(x).ok_or_else(|| bad(key, i, format!("has {x}, not a vertex index")))?;
            if k < vertex_count {
                Ok(k)
            } else {
                Err(bad(key, i, format!("names vertex {k}, but there are {vertex_count} vertices")))
            }
        })
        .collect()
}

fn parse_edges(value: &Value, vertex_count: usize) -> Result<Vec<[usize; 2]>, CreasePatternError> {
    const KEY: &str = "edges_vertices";
    limits::check("FOLD edges", list(value, KEY)?.len(), MAX_CREASE_LINES)?;
    list(value, KEY)?
        .iter()
        .enumerate()
        .map(|(i, v)| match parse_indices(v, KEY, i, vertex_count)?[..] {
            [a, b] => Ok([a, b]),
            _ => Err(bad(KEY, i, "is not a pair of vertex indices")),
        })
        .collect()
}

fn parse_faces(value: &Value, vertex_count: usize) -> Result<Vec<Vec<usize>>, CreasePatternError> {
    const KEY: &str = "faces_vertices";
    limits::check("FOLD faces", list(value, KEY)?.len(), MAX_FACES)?;
    list(value, KEY)?
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let face = parse_indices(v, KEY, i, vertex_count)?;
            if face.len() < 3 {
                return Err(bad(KEY, i, "has fewer than 3 vertices"));
            }
            Ok(face)
        })
        .collect()
}

/// A per-edge array: as long as `edges_vertices`, each entry parsed by `parse` (`null` is "not given").
fn per_edge<T>(
    value: &Value,
    key: &'static str,
    edges: usize,
    parse: fn(&Value) -> Result<Option<T>, String>,
) -> Result<Vec<Option<T>>, CreasePatternError> {
    let items = list(value, key)?;
    if items.len() != edges {
        return Err(CreasePatternError::LengthMismatch { key, len: items.len(), edges });
    }
    items.iter().enumerate().map(|(i, v)| parse(v).map_err(|what| bad(key, i, what))).collect()
}

fn parse_assignment(v: &Value) -> Result<Option<Assignment>, String> {
    if v.is_null() {
        return Ok(None);
    }
    let letter = v.as_str().and_then(|s| {
        let mut chars = s.chars();
        chars.next().filter(|_| chars.next().is_none())
    });
    letter.and_then(Assignment::from_letter).map(Some).ok_or_else(|| format!("is {v}, not one of B M V F U C J"))
}

fn parse_angle(v: &Value) -> Result<Option<f64>, String> {
    if v.is_null() {
        return Ok(None);
    }
    v.as_f64().filter(|a| a.is_finite()).map(Some).ok_or_else(|| format!("is {v}, not a number of degrees"))
}

/// Whether every vertex lies in z = 0 (within [`FLAT_Z_EPS`] of the model's extent).
fn is_flat(coords: &[DVec3]) -> bool {
    let (lo, hi) = bounds3(coords.iter().copied());
    let size = (hi - lo).max_element().max(f64::MIN_POSITIVE);
    coords.iter().all(|p| p.z.abs() <= FLAT_Z_EPS * size)
}

fn flat_positions(coords: &[DVec3]) -> Vec<DVec2> {
    coords.iter().map(|p| p.truncate()).collect()
}

/// The assignment of edge `i`: the file's, else the sign of its fold angle, else unassigned.
fn assignment_of(data: &FrameData, i: usize) -> Assignment {
    data.assignments[i].unwrap_or(match data.angles[i] {
        Some(a) if a > 0.0 => Assignment::Valley,
        Some(a) if a < 0.0 => Assignment::Mountain,
        _ => Assignment::Unassigned,
    })
}

fn build(data: &FrameData, positions: &[DVec2]) -> Result<CreasePattern, CreasePatternError> {
    let lines = data
        .edges
        .iter()
        .enumerate()
        .map(|(i, &[a, b])| CreaseLine {
            a: positions[a],
            b: positions[b],
            assignment: assignment_of(data, i),
            fold_angle_deg: data.angles[i],
        })
        .collect();
    let cp = CreasePattern { lines, folded: false };
    match cp.bounds() {
        Some(b) if b.size() > 0.0 => Ok(cp),
        _ => Err(CreasePatternError::NoExtent),
    }
}

/// Turns an unfolded sheet (whose placement is arbitrary) by the least angle that makes its longest border edge
/// (or longest edge, without borders) horizontal or vertical, and moves its lower-left corner to the origin.
fn align_to_axes(positions: &mut [DVec2], data: &FrameData) {
    let length = |i: usize| {
        let [a, b] = data.edges[i];
        positions[a].distance(positions[b])
    };
    let is_border = |i: usize| assignment_of(data, i) == Assignment::Border;
    let has_border = (0..data.edges.len()).any(is_border);
    let longest =
        (0..data.edges.len()).filter(|&i| is_border(i) || !has_border).max_by(|&i, &j| length(i).total_cmp(&length(j)));
    if let Some(i) = longest {
        let [a, b] = data.edges[i];
        let d = positions[b] - positions[a];
        let quarter = std::f64::consts::FRAC_PI_2;
        let angle = d.y.atan2(d.x);
        let turn = DVec2::from_angle(-(angle - (angle / quarter).round() * quarter));
        positions.iter_mut().for_each(|p| *p = turn.rotate(*p));
    }
    let min = data.edges.iter().flatten().fold(DVec2::MAX, |m, &v| m.min(positions[v]));
    positions.iter_mut().for_each(|p| *p -= min);
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn square(extra: Value) -> Value {
        let mut v = json!({
            "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
            "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
        });
        if let (Some(m), Some(e)) = (v.as_object_mut(), extra.as_object()) {
            m.extend(e.clone());
        }
        v
    }

    fn letters(cp: &CreasePattern) -> String {
        cp.lines.iter().map(|l| l.assignment.letter()).collect()
    }

    #[test]
    fn missing_assignment_is_unassigned() {
        let cp = read(&square(json!({}))).expect("draws");
        assert_eq!(letters(&cp), "UUUUU");
    }

    #[test]
    fn missing_assignment_takes_the_fold_angle_sign() {
        let cp = read(&square(json!({ "edges_foldAngle": [0, 0, null, 0, -90] }))).expect("draws");
        assert_eq!(letters(&cp), "UUUUM");
        assert_eq!(cp.lines[4].fold_angle_deg, Some(-90.0));
    }

    #[test]
    fn three_coordinates_with_zero_z_are_a_crease_pattern() {
        let mut v = square(json!({ "edges_assignment": ["B", "B", "B", "B", "V"] }));
        v["vertices_coords"] = json!([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]);
        let cp = read(&v).expect("draws");
        assert_eq!(cp.lines[4].b, DVec2::ONE);
    }

    #[test]
    fn three_d_form_without_faces_is_refused() {
        let mut v = square(json!({}));
        v["vertices_coords"] = json!([[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]]);
        let err = read(&v).expect_err("refused");
        assert_eq!(err, CreasePatternError::FoldedWithoutFaces { what: "3D folded form" });
        assert!(err.to_string().contains("faces_vertices"));
    }

    #[test]
    fn bad_vertex_index_names_the_edge() {
        let mut v = square(json!({}));
        v["edges_vertices"][2] = json!([2, 9]);
        let err = read(&v).expect_err("refused").to_string();
        assert_eq!(err, "`edges_vertices[2]` names vertex 9, but there are 4 vertices");
    }

    #[test]
    fn short_assignment_list_is_refused() {
        let err = read(&square(json!({ "edges_assignment": ["B"] }))).expect_err("refused");
        assert_eq!(err, CreasePatternError::LengthMismatch { key: "edges_assignment", len: 1, edges: 5 });
    }

    #[test]
    fn unknown_letter_is_refused() {
        let v = square(json!({ "edges_assignment": ["B", "B", "B", "B", "Q"] }));
        let err = read(&v).expect_err("refused").to_string();
        assert_eq!(err, r#"`edges_assignment[4]` is "Q", not one of B M V F U C J"#);
    }

    #[test]
    fn non_object_and_missing_keys_are_refused() {
        assert_eq!(read(&json!([1, 2])), Err(CreasePatternError::NotAnObject));
        assert_eq!(read(&json!({ "vertices_coords": [] })), Err(CreasePatternError::Missing { key: "edges_vertices" }));
        let mut v = square(json!({}));
        v["vertices_coords"][1] = json!([1, "x"]);
        assert!(read(&v).is_err());
    }

    #[test]
    fn folded_key_frame_falls_back_to_a_crease_pattern_frame() {
        let v = json!({
            "frame_classes": ["foldedForm"],
            "vertices_coords": [[0, 0, 0], [1, 0, 0], [1, 1, 1], [0, 1, 0]],
            "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
            "file_frames": [{
                "frame_classes": ["creasePattern"], "frame_parent": 0, "frame_inherit": true,
                "vertices_coords": [[0, 0], [2, 0], [2, 2], [0, 2]],
            }],
        });
        let cp = read(&v).expect("draws");
        assert_eq!(cp.bounds().map(|b| b.max), Some(DVec2::splat(2.0)));
    }

    #[test]
    fn folded_form_unfolds_with_faces() {
        // The unit square folded at 90 degrees along x = 0.5, the right half standing up, tilted in the world.
        let v = json!({
            "frame_classes": ["foldedForm"],
            "vertices_coords": [[0, 0, 0], [0.5, 0, 0], [0.5, 1, 0], [0, 1, 0], [0.5, 0, 0.5], [0.5, 1, 0.5]],
            "edges_vertices": [[0, 1], [1, 4], [4, 5], [5, 2], [2, 3], [3, 0], [1, 2]],
            "edges_assignment": ["B", "B", "B", "B", "B", "B", "V"],
            "faces_vertices": [[0, 1, 2, 3], [1, 4, 5, 2]],
        });
        let cp = read(&v).expect("draws");
        let b = cp.bounds().expect("bounds");
        assert!(b.min.length() < 1e-12 && b.max.distance(DVec2::ONE) < 1e-12, "{b:?}");
        let valley = cp.lines[6];
        assert!((valley.a.x - 0.5).abs() < 1e-12 && (valley.b.x - 0.5).abs() < 1e-12);
        // The right half stands on the left one's front: a valley of 90 degrees, as the form has it.
        assert!(cp.folded);
        assert_eq!(valley.assignment, Assignment::Valley);
        assert!((valley.fold_angle_deg.expect("measured") - 90.0).abs() < 1e-9, "{valley:?}");
        // Standing behind it, a crease the file does not assign is a mountain of 90 degrees.
        let mut behind = v.clone();
        behind["vertices_coords"] =
            json!([[0, 0, 0], [0.5, 0, 0], [0.5, 1, 0], [0, 1, 0], [0.5, 0, -0.5], [0.5, 1, -0.5]]);
        behind["edges_assignment"][6] = json!("U");
        let mountain = read(&behind).expect("draws").lines[6];
        assert_eq!(mountain.assignment, Assignment::Mountain);
        assert!((mountain.fold_angle_deg.expect("measured") + 90.0).abs() < 1e-9, "{mountain:?}");
        // Assigned V there, the file's faces wind round its back: the sheet is turned over so the valley stands.
        behind["edges_assignment"][6] = json!("V");
        let turned = read(&behind).expect("draws");
        assert_eq!(turned.lines[6].assignment, Assignment::Valley);
        assert!((turned.lines[6].fold_angle_deg.expect("measured") - 90.0).abs() < 1e-9);
        assert!(turned.bounds().expect("bounds").min.x < -0.5, "mirrored in x");
    }

    #[test]
    fn edges_come_from_the_faces_when_the_file_has_none() {
        let v =
            json!({ "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]], "faces_vertices": [[0, 1, 2], [0, 2, 3]] });
        let cp = read(&v).expect("draws");
        assert_eq!(letters(&cp), "BBUBB");
    }

    #[test]
    fn a_face_naming_a_missing_vertex_is_refused() {
        let v = square(json!({ "faces_vertices": [[0, 1, 2], [0, 2, 7]] }));
        let err = read(&v).expect_err("refused").to_string();
        assert_eq!(err, "`faces_vertices[1]` names vertex 7, but there are 4 vertices");
    }

    #[test]
    fn a_chosen_frame_is_read_and_a_missing_one_refused() {
        let v = json!({
            "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
            "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
            "edges_assignment": ["B", "B", "B", "B", "V"],
            "faces_vertices": [[0, 1, 2], [0, 2, 3]],
            "file_frames": [
                { "frame_classes": ["creasePattern"], "frame_parent": 0, "frame_inherit": true,
                  "vertices_coords": [[0, 0], [3, 0], [3, 3], [0, 3]] },
                { "frame_classes": ["foldedForm"], "frame_parent": 0, "frame_inherit": true,
                  "vertices_coords": [[0, 0], [1, 0], [1, 1], [1, 0]] },
                7,
            ],
        });
        let size = |frame| CreasePattern::from_fold_frame(&v, frame).map(|cp| cp.bounds().map(|b| b.size()));
        assert_eq!(size(0), Ok(Some(1.0)));
        assert_eq!(size(1), Ok(Some(3.0)));
        let unfolded = size(2).expect("unfolds").expect("bounds");
        assert!((unfolded - 1.0).abs() < 1e-12, "the folded frame unfolds to the unit square: {unfolded}");
        assert_eq!(
            size(3),
            Err(CreasePatternError::BadEntry { key: "file_frames", index: 2, what: "is not a FOLD object".into() })
        );
        assert_eq!(size(4), Err(CreasePatternError::NoFrame { frame: 4, count: 4 }));
        assert_eq!(
            size(4).expect_err("refused").to_string(),
            "it has no frame 4: its frames are 0 (the key frame) to 3 (`file_frames`)"
        );
    }

    #[test]
    fn coincident_vertices_have_no_extent() {
        let v = json!({ "vertices_coords": [[1, 1], [1, 1]], "edges_vertices": [[0, 1]] });
        assert_eq!(read(&v), Err(CreasePatternError::NoExtent));
    }
}

#[cfg(test)]
mod never_panics {
    use super::*;
    use proptest::prelude::*;
    use serde_json::json;

    fn number() -> impl Strategy<Value = Value> {
        prop_oneof![
            (-2.0f64..2.0).prop_map(|x| json!(x)),
            Just(json!(1e308)),
            Just(json!(-1e308)),
            Just(json!("x")),
            Just(Value::Null),
        ]
    }

    fn fold_object() -> impl Strategy<Value = Value> {
        let point = prop::collection::vec(number(), 1..4);
        let index = prop_oneof![(0u64..8).prop_map(|i| json!(i)), Just(json!(-1)), Just(json!(2.5))];
        let edge = prop::collection::vec(index.clone(), 1..4);
        let letter = prop::sample::select(vec!["B", "M", "V", "F", "U", "C", "J", "X", ""]).prop_map(|s| json!(s));
        (
            prop::collection::vec(point, 0..8),
            prop::collection::vec(edge, 0..10),
            prop::option::of(prop::collection::vec(letter, 0..10)),
            prop::option::of(prop::collection::vec(prop::collection::vec(index, 0..5), 0..6)),
            prop::sample::select(vec!["creasePattern", "foldedForm"]),
        )
            .prop_map(|(coords, edges, letters, faces, class)| {
                let mut v = json!({ "vertices_coords": coords, "edges_vertices": edges, "frame_classes": [class] });
                if let Some(l) = letters {
                    v["edges_assignment"] = json!(l);
                }
                if let Some(f) = faces {
                    v["faces_vertices"] = json!(f);
                }
                v
            })
    }

    proptest! {
        // A fixed seed, as in core/tests/properties.rs, so a failure repeats; 256 cases by default.
        #![proptest_config(ProptestConfig {
            cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256),
            rng_seed: proptest::test_runner::RngSeed::Fixed(0x6b61_6d69),
            failure_persistence: None,
            ..ProptestConfig::default()
        })]
        #[test]
        fn any_fold_object_is_read_or_refused_without_panic(v in fold_object()) {
            if let Ok(cp) = read(&v) {
                prop_assert!(cp.bounds().is_some());
            }
        }
    }
}
