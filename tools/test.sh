#!/bin/sh
# Installs what the test suite needs (as root on Debian 12) and runs every test of the workspace.
# Headless rendering uses Mesa's software Vulkan driver (lavapipe); the window test uses Xvfb.
set -eu
cd "$(dirname "$0")/.."

if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    missing=""
    for pkg in mesa-vulkan-drivers libvulkan1 xvfb xauth imagemagick ca-certificates curl; do
        dpkg -s "$pkg" >/dev/null 2>&1 || missing="$missing $pkg"
    done
    if [ -n "$missing" ]; then
        apt-get update -q
        # shellcheck disable=SC2086
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
    fi
fi
if ! command -v cargo >/dev/null 2>&1; then
    [ -x "$HOME/.cargo/bin/cargo" ] || curl -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal
    PATH="$HOME/.cargo/bin:$PATH"
fi

# A private runtime dir keeps libwayland quiet when wgpu probes for displays.
XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"
export XDG_RUNTIME_DIR

cargo build --workspace --locked
cargo test --workspace --locked
