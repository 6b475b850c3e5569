//! The window's page: what the browser adds around the window's events and frames (opened files, the pen's
//! pressure, the test hook, the stored document; see [`crate::web`]). The desktop has no page: there
//! [`PageSide`] cannot be made, so the window's calls to it are written once, without `cfg`, and never run.

#[cfg(target_arch = "wasm32")]
pub use crate::web::WebSide as PageSide;

/// One frame's times in ms: when it began (the page's clock), since the frame before began, and its parts:
/// the input handled since the frame before (a fold that lands runs there), the panels, the scene, drawing.
#[derive(Clone, Copy, Debug, Default)]
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code, reason = "read by the page's test hook"))]
pub struct FrameLog {
    pub at_ms: f64,
    pub gap_ms: f64,
    pub frame_ms: f64,
    pub input_ms: f64,
    pub ui_ms: f64,
    pub scene_ms: f64,
    pub render_ms: f64,
}

/// The desktop's page: none (no value of it exists).
#[cfg(not(target_arch = "wasm32"))]
pub enum PageSide {}

#[cfg(not(target_arch = "wasm32"))]
mod desktop {
    use super::{FrameLog, PageSide};
    use crate::app_state::AppState;
    use crate::input::CanvasInput;
    use crate::platform::GpuBackend;
    use crate::ui::UiState;

    /// The browser side's calls, for a type with no values: each body is unreachable.
    impl PageSide {
        pub fn backend(&self) -> GpuBackend {
            match *self {}
        }
        pub fn show_failure(&self, _message: &str) {
            match *self {}
        }
        pub fn set_wake(&self, _wake: Box<dyn Fn()>) {
            match *self {}
        }
        pub fn trace(&self, _event: &winit::event::WindowEvent) {
            match *self {}
        }
        pub fn pen_active(&self) -> bool {
            match *self {}
        }
        pub fn patched(&self, _input: CanvasInput) -> CanvasInput {
            match *self {}
        }
        pub fn before_frame(&mut self, _ctx: &egui::Context, _state: &mut AppState) -> Option<kamiori_core::Document> {
            match *self {}
        }
        pub fn after_ui(&self, _state: &mut AppState, _ui: &mut UiState) {
            match *self {}
        }
        pub fn after_frame(
            &mut self,
            _state: &AppState,
            _scale: f64,
            _adapter: &str,
            _demo_done: Option<bool>,
            _parts: FrameLog,
        ) {
            match *self {}
        }
    }
}
