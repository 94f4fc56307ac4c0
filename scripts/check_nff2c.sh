#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# tools/nff2c: the C tables of every size-1 SPD scene, with their BVH, compile
# with the strict warnings for the host (gcc and clang) and for Cortex-M0 (fixed)
# and the host float build; rendered on the host from the tables, with the BVH
# and with --no-bvh tables, each equals `fxrt SCENE.nff` byte for byte, and the
# tree in the tables is the one fxrt builds at run time (host_tests/nff2c_render.c);
# host_tests/nff/nff_distribution.nff (every #fxrt directive: gloss, dispersion, area
# lights, a thin lens) the same way, also with grid sampling at the tables' own
# grid (fxrt_builtin.grid); gears_1 with --spd, whose tables' render also counts
# the rays fxrt --spd counts (the SPD's ray tree: fxrt_builtin.spd);
# a bad file or a bad option is refused (exit 1 / 2) and leaves no output file;
# an output that cannot be created is exit 1.
# (The board test renders nff2c's balls_2 on every board, byte for byte as the
# desktop.)  Needs make libs tools.
#
# Without the SPD files (FXRT_SPD_DIR, default ../shared/spd) the rest runs and
# the script then exits 77: skipped, as run_tests.sh counts it.
#
# FXRT_BIN_DIR names the folder of nff2c, fxrt and libfxrt.a (default build;
# build/asan for the sanitized ones of make asan-tools), FXRT_RENDER_FLAGS the
# flags nff2c_render is compiled and linked with (default -O2; the sanitizer
# flags with build/asan, whose library needs their run-time).  With
# FXRT_NFF2C_SAME_AS=DIR every C file must be byte for byte the one DIR/nff2c
# writes, instead of being compiled by the four compilers: the run with DIR's
# programs has compiled those (run_tests.sh: the sanitized nff2c against build/).
set -eu
cd "$(dirname "$0")/.."
spd=${FXRT_SPD_DIR:-../shared/spd}
bin=${FXRT_BIN_DIR:-build}
render_flags=${FXRT_RENDER_FLAGS:--O2}
same_as=${FXRT_NFF2C_SAME_AS:-}
warnings=$(make --no-print-directory -s print-warnings)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
have_spd=0
[ -f "$spd/balls_1.nff" ] && [ -f "$spd/gears_1.nff" ] && have_spd=1
# a valid scene for the error paths: an SPD one when there, or the directives' file
valid=host_tests/nff/nff_distribution.nff
[ $have_spd = 0 ] || valid=$spd/balls_1.nff
compiles() { # C file, its name, all|gcc, nff2c's arguments: compiles it with gcc,
             # and with all also with clang, for the host float build and for
             # Cortex-M0; or checks that DIR/nff2c writes the same file
    local c=$1 name=$2 which=$3
    shift 3
    if [ -n "$same_as" ]; then
        "$same_as/nff2c" "$@" -o "$tmp/$name-same-as.c"
        cmp -s "$c" "$tmp/$name-same-as.c" ||
            { echo "check_nff2c: $name: $bin/nff2c wrote other tables than $same_as/nff2c"; exit 1; }
        return
    fi
    gcc $warnings -Iinclude -c "$c" -o "$tmp/$name.o"
    [ "$which" = all ] || return 0
    clang $warnings -Iinclude -c "$c" -o "$tmp/$name-clang.o"
    gcc $warnings -DFXRT_NUMBER=1 -Iinclude -c "$c" -o "$tmp/$name-float.o"
    arm-none-eabi-gcc $warnings -mthumb -mcpu=cortex-m0 -Os --specs=picolibc.specs -Iinclude \
        -c "$c" -o "$tmp/$name-m0.o"
}
size=48x48 # small: the --no-bvh tables test every primitive for every ray
for f in "$spd"/*_1.nff; do
    [ $have_spd = 1 ] || break
    name=$(basename "$f" .nff)
    "$bin/nff2c" "$f" -o "$tmp/$name.c"
    "$bin/nff2c" --no-bvh "$f" -o "$tmp/$name-nobvh.c"
    grep -q "const fxrt_builtin fxrt_builtin_$name = {" "$tmp/$name.c"
    grep -q "static const fxrt_bvh bvh = " "$tmp/$name.c" || { echo "check_nff2c: $name: no BVH in the tables"; exit 1; }
    ! grep -q "fxrt_bvh_node" "$tmp/$name-nobvh.c" || { echo "check_nff2c: $name: a BVH despite --no-bvh"; exit 1; }
    compiles "$tmp/$name.c" "$name" all "$f"
    [ -z "$same_as" ] || compiles "$tmp/$name-nobvh.c" "$name-nobvh" all --no-bvh "$f"
    # the image from the tables, with their tree and without, against the desktop's
    "$bin/fxrt" "$f" --size $size --sampling center -o "$tmp/$name-desktop.ppm"
    gcc $warnings $render_flags -Iinclude -DNFF2C_SCENE="fxrt_builtin_$name" -c host_tests/nff2c_render.c \
        -o "$tmp/$name-render.o"
    for tables in "$name" "$name-nobvh"; do
        gcc $warnings $render_flags -Iinclude "$tmp/$name-render.o" "$tmp/$tables.c" "$bin/libfxrt_scenes.a" "$bin/libfxrt.a" \
            -o "$tmp/$tables-render" -lm
        "$tmp/$tables-render" ${size%x*} ${size#*x} center "$tmp/$tables.ppm" >/dev/null 2>"$tmp/err" ||
            { echo "check_nff2c: $tables: $(cat "$tmp/err")"; exit 1; }
        cmp -s "$tmp/$name-desktop.ppm" "$tmp/$tables.ppm" ||
            { echo "check_nff2c: $tables: the image from the tables differs from fxrt's"; exit 1; }
    done
    n=$((n + 1))
done
# the fields of distribution ray tracing: the tables reproduce them (the image is
# fxrt's, also with grid sampling, which the tables' grid field sets up)
f=host_tests/nff/nff_distribution.nff
name=nff_distribution
"$bin/nff2c" "$f" -o "$tmp/$name.c"
grep -q "\.gloss = FX_CONST(40)" "$tmp/$name.c" && grep -q "\.abbe = FX_CONST(20)" "$tmp/$name.c" ||
    { echo "check_nff2c: $name: the tables lack the gloss or Abbe number of the file"; exit 1; }
compiles "$tmp/$name.c" "$name" all "$f"
gcc $warnings $render_flags -Iinclude -DNFF2C_SCENE="fxrt_builtin_$name" -c host_tests/nff2c_render.c \
    -o "$tmp/$name-render.o"
gcc $warnings $render_flags -Iinclude "$tmp/$name-render.o" "$tmp/$name.c" "$bin/libfxrt_scenes.a" "$bin/libfxrt.a" -o "$tmp/$name-render" -lm
for sampling in center grid; do
    "$bin/fxrt" "$f" --size $size --sampling "$sampling$([ $sampling = grid ] && echo :2)" -o "$tmp/$name-desktop.ppm"
    "$tmp/$name-render" ${size%x*} ${size#*x} $sampling "$tmp/$name.ppm" >/dev/null 2>"$tmp/err" ||
        { echo "check_nff2c: $name: $(cat "$tmp/err")"; exit 1; }
    cmp -s "$tmp/$name-desktop.ppm" "$tmp/$name.ppm" ||
        { echo "check_nff2c: $name: the image from the tables differs from fxrt's ($sampling sampling)"; exit 1; }
done
n=$((n + 1))
# --spd: the tables carry the SPD's ray tree (fxrt_builtin.spd), so the board
# traces the rays fxrt --spd counts: gears_1's transmitters have no mirror
# weight, and their mirror rays (which carry nothing, so the image is the same
# without them) show only in the counts
f="$spd/gears_1.nff"
name=gears_1_spd
if [ $have_spd = 1 ]; then
"$bin/nff2c" --spd --name "$name" "$f" -o "$tmp/$name.c"
compiles "$tmp/$name.c" "$name" gcc --spd --name "$name" "$f"
gcc $warnings $render_flags -Iinclude -DNFF2C_SCENE="fxrt_builtin_$name" -c host_tests/nff2c_render.c \
    -o "$tmp/$name-render.o"
gcc $warnings $render_flags -Iinclude "$tmp/$name-render.o" "$tmp/$name.c" "$bin/libfxrt_scenes.a" "$bin/libfxrt.a" -o "$tmp/$name-render" -lm
"$bin/fxrt" "$f" --spd --size $size --stats -o "$tmp/$name-desktop.ppm" 2>"$tmp/$name-desktop.stats"
"$tmp/$name-render" ${size%x*} ${size#*x} corners "$tmp/$name.ppm" >"$tmp/$name.stats" 2>"$tmp/err" ||
    { echo "check_nff2c: $name: $(cat "$tmp/err")"; exit 1; }
cmp -s "$tmp/$name-desktop.ppm" "$tmp/$name.ppm" ||
    { echo "check_nff2c: $name: the image from the tables differs from fxrt --spd's"; exit 1; }
grep -q "^reflected_rays: [1-9]" "$tmp/$name.stats" ||
    { echo "check_nff2c: $name: no reflected rays in the tables' --spd render"; exit 1; }
for count in primary_rays primary_hits shadow_rays reflected_rays refracted_rays; do
    [ "$(grep "^$count: " "$tmp/$name.stats")" = "$(grep "^$count: " "$tmp/$name-desktop.stats")" ] ||
        { echo "check_nff2c: $name: $count of the tables' render differs from fxrt --spd's:" \
               "$(grep "^$count: " "$tmp/$name.stats") against $(grep "^$count: " "$tmp/$name-desktop.stats")"; exit 1; }
done
n=$((n + 1))
fi
# the render program with clang's strict warnings too (the loop builds it with gcc)
[ -n "$same_as" ] ||
    clang $warnings -Iinclude -DNFF2C_SCENE=fxrt_builtin_balls_1 -c host_tests/nff2c_render.c -o "$tmp/render-clang.o"
# a scene with empty tables: no lights, no planes (ISO C has no empty initialiser)
printf 's 0 0 0 1\n' >"$tmp/no_lights.nff"
for name in no_lights; do
    "$bin/nff2c" "$tmp/$name.nff" -o - >"$tmp/$name.c"
    compiles "$tmp/$name.c" "$name" gcc "$tmp/$name.nff"
    n=$((n + 1))
done
# a file without geometry (a view only) is refused, as fxrt refuses it
printf 'v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\n' >"$tmp/view_only.nff"
set +e
"$bin/nff2c" "$tmp/view_only.nff" -o "$tmp/view_only.c" 2>"$tmp/err"; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "view_only.nff: empty scene: the file has no geometry" "$tmp/err" ||
    { echo "check_nff2c: a file without geometry gave exit $rc: $(cat "$tmp/err")"; exit 1; }
[ ! -e "$tmp/view_only.c" ] || { echo "check_nff2c: a file without geometry left output"; exit 1; }
set +e
"$bin/nff2c" host_tests/nff/nff_bad/unknown_keyword.nff -o "$tmp/bad.c" 2>"$tmp/err"; rc=$?
set -e
[ $rc -eq 1 ] || { echo "check_nff2c: a bad file gave exit $rc, not 1"; exit 1; }
grep -q "unknown_keyword.nff:[0-9]*:[0-9]*: " "$tmp/err" || { echo "check_nff2c: no line:column in: $(cat "$tmp/err")"; exit 1; }
[ ! -e "$tmp/bad.c" ] && [ ! -e "$tmp/bad.c.tmp" ] || { echo "check_nff2c: a bad file left output"; exit 1; }
set +e
"$bin/nff2c" --name 9lives "$valid" >/dev/null 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || { echo "check_nff2c: a bad --name gave exit $rc, not 2"; exit 1; }
# an output that cannot be created, after the scene and its tree are loaded
# (under LeakSanitizer: they must be freed on this path too)
set +e
"$bin/nff2c" "$valid" -o "$tmp/no-such-dir/balls_1.c" 2>"$tmp/err"; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "cannot create" "$tmp/err" ||
    { echo "check_nff2c: an output that cannot be created gave exit $rc: $(cat "$tmp/err")"; exit 1; }
if [ -n "$same_as" ]; then
    echo "check_nff2c: $bin/nff2c writes the tables $same_as/nff2c does for $n scenes; they render"\
         "(with $render_flags), with and without their BVH, as $bin/fxrt does at $size; errors refused"
else
    echo "check_nff2c: $n scenes compile (the SPD ones for host fixed, clang, float and Cortex-M0, and render"\
         "from the tables, with and without their BVH, as fxrt does at $size); errors refused"
fi
if [ $have_spd = 0 ]; then
    echo "check_nff2c: skipped the SPD scenes: they are not in $spd (set FXRT_SPD_DIR)"
    exit 77
fi
