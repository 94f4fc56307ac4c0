#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Installs what `make test` (with the argument bench, `make bench`; with
# instructions, `make bench-instructions`; with boards,
# the Mega 2560 part of `make bench-boards`) needs and
# this machine lacks, from Debian's packages.  Prints what it installs; needs
# root (CI runs as root).  Does nothing when all is present.
# Usage: install_deps.sh [test|bench|instructions|boards]
set -eu

list=${1:-test}
missing=()
need() { # package, test command
    if ! eval "$2" >/dev/null 2>&1; then missing+=("$1"); fi
}
case $list in
bench) # scripts/bench.py, GNU time for the peak memory, POV-Ray to compare with,
    # and valgrind for scripts/bench_instructions.sh, which make bench runs last
    need python3 'command -v python3'
    need time    'env time --version 2>&1 | grep -q GNU'
    need povray  'command -v povray'
    need valgrind 'command -v valgrind'
    ;;
instructions) # make bench-instructions: scripts/bench_instructions.sh's callgrind
    need valgrind 'command -v valgrind'
    ;;
boards) # make bench-boards: the Mega 2560's cycles under simavr
    need gcc-avr  'command -v avr-gcc'
    need avr-libc 'test -f /usr/lib/avr/include/stdint.h'
    need simavr   'command -v simavr'
    ;;
test)
    need make          'command -v make'
    need g++           'command -v g++'
    need clang         'command -v clang && command -v clang++'
    # libFuzzer (make fuzz, and its short run in make test): a fuzz target links
    need libclang-rt-14-dev '(probe=$(mktemp) && echo "int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { (void)d; return (int)n * 0; }" | clang -x c -fsanitize=fuzzer - -o "$probe"; ok=$?; rm -f "$probe"; exit $ok)'
    need pkg-config    'command -v pkg-config'
    need cmake         'command -v cmake'
    need groff-base    'command -v groff'
    need python3       'command -v python3'
    need libgtest-dev  'test -f /usr/include/gtest/gtest.h && ls /usr/lib/*/libgtest.a'
    need libopenimageio-dev 'pkg-config --exists OpenImageIO'
    need openimageio-tools  'command -v oiiotool'
    need gcc-arm-none-eabi  'command -v arm-none-eabi-gcc'
    need picolibc-arm-none-eabi 'test -d /usr/lib/picolibc/arm-none-eabi'
    need libnewlib-arm-none-eabi 'test -d /usr/lib/arm-none-eabi/newlib || test -d /usr/lib/arm-none-eabi/lib'
    need gcc-riscv64-unknown-elf 'command -v riscv64-unknown-elf-gcc'
    need picolibc-riscv64-unknown-elf 'test -d /usr/lib/picolibc/riscv64-unknown-elf'
    need qemu-system-arm    'command -v qemu-system-arm'
    need qemu-system-misc   'command -v qemu-system-riscv32'
    # the ESP8266 compile-and-link check (scripts/check_esp8266.sh)
    need gcc-xtensa-lx106   'command -v xtensa-lx106-elf-gcc'
    need picolibc-xtensa-lx106-elf 'test -f /usr/lib/xtensa-lx106-elf/picolibc.specs'
    # the 16-bit int check for the ATmega2560 (scripts/check_int16.sh)
    need gcc-avr            'command -v avr-gcc'
    need avr-libc           'test -f /usr/lib/avr/include/stdint.h'
    # the Arduino library's sketch for the Mega 2560 (scripts/check_arduino.sh)
    need arduino-builder    'command -v arduino-builder'
    need arduino-core-avr   'test -f /usr/share/arduino/hardware/arduino/avr/platform.txt'
    # GNU parallel (not moreutils' parallel) for scripts/farm.sh (scripts/check_farm.sh)
    need parallel           'parallel --version | grep -q "GNU parallel"'
    # ffprobe reads fxrt's YUV4MPEG2 films (scripts/check_film.sh)
    need ffmpeg             'command -v ffprobe'
    ;;
*)
    echo "usage: install_deps.sh [test|bench|instructions|boards]" >&2
    exit 2
    ;;
esac

if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi
echo "install_deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: not root; install them with:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
fi
echo "install_deps: installing with apt-get (as root) ..."
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: installed ${missing[*]}"
