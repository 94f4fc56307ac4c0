#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The Arduino Mega 2560 cases: each renders a scene on the Mega under
# qemu-system-avr (ports/mega2560, scripts/mega2560_run.sh) and compares the PPM
# byte for byte with the desktop fixed build's (build/fxrt) of the same scene,
# size and sampling.  A case is "SCENE WxH SAMPLING PROFILE [spd]": SAMPLING
# `default` is the scene's own; PROFILE full or tiny (include/fxrt/profiles/tiny.h),
# the library's build on the Mega (the desktop's is the full one); `spd`: the
# SPD file SCENE.nff (FXRT_SPD_DIR, default ../shared/spd) as tools/nff2c --spd's
# tables in flash (mega2560.mk's MEGA_NFF=1), against `build/fxrt --spd` of the
# file; skipped without the SPD files.
# Usage: mega2560_test.sh [CASE...]   (default: every case below)
set -u
cd "$(dirname "$0")/.."
spd_dir=${FXRT_SPD_DIR:-../shared/spd}
cases=("card 32x32 default full" "card 32x32 corners full" "whitted 40x30 default full"
       "whitted 64x48 default full" "tiny 64x48 default tiny" "balls_1 64x64 default full spd")
[ $# -gt 0 ] && cases=("$@")
out=build/mega2560/test
mkdir -p "$out"
status=0
for c in "${cases[@]}"; do
    read -r scene size sampling profile source <<<"$c"
    name="$scene-$size-$sampling-$profile" mine="$out/$scene-$size-$sampling-$profile.ppm"
    desk="$out/desktop-$scene-$size-$sampling.ppm"
    make_sampling= desk_sampling=() desk_scene=(--builtin "$scene") nff=0
    [ "$sampling" != default ] && make_sampling=$sampling desk_sampling=(--sampling "$sampling")
    if [ "${source:-}" = spd ]; then
        if [ ! -f "$spd_dir/$scene.nff" ]; then
            echo "mega2560: $name: skipped, the SPD files are not in $spd_dir"; continue
        fi
        desk_scene=(--spd "$spd_dir/$scene.nff") nff=1
    fi
    if ! build/fxrt "${desk_scene[@]}" --size "$size" "${desk_sampling[@]}" -o "$desk"; then
        echo "mega2560: $name: build/fxrt failed"; status=1; continue
    fi
    elf=build/mega2560/demo-$scene-$size${make_sampling:+-$make_sampling}-$profile.elf
    if ! nice make --no-print-directory -s "$elf" MEGA_SCENE="$scene" MEGA_SIZE="$size" \
            MEGA_SAMPLING="$make_sampling" MEGA_PROFILE="$profile" MEGA_NFF=$nff SPD_DIR="$spd_dir" \
            >"$out/$name.build" 2>&1; then
        echo "mega2560: $name: the build failed:"; tail -20 "$out/$name.build"; status=1; continue
    fi
    rm -f "$mine"
    if ! scripts/mega2560_run.sh "$elf" "$mine" 120 >"$out/$name.log"; then
        echo "mega2560: $name: the demo failed:"; cat "$out/$name.log"; status=1; continue
    fi
    if ! cmp -s "$desk" "$mine"; then
        echo "mega2560: $name differs from the desktop's ($(cmp "$desk" "$mine" 2>&1 | head -1))"; status=1; continue
    fi
    echo "mega2560: $name equals the desktop's, byte for byte ($(grep stack_bytes "$out/$name.log"))"
done
exit $status
