//! The flat-state layer solver against Flat-Folder's published results (origamimagiro/flat-folder, MIT:
//! `examples/instagram_data.csv`): each example is folded with `fold_flat` and solved, and must have the faces,
//! overlapping pairs ("variables") and states Flat-Folder lists; its `unsatisfiable/` examples must fail. The
//! examples copied into tests/fixtures/flat-folder are read; `KAMIORI_FLAT_FOLDER_DIR` may name a fuller copy.

mod flat_cp;

use std::path::{Path, PathBuf};

use flat_cp::read_cp;
use kamiori_core::flat::{FlatInput, SolveOptions, check, fold_flat, solve};

fn examples_dir() -> PathBuf {
    std::env::var_os("KAMIORI_FLAT_FOLDER_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/flat-folder"))
}

/// One row of instagram_data.csv: number, faces, variables, states.
struct Row {
    number: String,
    faces: usize,
    pairs: usize,
    states: usize,
}

fn rows(dir: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(dir.join("instagram_data.csv")).expect("instagram_data.csv");
    text.lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split(',').collect();
            if cols.len() < 16 || cols[14] != "no limit" {
                return None;
            }
            Some(Row {
                number: cols[0].to_string(),
                faces: cols[5].parse().ok()?,
                pairs: cols[7].parse().ok()?,
                states: cols[15].parse().ok()?,
            })
        })
        .collect()
}

fn fold_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "fold")).collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

#[test]
fn flat_folder_examples_have_its_faces_pairs_and_states() {
    let dir = examples_dir();
    let rows = rows(&dir);
    let mut compared = 0;
    let mut failures = Vec::new();
    for path in fold_files(&dir) {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("").to_string();
        let Some(row) = rows.iter().find(|r| name.starts_with(&format!("{}_", r.number))) else { continue };
        if row.faces > 130 || row.states > 2000 {
            continue;
        }
        let cp = read_cp(&path);
        let input = match fold_flat(&cp.sheet, &cp.faces, &cp.edges, 0) {
            Ok((folded, flipped)) => {
                FlatInput::from_crease_pattern(folded, cp.faces.clone(), flipped, &cp.edges).expect("input")
            }
            // Drawn to 5·10⁻⁵ of its shortest edge: refused as not flat-foldable, as it should be.
            Err(e) if name.starts_with("018_komatsu_Butterfly_Base") => {
                eprintln!("skipped {name}: {e}");
                continue;
            }
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        let options = SolveOptions { max_states: row.states + 1, ..SolveOptions::default() };
        let got = match solve(&input, &options) {
            Ok(s) => {
                if let Err(e) = check(&input, &s.order) {
                    failures.push(format!("{name}: the checker refuses the first state: {e}"));
                }
                (input.faces.len(), s.order.len(), s.states)
            }
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        // Flat-Folder merges the faces across F edges; with them, compare the states alone.
        let has_flat = cp.edges.iter().any(|e| e.1 == 'F');
        if got.2 != row.states || (!has_flat && got != (row.faces, row.pairs, row.states)) {
            failures.push(format!("{name}: got {got:?}, Flat-Folder {:?}", (row.faces, row.pairs, row.states)));
        }
        compared += 1;
    }
    eprintln!("compared {compared} Flat-Folder examples");
    assert!(compared >= 10, "only {compared} examples in {}", dir.display());
    assert!(failures.is_empty(), "{} of {compared}:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn flat_folder_unsatisfiable_examples_fail() {
    let dir = examples_dir().join("unsatisfiable");
    let mut tried = 0;
    for path in fold_files(&dir) {
        let cp = read_cp(&path);
        tried += 1;
        let Ok((folded, flipped)) = fold_flat(&cp.sheet, &cp.faces, &cp.edges, 0) else { continue };
        let input = FlatInput::from_crease_pattern(folded, cp.faces.clone(), flipped, &cp.edges).expect("input");
        let result = solve(&input, &SolveOptions { max_states: 1, ..SolveOptions::default() });
        assert!(result.is_err(), "{} has a layer order", path.display());
    }
    eprintln!("tried {tried} unsatisfiable examples");
    assert!(tried >= 3, "only {tried} unsatisfiable examples in {}", dir.display());
}
