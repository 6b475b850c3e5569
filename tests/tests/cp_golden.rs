//! Crease-pattern pictures: golden images compared exactly (tiny-skia is deterministic on the CPU), pixel checks
//! that would catch real bugs (colours, mirroring, dashes, transparency, widths), and the SVG's structure.
//!
//! A golden mismatch writes `<name>.new.png` and `<name>.diff.png` (differing pixels red) beside the golden in
//! tests/golden/cp/; `KAMIORI_UPDATE_GOLDEN=1 cargo test -p kamiori-tests --test cp_golden` rewrites them.

use std::path::{Path, PathBuf};

use glam::DVec2;
use kamiori_core::{Assignment, CreaseLine, CreasePattern, read_document};
use kamiori_render::cp::{CpOptions, CpStyle, Pixmap, render_pixmap, render_png, render_svg};

// ---------------------------------------------------------------------------------------------------------------
// Golden images

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("golden/cp")
}

fn decode(png: &[u8], what: &Path) -> Pixmap {
    Pixmap::decode_png(png).unwrap_or_else(|e| panic!("{}: not a PNG: {e}", what.display()))
}

/// Differing pixels opaque red, equal ones a faint copy of the golden.
fn diff_image(old: &Pixmap, new: &Pixmap) -> Pixmap {
    let mut diff = Pixmap::new(old.width(), old.height()).expect("same size as the golden");
    let pairs = old.pixels().iter().zip(new.pixels());
    for (out, (o, n)) in diff.pixels_mut().iter_mut().zip(pairs) {
        let (r, g, b) = if o == n {
            let faint = |c: u8| 255 - (255 - c) / 4;
            let c = o.demultiply();
            (faint(c.red()), faint(c.green()), faint(c.blue()))
        } else {
            (255, 0, 0)
        };
        *out = tiny_rgba(r, g, b);
    }
    diff
}

fn tiny_rgba(r: u8, g: u8, b: u8) -> kamiori_render::cp::PremultipliedColorU8 {
    kamiori_render::cp::PremultipliedColorU8::from_rgba(r, g, b, 255).expect("opaque colour")
}

/// Compares a PNG with `tests/golden/cp/<name>.png` pixel for pixel.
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
        "{name}: {} pixels differ from {} (sizes {}x{} vs {}x{}); see {} and {}; KAMIORI_UPDATE_GOLDEN=1 accepts",
        if same_size { differing.to_string() } else { "all".into() },
        golden.display(),
        old.width(),
        old.height(),
        new.width(),
        new.height(),
        new_path.display(),
        diff_path.display()
    );
}

fn png(cp: &CreasePattern, size_px: u32, style: CpStyle, transparent: bool) -> Vec<u8> {
    let opts = CpOptions { size_px, style, transparent };
    render_png(cp, &opts).expect("draws")
}

fn script_pattern(file: &str, step: Option<usize>) -> CreasePattern {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scripts").join(file);
    let text = std::fs::read_to_string(&path).expect("script reads");
    let doc = read_document(&text).expect("script replays");
    let model = match step {
        Some(s) => doc.model_after_step(s - 1),
        None => std::borrow::Cow::Borrowed(doc.model()),
    };
    CreasePattern::from_mesh(&model.mesh)
}

/// An MIT-licensed corpus file, copied into tests/fixtures/corpus-mit (attribution in its MANIFEST.md).
fn corpus_pattern(file: &str) -> CreasePattern {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/corpus-mit").join(file);
    let text = std::fs::read_to_string(&path).expect("corpus file reads");
    let json = serde_json::from_str(&text).expect("corpus file is JSON");
    CreasePattern::from_fold_json(&json).expect("draws")
}

fn line(a: (f64, f64), b: (f64, f64), assignment: Assignment) -> CreaseLine {
    CreaseLine { a: DVec2::new(a.0, a.1), b: DVec2::new(b.0, b.1), assignment, fold_angle_deg: None }
}

/// The unit square's border plus the given lines.
fn square_with(lines: &[CreaseLine]) -> CreasePattern {
    let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    let mut all: Vec<CreaseLine> = (0..4).map(|i| line(corners[i], corners[(i + 1) % 4], Assignment::Border)).collect();
    all.extend_from_slice(lines);
    CreasePattern { lines: all, folded: false }
}

/// One line of every assignment inside the square, J included (it is not drawn).
fn every_assignment() -> CreasePattern {
    use Assignment::*;
    square_with(&[
        line((0.0, 0.0), (1.0, 1.0), Mountain),
        line((0.0, 1.0), (1.0, 0.0), Valley),
        line((0.5, 0.0), (0.5, 1.0), Flat),
        line((0.0, 0.5), (1.0, 0.5), Unassigned),
        line((0.25, 0.25), (0.25, 0.75), Cut),
        line((0.75, 0.25), (0.75, 0.75), Join),
    ])
}

#[test]
fn golden_every_assignment_colors() {
    check_golden("every-assignment-colors", &png(&every_assignment(), 256, CpStyle::Colors, false));
}

#[test]
fn golden_every_assignment_diagram() {
    check_golden("every-assignment-diagram", &png(&every_assignment(), 384, CpStyle::Diagram, false));
}

#[test]
fn golden_every_assignment_transparent() {
    check_golden("every-assignment-transparent", &png(&every_assignment(), 256, CpStyle::Colors, true));
}

#[test]
fn golden_fold_in_quarters_final_and_step_1() {
    let file = "fold-in-quarters.json";
    check_golden("fold-in-quarters", &png(&script_pattern(file, None), 256, CpStyle::Colors, false));
    check_golden("fold-in-quarters-step-1", &png(&script_pattern(file, Some(1)), 256, CpStyle::Colors, false));
    check_golden("fold-in-quarters-diagram", &png(&script_pattern(file, None), 384, CpStyle::Diagram, false));
}

#[test]
fn golden_mit_corpus_files() {
    check_golden("oe-frog_base", &png(&corpus_pattern("oe-frog_base.fold"), 256, CpStyle::Colors, false));
    check_golden(
        "fold-squaretwist-unfolded",
        &png(&corpus_pattern("fold-squaretwist.fold"), 256, CpStyle::Colors, false),
    );
    check_golden("fold-box-unfolded-diagram", &png(&corpus_pattern("fold-box.fold"), 384, CpStyle::Diagram, false));
}

// ---------------------------------------------------------------------------------------------------------------
// Pixel checks, at 1024 px where a crease is 2.56 px wide

const SIZE: u32 = 1024;

fn draw(cp: &CreasePattern, style: CpStyle, transparent: bool) -> Pixmap {
    let opts = CpOptions { size_px: SIZE, style, transparent };
    render_pixmap(cp, &opts).expect("draws")
}

/// The straight (not premultiplied) RGBA of a pixel.
fn rgba(p: &Pixmap, x: u32, y: u32) -> [u8; 4] {
    let c = p.pixel(x, y).expect("inside").demultiply();
    [c.red(), c.green(), c.blue(), c.alpha()]
}

fn is_red(c: [u8; 4]) -> bool {
    c[0] > 200 && c[1] < 100 && c[2] < 100 && c[3] > 200
}
fn is_blue(c: [u8; 4]) -> bool {
    c[2] > 200 && c[0] < 100 && c[1] < 100 && c[3] > 200
}
fn is_white(c: [u8; 4]) -> bool {
    c == [255, 255, 255, 255]
}

fn all_pixels(p: &Pixmap) -> impl Iterator<Item = (u32, u32, [u8; 4])> + '_ {
    (0..p.height()).flat_map(move |y| (0..p.width()).map(move |x| (x, y, rgba(p, x, y))))
}

/// The image row through a horizontal line at sheet v = 0.5: the middle of the picture.
fn middle_row(p: &Pixmap, test: fn([u8; 4]) -> bool) -> u32 {
    let mid = p.height() / 2;
    (mid - 4..mid + 4).max_by_key(|&y| (0..p.width()).filter(|&x| test(rgba(p, x, y))).count()).expect("rows")
}

#[test]
fn mountain_is_pure_red_and_valley_pure_blue_in_colors_style() {
    for (assignment, want) in [(Assignment::Mountain, [255, 0, 0, 255]), (Assignment::Valley, [0, 0, 255, 255])] {
        let p = draw(&square_with(&[line((0.1, 0.5), (0.9, 0.5), assignment)]), CpStyle::Colors, false);
        let x = p.width() / 2;
        let found = (p.height() / 2 - 4..p.height() / 2 + 4).any(|y| rgba(&p, x, y) == want);
        assert!(found, "{assignment:?}: no {want:?} pixel across the middle of the line");
        let other = if assignment == Assignment::Mountain { is_blue } else { is_red };
        assert!(all_pixels(&p).all(|(_, _, c)| !other(c)), "{assignment:?}: wrong colour drawn");
    }
}

#[test]
fn picture_is_not_mirrored() {
    // Sheet (0, 0) is the bottom-left corner: a crease from there toward (0.5, 0.2) lies in the bottom-left
    // quarter of the picture and rises to the right.
    let p = draw(&square_with(&[line((0.0, 0.0), (0.5, 0.2), Assignment::Mountain)]), CpStyle::Colors, false);
    let red: Vec<(u32, u32)> = all_pixels(&p).filter(|&(_, _, c)| is_red(c)).map(|(x, y, _)| (x, y)).collect();
    assert!(red.len() > 500, "the crease is drawn ({} red pixels)", red.len());
    let (w, h) = (p.width(), p.height());
    // The crease ends on the vertical midline (u = 0.5); its round cap may reach a pixel or two past it.
    let in_quarter = |&(x, y): &(u32, u32)| x <= w / 2 + 2 && y > h / 2;
    assert!(red.iter().all(in_quarter), "all red in the bottom-left quarter");
    let leftmost = red.iter().min_by_key(|p| p.0).expect("red");
    let rightmost = red.iter().max_by_key(|p| p.0).expect("red");
    assert!(rightmost.1 + 100 < leftmost.1, "rises to the right: {leftmost:?} -> {rightmost:?}");
    assert!(leftmost.1 > h * 9 / 10, "starts at the bottom: {leftmost:?}");
}

#[test]
fn border_is_black_and_background_white() {
    let p = draw(&square_with(&[]), CpStyle::Colors, false);
    let y = p.height() / 2;
    let left_border = (0..p.width() / 4).find(|&x| rgba(&p, x, y) == [0, 0, 0, 255]);
    assert!(left_border.is_some(), "a black pixel on the left border");
    assert!(is_white(rgba(&p, 0, 0)) && is_white(rgba(&p, p.width() / 2, y)));
    // The PNG writer drops alpha for an opaque picture: antialiased ink must not leave it translucent.
    let ink = draw(&every_assignment(), CpStyle::Diagram, false);
    assert!(ink.pixels().iter().all(|c| c.alpha() == 255), "every pixel opaque on white");
}

#[test]
fn transparent_background_is_alpha_zero() {
    let p = draw(&square_with(&[]), CpStyle::Colors, true);
    let (w, h) = (p.width(), p.height());
    assert_eq!(rgba(&p, 0, 0)[3], 0, "outside the sheet");
    assert_eq!(rgba(&p, w / 2, h / 2)[3], 0, "inside the sheet");
    assert!(all_pixels(&p).all(|(_, _, c)| c[3] == 0 || c[..3] == [0, 0, 0]), "only ink has alpha");
    let y = h / 2;
    assert!((0..w / 4).any(|x| rgba(&p, x, y) == [0, 0, 0, 255]), "the border is opaque");
}

/// Lengths of the runs of pixels that pass `ink` along a row, between pixel columns `from` and `to`.
fn ink_runs(p: &Pixmap, y: u32, from: u32, to: u32, ink: fn([u8; 4]) -> bool) -> Vec<u32> {
    let mut runs = Vec::new();
    let mut run = 0;
    for x in from..to {
        if ink(rgba(p, x, y)) {
            run += 1;
        } else if run > 0 {
            runs.push(run);
            run = 0;
        }
    }
    if run > 0 {
        runs.push(run);
    }
    runs
}

#[test]
fn diagram_valley_is_dashed_and_colors_valley_is_solid() {
    let cp = square_with(&[line((0.0, 0.5), (1.0, 0.5), Assignment::Valley)]);
    let (from, to) = (SIZE / 4, SIZE * 3 / 4);
    let dashed = draw(&cp, CpStyle::Diagram, false);
    let runs = ink_runs(&dashed, middle_row(&dashed, is_blue), from, to, is_blue);
    assert!(runs.len() >= 10, "a dashed line has gaps along it: {runs:?}");
    let solid = draw(&cp, CpStyle::Colors, false);
    let runs = ink_runs(&solid, middle_row(&solid, is_blue), from, to, is_blue);
    assert_eq!(runs, vec![to - from], "a solid line has none");
}

#[test]
fn diagram_mountain_is_dash_dot_dot() {
    let cp = square_with(&[line((0.0, 0.5), (1.0, 0.5), Assignment::Mountain)]);
    let p = draw(&cp, CpStyle::Diagram, false);
    let runs = ink_runs(&p, middle_row(&p, is_red), SIZE / 4, SIZE * 3 / 4, is_red);
    let longest = runs.iter().copied().max().unwrap_or(0);
    let dots = runs.iter().filter(|&&r| r * 3 < longest).count();
    let dashes = runs.iter().filter(|&&r| r * 3 >= longest).count();
    assert!(dashes >= 5, "dashes: {runs:?}");
    assert!(dots >= 2 * dashes - 2, "two dots per dash: {runs:?}");
}

#[test]
fn line_widths_scale_with_the_image() {
    let width_at = |size_px: u32| {
        let opts = CpOptions { size_px, ..CpOptions::default() };
        let p = render_pixmap(&square_with(&[]), &opts).expect("draws");
        let y = p.height() / 2;
        // Ink coverage summed across the left border: its width in pixels, antialiasing included.
        (0..p.width() / 4).map(|x| f64::from(255 - rgba(&p, x, y)[0]) / 255.0).sum::<f64>()
    };
    let (small, large) = (width_at(512), width_at(2048));
    assert!((large / small - 4.0).abs() < 0.2, "border {small} px at 512, {large} px at 2048");
}

// ---------------------------------------------------------------------------------------------------------------
// SVG

/// The value of `name="..."` in an element's text.
fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

fn num(element: &str, name: &str) -> f64 {
    attr(element, name).and_then(|v| v.parse().ok()).unwrap_or_else(|| panic!("{name} in {element}"))
}

fn lines_of(svg: &str) -> Vec<&str> {
    svg.match_indices("<line ")
        .map(|(i, _)| {
            let end = svg[i..].find("/>").expect("closed");
            &svg[i..i + end]
        })
        .collect()
}

fn svg_of(cp: &CreasePattern, style: CpStyle, transparent: bool) -> String {
    let opts = CpOptions { size_px: 512, style, transparent };
    render_svg(cp, &opts).expect("draws")
}

#[test]
fn svg_has_one_line_per_crease_in_origami_simulator_colours() {
    let svg = svg_of(&every_assignment(), CpStyle::Colors, false);
    let lines = lines_of(&svg);
    assert_eq!(lines.len(), 9, "4 border + M V F U C; J left out");
    let by_colour = |c: &str| lines.iter().filter(|l| attr(l, "stroke") == Some(c)).count();
    assert_eq!(by_colour("#000000"), 4);
    for c in ["#ff0000", "#0000ff", "#ffff00", "#ff00ff", "#00ff00"] {
        assert_eq!(by_colour(c), 1, "{c}");
    }
    let mountain = lines.iter().find(|l| attr(l, "stroke") == Some("#ff0000")).expect("M");
    assert_eq!([num(mountain, "x1"), num(mountain, "y1")], [0.0, 1.0], "M starts at sheet (0, 0)");
    assert_eq!([num(mountain, "x2"), num(mountain, "y2")], [1.0, 0.0], "and ends at sheet (1, 1)");
}

#[test]
fn svg_viewbox_parses_and_holds_every_line_unmirrored() {
    let cp = square_with(&[line((0.0, 0.0), (0.5, 0.2), Assignment::Valley)]);
    let svg = svg_of(&cp, CpStyle::Colors, false);
    let root = &svg[svg.find("<svg").expect("root")..];
    let view: Vec<f64> =
        attr(root, "viewBox").expect("viewBox").split_whitespace().map(|v| v.parse().expect("number")).collect();
    let [x0, y0, w, h] = view[..] else { panic!("four numbers: {view:?}") };
    assert!(w > 1.0 && h > 1.0 && w < 1.2 && h < 1.2, "the sheet and a margin: {view:?}");
    for l in lines_of(&svg) {
        for (x, y) in [("x1", "y1"), ("x2", "y2")] {
            let (x, y) = (num(l, x), num(l, y));
            assert!(x > x0 && x < x0 + w && y > y0 && y < y0 + h, "{l}");
        }
    }
    let valley = lines_of(&svg).into_iter().find(|l| attr(l, "stroke") == Some("#0000ff")).expect("V");
    assert_eq!([num(valley, "y1"), num(valley, "y2")], [1.0, 0.8], "v up becomes y down");
}

#[test]
fn svg_opacity_is_the_fold_angle_over_180() {
    let mut half = line((0.0, 0.5), (1.0, 0.5), Assignment::Valley);
    half.fold_angle_deg = Some(90.0);
    let mut full = line((0.5, 0.0), (0.5, 1.0), Assignment::Mountain);
    full.fold_angle_deg = Some(-180.0);
    let svg = svg_of(&square_with(&[half, full]), CpStyle::Colors, false);
    let of = |c: &str| {
        let l = lines_of(&svg).into_iter().find(|l| attr(l, "stroke") == Some(c)).expect("line");
        attr(l, "opacity").map(str::to_owned)
    };
    assert_eq!(of("#0000ff").as_deref(), Some("0.5"));
    assert_eq!(of("#ff0000"), None, "a full fold needs no opacity");
}

#[test]
fn svg_diagram_dashes_and_background() {
    let cp = square_with(&[line((0.0, 0.5), (1.0, 0.5), Assignment::Valley)]);
    let svg = svg_of(&cp, CpStyle::Diagram, true);
    let valley = lines_of(&svg).into_iter().find(|l| attr(l, "stroke") == Some("#0000ff")).expect("V");
    assert!(attr(valley, "stroke-dasharray").is_some(), "{valley}");
    assert!(!svg.contains("background"), "transparent has no background");
    assert!(svg_of(&cp, CpStyle::Colors, false).contains("background-color:#ffffff"));
}
