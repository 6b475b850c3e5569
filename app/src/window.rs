//! The window: winit events in, the canvas and the egui panels out, drawn with wgpu (the renderer's pass, then
//! egui's over it). Touches that land on the canvas go to the app's own input pipeline and never to egui, so
//! egui's gestures cannot swallow a second finger; touches and clicks on the panels go to egui.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

use glam::DVec2;
use kamiori_core::Document;
use kamiori_render::gpu::{Overlays, Scene, save_png};
use winit::application::ApplicationHandler;
use winit::event::{ElementState, TouchPhase, WindowEvent};
use winit::event_loop::ActiveEventLoop;
use winit::window::{Window, WindowId};

use crate::app_state::AppState;
use crate::autosave::{self, Autosaver};
use crate::demo::DemoPlayer;
use crate::input::PointerTranslator;
use crate::input::{Button, CanvasInput, PointerEvent, PointerId};
use crate::input_script::{Action, InputScript};
use crate::page::{FrameLog, PageSide};
use crate::platform::{self, Clock, GpuBackend, Instant};
use crate::ui::{self, UiCommand, UiState};
use crate::view::ScreenView;
use crate::window_gpu::{FrameContent, Gpu, GpuSetup};

/// The window's first size, in logical pixels.
const WINDOW_SIZE: [f64; 2] = [1200.0, 760.0];
/// After a demo ends, the screenshot waits this long (seconds) so the last frame shows the final state.
const SCREENSHOT_HOLD_S: f64 = 0.3;
/// Pictures exported from the app are this large.
const PICTURE_SIZE: [u32; 2] = [1024, 1024];

/// What the window starts with.
pub enum Launch {
    /// A document, with the file it came from (its autosave goes beside it; an untitled one's to the user's
    /// data folder) and, for tests, input to play.
    Document {
        doc: Box<Document>,
        file: Option<PathBuf>,
        input: Option<Box<InputScript>>,
    },
    Demo {
        player: Box<DemoPlayer>,
        screenshot: Option<PathBuf>,
    },
}

impl Launch {
    /// An untitled document.
    pub fn document(doc: Document) -> Self {
        Launch::Document { doc: Box::new(doc), file: None, input: None }
    }
}

/// Opens the window and runs until it closes; a failure to open or draw comes back as its message. In the
/// browser (`page`) the window is the page's canvas, and this returns at once: the page keeps the app alive, and
/// the start's note and offer come on the first frame.
pub fn run(launch: Launch, page: Option<PageSide>) -> Result<(), String> {
    let app = platform::run_event_loop(|_event_loop| WindowApp::new(launch, page))?;
    match app.and_then(|app| app.failure) {
        Some(message) => Err(message),
        None => Ok(()),
    }
}

struct Demo {
    player: Box<DemoPlayer>,
    screenshot: Option<PathBuf>,
    /// The player's view box the camera framed last.
    framed: Option<(glam::DVec3, glam::DVec3)>,
}

/// Time spent per frame, averaged over a second and printed with `KAMIORI_FRAME_STATS=1`.
#[derive(Default)]
struct FrameStats {
    since: Option<Instant>,
    frames: u32,
    input_s: f64,
    scene_s: f64,
    ui_s: f64,
    render_s: f64,
    faces: usize,
}

/// Seconds a frame's stages took.
#[derive(Clone, Copy)]
struct StageTimes {
    ui_s: f64,
    scene_s: f64,
    render_s: f64,
}

struct WindowApp {
    window: Option<Arc<Window>>,
    /// The GPU while it is set up, then the GPU itself.
    gpu_setup: Option<GpuSetup>,
    gpu: Option<Gpu>,
    egui_ctx: egui::Context,
    egui_state: Option<egui_winit::State>,
    state: AppState,
    ui: UiState,
    translator: PointerTranslator,
    clock: Clock,
    /// Touches down now, and whether each belongs to the canvas (else to egui).
    touch_on_canvas: HashMap<u64, bool>,
    /// Whether the mouse buttons held now were pressed on the canvas.
    mouse_on_canvas: Option<bool>,
    mouse_buttons: u32,
    /// The canvas rectangle the panels leave free, in points.
    free_pt: egui::Rect,
    scene: Option<(u64, Scene)>,
    demo: Option<Demo>,
    failure: Option<String>,
    stats: FrameStats,
    show_stats: bool,
    input_s: f64,
    /// Writes the autosave after each committed change (the desktop's documents; not a demo's).
    autosaver: Option<Autosaver>,
    /// Input played by a test (`--input-script`).
    input_script: Option<Box<InputScript>>,
    /// The browser's side of the window (files, the pen, the test hook, the stored document); never on the
    /// desktop.
    web: Option<PageSide>,
}

impl WindowApp {
    fn new(launch: Launch, page: Option<PageSide>) -> Self {
        let (doc, file, input_script, demo) = match launch {
            Launch::Document { doc, file, input } => (*doc, file, input, None),
            Launch::Demo { player, screenshot } => {
                (player.doc().clone(), None, None, Some(Demo { player, screenshot, framed: None }))
            }
        };
        let free = [DVec2::ZERO, DVec2::new(WINDOW_SIZE[0], WINDOW_SIZE[1])];
        let mut state = AppState::new(doc, [WINDOW_SIZE[0] as u32, WINDOW_SIZE[1] as u32], free);
        // The page keeps its work in the browser's storage (`web`); the desktop in autosave files.
        let autosaver = (demo.is_none() && page.is_none()).then(|| {
            match autosave::find_recovery(file.as_deref(), state.doc()) {
                Ok(recovery) => state.recovery = recovery,
                Err(e) => state.say(format!("An autosave could not be read: {e}")),
            }
            state.file = file;
            Autosaver::new(&state)
        });
        Self {
            window: None,
            gpu_setup: None,
            gpu: None,
            egui_ctx: egui::Context::default(),
            egui_state: None,
            state,
            ui: UiState::default(),
            translator: PointerTranslator::default(),
            clock: Clock::start(),
            touch_on_canvas: HashMap::new(),
            mouse_on_canvas: None,
            mouse_buttons: 0,
            free_pt: egui::Rect::NOTHING,
            scene: None,
            demo,
            failure: None,
            stats: FrameStats::default(),
            show_stats: std::env::var_os("KAMIORI_FRAME_STATS").is_some(),
            input_s: 0.0,
            autosaver,
            input_script,
            web: page,
        }
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let attributes = Window::default_attributes()
            .with_title("Kamiori")
            .with_inner_size(winit::dpi::LogicalSize::new(WINDOW_SIZE[0], WINDOW_SIZE[1]));
        let attributes = platform::window_attributes(attributes);
        let window = Arc::new(event_loop.create_window(attributes).map_err(|e| format!("cannot open a window: {e}"))?);
        if let Some(web) = &self.web {
            let wake = window.clone();
            web.set_wake(Box::new(move || wake.request_redraw()));
        }
        // egui learns the largest texture when the GPU is there (`take_gpu`).
        self.egui_state = Some(egui_winit::State::new(
            self.egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            None,
        ));
        let backend = self.web.as_ref().map_or(GpuBackend::Auto, PageSide::backend);
        self.gpu_setup = Some(GpuSetup::start(window.clone(), event_loop.owned_display_handle(), backend));
        window.request_redraw();
        self.window = Some(window);
        // The desktop's GPU is there now, or its failure ends the start.
        self.take_gpu()?;
        Ok(())
    }

    /// Takes the GPU once its set-up is done (at once on the desktop, a few frames in in the page); whether there
    /// is one to draw with.
    fn take_gpu(&mut self) -> Result<bool, String> {
        if self.gpu.is_none()
            && let Some(gpu) = self.gpu_setup.as_ref().and_then(GpuSetup::take)
        {
            let mut gpu = gpu?;
            if let Some(window) = &self.window {
                let size = window.inner_size();
                gpu.resize(size.width, size.height);
            }
            if let Some(egui_state) = &mut self.egui_state {
                egui_state.set_max_texture_side(gpu.device.limits().max_texture_dimension_2d as usize);
            }
            self.gpu = Some(gpu);
        }
        Ok(self.gpu.is_some())
    }

    /// Whether a point (physical pixels) lies on the canvas and not on an egui panel or window.
    fn canvas_owns(&self, pos_px: DVec2) -> bool {
        let ppp = self.egui_ctx.pixels_per_point();
        let pos = egui::pos2((pos_px.x / f64::from(ppp)) as f32, (pos_px.y / f64::from(ppp)) as f32);
        self.free_pt.contains(pos) && self.egui_ctx.layer_id_at(pos).is_none_or(|l| l.order == egui::Order::Background)
    }

    /// Sends an input event to the canvas or to egui.
    fn route(&mut self, window: &Window, event: &WindowEvent) {
        let now = self.clock.now_s();
        let to_canvas = match event {
            WindowEvent::Touch(t) => {
                let pos = DVec2::new(t.location.x, t.location.y);
                match t.phase {
                    TouchPhase::Started => {
                        let owns = self.canvas_owns(pos);
                        self.touch_on_canvas.insert(t.id, owns);
                        owns
                    }
                    TouchPhase::Moved => self.touch_on_canvas.get(&t.id).copied().unwrap_or(false),
                    TouchPhase::Ended | TouchPhase::Cancelled => self.touch_on_canvas.remove(&t.id).unwrap_or(false),
                }
            }
            WindowEvent::CursorMoved { .. } | WindowEvent::CursorLeft { .. } => {
                // Both hear the cursor: egui for hover, the canvas for drags it owns.
                self.feed_canvas(event, now);
                false
            }
            WindowEvent::MouseInput { state, .. } => {
                let owner = match self.mouse_on_canvas {
                    Some(owner) => owner,
                    None => {
                        let pos = self.translator.mouse_pos_px();
                        self.free_pt != egui::Rect::NOTHING && self.canvas_owns(pos)
                    }
                };
                self.mouse_on_canvas = Some(owner);
                match state {
                    ElementState::Pressed => self.mouse_buttons += 1,
                    ElementState::Released => self.mouse_buttons = self.mouse_buttons.saturating_sub(1),
                }
                if self.mouse_buttons == 0 {
                    self.mouse_on_canvas = None;
                }
                owner
            }
            WindowEvent::MouseWheel { .. } => self.canvas_owns(self.translator.mouse_pos_px()),
            _ => false,
        };
        if to_canvas {
            self.feed_canvas(event, now);
        } else if let Some(egui_state) = &mut self.egui_state {
            let _ = egui_state.on_window_event(window, event);
        }
    }

    fn feed_canvas(&mut self, event: &WindowEvent, now: f64) {
        let start = Instant::now();
        if let Some(web) = &self.web {
            self.translator.mouse_is_pen = web.pen_active();
        }
        for input in self.translator.translate(event, now) {
            let input = self.web.as_ref().map_or(input, |web| web.patched(input));
            self.state.handle(input);
        }
        self.autosave();
        self.input_s += start.elapsed().as_secs_f64();
    }

    /// Writes the autosave if the document changed (a failure is said once per change).
    fn autosave(&mut self) {
        if let Some(saver) = &mut self.autosaver
            && let Err(e) = saver.after_change(&self.state)
        {
            self.state.say(e);
        }
    }

    /// Plays this frame's scripted input (`--input-script`).
    fn play_input(&mut self, event_loop: &ActiveEventLoop, now: f64) {
        let Some(script) = &mut self.input_script else { return };
        for action in script.frame() {
            match action {
                Action::Pointer { id, kind, phase, at } => {
                    let pos_px = self.state.view.project(glam::DVec3::new(at.x, at.y, 0.0));
                    let e = PointerEvent {
                        id: PointerId(id),
                        kind,
                        phase,
                        button: Button::Primary,
                        pos_px,
                        pressure: 0.8,
                        time_s: now,
                    };
                    self.state.handle(CanvasInput::Pointer(e));
                }
                Action::Wait { .. } => {}
                Action::WriteScript(path) => {
                    if let Err(e) = platform::write_atomic(&path, self.state.doc().script().to_json().as_bytes()) {
                        self.state.say(e);
                    }
                }
                Action::Recover { restore } => {
                    ui::apply(&mut self.state, UiCommand::Recover(restore));
                }
                Action::Quit => event_loop.exit(),
            }
            self.autosave();
        }
    }

    /// One frame, in stages: the page's news and the input played since the last frame (a gesture's tools
    /// and its document changes run as events come, in `route`), the panels (egui and the commands they give),
    /// the scene (the model as triangles), drawing (the scene, egui over it, a screenshot or an export's
    /// pictures), and the frame's report. Platform-free: the desktop and the page run the same stages.
    fn frame(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        // The page's GPU comes a little after its first frames: egui waits for it (its first frame carries the
        // font texture, which must reach the GPU).
        if !self.take_gpu()? {
            return Ok(());
        }
        if let Some(web) = &mut self.web
            && let Some(doc) = web.before_frame(&self.egui_ctx, &mut self.state)
        {
            self.demo = None;
            self.state.replace_document(doc);
        }
        self.play_input(event_loop, self.clock.now_s());
        let Some(window) = self.window.clone() else { return Ok(()) };
        // A window of no size (the page's canvas before the page is laid out, a minimised window) has nothing to
        // show: egui would lay the panels out against its default 10000-point screen, and the page's tests would
        // read those places. Its `Resized` asks for the next frame.
        let size = window.inner_size();
        if size.width == 0 || size.height == 0 {
            return Ok(());
        }
        let now = self.clock.now_s();

        let ui_start = Instant::now();
        self.advance_demo(now);
        let Some(panels) = self.panels(&window) else { return Ok(()) };
        let ui_s = ui_start.elapsed().as_secs_f64();

        let scene_start = Instant::now();
        let (scene, overlays) = self.scene(now);
        let scene_s = scene_start.elapsed().as_secs_f64();

        let render_start = Instant::now();
        let drawn = self.draw(event_loop, &window, panels, &scene, &overlays, now);
        let render_s = render_start.elapsed().as_secs_f64();

        self.report(&window, StageTimes { ui_s, scene_s, render_s }, scene.faces.len());
        self.scene = Some((self.state.revision, scene));
        drawn
    }

    /// The demo's player moves on to `now`; the app's document follows it.
    fn advance_demo(&mut self, now: f64) {
        let Some(demo) = &mut self.demo else { return };
        let before = demo.player.progress();
        demo.player.advance(now);
        if demo.player.progress() != before {
            self.state.follow_document(demo.player.doc());
            if let Some(e) = demo.player.error() {
                self.state.say(format!("The demo stopped: {e}"));
            }
        }
        // The view keeps the paper framed, where it is and where the op being shown takes it.
        if let Some((lo, hi)) = demo.player.view_box()
            && demo.framed != Some((lo, hi))
        {
            demo.framed = Some((lo, hi));
            self.state.keep_framed(lo, hi);
        }
    }

    /// The panels' stage: egui lays the panels out and their commands apply to the app (a picture export
    /// starts); the canvas learns the room the panels leave. Returns what egui draws.
    fn panels(&mut self, window: &Window) -> Option<egui::FullOutput> {
        let (egui_state, gpu) = (self.egui_state.as_mut()?, self.gpu.as_ref()?);
        let caption = self.demo.as_ref().and_then(|d| d.player.caption());
        let raw = egui_state.take_egui_input(window);
        let mut commands = Vec::new();
        let mut free = egui::Rect::NOTHING;
        let (state, ui_state) = (&self.state, &mut self.ui);
        let mut output = self.egui_ctx.run_ui(raw, |ui| {
            let (c, f) = ui::build(ui, state, ui_state, caption.as_deref());
            commands = c;
            free = f;
        });
        egui_state.handle_platform_output(window, std::mem::take(&mut output.platform_output));
        // egui asks for another frame at once when it needs one (a window's first, sizing pass is invisible):
        // after a tap nothing else would wake the window.
        if output.viewport_output.get(&egui::ViewportId::ROOT).is_some_and(|v| v.repaint_delay.is_zero()) {
            window.request_redraw();
        }
        let size = [gpu.config.width, gpu.config.height];
        let ppp = output.pixels_per_point;
        let free_px = [
            DVec2::new(f64::from(free.min.x * ppp), f64::from(free.min.y * ppp)),
            DVec2::new(f64::from(free.max.x * ppp), f64::from(free.max.y * ppp)),
        ];
        if let Some(web) = &self.web {
            web.after_ui(&mut self.state, &mut self.ui);
        }
        let mut picture = None;
        for c in commands {
            picture = ui::apply(&mut self.state, c).or(picture);
        }
        if let Some(path) = picture {
            self.start_picture(&path);
        }
        self.autosave();
        self.free_pt = free;
        self.state.resize(size, free_px);
        Some(output)
    }

    /// The scene's stage: the model shown now (the demo's, or the app's with its preview) as the renderer's
    /// triangles, made again only when it changed; the overlays over it.
    fn scene(&mut self, now: f64) -> (Scene, Overlays) {
        if let Some(demo) = &self.demo {
            let model = demo.player.display_model(now);
            let overlays = Overlays { axis: demo.player.axis(), ..Overlays::default() };
            return (Scene::from_model(&model, demo.player.doc().paper(), demo.player.doc().thickness()), overlays);
        }
        let scene = match self.scene.take() {
            Some((revision, scene)) if revision == self.state.revision => scene,
            _ => Scene::from_model(&self.state.display_model(), self.state.paper(), self.state.doc().thickness()),
        };
        (scene, self.state.overlays())
    }

    /// The drawing stage: the scene, egui's panels over it, and presents the frame; then a demo's screenshot when
    /// it is due (which ends the app) and the pictures an export asks the window for.
    fn draw(
        &mut self,
        event_loop: &ActiveEventLoop,
        window: &Window,
        panels: egui::FullOutput,
        scene: &Scene,
        overlays: &Overlays,
        now: f64,
    ) -> Result<(), String> {
        // egui's texture changes are applied here, or cleared unapplied without a GPU (the frame is lost).
        let mut textures = panels.textures_delta;
        let Some(gpu) = &mut self.gpu else {
            textures.clear();
            return Ok(());
        };
        let size = [gpu.config.width, gpu.config.height];
        let ppp = panels.pixels_per_point;
        let jobs = self.egui_ctx.tessellate(panels.shapes, ppp);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                gpu.egui_renderer.update_texture(&gpu.device, &gpu.queue, *id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor { size_in_pixels: size, pixels_per_point: ppp };
        gpu.renderer.pixels_per_point = ppp;
        let camera = self.state.view.camera;
        let content = FrameContent { scene, overlays, camera: &camera, egui: Some((&jobs, &screen)) };
        match gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame) | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => {
                let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
                gpu.draw(&view, size, &content);
                window.pre_present_notify();
                gpu.queue.present(frame);
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                gpu.surface.configure(&gpu.device, &gpu.config)
            }
            _ => {}
        }
        let shot = self.demo.as_ref().and_then(|d| {
            let due = d.player.done_at_s().is_some_and(|t| now >= t + SCREENSHOT_HOLD_S);
            d.screenshot.clone().filter(|_| due)
        });
        let mut shot_result = Ok(());
        if let Some(path) = shot {
            shot_result = gpu
                .capture(size, &content)
                .and_then(|image| save_png(&image, &path).map_err(|e| e.to_string()).map(|()| image))
                .map(|image| {
                    eprintln!(
                        "kamiori: saved {} ({}x{}, {})",
                        path.display(),
                        image.width,
                        image.height,
                        gpu.adapter_name
                    );
                });
            event_loop.exit();
        }
        // An export the window draws (a picture; an animation in the browser): a picture a frame, each read back
        // on a later one.
        if let Some(job) = &mut self.state.export
            && job.wants_frames()
        {
            let (device, screen_ppp) = (gpu.device.clone(), gpu.renderer.pixels_per_point);
            job.draw_frames(&device, &mut |request| {
                gpu.renderer.pixels_per_point = crate::cmd_render::line_scale(request.size);
                let overlays = Overlays::default();
                let picture =
                    FrameContent { scene: &request.scene, overlays: &overlays, camera: &request.camera, egui: None };
                let texture = gpu.draw_to_texture(request.size, &picture);
                kamiori_render::gpu::PendingReadback::start(&gpu.device, &gpu.queue, &texture)
            });
            gpu.renderer.pixels_per_point = screen_ppp;
        }
        for id in &textures.free {
            gpu.egui_renderer.free_texture(id);
        }
        textures.clear();
        shot_result
    }

    /// The report's stage: the frame's times to the page's log (and `KAMIORI_FRAME_STATS`).
    fn report(&mut self, window: &Window, times: StageTimes, faces: usize) {
        if let Some(web) = &mut self.web {
            let done = self.demo.as_ref().map(|d| d.player.done_at_s().is_some());
            let ms = |s: f64| s * 1000.0;
            let parts = FrameLog {
                input_ms: ms(self.input_s),
                ui_ms: ms(times.ui_s),
                scene_ms: ms(times.scene_s),
                render_ms: ms(times.render_s),
                ..FrameLog::default()
            };
            let adapter = self.gpu.as_ref().map_or("", |gpu| gpu.adapter_name.as_str());
            web.after_frame(&self.state, window.scale_factor(), adapter, done, parts);
        }
        self.record(times, faces);
    }

    fn record(&mut self, times: StageTimes, faces: usize) {
        let s = &mut self.stats;
        s.frames += 1;
        s.input_s += std::mem::take(&mut self.input_s);
        s.ui_s += times.ui_s;
        s.scene_s += times.scene_s;
        s.render_s += times.render_s;
        s.faces = faces;
        let since = *s.since.get_or_insert_with(Instant::now);
        let elapsed = since.elapsed().as_secs_f64();
        if elapsed >= 1.0 {
            if self.show_stats {
                let n = f64::from(s.frames);
                let ms = |x: f64| 1000.0 * x / n;
                eprintln!(
                    "kamiori frame: {:.1} fps, {:.2} ms/frame: input+tools {:.2}, ui {:.2}, scene {:.2}, render+present {:.2} ({} faces)",
                    n / elapsed,
                    1000.0 * elapsed / n,
                    ms(s.input_s),
                    ms(s.ui_s),
                    ms(s.scene_s),
                    ms(s.render_s),
                    s.faces
                );
            }
            *s = FrameStats { since: Some(Instant::now()), ..FrameStats::default() };
        }
    }
}

impl ApplicationHandler for WindowApp {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.failure.is_some() {
            event_loop.exit();
            return;
        }
        if self.window.is_none()
            && let Err(e) = self.open(event_loop)
        {
            self.fail(event_loop, e);
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        if let Some(web) = &self.web {
            web.trace(&event);
        }
        let Some(window) = self.window.clone() else { return };
        match &event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(gpu) = &mut self.gpu {
                    gpu.resize(size.width, size.height);
                }
                if let Some(s) = &mut self.egui_state {
                    let _ = s.on_window_event(&window, &event);
                }
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.frame(event_loop) {
                    self.fail(event_loop, e);
                }
            }
            _ => self.route(&window, &event),
        }
        window.request_redraw_if(self.needs_redraw(&event));
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        let animating = self.demo.as_ref().is_some_and(|d| d.player.done_at_s().is_none() || d.screenshot.is_some())
            || self.input_script.as_ref().is_some_and(|s| !s.done());
        // A picture an export has the window draw is asked for on each frame, until it is back from the GPU.
        let animating = animating || self.state.export.as_ref().is_some_and(crate::export_job::ExportJob::wants_frames);
        if let Some(window) = &self.window
            && (animating || self.state.busy() || self.show_stats)
        {
            window.request_redraw();
        }
    }
}

impl WindowApp {
    /// Ends the app on a failure to open or draw: `run` returns it (the page shows it).
    fn fail(&mut self, event_loop: &ActiveEventLoop, message: String) {
        if let Some(web) = &self.web {
            web.show_failure(&message);
        }
        self.failure = Some(message);
        event_loop.exit();
    }

    /// Starts exporting a picture of the model to `path`: the view's direction, framed to the whole sheet, at
    /// [`PICTURE_SIZE`]; the window draws it on the next frame and writes it once it is back from the GPU.
    fn start_picture(&mut self, path: &std::path::Path) {
        if self.state.export.is_some() {
            self.state.say("An export is running: wait for it or cancel it.");
            return;
        }
        let doc = self.state.doc();
        let scene = Scene::from_model(doc.model(), self.state.paper(), doc.thickness());
        let mut cam = self.state.view;
        cam.viewport_px = PICTURE_SIZE;
        cam.free_px = [DVec2::ZERO, DVec2::new(f64::from(PICTURE_SIZE[0]), f64::from(PICTURE_SIZE[1]))];
        let (min, max) = crate::app_state::sheet_box(doc);
        cam.frame(crate::camera_control::NamedView::Top, min, max);
        cam.camera.rotation = self.state.view.camera.rotation;
        cam.camera.projection = self.state.view.camera.projection;
        let request = crate::animation_file::FrameRequest { scene, camera: cam.camera, size: PICTURE_SIZE };
        self.state.export = Some(crate::export_job::ExportJob::start_picture(path, request));
    }

    fn needs_redraw(&self, event: &WindowEvent) -> bool {
        !matches!(event, WindowEvent::RedrawRequested)
    }
}

/// `request_redraw` when a condition holds.
trait RedrawIf {
    fn request_redraw_if(&self, yes: bool);
}

impl RedrawIf for Window {
    fn request_redraw_if(&self, yes: bool) {
        if yes {
            self.request_redraw();
        }
    }
}
