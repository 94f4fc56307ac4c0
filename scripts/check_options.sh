#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The options header refuses impossible values and misspelled options stop a
# strict build: each case below must fail to compile, with the expected message.
set -u
cd "$(dirname "$0")/.."
cc=${CC:-gcc}
fail=0
refuse() { # expected message, extra flags...
    local want=$1; shift
    local out
    if out=$(echo '#include "fxrt.h"' | $cc -std=c99 -Wundef -Werror -Iinclude "$@" -fsyntax-only -x c - 2>&1); then
        echo "accepted, but should not: $*"; fail=1
    elif ! grep -q -- "$want" <<<"$out"; then
        echo "refused without '$want': $* -> $out"; fail=1
    else
        echo "refused as expected: $*"
    fi
}
refuse "FXRT_NUMBER must be" -DFXRT_NUMBER=7
refuse "FXRT_MUL_SPLIT must be 0 or 1" -DFXRT_MUL_SPLIT=2
refuse "FXRT_DIV_WIDE must be 0 or 1" -DFXRT_DIV_WIDE=-1
refuse "FXRT_DIVIDE_FREE must be 0 or 1" -DFXRT_DIVIDE_FREE=3
refuse "FXRT_DISPERSION must be 0 or 1" -DFXRT_DISPERSION=2
refuse "FXRT_SPHERES must be 0 or 1" -DFXRT_SPHERES=2
refuse "FXRT_PLANES must be 0 or 1" -DFXRT_PLANES=-1
refuse "FXRT_POLYGONS must be 0 or 1" -DFXRT_POLYGONS=2
refuse "FXRT_PATCHES must be 0 or 1" -DFXRT_PATCHES=3
refuse "FXRT_CONES must be 0 or 1" -DFXRT_CONES=2
refuse "FXRT_BVH must be 0 or 1" -DFXRT_BVH=2
refuse "FXRT_PATTERNS must be 0 or 1" -DFXRT_PATTERNS=2
refuse "FXRT_BEER_LAMBERT must be 0 or 1" -DFXRT_BEER_LAMBERT=-1
refuse "FXRT_AREA_LIGHTS must be 0 or 1" -DFXRT_AREA_LIGHTS=2
refuse "FXRT_CAMERA_MASK must be a nonzero mask" -DFXRT_CAMERA_MASK=0
refuse "FXRT_CAMERA_MASK must be a nonzero mask" -DFXRT_CAMERA_MASK=0x40
refuse "FXRT_SAMPLING_MASK must be a nonzero mask" -DFXRT_SAMPLING_MASK=0
refuse "FXRT_SAMPLING_MASK must be a nonzero mask" -DFXRT_SAMPLING_MASK=0x10
refuse "FXRT_GLOSS must be 0 or 1" -DFXRT_GLOSS=2
refuse "FXRT_LENS must be 0 or 1" -DFXRT_LENS=-1
refuse "FXRT_EXACT_FRESNEL must be 0 or 1" -DFXRT_EXACT_FRESNEL=2
refuse "FXRT_SCHLICK_FRESNEL must be 0 or 1" -DFXRT_SCHLICK_FRESNEL=2
refuse "FXRT_NFF_DIRECTIVES must be 0 or 1" -DFXRT_NFF_DIRECTIVES=2
refuse "FXRT_TEXT must be 0 or 1" -DFXRT_TEXT=2
refuse "FXRT_SCENE_IN_FLASH must be 0 or 1" -DFXRT_SCENE_IN_FLASH=2
refuse "FXRT_SPHERE_PRETEST must be 0 or 1" -DFXRT_SPHERE_PRETEST=2
# fxrt_flash.h's qualifier and accessors come all together or not at all
refuse "are defined together or not at all" -DFXRT_FLASH= '-DFXRT_FLASH_U8(p)=(*(p))'
refuse "are defined together or not at all" '-DFXRT_FLASH_COPY(d,s,n)=0'
# an option defined without a value cannot be tested with #if: the build stops
refuse "error" -DFXRT_NUMBER=
# a user config file that misspells a value it uses in #if: -Wundef catches it
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
printf '#define FXRT_NUMBER FXRT_NUMBER_FIXD\n' > "$tmp/bad_config.h"
refuse "FXRT_NUMBER_FIXD" -I"$tmp" -DFXRT_CONFIG_FILE='"bad_config.h"'
# and a good one is accepted
printf '#define FXRT_NUMBER FXRT_NUMBER_DOUBLE\n' > "$tmp/good_config.h"
if echo '#include "fxrt.h"
typedef char is_double[sizeof(fx_real) == sizeof(double) ? 1 : -1];' |
    $cc -std=c99 -Wundef -Werror -Iinclude -I"$tmp" -DFXRT_CONFIG_FILE='"good_config.h"' -fsyntax-only -x c - ; then
    echo "a valid FXRT_CONFIG_FILE selects the double build"
else
    echo "a valid FXRT_CONFIG_FILE was refused"; fail=1
fi
# every documented non-default value builds the library with the strict warnings
warnings=$(make --no-print-directory -s print-warnings)
srcs=$(make --no-print-directory -s print-LIB_SRCS)
# Every 0/1 option (the ones fxrt_options.h validates as 0 or 1: the feature
# switches and the CPU's choices) at the value it does not have on this host,
# read from the header itself so that a new switch is built too; then the masks
# with one bit and the ends of the numeric ranges.
flips=()
for name in $(grep -oE '^#if FXRT_[A-Z0-9_]+ != 0 && FXRT_[A-Z0-9_]+ != 1' include/fxrt_options.h | awk '{print $2}'); do
    value=$(printf '#include "fxrt_options.h"\n%s\n' "$name" | $cc -E -P -Iinclude - | tail -n 1)
    flips+=("$name=$((1 - value))")
done
options=("${flips[@]}"
    FXRT_CAMERA_MASK=FXRT_CAMERA_BIT_PINHOLE FXRT_CAMERA_MASK=FXRT_CAMERA_BIT_CYLINDER
    FXRT_SAMPLING_MASK=FXRT_SAMPLING_BIT_CENTER FXRT_SAMPLING_MASK=FXRT_SAMPLING_BIT_ADAPTIVE
    FXRT_MAX_DEPTH=1 FXRT_MAX_DEPTH=12 FXRT_NFF_CHUNK=1)
# The sources an option can change: those that name it, or a macro that
# fxrt_options.h derives from it, in their own text or in a header they
# include (gcc -MM); the others compile the same with any value of it.  One
# line "OPTION SOURCE..." an option, in $tmp/jobs.
for f in $srcs; do
    printf '%s ' "$f"
    $cc -MM -Iinclude -Isrc "$f" | tr -d '\\' | tr ' ' '\n' | grep -v '^$' | grep -v ':$' |
        grep -v '^include/fxrt_options.h$' | tr '\n' ' '
    echo
done >"$tmp/deps"
python3 - "$tmp/deps" "${options[@]}" >"$tmp/jobs" <<'PY'
import re, sys
text = re.sub(r'\\\n', ' ', open('include/fxrt_options.h').read())
defs = dict(re.findall(r'^\s*#\s*define\s+(\w+)(.*)$', text, re.M))
words = {}  # source -> the words of it and of the headers it includes
for line in open(sys.argv[1]):
    source, *files = line.split()
    words[source] = set()
    for f in files:
        words[source] |= set(re.findall(r'\w+', open(f, errors='replace').read()))
for option in sys.argv[2:]:
    names, grown = {option.split('=')[0]}, True
    while grown:  # every macro defined from one of the names, transitively
        grown = False
        for macro, body in defs.items():
            if macro not in names and names & set(re.findall(r'\w+', body)):
                names.add(macro)
                grown = True
    sources = [source for source in words if names & words[source]]
    if sources:
        print(option, *sources)
PY
# The jobs of a file, a line each, "DEFINITION SOURCE...": the sources in one
# compiler run with -DDEFINITION and the strict warnings, two runs at a time;
# a failed run's line and output kept in $tmp/fail.*
export CHECK_CC="$cc" CHECK_WARNINGS="$warnings" CHECK_TMP="$tmp"
compile_jobs() {
    # shellcheck disable=SC2016 # expanded by the jobs' shell
    xargs -P 2 -L 1 sh -c 'out=$CHECK_TMP/out.$$
        # shellcheck disable=SC2086 # the warning list is several words
        $CHECK_CC $CHECK_WARNINGS -Iinclude -Isrc -D"$0" -fsyntax-only "$@" >"$out" 2>&1 ||
            { echo "$0 $*" >"$CHECK_TMP/fail.$$"; cat "$out" >>"$CHECK_TMP/fail.$$"; }
        rm -f "$out"' <"$1"
}
compile_jobs "$tmp/jobs"
for option in "${options[@]}"; do
    n=$(($(grep "^$option " "$tmp/jobs" | wc -w) - 1))
    failed=$(grep -l "^$option " "$tmp"/fail.* 2>/dev/null | head -1)
    if [ -z "$failed" ]; then
        echo "the library builds with -D$option ($n sources it can change)"
    else
        echo "the library does not build with -D$option:"
        sed -n '2,6p' "$failed"
        fail=1
    fi
done
# each profile (include/fxrt/profiles/) builds the library, the scenes and the
# desktop programs with the strict warnings
all=$(make --no-print-directory -s print-LIB_SRCS print-SCENE_SRCS print-TOOL_SRCS)
rm -f "$tmp"/fail.*
for profile in include/fxrt/profiles/*.h; do
    # xargs reads \" as a quote kept in the argument
    # shellcheck disable=SC2086 # the list of sources splits on purpose
    printf 'FXRT_CONFIG_FILE=\\"%s\\" %s\n' "${profile#include/}" "$(echo $all)"
done >"$tmp/profile_jobs"
compile_jobs "$tmp/profile_jobs"
for profile in include/fxrt/profiles/*.h; do
    failed=$(grep -lF "FXRT_CONFIG_FILE=\"${profile#include/}\" " "$tmp"/fail.* 2>/dev/null | head -1)
    if [ -z "$failed" ]; then
        echo "the library, scenes and programs build with the profile ${profile#include/}"
    else
        echo "${profile#include/} does not build:"
        sed -n '2,6p' "$failed"
        fail=1
    fi
done
exit $fail
