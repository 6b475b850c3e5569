//! Input limits (core/src/limits.rs): what would make the program allocate or compute without bound is refused
//! with one line that names the limit, or clamped where that is what the user means (a fold past a full turn).
//! Each input is built in memory, at the smallest size that passes its limit.

use kamiori_core::limits::{
    MAX_ARRANGEMENT_PIECES, MAX_CREASE_LINES, MAX_FILE_BYTES, MAX_FOLD_FRAMES, MAX_FOLD_VERTICES, MAX_OUTLINE_POINTS,
    MAX_SCRIPT_OPS, MAX_SETTLE_STEPS,
};
use kamiori_core::{Document, Script, read_document};
use serde_json::{Value, json};

/// The one-line error opening `text` gives.
fn refusal(text: &str) -> String {
    let message = match read_document(text) {
        Ok(_) => panic!("opened, but should have been refused"),
        Err(e) => e.to_string(),
    };
    assert!(!message.contains('\n'), "not one line: {message}");
    message
}

fn script(paper: Value, ops: Vec<Value>) -> String {
    json!({ "format": "kamiori-script", "version": 1, "paper": paper, "steps": [ { "title": "S", "ops": ops } ] })
        .to_string()
}

fn half_fold(angle: f64) -> String {
    script(
        json!({ "shape": "square" }),
        vec![
            json!({ "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] }),
            json!({ "op": "fold", "at": [0.5, 0.9], "angle": angle }),
        ],
    )
}

#[test]
fn a_fold_past_a_full_turn_is_a_full_turn() {
    // These swept degree by degree (1e300 degrees never ended); now they are a full turn, whatever that gives.
    let full_turn =
        read_document(&half_fold(360.0)).map(|d| d.model().mesh.world_positions()).map_err(|e| e.to_string());
    for angle in [1e9, 1e300, f64::MAX] {
        let huge =
            read_document(&half_fold(angle)).map(|d| d.model().mesh.world_positions()).map_err(|e| e.to_string());
        assert_eq!(huge, full_turn, "{angle} degrees");
    }
    let back = read_document(&half_fold(-360.0)).map(|d| d.model().mesh.world_positions()).map_err(|e| e.to_string());
    let huge_back =
        read_document(&half_fold(-1e300)).map(|d| d.model().mesh.world_positions()).map_err(|e| e.to_string());
    assert_eq!(huge_back, back);
}

#[test]
fn a_huge_fold_that_unfolds_again_is_checked_as_a_full_turn() {
    let text = script(
        json!({ "shape": "square" }),
        vec![
            json!({ "op": "crease", "from": [0.0, 0.5], "to": [1.0, 0.5] }),
            json!({ "op": "fold", "at": [0.5, 0.9], "angle": 1e300, "unfold": true }),
        ],
    );
    let full = text.replace("1e300", "360.0");
    let outcome = |t: &str| read_document(t).map(|d| d.model().mesh.world_positions()).map_err(|e| e.to_string());
    assert_eq!(outcome(&text), outcome(&full));
}

#[test]
fn a_settle_of_too_many_steps_is_refused() {
    let text = script(json!({ "shape": "square" }), vec![json!({ "op": "settle", "steps": MAX_SETTLE_STEPS + 1 })]);
    let message = refusal(&text);
    assert!(message.contains(&format!("{} settle steps", MAX_SETTLE_STEPS + 1)), "{message}");
    assert!(message.contains(&format!("at most {MAX_SETTLE_STEPS}")), "{message}");
    assert!(message.starts_with("step 1 op 1 (settle)"), "{message}");
    let huge = script(json!({ "shape": "square" }), vec![json!({ "op": "settle", "steps": u64::MAX })]);
    assert!(refusal(&huge).contains("settle steps"));
}

/// A regular polygon of `n` corners.
fn polygon(n: usize) -> Value {
    let points: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    json!({ "shape": "polygon", "points": points })
}

#[test]
fn a_polygon_sheet_of_too_many_points_is_refused() {
    let message = refusal(&script(polygon(MAX_OUTLINE_POINTS + 1), vec![]));
    assert!(message.contains(&format!("{} polygon points", MAX_OUTLINE_POINTS + 1)), "{message}");
    assert!(message.contains(&format!("at most {MAX_OUTLINE_POINTS}")), "{message}");
}

#[test]
fn a_polygon_sheet_at_the_limit_opens() {
    let doc = read_document(&script(polygon(MAX_OUTLINE_POINTS), vec![])).expect("a sheet at the limit opens");
    assert!(doc.model().mesh.vertex_count() >= MAX_OUTLINE_POINTS);
}

#[test]
fn a_script_of_too_many_ops_is_refused_before_it_is_read() {
    let ops = vec![json!({ "op": "unpin_all" }); MAX_SCRIPT_OPS + 1];
    let message = refusal(&script(json!({ "shape": "square" }), ops));
    assert!(message.contains(&format!("{} script ops", MAX_SCRIPT_OPS + 1)), "{message}");
    let steps = vec![json!({ "ops": [] }); MAX_SCRIPT_OPS + 1];
    let value = json!({ "format": "kamiori-script", "version": 1, "steps": steps });
    let message = Script::from_value(&value).unwrap_err().to_string();
    assert!(message.contains(&format!("{} script steps", MAX_SCRIPT_OPS + 1)), "{message}");
}

#[test]
fn paper_creases_past_the_limit_are_refused() {
    let creases = vec![json!({ "from": [0.0, 0.5], "to": [1.0, 0.5], "assignment": "V" }); MAX_CREASE_LINES + 1];
    let message = refusal(&script(json!({ "shape": "square", "creases": creases }), vec![]));
    assert!(message.contains(&format!("{} paper creases", MAX_CREASE_LINES + 1)), "{message}");
}

/// `.cp` text: the unit square's border and `n` valley lines across it each way (`n * n` crossings).
fn crossing_cp(n: usize) -> String {
    let mut text = String::from("1 0 0 1 0\n1 1 0 1 1\n1 1 1 0 1\n1 0 1 0 0\n");
    for i in 1..=n {
        let t = i as f64 / (n + 1) as f64;
        text.push_str(&format!("3 {t} 0 {t} 1\n3 0 {t} 1 {t}\n"));
    }
    text
}

#[test]
fn a_crease_pattern_of_too_many_lines_is_refused() {
    let n = MAX_CREASE_LINES / 2 + 1;
    let message = refusal(&crossing_cp(n));
    assert!(message.contains(&format!("{} crease lines", 2 * n + 4)), "{message}");
}

#[test]
fn lines_that_cross_into_too_many_pieces_are_refused() {
    // 2n lines well under the line limit, crossing into about 2n² pieces, past the pieces limit.
    let n = ((MAX_ARRANGEMENT_PIECES / 2) as f64).sqrt() as usize + 2;
    assert!(2 * n + 4 <= MAX_CREASE_LINES);
    let message = refusal(&crossing_cp(n));
    assert!(message.contains("crease pieces"), "{message}");
    assert!(message.contains(&format!("at most {MAX_ARRANGEMENT_PIECES}")), "{message}");
}

#[test]
fn lines_that_cross_into_more_creases_than_a_sheet_takes_say_so_as_the_sheet_not_as_a_script() {
    // 2n lines crossing into (2n)(n + 1) crease pieces: under the pieces limit, over the sheet's crease limit.
    let n = ((MAX_CREASE_LINES / 2) as f64).sqrt() as usize + 2;
    assert!(2 * n * (n + 1) > MAX_CREASE_LINES && 2 * n * (n + 1) < MAX_ARRANGEMENT_PIECES);
    let message = refusal(&crossing_cp(n));
    assert!(message.starts_with("its sheet: "), "{message}");
    assert!(message.contains("paper creases") && !message.contains("kamiori:script"), "{message}");
}

#[test]
fn fold_files_past_their_limits_are_refused() {
    let edges = vec![[0, 1]; MAX_CREASE_LINES + 1];
    let fold = json!({ "vertices_coords": [[0, 0], [1, 0]], "edges_vertices": edges });
    let message = refusal(&fold.to_string());
    assert!(message.contains(&format!("{} FOLD edges", MAX_CREASE_LINES + 1)), "{message}");

    let coords = vec![[0.0, 0.0]; MAX_FOLD_VERTICES + 1];
    let fold = json!({ "vertices_coords": coords, "edges_vertices": [[0, 1]] });
    assert!(refusal(&fold.to_string()).contains(&format!("{} FOLD vertices", MAX_FOLD_VERTICES + 1)));

    // Frames that each inherit from the one before: following the chain from every frame is quadratic.
    let frames: Vec<Value> =
        (0..=MAX_FOLD_FRAMES).map(|i| json!({ "frame_inherit": true, "frame_parent": i })).collect();
    let fold = json!({ "vertices_coords": [[0, 0, 1], [1, 0, 0]], "edges_vertices": [[0, 1]], "file_frames": frames });
    assert!(refusal(&fold.to_string()).contains(&format!("{} FOLD frames", MAX_FOLD_FRAMES + 1)));
}

#[test]
fn a_file_past_the_size_limit_is_refused_before_it_is_parsed() {
    let mut text = String::with_capacity(MAX_FILE_BYTES + 1);
    text.push('{');
    text.extend(std::iter::repeat_n(' ', MAX_FILE_BYTES));
    let message = refusal(&text);
    assert!(message.starts_with("the file is too large"), "{message}");
    assert!(message.contains(&format!("at most {MAX_FILE_BYTES}")), "{message}");
}

#[test]
fn deep_nesting_is_refused_in_one_line() {
    for open in ["[", "{\"a\":"] {
        let text = open.repeat(100_000);
        let message = refusal(&text);
        assert!(message.contains("recursion limit"), "{message}");
    }
}

#[test]
fn an_op_on_a_document_checks_the_same_limits() {
    let mut doc = Document::new(Default::default()).expect("a square");
    let e = doc.apply(kamiori_core::Op::Settle { steps: Some(usize::MAX) }).unwrap_err();
    assert!(e.to_string().contains("settle steps"), "{e}");
}

#[test]
fn an_op_that_would_leave_more_faces_than_a_model_takes_is_refused_and_changes_nothing() {
    // n vertical and n horizontal planned creases: (n + 1)² faces, as many as the crossing pieces' limit lets in
    // (about half the pieces); each crease along a diagonal then cuts about 2n of them in two. The first one stays
    // under the face limit, the second would pass it.
    use kamiori_core::limits::MAX_FACES;
    let n = 314;
    assert!(2 * n * (n + 1) + 4 * (n + 1) <= MAX_ARRANGEMENT_PIECES);
    assert!((n + 1) * (n + 1) + 2 * n + 1 <= MAX_FACES && (n + 1) * (n + 1) + 4 * n + 2 > MAX_FACES);
    let at = |k: usize| (k + 1) as f64 / (n + 1) as f64;
    let mut creases = Vec::with_capacity(2 * n);
    for k in 0..n {
        creases.push(json!({ "from": [at(k), 0.0], "to": [at(k), 1.0], "assignment": "V" }));
        creases.push(json!({ "from": [0.0, at(k)], "to": [1.0, at(k)], "assignment": "M" }));
    }
    let text = json!({ "format": "kamiori-script", "version": 1, "paper": { "shape": "square", "creases": creases },
                       "steps": [] })
    .to_string();
    let mut doc = read_document(&text).expect("a sheet under the face limit opens");
    assert_eq!(doc.model().mesh.face_count(), (n + 1) * (n + 1));
    let crease = |from: [f64; 2], to: [f64; 2]| -> kamiori_core::Op {
        serde_json::from_value(json!({ "op": "crease", "from": from, "to": to })).expect("op")
    };
    doc.begin_step("Crease one diagonal");
    doc.apply(crease([0.0, 0.0011], [1.0, 1.0011])).expect("still under the limit");
    let faces = doc.model().mesh.face_count();
    assert!(faces <= MAX_FACES, "{faces}");
    let message = doc.apply(crease([0.0, 0.9989], [1.0, -0.0011])).expect_err("refused").to_string();
    assert!(message.contains("faces") && message.contains(&format!("at most {MAX_FACES}")), "{message}");
    assert_eq!(doc.model().mesh.face_count(), faces, "the document is unchanged");
    doc.model().mesh.validate().expect("still valid");
}
