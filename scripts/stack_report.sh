#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Worst-case stack of the render path on each board CPU, from GCC's own call
# graph with stack usage (-fcallgraph-info=su) and ../shared/tools/callgraph.py.
# Excludes libgcc helpers.  With --check: exit 1 when fxrt_render's stack on any
# CPU exceeds FXRT_STACK_BUDGET (include/fxrt_options.h), or when the call graph
# has a recursion or a dynamic stack frame.  --profile NAME: the library (and
# its budget) built with include/fxrt/profiles/NAME.h, e.g. --profile tiny.
# Usage: stack_report.sh [--check] [--profile NAME]
set -eu
cd "$(dirname "$0")/.."
check=0 profile=()
while [ $# -gt 0 ]; do
    case $1 in
    --check) check=1 ;;
    --profile)
        [ -f "include/fxrt/profiles/${2:-}.h" ] || { echo "stack_report: no profile '${2:-}'" >&2; exit 2; }
        profile=("-DFXRT_CONFIG_FILE=\"fxrt/profiles/$2.h\"")
        shift ;;
    *) echo "usage: stack_report.sh [--check] [--profile NAME]" >&2; exit 2 ;;
    esac
    shift
done
budget=$(printf '#include "fxrt_options.h"\nFXRT_STACK_BUDGET\n' | cpp -P -Iinclude ${profile[@]+"${profile[@]}"} - | tail -n 1)
status=0
tool=../shared/tools/callgraph.py
[ -f "$tool" ] || { echo "stack_report: $tool not found" >&2; exit 1; }
srcs="$(make --no-print-directory -s print-LIB_SRCS) $(make --no-print-directory -s print-SCENE_SRCS)"
for cpu in "cortex-m0:-mthumb -mcpu=cortex-m0" "cortex-m3:-mthumb -mcpu=cortex-m3" \
           "rv32imac:-march=rv32imac -mabi=ilp32"; do
    name=${cpu%%:*} flags=${cpu#*:}
    cc=arm-none-eabi-gcc opt=-Os; [ "$name" = rv32imac ] && cc=riscv64-unknown-elf-gcc opt=-O2 # mk/cross.mk
    tmp=$(mktemp -d)
    for f in $srcs; do
        $cc -std=c99 $flags $opt --specs=picolibc.specs ${profile[@]+"${profile[@]}"} -Iinclude -Isrc -fcallgraph-info=su \
            -c "$f" -o "$tmp/$(basename "$f" .c).o" -dumpdir "$tmp/"
    done
    report=$(python3 "$tool" "$tmp"/*.ci --entry fxrt_render --entry fxrt_trace) || status=1
    printf '%-10s %s\n' "$name" "$(tr '\n' ' ' <<<"$report")"
    used=$(sed -n 's/^stack fxrt_render: \([0-9]*\) bytes.*/\1/p' <<<"$report")
    if [ -z "$used" ] || [ "$used" -gt "$budget" ]; then
        echo "stack_report: $name: fxrt_render takes ${used:-?} bytes, FXRT_STACK_BUDGET is $budget" >&2
        status=1
    fi
    rm -rf "$tmp"
done
[ $check = 1 ] && [ $status != 0 ] && exit 1
echo "budget (FXRT_STACK_BUDGET): $budget bytes"
