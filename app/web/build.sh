#!/bin/sh
# Builds Kamiori for the browser into $CARGO_TARGET_DIR/web (target/web by default): index.html, the wasm module
# and its JS glue, the manifest and the icons: a static site. From a fresh Debian 12 machine it installs what it
# needs: rustup's wasm32 target and the wasm-bindgen-cli that matches Cargo.lock (skipped when already there).
#
#   sh app/web/build.sh
#   python3 -m http.server -d target/web 8080 --bind 127.0.0.1    # then open http://127.0.0.1:8080/
set -eu
cd "$(dirname "$0")/../.."
PATH="$HOME/.cargo/bin:$PATH"
TARGET_DIR="${CARGO_TARGET_DIR:-target}"
OUT="$TARGET_DIR/web"

if ! command -v cargo >/dev/null 2>&1; then
    curl -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal
fi
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi
# The CLI must be the same version as the wasm-bindgen crate the module was built with.
WB_VERSION=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $WB_VERSION"; then
    echo "build.sh: installing wasm-bindgen-cli $WB_VERSION (about 4 minutes)"
    cargo install wasm-bindgen-cli --version "$WB_VERSION"
fi

# Small and fast: whole-program LTO (cdylib only, see STACK.md) and size-minded optimisation, for this crate's
# build alone (the desktop's release profile is left as it is).
CARGO_PROFILE_RELEASE_LTO="${KAMIORI_WEB_LTO:-true}" \
CARGO_PROFILE_RELEASE_OPT_LEVEL=s \
CARGO_PROFILE_RELEASE_PANIC=abort \
CARGO_PROFILE_RELEASE_CODEGEN_UNITS="${KAMIORI_WEB_CODEGEN_UNITS:-16}" \
    cargo build --release --locked --target wasm32-unknown-unknown -p kamiori-web

mkdir -p "$OUT"
wasm-bindgen --target web --no-typescript --out-dir "$OUT" --out-name kamiori \
    "$TARGET_DIR/wasm32-unknown-unknown/release/kamiori_web.wasm"
cp app/web/index.html app/web/manifest.webmanifest app/web/icons/icon-192.png app/web/icons/icon-512.png "$OUT/"
raw=$(wc -c < "$OUT/kamiori_bg.wasm")
gz=$(gzip -9 -c "$OUT/kamiori_bg.wasm" | wc -c)
echo "build.sh: $OUT ready (kamiori_bg.wasm: $raw bytes, $gz gzipped)"
