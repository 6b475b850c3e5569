//! The seams to the platform: the clock, files, and starting the event loop. Everything else in the app is
//! platform-free, so a web build replaces only this module (files become downloads and uploads there).

use std::path::Path;
use std::time::Instant;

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
pub fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes a file; the error names the file.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Makes the event loop and runs `app` on it until the app exits.
/// Returns the app when the loop ends.
pub fn run_event_loop<A: ApplicationHandler>(make: impl FnOnce(&EventLoop<()>) -> A) -> Result<A, String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window here: {e}"))?;
    let mut app = make(&event_loop);
    event_loop.run_app(&mut app).map_err(|e| format!("the window's event loop failed: {e}"))?;
    Ok(app)
}
