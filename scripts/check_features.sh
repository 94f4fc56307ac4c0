#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The feature switches of fxrt_options.h, one build each: the library's sources
# and tests/features/probe.c compiled with -DFXRT_<SWITCH>=0 (the project's
# warnings, -Werror, under ASan and UBSan), and one build with the tiny profile
#  - refuse a scene that needs the part left out: fxrt_scene_check and
#    fxrt_scene_prepare with FXRT_ERR_FEATURE and the part at fault (a kind's
#    first primitive, the first material or light that asks for it), the NFF
#    reader at the keyword's or directive word's line and column with a
#    message naming the switch,
#    fxrt_bvh_build with FXRT_ERR_FEATURE (`probe check`, which the full build
#    passes too, accepting every part);
#  - render a scene without it to the bytes the full build renders (and the
#    full build's image of it differs from the one with the part: it shows);
#  - the masks FXRT_CAMERA_MASK and FXRT_SAMPLING_MASK with one bit: the other camera
#    kinds and sampling modes refused, the probe's scene the full build's bytes;
#  - the tiny profile: what it leaves out refused, the spheres, the plane and
#    the checker drawn with the full build's bytes.
# Usage: scripts/check_features.sh (CC=clang to use clang).  Exit 0 pass, 1 fail.
set -u
cd "$(dirname "$0")/.."
cc=${CC:-gcc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
warnings=$(make --no-print-directory -s print-warnings)
# every build runs under ASan and UBSan (the project's flags for them: -O1, and
# any finding stops the probe with a failure)
sanitize=$(make --no-print-directory -s print-asan-flags)
srcs=$(make --no-print-directory -s print-LIB_SRCS)
fail=0

# switch:the letter of its part in `probe render` (none for the BVH, the
# NFF directives and text)
switches="SPHERES:s PLANES:l POLYGONS:p PATCHES:t CONES:c BVH: PATTERNS:k BEER_LAMBERT:a DISPERSION:d AREA_LIGHTS:r"
switches+=" GLOSS:g LENS:e EXACT_FRESNEL:x SCHLICK_FRESNEL:h NFF_DIRECTIVES:"
switches+=" TEXT:"
all_kinds=slptckadrgexh
# masks with one bit: the probe's scenes (pin-hole, centre sampling) need no more
masks="CAMERA_MASK=FXRT_CAMERA_BIT_PINHOLE SAMPLING_MASK=FXRT_SAMPLING_BIT_CENTER"

build() { # name, flags...
    local name=$1
    shift
    # shellcheck disable=SC2086 # the word lists split on purpose
    $cc $warnings $sanitize -Iinclude -Isrc "$@" $srcs tests/features/probe.c -o "$tmp/$name" >"$tmp/$name.log" 2>&1
}

# the builds, two at a time
n=0
build full &
for entry in $switches; do
    name=${entry%%:*}
    build "$name" "-DFXRT_$name=0" &
    n=$((n + 1))
    [ $((n % 2)) -eq 1 ] && wait
done
for mask in $masks; do
    build "${mask%%=*}" "-DFXRT_$mask" &
    n=$((n + 1))
    [ $((n % 2)) -eq 1 ] && wait
done
# and the tiny profile, every switch of it at once
build tiny "-DFXRT_CONFIG_FILE=\"fxrt/profiles/tiny.h\""
wait

if [ ! -x "$tmp/full" ]; then
    echo "the full build of the probe fails:"; head -5 "$tmp/full.log"; exit 1
fi
if ! out=$("$tmp/full" check); then
    echo "the full build does not take every part:"; echo "$out"; fail=1
fi
"$tmp/full" render $all_kinds "$tmp/full_all.ppm" || fail=1

probe_check() { # build name, label: its `probe check`; 1 when it did not build
    if [ ! -x "$tmp/$1" ]; then
        echo "$2: the library or the probe does not build:"; head -5 "$tmp/$1.log"; fail=1; return 1
    fi
    if out=$("$tmp/$1" check); then
        echo "$2: $out"
    else
        echo "$2: the build does not refuse what it leaves out:"; echo "$out"; fail=1
    fi
}

for entry in $switches; do
    name=${entry%%:*}
    kind=${entry#*:}
    probe_check "$name" "FXRT_$name=0" || continue
    kinds=${all_kinds//$kind/}
    [ -n "$kind" ] || kinds=$all_kinds
    if ! "$tmp/$name" render "$kinds" "$tmp/$name.ppm" || ! "$tmp/full" render "$kinds" "$tmp/${name}_full.ppm"; then
        fail=1
    elif ! cmp -s "$tmp/$name.ppm" "$tmp/${name}_full.ppm"; then
        echo "FXRT_$name=0: the scene of '$kinds' renders other bytes than the full build's"; fail=1
    elif [ -n "$kind" ] && cmp -s "$tmp/$name.ppm" "$tmp/full_all.ppm"; then
        echo "FXRT_$name=0: the scene of '$kinds' looks as the one with '$kind' does: the test sees nothing"; fail=1
    else
        echo "FXRT_$name=0: the scene of '$kinds' renders the full build's bytes"
    fi
done
for mask in $masks; do
    name=${mask%%=*}
    probe_check "$name" "FXRT_$mask" || continue
    if ! "$tmp/$name" render $all_kinds "$tmp/$name.ppm"; then
        fail=1
    elif ! cmp -s "$tmp/$name.ppm" "$tmp/full_all.ppm"; then
        echo "FXRT_$mask: the scene of '$all_kinds' renders other bytes than the full build's"; fail=1
    else
        echo "FXRT_$mask: the scene of '$all_kinds' renders the full build's bytes"
    fi
done
# the tiny profile: the parts it keeps (spheres, the plane, the checker)
if probe_check tiny "the tiny profile"; then
    if ! "$tmp/tiny" render slk "$tmp/tiny.ppm" || ! "$tmp/full" render slk "$tmp/tiny_full.ppm"; then
        fail=1
    elif ! cmp -s "$tmp/tiny.ppm" "$tmp/tiny_full.ppm"; then
        echo "the tiny profile: the scene of 'slk' renders other bytes than the full build's"; fail=1
    else
        echo "the tiny profile: the scene of 'slk' renders the full build's bytes"
    fi
fi
exit $fail
