#!/usr/bin/env bash
# The C examples README.md shows are the files they stand for:
# - a ```c block after a line <!-- example: PATH --> is the whole of file PATH,
#   which builds with the strict warnings and runs (exit 0);
# - in a README without such lines, the first ```c block is examples/minimal.c
#   without its header comment and main (other blocks are not looked at).
# examples/minimal.c builds with the strict warnings (but -Wmissing-prototypes)
# and runs in any case.
set -eu
cd "$(dirname "$0")/.."
warnings=$(make --no-print-directory -s print-warnings)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# each block into $tmp/N.c, and $tmp/N.path the file it stands for (none: unmarked)
awk -v dir="$tmp" '
    /^<!-- example: [^ ]+ -->$/ { marked = $3; next }
    /^```c$/ { n++; inside = 1; if (marked != "") print marked > (dir "/" n ".path"); marked = ""; next }
    /^```$/ && inside { inside = 0; next }
    inside { print > (dir "/" n ".c"); next }
    NF { marked = "" }
' README.md
unmarked_seen=0 # 1 once the first block is taken, or when there are markers
grep -q '^<!-- example: ' README.md && unmarked_seen=1
for ((i = 1; ; i++)); do
    n=$tmp/$i block=$tmp/$i.c
    [ -f "$block" ] || break
    if [ -f "$n.path" ]; then
        path=$(cat "$n.path")
        [ -f "$path" ] || { echo "README.md shows $path, which does not exist" >&2; exit 1; }
        if ! cmp -s "$block" "$path"; then
            echo "README.md's copy of $path differs from the file:" >&2
            diff "$block" "$path" >&2 || true
            exit 1
        fi
        # shellcheck disable=SC2086
        gcc $warnings -Iinclude "$path" build/libfxrt.a -o "$tmp/example"
        "$tmp/example" || { echo "$path exits $?" >&2; exit 1; }
        echo "README.md shows $path as it is; it builds and runs"
    elif [ "$unmarked_seen" = 0 ]; then
        unmarked_seen=1
        file=$(sed -e '1,2d' -e '/^int main(void)/d' examples/minimal.c)
        if [ "$(cat "$block")" != "$(printf '%s\n' "$file" | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}')" ]; then
            echo "README.md's example differs from examples/minimal.c:" >&2
            diff "$block" <(echo "$file") >&2 || true
            exit 1
        fi
        echo "README.md's first example is examples/minimal.c"
    fi
done
# (minimal.c has a function without a prototype, as the README shows it)
gcc -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wshadow -Iinclude examples/minimal.c build/libfxrt.a \
    -o build/minimal
build/minimal
echo "examples/minimal.c builds and runs"
