//! Crease patterns from FOLD files for the flat-state tests and benches: read, orient, fold flat.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use glam::DVec2;
use kamiori_core::flat::{FlatInput, fold_flat};

/// The shared corpus beside this checkout (GPL-3.0 files are read there, never copied), else none.
pub fn corpus_file(name: &str) -> Option<PathBuf> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/corpus/fold").join(name);
    path.exists().then_some(path)
}

/// A crease pattern read from a FOLD file: sheet positions, faces (counter-clockwise), (ends, assignment) edges.
pub struct Cp {
    pub sheet: Vec<DVec2>,
    pub faces: Vec<Vec<usize>>,
    pub edges: Vec<([usize; 2], char)>,
}

pub fn read_cp(path: &Path) -> Cp {
    let text = std::fs::read_to_string(path).expect("readable");
    let json: serde_json::Value = serde_json::from_str(&text).expect("json");
    let sheet: Vec<DVec2> = json["vertices_coords"]
        .as_array()
        .expect("vertices_coords")
        .iter()
        .map(|p| DVec2::new(p[0].as_f64().expect("x"), p[1].as_f64().expect("y")))
        .collect();
    let mut faces: Vec<Vec<usize>> = json["faces_vertices"]
        .as_array()
        .expect("faces_vertices")
        .iter()
        .map(|f| f.as_array().expect("face").iter().map(|v| v.as_u64().expect("index") as usize).collect())
        .collect();
    for face in &mut faces {
        let area: f64 = (0..face.len())
            .map(|i| {
                let (p, q) = (sheet[face[i]], sheet[face[(i + 1) % face.len()]]);
                p.x * q.y - p.y * q.x
            })
            .sum();
        if area < 0.0 {
            face.reverse();
        }
    }
    let ends = json["edges_vertices"].as_array().expect("edges_vertices");
    let assignment = json["edges_assignment"].as_array().expect("edges_assignment");
    let edges = ends
        .iter()
        .zip(assignment)
        .map(|(e, a)| {
            let a = a.as_str().expect("letter").chars().next().expect("letter");
            ([e[0].as_u64().expect("index") as usize, e[1].as_u64().expect("index") as usize], a)
        })
        .collect();
    Cp { sheet, faces, edges }
}

pub fn flat_input(cp: &Cp) -> FlatInput {
    let (folded, flipped) = fold_flat(&cp.sheet, &cp.faces, &cp.edges, 0).expect("folds flat");
    FlatInput::from_crease_pattern(folded, cp.faces.clone(), flipped, &cp.edges).expect("flat input")
}
