#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Writes the Arduino library (the Arduino library specification 1.5 layout)
# into OUT/fxrt/ and its zip, OUT/fxrt-VERSION.zip, for the Arduino IDE's
# "Add .ZIP Library":
#   library.properties  arduino/library.properties.in, version FXRT_VERSION
#   src/                the library's sources (LIB_SRCS of mk/sources.mk) and
#                       headers (src/*.h, include/, include/fxrt/profiles/),
#                       the built-in scenes (SCENE_SRCS, in src/scenes/) and
#                       arduino/fxrt_arduino_config.h
#   examples/           arduino/examples/NAME/NAME.ino
# The repository's layout cannot be the library itself: Arduino puts a
# library's src/ on the include path, not include/.  The one file that differs
# from its source is src/fxrt_options.h: it names fxrt_arduino_config.h as
# FXRT_CONFIG_FILE unless the build defines FXRT_CONFIG_FILE (an Arduino sketch
# passes no -D flags to a library).
# Usage: arduino_library.sh [OUT]   (default build/arduino; OUT/fxrt is replaced)
# `make arduino` runs it with LIB_SRCS and SCENE_SRCS in the environment; run
# alone, it asks make for them.
set -eu
cd "$(dirname "$0")/.."
out=${1:-build/arduino}
lib_srcs=${LIB_SRCS:-$(make --no-print-directory -s print-LIB_SRCS)}
scene_srcs=${SCENE_SRCS:-$(make --no-print-directory -s print-SCENE_SRCS)}
lib=$out/fxrt
version=$(sed -n 's/^#define FXRT_VERSION "\([^"]*\)"$/\1/p' include/fxrt_version.h)
[ -n "$version" ] || { echo "arduino_library.sh: no FXRT_VERSION in include/fxrt_version.h" >&2; exit 1; }
rm -rf "$lib"
mkdir -p "$lib/src/fxrt/profiles" "$lib/src/fxrt/flash" "$lib/src/scenes"
sed "s/@VERSION@/$version/" arduino/library.properties.in >"$lib/library.properties"
# shellcheck disable=SC2086 # the lists are words
cp $lib_srcs src/*.h include/*.h arduino/fxrt_arduino_config.h "$lib/src/"
cp include/fxrt/profiles/*.h "$lib/src/fxrt/profiles/"
cp include/fxrt/flash/*.h "$lib/src/fxrt/flash/"
# shellcheck disable=SC2086
cp $scene_srcs "$lib/src/scenes/"
# FXRT_CONFIG_FILE's default, right after the include guard: before the
# header reads it
awk '{ print }
/^#define FXRT_OPTIONS_H$/ {
    print ""
    print "/* The Arduino library: its configuration header (src/fxrt_arduino_config.h)"
    print " * unless the build names another (scripts/arduino_library.sh writes this). */"
    print "#if !defined(FXRT_CONFIG_FILE)"
    print "#define FXRT_CONFIG_FILE \"fxrt_arduino_config.h\""
    print "#endif"
}' include/fxrt_options.h >"$lib/src/fxrt_options.h"
grep -q '^#define FXRT_CONFIG_FILE "fxrt_arduino_config.h"$' "$lib/src/fxrt_options.h" ||
    { echo "arduino_library.sh: no include guard FXRT_OPTIONS_H in include/fxrt_options.h" >&2; exit 1; }
mkdir -p "$lib/examples"
cp -R arduino/examples/. "$lib/examples/"
# The zip: fxrt/ at its top, the files in name order with one fixed time, so
# the same sources give the same bytes.
zip=$out/fxrt-$version.zip
rm -f "$zip"
python3 - "$out" "$zip" <<'PY'
import os, sys, zipfile
root, target = sys.argv[1], sys.argv[2]
names = sorted(os.path.relpath(os.path.join(d, f), root)
               for d, _, files in os.walk(os.path.join(root, "fxrt")) for f in files)
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
    for name in names:
        info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        info.compress_type = zipfile.ZIP_DEFLATED
        with open(os.path.join(root, name), "rb") as f:
            z.writestr(info, f.read())
PY
echo "arduino_library.sh: $lib (fxrt $version) and $zip"
