//! Kamiori's app: the tablet UI and the command line, shared by the desktop binary (`src/main.rs`) and the
//! browser build (`app/web`, which calls [`web::start`] on wasm32).
//!
//! The app's pipeline, one module per arrow: `input::pointer` (winit events -> `PointerEvent`) ->
//! `input::gesture` (`GestureRecognizer` -> `Gesture`) -> `tools` (a gesture -> preview and ops) ->
//! `app_state` (ops -> `Document::apply`, one gesture = one undo step) -> `window` (the scene and the egui
//! panels, drawn with wgpu). Platform things (files, the autosave's files, clock, the event loop's start) live in
//! `platform`, which imports from no other module (its browser half is `platform::browser`); the browser's app
//! side is `web` (wasm32 only). `autosave` writes the history after each committed change and offers it back.

pub mod animation;
pub mod animation_file;
mod annotate;
mod app_state;
pub mod autosave;
mod camera_control;
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod cmd_animate;
pub mod cmd_cp;
pub mod cmd_diagrams;
pub mod cmd_export;
pub mod cmd_render;
pub mod demo;
pub mod export_job;
mod input;
pub mod input_script;
#[cfg(test)]
mod monkey_tests;
pub mod page;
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
mod window_gpu;
