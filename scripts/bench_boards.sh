#!/usr/bin/env bash
# The board table: for each board and scene, executed instructions per pixel of
# the fixed and of the float build of the same demo (qemu -icount shift=0: exact
# and repeatable), their ratio, the fixed demo's .text/.data/.bss, the most stack
# it used (painted and checked at run time) and its peak RAM (.data + .bss +
# stack; the demo allocates nothing).  Usage: bench_boards.sh BOARD...
set -eu
cd "$(dirname "$0")/.."
scenes=("whitted 160x120" "card 32x32" "gallery 96x72")
core() { case $1 in microbit) echo "Cortex-M0";; mps2-an385) echo "Cortex-M3";; mps2-an386) echo "Cortex-M4F";; virt-rv32) echo "RV32IMAC";; *) echo "$1";; esac; }
value() { sed -n "s/^$1: //p" <<<"$2"; }
echo "Board table: \`make bench-boards\`, $(date -u +%Y-%m-%d), commit $(git describe --always --dirty 2>/dev/null || echo '?'); centre sampling, 1 ray per pixel."
echo
echo "| board | scene | fixed instr/pixel | float instr/pixel | float / fixed | .text | .data | .bss | stack | peak RAM |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for board in "$@"; do
    elf=build/board/$board/demo-fixed.elf
    size_tool=arm-none-eabi-size; [ "$board" = virt-rv32 ] && size_tool=riscv64-unknown-elf-size
    # by section: the linker's .stack reservation is not RAM in use (the stack is measured)
    sections=$($size_tool -A "$elf")
    text=$(awk '$1==".init"||$1==".text"||$1==".rodata"||$1==".srodata"{s+=$2} END{print s+0}' <<<"$sections")
    data=$(awk '$1==".data"||$1==".sdata"{s+=$2} END{print s+0}' <<<"$sections")
    bss=$(awk '$1==".bss"||$1==".sbss"||$1==".tbss_space"{s+=$2} END{print s+0}' <<<"$sections")
    for s in "${scenes[@]}"; do
        read -r scene size <<<"$s"
        fixed=$(make --no-print-directory -s board-run-"$board" PROGRAM=demo-fixed \
                ARGS="--builtin $scene --size $size -o build/bench-$board-fixed.ppm" 2>&1)
        float=$(make --no-print-directory -s board-run-"$board" PROGRAM=demo-float \
                ARGS="--builtin $scene --size $size -o build/bench-$board-float.ppm" 2>&1)
        fi=$(value instructions_per_pixel "$fixed") fl=$(value instructions_per_pixel "$float")
        stack=$(value stack_bytes "$fixed")
        [ -n "$fi" ] && [ -n "$fl" ] || { echo "bench_boards: $board $scene failed: $fixed $float" >&2; exit 1; }
        ratio=$(awk -v a="$fl" -v b="$fi" 'BEGIN { printf "%.2fx", a / b }')
        printf '| %s (%s) | %s %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$(core "$board")" "$board" \
            "$scene" "$size" "$fi" "$fl" "$ratio" "$text" "$data" "$bss" "$stack" $((data + bss + stack))
    done
done
echo
lib=$(find build/cross/cortex-m0-fixed -name '*.o' -path '*src/*' ! -name nff.o | sort)
nff=build/cross/cortex-m0-fixed/src/nff.o
echo "The library alone on Cortex-M0 (fixed, -Os, every object of src/ but the NFF reader): $(arm-none-eabi-size -t $lib | tail -n 1 | awk '{print $1}') bytes of .text; the NFF reader (src/nff.c) $(arm-none-eabi-size $nff | tail -n 1 | awk '{print $1}') more."
