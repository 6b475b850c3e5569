#!/bin/sh
# Draws the app's icons (a sheet folded corner to corner) with ImageMagick; the PNGs are committed.
set -eu
cd "$(dirname "$0")"
for size in 192 512; do
    s=$size
    m=$((s * 14 / 100)); e=$((s - m))
    convert -size "${s}x${s}" xc:'#1b1b1f' \
        -fill '#f4f1ea' -draw "polygon $m,$m $e,$m $e,$e" \
        -fill '#c8102e' -draw "polygon $m,$m $m,$e $e,$e" \
        -stroke '#8a0b20' -strokewidth $((s / 64 + 1)) -draw "line $m,$m $e,$e" \
        "icon-$size.png"
done
