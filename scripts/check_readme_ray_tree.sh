#!/usr/bin/env bash
# The README's example of fxrt --ray-tree is what the program prints today.
set -eu
cd "$(dirname "$0")/.."
cmd='build/fxrt --builtin whitted --ray-tree 250,150 -o whitted.ppm'
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v c="\$ $cmd" '$0 == c {on = 1; next} on && /^```/ {exit} on' README.md >"$tmp/readme.txt"
[ -s "$tmp/readme.txt" ] || { echo "README has no example '\$ $cmd'"; exit 1; }
build/fxrt --builtin whitted --ray-tree 250,150 -o "$tmp/whitted.ppm" >"$tmp/now.txt"
if ! diff "$tmp/readme.txt" "$tmp/now.txt"; then
    echo "README's --ray-tree example differs from what fxrt prints (above)"; exit 1
fi
echo "README's --ray-tree example is what fxrt prints ($(wc -l <"$tmp/now.txt") lines)"
