//! The browser side of the app (wasm32 only): the start from the page, its query parameters, the canvas, the
//! page's own pen listener (winit 0.30 reports a pen as a mouse and drops its pressure and tilt), the document
//! kept in `localStorage` across reloads, and the test hook `window.kamiori`.
//!
//! Query parameters: `?backend=webgl|webgpu` forces a graphics backend (else WebGPU where the browser has an
//! adapter, WebGL2 otherwise), `?demo=URL` plays a fold script, `?open=URL` opens a file, `?fresh` ignores the
//! stored document. Stored work always comes first: a page opened with `?open=URL` that is reloaded (tablets
//! reload background tabs on their own) restores what was folded, and offers the link's file beside it. The test hook: `window.kamiori.snapshot()` gives the document as fold-script JSON, the
//! camera and a few counters; `window.kamiori.toScreen(x, y, z)` gives a world point's page position (CSS px).

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use glam::DVec3;
use kamiori_core::{Document, PaperSpec, Script, fold_file};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::app_state::{AppState, FileOffer};
use crate::camera_control::ViewCamera;
use crate::demo::DemoPlayer;
use crate::input::{CanvasInput, PointerKind};
use crate::page::FrameLog;
use crate::platform::browser::query;
use crate::platform::{GpuBackend, Instant};
use crate::ui::{FileAction, UiState};
use crate::view::ScreenView;
use crate::web_files::{self, Inbox};
use crate::window::Launch;

/// The `localStorage` key of the document's fold script.
pub const STORAGE_KEY: &str = "kamiori.document";
/// The id of the page's element for errors.
const ERROR_ID: &str = "kamiori-error";
/// The id of the page's "Loading" note.
const LOADING_ID: &str = "kamiori-loading";
/// Frame times kept for the average in the snapshot.
const FRAME_TIMES_KEPT: usize = 120;
/// Frames kept in the pacing log (at 60 a second, the last 20 s).
const FRAME_LOG_KEPT: usize = 1200;
/// Pen pressures kept for the snapshot.
const PEN_PRESSURES_KEPT: usize = 256;

/// Which graphics backend the page asked for.
fn backend_param() -> GpuBackend {
    match query("backend").as_deref() {
        Some("webgl" | "webgl2" | "gl") => GpuBackend::WebGl,
        Some("webgpu") => GpuBackend::WebGpu,
        _ => GpuBackend::Auto,
    }
}

/// Shows an error over the page (and in the console).
pub fn show_error(message: &str) {
    web_sys::console::error_1(&JsValue::from_str(message));
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
    if let Some(el) = doc.get_element_by_id(ERROR_ID) {
        el.set_text_content(Some(message));
        let _ = el.set_attribute("class", "shown");
    }
}

/// Takes the page's "Loading" note away (the first frame is up).
fn hide_loading() {
    if let Some(el) = web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id(LOADING_ID)) {
        el.remove();
    }
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

/// What the page starts with besides the document: a note for the user, a file offered beside it.
#[derive(Default)]
pub struct Start {
    pub note: Option<String>,
    pub offer: Option<FileOffer>,
}

/// Starts the app in the page: reads the query, loads what it names, opens the window on the canvas.
pub fn start() {
    console_error_panic_hook::set_once();
    wasm_bindgen_futures::spawn_local(async {
        let started = match launch().await {
            Ok((launch, start)) => crate::window::run(launch, Some(WebSide::new(start))),
            Err(e) => Err(e),
        };
        if let Err(e) = started {
            show_error(&e);
        }
    });
}

/// What the page starts with, and a note for the user when something it named could not be loaded.
async fn launch() -> Result<(Launch, Start), String> {
    let mut note = None;
    let stored = if query("fresh").is_some() { None } else { stored_document() };
    if let Some(url) = query("demo") {
        match demo_from(&url).await {
            Ok(player) => return Ok((Launch::Demo { player: Box::new(player), screenshot: None }, Start::default())),
            Err(e) => note = Some(format!("The demo could not be played: {e}")),
        }
    } else if let Some(url) = query("open") {
        let linked = document_from(&url).await;
        match (stored, linked) {
            // Work in storage is never opened over: it comes back, and the link's file waits beside it.
            (Some(Ok(kept)), linked) if !kept.steps().is_empty() => {
                let (offer, note) = match linked {
                    Ok(doc) if doc.script().to_json() != kept.script().to_json() => {
                        (Some(FileOffer { name: link_name(&url), doc: Box::new(doc) }), None)
                    }
                    Ok(_) => (None, None),
                    Err(e) => (None, Some(format!("The file could not be opened: {e}"))),
                };
                return Ok((Launch::document(kept), Start { note, offer }));
            }
            (_, Ok(doc)) => return Ok((Launch::document(doc), Start::default())),
            (kept, Err(e)) => {
                note = Some(format!("The file could not be opened: {e}"));
                let doc = stored_or_blank(kept, &mut note)?;
                return Ok((Launch::document(doc), Start { note, offer: None }));
            }
        }
    }
    let doc = stored_or_blank(stored, &mut note)?;
    Ok((Launch::document(doc), Start { note, offer: None }))
}

/// The last part of a link's path: what the user knows the file as.
fn link_name(url: &str) -> String {
    let path = url.split(['?', '#']).next().unwrap_or(url);
    path.rsplit('/').find(|s| !s.is_empty()).unwrap_or(path).to_string()
}

/// The stored document, else a blank sheet (a stored document that cannot be read is said in `note`).
fn stored_or_blank(stored: Option<Result<Document, String>>, note: &mut Option<String>) -> Result<Document, String> {
    Ok(match stored {
        Some(Ok(doc)) => doc,
        other => {
            if let Some(Err(e)) = other {
                *note = Some(format!("The stored document could not be restored: {e}"));
            }
            Document::new(PaperSpec::default()).map_err(|e| e.to_string())?
        }
    })
}

async fn demo_from(url: &str) -> Result<DemoPlayer, String> {
    let text = web_files::fetch_text(url).await?;
    let script = Script::parse(&text).map_err(|e| format!("{url}: {e}"))?;
    DemoPlayer::new(script).map_err(|e| format!("{url}: {e}"))
}

async fn document_from(url: &str) -> Result<Document, String> {
    let text = web_files::fetch_text(url).await?;
    fold_file::read_document(&text).map_err(|e| format!("{url}: {e}"))
}

fn stored_document() -> Option<Result<Document, String>> {
    let text = storage()?.get_item(STORAGE_KEY).ok()??;
    Some(
        Script::parse(&text)
            .map_err(|e| e.to_string())
            .and_then(|s| Document::from_script(&s).map_err(|e| e.to_string())),
    )
}

/// The pen as the page's own listener last saw it.
#[derive(Clone, Copy, Debug, Default)]
struct PenState {
    /// The last pointer event came from a pen.
    is_pen: bool,
    /// Normalised pressure in [0, 1].
    pressure: f64,
    /// Tilt in degrees, x and y (PointerEvent.tiltX/tiltY).
    tilt_deg: [f64; 2],
}

/// What the test hook reads: kept up to date by the window each frame.
#[derive(Default)]
struct Shared {
    script_json: String,
    view: Option<ViewCamera>,
    scale: f64,
    adapter: String,
    frames: u64,
    first_frame_ms: Option<f64>,
    /// The last frames' times, for the tests' pacing checks.
    frame_log: VecDeque<FrameLog>,
    message: Option<String>,
    pen: PenState,
    pen_pressures: VecDeque<f64>,
    demo_done: Option<bool>,
    widgets: Vec<Widget>,
    /// The name of the file offered beside the document, while it is.
    offer: Option<String>,
}

/// A widget that can be tapped, as the last frame laid it out (for the tests' hit targets).
#[derive(Clone, Copy, Debug)]
struct Widget {
    /// The part that can be tapped (clipped by its scroll area), CSS px: min x, min y, max x, max y.
    rect_css: [f32; 4],
    /// The whole widget, CSS px (beyond `rect_css` where a scroll area hides part of it).
    full_css: [f32; 4],
    enabled: bool,
    /// The layer's order: `Background` for the panels, `Middle` for windows and the message bar.
    order: egui::Order,
}

/// Every widget of the last frame that senses a tap, in CSS px (egui points, moved by their layer's transform,
/// times the zoom factor).
fn clickable_widgets(ctx: &egui::Context) -> Vec<Widget> {
    // Between passes the finished one is `prev_pass` (egui swaps them as a pass ends).
    let rects: Vec<egui::WidgetRect> = ctx.viewport(|v| {
        let widgets = &v.prev_pass.widgets;
        let all = widgets.layer_ids().flat_map(|layer| widgets.get_layer(layer));
        all.filter(|w| w.sense.senses_click() && w.visible).copied().collect()
    });
    let zoom = ctx.zoom_factor();
    let css = |r: egui::Rect| [r.min.x * zoom, r.min.y * zoom, r.max.x * zoom, r.max.y * zoom];
    rects
        .into_iter()
        .map(|w| {
            let to_global = ctx.layer_transform_to_global(w.layer_id).unwrap_or_default();
            Widget {
                rect_css: css(to_global * w.interact_rect),
                full_css: css(to_global * w.rect),
                enabled: w.enabled,
                order: w.layer_id.order,
            }
        })
        .collect()
}

/// The window's browser side: the inbox of opened files, the pen, the hook's shared state, the stored document.
pub struct WebSide {
    backend: GpuBackend,
    trace: bool,
    pub inbox: Rc<RefCell<Inbox>>,
    shared: Rc<RefCell<Shared>>,
    note: Option<String>,
    offer: Option<FileOffer>,
    seen_revision: Option<u64>,
    saved_json: Option<String>,
    frame_start: Option<Instant>,
    /// When the frame began on the page's clock (ms).
    frame_start_ms: f64,
}

impl WebSide {
    /// Installs the page's listeners and the test hook. The start's note is said and its offer made on the first
    /// frame.
    pub fn new(start: Start) -> Self {
        let side = Self {
            backend: backend_param(),
            trace: query("trace").is_some(),
            inbox: Rc::default(),
            shared: Rc::default(),
            note: start.note,
            offer: start.offer,
            seen_revision: None,
            saved_json: None,
            frame_start: None,
            frame_start_ms: 0.0,
        };
        if let Err(e) = web_files::listen_for_drops(&side.inbox) {
            show_error(&e);
        }
        listen_to_pens(&side.shared);
        install_hook(&side.shared);
        side
    }

    /// With `?trace`, logs the window's events to the console.
    pub fn trace(&self, event: &winit::event::WindowEvent) {
        if self.trace && !matches!(event, winit::event::WindowEvent::RedrawRequested) {
            web_sys::console::log_1(&JsValue::from_str(&format!("kamiori event: {event:?}")));
        }
    }

    /// Which graphics backend the page asked for (`?backend=`).
    pub fn backend(&self) -> GpuBackend {
        self.backend
    }

    /// Shows the window's failure over the page.
    pub fn show_failure(&self, message: &str) {
        show_error(message);
    }

    /// Wakes the window when a file arrives.
    pub fn set_wake(&self, wake: Box<dyn Fn()>) {
        self.inbox.borrow_mut().wake = Some(wake);
    }

    /// Whether the mouse events winit reports now come from a pen.
    pub fn pen_active(&self) -> bool {
        self.shared.borrow().pen.is_pen
    }

    /// Gives a pen's events the pressure the page saw (winit reports 1).
    pub fn patched(&self, mut input: CanvasInput) -> CanvasInput {
        if let CanvasInput::Pointer(e) = &mut input
            && e.kind == PointerKind::Pen
        {
            let mut shared = self.shared.borrow_mut();
            e.pressure = shared.pen.pressure.clamp(0.0, 1.0);
            if shared.pen_pressures.len() >= PEN_PRESSURES_KEPT {
                shared.pen_pressures.pop_front();
            }
            shared.pen_pressures.push_back(e.pressure);
        }
        input
    }

    /// Before a frame: the panels' zoom for the page's width, opened files.
    /// Returns a document the user opened (it replaces a demo too).
    pub fn before_frame(&mut self, ctx: &egui::Context, state: &mut AppState) -> Option<Document> {
        self.frame_start = Some(Instant::now());
        self.frame_start_ms = page_now_ms();
        if let Some(note) = self.note.take() {
            state.say(note);
        }
        if let Some(offer) = self.offer.take() {
            state.offer = Some(offer);
        }
        // The panels are never zoomed out, not even on a phone: a point is a CSS pixel, so every button stays
        // a 44 px finger target (a phone in landscape keeps a canvas of about half its width). Labels are not
        // selectable: on a tablet a touch that selects text is a touch lost.
        if self.seen_revision.is_none() {
            ctx.all_styles_mut(|s| s.interaction.selectable_labels = false);
        }
        self.shared.borrow_mut().widgets = clickable_widgets(ctx);
        let opened = std::mem::take(&mut self.inbox.borrow_mut().opened);
        let mut doc = None;
        for file in opened {
            let read = file.and_then(|f| {
                let read = fold_file::read_document_with_notes(&f.text);
                read.map(|(d, notes)| (f.name.clone(), d, notes)).map_err(|e| format!("{}: {e}", f.name))
            });
            match read {
                Ok((name, d, notes)) => {
                    state.say(crate::ui::opened_message(&name, &notes));
                    doc = Some(d);
                }
                Err(e) => state.say(e),
            }
        }
        doc
    }

    /// After the panels: "Open" shows the browser's file picker at once (while the tap still counts as the
    /// user's, which the picker needs) instead of the desktop's path window.
    pub fn after_ui(&self, state: &mut AppState, ui: &mut UiState) {
        if ui.file == Some(FileAction::Open) {
            ui.file = None;
            ui.path_text.clear();
            if let Err(e) = web_files::pick_file(&self.inbox) {
                state.say(e);
            }
        }
    }

    /// After a frame: the hook's state (`parts`: the frame's times as the window measured them, in ms), and the
    /// document into `localStorage` when it changed.
    pub fn after_frame(
        &mut self,
        state: &AppState,
        scale: f64,
        adapter: &str,
        demo_done: Option<bool>,
        parts: FrameLog,
    ) {
        let now_ms = page_now_ms();
        let mut shared = self.shared.borrow_mut();
        if self.seen_revision != Some(state.revision) {
            self.seen_revision = Some(state.revision);
            let json = state.doc().script().to_json();
            if self.saved_json.as_deref() != Some(json.as_str()) {
                if let Some(s) = storage() {
                    let _ = s.set_item(STORAGE_KEY, &json);
                }
                self.saved_json = Some(json.clone());
            }
            shared.script_json = json;
        }
        shared.view = Some(state.view);
        shared.scale = scale;
        adapter.clone_into(&mut shared.adapter);
        shared.frames += 1;
        if shared.first_frame_ms.is_none() {
            shared.first_frame_ms = Some(now_ms);
            hide_loading();
        }
        if let Some(start) = self.frame_start.take() {
            let frame_ms = start.elapsed().as_secs_f64() * 1000.0;
            let gap_ms = shared.frame_log.back().map_or(0.0, |f| self.frame_start_ms - f.at_ms);
            if shared.frame_log.len() >= FRAME_LOG_KEPT {
                shared.frame_log.pop_front();
            }
            shared.frame_log.push_back(FrameLog { at_ms: self.frame_start_ms, gap_ms, frame_ms, ..parts });
        }
        shared.message = state.message.as_ref().map(|m| m.text.clone());
        shared.offer = state.offer.as_ref().map(|o| o.name.clone());
        shared.demo_done = demo_done;
    }
}

/// The page's clock, ms.
fn page_now_ms() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map_or(0.0, |p| p.now())
}

/// A capture-phase listener on the page sees each pointer event before winit's own listener on the canvas.
fn listen_to_pens(shared: &Rc<RefCell<Shared>>) {
    let Some(window) = web_sys::window() else { return };
    let shared = shared.clone();
    let listener = Closure::<dyn Fn(web_sys::PointerEvent)>::new(move |e: web_sys::PointerEvent| {
        let mut s = shared.borrow_mut();
        s.pen.is_pen = e.pointer_type() == "pen";
        if s.pen.is_pen {
            s.pen.pressure = f64::from(e.pressure());
            s.pen.tilt_deg = [f64::from(e.tilt_x()), f64::from(e.tilt_y())];
        }
    });
    let options = web_sys::AddEventListenerOptions::new();
    options.set_capture(true);
    options.set_passive(true);
    for kind in ["pointerdown", "pointermove", "pointerup", "pointercancel"] {
        let _ = window.add_event_listener_with_callback_and_add_event_listener_options(
            kind,
            listener.as_ref().unchecked_ref(),
            &options,
        );
    }
    listener.forget();
}

/// `window.kamiori = { snapshot(), toScreen(x, y, z) }`.
fn install_hook(shared: &Rc<RefCell<Shared>>) {
    let Some(window) = web_sys::window() else { return };
    let hook = js_sys::Object::new();
    let for_snapshot = shared.clone();
    let snapshot = Closure::<dyn Fn() -> JsValue>::new(move || {
        let json = snapshot_json(&for_snapshot.borrow());
        js_sys::JSON::parse(&json).unwrap_or(JsValue::NULL)
    });
    let for_screen = shared.clone();
    let to_screen = Closure::<dyn Fn(f64, f64, f64) -> JsValue>::new(move |x: f64, y: f64, z: f64| {
        let s = for_screen.borrow();
        let Some(view) = s.view else { return JsValue::NULL };
        let px = view.project(DVec3::new(x, y, z)) / s.scale.max(f64::MIN_POSITIVE);
        js_sys::Array::of2(&px.x.into(), &px.y.into()).into()
    });
    let _ = js_sys::Reflect::set(&hook, &"snapshot".into(), snapshot.as_ref());
    let _ = js_sys::Reflect::set(&hook, &"toScreen".into(), to_screen.as_ref());
    let _ = js_sys::Reflect::set(&window, &"kamiori".into(), &hook);
    snapshot.forget();
    to_screen.forget();
}

fn snapshot_json(s: &Shared) -> String {
    let script: serde_json::Value = serde_json::from_str(&s.script_json).unwrap_or(serde_json::Value::Null);
    let camera = s.view.map(|v| {
        let c = &v.camera;
        serde_json::json!({
            "target": c.target.to_array(),
            "rotation": c.rotation.to_array(),
            "zoom": c.zoom,
            "projection": format!("{:?}", c.projection),
            "viewport_px": v.viewport_px,
            "free_css": [v.free_px[0].to_array().map(|p| p / s.scale), v.free_px[1].to_array().map(|p| p / s.scale)],
        })
    });
    // The average and the worst of the last frames, from the log.
    let recent: Vec<f64> = s.frame_log.iter().rev().take(FRAME_TIMES_KEPT).map(|f| f.frame_ms).collect();
    let n = recent.len().max(1) as f64;
    serde_json::json!({
        "script": script,
        "camera": camera,
        "adapter": s.adapter,
        "scale": s.scale,
        "frames": s.frames,
        "first_frame_ms": s.first_frame_ms,
        "frame_ms_avg": recent.iter().sum::<f64>() / n,
        "frame_ms_max": recent.iter().copied().fold(0.0, f64::max),
        // [at, gap, frame, input, ui, scene, render] per frame, ms.
        "frame_log": s.frame_log.iter().map(|f| [f.at_ms, f.gap_ms, f.frame_ms, f.input_ms, f.ui_ms, f.scene_ms, f.render_ms]).collect::<Vec<_>>(),
        "message": s.message,
        "pen": { "pressures": s.pen_pressures, "tilt_deg": s.pen.tilt_deg },
        "demo_done": s.demo_done,
        "offer": s.offer,
        "widgets": s.widgets.iter().map(|w| serde_json::json!({
            "rect": w.rect_css, "full": w.full_css, "enabled": w.enabled, "order": format!("{:?}", w.order),
        })).collect::<Vec<_>>(),
    })
    .to_string()
}
