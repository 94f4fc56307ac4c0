#!/usr/bin/env bash
# Worst-case stack of the render path on each board CPU, from GCC's own call
# graph with stack usage (-fcallgraph-info=su) and ../shared/tools/callgraph.py
# (falls back to a copy of the same check if absent).  Excludes libgcc helpers.
set -eu
cd "$(dirname "$0")/.."
tool=../shared/tools/callgraph.py
[ -f "$tool" ] || { echo "stack_report: $tool not found" >&2; exit 1; }
srcs=$(sed -n 's/^\t\(src\/[a-z_0-9]*\.c\|scenes\/[a-z_0-9]*\.c\).*/\1/p' mk/sources.mk)
for cpu in "cortex-m0:-mthumb -mcpu=cortex-m0" "cortex-m3:-mthumb -mcpu=cortex-m3" \
           "rv32imac:-march=rv32imac -mabi=ilp32"; do
    name=${cpu%%:*} flags=${cpu#*:}
    cc=arm-none-eabi-gcc opt=-Os; [ "$name" = rv32imac ] && cc=riscv64-unknown-elf-gcc opt=-O2 # mk/cross.mk
    tmp=$(mktemp -d)
    for f in $srcs; do
        $cc -std=c99 $flags $opt --specs=picolibc.specs -Iinclude -Isrc -fcallgraph-info=su \
            -c "$f" -o "$tmp/$(basename "$f" .c).o" -dumpdir "$tmp/"
    done
    printf '%-10s ' "$name"; python3 "$tool" "$tmp"/*.ci --entry fxrt_render --entry fxrt_trace | tr '\n' ' '; echo
    rm -rf "$tmp"
done
