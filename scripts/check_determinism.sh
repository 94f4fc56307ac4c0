#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The fixed build gives the same bytes whatever compiles it: fxrt built by gcc
# and by clang at -O0, -O2 and -Os renders every built-in scene (centre and
# corner sampling) to the same files as build/fxrt.  (The board test compares
# the boards with build/fxrt in the same way.)  Usage: check_determinism.sh
# (after make libs tools: build/fxrt and the archives)
set -eu
cd "$(dirname "$0")/.."
mk() { make --no-print-directory -s "print-$1"; }
warnings=$(mk warnings)
srcs="$(mk LIB_SRCS) $(mk SCENE_SRCS)"
tools=$(mk TOOL_SRCS)
out=build/determinism
mkdir -p "$out"
# the built-in scenes' names, from the scene archive's own list (fxrt_builtin_at)
printf '%s\n' '#include <stdio.h>' '#include "fxrt_builtin.h"' \
    'int main(void) { uint32_t i; for (i = 0; fxrt_builtin_at(i); i++) puts(fxrt_builtin_at(i)->name); return 0; }' \
    >"$out/names.c"
# shellcheck disable=SC2086 # word lists
gcc $warnings -Iinclude "$out/names.c" build/libfxrt_scenes.a build/libfxrt.a -o "$out/names" -lm
scenes=$("$out/names")
[ -n "$scenes" ] || { echo "check_determinism: no built-in scenes" >&2; exit 1; }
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
# the six builds, two at a time
for cc in gcc clang; do
    pids=()
    for opt in -O0 -O2 -Os; do
        dir=$out/$cc$opt
        mkdir -p "$dir"
        # shellcheck disable=SC2086 # word lists
        $cc $warnings $opt -DFXRT_NUMBER=0 -Iinclude -Isrc $srcs $tools -o "$dir/fxrt" -pthread -lm &
        pids+=($!)
        [ ${#pids[@]} -lt 2 ] || { wait "${pids[0]}" || status=1; pids=("${pids[@]:1}"); }
    done
    for p in "${pids[@]}"; do wait "$p" || status=1; done
done
[ $status = 0 ] || { echo "check_determinism: a build failed" >&2; exit 1; }
for cc in gcc clang; do
    for opt in -O0 -O2 -Os; do
        dir=$out/$cc$opt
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
