#!/usr/bin/env bash
# README.md shows examples/minimal.c as it is (without its header comment and
# main), and the example builds with the strict warnings and runs.
set -eu
cd "$(dirname "$0")/.."
shown=$(awk '/^```c$/{p=1; next} /^```$/{if(p) exit} p' README.md)
file=$(sed -e '1,2d' -e '/^int main(void)/d' examples/minimal.c)
if [ "$shown" != "$(printf '%s\n' "$file" | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}')" ]; then
    echo "README.md's example differs from examples/minimal.c:" >&2
    diff <(echo "$shown") <(echo "$file") >&2 || true
    exit 1
fi
gcc -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wshadow -Iinclude examples/minimal.c build/libfxrt.a -o build/minimal
build/minimal
echo "examples/minimal.c matches the README, builds and runs"
