//! The seams to the platform: the clock, files, and starting the event loop. Everything else in the app is
//! platform-free; the browser build (wasm32) swaps in its side here: the clock is the page's, saving a file
//! downloads it, and the event loop is spawned into the page's own (see `web`).

use std::path::Path;

#[cfg(not(target_arch = "wasm32"))]
pub use std::time::Instant;
/// `std::time::Instant` panics on wasm32-unknown-unknown: the page's `performance.now()` stands in.
#[cfg(target_arch = "wasm32")]
pub use web_time::Instant;

use winit::application::ApplicationHandler;
use winit::event_loop::EventLoop;

/// Seconds since the app started.
#[derive(Clone, Copy, Debug)]
pub struct Clock {
    start: Instant,
}

impl Clock {
    pub fn start() -> Self {
        Self { start: Instant::now() }
    }
    pub fn now_s(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }
}

/// Reads a text file; the error names the file.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// In the browser files come in through the file picker and drag-and-drop (`web_files`), never by path.
#[cfg(target_arch = "wasm32")]
pub fn read_text(path: &Path) -> Result<String, String> {
    Err(format!("{}: the browser opens files with the Open button or by dropping them on the page", path.display()))
}

/// Writes a file; the error names the file.
#[cfg(not(target_arch = "wasm32"))]
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// In the browser a saved file is a download named after the path's last part.
#[cfg(target_arch = "wasm32")]
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("kamiori.json");
    crate::web_files::download(name, bytes)
}

/// Makes the event loop and runs `app` on it until the app exits.
/// Returns the app when the loop ends.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_event_loop<A: ApplicationHandler>(make: impl FnOnce(&EventLoop<()>) -> A) -> Result<A, String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window here: {e}"))?;
    let mut app = make(&event_loop);
    event_loop.run_app(&mut app).map_err(|e| format!("the window's event loop failed: {e}"))?;
    Ok(app)
}

/// Makes the event loop and hands `app` to the page's own loop; returns at once (the page keeps it alive).
#[cfg(target_arch = "wasm32")]
pub fn spawn_event_loop<A: ApplicationHandler + 'static>(make: impl FnOnce(&EventLoop<()>) -> A) -> Result<(), String> {
    use winit::platform::web::EventLoopExtWebSys;
    let event_loop = EventLoop::new().map_err(|e| format!("cannot start the app in this page: {e}"))?;
    let app = make(&event_loop);
    event_loop.spawn_app(app);
    Ok(())
}

/// The window's attributes as the platform needs them: in the browser the window is the page's canvas.
#[cfg(not(target_arch = "wasm32"))]
pub fn window_attributes(attributes: winit::window::WindowAttributes) -> winit::window::WindowAttributes {
    attributes
}

/// In the browser the window is the page's `<canvas id="kamiori">`; winit stops the page's own scrolling and
/// zooming on it (prevent_default).
#[cfg(target_arch = "wasm32")]
pub fn window_attributes(mut attributes: winit::window::WindowAttributes) -> winit::window::WindowAttributes {
    use winit::platform::web::WindowAttributesExtWebSys;
    // The page's style sizes the canvas (the whole page); a size here would pin it.
    attributes.inner_size = None;
    attributes.with_canvas(crate::web::canvas()).with_prevent_default(true).with_focusable(true)
}
