#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The instructions fxrt_render executes, fixed build against float build, on the
# seven SPD scenes: each scene rendered by build/fxrt and build/fxrt-float under
# valgrind --tool=callgrind --toggle-collect=fxrt_render (so the NFF reader,
# the BVH build and the PPM writer do not count), --spd --threads 1, teapot_6
# with --two-sided as scripts/bench.py renders it.  Prints a markdown table
# (docs/BENCHMARKS.md's "instructions-table") and whether the fixed build
# executes no more instructions than the float build on every scene.
# Exit 0 when it measured (the goal missed included), 1 when a program, valgrind,
# a scene file or a run fails, 2 on a wrong command line.
set -u

usage() {
    cat <<'EOF'
usage: scripts/bench_instructions.sh [--size WxH] [--scenes "NAME ..."]
  --size WxH       the image size (default 128x128)
  --scenes "..."   the SPD scenes, by file name without .nff (default: balls_4
                   gears_4 mount_6 rings_7 teapot_6 tetra_6 tree_11)
Reads the scenes from ${FXRT_SPD_DIR:-../shared/spd}; runs build/fxrt and
build/fxrt-float (make build/fxrt build/fxrt-float) under valgrind's callgrind.
EOF
}

size=128x128
scenes="balls_4 gears_4 mount_6 rings_7 teapot_6 tetra_6 tree_11"
while [ $# -gt 0 ]; do
    case $1 in
    --help|-h) usage; exit 0 ;;
    --size) [ $# -ge 2 ] || { usage >&2; exit 2; }; size=$2; shift 2 ;;
    --scenes) [ $# -ge 2 ] || { usage >&2; exit 2; }; scenes=$2; shift 2 ;;
    *) echo "bench_instructions: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done
if ! [[ $size =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]]; then
    echo "bench_instructions: --size '$size' is not WxH" >&2; exit 2
fi
[ -n "${scenes// /}" ] || { echo "bench_instructions: --scenes is empty" >&2; exit 2; }

fail() { echo "bench_instructions: $*" >&2; exit 1; }

# FXRT_SPD_DIR is relative to the caller's folder; the default to the checkout's
spd=${FXRT_SPD_DIR:-}
if [ -n "$spd" ]; then
    spd=$(cd "$spd" 2>/dev/null && pwd) || fail "FXRT_SPD_DIR '$FXRT_SPD_DIR' is not a folder"
fi
cd "$(dirname "$0")/.." || fail "cannot enter the checkout"
if [ -z "$spd" ]; then
    spd=$(cd ../shared/spd 2>/dev/null && pwd) || fail "no SPD folder ../shared/spd (set FXRT_SPD_DIR)"
fi

command -v valgrind >/dev/null 2>&1 ||
    fail "valgrind is missing (scripts/install_deps.sh instructions installs it)"
for program in build/fxrt build/fxrt-float; do
    [ -x "$program" ] || fail "$program is missing (make build/fxrt build/fxrt-float)"
done
for scene in $scenes; do
    [ -f "$spd/$scene.nff" ] || fail "no scene file $spd/$scene.nff"
done

# the commit and the time of the start
commit=$(git describe --always --dirty 2>/dev/null || echo '?')
started=$(date -u '+%Y-%m-%d %H:%M')

work=$(mktemp -d) || fail "mktemp -d failed"
trap 'rm -rf "$work"' EXIT

# One render under callgrind: program, scene, name of its files in $work.
# Its Ir (the out file's "summary:" line) goes to $work/NAME.ir.
measure() {
    local program=$1 scene=$2 name=$3 extra=()
    case $scene in teapot*) extra=(--two-sided) ;; esac
    if ! valgrind --tool=callgrind --toggle-collect=fxrt_render \
        --callgrind-out-file="$work/$name.out" --log-file="$work/$name.log" \
        "$program" "$spd/$scene.nff" --spd --size "$size" --threads 1 \
        "${extra[@]}" -o "$work/$name.ppm" >"$work/$name.stdout" 2>&1; then
        return 1
    fi
    sed -n 's/^summary: *\([0-9][0-9]*\)$/\1/p' "$work/$name.out" >"$work/$name.ir"
    [ -s "$work/$name.ir" ]
}

# a run's failure, with the end of its output and of valgrind's log
report_failure() {
    local name=$1
    echo "bench_instructions: the run $name failed or gave no count:" >&2
    tail -n 5 "$work/$name.stdout" "$work/$name.log" >&2 2>/dev/null
    exit 1
}

# 1234567 -> 1,234,567
grouped() { sed -e ':a' -e 's/\([0-9]\)\([0-9]\{3\}\)\($\|,\)/\1,\2\3/' -e 'ta' <<<"$1"; }

rows=() missed=()
for scene in $scenes; do
    # the two renders of a scene in parallel: one core each
    measure build/fxrt "$scene" "$scene-fixed" & fixed_pid=$!
    measure build/fxrt-float "$scene" "$scene-float" & float_pid=$!
    wait "$fixed_pid" || { wait "$float_pid"; report_failure "$scene-fixed"; }
    wait "$float_pid" || report_failure "$scene-float"
    fixed=$(<"$work/$scene-fixed.ir") float=$(<"$work/$scene-float.ir")
    [ "$float" -gt 0 ] || report_failure "$scene-float"
    ratio=$(awk -v a="$fixed" -v b="$float" 'BEGIN { printf "%.2f", a / b }')
    name="\`$scene\`"
    [ "${scene%%_*}" = teapot ] && name="$name (\`--two-sided\`)"
    rows+=("| $name | $(grouped "$fixed") | $(grouped "$float") | $ratio |")
    [ "$fixed" -le "$float" ] || missed+=("$scene ($ratio)")
done

echo "\`scripts/bench_instructions.sh\`, $started UTC, commit $commit; $size \`--spd\`, one thread (valgrind --tool=callgrind --toggle-collect=fxrt_render, $(valgrind --version))."
echo
echo "| scene | fixed Ir | float Ir | fixed / float |"
echo "|---|---:|---:|---:|"
printf '%s\n' "${rows[@]}"
echo
count=$(wc -w <<<"$scenes")
goal="- fixed executes no more instructions than float (fixed Ir <= float Ir, fixed / float at most 1.00) on all $count scenes"
if [ ${#missed[@]} -eq 0 ]; then
    echo "$goal: **met**"
else
    joined=$(IFS=,; echo "${missed[*]}")
    echo "$goal: **missed** on ${joined//,/, }"
fi
exit 0
