#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The accuracy table in docs/ACCURACY.md, between its two marker lines, is the
# one the fixed-point tests measured (written by host_tests when
# FXRT_ACCURACY_TABLE is set).
#   readme_table.sh check TABLE   fails when docs/ACCURACY.md shows another table
#   readme_table.sh write TABLE   puts TABLE into docs/ACCURACY.md
set -eu
cd "$(dirname "$0")/.."
mode=$1 table=$2
doc=docs/ACCURACY.md
begin='<!-- accuracy-table:begin (make accuracy-table) -->'
end='<!-- accuracy-table:end -->'
[ -f "$table" ] || { echo "no measured table at $table (did the fixed tests run?)" >&2; exit 1; }
grep -qxF "$begin" "$doc" && grep -qxF "$end" "$doc" ||
    { echo "$doc has no '$begin' ... '$end' lines" >&2; exit 1; }
current=$(awk -v b="$begin" -v e="$end" '$0==e{p=0} p{print} $0==b{p=1}' "$doc")
case $mode in
check)
    if [ "$current" != "$(cat "$table")" ]; then
        echo "$doc's accuracy table differs from the measured one; run 'make accuracy-table':" >&2
        diff <(echo "$current") "$table" >&2 || true
        exit 1
    fi
    echo "$doc: the accuracy table matches the measurement";;
write)
    awk -v b="$begin" -v e="$end" -v t="$table" '
        $0==b {print; while ((getline l < t) > 0) print l; skip=1; next}
        $0==e {skip=0}
        !skip {print}' "$doc" > "$doc.tmp" && mv "$doc.tmp" "$doc"
    echo "$doc: accuracy table updated";;
*) echo "usage: $0 check|write TABLE" >&2; exit 2;;
esac
