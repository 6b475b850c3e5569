#!/bin/sh
# Installs what the test suite needs (as root on Debian 12) and runs every test of the workspace.
# Headless rendering uses Mesa's software Vulkan driver (lavapipe); the window test uses Xvfb.
set -eu
cd "$(dirname "$0")/.."

KAMIORI_PACKAGES="mesa-vulkan-drivers libvulkan1 xvfb xauth imagemagick"
. tools/setup.sh

cargo build --workspace --locked
cargo test --workspace --locked

# ---- The browser build (app/web, issue 6; appended by the web build's owner) ----
# Debian's Chromium, the wasm32 target and wasm-bindgen-cli (app/web/build.sh installs those two), the site, then
# the browser tests with real touches, on WebGPU and on WebGL2. Cold cost on 2 cores: about 12 minutes (wasm-bindgen-cli 4, the wasm
# build 6, Chromium 1, the tests 1); warm: about 3.
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && ! dpkg -s chromium >/dev/null 2>&1; then
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends chromium
fi
sh app/web/build.sh
(cd app/web/tests && npm ci --no-audit --no-fund)
KAMIORI_WEB_BACKENDS="${KAMIORI_WEB_BACKENDS:-webgpu,webgl}" node app/web/tests/run.mjs
