#!/usr/bin/env bash
# The accuracy table in README.md, between its two marker lines, is the one the
# fixed-point tests measured (written by host_tests when FXRT_ACCURACY_TABLE is set).
#   readme_table.sh check TABLE   fails when README.md shows another table
#   readme_table.sh write TABLE   puts TABLE into README.md
set -eu
cd "$(dirname "$0")/.."
mode=$1 table=$2
begin='<!-- accuracy-table:begin (make accuracy-table) -->'
end='<!-- accuracy-table:end -->'
[ -f "$table" ] || { echo "no measured table at $table (did the fixed tests run?)" >&2; exit 1; }
current=$(awk -v b="$begin" -v e="$end" '$0==e{p=0} p{print} $0==b{p=1}' README.md)
case $mode in
check)
    if [ "$current" != "$(cat "$table")" ]; then
        echo "README.md's accuracy table differs from the measured one; run 'make accuracy-table':" >&2
        diff <(echo "$current") "$table" >&2 || true
        exit 1
    fi
    echo "README.md accuracy table matches the measurement";;
write)
    awk -v b="$begin" -v e="$end" -v t="$table" '
        $0==b {print; while ((getline l < t) > 0) print l; skip=1; next}
        $0==e {skip=0}
        !skip {print}' README.md > README.md.tmp && mv README.md.tmp README.md
    echo "README.md: accuracy table updated";;
*) echo "usage: $0 check|write TABLE" >&2; exit 2;;
esac
