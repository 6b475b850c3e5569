//! The seams to the platform: the clock, files (the autosave among them), starting the event loop, the GPU's
//! instance and waiting for asynchronous work. Everything else in the app is platform-free; the browser build
//! (wasm32) swaps in its side here ([`browser`]): the clock is the page's, saving a file downloads it, the event
//! loop is spawned into the page's own, and asynchronous work runs in the page's time instead of being waited for.
//! This module imports from no other module of the app: `window` and `web` build on it, never the other way.

#[cfg(target_arch = "wasm32")]
pub mod browser;

use std::path::{Path, PathBuf};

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

/// The samples per pixel asked for the live view, overriding the choice by the GPU (see
/// `window::live_view_samples`): `KAMIORI_MSAA=1` or `4` on the desktop, `?msaa=1` or `4` in the page.
#[cfg(not(target_arch = "wasm32"))]
pub fn asked_msaa() -> Option<u32> {
    std::env::var("KAMIORI_MSAA").ok()?.trim().parse().ok()
}

/// The samples per pixel asked for the live view by the page's address (`?msaa=1` or `4`).
#[cfg(target_arch = "wasm32")]
pub fn asked_msaa() -> Option<u32> {
    browser::query("msaa")?.trim().parse().ok()
}

/// Reads a text file; the error names the file. A file over [`MAX_FILE_BYTES`] is refused before it is read.
///
/// [`MAX_FILE_BYTES`]: kamiori_core::limits::MAX_FILE_BYTES
#[cfg(not(target_arch = "wasm32"))]
pub fn read_text(path: &Path) -> Result<String, String> {
    use kamiori_core::limits::{MAX_FILE_BYTES, check};
    let named = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let len = std::fs::metadata(path).map_err(|e| named(&e))?.len();
    check("bytes", usize::try_from(len).unwrap_or(usize::MAX), MAX_FILE_BYTES)
        .map_err(|e| named(&format!("the file is {e}")))?;
    std::fs::read_to_string(path).map_err(|e| named(&e))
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
    browser::download(name, bytes)
}

/// The file name an autosave gets: hidden, beside the document, named after it.
#[cfg(not(target_arch = "wasm32"))]
const AUTOSAVE_SUFFIX: &str = ".kamiori-autosave.json";
/// The autosave of a document that has no file yet, in the user's data folder.
#[cfg(not(target_arch = "wasm32"))]
const UNTITLED_AUTOSAVE: &str = "untitled.kamiori-autosave.json";

/// Where the autosave of a document lives: beside its file (`dir/.NAME.kamiori-autosave.json`), or for an
/// untitled one in the user's data folder (`$XDG_DATA_HOME/kamiori/`, else `~/.local/share/kamiori/`).
/// None when there is no such folder (no home) or in the browser, which keeps its work in `localStorage`.
#[cfg(not(target_arch = "wasm32"))]
pub fn autosave_path(file: Option<&Path>) -> Option<PathBuf> {
    match file {
        Some(file) => {
            let name = file.file_name()?.to_string_lossy();
            Some(file.with_file_name(format!(".{name}{AUTOSAVE_SUFFIX}")))
        }
        None => Some(data_dir()?.join(UNTITLED_AUTOSAVE)),
    }
}

#[cfg(target_arch = "wasm32")]
pub fn autosave_path(_file: Option<&Path>) -> Option<PathBuf> {
    None
}

/// The user's data folder for Kamiori (XDG base directories).
#[cfg(not(target_arch = "wasm32"))]
fn data_dir() -> Option<PathBuf> {
    let absolute = |v: std::ffi::OsString| Some(PathBuf::from(v)).filter(|p| p.is_absolute());
    let base = std::env::var_os("XDG_DATA_HOME")
        .and_then(absolute)
        .or_else(|| std::env::var_os("HOME").and_then(absolute).map(|h| h.join(".local").join("share")))?;
    Some(base.join("kamiori"))
}

/// Writes a file so that a crash at any moment leaves either the old file or the new one whole: the bytes go
/// to a temporary file beside it, are flushed to the disk, and the temporary file is renamed over the target
/// (then the folder is flushed, so the rename itself survives a power cut). Makes the folder if it is missing.
#[cfg(not(target_arch = "wasm32"))]
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    use std::io::Write;
    let fail = |e: std::io::Error| format!("{}: {e}", path.display());
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(fail)?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let temp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let written = (|| {
        let mut f = std::fs::File::create(&temp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&temp, path)
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&temp);
        return Err(fail(e));
    }
    // Flushing the folder makes the rename durable; a file system that cannot do it still has the file.
    if let Ok(d) = std::fs::File::open(&dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

#[cfg(target_arch = "wasm32")]
pub fn write_atomic(path: &Path, _bytes: &[u8]) -> Result<(), String> {
    Err(format!("{}: the browser keeps its work in its own storage", path.display()))
}

/// When a file was last changed, if it exists.
#[cfg(not(target_arch = "wasm32"))]
pub fn modified(path: &Path) -> Option<std::time::SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

#[cfg(target_arch = "wasm32")]
pub fn modified(_path: &Path) -> Option<std::time::SystemTime> {
    None
}

/// Removes a file; a file already gone is no error.
#[cfg(not(target_arch = "wasm32"))]
pub fn remove_file(path: &Path) -> Result<(), String> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(format!("{}: {e}", path.display())),
        _ => Ok(()),
    }
}

#[cfg(target_arch = "wasm32")]
pub fn remove_file(_path: &Path) -> Result<(), String> {
    Ok(())
}

/// Makes the event loop and runs `app` on it until the app exits; returns the app when the loop ends.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_event_loop<A: ApplicationHandler + 'static>(
    make: impl FnOnce(&EventLoop<()>) -> A,
) -> Result<Option<A>, String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window here: {e}"))?;
    let mut app = make(&event_loop);
    event_loop.run_app(&mut app).map_err(|e| format!("the window's event loop failed: {e}"))?;
    Ok(Some(app))
}

/// In the page: makes the event loop and hands `app` to the page's own loop; returns at once, with no app (the
/// page keeps it alive).
#[cfg(target_arch = "wasm32")]
pub fn run_event_loop<A: ApplicationHandler + 'static>(
    make: impl FnOnce(&EventLoop<()>) -> A,
) -> Result<Option<A>, String> {
    use winit::platform::web::EventLoopExtWebSys;
    let event_loop = EventLoop::new().map_err(|e| format!("cannot start the app in this page: {e}"))?;
    let app = make(&event_loop);
    event_loop.spawn_app(app);
    Ok(None)
}

/// Runs asynchronous work (a GPU's set-up): the desktop waits for it here; the page cannot wait, and runs it in
/// its own time (the work says when it is done, e.g. by asking for a frame).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_task(task: impl std::future::Future<Output = ()> + 'static) {
    pollster::block_on(task);
}

#[cfg(target_arch = "wasm32")]
pub fn run_task(task: impl std::future::Future<Output = ()> + 'static) {
    wasm_bindgen_futures::spawn_local(task);
}

/// Which graphics API the window's GPU is asked on (the page's `?backend=`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GpuBackend {
    /// The desktop's wgpu picks by its environment (`WGPU_BACKEND`); the page takes WebGPU where the browser gives
    /// an adapter, WebGL2 otherwise.
    Auto,
    WebGl,
    WebGpu,
}

/// The wgpu instance the window's GPU comes from. The desktop has only [`GpuBackend::Auto`].
#[cfg(not(target_arch = "wasm32"))]
pub async fn gpu_instance(_backend: GpuBackend, display: winit::event_loop::OwnedDisplayHandle) -> wgpu::Instance {
    wgpu::Instance::new(wgpu::InstanceDescriptor::new_with_display_handle_from_env(Box::new(display)))
}

/// The page's instance: WebGPU only where the browser really gives an adapter (else `Auto` falls back to WebGL2).
#[cfg(target_arch = "wasm32")]
pub async fn gpu_instance(backend: GpuBackend, display: winit::event_loop::OwnedDisplayHandle) -> wgpu::Instance {
    let mut desc = wgpu::InstanceDescriptor::new_with_display_handle(Box::new(display));
    desc.backends = match backend {
        GpuBackend::Auto => wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL,
        GpuBackend::WebGl => wgpu::Backends::GL,
        GpuBackend::WebGpu => wgpu::Backends::BROWSER_WEBGPU,
    };
    wgpu::util::new_instance_with_webgpu_detection(desc).await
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
    attributes.with_canvas(browser::canvas()).with_prevent_default(true).with_focusable(true)
}
