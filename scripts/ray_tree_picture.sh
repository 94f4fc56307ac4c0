#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# docs/RAY_TREE.md's picture of a ray tree: fxrt --ray-tree draws one pixel's tree
# over the whitted scene as SVG, and headless Chromium (Debian's chromium,
# installed if missing) shows that SVG and takes its screenshot, as a browser
# renders it.  Usage: ray_tree_picture.sh [X,Y] [OUT.png]
set -eu
cd "$(dirname "$0")/.."
pixel=${1:-250,150}
png=${2:-docs/images/ray_tree.png}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! command -v chromium >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
fi
make --no-print-directory -s build/fxrt
build/fxrt --builtin whitted --ray-tree "$pixel" --ray-tree-svg "$tmp/tree.svg" -o "$tmp/whitted.ppm" >"$tmp/tree.txt"
cat "$tmp/tree.txt"
# the SVG is 640x480 (the 320x240 image, twice): the window its size
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=640,480 \
    --screenshot="$tmp/shot.png" "file://$tmp/tree.svg" >/dev/null 2>&1
mkdir -p "$(dirname "$png")"
cp "$tmp/shot.png" "$png"
echo "ray_tree_picture: $png (pixel $pixel, screenshot by $(chromium --version 2>/dev/null))"
