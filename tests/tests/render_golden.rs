//! The wgpu renderer end to end: scripts -> models -> offscreen pictures, checked pixel by pixel where a bug would
//! show (colours of the sides, stack order, mirroring, framing) and against golden images with a tolerance.
//!
//! These run on whatever adapter wgpu finds; on machines without a GPU that is Mesa's lavapipe
//! (`apt-get install -y --no-install-recommends mesa-vulkan-drivers libvulkan1`). Without any adapter they fail,
//! saying so. `KAMIORI_UPDATE_GOLDEN=1` rewrites the goldens under `tests/golden/render/`.

use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use glam::{DVec2, DVec3};
use kamiori_core::{Document, FaceId, Script};
use kamiori_render::gpu::{
    Camera, Circle, Offscreen, Overlays, RgbaImage, Scene, TABLE_COLOR, load_png, save_png, wgpu,
};

/// A channel differing by more than this (0-255) makes a pixel count as different from the golden.
const PIXEL_THRESHOLD: u8 = 24;
/// At most this fraction of the pixels may differ (antialiased edges vary between rasterisers).
const DIFF_BUDGET: f64 = 0.004;
/// Sampled colours must be within this (per channel, 0-255) of the expected side's colour: the light is never
/// quite full on a face seen head-on.
const COLOR_TOLERANCE: i32 = 30;
/// Picture size of the pixel checks and the goldens.
const SIZE: [u32; 2] = [256, 256];

const FRONT: [u8; 3] = [0xc8, 0x10, 0x2e];
const BACK: [u8; 3] = [0xf4, 0xf1, 0xea];

/// One device for every test (opening lavapipe is slow); tests take turns.
fn offscreen() -> std::sync::MutexGuard<'static, Offscreen> {
    static DEVICE: OnceLock<Result<Mutex<Offscreen>, String>> = OnceLock::new();
    match DEVICE.get_or_init(|| Offscreen::new().map(Mutex::new).map_err(|e| e.to_string())) {
        Ok(device) => device.lock().unwrap_or_else(|poisoned| poisoned.into_inner()),
        Err(message) => panic!("the render tests need a graphics adapter: {message}"),
    }
}

/// A document from a script with one step of these ops, on the default paper (front red, back cream).
fn document(ops: &str) -> Document {
    let text = format!(
        r##"{{ "format": "kamiori-script", "version": 1, "paper": {{ "front": "#c8102e", "back": "#f4f1ea" }},
             "steps": [ {{ "title": "step", "ops": [{ops}] }} ] }}"##
    );
    let script = Script::parse(&text).unwrap_or_else(|e| panic!("bad test script: {e}"));
    Document::from_script(&script).unwrap_or_else(|e| panic!("test script fails: {e}"))
}

const HALF_FOLD: &str = r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
                           { "op": "fold", "at": [0.5, 0.9], "angle": 180 }"#;
/// A small triangle at the sheet's (0, 0) corner folded over onto the front.
const CORNER_FOLD: &str = r#"{ "op": "crease", "from": [0, 0.3], "to": [0.3, 0] },
                             { "op": "fold", "at": [0.05, 0.05], "angle": 180 }"#;
const OPEN_CREASE: &str = r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] }"#;

fn scene(doc: &Document) -> Scene {
    Scene::from_model(doc.model(), doc.paper(), doc.thickness())
}

fn view(name: &str, scene: &Scene) -> Camera {
    Camera::named(name, scene.sheet_min, scene.sheet_max).unwrap_or_else(|| panic!("no view {name}"))
}

fn render(scene: &Scene, overlays: &Overlays, camera: &Camera) -> RgbaImage {
    offscreen().render(scene, overlays, camera, SIZE).unwrap_or_else(|e| panic!("render failed: {e}"))
}

fn pixel_at(image: &RgbaImage, px: [f32; 2]) -> [u8; 3] {
    let p = image.pixel(px[0] as u32, px[1] as u32).unwrap_or_else(|| panic!("{px:?} is outside the picture"));
    [p[0], p[1], p[2]]
}

/// The pixel where the sheet point `sheet` (lying in z = 0) appears.
fn sample(image: &RgbaImage, camera: &Camera, sheet: [f64; 2]) -> [u8; 3] {
    let px = camera.project(DVec2::from(sheet).extend(0.0), SIZE).unwrap_or_else(|| panic!("{sheet:?} behind"));
    pixel_at(image, px)
}

/// The pixel at a fraction of the picture's width and height (from the top left).
fn at_fraction(image: &RgbaImage, fx: f32, fy: f32) -> [u8; 3] {
    pixel_at(image, [fx * image.width as f32, fy * image.height as f32])
}

fn near(actual: [u8; 3], expected: [u8; 3]) -> bool {
    actual.iter().zip(expected).all(|(&a, e)| (i32::from(a) - i32::from(e)).abs() <= COLOR_TOLERANCE)
}

#[track_caller]
fn assert_color(actual: [u8; 3], expected: [u8; 3], what: &str) {
    assert!(near(actual, expected), "{what}: found {actual:?}, expected about {expected:?}");
}

#[test]
fn open_sheet_from_the_top_is_the_front_colour_lit() {
    let doc = document(OPEN_CREASE);
    let scene = scene(&doc);
    let camera = view("top", &scene);
    let image = render(&scene, &Overlays::default(), &camera);
    for p in [[0.5, 0.25], [0.2, 0.8], [0.9, 0.1]] {
        assert_color(sample(&image, &camera, p), FRONT, &format!("sheet {p:?}"));
    }
    // Lit, so a little darker than the paper, never brighter.
    let centre = sample(&image, &camera, [0.5, 0.25]);
    assert!(centre[0] <= FRONT[0] && centre[0] + 20 >= FRONT[0], "{centre:?}");
    assert_color(at_fraction(&image, 0.01, 0.01), TABLE_COLOR, "the table around the sheet");
}

#[test]
fn sheet_folded_in_half_shows_the_flap_back_over_the_bottom_half_and_table_over_the_top() {
    let open = document(OPEN_CREASE);
    let folded = document(HALF_FOLD);
    let (open_scene, folded_scene) = (scene(&open), scene(&folded));
    assert_eq!(view("top", &open_scene), view("top", &folded_scene), "every step is framed as the open sheet");
    let camera = view("top", &folded_scene);
    let image = render(&folded_scene, &Overlays::default(), &camera);
    for p in [[0.5, 0.25], [0.1, 0.1], [0.9, 0.4]] {
        assert_color(sample(&image, &camera, p), BACK, &format!("the flap at {p:?}"));
    }
    for p in [[0.5, 0.75], [0.1, 0.9], [0.9, 0.6]] {
        assert_color(sample(&image, &camera, p), TABLE_COLOR, &format!("the table at {p:?}"));
    }
}

#[test]
fn folded_sheet_from_below_shows_the_bottom_layer_not_the_flap() {
    let doc = document(HALF_FOLD);
    let scene = scene(&doc);
    let camera = view("bottom", &scene);
    let image = render(&scene, &Overlays::default(), &camera);
    // The flap's front faces down but lies above the half that stayed, whose back is what shows from below.
    assert_color(sample(&image, &camera, [0.5, 0.25]), BACK, "the half that stayed, seen from below");
}

#[test]
fn coincident_layers_keep_their_order_in_perspective_close_up() {
    let doc = document(HALF_FOLD);
    let scene = scene(&doc);
    for zoom in [1.0, 30.0] {
        let mut camera = view("iso", &scene);
        camera.orbit(25.0, 60.0);
        camera.target = DVec3::new(0.3, 0.2, 0.0);
        camera.zoom(zoom, [128.0, 128.0], SIZE);
        let image = render(&scene, &Overlays::default(), &camera);
        let bad = [[0.3, 0.2], [0.31, 0.21], [0.29, 0.19]]
            .into_iter()
            .filter(|&p| sample(&image, &camera, p)[1] < 100)
            .collect::<Vec<_>>();
        assert!(bad.is_empty(), "zoom {zoom}: the red face under the flap shows through at {bad:?}");
    }
}

#[test]
fn top_view_is_not_mirrored() {
    let doc = document(CORNER_FOLD);
    let image = render(&scene(&doc), &Overlays::default(), &view("top", &scene(&doc)));
    // Sheet (0, 0) is the bottom left of the picture: that corner is folded away, the others are front up.
    assert_color(at_fraction(&image, 0.1, 0.9), TABLE_COLOR, "bottom left, folded away");
    assert_color(at_fraction(&image, 0.9, 0.9), FRONT, "bottom right");
    assert_color(at_fraction(&image, 0.1, 0.1), FRONT, "top left");
    assert_color(at_fraction(&image, 0.9, 0.1), FRONT, "top right");
    // The flap lies across the crease, its back up: about sheet (0.2, 0.2).
    assert_color(at_fraction(&image, 0.22, 0.78), BACK, "the corner's flap");
}

#[test]
fn bottom_view_shows_the_back_mirrored_left_right() {
    let open = document(OPEN_CREASE);
    let image = render(&scene(&open), &Overlays::default(), &view("bottom", &scene(&open)));
    assert_color(at_fraction(&image, 0.5, 0.5), BACK, "the open sheet from below");
    let corner = document(CORNER_FOLD);
    let image = render(&scene(&corner), &Overlays::default(), &view("bottom", &scene(&corner)));
    // Turned over about the vertical: sheet (0, 0) is now at the bottom right.
    assert_color(at_fraction(&image, 0.9, 0.9), TABLE_COLOR, "bottom right, the folded corner");
    assert_color(at_fraction(&image, 0.1, 0.9), BACK, "bottom left");
    // The flap lies on the front side, above the sheet: from below, the sheet's back hides it.
    assert_color(at_fraction(&image, 0.78, 0.78), BACK, "behind the flap");
}

#[test]
fn overlays_draw_over_the_paper() {
    let doc = document(OPEN_CREASE);
    let scene = scene(&doc);
    let camera = view("top", &scene);
    let overlays =
        Overlays { stroke: Some([DVec3::new(0.1, 0.2, 0.0), DVec3::new(0.9, 0.2, 0.0)]), ..Overlays::default() };
    let image = render(&scene, &overlays, &camera);
    let on_stroke = sample(&image, &camera, [0.5, 0.2]);
    assert!(on_stroke[2] > 200 && on_stroke[0] < 100, "the stroke is blue over the red paper: {on_stroke:?}");
    assert_color(sample(&image, &camera, [0.5, 0.3]), FRONT, "beside the stroke");
}

#[test]
fn highlighted_face_is_tinted_and_others_are_not() {
    let doc = document(OPEN_CREASE);
    let scene = scene(&doc);
    let camera = view("top", &scene);
    let lower = scene.faces.iter().find(|f| f.corners.iter().all(|c| c.y <= 0.5)).map(|f| f.id);
    let overlays = Overlays { highlight_face: lower, ..Overlays::default() };
    let image = render(&scene, &overlays, &camera);
    let tinted = sample(&image, &camera, [0.5, 0.25]);
    let plain = sample(&image, &camera, [0.5, 0.75]);
    assert!(tinted[1] > plain[1] + 30, "the tint adds yellow: {tinted:?} vs {plain:?}");
    assert_color(plain, FRONT, "the other face");
}

#[test]
fn a_target_without_srgb_gets_the_same_colours() {
    let doc = document(HALF_FOLD);
    let scene = scene(&doc);
    let camera = view("top", &scene);
    let srgb = render(&scene, &Overlays::default(), &camera);
    let mut plain = Offscreen::with_format(wgpu::TextureFormat::Rgba8Unorm).unwrap_or_else(|e| panic!("{e}"));
    let encoded = plain.render(&scene, &Overlays::default(), &camera, SIZE).unwrap_or_else(|e| panic!("{e}"));
    // Opaque areas only: translucent lines blend in a different space on such a target, by design.
    for p in [[0.5, 0.25], [0.1, 0.1], [0.5, 0.75], [0.9, 0.9]] {
        let (a, b) = (sample(&srgb, &camera, p), sample(&encoded, &camera, p));
        assert!(a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 2), "at {p:?}: sRGB target {a:?}, shader-encoded {b:?}");
    }
}

// ---- Goldens -------------------------------------------------------------------------------------------------

/// Letter fold (thirds): the top third down, then the bottom third up over it: three layers.
const LETTER_FOLD: &str = r#"{ "op": "crease", "from": [0, 0.6667], "to": [1, 0.6667] },
                             { "op": "crease", "from": [0, 0.3333], "to": [1, 0.3333] },
                             { "op": "fold", "at": [0.5, 0.9], "angle": 180 },
                             { "op": "fold", "at": [0.5, 0.1], "angle": 180 }"#;

/// Looking along +y (from in front of the sheet's bottom edge) at the letter fold's lower crease, zoomed so the
/// paper's thickness spans dozens of pixels.
fn letter_fold_side_close_up(scene: &Scene) -> Camera {
    let mut camera = view("top", scene);
    camera.rotation = glam::DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
    camera.target = DVec3::new(0.5, 0.3333, 0.001);
    camera.zoom = 120.0;
    camera
}

#[test]
fn stacked_layers_show_apart_by_the_thickness_with_the_bend_between() {
    let doc = document(LETTER_FOLD);
    let scene = scene(&doc);
    let camera = letter_fold_side_close_up(&scene);
    let image = render(&scene, &Overlays::default(), &camera);
    let at_height = |z: f64| {
        let px = camera.project(DVec3::new(0.5, 0.3333, z), SIZE).expect("in front of the camera");
        pixel_at(&image, px)
    };
    // The bottom third wraps round the crease from layer 0 (z = 0) up to layer 2 (z = 2t): the strip shows the
    // back (the valley fold's outside), between the layers' dark creases; above and below is the table.
    let t = doc.thickness();
    assert_color(at_height(t), BACK, "the bend halfway up the stack");
    assert_color(at_height(-2.0 * t), TABLE_COLOR, "the table below the stack");
    assert_color(at_height(4.0 * t), TABLE_COLOR, "the table above the stack");
    check_golden("letter_fold_side_close_up", &image);
}

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("golden").join("render")
}

/// Compares with `tests/golden/render/<name>.png`; on failure writes `<name>.new.png` and `<name>.diff.png`
/// beside it. `KAMIORI_UPDATE_GOLDEN=1` writes the golden instead.
fn check_golden(name: &str, image: &RgbaImage) {
    let dir = golden_dir();
    let golden = dir.join(format!("{name}.png"));
    if std::env::var_os("KAMIORI_UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        save_png(image, &golden).unwrap_or_else(|e| panic!("{e}"));
        return;
    }
    let new = dir.join(format!("{name}.new.png"));
    let Ok(expected) = load_png(&golden) else {
        let _ = save_png(image, &new);
        panic!(
            "no golden {}; wrote {}; run with KAMIORI_UPDATE_GOLDEN=1 to accept it",
            golden.display(),
            new.display()
        );
    };
    let (differing, diff) = compare(&expected, image);
    let allowed = (DIFF_BUDGET * f64::from(image.width * image.height)) as usize;
    let diff_path = dir.join(format!("{name}.diff.png"));
    if differing <= allowed {
        // Passing again: what an earlier failure left behind is stale.
        let _ = std::fs::remove_file(&new);
        let _ = std::fs::remove_file(&diff_path);
    } else {
        let _ = save_png(image, &new);
        if let Some(diff) = diff {
            let _ = save_png(&diff, &diff_path);
        }
        panic!(
            "{name}: {differing} pixels differ by more than {PIXEL_THRESHOLD} (budget {allowed}); see {} and {}",
            new.display(),
            diff_path.display()
        );
    }
}

/// How many pixels differ by more than the threshold, and a picture of where (red), when the sizes agree.
fn compare(expected: &RgbaImage, actual: &RgbaImage) -> (usize, Option<RgbaImage>) {
    if (expected.width, expected.height) != (actual.width, actual.height) {
        return (usize::MAX, None);
    }
    let mut differing = 0;
    let mut pixels = Vec::with_capacity(actual.pixels.len());
    for (e, a) in expected.pixels.chunks(4).zip(actual.pixels.chunks(4)) {
        let worst = e.iter().zip(a).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        if worst > PIXEL_THRESHOLD {
            differing += 1;
            pixels.extend_from_slice(&[255, 0, 0, 255]);
        } else {
            let grey = a[0] / 4 + a[1] / 4 + a[2] / 4;
            pixels.extend_from_slice(&[grey, grey, grey, 255]);
        }
    }
    (differing, Some(RgbaImage { width: actual.width, height: actual.height, pixels }))
}

#[test]
fn golden_half_fold_top() {
    let doc = document(HALF_FOLD);
    let scene = scene(&doc);
    check_golden("half_fold_top", &render(&scene, &Overlays::default(), &view("top", &scene)));
}

#[test]
fn golden_half_fold_partway_iso() {
    let doc = document(
        r#"{ "op": "crease", "from": [0, 0.5], "to": [1, 0.5] },
           { "op": "crease", "from": [0.5, 0], "to": [0.5, 1] },
           { "op": "fold", "at": [0.5, 0.9], "angle": 100 }"#,
    );
    let scene = scene(&doc);
    check_golden("half_fold_partway_iso", &render(&scene, &Overlays::default(), &view("iso", &scene)));
}

#[test]
fn golden_corner_fold_bottom() {
    let doc = document(CORNER_FOLD);
    let scene = scene(&doc);
    check_golden("corner_fold_bottom", &render(&scene, &Overlays::default(), &view("bottom", &scene)));
}

#[test]
fn golden_overlays_top() {
    let doc = document(HALF_FOLD);
    let scene = scene(&doc);
    let p = |x: f64, y: f64| DVec3::new(x, y, 0.0);
    let overlays = Overlays {
        stroke: Some([p(0.1, 0.05), p(0.45, 0.45)]),
        cut_preview: vec![[p(0.05, 0.0), p(0.5, 0.5)]],
        snap_markers: vec![p(0.0, 0.0), p(0.5, 0.5), p(1.0, 0.5)],
        highlight_face: Some(FaceId::from_index(0)),
        axis: Some([p(0.0, 0.5), p(1.0, 0.5)]),
        rotation_circle: Some(Circle { centre: p(0.75, 0.5), normal: DVec3::X, radius: 0.3 }),
        pins: vec![p(0.8, 0.2)],
    };
    check_golden("overlays_top", &render(&scene, &overlays, &view("top", &scene)));
}
