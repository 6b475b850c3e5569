#!/bin/sh
# Runs the app on the built-in kite sample (needs a display; installs Mesa's Vulkan driver and Rust if missing).
# Extra arguments go to kamiori, e.g. `sh tools/demo.sh --screenshot shot.png` saves the last frame and exits.
set -eu
cd "$(dirname "$0")/.."
KAMIORI_PACKAGES="mesa-vulkan-drivers libvulkan1"
. tools/setup.sh
cargo run --release --locked -p kamiori-app -- --demo assets/scripts/kite.json "$@"
