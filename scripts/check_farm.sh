#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# scripts/farm.sh with GNU parallel -j2 on this machine: the joined image is
# byte for byte what one fxrt process writes, for whitted (centre sampling)
# and card (corner sampling, whose bands trace the row of corners above them
# again) in 1, 3 and 7 bands; fxrt --print-bands gives N bands, each at least a
# row, that cover the image in order; a failing band makes farm.sh fail, name
# the band and leave no output; farm.sh --join joins bands rendered one by one
# (as an array job's tasks do), and fails when one is missing; fxrt refuses bad --bands, --band and
# --print-bands (exit 2).  Uses build/fxrt (built with make when missing).
# Exit status: 0 pass, 1 fail.
set -u
cd "$(dirname "$0")/.." || exit 1

failed=0
fail() {
    echo "FAIL: $*"
    failed=1
}

if ! parallel --version 2>/dev/null | grep -q 'GNU parallel'; then
    echo "FAIL: GNU parallel is not installed (scripts/install_deps.sh installs it)"
    exit 1
fi
if [ ! -x build/fxrt ] && ! nice make --no-print-directory -s build/fxrt >/dev/null; then
    echo "FAIL: cannot build build/fxrt"
    exit 1
fi
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
export PARALLEL_HOME="$tmp/parallel_home" # parallel's own files: not in the home folder
mkdir -p "$PARALLEL_HOME"
fxrt=$PWD/build/fxrt

# ---- joined images against one process's ----
for scene in "whitted --size 96x72" "card --sampling corners --size 40x40"; do
    # shellcheck disable=SC2086 # the scene's words are options
    set -- --builtin $scene
    "$fxrt" "$@" --no-progress -o "$tmp/whole.ppm" || fail "fxrt $*"
    for n in 1 3 7; do
        rm -f "$tmp/joined.ppm"
        if ! scripts/farm.sh --jobs 2 --fxrt "$fxrt" --bands "$n" -o "$tmp/joined.ppm" -- "$@" 2>"$tmp/err"; then
            fail "farm.sh --bands $n -- $*: $(cat "$tmp/err")"
        elif ! cmp -s "$tmp/joined.ppm" "$tmp/whole.ppm"; then
            fail "farm.sh --bands $n -- $*: the joined image differs from fxrt's"
        else
            echo "ok: --bands $n of $*: the bytes of one fxrt process"
        fi
        "$fxrt" "$@" --bands "$n" --print-bands >"$tmp/cuts" || fail "fxrt $* --bands $n --print-bands"
        rows=$(head -c 100 "$tmp/whole.ppm" | sed -n 2p | cut -d' ' -f2)
        awk -v n="$n" -v rows="$rows" '
            $1 != NR || $2 != end || $3 <= $2 { bad = 1 }
            { end = $3 }
            END { exit !(NR == n && end == rows && !bad) }' "$tmp/cuts" ||
            fail "fxrt $* --bands $n --print-bands: not $n bands in order over $rows rows: $(tr '\n' ' ' <"$tmp/cuts")"
    done
done

# ---- --join: bands that another job runner rendered, as a Slurm array's tasks ----
mkdir "$tmp/array"
for k in 1 2 3; do
    "$fxrt" --builtin card --sampling corners --size 40x40 --bands 3 --band $k -o "$tmp/array/band_$k.ppm" ||
        fail "fxrt --bands 3 --band $k"
done
"$fxrt" --builtin card --sampling corners --size 40x40 -o "$tmp/whole.ppm"
if scripts/farm.sh --join "$tmp/array" --bands 3 -o "$tmp/joined.ppm" && cmp -s "$tmp/joined.ppm" "$tmp/whole.ppm"; then
    echo "ok: --join of 3 bands rendered one by one: the bytes of one fxrt process"
else
    fail "farm.sh --join: not the bytes of one fxrt process"
fi
rm "$tmp/array/band_2.ppm"
if scripts/farm.sh --join "$tmp/array" --bands 3 -o "$tmp/failed.ppm" 2>/dev/null; then
    fail "farm.sh --join with a band missing exited 0"
fi

# ---- a failing band ----
cat >"$tmp/fxrt_fails" <<EOF
#!/bin/sh
# fxrt, except that band 2 fails
case " \$* " in *" --band 2 "*) echo "band 2 cannot be rendered here" >&2; exit 1 ;; esac
exec "$fxrt" "\$@"
EOF
chmod +x "$tmp/fxrt_fails"
if scripts/farm.sh --jobs 2 --fxrt "$tmp/fxrt_fails" --bands 3 -o "$tmp/failed.ppm" -- --builtin card \
    >/dev/null 2>"$tmp/err"; then
    fail "farm.sh with a failing band exited 0"
else
    grep -q "band 2 of 3 failed" "$tmp/err" || fail "farm.sh did not name the failed band: $(cat "$tmp/err")"
    grep -q "band 2 cannot be rendered here" "$tmp/err" || fail "farm.sh did not show the band's message"
    echo "ok: a failing band: farm.sh says $(grep -m1 'band 2 of 3' "$tmp/err")"
fi
[ ! -e "$tmp/failed.ppm" ] || fail "farm.sh with a failing band left $tmp/failed.ppm"
if [ -n "$(find "$tmp" -maxdepth 1 -name '.farm.*')" ]; then fail "farm.sh left a temporary file"; fi

# ---- usage errors ----
for args in "--bands 0 --band 1" "--bands 3 --band 0" "--bands 3 --band 4" "--bands 3" "--band 1" \
    "--print-bands" "--bands 3 --band 1 --rows 0:10" "--bands 33 --band 1" "--bands 3 --band 1 --print-bands"; do
    # shellcheck disable=SC2086 # the words are options
    "$fxrt" --builtin card $args -o "$tmp/usage.ppm" 2>/dev/null
    status=$?
    [ $status = 2 ] || fail "fxrt --builtin card $args: exit status $status, not 2"
    [ ! -e "$tmp/usage.ppm" ] || fail "fxrt --builtin card $args wrote an image"
done
scripts/farm.sh --bands 3 -- --builtin card >/dev/null 2>&1
[ $? = 2 ] || fail "farm.sh without -o: not a usage error"
scripts/farm.sh --bands 3 -o "$tmp/usage.ppm" -- --builtin card --rows 0:4 >/dev/null 2>&1
[ $? = 2 ] || fail "farm.sh with --rows in fxrt's options: not a usage error"
scripts/farm.sh --help | grep -q '^usage: farm.sh' || fail "farm.sh --help"

[ $failed = 0 ] && echo "check_farm: all passed"
exit $failed
