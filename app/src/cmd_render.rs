//! `kamiori render`: 3D pictures, wgpu offscreen.

use crate::cli::{Failure, RenderArgs};

pub fn run(_args: &RenderArgs) -> Result<(), Failure> {
    Err(Failure::Internal(
        "`kamiori render` is not built yet".into(),
    ))
}
