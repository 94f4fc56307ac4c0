#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# examples/minimal.c, static_scene.c, test_intersection.c and display_flush.c,
# each under 80 lines, build with the strict warnings (gcc and clang) against build/libfxrt.a
# and the built-in scenes' build/libfxrt_scenes.a, and run: minimal renders a built-in scene through a byte sink, static_scene exits 0 (every row of its RGB565 render came, in order, and the
# picture is not all one colour), display_flush exits 0 (its RGB565 strips
# covered the image top to bottom, 48 rows in strips of 10: 4 full and one of 8,
# as it prints), test_intersection's asserts hold.  And
# test_intersection tests something: built against sphere and polygon routines
# that are each wrong in one way (a hit 1/100 farther, the sides or the far
# limit ignored), it fails every time.  And the scenes are in their own archive:
# build/libfxrt.a defines no built-in scene, so minimal.c (which renders one)
# does not link without build/libfxrt_scenes.a.  Needs make libs.
set -eu
cd "$(dirname "$0")/.."
warnings=$(make --no-print-directory -s print-warnings)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for example in minimal static_scene test_intersection display_flush; do
    lines=$(wc -l <"examples/$example.c")
    [ "$lines" -lt 80 ] || { echo "examples/$example.c has $lines lines, not under 80" >&2; exit 1; }
    for cc in gcc clang; do
        # shellcheck disable=SC2086
        $cc $warnings -Iinclude "examples/$example.c" build/libfxrt_scenes.a build/libfxrt.a -o "$tmp/$example-$cc"
        "$tmp/$example-$cc" >"$tmp/$example-$cc.out" ||
            { echo "examples/$example.c built with $cc exits $?" >&2; cat "$tmp/$example-$cc.out" >&2; exit 1; }
    done
done
if nm -g --defined-only build/libfxrt.a | grep -q ' fxrt_builtin_'; then
    echo "build/libfxrt.a defines built-in scenes; they belong in build/libfxrt_scenes.a" >&2; exit 1
fi
# shellcheck disable=SC2086
if gcc $warnings -Iinclude examples/minimal.c build/libfxrt.a -o "$tmp/minimal-no-scenes" 2>/dev/null; then
    echo "examples/minimal.c links without build/libfxrt_scenes.a: the scenes are in build/libfxrt.a" >&2; exit 1
fi
nm -g --defined-only build/libfxrt_scenes.a | grep -q ' fxrt_builtin_at$' ||
    { echo "build/libfxrt_scenes.a does not define fxrt_builtin_at" >&2; exit 1; }

# the routines made wrong: MUTANT 0 adds 1/100 to the hit's distance, 1 makes
# every surface two-sided, 2 ignores the far limit
cat >"$tmp/wrong.c" <<'C'
#include "fxrt_intersect.h"
int wrong_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t);
int wrong_hit_polygon(const fx_vec3 *vertices, uint32_t count, const fxrt_plane_fit *fit, int two_sided,
                      const fxrt_ray *ray, fx_real *t);
static int wrong(int hit, fx_real limit, fx_real *t)
{
    if (hit)
        *t = MUTANT == 0 ? fx_add(limit, FX_CONST(0.01)) : limit;
    return hit;
}
int wrong_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    fx_real limit = MUTANT == 2 ? FX_MAX : *t;
    return wrong(fxrt_hit_sphere(sphere, MUTANT == 1 ? 1 : two_sided, ray, &limit), limit, t);
}
int wrong_hit_polygon(const fx_vec3 *vertices, uint32_t count, const fxrt_plane_fit *fit, int two_sided,
                      const fxrt_ray *ray, fx_real *t)
{
    fx_real limit = MUTANT == 2 ? FX_MAX : *t;
    return wrong(fxrt_hit_polygon(vertices, count, fit, MUTANT == 1 ? 1 : two_sided, ray, &limit), limit, t);
}
C
for routine in sphere polygon; do
    for mutant in 0 1 2; do
        # shellcheck disable=SC2086
        gcc $warnings -Iinclude -DMUTANT=$mutant -c "$tmp/wrong.c" -o "$tmp/wrong.o"
        # shellcheck disable=SC2086
        gcc $warnings -Iinclude -Dfxrt_hit_$routine=wrong_hit_$routine examples/test_intersection.c \
            "$tmp/wrong.o" build/libfxrt.a -o "$tmp/wrong_test"
        # (in a subshell that waits for it, which says "Aborted" to /dev/null)
        if ("$tmp/wrong_test"; exit $?) >/dev/null 2>&1; then
            echo "examples/test_intersection.c passes with fxrt_hit_$routine wrong (mutant $mutant)" >&2
            exit 1
        fi
    done
done
grep -c '^flush x 0 y [0-9]* w 64 h ' "$tmp/display_flush-gcc.out" | grep -qx 5 &&
    grep -q '^flush x 0 y 40 w 64 h 8$' "$tmp/display_flush-gcc.out" ||
    { echo "examples/display_flush.c flushed other rectangles than 4 of 10 rows and 1 of 8:" >&2
      cat "$tmp/display_flush-gcc.out" >&2; exit 1; }
cmp -s "$tmp/display_flush-gcc.out" "$tmp/display_flush-clang.out" ||
    { echo "examples/display_flush.c prints other bytes built with gcc and clang" >&2; exit 1; }
echo "examples/minimal.c, static_scene.c, test_intersection.c and display_flush.c build and run;" \
    "test_intersection.c fails with each of 6 wrong routines"
