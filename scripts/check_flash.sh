#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# FXRT_SCENE_IN_FLASH 1 reads scene arrays and the library's tables only
# through fxrt_flash.h's accessors: the library built with
# host_tests/configs/fxrt_config_flash.h renders nff2c's tables of SPD scenes
# (spheres, polygons, patches, cones, the BVH; and host_tests/nff/
# nff_distribution.nff: area lights, gloss, dispersion) with every FXRT_FLASH
# table scrambled and the accessors unscrambling (host_tests/flash_guard.c),
# and each image must equal `build/fxrt` of the file byte for byte.  The
# self-test: built with FXRT_SCENE_IN_FLASH 0 (plain reads of the scene), the
# same program must give another image.  Needs build/fxrt and build/nff2c.
# Without the SPD files (FXRT_SPD_DIR, default ../shared/spd) only the
# directives' file is rendered.
set -u
cd "$(dirname "$0")/.."
spd=${FXRT_SPD_DIR:-../shared/spd}
cc=${CC:-gcc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
warnings=$(make --no-print-directory -s print-warnings)
config=(-Ihost_tests -DFXRT_CONFIG_FILE='"configs/fxrt_config_flash.h"' -DFXRT_NUMBER=0)
srcs="$(make --no-print-directory -s print-LIB_SRCS) $(make --no-print-directory -s print-SCENE_SRCS)"
fail=0
build_lib() { # folder, extra flags: the library and scenes with the configuration, two at a time
    local dir=$1 src n=0 bad=0; shift
    mkdir -p "$tmp/$dir"
    for src in $srcs; do
        # shellcheck disable=SC2086 # the warning list is several words
        $cc $warnings -O1 "${config[@]}" "$@" -Iinclude -Isrc -c "$src" -o "$tmp/$dir/$(basename "$src" .c).o" &
        n=$((n + 1))
        if [ $n -ge 2 ]; then wait -n || bad=1; n=$((n - 1)); fi
    done
    while [ $n -gt 0 ]; do wait -n || bad=1; n=$((n - 1)); done
    return $bad
}
if ! build_lib flash || ! build_lib plain -DFXRT_SCENE_IN_FLASH=0; then
    echo "check_flash: the library does not build with configs/fxrt_config_flash.h"; exit 1
fi
scenes=("$PWD/host_tests/nff/nff_distribution.nff")
for s in balls_1 gears_1 teapot_1 rings_1 tree_1; do
    [ -f "$spd/$s.nff" ] && scenes+=("$spd/$s.nff")
done
for file in "${scenes[@]}"; do
    name=$(basename "$file" .nff) spd_flag=()
    [ "$file" != "${scenes[0]}" ] && spd_flag=(--spd)
    if ! build/nff2c "${spd_flag[@]}" --name "$name" "$file" -o "$tmp/$name.c" 2>"$tmp/err" ||
        ! build/fxrt "${spd_flag[@]}" --size 16x16 "$file" -o "$tmp/$name-desk.ppm" 2>"$tmp/err"; then
        echo "check_flash: $name: nff2c or fxrt failed:"; cat "$tmp/err"; fail=1; continue
    fi
    for lib in flash plain; do
        # shellcheck disable=SC2086
        if ! $cc $warnings -O1 "${config[@]}" -Iinclude -DNFF2C_SCENE="fxrt_builtin_$name" \
                $([ $lib = plain ] && echo -DFXRT_SCENE_IN_FLASH=0) host_tests/flash_guard.c "$tmp/$name.c" \
                "$tmp/$lib"/*.o -o "$tmp/guard-$lib" 2>"$tmp/err"; then
            echo "check_flash: $name: the guard program does not build:"; head -5 "$tmp/err"; fail=1; continue
        fi
        "$tmp/guard-$lib" 16 16 "$tmp/$name-$lib.ppm" >"$tmp/reads" || { fail=1; continue; }
        if [ $lib = flash ]; then
            if cmp -s "$tmp/$name-desk.ppm" "$tmp/$name-flash.ppm"; then
                echo "check_flash: $name from scrambled flash tables equals build/fxrt's ($(cat "$tmp/reads"))"
            else
                echo "check_flash: $name from scrambled flash tables differs from build/fxrt's"; fail=1
            fi
        elif cmp -s "$tmp/$name-desk.ppm" "$tmp/$name-plain.ppm"; then
            echo "check_flash: self-test: $name with FXRT_SCENE_IN_FLASH 0 still equals build/fxrt's"; fail=1
        else
            echo "check_flash: self-test: $name with FXRT_SCENE_IN_FLASH 0 (plain reads) differs, as it must"
        fi
    done
done
exit $fail
