#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The CMake ways into fxrt (docs/PACKAGING.md), each as a user takes it.  Parts:
#   subdirectory  a project of tests/consumer/card.c with add_subdirectory(fxrt)
#   install       cmake --install of fxrt into a prefix, the consumer with
#                 find_package(fxrt 0.3 CONFIG REQUIRED)
#   cross         the add_subdirectory consumer built with cmake/cortex-m0.cmake
#                 and a board's link flags (ports/ports.mk), run under QEMU
#   stand-ins     CMakeLists.txt's ESP-IDF branch and zephyr/CMakeLists.txt, read
#                 by CMake with stand-ins of idf_component_register and
#                 zephyr_*: the sources, include folders and definitions they get
#   manifests     library.json's and idf_component.yml's version is FXRT_VERSION,
#                 the folders they name exist
# Each consumer's card must be the bytes of build/fxrt --builtin card (built with
# make when missing).  Usage: check_cmake.sh [PART...] (default: all).
# Exit 0 when every part passes, 1 otherwise (saying what failed).
# shellcheck disable=SC2317,SC2016 # the parts are called as part_$name; ${a} is CMake's
set -u
cd "$(dirname "$0")/.." || exit 1
root=$PWD
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() {
    echo "check_cmake: $*" >&2
    failed=1
}
quiet() { # runs a command; its output only when it fails
    "$@" >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; return 1; }
}
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(subdirectory install cross stand-ins manifests)
version=$(sed -n 's/^#define FXRT_VERSION "\(.*\)"$/\1/p' include/fxrt_version.h)
lib_srcs=$(make --no-print-directory -s print-LIB_SRCS | tr ' ' '\n' | sed '/^$/d')

reference() { # size (empty: the scene's own), file
    [ -x build/fxrt ] || quiet nice make --no-print-directory -s build/fxrt || return 1
    build/fxrt --builtin card ${1:+--size "$1"} -o "$2" >/dev/null
}

# The consumer project, tests/consumer/CMakeLists.txt (built out of the tree):
# card.c against fxrt by add_subdirectory or find_package (-DFXRT_FIND=ON), with
# the extra link options CARD_LINK_OPTIONS.
consumer=$root/tests/consumer

configure_build() { # source, build folder, cmake arguments...
    local src=$1 bin=$2
    shift 2
    quiet cmake -S "$src" -B "$bin" -DFXRT_DIR="$root" "$@" && quiet nice cmake --build "$bin" -j2
}

compare() { # what, ppm, reference
    if cmp -s "$2" "$3"; then
        echo "ok: $1: the card's bytes equal build/fxrt's"
    else
        fail "$1: the card differs from build/fxrt --builtin card (or is missing)"
    fi
}

part_subdirectory() {
    reference "" "$tmp/ref.ppm" || { fail "subdirectory: no build/fxrt"; return; }
    mkdir -p "$tmp/sub"
    configure_build "$consumer" "$tmp/sub/build" || { fail "subdirectory: the consumer does not build"; return; }
    "$tmp/sub/build/card" "$tmp/sub/card.ppm" || fail "subdirectory: card failed"
    compare "add_subdirectory" "$tmp/sub/card.ppm" "$tmp/ref.ppm"
    # FXRT_PROFILE=tiny: the library and card.c both get the profile's header
    # (the card is within the tiny profile: spheres, lights on spheres, depth 3)
    configure_build "$consumer" "$tmp/sub/tiny" -DFXRT_PROFILE=tiny -DCMAKE_EXPORT_COMPILE_COMMANDS=ON ||
        { fail "subdirectory: the consumer does not build with FXRT_PROFILE=tiny"; return; }
    grep -F "$consumer/card.c" "$tmp/sub/tiny/compile_commands.json" >/dev/null &&
        grep -B2 -F "$consumer/card.c" "$tmp/sub/tiny/compile_commands.json" | grep -q 'fxrt/profiles/tiny\.h' ||
        fail "subdirectory: card.c is not compiled with FXRT_PROFILE=tiny's header"
    "$tmp/sub/tiny/card" "$tmp/sub/card-tiny.ppm" || fail "subdirectory: card (tiny profile) failed"
    compare "add_subdirectory, FXRT_PROFILE=tiny" "$tmp/sub/card-tiny.ppm" "$tmp/ref.ppm"
    if cmake -S "$consumer" -B "$tmp/sub/bad" -DFXRT_DIR="$root" -DFXRT_PROFILE=huge >/dev/null 2>&1; then
        fail "subdirectory: FXRT_PROFILE=huge was accepted"
    fi
}

part_install() {
    reference "" "$tmp/ref.ppm" || { fail "install: no build/fxrt"; return; }
    configure_build "$root" "$tmp/fxrt-build" || { fail "install: fxrt does not build"; return; }
    quiet cmake --install "$tmp/fxrt-build" --prefix "$tmp/prefix" || { fail "install: cmake --install failed"; return; }
    local f
    for f in bin/fxrt bin/nff2c include/fxrt.h include/fxrt_builtin.h include/fxrt/profiles/tiny.h lib/libfxrt.a lib/libfxrt_scenes.a \
        lib/cmake/fxrt/fxrtConfig.cmake lib/cmake/fxrt/fxrtConfigVersion.cmake lib/cmake/fxrt/fxrtTargets.cmake; do
        [ -e "$tmp/prefix/$f" ] || [ -e "$tmp/prefix/${f/lib\//lib64/}" ] || fail "install: no $f in the prefix"
    done
    mkdir -p "$tmp/find"
    configure_build "$consumer" "$tmp/find/build" -DFXRT_FIND=ON -DCMAKE_PREFIX_PATH="$tmp/prefix" ||
        { fail "install: the find_package consumer does not build"; return; }
    "$tmp/find/build/card" "$tmp/find/card.ppm" || fail "install: card failed"
    compare "find_package" "$tmp/find/card.ppm" "$tmp/ref.ppm"
    # SameMinorVersion: another minor version is refused
    local other
    other=$(cut -d. -f1 <<<"$version").$(($(cut -d. -f2 <<<"$version") + 1))
    mkdir -p "$tmp/refuse"
    printf 'cmake_minimum_required(VERSION 3.16)\nproject(r NONE)\nfind_package(fxrt %s CONFIG REQUIRED)\n' \
        "$other" >"$tmp/refuse/CMakeLists.txt"
    if cmake -S "$tmp/refuse" -B "$tmp/refuse/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null 2>&1; then
        fail "install: find_package(fxrt $other) accepted fxrt $version"
    fi
}

# The board the Cortex-M0 build runs on: the micro:bit, 16 KB of RAM (card.c's
# workspace, for rows up to 160 pixels, leaves room for the stack and stdio).
cross_board=microbit

part_cross() {
    reference 32x32 "$tmp/ref32.ppm" || { fail "cross: no build/fxrt"; return; }
    local map stack qemu
    map=$(make --no-print-directory -s "print-BOARD_MAP_$cross_board")
    stack=$(make --no-print-directory -s print-BOARD_STACK)
    read -ra qemu <<<"$(make --no-print-directory -s "print-qemu-$cross_board")"
    IFS=, read -r flash flash_size ram ram_size <<<"$map"
    local link="--oslib=semihost;--crt0=semihost;-Wl,--gc-sections"
    link+=";-Wl,--defsym=__flash=$flash,--defsym=__flash_size=$flash_size"
    link+=";-Wl,--defsym=__ram=$ram,--defsym=__ram_size=$ram_size;-Wl,--defsym=__stack_size=$stack"
    mkdir -p "$tmp/m0"
    configure_build "$consumer" "$tmp/m0/build" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/cortex-m0.cmake" \
        "-DCARD_LINK_OPTIONS=$link" || { fail "cross: the Cortex-M0 consumer does not build"; return; }
    # picolibc's semihosting crt0 makes argv[0] "program-name" and the rest the
    # words of qemu's command line, which are the arg= ones (by default the
    # kernel's name and -append's words: the kernel's name would be argv[1])
    (cd "$tmp/m0" && timeout 300 "${qemu[@]}" -nographic -monitor none -icount shift=0 \
        -semihosting-config enable=on,target=native,arg=card.ppm,arg=32x32 -kernel build/card </dev/null) \
        >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "cross: card failed on $cross_board"; }
    compare "Cortex-M0 toolchain file, $cross_board under QEMU" "$tmp/m0/card.ppm" "$tmp/ref32.ppm"
}

# The defaults of zephyr/Kconfig as CMake's CONFIG_ variables (bool y: "y",
# int: the number, a choice's default: "y"), and CONFIG_FXRT itself.  With a
# profile (tiny): that choice of FXRT_PROFILE, and each symbol's first default
# whose condition is none or "if FXRT_PROFILE_TINY", as Kconfig takes it.
kconfig_defaults() { # [profile]
    awk -v p="${1:-}" '/^config /{sym=$2; done=0} /^choice/{sym=""; done=0}
        /^\tdefault /{ if ($3 == "if" && $4 != "FXRT_PROFILE_" toupper(p)) next
                       if (done) next; done = 1; v = $2
                       if (sym == "" && p != "" && v ~ /^FXRT_PROFILE_/) v = "FXRT_PROFILE_" toupper(p)
                       if (sym == "") print "set(CONFIG_" v " y)";
                       else if (v == "y") print "set(CONFIG_" sym " y)";
                       else if (v != "n") print "set(CONFIG_" sym " " v ")" }
        /^endchoice/{sym=""}' zephyr/Kconfig
    echo "set(CONFIG_FXRT y)"
}

# fxrt_options.h's default of an option (its #define under #if !defined), or
# the value a profile's header gives it when it gives one
option_default() { # option [profile]
    local v=""
    [ -z "${2:-}" ] || v=$(sed -n "/^#ifndef $1\$/{n;s/^#define $1 \\(.*\\)\$/\\1/p}" "include/fxrt/profiles/$2.h")
    [ -n "$v" ] || v=$(sed -n "/^#if !defined($1)\$/{n;s/^#define $1 \\(.*\\)\$/\\1/p}" include/fxrt_options.h)
    echo "$v"
}

# zephyr/CMakeLists.txt read with stand-ins of zephyr_*, Kconfig's defaults (of
# the profile, when one is named) as its CONFIG_ variables
zephyr_stand_in() { # profile or ""
    local profile=$1 f o
    rm -f "$tmp/zephyr.args"
    {
        kconfig_defaults "$profile"
        for f in zephyr_library zephyr_library_sources zephyr_include_directories \
            zephyr_library_include_directories zephyr_compile_definitions; do
            printf 'function(%s)\n    foreach(a IN LISTS ARGN)\n' "$f"
            printf '        file(APPEND "%s" "%s ${a}\\n")\n    endforeach()\n' "$tmp/zephyr.args" "$f"
            printf '    file(APPEND "%s" "")\nendfunction()\n' "$tmp/zephyr.args"
        done
        echo "include(\"$root/zephyr/CMakeLists.txt\")"
    } >"$tmp/zephyr.cmake"
    quiet cmake -P "$tmp/zephyr.cmake" || { fail "stand-ins: CMake fails on zephyr/CMakeLists.txt"; return 1; }
    {
        sed "s|^|zephyr_library_sources $root/|" <<<"$lib_srcs"
        echo "zephyr_include_directories $root/include"
        echo "zephyr_library_include_directories $root/src"
        echo "zephyr_compile_definitions FXRT_NUMBER=0"
        for o in FXRT_MAX_DEPTH FXRT_NFF_CHUNK FXRT_DISPERSION FXRT_RAY_TREE FXRT_STATS FXRT_SPHERES FXRT_PLANES \
            FXRT_POLYGONS FXRT_PATCHES FXRT_CONES FXRT_BVH FXRT_PATTERNS FXRT_BEER_LAMBERT FXRT_AREA_LIGHTS \
            FXRT_GLOSS FXRT_LENS FXRT_EXACT_FRESNEL FXRT_SCHLICK_FRESNEL FXRT_NFF_DIRECTIVES FXRT_TEXT; do
            echo "zephyr_compile_definitions $o=$(option_default "$o" "$profile")"
        done
        [ -z "$profile" ] || echo "zephyr_compile_definitions FXRT_CONFIG_FILE=\"fxrt/profiles/$profile.h\""
    } >"$tmp/zephyr.want"
    if diff "$tmp/zephyr.want" "$tmp/zephyr.args" >"$tmp/log"; then
        echo "ok: Zephyr${profile:+ ($profile profile)}: the library gets LIB_SRCS, include, src and ${profile:-fxrt_options.h}${profile:+.h}'s values"
    else
        cat "$tmp/log" >&2
        fail "stand-ins: zephyr_* calls${profile:+ ($profile profile)} (< wanted, > got)"
    fi
}

part_stand_ins() {
    local o
    # ESP-IDF: the component's CMakeLists.txt, read as ESP-IDF reads it
    cat >"$tmp/esp.cmake" <<EOF
set(ESP_PLATFORM 1)
function(idf_component_register)
    string(REPLACE ";" "\n" lines "\${ARGN}")
    file(WRITE "$tmp/esp.args" "\${lines}\n")
endfunction()
include("$root/CMakeLists.txt")
EOF
    quiet cmake -P "$tmp/esp.cmake" || { fail "stand-ins: CMake fails on the ESP-IDF branch"; return; }
    {
        echo SRCS
        sed "s|^|$root/|" <<<"$lib_srcs"
        printf 'INCLUDE_DIRS\ninclude\nPRIV_INCLUDE_DIRS\nsrc\n'
    } >"$tmp/esp.want"
    if diff "$tmp/esp.want" "$tmp/esp.args" >"$tmp/log"; then
        echo "ok: ESP-IDF: idf_component_register gets LIB_SRCS, include and src"
    else
        cat "$tmp/log" >&2
        fail "stand-ins: idf_component_register's arguments (< wanted, > got)"
    fi

    # Zephyr: zephyr/CMakeLists.txt with Kconfig's defaults, and with the tiny profile's
    zephyr_stand_in ""
    zephyr_stand_in tiny
    # Kconfig's ranges are those fxrt_options.h's validation block allows
    local range kconfig_range
    for o in FXRT_MAX_DEPTH FXRT_NFF_CHUNK; do
        range=$(sed -n "s/.*\"$o must be between \([0-9]*\) and \([0-9]*\)\".*/range \1 \2/p" include/fxrt_options.h)
        kconfig_range=$(awk -v c="config $o" '$0 == c {f=1} f && /^\trange /{print $1, $2, $3; exit}' zephyr/Kconfig)
        if [ -z "$range" ] || [ "$range" != "$kconfig_range" ]; then
            fail "stand-ins: zephyr/Kconfig's $o '$kconfig_range', fxrt_options.h's '$range'"
        fi
    done
}

part_manifests() {
    python3 - "$version" <<'EOF' || fail "manifests: library.json or idf_component.yml disagree with the tree"
import json, os, re, sys
version, bad = sys.argv[1], []
lib = json.load(open("library.json"))
if lib.get("version") != version:
    bad.append("library.json: version %r, FXRT_VERSION %r" % (lib.get("version"), version))
for key in ("name", "frameworks", "platforms", "license"):
    if key not in lib:
        bad.append("library.json: no %s" % key)
for key in ("srcDir", "includeDir"):
    if not os.path.isdir(lib["build"][key]):
        bad.append("library.json: build.%s %s is no folder" % (key, lib["build"][key]))
for h in lib.get("headers", []):
    if not os.path.isfile(os.path.join(lib["build"]["includeDir"], h)):
        bad.append("library.json: no header %s" % h)
for d in lib["export"]["exclude"]:
    if d in ("src", "include") or (d != "build" and not os.path.exists(d)):
        bad.append("library.json: export.exclude %s" % d)
yml = open("idf_component.yml").read()
m = re.search(r'^version: "([^"]*)"$', yml, re.M)
if not m or m.group(1) != version:
    bad.append("idf_component.yml: version %s, FXRT_VERSION %s" % (m and m.group(1), version))
for d in re.findall(r'^    - "([^/"]*)/\*\*/\*"$', yml, re.M):
    if d in ("src", "include") or (d != "build" and not os.path.isdir(d)):
        bad.append("idf_component.yml: files.exclude %s" % d)
for f in ("zephyr/module.yml", "zephyr/CMakeLists.txt", "zephyr/Kconfig"):
    if not os.path.isfile(f):
        bad.append("no " + f)
print("\n".join(bad), file=sys.stderr)
print("ok: library.json and idf_component.yml are version %s, their folders exist" % version
      if not bad else "", end="\n" if not bad else "")
sys.exit(1 if bad else 0)
EOF
}

for p in "${parts[@]}"; do
    case $p in
    subdirectory | install | cross | manifests) "part_$p" ;;
    stand-ins) part_stand_ins ;;
    *) fail "no part '$p' (subdirectory, install, cross, stand-ins, manifests)" ;;
    esac
done
exit $failed
