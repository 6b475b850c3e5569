//! Kamiori's app: the tablet UI and the command line, shared by the desktop binary (`src/main.rs`) and the
//! browser build (`app/web`, which calls [`web::start`] on wasm32).
//!
//! The app's pipeline, one module per arrow: `input::pointer` (winit events -> `PointerEvent`) ->
//! `input::gesture` (`GestureRecognizer` -> `Gesture`) -> `tools` (a gesture -> preview and ops) ->
//! `app_state` (ops -> `Document::apply`, one gesture = one undo step) -> `window` (the scene and the egui
//! panels, drawn with wgpu). Platform things (files, clock, the event loop's start) live in `platform`, with a
//! browser side in `web` (wasm32 only).

pub mod animation;
mod app_state;
mod camera_control;
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod cmd_animate;
pub mod cmd_cp;
pub mod cmd_diagrams;
pub mod cmd_render;
pub mod demo;
mod input;
pub mod platform;
#[cfg(test)]
mod scripted_tests;
mod tools;
mod ui;
mod view;
#[cfg(target_arch = "wasm32")]
pub mod web;
#[cfg(target_arch = "wasm32")]
mod web_files;
pub mod window;
