#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Renders the test scenes on each QEMU board (fixed build) and compares the files
# byte for byte with the desktop fixed build of the same scene, size and options.
# One line per board and case; a difference names the board and the first pixel
# that differs.  A case is "SCENE WxH SAMPLING [X,Y|tiny]": SAMPLING is given to
# both as --sampling (center, corners, grid:N), or `default` for none, the scene's
# own (grid 4 for soft); `tiny` renders with the programs of the tiny profile
# (include/fxrt/profiles/tiny.h: demo-tiny on the board, build/fxrt-tiny on the
# desktop), whose file must also equal the full desktop build's; `progressive`
# renders on the board in progressive order (--order progressive), whose file
# must equal the desktop's top-down one; `orbit` renders frame 3 of an 8-frame
# orbit of 90 degrees (--frames 8 --frame 3 --orbit 90) on both.
# Usage: board_test.sh [--one BOARD CASE | --cases] BOARD...
# The SPD scene's cases, without the SPD files: --one exits 77 (skipped, as
# run_tests.sh counts it), the run of every case says so and goes on.
set -u
cd "$(dirname "$0")/.."
out=build/board-test
mkdir -p "$out"
cases=("card 32x32 center" "card 32x32 corners" "whitted 160x120 center" "whitted 160x120 corners"
       "gallery 96x72 center" "gallery 96x72 corners")
# Distribution ray tracing: soft's area lights, gloss and thin lens, prism's
# dispersion into wavelength bands; random numbers hashed from pixel, sample and
# path, so the same bytes on every board.  Small, as each pixel traces 4 or 16 eye
# rays (these three add about 15 s to the four boards: 5.6 s of it the micro:bit).
cases+=("soft 40x30 grid:2" "prism 48x36 grid:2" "soft 20x15 default")
# The scene `tiny` with the full programs and with the tiny profile's: the same
# bytes from both builds on every board.
cases+=("tiny 64x48 center" "tiny 64x48 center tiny")
# Progressive order (every 8th row first, each row written in its place): the
# bytes of the desktop's top-down file; with corners, which it takes anew for
# rows out of turn.
cases+=("gallery 64x45 center progressive" "card 32x30 corners progressive")
# A frame of a film: the camera of frame 3 of an orbit, as fxrt --frames renders it.
cases+=("gallery 48x36 center orbit")
# An SPD scene from flash (the demo-nff program: nff2c's tables), when the SPD
# files are there; the desktop renders the NFF file itself.
spd_dir=${SPD_DIR:-${FXRT_SPD_DIR:-../shared/spd}}
nff_scene=${BOARD_NFF_SCENE:-balls_2}
cases+=("$nff_scene 64x64 center" "$nff_scene 64x64 corners")
# The ray tree of a pixel on the glass sphere, printed by the board over
# semihosting: the same lines as the desktop's fxrt --ray-tree.
cases+=("whitted 80x60 center 50,27")
# (None on the prism's glass: every pixel whose tree splits into wavelength bands
# has more rays than the demo's 16 records hold, e.g. 73 for 24,18 at 48x36.)

first_difference() { # a b: "pixel (x, y)" of the first differing byte of two PPMs
    PYTHONPATH=scripts python3 - "$1" "$2" <<'PY'
import sys
from ppm_header import header
a, b = (open(p, 'rb').read() for p in sys.argv[1:3])
w, _, start = header(a)
n = next((k for k in range(min(len(a), len(b))) if a[k] != b[k]), min(len(a), len(b)))
if n < start: print("the headers differ"); sys.exit()
p = (n - start) // 3
print("pixel (%d, %d), channel %d: %d here, %d on the desktop" % (p % w, p // w, (n - start) % 3,
      b[n] if n < len(b) else -1, a[n] if n < len(a) else -1))
PY
}

# The tree's lines (heading and records) of what fxrt --ray-tree or the demo printed.
tree_lines() { sed -n '/^    # ray/,$p' "$1" | grep -v -e '^instructions' -e '^stack_bytes'; }

run_tree_case() { # board scene size sampling pixel: 0 when the board prints the desktop's tree
    local board=$1 scene=$2 size=$3 sampling=$4 pixel=$5
    local name="$scene-$size-$sampling-tree-${pixel/,/-}" desk="$out/desktop-$scene-$size-tree.txt"
    local log="$out/$board-$scene-$size-tree.log"
    build/fxrt --builtin "$scene" --size "$size" --sampling "$sampling" --ray-tree "$pixel" \
        -o "$out/desktop-$scene-$size-tree.ppm" >"$desk" || return 1
    if ! make --no-print-directory -s board-run-"$board" PROGRAM=demo-fixed \
            ARGS="--builtin $scene --size $size --sampling $sampling --ray-tree $pixel -o $out/$board-tree.ppm" \
            >"$log" 2>&1; then
        echo "$board: $name: the demo failed:"; cat "$log"; return 1
    fi
    if [ "$(tree_lines "$desk" | wc -l)" -lt 3 ] || ! diff <(tree_lines "$desk") <(tree_lines "$log") >"$out/$board-tree.diff"; then
        echo "$board: $name: the tree differs from the desktop's:"; head -20 "$out/$board-tree.diff"; return 1
    fi
    echo "$board: $name: the same $(($(tree_lines "$desk" | wc -l) - 1)) rays as the desktop's, line for line"
}

run_case() { # board scene size sampling [X,Y|tiny|progressive|orbit]: 0 when the board's file equals the desktop's
    case ${5:-} in *,*) run_tree_case "$@"; return ;; esac # a pixel: its ray tree
    local board=$1 scene=$2 size=$3 sampling=$4 profile=${5:-}
    local name="$scene-$size-$sampling${profile:+-$profile}" desk="$out/desktop-$2-$3-$4${profile:+-$profile}.ppm"
    local mine="$out/$board-$2-$3-$4${profile:+-$profile}.ppm" desktop=build/fxrt
    local program=demo-fixed source=(--builtin "$scene") sampling_args=(--sampling "$sampling") board_args=()
    [ "$sampling" = default ] && sampling_args=()
    [ "$profile" = progressive ] && board_args=(--order progressive)
    [ "$profile" = orbit ] && board_args=(--frames 8 --frame 3 --orbit 90)
    if [ "$profile" = tiny ]; then
        program=demo-tiny desktop=build/fxrt-tiny
        build/fxrt "${source[@]}" --size "$size" "${sampling_args[@]}" -o "$desk.full" || return 1
    fi
    if [ "$scene" = "$nff_scene" ]; then
        program=demo-nff-fixed source=("$spd_dir/$scene.nff")
        if [ ! -f "$spd_dir/$scene.nff" ]; then
            echo "$board: $name: skipped, the SPD files are not in $spd_dir"; return 77
        fi
    fi
    # rendered each time: a reference kept from an earlier build would test that one
    if [ "$profile" = orbit ]; then # a film's frame: its file is the pattern's for frame 3
        "$desktop" "${source[@]}" --size "$size" "${sampling_args[@]}" "${board_args[@]}" -o "$desk.%d" &&
            mv -f "$desk.3" "$desk" || return 1
    else
        "$desktop" "${source[@]}" --size "$size" "${sampling_args[@]}" -o "$desk" || return 1
    fi
    if [ "$profile" = tiny ] && ! cmp -s "$desk.full" "$desk"; then
        echo "$board: $name: build/fxrt-tiny differs from build/fxrt at $(first_difference "$desk.full" "$desk")"; return 1
    fi
    rm -f "$mine"
    if ! make --no-print-directory -s board-run-"$board" PROGRAM=$program \
            ARGS="--builtin $scene --size $size ${sampling_args[*]} ${board_args[*]} -o $mine" >"$out/$board-$name.log" 2>&1; then
        echo "$board: $name: the demo failed:"; cat "$out/$board-$name.log"; return 1
    fi
    if ! cmp -s "$desk" "$mine"; then
        echo "$board: $name differs from the desktop's at $(first_difference "$desk" "$mine")"; return 1
    fi
    echo "$board: $name equals the desktop's, byte for byte ($(grep -e instructions_per_pixel -e instructions_per_sample "$out/$board-$name.log" | paste -sd ' ' -))"
}

if [ "${1:-}" = --cases ]; then
    printf '%s\n' "${cases[@]}"
    exit
fi
if [ "${1:-}" = --one ]; then
    read -r scene size sampling pixel <<<"$3"
    run_case "$2" "$scene" "$size" "$sampling" "$pixel"
    exit
fi
status=0
for board in "$@"; do
    for c in "${cases[@]}"; do
        read -r scene size sampling pixel <<<"$c"
        run_case "$board" "$scene" "$size" "$sampling" "$pixel"
        rc=$?
        [ $rc = 0 ] || [ $rc = 77 ] || status=1
    done
done
exit $status
