//! The importer on small hand-made crease patterns: each arrangement case, the outline, and bad input.

use glam::DVec2;

use super::*;
use crate::Document;
use crate::mesh::{Assignment, EdgeKind};
use crate::paper::PaperSpec;

fn cp(text: &str) -> Imported {
    import_cp(text).unwrap_or_else(|e| panic!("imports: {e}"))
}

fn doc(text: &str) -> Document {
    Document::new(cp(text).paper).unwrap_or_else(|e| panic!("builds: {e}"))
}

/// A .cp of the unit square (y down, as the file is) followed by `extra` lines.
fn square(extra: &str) -> String {
    format!("1 0 0 1 0\n1 1 0 1 1\n1 1 1 0 1\n1 0 1 0 0\n{extra}")
}

fn counts(d: &Document) -> (usize, usize, usize) {
    let m = &d.model().mesh;
    (m.vertex_count(), m.edge_count(), m.face_count())
}

fn kinds(d: &Document, kind: EdgeKind) -> usize {
    d.model().mesh.edges().filter(|(_, e)| e.kind == kind).count()
}

#[test]
fn crossing_x_splits_both_lines_at_the_centre() {
    let d = doc(&square("2 0 0 1 1\n3 0 1 1 0\n"));
    assert_eq!(counts(&d), (5, 8, 4));
    d.model().mesh.validate().expect("valid");
    let centre = d.model().mesh.vertices().filter(|(_, v)| v.sheet.distance(DVec2::splat(0.5)) < 1e-12).count();
    assert_eq!(centre, 1);
    let planned: Vec<_> = d.model().mesh.edges().filter_map(|(_, e)| e.planned).collect();
    assert_eq!(planned.iter().filter(|a| **a == Assignment::Mountain).count(), 2);
    assert_eq!(planned.iter().filter(|a| **a == Assignment::Valley).count(), 2);
}

#[test]
fn t_junction_splits_the_line_it_ends_on() {
    // A vertical mountain through the middle, and a valley from the left edge that stops on it.
    let d = doc(&square("2 0.5 0 0.5 1\n3 0 0.5 0.5 0.5\n"));
    assert_eq!(counts(&d), (8, 10, 3));
    assert_eq!(kinds(&d, EdgeKind::Border), 7, "the bottom, top and left sides are split where creases end");
    assert_eq!(kinds(&d, EdgeKind::Crease), 3);
    d.model().mesh.validate().expect("valid");
}

#[test]
fn duplicate_and_overlapping_lines_become_one() {
    let imported = cp(&square("2 0 0.5 1 0.5\n2 1 0.5 0 0.5\n2 0.25 0.5 0.75 0.5\n1 0 0 1 0\n"));
    assert!(imported.notes.iter().any(|n| n.contains("merged")), "{:?}", imported.notes);
    let d = Document::new(imported.paper).expect("builds");
    d.model().mesh.validate().expect("valid");
    // The overlap's ends stay as points of the line (split, not duplicated): three pieces covering it once.
    assert_eq!(counts(&d), (8, 9, 2));
    let mesh = &d.model().mesh;
    let creases: Vec<_> = mesh.edges().filter(|(_, e)| e.kind == EdgeKind::Crease).collect();
    assert_eq!(creases.len(), 3);
    let length: f64 =
        creases.iter().map(|(_, e)| mesh.vertex(e.ends[0]).sheet.distance(mesh.vertex(e.ends[1]).sheet)).sum();
    assert!((length - 1.0).abs() < 1e-12, "{length}");
}

#[test]
fn dangling_line_is_pruned_with_a_note() {
    let imported = cp(&square("2 0 0.5 1 0.5\n3 0.5 0.5 0.5 0.2\n"));
    assert!(imported.notes.iter().any(|n| n.starts_with("1 dangling")), "{:?}", imported.notes);
    let d = Document::new(imported.paper).expect("builds");
    // The mountain keeps the point where the pruned valley met it.
    assert_eq!(counts(&d), (7, 8, 2));
    assert_eq!(kinds(&d, EdgeKind::Crease), 2);
}

#[test]
fn non_convex_face_is_split_by_facet_edges() {
    // An L-shaped border with one crease: the L's bigger part is not convex.
    let l = "1 0 0 2 0\n1 2 0 2 1\n1 2 1 1 1\n1 1 1 1 2\n1 1 2 0 2\n1 0 2 0 0\n2 0 1.5 1 1.5\n";
    let d = doc(l);
    let mesh = &d.model().mesh;
    mesh.validate().expect("valid");
    let facets = kinds(&d, EdgeKind::Facet);
    assert!(facets >= 1);
    assert_eq!(kinds(&d, EdgeKind::Crease), 1);
    assert_eq!(mesh.face_count(), 2 + facets, "the crease makes two faces, each facet edge one more");
    let area: f64 = mesh.face_ids().map(|f| mesh.face_area(f)).sum();
    assert!((area - 0.75).abs() < 1e-12, "normalised to a longer side of 1: {area}");
}

#[test]
fn outside_lines_are_dropped_and_a_sheet_without_border_is_its_hull() {
    let imported = cp(&square("2 -1 0.5 2 0.5\n"));
    assert!(imported.notes.iter().any(|n| n.contains("outside")), "{:?}", imported.notes);
    let d = Document::new(imported.paper).expect("builds");
    assert_eq!(counts(&d), (6, 7, 2));
    let hull = cp("2 0 0 1 1\n3 0 1 1 0\n2 0 0 1 0\n2 1 1 0 1\n");
    assert!(hull.notes.iter().any(|n| n.contains("convex hull")), "{:?}", hull.notes);
    let d = Document::new(hull.paper).expect("builds");
    // The hull's sides are border; the two lines along it merge into them.
    assert_eq!(kinds(&d, EdgeKind::Border), 4);
    assert_eq!(kinds(&d, EdgeKind::Crease), 4);
}

#[test]
fn y_is_mirrored_and_the_sheet_normalised() {
    // A 400-unit square centred at the origin; the valley runs from the file's top-left corner (y down).
    let d = doc(
        "1 -200 -200 200 -200\n1 200 -200 200 200\n1 200 200 -200 200\n1 -200 200 -200 -200\n3 -200 -200 200 200\n",
    );
    let mesh = &d.model().mesh;
    let crease = mesh.edges().find(|(_, e)| e.kind == EdgeKind::Crease).expect("crease").1;
    let ends = crease.ends.map(|v| mesh.vertex(v).sheet);
    assert!(ends.contains(&DVec2::new(0.0, 1.0)) && ends.contains(&DVec2::new(1.0, 0.0)), "{ends:?}");
    assert_eq!(mesh.size(), 1.0);
}

#[test]
fn degenerate_files_are_refused_with_the_reason() {
    let err = |text: &str| import_cp(text).expect_err("refused").to_string();
    assert!(err("").contains("no crease-pattern lines"));
    assert!(err("0 0 0 1 1\n").contains("no crease-pattern lines"));
    assert!(err("2 1 1 1 1\n2 3 3 3 3\n").contains("zero length"));
    assert!(err("2 0 0 1 1\n3 2 2 3 3\n").contains("no area"));
    assert!(err("nonsense\n").starts_with("not a fold script, a FOLD file or a crease pattern"));
    assert_eq!(
        err("1 0 0 1 0\n1 1 0 1 1\n1 1 1 0 1\n"),
        "line 3: the border does not close a sheet: this border line ends in the open"
    );
}

#[test]
fn a_face_with_a_hole_names_the_line() {
    // A square loop inside the sheet joined to the border by one line.
    let text = square("2 0.4 0.4 0.6 0.4\n2 0.6 0.4 0.6 0.6\n2 0.6 0.6 0.4 0.6\n2 0.4 0.6 0.4 0.4\n2 0 0.5 0.4 0.5\n");
    let err = import_cp(&text).expect_err("refused");
    assert!(matches!(err, ImportError::FaceWithHole { at: Origin::Line(_) }), "{err}");
    // Alone, the loop is joined to nothing and is dropped.
    let loose = cp(&square("2 0.4 0.4 0.6 0.4\n2 0.6 0.4 0.6 0.6\n2 0.6 0.6 0.4 0.6\n2 0.4 0.6 0.4 0.4\n"));
    assert!(loose.notes.iter().any(|n| n.contains("loops")), "{:?}", loose.notes);
}

#[test]
fn reimporting_the_saved_creases_changes_nothing() {
    let paper = cp(&square("2 0 0 1 1\n3 0 1 1 0\n2 0 0.5 1 0.5\n")).paper;
    let first = Document::new(paper.clone()).expect("builds");
    let text = serde_json::to_string(&paper).expect("json");
    let again: PaperSpec = serde_json::from_str(&text).expect("parses");
    let second = Document::new(again).expect("builds");
    assert_eq!(counts(&first), counts(&second));
    assert_eq!(first.model().mesh.world_positions(), second.model().mesh.world_positions());
}

#[test]
fn sniffing_tells_formats_by_content() {
    assert_eq!(sniff("\u{feff}  {\"a\": 1}"), Format::Json);
    assert_eq!(sniff("<?xml version=\"1.0\"?>"), Format::Xml);
    assert_eq!(sniff("1 0 0 1 1"), Format::Cp);
    assert_eq!(sniff(""), Format::Cp);
    assert_eq!(sniff("# Blender\nmtllib a.mtl\nv 0 0 0\n"), Format::Obj);
    assert_eq!(sniff("#output from https://origamisimulator.org/\n# 6vertices\nv 0 0 0\n"), Format::Obj);
    assert_eq!(sniff("v 0 0 0\nf 1 2 3\n"), Format::Obj);
}

mod never_panics {
    use super::*;
    use proptest::prelude::*;

    /// Lines of a .cp on a 4x4 lattice (so crossings, T-junctions and overlaps are common), plus some jitter.
    fn lines() -> impl Strategy<Value = String> {
        let coord = prop_oneof![(0i32..5).prop_map(|i| i as f64), (-0.5f64..4.5)];
        let line = (0i32..6, coord.clone(), coord.clone(), coord.clone(), coord);
        prop::collection::vec(line, 0..24)
            .prop_map(|ls| ls.iter().map(|(t, a, b, c, d)| format!("{t} {a} {b} {c} {d}\n")).collect::<String>())
    }

    /// An SVG of a few elements on a 4x4 lattice, each of a random kind, colour, opacity and transform.
    fn svg_text() -> impl Strategy<Value = String> {
        let n = || (0i32..5).prop_map(|i| i.to_string());
        let colour = prop::sample::select(vec!["#000", "red", "#0000ff", "#ff0", "green", "#f0f", "#123", "none"]);
        let element = (0usize..6, n(), n(), n(), n(), colour, prop::sample::select(vec!["1", "0.5", "x", "0"]))
            .prop_map(|(kind, a, b, c, d, colour, op)| {
                let style = format!("stroke=\"{colour}\" opacity=\"{op}\"");
                match kind {
                    0 => format!("<line x1=\"{a}\" y1=\"{b}\" x2=\"{c}\" y2=\"{d}\" {style}/>"),
                    1 => format!("<path d=\"M{a} {b}L{c} {d}h1v-1z q1 1 2 0\" {style}/>"),
                    2 => format!("<polyline points=\"{a},{b} {c},{d} {b},{a}\" {style}/>"),
                    3 => format!("<polygon points=\"{a},{b} {c},{d} {d}\" {style}/>"),
                    4 => format!("<rect x=\"{a}\" y=\"{b}\" width=\"{c}\" height=\"{d}\" {style}/>"),
                    _ => format!("<g transform=\"rotate({a}) scale({c} {d})\"><line x2=\"{b}\" {style}/></g>"),
                }
            });
        (prop::collection::vec(element, 0..12), any::<bool>()).prop_map(|(els, border)| {
            let frame = if border { "<rect width=\"4\" height=\"4\" stroke=\"#000\"/>" } else { "" };
            format!("<svg xmlns=\"http://www.w3.org/2000/svg\">{frame}{}</svg>", els.concat())
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256),
            rng_seed: proptest::test_runner::RngSeed::Fixed(0x6b61_6d69),
            failure_persistence: None,
            ..ProptestConfig::default()
        })]
        #[test]
        fn any_text_opens_or_is_refused_in_one_line(text in "[0-9 .eE+-]{0,40}(\n[0-9a-z <>/=\"{}.-]{0,40}){0,6}") {
            if let Err(e) = crate::io::read_document(&text) {
                prop_assert_eq!(e.to_string().lines().count(), 1);
            }
        }

        #[test]
        fn any_svg_opens_to_a_valid_sheet_or_is_refused_in_one_line(text in svg_text()) {
            match crate::io::read_document(&text) {
                Ok(doc) => {
                    let check = doc.model().mesh.validate();
                    prop_assert!(check.is_ok(), "{text}: {:?}", check);
                }
                Err(e) => prop_assert_eq!(e.to_string().lines().count(), 1),
            }
        }

        #[test]
        fn any_lines_import_to_a_valid_sheet_or_a_clear_error(extra in lines(), border in any::<bool>()) {
            let text = if border { format!("1 0 0 4 0\n1 4 0 4 4\n1 4 4 0 4\n1 0 4 0 0\n{extra}") } else { extra };
            if let Ok(imported) = import_cp(&text) {
                let doc = Document::new(imported.paper.clone());
                prop_assert!(doc.is_ok(), "{text}: {:?}", doc.err());
                if let Ok(doc) = doc {
                    let check = doc.model().mesh.validate();
                    prop_assert!(check.is_ok(), "{text}: {:?}", check);
                }
            }
        }
    }
}
