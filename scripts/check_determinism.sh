#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The fixed build gives the same bytes whatever compiles it: fxrt built by gcc
# and by clang at -O0, -O2 and -Os renders every built-in scene (centre and
# corner sampling) to the same files as build/fxrt.  (The board test compares
# the boards with build/fxrt in the same way.)  Usage: check_determinism.sh
set -eu
cd "$(dirname "$0")/.."
warnings=$(make --no-print-directory -s print-warnings)
srcs=$(sed -n 's/^\t\(src\/[a-z_0-9]*\.c\|scenes\/[a-z_0-9]*\.c\).*/\1/p' mk/sources.mk)
tools=$(sed -n 's/^TOOL_SRCS := //p' mk/sources.mk)
out=build/determinism
mkdir -p "$out"
scenes=$(build/fxrt --help | sed -n 's/^ \{24\}\([a-z]*\) .*/\1/p')
[ -n "$scenes" ] || { echo "check_determinism: no built-in scenes in fxrt --help" >&2; exit 1; }
render() { # program, directory: every scene and sampling mode into the directory
    mkdir -p "$2"
    for s in $scenes; do
        for m in center corners; do
            "$1" --builtin "$s" --size 48x36 --sampling "$m" -o "$2/$s-$m.ppm"
        done
    done
}
render build/fxrt "$out/reference"
status=0
for cc in gcc clang; do
    for opt in -O0 -O2 -Os; do
        dir=$out/$cc$opt
        mkdir -p "$dir"
        # shellcheck disable=SC2086 # word lists
        $cc $warnings $opt -DFXRT_NUMBER=0 -Iinclude -Isrc $srcs $tools -o "$dir/fxrt" -pthread -lm
        render "$dir/fxrt" "$dir/images"
        for f in "$out"/reference/*.ppm; do
            if ! cmp -s "$f" "$dir/images/$(basename "$f")"; then
                echo "check_determinism: $cc $opt renders $(basename "$f") differently" >&2
                status=1
            fi
        done
    done
done
[ $status = 0 ] && echo "check_determinism: gcc and clang at -O0, -O2, -Os: the same bytes for $(echo $scenes | wc -w) scenes x 2 sampling modes"
exit $status
