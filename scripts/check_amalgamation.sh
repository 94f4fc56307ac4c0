#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The amalgamation (make amalgamation: dist/fxrt.c, fxrt.h, fxrt_builtin.h,
# fxrt_scenes.c, and the profiles fxrt/profiles/*.h and fxrt/flash/*.h) is the library's sources,
# every file once, and a user's program built from it alone renders the bytes
# the programs do:
#   - make amalgamation leaves dist/ equal to a fresh generation, four files,
#     each source of LIB_SRCS and SCENE_SRCS in it exactly once;
#   - tests/consumer/card.c + dist/fxrt.c + dist/fxrt_scenes.c, with -I of a copy
#     of dist/ only, compiled with the project's warnings (-Werror) by gcc and
#     clang in the fixed, float and double builds, writes the card scene as
#     build/fxrt, build/fxrt-float and build/fxrt-double do (default size, 64x48
#     and 7x3), and with the tiny profile (gcc, fixed) as build/fxrt does;
#   - dist/fxrt.c and dist/fxrt_scenes.c compile for the Cortex-M0 (fixed, no
#     FPU) without floating-point or heap symbols.
# Exit 0 when all hold, 1 otherwise (each failure printed).
set -u
cd "$(dirname "$0")/.." || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() { echo "check_amalgamation: $*" >&2; failed=1; }

make --no-print-directory -s amalgamation || { echo "check_amalgamation: make amalgamation failed" >&2; exit 1; }
scripts/amalgamate.py --out "$tmp/fresh" || { echo "check_amalgamation: amalgamate.py failed" >&2; exit 1; }
diff -r dist "$tmp/fresh" >/dev/null || fail "dist/ differs from a fresh generation (diff -r dist, scripts/amalgamate.py --out DIR)"
files=$(find dist -mindepth 1 -type f -printf '%P ' | tr ' ' '\n' | sort | tr '\n' ' ')
profiles=$(cd include && find fxrt/profiles fxrt/flash -name '*.h' -printf '%p ' | tr ' ' '\n' | sort | tr '\n' ' ')
# shellcheck disable=SC2086 # the profiles' names are words
[ "$files" = "$(printf '%s\n' fxrt.c fxrt.h fxrt_builtin.h fxrt_scenes.c $profiles | sort | tr '\n' ' ')" ] ||
    fail "dist/ holds '$files', not the four files and the profiles"
for f in $profiles; do cmp -s "include/$f" "dist/$f" || fail "dist/$f is not include/$f"; done
for src in $(make --no-print-directory -s print-LIB_SRCS); do
    n=$(grep -c "^#line 1 \"$src\"\$" dist/fxrt.c)
    [ "$n" -eq 1 ] || fail "$src is in dist/fxrt.c $n times"
done
for src in $(make --no-print-directory -s print-SCENE_SRCS); do
    n=$(grep -c "^#line 1 \"$src\"\$" dist/fxrt_scenes.c)
    [ "$n" -eq 1 ] || fail "$src is in dist/fxrt_scenes.c $n times"
done
grep -q '^#include "fxrt_' dist/fxrt.h dist/fxrt.c && fail "a project #include is left in dist/fxrt.h or dist/fxrt.c"

# a copy of dist/ and the consumer: nothing of include/ or src/ in reach
mkdir -p "$tmp/dist" "$tmp/consumer"
cp -r dist/* "$tmp/dist/"
cp tests/consumer/card.c "$tmp/consumer/"
make --no-print-directory -s build/fxrt build/fxrt-float build/fxrt-double ||
    { echo "check_amalgamation: the programs do not build" >&2; exit 1; }
warnings=$(make --no-print-directory -s print-warnings)
declare -A program=([fixed]=build/fxrt [float]=build/fxrt-float [double]=build/fxrt-double)
declare -A number=([fixed]=0 [float]=1 [double]=2)

build_card() { # compiler, number type, FXRT_NUMBER[, more flags]: $tmp/card-CC-TYPE, messages in $tmp/cc-CC-TYPE.log
    # shellcheck disable=SC2086 # the warning flags are words
    "$1" $warnings -O1 -DFXRT_NUMBER="$3" ${4:+"$4"} -I "$tmp/dist" "$tmp/consumer/card.c" "$tmp/dist/fxrt.c" \
        "$tmp/dist/fxrt_scenes.c" -o "$tmp/card-$1-$2" -lm 2>"$tmp/cc-$1-$2.log"
}
pids=()
for cc in gcc clang; do
    for type in fixed float double; do
        build_card "$cc" "$type" "${number[$type]}" &
        pids+=($!)
    done
    wait "${pids[@]}"; pids=()
done
for cc in gcc clang; do
    for type in fixed float double; do
        card=$tmp/card-$cc-$type lib=${program[$type]}
        [ -x "$card" ] || { fail "$cc ($type) does not compile the amalgamation:"
            head -n 20 "$tmp/cc-$cc-$type.log" >&2; continue; }
        for size in "" 64x48 7x3; do
            "$card" "$tmp/amalg.ppm" $size || { fail "$cc ($type) card $size failed"; continue; }
            "$lib" --builtin card ${size:+--size "$size"} -o "$tmp/lib.ppm" >/dev/null ||
                { fail "$lib --builtin card $size failed"; continue; }
            cmp -s "$tmp/amalg.ppm" "$tmp/lib.ppm" ||
                fail "$cc ($type) card ${size:-at its own size}: not the bytes of $lib"
        done
    done
done

# the tiny profile from dist/fxrt/profiles/: the card is within it
if build_card gcc tiny 0 '-DFXRT_CONFIG_FILE="fxrt/profiles/tiny.h"'; then
    "$tmp/card-gcc-tiny" "$tmp/amalg.ppm" && build/fxrt --builtin card -o "$tmp/lib.ppm" >/dev/null &&
        cmp -s "$tmp/amalg.ppm" "$tmp/lib.ppm" || fail "gcc (tiny profile) card: not the bytes of build/fxrt"
else
    fail "gcc does not compile the amalgamation with the tiny profile:"; head -n 20 "$tmp/cc-gcc-tiny.log" >&2
fi

if command -v arm-none-eabi-gcc >/dev/null; then
    m0=$(make --no-print-directory -s print-CROSS_FLAGS_cortex-m0)
    for f in fxrt fxrt_scenes; do
        # shellcheck disable=SC2086
        arm-none-eabi-gcc $warnings -Os $m0 -DFXRT_NUMBER=0 -I "$tmp/dist" -c "$tmp/dist/$f.c" -o "$tmp/m0-$f.o" ||
            fail "arm-none-eabi-gcc (Cortex-M0, fixed) does not compile dist/$f.c"
    done
    [ $failed -eq 0 ] && { scripts/check_fixed_objects.sh "$tmp/m0-fxrt.o" "$tmp/m0-fxrt_scenes.o" || failed=1; }
else
    fail "arm-none-eabi-gcc not found: the Cortex-M0 build is not checked"
fi

[ $failed -eq 0 ] && echo "check_amalgamation: dist/ is the sources; card from it alone (gcc, clang; fixed, float, double; 3 sizes; and the tiny profile) renders the library's bytes; Cortex-M0 fixed compiles without float"
exit $failed
