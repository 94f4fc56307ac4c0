#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# make help lists every target: each .PHONY target and each pattern rule's
# (board-run-BOARD, print-qemu-BOARD, print-VAR: the part before % and a name
# in capitals) is named as "make TARGET" in its output,
# the Makefile's top comment; and plain `make` (the default goal) builds every
# program: build/fxrt, build/fxrt-float, build/fxrt-double and build/nff2c.
set -eu
cd "$(dirname "$0")/.."
help=$(make --no-print-directory -s help)
missing=0
phony=$(sed -n 's/^\.PHONY:[[:space:]]*//p' Makefile mk/*.mk ports/ports.mk)
patterns=$(sed -n 's/^\([a-z][a-z0-9-]*\)%:.*/\1/p' Makefile)
[ -n "$phony" ] || { echo "check_make_help: no .PHONY line found"; exit 1; }
for t in $phony; do
    if ! grep -Eq "make $t([^A-Za-z0-9-]|$)" <<<"$help"; then
        echo "check_make_help: make help does not name 'make $t'"
        missing=1
    fi
done
for t in $patterns; do
    if ! grep -Eq "make $t[A-Z]+([^A-Za-z0-9-]|$)" <<<"$help"; then
        echo "check_make_help: make help does not name 'make ${t}NAME'"
        missing=1
    fi
done
# the commands plain `make` would run, all of them (-B), none run (-n)
commands=$(make --no-print-directory -n -B)
for program in build/fxrt build/fxrt-float build/fxrt-double build/nff2c; do
    if ! grep -Eq -- "-o $program( |$)" <<<"$commands"; then
        echo "check_make_help: plain make does not link $program"
        missing=1
    fi
done
[ $missing -eq 0 ] && echo "check_make_help: make help names all $(wc -w <<<"$phony $patterns") targets; make builds the four programs"
exit $missing
