#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Compiles the library (LIB_SRCS) and the built-in scenes (SCENE_SRCS) with
# avr-gcc for the ATmega2560, where int and size_t have 16 bits, with the
# project's warnings and -Werror, in the fixed build's full and tiny profiles
# and in the float build (the Mega's soft-float comparison, make bench-boards):
# a shift count past int's width, a constant or a comparison that depends on a
# 32-bit int fails here, and so does a C99 <math.h> function avr-libc lacks.  Usage: check_int16.sh (from the repository's top).
set -u
cc=${AVR_CC:-avr-gcc}
if ! command -v "$cc" > /dev/null; then
    echo "check_int16: $cc not found (Debian: apt-get install gcc-avr avr-libc)" >&2
    exit 1
fi
warnings=$(make -s print-WARNINGS)
srcs="$(make -s print-LIB_SRCS) $(make -s print-SCENE_SRCS)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
for build in "full 0" "tiny 0" "full 1"; do
    read -r profile number <<<"$build"
    for src in $srcs; do
        obj="$tmp/$profile-$number-$(basename "$src" .c).o"
        # shellcheck disable=SC2086 # the warning list is several words
        if ! "$cc" -mmcu=atmega2560 -Os $warnings -DFXRT_NUMBER="$number" \
            "-DFXRT_CONFIG_FILE=\"fxrt/profiles/$profile.h\"" \
            -Iinclude -Isrc -c "$src" -o "$obj" 2> "$tmp/err"; then
            echo "check_int16: $src ($profile profile, FXRT_NUMBER $number) fails on AVR:" >&2
            cat "$tmp/err" >&2
            fail=1
        fi
    done
done
[ "$fail" = 0 ] || exit 1
echo "check_int16: library and scenes compile for AVR (16-bit int) with -Werror: fixed full and tiny profiles, float"
