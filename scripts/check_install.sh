#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# make install, its pkg-config files and man page, and make lib, as a user meets
# them (everything outside build/ goes to a temporary folder):
# - make install DESTDIR=T PREFIX=/usr builds nothing when the libraries and
#   programs are up to date, installs exactly the headers, the six archives, the
#   four pkg-config files, the four programs and fxrt.1 (modes 644 and 755), and
#   make uninstall removes every one;
# - the pkg-config files give FXRT_VERSION, the prefix and each number type's
#   define and library;
# - tests/consumer/Makefile builds card.c against make install PREFIX=T through
#   pkg-config, and its images equal build/fxrt --builtin card's bytes;
# - the man page renders with groff without a warning and names exactly the long
#   options fxrt --help lists;
# - make lib refuses an unknown CPU and a missing configuration header, and with
#   tests/consumer/fxrt_config_small.h builds for cortex-m0 (card.c links with it
#   under arm-none-eabi-gcc, and it needs no floating point or heap) and for the
#   host (card.c renders the same bytes; a program sees the header's depth and
#   multiply in the library); with CONFIG=include/fxrt/profiles/tiny.h for the
#   host, card.c and the scenes compiled against the installed profile header
#   (-I PREFIX/include) link with it and render the card's bytes (the card is
#   within the tiny profile: spheres, lights on spheres, depth 3).
# Exit 0 when all pass, 1 with what failed.
set -u
cd "$(dirname "$0")/.." || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
B=build
jobs=${JOBS:-2}
failed=0
fail() {
    echo "check_install: $*" >&2
    failed=1
}
mk() { make --no-print-directory "$@"; }
version=$(sed -n 's/^#define FXRT_VERSION "\(.*\)"$/\1/p' include/fxrt_version.h)

mk -s -j"$jobs" libs tools >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "make libs tools failed"; exit 1; }

# ---- make install: nothing built, exactly these files ----------------------
stage=$tmp/stage
extra=$(mk -n install DESTDIR="$stage" PREFIX=/usr | grep -Ev '^(install|sed|chmod|mkdir|scripts/cli_man.py) |^[[:space:]]')
[ -z "$extra" ] || fail "make install would build more than the man page: $extra"
mk -s install DESTDIR="$stage" PREFIX=/usr >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log" >&2; fail "make install DESTDIR=... PREFIX=/usr failed"; }
{
    for h in include/*.h include/fxrt/profiles/*.h include/fxrt/flash/*.h; do echo "644 usr/include/${h#include/}"; done
    for l in libfxrt libfxrt-float libfxrt-double libfxrt_scenes libfxrt_scenes-float libfxrt_scenes-double; do
        echo "644 usr/lib/$l.a"
    done
    for p in fxrt fxrt-float fxrt-double fxrt-scenes; do echo "644 usr/lib/pkgconfig/$p.pc"; done
    for p in fxrt fxrt-float fxrt-double nff2c; do echo "755 usr/bin/$p"; done
    echo "644 usr/share/man/man1/fxrt.1"
} | sort -k2 >"$tmp/expected"
(cd "$stage" && find . ! -type d -printf '%m %P\n' | sort -k2) >"$tmp/installed"
if ! diff -u "$tmp/expected" "$tmp/installed" >"$tmp/diff"; then
    fail "make install installed other files or modes than expected (- expected, + installed):"
    cat "$tmp/diff" >&2
fi
cmp -s "$B/libfxrt.a" "$stage/usr/lib/libfxrt.a" || fail "the installed libfxrt.a is not build/libfxrt.a"

# ---- the pkg-config files ---------------------------------------------------
pc() { PKG_CONFIG_PATH=$stage/usr/lib/pkgconfig PKG_CONFIG_LIBDIR=$stage/usr/lib/pkgconfig pkg-config "$@"; }
for entry in "fxrt 0 -lfxrt" "fxrt-float 1 -lfxrt-float -lm" "fxrt-double 2 -lfxrt-double -lm"; do
    read -r name number libs <<<"$entry"
    [ "$(pc --modversion "$name")" = "$version" ] || fail "$name.pc: version $(pc --modversion "$name"), not $version"
    [ "$(pc --variable=prefix "$name")" = /usr ] || fail "$name.pc: prefix is not /usr"
    pc --cflags "$name" | grep -Eq -- "(^| )-DFXRT_NUMBER=$number( |$)" || fail "$name.pc: Cflags without -DFXRT_NUMBER=$number"
    [ "$(pc --libs-only-l "$name" | xargs)" = "$libs" ] || fail "$name.pc: libraries '$(pc --libs-only-l "$name")', not '$libs'"
done
[ "$(pc --libs-only-l fxrt-scenes | xargs)" = "-lfxrt_scenes -lfxrt" ] ||
    fail "fxrt-scenes.pc: libraries '$(pc --libs-only-l fxrt-scenes)', not the scenes then fxrt"

mk -s uninstall DESTDIR="$stage" PREFIX=/usr >/dev/null 2>&1 || fail "make uninstall failed"
left=$(cd "$stage" && find . ! -type d)
[ -z "$left" ] || fail "make uninstall left: $left"

# ---- the consumer, through pkg-config against make install PREFIX=... -------
prefix=$tmp/prefix
mk -s install PREFIX="$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log" >&2; fail "make install PREFIX=$prefix failed"; }
mkdir -p "$tmp/consumer"
cp tests/consumer/card.c tests/consumer/Makefile "$tmp/consumer/"
if PKG_CONFIG_PATH=$prefix/lib/pkgconfig make --no-print-directory -s -C "$tmp/consumer" card >"$tmp/consumer.log" 2>&1; then
    for size in "" 40x30; do
        "$tmp/consumer/card" "$tmp/card.ppm" $size || fail "card $size did not run"
        "$B/fxrt" --builtin card ${size:+--size $size} -o "$tmp/fxrt.ppm" || fail "fxrt --builtin card $size did not run"
        cmp -s "$tmp/card.ppm" "$tmp/fxrt.ppm" || fail "card ${size:-(its size)} through pkg-config: not fxrt --builtin card's bytes"
    done
else
    cat "$tmp/consumer.log" >&2
    fail "tests/consumer/Makefile does not build card against the installed fxrt"
fi
[ "$("$prefix/bin/fxrt" --version)" = "$("$B/fxrt" --version)" ] || fail "the installed fxrt --version is not build/fxrt's"

# ---- the man page -----------------------------------------------------------
man=$prefix/share/man/man1/fxrt.1
if ! command -v groff >/dev/null; then
    fail "no groff to render fxrt.1 (scripts/install_deps.sh installs groff-base)"
else
    groff -man -Tascii -ww -z "$man" 2>"$tmp/groff.err"
    [ ! -s "$tmp/groff.err" ] || { fail "groff warns of fxrt.1:"; cat "$tmp/groff.err" >&2; }
    groff -man -Tascii -P-cbou "$man" 2>/dev/null >"$tmp/man.txt"
    grep -q "fxrt $version" "$tmp/man.txt" || fail "fxrt.1 does not name version $version"
    long_options() { grep -oE -- '(^|[^A-Za-z0-9-])--[a-z][a-z0-9-]*' "$1" | grep -oE -- '--[a-z0-9-]+' | sort -u; }
    "$B/fxrt" --help >"$tmp/help.txt"
    long_options "$tmp/help.txt" >"$tmp/help.options"
    long_options "$tmp/man.txt" >"$tmp/man.options"
    [ -s "$tmp/help.options" ] || fail "fxrt --help lists no long option"
    if ! diff "$tmp/help.options" "$tmp/man.options" >"$tmp/diff"; then
        fail "fxrt.1 and fxrt --help name other long options (< --help only, > man page only):"
        cat "$tmp/diff" >&2
    fi
fi

# ---- make lib CPU= CONFIG= --------------------------------------------------
config=tests/consumer/fxrt_config_small.h
expect_refusal() { # what the message must say, make's arguments...
    local says=$1
    shift
    if mk lib "$@" >"$tmp/lib.log" 2>&1; then
        fail "make lib $* was not refused"
    elif ! grep -q "$says" "$tmp/lib.log"; then
        fail "make lib $*: the message does not say '$says': $(cat "$tmp/lib.log")"
    fi
}
expect_refusal "is not a CPU of this build" CPU=cortex-m7 CONFIG=$config
expect_refusal "say which CPU" CONFIG=$config
expect_refusal "no such file" CPU=host CONFIG="$tmp/missing.h"
expect_refusal "say which configuration header" CPU=host
flags_of() { # CPU: the compiler flags mk/cross.mk gives it
    echo "$(mk -s print-WARNINGS) $(mk -s print-CROSS_OPT_"$1") $(mk -s print-CROSS_FLAGS_"$1")"
}
user_flags=(-DFXRT_CONFIG_FILE='"fxrt_config_small.h"' -Itests/consumer -Iinclude)
for cpu in cortex-m0 host; do
    if ! mk -s -j"$jobs" lib CPU=$cpu CONFIG=$config >"$tmp/lib.log" 2>&1; then
        cat "$tmp/lib.log" >&2
        fail "make lib CPU=$cpu CONFIG=$config failed"
        continue
    fi
    lib=$(tail -n 1 "$tmp/lib.log")
    [ "$lib" = "$B/lib-$cpu-fxrt_config_small/libfxrt.a" ] && [ -f "$lib" ] ||
        { fail "make lib CPU=$cpu printed '$lib', not its build/lib-$cpu-fxrt_config_small/libfxrt.a"; continue; }
    again=$(mk lib CPU=$cpu CONFIG=$config 2>&1 | grep -c -- ' -c ')
    [ "$again" -eq 0 ] || fail "make lib CPU=$cpu again compiled $again files"
    if [ $cpu = cortex-m0 ]; then
        # shellcheck disable=SC2046 # the flags are words
        arm-none-eabi-gcc $(flags_of cortex-m0) "${user_flags[@]}" tests/consumer/card.c scenes/*.c "$lib" \
            --oslib=semihost -Wl,--gc-sections -o "$tmp/card-m0.elf" 2>"$tmp/link.log" ||
            { cat "$tmp/link.log" >&2; fail "card.c does not link with the Cortex-M0 library of make lib"; }
        # shellcheck disable=SC2046 # object paths have no spaces
        scripts/check_fixed_objects.sh $(find "$B/lib-cortex-m0-fxrt_config_small" -name '*.o') >/dev/null ||
            fail "make lib's Cortex-M0 library needs floating point or the heap"
        continue
    fi
    # shellcheck disable=SC2046 # the flags are words
    ${CC:-gcc} $(mk -s print-WARNINGS) -O2 "${user_flags[@]}" tests/consumer/card.c scenes/*.c "$lib" \
        -o "$tmp/card-host" 2>"$tmp/link.log" || { cat "$tmp/link.log" >&2; fail "card.c does not link with the host library of make lib"; }
    "$tmp/card-host" "$tmp/card-host.ppm" && "$B/fxrt" --builtin card -o "$tmp/fxrt.ppm" &&
        cmp -s "$tmp/card-host.ppm" "$tmp/fxrt.ppm" ||
        fail "card.c with make lib's host library: not fxrt --builtin card's bytes (the card's depth, 3, is within the header's 4)"
    cat >"$tmp/options.c" <<'EOF'
#include <stdio.h>

#include "fxrt.h"

int main(void)
{
    fxrt_render_options options;
    fxrt_render_defaults(&options);
    printf("%u %u %u\n", (unsigned)options.trace.depth, (unsigned)fxrt_build_options(),
           (unsigned)FXRT_BUILD_OPTIONS);
    return 0;
}
EOF
    ${CC:-gcc} -std=c99 "${user_flags[@]}" "$tmp/options.c" "$lib" -o "$tmp/options" ||
        { fail "a program does not build with make lib's host library"; continue; }
    read -r depth built wanted < <("$tmp/options")
    [ "$depth" = 4 ] || fail "make lib's host library renders to depth $depth by default, not the header's FXRT_MAX_DEPTH 4"
    [ "$built" = "$wanted" ] && [ $((built & 0x10)) -ne 0 ] ||
        fail "make lib's host library was built with options $built, not the header's $wanted (FXRT_MUL_SPLIT 1: 0x10)"
done

# ---- make lib with the tiny profile, the installed profile header -----------
if mk -s -j"$jobs" lib CPU=host CONFIG=include/fxrt/profiles/tiny.h >"$tmp/lib.log" 2>&1; then
    lib=$(tail -n 1 "$tmp/lib.log")
    # shellcheck disable=SC2046 # the flags are words
    ${CC:-gcc} $(mk -s print-WARNINGS) -O2 -DFXRT_CONFIG_FILE='"fxrt/profiles/tiny.h"' -I"$prefix/include" \
        tests/consumer/card.c scenes/*.c "$lib" -o "$tmp/card-tiny" 2>"$tmp/link.log" ||
        { cat "$tmp/link.log" >&2; fail "card.c does not link with make lib's tiny library and the installed profile"; }
    "$tmp/card-tiny" "$tmp/card-tiny.ppm" && "$B/fxrt" --builtin card -o "$tmp/fxrt.ppm" &&
        cmp -s "$tmp/card-tiny.ppm" "$tmp/fxrt.ppm" || fail "card.c in the tiny profile: not fxrt --builtin card's bytes"
else
    cat "$tmp/lib.log" >&2
    fail "make lib CPU=host CONFIG=include/fxrt/profiles/tiny.h failed"
fi

[ $failed -eq 0 ] && echo "check_install: make install (exact files, pkg-config, man page), the consumer through pkg-config, make lib (cortex-m0, host; the tiny profile)"
exit $failed
