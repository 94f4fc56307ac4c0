#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Runs kernel_cost on each board and prints one table: executed instructions per
# call of each fixed-point kernel (QEMU -icount shift=0: exact and repeatable).
# Usage: bench_kernels.sh "BOARD=COMMAND ..."...
set -eu
declare -A cost
boards=() kernels=()
for arg in "$@"; do
    board=${arg%%=*} cmd=${arg#*=}
    boards+=("$board")
    out=$($cmd </dev/null 2>&1) || { echo "bench_kernels: $board failed: $out" >&2; exit 1; }
    calib=$(awk '$1=="calib"{print $2}' <<<"$out")
    # a known loop of 200000 instructions: within one board clock tick (<= 62.5)
    if [ -z "$calib" ] || [ $((calib > 200000 ? calib - 200000 : 200000 - calib)) -gt 64 ]; then
        echo "bench_kernels: $board counter calibration gave '$calib', not 200000" >&2; exit 1
    fi
    while read -r name value _; do
        [ "$name" = calib ] && continue
        [ -n "${cost[$name,x]:-}" ] || { kernels+=("$name"); cost[$name,x]=1; }
        cost[$name,$board]=$value
    done < <(grep -E '^[a-z0-9()-]+ +[0-9]+' <<<"$out")
done
echo "Instructions per call (QEMU -icount, 256 inputs x 40; $(date -u +%Y-%m-%d), commit $(git describe --always --dirty 2>/dev/null || echo '?'))"
echo
core() { case $1 in microbit) echo "Cortex-M0";; mps2-an385) echo "Cortex-M3";; mps2-an386) echo "Cortex-M4F";; virt-rv32) echo "RV32IMAC";; *) echo "$1";; esac; }
printf '| kernel |'; for b in "${boards[@]}"; do printf ' %s (%s) |' "$(core "$b")" "$b"; done; echo
printf '|---|'; for b in "${boards[@]}"; do printf '%s' '---:|'; done; echo
for k in "${kernels[@]}"; do
    printf '| %s |' "$k"
    for b in "${boards[@]}"; do printf ' %s |' "${cost[$k,$b]:-}"; done
    echo
done
