#!/usr/bin/env bash
# Runs Kamiori's cargo-fuzz targets (fuzz/): `tools/fuzz.sh TARGET SECONDS`, or `tools/fuzz.sh all SECONDS` for
# each in turn (default: all, 60 s each). Installs cargo-fuzz when it is missing; needs the nightly toolchain.
# Each target's corpus (fuzz/corpus/TARGET, kept between runs, ignored by git) is seeded from the corpus of real
# crease patterns (../shared/corpus), the sample scripts (assets/scripts) and the contract scripts
# (tests/fixtures/v2-scripts). Crashes land in fuzz/artifacts/TARGET; the run stops at the first. An input that runs past 30 s under ASan (about 1 s in a
# release build) counts as a hang. Extra arguments after SECONDS go to libFuzzer.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
shift $(( $# > 2 ? 2 : $# ))
extra=("$@")
targets=(script fold cp opx svg ops)

if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "installing cargo-fuzz" >&2
    cargo +nightly install cargo-fuzz --locked
fi

seed() { # TARGET: copies the seed files into fuzz/corpus/TARGET
    local dir=fuzz/corpus/$1
    mkdir -p "$dir"
    case $1 in
        script) cp assets/scripts/*.json tests/fixtures/v2-scripts/*.json fuzz/regressions/script/*.json "$dir"/ ;;
        fold) cp ../shared/corpus/fold/*.fold fuzz/regressions/fold/*.fold "$dir"/ 2>/dev/null || true ;;
        cp) cp ../shared/corpus/cp/*.cp fuzz/regressions/cp/*.cp "$dir"/ 2>/dev/null || true ;;
        opx) cp ../shared/corpus/cp/*.opx fuzz/regressions/opx/*.opx "$dir"/ 2>/dev/null || true ;;
        svg) cp ../shared/corpus/svg/*.svg tests/fixtures/origami-simulator/*.svg "$dir"/ 2>/dev/null || true ;;
        ops) printf '\x00\x00\x64\xff\x64\x02\x80\xb4\x80\x80\x0a\x00\x00\x00\x00\x0b\x00\x00\x00\x00' > "$dir/half-fold" ;;
    esac
}

run() { # TARGET
    seed "$1"
    echo "== fuzzing $1 for ${seconds}s" >&2
    cargo +nightly fuzz run "$1" "fuzz/corpus/$1" -- -max_total_time="$seconds" -timeout=30 \
        -rss_limit_mb=2048 -max_len=262144 ${extra[@]+"${extra[@]}"}
}

if [ "$target" = all ]; then
    for t in "${targets[@]}"; do run "$t"; done
else
    run "$target" "$@"
fi
