#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Runs the libFuzzer targets (fuzz/fuzz_*.c, built by make fuzz-binaries) for
# SECONDS each, from a corpus seeded with the SPD size-1 files, scenes/, the
# bad-input corpus, host_tests/nff/nff_distribution.nff (every #fxrt directive) and
# every earlier finding.  Exit 1 on any finding (a crash,
# a sanitizer report, a failed check of the target), whose input libFuzzer
# writes to build/fuzz/findings/.
#
#   fuzz.sh SECONDS [TARGET...]   fuzz, growing build/fuzz/corpus-TARGET
#   fuzz.sh --check RUNS TARGET   what make test runs: RUNS executions from the
#                                 seeds alone with a fixed random seed, so that
#                                 every machine runs the same inputs
set -eu
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = --check ]; then
    check=1
    shift
fi
amount=${1:?usage: fuzz.sh SECONDS [TARGET...] | fuzz.sh --check RUNS TARGET}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nff render)
spd=${FXRT_SPD_DIR:-../shared/spd}
status=0
for t in "${targets[@]}"; do
    bin=build/fuzz/fuzz_$t corpus=build/fuzz/corpus-$t
    limit=(-max_total_time="$amount")
    if [ $check = 1 ]; then
        corpus=build/fuzz/check-corpus-$t
        rm -rf "$corpus"
        limit=(-runs="$amount" -seed=1)
    fi
    mkdir -p "$corpus" build/fuzz/findings
    # seeds: copied once; libFuzzer adds what it finds new to the same directory
    for f in "$spd"/*_1.nff scenes/*.nff host_tests/nff/nff_distribution.nff fuzz/findings/*.nff; do
        [ -f "$f" ] && cp -n "$f" "$corpus/" 2>/dev/null || true
    done
    [ "$t" = nff ] && cp -n host_tests/nff/nff_bad/*.nff "$corpus/" 2>/dev/null || true
    log=build/fuzz/$t.log
    if "$bin" "${limit[@]}" -max_len=8192 -dict=fuzz/nff.dict -print_final_stats=1 \
            -artifact_prefix=build/fuzz/findings/ "$corpus" >"$log" 2>&1; then
        runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
        echo "fuzz_$t: ${runs:-?} executions, no finding (corpus $corpus)"
    else
        echo "fuzz_$t: FINDING (see $log and build/fuzz/findings/):" >&2
        grep -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | head -n 10 >&2
        status=1
    fi
done
exit $status
