#!/usr/bin/env bash
# tools/nff2c: the C tables of every size-1 SPD scene compile with the strict
# warnings for the host and for Cortex-M0 (fixed) and the host float build; a bad
# file or a bad option is refused (exit 1 / 2) and leaves no output file.  (The
# board test renders nff2c's balls_2 on every board, byte for byte as the desktop.)
set -eu
cd "$(dirname "$0")/.."
spd=${FXRT_SPD_DIR:-../shared/spd}
warnings=$(make --no-print-directory -s -f - print-warnings <<'MK'
include mk/warnings.mk
print-warnings: ; @echo $(WARNINGS)
MK
)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
for f in "$spd"/*_1.nff; do
    [ -f "$f" ] || { echo "check_nff2c: no SPD files in $spd (set FXRT_SPD_DIR)"; exit 1; }
    name=$(basename "$f" .nff)
    build/nff2c "$f" -o "$tmp/$name.c"
    grep -q "const fxrt_builtin fxrt_builtin_$name = {" "$tmp/$name.c"
    gcc $warnings -Iinclude -c "$tmp/$name.c" -o "$tmp/$name.o"
    gcc $warnings -DFXRT_NUMBER=1 -Iinclude -c "$tmp/$name.c" -o "$tmp/$name-float.o"
    arm-none-eabi-gcc $warnings -mthumb -mcpu=cortex-m0 -Os --specs=picolibc.specs -Iinclude \
        -c "$tmp/$name.c" -o "$tmp/$name-m0.o"
    n=$((n + 1))
done
# scenes with empty tables: no lights, no materials (ISO C has no empty initialiser)
printf 's 0 0 0 1\n' >"$tmp/no_lights.nff"
printf 'v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\n' >"$tmp/view_only.nff"
for name in no_lights view_only; do
    build/nff2c "$tmp/$name.nff" -o - >"$tmp/$name.c"
    gcc $warnings -Iinclude -c "$tmp/$name.c" -o "$tmp/$name.o"
    n=$((n + 1))
done
set +e
build/nff2c host_tests/nff_bad/unknown_keyword.nff -o "$tmp/bad.c" 2>"$tmp/err"; rc=$?
set -e
[ $rc -eq 1 ] || { echo "check_nff2c: a bad file gave exit $rc, not 1"; exit 1; }
grep -q "unknown_keyword.nff:[0-9]*:[0-9]*: " "$tmp/err" || { echo "check_nff2c: no line:column in: $(cat "$tmp/err")"; exit 1; }
[ ! -e "$tmp/bad.c" ] && [ ! -e "$tmp/bad.c.tmp" ] || { echo "check_nff2c: a bad file left output"; exit 1; }
set +e
build/nff2c --name 9lives "$spd/balls_1.nff" >/dev/null 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || { echo "check_nff2c: a bad --name gave exit $rc, not 2"; exit 1; }
echo "check_nff2c: $n scenes compile (the SPD ones for host fixed and float and Cortex-M0); errors refused"
