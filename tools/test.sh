#!/bin/sh
# Installs what the test suite needs (as root on Debian 12: Debian packages, Rust, Node.js >= 20, the wasm tools)
# and runs every test of the workspace, then the browser tests.
# Headless rendering uses Mesa's software Vulkan driver (lavapipe); the window test uses Xvfb.
set -eu
cd "$(dirname "$0")/.."

KAMIORI_PACKAGES="mesa-vulkan-drivers libvulkan1 xvfb xauth imagemagick poppler-utils"
. tools/setup.sh

cargo build --workspace --locked
cargo test --workspace --locked

# ---- The browser build (app/web, issue 6; appended by the web build's owner) ----
# Debian's Chromium, the wasm32 target and wasm-bindgen-cli (app/web/build.sh installs those two), the site, then
# the browser tests with real touches, on WebGPU and on WebGL2. Measured on 2 cores (2026-12-25, a clean clone,
# packages already installed): the whole of this script 25-27 minutes, of which this part (the outside checks,
# the wasm build, 32 browser tests) 12-15; a first install adds wasm-bindgen-cli (about 4) and Chromium (about 1).
KAMIORI_PACKAGES="chromium"
command -v npm >/dev/null 2>&1 || KAMIORI_PACKAGES="$KAMIORI_PACKAGES nodejs npm"
. tools/setup.sh
# playwright-core needs Node.js 20 or later. Debian 12's own nodejs is 18: then Node.js 20 comes from the npm
# registry (the official binaries, published as node-linux-<arch>) into a cache outside the checkout.
node_major() { node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0; }
if [ "$(node_major)" -lt 20 ]; then
    case "$(uname -m)" in
        x86_64) node_arch=x64 ;;
        aarch64) node_arch=arm64 ;;
        *) node_arch=unknown ;;
    esac
    node_dir="${XDG_CACHE_HOME:-$HOME/.cache}/kamiori/node20"
    [ -x "$node_dir/node_modules/node-linux-$node_arch/bin/node" ] ||
        npm install --no-audit --no-fund --prefix "$node_dir" "node-linux-$node_arch@20.20.2"
    PATH="$node_dir/node_modules/node-linux-$node_arch/bin:$PATH"
    export PATH
fi
if [ "$(node_major)" -lt 20 ]; then
    echo "tools/test.sh: the browser tests need Node.js >= 20 (found $(node_major)); install it and rerun" >&2
    exit 1
fi
# The independent check of the flat-state layer solver: Rabbit Ear's (npm rabbit-ear 0.9.32) layer solver counts
# the states of the models ours solves and finds our order among them (skipped by the cargo test run above until
# the package is installed here).
(cd tests/rabbit-ear && npm ci --no-audit --no-fund)
cargo test --locked -p kamiori-core --test flat_rabbit_ear -- --nocapture
# The same package checks what `kamiori fold` writes from the FOLD files alone (tests/tests/fold_output.rs).
cargo test --locked -p kamiori-tests --test fold_output -- --nocapture
# Khronos's glTF validator (npm gltf-validator) over the .glb files we write (tests/tests/glb_validator.rs).
(cd tests/gltf-validator && npm ci --no-audit --no-fund)
cargo test --locked -p kamiori-tests --test glb_validator -- --nocapture
sh app/web/build.sh
(cd app/web/tests && npm ci --no-audit --no-fund)
KAMIORI_WEB_BACKENDS="${KAMIORI_WEB_BACKENDS:-webgpu,webgl}" node app/web/tests/run.mjs
