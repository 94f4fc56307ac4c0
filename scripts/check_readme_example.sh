#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# README.md shows, in the ```c block right under each marker line
# `<!-- example: examples/NAME.c -->`, that file as it is (without its leading
# comment lines), and each example builds with the strict warnings and runs.
set -eu
cd "$(dirname "$0")/.."
files=$(sed -n 's/^<!-- example: \(examples\/[A-Za-z0-9_]*\.c\) -->$/\1/p' README.md)
[ -n "$files" ] || { echo "README.md has no '<!-- example: examples/NAME.c -->' line" >&2; exit 1; }
for file in $files; do
    [ -f "$file" ] || { echo "README.md shows $file, which does not exist" >&2; exit 1; }
    # the block: blank lines may stand between the marker and its ```c line
    shown=$(awk -v m="<!-- example: $file -->" '
        $0 == m {state = 1; next}
        state == 1 && /^```c$/ {state = 2; next}
        state == 1 && !/^$/ {exit}
        state == 2 && /^```$/ {exit}
        state == 2 {print}' README.md)
    # the file without its leading comment: a /* ... */ block or // lines, and the blank lines after
    body=$(awk '
        started {print; next}
        incomment {if (index($0, "*/")) incomment = 0; next}
        /^\/\*/ {if (!index(substr($0, 3), "*/")) incomment = 1; next}
        /^\/\// || /^$/ {next}
        {started = 1; print}' "$file")
    if [ -z "$shown" ] || [ "$shown" != "$body" ]; then
        echo "README.md's example under '<!-- example: $file -->' differs from $file:" >&2
        diff <(echo "$shown") <(echo "$body") >&2 || true
        exit 1
    fi
    exe=build/$(basename "$file" .c)
    gcc -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wshadow -Iinclude "$file" build/libfxrt_scenes.a build/libfxrt.a -o "$exe"
    "$exe"
    echo "$file matches the README, builds and runs"
done
