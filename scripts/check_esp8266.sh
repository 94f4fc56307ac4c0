#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The ESP8266 (Xtensa lx106, no FPU): compile and link only, as there is no
# emulator for that core here.  For the full and the tiny profile, fixed build:
#   - the library (LIB_SRCS) and the built-in scenes (SCENE_SRCS) compile with
#     Debian's xtensa-lx106-elf-gcc and picolibc-xtensa-lx106-elf, -std=c99 -Os
#     -mlongcalls -mtext-section-literals (the flags the ESP8266 Arduino core and
#     ESP8266_RTOS_SDK build with) and the project's warnings, -Werror;
#   - the objects call no floating-point helper, math function or heap
#     (scripts/check_fixed_objects.sh with the lx106 nm);
#   - tests/consumer/card.c links with them into an ELF at the ESP8266's
#     addresses (flash mapped at 0x40200000, 80 KB of data RAM at 0x3ffe8000);
#   - the .text of the library's objects and of the ELF is printed (the text
#     column of size: code, literals and read-only data).
# Debian's libgcc for lx106 leaves out the integer division and 64-bit multiply
# helpers, which the ESP8266's mask ROM holds: the link gives them their ROM
# addresses (those of the SDKs' eagle.rom.addr.v6.ld).  card.c's fopen, fwrite,
# fclose, fprintf and remove are stubs that write nothing (below: why), and
# picolibc's dummyhost library gives stderr.
# Exit 0 when every check holds; 1 otherwise, each failure printed.
set -u
failed=0
fail() { echo "check_esp8266: $*" >&2; failed=1; }
cd "$(dirname "$0")/.." || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cc=xtensa-lx106-elf-gcc
specs=/usr/lib/xtensa-lx106-elf/picolibc.specs
if ! command -v "$cc" >/dev/null || [ ! -f "$specs" ]; then
    echo "check_esp8266: $cc or $specs missing (scripts/install_deps.sh)" >&2
    exit 1
fi
flags=(--specs="$specs" -std=c99 -Os -mlongcalls -mtext-section-literals -ffunction-sections -fdata-sections)
rom=(__divsi3=0x4000dc88 __udivsi3=0x4000e21c __umodsi3=0x4000e268
    __divdi3=0x4000ce60 __udivdi3=0x4000d310 __umoddi3=0x4000d770 __muldi3=0x40000650)
memory=(__flash=0x40200000 __flash_size=0x100000 __ram=0x3ffe8000 __ram_size=0x14000)
# picolibc.ld puts .literal sections (picolibc's crt0 has one) after the code,
# and lx106's l32r loads only from below: the script with each beside its code
sed -e 's/\*(\.text\.unlikely \.text\.unlikely\.\*)/*(.literal.unlikely .text.unlikely .literal.unlikely.* .text.unlikely.*)/' \
    -e 's/\*(\.text\.startup \.text\.startup\.\*)/*(.literal.startup .text.startup .literal.startup.* .text.startup.*)/' \
    -e 's/\*(\.text \.text\.\* /*(.literal .text .literal.* .text.* /' \
    /usr/lib/xtensa-lx106-elf/lib/picolibc.ld >"$tmp/esp8266.ld"
# shellcheck disable=SC2054 # -Wl,--gc-sections is one flag
link_flags=(-T "$tmp/esp8266.ld" -Wl,--gc-sections --oslib=dummyhost)
# card.c's file calls, on a board the SDK's (UART or flash): picolibc's stdio
# pulls in its printf, which Debian builds without -mlongcalls, and whose calls
# of the ROM's helpers cannot reach the ROM from flash
cat >"$tmp/stdio_stubs.c" <<'EOF_C'
#include <stdio.h>
static int sink;
FILE *fopen(const char *path, const char *mode) { (void)path; (void)mode; return (FILE *)&sink; }
size_t fwrite(const void *bytes, size_t size, size_t count, FILE *file) { (void)bytes; (void)size; (void)file; return count; }
int fclose(FILE *file) { (void)file; return 0; }
int fprintf(FILE *file, const char *format, ...) { (void)file; (void)format; return 0; }
int remove(const char *path) { (void)path; return 0; }
EOF_C
for sym in "${rom[@]}" "${memory[@]}"; do link_flags+=("-Wl,--defsym=$sym"); done
read -r -a warnings <<<"$(make --no-print-directory -s print-warnings)"
read -r -a sources <<<"$(make --no-print-directory -s print-LIB_SRCS) $(make --no-print-directory -s print-SCENE_SRCS)"
read -r -a lib_sources <<<"$(make --no-print-directory -s print-LIB_SRCS)"

text_of() { # objects...: the sum of their .text sizes (Berkeley format)
    xtensa-lx106-elf-size "$@" | awk 'NR > 1 { t += $1 } END { print t + 0 }'
}

check_profile() { # full or tiny: messages on stdout and stderr, status 0 when all hold
    local profile=$1 out=$tmp/$1 src obj objects=() lib_objects=()
    local config=(-DFXRT_NUMBER=0 "-DFXRT_CONFIG_FILE=\"fxrt/profiles/$profile.h\"")
    for src in "${sources[@]}"; do
        obj=$out/${src%.c}.o
        mkdir -p "$(dirname "$obj")"
        nice "$cc" "${warnings[@]}" "${flags[@]}" "${config[@]}" -Iinclude -Isrc -c "$src" -o "$obj" \
            2>"$obj.log" || { fail "$profile: $src does not compile:"; head -n 20 "$obj.log" >&2; continue; }
        objects+=("$obj")
    done
    [ ${#objects[@]} -eq ${#sources[@]} ] || return 1
    for src in "${lib_sources[@]}"; do lib_objects+=("$out/${src%.c}.o"); done
    NM=xtensa-lx106-elf-nm scripts/check_fixed_objects.sh "${objects[@]}" >/dev/null ||
        fail "$profile: the fixed build's objects need floating-point or heap symbols (above)"
    for src in tests/consumer/card.c "$tmp/stdio_stubs.c"; do
        obj=$out/program-$(basename "${src%.c}").o
        nice "$cc" "${warnings[@]}" "${flags[@]}" "${config[@]}" -Iinclude -c "$src" -o "$obj" 2>"$obj.log" ||
            { fail "$profile: $src does not compile:"; head -n 20 "$obj.log" >&2; return 1; }
    done
    nice "$cc" "${flags[@]}" "$out"/program-*.o "${objects[@]}" "${link_flags[@]}" -o "$out/card.elf" \
        2>"$out/link.log" || { fail "$profile: card.elf does not link:"; head -n 20 "$out/link.log" >&2; return 1; }
    echo "check_esp8266: $profile profile, lx106 -Os: library .text $(text_of "${lib_objects[@]}") bytes" \
        "($(text_of "${objects[@]}") with the scenes); card.elf .text $(text_of "$out/card.elf") bytes"
    return $failed
}

# both profiles at once, their messages in this order
for profile in full tiny; do check_profile "$profile" >"$tmp/$profile.out" 2>&1 & done
for profile in full tiny; do wait -n || failed=1; done
cat "$tmp/full.out" "$tmp/tiny.out"
exit $failed
