#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The sphere test's pretest (FXRT_SPHERE_PRETEST) changes no answer: the fixed
# library built with it and without it, with the Cortex-M0 arithmetic
# (host_tests/configs/fxrt_config_narrow.h) and with the desktop's, gives
# host_tests/sphere_pretest.c's random spheres and rays (most of them close to
# the pretest's bound) the same hits and distances.  The self-test: a pretest
# whose slack is cut to nothing must give other answers.  Usage:
# check_sphere_pretest.sh [CASES] (default 1000000)
set -u
cd "$(dirname "$0")/.."
cases=${1:-1000000}
cc=${CC:-gcc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
warnings=$(make --no-print-directory -s print-warnings)
# the sphere test and what it calls (the kernels, the vectors), not the whole library
srcs="src/intersect_sphere_plane.c src/fx_mul.c src/fx_sqrt.c src/fx_div.c src/vec.c"
narrow=(-Ihost_tests -DFXRT_CONFIG_FILE='"configs/fxrt_config_narrow.h"')
build() { # name, flags...: the test program with the library so built
    local name=$1; shift
    # shellcheck disable=SC2086 # word lists
    $cc $warnings -O2 -DFXRT_NUMBER=0 "$@" -Iinclude -Isrc host_tests/sphere_pretest.c $srcs \
        -o "$tmp/$name" -lm
}
build narrow-with "${narrow[@]}" -DFXRT_SPHERE_PRETEST=1 & p1=$!
build narrow-without "${narrow[@]}" -DFXRT_SPHERE_PRETEST=0 & p2=$!
wait $p1 && wait $p2 || { echo "check_sphere_pretest: a build failed" >&2; exit 1; }
build wide-with -DFXRT_SPHERE_PRETEST=1 & p1=$!
build no-slack "${narrow[@]}" -DFXRT_SPHERE_PRETEST=1 -DFXRT__PRETEST_SLACK=0u & p2=$!
wait $p1 && wait $p2 || { echo "check_sphere_pretest: a build failed" >&2; exit 1; }
fail=0
reference=$("$tmp/narrow-without" "$cases") || { echo "check_sphere_pretest: narrow-without failed" >&2; exit 1; }
echo "without the pretest: $reference"
for name in narrow-with wide-with; do
    got=$("$tmp/$name" "$cases") || { echo "check_sphere_pretest: $name failed" >&2; exit 1; }
    if [ "$got" = "$reference" ]; then
        echo "$name: the same answers"
    else
        echo "check_sphere_pretest: $name: $got" >&2
        fail=1
    fi
done
got=$("$tmp/no-slack" "$cases") || { echo "check_sphere_pretest: no-slack failed" >&2; exit 1; }
if [ "$got" = "$reference" ]; then
    echo "check_sphere_pretest: self-test: a pretest without slack gives the same answers, so this test would not see a wrong bound" >&2
    fail=1
else
    echo "self-test: a pretest without slack gives other answers ($got)"
fi
exit $fail
