#!/usr/bin/env bash
# Runs the libFuzzer targets (fuzz/fuzz_*.c, built by make fuzz-binaries) for
# SECONDS each, from a corpus seeded with the SPD size-1 files, scenes/, the
# bad-input corpus and every earlier finding.  Exit 1 on any finding (a crash,
# a sanitizer report, a failed check of the target), whose input libFuzzer
# writes to build/fuzz/findings/.  Usage: fuzz.sh SECONDS [TARGET...]
set -eu
cd "$(dirname "$0")/.."
seconds=${1:?usage: fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nff render)
spd=${FXRT_SPD_DIR:-../shared/spd}
status=0
for t in "${targets[@]}"; do
    bin=build/fuzz/fuzz_$t corpus=build/fuzz/corpus-$t
    mkdir -p "$corpus" build/fuzz/findings
    # seeds: copied once; libFuzzer adds what it finds new to the same directory
    for f in "$spd"/*_1.nff scenes/*.nff fuzz/findings/*.nff; do
        [ -f "$f" ] && cp -n "$f" "$corpus/" 2>/dev/null || true
    done
    [ "$t" = nff ] && cp -n host_tests/nff_bad/*.nff "$corpus/" 2>/dev/null || true
    log=build/fuzz/$t.log
    if "$bin" -max_total_time="$seconds" -max_len=8192 -dict=fuzz/nff.dict -print_final_stats=1 \
            -artifact_prefix=build/fuzz/findings/ "$corpus" >"$log" 2>&1; then
        runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
        echo "fuzz_$t: ${runs:-?} executions in ${seconds} s, no finding (corpus $corpus)"
    else
        echo "fuzz_$t: FINDING (see $log and build/fuzz/findings/):" >&2
        grep -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | head -n 10 >&2
        status=1
    fi
done
exit $status
