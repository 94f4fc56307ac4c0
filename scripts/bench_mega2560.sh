#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The Arduino Mega 2560's rows of the board table (make bench-boards): clock
# cycles per pixel of the fixed and of the soft-float build of the Mega's demo
# (ports/mega2560, built with MEGA_COUNTER=1: Timer1 counts the render's cycles)
# under simavr, which simulates the ATmega2560's cycles exactly; QEMU's AVR
# machine gives no count (docs/BOARDS.md).  The sizes are the fixed program's
# (avr-size), the stack the most it used (painted and checked at run time), and
# the peak RAM .data + .bss + stack (the demo allocates nothing).  On AVR,
# avr-gcc's float and double are both IEEE binary32 and avr-libc's arithmetic
# is hand-written assembly.
# Usage: bench_mega2560.sh
set -eu
cd "$(dirname "$0")/.."
cases=("whitted 40x30" "card 32x32")
value() { sed -n "s/^$1: \(.*\)\.$/\1/p" <<<"$2"; }
cycles() { # scene size profile: the count build's lines under simavr (make mega2560-cycles)
    make --no-print-directory -s mega2560-cycles MEGA_SCENE="$1" MEGA_SIZE="$2" MEGA_PROFILE="$3"
}
command -v simavr >/dev/null || { echo "bench_mega2560: simavr is missing (apt-get install simavr)" >&2; exit 1; }
echo
echo "The Arduino Mega 2560 (ATmega2560, 16 MHz, full profile): clock cycles per pixel under simavr (exact; QEMU's AVR machine counts nothing), fixed against avr-libc's soft float (binary32), each scene's own sampling; the fixed program's sizes, stack and peak RAM."
echo
echo "| board | scene | fixed cycles/pixel | float cycles/pixel | float / fixed | .text | .data | .bss | stack | peak RAM |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for c in "${cases[@]}"; do
    read -r scene size <<<"$c"
    fixed=$(cycles "$scene" "$size" full) float=$(cycles "$scene" "$size" float)
    fi=$(value cycles_per_pixel "$fixed") fl=$(value cycles_per_pixel "$float") stack=$(value stack_bytes "$fixed")
    [ -n "$fi" ] && [ -n "$fl" ] && [ -n "$stack" ] ||
        { echo "bench_mega2560: $scene $size failed: $fixed / $float" >&2; exit 1; }
    read -r text data bss <<<"$(avr-size -A "build/mega2560/demo-$scene-$size-full-count.elf" |
        awk '$1==".text"{t=$2} $1==".data"{d=$2} $1==".bss"{b=$2} END{print t+0, d+0, b+0}')"
    printf '| ATmega2560 (mega2560) | %s %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$scene" "$size" \
        "$fi" "$fl" "$(awk -v a="$fl" -v b="$fi" 'BEGIN { printf "%.2fx", a / b }')" \
        "$text" "$data" "$bss" "$stack" $((data + bss + stack))
done
