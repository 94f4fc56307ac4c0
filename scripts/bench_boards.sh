#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The board table: for each board and scene, executed instructions per pixel of
# the fixed and of the float build of the same demo (qemu -icount shift=0: exact
# and repeatable), their ratio, the fixed demo's .text/.data/.bss, the most stack
# it used (painted and checked at run time) and its peak RAM (.data + .bss +
# stack; the demo allocates nothing).  The SPD scene balls_2 (when its tables
# were built: demo-nff-fixed) is rendered from nff2c's tables in flash, with
# their BVH; it has no float column, as the tables carry the tree for the fixed
# build only (tools/nff2c.c), so a float render would test every sphere for every
# ray and compare nothing.  Its sizes are those of demo-nff-fixed, which holds
# the tables.  The distribution scenes soft and prism render with their own
# sampling (grid 4 and grid 2: 16 and 4 eye rays per pixel) at small sizes; a
# second table gives their cost per sample, the instructions per eye ray (per
# pixel / rays per pixel, the demo's instructions_per_sample), with everything
# each eye ray's tree traces (area-light shadow rays, glossy and band rays).
# A third table: the scene tiny in the tiny profile (demo-tiny, built with
# include/fxrt/profiles/tiny.h) beside the full build's demo-fixed, with
# demo-tiny's sizes, stack and RAM.
# Last, the library's size per source file on Cortex-M0 (scripts/size_table.sh),
# in the full and in the tiny profile.
# Usage: bench_boards.sh BOARD...
set -eu
cd "$(dirname "$0")/.."
scenes=("whitted 160x120" "card 32x32" "gallery 96x72" "soft 40x30" "prism 48x36")
per_sample=(soft prism) # the scenes of the second table
nff_scene=${BOARD_NFF_SCENE:-balls_2}
nff_size=64x64
core() { case $1 in microbit) echo "Cortex-M0";; mps2-an385) echo "Cortex-M3";; mps2-an386) echo "Cortex-M4F";; virt-rv32) echo "RV32IMAC";; *) echo "$1";; esac; }
value() { sed -n "s/^$1: //p" <<<"$2"; }
echo "Board table: \`make bench-boards\`, $(date -u +%Y-%m-%d), commit $(git describe --always --dirty 2>/dev/null || echo '?'); each scene's own sampling: centre, 1 ray per pixel, but soft grid 4 (16 rays) and prism grid 2 (4 rays)."
echo
echo "| board | scene | fixed instr/pixel | float instr/pixel | float / fixed | .text | .data | .bss | stack | peak RAM |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
sizes() { # elf board: ".text .data .bss" of the program, by section (the linker's
    # .stack reservation is not RAM in use: the stack is measured)
    local size_tool=arm-none-eabi-size sections
    [ "$2" = virt-rv32 ] && size_tool=riscv64-unknown-elf-size
    sections=$($size_tool -A "$1")
    awk '$1==".init"||$1==".text"||$1==".rodata"||$1==".srodata"{t+=$2}
         $1==".data"||$1==".sdata"{d+=$2}
         $1==".bss"||$1==".sbss"||$1==".tbss_space"{b+=$2} END{print t+0, d+0, b+0}' <<<"$sections"
}
run() { # board program scene size number
    make --no-print-directory -s board-run-"$1" PROGRAM="$2" \
        ARGS="--builtin $3 --size $4 -o build/bench-$1-$5.ppm" 2>&1
}
samples= # the second table's rows, gathered while the first is printed
tinies= # the third table's
tiny_row() { # board: the scene tiny at its own size in demo-tiny and demo-fixed
    local t f text data bss stack ratio
    read -r text data bss <<<"$(sizes build/board/$1/demo-tiny.elf "$1")"
    t=$(run "$1" demo-tiny tiny 160x120 tiny) f=$(run "$1" demo-fixed tiny 160x120 full)
    [ -n "$(value instructions_per_pixel "$t")" ] && [ -n "$(value instructions_per_pixel "$f")" ] ||
        { echo "bench_boards: $1 tiny failed: $t $f" >&2; exit 1; }
    cmp -s "build/bench-$1-tiny.ppm" "build/bench-$1-full.ppm" ||
        { echo "bench_boards: $1: demo-tiny and demo-fixed draw tiny differently" >&2; exit 1; }
    stack=$(value stack_bytes "$t")
    ratio=$(awk -v a="$(value instructions_per_pixel "$f")" -v b="$(value instructions_per_pixel "$t")" \
        'BEGIN { printf "%.3f", a / b }')
    tinies+=$(printf '| %s (%s) | %s | %s | %s | %s | %s | %s | %s | %s |' "$(core "$1")" "$1" \
        "$(value instructions_per_pixel "$t")" "$(value instructions_per_pixel "$f")" "$ratio" \
        "$text" "$data" "$bss" "$stack" $((data + bss + stack)))$'\n'
}
sample_row() { # board scene size fixed-output float-output
    local fi fl ratio
    fi=$(value instructions_per_sample "$4") fl=$(value instructions_per_sample "$5")
    [ -n "$fi" ] && [ -n "$fl" ] || { echo "bench_boards: $1 $2 has no instructions_per_sample: $4 $5" >&2; exit 1; }
    ratio=$(awk -v a="$fl" -v b="$fi" 'BEGIN { printf "%.2fx", a / b }')
    samples+=$(printf '| %s (%s) | %s %s | %s | %s | %s | %s | %s | %s |' "$(core "$1")" "$1" "$2" "$3" \
        "$(value sampling "$4")" "$(value rays_per_pixel "$4")" "$(value instructions_per_pixel "$4")" \
        "$fi" "$fl" "$ratio")$'\n'
}
row() { # board scene size fixed-output float-output(or empty) text data bss
    local fi fl stack ratio=-
    fi=$(value instructions_per_pixel "$4") stack=$(value stack_bytes "$4") fl=-
    [ -n "$5" ] && fl=$(value instructions_per_pixel "$5")
    [ -n "$fi" ] && [ -n "$fl" ] || { echo "bench_boards: $1 $2 failed: $4 $5" >&2; exit 1; }
    [ "$fl" != - ] && ratio=$(awk -v a="$fl" -v b="$fi" 'BEGIN { printf "%.2fx", a / b }')
    printf '| %s (%s) | %s %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$(core "$1")" "$1" \
        "$2" "$3" "$fi" "$fl" "$ratio" "$6" "$7" "$8" "$stack" $(($7 + $8 + stack))
}
for board in "$@"; do
    read -r text data bss <<<"$(sizes build/board/$board/demo-fixed.elf "$board")"
    for s in "${scenes[@]}"; do
        read -r scene size <<<"$s"
        fixed=$(run "$board" demo-fixed "$scene" "$size" fixed)
        float=$(run "$board" demo-float "$scene" "$size" float)
        row "$board" "$scene" "$size" "$fixed" "$float" "$text" "$data" "$bss"
        [[ " ${per_sample[*]} " == *" $scene "* ]] && sample_row "$board" "$scene" "$size" "$fixed" "$float"
    done
    [ -f "build/board/$board/demo-tiny.elf" ] && tiny_row "$board"
    elf=build/board/$board/demo-nff-fixed.elf
    if [ -f "$elf" ]; then
        read -r text data bss <<<"$(sizes "$elf" "$board")"
        row "$board" "$nff_scene" "$nff_size" "$(run "$board" demo-nff-fixed "$nff_scene" "$nff_size" fixed)" \
            "" "$text" "$data" "$bss"
    fi
done
echo
echo "Cost per sample (distribution ray tracing): instructions per eye ray, each with its whole tree (shadow rays to stratified points of the area lights, glossy mirror rays, the wavelength bands of dispersion)."
echo
echo "| board | scene | sampling | rays/pixel | fixed instr/pixel | fixed instr/sample | float instr/sample | float / fixed |"
echo "|---|---|---|---:|---:|---:|---:|---:|"
printf '%s' "$samples"
echo
if [ -n "$tinies" ]; then
    echo "The tiny profile (include/fxrt/profiles/tiny.h): the scene tiny 160x120, centre sampling, in demo-tiny (built with the profile) and in demo-fixed (the full build), the same bytes; demo-tiny's sizes, the most stack it used and its peak RAM."
    echo
    echo "| board | tiny instr/pixel | full instr/pixel | full / tiny | .text | .data | .bss | stack | peak RAM |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    printf '%s' "$tinies"
    echo
fi
lib=$(find build/cross/cortex-m0-fixed -name '*.o' -path '*src/*' ! -name 'nff*.o' | sort)
nff=$(find build/cross/cortex-m0-fixed -name 'nff*.o' -path '*src/*' | sort)
bvh="build/cross/cortex-m0-fixed/src/bvh_build.o build/cross/cortex-m0-fixed/src/bvh_copies.o build/cross/cortex-m0-fixed/src/bvh_traverse.o"
echo "The library alone on Cortex-M0 (fixed, -Os, every object of src/ but the NFF reader): $(arm-none-eabi-size -t $lib | tail -n 1 | awk '{print $1}') bytes of .text, $(arm-none-eabi-size -t $bvh | tail -n 1 | awk '{print $1}') of them the BVH (src/bvh_build.c, src/bvh_copies.c, src/bvh_traverse.c); the NFF reader (src/nff*.c) $(arm-none-eabi-size -t $nff | tail -n 1 | awk '{print $1}') more."
if [ -f "build/board/${1:-}/demo-nff-fixed.elf" ]; then
    echo "$nff_scene: nff2c's tables in flash with their BVH (tools/nff2c.c: for the fixed build only, so no float column); its .text and .data are those of demo-nff-fixed, which holds the tables."
fi
echo
if [ -d build/cross/cortex-m0-tiny/src ]; then
    scripts/size_table.sh full=build/cross/cortex-m0-fixed tiny=build/cross/cortex-m0-tiny
else
    scripts/size_table.sh
fi
