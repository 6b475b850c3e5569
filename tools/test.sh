#!/bin/sh
# Installs what the test suite needs (as root on Debian 12) and runs every test of the workspace.
# Headless rendering uses Mesa's software Vulkan driver (lavapipe); the window test uses Xvfb.
set -eu
cd "$(dirname "$0")/.."

KAMIORI_PACKAGES="mesa-vulkan-drivers libvulkan1 xvfb xauth imagemagick"
. tools/setup.sh

cargo build --workspace --locked
cargo test --workspace --locked
