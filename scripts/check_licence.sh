#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
#
# Every file of the repository says its licence, as the REUSE specification
# asks: in SPDX lines near its top (SPDX-License-Identifier: MIT and a
# SPDX-FileCopyrightText of the fxrt authors), or, for files that cannot hold a
# comment, through a path of REUSE.toml.  LICENSE and LICENSES/MIT.txt are the
# licence itself.  Run from anywhere; lists the files that fail.
set -eu
cd "$(dirname "$0")/.."
[ -f LICENSE ] && [ -f LICENSES/MIT.txt ] || { echo "LICENSE or LICENSES/MIT.txt missing" >&2; exit 1; }
grep -q '^MIT License' LICENSE || { echo "LICENSE is not the MIT licence" >&2; exit 1; }
# REUSE.toml's paths, as shell patterns ("**" matches across folders).
mapfile -t patterns < <(sed -n '/^path = \[/,/^\]/s/^ *"\([^"]*\)",*$/\1/p' REUSE.toml)
[ ${#patterns[@]} -gt 0 ] || { echo "REUSE.toml: no paths read" >&2; exit 1; }
covered() {
    local f=$1 p
    for p in "${patterns[@]}"; do
        # shellcheck disable=SC2053 # the pattern is meant to match
        [[ $f == ${p//\*\*/*} ]] && return 0
    done
    return 1
}
bad=0 files=0
while IFS= read -r f; do
    files=$((files + 1))
    case $f in LICENSE | LICENSES/*) continue ;; esac
    if covered "$f"; then continue; fi
    head=$(head -n 6 -- "$f")
    if ! grep -q 'SPDX-License-Identifier: MIT' <<<"$head" ||
       ! grep -q 'SPDX-FileCopyrightText: .*the fxrt authors' <<<"$head"; then
        echo "no SPDX lines in its first 6 lines, nor in REUSE.toml: $f" >&2
        bad=$((bad + 1))
    fi
done < <(git ls-files)
[ "$bad" -eq 0 ] || { echo "check_licence: $bad of $files files without a licence" >&2; exit 1; }
echo "every one of the $files files carries the MIT licence (SPDX lines or REUSE.toml)"
