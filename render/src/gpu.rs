//! The wgpu 3D renderer.
