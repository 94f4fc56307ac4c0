#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The Arduino library (make arduino, docs/ARDUINO.md) as a user's IDE builds it:
# Debian's arduino-builder and arduino-core-avr compile its example sketch
# `card` for the Arduino Mega 2560 (arduino:avr:mega:cpu=atmega2560).
#   run   (the library's own configuration: the tiny profile) the sketch calls
#         none of millis(), micros(), delay() (the linker's references, taken
#         before link-time optimisation can inline them away), its image keeps
#         .data's initial values in the first 64 KB of flash, and under
#         qemu-system-avr (scripts/mega2560_run.sh --no-icount) it sends the
#         bytes of `build/fxrt --builtin card -o F`
#   full  the same sketch with the full profile (FXRT_ARDUINO_TINY=0, given
#         as a build property, as arduino-cli's --build-property gives it)
#         compiles and links; not run: its .data lies beyond 64 KB of flash,
#         where qemu-system-avr 7.2 reads zeros
# Usage: check_arduino.sh [run|full]...   (default both)
# Exit 0 when every part passes, 1 otherwise (each failure says why).
set -u
cd "$(dirname "$0")/.."
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(run full)
for tool in arduino-builder avr-gcc avr-nm avr-objdump qemu-system-avr; do
    command -v "$tool" >/dev/null || { echo "check_arduino: no $tool (scripts/install_deps.sh test)"; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! make --no-print-directory -s arduino >"$tmp/make.log" 2>&1; then
    echo "check_arduino: make arduino failed:"; cat "$tmp/make.log"; exit 1
fi
cp -R build/arduino/fxrt/examples/card "$tmp/card"

# Compiles the sketch into $tmp/build-NAME with the build properties given.
# Debian's arduino-core-avr 1.8.7 expects avr-gcc 7's <float.h>, which gives
# C++11 DECIMAL_DIG (its WString.cpp uses it); Debian's gcc-avr 5.4 gives it
# to C99 only: the build property hands C++ the compiler's own value.
compile() {
    local name=$1 cpp_flags=$2 c_flags=$3
    mkdir -p "$tmp/build-$name"
    arduino-builder -compile -hardware /usr/share/arduino/hardware -hardware /usr/share/arduino-builder \
        -tools /usr/bin -fqbn arduino:avr:mega:cpu=atmega2560 -libraries build/arduino \
        -prefs="compiler.cpp.extra_flags=-DDECIMAL_DIG=__DECIMAL_DIG__ $cpp_flags" \
        -prefs="compiler.c.extra_flags=$c_flags" \
        -prefs="compiler.c.elf.extra_flags=-Wl,-ymillis -Wl,-ymicros -Wl,-ydelay" \
        -build-path "$tmp/build-$name" "$tmp/card/card.ino" >"$tmp/build-$name.log" 2>&1
    [ -f "$tmp/build-$name/card.ino.elf" ] || {
        echo "check_arduino: $name: arduino-builder failed:"; tail -20 "$tmp/build-$name.log"; return 1; }
    if grep -E 'reference to (millis|micros|delay)$' "$tmp/build-$name.log"; then
        echo "check_arduino: $name: the sketch calls millis(), micros() or delay(), which need Timer0"; return 1
    fi
    echo "check_arduino: $name: $(grep -E '^(Sketch uses|Global variables)' "$tmp/build-$name.log" | tr '\n' ' ')"
}

status=0
for part in "${parts[@]}"; do
    case $part in
    run)
        compile tiny "" "" || { status=1; continue; }
        elf=$tmp/build-tiny/card.ino.elf
        # .data's initial values: their load address (LMA) and size
        read -r size lma < <(avr-objdump -h "$elf" | awk '$2 == ".data" { print $3, $5 }')
        if [ $((0x$lma + 0x$size)) -gt 65536 ]; then
            echo "check_arduino: run: .data's initial values end at $((0x$lma + 0x$size)) bytes of flash," \
                 "beyond 64 KB: qemu-system-avr 7.2 would start the sketch with .data zeroed"
            status=1; continue
        fi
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
        compile full "-DFXRT_ARDUINO_TINY=0" "-DFXRT_ARDUINO_TINY=0" || status=1
        ;;
    *)
        echo "check_arduino: no part '$part' (run, full)"; exit 1 ;;
    esac
done
exit $status
