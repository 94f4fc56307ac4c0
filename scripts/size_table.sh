#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The size of every piece of the library on Cortex-M0 (fixed, -Os): the
# .text, .data and .bss of each object of src/ (arm-none-eabi-size; .text holds
# the code and the read-only tables), in the order of LIB_SRCS, with the total
# of the library without the NFF reader (src/nff*.c) and the reader's total.
# Objects are measured one by one, before any link, so the figures are what a
# build's switches add or remove; a program linked with --gc-sections keeps
# less, and adds the libgcc helpers the objects call.
#
# Usage: size_table.sh [--functions [N]] [NAME=FOLDER]...
#   NAME=FOLDER   a column group: the objects FOLDER/src/*.o of one build (a
#                 profile); default: default=build/cross/cortex-m0-fixed
#                 (make cross-objects).  Each further NAME=FOLDER adds a group.
#   --functions   instead: the N (default 30) largest functions and tables of
#                 the first build's library (arm-none-eabi-nm --size-sort -S),
#                 those of the NFF reader apart, and the functions that have a
#                 copy of their own in several objects (static inline ones of
#                 the headers, which -Os did not inline).
set -eu
cd "$(dirname "$0")/.."
size=arm-none-eabi-size nm=arm-none-eabi-nm
functions='' top=30
builds=()
while [ $# -gt 0 ]; do
    case $1 in
    --functions)
        functions=1
        if [[ ${2:-} =~ ^[0-9]+$ ]]; then top=$2; shift; fi ;;
    *=*) builds+=("$1") ;;
    *) echo "usage: size_table.sh [--functions [N]] [NAME=FOLDER]..." >&2; exit 2 ;;
    esac
    shift
done
[ ${#builds[@]} -gt 0 ] || builds=(default=build/cross/cortex-m0-fixed)
srcs=$(make --no-print-directory -s print-LIB_SRCS)
is_reader() { [[ $1 == src/nff* ]]; }
for b in "${builds[@]}"; do
    [ -d "${b#*=}/src" ] || { echo "size_table: no ${b#*=}/src (make cross-objects)" >&2; exit 1; }
done
stamp="$(date -u +%Y-%m-%d), commit $(git describe --always --dirty 2>/dev/null || echo '?')"

declare -A cell # "build|source" -> "text data bss" ("- - -" when there is no object)
measure() { # name folder: fills cell[name|src] for each source of LIB_SRCS
    local name=$1 dir=$2 src obj
    for src in $srcs; do
        obj=$dir/${src%.c}.o
        if [ -f "$obj" ]; then
            cell[$name|$src]=$($size -B "$obj" | awk 'NR == 2 { print $1, $2, $3 }')
        else
            cell[$name|$src]="- - -"
        fi
    done
}
total() { # name reader(0/1): "text data bss" summed over the library or the reader
    local name=$1 reader=$2 src t=0 d=0 s=0 a b c
    for src in $srcs; do
        if is_reader "$src"; then [ "$reader" = 1 ] || continue; else [ "$reader" = 0 ] || continue; fi
        read -r a b c <<<"${cell[$name|$src]}"
        [ "$a" = - ] && continue
        t=$((t + a)) d=$((d + b)) s=$((s + c))
    done
    echo "$t $d $s"
}
row() { # label, then a "text data bss" per build
    local label=$1 line
    shift
    line="| $label |"
    for v in "$@"; do line+=$(awk '{ printf " %s | %s | %s |", $1, $2, $3 }' <<<"$v"); done
    echo "$line"
}

size_tables() {
    local b name head="| source |" rule="|---|" src vals lib=() reader=()
    for b in "${builds[@]}"; do
        measure "${b%%=*}" "${b#*=}"
        head+=" ${b%%=*} .text | .data | .bss |" rule+="---:|---:|---:|"
    done
    echo "Size table: \`scripts/size_table.sh\`, $stamp; Cortex-M0, fixed, -Os, each object of src/ by \`arm-none-eabi-size\` (.text holds the read-only tables), in bytes."
    echo
    echo "$head"
    echo "$rule"
    for src in $srcs; do
        vals=()
        for b in "${builds[@]}"; do vals+=("${cell[${b%%=*}|$src]}"); done
        row "\`$src\`" "${vals[@]}"
    done
    for b in "${builds[@]}"; do
        lib+=("$(total "${b%%=*}" 0)") reader+=("$(total "${b%%=*}" 1)")
    done
    row "**the library without the NFF reader**" "${lib[@]}"
    row "**the NFF reader** (\`src/nff*.c\`)" "${reader[@]}"
}

symbols() { # folder: "bytes kind symbol source part" of every sized symbol,
    # part lib or reader
    local dir=$1 src obj part
    for src in $srcs; do
        obj=$dir/${src%.c}.o
        [ -f "$obj" ] || continue
        part=lib
        is_reader "$src" && part=reader
        $nm --size-sort -S "$obj" | while read -r _ s t n; do
            case $t in t|T|w|W) k=code ;; *) k=table ;; esac
            echo "$((16#$s)) $k $n $src $part"
        done
    done
}
literals() { # part (lib or reader): the bytes of the string literals (.rodata.*.str1.*)
    local src obj n=0 part
    for src in $srcs; do
        part=lib
        is_reader "$src" && part=reader
        obj=$dir/${src%.c}.o
        if [ "$part" != "$1" ] || [ ! -f "$obj" ]; then continue; fi
        n=$((n + $($size -A "$obj" | awk '$1 ~ /[.]str1[.]/ { s += $2 } END { print s + 0 }')))
    done
    echo "$n"
}
largest() { # title part (lib or reader), of $all_symbols
    local all total_bytes
    all=$(awk -v part="$2" '$5 == part' <<<"$all_symbols" | sort -k1,1nr -k3,3)
    total_bytes=$(awk '{ s += $1 } END { print s + 0 }' <<<"$all")
    echo "$1: the $top largest of $(wc -l <<<"$all") symbols ($total_bytes bytes; its string literals, which have no symbol, $(literals "$2") more)."
    echo
    echo "| # | symbol | kind | source | bytes |"
    echo "|---:|---|---|---|---:|"
    head -n "$top" <<<"$all" | awk '{ printf "| %d | `%s` | %s | `%s` | %d |\n", NR, $3, $2, $4, $1 }'
}
copies() { # the functions of $all_symbols with a copy in several objects
    echo "Functions with a copy of their own in several objects (static inline functions of the headers that -Os kept out of line; a .constprop, .isra or .part variant counts as a copy): each copy's bytes, the copies' total and what all copies but one cost."
    echo
    echo "| function | copies | bytes each | total | but one |"
    echo "|---|---:|---|---:|---:|"
    awk '$2 == "code" { sub(/[.](constprop|isra|part)[.][0-9]+$/, "", $3)
            n[$3]++; t[$3] += $1; each[$3] = each[$3] (n[$3] > 1 ? ", " : "") $1
            if (n[$3] == 1 || $1 < least[$3]) least[$3] = $1 }
        END { for (f in n) if (n[f] > 1) printf "%d\t%s\t%d\t%s\t%d\n", t[f] - least[f], f, n[f], each[f], t[f] }' \
        <<<"$all_symbols" |
        sort -t "$(printf '\t')" -k1,1nr -k2,2 |
        awk -F '\t' '{ printf "| `%s` | %d | %s | %d | %d |\n", $2, $3, $4, $5, $1; all += $5; extra += $1 }
            END { printf "| **all** | | | %d | %d |\n", all, extra }'
}

if [ -n "$functions" ]; then
    dir=${builds[0]#*=}
    echo "Largest symbols: \`scripts/size_table.sh --functions\`, $stamp; Cortex-M0, fixed, -Os, \`arm-none-eabi-nm --size-sort -S\` of each object of ${builds[0]%%=*} ($dir)."
    echo
    all_symbols=$(symbols "$dir")
    largest "The library without the NFF reader" lib
    echo
    largest "The NFF reader (src/nff*.c)" reader
    echo
    copies
else
    size_tables
fi
