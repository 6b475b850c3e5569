//! Instruction diagrams: golden pictures of the sample scripts' steps (tiny-skia output compared exactly), the
//! symbols each step shows, and the SVG classes other programs check.
//!
//! A golden mismatch writes `<name>.new.png` and `<name>.diff.png` (differing pixels red) beside the golden in
//! tests/golden/diagram/; `KAMIORI_UPDATE_GOLDEN=1 cargo test -p kamiori-tests --test diagram_golden` rewrites them.

use std::path::{Path, PathBuf};

use kamiori_core::fold_file;
use kamiori_render::cp::Pixmap;
use kamiori_render::diagram::{Diagrams, SymbolKind, diagram_steps, drawing_svg, pdf, render_png, sheet, sheet_svg};

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("golden/diagram")
}

fn diagrams_of(file: &str) -> Diagrams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts").join(file);
    let text = std::fs::read_to_string(&path).expect("script reads");
    let doc = fold_file::read_document(&text).expect("script replays");
    diagram_steps(&doc).expect("diagrams")
}

fn decode(png: &[u8], what: &Path) -> Pixmap {
    Pixmap::decode_png(png).unwrap_or_else(|e| panic!("{}: not a PNG: {e}", what.display()))
}

/// Differing pixels opaque red, equal ones a faint copy of the golden.
fn diff_image(old: &Pixmap, new: &Pixmap) -> Pixmap {
    let mut diff = Pixmap::new(old.width(), old.height()).expect("same size as the golden");
    for (out, (o, n)) in diff.pixels_mut().iter_mut().zip(old.pixels().iter().zip(new.pixels())) {
        let (r, g, b) = if o == n {
            let faint = |c: u8| 255 - (255 - c) / 4;
            let c = o.demultiply();
            (faint(c.red()), faint(c.green()), faint(c.blue()))
        } else {
            (255, 0, 0)
        };
        *out = kamiori_render::cp::PremultipliedColorU8::from_rgba(r, g, b, 255).expect("opaque colour");
    }
    diff
}

/// Compares a PNG with `tests/golden/diagram/<name>.png` pixel for pixel.
fn check_golden(name: &str, png: &[u8]) {
    let dir = golden_dir();
    let golden = dir.join(format!("{name}.png"));
    let new_path = dir.join(format!("{name}.new.png"));
    let diff_path = dir.join(format!("{name}.diff.png"));
    if std::env::var("KAMIORI_UPDATE_GOLDEN").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(&dir).expect("golden dir");
        std::fs::write(&golden, png).expect("golden written");
        let _ = std::fs::remove_file(&new_path);
        let _ = std::fs::remove_file(&diff_path);
        return;
    }
    let Ok(old_png) = std::fs::read(&golden) else {
        std::fs::create_dir_all(&dir).expect("golden dir");
        std::fs::write(&new_path, png).expect("new image written");
        panic!(
            "{name}: no golden at {}; wrote {} (KAMIORI_UPDATE_GOLDEN=1 accepts it)",
            golden.display(),
            new_path.display()
        );
    };
    let (old, new) = (decode(&old_png, &golden), decode(png, &new_path));
    let same_size = (old.width(), old.height()) == (new.width(), new.height());
    let differing =
        if same_size { old.pixels().iter().zip(new.pixels()).filter(|(o, n)| o != n).count() } else { usize::MAX };
    if differing == 0 {
        let _ = std::fs::remove_file(&new_path);
        let _ = std::fs::remove_file(&diff_path);
        return;
    }
    std::fs::write(&new_path, png).expect("new image written");
    if same_size {
        diff_image(&old, &new).save_png(&diff_path).expect("diff written");
    }
    panic!(
        "{name}: {} pixels differ from {}; see {} and {}; KAMIORI_UPDATE_GOLDEN=1 accepts",
        if same_size { differing.to_string() } else { "all".into() },
        golden.display(),
        new_path.display(),
        diff_path.display()
    );
}

#[test]
fn kite_steps_match_their_goldens() {
    let d = diagrams_of("kite.json");
    for step in &d.steps {
        check_golden(&format!("kite-step-{}", step.number), &render_png(&step.drawing, 480).expect("draws"));
    }
    check_golden("kite-finished", &render_png(&d.finished, 480).expect("draws"));
}

#[test]
fn fold_in_quarters_steps_match_their_goldens() {
    let d = diagrams_of("fold-in-quarters.json");
    for step in &d.steps {
        check_golden(&format!("quarters-step-{}", step.number), &render_png(&step.drawing, 360).expect("draws"));
    }
}

#[test]
fn kite_steps_show_the_symbols_of_their_ops() {
    let d = diagrams_of("kite.json");
    let kinds: Vec<Vec<SymbolKind>> = d.steps.iter().map(|s| s.drawing.symbol_kinds()).collect();
    assert_eq!(
        kinds,
        vec![
            vec![SymbolKind::FoldUnfold],
            vec![SymbolKind::ValleyFold],
            vec![SymbolKind::ValleyFold],
            vec![SymbolKind::ValleyFold],
            vec![SymbolKind::ValleyFold],
        ]
    );
}

#[test]
fn the_svg_marks_each_symbol_with_its_class() {
    let d = diagrams_of("kite.json");
    let first = drawing_svg(&d.steps[0].drawing);
    assert!(first.contains(r#"<g class="symbol fold-unfold">"#), "{first}");
    assert!(first.contains(r#"<g class="paper">"#));
    let second = drawing_svg(&d.steps[1].drawing);
    assert!(second.contains(r#"<g class="symbol valley-fold">"#));
    assert!(!second.contains("fold-unfold"));
}

#[test]
fn sheets_hold_every_step_with_its_number_and_title() {
    let d = diagrams_of("kite.json");
    let long = sheet_svg(&sheet::long_sheet("kite", &d));
    assert_eq!(long.matches(r#"<g class="step""#).count(), d.steps.len() + 1, "the steps and the finished model");
    assert!(long.contains(">Fold the top corner down</text>"));
    let pages = sheet::pages("kite", &d);
    assert_eq!(pages.len(), 2, "the title page and one page of five steps");
    let bytes = pdf::pages_pdf("kite", &pages);
    assert!(bytes.starts_with(b"%PDF-"));
    assert!(bytes.windows(5).any(|w| w == b"/Page"), "has pages");
}

/// A one-step script's diagram SVG.
fn one_step_svg(ops: &str) -> String {
    let text = format!(
        r#"{{ "format": "kamiori-script", "version": 1, "paper": {{ "shape": "square" }},
             "steps": [ {{ "title": "the step", "ops": [ {ops} ] }} ] }}"#
    );
    let doc = fold_file::read_document(&text).expect("replays");
    drawing_svg(&diagram_steps(&doc).expect("diagrams").steps[0].drawing)
}

#[test]
fn each_kind_of_step_holds_its_symbol_in_the_svg() {
    let half = r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }"#;
    let cases = [
        (format!(r#"{half}, {{ "op": "fold", "at": [0.5, 0.9], "angle": 180 }}"#), "valley-fold"),
        (format!(r#"{half}, {{ "op": "fold", "at": [0.5, 0.9], "angle": -180 }}"#), "mountain-fold"),
        (format!(r#"{half}, {{ "op": "fold", "at": [0.5, 0.9], "angle": 180, "unfold": true }}"#), "fold-unfold"),
        (half.to_string(), "crease"),
        (r#"{ "op": "turn_over" }"#.to_string(), "turn-over"),
        (r#"{ "op": "rotate_model", "degrees": 90 }"#.to_string(), "rotate"),
        (r#"{ "op": "pin", "at": [0.5, 0.5] }"#.to_string(), "pin"),
        (r#"{ "op": "drag", "at": [0.5, 0.5], "to": [0.6, 0.5, 0] }"#.to_string(), "pull"),
    ];
    for (ops, class) in cases {
        let svg = one_step_svg(&ops);
        let groups: Vec<&str> = svg.lines().filter(|l| l.starts_with(r#"<g class="symbol"#)).collect();
        assert_eq!(groups, vec![format!(r#"<g class="symbol {class}">"#)], "{ops}");
    }
}

#[test]
fn the_crane_draws_each_turn_over_and_repeat_as_a_repeat_behind_symbol() {
    let d = diagrams_of("crane.json");
    let repeated: Vec<(usize, Option<usize>)> = d
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| s.repeated_in.is_some())
        .map(|(i, s)| (i + 1, s.repeated_in.map(|h| h + 1)))
        .collect();
    // Steps 5-6 repeat 4 (squash), 8-9 repeat 7 (petal), 12-13 repeat 11 (narrowing), 18-19 repeat 17 (wing).
    let pairs = [(5, 4), (6, 4), (8, 7), (9, 7), (12, 11), (13, 11), (18, 17), (19, 17)];
    assert_eq!(repeated, pairs.iter().map(|&(s, h)| (s, Some(h))).collect::<Vec<_>>());
    for host in [4, 7, 11, 17] {
        let svg = drawing_svg(&d.steps[host - 1].drawing);
        assert!(svg.contains(r#"<g class="symbol repeat-behind">"#), "step {host} shows the repeat behind");
    }
    assert!(!drawing_svg(&d.steps[2].drawing).contains("repeat-behind"), "step 3 repeats nothing");
    // The turn over at the start (nothing before it to repeat) stays.
    assert!(d.steps[0].repeated_in.is_none());
    let shown: Vec<usize> = d.shown().map(|s| s.number).collect();
    assert_eq!(shown, (1..=11).collect::<Vec<_>>(), "19 steps less the four pairs, numbered again");
    let long = sheet_svg(&sheet::long_sheet("crane", &d));
    assert_eq!(long.matches(r#"<g class="step""#).count(), shown.len() + 1);
    assert!(!long.contains(">Repeat behind: fold the other wing down</text>"));
}

#[test]
fn a_step_seen_from_the_bottom_is_drawn_mirrored() {
    let script = |view: &str| {
        let text = format!(
            r#"{{ "format": "kamiori-script", "version": 2, "paper": {{}}, "steps": [
                {{ "title": "Crease", "ops": [ {{ "op": "crease", "from": [0.3, 0], "to": [0.3, 1] }} ] }},
                {{ "title": "Fold", "ops": [ {{ "op": "fold", "at": [0.1, 0.5], "angle": 180 }} ]{view} }} ] }}"#
        );
        let doc = fold_file::read_document(&text).expect("replays");
        diagram_steps(&doc).expect("diagrams").steps[1].drawing.clone()
    };
    let (top, bottom) = (script(""), script(r#", "view": "bottom""#));
    let line_x = |d: &kamiori_render::diagram::Drawing| {
        let shape = d
            .shapes
            .iter()
            .find(|s| matches!(s.group, kamiori_render::diagram::Group::Symbol { .. }))
            .expect("a fold line");
        match shape.path[0] {
            kamiori_render::diagram::PathEl::MoveTo(p) => p.x,
            _ => panic!("a line starts with a move"),
        }
    };
    let side = kamiori_render::diagram::DRAWING_SIDE;
    assert!(line_x(&top) < side / 2.0 && line_x(&bottom) > side / 2.0, "{} {}", line_x(&top), line_x(&bottom));
}
