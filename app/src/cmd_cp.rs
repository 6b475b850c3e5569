//! `kamiori cp`: crease-pattern images.

use crate::cli::{CpArgs, Failure};

pub fn run(_args: &CpArgs) -> Result<(), Failure> {
    Err(Failure::Internal("`kamiori cp` is not built yet".into()))
}
