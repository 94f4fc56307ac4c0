#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The Arduino library (make arduino, docs/ARDUINO.md) as a user's IDE builds it:
# Debian's arduino-builder and arduino-core-avr compile its example sketches
# for the Arduino Mega 2560 (arduino:avr:mega:cpu=atmega2560).  Each sketch
# must call none of millis(), micros(), delay() (the linker's references,
# taken before link-time optimisation can inline them away), and a sketch that
# runs must keep .data's initial values in the first 64 KB of flash.
#   run    `card` (the library's own configuration: the tiny profile) under
#          qemu-system-avr (scripts/mega2560_run.sh --no-icount) sends the
#          bytes of `build/fxrt --builtin card -o F`
#   full   `card` with the full profile, as a user chooses it (a copy of the
#          library with FXRT_ARDUINO_TINY 0 in src/fxrt_arduino_config.h),
#          compiles and links with the full profile's code (the cone test);
#          not run: its .data lies beyond 64 KB of flash, where
#          qemu-system-avr 7.2 reads zeros
#   hello  `hello_sphere` (a scene of its own, tiny profile) under
#          qemu-system-avr sends its 30 rows of 40 pixels as text, no message
# Usage: check_arduino.sh [run|full|hello]...   (default all)
# Exit 0 when every part passes, 1 otherwise (each failure says why).
set -u
cd "$(dirname "$0")/.." || exit 1
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(run full hello)
for tool in arduino-builder avr-gcc avr-nm avr-objdump qemu-system-avr; do
    command -v "$tool" >/dev/null || { echo "check_arduino: no $tool (scripts/install_deps.sh test)"; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! make --no-print-directory -s arduino >"$tmp/make.log" 2>&1; then
    echo "check_arduino: make arduino failed:"; cat "$tmp/make.log"; exit 1
fi
cp -R build/arduino/fxrt/examples/. "$tmp/"
# The Arduino core's core.a, kept between runs (the same for every sketch here)
cache=$PWD/build/arduino-core-cache
mkdir -p "$cache"

# Compiles the sketch with the library in LIBRARIES into $tmp/build-NAME;
# checks its calls, and with `run` where its .data's initial values lie.
# Debian's arduino-core-avr 1.8.7 expects avr-gcc 7's <float.h>, which gives
# C++11 DECIMAL_DIG (its WString.cpp uses it); Debian's gcc-avr 5.4 gives it
# to C99 only: the build property hands C++ the compiler's own value.
compile() {
    local name=$1 sketch=$2 libraries=$3 run=${4:-} size lma
    mkdir -p "$tmp/build-$name"
    arduino-builder -compile -hardware /usr/share/arduino/hardware -hardware /usr/share/arduino-builder \
        -tools /usr/bin -fqbn arduino:avr:mega:cpu=atmega2560 -libraries "$libraries" -build-cache "$cache" \
        -prefs="compiler.cpp.extra_flags=-DDECIMAL_DIG=__DECIMAL_DIG__" \
        -prefs="compiler.c.elf.extra_flags=-Wl,-ymillis -Wl,-ymicros -Wl,-ydelay" \
        -build-path "$tmp/build-$name" "$tmp/$sketch/$sketch.ino" >"$tmp/build-$name.log" 2>&1
    elf=$tmp/build-$name/$sketch.ino.elf
    [ -f "$elf" ] || {
        echo "check_arduino: $name: arduino-builder failed:"; tail -20 "$tmp/build-$name.log"; return 1; }
    if grep -E 'reference to (millis|micros|delay)$' "$tmp/build-$name.log"; then
        echo "check_arduino: $name: the sketch calls millis(), micros() or delay(), which need Timer0"; return 1
    fi
    echo "check_arduino: $name: $(grep -E '^(Sketch uses|Global variables)' "$tmp/build-$name.log" | tr '\n' ' ')"
    [ -n "$run" ] || return 0
    # .data's initial values: their load address (LMA) and size
    read -r size lma < <(avr-objdump -h "$elf" | awk '$2 == ".data" { print $3, $5 }')
    if [ $((0x$lma + 0x$size)) -gt 65536 ]; then
        echo "check_arduino: $name: .data's initial values end at $((0x$lma + 0x$size)) bytes of flash," \
             "beyond 64 KB: qemu-system-avr 7.2 would start the sketch with .data zeroed"
        return 1
    fi
}

status=0
for part in "${parts[@]}"; do
    case $part in
    run)
        compile tiny card build/arduino run || { status=1; continue; }
        if ! { [ -x build/fxrt ] || nice make --no-print-directory -s build/fxrt; } ||
           ! build/fxrt --builtin card -o "$tmp/desktop.ppm"; then
            echo "check_arduino: run: build/fxrt --builtin card failed"; status=1; continue
        fi
        if ! scripts/mega2560_run.sh --no-icount "$elf" "$tmp/card.ppm" 60 >"$tmp/run.log"; then
            echo "check_arduino: run: the sketch failed under qemu-system-avr:"; cat "$tmp/run.log"; status=1; continue
        fi
        if ! cmp -s "$tmp/desktop.ppm" "$tmp/card.ppm"; then
            echo "check_arduino: run: the sketch's PPM differs from build/fxrt's ($(cmp "$tmp/desktop.ppm" "$tmp/card.ppm" 2>&1 | head -1))"
            status=1; continue
        fi
        echo "check_arduino: run: the sketch card under qemu-system-avr sends build/fxrt's bytes ($(wc -c <"$tmp/card.ppm") bytes)"
        ;;
    full)
        mkdir -p "$tmp/libraries"
        cp -R build/arduino/fxrt "$tmp/libraries/"
        config=$tmp/libraries/fxrt/src/fxrt_arduino_config.h
        sed -i 's/^#define FXRT_ARDUINO_TINY 1$/#define FXRT_ARDUINO_TINY 0/' "$config"
        if ! grep -q '^#define FXRT_ARDUINO_TINY 0$' "$config"; then
            echo "check_arduino: full: no line '#define FXRT_ARDUINO_TINY 1' in src/fxrt_arduino_config.h"
            status=1; continue
        fi
        compile full card "$tmp/libraries" || { status=1; continue; }
        # the full profile's code: the cone test, which the tiny profile leaves out
        if ! avr-nm "$elf" | grep -q ' fxrt_hit_cone$'; then
            echo "check_arduino: full: no fxrt_hit_cone in the sketch: the library did not take the full profile"; status=1
        fi
        ;;
    hello)
        compile hello hello_sphere build/arduino run || { status=1; continue; }
        if ! scripts/mega2560_run.sh --no-icount --text "$elf" "$tmp/hello.txt" 60 >"$tmp/hello.log"; then
            echo "check_arduino: hello: the sketch failed under qemu-system-avr:"; cat "$tmp/hello.log" "$tmp/hello.txt"
            status=1; continue
        fi
        # 30 lines "row N: r,g,b ..." of 40 pixels, N from 0
        if ! awk 'NF != 42 || $1 != "row" || $2 != (NR - 1) ":" { bad = 1 } END { exit bad || NR != 30 }' "$tmp/hello.txt"; then
            echo "check_arduino: hello: not 30 rows of 40 pixels:"; head -c 400 "$tmp/hello.txt"; status=1; continue
        fi
        echo "check_arduino: hello: the sketch hello_sphere under qemu-system-avr sends its 30 rows"
        ;;
    *)
        echo "check_arduino: no part '$part' (run, full, hello)"; exit 1 ;;
    esac
done
exit $status
