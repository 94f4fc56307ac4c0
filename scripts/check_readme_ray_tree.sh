#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# docs/RAY_TREE.md's example of fxrt --ray-tree is what the program prints today.
set -eu
cd "$(dirname "$0")/.."
doc=docs/RAY_TREE.md
cmd='build/fxrt --builtin whitted --ray-tree 250,150 -o whitted.ppm'
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v c="\$ $cmd" '$0 == c {on = 1; next} on && /^```/ {exit} on' "$doc" >"$tmp/doc.txt"
[ -s "$tmp/doc.txt" ] || { echo "$doc has no example '\$ $cmd'"; exit 1; }
build/fxrt --builtin whitted --ray-tree 250,150 -o "$tmp/whitted.ppm" >"$tmp/now.txt"
if ! diff "$tmp/doc.txt" "$tmp/now.txt"; then
    echo "$doc's --ray-tree example differs from what fxrt prints (above)"; exit 1
fi
echo "$doc's --ray-tree example is what fxrt prints ($(wc -l <"$tmp/now.txt") lines)"
